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
  - -0.017750132828950882
  - 0.001321340212598443
  - -0.0016618090448901057
  - 0.03807699680328369
  - 4.786209319718182e-05
  - -0.0022531969007104635
  - 0.20065131783485413
  - -0.00180358299985528
  - 0.07825886458158493
  - 1.4089900255203247
  - -0.002502374118193984
  - -0.012444582767784595
  std:
  - 0.3179287612438202
  - 0.24736395478248596
  - 0.7465091943740845
  - 0.10876057296991348
  - 0.03111247345805168
  - 0.14865939319133759
  - 0.28030943870544434
  - 0.340115487575531
  - 0.6818831562995911
  - 3.4428861141204834
  - 0.8858493566513062
  - 0.5232862830162048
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
  command: python -m etcc_training.dagger --task transport --scheme nocom --seed 1 --run-dir runs/sweeps/transport_dagger_trig/transport_nocom_s1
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
  wall_time_s: 1009.9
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
  run_dir: runs/sweeps/transport_dagger_trig/transport_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    episodes: 300
    rollout_success: 0.9266666666666666
    rollout_reward1: -40.68666638110571
    fit_loss: 0.03872276842594147
    val_success: 0.68
    val_reward1: -49.38513460395215
    val_error: 0.15610900176187126
    val_talk: 0.15569999999999995
    wall_s: 343.2
  - iteration: 1
    beta: 0.5
    samples: 180000
    episodes: 600
    rollout_success: 0.8466666666666667
    rollout_reward1: -43.18621968333037
    fit_loss: 0.06112583354115486
    val_success: 0.7
    val_reward1: -47.30583777150748
    val_error: 0.13766684818748906
    val_talk: 0.14049999999999999
    wall_s: 695.3
  - iteration: 2
    beta: 0.25
    samples: 270000
    episodes: 900
    rollout_success: 0.7933333333333333
    rollout_reward1: -46.36337919266784
    fit_loss: 0.058455854654312134
    val_success: 0.77
    val_reward1: -46.49378897465532
    val_error: 0.11849555998942878
    val_talk: 0.14833333333333334
    wall_s: 1009.9
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_dagger_trig --ship-median
    --seed-trials 500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 00:06:30'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.160526
  C: 0.0
  success: 0.723
  P: 8.193499
  std:
    E: 0.258631
    C: 0.0
    P: 3.574448
