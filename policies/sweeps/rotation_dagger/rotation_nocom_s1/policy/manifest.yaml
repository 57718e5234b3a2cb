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
  - 2.2625999684944276e-10
  - 4.763193173218383e-10
  - 0.5909106731414795
  - -1.3520189412474792e-09
  - -2.910452767679317e-09
  - -0.005275194998830557
  - -0.003305350197479129
  - -0.009641285054385662
  - 0.011176910251379013
  - -0.027293477207422256
  - 0.029027815908193588
  - -0.050134893506765366
  std:
  - 0.010022362694144249
  - 0.0100223608314991
  - 0.6311803460121155
  - 0.010022437199950218
  - 0.01002238318324089
  - 0.13831345736980438
  - 0.44330862164497375
  - 0.6992721557617188
  - 1.646221399307251
  - 4.686723232269287
  - 1.6835445165634155
  - 3.682574510574341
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme nocom --seed 1 --run-dir runs/sweeps/rotation_dagger/rotation_nocom_s1
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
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
  episodes: 800
  env_steps: 160000
  gradient_updates: 16000
  wall_time_s: 259.3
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
  git_commit: 2da442a8065abee0909f5de715ee352ca4db0532
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/rotation_dagger/rotation_nocom_s1
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.925
    fit_loss: 0.03378806263208389
    val_success: 0.67
    wall_s: 56.8
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.815
    fit_loss: 0.027815379202365875
    val_success: 0.84
    wall_s: 117.8
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.84
    fit_loss: 0.022103717550635338
    val_success: 0.97
    wall_s: 186.0
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.885
    fit_loss: 0.023608509451150894
    val_success: 0.84
    wall_s: 259.3
