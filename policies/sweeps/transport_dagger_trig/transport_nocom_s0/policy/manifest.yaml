format: etcc-policy-1
task: transport
scheme: nocom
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
  - -0.012360994704067707
  - 0.0006283824914135039
  - 0.01205472368746996
  - 0.03854507952928543
  - -0.00013196826330386102
  - 0.000622313644271344
  - 0.19806896150112152
  - 0.004252629354596138
  - 0.08347930014133453
  - 1.395467758178711
  - -0.015478700399398804
  - -0.007529115304350853
  std:
  - 0.32240030169487
  - 0.24624477326869965
  - 0.7457960844039917
  - 0.1091424897313118
  - 0.03171949088573456
  - 0.14915098249912262
  - 0.2860617935657501
  - 0.34255093336105347
  - 0.6819300055503845
  - 3.4780499935150146
  - 0.8379377722740173
  - 0.5296359658241272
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 0 --run-dir runs/sweeps/transport_dagger_trig/transport_nocom_s0
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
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
  wall_time_s: 1089.7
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9333333333333333
    rollout_reward1: -40.00022140047277
    fit_loss: 0.0498661994934082
    val_success: 0.64
    val_reward1: -49.61639671356163
    val_error: 0.14812064727173543
    val_talk: 0.1511333333333333
    wall_s: 371.0
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8033333333333333
    rollout_reward1: -43.5519625304949
    fit_loss: 0.05960572883486748
    val_success: 0.74
    val_reward1: -46.21055058536897
    val_error: 0.13431457864740198
    val_talk: 0.1525333333333333
    wall_s: 752.4
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8
    rollout_reward1: -44.72071712715345
    fit_loss: 0.07907406240701675
    val_success: 0.83
    val_reward1: -44.27186153561372
    val_error: 0.09751786751122317
    val_talk: 0.13839999999999997
    wall_s: 1089.7
