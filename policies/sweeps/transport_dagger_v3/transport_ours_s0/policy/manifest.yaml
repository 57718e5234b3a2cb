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
  - 0.01579924114048481
  - 0.0006643061642535031
  - -0.008976786397397518
  - 0.039202526211738586
  - 0.00043008106877096
  - 0.0034753475338220596
  - 0.17432726919651031
  - 0.006621597800403833
  - 0.08488603681325912
  - 1.4702517986297607
  - 0.0053899469785392284
  - 0.02526772767305374
  std:
  - 0.3258615732192993
  - 0.2541033625602722
  - 0.7197443246841431
  - 0.10752231627702713
  - 0.03874661400914192
  - 0.1662931740283966
  - 0.2972438931465149
  - 0.36145979166030884
  - 0.7092687487602234
  - 3.3167128562927246
  - 0.9438472390174866
  - 0.5470128059387207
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 0 --run-dir runs/sweeps/transport_dagger_v3/transport_ours_s0
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig --randomize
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
  wall_time_s: 987.7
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
  git_commit: d6bf7fa081f411ab15128bc7e900fcfbf3e54a41
  selected_iteration: 2
  select: last
  randomization:
    mass_scale:
    - 0.7
    - 1.3
    moment_scale:
    - 0.7
    - 1.3
    ground_friction_scale:
    - 0.6
    - 1.3
    contact_friction_scale:
    - 0.7
    - 1.3
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_v3/transport_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9066666666666666
    rollout_reward1: -41.92427644544932
    fit_loss: 0.046489156782627106
    val_success: 0.79
    val_reward1: -46.390207201084486
    val_error: 0.10818518962372198
    val_talk: 0.1003333333333333
    wall_s: 307.8
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.85
    rollout_reward1: -42.02593488349963
    fit_loss: 0.05177341774106026
    val_success: 0.82
    val_reward1: -42.920411171701716
    val_error: 0.07869402327342695
    val_talk: 0.08276666666666664
    wall_s: 647.5
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.9
    rollout_reward1: -41.83686687818562
    fit_loss: 0.07257910072803497
    val_success: 0.87
    val_reward1: -43.376160771331655
    val_error: 0.06951758603336575
    val_talk: 0.07599999999999996
    wall_s: 987.5
