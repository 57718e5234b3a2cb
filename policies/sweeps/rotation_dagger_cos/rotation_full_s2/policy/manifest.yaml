format: etcc-policy-1
task: rotation
scheme: full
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
  - 1.01892071169285e-10
  - -1.393552773176765e-10
  - 0.5418455004692078
  - -6.496491122831571e-10
  - 7.713996663660794e-10
  - 0.0006698737270198762
  - 0.005396207794547081
  - -0.012147379107773304
  - 0.018030257895588875
  - -0.006907941773533821
  - -0.011156936176121235
  - 0.0019634945783764124
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6114183664321899
  - 0.010022363625466824
  - 0.010022361762821674
  - 0.14318068325519562
  - 0.43988895416259766
  - 0.6930180788040161
  - 1.6436975002288818
  - 2.1696839332580566
  - 1.0086236000061035
  - 1.452422022819519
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 2 --run-dir runs/sweeps/rotation_dagger_cos/rotation_full_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: full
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
  wall_time_s: 1543.8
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.98
    rollout_reward1: -107.01004365519996
    fit_loss: 0.007314465474337339
    val_success: 0.37
    val_reward1: -146.41061309037698
    val_error: 0.6461590277103668
    val_talk: 0.2087400000000001
    wall_s: 365.0
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.73
    rollout_reward1: -121.73227924629923
    fit_loss: 0.008425458334386349
    val_success: 0.93
    val_reward1: -116.4012179419473
    val_error: 0.0808771010267079
    val_talk: 0.15837000000000007
    wall_s: 1171.2
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.955
    rollout_reward1: -113.53351403918595
    fit_loss: 0.015582716092467308
    val_success: 0.98
    val_reward1: -113.24143241500742
    val_error: 0.04848031741643795
    val_talk: 0.16083000000000006
    wall_s: 1543.8
