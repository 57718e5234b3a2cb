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
  - 0.007400468457490206
  - 0.0022970226127654314
  - -0.010954623110592365
  - 0.03718746826052666
  - 7.570348316221498e-06
  - -0.0008155609248206019
  - 0.19635213911533356
  - 0.0014169560745358467
  - 0.049695372581481934
  - 1.144631266593933
  - 0.012590907514095306
  - -0.007753883022814989
  std:
  - 0.3192399740219116
  - 0.25281208753585815
  - 0.7438444495201111
  - 0.10426733642816544
  - 0.03157450631260872
  - 0.12985727190971375
  - 0.27192410826683044
  - 0.33711597323417664
  - 0.6874088644981384
  - 2.3282620906829834
  - 1.2450703382492065
  - 0.3515140414237976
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 1 --run-dir runs/sweeps/transport_dagger_rev1/transport_full_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig --teacher-set follow_partner_edge=true
    stuck_speed=0.1 steer_vel_gain=-0.5
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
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
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 900
  env_steps: 135000
  gradient_updates: 48000
  wall_time_s: 1216.0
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
      k_heading: 5.0
      turn_deg: 90.0
      hold_deg: 90.0
      cone_deg: 20.0
      steer_gain: 2.0
      steer_max: 0.3
      k_lateral: 2.0
      reverse_deg: 0.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.09
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 45.0
      route: 0
      route_margin: .inf
      back_taper_deg: 0.0
      partner_locate: true
      follow_partner_edge: true
      stuck_speed: 0.1
      steer_vel_gain: -0.5
      steer_vel_min: 0.05
      talk_stuck_range: 0.0
  git_commit: 231d307ac5e56a8f5963d12a3c6a6b38d71a48a0
  selected_iteration: 2
  select: last
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_rev1/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.92
    rollout_reward1: -40.9189285688102
    fit_loss: 0.03703965246677399
    val_success: 0.79
    val_reward1: -42.91651905662142
    val_error: 0.07869332232869629
    val_talk: 0.11326666666666661
    wall_s: 430.5
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8533333333333334
    rollout_reward1: -41.9974767553218
    fit_loss: 0.05067478492856026
    val_success: 0.78
    val_reward1: -43.946938464883125
    val_error: 0.10023022557686324
    val_talk: 0.0770333333333333
    wall_s: 828.7
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.86
    rollout_reward1: -43.40627169214749
    fit_loss: 0.055073611438274384
    val_success: 0.85
    val_reward1: -42.140913328336204
    val_error: 0.07091803990574873
    val_talk: 0.06703333333333332
    wall_s: 1215.8
