# DAgger from the v4 transport teacher (transport_dagger_v4.yaml's gains) with one change to its
# trigger, talk_push_stuck=true: an agent pushing a payload that does not move (slower than
# stuck_speed) sets alpha = +1, so that the symmetric link carries its force to the partner, who
# then follows its edge (docs/training.md, "Under load the partner's force is worth 6-8 points to
# the teacher"; docs/method.md). Development seeds 1200..1399, ours, 15 s, nominal / mass x1.3 /
# friction x1.3: 96.0 / 87.5 / 90.0 % -> 96.0 / 95.0 / 95.5 %, C 93-104 -> 226-229 (0.38 x
# Full's 600). Held-out seeds 0..199: benchmarks/teacher_transport_v5.md (the command at its
# top). Everything else as transport_dagger_v4.yaml (ego_trig, cosine fits of 16 000 steps, 3
# rounds of 300 episodes, nominal payloads; three seeds, one grid per seed), so the two are an
# A/B of the trigger. Ours only: Full's and Nocom's c_i do not depend on any alpha, so their
# teacher's motion, and the labels their students copy, are v4's (the alpha output they would
# also learn is not used by their schemes); transport_dagger_v4's Full and Nocom stand.
#
#   ./etcc sweep config/sweeps/transport_dagger_v5.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_dagger_v5.yaml --export policies/sweeps/transport_dagger_v5
sweep_dir: runs/sweeps/transport_dagger_v5
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig, --teacher-set, follow_partner_edge=true, k_heading=4.1361, turn_deg=106.6325, hold_deg=89.2318, cone_deg=19.8861, steer_gain=2.0492, steer_max=0.3275, turn_release_dist=0.134, lateral=0.083, turn_apex=0.816, turn_base=0.1115, margin=0.0342, standoff=0.0919, brake_acc=0.6413, stop_dist=0.0063, v_min_push=0.0998, edge_hyst_deg=42.1691, steer_vel_gain=-0.6606, stuck_speed=0.0986, partner_force=1.771, talk_stuck_range=0.0125, talk_push_stuck=true]
  - trainer: dagger
    tasks: [transport]
    schemes: [ours]
    seeds: [1]
    args: *args
  - trainer: dagger
    tasks: [transport]
    schemes: [ours]
    seeds: [2]
    args: *args
