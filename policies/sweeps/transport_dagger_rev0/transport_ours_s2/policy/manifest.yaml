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
  - 0.011780028231441975
  - 0.0014408972347155213
  - 0.011616881005465984
  - 0.03834618255496025
  - 0.00017470939201302826
  - -0.0007775654084980488
  - 0.20016007125377655
  - -0.013229026459157467
  - 0.0679616928100586
  - 1.369195818901062
  - 0.028623707592487335
  - -0.0026226802729070187
  std:
  - 0.3143324851989746
  - 0.23911049962043762
  - 0.7387657761573792
  - 0.10842642933130264
  - 0.031546082347631454
  - 0.1483229249715805
  - 0.28254809975624084
  - 0.33744409680366516
  - 0.6912831664085388
  - 3.253161907196045
  - 0.8743241429328918
  - 0.5069449543952942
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
  command: python -m etcc_training.dagger --task transport --scheme ours --seed 2 --run-dir runs/sweeps/transport_dagger_rev0/transport_ours_s2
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
  wall_time_s: 1040.3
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
      reverse_deg: 0.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.09
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      partner_torque: 0.3
      touch_gap: 0.02
      talk_range: 0.05
      slow_at_goal_only: true
      edge_hyst_deg: 45.0
      route: 0
      route_margin: .inf
      back_taper_deg: 0.0
  git_commit: 1f9ca4b180121fd5e930f2fc4b9ebc6537f15b21
  selected_iteration: 2
  select: last
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_rev0/transport_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9766666666666667
    rollout_reward1: -38.59199127652096
    fit_loss: 0.03759532421827316
    val_success: 0.85
    val_reward1: -42.55402327373727
    val_error: 0.06555531167975563
    val_talk: 0.09366666666666663
    wall_s: 336.1
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.88
    rollout_reward1: -42.77867758360375
    fit_loss: 0.04115738347172737
    val_success: 0.83
    val_reward1: -43.621128065388056
    val_error: 0.08602558758781118
    val_talk: 0.07776666666666665
    wall_s: 682.8
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8733333333333333
    rollout_reward1: -42.24474857773958
    fit_loss: 0.06441783905029297
    val_success: 0.89
    val_reward1: -41.9571130841629
    val_error: 0.0683691073996571
    val_talk: 0.0765333333333333
    wall_s: 1040.3
