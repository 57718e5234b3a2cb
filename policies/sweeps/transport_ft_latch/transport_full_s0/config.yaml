task: transport
scheme: full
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
teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318
  cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083
  turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413
  stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606
  stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true
  talk_push_min_dist=0.1
init_actor: policies/sweeps/transport_dagger_latch/transport_full_s0/policy
bc_weight: 2.5
bc_loss: mse
device: auto
threads: 1
checkpoint_minutes: 5.0
checkpoint_replay: true
progress: false
