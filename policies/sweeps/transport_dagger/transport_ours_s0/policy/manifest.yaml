format: etcc-policy-1
task: transport
scheme: ours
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
  - -0.012310726568102837
  - 0.0004474114393815398
  - 0.0
  - 0.038445811718702316
  - -0.00014691863907501101
  - 0.0007348175277002156
  - 0.19819767773151398
  - 0.0052039120346307755
  - 0.039563458412885666
  - 1.3609132766723633
  - -0.005090600810945034
  - -0.0065580555237829685
  std:
  - 0.32263126969337463
  - 0.2465539276599884
  - 0.01003333367407322
  - 0.10920152813196182
  - 0.031505536288022995
  - 0.14820575714111328
  - 0.28552600741386414
  - 0.34221118688583374
  - 1.695534348487854
  - 3.421314001083374
  - 0.8510366082191467
  - 0.5196995735168457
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
  command: python -m etcc_agent.training.dagger --task transport --scheme ours --seed 0 --run-dir runs/sweeps/transport_dagger/transport_ours_s0
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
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
  wall_time_s: 1227.5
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
  run_dir: runs/sweeps/transport_dagger/transport_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -40.02324980449384
    fit_loss: 0.1710313856601715
    val_success: 0.55
    val_reward1: -55.94489541487772
    val_error: 0.2290982421007057
    val_talk: 0.1295333333333333
    wall_s: 233.0
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7733333333333333
    rollout_reward1: -47.03231467456777
    fit_loss: 0.22092106938362122
    val_success: 0.59
    val_reward1: -52.32708833330779
    val_error: 0.19009219314610007
    val_talk: 0.12076666666666663
    wall_s: 474.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.6733333333333333
    rollout_reward1: -48.61272349259988
    fit_loss: 0.23194393515586853
    val_success: 0.66
    val_reward1: -47.58781282882375
    val_error: 0.14140997584117407
    val_talk: 0.1316666666666666
    wall_s: 761.8
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.7566666666666667
    rollout_reward1: -45.244217048792486
    fit_loss: 0.18193089962005615
    val_success: 0.68
    val_reward1: -49.543914934300304
    val_error: 0.15386142203089306
    val_talk: 0.11966666666666662
    wall_s: 1026.2
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.7466666666666667
    rollout_reward1: -46.83348508492347
    fit_loss: 0.1796824187040329
    val_success: 0.76
    val_reward1: -48.952087613510386
    val_error: 0.1452694911505014
    val_talk: 0.12383333333333324
    wall_s: 1227.5
