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
  - 0.01199664082378149
  - -0.0012197395553812385
  - -0.004584158305078745
  - 0.03872295841574669
  - 3.2413023291155696e-05
  - -0.00192827801220119
  - 0.1646069586277008
  - 0.003654698608443141
  - 0.04993830993771553
  - 1.3969299793243408
  - -0.0033872262574732304
  - -0.011141518130898476
  std:
  - 0.32146063446998596
  - 0.24739153683185577
  - 0.7393327355384827
  - 0.10914621502161026
  - 0.028794102370738983
  - 0.13996432721614838
  - 0.28576231002807617
  - 0.3524186313152313
  - 0.6923187971115112
  - 3.3027117252349854
  - 0.8093358278274536
  - 0.477948397397995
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 0 --run-dir runs/sweeps/transport_dagger_v4/transport_nocom_s0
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
  wall_time_s: 1431.2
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
  git_commit: 963db721217689e8a5a9d8fd3b911863f453aa66
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_v4/transport_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.98
    rollout_reward1: -38.76601400501694
    fit_loss: 0.03668387979269028
    val_success: 0.84
    val_reward1: -40.85188201436287
    val_error: 0.0703776106854296
    val_talk: 0.10283333333333328
    wall_s: 425.2
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.9266666666666666
    rollout_reward1: -39.32441378582008
    fit_loss: 0.043492309749126434
    val_success: 0.92
    val_reward1: -39.29295808936572
    val_error: 0.04850271370289423
    val_talk: 0.09803333333333328
    wall_s: 1075.5
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8833333333333333
    rollout_reward1: -40.908491104944005
    fit_loss: 0.05786895379424095
    val_success: 0.89
    val_reward1: -40.11571454009474
    val_error: 0.05368182237588132
    val_talk: 0.10656666666666663
    wall_s: 1431.0
