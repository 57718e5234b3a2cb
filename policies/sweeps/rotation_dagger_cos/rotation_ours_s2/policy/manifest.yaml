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
  - -2.1956236828657438e-10
  - 1.2154330493452381e-11
  - 0.5481280088424683
  - 1.4234741163576814e-09
  - -2.0227819419460502e-10
  - -0.00044244423042982817
  - 0.003586895065382123
  - -0.00461662607267499
  - 0.03484192490577698
  - 0.01898293010890484
  - -0.022903410717844963
  - -0.010709180496633053
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6139336228370667
  - 0.010022368282079697
  - 0.010022363625466824
  - 0.14297907054424286
  - 0.4401211738586426
  - 0.693115234375
  - 1.6412856578826904
  - 3.879168748855591
  - 1.4775185585021973
  - 2.7240207195281982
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 2 --run-dir runs/sweeps/rotation_dagger_cos/rotation_ours_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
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
  wall_time_s: 1111.6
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.975
    rollout_reward1: -108.2731932704136
    fit_loss: 0.005189776420593262
    val_success: 0.86
    val_reward1: -123.66758116867399
    val_error: 0.1627052630980965
    val_talk: 0.1886600000000001
    wall_s: 351.5
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.92
    rollout_reward1: -112.37263106291907
    fit_loss: 0.00966559536755085
    val_success: 0.98
    val_reward1: -112.89747743130297
    val_error: 0.05007791965991862
    val_talk: 0.14816000000000007
    wall_s: 737.8
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.99
    rollout_reward1: -109.51044074112217
    fit_loss: 0.009630955755710602
    val_success: 0.99
    val_reward1: -108.7727160340439
    val_error: 0.04194819258873015
    val_talk: 0.13914000000000007
    wall_s: 1111.6
