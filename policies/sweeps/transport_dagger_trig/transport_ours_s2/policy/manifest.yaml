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
  - -0.024430666118860245
  - 0.002578567946329713
  - 0.01948375627398491
  - 0.03778823837637901
  - 4.330851879785769e-05
  - -0.00025798979913815856
  - 0.20697784423828125
  - -0.011372445151209831
  - 0.07378579676151276
  - 1.3023066520690918
  - 0.012522269040346146
  - 0.004271385259926319
  std:
  - 0.317265123128891
  - 0.23265574872493744
  - 0.7396063208580017
  - 0.10871576517820358
  - 0.029842432588338852
  - 0.14943140745162964
  - 0.2797786295413971
  - 0.3363451063632965
  - 0.6895959377288818
  - 3.2770798206329346
  - 0.8386999368667603
  - 0.5027467012405396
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 2 --run-dir runs/sweeps/transport_dagger_trig/transport_ours_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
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
  wall_time_s: 948.5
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9633333333333334
    rollout_reward1: -38.39188437823072
    fit_loss: 0.038854144513607025
    val_success: 0.79
    val_reward1: -44.76582843660567
    val_error: 0.10664072428865197
    val_talk: 0.13843333333333324
    wall_s: 311.9
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.77
    rollout_reward1: -45.53975569369357
    fit_loss: 0.07062308490276337
    val_success: 0.75
    val_reward1: -44.792232926464685
    val_error: 0.10900555927325878
    val_talk: 0.12886666666666657
    wall_s: 625.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7966666666666666
    rollout_reward1: -45.2872561093639
    fit_loss: 0.07710491865873337
    val_success: 0.75
    val_reward1: -47.287814224194626
    val_error: 0.1291062832547363
    val_talk: 0.10343333333333332
    wall_s: 948.5
