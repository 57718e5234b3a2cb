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
  - -0.01755785383284092
  - 0.0005571718793362379
  - -9.10020389710553e-05
  - 0.037462033331394196
  - -0.00014851088053546846
  - -0.00030451721977442503
  - 0.19052064418792725
  - 0.0002948749461211264
  - 0.08766958862543106
  - 1.2030251026153564
  - 0.009549977257847786
  - -0.01695411093533039
  std:
  - 0.32736149430274963
  - 0.25231197476387024
  - 0.7401808500289917
  - 0.10742165893316269
  - 0.032080214470624924
  - 0.13813234865665436
  - 0.28258493542671204
  - 0.34968119859695435
  - 0.6876060366630554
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 0 --run-dir runs/sweeps/transport_dagger_trig/transport_full_s0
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
  wall_time_s: 1575.4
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -41.37261767445413
    fit_loss: 0.06348484009504318
    val_success: 0.69
    val_reward1: -49.205741816109914
    val_error: 0.15994257980838372
    val_talk: 0.13623333333333326
    wall_s: 401.8
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7766666666666666
    rollout_reward1: -44.91183458046294
    fit_loss: 0.057367876172065735
    val_success: 0.78
    val_reward1: -46.983515390089934
    val_error: 0.1174544658417256
    val_talk: 0.12339999999999993
    wall_s: 919.4
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.78
    rollout_reward1: -46.72929754346521
    fit_loss: 0.074811652302742
    val_success: 0.76
    val_reward1: -46.464106839490235
    val_error: 0.12429715315983828
    val_talk: 0.11343333333333329
    wall_s: 1575.3
