format: etcc-policy-1
task: transport
scheme: nocom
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
  - 0.012029661796987057
  - 0.002265525981783867
  - -0.004691440146416426
  - 0.03910854458808899
  - 0.00013276160461828113
  - 0.0007736824918538332
  - 0.201975017786026
  - -0.0031996374018490314
  - 0.06911386549472809
  - 1.434726595878601
  - 0.002168832113966346
  - -0.004228656645864248
  std:
  - 0.3172958493232727
  - 0.251770943403244
  - 0.7411921620368958
  - 0.10887683182954788
  - 0.032377127557992935
  - 0.14177817106246948
  - 0.2812488377094269
  - 0.33700084686279297
  - 0.6886452436447144
  - 3.3484721183776855
  - 0.8674452304840088
  - 0.5080859661102295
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
  command: etcc train --task transport --scheme nocom --seed 1 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft/transport_nocom_s1
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_nocom_s1/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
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
    init_actor: policies/sweeps/transport_dagger_rev0/transport_nocom_s1/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 2136.7
  seed: 1
  train_world_seeds:
  - 10000000
  - 10002719
  git_commit: 8f320e8a96caca01b085f03249aed5d696409a8c
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft/transport_nocom_s1
