# DAgger from the transport teacher with the ego_trig actor input (the payload's relative yaw as
# sin/cos) and cosine-scheduled fits of 16 000 steps, 3 rounds of 300 episodes; three seeds per
# scheme (python -m etcc_training.dagger). A run is finished when its run dir holds
# policy/manifest.yaml (an unfinished DAgger run goes on after its last finished round). One grid per
# seed, so that a sweep cut short has every scheme at the lower seeds. Why these settings:
# docs/training.md ("DAgger fit"). The runs exported to policies/sweeps/transport_dagger_trig
# were made with the code of a0a9215 (teacher stand-off 0.12 m, before 26d66e7 made it 0.09 m);
# each manifest's training.teacher.params and git_commit say so.
#
#   ./etcc sweep config/sweeps/transport_dagger_trig.yaml --max-concurrent 2
sweep_dir: runs/sweeps/transport_dagger_trig
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig]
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
