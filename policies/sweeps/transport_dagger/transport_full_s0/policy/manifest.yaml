format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego
  layout:
  - e_fwd
  - e_left
  - e_yaw
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - -0.01755785383284092
  - 0.0005571718793362379
  - 0.0
  - 0.037462033331394196
  - -0.00014851088053546846
  - -0.00030451721977442503
  - 0.19052064418792725
  - 0.0002948749461211264
  - 0.01612636260688305
  - 1.2030251026153564
  - 0.009549977257847786
  - -0.01695411093533039
  std:
  - 0.32736149430274963
  - 0.25231197476387024
  - 0.01003333367407322
  - 0.10742165893316269
  - 0.032080214470624924
  - 0.13813234865665436
  - 0.28258493542671204
  - 0.34968119859695435
  - 1.6967065334320068
  - 2.3836565017700195
  - 1.338379979133606
  - 0.37524423003196716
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
  command: python -m etcc_agent.training.dagger --task transport --scheme full --seed 0 --run-dir runs/sweeps/transport_dagger/transport_full_s0
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 0
    obs_layout: ego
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
  episodes: 1500
  env_steps: 225000
  gradient_updates: 30000
  wall_time_s: 1228.4
  seed: 0
  train_world_seeds:
  - 0
  - 1499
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
  git_commit: unknown
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -41.37261767445413
    fit_loss: 0.19003286957740784
    val_success: 0.63
    val_reward1: -52.07433832836347
    val_error: 0.18542765202095063
    val_talk: 0.11219999999999995
    wall_s: 231.3
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7433333333333333
    rollout_reward1: -47.50758502420945
    fit_loss: 0.19174724817276
    val_success: 0.67
    val_reward1: -48.554491596763754
    val_error: 0.14415147864036615
    val_talk: 0.12553333333333327
    wall_s: 470.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.73
    rollout_reward1: -48.31423611418602
    fit_loss: 0.1849147379398346
    val_success: 0.68
    val_reward1: -49.36302502105829
    val_error: 0.15837900386490586
    val_talk: 0.12763333333333324
    wall_s: 759.9
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.6666666666666666
    rollout_reward1: -47.78294645644969
    fit_loss: 0.2723222076892853
    val_success: 0.67
    val_reward1: -49.46033117984078
    val_error: 0.15731045108727038
    val_talk: 0.1211666666666666
    wall_s: 1028.9
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.6933333333333334
    rollout_reward1: -47.80203340455276
    fit_loss: 0.20956961810588837
    val_success: 0.75
    val_reward1: -49.62663923469855
    val_error: 0.1495631415232336
    val_talk: 0.11223333333333327
    wall_s: 1228.4
