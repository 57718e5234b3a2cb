# DAgger from the transport teacher with its two 2026-12-24 changes switched on: a newcomer takes
# the edge its partner pushes while the payload is stuck (follow_partner_edge, stuck_speed 0.1)
# and drift steering (steer_vel_gain -0.5). Held-out seeds 0..199, full, 15 s, nominal / mass
# x0.7 / x1.3 / floor friction x0.6 / x1.3: 92.5 / 95.5 / 87.5 / 95.0 / 89.0 % against 92.5 /
# 95.5 / 85.5 / 92.5 / 83.0 % without them (docs/method.md, "The partner's edge"). Everything
# else as transport_dagger_rev0.yaml, so the two are an A/B of the teacher.
#
#   ./etcc sweep config/sweeps/transport_dagger_rev1.yaml --max-concurrent 2
sweep_dir: runs/sweeps/transport_dagger_rev1
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig, --teacher-set, follow_partner_edge=true, stuck_speed=0.1,
                 steer_vel_gain=-0.5]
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
