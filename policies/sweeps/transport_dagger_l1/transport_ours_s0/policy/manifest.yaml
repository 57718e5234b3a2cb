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
  method: dagger
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 0 --run-dir runs/sweeps/transport_dagger_l1/transport_ours_s0
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --loss l1 --layout ego_trig --teacher-set
    follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492
    steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342
    standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
    stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 2
    randomization: false
    seed: 0
    obs_layout: ego_trig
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
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 900
  env_steps: 135000
  gradient_updates: 48000
  wall_time_s: 992.9
  seed: 0
  n_agents:
  - 2
  train_world_seeds:
  - 0
  - 899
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
  git_commit: 34cbe9627f2d70549b42d3368015fe91b752ab7d
  selected_iteration: 2
  select: last
  fit_loss: l1
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_l1/transport_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.98
    rollout_reward1: -38.8693156651234
    fit_loss: 0.2992212176322937
    val_success: 0.89
    val_reward1: -40.618329456469134
    val_error: 0.04890840866804
    val_talk: 0.0
    wall_s: 348.1
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.95
    rollout_reward1: -38.94883797243871
    fit_loss: 0.2799326777458191
    val_success: 0.84
    val_reward1: -41.22800216156958
    val_error: 0.07501618165776215
    val_talk: 0.0
    wall_s: 677.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.9166666666666666
    rollout_reward1: -40.05081688748329
    fit_loss: 0.28049105405807495
    val_success: 0.89
    val_reward1: -38.988559743543526
    val_error: 0.046108986675236746
    val_talk: 0.0
    wall_s: 992.7
