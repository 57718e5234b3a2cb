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
  - -2.4758428640581087e-09
  - 1.470052135577049e-10
  - 0.5401057004928589
  - 1.5042290968381167e-08
  - -1.0116040227714507e-09
  - -0.010821825824677944
  - 0.003809399902820587
  - -0.006457393988966942
  - 0.06383030116558075
  - -0.02016809582710266
  - -0.01616225577890873
  - -0.11593218892812729
  std:
  - 0.010022363625466824
  - 0.010022361762821674
  - 0.610630989074707
  - 0.010022464208304882
  - 0.010022388771176338
  - 0.14272983372211456
  - 0.43506649136543274
  - 0.6935076117515564
  - 1.633472204208374
  - 2.1295177936553955
  - 1.029855728149414
  - 1.4363456964492798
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme full --seed 1 --run-dir runs/sweeps/rotation_dagger/rotation_full_s1
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 259.8
  seed: 1
  train_world_seeds:
  - 10000000
  - 10000799
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: c3795fa108f1ce9e43e14aaa8aab91bc6c12b1e6
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.985
    fit_loss: 0.026339834555983543
    val_success: 0.36
    wall_s: 94.0
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.68
    fit_loss: 0.05521504953503609
    val_success: 0.62
    wall_s: 148.9
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.73
    fit_loss: 0.04776512458920479
    val_success: 0.96
    wall_s: 204.6
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.935
    fit_loss: 0.0386892631649971
    val_success: 0.99
    wall_s: 259.8
