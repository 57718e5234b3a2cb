format: etcc-policy-1
task: rotation
scheme: nocom
n_agents_trained: 5
K_trained: 2
task_file: rotation.yaml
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
  - 3.6489129495720363e-09
  - 2.0915605358773348e-10
  - 0.024432998150587082
  - -1.1734405447327845e-08
  - -8.256816896867747e-10
  - 0.0009568784735165536
  - 1.9103631973266602
  - 2.0107312202453613
  - 0.05505898967385292
  - 1.6654821634292603
  - 0.07135215401649475
  - 0.00684352545067668
  std:
  - 0.010008154436945915
  - 0.010008154436945915
  - 1.3181308507919312
  - 0.01000816747546196
  - 0.01000815536826849
  - 0.09235042333602905
  - 0.44564560055732727
  - 0.6799890398979187
  - 1.3679593801498413
  - 3.731907367706299
  - 3.1438238620758057
  - 2.919203281402588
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
  command: etcc train --task rotation --scheme nocom --preset fast_guided --run-dir runs/rotation_nocom
    --set max_minutes=32 --set checkpoint_minutes=4 --set episodes=1000000 --set batch_size=256
  preset: fast_guided
  config:
    task: rotation
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    episodes: 1000000
    max_minutes: 32.0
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
  episodes: 1504
  env_steps: 300800
  gradient_updates: 18488
  wall_time_s: 1962.1
  seed: 0
  train_world_seeds:
  - 0
  - 1503
  git_commit: f287a083229f05bb9a3b7d28e08c55db6fd6773c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_nocom
evaluation:
  command: etcc evaluate --tasks rotation --trials 100 --workers 2 --update-manifests --merge
  time: '2026-12-12 13:10:19'
  seeds:
  - 1000000000
  - 1000000099
  trials_per_N: 100
  per_N:
    '3':
      E_deg: 70.459227
      success: 0.12
      C: 0.0
      P: 15.016667
      R_c: 0.0
    '4':
      E_deg: 54.612304
      success: 0.28
      C: 0.0
      P: 14.114286
      R_c: 0.0
    '5':
      E_deg: 36.465948
      success: 0.47
      C: 0.0
      P: 13.67234
      R_c: 0.0
    '6':
      E_deg: 18.685283
      success: 0.65
      C: 0.0
      P: 13.632308
      R_c: 0.0
    '7':
      E_deg: 13.069169
      success: 0.75
      C: 0.0
      P: 13.492
      R_c: 0.0
    '8':
      E_deg: 6.618947
      success: 0.91
      C: 0.0
      P: 13.76044
      R_c: 0.0
