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
  - -5.613912668067655e-10
  - 7.353368469686927e-10
  - 0.5377378463745117
  - 3.2395748306157657e-09
  - -4.403369668892765e-09
  - 0.002208221238106489
  - 0.0007898444891907275
  - -0.01315783616155386
  - 0.00791206955909729
  - -0.13006363809108734
  - 0.0014687636867165565
  - 0.05553165823221207
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6101821660995483
  - 0.010022432543337345
  - 0.010022388771176338
  - 0.14557388424873352
  - 0.4383890926837921
  - 0.6855075359344482
  - 1.661252498626709
  - 3.656491279602051
  - 1.45110285282135
  - 2.6958858966827393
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
  command: python -m etcc_training.dagger --task rotation --scheme ours --seed 1 --run-dir runs/sweeps/rotation_dagger_cos/rotation_ours_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: ours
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
  wall_time_s: 1123.4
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_ours_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.995
    rollout_reward1: -106.17463275733648
    fit_loss: 0.015930475667119026
    val_success: 0.86
    val_reward1: -121.55065093466432
    val_error: 0.1629859366026957
    val_talk: 0.16390000000000007
    wall_s: 358.1
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.915
    rollout_reward1: -119.10206512711379
    fit_loss: 0.009337850846350193
    val_success: 0.98
    val_reward1: -110.55600985048808
    val_error: 0.054400690528875605
    val_talk: 0.14838000000000007
    wall_s: 746.7
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.98
    rollout_reward1: -110.73525648559993
    fit_loss: 0.006028101313859224
    val_success: 0.97
    val_reward1: -110.92141613077443
    val_error: 0.0570692046290008
    val_talk: 0.15328000000000006
    wall_s: 1123.4
