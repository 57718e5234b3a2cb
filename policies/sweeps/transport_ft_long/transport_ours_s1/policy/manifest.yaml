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
  - 0.011784948408603668
  - 0.0020626599434763193
  - -0.005056213587522507
  - 0.03913380950689316
  - 0.0001436927414033562
  - 0.0006467782659456134
  - 0.20215585827827454
  - -0.00354407774284482
  - 0.06935736536979675
  - 1.412298321723938
  - 0.0024205688387155533
  - -0.005335456691682339
  std:
  - 0.3178181052207947
  - 0.2519772946834564
  - 0.7412769198417664
  - 0.10891828685998917
  - 0.03235539421439171
  - 0.1422388106584549
  - 0.28114327788352966
  - 0.3366077244281769
  - 0.6885263323783875
  - 3.306339979171753
  - 0.8969545960426331
  - 0.5025588274002075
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
  command: etcc train --task transport --scheme ours --preset fast_guided_ego --seed 1 --run-dir runs/exp/ft_ours_s1
    --set obs_layout=ego_trig --set hidden=256 --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s1/policy
    --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set guide_episodes=10000000
    --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32 --set batch_size=2048 --set
    update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set lr_actor=1e-4 --set critic_warmup=2000
    --set bc_weight=2.5 --set episodes=2720 --set max_minutes=40 && etcc train --resume runs/sweeps/transport_ft_long/transport_ours_s1
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=5440 --set max_minutes=100
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 1
    obs_layout: ego_trig
    episodes: 5440
    max_minutes: 100.0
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
    init_actor: policies/sweeps/transport_dagger_rev0/transport_ours_s1/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 5440
  env_steps: 816000
  gradient_updates: 12496
  wall_time_s: 4574.4
  seed: 1
  train_world_seeds:
  - 10000000
  - 10005439
  git_commit: 2e0401e0c60d3b90f9488d2878c4bc94782032f4
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_long/transport_ours_s1
