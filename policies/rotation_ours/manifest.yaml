format: etcc-policy-1
task: rotation
scheme: ours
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
  - 6.08508265997898e-09
  - 1.3144921262586706e-10
  - 0.011417193338274956
  - -3.2411033856760696e-08
  - -1.0371082881377447e-09
  - -2.888020026148297e-05
  - 2.0089354515075684
  - 1.9999476671218872
  - -0.016834266483783722
  - 0.7630524039268494
  - -0.03644273802638054
  - -0.021508995443582535
  std:
  - 0.010004662908613682
  - 0.010004659183323383
  - 0.9345273375511169
  - 0.010004830546677113
  - 0.010004696436226368
  - 0.1323115974664688
  - 0.5385908484458923
  - 0.6724215745925903
  - 1.8185120820999146
  - 2.416041612625122
  - 3.272728204727173
  - 2.6901607513427734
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
  command: etcc train --task rotation --scheme ours --preset fast_guided --set guide=scripted --set guide_episodes=1000000
    --set batch_size=256 --run-dir runs/rotation_ours_bc --set max_minutes=65 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided
  config:
    task: rotation
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: world
    episodes: 1000000
    max_minutes: 65.0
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
  episodes: 4608
  env_steps: 921600
  gradient_updates: 57288
  wall_time_s: 3912.0
  seed: 0
  train_world_seeds:
  - 0
  - 4607
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_ours_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 2.914309
      success: 0.954
      C: 0.0
      P: 11.999266
      R_c: 0.0
    '4':
      E_deg: 1.577193
      success: 0.996
      C: 0.0
      P: 10.844177
      R_c: 0.0
    '5':
      E_deg: 1.231179
      success: 1.0
      C: 0.0
      P: 10.0533
      R_c: 0.0
    '6':
      E_deg: 1.129248
      success: 1.0
      C: 0.0
      P: 9.4908
      R_c: 0.0
    '7':
      E_deg: 1.023913
      success: 1.0
      C: 0.0
      P: 9.135
      R_c: 0.0
    '8':
      E_deg: 0.941362
      success: 1.0
      C: 0.0
      P: 8.8242
      R_c: 0.0
