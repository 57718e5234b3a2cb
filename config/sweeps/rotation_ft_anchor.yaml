# As config/sweeps/rotation_ft.yaml, but the trigger stays anchored as in transport_ft
# (bc_alpha_weight 0.5: alpha is pulled to the teacher's at half the motion's weight) and 1 280
# world-episodes (51 min a run, two at once). Why: the free trigger of rotation_ft learnt to
# stop talking within ~900 actor steps and lost the N = 3 team (docs/training.md, "What is
# left", "Rotation fine-tune"); this asks whether the transport recipe itself carries over.
# Result (Ours and ETC seed 0, 2026-12-24; docs/training.md, "What is left"): no change past the
# noise at N = 3 / 5 / 8, neither in success nor in C; not run further.
#
#   ./etcc sweep config/sweeps/rotation_ft_anchor.yaml --max-concurrent 2 --only rotation_ours_s0 \
#       --only rotation_etc_s0
#   ./etcc sweep config/sweeps/rotation_ft_anchor.yaml --export policies/sweeps/rotation_ft_anchor
sweep_dir: runs/sweeps/rotation_ft_anchor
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
      episodes: 1280
      max_minutes: 60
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
