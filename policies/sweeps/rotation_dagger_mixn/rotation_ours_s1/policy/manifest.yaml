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
  - -1.3999824910460035e-10
  - 3.6781100387628385e-10
  - 0.5816463232040405
  - 8.251742622533698e-10
  - -2.132658050157943e-09
  - 0.0032241030130535364
  - 0.006113984622061253
  - -0.010919924825429916
  - -0.02354729361832142
  - -0.025456737726926804
  - 0.002180319745093584
  - 0.08149618655443192
  std:
  - 0.010017679072916508
  - 0.010017678141593933
  - 0.6198682188987732
  - 0.01001773588359356
  - 0.010017700493335724
  - 0.14418308436870575
  - 0.4269849956035614
  - 0.7052951455116272
  - 1.6471716165542603
  - 3.91813588142395
  - 1.5068466663360596
  - 2.9282290935516357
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 1 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_ours_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
    n_agents: 5
    randomization: false
    seed: 1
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
  wall_time_s: 1287.7
  seed: 1
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 10000000
  - 10001199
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.9925
    rollout_reward1: -117.88138090286398
    fit_loss: 0.013623422011733055
    val_success: 0.9099999999999999
    val_reward1: -130.95507457033312
    val_error: 0.10440802103109745
    val_talk: 0.21411166666666678
    wall_s: 363.2
    val_success_n:
      '5': 0.94
      '3': 0.88
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.92
    rollout_reward1: -127.72434401474153
    fit_loss: 0.00936797447502613
    val_success: 0.995
    val_reward1: -118.351985676558
    val_error: 0.032155704972239976
    val_talk: 0.17947666666666673
    wall_s: 774.6
    val_success_n:
      '5': 1.0
      '3': 0.99
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9825
    rollout_reward1: -119.10819826943575
    fit_loss: 0.00871366634964943
    val_success: 0.995
    val_reward1: -117.85868497374844
    val_error: 0.0358569102148991
    val_talk: 0.17871500000000007
    wall_s: 1287.7
    val_success_n:
      '5': 0.99
      '3': 1.0
