format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig
  layout:
  - e_fwd
  - e_left
  - sin_yaw_rel
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - cos_yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - 0.005384646821767092
  - 0.0005510228220373392
  - -0.007202867418527603
  - 0.03796740621328354
  - 2.680144643818494e-05
  - -0.0010896422900259495
  - 0.1948114037513733
  - -0.002852578181773424
  - 0.08347176015377045
  - 1.2158311605453491
  - 0.010673600248992443
  - -0.00884245429188013
  std:
  - 0.3221212923526764
  - 0.2553413212299347
  - 0.7354820370674133
  - 0.10697991400957108
  - 0.03304240107536316
  - 0.13152146339416504
  - 0.28099560737609863
  - 0.34276604652404785
  - 0.6931225657463074
  - 2.3463950157165527
  - 1.3181912899017334
  - 0.36717838048934937
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.4
  - 2.0
  - 1.0
  note: actor outputs tanh in [-1, 1]; multiplied by scale; alpha >= 0 triggers communication
network:
  type: mlp
  hidden:
  - 256
  - 256
  - 256
  - 256
  activation: relu
  output_activation: tanh
  inputs: 12
  outputs: 3
training:
  method: dagger
  command: python -m etcc_training.dagger --task transport --scheme full --seed 1 --run-dir runs/sweeps/transport_dagger_rev0/transport_full_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 1
    obs_layout: ego_trig
    episodes: 100000
    max_minutes: 0.0
    hidden: 256
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.001
    lr_critic: 0.001
    grad_clip: 1.0
    adam: fused
    batch_size: 512
    buffer_size: 300000
    learning_starts: 5000
    update_every: 1
    updates_per_round: 1
    policy_delay: 2
    target_noise: 0.2
    target_noise_clip: 0.5
    n_envs: 16
    noise: ou
    noise_std: 0.05
    noise_std_final: 0.02
    noise_decay_episodes: 3000
    ou_theta: 0.05
    random_episodes: 0
    obs_norm: true
    guide: pusher
    guide_fraction: 0.25
    guide_episodes: 1500
    guide_noise: 0.05
    guide_all_episodes: 128
    bc_pretrain_steps: 5000
    bc_target: action
    bc_alpha_weight: 0.0
    init_actor: ''
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 900
  env_steps: 135000
  gradient_updates: 48000
  wall_time_s: 894.7
  seed: 1
  train_world_seeds:
  - 10000000
  - 10000899
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.teacher.TransportTeacher
    params:
      k_heading: 5.0
      turn_deg: 90.0
      hold_deg: 90.0
      cone_deg: 20.0
      steer_gain: 2.0
      steer_max: 0.3
      k_lateral: 2.0
      reverse_deg: 0.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.09
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 45.0
      route: 0
      route_margin: .inf
      back_taper_deg: 0.0
  git_commit: 1f9ca4b180121fd5e930f2fc4b9ebc6537f15b21
  selected_iteration: 2
  select: last
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_rev0/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9266666666666666
    rollout_reward1: -41.92098713403899
    fit_loss: 0.03708413243293762
    val_success: 0.72
    val_reward1: -45.05829221035314
    val_error: 0.09979979684011145
    val_talk: 0.09776666666666661
    wall_s: 318.2
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8566666666666667
    rollout_reward1: -42.54395290275257
    fit_loss: 0.041613489389419556
    val_success: 0.84
    val_reward1: -43.14071954653614
    val_error: 0.07941450359822044
    val_talk: 0.08859999999999996
    wall_s: 596.0
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8733333333333333
    rollout_reward1: -44.564391346702514
    fit_loss: 0.04249833524227142
    val_success: 0.83
    val_reward1: -42.68446386349713
    val_error: 0.07613330570885724
    val_talk: 0.0900666666666666
    wall_s: 894.7
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_dagger_rev0 --ship-median
    --seed-trials 500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 09:41:55'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.074885
  C: 600.0
  success: 0.842
  P: 8.139549
  std:
    E: 0.15498
    C: 0.0
    P: 3.388954
