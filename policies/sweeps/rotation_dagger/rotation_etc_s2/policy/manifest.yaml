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
  - -1.3895837813748813e-09
  - -3.3196105864163883e-09
  - 0.568482518196106
  - 8.541914731097222e-09
  - 2.0202485018216976e-08
  - 0.004822439979761839
  - 0.017270680516958237
  - -0.013065886683762074
  - 0.05173596739768982
  - 0.08072619885206223
  - -0.03975481912493706
  - 0.043711915612220764
  std:
  - 0.010022363625466824
  - 0.010022362694144249
  - 0.6200671792030334
  - 0.010022485628724098
  - 0.010022426024079323
  - 0.13990166783332825
  - 0.4417822062969208
  - 0.6956457495689392
  - 1.6597144603729248
  - 4.139912128448486
  - 1.5634127855300903
  - 3.068106174468994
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
  command: python -m etcc_agent.training.dagger --task rotation --scheme etc --seed 2 --run-dir runs/sweeps/rotation_dagger/rotation_etc_s2
    --layout ego_abs --iterations 3 --episodes 200 --fit-steps 4000
  preset: fast_guided_ego
  config:
    task: rotation
    scheme: etc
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
  wall_time_s: 227.3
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
  run_dir: runs/sweeps/rotation_dagger/rotation_etc_s2
  dagger_log:
  - iteration: 0
    beta: 1.0
    samples: 200000
    rollout_success: 0.96
    fit_loss: 0.02695509046316147
    val_success: 0.44
    wall_s: 59.3
  - iteration: 1
    beta: 0.5
    samples: 400000
    rollout_success: 0.745
    fit_loss: 0.047541022300720215
    val_success: 0.88
    wall_s: 115.3
  - iteration: 2
    beta: 0.25
    samples: 600000
    rollout_success: 0.85
    fit_loss: 0.04554246738553047
    val_success: 0.9
    wall_s: 171.5
  - iteration: 3
    beta: 0.125
    samples: 800000
    rollout_success: 0.905
    fit_loss: 0.031067609786987305
    val_success: 0.97
    wall_s: 227.3
