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
  - 1.4961379357636417e-10
  - 5.520776613643363e-10
  - 0.582404375076294
  - -8.829867947923731e-10
  - -3.2665465887760092e-09
  - 0.0030988911166787148
  - 0.005559446755796671
  - -0.008026565425097942
  - -0.019098272547125816
  - 0.00722203915938735
  - 0.02210455946624279
  - 0.08710429817438126
  std:
  - 0.010017679072916508
  - 0.010017678141593933
  - 0.620231568813324
  - 0.010017737746238708
  - 0.010017702355980873
  - 0.1441514492034912
  - 0.42503082752227783
  - 0.7062938809394836
  - 1.6467432975769043
  - 2.3027901649475098
  - 1.1137471199035645
  - 1.8656389713287354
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 1 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_full_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: full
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
  wall_time_s: 5956.3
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.9925
    rollout_reward1: -118.14509943729946
    fit_loss: 0.01225304789841175
    val_success: 0.355
    val_reward1: -156.63381147812993
    val_error: 0.7024876407407455
    val_talk: 0.2505100000000002
    wall_s: 496.1
    val_success_n:
      '5': 0.22
      '3': 0.49
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.7025
    rollout_reward1: -139.33717610117841
    fit_loss: 0.011781838722527027
    val_success: 0.945
    val_reward1: -128.6972836647117
    val_error: 0.06165684513408396
    val_talk: 0.20311000000000012
    wall_s: 4144.8
    val_success_n:
      '5': 0.94
      '3': 0.95
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9475
    rollout_reward1: -124.35781898493755
    fit_loss: 0.015685483813285828
    val_success: 0.985
    val_reward1: -122.00449941433122
    val_error: 0.04028246312005822
    val_talk: 0.19009166666666677
    wall_s: 5956.3
    val_success_n:
      '5': 0.98
      '3': 0.99
