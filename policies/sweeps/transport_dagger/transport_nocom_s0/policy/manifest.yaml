format: etcc-policy-1
task: transport
scheme: nocom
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
  - -0.012360994704067707
  - 0.0006283824914135039
  - 0.0
  - 0.03854507952928543
  - -0.00013196826330386102
  - 0.000622313644271344
  - 0.19806896150112152
  - 0.004252629354596138
  - 0.03954807296395302
  - 1.395467758178711
  - -0.015478700399398804
  - -0.007529115304350853
  std:
  - 0.32240030169487
  - 0.24624477326869965
  - 0.01003333367407322
  - 0.1091424897313118
  - 0.03171949088573456
  - 0.14915098249912262
  - 0.2860617935657501
  - 0.34255093336105347
  - 1.6954752206802368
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
  command: python -m etcc_agent.training.dagger --task transport --scheme nocom --seed 0 --run-dir runs/sweeps/transport_dagger/transport_nocom_s0
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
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
  wall_time_s: 1189.6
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
  run_dir: runs/sweeps/transport_dagger/transport_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9333333333333333
    rollout_reward1: -40.00022140047277
    fit_loss: 0.1820928454399109
    val_success: 0.57
    val_reward1: -53.115848736784294
    val_error: 0.19851186515404082
    val_talk: 0.11519999999999994
    wall_s: 186.8
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.76
    rollout_reward1: -47.156611048034144
    fit_loss: 0.21230968832969666
    val_success: 0.71
    val_reward1: -50.8848922183125
    val_error: 0.17499459555596858
    val_talk: 0.12723333333333328
    wall_s: 457.5
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.74
    rollout_reward1: -48.75025690220643
    fit_loss: 0.16785214841365814
    val_success: 0.63
    val_reward1: -48.51318289389385
    val_error: 0.16405294807286727
    val_talk: 0.1602333333333333
    wall_s: 705.1
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.67
    rollout_reward1: -45.924038955000874
    fit_loss: 0.19032610952854156
    val_success: 0.63
    val_reward1: -50.80025030007925
    val_error: 0.19600233325045519
    val_talk: 0.15349999999999997
    wall_s: 912.7
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.7266666666666667
    rollout_reward1: -47.8913126507665
    fit_loss: 0.219508096575737
    val_success: 0.67
    val_reward1: -48.92231153574686
    val_error: 0.1587997212898904
    val_talk: 0.1306
    wall_s: 1189.6
