format: etcc-policy-1
task: rotation
scheme: ours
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
  - -9.217567820130057e-10
  - 3.368869350151016e-10
  - 0.5798191428184509
  - 5.406068481761395e-09
  - -1.9572452547578223e-09
  - -0.001288512721657753
  - -0.006322233937680721
  - -4.6798886614851654e-05
  - -0.04056599736213684
  - -0.03126197308301926
  - 0.0057498496025800705
  - -0.011141504161059856
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6160836219787598
  - 0.010017691180109978
  - 0.01001768372952938
  - 0.1428682506084442
  - 0.4294315278530121
  - 0.7118049263954163
  - 1.6439192295074463
  - 3.9926400184631348
  - 1.510618805885315
  - 3.037933588027954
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 0 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_ours_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
    n_agents: 5
    randomization: false
    seed: 0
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
  wall_time_s: 1041.0
  seed: 0
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 0
  - 1199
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.995
    rollout_reward1: -117.81562186495421
    fit_loss: 0.014200274832546711
    val_success: 0.77
    val_reward1: -136.26134557435327
    val_error: 0.24935766713004115
    val_talk: 0.22137333333333348
    wall_s: 323.4
    val_success_n:
      '5': 0.82
      '3': 0.72
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.9075
    rollout_reward1: -128.4599955134876
    fit_loss: 0.01280345767736435
    val_success: 0.99
    val_reward1: -119.17247807301067
    val_error: 0.041031210654782505
    val_talk: 0.18356833333333344
    wall_s: 703.8
    val_success_n:
      '5': 1.0
      '3': 0.98
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.985
    rollout_reward1: -119.48200813507938
    fit_loss: 0.011908398009836674
    val_success: 0.995
    val_reward1: -119.15588522642386
    val_error: 0.03308805424606413
    val_talk: 0.18232500000000007
    wall_s: 1041.0
    val_success_n:
      '5': 1.0
      '3': 0.99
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
      E_deg: 2.448071
      success: 0.984
      C: 1418.5
      P: 11.456504
      R_c: 1.0
      std:
        E_deg: 7.861178
        C: 892.577304
        P: 2.656028
        R_c: 0.0
    '4':
      E_deg: 1.557852
      success: 0.999
      C: 1671.47
      P: 10.296396
      R_c: 0.999285
      std:
        E_deg: 0.997085
        C: 974.066088
        P: 2.044585
        R_c: 0.005149
    '5':
      E_deg: 2.788935
      success: 0.985
      C: 1859.14
      P: 9.718071
      R_c: 0.999355
      std:
        E_deg: 10.194788
        C: 1572.243432
        P: 1.713534
        R_c: 0.003955
    '6':
      E_deg: 7.39872
      success: 0.928
      C: 2410.71
      P: 9.38222
      R_c: 0.567595
      std:
        E_deg: 21.182718
        C: 2826.111375
        P: 1.387242
        R_c: 0.492043
    '7':
      E_deg: 6.785852
      success: 0.935
      C: 2677.46
      P: 9.123743
      R_c: 0.26041
      std:
        E_deg: 20.082333
        C: 3507.136147
        P: 1.255196
        R_c: 0.435462
    '8':
      E_deg: 5.333787
      success: 0.952
      C: 2701.19
      P: 8.885609
      R_c: 0.10474
      std:
        E_deg: 17.289838
        C: 3694.659361
        P: 1.145564
        R_c: 0.304527
