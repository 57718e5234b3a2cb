format: etcc-policy-1
task: rotation
scheme: etc
n_agents_trained: 5
K_trained: 2
task_file: rotation.yaml
observation:
  name: ego_abs
  layout:
  - e_fwd
  - e_left
  - abs_e_yaw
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
  - -8.347688651433316e-10
  - 3.0734634282048034e-10
  - 0.606712818145752
  - 5.04183628180499e-09
  - -1.774874247573166e-09
  - -0.0025076372548937798
  - -0.0025610995944589376
  - -0.004637488629668951
  - -0.03903285041451454
  - 0.0012132910778746009
  - 0.008897584863007069
  - -0.008441504091024399
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6245877742767334
  - 0.010017689317464828
  - 0.010017682798206806
  - 0.13970689475536346
  - 0.43185457587242126
  - 0.7156290411949158
  - 1.642870306968689
  - 4.260047912597656
  - 1.5147708654403687
  - 3.2077579498291016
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
  - 256
  - 256
  - 256
  - 256
  activation: relu
  output_activation: tanh
  inputs: 12
  outputs: 3
training:
  command: etcc train --task rotation --scheme etc --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/rotation_ft_anchor/rotation_etc_s0
    --set init_actor=policies/sweeps/rotation_dagger_mixn/rotation_etc_s0/policy --set obs_layout=ego_abs
    --set hidden=256 --set n_agents=5 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5
    --set bc_weight=2.5 --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0
    --set n_envs=32 --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384
    --set lr_actor=0.0001 --set critic_warmup=2000 --set episodes=1280 --set max_minutes=60
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
    n_agents: 5
    randomization: false
    seed: 0
    obs_layout: ego_abs
    episodes: 1280
    max_minutes: 60.0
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
    teacher_set: ''
    init_actor: policies/sweeps/rotation_dagger_mixn/rotation_etc_s0/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 1280
  env_steps: 256000
  gradient_updates: 3746
  wall_time_s: 3044.5
  seed: 0
  train_world_seeds:
  - 0
  - 1279
  git_commit: 7a3a8342d355e18d57b537953b88ed493df1f6e6
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_ft_anchor/rotation_etc_s0
