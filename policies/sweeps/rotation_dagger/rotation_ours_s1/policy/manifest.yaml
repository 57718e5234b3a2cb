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
  - -1.5339514103374086e-09
  - 5.90392068566814e-10
  - 0.5394101142883301
  - 9.20999276843304e-09
  - -3.7149494591659504e-09
  - -0.012371166609227657
  - 0.0014351299032568932
  - -0.0006872723461128771
  - 0.05479070544242859
  - -0.043466415256261826
  - 0.012193243019282818
  - -0.13501523435115814
  std:
  - 0.010022362694144249
  - 0.0100223608314991
  - 0.6104341149330139
  - 0.01002243161201477
  - 0.010022377595305443
  - 0.14255376160144806
  - 0.43601664900779724
  - 0.6932348012924194
  - 1.6337121725082397
  - 3.8118536472320557
  - 1.5026068687438965
  - 2.7532362937927246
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme ours --seed 1 --run-dir runs/sweeps/rotation_dagger/rotation_ours_s1
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 551.6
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
  run_dir: runs/sweeps/rotation_dagger/rotation_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.985
    fit_loss: 0.02571525238454342
    val_success: 0.51
    wall_s: 139.3
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.74
    fit_loss: 0.04346875473856926
    val_success: 0.94
    wall_s: 285.0
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.885
    fit_loss: 0.04581393674015999
    val_success: 0.92
    wall_s: 424.5
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.935
    fit_loss: 0.03387103229761124
    val_success: 0.97
    wall_s: 551.6
