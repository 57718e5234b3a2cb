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
  - -1.1967805912949103e-10
  - 1.0635229363842313e-09
  - 0.5368599891662598
  - 6.435891264366944e-10
  - -6.4133138799604694e-09
  - 0.0022069676779210567
  - -0.0005982579896226525
  - -0.010187658481299877
  - 0.006107547786086798
  - -0.02618168108165264
  - 0.013889314606785774
  - 0.06494532525539398
  std:
  - 0.010022362694144249
  - 0.010022361762821674
  - 0.6098577976226807
  - 0.010022434405982494
  - 0.010022390633821487
  - 0.14564013481140137
  - 0.4359016418457031
  - 0.6863715648651123
  - 1.6603138446807861
  - 1.9796074628829956
  - 0.9834625124931335
  - 1.4558930397033691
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
  command: python -m etcc_training.dagger --task rotation --scheme full --seed 1 --run-dir runs/sweeps/rotation_dagger_cos/rotation_full_s1
    --layout ego_abs --iterations 2 --episodes 200 --fit-steps 16000 --schedule cos --randomize
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: full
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
  wall_time_s: 2088.6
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
  run_dir: runs/sweeps/rotation_dagger_cos/rotation_full_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    episodes: 200
    rollout_success: 0.995
    rollout_reward1: -105.99912601914588
    fit_loss: 0.015694918110966682
    val_success: 0.34
    val_reward1: -149.25239524188163
    val_error: 0.6864207409499795
    val_talk: 0.19905000000000012
    wall_s: 704.0
  - iteration: 1
    beta: 0.5
    samples: 400000
    episodes: 400
    rollout_success: 0.74
    rollout_reward1: -128.90677283802503
    fit_loss: 0.012417014688253403
    val_success: 0.96
    val_reward1: -118.47724083240695
    val_error: 0.039955537576715675
    val_talk: 0.16435000000000005
    wall_s: 1592.6
  - iteration: 2
    beta: 0.25
    samples: 600000
    episodes: 600
    rollout_success: 0.91
    rollout_reward1: -120.11742916292835
    fit_loss: 0.009850723668932915
    val_success: 1.0
    val_reward1: -110.01920195856093
    val_error: 0.020903009561103154
    val_talk: 0.14317000000000005
    wall_s: 2088.6
