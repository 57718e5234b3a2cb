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
  - 6.611207137297015e-10
  - 1.3951360067210317e-09
  - 0.587006151676178
  - -4.091926353311237e-09
  - -8.68965521760856e-09
  - -0.0017479179659858346
  - -0.020077519118785858
  - -0.024522285908460617
  - 0.05984671041369438
  - -0.06274528056383133
  - -0.006792448926717043
  - -0.00740286847576499
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6253622174263
  - 0.010022452101111412
  - 0.01002239715307951
  - 0.13782677054405212
  - 0.44354134798049927
  - 0.7017061710357666
  - 1.6579599380493164
  - 4.704157829284668
  - 1.6900367736816406
  - 3.6622748374938965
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme nocom --seed 0 --run-dir runs/sweeps/rotation_dagger/rotation_nocom_s0
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 338.1
  seed: 0
  train_world_seeds:
  - 0
  - 799
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: 6b0a42eecad90d9ca973481b72e63e52bf591e0c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.925
    fit_loss: 0.04177272692322731
    val_success: 0.53
    wall_s: 100.8
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.76
    fit_loss: 0.04494033753871918
    val_success: 0.66
    wall_s: 174.0
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.72
    fit_loss: 0.02547331526875496
    val_success: 0.86
    wall_s: 254.3
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.88
    fit_loss: 0.016459770500659943
    val_success: 0.92
    wall_s: 338.1
