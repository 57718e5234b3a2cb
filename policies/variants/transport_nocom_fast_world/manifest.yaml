format: etcc-policy-1
task: transport
scheme: nocom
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
  - -0.0019325925968587399
  - -0.010706844739615917
  - 0.0
  - 5.0686234317254275e-05
  - -0.0001888180704554543
  - -0.0007134635816328228
  - 2.44598388671875
  - 2.440673828125
  - 0.014715705998241901
  - 0.024946976453065872
  - -0.025999659672379494
  - 0.001104926224797964
  std:
  - 0.40534597635269165
  - 0.4277932047843933
  - 0.010015655308961868
  - 0.01665148138999939
  - 0.0180345568805933
  - 0.13607464730739594
  - 0.5429080128669739
  - 0.4887191653251648
  - 1.8620970249176025
  - 1.3654741048812866
  - 1.4935697317123413
  - 0.4114064872264862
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
  command: etcc train --task transport --scheme nocom --preset fast --run-dir runs/transport_nocom --set
    max_minutes=48 --set checkpoint_minutes=4 --set episodes=1000000
  config:
    task: transport
    scheme: nocom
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
  episodes: 1360
  env_steps: 204000
  gradient_updates: 12438
  wall_time_s: 2179.6
  seed: 0
  train_world_seeds:
  - 0
  - 1359
  git_commit: fad5ee06b4587693a4e832476b2847187ec5772c
  env_backend: etcc_agent.training.envs.CoreBatchEnv (etcc_sim.env was not yet present when the run started;
    same algorithm order)
  device: cpu
  run_dir: runs/transport_nocom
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
  E: 0.548096
  C: 0.0
  success: 0.02
  P: 0.1
