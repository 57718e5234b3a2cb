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
  - 1.2656780068454054e-09
  - -2.5009632143024874e-09
  - 0.5907161235809326
  - -7.464309170757133e-09
  - 1.5268957653802318e-08
  - 0.004902468994259834
  - 0.015079725533723831
  - -0.018992165103554726
  - 0.035759337246418
  - 0.050252765417099
  - -0.04325791448354721
  - 0.04873678460717201
  std:
  - 0.010022364556789398
  - 0.010022362694144249
  - 0.6294015049934387
  - 0.01002250611782074
  - 0.010022428818047047
  - 0.1374218910932541
  - 0.44525763392448425
  - 0.7014330625534058
  - 1.6578515768051147
  - 4.700639247894287
  - 1.6858313083648682
  - 3.708362102508545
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme nocom --seed 2 --run-dir runs/sweeps/rotation_dagger/rotation_nocom_s2
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 230.1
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
  run_dir: runs/sweeps/rotation_dagger/rotation_nocom_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.93
    fit_loss: 0.02019384875893593
    val_success: 0.44
    wall_s: 57.0
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.68
    fit_loss: 0.03749511018395424
    val_success: 0.77
    wall_s: 116.0
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.8
    fit_loss: 0.02795262634754181
    val_success: 0.87
    wall_s: 173.7
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.885
    fit_loss: 0.027211027219891548
    val_success: 0.89
    wall_s: 230.1
evaluation:
  command: etcc evaluate --tasks rotation --sweep policies/sweeps/rotation_dagger --ship-median --seed-trials
    500 --out results --force --merge --update-manifests --workers 2
  time: '2026-12-15 20:28:46'
  seeds:
  - 1000000000
  - 1000000999
  trials_per_N: 1000
  per_N:
    '3':
      E_deg: 31.143018
      success: 0.622
      C: 0.0
      P: 10.216559
      R_c: 0.0
    '4':
      E_deg: 13.981392
      success: 0.841
      C: 0.0
      P: 9.916766
      R_c: 0.0
    '5':
      E_deg: 11.819826
      success: 0.871
      C: 0.0
      P: 9.66992
      R_c: 0.0
    '6':
      E_deg: 6.519736
      success: 0.936
      C: 0.0
      P: 9.429167
      R_c: 0.0
    '7':
      E_deg: 5.723139
      success: 0.947
      C: 0.0
      P: 9.217318
      R_c: 0.0
    '8':
      E_deg: 4.060859
      success: 0.968
      C: 0.0
      P: 8.998967
      R_c: 0.0
