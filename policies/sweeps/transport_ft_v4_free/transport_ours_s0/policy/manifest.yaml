format: etcc-policy-1
task: transport
scheme: ours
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
  - 0.012265672907233238
  - -0.0015123181510716677
  - -0.0004697062249761075
  - 0.03873785212635994
  - 3.2115771318785846e-05
  - -0.0017901385435834527
  - 0.16428983211517334
  - 0.005449732765555382
  - 0.047866497188806534
  - 1.3640741109848022
  - -0.006908191833645105
  - -0.011802970431745052
  std:
  - 0.321506142616272
  - 0.2484753280878067
  - 0.7408872842788696
  - 0.10918857902288437
  - 0.028821678832173347
  - 0.1390734761953354
  - 0.28477704524993896
  - 0.35290029644966125
  - 0.6908174157142639
  - 3.2518253326416016
  - 0.8440741300582886
  - 0.47130754590034485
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
  command: etcc train --task transport --scheme ours --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_v4_free/transport_ours_s0
    --set randomization=true --set init_actor=policies/sweeps/transport_dagger_v4/transport_ours_s0/policy
    --set obs_layout=ego_trig --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5
    --set bc_weight=1.0 --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0
    --set n_envs=32 --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384
    --set lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=45 --set 'teacher_set=follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: true
    seed: 0
    obs_layout: ego_trig
    episodes: 2720
    max_minutes: 45.0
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
    teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861
      steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115
      margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691
      steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125
    init_actor: policies/sweeps/transport_dagger_v4/transport_ours_s0/policy
    bc_weight: 1.0
    bc_loss: mse
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1711.4
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: a2b3f6c4d27783bad1e77b2b6682f65043f939fc
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_v4_free/transport_ours_s0
