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
  - -1.9949153440279588e-09
  - 2.3115589442568307e-09
  - 0.6017302870750427
  - 1.2303708274430392e-08
  - -1.3961970246612054e-08
  - -0.002877105725929141
  - -0.010035277344286442
  - 0.013270369730889797
  - -0.08437826484441757
  - 0.007923264987766743
  - 0.0562078021466732
  - -0.01897577755153179
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6287149786949158
  - 0.01002244371920824
  - 0.010022413916885853
  - 0.1374591737985611
  - 0.4460858702659607
  - 0.7012174129486084
  - 1.6493993997573853
  - 4.79787015914917
  - 1.5836684703826904
  - 3.8302512168884277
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 0 --run-dir runs/sweeps/rotation_dagger_cos/rotation_nocom_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: nocom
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
  wall_time_s: 1054.2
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.905
    rollout_reward1: -119.10149020950581
    fit_loss: 0.00919184647500515
    val_success: 0.92
    val_reward1: -123.33892658836578
    val_error: 0.14256450606111823
    val_talk: 0.1917000000000001
    wall_s: 356.4
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.85
    rollout_reward1: -134.37681251380792
    fit_loss: 0.005627867765724659
    val_success: 0.93
    val_reward1: -117.0717551772415
    val_error: 0.12330883980352883
    val_talk: 0.1826300000000001
    wall_s: 710.9
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.9
    rollout_reward1: -121.617567184726
    fit_loss: 0.005025498103350401
    val_success: 0.92
    val_reward1: -117.90437899273513
    val_error: 0.13606828491201478
    val_talk: 0.18767000000000011
    wall_s: 1054.2
