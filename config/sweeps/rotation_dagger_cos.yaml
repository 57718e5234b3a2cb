# DAgger from the rotation teacher (core.scripted.AgreeingRotationTeacher, never told a
# direction) into the 4 x 256 ego_abs actor, N = 5, K = 2, as config/sweeps/rotation_dagger.yaml
# but with cosine-scheduled fits of 16 000 steps (3 fits: rounds 0-2) and the training rollouts
# on randomised payloads (--randomize: config/tasks/rotation.yaml's randomization ranges, bar
# mass x0.7..1.3, floor friction x0.6..1.3); validation stays nominal. Why: one seed of Ours with
# cosine fits and no randomisation (runs/exp, 3 rounds, validation seeds of run 99, episodes
# 1000.., 300 each) against the shipped sweep's seed 0: N = 3 90.7 vs 88.7 %, N = 6 93.7 vs
# 90.3 %, bar mass x1.3 at N = 3 78.0 vs 70.7 %, floor friction x1.25 82.7 vs 75.3 % (docs/training.md).
# One grid per seed, so that a sweep cut short has every scheme at the lower seeds; a finished run
# (policy/manifest.yaml in its dir) is kept and skipped when the sweep is started again.
#
#   ./etcc sweep config/sweeps/rotation_dagger_cos.yaml --max-concurrent 2
sweep_dir: runs/sweeps/rotation_dagger_cos
grids:
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, full, nocom, etc]
    seeds: [0]
    args: &args [--layout, ego_abs, --iterations, "2", --episodes, "200", --fit-steps, "16000",
                 --schedule, cos, --randomize]
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, full, nocom, etc]
    seeds: [1]
    args: *args
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, full, nocom, etc]
    seeds: [2]
    args: *args
