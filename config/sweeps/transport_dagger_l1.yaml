# DAgger from the searched transport teacher (transport_dagger_v4.yaml) with the absolute-error
# fit (dagger.py --loss l1) instead of the squared one; everything else as transport_dagger_v4, so
# the two are an A/B of the fit loss. Why: where neighbouring states carry opposite labels (a turn
# on the spot at +w_max beside one at -w_max) the squared error fits their mean, a standstill the
# student then sits in; the absolute error fits their median, one of the two. One round 0 of the
# same 300 teacher episodes, 20 000 cosine steps, 300 validation episodes (python
# benchmarks/dagger_fit.py --variants trig20k trig20k_l1 --val-episodes 300 --teacher-set ...,
# benchmarks/dagger_fit_l1.md): mse 80.0 %, l1 88.7 %. Ours and Full of each seed first, Nocom
# last; a run is finished when its run dir holds policy/manifest.yaml. Result (seed 0, after the
# three rounds; benchmarks/transport_dagger_l1_s0.md): no gain over mse (nominal Ours 91.3 ->
# 89.0 %, Full 91.0 -> 87.3 %), so seeds 1-2 and Nocom were not run (docs/training.md).
#
#   ./etcc sweep config/sweeps/transport_dagger_l1.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_dagger_l1.yaml --export policies/sweeps/transport_dagger_l1
sweep_dir: runs/sweeps/transport_dagger_l1
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos, --loss, l1, --layout, ego_trig, --teacher-set,
                 follow_partner_edge=true, k_heading=4.1361, turn_deg=106.6325, hold_deg=89.2318, cone_deg=19.8861, steer_gain=2.0492, steer_max=0.3275, turn_release_dist=0.134, lateral=0.083, turn_apex=0.816, turn_base=0.1115, margin=0.0342, standoff=0.0919, brake_acc=0.6413, stop_dist=0.0063, v_min_push=0.0998, edge_hyst_deg=42.1691, steer_vel_gain=-0.6606, stuck_speed=0.0986, partner_force=1.771, talk_stuck_range=0.0125]
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full]
    seeds: [1]
    args: *args
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full]
    seeds: [2]
    args: *args
  - trainer: dagger
    tasks: [transport]
    schemes: [nocom]
    seeds: [0, 1, 2]
    args: *args
