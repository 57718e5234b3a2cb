format: etcc-policy-1
task: rotation
scheme: etc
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
  - 6.07107208949742e-09
  - -2.820480793364055e-10
  - 0.0023711826652288437
  - -3.21382884749255e-08
  - 1.5540694286997336e-09
  - 0.0004037306644022465
  - 1.9983793497085571
  - 1.9995168447494507
  - -0.06809524446725845
  - 0.7923735976219177
  - -0.02721511945128441
  - 0.00281527079641819
  std:
  - 0.010005608201026917
  - 0.010005605407059193
  - 0.9466777443885803
  - 0.010005765594542027
  - 0.010005632415413857
  - 0.13165372610092163
  - 0.532943844795227
  - 0.6775904297828674
  - 1.8107640743255615
  - 2.569606304168701
  - 3.3637032508850098
  - 2.7724645137786865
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
  command: etcc train --task rotation --scheme etc --preset fast_guided --set guide=scripted --set guide_episodes=1000000
    --set batch_size=256 --run-dir runs/rotation_etc_bc --set max_minutes=37 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided
  config:
    task: rotation
    scheme: etc
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: world
    episodes: 1000000
    max_minutes: 37.0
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
  episodes: 3184
  env_steps: 636800
  gradient_updates: 39488
  wall_time_s: 2223.1
  seed: 0
  train_world_seeds:
  - 0
  - 3183
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/rotation_etc_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 4.550353
      success: 0.954
      C: 165.66
      P: 12.02673
      R_c: 0.262
    '4':
      E_deg: 2.746565
      success: 0.987
      C: 223.75
      P: 11.029281
      R_c: 0.003762
    '5':
      E_deg: 1.851952
      success: 0.998
      C: 248.03
      P: 10.253206
      R_c: 0.005131
    '6':
      E_deg: 1.657702
      success: 0.999
      C: 257.97
      P: 9.688889
      R_c: 0.0
    '7':
      E_deg: 1.599869
      success: 1.0
      C: 271.31
      P: 9.3317
      R_c: 0.0
    '8':
      E_deg: 1.669696
      success: 1.0
      C: 279.5
      P: 8.9954
      R_c: 0.0
