# DAgger from the transport teacher (python -m etcc_agent.training.dagger), three seeds per
# scheme; a run is finished when its run dir holds policy/manifest.yaml (a DAgger run has no
# checkpoint: an unfinished one starts again from the beginning).
#
#   ./etcc sweep config/sweeps/transport_dagger.yaml
sweep_dir: runs/sweeps/transport_dagger
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0, 1, 2]
    args: [--iterations, "4", --episodes, "300", --fit-steps, "6000"]
