# Cooperative rotation task (paper Sec. V-B, Table II).
# N agents (trained with 5, run with 3..8) rotate a bar pinned at its centre (2, 2) from a yaw in
# [0.4 pi, 0.6 pi] to its axis, yaw 0 = pi (goal.yaw_symmetry). Units: SI (m, kg, s, N, rad unless a key ends in _deg).
# Every value the paper does not give carries the reason for the choice beside it.
name: rotation

control:
  dT: 0.1          # control period [s] (paper: "remaining parameters similar" to Table I)
  dt: 0.02         # consensus period [s] (Table II) -> 5 consensus rounds per period
  k: 0.2           # consensus gain (Table II); below 1/d_max for K = 2 neighbours after symmetrisation
  steps: 200       # control steps per episode (Table II) -> 20 s

physics:
  substeps: 10     # 10 sub-steps of 10 ms: agents move 2 mm per sub-step; the bar tip at most
                   # a few mm, far below the 0.1 m bar width (no tunnelling), stable pin
  iterations: 10   # pymunk's default; impulses balance exactly whatever the count
  gravity: 9.81    # [m/s^2]; only scales Coulomb friction (top-down world)
  collision_slop: 0.002  # allowed penetration [m] (pymunk's default 0.1 assumes pixels)

agents:
  n_default: 5     # training N (paper)
  n_range: [3, 8]  # N used at execution (paper: 3..8)
  K: 2             # neighbours (paper)
  radius: 0.10     # [m] (paper: same as the transport task)
  mass: 1.1        # [kg] (paper)
  moment: 5.3      # [kg m^2] (paper's value kept as given; physically a 0.1 m disc of 1.1 kg has
                   # 0.0055: the stiff yaw-rate drive below makes the difference immaterial)
  v_max: 0.2       # |u_v| <= 0.2 m/s (paper)
  w_max: 2.0       # |u_w| <= 2.0 rad/s (paper)
  drive_force: 8.6 # [N] traction limit 0.8*1.1*9.81 (rubber tyres), as in the transport task
  drive_torque: 1100.0  # [N m] w_max from rest within one sub-step (5.3*2.0/0.01 = 1060)
  friction: 0.3    # agent-agent Coulomb coefficient (plastic bumpers); paper silent

payload:
  shape: {type: box, length: 2.09, width: 0.10}
    # [m] paper silent on the bar's size. length: a bar of mass 20 kg with I = 7.3 about its
    # centre has L = sqrt(12 I / m - w^2) = sqrt(4.38 - 0.01) = 2.09 m (thin rod I = m L^2/12);
    # width 0.10 m: a plank as wide as an agent's radius, thin next to its length
  mass: 20.0       # [kg] (paper: 2.0e1)
  moment: 7.3      # [kg m^2] about the centre (paper)
  ground_friction: 0.1  # payload-floor Coulomb coefficient (paper silent): a payload on glides.
                        # Friction torque mu*m*g*L/4 = 10.3 N m: one agent at 0.8 m from the pin
                        # (8.6 N * 0.8 = 6.9 N m) cannot turn it, two can: cooperation needed
  contact_friction: 0.3 # agent-payload Coulomb coefficient (paper silent): plastic on wood
  # friction_radius left out -> mean distance of the footprint from the centre, about L/4 = 0.52 m
  pin: [2.0, 2.0]  # centre pinned (paper: "fixed to [2.0 m, 2.0 m]"), rotation free

spawn:
  payload_pos: {point: [2.0, 2.0]}       # = pin
  payload_yaw: {uniform: [0.4pi, 0.6pi]} # (paper)
  agent_pos:
    spots: [[1.35, 1.0], [1.35, 3.0]]    # (paper) each agent independently at one of them
    p: [0.5, 0.5]                        # (paper: 50 % each)
    jitter: 0.45   # [m] radius of the uniform disc around the spot. The paper's particle world
                   # let agents overlap; here they may not, and up to 8 agents can draw the same
                   # spot: 0.45 m is the smallest radius (0.05 m steps) at which 8 agents found
                   # places within max_tries for every seed tried (tests/test_task.py)
  agent_yaw: {uniform: [-pi, pi]}        # paper silent: every heading alike
  clearance: 0.02  # [m] least gap between bodies at spawn
  max_tries: 10000 # rejection-sampling draws per episode before an error

goal:
  pos: {point: [2.0, 2.0]}               # the pin: position error stays ~0
  yaw: {choice: [0.0, pi], p: [0.5, 0.5]}  # (paper: "set to 0 or pi")
  track_yaw: true
  yaw_symmetry: 2  # the goal is the bar's AXIS: the bar is a rectangle pinned at its centre, so
                   # yaw 0 and pi are one pose. The yaw error is to the nearer end, in
                   # (-90, 90] deg; success is within yaw_tol_deg of either; the draw above always
                   # reports 0 and no agent, teacher or guide is told which way to turn (the team
                   # must agree on it: paper Sec. V-B; docs/method.md, "Rotation: the goal is an
                   # axis"). yaw_symmetry: 1 is the directional reading (0 or pi is drawn and
                   # every agent is told it through e_yaw; the reading before issue 11).

reward:
  lambda1: 0.02    # (paper)
  lambda2: 0.1     # (paper)
  delta: 1.2       # [m] (paper)

success:
  position_tol: null   # the pin fixes the position
  yaw_tol_deg: 10.0    # (paper: transport time P counts from |yaw error| <= 10 deg)

randomization:        # per-episode payload randomisation; off by default (on: dagger --randomize)
  enabled: false
  mass_scale: [0.7, 1.3]             # +-30 %: the paper calls mass and moment "unknown"; issue 11
  moment_scale: [0.7, 1.3]           # asks for a bar 30 % heavier (was +-20 %, never trained on)
  ground_friction_scale: [0.6, 1.3]  # floors differ (issue 11: x0.6..x1.25); at 1.3: 13.4 N m,
                                     # still below two agents' 13.8 N m
  contact_friction_scale: [0.7, 1.3]
