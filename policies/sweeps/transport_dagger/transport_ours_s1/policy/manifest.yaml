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
  - -0.017650628462433815
  - 0.0016068863915279508
  - 0.0
  - 0.038184598088264465
  - 5.463912384584546e-05
  - -0.002166912890970707
  - 0.19974949955940247
  - -0.00224492815323174
  - 0.01729334518313408
  - 1.3733296394348145
  - -0.0068449839018285275
  - -0.012884961441159248
  std:
  - 0.31787601113319397
  - 0.24740858376026154
  - 0.01003333367407322
  - 0.10892175883054733
  - 0.031153621152043343
  - 0.14827018976211548
  - 0.28037795424461365
  - 0.3403443694114685
  - 1.7050795555114746
  - 3.3803768157958984
  - 0.9079192280769348
  - 0.5124293565750122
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
  command: python -m etcc_agent.training.dagger --task transport --scheme ours --seed 1 --run-dir runs/sweeps/transport_dagger/transport_ours_s1
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 2
    randomization: false
    seed: 1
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
  wall_time_s: 1211.0
  seed: 1
  train_world_seeds:
  - 10000000
  - 10001499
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
  run_dir: runs/sweeps/transport_dagger/transport_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -40.68702637081373
    fit_loss: 0.18729206919670105
    val_success: 0.63
    val_reward1: -53.67092276040037
    val_error: 0.21642775222485208
    val_talk: 0.09699999999999996
    wall_s: 187.9
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7733333333333333
    rollout_reward1: -45.69112548689617
    fit_loss: 0.20075196027755737
    val_success: 0.64
    val_reward1: -50.65248021821474
    val_error: 0.172150929335616
    val_talk: 0.12953333333333325
    wall_s: 459.5
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7033333333333334
    rollout_reward1: -51.656716800607114
    fit_loss: 0.1902909129858017
    val_success: 0.63
    val_reward1: -52.31767143811975
    val_error: 0.19588518308833192
    val_talk: 0.12799999999999995
    wall_s: 716.4
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.6766666666666666
    rollout_reward1: -51.08976668280185
    fit_loss: 0.21469421684741974
    val_success: 0.71
    val_reward1: -50.539013585696694
    val_error: 0.15696589800842
    val_talk: 0.11673333333333327
    wall_s: 943.4
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.6766666666666666
    rollout_reward1: -54.203526446591965
    fit_loss: 0.22724434733390808
    val_success: 0.67
    val_reward1: -51.363365190378516
    val_error: 0.19543065116375127
    val_talk: 0.13209999999999997
    wall_s: 1211.0
