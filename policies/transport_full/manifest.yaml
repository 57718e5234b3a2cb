format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig
  layout:
  - e_fwd
  - e_left
  - sin_yaw_rel
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - cos_yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - 0.005384646821767092
  - 0.0005510228220373392
  - -0.007202867418527603
  - 0.03796740621328354
  - 2.680144643818494e-05
  - -0.0010896422900259495
  - 0.1948114037513733
  - -0.002852578181773424
  - 0.08347176015377045
  - 1.2158311605453491
  - 0.010673600248992443
  - -0.00884245429188013
  std:
  - 0.3221212923526764
  - 0.2553413212299347
  - 0.7354820370674133
  - 0.10697991400957108
  - 0.03304240107536316
  - 0.13152146339416504
  - 0.28099560737609863
  - 0.34276604652404785
  - 0.6931225657463074
  - 2.3463950157165527
  - 1.3181912899017334
  - 0.36717838048934937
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
  - 256
  - 256
  - 256
  - 256
  activation: relu
  output_activation: tanh
  inputs: 12
  outputs: 3
training:
  command: etcc train --task transport --scheme full --seed 1 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft/transport_full_s1
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_full_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 0
    randomization: false
    seed: 1
    obs_layout: ego_trig
    episodes: 2720
    max_minutes: 40.0
    hidden: 256
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.0001
    lr_critic: 0.001
    grad_clip: 1.0
    adam: fused
    batch_size: 2048
    buffer_size: 300000
    learning_starts: 16384
    update_every: 4
    updates_per_round: 2
    policy_delay: 2
    critic_warmup: 2000
    target_noise: 0.2
    target_noise_clip: 0.5
    n_envs: 32
    noise: ou
    noise_std: 0.05
    noise_std_final: 0.02
    noise_decay_episodes: 3000
    ou_theta: 0.05
    random_episodes: 0
    obs_norm: true
    guide: teacher
    guide_fraction: 0.25
    guide_episodes: 10000000
    guide_noise: 0.05
    guide_all_episodes: 64
    bc_pretrain_steps: 0
    bc_target: teacher
    bc_alpha_weight: 0.5
    init_actor: policies/sweeps/transport_dagger_rev0/transport_full_s1/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 2209.1
  seed: 1
  train_world_seeds:
  - 10000000
  - 10002719
  git_commit: 8f320e8a96caca01b085f03249aed5d696409a8c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft/transport_full_s1
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_ft --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-23 23:17:14'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.051787
  C: 600.0
  success: 0.893
  P: 8.031579
  std:
    E: 0.110095
    C: 0.0
    P: 3.247022
