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
  - 0.010435039177536964
  - 0.0017898151418194175
  - -0.011435503140091896
  - 0.038737859576940536
  - 0.00029014519532211125
  - 0.0018151352414861321
  - 0.1717134267091751
  - -0.006403536070138216
  - 0.050736892968416214
  - 1.3930824995040894
  - 0.005179964937269688
  - 0.0021581179462373257
  std:
  - 0.317424476146698
  - 0.24932019412517548
  - 0.7429867386817932
  - 0.10878327488899231
  - 0.029199719429016113
  - 0.14047865569591522
  - 0.27804166078567505
  - 0.3467074930667877
  - 0.6882517337799072
  - 3.251598596572876
  - 0.8679183721542358
  - 0.48908308148384094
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 1 --run-dir runs/sweeps/transport_dagger_v4/transport_ours_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig --teacher-set follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 2
    randomization: false
    seed: 1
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
    bc_loss: mse
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 900
  env_steps: 135000
  gradient_updates: 48000
  wall_time_s: 1433.3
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
  git_commit: 963db721217689e8a5a9d8fd3b911863f453aa66
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_v4/transport_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.98
    rollout_reward1: -39.88547864548534
    fit_loss: 0.030936062335968018
    val_success: 0.83
    val_reward1: -41.935025759571545
    val_error: 0.07780321750983003
    val_talk: 0.11136666666666657
    wall_s: 431.1
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8866666666666667
    rollout_reward1: -40.60426690080242
    fit_loss: 0.06376437097787857
    val_success: 0.87
    val_reward1: -40.5546579461825
    val_error: 0.05816319183176397
    val_talk: 0.11053333333333326
    wall_s: 1084.1
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.92
    rollout_reward1: -41.33545829871589
    fit_loss: 0.05703679844737053
    val_success: 0.9
    val_reward1: -39.955939074915555
    val_error: 0.05205813384845018
    val_talk: 0.10416666666666659
    wall_s: 1433.1
