# DAgger for rotation as config/sweeps/rotation_dagger_cos.yaml (ego_abs, cosine fits of 16 000
# steps, 3 rounds, randomised training payloads), but every round rolls 200 episodes out at
# N = 5 *and* 200 at N = 3 (`--n-agents 5 3`) and validates at both. Why: the shipped students,
# trained at N = 5 only, keep 90.2 % at N = 3 and only 72.3 % with bar mass x1.3 / 75.9 % with
# floor friction x1.25 there, where their teacher is at 100 / 99.7 % (issue 11's 85 % target):
# at N = 3 under a heavy or grippy bar a two-against-one split cannot turn it (the bar's friction
# torque 10.3 N m x 1.3 = 13.4 N m against 6.9 N m per agent), so all three must agree, and the
# N = 5 data hold few such states. n_agents_trained stays 5 (the first N).
# Ours and Nocom first (the N = 3 comparison), one grid per seed, then Full and ETC. A finished
# run (policy/manifest.yaml in its dir) is kept and skipped when the sweep is started again.
#
#   ./etcc sweep config/sweeps/rotation_dagger_mixn.yaml --max-concurrent 2
sweep_dir: runs/sweeps/rotation_dagger_mixn
grids:
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, nocom]
    seeds: [0]
    args: &args [--layout, ego_abs, --iterations, "2", --episodes, "200", --fit-steps, "16000",
                 --schedule, cos, --randomize, --n-agents, "5", "3"]
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, nocom]
    seeds: [1]
    args: *args
  - trainer: dagger
    tasks: [rotation]
    schemes: [ours, nocom]
    seeds: [2]
    args: *args
  - trainer: dagger
    tasks: [rotation]
    schemes: [full, etc]
    seeds: [0, 1, 2]
    args: *args
