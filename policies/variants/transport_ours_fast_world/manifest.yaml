format: etcc-policy-1
task: transport
scheme: ours
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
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
  - -0.0010023604845628142
  - -0.008705256506800652
  - 0.0
  - 2.792920349747874e-05
  - 0.00018225352687295526
  - 1.2522952602012083e-05
  - 2.482196569442749
  - 2.566012144088745
  - 0.006226697005331516
  - -0.008786988444626331
  - 0.0253260787576437
  - -0.0008798085618764162
  std:
  - 0.4058017432689667
  - 0.4245501160621643
  - 0.010015564039349556
  - 0.015511016361415386
  - 0.016841350123286247
  - 0.12787814438343048
  - 0.5324177742004395
  - 0.537747323513031
  - 1.85051429271698
  - 1.2796109914779663
  - 1.3730127811431885
  - 0.39235126972198486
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
  command: etcc train --task transport --scheme ours --preset fast --run-dir runs/transport_ours --set
    max_minutes=48 --set checkpoint_minutes=4 --set episodes=1000000
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
    episodes: 1000000
    max_minutes: 48.0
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
    noise: gaussian
    noise_std: 0.3
    noise_std_final: 0.05
    noise_decay_episodes: 4000
    ou_theta: 0.15
    random_episodes: 32
    obs_norm: true
    guide_fraction: 0.0
    guide_episodes: 0
    guide_all_episodes: 0
    bc_pretrain_steps: 0
    bc_weight: 0.0
    device: auto
    threads: 1
    checkpoint_minutes: 4.0
    checkpoint_replay: true
    progress: true
  episodes: 1376
  env_steps: 206400
  gradient_updates: 12588
  wall_time_s: 2214.2
  seed: 0
  train_world_seeds:
  - 0
  - 1375
  git_commit: 167e5ec88b92b37250c07b73d3062ab952d0ee75
  env_backend: etcc_agent.training.envs.CoreBatchEnv (etcc_sim.env was not yet present when the run started;
    same algorithm order)
  device: cpu
  run_dir: runs/transport_ours
  exported_from: checkpoint.pt
  preset: fast
  stopped_by: killed after 37 min wall (no learning progress visible, CPU given to rotation); exported
    from the last checkpoint
evaluation:
  command: etcc evaluate --tasks transport --trials 1000 --workers 3 --update-manifests
  time: '2026-12-12 12:31:45'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.55375
  C: 69.216
  success: 0.032
  P: 1.203125
