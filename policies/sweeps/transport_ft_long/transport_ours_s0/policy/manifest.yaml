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
  - 0.012315639294683933
  - -0.0020256631541997194
  - 0.010616528801620007
  - 0.039442162960767746
  - 0.00017252957331947982
  - -0.002334587275981903
  - 0.19915591180324554
  - 0.004748976323753595
  - 0.07355882227420807
  - 1.4086401462554932
  - 0.004774017725139856
  - -0.01680636778473854
  std:
  - 0.3200017511844635
  - 0.24924223124980927
  - 0.7396677136421204
  - 0.10925249755382538
  - 0.03302257880568504
  - 0.14773786067962646
  - 0.28595417737960815
  - 0.33932337164878845
  - 0.6897510290145874
  - 3.3418569564819336
  - 0.8971940875053406
  - 0.5088051557540894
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
  command: etcc train --task transport --scheme ours --preset fast_guided_ego --seed 0 --run-dir runs/exp/ft_ours_s0
    --set obs_layout=ego_trig --set hidden=256 --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s0/policy
    --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set guide_episodes=10000000
    --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32 --set batch_size=2048 --set
    update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set lr_actor=1e-4 --set critic_warmup=2000
    --set bc_weight=2.5 --set episodes=2720 --set max_minutes=40 && etcc train --resume runs/sweeps/transport_ft_long/transport_ours_s0
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_ours_s0/policy --set obs_layout=ego_trig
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
    seed: 0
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
    init_actor: policies/sweeps/transport_dagger_rev0/transport_ours_s0/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 5440
  env_steps: 816000
  gradient_updates: 12496
  wall_time_s: 4558.4
  seed: 0
  train_world_seeds:
  - 0
  - 5439
  git_commit: 2e0401e0c60d3b90f9488d2878c4bc94782032f4
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_long/transport_ours_s0
