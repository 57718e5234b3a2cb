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
  - -0.03030974604189396
  - 0.004065670073032379
  - 0.0
  - 0.03668397665023804
  - -0.00019065223750658333
  - -0.0007084477692842484
  - 0.19800828397274017
  - -0.01434287428855896
  - 0.027085455134510994
  - 1.175018310546875
  - -0.022393370047211647
  - 0.0032369615510106087
  std:
  - 0.3201824724674225
  - 0.23724845051765442
  - 0.01003333367407322
  - 0.1060878112912178
  - 0.03136623650789261
  - 0.1399487555027008
  - 0.27524587512016296
  - 0.34144553542137146
  - 1.7180650234222412
  - 2.336587429046631
  - 1.266550898551941
  - 0.36941057443618774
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
  command: python -m etcc_agent.training.dagger --task transport --scheme full --seed 2 --run-dir runs/sweeps/transport_dagger/transport_full_s2
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 2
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
  wall_time_s: 813.5
  seed: 2
  train_world_seeds:
  - 20000000
  - 20001499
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
  run_dir: runs/sweeps/transport_dagger/transport_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.96
    rollout_reward1: -39.318059433521505
    fit_loss: 0.1593683660030365
    val_success: 0.57
    val_reward1: -51.81851963588968
    val_error: 0.1757546334048351
    val_talk: 0.11243333333333329
    wall_s: 141.8
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7166666666666667
    rollout_reward1: -47.96159582656382
    fit_loss: 0.23016229271888733
    val_success: 0.65
    val_reward1: -49.666008402465
    val_error: 0.1593886963337027
    val_talk: 0.10963333333333328
    wall_s: 274.3
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7133333333333334
    rollout_reward1: -48.15792211976818
    fit_loss: 0.2316797971725464
    val_success: 0.69
    val_reward1: -51.64038611362846
    val_error: 0.17110992466958674
    val_talk: 0.11389999999999995
    wall_s: 417.0
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.69
    rollout_reward1: -49.408469669627976
    fit_loss: 0.24570338428020477
    val_success: 0.63
    val_reward1: -52.087404944379934
    val_error: 0.19038806685945633
    val_talk: 0.11516666666666658
    wall_s: 598.6
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.6833333333333333
    rollout_reward1: -49.10467588665694
    fit_loss: 0.20722496509552002
    val_success: 0.69
    val_reward1: -47.666748250893335
    val_error: 0.12830084528980462
    val_talk: 0.11863333333333324
    wall_s: 813.5
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_dagger --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-15 23:25:12'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.172295
  C: 600.0
  success: 0.675
  P: 8.204741
