format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig_latch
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
  - turn_latch
  mean:
  - 0.0022947057150304317
  - -0.0010580715024843812
  - 0.007168162614107132
  - 0.037835512310266495
  - 0.00011814130266429856
  - -0.0012246891856193542
  - 0.15690605342388153
  - 0.0050550783053040504
  - 0.059117961674928665
  - 1.202095866203308
  - 0.015764761716127396
  - -0.018054958432912827
  - 0.008066666312515736
  std:
  - 0.3258991539478302
  - 0.25103047490119934
  - 0.7364630103111267
  - 0.10525649785995483
  - 0.03046230785548687
  - 0.13117705285549164
  - 0.2882310450077057
  - 0.3542216122150421
  - 0.6946204900741577
  - 2.3222317695617676
  - 1.2535929679870605
  - 0.35202017426490784
  - 0.3737175762653351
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
  inputs: 13
  outputs: 3
training:
  command: etcc train --task transport --scheme full --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_latch/transport_full_s0
    --set init_actor=policies/sweeps/transport_dagger_latch/transport_full_s0/policy --set obs_layout=ego_trig_latch
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=1.0 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego_trig_latch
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
    bc_alpha_weight: 1.0
    teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861
      steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115
      margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691
      steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true
      talk_push_min_dist=0.1
    init_actor: policies/sweeps/transport_dagger_latch/transport_full_s0/policy
    bc_weight: 2.5
    bc_loss: mse
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1679.0
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: 5fea0a5f39f71e0cabd13504cd95daabfccce208
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_latch/transport_full_s0
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_ft_latch --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-25 11:00:21'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.038146
  C: 600.0
  success: 0.93
  P: 7.958495
  std:
    E: 0.099433
    C: 0.0
    P: 3.151902
