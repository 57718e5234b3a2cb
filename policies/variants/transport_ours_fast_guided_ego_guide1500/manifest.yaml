format: etcc-policy-1
task: transport
scheme: ours
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego
  layout:
  - e_fwd
  - e_left
  - e_yaw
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
  - 0.01975282095372677
  - 0.011301135644316673
  - 0.0
  - -0.00036320442450232804
  - 0.00016038972535170615
  - -0.0027445009909570217
  - 0.038386113941669464
  - -0.0022892497945576906
  - -0.015648968517780304
  - 0.026716217398643494
  - 0.025082992389798164
  - -0.006919789593666792
  std:
  - 0.3969112038612366
  - 0.3950706422328949
  - 0.010008866898715496
  - 0.04990683123469353
  - 0.022321173921227455
  - 0.20222394168376923
  - 0.45329001545906067
  - 0.5207729935646057
  - 1.8636133670806885
  - 3.586199998855591
  - 1.416483759880066
  - 0.9018339514732361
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
  - 64
  - 64
  - 64
  - 64
  activation: relu
  output_activation: tanh
  inputs: 12
  outputs: 3
training:
  command: etcc train --task transport --scheme ours --preset fast_guided_ego --set guide=scripted --run-dir
    runs/transport_ours_ego --set max_minutes=90 --set checkpoint_minutes=4 --set episodes=1000000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego
    episodes: 1000000
    max_minutes: 90.0
    hidden: 64
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.001
    lr_critic: 0.001
    grad_clip: 1.0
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
    guide: scripted
    guide_fraction: 0.25
    guide_episodes: 1500
    guide_noise: 0.05
    guide_all_episodes: 128
    bc_pretrain_steps: 5000
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 4.0
    checkpoint_replay: true
    progress: true
  episodes: 4240
  env_steps: 636000
  gradient_updates: 39438
  wall_time_s: 974.8
  seed: 0
  train_world_seeds:
  - 0
  - 4239
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/transport_ours_ego
  exported_from: checkpoint.pt
