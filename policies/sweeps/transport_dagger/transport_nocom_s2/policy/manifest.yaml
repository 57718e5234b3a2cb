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
  - -0.02445380389690399
  - 0.00243886886164546
  - 0.0
  - 0.03782176598906517
  - 4.8895119107328355e-05
  - -0.00024227396352216601
  - 0.20691509544849396
  - -0.012860418297350407
  - 0.036435991525650024
  - 1.3262320756912231
  - 0.005177345592528582
  - 0.004832014441490173
  std:
  - 0.31723418831825256
  - 0.2324855625629425
  - 0.01003333367407322
  - 0.10872505605220795
  - 0.029864951968193054
  - 0.14932072162628174
  - 0.2796899974346161
  - 0.33641958236694336
  - 1.7070094347000122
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
  command: python -m etcc_agent.training.dagger --task transport --scheme nocom --seed 2 --run-dir runs/sweeps/transport_dagger/transport_nocom_s2
    --iterations 4 --episodes 300 --fit-steps 6000
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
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
  wall_time_s: 606.8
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
  run_dir: runs/sweeps/transport_dagger/transport_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.97
    rollout_reward1: -38.33645868968473
    fit_loss: 0.14745135605335236
    val_success: 0.71
    val_reward1: -46.57424203777448
    val_error: 0.12563052796918955
    val_talk: 0.11539999999999992
    wall_s: 132.0
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.7833333333333333
    rollout_reward1: -45.53748781865595
    fit_loss: 0.20263011753559113
    val_success: 0.64
    val_reward1: -50.696474478408284
    val_error: 0.16892350342227108
    val_talk: 0.11629999999999996
    wall_s: 252.3
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.72
    rollout_reward1: -48.11821021287634
    fit_loss: 0.16811087727546692
    val_success: 0.71
    val_reward1: -48.14016662440386
    val_error: 0.14706791841634706
    val_talk: 0.12443333333333328
    wall_s: 379.0
  - iteration: 3
    beta: 0.125
    samples: 360000
    episodes: 1200
    rollout_success: 0.7133333333333334
    rollout_reward1: -48.24465678326973
    fit_loss: 0.2500765025615692
    val_success: 0.62
    val_reward1: -50.031746685489594
    val_error: 0.16786557613257813
    val_talk: 0.14290000000000003
    wall_s: 493.3
  - iteration: 4
    beta: 0.0625
    samples: 450000
    episodes: 1500
    rollout_success: 0.6433333333333333
    rollout_reward1: -49.67691392870378
    fit_loss: 0.25846096873283386
    val_success: 0.62
    val_reward1: -49.83873671791157
    val_error: 0.17481761936988666
    val_talk: 0.11756666666666664
    wall_s: 606.8
