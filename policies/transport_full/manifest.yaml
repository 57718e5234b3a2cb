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
  - 0.007899037562310696
  - 0.0030640759505331516
  - 0.0021006197202950716
  - 0.03707832843065262
  - -0.00014676903083454818
  - 0.0010005624499171972
  - 0.1684972643852234
  - -0.012909316457808018
  - 0.05185534060001373
  - 1.1738829612731934
  - -0.020727846771478653
  - 0.003064886201173067
  std:
  - 0.31489089131355286
  - 0.2384423315525055
  - 0.7344457507133484
  - 0.1047767773270607
  - 0.03022112138569355
  - 0.14000770449638367
  - 0.28380700945854187
  - 0.35246050357818604
  - 0.697375476360321
  - 2.2987959384918213
  - 1.2529571056365967
  - 0.3598293364048004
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
  command: etcc train --task transport --scheme full --seed 2 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_v4/transport_full_s2
    --set init_actor=policies/sweeps/transport_dagger_v4/transport_full_s2/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 0
    randomization: false
    seed: 2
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
    teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861
      steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115
      margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691
      steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125
    init_actor: policies/sweeps/transport_dagger_v4/transport_full_s2/policy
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
  wall_time_s: 1843.5
  seed: 2
  train_world_seeds:
  - 20000000
  - 20002719
  git_commit: d2527d9479bc2b56abccfc9cc297a2357132195f
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_v4/transport_full_s2
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_ft_latch:ours --sweep policies/sweeps/transport_ft_v4:full,nocom
    --ship-median --seed-trials 500 --robustness --out results --force --merge --update-manifests --workers
    2
  time: '2026-12-25 07:43:05'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.045835
  C: 600.0
  success: 0.899
  P: 7.913348
  std:
    E: 0.120197
    C: 0.0
    P: 3.217007
