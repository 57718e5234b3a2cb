# MADDPG fine-tuning of the rotation DAgger students (rotation_dagger_mixn), the transport recipe
# (config/sweeps/transport_ft.yaml) with one change: the trigger alpha is NOT anchored
# (bc_alpha_weight 0), so when each agent asks for estimates is learnt from Eq. (reward) --
# lambda1 per link against what the estimates are worth to the return -- while the motion
# (u_v, u_w) stays anchored to the rotation teacher (core.scripted.AgreeingRotationTeacher,
# never told a direction; bc_target teacher, bc_weight 2.5, which a quarter of the worlds are
# driven by). Each run starts from its own scheme and seed's DAgger actor (normaliser frozen),
# critic alone for its first 2 000 updates. Trained at N = 5, K = 2 (the paper's), nominal bar.
# The question (issue 11): does a trigger learnt from the reward talk where it pays, and does
# ETC's (one exchange a period, so a link is worth less) end up sparser than Ours'?
# Result of the pilot (Ours and ETC seed 0, stopped at ~1 260 episodes; docs/training.md, "What
# is left"): the free trigger stops talking (C at N = 5 1 787 -> 478 Ours, 2 088 -> 59 ETC) and
# loses the N = 3 team (99 -> 78 %, 98 -> 70 %). Not to be run further as it stands; the
# anchored A/B is config/sweeps/rotation_ft_anchor.yaml.
# Pilot first: Ours and ETC, seed 0; one grid per seed as in transport_ft. About 2.2 s a
# world-episode with two runs at once on 2 cores (N = 5, 200 steps), so 1 920 episodes
# take ~70 min: max_minutes 80 (the pilot started at 40 and was resumed).
#
#   ./etcc sweep config/sweeps/rotation_ft.yaml --max-concurrent 2 --only rotation_ours_s0 \
#       --only rotation_etc_s0
#   ./etcc sweep config/sweeps/rotation_ft.yaml --export policies/sweeps/rotation_ft
sweep_dir: runs/sweeps/rotation_ft
grids:
  - trainer: train
    tasks: [rotation]
    schemes: [ours, etc, full, nocom]
    seeds: [0]
    preset: fast_guided_ego
    set: &set
      init_actor: policies/sweeps/rotation_dagger_mixn/rotation_{scheme}_s{seed}/policy
      obs_layout: ego_abs
      hidden: 256
      n_agents: 5
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 0.0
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
      episodes: 1920
      max_minutes: 80
  - trainer: train
    tasks: [rotation]
    schemes: [ours, etc, full, nocom]
    seeds: [1]
    preset: fast_guided_ego
    set: *set
  - trainer: train
    tasks: [rotation]
    schemes: [ours, etc, full, nocom]
    seeds: [2]
    preset: fast_guided_ego
    set: *set
