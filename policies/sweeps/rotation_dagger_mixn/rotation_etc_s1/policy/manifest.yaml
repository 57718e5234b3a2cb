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
  - 8.717574578875897e-11
  - 1.7060380885780546e-10
  - 0.6414617896080017
  - -5.32809074638152e-10
  - -9.274095935651872e-10
  - 0.0019629758317023516
  - 0.0072045340202748775
  - -0.020455775782465935
  - -0.03140110895037651
  - 0.00617806613445282
  - -0.0025905657093971968
  - 0.01599801704287529
  std:
  - 0.010017679072916508
  - 0.010017678141593933
  - 0.6377188563346863
  - 0.010017738677561283
  - 0.010017702355980873
  - 0.1389487385749817
  - 0.4295320212841034
  - 0.711094856262207
  - 1.6411998271942139
  - 4.392732620239258
  - 1.5116360187530518
  - 3.2088236808776855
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 1 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_etc_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  wall_time_s: 1399.9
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_etc_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.9275
    rollout_reward1: -128.2236001608993
    fit_loss: 0.012588126584887505
    val_success: 0.8049999999999999
    val_reward1: -143.3700471258588
    val_error: 0.2623768315862187
    val_talk: 0.2806616666666668
    val_success_n:
      '5': 0.85
      '3': 0.76
    wall_s: 462.5
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.8775
    rollout_reward1: -133.5301496359672
    fit_loss: 0.008073223754763603
    val_success: 0.95
    val_reward1: -124.91228965176998
    val_error: 0.09493228059308817
    val_talk: 0.21190166666666677
    val_success_n:
      '5': 0.95
      '3': 0.95
    wall_s: 913.5
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9275
    rollout_reward1: -125.81788606781987
    fit_loss: 0.005670060403645039
    val_success: 0.935
    val_reward1: -124.93551157855035
    val_error: 0.11114167871103153
    val_talk: 0.21663166666666678
    val_success_n:
      '5': 0.92
      '3': 0.95
    wall_s: 1398.8
