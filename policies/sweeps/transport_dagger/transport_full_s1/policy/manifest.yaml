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
  - -0.018108181655406952
  - 0.0018866431200876832
  - 0.0
  - 0.03118845634162426
  - -7.682058640057221e-05
  - -0.0008968857582658529
  - 0.16717416048049927
  - 0.000560309155844152
  - -0.0028550063725560904
  - 1.0896495580673218
  - -0.007854950614273548
  - -0.010739686898887157
  std:
  - 0.34556788206100464
  - 0.2760181128978729
  - 0.01003333367407322
  - 0.09946724027395248
  - 0.028296872973442078
  - 0.13348516821861267
  - 0.2851179838180542
  - 0.3730134963989258
  - 1.739638090133667
  - 2.3136980533599854
  - 1.2218385934829712
  - 0.3514244258403778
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
  wall_time_s: 805.8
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
      k_heading: 3.0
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
      talk_range: 0.45
  git_commit: c3795fa108f1ce9e43e14aaa8aab91bc6c12b1e6
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    rollout_success: 0.7166666666666667
    fit_loss: 0.13125252723693848
    val_success: 0.47
    wall_s: 234.4
  - iteration: 1
    beta: 0.5
    samples: 180000
    rollout_success: 0.63
    fit_loss: 0.16000792384147644
    val_success: 0.49
    wall_s: 455.4
  - iteration: 2
    beta: 0.25
    samples: 270000
    rollout_success: 0.58
    fit_loss: 0.18725305795669556
    val_success: 0.56
    wall_s: 629.9
  - iteration: 3
    beta: 0.125
    samples: 360000
    rollout_success: 0.49333333333333335
    fit_loss: 0.16085180640220642
    val_success: 0.56
    wall_s: 718.1
  - iteration: 4
    beta: 0.0625
    samples: 450000
    rollout_success: 0.5566666666666666
    fit_loss: 0.19591113924980164
    val_success: 0.54
    wall_s: 805.8
