# DAgger students with one number of memory: the ego_trig_latch layout (ego_trig plus
# observation.turn_latch, the direction of the agent's previous executed command if that was a
# turn on the spot, else 0), and labels that keep a turn's direction once it has begun
# (teacher.hold_turn). Why: the students' stalls are a zero of the fitted yaw rate between the
# teacher's +-w_max turns on the spot (docs/training.md, "What the students miss"); the pilot
# with its own loop (benchmarks/dagger_turn_memory.md, two seeds) had 8.5 -> 3.5 stalls and
# 91.5 -> 93.3 % after its three rounds. The recipe of transport_dagger_v5.yaml with the teacher of
# transport_ft_v6.yaml (talk_push_min_dist=0.1), Ours seeds 0-2 (run 2026-12-25, exported), then
# Full and Nocom (the last grid: Full s0 2026-12-25 ninth session, the rest tenth session,
# exported); the fine-tune from these students is
# config/sweeps/transport_ft_latch.yaml.
#
#   ./etcc sweep config/sweeps/transport_dagger_latch.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_dagger_latch.yaml --export policies/sweeps/transport_dagger_latch
sweep_dir: runs/sweeps/transport_dagger_latch
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig_latch, --teacher-set, follow_partner_edge=true, k_heading=4.1361, turn_deg=106.6325, hold_deg=89.2318, cone_deg=19.8861, steer_gain=2.0492, steer_max=0.3275, turn_release_dist=0.134, lateral=0.083, turn_apex=0.816, turn_base=0.1115, margin=0.0342, standoff=0.0919, brake_acc=0.6413, stop_dist=0.0063, v_min_push=0.0998, edge_hyst_deg=42.1691, steer_vel_gain=-0.6606, stuck_speed=0.0986, partner_force=1.771, talk_stuck_range=0.0125, talk_push_stuck=true, talk_push_min_dist=0.1]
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
  # Full and Nocom with the same memory (run 2026-12-25, DAgger validation 0.89 / 0.89 / 0.86,
  # 0.91 / 0.91 / 0.89 for Full / Nocom s0-s2): the shipped transport Ours
  # reads the latch, the shipped Full and Nocom (transport_ft_v4) do not; these, then their
  # fine-tune, make the three schemes differ in the scheme alone again.
  - trainer: dagger
    tasks: [transport]
    schemes: [full, nocom]
    seeds: [0, 1, 2]
    args: *args
