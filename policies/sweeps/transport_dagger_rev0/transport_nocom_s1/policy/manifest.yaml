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
  - 0.012029661796987057
  - 0.002265525981783867
  - -0.004691440146416426
  - 0.03910854458808899
  - 0.00013276160461828113
  - 0.0007736824918538332
  - 0.201975017786026
  - -0.0031996374018490314
  - 0.06911386549472809
  - 1.434726595878601
  - 0.002168832113966346
  - -0.004228656645864248
  std:
  - 0.3172958493232727
  - 0.251770943403244
  - 0.7411921620368958
  - 0.10887683182954788
  - 0.032377127557992935
  - 0.14177817106246948
  - 0.2812488377094269
  - 0.33700084686279297
  - 0.6886452436447144
  - 3.3484721183776855
  - 0.8674452304840088
  - 0.5080859661102295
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 1 --run-dir runs/sweeps/transport_dagger_rev0/transport_nocom_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 2
    randomization: false
    seed: 1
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
  wall_time_s: 897.8
  seed: 1
  train_world_seeds:
  - 10000000
  - 10000899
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
  run_dir: runs/sweeps/transport_dagger_rev0/transport_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.94
    rollout_reward1: -40.65905268809442
    fit_loss: 0.03480143845081329
    val_success: 0.78
    val_reward1: -42.998082911657974
    val_error: 0.09273239745329633
    val_talk: 0.08693333333333332
    wall_s: 322.9
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.9266666666666666
    rollout_reward1: -39.81002706271618
    fit_loss: 0.04405023157596588
    val_success: 0.87
    val_reward1: -41.99078472584702
    val_error: 0.06343391299516345
    val_talk: 0.08146666666666663
    wall_s: 600.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.8533333333333334
    rollout_reward1: -42.957652570059594
    fit_loss: 0.05100923404097557
    val_success: 0.88
    val_reward1: -41.09583265439237
    val_error: 0.05422466868063593
    val_talk: 0.07976666666666664
    wall_s: 897.8
