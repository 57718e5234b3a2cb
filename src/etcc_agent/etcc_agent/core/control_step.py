"""ControlStep: one agent's control period as a ROS-free state machine (paper Algorithm 1).

The agent node (`etcc_agent.agent_node`) is its adapter: it feeds in what arrives (`on_pose`,
`on_payload_twist`, `on_wrench`, `on_goal`, `on_estop`, `on_request`, `on_estimate`), the passing
of ROS time (`tick`, at every /clock message or wall timer) and its wall-clock timers
(`on_wake`, `check_deadline`, `watchdog`), then publishes what `take()` returns: `SendRequest`,
`SendEstimate`, `Command` (cmd_vel), `Telemetry`, `Log` and `Wake` (arm the one-shot wake-up at a
wall time, or cancel it). Time is read from two clocks given to the constructor: `ros_now()` (ROS
time [s], sim time under /clock; the stamps of the inputs are on it) and `wall_now()` (monotonic
[s]: deadlines, arrival of poses, the step budget). Link messages are anything with the fields of
etcc_msgs LinkRequest / Estimate (sender, receiver, step, ...).

One step k starts when ROS time crosses k dT:
  frame     wait (frame_wait) for this period's own and payload pose;
  handshake inputs checked (any stale or invalid: zero, a stop status, the step ends), the K nearest
            tracked robots grouped, requests exchanged (core.links.Handshake) until every peer
            resolved or hs_timeout; requests that came early are used here; "on, and I heard
            you" goes as round 0's estimate where the scheme has rounds (_send_requests);
  rounds    dT/dt consensus rounds over the live links (core.links.RoundBuffer), each until all
            live neighbours' estimates are in or its share of the step budget is spent; early
            estimates are used here;
  act       inputs checked again, observation, controller, clip to the limits -> Command,
            Telemetry; the step is idle until the next tick.
Every wait is capped by the step budget (`budget()`). A link is live only when both ends said
"on"; a peer told "on" that is not live here is told "closed, off" (gamma_ij = gamma_ji).
"""

from __future__ import annotations

import math
import re
import time
import traceback
from collections import Counter
from typing import Callable, NamedTuple

import numpy as np

from . import auth, consensus, observation
from .geometry import quat_to_yaw
from .links import Handshake, RoundBuffer, k_nearest

# status codes: etcc_msgs/AgentTelemetry STATUS_* (tests/test_agent_node.py checks they agree)
OK, WAITING, STALE_POSE, INVALID_INPUT, INVALID_OUTPUT, ESTOP = range(6)
_FIGURES = re.compile(r"[-+]?\d+(\.\d+)?")   # numbers in a stop reason (_stop)
MAX_POS = 1e6  # |position| [m] beyond which a pose (or goal) is rejected as corrupt
MAX_TWIST = 1e3  # |velocity| [m/s, rad/s]
MAX_WRENCH = 1e4  # |force| [N], |torque| [N m]; also bounds an estimate c (a mean of wrenches)
EARLY_STEPS = 50  # link messages for at most this many steps ahead are kept for later


class SendRequest(NamedTuple):
    peer: str
    step: int
    on: bool
    ack: bool
    seq: int = 0  # seq, key_epoch, mac: the proof of origin (0, 0, b"" unsigned)
    key_epoch: int = 0
    mac: bytes = b""


class SendEstimate(NamedTuple):
    peer: str
    step: int
    round: int
    c: list
    n_assumed: int
    key_epoch: int = 0
    mac: bytes = b""


class Command(NamedTuple):
    v: float
    w: float


class Telemetry(NamedTuple):
    stamp: float  # [s] ROS time of the step (k dT)
    fields: dict  # etcc_msgs/AgentTelemetry fields by name (all but the header)


class Log(NamedTuple):
    level: str  # "info" | "warning" | "error"
    text: str


class Wake(NamedTuple):
    at: float | None  # wall time [s] to call on_wake(); None: no wake-up pending


class Track:
    """Latest valid sample of a body: position [2], yaw, stamp [s], arrival (wall clock)."""

    __slots__ = ("pos", "yaw", "stamp", "arrived")

    def __init__(self, pos, yaw, stamp, arrived):
        self.pos, self.yaw, self.stamp, self.arrived = pos, yaw, stamp, arrived


def _estimate_values(c) -> list | None:
    """An estimate's c as 3 floats, or None unless it has 3 finite values below MAX_WRENCH (plain
    floats: numpy's checks cost more than the rest of a message's handling)."""
    try:
        vals = [float(x) for x in c]
    except (TypeError, ValueError):
        return None
    if len(vals) != 3 or not all(abs(v) < MAX_WRENCH for v in vals):   # NaN compares False
        return None
    return vals


def _valid_pose(vals) -> bool:
    x, y, qx, qy, qz, qw = vals
    return (
        all(math.isfinite(v) and abs(v) < MAX_POS for v in vals)
        and qx * qx + qy * qy + qz * qz + qw * qw >= 1e-6
    )


def link_auth(robot: str, mode: str, key_file: str, width: int):
    """Proof of origin of link traffic (docs/security.md): (verifier or None, Log to say once).
    `mode` hmac needs a key file (ValueError without, auth.KeyFileError on a bad one); none (or
    off) runs unauthenticated."""
    if mode in ("none", "off"):  # "off" in-process only: YAML and `-p auth:=off` read it as false
        return None, Log(
            "warning",
            f"{robot}: link traffic is NOT authenticated (auth:=none): any node "
            "on this ROS domain can impersonate a robot and steer the team (docs/security.md)",
        )
    if mode != "hmac":
        raise ValueError(f"auth must be 'hmac' (default) or 'none', got {mode!r}")
    if not key_file:
        raise ValueError(
            "no team key: give -p key_file:=PATH (made by `./etcc keys generate`), or "
            "-p auth:=none to run unauthenticated (anyone on the ROS domain can then steer "
            "the team; docs/security.md)"
        )
    ring = auth.load_key_file(key_file)
    return auth.Verifier(ring, robot, width=width), Log(
        "info",
        f"{robot}: link traffic signed and checked with team {ring.team!r} key epoch "
        f"{ring.epoch} ({ring.scope} key {key_file})",
    )


def settings_for(task) -> dict:
    """The step's settings, named as the agent node's parameters, with their defaults for `task`."""
    c = task.control
    return {
        "dT": c.dT,
        "dt": c.dt,
        "k": c.k,  # the consensus gain
        "K": task.team.K,
        "v_max": 0.21,  # [m/s] TurtleBot3 Burger firmware clamp
        "w_max": 2.6,  # [rad/s]
        "n_mode": "param",  # N from n_agents ("param") or 1 + the robots tracked ("tracked")
        "n_agents": 0,  # 0: the task's n_default
        "stale_after": 0.3,  # [s] ROS time: an input older than this stops the robot
        # [s] wall clock since the own or the payload pose last arrived (0: off); the node turns
        # it off under a lockstep simulator unless given (the world stands still there)
        "wall_stale_after": 0.2,
        # waits of one step [s, wall clock], each capped by the step budget: the step is over
        # step_budget after its tick (0: no cap; off under a lockstep simulator unless given)
        "frame_wait": 0.02,
        "handshake_timeout": 0.03,
        "round_timeout": 0.012,
        "step_budget": 0.085,
        "quiet_after": 3,  # steps without an answer after which a peer is not waited for
        "seed": 0,  # of the random scheme's coins
        "missing": "skip",  # consensus.MISSING: a missing estimate sits out, or counts as zero
    }


def check_settings(dT: float, n_mode: str, missing: str, step_budget: float) -> None:
    """ValueError on a setting ControlStep refuses (the node checks before it loads a policy)."""
    if n_mode not in ("param", "tracked"):
        raise ValueError(f"n_mode must be 'param' or 'tracked', got {n_mode!r}")
    if missing not in consensus.MISSING:
        raise ValueError(f"missing must be one of {consensus.MISSING}")
    if not 0.0 <= step_budget < dT:
        raise ValueError(f"step_budget must be in [0, dT = {dT}), got {step_budget}")


_AUTH_TEXT = {
    "unsigned": "it carries no proof of origin (unsigned, or signed by an agent without keys)",
    "epoch": "it was signed under another key epoch",
    "mac": "its MAC does not verify (forged, or another team's key)",
    "old": "an authentic message older than the replay window (replayed?)",
    "replay": "an authentic message taken already (replayed)",
}


class ControlStep:
    """The control step of agent `robot` (module docstring). `task` is a core.task.Task; the
    keyword settings are the agent node's parameters of the same meaning (docs/ros_graph.md)."""

    def __init__(
        self,
        robot: str,
        task,
        controller,
        *,
        ros_now: Callable[[], float],
        wall_now: Callable[[], float] = time.monotonic,
        payload: str = "payload",
        scheme: str = "ours",
        budget_given: bool = True,
        use_sim_time: bool = False,
        verifier=None,
        profile: bool = False,
        **settings,
    ):
        s = settings_for(task)
        unknown = sorted(set(settings) - set(s))
        if unknown:
            raise TypeError(f"ControlStep: unknown settings {unknown}")
        s.update(settings)
        self.robot, self.task, self.controller, self.payload = robot, task, controller, payload
        self.ros_now, self.wall_now = ros_now, wall_now
        self.dT, self.dt = float(s["dT"]), float(s["dt"])
        self.k, self.K = float(s["k"]), int(s["K"])  # consensus gain, group size
        self.scheme, self.n_mode, self.missing = scheme, s["n_mode"], s["missing"]
        self.n_param = int(s["n_agents"]) or task.team.n_default
        check_settings(self.dT, self.n_mode, self.missing, s["step_budget"])
        self.rounds = consensus.rounds_for(scheme, self.dT, self.dt)
        self.stale_after = float(s["stale_after"])
        self.wall_stale_after = float(s["wall_stale_after"])
        self.frame_wait, self.hs_timeout = float(s["frame_wait"]), float(s["handshake_timeout"])
        self.round_timeout, self.step_budget = float(s["round_timeout"]), float(s["step_budget"])
        self.budget_given, self.use_sim_time = budget_given, use_sim_time
        self.quiet_after, self.seed = int(s["quiet_after"]), int(s["seed"])
        self.v_max, self.w_max = float(s["v_max"]), float(s["w_max"])
        self.verifier, self.profile = verifier, profile
        self.flood = auth.FloodMeter(limit=100)
        self.sim_mode = None  # the simulator's mode, once known (set_sim_mode)
        # inputs
        self.tracks: dict[str, Track] = {}
        self.peers: set[str] = set()  # robots with pair topics (add_peer)
        self.payload_twist = None  # (vel[2], omega, stamp)
        self.wrench = None  # (f[2], tau, stamp)
        self.goal = None  # (pos[2], yaw)
        self.estop = False
        self.bad_inputs = 0
        # the step
        self.phase, self.step_k, self.t_k = "idle", -1, 0.0
        self.alpha_prev: float | None = None
        self.hs: Handshake | None = None
        self.buf: RoundBuffer | None = None
        self.early_req: dict[int, list] = {}
        self.early_est: dict[int, list] = {}
        self.silent_steps: dict[str, int] = {}  # peer -> consecutive steps it did not answer
        self.closed_told: set[str] = set()  # peers told "closed, off" in the running step
        self.e0_sent: set[str] = set()  # peers sent round 0's estimate as the handshake's ack
        self.heard_prev: tuple = (-1, set())  # (step, peers heard) of the last finished step
        self.tracked_now: set[str] = set()  # robots with a fresh pose when this step began
        self.n_assumed, self.sent, self.rounds_got = self.n_param, 0, {}
        self.c_reset, self.c = np.zeros(3), np.zeros(3)
        self.deadline = -math.inf
        self.t_tick = self.t_phase = wall_now()
        self.t_start, self.cpu_tick = time.perf_counter(), time.process_time()
        self.last_cmd = (0.0, 0.0)
        # counters
        self.dropped = Counter()  # reason -> link messages dropped (lifetime)
        self.est_dropped_since = self.forged_since = self.replays_since = (
            0  # since the last telemetry
        )
        self.prof = Counter()  # profile: seconds per phase, CPU seconds, counts
        self._warned: set[str] = set()
        self._out: list = []

    # ------------------------------------------------------------------ plumbing
    def take(self) -> list:
        """The actions since the last call, in order (the node publishes them)."""
        out, self._out = self._out, []
        return out

    def _warn_once(self, key: str, text: str) -> None:
        if key not in self._warned:
            self._warned.add(key)
            self._out.append(Log("warning", text))

    def on_bad_input(self, key: str, text: str) -> None:
        """An input the adapter could not even take apart (e.g. a mocap frame whose arrays do not
        match its bodies): counted, warned about once per `key`; what it carried goes stale."""
        self.bad_inputs += 1
        self._warn_once(key, text)

    def _cmd(self, v: float, w: float) -> None:
        self.last_cmd = (float(v), float(w))
        self._out.append(Command(*self.last_cmd))

    def add_peer(self, body: str) -> None:
        """The pair topics with `body` exist now: it can be grouped and linked."""
        self.peers.add(body)

    def set_sim_mode(self, mode: str | None, wall_stale_given: bool) -> None:
        """The simulator's `mode` (None: no answer). In lockstep the wall-clock staleness check
        goes off unless `wall_stale_after` was given (the world stands still while sim time
        does)."""
        self.sim_mode = mode
        if mode == "lockstep" and not wall_stale_given:
            self.wall_stale_after = 0.0
            self._out.append(
                Log(
                    "info",
                    f"{self.robot}: the simulator runs in lockstep: wall-clock "
                    "staleness check off (the world stands still while sim time does)",
                )
            )

    def budget(self) -> float:
        """The step budget in effect [s after the tick], 0 for none: as given, else the default on
        the wall clock, and under sim time once the simulator said it does not run in lockstep."""
        if self.budget_given or not self.use_sim_time:
            return self.step_budget
        return self.step_budget if self.sim_mode not in (None, "lockstep") else 0.0

    # ------------------------------------------------------------------ inputs
    def on_pose(self, body: str, x, y, qx, qy, qz, qw, stamp: float) -> None:
        if not _valid_pose((x, y, qx, qy, qz, qw)):
            self.bad_inputs += 1
            self._warn_once(
                f"pose:{body}",
                f"dropping invalid pose of {body} (non-finite or huge); "
                "it will go stale and stop the robot if needed",
            )
            return
        self.tracks[body] = Track(
            np.array([x, y]), quat_to_yaw((qx, qy, qz, qw)), stamp, self.wall_now()
        )
        if self.phase == "frame" and body in (self.payload, self.robot):
            self._advance()

    def on_payload_twist(self, vx, vy, wz, stamp: float) -> None:
        if not all(math.isfinite(v) and abs(v) < MAX_TWIST for v in (vx, vy, wz)):
            self.bad_inputs += 1
            self._warn_once("twist", "dropping invalid payload twist (non-finite or huge)")
            return
        self.payload_twist = (np.array([vx, vy]), wz, stamp)

    def on_wrench(self, fx, fy, tz, stamp: float) -> None:
        if not all(math.isfinite(v) and abs(v) < MAX_WRENCH for v in (fx, fy, tz)):
            self.bad_inputs += 1
            self._warn_once("wrench", "dropping invalid contact wrench (non-finite or huge)")
            return
        self.wrench = (np.array([fx, fy]), tz, stamp)

    def on_goal(self, x, y, qx, qy, qz, qw) -> None:
        if not _valid_pose((x, y, qx, qy, qz, qw)):
            self.bad_inputs += 1
            self._warn_once(
                "goal",
                "ignoring an invalid goal (non-finite, huge or zero quaternion); "
                "the previous goal stays in effect",
            )
            return
        self.goal = (np.array([x, y]), quat_to_yaw((qx, qy, qz, qw)))

    def on_estop(self, engaged: bool) -> None:
        if bool(engaged) != self.estop:
            self._out.append(Log("warning", f"e-stop {'ENGAGED' if engaged else 'released'}"))
        self.estop = bool(engaged)
        if self.estop:
            self._cmd(0.0, 0.0)

    def inputs_problem(self, now: float):
        """None, or (status, reason) when the inputs at ROS time `now` cannot be used."""
        if self.estop:
            return ESTOP, "e-stop engaged"
        if self.goal is None:
            return WAITING, "no goal yet"
        for body in (self.robot, self.payload):
            tr = self.tracks.get(body)
            if tr is None:
                return WAITING, f"no pose of {body} yet"
            if now - tr.stamp > self.stale_after:
                return STALE_POSE, f"pose of {body} is {now - tr.stamp:.2f} s old"
        wall = self.wall_stale()
        if wall is not None:
            return STALE_POSE, wall
        for what, sample in (
            ("payload twist", self.payload_twist),
            ("contact wrench", self.wrench),
        ):
            if sample is None:
                return WAITING, f"no {what} yet"
            if now - sample[-1] > self.stale_after:
                return STALE_POSE, f"{what} is {now - sample[-1]:.2f} s old"
        return None

    def wall_stale(self) -> str | None:
        """Why the pose stream counts as dead on the wall clock (own or payload pose not arrived for
        wall_stale_after seconds), or None. Arrival time, not stamp: a frozen /clock never ages."""
        if self.wall_stale_after <= 0:
            return None
        now = self.wall_now()
        for body in (self.robot, self.payload):
            tr = self.tracks.get(body)
            if tr is not None and now - tr.arrived > self.wall_stale_after:
                return f"no pose of {body} for {now - tr.arrived:.2f} s (wall clock)"
        return None

    def watchdog(self) -> None:
        """Between steps too (the node calls it every 20 ms): a robot whose own pose is stale in
        ROS time, or whose own or payload pose stopped arriving (wall clock: a dead pose source, a
        frozen /clock), gets zero at once; the running or next step then stops it too."""
        if self.step_k < 0 or self.last_cmd == (0.0, 0.0):
            return
        why = self.wall_stale()
        me = self.tracks.get(self.robot)
        if why is None and me is not None:
            now = self.ros_now()
            if now - me.stamp > self.stale_after:
                why = f"pose of {self.robot} is {now - me.stamp:.2f} s old"
        if why is not None:
            self._cmd(0.0, 0.0)
            self._warn_once(
                f"watchdog:{'wall' if 'wall' in why else 'ros'}",
                f"{self.robot} stopped between steps: {why}",
            )

    # ------------------------------------------------------------------ link traffic
    def _drop(self, what: str, reason: str, sender: str, text: str) -> None:
        """Count a link message that is not used, and say so once per (kind, reason, sender)."""
        self.dropped[f"{what}:{reason}"] += 1
        if what == "estimate":
            self.est_dropped_since += 1
        self._warn_once(
            f"drop:{what}:{reason}:{sender}",
            f"{self.robot}: dropping {what} from {sender!r}: {text}",
        )

    def _foreign(self, what: str, m, partner: str) -> bool:
        """True (and logged) when a message on the pair topic {me, partner} is not partner -> me."""
        if m.sender == self.robot and m.receiver == partner:
            return True  # my own message, echoed on the shared pair topic
        if m.receiver != self.robot or m.sender != partner:
            self._drop(
                what,
                "unknown_sender",
                m.sender,
                f"{m.sender!r} -> {m.receiver!r} on the pair topic of {self.robot} and {partner} "
                "(only the other end may write to me there): ignored",
            )
            return True
        return False

    def _too_far(self, what: str, m) -> bool:
        if m.step > self.step_k + EARLY_STEPS:
            self._drop(
                what,
                "future",
                m.sender,
                f"step {m.step} is far ahead of mine ({self.step_k}): ignored",
            )
            return True
        return False

    def _unauthentic(self, what: str, m, partner: str) -> bool:
        """True (counted, logged once per reason and sender) when the proof of origin fails.
        Called after the cheap name and step checks; forged messages never reach the buffers."""
        if self.verifier is None:
            return False
        if what == "request":
            why = self.verifier.check_request(
                m.sender, m.receiver, m.step, m.seq, m.on, m.ack, m.key_epoch, m.mac
            )
        else:
            why = self.verifier.check_estimate(
                m.sender, m.receiver, m.step, m.round, m.c, m.n_assumed, m.key_epoch, m.mac
            )
        if why is None:
            return False
        if why in auth.FORGED:
            self.forged_since += 1
        else:
            self.replays_since += 1
        self.dropped[f"{what}:{why}"] += 1
        rate = self.flood.hit(partner, self.wall_now())
        if rate is not None:
            self._out.append(
                Log(
                    "warning",
                    f"{self.robot}: more than {rate - 1} refused link messages within "
                    f"1 s on the pair topics with {partner} (a flood?); still dropping them",
                )
            )
        self._warn_once(
            f"auth:{what}:{why}:{m.sender}",
            f"{self.robot}: dropping {what} claiming to be from {m.sender!r}: {_AUTH_TEXT[why]}",
        )
        return True

    def on_request(self, m, partner: str) -> None:
        """A LinkRequest from the pair topic shared with `partner`."""
        if (
            self._foreign("request", m, partner)
            or self._too_far("request", m)
            or self._unauthentic("request", m, partner)
        ):
            return
        if m.step + 1 >= self.step_k:
            # it speaks again: no longer quiet, the next handshake waits for it. Heard only in my
            # handshake was not enough: a quiet peer's handshake closes at once, its request
            # comes after that, and the link stayed off for good (realtime N = 8, bench-graph: an
            # agent cut off from both its K nearest until the grouping changed, 20 s)
            self.silent_steps[m.sender] = 0
        if self.hs is not None and m.step == self.hs.step:
            if self.phase == "handshake":
                if m.sender not in self.tracked_now:
                    self._untracked_request(m)
                elif self.hs.receive(m.sender, m.receiver, m.step, m.on, m.ack):
                    self._send_requests()
                    self._advance()
            elif self.buf is not None and m.sender in self.buf.live:
                if not m.on and m.ack:  # it closed its handshake without the link: off at both
                    self._drop_late_link(m.sender)  # ends (an "off, not heard you" is older
                    # than the estimate that made the link live here: links.Handshake.receive)
            elif self.buf is not None and (m.on or not m.ack):
                # closed: the link is off this step. Also to an "off" request that has not heard
                # from me: its sender waits for an answer from each peer it asked, and without
                # one it sits out its whole handshake timeout (nocom in lockstep: 0.3 s in 15 %
                # of the steps)
                self._reply_closed(m.sender, m.step)
        elif m.step > self.step_k or (m.step == self.step_k and self.phase == "frame"):
            self.early_req.setdefault(m.step, []).append(m)  # my step k has not begun yet
        elif not m.ack and not (m.step == self.heard_prev[0] and m.sender in self.heard_prev[1]):
            # a step I have finished (or skipped). Not to a peer I heard in that step: it had my
            # answer, and this request is older than the estimate that acked it (they travel on
            # two topics); a "closed" now would drop a link the peer may still use
            self._reply_closed(m.sender, m.step)

    def _untracked_request(self, m) -> None:
        """A request from a robot whose pose this agent does not have fresh: no link; answer
        'closed, off' so that the asker need not wait for its deadline."""
        self._drop(
            "request",
            "untracked",
            m.sender,
            f"{m.sender} is not tracked by this agent (no fresh pose): link off, answered 'off'",
        )
        self._reply_closed(m.sender, m.step)

    def on_estimate(self, m, partner: str) -> None:
        """An Estimate from the pair topic shared with `partner`."""
        if self._foreign("estimate", m, partner) or self._too_far("estimate", m):
            return
        if not 0 <= m.round < self.rounds:  # before the replay window records the round
            self._drop(
                "estimate",
                "stale",
                m.sender,
                f"round {m.round} of step {m.step} is out of range (0..{self.rounds - 1}): "
                "it sits the round out",
            )
            return
        if self._unauthentic("estimate", m, partner):
            return
        c = _estimate_values(m.c)
        if c is None:
            self._drop(
                "estimate",
                "invalid",
                m.sender,
                f"non-finite or huge c {list(m.c)} (step {m.step}, round {m.round}): that link "
                "sits the round out",
            )
            return
        if self.buf is not None and m.step == self.buf.step:
            if self._buf_receive(m):
                self._advance()
            elif m.sender not in self.buf.live:
                self._tell_closed(m.sender)  # it took the link live, I did not: it drops it too
        elif (self.phase == "handshake" and m.step == self.hs.step and m.sender in self.hs.peers
              and self.hs.peers[m.sender].last_sent is not None):
            # an answer to my request: its sender heard me and is live, "on, ack"
            # (_send_requests); the value waits for its round. (Before I asked, an estimate
            # cannot be an answer: it waits, and is used only if the link goes live. A peer I
            # spoke to is tracked: on_request answers an untracked one "off" and forgets it.)
            if self.hs.receive(m.sender, m.receiver, m.step, True, True):
                self.early_est.setdefault(m.step, []).append(m)
                self._send_requests()
                self._advance()
        elif m.step > self.step_k or (
            m.step == self.step_k and self.phase in ("frame", "handshake")
        ):
            self.early_est.setdefault(m.step, []).append(m)
        else:
            self._drop(
                "estimate",
                "late",
                m.sender,
                f"step {m.step} round {m.round} arrived after that step's rounds closed "
                f"(now step {self.step_k}): that link sat the round out",
            )

    def _buf_receive(self, m) -> bool:
        """Hand an estimate of the running step to the RoundBuffer; log why when it is not taken."""
        before = dict(self.buf.dropped)
        if self.buf.receive(m.sender, m.receiver, m.step, m.round, m.c):
            return True
        why = next((k for k, v in self.buf.dropped.items() if v != before.get(k)), "unused")
        text = {
            "stale": f"round {m.round} of step {m.step} is closed or out of range: "
            "it sits the round out",
            "not_live": f"{m.sender} is not a live neighbour in step {m.step}: ignored",
            "duplicate": f"a second estimate for round {m.round} of step {m.step}: ignored",
        }.get(why, f"not usable in step {m.step} round {m.round}")
        self._drop("estimate", why, m.sender, text)
        return False

    def _request(self, peer: str, step: int, on: bool, ack: bool) -> None:
        if peer not in self.peers:
            return
        sg = self.verifier.signer if self.verifier is not None else None
        if sg is None:
            self._out.append(SendRequest(peer, step, on, ack))
            return
        seq = sg.next_seq(peer)
        mac = sg.request(peer, step, seq, on, ack)
        self._out.append(SendRequest(peer, step, on, ack, seq, sg.epoch, mac))

    def _send_requests(self) -> None:
        """What the handshake has to say to each peer whose state changed. "On, and I heard
        you" goes as round 0's estimate when the scheme has rounds: the estimate is the
        acknowledgement (its receiver takes it as the request on=True, ack=True), which saves a
        message and a hop per link and period (core.links module docstring). Not to a peer that
        heard my "on" and still said off: it closed its step, the link is off."""
        for peer, on, ack in self.hs.outgoing():
            ps = self.hs.peers[peer]
            closed = ps.peer_ack and not ps.peer_on   # it heard my "on" and said off: no link
            if on and ack and not closed and self.rounds > 0 and peer in self.peers:
                self._send_estimate(peer, 0)
                self.e0_sent.add(peer)
            else:
                self._request(peer, self.step_k, on, ack)

    def _reply_closed(self, peer: str, step: int) -> None:
        self._request(peer, step, False, True)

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
            self._warn_once(
                f"late_link:{peer}",
                f"{self.robot}: {peer} closed step {self.step_k} without "
                "our link (my answer reached it late): link off at both ends for that step "
                "(said once per peer)",
            )
            self._advance()

    def _send_estimates(self, rnd: int) -> None:
        for peer in self.buf.live:
            if rnd > 0 or peer not in self.e0_sent:    # round 0 may have gone as the ack
                self._send_estimate(peer, rnd)

    def _send_estimate(self, peer: str, rnd: int) -> None:
        c, n = [float(x) for x in self.c], self.n_assumed
        sg = self.verifier.signer if self.verifier is not None else None
        if sg is None:
            self._out.append(SendEstimate(peer, self.step_k, rnd, c, n))
        else:
            mac = sg.estimate(peer, self.step_k, rnd, c, n)
            self._out.append(SendEstimate(peer, self.step_k, rnd, c, n, sg.epoch, mac))
        self.sent += 1

    # ------------------------------------------------------------------ time
    def tick(self, now: float) -> None:
        """ROS time is `now` [s]: a new step begins when it crossed k dT (a step still running is
        finished first with what arrived)."""
        if now <= 0.0:
            return  # sim time not started yet
        k = int(math.floor(now / self.dT + 1e-6))
        if k <= self.step_k:
            return
        if self.phase != "idle":
            self._warn_once(
                "overrun",
                f"control step {self.step_k} still running at step {k}: "
                "finishing it with what arrived (raise dT or lower the timeouts)",
            )
            self.prof["overruns"] += 1
            self._force_finish()
        self.step_k, self.t_k = k, k * self.dT
        self.t_start = time.perf_counter()
        self.t_tick = self.t_phase = self.wall_now()
        self.cpu_tick = time.process_time()
        self.phase = "frame"
        self._set_deadline(self.frame_wait)
        self._advance()

    def _set_deadline(self, timeout: float) -> None:
        """The running phase waits at most `timeout` s from now, and never past the step budget;
        a Wake at that time (messages wake the step earlier)."""
        d = self.wall_now() + timeout
        b = self.budget()
        if b > 0 and self.t_tick + b < d:
            if self.t_tick + b < d - 1e-3:  # cut short by the budget (not just its last share)
                self.prof["budget_capped"] += 1
            d = self.t_tick + b
        self.deadline = d
        self._out.append(Wake(d))

    def _round_wait(self) -> float:
        """How long the next round may wait: round_timeout, or with a step budget its equal share
        of what is left of the budget when that is longer (a slow round then does not starve the
        next ones, and the last round still ends within the budget)."""
        b = self.budget()
        if b <= 0:
            return self.round_timeout
        left = self.t_tick + b - self.wall_now()
        return max(self.round_timeout, left / max(1, self.rounds - self.buf.current_round))

    def check_deadline(self) -> None:
        """The periodic check (backs the one-shot Wake, which was seen not to fire)."""
        if self.phase != "idle" and self.wall_now() >= self.deadline:
            self.prof["deadline_checks"] += 1
            self._advance()

    def on_wake(self) -> None:
        """The one-shot Wake fired."""
        if self.phase == "idle":
            return
        self.prof["deadline_wakeups"] += 1
        self._advance()
        if self.phase != "idle" and self.wall_now() < self.deadline:  # woke early: sleep again
            self._out.append(Wake(self.deadline))

    def _phase_done(self, name: str) -> None:
        if self.profile:
            now = self.wall_now()
            self.prof[f"{name}_s"] += now - self.t_phase
            self.t_phase = now

    def profile_summary(self) -> dict:
        """Where the periods went (parameter `profile`): mean wall ms per step of each phase (frame
        wait, handshake, rounds, act), CPU ms of the process per step, and counts."""
        n = max(1, self.prof["steps"])
        out = {f"{k[:-2]}_ms": 1e3 * v / n for k, v in self.prof.items() if k.endswith("_s")}
        out.update({k: int(v) for k, v in self.prof.items() if not k.endswith("_s")})
        return out

    # ------------------------------------------------------------------ the phases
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
            self._out.append(
                Log(
                    "error",
                    f"step {self.step_k} failed, robot stopped: {e}\n{traceback.format_exc()}",
                )
            )
            self._stop(INVALID_OUTPUT, f"exception: {e}")

    def _advance_inner(self) -> None:
        now_wall = self.wall_now()
        if self.phase == "frame":
            fresh = all(
                b in self.tracks and self.tracks[b].stamp >= self.t_k - 1e-6
                for b in (self.payload, self.robot)
            )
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

    def _begin_handshake(self) -> None:
        now = self.ros_now()
        self.sent, self.c_reset = 0, np.zeros(3)
        problem = self.inputs_problem(now)
        others = {
            b: t
            for b, t in self.tracks.items()
            if b not in (self.payload, self.robot) and now - t.stamp <= self.stale_after
        }
        self.tracked_now = set(others)
        self.n_assumed = (1 + len(others)) if self.n_mode == "tracked" else self.n_param
        if problem is not None:
            self._stop(*problem)
            return
        me = self.tracks[self.robot]
        group = k_nearest(me.pos, {j: t.pos for j, t in others.items()}, self.K)
        quiet = {j for j in group if self.silent_steps.get(j, 0) >= self.quiet_after}
        self.hs = Handshake(
            self.robot, self.step_k, group, self.scheme, self.alpha_prev, self.seed, quiet
        )
        for m in self.early_req.pop(self.step_k, []):
            if m.sender in others:
                self.hs.receive(m.sender, m.receiver, m.step, m.on, m.ack)
            else:
                self._untracked_request(m)
        self.early_req = {s: v for s, v in self.early_req.items() if s > self.step_k}
        self.e0_sent = set()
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
        live = [j for j in self.hs.live() if j in self.peers] if self.rounds > 0 else []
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
            if not force and not self.buf.complete(r) and self.wall_now() < self.deadline:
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
        problem = self.inputs_problem(
            self.ros_now()
        )  # e-stop or staleness may have arrived meanwhile
        if problem is not None:
            self._stop(*problem)
            return
        me, pl = self.tracks[self.robot], self.tracks[self.payload]
        vel, omega, _ = self.payload_twist
        # a task that does not track yaw (transport) has e_yaw = 0, as in training
        goal = (self.goal[0], self.goal[1] if self.task.goal.track_yaw else pl.yaw)
        obs = observation.build_one(
            pl.pos, pl.yaw, vel, omega, goal[0], goal[1], me.pos, me.yaw, self.c,
            self.task.goal.yaw_symmetry,
        )
        if not observation.is_finite_obs(obs):
            self._stop(
                INVALID_INPUT, f"non-finite observation fields {observation.nonfinite_fields(obs)}"
            )
            return
        if getattr(self.controller, "memory", False):  # turn_latch: the last command sent
            action = self.controller.act(obs, goal, prev_cmd=self.last_cmd)
        else:
            action = self.controller.act(obs, goal)
        action = np.asarray(action, dtype=float).reshape(-1)
        if action.shape != (3,) or not np.all(np.isfinite(action)):
            self._stop(INVALID_OUTPUT, f"controller returned {action!r}")
            return
        u_policy = action[:2].copy()
        u = np.array(
            [
                np.clip(action[0], -self.v_max, self.v_max),
                np.clip(action[1], -self.w_max, self.w_max),
            ]
        )
        self.alpha_prev = float(action[2])
        self._cmd(u[0], u[1])
        self._telemetry(OK, u_policy, u, obs[:3])
        self._end_step()

    def _stop(self, status: int, reason: str) -> None:
        self._cmd(0.0, 0.0)
        # once per reason, its figures aside ("pose of tb3_2 is 0.41 s old" is one reason): a
        # robot waiting first for its goal and then for its contact wrench says both
        self._warn_once(f"stop:{status}:{_FIGURES.sub('#', reason)}",
                        f"{self.robot} stopped: {reason}")
        if status == WAITING:
            self.alpha_prev = None  # not started yet: the first real period asks for links
        self._telemetry(status, np.zeros(2), np.zeros(2), np.full(3, np.nan))
        self._end_step()

    def _end_step(self) -> None:
        if self.profile and self.phase != "idle":
            self._phase_done("act")
            self.prof["step_s"] += self.wall_now() - self.t_tick
            self.prof["step_cpu_s"] += time.process_time() - self.cpu_tick
            self.prof["steps"] += 1
        self.phase = "idle"
        self._out.append(Wake(None))
        if self.hs is not None:
            self.heard_prev = (self.hs.step, {j for j, p in self.hs.peers.items() if p.heard})
        self.hs, self.buf = None, None

    def _telemetry(self, status, u_policy, u, error) -> None:
        hs = self.hs
        peers = list(hs.peers) if hs is not None else []
        live = set(self.buf.live) if self.buf is not None else set()
        got = self.rounds_got
        f = dict(
            robot=self.robot,
            step=max(self.step_k, 0),
            status=int(status),
            controller=self.controller.name,
            scheme=self.scheme,
            task=self.task.name,
            control_period=self.dT,
            consensus_period=self.dt,
            k_nearest=self.K,
            gain=self.k,
            n_assumed=int(self.n_assumed),
            alpha=float(self.alpha_prev) if self.alpha_prev is not None else float("nan"),
            neighbors=peers,
            n_nearest=len(hs.group()) if hs is not None else 0,
            tracked=sorted(self.tracked_now),
            estimates_dropped=self.est_dropped_since,
            forged_dropped=self.forged_since,
            replays_dropped=self.replays_since,
            requested=[bool(hs.peers[j].want) for j in peers],
            gamma=[j in live for j in peers],
            rounds_exchanged=[int(got.get(j, 0)) if j in live else 0 for j in peers],
            messages_sent=int(self.sent),
            messages_received=int(sum(got.get(j, 0) for j in live)),
            c_reset=[float(x) for x in self.c_reset],
            c=[float(x) for x in self.c],
            error=[float(x) for x in error],
            u_policy=[float(x) for x in u_policy],
            u=[float(x) for x in u],
            compute_time=float(time.perf_counter() - self.t_start),
        )
        self.est_dropped_since = self.forged_since = self.replays_since = 0
        self._out.append(Telemetry(max(self.t_k, 0.0), f))
