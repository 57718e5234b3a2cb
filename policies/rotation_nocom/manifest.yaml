format: etcc-policy-1
task: rotation
scheme: nocom
n_agents_trained: 5
K_trained: 2
task_file: rotation.yaml
observation:
  name: ego_abs
  layout:
  - e_fwd
  - e_left
  - abs_e_yaw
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
  - 8.00314092774812e-10
  - -3.88556381514249e-10
  - 0.6903928518295288
  - -4.761401495301243e-09
  - 2.497703377457583e-09
  - 0.00115798634942621
  - 0.011954563669860363
  - -0.02564113773405552
  - -0.051382750272750854
  - 0.02428954280912876
  - 0.02108040452003479
  - -0.024699030444025993
  std:
  - 0.010017679072916508
  - 0.010017678141593933
  - 0.6490458846092224
  - 0.01001773402094841
  - 0.01001769956201315
  - 0.1308407038450241
  - 0.4242745339870453
  - 0.7187461853027344
  - 1.6354248523712158
  - 5.301729679107666
  - 1.591675043106079
  - 4.224433898925781
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.2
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 1 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_nocom_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: nocom
    n_agents: 5
    randomization: false
    seed: 1
    obs_layout: ego_abs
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
  episodes: 1200
  env_steps: 240000
  gradient_updates: 48000
  wall_time_s: 1278.8
  seed: 1
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 10000000
  - 10001199
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: a4ce249d800d3098c80a030c3d84692a9320aab2
  selected_iteration: 2
  select: last
  randomization:
    mass_scale:
    - 0.7
    - 1.3
    moment_scale:
    - 0.7
    - 1.3
    ground_friction_scale:
    - 0.6
    - 1.3
    contact_friction_scale:
    - 0.7
    - 1.3
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.805
    rollout_reward1: -140.26808779749743
    fit_loss: 0.008635306730866432
    val_success: 0.72
    val_reward1: -150.0753059920335
    val_error: 0.3664035431143024
    val_talk: 0.3331633333333336
    wall_s: 350.3
    val_success_n:
      '5': 0.88
      '3': 0.56
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.7875
    rollout_reward1: -141.2114448569148
    fit_loss: 0.010677449405193329
    val_success: 0.8
    val_reward1: -141.62500120589203
    val_error: 0.30722034047504526
    val_talk: 0.3003283333333335
    wall_s: 752.1
    val_success_n:
      '5': 0.92
      '3': 0.68
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.815
    rollout_reward1: -138.43691163075346
    fit_loss: 0.007697998080402613
    val_success: 0.815
    val_reward1: -139.6283137428988
    val_error: 0.2855844997255076
    val_talk: 0.29108500000000026
    wall_s: 1278.8
    val_success_n:
      '5': 0.95
      '3': 0.68
evaluation:
  command: etcc evaluate --tasks rotation --sweep policies/sweeps/rotation_dagger_mixn --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-23 17:12:14'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 25.221031
      success: 0.701
      C: 0.0
      P: 10.096006
      R_c: 0.0
      std:
        E_deg: 36.209816
        C: 0.0
        P: 1.171281
        R_c: 0.0
    '4':
      E_deg: 11.324245
      success: 0.878
      C: 0.0
      P: 9.739636
      R_c: 0.0
      std:
        E_deg: 26.139239
        C: 0.0
        P: 1.152164
        R_c: 0.0
    '5':
      E_deg: 7.853361
      success: 0.922
      C: 0.0
      P: 9.474295
      R_c: 0.0
      std:
        E_deg: 21.514002
        C: 0.0
        P: 1.138832
        R_c: 0.0
    '6':
      E_deg: 4.691416
      success: 0.962
      C: 0.0
      P: 9.229314
      R_c: 0.0
      std:
        E_deg: 15.605193
        C: 0.0
        P: 1.186647
        R_c: 0.0
    '7':
      E_deg: 4.531093
      success: 0.963
      C: 0.0
      P: 8.980789
      R_c: 0.0
      std:
        E_deg: 15.138648
        C: 0.0
        P: 1.059888
        R_c: 0.0
    '8':
      E_deg: 3.220976
      success: 0.98
      C: 0.0
      P: 8.752959
      R_c: 0.0
      std:
        E_deg: 11.35966
        C: 0.0
        P: 1.060943
        R_c: 0.0
