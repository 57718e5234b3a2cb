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
  - 3.7163404298379277e-11
  - 1.462930471207713e-11
  - 0.6149672269821167
  - -2.0189308558293817e-10
  - 8.480646740416375e-12
  - -0.0001187833258882165
  - 0.0009450196521356702
  - 0.0062528434209525585
  - 0.028630180284380913
  - -0.022594237700104713
  - 0.023483430966734886
  - 0.014206310734152794
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6295081973075867
  - 0.01001768559217453
  - 0.010017681866884232
  - 0.13923925161361694
  - 0.42859888076782227
  - 0.7120044231414795
  - 1.6373215913772583
  - 4.3360066413879395
  - 1.528261661529541
  - 3.1947333812713623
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 2 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_etc_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  episodes: 1200
  env_steps: 240000
  gradient_updates: 48000
  wall_time_s: 1417.7
  seed: 2
  n_agents:
  - 5
  - 3
  train_world_seeds:
  - 20000000
  - 20001199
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_etc_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.95
    rollout_reward1: -122.88702927554284
    fit_loss: 0.00957377627491951
    val_success: 0.645
    val_reward1: -143.90651079293087
    val_error: 0.3877844874490709
    val_talk: 0.25694500000000015
    val_success_n:
      '5': 0.7
      '3': 0.59
    wall_s: 464.8
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.8475
    rollout_reward1: -129.5840522132451
    fit_loss: 0.007341661956161261
    val_success: 0.945
    val_reward1: -125.20124121464829
    val_error: 0.09783604746927563
    val_talk: 0.2158600000000001
    val_success_n:
      '5': 0.95
      '3': 0.94
    wall_s: 922.5
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.93
    rollout_reward1: -124.92174534534927
    fit_loss: 0.008429670706391335
    val_success: 0.96
    val_reward1: -122.3557817367173
    val_error: 0.08132485967604672
    val_talk: 0.20174666666666677
    val_success_n:
      '5': 0.95
      '3': 0.97
    wall_s: 1417.0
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
      E_deg: 4.50175
      success: 0.964
      C: 1508.55
      P: 11.385062
      R_c: 1.0
      std:
        E_deg: 15.091111
        C: 1124.451684
        P: 2.624813
        R_c: 0.0
    '4':
      E_deg: 4.792747
      success: 0.954
      C: 1967.14
      P: 10.140356
      R_c: 0.999069
      std:
        E_deg: 15.15189
        C: 1916.600788
        P: 1.924465
        R_c: 0.004788
    '5':
      E_deg: 7.253606
      success: 0.929
      C: 2304.46
      P: 9.534876
      R_c: 0.999231
      std:
        E_deg: 20.625286
        C: 2718.638281
        P: 1.293439
        R_c: 0.004605
    '6':
      E_deg: 5.759288
      success: 0.948
      C: 2189.81
      P: 9.255591
      R_c: 0.567235
      std:
        E_deg: 17.991663
        C: 2560.347798
        P: 1.24552
        R_c: 0.492336
    '7':
      E_deg: 4.187236
      success: 0.967
      C: 2162.21
      P: 9.011272
      R_c: 0.258804
      std:
        E_deg: 14.309916
        C: 2524.512424
        P: 1.028651
        R_c: 0.435647
    '8':
      E_deg: 3.099229
      success: 0.981
      C: 2173.93
      P: 8.8
      R_c: 0.106469
      std:
        E_deg: 11.204401
        C: 2428.890562
        P: 1.089748
        R_c: 0.307298
