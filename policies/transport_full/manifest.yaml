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
  - -0.022079987451434135
  - 0.0024494179524481297
  - -0.016520632430911064
  - 0.037113457918167114
  - 0.00010823613411048427
  - -0.0025053336285054684
  - 0.1967608481645584
  - -0.005853777285665274
  - 0.0772826075553894
  - 1.183979868888855
  - 0.008895871229469776
  - -0.015410029329359531
  std:
  - 0.32008129358291626
  - 0.2495839148759842
  - 0.7452924847602844
  - 0.10727380961179733
  - 0.03162512928247452
  - 0.13393980264663696
  - 0.27707239985466003
  - 0.3431556522846222
  - 0.6831266283988953
  - 2.37982439994812
  - 1.2806710004806519
  - 0.36785396933555603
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 1 --run-dir runs/sweeps/transport_dagger_trig/transport_full_s1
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
  wall_time_s: 1001.3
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
      reverse_deg: 45.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.12
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 45.0
  git_commit: a0a921530ee0e574b7b809c1cd09654a75a29a23
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_trig/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.95
    rollout_reward1: -41.12016422919199
    fit_loss: 0.038368288427591324
    val_success: 0.72
    val_reward1: -47.42807610905501
    val_error: 0.11549692661975854
    val_talk: 0.11509999999999992
    wall_s: 332.7
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8066666666666666
    rollout_reward1: -43.71771361487109
    fit_loss: 0.06471481174230576
    val_success: 0.7
    val_reward1: -50.903171741706856
    val_error: 0.1601750592434796
    val_talk: 0.12439999999999996
    wall_s: 686.7
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7533333333333333
    rollout_reward1: -48.256471275595636
    fit_loss: 0.06403237581253052
    val_success: 0.73
    val_reward1: -47.55980277101395
    val_error: 0.13581007628860803
    val_talk: 0.12506666666666658
    wall_s: 1001.3
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_dagger_trig --ship-median
    --seed-trials 500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 00:06:30'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.13998
  C: 600.0
  success: 0.729
  P: 8.180658
  std:
    E: 0.233183
    C: 0.0
    P: 3.522611
