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
  - 5.088831023236651e-10
  - -4.702194189576403e-10
  - 0.6308048367500305
  - -3.0996560873575163e-09
  - 2.8421183184690335e-09
  - -0.005459851585328579
  - 0.00045451681944541633
  - -0.012074587866663933
  - 0.052549879997968674
  - -0.083640456199646
  - -0.023204190656542778
  - -0.03210994228720665
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6397627592086792
  - 0.010022374801337719
  - 0.010022365488111973
  - 0.13531678915023804
  - 0.4433276355266571
  - 0.7037559151649475
  - 1.6380698680877686
  - 4.992292404174805
  - 1.6869975328445435
  - 3.9630279541015625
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 2 --run-dir runs/sweeps/rotation_dagger_cos/rotation_nocom_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: nocom
    n_agents: 5
    randomization: false
    seed: 2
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
  episodes: 600
  env_steps: 120000
  gradient_updates: 48000
  wall_time_s: 1111.9
  seed: 2
  train_world_seeds:
  - 20000000
  - 20000599
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: e4fb1c1338b12a7af3082f4c51c8fcf3f74853da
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.87
    rollout_reward1: -124.95330443900114
    fit_loss: 0.005256598815321922
    val_success: 0.7
    val_reward1: -138.63667476733335
    val_error: 0.36245273694594127
    val_talk: 0.25365000000000015
    wall_s: 386.8
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.81
    rollout_reward1: -123.16442809800624
    fit_loss: 0.007657812908291817
    val_success: 0.91
    val_reward1: -121.24806273472831
    val_error: 0.1536464128948577
    val_talk: 0.1973500000000001
    wall_s: 739.7
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.93
    rollout_reward1: -115.45752837683092
    fit_loss: 0.0044433725997805595
    val_success: 0.92
    val_reward1: -117.6950731627843
    val_error: 0.13524506241142198
    val_talk: 0.18933000000000008
    wall_s: 1111.9
evaluation:
  command: etcc evaluate --tasks rotation --sweep policies/sweeps/rotation_dagger_cos --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 06:16:50'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 26.234073
      success: 0.687
      C: 0.0
      P: 10.06361
      R_c: 0.0
      std:
        E_deg: 36.74855
        C: 0.0
        P: 1.142953
        R_c: 0.0
    '4':
      E_deg: 10.964987
      success: 0.881
      C: 0.0
      P: 9.751078
      R_c: 0.0
      std:
        E_deg: 25.843347
        C: 0.0
        P: 1.128415
        R_c: 0.0
    '5':
      E_deg: 7.983687
      success: 0.918
      C: 0.0
      P: 9.484314
      R_c: 0.0
      std:
        E_deg: 21.867791
        C: 0.0
        P: 1.210052
        R_c: 0.0
    '6':
      E_deg: 5.687263
      success: 0.949
      C: 0.0
      P: 9.21138
      R_c: 0.0
      std:
        E_deg: 18.060705
        C: 0.0
        P: 1.180492
        R_c: 0.0
    '7':
      E_deg: 4.979569
      success: 0.957
      C: 0.0
      P: 9.034901
      R_c: 0.0
      std:
        E_deg: 16.395333
        C: 0.0
        P: 1.237191
        R_c: 0.0
    '8':
      E_deg: 2.922851
      success: 0.982
      C: 0.0
      P: 8.831466
      R_c: 0.0
      std:
        E_deg: 10.604381
        C: 0.0
        P: 1.128356
        R_c: 0.0
