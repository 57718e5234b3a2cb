format: etcc-policy-1
task: transport
scheme: nocom
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego
  layout:
  - e_fwd
  - e_left
  - e_yaw
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - 0.0034707621671259403
  - -0.007430467754602432
  - 0.0
  - -0.0004488152335397899
  - 2.7246405807090923e-06
  - 0.002152184257283807
  - -0.0036788659635931253
  - 0.006414882838726044
  - 0.022172100841999054
  - -0.017048709094524384
  - -0.0034948328975588083
  - 0.005697711370885372
  std:
  - 0.393907368183136
  - 0.38545867800712585
  - 0.010006099008023739
  - 0.058155909180641174
  - 0.023398924618959427
  - 0.22234326601028442
  - 0.30880770087242126
  - 0.45041877031326294
  - 1.8114594221115112
  - 4.447244644165039
  - 1.4615111351013184
  - 1.2852205038070679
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
  command: etcc train --task transport --scheme nocom --preset fast_guided_ego --set guide=scripted --set
    guide_episodes=1000000 --run-dir runs/transport_nocom_ego_bc --set max_minutes=70 --set checkpoint_minutes=4
    --set episodes=1000000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego
    episodes: 1000000
    max_minutes: 70.0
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
  episodes: 8960
  env_steps: 1344000
  gradient_updates: 83688
  wall_time_s: 4203.0
  seed: 0
  train_world_seeds:
  - 0
  - 8959
  git_commit: ef39d927f242fd2a5c3a9a53a49a26bb43a07caa
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/transport_nocom_ego_bc
evaluation:
  command: etcc evaluate --workers 2 --update-manifests
  time: '2026-12-12 16:11:07'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.406118
  C: 0.0
  success: 0.094
  P: 7.104255
