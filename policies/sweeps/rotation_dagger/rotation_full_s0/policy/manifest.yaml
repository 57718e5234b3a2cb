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
  - -2.4047959179540612e-09
  - -1.789780990080203e-09
  - 0.5323820114135742
  - 1.4127523151330479e-08
  - 1.081678391301466e-08
  - -0.0028987769037485123
  - -0.01831512711942196
  - -0.007115008309483528
  - 0.09883185476064682
  - -0.10101906955242157
  - -0.022997785359621048
  - -0.03591800481081009
  std:
  - 0.010022364556789398
  - 0.010022362694144249
  - 0.6043229699134827
  - 0.010022491216659546
  - 0.010022426024079323
  - 0.14424432814121246
  - 0.43631598353385925
  - 0.6932408809661865
  - 1.6526325941085815
  - 1.9842582941055298
  - 1.0124608278274536
  - 1.4374691247940063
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme full --seed 0 --run-dir runs/sweeps/rotation_dagger/rotation_full_s0
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 613.2
  seed: 0
  train_world_seeds:
  - 0
  - 799
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: ef5bea7881516c6abefcbc9b38eb63539fd0e0bb
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_full_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 1.0
    fit_loss: 0.027436917647719383
    val_success: 0.33
    wall_s: 92.4
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.685
    fit_loss: 0.055361345410346985
    val_success: 0.8
    wall_s: 267.5
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.835
    fit_loss: 0.04796956852078438
    val_success: 0.94
    wall_s: 447.0
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.93
    fit_loss: 0.03860096633434296
    val_success: 0.92
    wall_s: 613.2
