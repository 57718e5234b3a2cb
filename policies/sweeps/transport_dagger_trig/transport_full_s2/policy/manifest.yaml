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
  - -0.03030974604189396
  - 0.004065670073032379
  - 0.015221410430967808
  - 0.03668397665023804
  - -0.00019065223750658333
  - -0.0007084477692842484
  - 0.19800828397274017
  - -0.01434287428855896
  - 0.06420296430587769
  - 1.175018310546875
  - -0.022393370047211647
  - 0.0032369615510106087
  std:
  - 0.3201824724674225
  - 0.23724845051765442
  - 0.742967963218689
  - 0.1060878112912178
  - 0.03136623650789261
  - 0.1399487555027008
  - 0.27524587512016296
  - 0.34144553542137146
  - 0.6870555877685547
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
  command: python -m etcc_training.dagger --task transport --scheme full --seed 2 --run-dir runs/sweeps/transport_dagger_trig/transport_full_s2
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
  wall_time_s: 934.5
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
  git_commit: a0a921530ee0e574b7b809c1cd09654a75a29a23
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_trig/transport_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.96
    rollout_reward1: -39.318059433521505
    fit_loss: 0.047492992132902145
    val_success: 0.71
    val_reward1: -46.672941690651996
    val_error: 0.11581611673282904
    val_talk: 0.14836666666666662
    wall_s: 306.1
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8366666666666667
    rollout_reward1: -44.936472751909086
    fit_loss: 0.07684098929166794
    val_success: 0.69
    val_reward1: -47.81121626627475
    val_error: 0.14394360332437428
    val_talk: 0.1155333333333333
    wall_s: 622.0
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7633333333333333
    rollout_reward1: -46.54974365199119
    fit_loss: 0.09837482869625092
    val_success: 0.71
    val_reward1: -49.049972454935
    val_error: 0.15016398654389684
    val_talk: 0.11143333333333329
    wall_s: 934.5
