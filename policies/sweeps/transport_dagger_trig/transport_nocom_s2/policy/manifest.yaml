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
  - -0.02445380389690399
  - 0.00243886886164546
  - 0.018121330067515373
  - 0.03782176598906517
  - 4.8895119107328355e-05
  - -0.00024227396352216601
  - 0.20691509544849396
  - -0.012860418297350407
  - 0.07511617988348007
  - 1.3262320756912231
  - 0.005177345592528582
  - 0.004832014441490173
  std:
  - 0.31723418831825256
  - 0.2324855625629425
  - 0.7400831580162048
  - 0.10872505605220795
  - 0.029864951968193054
  - 0.14932072162628174
  - 0.2796899974346161
  - 0.33641958236694336
  - 0.6889755129814148
  - 3.3333117961883545
  - 0.8194026350975037
  - 0.5101343393325806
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 2 --run-dir runs/sweeps/transport_dagger_trig/transport_nocom_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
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
  wall_time_s: 946.4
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.97
    rollout_reward1: -38.33645868968473
    fit_loss: 0.03219298645853996
    val_success: 0.69
    val_reward1: -46.1764852799169
    val_error: 0.12964973569128424
    val_talk: 0.1258666666666666
    wall_s: 307.7
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7933333333333333
    rollout_reward1: -44.87396766499755
    fit_loss: 0.05822664126753807
    val_success: 0.7
    val_reward1: -46.96935735770797
    val_error: 0.14095024391175082
    val_talk: 0.13559999999999997
    wall_s: 624.9
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7533333333333333
    rollout_reward1: -45.93298975641716
    fit_loss: 0.08146515488624573
    val_success: 0.72
    val_reward1: -46.68073831274856
    val_error: 0.14001668712727136
    val_talk: 0.11763333333333328
    wall_s: 946.4
