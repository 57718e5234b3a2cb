format: etcc-policy-1
task: transport
scheme: nocom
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
  - 0.01189141534268856
  - 0.0022022216580808163
  - 0.004852378740906715
  - 0.03808124363422394
  - 4.5880049583502114e-05
  - 0.0011933394707739353
  - 0.16267241537570953
  - -0.012527165934443474
  - 0.042766034603118896
  - 1.3909317255020142
  - 0.03175550326704979
  - 0.009054955095052719
  std:
  - 0.3134612441062927
  - 0.23645572364330292
  - 0.7369183301925659
  - 0.10823485255241394
  - 0.028333131223917007
  - 0.14858265221118927
  - 0.2872419059276581
  - 0.3536883592605591
  - 0.6953738331794739
  - 3.2784781455993652
  - 0.8269205689430237
  - 0.5129265189170837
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 2 --run-dir runs/sweeps/transport_dagger_v4/transport_nocom_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig --teacher-set follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 2
    randomization: false
    seed: 2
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
  wall_time_s: 957.8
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
  git_commit: c7594436ba0a68c80b06d9ad823622d2e85e2693
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_v4/transport_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9866666666666667
    rollout_reward1: -37.65024294217224
    fit_loss: 0.03154928609728813
    val_success: 0.79
    val_reward1: -42.360982368928035
    val_error: 0.08534746198831282
    val_talk: 0.10839999999999994
    wall_s: 311.7
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8633333333333333
    rollout_reward1: -42.641719549784746
    fit_loss: 0.0666036307811737
    val_success: 0.86
    val_reward1: -42.36947946520139
    val_error: 0.07152585610070097
    val_talk: 0.10689999999999993
    wall_s: 632.7
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.9233333333333333
    rollout_reward1: -39.88678762670909
    fit_loss: 0.08138598501682281
    val_success: 0.86
    val_reward1: -41.77637467664776
    val_error: 0.07587658492825722
    val_talk: 0.10446666666666662
    wall_s: 957.6
