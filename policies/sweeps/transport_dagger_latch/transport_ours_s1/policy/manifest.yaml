format: etcc-policy-1
task: transport
scheme: ours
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
  - 0.0034840491134673357
  - -0.00031812777160666883
  - 0.006166011560708284
  - 0.038013823330402374
  - 0.00018859592091757804
  - -0.00043766925227828324
  - 0.16517068445682526
  - 0.002593063749372959
  - 0.05964113771915436
  - 1.2235019207000732
  - 0.011814120225608349
  - -0.0064892275258898735
  - -0.0066888886503875256
  std:
  - 0.31884920597076416
  - 0.2507278025150299
  - 0.7401459813117981
  - 0.10777262598276138
  - 0.02794664539396763
  - 0.13353636860847473
  - 0.2855883836746216
  - 0.3494836688041687
  - 0.6906554102897644
  - 2.848388671875
  - 1.1842867136001587
  - 0.43507832288742065
  - 0.36502698063850403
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
  method: dagger
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 1 --run-dir runs/sweeps/transport_dagger_latch/transport_ours_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig_latch --teacher-set
    follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492
    steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342
    standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
    stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 2
    randomization: false
    seed: 1
    obs_layout: ego_trig_latch
    episodes: 100000
    max_minutes: 0.0
    hidden: 256
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.001
    lr_critic: 0.001
    grad_clip: 1.0
    adam: fused
    batch_size: 512
    buffer_size: 300000
    learning_starts: 5000
    update_every: 1
    updates_per_round: 1
    policy_delay: 2
    critic_warmup: 0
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
    guide: pusher
    guide_fraction: 0.25
    guide_episodes: 1500
    guide_noise: 0.05
    guide_all_episodes: 128
    bc_pretrain_steps: 5000
    bc_target: action
    bc_alpha_weight: 0.0
    teacher_set: ''
    init_actor: ''
    bc_weight: 2.5
    bc_loss: mse
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 900
  env_steps: 135000
  gradient_updates: 48000
  wall_time_s: 979.7
  seed: 1
  n_agents:
  - 2
  train_world_seeds:
  - 10000000
  - 10000899
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.teacher.TransportTeacher
    params:
      k_heading: 4.1361
      turn_deg: 106.6325
      hold_deg: 89.2318
      cone_deg: 19.8861
      steer_gain: 2.0492
      steer_max: 0.3275
      k_lateral: 2.0
      reverse_deg: 0.0
      far_dist: 0.1
      turn_release_dist: 0.134
      lateral: 0.083
      turn_apex: 0.816
      turn_base: 0.1115
      margin: 0.0342
      standoff: 0.0919
      brake_acc: 0.6413
      stop_dist: 0.0063
      v_min_push: 0.0998
      partner_force: 1.771
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 42.1691
      route: 0
      route_margin: .inf
      back_taper_deg: 0.0
      partner_locate: true
      follow_partner_edge: true
      stuck_speed: 0.0986
      steer_vel_gain: -0.6606
      steer_vel_min: 0.05
      talk_stuck_range: 0.0125
      talk_push_stuck: true
      talk_push_min_dist: 0.1
  git_commit: 7e2f19801df80a36c84f81abd2f56c020b586c19
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_latch/transport_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9666666666666667
    rollout_reward1: -40.20142214400855
    fit_loss: 0.050059929490089417
    val_success: 0.73
    val_reward1: -41.82233482355295
    val_error: 0.08869927279466465
    val_talk: 0.2153999999999999
    wall_s: 327.6
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8633333333333333
    rollout_reward1: -41.03038439740292
    fit_loss: 0.03675144165754318
    val_success: 0.88
    val_reward1: -39.60723073649009
    val_error: 0.05503523797852738
    val_talk: 0.21396666666666658
    wall_s: 652.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.92
    rollout_reward1: -41.15933580106335
    fit_loss: 0.0757196769118309
    val_success: 0.87
    val_reward1: -40.24025547261132
    val_error: 0.05274338178569521
    val_talk: 0.20213333333333325
    wall_s: 979.4
