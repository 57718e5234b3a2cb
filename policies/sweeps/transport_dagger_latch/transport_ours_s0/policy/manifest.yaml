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
  - 0.003759493352845311
  - -0.0012388280592858791
  - 0.0035653344821184874
  - 0.03834763169288635
  - 5.309994230628945e-05
  - -0.001741949119605124
  - 0.158203125
  - 0.002595072379335761
  - 0.0541827566921711
  - 1.2229095697402954
  - -0.005481166299432516
  - -0.018266012892127037
  - 0.007777777966111898
  std:
  - 0.32478299736976624
  - 0.25056084990501404
  - 0.7363367676734924
  - 0.10831397771835327
  - 0.028266293928027153
  - 0.13411913812160492
  - 0.2918190062046051
  - 0.35397499799728394
  - 0.6951907873153687
  - 2.8813586235046387
  - 1.1752268075942993
  - 0.43323206901550293
  - 0.3724692463874817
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 0 --run-dir runs/sweeps/transport_dagger_latch/transport_ours_s0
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
    seed: 0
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
  wall_time_s: 1010.4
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
      talk_push_stuck: true
      talk_push_min_dist: 0.1
  git_commit: e6928b9fff678e1d9f4b040904b64c38c04c1a05
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_latch/transport_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9566666666666667
    rollout_reward1: -39.58942911483759
    fit_loss: 0.042683474719524384
    val_success: 0.76
    val_reward1: -42.9470155006046
    val_error: 0.08925141576287147
    val_talk: 0.22516666666666654
    wall_s: 340.5
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8733333333333333
    rollout_reward1: -41.88389663650776
    fit_loss: 0.05195928364992142
    val_success: 0.89
    val_reward1: -40.07976177691856
    val_error: 0.05388475575682308
    val_talk: 0.22436666666666652
    wall_s: 676.3
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8966666666666666
    rollout_reward1: -41.381658145577916
    fit_loss: 0.07498908042907715
    val_success: 0.89
    val_reward1: -39.81025269380191
    val_error: 0.0458005946045339
    val_talk: 0.21259999999999987
    wall_s: 1010.1
