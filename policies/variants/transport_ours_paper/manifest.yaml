format: etcc-policy-1
task: transport
scheme: ours
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: world
  layout:
  - e_x
  - e_y
  - e_yaw
  - v_x
  - v_y
  - w
  - x_i
  - y_i
  - yaw_i
  - c_Fx
  - c_Fy
  - c_T
  mean:
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  std:
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
  - 1.0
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
  command: etcc train --task transport --scheme ours --preset paper --run-dir runs/transport_ours_paper
    --set max_minutes=75 --set checkpoint_minutes=4 --set episodes=1000000
  preset: paper
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: world
    episodes: 1000000
    max_minutes: 75.0
    hidden: 64
    layers: 4
    twin_critic: false
    gamma: 0.99
    tau: 0.01
    lr_actor: 0.01
    lr_critic: 0.01
    grad_clip: 0.5
    batch_size: 4096
    buffer_size: 1000000
    learning_starts: 0
    update_every: 100
    updates_per_round: 1
    policy_delay: 1
    target_noise: 0.0
    target_noise_clip: 0.5
    n_envs: 1
    noise: gaussian
    noise_std: 0.1
    noise_std_final: 0.1
    noise_decay_episodes: 1
    ou_theta: 0.15
    random_episodes: 0
    obs_norm: false
    guide: pusher
    guide_fraction: 0.0
    guide_episodes: 0
    guide_noise: 0.05
    guide_all_episodes: 0
    bc_pretrain_steps: 0
    bc_weight: 0.0
    device: auto
    threads: 1
    checkpoint_minutes: 4.0
    checkpoint_replay: true
    progress: true
  episodes: 9482
  env_steps: 1422300
  gradient_updates: 8080
  wall_time_s: 4518.5
  seed: 0
  train_world_seeds:
  - 0
  - 9481
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/transport_ours_paper
