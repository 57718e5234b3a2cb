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
  - 0.005940292961895466
  - -0.001340925577096641
  - 0.01455901749432087
  - 0.03806660696864128
  - 0.00021179553004913032
  - -0.002182066673412919
  - 0.1911383867263794
  - 0.005319647490978241
  - 0.0741264596581459
  - 1.21915864944458
  - 0.009116752073168755
  - -0.02450338378548622
  std:
  - 0.32569220662117004
  - 0.25572124123573303
  - 0.7357044816017151
  - 0.10649284720420837
  - 0.033655378967523575
  - 0.1366156041622162
  - 0.2822359800338745
  - 0.3441554307937622
  - 0.6938467025756836
  - 2.3272969722747803
  - 1.344925880432129
  - 0.3686440885066986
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 0 --run-dir runs/sweeps/transport_dagger_rev0/transport_full_s0
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 0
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
  wall_time_s: 2163.0
  seed: 0
  train_world_seeds:
  - 0
  - 899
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
  run_dir: runs/sweeps/transport_dagger_rev0/transport_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9366666666666666
    rollout_reward1: -41.286894024754815
    fit_loss: 0.025157654657959938
    val_success: 0.78
    val_reward1: -44.68626270371087
    val_error: 0.10244035846958172
    val_talk: 0.09509999999999995
    wall_s: 389.6
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8466666666666667
    rollout_reward1: -43.57097819133212
    fit_loss: 0.06245379522442818
    val_success: 0.84
    val_reward1: -42.0982675948938
    val_error: 0.06924538856201293
    val_talk: 0.08523333333333329
    wall_s: 1844.5
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8466666666666667
    rollout_reward1: -43.78419485191272
    fit_loss: 0.07546881586313248
    val_success: 0.83
    val_reward1: -42.748510176606835
    val_error: 0.08508396350443448
    val_talk: 0.0935333333333333
    wall_s: 2163.0
