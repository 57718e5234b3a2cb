format: etcc-policy-1
task: rotation
scheme: full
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
  - -9.67464330869916e-10
  - 5.821813586770475e-10
  - 0.5827639698982239
  - 5.73046099461294e-09
  - -3.489658562116915e-09
  - -0.0017090797191485763
  - -0.006995461415499449
  - 0.0011961846612393856
  - -0.041691746562719345
  - -0.030635114759206772
  - 0.0074223242700099945
  - -0.011055422946810722
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6173481941223145
  - 0.010017701424658298
  - 0.010017686523497105
  - 0.1427030712366104
  - 0.42933085560798645
  - 0.7122012972831726
  - 1.6451503038406372
  - 2.3419671058654785
  - 1.1200603246688843
  - 1.9367656707763672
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 0 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_full_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: full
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
  wall_time_s: 5972.7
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
  git_commit: c07e6dbe9a472217fa7f69627f0aa84af8fcc1cf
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.9925
    rollout_reward1: -118.31019115893814
    fit_loss: 0.01542543526738882
    val_success: 0.42500000000000004
    val_reward1: -149.32150175517114
    val_error: 0.6318629394636387
    val_talk: 0.23047833333333345
    wall_s: 500.3
    val_success_n:
      '5': 0.45
      '3': 0.4
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.795
    rollout_reward1: -132.5860551109789
    fit_loss: 0.012442263774573803
    val_success: 0.985
    val_reward1: -122.89315565210511
    val_error: 0.036818612596937715
    val_talk: 0.18943166666666675
    wall_s: 4157.2
    val_success_n:
      '5': 0.99
      '3': 0.98
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.9675
    rollout_reward1: -121.6233905486392
    fit_loss: 0.01283877994865179
    val_success: 0.985
    val_reward1: -120.63701151539782
    val_error: 0.03609816482790663
    val_talk: 0.18317666666666677
    wall_s: 5972.7
    val_success_n:
      '5': 1.0
      '3': 0.97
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
      E_deg: 2.487055
      success: 0.98
      C: 6000.0
      P: 11.518776
      R_c: 1.0
      std:
        E_deg: 8.653562
        C: 0.0
        P: 2.729103
        R_c: 0.0
    '4':
      E_deg: 1.302232
      success: 1.0
      C: 9983.8
      P: 10.3833
      R_c: 1.0
      std:
        E_deg: 0.20343
        C: 128.866468
        P: 2.092063
        R_c: 0.0
    '5':
      E_deg: 2.339225
      success: 0.986
      C: 12651.31
      P: 9.809432
      R_c: 1.0
      std:
        E_deg: 9.278333
        C: 812.268776
        P: 1.757878
        R_c: 0.0
    '6':
      E_deg: 26.980317
      success: 0.678
      C: 14220.09
      P: 9.55531
      R_c: 0.54841
      std:
        E_deg: 37.659322
        C: 2002.933407
        P: 1.957833
        R_c: 0.473784
    '7':
      E_deg: 29.65734
      success: 0.642
      C: 16661.11
      P: 9.967445
      R_c: 0.28795
      std:
        E_deg: 38.751601
        C: 1296.63369
        P: 2.393448
        R_c: 0.413318
    '8':
      E_deg: 23.008397
      success: 0.726
      C: 19442.2
      P: 10.034986
      R_c: 0.16108
      std:
        E_deg: 35.809399
        C: 1117.934496
        P: 2.300186
        R_c: 0.316071
