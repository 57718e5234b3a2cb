# The paper's grid (Sec. V: three seeds of every scheme): transport Ours/Full/Nocom x 3 seeds,
# rotation Ours/Full/Nocom/ETC x 3 seeds, each with the recipe of the shipped policies
# (docs/training.md, "The recipe of the shipped policies") and the paper's episode budget.
#
#   ./etcc sweep config/sweeps/paper.yaml --dry-run          # what would start / resume / skip
#   ./etcc sweep config/sweeps/paper.yaml                    # this machine: cores // threads at once
#   ./etcc sweep config/sweeps/paper.yaml --backend ray --address HEAD:6379   # a Ray cluster
#
# 21 runs of 6e5-8e5 episodes: days on a workstation (docs/training.md, "Throughput"). Re-running
# the command continues every unfinished run from its checkpoint and skips the finished ones; cap
# a session with --set max_minutes (it counts each run's total wall time) if you need to.
sweep_dir: runs/sweeps/paper
ray:
  # with --backend ray the run dirs must be on a filesystem every node mounts at the same path,
  # and etcc_root an etcc checkout that `./etcc setup --with ray` prepared, at the same path on
  # every node (see docs/training.md, "Sweeps")
  sweep_dir: /shared/etcc/runs/sweeps/paper
  etcc_root: /shared/etcc
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set: {guide: scripted, guide_episodes: 1000000, episodes: 800000, checkpoint_minutes: 4}
  - trainer: train
    tasks: [rotation]
    schemes: [ours, full, nocom, etc]
    seeds: [0, 1, 2]
    preset: fast_guided
    set: {guide: scripted, guide_episodes: 1000000, batch_size: 256, episodes: 600000,
          checkpoint_minutes: 4}
