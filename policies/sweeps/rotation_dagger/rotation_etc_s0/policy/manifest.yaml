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
  - -1.1648534359309792e-09
  - 1.388402726121285e-10
  - 0.5965110063552856
  - 6.741386116004833e-09
  - -1.0731919797279943e-09
  - -0.0043437364511191845
  - -0.019942699000239372
  - -0.026419876143336296
  - 0.1041746735572815
  - -0.12847121059894562
  - -0.034058451652526855
  - -0.060421172529459
  std:
  - 0.010022361762821674
  - 0.0100223608314991
  - 0.6281000971794128
  - 0.010022400878369808
  - 0.010022378526628017
  - 0.13762865960597992
  - 0.44060632586479187
  - 0.7006646394729614
  - 1.6560152769088745
  - 4.393528938293457
  - 1.5841699838638306
  - 3.215378999710083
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme etc --seed 0 --run-dir runs/sweeps/rotation_dagger/rotation_etc_s0
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 433.4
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
  git_commit: 29977b8779b3bc84b9cdbc0449f08ab664dfee05
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_etc_s0
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.92
    fit_loss: 0.03992713242769241
    val_success: 0.6
    wall_s: 86.2
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.775
    fit_loss: 0.042607154697179794
    val_success: 0.78
    wall_s: 196.8
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.85
    fit_loss: 0.029568111523985863
    val_success: 0.87
    wall_s: 306.5
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.835
    fit_loss: 0.028146689757704735
    val_success: 0.92
    wall_s: 433.4
