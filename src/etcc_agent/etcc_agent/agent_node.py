"""agent_node: one etcc agent per robot (paper Algorithm 1, distributed over ROS 2).

    ros2 run etcc_agent agent_node --ros-args -p robot:=tb3_1 -p task:=rotation \
        -p policy:=policies/rotation_ours -p use_sim_time:=true

Every control period dT (on ROS time, so sim time under /clock):
  1. wait (briefly) for the mocap frame of this period, then take a snapshot of the payload pose and
     twist, every tracked robot's pose, the own contact wrench and the goal; any of them stale
     (older than `stale_after`) or invalid stops the robot (zero cmd_vel) for this period;
  2. group: the K nearest tracked robots;
  3. handshake (core.links.Handshake) on the per-pair request topics, using alpha of the previous
     period;
  4. dT/dt consensus rounds (1 for etc, 0 for nocom) on the per-pair estimate topics of live links
     (core.links.RoundBuffer: a late or missing estimate sits the round out);
  5. the policy on (o_i, c_i), clipped to the robot's limits -> cmd_vel; telemetry.

Safety: zero velocity on stale or invalid input, on invalid policy output, on e-stop (latched
/etcc/estop, true stops, false releases), on any exception in a step, and on shutdown (SIGINT,
SIGTERM: zero three times, then exit 0; etcc_agent.rosnode). Staleness is judged twice: on the
stamps in ROS time (`stale_after`) and on the wall-clock time since the own and the payload pose
last *arrived* (`wall_stale_after`, checked every 20 ms also between steps), so a dead pose source
or a frozen /clock stops the robot (docs/safety.md). The node is named `etcc_agent_<robot>`.
The heavy lifting lives in the ROS-free core; this node only moves messages and keeps time.
"""
from __future__ import annotations

import math
import re
import sys
import time
import traceback
from collections import Counter

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped, WrenchStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Bool

from etcc_agent import topics
from etcc_agent.controller import ControllerError, load_controller
from etcc_agent.core import auth, consensus, observation
from etcc_agent.core.links import Handshake, RoundBuffer, k_nearest
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.qos import profile
from etcc_msgs.msg import AgentTelemetry, Estimate, LinkRequest
from etcc_agent.rosnode import EXECUTORS, check_parameters, ignore_local_endpoints, param_from_args, run_node

POSE_RE = re.compile(r"^/mocap/([A-Za-z][A-Za-z0-9_]*)/pose$")
MAX_POS = 1e6      # |position| [m] beyond which a pose (or goal) is rejected as corrupt
MAX_TWIST = 1e3    # |velocity| [m/s, rad/s]
MAX_WRENCH = 1e4   # |force| [N], |torque| [N m]; also bounds an estimate c (a mean of wrenches)
EARLY_STEPS = 50   # link messages for at most this many steps ahead are kept for later
WATCHDOG_PERIOD = 0.02  # [s] wall clock: how often staleness is checked between steps
DEADLINE_CHECK = 0.01    # [s] periodic check of the running phase's deadline (backs the one-shot)
# [s] wall clock: how often the graph is searched for new robots. Timed by the agent itself, not by
# a timer of that period: under rclpy's EventsExecutor a timer due while its queue is busy can be
# dispatched several times at once (every timer-manager update enqueues it again), and each call
# moves rcl's next call time one period on, so a burst of n silenced a 1 s discovery timer for
# n s (a CI failure: an agent never saw a robot added 11 s before the end)
DISCOVER_PERIOD = 1.0
SIM_NODE = "etcc_sim"   # asked for its `mode`: lockstep turns the wall-clock staleness check off
REPLAY_WIDTH = 8   # authentic link messages older than the sender's newest step - this are refused
LINK_QUEUE = 1000  # reader queue of a pair topic: 1 s of a 1 kHz flood before real messages are pushed out
LINK_DRAIN = 200   # queued link messages taken per executor wake-up


def _stamp_s(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def _yaw(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class Track:
    """Latest valid sample of a body: position [2], yaw, stamp [s], arrival (time.monotonic())."""
    __slots__ = ("pos", "yaw", "stamp", "arrived")

    def __init__(self, pos, yaw, stamp, arrived=None):
        self.pos, self.yaw, self.stamp = pos, yaw, stamp
        self.arrived = time.monotonic() if arrived is None else arrived


def agent_node_name(robot) -> str:
    """`etcc_agent_<robot>`: every agent its own node (and parameter services); `etcc_agent` when
    the robot is not known yet (the node then refuses to start for want of it)."""
    try:
        return f"etcc_agent_{topics.check_name(robot)}"
    except ValueError:
        return "etcc_agent"


class AgentNode(Node):
    def __init__(self, node_name: str | None = None, **node_kwargs):
        if node_name is None:
            given = [p.value for p in node_kwargs.get("parameter_overrides") or [] if p.name == "robot"]
            node_name = agent_node_name(given[-1] if given else None)
        super().__init__(node_name, **node_kwargs)
        p = self.declare_parameter
        robot = p("robot", "").value
        if not robot:
            raise ValueError("parameter 'robot' is required (e.g. -p robot:=tb3_1)")
        self.robot = topics.check_name(robot)
        task_name = p("task", "rotation").value
        self.task = load_task(task_path(task_name))
        ctl = self.task.control
        self.dT = float(p("dT", ctl.dT).value)
        self.dt = float(p("dt", ctl.dt).value)
        self.k = float(p("k", ctl.k).value)
        self.K = int(p("K", self.task.team.K).value)
        self.v_max = float(p("v_max", 0.21).value)       # TurtleBot3 Burger firmware clamp
        self.w_max = float(p("w_max", 2.6).value)
        self.n_mode = p("n_mode", "param").value           # "param" | "tracked"
        self.n_param = int(p("n_agents", 0).value) or self.task.team.n_default
        self.stale_after = float(p("stale_after", 0.3).value)
        # wall seconds since the own or the payload pose last arrived (0: off). On by default; under
        # a lockstep simulator it turns off unless given (sim time, and the world, stand still while
        # the agents talk there, however long that takes on a loaded machine)
        self.wall_stale_after = float(p("wall_stale_after", 0.2).value)
        self.wall_stale_given = "wall_stale_after" in self._parameter_overrides
        # waits of one step (wall clock), each capped by the step budget: the step is over
        # step_budget after its tick, whatever is late (0: no cap; off under a lockstep simulator
        # unless given, where sim time stands still while the agents talk)
        self.frame_wait = float(p("frame_wait", 0.02).value)
        self.hs_timeout = float(p("handshake_timeout", 0.03).value)
        self.round_timeout = float(p("round_timeout", 0.012).value)
        self.step_budget = float(p("step_budget", 0.085).value)
        self.budget_given = "step_budget" in self._parameter_overrides
        self.executor_kind = p("executor", "events").value      # rosnode.EXECUTORS
        self.profile = bool(p("profile", False).value)        # PROFILE line (where the periods went) at exit
        self.seed = int(p("seed", 0).value)
        self.missing = p("missing", "skip").value
        cmd_type = p("cmd_vel_type", "TwistStamped").value
        policy_spec = p("policy", "scripted").value
        if self.n_mode not in ("param", "tracked"):
            raise ValueError(f"n_mode must be 'param' or 'tracked', got {self.n_mode!r}")
        if cmd_type not in ("Twist", "TwistStamped"):
            raise ValueError(f"cmd_vel_type must be Twist or TwistStamped, got {cmd_type!r}")
        if self.missing not in consensus.MISSING:
            raise ValueError(f"missing must be one of {consensus.MISSING}")
        if self.executor_kind not in EXECUTORS:
            raise ValueError(f"executor must be one of {EXECUTORS}, got {self.executor_kind!r}")
        if not 0.0 <= self.step_budget < self.dT:
            raise ValueError(f"step_budget must be in [0, dT = {self.dT}), got {self.step_budget}")
        self.controller = load_controller(policy_spec, self.task)
        self.scheme = p("scheme", self.controller.scheme or "ours").value
        self.rounds = consensus.rounds_for(self.scheme, self.dT, self.dt)
        self.get_logger().info(
            f"{self.robot}: task {self.task.name}, controller {self.controller.name} "
            f"({self.controller.kind}), scheme {self.scheme}, K={self.K}, {self.rounds} rounds/period, "
            f"limits {self.v_max} m/s {self.w_max} rad/s, N from {self.n_mode}")
        self._load_keys(p("auth", "hmac").value, p("key_file", "").value)

        # ---- state
        self.tracks: dict[str, Track] = {}
        self.payload_twist = None   # (vel[2], omega, stamp)
        self.wrench = None          # (f[2], tau, stamp)
        self.goal = None            # (pos[2], yaw)
        self.estop = False
        self.alpha_prev: float | None = None
        self.phase = "idle"
        self.step_k = -1
        self.bad_inputs = 0
        self._warned: set[str] = set()
        self.early_req: dict[int, list] = {}
        self.early_est: dict[int, list] = {}
        self.hs: Handshake | None = None
        self.buf: RoundBuffer | None = None
        self.silent_steps: dict[str, int] = {}   # peer -> consecutive steps it did not answer
        self.closed_told: set[str] = set()       # peers told "closed, off" in the running step
        self.tracked_now: set[str] = set()      # robots with a fresh pose when this step began
        self.dropped = Counter()                # reason -> link messages dropped (lifetime)
        self.est_dropped_since = 0              # estimates dropped since the last telemetry
        self.quiet_after = int(p("quiet_after", 3).value)

        # ---- ROS interfaces
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.cmd_is_stamped = cmd_type == "TwistStamped"
        self.cmd_pub = self.create_publisher(TwistStamped if self.cmd_is_stamped else Twist,
                                             topics.cmd_vel(self.robot), profile("cmd_vel"))
        self.tel_pub = self.create_publisher(AgentTelemetry, topics.telemetry(self.robot), profile("telemetry"))
        self.create_subscription(WrenchStamped, topics.contact_wrench(self.robot), self._on_wrench, profile("wrench"))
        self.create_subscription(TwistStamped, topics.mocap_twist(topics.PAYLOAD), self._on_payload_twist, profile("mocap"))
        self.create_subscription(PoseStamped, topics.GOAL, self._on_goal, profile("latched"))
        self.create_subscription(Bool, topics.ESTOP, self._on_estop, profile("latched"))
        self.pose_subs: dict[str, object] = {}
        self.pair_pubs: dict[str, tuple] = {}
        self._subscribe_pose(topics.PAYLOAD)
        self._subscribe_pose(self.robot)
        self._discover()     # and again every DISCOVER_PERIOD, from _housekeeping and _tick
        # The step starts when ROS time crosses k*dT: on every /clock message under sim time
        # (exact, lockstep-safe), else from a wall timer at dT/10.
        if self.get_parameter("use_sim_time").value:
            from rosgraph_msgs.msg import Clock as ClockMsg
            self.create_subscription(ClockMsg, topics.CLOCK, lambda m: self._tick(_stamp_s(m.clock)), 10)
        else:
            self.create_timer(self.dT / 10.0, self._tick, clock=self.wall)
        # one-shot wake-up at the running phase's deadline (re-armed by _set_deadline); messages
        # advance the step themselves, so nothing polls while the agent waits
        self.pump = self.create_timer(1.0, self._on_pump, clock=self.wall)
        self.pump.cancel()
        # ... and a coarse periodic check of the same deadline: a re-armed one-shot timer was
        # seen not to fire (agents silent for 2 s until the simulator went on without them,
        # after a partner was SIGKILLed); this bounds such a miss to DEADLINE_CHECK
        self.create_timer(DEADLINE_CHECK, self._housekeeping, clock=self.wall)
        self.deadline = -math.inf
        self.t_tick = time.monotonic()
        self.prof = Counter()        # profile: seconds per phase, CPU seconds, counts
        self.last_cmd = (0.0, 0.0)
        self.create_timer(WATCHDOG_PERIOD, self._watchdog, clock=self.wall)
        self.sim_mode = None
        self.use_sim_time = bool(self.get_parameter("use_sim_time").value)
        if self.use_sim_time and ((not self.wall_stale_given and self.wall_stale_after > 0)
                                  or (not self.budget_given and self.step_budget > 0)):
            from rclpy.parameter_client import AsyncParameterClient
            self._sim_params = AsyncParameterClient(self, SIM_NODE)
            self._sim_query = None
            self._sim_timer = self.create_timer(0.2, self._ask_sim_mode, clock=self.wall)
        check_parameters(self, "agent_node")

    def _load_keys(self, mode: str, key_file: str) -> None:
        """Proof of origin of link traffic (docs/security.md): `auth` hmac (default) needs a
        key file; `auth:=none` runs unauthenticated, said once at start."""
        self.forged_since = self.replays_since = 0     # link messages refused since the last telemetry
        self.flood = auth.FloodMeter(limit=100)
        self.verifier = self.signer = None
        if mode in ("none", "off"):    # "off" in-process only: YAML and `-p auth:=off` read it as false
            self.get_logger().warning(
                f"{self.robot}: link traffic is NOT authenticated (auth:=none): any node on this ROS "
                "domain can impersonate a robot and steer the team (docs/security.md)")
            return
        if mode != "hmac":
            raise ValueError(f"auth must be 'hmac' (default) or 'none', got {mode!r}")
        if not key_file:
            raise ValueError("no team key: give -p key_file:=PATH (made by `./etcc keys generate`), or "
                             "-p auth:=none to run unauthenticated (anyone on the ROS domain can then steer "
                             "the team; docs/security.md)")
        ring = auth.load_key_file(key_file)     # auth.KeyFileError (a ValueError): exit 2, one line
        self.verifier = auth.Verifier(ring, self.robot, width=REPLAY_WIDTH)
        self.signer = self.verifier.signer
        self.get_logger().info(f"{self.robot}: link traffic signed and checked with team {ring.team!r} "
                               f"key epoch {ring.epoch} ({ring.scope} key {key_file})")

    def _ask_sim_mode(self) -> None:
        """Under sim time: ask the simulator for its mode until it answers; in lockstep the
        wall-clock staleness check goes off (unless wall_stale_after was given)."""
        q = self._sim_query
        if q is None:
            if self._sim_params.services_are_ready():
                self._sim_query = self._sim_params.get_parameters(["mode"])
            return
        if not q.done():
            return
        self._sim_timer.cancel()
        try:
            vals = q.result().values
            self.sim_mode = vals[0].string_value if vals else None
        except Exception:  # noqa: BLE001 - no answer: keep the check on
            self.sim_mode = None
        if self.sim_mode == "lockstep" and not self.wall_stale_given:
            self.wall_stale_after = 0.0
            self.get_logger().info(f"{self.robot}: the simulator runs in lockstep: wall-clock staleness "
                                   "check off (the world stands still while sim time does)")

    def budget(self) -> float:
        """The step budget in effect [s after the tick], 0 for none: as given, else the default on
        the wall clock, and under sim time once the simulator said it does not run in lockstep."""
        if self.budget_given or not self.use_sim_time:
            return self.step_budget
        return self.step_budget if self.sim_mode not in (None, "lockstep") else 0.0

    # ------------------------------------------------------------------ inputs
    def _warn_once(self, key: str, text: str) -> None:
        if key not in self._warned:
            self._warned.add(key)
            self.get_logger().warning(text)

    def _discover(self) -> None:
        self.next_discover = time.monotonic() + DISCOVER_PERIOD
        for name, _types in self.get_topic_names_and_types():
            m = POSE_RE.match(name)
            if m and m.group(1) not in self.pose_subs:
                self._subscribe_pose(m.group(1))

    def _subscribe_pose(self, body: str) -> None:
        self.pose_subs[body] = self.create_subscription(
            PoseStamped, topics.mocap_pose(body), lambda m, b=body: self._on_pose(b, m), profile("mocap"))
        if body not in (topics.PAYLOAD, self.robot):
            key = topics.pair_key(self.robot, body)
            req = self.create_publisher(LinkRequest, topics.pair_request(self.robot, body), profile("link"))
            est = self.create_publisher(Estimate, topics.pair_estimate(self.robot, body), profile("link"))
            self._link_sub(LinkRequest, topics.pair_request(self.robot, body), self._on_request, body)
            self._link_sub(Estimate, topics.pair_estimate(self.robot, body), self._on_estimate, body)
            self.pair_pubs[body] = (req, est)
            self.get_logger().info(f"tracking {body} (pair {key})")

    def _link_sub(self, cls, topic: str, handler, partner: str) -> None:
        """A pair-topic subscription that, once woken, takes every message already queued
        (up to LINK_DRAIN) without the executor's per-message dispatch: a flood of refused
        messages then costs a take and a cheap check each, and the queue (LINK_QUEUE deep, a
        reader-side setting) does not overflow and push real messages out (docs/security.md)."""
        qos = profile("link")
        qos.depth = max(qos.depth, LINK_QUEUE)
        box = []

        def on_message(m):
            handler(m, partner)
            sub = box[0]
            for _ in range(LINK_DRAIN):
                try:
                    with sub.handle:
                        got = sub.handle.take_message(sub.msg_type, False)
                except Exception:     # destroyed on the way out
                    return
                if got is None:
                    return
                handler(got[0], partner)
        box.append(self.create_subscription(cls, topic, on_message, qos))

    def _on_pose(self, body: str, m: PoseStamped) -> None:
        p, q = m.pose.position, m.pose.orientation
        vals = (p.x, p.y, q.x, q.y, q.z, q.w)
        if not all(math.isfinite(v) and abs(v) < MAX_POS for v in vals) or (q.x**2 + q.y**2 + q.z**2 + q.w**2) < 1e-6:
            self.bad_inputs += 1
            self._warn_once(f"pose:{body}", f"dropping invalid pose of {body} (non-finite or huge); "
                            "it will go stale and stop the robot if needed")
            return
        self.tracks[body] = Track(np.array([p.x, p.y]), _yaw(q), _stamp_s(m.header.stamp))
        if self.phase == "frame" and body in (topics.PAYLOAD, self.robot):
            self._advance()

    def _on_payload_twist(self, m: TwistStamped) -> None:
        v = (m.twist.linear.x, m.twist.linear.y, m.twist.angular.z)
        if not all(math.isfinite(x) and abs(x) < MAX_TWIST for x in v):
            self.bad_inputs += 1
            self._warn_once("twist", "dropping invalid payload twist (non-finite or huge)")
            return
        self.payload_twist = (np.array(v[:2]), v[2], _stamp_s(m.header.stamp))

    def _on_wrench(self, m: WrenchStamped) -> None:
        v = (m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z)
        if not all(math.isfinite(x) and abs(x) < MAX_WRENCH for x in v):
            self.bad_inputs += 1
            self._warn_once("wrench", "dropping invalid contact wrench (non-finite or huge)")
            return
        self.wrench = (np.array(v[:2]), v[2], _stamp_s(m.header.stamp))

    def _on_goal(self, m: PoseStamped) -> None:
        p, q = m.pose.position, m.pose.orientation
        if (not all(math.isfinite(v) and abs(v) < MAX_POS for v in (p.x, p.y, q.x, q.y, q.z, q.w))
                or (q.x**2 + q.y**2 + q.z**2 + q.w**2) < 1e-6):
            self.bad_inputs += 1
            self._warn_once("goal", "ignoring an invalid goal (non-finite, huge or zero quaternion); "
                            "the previous goal stays in effect")
            return
        self.goal = (np.array([p.x, p.y]), _yaw(q))

    def _on_estop(self, m: Bool) -> None:
        if bool(m.data) != self.estop:
            self.get_logger().warning(f"e-stop {'ENGAGED' if m.data else 'released'}")
        self.estop = bool(m.data)
        if self.estop:
            self._send_cmd(0.0, 0.0)

    # ------------------------------------------------------------------ link traffic
    def _drop(self, what: str, reason: str, sender: str, text: str) -> None:
        """Count a link message that is not used, and say so once per (kind, reason, sender)."""
        self.dropped[f"{what}:{reason}"] += 1
        if what == "estimate":
            self.est_dropped_since += 1
        self._warn_once(f"drop:{what}:{reason}:{sender}", f"{self.robot}: dropping {what} from {sender!r}: {text}")

    def _foreign(self, what: str, m, partner: str) -> bool:
        """True (and logged) when a message on the pair topic {me, partner} is not partner -> me."""
        if m.sender == self.robot and m.receiver == partner:
            return True     # my own message, echoed on the shared pair topic
        if m.receiver != self.robot or m.sender != partner:
            self._drop(what, "unknown_sender", m.sender,
                       f"{m.sender!r} -> {m.receiver!r} on the pair topic of {self.robot} and {partner} "
                       "(only the other end may write to me there): ignored")
            return True
        return False

    _AUTH_TEXT = {"unsigned": "it carries no proof of origin (unsigned, or signed by an agent without keys)",
                  "epoch": "it was signed under another key epoch",
                  "mac": "its MAC does not verify (forged, or another team's key)",
                  "old": "an authentic message older than the replay window (replayed?)",
                  "replay": "an authentic message taken already (replayed)"}

    def _unauthentic(self, what: str, m, partner: str) -> bool:
        """True (counted, logged once per reason and sender) when the proof of origin fails.
        Called after the cheap name and step checks; forged messages never reach the buffers."""
        if self.verifier is None:
            return False
        if what == "request":
            why = self.verifier.check_request(m.sender, m.receiver, m.step, m.seq, m.on, m.ack, m.key_epoch, m.mac)
        else:
            why = self.verifier.check_estimate(m.sender, m.receiver, m.step, m.round, m.c, m.n_assumed,
                                               m.key_epoch, m.mac)
        if why is None:
            return False
        if why in auth.FORGED:
            self.forged_since += 1
        else:
            self.replays_since += 1
        self.dropped[f"{what}:{why}"] += 1
        rate = self.flood.hit(partner, time.monotonic())
        if rate is not None:
            self.get_logger().warning(f"{self.robot}: more than {rate - 1} refused link messages within 1 s on "
                                      f"the pair topics with {partner} (a flood?); still dropping them")
        self._warn_once(f"auth:{what}:{why}:{m.sender}",
                        f"{self.robot}: dropping {what} claiming to be from {m.sender!r}: {self._AUTH_TEXT[why]}")
        return True

    def _on_request(self, m: LinkRequest, partner: str) -> None:
        if self._foreign("request", m, partner):
            return
        if m.step > self.step_k + EARLY_STEPS:
            self._drop("request", "future", m.sender, f"step {m.step} is far ahead of mine ({self.step_k}): ignored")
            return
        if self._unauthentic("request", m, partner):
            return
        if self.hs is not None and m.step == self.hs.step:
            if self.phase == "handshake":
                if m.sender not in self.tracked_now:
                    self._untracked_request(m)
                elif self.hs.receive(m.sender, m.receiver, m.step, m.on, m.ack):
                    self._send_requests()
                    self._advance()
            elif self.buf is not None and m.sender in self.buf.live:
                if not m.on:     # it closed its handshake without the link: off at both ends
                    self._drop_late_link(m.sender)
            elif self.buf is not None and m.on:
                self._reply_closed(m.sender, m.step)   # closed: the link is off this step
        elif m.step > self.step_k or (m.step == self.step_k and self.phase == "frame"):
            self.early_req.setdefault(m.step, []).append(m)   # my step k has not begun yet
        elif m.on and not m.ack:
            self._reply_closed(m.sender, m.step)       # a step I have finished (or skipped)

    def _untracked_request(self, m: LinkRequest) -> None:
        """A request from a robot whose pose this agent does not have fresh: no link; answer
        'closed, off' so that the asker need not wait for its deadline."""
        self._drop("request", "untracked", m.sender,
                   f"{m.sender} is not tracked by this agent (no fresh pose): link off, answered 'off'")
        self._reply_closed(m.sender, m.step)

    def _on_estimate(self, m: Estimate, partner: str) -> None:
        if self._foreign("estimate", m, partner):
            return
        if m.step > self.step_k + EARLY_STEPS:
            self._drop("estimate", "future", m.sender, f"step {m.step} is far ahead of mine ({self.step_k}): ignored")
            return
        if not 0 <= m.round < self.rounds:     # before the replay window records the round
            self._drop("estimate", "stale", m.sender,
                       f"round {m.round} of step {m.step} is out of range (0..{self.rounds - 1}): "
                       "it sits the round out")
            return
        if self._unauthentic("estimate", m, partner):
            return
        c = np.asarray(m.c, dtype=float)
        if c.shape != (3,) or not np.all(np.isfinite(c)) or np.any(np.abs(c) >= MAX_WRENCH):
            self._drop("estimate", "invalid", m.sender,
                       f"non-finite or huge c {c.tolist()} (step {m.step}, round {m.round}): that link "
                       "sits the round out")
            return
        if self.buf is not None and m.step == self.buf.step:
            if self._buf_receive(m):
                self._advance()
            elif m.sender not in self.buf.live:
                self._tell_closed(m.sender)   # it took the link live, I did not: it drops it too
        elif m.step > self.step_k + EARLY_STEPS:
            self._drop("estimate", "future", m.sender, f"step {m.step} is far ahead of mine ({self.step_k}): ignored")
        elif m.step > self.step_k or (m.step == self.step_k and self.phase in ("frame", "handshake")):
            self.early_est.setdefault(m.step, []).append(m)
        else:
            self._drop("estimate", "late", m.sender,
                       f"step {m.step} round {m.round} arrived after that step's rounds closed "
                       f"(now step {self.step_k}): that link sat the round out")

    def _buf_receive(self, m: Estimate) -> bool:
        """Hand an estimate of the running step to the RoundBuffer; log why when it is not taken."""
        before = dict(self.buf.dropped)
        if self.buf.receive(m.sender, m.receiver, m.step, m.round, m.c):
            return True
        why = next((k for k, v in self.buf.dropped.items() if v != before.get(k)), "unused")
        text = {"stale": f"round {m.round} of step {m.step} is closed or out of range: it sits the round out",
                "not_live": f"{m.sender} is not a live neighbour in step {m.step}: ignored",
                "duplicate": f"a second estimate for round {m.round} of step {m.step}: ignored",
                }.get(why, f"not usable in step {m.step} round {m.round}")
        self._drop("estimate", why, m.sender, text)
        return False

    def _request_msg(self, peer: str, step: int, on: bool, ack: bool) -> LinkRequest:
        msg = LinkRequest(sender=self.robot, receiver=peer, step=step, on=on, ack=ack)
        if self.signer is not None:
            msg.seq = self.signer.next_seq(peer)
            msg.key_epoch = self.signer.epoch
            msg.mac = list(self.signer.request(peer, step, msg.seq, on, ack))
        msg.header.stamp = self.get_clock().now().to_msg()
        return msg

    def _send_requests(self) -> None:
        for peer, on, ack in self.hs.outgoing():
            pubs = self.pair_pubs.get(peer)
            if pubs is None:
                continue
            pubs[0].publish(self._request_msg(peer, self.step_k, on, ack))

    def _reply_closed(self, peer: str, step: int) -> None:
        pubs = self.pair_pubs.get(peer)
        if pubs is not None:
            pubs[0].publish(self._request_msg(peer, step, False, True))

    def _tell_closed(self, peer: str) -> None:
        """'closed, off' for the running step, once per peer and step."""
        if peer not in self.closed_told:
            self.closed_told.add(peer)
            self.prof["closed_sent"] += 1
            self._reply_closed(peer, self.step_k)

    def _drop_late_link(self, peer: str) -> None:
        """A link live here that the peer closed without (its answer to me was late there): off
        for the rest of this step at my end too (gamma_ij = gamma_ji)."""
        if self.buf.drop_link(peer):
            self.prof["links_dropped_late"] += 1
            self._warn_once(f"late_link:{peer}", f"{self.robot}: {peer} closed step {self.step_k} without "
                            "our link (my answer reached it late): link off at both ends for that step "
                            "(said once per peer)")
            self._advance()

    def _send_estimates(self, rnd: int) -> None:
        for peer in self.buf.live:
            c = [float(x) for x in self.c]
            msg = Estimate(sender=self.robot, receiver=peer, step=self.step_k, round=rnd,
                           c=c, n_assumed=self.n_assumed)
            if self.signer is not None:
                msg.key_epoch = self.signer.epoch
                msg.mac = list(self.signer.estimate(peer, self.step_k, rnd, c, self.n_assumed))
            msg.header.stamp = self.get_clock().now().to_msg()
            self.pair_pubs[peer][1].publish(msg)
            self.sent += 1

    # ------------------------------------------------------------------ the control step
    def _tick(self, now: float | None = None) -> None:
        if now is None:
            now = self.get_clock().now().nanoseconds * 1e-9
        if now <= 0.0:
            return  # sim time not started yet
        k = int(math.floor(now / self.dT + 1e-6))
        if k <= self.step_k:
            return
        if time.monotonic() >= self.next_discover + DISCOVER_PERIOD:   # the timer fell behind
            self._discover()
        if self.phase != "idle":
            self._warn_once("overrun", f"control step {self.step_k} still running at step {k}: "
                            "finishing it with what arrived (raise dT or lower the timeouts)")
            self.prof["overruns"] += 1
            self._force_finish()
        self.step_k, self.t_k = k, k * self.dT
        self.t_start = time.perf_counter()
        self.t_tick = self.t_phase = time.monotonic()
        self.cpu_tick = time.process_time()
        self.phase = "frame"
        self._set_deadline(self.frame_wait)
        self._advance()

    def _set_deadline(self, timeout: float) -> None:
        """The running phase waits at most `timeout` s from now, and never past the step budget;
        the pump wakes the step then (messages wake it earlier)."""
        now = time.monotonic()
        d = now + timeout
        b = self.budget()
        if b > 0 and self.t_tick + b < d:
            if self.t_tick + b < d - 1e-3:     # cut short by the budget (not just its last share)
                self.prof["budget_capped"] += 1
            d = self.t_tick + b
        self.deadline = d
        self.pump.timer_period_ns = max(200_000, int((d - now) * 1e9))
        self.pump.reset()

    def _round_wait(self) -> float:
        """How long the next round may wait: round_timeout, or with a step budget its equal share
        of what is left of the budget when that is longer (a slow round then does not starve the
        next ones, and the last round still ends within the budget)."""
        b = self.budget()
        if b <= 0:
            return self.round_timeout
        left = self.t_tick + b - time.monotonic()
        return max(self.round_timeout, left / max(1, self.rounds - self.buf.current_round))

    def _housekeeping(self) -> None:
        """Every DEADLINE_CHECK: the running phase's deadline, and discovery when it is due (a
        burst of this timer pushes it on by DEADLINE_CHECK each, not by a whole second)."""
        if time.monotonic() >= self.next_discover:
            self._discover()
        if self.phase != "idle" and time.monotonic() >= self.deadline:
            self.prof["deadline_checks"] += 1
            self._advance()

    def _on_pump(self) -> None:
        self.pump.cancel()          # one shot; _set_deadline arms it again
        if self.phase == "idle":
            return
        self.prof["deadline_wakeups"] += 1
        self._advance()
        if self.phase != "idle" and time.monotonic() < self.deadline:   # woke early: sleep again
            self.pump.timer_period_ns = max(200_000, int((self.deadline - time.monotonic()) * 1e9))
            self.pump.reset()

    def _phase_done(self, name: str) -> None:
        if self.profile:
            now = time.monotonic()
            self.prof[f"{name}_s"] += now - self.t_phase
            self.t_phase = now

    def profile_summary(self) -> dict:
        """Where the periods went (parameter `profile`): mean wall ms per step of each phase (frame
        wait, handshake, rounds, act), CPU ms of the process per step, and counts."""
        n = max(1, self.prof["steps"])
        out = {f"{k[:-2]}_ms": 1e3 * v / n for k, v in self.prof.items() if k.endswith("_s")}
        out.update({k: int(v) for k, v in self.prof.items() if not k.endswith("_s")})
        return out

    def _force_finish(self) -> None:
        """Close the running step at once with what has arrived (deadlines all passed)."""
        self.deadline = -math.inf
        self._advance()
        if self.phase == "rounds":
            self._finish_rounds(force=True)

    def _advance(self) -> None:
        try:
            self._advance_inner()
        except Exception as e:  # never leave the robot driving on a bug
            self.get_logger().error(f"step {self.step_k} failed, robot stopped: {e}\n{traceback.format_exc()}")
            self._stop(AgentTelemetry.STATUS_INVALID_OUTPUT, f"exception: {e}")

    def _advance_inner(self) -> None:
        now_wall = time.monotonic()
        if self.phase == "frame":
            fresh = all(b in self.tracks and self.tracks[b].stamp >= self.t_k - 1e-6
                        for b in (topics.PAYLOAD, self.robot))
            if not fresh and now_wall < self.deadline:
                return
            self._begin_handshake()
            if self.phase == "idle":
                return
        if self.phase == "handshake":
            if not self.hs.done and now_wall < self.deadline:
                return
            self._begin_rounds()
        if self.phase == "rounds":
            self._finish_rounds(force=False)

    def _inputs_problem(self, now: float):
        """None, or (status, reason) when this period's inputs cannot be used."""
        S = AgentTelemetry
        if self.estop:
            return S.STATUS_ESTOP, "e-stop engaged"
        if self.goal is None:
            return S.STATUS_WAITING, "no goal yet"
        for body in (self.robot, topics.PAYLOAD):
            tr = self.tracks.get(body)
            if tr is None:
                return S.STATUS_WAITING, f"no pose of {body} yet"
            if now - tr.stamp > self.stale_after:
                return S.STATUS_STALE_POSE, f"pose of {body} is {now - tr.stamp:.2f} s old"
        wall = self._wall_stale()
        if wall is not None:
            return S.STATUS_STALE_POSE, wall
        for what, sample in (("payload twist", self.payload_twist), ("contact wrench", self.wrench)):
            if sample is None:
                return S.STATUS_WAITING, f"no {what} yet"
            if now - sample[-1] > self.stale_after:
                return S.STATUS_STALE_POSE, f"{what} is {now - sample[-1]:.2f} s old"
        return None

    def _tracked_others(self, now: float) -> dict[str, Track]:
        return {b: t for b, t in self.tracks.items()
                if b not in (topics.PAYLOAD, self.robot) and now - t.stamp <= self.stale_after}

    def _begin_handshake(self) -> None:
        now = self.get_clock().now().nanoseconds * 1e-9
        self.sent, self.c_reset = 0, np.zeros(3)
        problem = self._inputs_problem(now)
        others = self._tracked_others(now)
        self.tracked_now = set(others)
        self.n_assumed = (1 + len(others)) if self.n_mode == "tracked" else self.n_param
        if problem is not None:
            self._stop(*problem)
            return
        me = self.tracks[self.robot]
        group = k_nearest(me.pos, {j: t.pos for j, t in others.items()}, self.K)
        quiet = {j for j in group if self.silent_steps.get(j, 0) >= self.quiet_after}
        self.hs = Handshake(self.robot, self.step_k, group, self.scheme, self.alpha_prev, self.seed, quiet)
        for m in self.early_req.pop(self.step_k, []):
            if m.sender in others:
                self.hs.receive(m.sender, m.receiver, m.step, m.on, m.ack)
            else:
                self._untracked_request(m)
        self.early_req = {s: v for s, v in self.early_req.items() if s > self.step_k}
        f, tau, _ = self.wrench
        self.c_reset = np.array([f[0], f[1], tau], dtype=float)
        self.c = self.c_reset.copy()
        self._phase_done("frame")
        self.phase = "handshake"
        self._set_deadline(self.hs_timeout)
        self._send_requests()

    def _begin_rounds(self) -> None:
        self._phase_done("handshake")
        if not self.hs.done:
            self.prof["handshake_deadline"] += 1
        for j, ps in self.hs.peers.items():
            self.silent_steps[j] = 0 if ps.heard else self.silent_steps.get(j, 0) + 1
        live = [j for j in self.hs.live() if j in self.pair_pubs] if self.rounds > 0 else []
        # gamma_ij = gamma_ji: a peer I last told "on" but that is not live here (its answer is late
        # or lost) is told "closed, off" now, so that its end drops the link too if it took it live
        self.closed_told = set()
        for j, ps in self.hs.peers.items():
            if j not in live and ps.last_sent is not None and ps.last_sent[0]:
                self._tell_closed(j)
        self.buf = RoundBuffer(self.robot, self.step_k, live, self.rounds)
        for m in self.early_est.pop(self.step_k, []):
            self._buf_receive(m)
        self.early_est = {s: v for s, v in self.early_est.items() if s > self.step_k}
        self.rounds_got = {j: 0 for j in self.hs.peers}
        self.phase = "rounds"
        self._set_deadline(self._round_wait())
        if live:
            self._send_estimates(0)

    def _finish_rounds(self, force: bool) -> None:
        n_group = len(self.hs.group())
        while self.buf.live and self.buf.current_round < self.rounds:
            r = self.buf.current_round
            if not force and not self.buf.complete(r) and time.monotonic() < self.deadline:
                return
            if not self.buf.complete(r):
                self.prof["round_deadline"] += 1
            self.c, used = self.buf.close_round(self.c, self.k, self.missing, n_group)
            for j in used:
                self.rounds_got[j] += 1
            if self.buf.current_round < self.rounds:
                self._set_deadline(self._round_wait())
                self._send_estimates(self.buf.current_round)
        self._phase_done("rounds")
        self._act()

    def _act(self) -> None:
        now = self.get_clock().now().nanoseconds * 1e-9
        problem = self._inputs_problem(now)  # e-stop or staleness may have arrived meanwhile
        if problem is not None:
            self._stop(*problem)
            return
        me, pl = self.tracks[self.robot], self.tracks[topics.PAYLOAD]
        vel, omega, _ = self.payload_twist
        # a task that does not track yaw (transport) has e_yaw = 0, as in training
        goal = (self.goal[0], self.goal[1] if self.task.goal.track_yaw else pl.yaw)
        obs = observation.build(pl.pos, pl.yaw, vel, omega, goal[0], goal[1],
                                me.pos[None], np.array([me.yaw]), self.c[None],
                                self.task.goal.yaw_symmetry)[0]
        if not observation.is_finite_obs(obs):
            self._stop(AgentTelemetry.STATUS_INVALID_INPUT,
                       f"non-finite observation fields {observation.nonfinite_fields(obs)}")
            return
        action = np.asarray(self.controller.act(obs, goal), dtype=float).reshape(-1)
        if action.shape != (3,) or not np.all(np.isfinite(action)):
            self._stop(AgentTelemetry.STATUS_INVALID_OUTPUT, f"controller returned {action!r}")
            return
        u_policy = action[:2].copy()
        u = np.array([np.clip(action[0], -self.v_max, self.v_max), np.clip(action[1], -self.w_max, self.w_max)])
        self.alpha_prev = float(action[2])
        self._send_cmd(u[0], u[1])
        self._publish_telemetry(AgentTelemetry.STATUS_OK, u_policy, u, obs[:3])
        self._end_step()

    def _stop(self, status: int, reason: str) -> None:
        self._send_cmd(0.0, 0.0)
        self._warn_once(f"stop:{status}:{reason.split(' ')[0]}", f"{self.robot} stopped: {reason}")
        if status == AgentTelemetry.STATUS_WAITING:
            self.alpha_prev = None   # not started yet: the first real period asks for links
        self._publish_telemetry(status, np.zeros(2), np.zeros(2), np.full(3, np.nan))
        self._end_step()

    def _end_step(self) -> None:
        if self.profile and self.phase != "idle":
            self._phase_done("act")
            self.prof["step_s"] += time.monotonic() - self.t_tick
            self.prof["step_cpu_s"] += time.process_time() - self.cpu_tick
            self.prof["steps"] += 1
        self.phase = "idle"
        self.pump.cancel()
        self.hs, self.buf = None, None

    def _publish_telemetry(self, status, u_policy, u, error) -> None:
        m = AgentTelemetry()
        m.header.stamp = rclpy.time.Time(seconds=max(self.t_k, 0.0)).to_msg()
        m.header.frame_id = topics.WORLD_FRAME
        m.robot, m.step, m.status = self.robot, max(self.step_k, 0), int(status)
        m.controller, m.scheme = self.controller.name, self.scheme
        m.task, m.control_period, m.consensus_period = self.task.name, self.dT, self.dt
        m.k_nearest, m.gain = self.K, self.k
        m.n_assumed = int(getattr(self, "n_assumed", self.n_param))
        m.alpha = float(self.alpha_prev) if self.alpha_prev is not None else float("nan")
        hs = self.hs
        peers = list(hs.peers) if hs is not None else []
        m.neighbors = peers
        m.n_nearest = len(hs.group()) if hs is not None else 0
        m.tracked = sorted(self.tracked_now)
        m.estimates_dropped, self.est_dropped_since = self.est_dropped_since, 0
        m.forged_dropped, self.forged_since = self.forged_since, 0
        m.replays_dropped, self.replays_since = self.replays_since, 0
        m.requested = [bool(hs.peers[j].want) for j in peers]
        live = set(self.buf.live) if self.buf is not None else set()
        m.gamma = [j in live for j in peers]
        got = getattr(self, "rounds_got", {})
        m.rounds_exchanged = [int(got.get(j, 0)) if j in live else 0 for j in peers]
        m.messages_sent = int(getattr(self, "sent", 0))
        m.messages_received = int(sum(got.get(j, 0) for j in live))
        m.c_reset = [float(x) for x in getattr(self, "c_reset", np.zeros(3))]
        m.c = [float(x) for x in getattr(self, "c", np.zeros(3))]
        m.error = [float(x) for x in error]
        m.u_policy = [float(x) for x in u_policy]
        m.u = [float(x) for x in u]
        m.compute_time = float(time.perf_counter() - getattr(self, "t_start", time.perf_counter()))
        self.tel_pub.publish(m)

    # ------------------------------------------------------------------ safety
    def _send_cmd(self, v: float, w: float) -> None:
        if self.cmd_is_stamped:
            m = TwistStamped()
            m.header.stamp = self.get_clock().now().to_msg()
            m.header.frame_id = f"{self.robot}/base_footprint"
            m.twist.linear.x, m.twist.angular.z = float(v), float(w)
        else:
            m = Twist()
            m.linear.x, m.angular.z = float(v), float(w)
        self.cmd_pub.publish(m)
        self.last_cmd = (float(v), float(w))

    def _wall_stale(self) -> str | None:
        """Why the pose stream counts as dead on the wall clock (own or payload pose not arrived for
        wall_stale_after seconds), or None. Arrival time, not stamp: a frozen /clock never ages."""
        if self.wall_stale_after <= 0:
            return None
        now = time.monotonic()
        for body in (self.robot, topics.PAYLOAD):
            tr = self.tracks.get(body)
            if tr is not None and now - tr.arrived > self.wall_stale_after:
                return f"no pose of {body} for {now - tr.arrived:.2f} s (wall clock)"
        return None

    def _watchdog(self) -> None:
        """Every WATCHDOG_PERIOD (wall clock), also while a step runs: a robot whose own pose is
        stale in ROS time, or whose own or payload pose stopped arriving (wall clock: a dead pose
        source, a frozen /clock), gets zero at once; the running or next step then stops it too."""
        if self.step_k < 0 or self.last_cmd == (0.0, 0.0):
            return
        why = self._wall_stale()
        me = self.tracks.get(self.robot)
        if why is None and me is not None:
            now = self.get_clock().now().nanoseconds * 1e-9
            if now - me.stamp > self.stale_after:
                why = f"pose of {self.robot} is {now - me.stamp:.2f} s old"
        if why is not None:
            self._send_cmd(0.0, 0.0)
            self._warn_once(f"watchdog:{'wall' if 'wall' in why else 'ros'}",
                            f"{self.robot} stopped between steps: {why}")

    def stop_robot(self, times: int = 3, gap: float = 0.01, ack_timeout: float = 0.1) -> bool:
        """Zero `times` times (`gap` s apart), then wait until the subscribers acknowledged them
        (reliable QoS; at most `ack_timeout`): the last thing an agent does on its way out."""
        for i in range(times):
            if i:
                time.sleep(gap)
            self._send_cmd(0.0, 0.0)
        return self.cmd_pub.wait_for_all_acked(rclpy.duration.Duration(seconds=ack_timeout))


def _stop_robot(node) -> None:
    node.stop_robot()   # acknowledgements may wait for a DDS heartbeat: the zeros went out already
    node.get_logger().info(f"{node.robot}: shutting down, zero cmd_vel sent 3 times")
    if node.profile:    # etcc bench-graph reads this line
        import json
        print("PROFILE " + json.dumps(node.profile_summary()), flush=True)


def main(argv=None) -> int:
    args = sys.argv if argv is None else argv
    name = agent_node_name(param_from_args("robot", args))
    ignore_local_endpoints()    # no DDS echo of the agent's own link messages (rosnode)
    return run_node("agent_node", lambda: AgentNode(node_name=name),
                    (TaskError, ControllerError, ValueError), cleanup=_stop_robot, argv=argv)

if __name__ == "__main__":
    sys.exit(main())
