# DAgger from the third transport teacher (2026-12-22, fourth session): the partner's slot is
# located from c_T / c_F (TeacherParams.partner_locate; the sign rule it replaces marked both
# slots when the steering shift put them on one side of the torque-free point, and the agent
# headed for the partner's and hovered there for seconds). Dev seeds 1000..1199, full, 15 s
# (nominal / payload mass x0.7 / x1.3 / floor friction x0.6 / x1.3): 93.0 / 93.5 / 79.5 / 89.5 /
# 82.0 % -> 96.0 / 95.5 / 88.0 / 92.0 / 90.0 % (docs/training.md). Training rollouts with the task
# file's payload randomisation (--randomize: mass and moment x0.7..1.3, floor friction x0.6..1.3,
# contact friction x0.7..1.3; validation nominal): the payload is "unknown" (issue 10).
# Otherwise as transport_dagger_rev0.yaml: ego_trig, cosine fits of 16 000 steps, 3 rounds of
# 300 episodes; three seeds per scheme, one grid per seed, so that a sweep cut short has every
# scheme at the lower seeds. A run is finished when its run dir holds policy/manifest.yaml; an
# unfinished DAgger run goes on after its last finished round (dagger_checkpoint.pt).
#
#   ./etcc sweep config/sweeps/transport_dagger_v3.yaml --max-concurrent 2
sweep_dir: runs/sweeps/transport_dagger_v3
grids:
  - trainer: dagger
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0]
    args: &args [--iterations, "2", --episodes, "300", --fit-steps, "16000", --schedule, cos,
                 --layout, ego_trig, --randomize]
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
