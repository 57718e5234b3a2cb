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
  - 5.816809811598489e-10
  - -2.359092921011552e-10
  - 0.6940222382545471
  - -3.5035365719693345e-09
  - 1.4703700479401505e-09
  - -0.0006122792838141322
  - 0.0018586238147690892
  - -0.01492918748408556
  - 0.05732801929116249
  - -0.07716090977191925
  - -0.003095154417678714
  - 0.03192364424467087
  std:
  - 0.010017678141593933
  - 0.010017678141593933
  - 0.6489615440368652
  - 0.010017692111432552
  - 0.01001768372952938
  - 0.12952032685279846
  - 0.4245539903640747
  - 0.7233741283416748
  - 1.6295299530029297
  - 5.307626724243164
  - 1.5907808542251587
  - 4.267489910125732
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 2 --run-dir runs/sweeps/rotation_dagger_mixn/rotation_nocom_s2
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize --n-agents
    5 3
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
  episodes: 1200
  env_steps: 240000
  gradient_updates: 48000
  wall_time_s: 1153.7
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
  run_dir: runs/sweeps/rotation_dagger_mixn/rotation_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 320000
    episodes: 400
    rollout_success: 0.7875
    rollout_reward1: -141.92658658918893
    fit_loss: 0.007700677961111069
    val_success: 0.53
    val_reward1: -161.20663640250447
    val_error: 0.5707363925810296
    val_talk: 0.3519133333333335
    wall_s: 347.4
    val_success_n:
      '5': 0.69
      '3': 0.37
  - iteration: 1
    beta: 0.5
    samples: 640000
    episodes: 800
    rollout_success: 0.7075
    rollout_reward1: -145.13290031402764
    fit_loss: 0.003925487399101257
    val_success: 0.81
    val_reward1: -140.31535468789463
    val_error: 0.2885703567957835
    val_talk: 0.29494666666666686
    wall_s: 663.5
    val_success_n:
      '5': 0.91
      '3': 0.71
  - iteration: 2
    beta: 0.25
    samples: 960000
    episodes: 1200
    rollout_success: 0.8525
    rollout_reward1: -130.71471824552592
    fit_loss: 0.0038355966098606586
    val_success: 0.825
    val_reward1: -138.59572310878588
    val_error: 0.27015113791883144
    val_talk: 0.2840950000000002
    wall_s: 1153.7
    val_success_n:
      '5': 0.9
      '3': 0.75
