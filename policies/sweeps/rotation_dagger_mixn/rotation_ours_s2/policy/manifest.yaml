format: etcc-policy-1
task: rotation
scheme: ours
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
  - 7.543766999962287e-11
  - 6.621189707622932e-11
  - 0.5845007300376892
  - -4.162691857878542e-10
  - -4.088433203097708e-10
  - 0.0022069846745580435
  - 0.0021065135952085257
  - 0.008608278818428516
  - 0.030887717381119728
  - -0.013879360631108284
  - 0.007433905266225338
  - 0.04062052071094513
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6207961440086365
  - 0.010017686523497105
  - 0.010017681866884232
  - 0.14253519475460052
  - 0.42743533849716187
  - 0.7094327807426453
  - 1.6375545263290405
  - 4.046485900878906
  - 1.5125986337661743
  - 2.9499049186706543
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 2 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_ours_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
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
  episodes: 1200
  env_steps: 240000
  gradient_updates: 48000
  wall_time_s: 1153.9
  seed: 2
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 20000000
  - 20001199
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: a4ce249d800d3098c80a030c3d84692a9320aab2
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.985
    rollout_reward1: -117.95680537520555
    fit_loss: 0.008991711772978306
    val_success: 0.895
    val_reward1: -129.95049926328238
    val_error: 0.11945706942458904
    val_talk: 0.20774833333333345
    wall_s: 353.2
    val_success_n:
      '5': 0.9
      '3': 0.89
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.945
    rollout_reward1: -124.97935272554874
    fit_loss: 0.009360711090266705
    val_success: 0.98
    val_reward1: -121.99573910763118
    val_error: 0.054556890259015875
    val_talk: 0.1930533333333334
    wall_s: 673.6
    val_success_n:
      '5': 0.97
      '3': 0.99
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9775
    rollout_reward1: -118.78465491494956
    fit_loss: 0.010084312409162521
    val_success: 0.975
    val_reward1: -120.51858618097094
    val_error: 0.05500473013493566
    val_talk: 0.18819500000000008
    wall_s: 1153.9
    val_success_n:
      '5': 0.97
      '3': 0.98
