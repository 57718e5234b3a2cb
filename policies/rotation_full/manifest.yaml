format: etcc-policy-1
task: rotation
scheme: full
n_agents_trained: 5
K_trained: 2
task_file: rotation.yaml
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
  - 5.9692877307782055e-09
  - 4.2075862238810657e-10
  - 0.018607845529913902
  - -3.1272119116465547e-08
  - -2.7707092176143533e-09
  - 0.0012517403811216354
  - 1.9926204681396484
  - 2.0017266273498535
  - 0.01759723573923111
  - 0.8304643034934998
  - -0.030314629897475243
  - 0.012437171302735806
  std:
  - 0.01000531017780304
  - 0.010005306452512741
  - 0.9635448455810547
  - 0.010005470365285873
  - 0.010005337186157703
  - 0.13113640248775482
  - 0.5170007944107056
  - 0.6811290979385376
  - 1.8179593086242676
  - 1.397927165031433
  - 1.7851054668426514
  - 1.6161926984786987
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.2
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
  command: etcc train --task rotation --scheme full --preset fast_guided --set guide=scripted --set guide_episodes=1000000
    --set batch_size=256 --run-dir runs/rotation_full_bc --set max_minutes=52 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided
  config:
    task: rotation
    scheme: full
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: world
    episodes: 1000000
    max_minutes: 52.0
    hidden: 64
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.001
    lr_critic: 0.001
    grad_clip: 1.0
    batch_size: 256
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
  episodes: 3552
  env_steps: 710400
  gradient_updates: 44088
  wall_time_s: 3131.6
  seed: 0
  train_world_seeds:
  - 0
  - 3551
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_full_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 4.558496
      success: 0.935
      C: 6000.0
      P: 12.142781
      R_c: 1.0
    '4':
      E_deg: 2.499421
      success: 0.987
      C: 9989.5
      P: 10.93536
      R_c: 1.0
    '5':
      E_deg: 2.306324
      success: 0.992
      C: 12606.39
      P: 10.022379
      R_c: 1.0
    '6':
      E_deg: 2.097477
      success: 0.991
      C: 14692.9
      P: 9.556206
      R_c: 0.661715
    '7':
      E_deg: 1.915661
      success: 0.996
      C: 17129.46
      P: 9.198795
      R_c: 0.42793
    '8':
      E_deg: 1.742867
      success: 0.994
      C: 19795.98
      P: 8.796781
      R_c: 0.284105
