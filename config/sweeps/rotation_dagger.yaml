# DAgger from the rotation teacher (core.scripted.AgreeingRotationTeacher: never told a
# direction; yaw rate, else the consensus torque c_T, else the own side) into a 4 x 256 actor
# that reads the ego layout with |e_yaw| (ego_abs: no nearer-end convention to follow, so the
# team must agree through w or c_T). N = 5, K = 2 as in the paper; three seeds per scheme.
#
#   ./etcc sweep config/sweeps/rotation_dagger.yaml --max-concurrent 2
sweep_dir: runs/sweeps/rotation_dagger
grids:
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, full, nocom, etc]
    seeds: [0, 1, 2]
    args: [--layout, ego_abs, --iterations, "3", --episodes, "200", --fit-steps, "4000"]
