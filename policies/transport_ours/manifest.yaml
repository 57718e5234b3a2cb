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
  - 0.00603210274130106
  - -0.003298524534329772
  - 0.0
  - -0.0008093916694633663
  - 0.000194851090782322
  - 0.00030310609145089984
  - -0.007023707963526249
  - 0.005121886730194092
  - 0.010884818620979786
  - -0.09831128269433975
  - 0.029485661536455154
  - 0.005561108235269785
  std:
  - 0.3895311653614044
  - 0.3862750828266144
  - 0.010006160475313663
  - 0.058068811893463135
  - 0.022945666685700417
  - 0.21627260744571686
  - 0.30956190824508667
  - 0.45163416862487793
  - 1.8198118209838867
  - 3.317739963531494
  - 1.4348245859146118
  - 0.8116714954376221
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
  command: etcc train --task transport --scheme ours --preset fast_guided_ego --set guide=scripted --set
    guide_episodes=1000000 --run-dir runs/transport_ours_ego_bc --set max_minutes=70 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego
    episodes: 1000000
    max_minutes: 70.0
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
    guide_episodes: 1000000
    guide_noise: 0.05
    guide_all_episodes: 128
    bc_pretrain_steps: 5000
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 4.0
    checkpoint_replay: true
    progress: true
  episodes: 8784
  env_steps: 1317600
  gradient_updates: 82038
  wall_time_s: 4203.0
  seed: 0
  train_world_seeds:
  - 0
  - 8783
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/transport_ours_ego_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.403081
  C: 535.212
  success: 0.109
  P: 7.744037
