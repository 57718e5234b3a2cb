format: etcc-policy-1
task: transport
scheme: nocom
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
  - -0.014007396064698696
  - 0.0006656189216300845
  - 0.0
  - 0.03134557604789734
  - -0.0001449461851734668
  - -0.0009184289956465364
  - 0.17024172842502594
  - 0.002501854207366705
  - 0.020166685804724693
  - 1.3259148597717285
  - -0.008933042176067829
  - -0.010412381030619144
  std:
  - 0.34592220187187195
  - 0.2758907377719879
  - 0.01003333367407322
  - 0.09995703399181366
  - 0.026716165244579315
  - 0.1447504609823227
  - 0.286673367023468
  - 0.3702288269996643
  - 1.7370647192001343
  - 3.3953535556793213
  - 0.6853313446044922
  - 0.4999421238899231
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
  command: python -m etcc_agent.training.dagger --task transport --scheme nocom --seed 1 --run-dir runs/sweeps/transport_dagger/transport_nocom_s1
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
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
  wall_time_s: 607.7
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
  git_commit: ce1328f3d03cab5d995f335217f974c132f6ec13
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    rollout_success: 0.7166666666666667
    fit_loss: 0.15854701399803162
    val_success: 0.41
    wall_s: 90.3
  - iteration: 1
    beta: 0.5
    samples: 180000
    rollout_success: 0.59
    fit_loss: 0.18038533627986908
    val_success: 0.47
    wall_s: 194.3
  - iteration: 2
    beta: 0.25
    samples: 270000
    rollout_success: 0.5866666666666667
    fit_loss: 0.2029496431350708
    val_success: 0.53
    wall_s: 319.3
  - iteration: 3
    beta: 0.125
    samples: 360000
    rollout_success: 0.5333333333333333
    fit_loss: 0.17190119624137878
    val_success: 0.52
    wall_s: 472.2
  - iteration: 4
    beta: 0.0625
    samples: 450000
    rollout_success: 0.5833333333333334
    fit_loss: 0.13769681751728058
    val_success: 0.51
    wall_s: 607.7
