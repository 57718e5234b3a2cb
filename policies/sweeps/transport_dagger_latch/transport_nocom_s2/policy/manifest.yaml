format: etcc-policy-1
task: transport
scheme: nocom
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
  - 0.008749348111450672
  - 0.0026135877706110477
  - 0.004412946291267872
  - 0.03798432648181915
  - 0.0001892066211439669
  - 0.00035879050847142935
  - 0.15828397870063782
  - -0.010512466542422771
  - 0.05046786740422249
  - 1.3934016227722168
  - 0.030442222952842712
  - 0.00646532466635108
  - -0.009100000374019146
  std:
  - 0.3141145408153534
  - 0.23707053065299988
  - 0.7334669232368469
  - 0.10825709253549576
  - 0.028482262045145035
  - 0.14954370260238647
  - 0.29161399602890015
  - 0.35485103726387024
  - 0.6984977722167969
  - 3.27933669090271
  - 0.8227595090866089
  - 0.5109044909477234
  - 0.37174803018569946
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 2 --run-dir runs/sweeps/transport_dagger_latch/transport_nocom_s2
    --iterations 2 --episodes 300 --fit-steps 16000 --schedule cos --layout ego_trig_latch --teacher-set
    follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492
    steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342
    standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
    stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 2
    randomization: false
    seed: 2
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
  wall_time_s: 1059.8
  seed: 2
  n_agents:
  - 2
  train_world_seeds:
  - 20000000
  - 20000899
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
  run_dir: runs/sweeps/transport_dagger_latch/transport_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.99
    rollout_reward1: -37.88347665551631
    fit_loss: 0.041480157524347305
    val_success: 0.84
    val_reward1: -42.138329649919754
    val_error: 0.06591010293454481
    val_talk: 0.20583333333333326
    wall_s: 374.3
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8833333333333333
    rollout_reward1: -41.93085566939444
    fit_loss: 0.04051612690091133
    val_success: 0.89
    val_reward1: -39.54498565068639
    val_error: 0.04873910704987914
    val_talk: 0.21003333333333324
    wall_s: 722.6
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.9133333333333333
    rollout_reward1: -39.63906313171129
    fit_loss: 0.05960244685411453
    val_success: 0.89
    val_reward1: -38.91737753884277
    val_error: 0.039634597589967575
    val_talk: 0.2033999999999999
    wall_s: 1059.6
