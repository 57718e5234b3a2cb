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
  - 3.577228513407249e-10
  - -6.276992814413518e-10
  - 0.538841724395752
  - -1.8778558708021365e-09
  - 3.6518441604016516e-09
  - 0.004954463802278042
  - 0.012133901007473469
  - -0.00440196180716157
  - 0.10281810909509659
  - 0.11949119716882706
  - -0.03232211247086525
  - 0.043161541223526
  std:
  - 0.010022361762821674
  - 0.0100223608314991
  - 0.6089944839477539
  - 0.010022412985563278
  - 0.010022382251918316
  - 0.14301149547100067
  - 0.4351526200771332
  - 0.6932289600372314
  - 1.6581926345825195
  - 3.771059036254883
  - 1.464146614074707
  - 2.744720935821533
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme ours --seed 2 --run-dir runs/sweeps/rotation_dagger/rotation_ours_s2
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 325.2
  seed: 2
  train_world_seeds:
  - 20000000
  - 20000799
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: 629d595c82fdbfb3d2a0e204899485ee6efc6e9b
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_ours_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.99
    fit_loss: 0.024088583886623383
    val_success: 0.6
    wall_s: 83.5
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.775
    fit_loss: 0.05636762082576752
    val_success: 0.86
    wall_s: 174.4
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.9
    fit_loss: 0.051571425050497055
    val_success: 0.97
    wall_s: 262.0
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.975
    fit_loss: 0.029981302097439766
    val_success: 0.92
    wall_s: 325.2
