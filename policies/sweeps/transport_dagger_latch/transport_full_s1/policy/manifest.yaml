format: etcc-policy-1
task: transport
scheme: full
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig_latch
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
  - turn_latch
  mean:
  - 0.0021026558242738247
  - -0.0004913664888590574
  - 0.008552629500627518
  - 0.037505652755498886
  - 0.0001322977477684617
  - -0.0007369132363237441
  - 0.16310136020183563
  - -0.0009851731592789292
  - 0.05217054486274719
  - 1.1907037496566772
  - 0.009339053183794022
  - -0.006862749811261892
  - -0.007588888984173536
  std:
  - 0.3195120692253113
  - 0.25086119771003723
  - 0.7417318224906921
  - 0.10540702939033508
  - 0.03018270805478096
  - 0.13138645887374878
  - 0.2817648947238922
  - 0.35017627477645874
  - 0.6895392537117004
  - 2.3521921634674072
  - 1.2592127323150635
  - 0.35382622480392456
  - 0.36468008160591125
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
  inputs: 13
  outputs: 3
training:
  method: dagger
  command: python -m etcc_training.dagger --task transport --scheme full --seed 1 --run-dir runs/sweeps/transport_dagger_latch/transport_full_s1
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig_latch --teacher-set
    follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492
    steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342
    standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
    stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1
  preset: fast_guided_ego
  config:
    task: transport
    scheme: full
    n_agents: 2
    randomization: false
    seed: 1
    obs_layout: ego_trig_latch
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
  wall_time_s: 1043.1
  seed: 1
  n_agents:
  - 2
  train_world_seeds:
  - 10000000
  - 10000899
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
      talk_push_stuck: true
      talk_push_min_dist: 0.1
  git_commit: 5fea0a5f39f71e0cabd13504cd95daabfccce208
  selected_iteration: 2
  select: last
  fit_loss: mse
  randomization: null
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_dagger_latch/transport_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9533333333333334
    rollout_reward1: -40.42001059377725
    fit_loss: 0.04404430091381073
    val_success: 0.63
    val_reward1: -44.26073217304403
    val_error: 0.10935455259654622
    val_talk: 0.21689999999999995
    wall_s: 368.3
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8133333333333334
    rollout_reward1: -41.57874869927371
    fit_loss: 0.057659611105918884
    val_success: 0.9
    val_reward1: -41.220104036015876
    val_error: 0.06258412459056956
    val_talk: 0.22163333333333327
    wall_s: 702.9
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.9166666666666666
    rollout_reward1: -40.860787779475636
    fit_loss: 0.06885906308889389
    val_success: 0.89
    val_reward1: -39.88123772741906
    val_error: 0.036768577337188024
    val_talk: 0.2023666666666665
    wall_s: 1042.9
