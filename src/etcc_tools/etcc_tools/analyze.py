"""`etcc analyze BAG [--out DIR]`: the paper's metrics and figures recomputed from one bag alone.

Reads (ROS-free, through ``etcc_tools.bag.read_bag``) the payload pose ``/mocap/payload/pose``,
the goal ``/etcc/goal``, every ``/<robot>/etcc/telemetry``, the estimates
``/etcc/pair/*/estimate``, the robots' ``/mocap/<robot>/pose`` and ``/<robot>/contact_wrench``,
and writes ``metrics.json``, ``metrics.md`` and the figures (PNG) to ``DIR`` (default
``BAG/analysis``):

- ``E``: final payload error ``||e(T)||`` (metrics.final_error): the yaw error for a task that
  tracks yaw (rotation), the position error otherwise (transport). ``e(T)`` is the error of the
  last payload pose up to ``dT`` after the last control step (the state that step produced).
- ``C``: communication, twice: ``messages`` = the Estimate messages in the bag (each crossed one
  link in one round), and ``paper`` = Eq. (com) ``sum_k sum_ij gamma_ij(k) dT/dt`` from the
  telemetry's live links (metrics.comm_cost); ``expected`` = live links times the rounds the
  scheme runs (metrics.messages) and ``agree`` (messages == paper). Schemes ``etc``/``nocom``
  send fewer than Eq. (com) counts by design; ``agree_expected`` compares with ``expected``.
- ``P``: transport time: seconds from the first control step until ``|yaw error|`` stays within
  ``--tol-deg`` (default: the task's, 10 deg) to the end (metrics.transport_time, sampled once
  per control period). Only for tasks that track yaw; ``P_position`` is the analogue for the
  position error within the success radius.
- ``success``: the task's success criterion on ``e(T)`` (rotation: yaw within tolerance;
  transport: position within ``position_tol``, 0.1 m).
- ``R_c``: the appendix's connectivity ratio of the live links per step
  (metrics.connectivity_ratio).

Time base: series are aligned on the messages' header stamps (the publishers' clock: the mocap
frame time, the agent's step time) when every payload pose and telemetry message has one, else
on the bag's receive times (``--time-base``). Receive times can lag: under sim time the recorder's
clock advances with ``/clock``, which the simulator publishes after the frame it stamps. Links,
estimates and telemetry are matched by their ``step`` field, not by time. A control step
counts once the state after it is in the bag: the agents' reaction to a simulator's final frame
is not one (``unapplied_steps``; its estimates are ``C.after_last_step``).

Figures: ``trajectories.png`` (payload and robots, active links in red), ``communication.png``
(per agent: live links and messages sent per control step), ``estimates_<robot>.png`` (estimated
resultant ``N c`` against the true ``sum_j`` contact wrench at that step, and ``N c_reset``, the
estimate without consensus), ``error.png`` (payload error over time).

The task (rotation/transport: which error, tolerances) comes from ``--task``, else the
telemetry's ``task`` field, else the bag's ``etcc.task`` custom data (recorder parameter
``task``), else the telemetry's controller name, else the data (a payload that turns without
moving: rotation). ``dT``/``dt`` come from ``--dT``/``--dt``, else the telemetry's
``control_period``/``consensus_period``, else the task file, else the data (telemetry period;
estimate rounds). Bags recorded before those telemetry fields existed are read as well: the
reader uses the definitions stored in each bag. A bad bag (missing, empty,
unclosed, truncated, without the needed topics) gives one clear error line and exit status 1.
"""
from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections import defaultdict
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from etcc_agent import topics as T
from etcc_agent.core import metrics, observation
from etcc_agent.core.consensus import period_ratio, rounds_for
from etcc_agent.core.geometry import wrap_angle
from etcc_agent.msgconv import stamp_ns, yaw_of
from etcc_tools.bag import BagError, open_bag

PAYLOAD_POSE = T.mocap_pose(T.PAYLOAD)
_TELEMETRY = re.compile(r"^/([^/]+)/etcc/telemetry$")
_WRENCH = re.compile(r"^/([^/]+)/contact_wrench$")
_MOCAP_POSE = re.compile(r"^/mocap/([^/]+)/pose$")
_ESTIMATE = re.compile(r"^/etcc/pair/[^/]+/estimate$")
DEFAULT_TOL_DEG = 10.0
DEFAULT_RADIUS = 0.1
NS = 1e-9


class AnalysisError(Exception):
    """The bag cannot give the metrics (the message says which data is missing)."""


#: steps an episode's bag may miss at its end without being called truncated: the last telemetry
#: of a period can be lost while the processes stop (seen: 199 of 200 in a loaded CI run)
END_SLACK = 2

def natural_key(name: str):
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


# ------------------------------------------------------------------------------------------------
# loading
# ------------------------------------------------------------------------------------------------
@dataclass
class Telemetry:
    t: float                # time on the analysis' time base (see with_time_base)
    step: int
    scheme: str
    controller: str
    n_assumed: int
    neighbors: list
    gamma: list
    messages_sent: int
    messages_received: int
    c: np.ndarray
    c_reset: np.ndarray
    error: np.ndarray
    status: int
    task: str = ""          # fields added to AgentTelemetry later: empty/0 in older bags
    dT: float = 0.0
    dt: float = 0.0
    t_log: float = 0.0      # receive time (the bag's log time)
    t_hdr: float = 0.0      # header stamp (0: none)
    forged_dropped: int = 0     # link messages the agent refused as forged / as replays (issue 13)
    replays_dropped: int = 0


@dataclass
class Run:
    """Everything the analysis reads from a bag (times in ns).

    Arrays hold ``[t, ...]`` rows sorted by ``t``, on the time base ``time_base``: ``"receive"``
    (the bag's log times) right after ``load_run``; ``with_time_base`` switches to the header
    stamps. ``raw`` keeps both times: ``[t_log, t_hdr, ...]``.
    """
    path: Path
    topics: dict
    custom_data: dict
    payload: np.ndarray = None             # [M, 4]: t, x, y, yaw
    goal: np.ndarray = None                # [G, 4]: t, x, y, yaw
    poses: dict = field(default_factory=dict)       # body -> [M, 4]
    wrench: dict = field(default_factory=dict)      # robot -> [M, 4]: t, fx, fy, tz
    telemetry: dict = field(default_factory=dict)   # robot -> list[Telemetry] in time order
    estimates: list = field(default_factory=list)   # (t, sender, receiver, step, round)
    warnings: list = field(default_factory=list)
    raw: dict = field(default_factory=dict)
    time_base: str = "receive"


def _arr(rows, width) -> np.ndarray:
    """Rows as a float array sorted by time (column 0; the recorder drains topic by topic, so
    receive times of different topics interleave by a few milliseconds)."""
    a = np.array(rows, dtype=float).reshape(-1, width)
    return a[np.argsort(a[:, 0], kind="stable")]


def _stamp_ns(msg) -> int:
    try:
        return stamp_ns(msg.header.stamp)
    except AttributeError:
        return 0


def with_time_base(run: Run, base: str) -> Run:
    """A copy of ``run`` whose times are ``"receive"`` (log) times or ``"header"`` stamps (a
    message without a stamp keeps its receive time; the goal without one holds from the start)."""
    if base not in ("receive", "header"):
        raise ValueError(f"time base must be receive or header, got {base!r}")
    hdr = base == "header"

    def pick(t_log, t_hdr, goal=False):
        if not hdr:
            return t_log
        return t_hdr if t_hdr > 0 else (-math.inf if goal else t_log)

    def arr(raw, goal=False):
        t = np.array([pick(a, b, goal) for a, b in raw[:, :2]]) if len(raw) else np.zeros(0)
        return _arr(np.column_stack([t, raw[:, 2:]]) if len(raw) else [], raw.shape[1] - 1)

    out = Run(run.path, run.topics, run.custom_data, warnings=list(run.warnings), raw=run.raw,
              time_base=base)
    out.payload, out.goal = arr(run.raw["payload"]), arr(run.raw["goal"], goal=True)
    out.poses = {k: arr(v) for k, v in run.raw["poses"].items()}
    out.wrench = {k: arr(v) for k, v in run.raw["wrench"].items()}
    out.telemetry = {r: sorted((replace(x, t=pick(x.t_log, x.t_hdr)) for x in v), key=lambda x: x.t)
                     for r, v in run.raw["telemetry"].items()}
    out.estimates = sorted(((pick(a, b), *rest) for a, b, *rest in run.raw["estimates"]),
                           key=lambda x: x[0])
    return out


def choose_time_base(run: Run, requested: str = "auto") -> str:
    """``auto``: the header stamps when every payload pose and telemetry message has one (the
    publishers' clock: exact frame and step times, also in lockstep simulation where receive
    times lag by a step), else the receive times."""
    if requested != "auto":
        return requested
    stamped = len(run.raw["payload"]) and (run.raw["payload"][:, 1] > 0).all() and all(
        x.t_hdr > 0 for v in run.raw["telemetry"].values() for x in v)
    return "header" if stamped else "receive"


def load_run(path) -> Run:
    """Read the topics the analysis needs; AnalysisError/BagError when they are not there.
    The returned run is on the receive-time base (``with_time_base`` switches)."""
    with open_bag(path) as bag:
        if bag.message_count == 0:
            raise AnalysisError(f"bag {bag.path} has no messages (was anything publishing? "
                                "check the recorder's summary)")
        present = sorted(bag.topics)
        tel_topics = [t for t in present if _TELEMETRY.match(t)]
        missing = [t for t in (PAYLOAD_POSE, T.GOAL) if t not in bag.topics]
        if not tel_topics:
            missing.append("/<robot>/etcc/telemetry")
        empty = [t for t in (PAYLOAD_POSE, T.GOAL, *tel_topics)
                 if t in bag.topics and bag.topics[t][1] == 0]
        if missing or empty:
            parts = []
            if missing:
                parts.append("missing " + ", ".join(missing))
            if empty:
                parts.append("no messages on " + ", ".join(empty))
            raise AnalysisError(f"bag {bag.path} cannot give the metrics: {'; '.join(parts)}. "
                                f"It has: {', '.join(present) or 'no topics'}")
        want = [t for t in present if t in (PAYLOAD_POSE, T.GOAL) or _TELEMETRY.match(t)
                or _WRENCH.match(t) or _MOCAP_POSE.match(t) or _ESTIMATE.match(t)]
        run = Run(Path(bag.path), dict(bag.topics), dict(bag.custom_data))
        payload, goal, estimates = [], [], []
        poses, wrench, telemetry = defaultdict(list), defaultdict(list), defaultdict(list)
        bad = defaultdict(int)
        for topic, _typ, t, msg in bag.messages(want):
            try:
                th = _stamp_ns(msg)
                if topic == PAYLOAD_POSE:
                    p = msg.pose
                    payload.append((t, th, p.position.x, p.position.y, yaw_of(p.orientation)))
                elif topic == T.GOAL:
                    p = msg.pose
                    goal.append((t, th, p.position.x, p.position.y, yaw_of(p.orientation)))
                elif m := _TELEMETRY.match(topic):
                    robot = m.group(1)
                    nb, g = list(msg.neighbors), [bool(x) for x in msg.gamma]
                    if len(nb) != len(g):
                        bad[f"{topic}: neighbors and gamma differ in length"] += 1
                        g = [False] * len(nb)
                    telemetry[robot].append(Telemetry(
                        t=t, step=int(msg.step), scheme=str(msg.scheme),
                        controller=str(msg.controller), n_assumed=int(msg.n_assumed),
                        neighbors=nb, gamma=g, messages_sent=int(msg.messages_sent),
                        messages_received=int(msg.messages_received),
                        c=np.asarray(msg.c, float).reshape(3),
                        c_reset=np.asarray(msg.c_reset, float).reshape(3),
                        error=np.asarray(msg.error, float).reshape(3), status=int(msg.status),
                        task=str(getattr(msg, "task", "")),
                        dT=float(getattr(msg, "control_period", 0.0)),
                        dt=float(getattr(msg, "consensus_period", 0.0)),
                        t_log=t, t_hdr=th,
                        forged_dropped=int(getattr(msg, "forged_dropped", 0)),
                        replays_dropped=int(getattr(msg, "replays_dropped", 0))))
                elif m := _WRENCH.match(topic):
                    w = msg.wrench
                    wrench[m.group(1)].append((t, th, w.force.x, w.force.y, w.torque.z))
                elif m := _MOCAP_POSE.match(topic):
                    p = msg.pose
                    poses[m.group(1)].append((t, th, p.position.x, p.position.y,
                                              yaw_of(p.orientation)))
                elif _ESTIMATE.match(topic):
                    estimates.append((t, th, str(msg.sender), str(msg.receiver), int(msg.step),
                                      int(msg.round)))
            except (AttributeError, ValueError, TypeError) as e:
                bad[f"{topic}: {e}"] += 1
    run.raw = {"payload": _arr(payload, 5), "goal": _arr(goal, 5),
               "poses": {k: _arr(v, 5) for k, v in poses.items()},
               "wrench": {k: _arr(v, 5) for k, v in wrench.items()},
               "telemetry": dict(telemetry), "estimates": estimates}
    for what, n in bad.items():
        run.warnings.append(f"skipped {n} malformed message(s): {what}")
    return with_time_base(run, "receive")


# ------------------------------------------------------------------------------------------------
# task
# ------------------------------------------------------------------------------------------------
@dataclass
class TaskInfo:
    name: str
    source: str
    track_yaw: bool
    dT: float | None = None
    dt: float | None = None
    yaw_tol: float = math.radians(DEFAULT_TOL_DEG)
    position_tol: float | None = DEFAULT_RADIUS
    vertices: np.ndarray | None = None
    spec: object = None
    steps: int | None = None        # control steps of a complete episode (task file)


def _load_task_file(name: str):
    try:
        from etcc_agent.core.task import load_task, task_path
    except ImportError as e:  # pragma: no cover - the task module belongs to the core
        return None, f"etcc_agent.core.task not importable: {e}"
    try:
        return load_task(task_path(name)), None
    except Exception as e:
        return None, str(e)


def _infer_task(run: Run) -> tuple[str, str]:
    """(task, why) from the data alone: a payload that turns without moving is rotation."""
    xy = run.payload[:, 1:3]
    moved = float(np.linalg.norm(xy - xy[0], axis=1).max()) if len(xy) else 0.0
    turned = float(np.abs(wrap_angle(run.payload[:, 3] - run.payload[0, 3])).max()) \
        if len(xy) else 0.0
    errs = np.array([x.error for tel in run.telemetry.values() for x in tel]).reshape(-1, 3)
    if len(errs) and np.abs(errs[:, :2]).max() > 1e-9 and np.abs(errs[:, 2]).max() < 1e-9:
        name = "transport"   # agents report e_yaw = 0 where the task does not track yaw
    else:
        name = "rotation" if moved < 0.05 and turned > math.radians(2) else "transport"
    return name, f"payload moved {moved:.3f} m, turned {math.degrees(turned):.1f} deg"


def resolve_task(run: Run, task_arg: str | None, warnings: list) -> TaskInfo:
    controllers = {x.controller for tel in run.telemetry.values() for x in tel}
    tel_tasks = sorted({x.task for tel in run.telemetry.values() for x in tel if x.task})
    if len(tel_tasks) > 1 and not task_arg:
        raise AnalysisError(f"the agents report different tasks {tel_tasks}; give --task")
    bag_says = (tel_tasks[0], "the agents' telemetry") if len(tel_tasks) == 1 else (
        (run.custom_data["etcc.task"], "the bag's custom data etcc.task")
        if run.custom_data.get("etcc.task") else (None, None))
    if task_arg:
        name, source = task_arg, "--task"
    elif tel_tasks:
        name, source = tel_tasks[0], "telemetry task"
        bag_task = run.custom_data.get("etcc.task")
        if bag_task and bag_task != name:
            warnings.append(f"the recorder was told task {bag_task!r}, the agents report "
                            f"{name!r}: using the agents'")
    elif run.custom_data.get("etcc.task"):
        name, source = run.custom_data["etcc.task"], "bag custom_data etcc.task"
    elif hits := sorted({n for n in ("rotation", "transport") for c in controllers if n in c}):
        if len(hits) > 1:
            raise AnalysisError(f"the telemetry's controllers {sorted(controllers)} name both "
                                "tasks; give --task")
        name, source = hits[0], f"telemetry controller {sorted(controllers)}"
    else:
        name, why = _infer_task(run)
        source = f"inferred from the data ({why})"
        warnings.append(f"task not named in the bag: {source} -> {name}; give --task to be sure")
    spec, err = _load_task_file(name)
    if task_arg and bag_says[0]:
        given = spec.name if spec is not None else name
        if given != bag_says[0]:
            msg = (f"--task {task_arg} does not match the bag: {bag_says[1]} name task "
                   f"{bag_says[0]!r}")
            if Path(task_arg).suffix in (".yaml", ".yml"):   # a deliberate file: said, not refused
                warnings.append(msg + f"; analysed with {task_arg} as asked")
            else:
                raise AnalysisError(msg + f" (leave --task out, or give --task {bag_says[0]})")
    elif task_arg and len(run.payload) > 1:
        guess, why = _infer_task(run)
        if guess and guess != (spec.name if spec is not None else name):
            warnings.append(f"--task {task_arg}: the bag names no task and its data look like "
                            f"{guess} ({why})")
    if spec is None:
        if name not in ("rotation", "transport"):
            raise AnalysisError(f"task {name!r}: {err}")
        warnings.append(f"task file for {name!r} not loaded ({err}); using the paper's defaults")
        return TaskInfo(name, source, track_yaw=(name == "rotation"),
                        position_tol=None if name == "rotation" else DEFAULT_RADIUS)
    succ = spec.success
    verts = np.asarray(getattr(spec.payload, "vertices", None) or [], float).reshape(-1, 2)
    return TaskInfo(spec.name, source, track_yaw=bool(spec.goal.track_yaw),
                    dT=spec.control.dT, dt=spec.control.dt,
                    yaw_tol=(succ.yaw_tol if succ.yaw_tol is not None
                             else math.radians(DEFAULT_TOL_DEG)),
                    position_tol=succ.position_tol, vertices=verts if len(verts) else None,
                    spec=spec, steps=int(spec.control.steps))


# ------------------------------------------------------------------------------------------------
# analysis
# ------------------------------------------------------------------------------------------------
def _hold(series: np.ndarray, t) -> np.ndarray:
    """Zero-order hold: the last row with time <= t (the first row before the series starts)."""
    idx = np.searchsorted(series[:, 0], np.asarray(t, float), side="right") - 1
    return series[np.clip(idx, 0, len(series) - 1)]


def _episode_cut(run: Run, warnings: list) -> float:
    """Time after which the last episode's data lies (-inf for a single episode). A new episode
    starts where the telemetry steps restart, or where the goal changes once the agents run
    (the simulator keeps counting steps across episodes and publishes a new goal for each)."""
    cut, episodes = -math.inf, 1
    for robot, tel in run.telemetry.items():
        steps = np.array([x.step for x in tel])
        restarts = np.flatnonzero(steps[1:] < steps[:-1]) + 1
        if len(restarts):
            episodes = max(episodes, len(restarts) + 1)
            cut = max(cut, tel[restarts[-1] - 1].t)
    g = run.goal
    t_first = min(x.t for tel in run.telemetry.values() for x in tel)
    if len(g) > 1:
        changed = np.flatnonzero(np.abs(np.diff(g[:, 1:], axis=0)).max(1) > 1e-9) + 1
        changed = changed[g[changed, 0] > t_first]
        if len(changed):
            episodes = max(episodes, len(changed) + 1)
            cut = max(cut, g[changed[-1], 0] - 1)   # data from the new goal's time on
    if episodes > 1:
        warnings.append(f"the bag holds {episodes} episodes (telemetry steps restart or the goal "
                        "changes); only the last is analysed")
    return cut


def _finite(x):
    if x is None:
        return None
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass
class _Steps:
    """The last episode's telemetry, per robot and control step (what analyze's parts share)."""
    robots: list            # natural order
    idx: dict               # robot -> agent index
    per: dict               # robot -> step -> Telemetry (last wins)
    steps: list             # control steps with telemetry from any robot, sorted
    t_step: np.ndarray      # [K] earliest telemetry time of each step [ns]
    schemes: list
    kidx: dict = field(default_factory=dict)    # step -> row (set by _drop_unapplied)

    @property
    def scheme(self) -> str | None:
        return self.schemes[0] if len(self.schemes) == 1 else None


def _require_streams(run: Run) -> None:
    for what, rows in (("payload pose", run.payload), ("goal", run.goal)):
        if not len(rows) or not np.isfinite(rows[:, 1:]).all(axis=1).any():
            raise AnalysisError(f"bag {run.path}: no readable {what} message")
    if not any(run.telemetry.values()):
        raise AnalysisError(f"bag {run.path}: no readable telemetry message")


def _telemetry_steps(run: Run, cut: float, warnings: list) -> _Steps:
    """Telemetry after ``cut`` by robot and step; the step times and the scheme(s) reported."""
    tel = {r: [x for x in v if x.t > cut] for r, v in run.telemetry.items()}
    tel = {r: v for r, v in tel.items() if v}
    robots = sorted(tel, key=natural_key)
    if not robots:
        raise AnalysisError("no telemetry in the last episode")
    per = {r: {} for r in robots}
    for r in robots:
        for x in tel[r]:
            per[r][x.step] = x
    steps = sorted({s for r in robots for s in per[r]})
    t_step = np.array([min(per[r][s].t for r in robots if s in per[r]) for s in steps], float)
    schemes = sorted({x.scheme for r in robots for x in per[r].values()})
    if len(schemes) > 1:
        warnings.append(f"agents report different schemes {schemes}")
    return _Steps(robots, {r: i for i, r in enumerate(robots)}, per, steps, t_step, schemes)


def _periods(run: Run, info: TaskInfo, st: _Steps, cut: float, dT, dt, warnings: list):
    """(dT, its source, dt, its source, dT/dt or None): the options first, then the telemetry, the
    task file, and what the data shows (the median step period, the rounds of the estimates)."""
    tel = [x for r in st.robots for x in st.per[r].values()]
    tel_dT = sorted({x.dT for x in tel if x.dT > 0})
    tel_dt = sorted({x.dt for x in tel if x.dt > 0})
    for what, vals in (("control periods", tel_dT), ("consensus periods", tel_dt)):
        if len(vals) > 1:
            warnings.append(f"agents report different {what} {vals}; using {vals[0]:g}")
    if dT is not None:
        dT_src = "--dT"
    elif tel_dT:
        dT, dT_src = tel_dT[0], "telemetry"
    elif info.dT is not None:
        dT, dT_src = info.dT, "task file"
    elif len(st.steps) > 1:
        dT, dT_src = round(float(np.median(np.diff(st.t_step))) * NS, 3), "median telemetry period"
    if dT is None or not dT > 0:
        raise AnalysisError("the control period dT is unknown (one step only, no task file): "
                            "give --dT")
    if dt is not None:
        dt_src = "--dt"
    elif tel_dt:
        dt, dt_src = tel_dt[0], "telemetry"
    elif info.dt is not None:
        dt, dt_src = info.dt, "task file"
    else:
        rounds_seen = [x[4] for x in run.estimates if x[0] > cut]
        if rounds_seen and st.scheme in ("ours", "full", "random"):
            dt, dt_src = dT / (max(rounds_seen) + 1), "estimate rounds in the bag"
        else:
            dt_src = "unknown"
    ratio = None
    if dt is not None:
        try:
            ratio = period_ratio(dT, dt)
        except ValueError as e:
            raise AnalysisError(str(e)) from None
    return dT, dT_src, dt, dt_src, ratio


def _drop_unapplied(run: Run, st: _Steps, cut: float, dT: float, warnings: list):
    """Keep the steps whose result exists (a payload pose after them); returns (payload rows of
    the episode, steps dropped, every step with telemetry). Sets ``st.kidx``."""
    if cut > -math.inf:
        pl = run.payload[run.payload[:, 0] > cut]
        if not len(pl):
            raise AnalysisError("no payload pose in the last episode")
    else:
        pl = run.payload
    # a step counts once the state after it exists: the agents' reaction to the final frame
    # (telemetry without a later payload pose) was never applied
    applied = st.t_step + dT / NS <= pl[-1, 0] + 0.5 * dT / NS
    unapplied = int(np.cumprod(~applied[::-1]).sum())
    if unapplied == len(st.steps):
        warnings.append("no payload pose after any control step; the last pose is used")
        unapplied = 0
    all_steps = set(st.steps)
    if unapplied:
        st.steps, st.t_step = st.steps[:-unapplied], st.t_step[:-unapplied]
        st.per = {r: {s: x for s, x in v.items() if s <= st.steps[-1]} for r, v in st.per.items()}
    st.kidx = {s: k for k, s in enumerate(st.steps)}
    gaps = [s for s in range(st.steps[0], st.steps[-1] + 1) if s not in st.kidx]
    if gaps:
        warnings.append(f"no telemetry from any robot for {len(gaps)} step(s) between "
                        f"{st.steps[0]} and {st.steps[-1]}")
    return pl, unapplied, all_steps


def _live_links(st: _Steps, warnings: list) -> np.ndarray:
    """``G[k, i, j]``: agent i reported a live link to j at step k (``[K, N, N]``)."""
    K, N, idx = len(st.steps), len(st.robots), st.idx
    G = np.zeros((K, N, N), bool)
    unknown = set()
    for r in st.robots:
        i = idx[r]
        for s, x in st.per[r].items():
            for nb, g in zip(x.neighbors, x.gamma):
                if nb in idx and nb != r:
                    G[st.kidx[s], i, idx[nb]] |= g
                elif g:
                    unknown.add(nb)
    if unknown:
        warnings.append(f"live links to robots without telemetry ignored: {sorted(unknown)}")
    asym = int((G != np.swapaxes(G, 1, 2)).sum())
    if asym:
        warnings.append(f"{asym} directed live link(s) are not matched by the other end "
                        "(counted as reported)")
    missing_steps = {r: K - len(st.per[r]) for r in st.robots if len(st.per[r]) < K}
    if missing_steps:
        warnings.append(f"steps without telemetry per robot: {missing_steps}")
    return G


def _payload_error(run: Run, info: TaskInfo, st: _Steps, pl: np.ndarray, cut: float, dT: float,
                   tol_deg, episode_steps, warnings: list) -> dict:
    """The error e after each step, E, success (None when the bag is truncated) and P."""
    goals, K = run.goal, len(st.steps)
    t_end = st.t_step[-1] + dT / NS
    t_samples = st.t_step + dT / NS                   # the state after each control step
    pay = _hold(pl, t_samples)
    if (pl[:, 0] <= t_end).sum() == 0:
        warnings.append("no payload pose before the end of the episode; the first one is used")
    gl = _hold(goals, t_samples)
    in_episode = goals[(goals[:, 0] > cut) & (goals[:, 0] <= t_end)]
    if len(in_episode) > 1 and np.ptp(in_episode[:, 1:], axis=0).max() > 1e-9:
        warnings.append("the goal changed during the episode; each sample uses the goal in effect")
    # observation.error, with the task's yaw symmetry (rotation: the goal is an axis, 0 = pi)
    sym = info.spec.goal.yaw_symmetry if info.spec is not None else (2 if info.track_yaw else 1)
    e = observation.error(pay[:, 1:3], pay[:, 3], gl[:, 1:3], gl[:, 3], sym)
    e_T = e[-1]
    comps = "yaw" if info.track_yaw else "position"
    E = float(metrics.final_error(e_T, comps))
    tol = math.radians(tol_deg) if tol_deg is not None else info.yaw_tol
    pos_ok = (None if info.position_tol is None
              else bool(metrics.success(e_T[:2], info.position_tol)))
    yaw_ok = bool(abs(e_T[2]) <= tol) if info.track_yaw else None
    success = all(v for v in (pos_ok, yaw_ok) if v is not None)
    success_at_last = bool(success)
    if episode_steps is None:
        episode_steps = info.steps
    truncated = None
    if episode_steps is None:
        warnings.append("the episode length is unknown (no task file): whether the bag holds the "
                        "whole episode is not checked (give --steps)")
    elif episode_steps - END_SLACK <= K < episode_steps:
        warnings.append(f"the bag holds {K} of {episode_steps} steps (the last "
                        f"{episode_steps - K} lost as the graph shut down?): E and success are "
                        f"taken at step {K}")
    elif K < episode_steps:
        truncated = {"steps": K, "of": int(episode_steps)}
        success = None
        warnings.append(f"truncated at step {K} of {episode_steps}: the bag ends before the "
                        f"episode did, so E is the error at step {K}, not at T, P counts up to "
                        f"step {K}, and success is undetermined (the criterion at step {K}: "
                        f"{'met' if success_at_last else 'not met'})")
    P = metrics.transport_time(e[:, 2], dT, math.degrees(tol)) if info.track_yaw else None
    P_pos = None
    if info.position_tol is not None:
        # the same rule as metrics.transport_time, on the position error and the success radius
        inside = np.linalg.norm(e[:, :2], axis=1) <= info.position_tol
        tail = int(np.cumprod(inside[::-1]).sum())
        P_pos = dT + (K - tail) * dT if tail else math.nan
    return dict(t_end=t_end, t_samples=t_samples, gl=gl, e=e, e_T=e_T, comps=comps, E=E, tol=tol,
                success=success, success_at_last=success_at_last, episode_steps=episode_steps,
                truncated=truncated, P=P, P_pos=P_pos)


def _communication(run: Run, st: _Steps, G: np.ndarray, cut: float, all_steps: set, dT: float,
                   dt, ratio, warnings: list):
    """(estimates in the bag per step and sender ``[K, N]``, the metrics' "C" block): C counted
    from the bag, forged or replayed copies and lost estimates told apart, against Eq. (com)."""
    K, N, idx, kidx, per = len(st.steps), len(st.robots), st.idx, st.kidx, st.per
    step_set = set(st.steps)
    est = [x for x in run.estimates if x[0] > cut and x[3] in step_set]
    after_end = sum(1 for x in run.estimates if x[0] > cut and x[3] in all_steps - step_set)
    outside = sum(1 for x in run.estimates if x[0] > cut and x[3] not in all_steps)
    if outside:
        warnings.append(f"{outside} estimate(s) carry steps outside the telemetry's "
                        f"{st.steps[0]}..{st.steps[-1]} and are not counted")
    sent_bag = np.zeros((K, N), int)
    for (_t, snd, _rcv, s, _rd) in est:
        if snd in idx:
            sent_bag[kidx[s], idx[snd]] += 1
    # forged vs lost (issue 13): per (sender, step), only as many distinct (receiver, round)
    # estimates as the named sender's own telemetry says it sent are genuine; the rest in the bag
    # were not sent by that agent (a foreign node using its name, a replayed copy). Estimates the
    # telemetry counts but the bag lacks are lost.
    distinct = defaultdict(set)
    for (_t, snd, rcv, s, rd) in est:
        distinct[(snd, s)].add((rcv, rd))
    tel = [x for r in st.robots for x in per[r].values()]
    tel_by = {(r, s): x.messages_sent for r in st.robots for s, x in per[r].items()}
    C_msgs = int(sum(min(len(v), tel_by.get(k, 0)) for k, v in distinct.items()))
    forged_in_bag = len(est) - C_msgs
    lost = int(sum(tel_by.values())) - C_msgs
    forged_dropped = int(sum(x.forged_dropped for x in tel))
    replays_dropped = int(sum(x.replays_dropped for x in tel))
    if forged_in_bag:
        warnings.append(f"{forged_in_bag} estimate(s) in the bag were not sent by the agent they "
                        f"name (forged or replayed copies; the agents refused {forged_dropped} "
                        f"forged and {replays_dropped} replayed link messages): not counted in C")
    C_paper = float(metrics.comm_cost(G, dT, dt)) if ratio is not None else None
    rounds = None
    if ratio is not None and st.scheme:
        try:
            rounds = rounds_for(st.scheme, dT, dt)
        except ValueError as e:   # a scheme this version does not know
            warnings.append(f"expected message count not evaluated: {e}")
    C_exp = int(metrics.messages(G, rounds)) if rounds is not None else None
    agree = None if C_paper is None else bool(C_msgs == int(round(C_paper)))
    agree_exp = None if C_exp is None else bool(C_msgs == C_exp)
    note = _messages_note(st.scheme, C_msgs, C_paper, C_exp, rounds, ratio, agree, agree_exp,
                          lost, forged_in_bag)
    C = {"messages": C_msgs, "paper": _finite(C_paper), "expected": C_exp,
         "rounds_per_step": rounds, "dT_over_dt": ratio,
         "telemetry_messages_sent": int(sum(x.messages_sent for x in tel)), "agree": agree,
         "agree_expected": agree_exp, "after_last_step": after_end, "note": note,
         "forged_in_bag": forged_in_bag, "lost": lost,
         "forged_dropped": forged_dropped, "replays_dropped": replays_dropped}
    return sent_bag, C


def _messages_note(scheme, C_msgs, C_paper, C_exp, rounds, ratio, agree, agree_exp, lost,
                   forged_in_bag) -> str:
    """One sentence: does the count of estimates in the bag match Eq. (com), and if not, why."""
    if C_paper is None:
        return "dt unknown (give --dt or --task): Eq. (com) not evaluated"
    if agree:
        return "the estimates in the bag match Eq. (com)"
    if scheme in ("etc", "nocom") and agree_exp:
        return (f"scheme {scheme} runs {rounds} round(s) per period, Eq. (com) counts dT/dt = "
                f"{ratio}: the bag matches the rounds actually run")
    return (f"{C_msgs} estimates in the bag vs {C_paper:g} by Eq. (com)"
            + (f" and {C_exp} expected from the rounds run" if C_exp is not None else "")
            + (f": {lost} estimate(s) the senders' telemetry counts are not in the bag (lost)"
               if lost > 0 else ": telemetry and estimates disagree")
            + (f"; {forged_in_bag} forged or replayed estimate(s) in the bag not counted"
               if forged_in_bag else ""))


def _resultants(run: Run, st: _Steps, warnings: list):
    """Per step and agent ``[K, N, ...]``: the telemetry time, the estimate N c, the estimate
    without consensus N c_reset and the true resultant (the sum of the contact wrenches held at
    that time; NaN without them); and the robots whose wrench is in the bag."""
    K, N = len(st.steps), len(st.robots)
    have_w = [r for r in st.robots if r in run.wrench and len(run.wrench[r])]
    if have_w and len(have_w) < N:
        warnings.append(f"contact wrench missing for {sorted(set(st.robots) - set(have_w))}: "
                        "the true resultant sums the others")
    if not have_w:
        warnings.append("no /<robot>/contact_wrench in the bag: no true resultant to compare")
    t_agent = np.full((K, N), np.nan)
    est_res = np.full((K, N, 3), np.nan)
    nocons = np.full((K, N, 3), np.nan)
    for r in st.robots:
        for s, x in st.per[r].items():
            k, i = st.kidx[s], st.idx[r]
            t_agent[k, i] = x.t
            est_res[k, i] = x.c * x.n_assumed
            nocons[k, i] = x.c_reset * x.n_assumed
    true_res = np.full((K, N, 3), np.nan)
    if have_w:
        for i in range(N):
            ok = np.isfinite(t_agent[:, i])
            tot = np.zeros((ok.sum(), 3))
            for r in have_w:
                w = run.wrench[r]
                vals = _hold(w, t_agent[ok, i])[:, 1:]
                vals[t_agent[ok, i] < w[0, 0]] = 0.0   # no wrench yet: no contact reported
                tot += vals
            true_res[ok, i] = tot
    return t_agent, est_res, nocons, true_res, have_w


def _rmse(a, b):
    d = (a - b)[np.isfinite(a - b).all(-1)]
    return [float(v) for v in np.sqrt((d ** 2).mean(0))] if len(d) else None


def _per_agent(st: _Steps, G, b, sent_bag, est_res, nocons, true_res, have_w) -> dict:
    out = {}
    for r in st.robots:
        i, tel = st.idx[r], st.per[r].values()
        out[r] = {
            "steps": len(st.per[r]), "steps_communicating": int(b[:, i].sum()),
            "live_links": int(G[:, i].sum()),
            "estimates_sent_bag": int(sent_bag[:, i].sum()),
            "messages_sent_telemetry": int(sum(x.messages_sent for x in tel)),
            "messages_received_telemetry": int(sum(x.messages_received for x in tel)),
            "estimate_rmse": _rmse(est_res[:, i], true_res[:, i]) if have_w else None,
            "no_consensus_rmse": _rmse(nocons[:, i], true_res[:, i]) if have_w else None,
        }
    return out


def analyze(run: Run, task: str | None = None, dT: float | None = None, dt: float | None = None,
            tol_deg: float | None = None, time_base: str = "auto",
            steps: int | None = None) -> tuple[dict, dict]:
    """(metrics dict for metrics.json, arrays for the figures). ``time_base``: ``auto``,
    ``header`` or ``receive`` (see ``choose_time_base``). ``steps``: control steps of a complete
    episode (default: the task file's ``control.steps``); a bag with fewer is *truncated*: its
    ``success`` is None (undetermined), ``success_at_last_step`` says what the criterion gave.

    The parts, in order (each appends its warnings): ``_telemetry_steps``, ``_periods``,
    ``_drop_unapplied``, ``_live_links``, ``_payload_error``, ``_communication``,
    ``_resultants``, ``_per_agent``."""
    run = with_time_base(run, choose_time_base(run, time_base))
    warnings = list(run.warnings)
    _require_streams(run)
    info = resolve_task(run, task, warnings)
    cut = _episode_cut(run, warnings)
    st = _telemetry_steps(run, cut, warnings)
    dT, dT_src, dt, dt_src, ratio = _periods(run, info, st, cut, dT, dt, warnings)
    pl, unapplied, all_steps = _drop_unapplied(run, st, cut, dT, warnings)
    G = _live_links(st, warnings)
    err = _payload_error(run, info, st, pl, cut, dT, tol_deg, steps, warnings)
    sent_bag, C = _communication(run, st, G, cut, all_steps, dT, dt, ratio, warnings)
    b = G.any(-1) | G.any(-2)                      # [K, N] agent communicates at step k
    t_agent, est_res, nocons, true_res, have_w = _resultants(run, st, warnings)

    robots, e_T, E, tol = st.robots, err["e_T"], err["E"], err["tol"]
    comps, track_yaw, t0, t_end = err["comps"], info.track_yaw, st.t_step[0], err["t_end"]
    result = {
        "bag": str(run.path),
        "task": info.name, "task_source": info.source,
        "criterion": comps,
        "scheme": st.scheme or ",".join(st.schemes),
        "robots": robots, "n_agents": len(robots),
        "steps": len(st.steps), "first_step": st.steps[0], "last_step": st.steps[-1],
        "unapplied_steps": unapplied,
        "dT": dT, "dT_source": dT_src, "dt": dt, "dt_source": dt_src,
        "time_base": run.time_base,
        "duration_s": _finite((t_end - t0) * NS),
        "E": _finite(E),
        "final_error": {"x": _finite(e_T[0]), "y": _finite(e_T[1]), "yaw": _finite(e_T[2]),
                        "position": _finite(np.hypot(e_T[0], e_T[1]))},
        "success": None if err["success"] is None else bool(err["success"]),
        "success_at_last_step": err["success_at_last"],
        "episode_steps": None if err["episode_steps"] is None else int(err["episode_steps"]),
        "truncated": err["truncated"],
        "E_unit": "rad" if comps == "yaw" else "m",
        "E_deg": _finite(math.degrees(E)) if comps == "yaw" else None,
        "success_criterion": {"position_tol": info.position_tol,
                              "yaw_tol_deg": math.degrees(tol) if track_yaw else None},
        "P": _finite(err["P"]), "P_tol_deg": math.degrees(tol) if track_yaw else None,
        "P_position": _finite(err["P_pos"]),
        "C": C,
        "R_c": _finite(float(metrics.connectivity_ratio(G))),
        "per_agent": _per_agent(st, G, b, sent_bag, est_res, nocons, true_res, have_w),
        "topics": {k: {"type": t, "count": n} for k, (t, n) in sorted(run.topics.items())},
        "warnings": warnings,
    }
    series = dict(info=info, robots=robots, G=G, b=b, t_step=(st.t_step - t0) * NS,
                  t_agent=(t_agent - t0) * NS, e=err["e"], t_e=(err["t_samples"] - t0) * NS,
                  sent=sent_bag, est=est_res, nocons=nocons, true=true_res,
                  payload=pl, goal=err["gl"][-1], t0=t0, t_end=t_end, P=err["P"], tol=tol,
                  poses={r: run.poses[r] for r in robots if r in run.poses}, t_abs=st.t_step)
    return result, series


# ------------------------------------------------------------------------------------------------
# report
# ------------------------------------------------------------------------------------------------
def _fmt(x, unit="", digits=4):
    if x is None:
        return "n/a"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return f"{x}{unit}"
    return f"{x:.{digits}g}{unit}"


def e_text(m: dict, digits: int = 4) -> str:
    """E with its unit: degrees for a yaw error (rotation), metres for a position error."""
    if m["E"] is None:
        return "n/a"
    if m["criterion"] == "yaw":
        return f"{math.degrees(m['E']):.{digits}g} deg"
    return f"{m['E']:.{digits}g} m"


def success_text(m: dict) -> str:
    """yes / no, or undetermined for a truncated bag (with what the last step gave)."""
    t = m.get("truncated")
    if t:
        last = "met" if m.get("success_at_last_step") else "not met"
        return (f"undetermined: truncated at step {t['steps']} of {t['of']} (the criterion at "
                f"step {t['steps']}: {last})")
    return _fmt(m["success"])


def markdown(m: dict) -> str:
    c = m["C"]
    lines = [
        f"# Run analysis: {Path(m['bag']).name}", "",
        f"Task **{m['task']}** ({m['task_source']}), scheme **{m['scheme']}**, "
        f"{m['n_agents']} agents ({', '.join(m['robots'])}), {m['steps']} control steps "
        f"(dT = {m['dT']:g} s [{m['dT_source']}], dt = {_fmt(m['dt'])} s [{m['dt_source']}]; "
        f"times from the {'header stamps' if m['time_base'] == 'header' else 'receive times'}).",
        "",
        "| metric | value | definition |", "|---|---|---|",
        f"| E | {e_text(m)} | final {m['criterion']} error of the payload"
        + (f" at its last recorded step {m['truncated']['steps']}, not at T" if m.get("truncated")
           else "") + " |",
        f"| success | {success_text(m)} | position <= "
        f"{_fmt(m['success_criterion']['position_tol'])} m"
        f", yaw <= {_fmt(m['success_criterion']['yaw_tol_deg'])} deg |",
        f"| P | {_fmt(m['P'], ' s')} | time until the yaw error stays within "
        f"{_fmt(m['P_tol_deg'])} deg |",
        f"| P_position | {_fmt(m['P_position'], ' s')} | time until the position error stays "
        "within the success radius |",
        f"| C (estimates in the bag) | {c['messages']} | Estimate messages sent over live links |",
        f"| lost / forged in the bag | {c.get('lost', 0)} / {c.get('forged_in_bag', 0)} | "
        "sent but not in the bag / in the bag but not sent by the agent named (agents refused "
        f"{c.get('forged_dropped', 0)} forged, {c.get('replays_dropped', 0)} replayed) |",
        f"| C (Eq. com) | {_fmt(c['paper'])} | sum_k sum_ij gamma_ij(k) dT/dt from telemetry |",
        f"| C (expected) | {_fmt(c['expected'])} | live links x {_fmt(c['rounds_per_step'])} "
        "round(s) per step |",
        f"| agree | {_fmt(c['agree'])} | {c['note']} |",
        f"| R_c | {_fmt(m['R_c'])} | connectivity ratio (appendix) |", "",
        "| agent | steps | communicating | live links | estimates sent (bag) | sent (telemetry) "
        "| RMSE N c vs true [Fx, Fy, T] | RMSE without consensus |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r, a in m["per_agent"].items():
        def v3(x):
            return "n/a" if x is None else "[" + ", ".join(f"{y:.3g}" for y in x) + "]"
        lines.append(f"| {r} | {a['steps']} | {a['steps_communicating']} | {a['live_links']} | "
                     f"{a['estimates_sent_bag']} | {a['messages_sent_telemetry']} | "
                     f"{v3(a['estimate_rmse'])} | {v3(a['no_consensus_rmse'])} |")
    fe = m["final_error"]
    lines += ["", "Final error: " + ", ".join(
        [f"{k} = {_fmt(fe[k], ' m')}" for k in ("x", "y", "position")]
        + [f"yaw = {_fmt(None if fe['yaw'] is None else math.degrees(fe['yaw']), ' deg')}"]), ""]
    if m["warnings"]:
        lines += ["## Warnings", ""] + [f"- {w}" for w in m["warnings"]] + [""]
    lines += ["## Topics", "", "| topic | type | messages |", "|---|---|---|"]
    lines += [f"| {k} | {v['type']} | {v['count']} |" for k, v in m["topics"].items()]
    return "\n".join(lines) + "\n"


def _shade(ax, t, mask, **kw) -> None:
    """Shade the periods of the steps where ``mask`` holds (each step covers +-half a period)."""
    t, mask = np.asarray(t, float), np.asarray(mask, bool)
    ok = np.isfinite(t)
    t, mask = t[ok], mask[ok]
    if not mask.any():
        return
    half = 0.5 * (float(np.median(np.diff(t))) if len(t) > 1 else 0.1)
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    for a, b in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[a] - half, t[b - 1] + half, lw=0, **kw)
        kw.pop("label", None)


#: figures are read at the width of a paper column or a README: large fonts, 150 dpi
FIG_DPI = 150


def _ordinal(n: int) -> str:
    return f"{n}{'th' if 10 <= n % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th')}"


def _pose_outline(vertices, row) -> np.ndarray:
    """The payload polygon at pose ``row = [t, x, y, yaw]`` (world frame)."""
    R = np.array([[math.cos(row[3]), -math.sin(row[3])], [math.sin(row[3]), math.cos(row[3])]])
    return vertices @ R.T + row[1:3]


def _draw_payload_and_goal(ax, s: dict) -> None:
    """The payload's centroid path (start circle, end triangle, labelled), its outline at start
    and end, the goal star (and the goal pose's outline for a task that tracks yaw, the success
    radius for one with a position tolerance)."""
    from matplotlib.patches import Circle, Polygon

    pl = s["payload"]
    win = pl[pl[:, 0] <= s["t_end"]]
    win = win if len(win) else pl
    ax.plot(win[:, 1], win[:, 2], "k-", lw=2.2, label="payload centroid path")
    ax.plot(win[0, 1], win[0, 2], "ko", ms=8, mfc="white", mew=2, zorder=6)
    ax.plot(win[-1, 1], win[-1, 2], "k^", ms=9, zorder=6)
    ax.annotate("start", win[0, 1:3], textcoords="offset points", xytext=(8, -14), fontsize=10)
    ax.annotate("end", win[-1, 1:3], textcoords="offset points", xytext=(8, 6), fontsize=10)
    info = s["info"]
    if info.vertices is not None:
        for row, style in ((win[0], dict(ls="--", ec="0.45", label="payload at start")),
                           (win[-1], dict(ls="-", ec="0.1", label="payload at end"))):
            ax.add_patch(Polygon(_pose_outline(info.vertices, row), closed=True, fill=False,
                                 lw=1.4, **style))
        if info.track_yaw:
            ax.add_patch(Polygon(_pose_outline(info.vertices, s["goal"]), closed=True, fill=False,
                                 lw=1.6, ls=":", ec="tab:green", label="goal pose"))
    ax.plot(s["goal"][1], s["goal"][2], "*", color="tab:green", ms=18, mec="k", mew=0.6,
            label="goal", zorder=7)
    if info.position_tol:
        ax.add_patch(Circle(s["goal"][1:3], info.position_tol, fill=False, ec="tab:green",
                            ls="--", lw=1, label=f"success radius {info.position_tol:g} m"))


def _draw_links(ax, s: dict) -> None:
    """Active links as red segments between the robots' poses, on at most ~60 steps."""
    from matplotlib.collections import LineCollection

    robots, G, poses = s["robots"], s["G"], s["poses"]
    segs = []
    every = max(1, math.ceil(len(s["t_abs"]) / 60))   # at most ~60 steps drawn
    for k in range(0, len(s["t_abs"]), every):
        for i in range(len(robots)):
            for j in range(i + 1, len(robots)):
                if (G[k, i, j] or G[k, j, i]) and robots[i] in poses and robots[j] in poses:
                    pi = _hold(poses[robots[i]], s["t_abs"][k])[1:3]
                    pj = _hold(poses[robots[j]], s["t_abs"][k])[1:3]
                    segs.append([pi, pj])
    if segs:
        ax.add_collection(LineCollection(
            segs, colors="red", alpha=0.3, lw=1,
            label="active link" + (f" (every {_ordinal(every)} step)" if every > 1 else "")))


def _draw_robots(ax, s: dict, colors) -> bool:
    """Each robot's path in the episode (start circle, end triangle); False when none is known."""
    drawn = False
    for i, r in enumerate(s["robots"]):
        if r in s["poses"]:
            p = s["poses"][r]
            p = p[(p[:, 0] >= s["t0"] - 1) & (p[:, 0] <= s["t_end"])] if len(p) else p
            if len(p):
                drawn = True
                ax.plot(p[:, 1], p[:, 2], "-", color=colors(i % 10), lw=1.3, label=r)
                ax.plot(p[0, 1], p[0, 2], "o", color=colors(i % 10), ms=7, mfc="white", mew=1.8)
                ax.plot(p[-1, 1], p[-1, 2], "^", color=colors(i % 10), ms=8)
    return drawn


def _fig_trajectories(plt, m: dict, s: dict, colors):
    """trajectories.png: payload, goal, robots and the links that were active."""
    from matplotlib.lines import Line2D

    plt.rcParams.update({"font.size": 11})
    fig, ax = plt.subplots(figsize=(8, 7.5))
    _draw_payload_and_goal(ax, s)
    _draw_links(ax, s)
    drawn = _draw_robots(ax, s, colors)
    handles, _ = ax.get_legend_handles_labels()
    handles += [Line2D([], [], ls="", marker="o", mfc="white", mec="k", mew=1.8, ms=7,
                       label="start" + (" (payload, robots)" if drawn else "")),
                Line2D([], [], ls="", marker="^", color="k", ms=8,
                       label="end" + (" (payload, robots)" if drawn else ""))]
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{m['task']} / {m['scheme']}: trajectories and active links "
                 f"(E = {e_text(m, 3)})")
    ax.legend(handles=handles, loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=10,
              frameon=False)
    ax.grid(alpha=0.3)
    return fig


def _fig_communication(plt, m: dict, s: dict, colors):
    """communication.png: per agent, when it communicates, estimates sent and live links."""
    robots, G, b, t = s["robots"], s["G"], s["b"], s["t_step"]
    fig, axes = plt.subplots(len(robots), 1, figsize=(8, 1.4 + 1.1 * len(robots)), sharex=True,
                             squeeze=False)
    for i, r in enumerate(robots):
        ax = axes[i, 0]
        _shade(ax, t, b[:, i], color="red", alpha=0.25, label="communicating")
        ax.step(t, s["sent"][:, i], where="mid", color=colors(i % 10), lw=1.5,
                label="estimates sent")
        ax.step(t, G[:, i].sum(-1), where="mid", color="k", lw=1, ls="--", label="live links")
        ax.set_ylim(bottom=0)
        ax.set_ylabel(r, rotation=0, ha="right", va="center")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize=7, ncol=3)
    axes[0, 0].set_title(f"communication occurrence (C = {m['C']['messages']} estimates, "
                         f"R_c = {_fmt(m['R_c'], digits=3)})")
    axes[-1, 0].set_xlabel("time [s]")
    return fig


def _fig_estimates(plt, s: dict, i: int):
    """estimates_<robot>.png: agent i's estimated vs true resultant force and torque."""
    labels = [r"$F_x$ [N]", r"$F_y$ [N]", r"$T$ [N m]"]
    ta, b = s["t_agent"][:, i], s["b"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
    for d in range(3):
        ax = axes[d]
        _shade(ax, ta, b[:, i], color="red", alpha=0.15)
        if np.isfinite(s["true"][:, i, d]).any():
            ax.plot(ta, s["true"][:, i, d], "k-", lw=1.5, label="true (sum of contact wrenches)")
        ax.plot(ta, s["est"][:, i, d], "-", color="tab:red", lw=1.2, label="estimate N c")
        ax.plot(ta, s["nocons"][:, i, d], "--", color="tab:blue", lw=1,
                label="without consensus N c_reset")
        ax.set_ylabel(labels[d])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=7)
    axes[0].set_title(f"{s['robots'][i]}: estimated and true resultant (red: communicating)")
    axes[-1].set_xlabel("time [s]")
    return fig


def _fig_error(plt, m: dict, s: dict):
    """error.png: the payload's position and |yaw| error over time, with the tolerances and P."""
    info = s["info"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 4.5), sharex=True)
    te, e = s["t_e"], s["e"]
    axes[0].plot(te, np.hypot(e[:, 0], e[:, 1]), "k-")
    if info.position_tol is not None:
        axes[0].axhline(info.position_tol, color="tab:green", ls="--", lw=1)
    axes[0].set_ylabel("position error [m]")
    axes[1].plot(te, np.degrees(np.abs(e[:, 2])), "k-")
    if info.track_yaw:
        axes[1].axhline(math.degrees(s["tol"]), color="tab:green", ls="--", lw=1)
        if s["P"] is not None and math.isfinite(s["P"]):
            axes[1].axvline(s["P"], color="tab:red", lw=1, label=f"P = {s['P']:.2f} s")
            axes[1].legend(loc="upper right", fontsize=8)
    axes[1].set_ylabel("|yaw error| [deg]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].set_title(f"payload error (E = {e_text(m, 3)})")
    return fig


def figures(m: dict, s: dict, out: Path) -> list[Path]:
    """The paper's figures of one episode into ``out``: trajectories, communication, the
    estimates of each robot, the payload error; returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colors = plt.get_cmap("tab10")
    written = []

    def save(fig, name):
        p = out / name
        fig.savefig(p, dpi=FIG_DPI, bbox_inches="tight")
        plt.close(fig)
        written.append(p)

    save(_fig_trajectories(plt, m, s, colors), "trajectories.png")
    save(_fig_communication(plt, m, s, colors), "communication.png")
    for i, r in enumerate(s["robots"]):
        save(_fig_estimates(plt, s, i), f"estimates_{r}.png")
    save(_fig_error(plt, m, s), "error.png")
    return written


def write_report(m: dict, s: dict, out: Path, with_figures: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    (out / "metrics.json").write_text(json.dumps(m, indent=2, allow_nan=False) + "\n")
    (out / "metrics.md").write_text(markdown(m))
    files = [out / "metrics.json", out / "metrics.md"]
    if with_figures:
        files += figures(m, s, out)
    return files


# ------------------------------------------------------------------------------------------------
# command line
# ------------------------------------------------------------------------------------------------
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc analyze", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag", help="bag directory written by the recorder")
    ap.add_argument("--out", help="output directory (default: BAG/analysis)")
    ap.add_argument("--task", help="rotation | transport | a task YAML (default: from the bag)")
    ap.add_argument("--dT", type=float, help="control period [s] (default: the task file's)")
    ap.add_argument("--dt", type=float, help="consensus period [s] (default: the task file's)")
    ap.add_argument("--tol-deg", type=float, help="yaw tolerance for P and success [deg] "
                    "(default: the task's, 10)")
    ap.add_argument("--time-base", choices=("auto", "header", "receive"), default="auto",
                    help="align series on the messages' header stamps or the bag's receive times "
                         "(default auto: header stamps when every payload pose and telemetry "
                         "message has one)")
    ap.add_argument("--steps", type=int, help="control steps of a complete episode (default: "
                    "the task file's; a bag with fewer is reported as truncated)")
    ap.add_argument("--no-figures", action="store_true", help="metrics only")
    ap.add_argument("--json", action="store_true", help="print metrics.json to stdout")
    a = ap.parse_args(argv)
    for name in ("dT", "dt", "tol_deg", "steps"):
        v = getattr(a, name)
        if v is not None and not (math.isfinite(v) and v > 0):
            ap.error(f"--{name.replace('_', '-')} must be a positive number")
    try:
        run = load_run(a.bag)
        m, s = analyze(run, a.task, a.dT, a.dt, a.tol_deg, a.time_base, a.steps)
        out = Path(a.out) if a.out else run.path / "analysis"
        files = write_report(m, s, out, not a.no_figures)
    except (BagError, AnalysisError) as e:
        print(f"etcc analyze: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"etcc analyze: error: cannot write the results: {e}", file=sys.stderr)
        return 1
    if a.json:
        print(json.dumps(m, indent=2))
    else:
        c = m["C"]
        of = f" of {m['episode_steps']}" if m.get("episode_steps") else ""
        print(f"etcc analyze: {m['task']} / {m['scheme']}, {m['n_agents']} agents, "
              f"{m['steps']}{of} control steps of dT = {m['dT']:g} s")
        print(f"  E = {e_text(m)} ({m['criterion']} error)   success = {success_text(m)}   "
              f"P = {_fmt(m['P'], ' s')}   R_c = {_fmt(m['R_c'])} (ratio)")
        print(f"  C = {c['messages']} estimate messages in the bag, {_fmt(c['paper'])} by "
              f"Eq. (com) -> agree: {_fmt(c['agree'])} ({c['note']})")
        print(f"  link messages: {c.get('lost', 0)} estimate(s) lost (sent, not in the bag), "
              f"{c.get('forged_in_bag', 0)} in the bag not sent by the agent they name; agents "
              f"refused {c.get('forged_dropped', 0)} forged and "
              f"{c.get('replays_dropped', 0)} replayed")
        for w in m["warnings"]:
            print(f"  warning: {w}")
        print(f"  wrote {len(files)} files to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
