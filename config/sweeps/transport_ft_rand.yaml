# The transport fine-tune of config/sweeps/transport_ft.yaml with the task's payload
# randomisation on (randomization: true: every training world draws its payload mass x0.7..1.3,
# floor friction x0.6..1.3 and contact friction from the task file's `randomization` ranges), so
# that the reward sees heavy, light, slippery and grippy payloads. Everything else is that file's:
# each run starts from its own seed's DAgger actor (transport_dagger_rev0), which makes it an A/B
# against transport_ft on the same start. Ours only (the scheme the robustness target is about).
# max_minutes 55 (40 there) only so that an evaluation running beside it cannot cut a run short
# of its 2 720 episodes.
#
#   ./etcc sweep config/sweeps/transport_ft_rand.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_rand.yaml --export policies/sweeps/transport_ft_rand
sweep_dir: runs/sweeps/transport_ft_rand
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set:
      randomization: true
      init_actor: policies/sweeps/transport_dagger_rev0/transport_{scheme}_s{seed}/policy
      obs_layout: ego_trig
      hidden: 256
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 0.5
      bc_weight: 2.5
      guide_episodes: 10000000
      guide_all_episodes: 64
      bc_pretrain_steps: 0
      n_envs: 32
      batch_size: 2048
      update_every: 4
      updates_per_round: 2
      learning_starts: 16384
      lr_actor: 1.0e-4
      critic_warmup: 2000
      episodes: 2720
      max_minutes: 55
