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
  - 0.011780028231441975
  - 0.0014408972347155213
  - 0.011616881005465984
  - 0.03834618255496025
  - 0.00017470939201302826
  - -0.0007775654084980488
  - 0.20016007125377655
  - -0.013229026459157467
  - 0.0679616928100586
  - 1.369195818901062
  - 0.028623707592487335
  - -0.0026226802729070187
  std:
  - 0.3143324851989746
  - 0.23911049962043762
  - 0.7387657761573792
  - 0.10842642933130264
  - 0.031546082347631454
  - 0.1483229249715805
  - 0.28254809975624084
  - 0.33744409680366516
  - 0.6912831664085388
  - 3.253161907196045
  - 0.8743241429328918
  - 0.5069449543952942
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
  command: etcc train --task transport --scheme ours --seed 2 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_rand/transport_ours_s2
    --set randomization=true --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s2/policy
    --set obs_layout=ego_trig --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5
    --set bc_weight=2.5 --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0
    --set n_envs=32 --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384
    --set lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=55 && etcc train
    --resume runs/sweeps/transport_ft_rand/transport_ours_s2 --set randomization=true --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s2/policy
    --set obs_layout=ego_trig --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5
    --set bc_weight=2.5 --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0
    --set n_envs=32 --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384
    --set lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=55
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: true
    seed: 2
    obs_layout: ego_trig
    episodes: 2720
    max_minutes: 55.0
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
    teacher_set: ''
    init_actor: policies/sweeps/transport_dagger_rev0/transport_ours_s2/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1738.6
  seed: 2
  train_world_seeds:
  - 20000000
  - 20002719
  git_commit: bb5271156f8366ab95e2848e94f52a46abe33e86
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_rand/transport_ours_s2
