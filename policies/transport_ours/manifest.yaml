format: etcc-policy-1
task: transport
scheme: ours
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
  - -0.017650628462433815
  - 0.0016068863915279508
  - -0.0035721471067517996
  - 0.038184598088264465
  - 5.463912384584546e-05
  - -0.002166912890970707
  - 0.19974949955940247
  - -0.00224492815323174
  - 0.07621841877698898
  - 1.3733296394348145
  - -0.0068449839018285275
  - -0.012884961441159248
  std:
  - 0.31787601113319397
  - 0.24740858376026154
  - 0.7457929253578186
  - 0.10892175883054733
  - 0.031153621152043343
  - 0.14827018976211548
  - 0.28037795424461365
  - 0.3403443694114685
  - 0.6828942894935608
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 1 --run-dir runs/sweeps/transport_dagger_trig/transport_ours_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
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
  wall_time_s: 1092.5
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -40.68702637081373
    fit_loss: 0.036364711821079254
    val_success: 0.81
    val_reward1: -45.25224062997901
    val_error: 0.10846796579018113
    val_talk: 0.12746666666666662
    wall_s: 370.7
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.83
    rollout_reward1: -43.43436537610308
    fit_loss: 0.07530324906110764
    val_success: 0.73
    val_reward1: -47.850595292633116
    val_error: 0.13695555308462948
    val_talk: 0.15123333333333325
    wall_s: 749.9
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7966666666666666
    rollout_reward1: -46.93408590594788
    fit_loss: 0.05368079990148544
    val_success: 0.74
    val_reward1: -47.83144907499211
    val_error: 0.13729541090259775
    val_talk: 0.14503333333333324
    wall_s: 1092.5
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_dagger_trig --ship-median
    --seed-trials 500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 00:06:30'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.137241
  C: 136.32
  success: 0.745
  P: 8.194631
  std:
    E: 0.232848
    C: 92.411717
    P: 3.490209
