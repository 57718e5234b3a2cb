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
  - 0.021153463050723076
  - 0.002659592544659972
  - -0.008972877636551857
  - 0.03820914402604103
  - -0.00023157516261562705
  - 0.0010045698145404458
  - 0.17885331809520721
  - -0.012102469801902771
  - 0.08256814628839493
  - 1.322105050086975
  - 0.01590813137590885
  - 0.003506068140268326
  std:
  - 0.3213759958744049
  - 0.253688782453537
  - 0.720439076423645
  - 0.1069432720541954
  - 0.04152986407279968
  - 0.1612020879983902
  - 0.2959997355937958
  - 0.3607499897480011
  - 0.7088406682014465
  - 3.177208185195923
  - 0.9065797328948975
  - 0.5244370698928833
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 1 --run-dir runs/sweeps/transport_dagger_v3/transport_ours_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig --randomize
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
  wall_time_s: 1572.6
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
  run_dir: runs/sweeps/transport_dagger_v3/transport_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9066666666666666
    rollout_reward1: -41.283634471924664
    fit_loss: 0.03135034814476967
    val_success: 0.76
    val_reward1: -44.87293017726959
    val_error: 0.10848384849504175
    val_talk: 0.11316666666666665
    wall_s: 533.8
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8466666666666667
    rollout_reward1: -44.956040044538675
    fit_loss: 0.05635847523808479
    val_success: 0.84
    val_reward1: -42.85344001623983
    val_error: 0.06582725009805791
    val_talk: 0.09689999999999996
    wall_s: 1057.2
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8733333333333333
    rollout_reward1: -40.6259284965568
    fit_loss: 0.07402355223894119
    val_success: 0.84
    val_reward1: -43.65298451487304
    val_error: 0.09366130779848003
    val_talk: 0.08466666666666661
    wall_s: 1572.3
