format: etcc-policy-1
task: rotation
scheme: nocom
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
  - 5.715289574936833e-09
  - -7.531621437628644e-10
  - 0.02267014980316162
  - -3.003085780051151e-08
  - 4.85509232817094e-09
  - 0.0004791520186699927
  - 1.994283676147461
  - 2.004818916320801
  - 0.00870920717716217
  - 0.7810935378074646
  - 0.03775198385119438
  - -0.0030761854723095894
  std:
  - 0.010004815645515919
  - 0.01000481192022562
  - 0.9385082721710205
  - 0.010004965588450432
  - 0.010004837065935135
  - 0.13256222009658813
  - 0.5370500683784485
  - 0.6749805212020874
  - 1.800136685371399
  - 2.7786343097686768
  - 3.6530091762542725
  - 2.9946863651275635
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
  command: etcc train --task rotation --scheme nocom --preset fast_guided --set guide=scripted --set guide_episodes=1000000
    --set batch_size=256 --run-dir runs/rotation_nocom_bc --set max_minutes=62 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided
  config:
    task: rotation
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: world
    episodes: 1000000
    max_minutes: 62.0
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
  episodes: 4320
  env_steps: 864000
  gradient_updates: 53688
  wall_time_s: 3728.6
  seed: 0
  train_world_seeds:
  - 0
  - 4319
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_nocom_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 4.898186
      success: 0.932
      C: 0.0
      P: 11.972639
      R_c: 0.0
    '4':
      E_deg: 2.991271
      success: 0.985
      C: 0.0
      P: 10.951777
      R_c: 0.0
    '5':
      E_deg: 2.53084
      success: 0.995
      C: 0.0
      P: 10.161407
      R_c: 0.0
    '6':
      E_deg: 2.151585
      success: 0.997
      C: 0.0
      P: 9.616349
      R_c: 0.0
    '7':
      E_deg: 2.074332
      success: 0.998
      C: 0.0
      P: 9.232565
      R_c: 0.0
    '8':
      E_deg: 1.966236
      success: 0.997
      C: 0.0
      P: 8.919057
      R_c: 0.0
