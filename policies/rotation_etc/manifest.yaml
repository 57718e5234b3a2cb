format: etcc-policy-1
task: rotation
scheme: etc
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
  - -2.0189050431440592e-10
  - 4.2088166285481066e-10
  - 0.623230516910553
  - 1.0454750398736223e-09
  - -2.4715405277930813e-09
  - -0.0005351802101358771
  - 0.0035714590921998024
  - -0.02906489558517933
  - 0.0001869421685114503
  - -0.07838445901870728
  - -0.00349250971339643
  - -0.03697649762034416
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6402950286865234
  - 0.010022435337305069
  - 0.010022390633821487
  - 0.1382097750902176
  - 0.44258686900138855
  - 0.6936874389648438
  - 1.6540507078170776
  - 4.342243671417236
  - 1.5087926387786865
  - 3.141216993331909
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 1 --run-dir runs/sweeps/rotation_dagger_cos/rotation_etc_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  episodes: 600
  env_steps: 120000
  gradient_updates: 48000
  wall_time_s: 1549.2
  seed: 1
  train_world_seeds:
  - 10000000
  - 10000599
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_etc_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.89
    rollout_reward1: -123.42076324292526
    fit_loss: 0.014067496173083782
    val_success: 0.88
    val_reward1: -122.74046054937486
    val_error: 0.15950233036047903
    val_talk: 0.1856500000000001
    wall_s: 363.4
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.87
    rollout_reward1: -130.0904520718572
    fit_loss: 0.006955113727599382
    val_success: 0.95
    val_reward1: -113.03008413463631
    val_error: 0.08230357942116732
    val_talk: 0.15814000000000006
    wall_s: 1167.1
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.94
    rollout_reward1: -115.95579752617257
    fit_loss: 0.004605930298566818
    val_success: 0.95
    val_reward1: -113.76792575825097
    val_error: 0.09838545678504121
    val_talk: 0.16568000000000008
    wall_s: 1549.2
evaluation:
  command: etcc evaluate --tasks rotation --sweep policies/sweeps/rotation_dagger_mixn --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-22 11:40:27'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 15.666469
      success: 0.819
      C: 2039.2
      P: 10.983883
      R_c: 1.0
      std:
        E_deg: 30.356991
        C: 1916.193403
        P: 2.681984
        R_c: 0.0
    '4':
      E_deg: 7.296179
      success: 0.923
      C: 2177.98
      P: 10.062514
      R_c: 0.998757
      std:
        E_deg: 20.311695
        C: 2298.888995
        P: 1.859852
        R_c: 0.006558
    '5':
      E_deg: 7.383862
      success: 0.929
      C: 2328.46
      P: 9.575242
      R_c: 0.999271
      std:
        E_deg: 20.971534
        C: 2706.054907
        P: 1.3838
        R_c: 0.004092
    '6':
      E_deg: 5.778752
      success: 0.948
      C: 2177.06
      P: 9.247363
      R_c: 0.562489
      std:
        E_deg: 18.013156
        C: 2498.768577
        P: 1.167387
        R_c: 0.491279
    '7':
      E_deg: 4.869561
      success: 0.959
      C: 2324.37
      P: 9.065589
      R_c: 0.263277
      std:
        E_deg: 16.004637
        C: 2889.161826
        P: 1.161798
        R_c: 0.439189
    '8':
      E_deg: 2.209212
      success: 0.992
      C: 2009.09
      P: 8.822177
      R_c: 0.107863
      std:
        E_deg: 7.3271
        C: 1685.667923
        P: 1.074553
        R_c: 0.308298
