# Everything one agent decided and measured in one control period; published once per period on
# /<robot>/etcc/telemetry. Together with the mocap poses and the goal, a bag of these recomputes
# E, C, P, success and R_c without re-running anything.

uint8 STATUS_OK = 0
uint8 STATUS_WAITING = 1        # no pose / time yet; robot commanded to zero
uint8 STATUS_STALE_POSE = 2     # a pose it needs is older than the stale limit; robot stopped
uint8 STATUS_INVALID_INPUT = 3  # NaN/inf/out-of-range input; robot stopped
uint8 STATUS_INVALID_OUTPUT = 4 # the policy returned NaN/inf; robot stopped
uint8 STATUS_ESTOP = 5          # e-stop latched; robot stopped

std_msgs/Header header
string robot
uint32 step
uint8 status
string controller               # policy directory name, or "scripted"
string scheme                   # ours | full | nocom | etc | random
string task                     # task name (config/tasks/<task>.yaml)
float64 control_period          # dT [s]
float64 consensus_period        # dt [s]; rounds per period = dT/dt (1 for etc, 0 for nocom)
uint16 k_nearest                # K
float64 gain                    # consensus gain k
uint16 n_assumed                # N used to scale c
float64 alpha                   # communication input that decided this period's requests
string[] neighbors              # peers this period: the K nearest first, then robots that had
                                # this agent among their K nearest and asked
bool[] requested                # per neighbour: this agent's own decision (alpha >= 0 and K nearest)
bool[] gamma                    # per neighbour: the link was live (handshake completed)
uint16[] rounds_exchanged       # per neighbour: rounds in which an estimate arrived in time
uint32 messages_sent            # estimates this agent sent this period
uint32 messages_received        # estimates it used this period
float64[3] c_reset              # [f_x, f_y, tau] measured this period (the consensus start)
float64[3] c                    # the estimate after the rounds, fed to the policy
float64[3] error                # payload error [e_x, e_y, e_yaw]
float64[2] u_policy             # (u_v, u_w) from the policy before clipping to the robot limits
float64[2] u                    # (u_v, u_w) commanded
float64 compute_time            # seconds spent in this period's computation (wall clock)
string[] tracked                # robots with a fresh pose when this period began (the grouping
                                # candidates, this robot excluded); n_mode tracked: N = 1 + len
uint16 n_nearest                # the first n_nearest entries of `neighbors` are its K nearest
uint32 estimates_dropped        # estimates dropped since the previous telemetry (late, stale
                                # round, not live, duplicate, invalid, unknown sender)
uint32 forged_dropped           # link messages (estimates and requests) dropped since the previous
                                # telemetry because their proof of origin failed: no or a wrong mac,
                                # another key epoch (docs/security.md); not in estimates_dropped
uint32 replays_dropped          # authentic link messages dropped as replays or too old for the
                                # replay window since the previous telemetry
