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
  - 0.006851306650787592
  - -0.0006676686462014914
  - 0.007876213639974594
  - 0.03769512474536896
  - -6.820667476858944e-05
  - -0.0013869625981897116
  - 0.18891863524913788
  - 0.0074640787206590176
  - 0.05650819465517998
  - 1.196416974067688
  - 0.010578963905572891
  - -0.01938101090490818
  std:
  - 0.32249972224235535
  - 0.2503435015678406
  - 0.7431586384773254
  - 0.10420019179582596
  - 0.03229841589927673
  - 0.13339991867542267
  - 0.2757035791873932
  - 0.3427269756793976
  - 0.6876600980758667
  - 2.339806318283081
  - 1.2749145030975342
  - 0.3612673580646515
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
  command: etcc train --task transport --scheme full --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_rev1/transport_full_s0
    --set init_actor=policies/sweeps/transport_dagger_rev1/transport_full_s0/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 0
    randomization: false
    seed: 0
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
    teacher_set: follow_partner_edge=true stuck_speed=0.1 steer_vel_gain=-0.5
    init_actor: policies/sweeps/transport_dagger_rev1/transport_full_s0/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 2094.0
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: fef0828ff843e862658130eb83ddfe36a322f8fe
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_rev1/transport_full_s0
