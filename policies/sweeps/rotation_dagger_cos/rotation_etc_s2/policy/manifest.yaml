format: etcc-policy-1
task: rotation
scheme: etc
n_agents_trained: 5
K_trained: 2
task_file: rotation.yaml
observation:
  name: ego_abs
  layout:
  - e_fwd
  - e_left
  - abs_e_yaw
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
  - -2.7577615191454186e-10
  - -7.140436159014385e-11
  - 0.5967568755149841
  - 1.7927739293099876e-09
  - 4.596822644753473e-10
  - -0.00388621655292809
  - 0.001845548627898097
  - -0.009207677096128464
  - 0.034481219947338104
  - 0.011358988471329212
  - -0.0014806021936237812
  - -0.046506162732839584
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6302926540374756
  - 0.010022367350757122
  - 0.010022363625466824
  - 0.13792875409126282
  - 0.44295039772987366
  - 0.6972331404685974
  - 1.6400821208953857
  - 4.291804313659668
  - 1.5306326150894165
  - 3.105900526046753
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.2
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 2 --run-dir runs/sweeps/rotation_dagger_cos/rotation_etc_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
    n_agents: 5
    randomization: false
    seed: 2
    obs_layout: ego_abs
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
  episodes: 600
  env_steps: 120000
  gradient_updates: 48000
  wall_time_s: 1100.0
  seed: 2
  train_world_seeds:
  - 20000000
  - 20000599
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: e4fb1c1338b12a7af3082f4c51c8fcf3f74853da
  selected_iteration: 2
  select: last
  randomization:
    mass_scale:
    - 0.7
    - 1.3
    moment_scale:
    - 0.7
    - 1.3
    ground_friction_scale:
    - 0.6
    - 1.3
    contact_friction_scale:
    - 0.7
    - 1.3
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_etc_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.91
    rollout_reward1: -118.08828577349239
    fit_loss: 0.006048619747161865
    val_success: 0.87
    val_reward1: -121.11534259666374
    val_error: 0.1487618824601821
    val_talk: 0.18671000000000007
    wall_s: 383.2
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.875
    rollout_reward1: -120.90559344757978
    fit_loss: 0.007345185149461031
    val_success: 0.95
    val_reward1: -113.13362560667136
    val_error: 0.09072008421471764
    val_talk: 0.1654700000000001
    wall_s: 740.4
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.92
    rollout_reward1: -118.23327802771495
    fit_loss: 0.011686287820339203
    val_success: 0.97
    val_reward1: -109.86611357098205
    val_error: 0.066754313340282
    val_talk: 0.14780000000000004
    wall_s: 1100.0
