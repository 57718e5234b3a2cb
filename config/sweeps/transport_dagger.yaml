# DAgger from the transport teacher (python -m etcc_training.dagger), three seeds per
# scheme; a run is finished when its run dir holds policy/manifest.yaml (an unfinished DAgger
# run goes on after its last finished round, from dagger_checkpoint.pt). One grid per seed, so
# that a sweep cut short has every scheme at the lower seeds.
#
#   ./etcc sweep config/sweeps/transport_dagger.yaml
sweep_dir: runs/sweeps/transport_dagger
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    args: &args [--iterations, "4", --episodes, "300", --fit-steps, "6000"]
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [1]
    args: *args
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [2]
    args: *args
