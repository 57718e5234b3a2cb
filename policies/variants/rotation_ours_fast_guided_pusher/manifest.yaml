format: etcc-policy-1
task: rotation
scheme: ours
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
  - 3.079475563438905e-09
  - -1.4748356702565246e-10
  - 0.010499187745153904
  - -7.575996718856004e-09
  - 1.0698291141864047e-09
  - 9.929017687682062e-05
  - 1.952728509902954
  - 1.9999641180038452
  - 0.000280670152278617
  - 1.7704180479049683
  - 0.026087872684001923
  - -0.002923706779256463
  std:
  - 0.010008198209106922
  - 0.010008198209106922
  - 1.2454596757888794
  - 0.010008205659687519
  - 0.01000820193439722
  - 0.10181087255477905
  - 0.46981069445610046
  - 0.6665088534355164
  - 1.3310999870300293
  - 3.3752353191375732
  - 2.902616262435913
  - 2.652407646179199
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
  command: etcc train --task rotation --scheme ours --preset fast_guided --run-dir runs/rotation_ours
    --set max_minutes=32 --set checkpoint_minutes=4 --set episodes=1000000 --set batch_size=256
  preset: fast_guided
  config:
    task: rotation
    scheme: ours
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
  wall_time_s: 1971.2
  seed: 0
  train_world_seeds:
  - 0
  - 1487
  git_commit: f287a083229f05bb9a3b7d28e08c55db6fd6773c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_ours
evaluation:
  command: etcc evaluate --tasks rotation --trials 100 --workers 2 --update-manifests --merge
  time: '2026-12-12 13:10:19'
  seeds:
  - 1000000000
  - 1000000099
  trials_per_N: 100
  per_N:
    '3':
      E_deg: 51.518462
      success: 0.31
      C: 1126.4
      P: 15.041935
      R_c: 0.61
    '4':
      E_deg: 30.933244
      success: 0.44
      C: 2026.4
      P: 13.872727
      R_c: 0.384043
    '5':
      E_deg: 17.722505
      success: 0.66
      C: 2787.8
      P: 13.363636
      R_c: 0.288171
    '6':
      E_deg: 9.215133
      success: 0.82
      C: 3373.8
      P: 13.242683
      R_c: 0.184319
    '7':
      E_deg: 5.821688
      success: 0.92
      C: 3757.0
      P: 12.313043
      R_c: 0.138911
    '8':
      E_deg: 5.515383
      success: 0.92
      C: 4040.7
      P: 11.980435
      R_c: 0.122175
