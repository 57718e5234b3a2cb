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
  - -8.347688651433316e-10
  - 3.0734634282048034e-10
  - 0.606712818145752
  - 5.04183628180499e-09
  - -1.774874247573166e-09
  - -0.0025076372548937798
  - -0.0025610995944589376
  - -0.004637488629668951
  - -0.03903285041451454
  - 0.0012132910778746009
  - 0.008897584863007069
  - -0.008441504091024399
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6245877742767334
  - 0.010017689317464828
  - 0.010017682798206806
  - 0.13970689475536346
  - 0.43185457587242126
  - 0.7156290411949158
  - 1.642870306968689
  - 4.260047912597656
  - 1.5147708654403687
  - 3.2077579498291016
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 0 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_etc_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  wall_time_s: 909.4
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_etc_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.96
    rollout_reward1: -122.51291125241744
    fit_loss: 0.015480531379580498
    val_success: 0.75
    val_reward1: -139.5340835595473
    val_error: 0.3178484441526543
    val_talk: 0.24592166666666682
    val_success_n:
      '5': 0.83
      '3': 0.67
    wall_s: 274.4
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.875
    rollout_reward1: -133.31598574522005
    fit_loss: 0.011956192553043365
    val_success: 0.95
    val_reward1: -124.01836032449575
    val_error: 0.09424035519029286
    val_talk: 0.20968333333333344
    val_success_n:
      '5': 0.92
      '3': 0.98
    wall_s: 532.6
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9175
    rollout_reward1: -127.37279706633868
    fit_loss: 0.012018555775284767
    val_success: 0.975
    val_reward1: -119.27398965500163
    val_error: 0.055704692937186856
    val_talk: 0.18705500000000008
    val_success_n:
      '5': 0.97
      '3': 0.98
    wall_s: 908.5
