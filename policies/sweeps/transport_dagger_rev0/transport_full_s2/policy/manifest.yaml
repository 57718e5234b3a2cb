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
  - 0.005919090937823057
  - 0.0017791388090699911
  - 0.009827639907598495
  - 0.03733818605542183
  - 9.375972877023742e-05
  - -0.000550124968867749
  - 0.19178082048892975
  - -0.013262123800814152
  - 0.06988731771707535
  - 1.1783033609390259
  - -0.0053018080070614815
  - -0.00420648418366909
  std:
  - 0.31989362835884094
  - 0.2440166175365448
  - 0.7364113330841064
  - 0.10675111413002014
  - 0.03217412158846855
  - 0.13818247616291046
  - 0.28149929642677307
  - 0.3429282009601593
  - 0.693626880645752
  - 2.3026723861694336
  - 1.2822644710540771
  - 0.3635551333427429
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 2 --run-dir runs/sweeps/transport_dagger_rev0/transport_full_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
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
  wall_time_s: 1068.3
  seed: 2
  train_world_seeds:
  - 20000000
  - 20000899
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
  git_commit: 1f9ca4b180121fd5e930f2fc4b9ebc6537f15b21
  selected_iteration: 2
  select: last
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_rev0/transport_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -40.017860918751055
    fit_loss: 0.027385294437408447
    val_success: 0.72
    val_reward1: -46.90712017666511
    val_error: 0.13604441172824697
    val_talk: 0.09733333333333327
    wall_s: 344.3
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8133333333333334
    rollout_reward1: -45.45882399678912
    fit_loss: 0.05569762364029884
    val_success: 0.8
    val_reward1: -44.048010048596325
    val_error: 0.0774580042202774
    val_talk: 0.08336666666666663
    wall_s: 702.8
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8766666666666667
    rollout_reward1: -42.55156603523476
    fit_loss: 0.0819578692317009
    val_success: 0.86
    val_reward1: -43.60371438815824
    val_error: 0.07018809810800408
    val_talk: 0.08483333333333329
    wall_s: 1068.3
