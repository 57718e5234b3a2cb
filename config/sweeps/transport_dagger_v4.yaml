# DAgger from the transport teacher found by the joint search over its gains (2026-12-24,
# benchmarks/teacher_search.md: candidate #4, the best of three on fresh development seeds
# 1200..1599; the partner and drift fixes on, every other gain moved a little). Held-out seeds
# 0..199, 15 s (python -m etcc_sim.teacher_eval --schemes full ours nocom --conditions nominal
# mass=0.7 mass=1.3 friction=0.6 friction=1.3 --teacher-set ...,
# benchmarks/teacher_transport_search.md), full / ours / nocom nominal: 94.5 / 98.5 / 98.5 %
# (the shipped students' teacher: 92.5 / 95.0 / 95.0 %). Everything else as
# transport_dagger_rev0.yaml, so the two are an A/B of the teacher: ego_trig, cosine fits of
# 16 000 steps, 3 rounds of 300 episodes, nominal payloads; three seeds per scheme, one grid per
# seed. A run is finished when its run dir holds policy/manifest.yaml; an unfinished DAgger run
# goes on after its last finished round.
#
#   ./etcc sweep config/sweeps/transport_dagger_v4.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_dagger_v4.yaml --export policies/sweeps/transport_dagger_v4
sweep_dir: runs/sweeps/transport_dagger_v4
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig, --teacher-set, follow_partner_edge=true, k_heading=4.1361, turn_deg=106.6325, hold_deg=89.2318, cone_deg=19.8861, steer_gain=2.0492, steer_max=0.3275, turn_release_dist=0.134, lateral=0.083, turn_apex=0.816, turn_base=0.1115, margin=0.0342, standoff=0.0919, brake_acc=0.6413, stop_dist=0.0063, v_min_push=0.0998, edge_hyst_deg=42.1691, steer_vel_gain=-0.6606, stuck_speed=0.0986, partner_force=1.771, talk_stuck_range=0.0125]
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
