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
  - 1.3769198003998895e-09
  - -3.2212599254677343e-10
  - 0.54133141040802
  - -8.134375839574659e-09
  - 1.7618140280006855e-09
  - 0.004958112258464098
  - 0.015978367999196053
  - -0.007876867428421974
  - 0.09884566068649292
  - 0.050134219229221344
  - -0.030901741236448288
  - 0.04453074559569359
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6097416281700134
  - 0.010022420436143875
  - 0.010022391565144062
  - 0.14316484332084656
  - 0.43414556980133057
  - 0.6938058137893677
  - 1.6560815572738647
  - 2.081939458847046
  - 1.017932653427124
  - 1.4449442625045776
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme full --seed 2 --run-dir runs/sweeps/rotation_dagger/rotation_full_s2
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: full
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
  wall_time_s: 312.1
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
  run_dir: runs/sweeps/rotation_dagger/rotation_full_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.99
    fit_loss: 0.024826398119330406
    val_success: 0.37
    wall_s: 81.7
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.625
    fit_loss: 0.04169701784849167
    val_success: 0.59
    wall_s: 165.7
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.63
    fit_loss: 0.051695816218853
    val_success: 0.83
    wall_s: 243.5
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.825
    fit_loss: 0.03405242785811424
    val_success: 0.95
    wall_s: 312.1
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
      E_deg: 10.964515
      success: 0.849
      C: 6000.0
      P: 11.385041
      R_c: 1.0
    '4':
      E_deg: 3.281251
      success: 0.964
      C: 9987.89
      P: 10.645643
      R_c: 1.0
    '5':
      E_deg: 3.948999
      success: 0.961
      C: 12647.42
      P: 10.106868
      R_c: 1.0
    '6':
      E_deg: 39.957363
      success: 0.519
      C: 14062.55
      P: 9.381696
      R_c: 0.51347
    '7':
      E_deg: 46.932595
      success: 0.402
      C: 16535.0
      P: 10.248756
      R_c: 0.246875
    '8':
      E_deg: 37.60373
      success: 0.525
      C: 19365.07
      P: 11.001143
      R_c: 0.11949
