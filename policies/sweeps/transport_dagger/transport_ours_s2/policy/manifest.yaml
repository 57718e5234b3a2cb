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
  - -0.024430666118860245
  - 0.002578567946329713
  - 0.0
  - 0.03778823837637901
  - 4.330851879785769e-05
  - -0.00025798979913815856
  - 0.20697784423828125
  - -0.011372445151209831
  - 0.038736484944820404
  - 1.3023066520690918
  - 0.012522269040346146
  - 0.004271385259926319
  std:
  - 0.317265123128891
  - 0.23265574872493744
  - 0.01003333367407322
  - 0.10871576517820358
  - 0.029842432588338852
  - 0.14943140745162964
  - 0.2797786295413971
  - 0.3363451063632965
  - 1.7085436582565308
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
  command: python -m etcc_agent.training.dagger --task transport --scheme ours --seed 2 --run-dir runs/sweeps/transport_dagger/transport_ours_s2
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: ours
    n_agents: 2
    randomization: false
    seed: 2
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
  wall_time_s: 810.2
  seed: 2
  train_world_seeds:
  - 20000000
  - 20001499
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
  git_commit: unknown
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger/transport_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9633333333333334
    rollout_reward1: -38.39188437823072
    fit_loss: 0.16860640048980713
    val_success: 0.65
    val_reward1: -49.0842289174395
    val_error: 0.14259508706459859
    val_talk: 0.09736666666666662
    wall_s: 141.0
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7833333333333333
    rollout_reward1: -46.72103612247923
    fit_loss: 0.20691074430942535
    val_success: 0.69
    val_reward1: -48.486892730650716
    val_error: 0.15304839713255702
    val_talk: 0.12533333333333327
    wall_s: 281.9
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.68
    rollout_reward1: -48.367247166425244
    fit_loss: 0.20308279991149902
    val_success: 0.6
    val_reward1: -51.42652496267625
    val_error: 0.1903397996256649
    val_talk: 0.09849999999999992
    wall_s: 415.5
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.73
    rollout_reward1: -49.22280622667915
    fit_loss: 0.22282595932483673
    val_success: 0.59
    val_reward1: -52.94512563515672
    val_error: 0.20474163884418695
    val_talk: 0.1348666666666666
    wall_s: 595.6
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.6633333333333333
    rollout_reward1: -50.12073447010585
    fit_loss: 0.26382261514663696
    val_success: 0.68
    val_reward1: -48.193009705467276
    val_error: 0.1437401635809592
    val_talk: 0.12109999999999997
    wall_s: 810.2
