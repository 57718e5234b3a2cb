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
  - -1.4871497366897302e-09
  - 9.560577884926147e-10
  - 0.5358364582061768
  - 8.694095221528642e-09
  - -5.669154035103929e-09
  - -0.00405165133997798
  - -0.013223381713032722
  - 0.021812038496136665
  - -0.08043131232261658
  - -0.07591173052787781
  - 0.029016731306910515
  - -0.06132614612579346
  std:
  - 0.010022361762821674
  - 0.0100223608314991
  - 0.6050482988357544
  - 0.010022388771176338
  - 0.01002237107604742
  - 0.14409223198890686
  - 0.4401792585849762
  - 0.6888582110404968
  - 1.6543774604797363
  - 2.0263657569885254
  - 1.0033726692199707
  - 1.4538980722427368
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 0 --run-dir runs/sweeps/rotation_dagger_cos/rotation_full_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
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
  episodes: 600
  env_steps: 120000
  gradient_updates: 48000
  wall_time_s: 1205.8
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.99
    rollout_reward1: -105.80442435485587
    fit_loss: 0.008076009340584278
    val_success: 0.47
    val_reward1: -143.79972112711474
    val_error: 0.5886176238496901
    val_talk: 0.20059000000000013
    wall_s: 475.1
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.65
    rollout_reward1: -138.17056735581377
    fit_loss: 0.014505364000797272
    val_success: 0.96
    val_reward1: -116.11546608599144
    val_error: 0.06205383378996073
    val_talk: 0.1680200000000001
    wall_s: 844.2
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.94
    rollout_reward1: -118.59386402467779
    fit_loss: 0.011463905684649944
    val_success: 0.99
    val_reward1: -109.31225146478592
    val_error: 0.02649363453552765
    val_talk: 0.14133000000000007
    wall_s: 1205.8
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
      E_deg: 6.546778
      success: 0.909
      C: 6000.0
      P: 11.819362
      R_c: 1.0
      std:
        E_deg: 17.73656
        C: 0.0
        P: 3.149505
        R_c: 0.0
    '4':
      E_deg: 2.687078
      success: 0.976
      C: 9986.43
      P: 10.471926
      R_c: 1.0
      std:
        E_deg: 9.318779
        C: 109.849998
        P: 2.228494
        R_c: 0.0
    '5':
      E_deg: 2.490952
      success: 0.985
      C: 12659.12
      P: 9.877563
      R_c: 1.0
      std:
        E_deg: 9.640776
        C: 817.039154
        P: 1.939652
        R_c: 0.0
    '6':
      E_deg: 31.249244
      success: 0.623
      C: 14152.84
      P: 9.465329
      R_c: 0.545325
      std:
        E_deg: 38.962811
        C: 1943.369038
        P: 1.883919
        R_c: 0.469205
    '7':
      E_deg: 37.813579
      success: 0.526
      C: 16694.0
      P: 10.330228
      R_c: 0.291905
      std:
        E_deg: 39.49635
        C: 1264.232053
        P: 2.947951
        R_c: 0.406304
    '8':
      E_deg: 33.382103
      success: 0.556
      C: 19549.78
      P: 10.566007
      R_c: 0.186425
      std:
        E_deg: 38.153552
        C: 1022.641945
        P: 2.866742
        R_c: 0.314283
