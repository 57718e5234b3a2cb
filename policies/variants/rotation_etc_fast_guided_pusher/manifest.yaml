format: etcc-policy-1
task: rotation
scheme: etc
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
  - 3.2290636831078245e-09
  - 3.390441538630995e-10
  - 0.02792658470571041
  - -8.404675178041998e-09
  - -1.3423077094287805e-09
  - 0.0003086564829573035
  - 1.9328817129135132
  - 2.0208559036254883
  - 0.030082006007432938
  - 1.784210205078125
  - 0.11525902152061462
  - -0.013383427634835243
  std:
  - 0.010008154436945915
  - 0.010008154436945915
  - 1.2723253965377808
  - 0.010008163750171661
  - 0.010008156299591064
  - 0.09925046563148499
  - 0.4659089744091034
  - 0.6644430756568909
  - 1.3436334133148193
  - 3.5354268550872803
  - 2.9574551582336426
  - 2.738612651824951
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
  command: etcc train --task rotation --scheme etc --preset fast_guided --run-dir runs/rotation_etc --set
    max_minutes=32 --set checkpoint_minutes=4 --set episodes=1000000 --set batch_size=256
  preset: fast_guided
  config:
    task: rotation
    scheme: etc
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
  wall_time_s: 1992.7
  seed: 0
  train_world_seeds:
  - 0
  - 1503
  git_commit: f287a083229f05bb9a3b7d28e08c55db6fd6773c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_etc
evaluation:
  command: etcc evaluate --tasks rotation --trials 100 --workers 2 --update-manifests --merge
  time: '2026-12-12 13:10:19'
  seeds:
  - 1000000000
  - 1000000099
  trials_per_N: 100
  per_N:
    '3':
      E_deg: 60.867629
      success: 0.17
      C: 0.0
      P: 15.758824
      R_c: 0.0
    '4':
      E_deg: 36.892302
      success: 0.44
      C: 0.0
      P: 15.579545
      R_c: 0.0
    '5':
      E_deg: 19.701783
      success: 0.68
      C: 0.0
      P: 14.413235
      R_c: 0.0
    '6':
      E_deg: 9.507756
      success: 0.83
      C: 0.0
      P: 13.792771
      R_c: 0.0
    '7':
      E_deg: 5.330392
      success: 0.94
      C: 0.0
      P: 12.935106
      R_c: 0.0
    '8':
      E_deg: 6.767513
      success: 0.89
      C: 0.0
      P: 12.596629
      R_c: 0.0
