format: etcc-policy-1
task: transport
scheme: nocom
n_agents_trained: 2
K_trained: 1
task_file: transport.yaml
observation:
  name: ego_trig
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
  mean:
  - 0.012928016483783722
  - -0.001313532586209476
  - 0.011067446321249008
  - 0.039458777755498886
  - 0.00016235663497354835
  - -0.0025245908182114363
  - 0.199362114071846
  - 0.004626053385436535
  - 0.07332340627908707
  - 1.4343751668930054
  - 0.00017926395230460912
  - -0.017587313428521156
  std:
  - 0.3194727301597595
  - 0.2488488256931305
  - 0.7394564151763916
  - 0.1091826781630516
  - 0.03306257352232933
  - 0.1471516638994217
  - 0.2860395610332489
  - 0.3388773798942566
  - 0.6899960041046143
  - 3.3828999996185303
  - 0.8691580891609192
  - 0.5185281038284302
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
  command: etcc train --task transport --scheme nocom --seed 0 --preset fast_guided_ego --run-dir runs/sweeps/transport_ft/transport_nocom_s0
    --set init_actor=policies/sweeps/transport_dagger_rev0/transport_nocom_s0/policy --set obs_layout=ego_trig
    --set hidden=256 --set guide=teacher --set bc_target=teacher --set bc_alpha_weight=0.5 --set bc_weight=2.5
    --set guide_episodes=10000000 --set guide_all_episodes=64 --set bc_pretrain_steps=0 --set n_envs=32
    --set batch_size=2048 --set update_every=4 --set updates_per_round=2 --set learning_starts=16384 --set
    lr_actor=0.0001 --set critic_warmup=2000 --set episodes=2720 --set max_minutes=40
  preset: fast_guided_ego
  config:
    task: transport
    scheme: nocom
    n_agents: 0
    randomization: false
    seed: 0
    obs_layout: ego_trig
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
    bc_alpha_weight: 0.5
    init_actor: policies/sweeps/transport_dagger_rev0/transport_nocom_s0/policy
    bc_weight: 2.5
    device: auto
    threads: 1
    checkpoint_minutes: 5.0
    checkpoint_replay: true
    progress: false
  episodes: 2720
  env_steps: 408000
  gradient_updates: 6120
  wall_time_s: 1776.0
  seed: 0
  train_world_seeds:
  - 0
  - 2719
  git_commit: bd646a332c7a4f61a48aa1217e586abe522b6148
  env_backend: etcc_sim.env.BatchEnv
  device: cpu
  run_dir: runs/sweeps/transport_ft/transport_nocom_s0
evaluation:
  command: etcc evaluate --tasks transport --sweep policies/sweeps/transport_ft --ship-median --seed-trials
    500 --robustness --out results --force --merge --update-manifests --workers 2
  time: '2026-12-23 23:17:14'
  seeds:
  - 1000000000
  - 1000000999
  trials: 1000
  E: 0.051052
  C: 0.0
  success: 0.915
  P: 7.855301
  std:
    E: 0.129812
    C: 0.0
    P: 3.225711
