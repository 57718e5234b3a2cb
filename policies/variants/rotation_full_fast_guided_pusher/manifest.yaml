format: etcc-policy-1
task: rotation
scheme: full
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
  - 3.90464238719801e-09
  - 7.933144141603066e-10
  - 0.02280617319047451
  - -1.2022747242212972e-08
  - -4.015629162523737e-09
  - 0.00023891155433375388
  - 1.9206974506378174
  - 2.0219521522521973
  - 0.034460242837667465
  - 1.8658297061920166
  - 0.13233904540538788
  - -0.019887123256921768
  std:
  - 0.010008198209106922
  - 0.010008198209106922
  - 1.268877387046814
  - 0.010008219629526138
  - 0.010008204728364944
  - 0.09829723834991455
  - 0.4685162305831909
  - 0.6546880006790161
  - 1.3565149307250977
  - 1.8044037818908691
  - 2.030264139175415
  - 1.5815945863723755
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
  command: etcc train --task rotation --scheme full --preset fast_guided --run-dir runs/rotation_full
    --set max_minutes=32 --set checkpoint_minutes=4 --set episodes=1000000 --set batch_size=256
  preset: fast_guided
  config:
    task: rotation
    scheme: full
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
  episodes: 1488
  env_steps: 297600
  gradient_updates: 18288
  wall_time_s: 1981.6
  seed: 0
  train_world_seeds:
  - 0
  - 1487
  git_commit: f287a083229f05bb9a3b7d28e08c55db6fd6773c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_full
evaluation:
  command: etcc evaluate --tasks rotation --trials 100 --workers 2 --update-manifests --merge
  time: '2026-12-12 13:10:19'
  seeds:
  - 1000000000
  - 1000000099
  trials_per_N: 100
  per_N:
    '3':
      E_deg: 44.913262
      success: 0.25
      C: 6000.0
      P: 15.172
      R_c: 1.0
    '4':
      E_deg: 30.446966
      success: 0.41
      C: 9934.1
      P: 14.882927
      R_c: 1.0
    '5':
      E_deg: 18.620859
      success: 0.57
      C: 12647.2
      P: 14.45614
      R_c: 1.0
    '6':
      E_deg: 12.40379
      success: 0.71
      C: 15006.6
      P: 13.595775
      R_c: 0.8807
    '7':
      E_deg: 7.530242
      success: 0.83
      C: 17766.9
      P: 13.03253
      R_c: 0.79625
    '8':
      E_deg: 6.736208
      success: 0.83
      C: 20242.5
      P: 13.254217
      R_c: 0.75125
