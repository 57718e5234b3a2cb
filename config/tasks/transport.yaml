# Cooperative transport task (paper Sec. V-A, Table I).
# Two agents push a triangular payload from a random start to a random goal position in
# Q = [2, 3] x [2, 3] m. Units: SI (m, kg, s, N, rad unless a key ends in _deg).
# Every value the paper does not give carries the reason for the choice beside it.
name: transport

control:
  dT: 0.1          # control period [s] (Table I)
  dt: 0.05         # consensus period [s] (Table I) -> dT/dt = 2 consensus rounds per period
  k: 0.5           # consensus gain (Table I); with K=1 (degree <= 1) k = 0.5 averages a pair in one round
  steps: 150       # control steps per episode (Table I) -> 15 s

physics:
  substeps: 10     # 10 sub-steps of 10 ms per control period: contacts of 0.4 m/s agents move
                   # 4 mm per sub-step (< 1/20 of the agent radius), so no tunnelling and a stable
                   # pin/contact solution; 20 ms sub-steps showed visibly softer contacts
  iterations: 10   # pymunk's default solver iteration count; impulses balance exactly whatever
                   # the count (see test_physics), more iterations only stiffen stacked contacts
  gravity: 9.81    # [m/s^2]; only scales Coulomb friction (top-down world)
  collision_slop: 0.002  # allowed penetration [m]; pymunk's default 0.1 assumes pixels, 2 mm is
                         # below the 1 cm resolution the policy sees and keeps contacts resting

agents:
  n_default: 2     # N (paper: N = 2)
  n_range: [2, 2]  # the transport task is defined for two agents only
  K: 1             # neighbours (paper: K = 1)
  radius: 0.10     # [m] (paper)
  mass: 1.1        # [kg] (paper)
  moment: 5.3      # [kg m^2] (paper's value, kept as given: a uniform 0.1 m disc of 1.1 kg has
                   # 0.0055; 5.3 makes the agent's yaw very hard to disturb by contact, which the
                   # stiff yaw-rate drive below enforces anyway)
  v_max: 0.4       # |u_v| <= 0.4 m/s (paper)
  w_max: 2.0       # |u_w| <= 2.0 rad/s (paper)
  drive_force: 8.6 # [N] largest wheel force tracking the commanded velocity: the traction limit
                   # mu_wheel * m * g with mu_wheel = 0.8 (rubber tyres on a floor), 0.8*1.1*9.81;
                   # it also bounds the lateral force that suppresses side slip
  drive_torque: 1100.0  # [N m] reaches w_max from rest within one 10 ms sub-step despite the
                        # paper's moment 5.3 (5.3*2.0/0.01 = 1060): the yaw rate of a differential
                        # drive is set by its wheel speeds, i.e. practically kinematic
  friction: 0.3    # agent-agent Coulomb coefficient (plastic bumpers); the paper is silent

payload:
  shape: {type: triangle, sides: [1.0, 1.0, 0.4]}  # [m] (paper); body +x points to the apex
  mass: 10.0       # [kg] (paper: 1.0e1)
  moment: 0.06     # [kg m^2] (paper: 6.0e-2, kept as given; a uniform triangle of these sides
                   # and mass would have m(a^2+b^2+c^2)/36 = 0.6)
  ground_friction: 0.1  # payload-floor Coulomb coefficient (paper silent): a payload on low-
                        # friction glides. With it one agent (8.6 N) cannot slide the payload
                        # (0.1*10*9.81 = 9.8 N) but two can: the task needs cooperation
  contact_friction: 0.3 # agent-payload Coulomb coefficient (paper silent): plastic bumper on a
                        # wooden/cardboard edge; lets an oblique push transmit some tangential force
  # friction_radius: r_eff [m] of the friction torque limit mu*m*g*r_eff; left out -> the mean
  # distance of the footprint from its centroid (uniform pressure), about 0.22 m here
  pin: null        # free payload

spawn:
  payload_pos: {region: [[2.0, 3.0], [2.0, 3.0]]}  # centroid in Q (paper)
  payload_yaw: {uniform: [-pi, pi]}                # paper silent: every orientation alike
  agent_pos: {region: [[2.0, 3.0], [2.0, 3.0]]}    # in Q (paper), rejected where overlapping
  agent_yaw: {uniform: [-pi, pi]}                  # paper silent: every heading alike
  clearance: 0.02  # [m] least gap between bodies at spawn (no initial contact)
  max_tries: 10000 # rejection-sampling draws per episode before an error

goal:
  pos: {region: [[2.0, 3.0], [2.0, 3.0]]}  # goal position in Q (paper)
  track_yaw: false # the paper controls the position only (success: within 0.1 m, Fig. versality);
                   # the reported goal yaw follows the payload's yaw, so e_yaw = 0

reward:            # the paper gives lambda1, lambda2, delta for the rotation task only
  lambda1: 0.02    # per link used per step: one link costs what 2 cm of payload error costs, so
                   # Full's two links each step (0.04) stay below the error of a payload 5 cm
                   # off, and talking pays whenever it saves that much
  lambda2: 0.1     # an agent away from the payload costs what 10 cm of error costs
  delta: 0.9       # [m] "away": farther from the payload's centroid than an agent working round
                   # it ever gets. Under the transport teacher (`python benchmarks/transport_delta.py`:
                   # dev seeds 1000..1099, every agent-step): p99 of the distance 0.85 m (the apex is 0.65 m from the
                   # centroid, plus radius and stand-off), so delta = 0.9 fires in 0.5 % of the
                   # steps (spawned far, or wandering off), 0.15 % after the first 3 s; rotation's
                   # 1.2 m never fired (0 of 30 000), 0.8 m fires in 3.6 % (while pushing)

success:
  position_tol: 0.1   # [m] paper, Fig. versality
  yaw_tol_deg: null   # yaw not controlled

randomization:        # per-episode payload randomisation for robustness training; off by default
  enabled: false       # (dagger.py --randomize turns it on for the training rollouts)
  mass_scale: [0.7, 1.3]             # +-30 %: the paper calls the payload's mass "unknown"; the
                                     # range issue 10 asks the policy to hold over (was +-20 %)
  moment_scale: [0.7, 1.3]           # as the mass
  ground_friction_scale: [0.6, 1.3]  # floors differ more than masses (issue 10's range; was
                                     # 0.7..1.3); at 1.3 two agents still out-push friction
                                     # (12.8 N < 17.2 N)
  contact_friction_scale: [0.7, 1.3]
