format: etcc-policy-1
task: transport
scheme: ours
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
  - -0.015155541710555553
  - -0.0016151261515915394
  - 0.0
  - 0.03179880604147911
  - -9.891560330288485e-05
  - -0.0004073387826792896
  - 0.16336262226104736
  - 0.004843572154641151
  - 0.034604743123054504
  - 1.0971499681472778
  - 0.012509840540587902
  - -0.015113074332475662
  std:
  - 0.3508766293525696
  - 0.2723238468170166
  - 0.01003333367407322
  - 0.09984538704156876
  - 0.029184652492403984
  - 0.13843202590942383
  - 0.28545454144477844
  - 0.3715914487838745
  - 1.7403063774108887
  - 2.4107553958892822
  - 1.273256778717041
  - 0.39176270365715027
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
  command: python -m etcc_agent.training.dagger --scheme ours --iterations 4 --episodes 300 --fit-steps
    6000 --run-dir /work/runs/transport_dagger256_ours_s0
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 0
    randomization: false
    seed: 0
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
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 1500
  env_steps: 225000
  gradient_updates: 30000
  wall_time_s: 915.9
  seed: 0
  train_world_seeds:
  - 0
  - 1499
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
      touch_gap: 0.02
      talk_range: 0.45
  git_commit: f7e2fdcea9025c6af2b2016dd2d8307aeea9c37a
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: /work/runs/transport_dagger256_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    rollout_success: 0.75
    fit_loss: 0.16412781178951263
    val_success: 0.39
    wall_s: 221.1
  - iteration: 1
    beta: 0.5
    samples: 180000
    rollout_success: 0.55
    fit_loss: 0.19896258413791656
    val_success: 0.48
    wall_s: 421.2
  - iteration: 2
    beta: 0.25
    samples: 270000
    rollout_success: 0.55
    fit_loss: 0.18202577531337738
    val_success: 0.53
    wall_s: 592.6
  - iteration: 3
    beta: 0.125
    samples: 360000
    rollout_success: 0.5533333333333333
    fit_loss: 0.2063530683517456
    val_success: 0.54
    wall_s: 750.2
  - iteration: 4
    beta: 0.0625
    samples: 450000
    rollout_success: 0.61
    fit_loss: 0.1450170874595642
    val_success: 0.67
    wall_s: 915.9
