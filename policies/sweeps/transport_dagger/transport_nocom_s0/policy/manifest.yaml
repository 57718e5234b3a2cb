format: etcc-policy-1
task: transport
scheme: nocom
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego
  layout:
  - e_fwd
  - e_left
  - e_yaw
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
  - -0.01119042094796896
  - -0.00025690224720165133
  - 0.0
  - 0.0328647643327713
  - -6.330059841275215e-05
  - 0.0011647058418020606
  - 0.1649908870458603
  - 0.0003537822049111128
  - 0.04567437246441841
  - 1.32810378074646
  - -0.0019439655588939786
  - -0.01227275375276804
  std:
  - 0.3479710519313812
  - 0.26702722907066345
  - 0.01003333367407322
  - 0.10213696956634521
  - 0.02774032950401306
  - 0.14797858893871307
  - 0.29069408774375916
  - 0.37044385075569153
  - 1.739768385887146
  - 3.4482643604278564
  - 0.6790480017662048
  - 0.505934476852417
  clip: 10.0
action:
  layout:
  - u_v
  - u_w
  - alpha
  scale:
  - 0.4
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
  command: python -m etcc_agent.training.dagger --scheme nocom --iterations 4 --episodes 300 --fit-steps
    6000 --run-dir /work/runs/transport_dagger256_nocom_s0
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego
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
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: true
  episodes: 1500
  env_steps: 225000
  gradient_updates: 30000
  wall_time_s: 915.1
  seed: 0
  train_world_seeds:
  - 0
  - 1499
  validation_world_seeds:
  - 990000000
  - 990000099
  teacher:
    class: core.teacher.TransportTeacher
    params:
      k_heading: 3.0
      turn_deg: 90.0
      hold_deg: 90.0
      cone_deg: 20.0
      steer_gain: 2.0
      steer_max: 0.3
      k_lateral: 2.0
      reverse_deg: 45.0
      far_dist: 0.1
      turn_release_dist: 0.12
      lateral: 0.11
      turn_apex: 0.85
      turn_base: 0.12
      margin: 0.04
      standoff: 0.12
      brake_acc: 0.8
      stop_dist: 0.015
      v_min_push: 0.06
      partner_force: 1.5
      touch_gap: 0.02
      talk_range: 0.45
  git_commit: f7e2fdcea9025c6af2b2016dd2d8307aeea9c37a
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: /work/runs/transport_dagger256_nocom_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 90000
    rollout_success: 0.7766666666666666
    fit_loss: 0.1546337902545929
    val_success: 0.38
    wall_s: 223.2
  - iteration: 1
    beta: 0.5
    samples: 180000
    rollout_success: 0.5966666666666667
    fit_loss: 0.20199458301067352
    val_success: 0.45
    wall_s: 420.8
  - iteration: 2
    beta: 0.25
    samples: 270000
    rollout_success: 0.5233333333333333
    fit_loss: 0.17497017979621887
    val_success: 0.61
    wall_s: 592.4
  - iteration: 3
    beta: 0.125
    samples: 360000
    rollout_success: 0.59
    fit_loss: 0.15564629435539246
    val_success: 0.52
    wall_s: 748.8
  - iteration: 4
    beta: 0.0625
    samples: 450000
    rollout_success: 0.5666666666666667
    fit_loss: 0.15817996859550476
    val_success: 0.47
    wall_s: 915.1
