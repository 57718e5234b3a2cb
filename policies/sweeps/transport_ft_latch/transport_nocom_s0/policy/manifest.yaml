format: etcc-policy-1
task: transport
scheme: nocom
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig_latch
  layout:
  - e_fwd
  - e_left
  - sin_yaw_rel
  - v_fwd
  - v_left
  - w
  - p_fwd
  - p_left
  - cos_yaw_rel
  - c_Ffwd
  - c_Fleft
  - c_T
  - turn_latch
  mean:
  - 0.007813679985702038
  - -0.0007229561451822519
  - -0.0030866656452417374
  - 0.03860798105597496
  - 4.989580702385865e-05
  - -0.0013236444210633636
  - 0.1575770527124405
  - 0.003613133216276765
  - 0.05110742524266243
  - 1.3953913450241089
  - -0.005191116593778133
  - -0.009776285849511623
  - 0.004600000102072954
  std:
  - 0.3218526244163513
  - 0.24805894494056702
  - 0.7389479875564575
  - 0.10913782566785812
  - 0.028784768655896187
  - 0.13860662281513214
  - 0.2902386486530304
  - 0.3531603217124939
  - 0.6926516890525818
  - 3.296581745147705
  - 0.8050085306167603
  - 0.48000118136405945
  - 0.3704333007335663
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
  inputs: 13
  outputs: 3
training:
  command: etcc train --task transport --scheme nocom --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft_latch/transport_nocom_s0
    --set init_actor=policies/sweeps/transport_dagger_latch/transport_nocom_s0/policy --set obs_layout=ego_trig_latch
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=1.0 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40 --set 'teacher_set=follow_partner_edge=true
    k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275
    turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919
    brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986
    partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1'
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego_trig_latch
    episodes: 2720
    max_minutes: 40.0
    hidden: 256
    layers: 4
    twin_critic: true
    gamma: 0.99
    tau: 0.005
    lr_actor: 0.0001
    lr_critic: 0.001
    grad_clip: 1.0
    adam: fused
    batch_size: 2048
    buffer_size: 300000
    learning_starts: 16384
    update_every: 4
    updates_per_round: 2
    policy_delay: 2
    critic_warmup: 2000
    target_noise: 0.2
    target_noise_clip: 0.5
    n_envs: 32
    noise: ou
    noise_std: 0.05
    noise_std_final: 0.02
    noise_decay_episodes: 3000
    ou_theta: 0.05
    random_episodes: 0
    obs_norm: true
    guide: teacher
    guide_fraction: 0.25
    guide_episodes: 10000000
    guide_noise: 0.05
    guide_all_episodes: 64
    bc_pretrain_steps: 0
    bc_target: teacher
    bc_alpha_weight: 1.0
    teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861
      steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115
      margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691
      steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true
      talk_push_min_dist=0.1
    init_actor: policies/sweeps/transport_dagger_latch/transport_nocom_s0/policy
    bc_weight: 2.5
    bc_loss: mse
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1709.8
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: 5fea0a5f39f71e0cabd13504cd95daabfccce208
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft_latch/transport_nocom_s0
