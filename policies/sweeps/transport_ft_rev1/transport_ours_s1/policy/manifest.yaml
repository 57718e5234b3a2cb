format: etcc-policy-1
task: transport
scheme: ours
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig
  layout:
  - e_fwd
  - e_left
  - sin_yaw_rel
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - cos_yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - 0.009763025678694248
  - 0.002292612800374627
  - 0.0076341815292835236
  - 0.03864729031920433
  - 0.00034808434429578483
  - 0.00020751557894982398
  - 0.1972314715385437
  - 0.004695030860602856
  - 0.04567640647292137
  - 1.4016741514205933
  - 0.00026868045097216964
  - -0.0053984252735972404
  std:
  - 0.31942903995513916
  - 0.2526432275772095
  - 0.7430413365364075
  - 0.10788649320602417
  - 0.03196393698453903
  - 0.1425991952419281
  - 0.27819618582725525
  - 0.33700674772262573
  - 0.688605785369873
  - 3.290381669998169
  - 0.903188169002533
  - 0.49357062578201294
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.4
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
  command: etcc train --task transport --scheme ours --seed 1 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_rev1/transport_ours_s1
    --set init_actor=policies/sweeps/transport_dagger_rev1/transport_ours_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5' && etcc train --task transport --scheme ours --seed 1 --preset
    fast_guided_ego --run-dir runs/sweeps/transport_ft_rev1/transport_ours_s1 --set init_actor=policies/sweeps/transport_dagger_rev1/transport_ours_s1/policy
    --set obs_layout=ego_trig --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5
    --set bc_weight=2.5 --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0
    --set n_envs=32 --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384
    --set lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5' && etcc train --resume runs/sweeps/transport_ft_rev1/transport_ours_s1
    --set init_actor=policies/sweeps/transport_dagger_rev1/transport_ours_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5' && etcc train --resume runs/sweeps/transport_ft_rev1/transport_ours_s1
    --set init_actor=policies/sweeps/transport_dagger_rev1/transport_ours_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 1
    obs_layout: ego_trig
    episodes: 2720
    max_minutes: 40.0
    hidden: 256
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.0001
    lr_critic: 0.001
    grad_clip: 1.0
    adam: fused
    batch_size: 2048
    buffer_size: 300000
    learning_starts: 16384
    update_every: 4
    updates_per_round: 2
    policy_delay: 2
    critic_warmup: 2000
    target_noise: 0.2
    target_noise_clip: 0.5
    n_envs: 32
    noise: ou
    noise_std: 0.05
    noise_std_final: 0.02
    noise_decay_episodes: 3000
    ou_theta: 0.05
    random_episodes: 0
    obs_norm: true
    guide: teacher
    guide_fraction: 0.25
    guide_episodes: 10000000
    guide_noise: 0.05
    guide_all_episodes: 64
    bc_pretrain_steps: 0
    bc_target: teacher
    bc_alpha_weight: 0.5
    teacher_set: follow_partner_edge=true stuck_speed=0.1 steer_vel_gain=-0.5
    init_actor: policies/sweeps/transport_dagger_rev1/transport_ours_s1/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 2024.7
  seed: 1
  train_world_seeds:
  - 10000000
  - 10002719
  git_commit: 662905cc2fddae083ea9b8fd7d10087c9c526b98
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_rev1/transport_ours_s1
