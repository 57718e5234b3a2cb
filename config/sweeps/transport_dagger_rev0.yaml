# DAgger from the transport teacher without its back-up band (TeacherParams.reverse_deg 0, the
# default since 2026-12-22: at the band's edge the label jumped from "turn on the spot" to "back
# up", which the fits averaged into standing still; one fit: student 73.7 -> 82.7 %,
# benchmarks/dagger_fit_reverse0.md). Otherwise as transport_dagger_trig.yaml: the ego_trig
# input, cosine fits of 16 000 steps, 3 rounds of 300 episodes; three seeds per scheme. A run is
# finished when its run dir holds policy/manifest.yaml (an unfinished DAgger run goes on
# after its last finished round). One grid per seed, so that a sweep cut short has every scheme at the
# lower seeds.
#
#   ./etcc sweep config/sweeps/transport_dagger_rev0.yaml --max-concurrent 2
sweep_dir: runs/sweeps/transport_dagger_rev0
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
