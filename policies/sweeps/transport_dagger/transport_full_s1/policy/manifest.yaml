format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego
  layout:
  - e_fwd
  - e_left
  - e_yaw
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  mean:
  - -0.022079987451434135
  - 0.0024494179524481297
  - 0.0
  - 0.037113457918167114
  - 0.00010823613411048427
  - -0.0025053336285054684
  - 0.1967608481645584
  - -0.005853777285665274
  - 0.00044699248974211514
  - 1.183979868888855
  - 0.008895871229469776
  - -0.015410029329359531
  std:
  - 0.32008129358291626
  - 0.2495839148759842
  - 0.01003333367407322
  - 0.10727380961179733
  - 0.03162512928247452
  - 0.13393980264663696
  - 0.27707239985466003
  - 0.3431556522846222
  - 1.7039319276809692
  - 2.37982439994812
  - 1.2806710004806519
  - 0.36785396933555603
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
  command: python -m etcc_agent.training.dagger --task transport --scheme full --seed 1 --run-dir runs/sweeps/transport_dagger/transport_full_s1
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 1
    obs_layout: ego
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
  episodes: 1500
  env_steps: 225000
  gradient_updates: 30000
  wall_time_s: 843.0
  seed: 1
  train_world_seeds:
  - 10000000
  - 10001499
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
      reverse_deg: 45.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.12
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 45.0
  git_commit: unknown
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.95
    rollout_reward1: -41.12016422919199
    fit_loss: 0.20695357024669647
    val_success: 0.55
    val_reward1: -52.8359025770965
    val_error: 0.1922151872182676
    val_talk: 0.11219999999999995
    wall_s: 193.7
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7566666666666667
    rollout_reward1: -45.66615761970266
    fit_loss: 0.1887473165988922
    val_success: 0.55
    val_reward1: -52.72215598900803
    val_error: 0.20514305658683313
    val_talk: 0.11559999999999997
    wall_s: 378.1
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.65
    rollout_reward1: -52.60154467195332
    fit_loss: 0.24674849212169647
    val_success: 0.65
    val_reward1: -50.74768124663783
    val_error: 0.16140885091570667
    val_talk: 0.1323333333333333
    wall_s: 574.3
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.6533333333333333
    rollout_reward1: -51.82218706542503
    fit_loss: 0.2863897383213043
    val_success: 0.61
    val_reward1: -51.210504615291484
    val_error: 0.1768654192174464
    val_talk: 0.12736666666666663
    wall_s: 733.9
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.5833333333333334
    rollout_reward1: -57.29322750886456
    fit_loss: 0.2450656145811081
    val_success: 0.63
    val_reward1: -54.23717121345007
    val_error: 0.20547369349920963
    val_talk: 0.12436666666666664
    wall_s: 843.0
