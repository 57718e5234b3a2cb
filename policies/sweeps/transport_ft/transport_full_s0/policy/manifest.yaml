format: etcc-policy-1
task: transport
scheme: full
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
  - 0.005940292961895466
  - -0.001340925577096641
  - 0.01455901749432087
  - 0.03806660696864128
  - 0.00021179553004913032
  - -0.002182066673412919
  - 0.1911383867263794
  - 0.005319647490978241
  - 0.0741264596581459
  - 1.21915864944458
  - 0.009116752073168755
  - -0.02450338378548622
  std:
  - 0.32569220662117004
  - 0.25572124123573303
  - 0.7357044816017151
  - 0.10649284720420837
  - 0.033655378967523575
  - 0.1366156041622162
  - 0.2822359800338745
  - 0.3441554307937622
  - 0.6938467025756836
  - 2.3272969722747803
  - 1.344925880432129
  - 0.3686440885066986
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
  command: etcc train --task transport --scheme full --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft/transport_full_s0
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_full_s0/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 0
    randomization: false
    seed: 0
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
    init_actor: policies/sweeps/transport_dagger_rev0/transport_full_s0/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1785.0
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: bd646a332c7a4f61a48aa1217e586abe522b6148
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft/transport_full_s0
