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
  - -1.412161165781356e-09
  - 5.636274225118143e-10
  - 0.5314230918884277
  - 8.184419364454243e-09
  - -3.217404564992421e-09
  - -0.0029113914351910353
  - -0.011808376759290695
  - 0.019971506670117378
  - -0.07765495032072067
  - -0.08436675369739532
  - 0.04629157856106758
  - -0.04956365004181862
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6028649210929871
  - 0.010022375732660294
  - 0.010022367350757122
  - 0.14438863098621368
  - 0.44009244441986084
  - 0.6885572075843811
  - 1.6522886753082275
  - 3.731588840484619
  - 1.4257066249847412
  - 2.767585039138794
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 0 --run-dir runs/sweeps/rotation_dagger_cos/rotation_ours_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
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
  episodes: 600
  env_steps: 120000
  gradient_updates: 48000
  wall_time_s: 1212.2
  seed: 0
  train_world_seeds:
  - 0
  - 599
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: 771f9a5a90e317a8622c428bd688daa0bd83f909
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_ours_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.995
    rollout_reward1: -104.91461498717042
    fit_loss: 0.01154530979692936
    val_success: 0.73
    val_reward1: -134.853569146359
    val_error: 0.33790486676689113
    val_talk: 0.2266800000000001
    wall_s: 468.1
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.83
    rollout_reward1: -129.2760298692202
    fit_loss: 0.010649379342794418
    val_success: 0.98
    val_reward1: -110.67108851367297
    val_error: 0.05082448960159695
    val_talk: 0.14902000000000004
    wall_s: 835.1
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.96
    rollout_reward1: -115.7695372884762
    fit_loss: 0.009922351688146591
    val_success: 0.99
    val_reward1: -108.10202851792725
    val_error: 0.040727587893288925
    val_talk: 0.13996000000000003
    wall_s: 1212.2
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
      E_deg: 8.144698
      success: 0.902
      C: 1706.69
      P: 11.407428
      R_c: 1.0
      std:
        E_deg: 21.180562
        C: 1452.737068
        P: 2.896318
        R_c: 0.0
    '4':
      E_deg: 1.693817
      success: 0.997
      C: 1724.66
      P: 10.431494
      R_c: 0.998716
      std:
        E_deg: 3.111752
        C: 1131.447594
        P: 2.279151
        R_c: 0.007361
    '5':
      E_deg: 2.67604
      success: 0.985
      C: 1866.29
      P: 9.744264
      R_c: 0.998975
      std:
        E_deg: 9.446652
        C: 1545.261003
        P: 1.709672
        R_c: 0.005902
    '6':
      E_deg: 7.45043
      success: 0.926
      C: 2442.31
      P: 9.347948
      R_c: 0.563975
      std:
        E_deg: 21.048581
        C: 2858.170377
        P: 1.454882
        R_c: 0.490964
    '7':
      E_deg: 4.835849
      success: 0.958
      C: 2402.58
      P: 9.161378
      R_c: 0.261064
      std:
        E_deg: 16.017195
        C: 2894.669282
        P: 1.40163
        R_c: 0.436361
    '8':
      E_deg: 3.338862
      success: 0.978
      C: 2293.96
      P: 8.898978
      R_c: 0.104588
      std:
        E_deg: 12.094238
        C: 2621.164478
        P: 1.276574
        R_c: 0.30199
