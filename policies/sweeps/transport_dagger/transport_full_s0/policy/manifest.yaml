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
  - -0.01459401473402977
  - -0.0006191986030898988
  - 0.0
  - 0.031905416399240494
  - -0.00012008173507638276
  - 0.00017321293125860393
  - 0.162786602973938
  - 0.004531999584287405
  - 0.046644531190395355
  - 1.1034948825836182
  - 0.013777872547507286
  - -0.013673175126314163
  std:
  - 0.35125163197517395
  - 0.2719614505767822
  - 0.01003333367407322
  - 0.09977107495069504
  - 0.029670771211385727
  - 0.13899536430835724
  - 0.287700891494751
  - 0.3735199570655823
  - 1.7366169691085815
  - 2.3432931900024414
  - 1.2532496452331543
  - 0.3501647710800171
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
  command: python -m etcc_agent.training.dagger --task transport --scheme full --seed 0 --run-dir runs/sweeps/transport_dagger/transport_full_s0
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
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
  wall_time_s: 973.7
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
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.45
  git_commit: ef5bea7881516c6abefcbc9b38eb63539fd0e0bb
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    rollout_success: 0.7533333333333333
    fit_loss: 0.18490386009216309
    val_success: 0.37
    wall_s: 138.4
  - iteration: 1
    beta: 0.5
    samples: 180000
    rollout_success: 0.5966666666666667
    fit_loss: 0.17973223328590393
    val_success: 0.46
    wall_s: 281.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    rollout_success: 0.55
    fit_loss: 0.15742288529872894
    val_success: 0.51
    wall_s: 439.6
  - iteration: 3
    beta: 0.125
    samples: 360000
    rollout_success: 0.5333333333333333
    fit_loss: 0.14849430322647095
    val_success: 0.53
    wall_s: 680.3
  - iteration: 4
    beta: 0.0625
    samples: 450000
    rollout_success: 0.5433333333333333
    fit_loss: 0.1773276925086975
    val_success: 0.5
    wall_s: 973.7
