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
  - 3.2962585438944814e-10
  - -1.3397742637533128e-10
  - 0.5810022354125977
  - -2.0011063917024785e-09
  - 8.472754720045828e-10
  - 0.003036150708794594
  - 0.0029547451995313168
  - 0.0039124032482504845
  - 0.020597439259290695
  - 0.004243258386850357
  - 0.013433689251542091
  - 0.04685116186738014
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6197956204414368
  - 0.010017684660851955
  - 0.010017680935561657
  - 0.14256004989147186
  - 0.42691847681999207
  - 0.7096840143203735
  - 1.6391524076461792
  - 2.411052703857422
  - 1.1140185594558716
  - 1.8572375774383545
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 2 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_full_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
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
  episodes: 1200
  env_steps: 240000
  gradient_updates: 48000
  wall_time_s: 911.8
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
  git_commit: c07e6dbe9a472217fa7f69627f0aa84af8fcc1cf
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.985
    rollout_reward1: -117.4429399600362
    fit_loss: 0.015026544220745564
    val_success: 0.24
    val_reward1: -165.27757299584357
    val_error: 0.8263012004437
    val_talk: 0.2625583333333335
    val_success_n:
      '5': 0.17
      '3': 0.31
    wall_s: 274.1
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.6375
    rollout_reward1: -139.6209310024267
    fit_loss: 0.013137824833393097
    val_success: 0.96
    val_reward1: -125.29043857412681
    val_error: 0.05364367202430691
    val_talk: 0.19991166666666677
    val_success_n:
      '5': 0.99
      '3': 0.93
    wall_s: 529.4
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.96
    rollout_reward1: -123.34581090765369
    fit_loss: 0.017272917553782463
    val_success: 0.965
    val_reward1: -123.05545574315644
    val_error: 0.06777539211764712
    val_talk: 0.19961833333333343
    val_success_n:
      '5': 0.96
      '3': 0.97
    wall_s: 910.6
