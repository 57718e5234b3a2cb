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
  - -2.7061370921899197e-09
  - -1.806120031311309e-09
  - 0.5417744517326355
  - 1.6090570653659597e-08
  - 1.0876943790094629e-08
  - -0.002948356792330742
  - -0.014461491256952286
  - -0.012176617980003357
  - 0.09805534780025482
  - -0.10933735221624374
  - -0.02224525436758995
  - -0.04670706391334534
  std:
  - 0.010022363625466824
  - 0.010022361762821674
  - 0.6088123917579651
  - 0.010022472590208054
  - 0.010022416710853577
  - 0.1435563564300537
  - 0.43722471594810486
  - 0.6945047378540039
  - 1.653016448020935
  - 3.8818933963775635
  - 1.4928162097930908
  - 2.8189926147460938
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme ours --seed 0 --run-dir runs/sweeps/rotation_dagger/rotation_ours_s0
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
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
  wall_time_s: 372.3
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
  git_commit: 82fc7ab3893b480671f4ed4cd41a2c81323839c6
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.99
    fit_loss: 0.034259214997291565
    val_success: 0.68
    wall_s: 98.5
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.83
    fit_loss: 0.05929189920425415
    val_success: 0.69
    wall_s: 180.5
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.745
    fit_loss: 0.0328703299164772
    val_success: 0.96
    wall_s: 253.8
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.92
    fit_loss: 0.0354391485452652
    val_success: 0.94
    wall_s: 372.3
