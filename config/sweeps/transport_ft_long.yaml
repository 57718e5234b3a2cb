# The transport fine-tune of config/sweeps/transport_ft.yaml run twice as long: 5 440
# world-episodes instead of 2 720, everything else the same. The training success of the
# transport_ft runs was still rising at their end (last eighth of the episodes 0.90-0.93 against
# 0.86-0.88 in the first; policies/sweeps/transport_ft/*/progress.csv), so the budget is the
# lever tried here. Nothing in the trainer depends on the budget (no schedule runs over
# `episodes`), so a transport_ft run resumed with the larger budget is this file's run: copy the
# finished transport_ft run dirs in first and the sweep continues each from its checkpoint.pt
# (2 720 episodes saved per run), or leave them out and it starts from the DAgger actor.
# max_minutes 100: it counts the whole run's wall time, the first 2 720 episodes included.
#
#   mkdir -p runs/sweeps/transport_ft_long
#   cp -r runs/sweeps/transport_ft/transport_* runs/sweeps/transport_ft_long/   # optional
#   ./etcc sweep config/sweeps/transport_ft_long.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_long.yaml --export policies/sweeps/transport_ft_long
sweep_dir: runs/sweeps/transport_ft_long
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
      episodes: 5440
      max_minutes: 100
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
