format: etcc-policy-1
task: transport
scheme: full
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
  - -0.0045471577905118465
  - -0.009949751198291779
  - 0.0
  - 7.83480063546449e-05
  - -5.711215635528788e-05
  - -0.0024445736780762672
  - 2.4373586177825928
  - 2.433290958404541
  - 0.015914583578705788
  - 0.006867957767099142
  - -0.010575658641755581
  - -0.0049515096470713615
  std:
  - 0.40554291009902954
  - 0.4263201057910919
  - 0.010015939362347126
  - 0.018157167360186577
  - 0.017557388171553612
  - 0.1381009966135025
  - 0.5441667437553406
  - 0.49193546175956726
  - 1.9368520975112915
  - 1.0569555759429932
  - 1.0806505680084229
  - 0.3020613193511963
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
  command: etcc train --task transport --scheme full --preset fast --run-dir runs/transport_full --set
    max_minutes=48 --set checkpoint_minutes=4 --set episodes=1000000
  config:
    task: transport
    scheme: full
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
  episodes: 1312
  env_steps: 196800
  gradient_updates: 11988
  wall_time_s: 2149.6
  seed: 0
  train_world_seeds:
  - 0
  - 1311
  git_commit: fad5ee06b4587693a4e832476b2847187ec5772c
  env_backend: etcc_agent.training.envs.CoreBatchEnv (etcc_sim.env was not yet present when the run started;
    same algorithm order)
  device: cpu
  run_dir: runs/transport_full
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
  E: 0.540027
  C: 600.0
  success: 0.028
  P: 0.289286
