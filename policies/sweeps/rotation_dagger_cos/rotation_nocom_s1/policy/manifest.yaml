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
  - 7.027309845142327e-10
  - -5.822490267703984e-10
  - 0.6408703327178955
  - -4.368218231576293e-09
  - 3.6803664560380867e-09
  - 0.001339961658231914
  - 0.00823723990470171
  - -0.027630669996142387
  - -0.01863781176507473
  - -0.1001066192984581
  - 0.02799258753657341
  - -0.01203146856278181
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6448476910591125
  - 0.010022428818047047
  - 0.010022385977208614
  - 0.13604280352592468
  - 0.4392832815647125
  - 0.6979628205299377
  - 1.6548974514007568
  - 5.029645919799805
  - 1.6903340816497803
  - 3.97927188873291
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
  command: python -m etcc_training.dagger --task rotation --scheme nocom --seed 1 --run-dir runs/sweeps/rotation_dagger_cos/rotation_nocom_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: nocom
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
  wall_time_s: 2059.4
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.865
    rollout_reward1: -126.9839210660817
    fit_loss: 0.011847228743135929
    val_success: 0.86
    val_reward1: -129.86301553613058
    val_error: 0.21195195025260938
    val_talk: 0.23405000000000015
    wall_s: 674.2
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.87
    rollout_reward1: -128.9010413789464
    fit_loss: 0.00524182291701436
    val_success: 0.95
    val_reward1: -113.35910805526821
    val_error: 0.09547324403044635
    val_talk: 0.16317000000000006
    wall_s: 1554.2
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.945
    rollout_reward1: -113.32995266766109
    fit_loss: 0.005222616717219353
    val_success: 0.94
    val_reward1: -113.72338132044348
    val_error: 0.11134361172463357
    val_talk: 0.17009000000000007
    wall_s: 2059.4
