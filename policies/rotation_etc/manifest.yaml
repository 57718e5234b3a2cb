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
  - 6.571284627554519e-10
  - -3.4533717552243104e-10
  - 0.5831928849220276
  - -3.849267571354176e-09
  - 1.916707237370474e-09
  - -0.0026359902694821358
  - 0.0023241257295012474
  - -0.00856054201722145
  - 0.051058877259492874
  - -0.003828064538538456
  - -0.016451988369226456
  - -0.031365226954221725
  std:
  - 0.010022364556789398
  - 0.010022361762821674
  - 0.62666255235672
  - 0.01002251636236906
  - 0.01002239715307951
  - 0.139252170920372
  - 0.44013094902038574
  - 0.6953942775726318
  - 1.6440376043319702
  - 4.244566917419434
  - 1.5703171491622925
  - 3.0785348415374756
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme etc --seed 1 --run-dir runs/sweeps/rotation_dagger/rotation_etc_s1
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 355.2
  seed: 1
  train_world_seeds:
  - 10000000
  - 10000799
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.scripted.AgreeingRotationTeacher
    params:
      w_moving: 0.005
      c_pushing: 0.3
      talk_until_deg: 10.0
  git_commit: ce1328f3d03cab5d995f335217f974c132f6ec13
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_etc_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.93
    fit_loss: 0.031189877539873123
    val_success: 0.61
    wall_s: 94.8
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.77
    fit_loss: 0.04059601575136185
    val_success: 0.86
    wall_s: 189.4
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.875
    fit_loss: 0.03674342855811119
    val_success: 0.93
    wall_s: 279.9
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.885
    fit_loss: 0.027848385274410248
    val_success: 0.94
    wall_s: 355.2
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
      E_deg: 16.924115
      success: 0.778
      C: 2198.33
      P: 11.342031
      R_c: 1.0
    '4':
      E_deg: 6.997128
      success: 0.921
      C: 2262.09
      P: 10.440282
      R_c: 0.996486
    '5':
      E_deg: 7.469576
      success: 0.923
      C: 2427.07
      P: 9.803467
      R_c: 0.997109
    '6':
      E_deg: 7.063832
      success: 0.928
      C: 2439.26
      P: 9.453556
      R_c: 0.558508
    '7':
      E_deg: 3.801289
      success: 0.968
      C: 2253.12
      P: 9.265909
      R_c: 0.262304
    '8':
      E_deg: 2.619277
      success: 0.983
      C: 2259.59
      P: 9.026857
      R_c: 0.10662
