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
  - 0.0042947521433234215
  - 0.0031321141868829727
  - 0.0052406275644898415
  - 0.03695347160100937
  - -8.178129064617679e-05
  - 0.0009270400041714311
  - 0.1615358293056488
  - -0.014780659228563309
  - 0.052034519612789154
  - 1.1718192100524902
  - -0.01754411682486534
  - 0.002162103308364749
  - -0.012266666628420353
  std:
  - 0.3155103623867035
  - 0.23964472115039825
  - 0.7333351969718933
  - 0.10483140498399734
  - 0.02991541661322117
  - 0.14041857421398163
  - 0.2880651652812958
  - 0.3540773391723633
  - 0.6985137462615967
  - 2.302000045776367
  - 1.2435526847839355
  - 0.361689031124115
  - 0.36531609296798706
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 2 --run-dir runs/sweeps/transport_dagger_latch/transport_full_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig_latch --teacher-set
    follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492
    steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342
    standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
    stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 2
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
  wall_time_s: 1046.9
  seed: 2
  n_agents:
  - 2
  train_world_seeds:
  - 20000000
  - 20000899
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
  git_commit: 5fea0a5f39f71e0cabd13504cd95daabfccce208
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_latch/transport_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.97
    rollout_reward1: -38.41890182085342
    fit_loss: 0.033532943576574326
    val_success: 0.71
    val_reward1: -43.43814212020127
    val_error: 0.10432786573213321
    val_talk: 0.2367666666666666
    wall_s: 370.0
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.82
    rollout_reward1: -43.21261203097094
    fit_loss: 0.04295382648706436
    val_success: 0.78
    val_reward1: -43.09748304206927
    val_error: 0.08827070725991923
    val_talk: 0.24476666666666663
    wall_s: 706.0
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8866666666666667
    rollout_reward1: -41.22197306495855
    fit_loss: 0.07978980243206024
    val_success: 0.86
    val_reward1: -40.50235934809418
    val_error: 0.045240655102816475
    val_talk: 0.21523333333333328
    wall_s: 1046.6
