# MADDPG fine-tuning of the transport DAgger students (transport_dagger_rev0), anchored to the
# teacher: the reward sees the clock and the stalls, which the teacher's labels do not. Each run
# starts from its own scheme and seed's DAgger actor (whose normaliser stays frozen), learns the
# critic alone for its first 2 000 updates (critic_warmup), then the actor at lr 1e-4 under a
# TD3+BC term towards the teacher's label on every transition (bc_target teacher, bc_weight 2.5,
# alpha at half weight); the teacher drives a quarter of the worlds. 2 720 world-episodes
# (about 30 min a run, two at once on 2 cores). One grid per seed, so that a sweep cut short
# has every scheme at the lower seeds; {scheme} and {seed} in init_actor are each run's own.
# Pilot (2026-12-23, Ours only, the same settings run by hand): docs/training.md, "What is left".
#
#   ./etcc sweep config/sweeps/transport_ft.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft.yaml --export policies/sweeps/transport_ft
sweep_dir: runs/sweeps/transport_ft
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    preset: fast_guided_ego
    set: &set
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
      max_minutes: 40
  - trainer: train
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [1]
    preset: fast_guided_ego
    set: *set
  - trainer: train
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [2]
    preset: fast_guided_ego
    set: *set
