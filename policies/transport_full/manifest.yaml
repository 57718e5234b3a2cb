format: etcc-policy-1
task: transport
scheme: full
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
  - 0.000513630744535476
  - -0.0003730311000254005
  - 0.0
  - 0.00014067553274799138
  - 0.0001991541066672653
  - 0.00035229005152359605
  - 0.009381817653775215
  - 0.011087312363088131
  - 0.035687122493982315
  - -0.014942048117518425
  - 0.003624769626185298
  - 0.012463724240660667
  std:
  - 0.39097240567207336
  - 0.38328567147254944
  - 0.010014506056904793
  - 0.05768377706408501
  - 0.023623863235116005
  - 0.22520266473293304
  - 0.3226800560951233
  - 0.4396670460700989
  - 1.816504955291748
  - 2.7100906372070312
  - 1.4549150466918945
  - 0.6071688532829285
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
  command: etcc train --task transport --scheme full --preset fast_guided_ego --set guide=scripted --set
    guide_episodes=1000000 --run-dir runs/transport_full_ego_bc --set max_minutes=70 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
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
  episodes: 1584
  env_steps: 237600
  gradient_updates: 14538
  wall_time_s: 733.9
  seed: 0
  train_world_seeds:
  - 0
  - 1583
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/transport_full_ego_bc
  exported_from: checkpoint.pt
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.47381
  C: 600.0
  success: 0.057
  P: 6.508772
