format: etcc-policy-1
task: rotation
scheme: nocom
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
  - -1.0619340962136903e-09
  - 1.2512273439568844e-09
  - 0.6786825656890869
  - 6.836094801343506e-09
  - -7.579547656177965e-09
  - -0.0022557470947504044
  - -0.005354349501430988
  - -0.003295533824712038
  - -0.03864454850554466
  - 0.08437088876962662
  - 0.012804345227777958
  - -0.018535735085606575
  std:
  - 0.010017679072916508
  - 0.010017679072916508
  - 0.6430111527442932
  - 0.010017745196819305
  - 0.01001772005110979
  - 0.13058647513389587
  - 0.4294041395187378
  - 0.7250198721885681
  - 1.6382735967636108
  - 5.236879348754883
  - 1.5426397323608398
  - 4.260079383850098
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 0 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_nocom_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: nocom
    n_agents: 5
    randomization: false
    seed: 0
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
  wall_time_s: 1037.7
  seed: 0
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 0
  - 1199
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.805
    rollout_reward1: -139.75466047971423
    fit_loss: 0.006721062120050192
    val_success: 0.795
    val_reward1: -139.63915877975194
    val_error: 0.28603499481252886
    val_talk: 0.2818400000000002
    wall_s: 321.1
    val_success_n:
      '5': 0.93
      '3': 0.66
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.775
    rollout_reward1: -144.46630854165204
    fit_loss: 0.009470837190747261
    val_success: 0.83
    val_reward1: -137.44391744346996
    val_error: 0.26205929669265265
    val_talk: 0.2800133333333335
    wall_s: 710.7
    val_success_n:
      '5': 0.94
      '3': 0.72
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.795
    rollout_reward1: -140.88221174170144
    fit_loss: 0.0056595164351165295
    val_success: 0.815
    val_reward1: -139.4016605871335
    val_error: 0.28506786894884384
    val_talk: 0.2906150000000001
    wall_s: 1037.7
    val_success_n:
      '5': 0.94
      '3': 0.69
