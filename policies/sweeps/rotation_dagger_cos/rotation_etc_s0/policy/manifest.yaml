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
  - -1.2768591739487078e-09
  - 5.21699794475694e-10
  - 0.5692583322525024
  - 7.562950266049029e-09
  - -2.937292631344235e-09
  - -0.0046717203222215176
  - -0.006289121229201555
  - 0.015535618178546429
  - -0.07984902709722519
  - -0.05814792215824127
  - 0.04874115064740181
  - -0.031752366572618484
  std:
  - 0.0100223608314991
  - 0.0100223608314991
  - 0.6176708340644836
  - 0.01002237293869257
  - 0.010022366419434547
  - 0.13989408314228058
  - 0.44431307911872864
  - 0.6942234635353088
  - 1.649365782737732
  - 4.1090803146362305
  - 1.4741815328598022
  - 3.0327401161193848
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
  command: python -m etcc_training.dagger --task rotation --scheme etc --seed 0 --run-dir runs/sweeps/rotation_dagger_cos/rotation_etc_s0
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  wall_time_s: 1082.6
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_etc_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.94
    rollout_reward1: -112.55703548959914
    fit_loss: 0.010952548123896122
    val_success: 0.72
    val_reward1: -126.57211607526986
    val_error: 0.3621298468004123
    val_talk: 0.18503000000000008
    wall_s: 366.5
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.845
    rollout_reward1: -129.05962680116124
    fit_loss: 0.011460879817605019
    val_success: 0.96
    val_reward1: -111.32353462674882
    val_error: 0.08245432184888206
    val_talk: 0.15990000000000004
    wall_s: 727.1
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.91
    rollout_reward1: -121.24602793609773
    fit_loss: 0.006790888495743275
    val_success: 0.95
    val_reward1: -111.5437140140898
    val_error: 0.09569877963048727
    val_talk: 0.16203000000000006
    wall_s: 1082.6
