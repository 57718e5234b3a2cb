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
  - -0.012310726568102837
  - 0.0004474114393815398
  - 0.012687010690569878
  - 0.038445811718702316
  - -0.00014691863907501101
  - 0.0007348175277002156
  - 0.19819767773151398
  - 0.0052039120346307755
  - 0.08281610161066055
  - 1.3609132766723633
  - -0.005090600810945034
  - -0.0065580555237829685
  std:
  - 0.32263126969337463
  - 0.2465539276599884
  - 0.7467584609985352
  - 0.10920152813196182
  - 0.031505536288022995
  - 0.14820575714111328
  - 0.28552600741386414
  - 0.34221118688583374
  - 0.6809452176094055
  - 3.421314001083374
  - 0.8510366082191467
  - 0.5196995735168457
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 0 --run-dir runs/sweeps/transport_dagger_trig/transport_ours_s0
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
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
  wall_time_s: 1579.5
  seed: 0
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.93
    rollout_reward1: -40.02324980449384
    fit_loss: 0.0478362999856472
    val_success: 0.72
    val_reward1: -45.908145202943345
    val_error: 0.11563796799954805
    val_talk: 0.12936666666666663
    wall_s: 404.2
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8433333333333334
    rollout_reward1: -43.712525207359725
    fit_loss: 0.06917119771242142
    val_success: 0.84
    val_reward1: -43.30978650036836
    val_error: 0.08871920644740955
    val_talk: 0.12333333333333327
    wall_s: 930.8
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7933333333333333
    rollout_reward1: -44.62031961006397
    fit_loss: 0.06088967248797417
    val_success: 0.73
    val_reward1: -47.18273129168213
    val_error: 0.12297571872453304
    val_talk: 0.11456666666666658
    wall_s: 1579.5
