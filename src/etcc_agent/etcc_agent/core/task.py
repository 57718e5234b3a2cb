"""Task files: ``config/tasks/<task>.yaml`` -> a frozen ``Task`` dataclass tree.

One YAML file per task (paper Sec. V: ``transport``, ``rotation``) is read by the trainer, the
simulator and the agent nodes alike (docs/design.md, "Task files"). ``load_task(path)`` validates
every key and raises ``TaskError`` (a ``ValueError``) naming the file and the dotted key, e.g.::

    TaskError: config/tasks/rotation.yaml: agents.radius: expected a positive number, got -0.1

Rules checked: no missing and no unknown key; numbers are finite and of the right sign; the control
period is an integer multiple of the consensus period (``dT/dt``) and of nothing else smaller than
the physics sub-step; ``K <= N - 1`` for every allowed ``N``; ranges are ordered; probabilities sum
to 1; polygons are convex and counter-clockwise.

Angles may be written in radians as numbers or as multiples of pi in strings (``"0.4pi"``,
``"-pi"``, ``"pi/2"``); ``*_deg`` keys are degrees. All lengths are metres, masses kilograms,
moments of inertia kg m^2, times seconds, forces newtons, torques newton metres.

``task_path(name)`` resolves ``"transport"`` / ``"rotation"`` (or a file path) to the YAML file, in
this order: ``$ETCC_TASK_DIR``, the repository's ``config/tasks`` (a source checkout), then
``<prefix>/share/etcc_agent/config/tasks`` for every prefix of ``$AMENT_PREFIX_PATH`` and for
``sys.prefix`` (a colcon/pip install).
"""
from __future__ import annotations

import math
import os
import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from .consensus import period_ratio

__all__ = [
    "TaskError", "ControlSpec", "PhysicsSpec", "AgentSpec", "TeamSpec", "PayloadSpec",
    "ScalarDist", "PointDist", "SpawnSpec", "GoalSpec", "RewardSpec", "SuccessSpec",
    "RandomizationSpec", "Task", "load_task", "task_path", "task_dirs", "TASK_NAMES",
    "YAW_SYMMETRIES",
]

#: Task names shipped with the repository.
TASK_NAMES = ("transport", "rotation")

#: Allowed ``goal.yaw_symmetry``: 1 (the yaw is a direction), 2 (an axis: yaw and yaw + pi alike).
YAW_SYMMETRIES = (1, 2)


class TaskError(ValueError):
    """A task file is missing, unreadable or holds an invalid value (message names file and key)."""


# ----------------------------------------------------------------------------------------------
# dataclasses
# ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ControlSpec:
    """Timing of the control loop (paper Tables I and II).

    Attributes:
        dT: control period [s] (one policy action per dT).
        dt: consensus period [s]; ``dT / dt`` consensus rounds fit in one control period.
        k: consensus gain of Eq. (consensus) [-]; the paper's condition is ``0 < k < 2/N``
            only for the complete graph, for K-nearest graphs ``k < 1/d_max`` suffices. The
            task file keeps the paper's name ``control.k``; the consensus functions call it
            ``gain`` (``k`` is the control-step index elsewhere).
        steps: control steps per episode [-].
    """
    dT: float
    dt: float
    k: float
    steps: int

    @property
    def rounds(self) -> int:
        """``dT / dt``: consensus rounds per control period (schemes ours/full/random).

        ``consensus.period_ratio``; per scheme: ``consensus.rounds_for(scheme, dT, dt)``."""
        return period_ratio(self.dT, self.dt)


@dataclass(frozen=True)
class PhysicsSpec:
    """pymunk integration settings.

    Attributes:
        substeps: physics sub-steps per control period [-]; sub-step ``h = dT / substeps``.
        iterations: pymunk solver iterations per sub-step [-].
        gravity: g [m/s^2]; used only to scale Coulomb friction (the world is top-down).
        collision_slop: allowed penetration [m] before pymunk corrects positions.
    """
    substeps: int
    iterations: int
    gravity: float
    collision_slop: float


@dataclass(frozen=True)
class AgentSpec:
    """One pushing robot: a disc driven by unicycle velocity commands.

    Attributes:
        radius [m], mass [kg], moment [kg m^2]: rigid body of the disc.
        v_max [m/s], w_max [rad/s]: command limits ``|u_v| <= v_max``, ``|u_w| <= w_max``.
        drive_force [N]: largest force the wheels exert to track the commanded velocity (also
            bounds the lateral force that suppresses side slip).
        drive_torque [N m]: largest torque that tracks the commanded yaw rate.
        friction [-]: Coulomb coefficient of agent-agent contacts.
    """
    radius: float
    mass: float
    moment: float
    v_max: float
    w_max: float
    drive_force: float
    drive_torque: float
    friction: float


@dataclass(frozen=True)
class TeamSpec:
    """Number of agents and neighbours.

    Attributes:
        n_default: N used when none is given (training N) [-].
        n_min, n_max: allowed N (inclusive) [-].
        K: neighbours per agent for the K-nearest grouping [-]; ``K <= n_min - 1``.
    """
    n_default: int
    n_min: int
    n_max: int
    K: int

    def check_n(self, n: int) -> int:
        """Return ``n`` if allowed, else raise ValueError."""
        if int(n) != n or not (self.n_min <= n <= self.n_max):
            raise ValueError(f"n_agents={n!r} outside the task's range "
                             f"[{self.n_min}, {self.n_max}]")
        return int(n)


@dataclass(frozen=True)
class PayloadSpec:
    """The pushed rigid body.

    Attributes:
        shape: ``"triangle"``, ``"box"`` or ``"polygon"`` (as written in the file).
        dims: the shape's parameters as written (sides, or length and width) [m].
        vertices: convex polygon in the body frame, counter-clockwise, centroid at the origin,
            shape ``[V, 2]`` [m]. The body's +x axis is its yaw direction.
        mass [kg], moment [kg m^2] (about the centroid).
        ground_friction [-]: Coulomb coefficient payload-floor.
        contact_friction [-]: Coulomb coefficient agent-payload.
        friction_radius [m]: ``r_eff`` with friction torque limit ``mu m g r_eff``; the mean
            distance of the footprint's points from the centroid (uniform pressure) unless given.
        pin: world point [m] the centroid is pinned to (rotation task), or None.
    """
    shape: str
    dims: tuple
    vertices: tuple
    mass: float
    moment: float
    ground_friction: float
    contact_friction: float
    friction_radius: float
    pin: Optional[tuple]

    @property
    def vertices_array(self) -> np.ndarray:
        """``vertices`` as a float array ``[V, 2]``."""
        return np.asarray(self.vertices, dtype=float)

    @property
    def bounding_radius(self) -> float:
        """Largest distance from the centroid to a vertex [m]."""
        return float(np.linalg.norm(self.vertices_array, axis=1).max())


@dataclass(frozen=True)
class ScalarDist:
    """A scalar drawn per episode: ``const`` (values[0]), ``uniform`` in [values[0], values[1]],
    or ``choice`` among values with probabilities ``probs``."""
    kind: str
    values: tuple
    probs: tuple = ()

    def sample(self, rng: np.random.Generator) -> float:
        if self.kind == "const":
            return float(self.values[0])
        if self.kind == "uniform":
            return float(rng.uniform(self.values[0], self.values[1]))
        return float(self.values[int(rng.choice(len(self.values), p=self.probs))])


@dataclass(frozen=True)
class PointDist:
    """A planar point drawn per episode [m].

    ``point``: always ``point``; ``region``: uniform in the box ``region = ((x0, x1), (y0, y1))``;
    ``spots``: one of ``spots`` with probabilities ``probs``, plus a jitter uniform in the disc of
    radius ``jitter`` (independently per draw).
    """
    kind: str
    point: tuple = ()
    region: tuple = ()
    spots: tuple = ()
    probs: tuple = ()
    jitter: float = 0.0

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        if self.kind == "point":
            return np.array(self.point, dtype=float)
        if self.kind == "region":
            (x0, x1), (y0, y1) = self.region
            return np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
        s = np.array(self.spots[int(rng.choice(len(self.spots), p=self.probs))], dtype=float)
        r = self.jitter * math.sqrt(rng.random())
        a = rng.uniform(-math.pi, math.pi)
        return s + r * np.array([math.cos(a), math.sin(a)])


@dataclass(frozen=True)
class SpawnSpec:
    """Initial state distribution.

    Attributes:
        payload_pos, payload_yaw: the payload's centroid [m] and yaw [rad].
        agent_pos, agent_yaw: each agent's position [m] and heading [rad].
        clearance [m]: least gap between any two bodies at spawn (agent-agent, agent-payload).
        max_tries [-]: rejection-sampling attempts per episode before giving up with an error.
    """
    payload_pos: PointDist
    payload_yaw: ScalarDist
    agent_pos: PointDist
    agent_yaw: ScalarDist
    clearance: float
    max_tries: int


@dataclass(frozen=True)
class GoalSpec:
    """Desired payload state.

    Attributes:
        pos: goal position distribution [m].
        yaw: goal yaw distribution [rad] as written in the file, or None when ``track_yaw`` is
            False. Draw with ``sample_yaw`` (it reduces the draw to the symmetry's range).
        track_yaw: False means the task controls the position only: the reported goal yaw
            follows the payload's yaw, so ``e_yaw == 0``.
        yaw_symmetry: ``s`` in {1, 2}: the payload's pose repeats every ``2 pi / s`` of yaw.
            1 (the default): the goal yaw is a direction, ``e_yaw = wrap(theta - theta*)`` in
            ``(-pi, pi]``. 2: the goal is an axis (a bar pinned at its centre, where yaw 0 and pi
            are one pose): ``e_yaw`` is the error to the nearer end, in ``(-pi/2, pi/2]``
            (``observation.yaw_error``), and nobody is told which way to turn.
    """
    pos: PointDist
    yaw: Optional[ScalarDist]
    track_yaw: bool
    yaw_symmetry: int = 1

    def sample_yaw(self, rng: np.random.Generator) -> float:
        """One goal yaw [rad]: a draw of ``yaw``, reduced to ``(-pi/s, pi/s]`` (``s =
        yaw_symmetry``; s = 1: ``(-pi, pi]``). With s = 2 a file's ``{choice: [0, pi]}`` always
        reports 0: both name the same axis, and reporting pi would hand the draw to the ego
        layout's ``yaw_rel = theta - yaw_i`` (``e_yaw + theta*``) as a meaningless bit."""
        from .observation import yaw_error
        return float(yaw_error(self.yaw.sample(rng), 0.0, self.yaw_symmetry))


@dataclass(frozen=True)
class RewardSpec:
    """Paper Eqs. (reward), (penalty): ``lambda1`` per link, ``lambda2`` penalty beyond
    ``delta`` [m]."""
    lambda1: float
    lambda2: float
    delta: float


@dataclass(frozen=True)
class SuccessSpec:
    """Success at the end of an episode: position error <= ``position_tol`` [m] and/or
    |yaw error| <= ``yaw_tol`` [rad] (None: not checked). The yaw error is reduced to the goal's
    symmetry first (``yaw_symmetry`` = ``goal.yaw_symmetry``): with 2, within ``yaw_tol`` of
    either end of the goal axis."""
    position_tol: Optional[float]
    yaw_tol: Optional[float]
    yaw_symmetry: int = 1

    def check(self, e) -> np.ndarray:
        """``e [..., 3]`` (error vector) -> bool ``[...]``."""
        from .observation import yaw_error
        e = np.asarray(e, dtype=float)
        ok = np.ones(e.shape[:-1], dtype=bool)
        if self.position_tol is not None:
            ok &= np.linalg.norm(e[..., :2], axis=-1) <= self.position_tol
        if self.yaw_tol is not None:
            ok &= np.abs(yaw_error(e[..., 2], 0.0, self.yaw_symmetry)) <= self.yaw_tol
        return ok


@dataclass(frozen=True)
class RandomizationSpec:
    """Per-episode domain randomisation of the payload (off unless ``enabled``).

    Each ``*_scale`` is a closed range ``(lo, hi)`` of a multiplicative factor drawn uniformly per
    episode from the world's seeded generator (so a seed fixes it).
    """
    enabled: bool
    mass_scale: tuple
    moment_scale: tuple
    ground_friction_scale: tuple
    contact_friction_scale: tuple


@dataclass(frozen=True)
class Task:
    """A whole task file. ``path`` is the file it came from."""
    name: str
    path: str
    control: ControlSpec
    physics: PhysicsSpec
    agent: AgentSpec
    team: TeamSpec
    payload: PayloadSpec
    spawn: SpawnSpec
    goal: GoalSpec
    reward: RewardSpec
    success: SuccessSpec
    randomization: RandomizationSpec

    @property
    def h(self) -> float:
        """Physics sub-step ``dT / substeps`` [s]."""
        return self.control.dT / self.physics.substeps

    def with_randomization(self, enabled: bool) -> "Task":
        """A copy with randomisation switched on/off."""
        return replace(self, randomization=replace(self.randomization, enabled=bool(enabled)))

    def with_payload_scaled(self, field: str, factor: float) -> "Task":
        """A copy with one payload parameter scaled (robustness conditions): ``mass`` scales the
        payload's mass and moment of inertia together (the same shape, denser: the physics'
        friction limits ``mu m g`` follow the mass); ``ground_friction`` the payload-floor
        Coulomb coefficient."""
        pl = self.payload
        if field == "mass":
            pl = replace(pl, mass=pl.mass * factor, moment=pl.moment * factor)
        elif field == "ground_friction":
            pl = replace(pl, ground_friction=pl.ground_friction * factor)
        else:
            raise ValueError(f"unknown payload field {field!r} (mass, ground_friction)")
        return replace(self, payload=pl)

    @property
    def yaw_symmetry(self) -> int:
        """``goal.yaw_symmetry`` (1: directional goal yaw, 2: the goal is an axis)."""
        return self.goal.yaw_symmetry

    def yaw_error(self, payload_yaw, goal_yaw):
        """``observation.yaw_error`` with this task's symmetry [rad]."""
        from .observation import yaw_error
        return yaw_error(payload_yaw, goal_yaw, self.goal.yaw_symmetry)

    def error(self, payload_pos, payload_yaw, goal_pos, goal_yaw) -> np.ndarray:
        """``observation.error`` with this task's symmetry: ``[..., 3]``."""
        from .observation import error
        return error(payload_pos, payload_yaw, goal_pos, goal_yaw, self.goal.yaw_symmetry)

    def with_yaw_symmetry(self, s: int) -> "Task":
        """A copy with ``goal.yaw_symmetry = s`` (1 or 2), e.g. the rotation task's directional
        reading (``s = 1``: the goal 0 or pi is drawn and told to every agent)."""
        if s not in YAW_SYMMETRIES or not self.goal.track_yaw:
            raise ValueError(f"yaw_symmetry must be one of {YAW_SYMMETRIES} on a task that "
                             f"tracks yaw, got {s!r}")
        return replace(self, goal=replace(self.goal, yaw_symmetry=int(s)),
                       success=replace(self.success, yaw_symmetry=int(s)))


# ----------------------------------------------------------------------------------------------
# reading and validation
# ----------------------------------------------------------------------------------------------
_PI_RE = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)?)\s*\*?\s*pi\s*(?:/\s*(\d+(?:\.\d*)?))?\s*$")


class _Reader:
    """Typed access to a YAML mapping that reports ``<file>: <dotted.key>: <problem>``."""

    def __init__(self, path: str):
        self.path = path

    def fail(self, key: str, msg: str):
        raise TaskError(f"{self.path}: {key}: {msg}")

    def section(self, d: Mapping, key: str, allowed: Sequence[str], optional: Sequence[str] = ()):
        """``d[key]`` as a mapping whose keys are all in ``allowed`` (those in ``optional`` may be
        absent); returns (mapping, dotted key)."""
        sub = self.get(d, key) if key else d
        dotted = key
        return self.mapping(sub, dotted, allowed, optional), dotted

    def mapping(self, sub: Any, dotted: str, allowed: Sequence[str], optional: Sequence[str] = ()):
        if not isinstance(sub, Mapping):
            self.fail(dotted or "<top>", f"expected a mapping, got {type(sub).__name__}")
        unknown = sorted(set(map(str, sub)) - set(allowed))
        if unknown:
            self.fail(self.join(dotted, unknown[0]),
                      f"unknown key (allowed here: {', '.join(sorted(allowed))})")
        for k in allowed:
            if k not in sub and k not in optional:
                self.fail(self.join(dotted, k), "missing key")
        return sub

    @staticmethod
    def join(a: str, b: str) -> str:
        return f"{a}.{b}" if a else b

    def get(self, d: Mapping, dotted: str):
        cur: Any = d
        for part in dotted.split("."):
            if not isinstance(cur, Mapping) or part not in cur:
                self.fail(dotted, "missing key")
            cur = cur[part]
        return cur

    # scalars ---------------------------------------------------------------------------------
    def number(self, value: Any, key: str, *, angle: bool = False, positive: bool = False,
               nonneg: bool = False, lo: float | None = None, hi: float | None = None) -> float:
        if isinstance(value, bool):
            self.fail(key, f"expected a number, got a boolean {value!r}")
        if angle and isinstance(value, str):
            m = _PI_RE.match(value)
            if not m:
                self.fail(key, f"expected an angle (number in rad or e.g. '0.4pi'), got {value!r}")
            coef = m.group(1)
            coef = 1.0 if coef in ("", "+") else (-1.0 if coef == "-" else float(coef))
            den = float(m.group(2)) if m.group(2) else 1.0
            x = coef * math.pi / den
        elif isinstance(value, (int, float)):
            x = float(value)
        else:
            self.fail(key, f"expected a number, got {type(value).__name__} {value!r}")
        if not math.isfinite(x):
            self.fail(key, f"expected a finite number, got {value!r}")
        if positive and not x > 0:
            self.fail(key, f"expected a positive number, got {value!r}")
        if nonneg and not x >= 0:
            self.fail(key, f"expected a non-negative number, got {value!r}")
        if lo is not None and x < lo:
            self.fail(key, f"expected a number >= {lo}, got {value!r}")
        if hi is not None and x > hi:
            self.fail(key, f"expected a number <= {hi}, got {value!r}")
        return x

    def num(self, d: Mapping, key: str, base: str, **kw) -> float:
        return self.number(d[key], self.join(base, key), **kw)

    def integer(self, d: Mapping, key: str, base: str, *, minimum: int = 0) -> int:
        v = d[key]
        dotted = self.join(base, key)
        if isinstance(v, bool) or not isinstance(v, int):
            if isinstance(v, float) and v.is_integer():
                v = int(v)
            else:
                self.fail(dotted, f"expected an integer, got {type(v).__name__} {v!r}")
        if v < minimum:
            self.fail(dotted, f"expected an integer >= {minimum}, got {v!r}")
        return int(v)

    def boolean(self, d: Mapping, key: str, base: str) -> bool:
        v = d[key]
        if not isinstance(v, bool):
            self.fail(self.join(base, key), f"expected true or false, got {v!r}")
        return v

    def vector(self, value: Any, key: str, n: int | None = None, **kw) -> tuple:
        if not isinstance(value, (list, tuple)):
            self.fail(key, f"expected a list, got {type(value).__name__} {value!r}")
        if n is not None and len(value) != n:
            self.fail(key, f"expected a list of {n} numbers, got {len(value)}")
        return tuple(self.number(x, f"{key}[{i}]", **kw) for i, x in enumerate(value))

    def interval(self, value: Any, key: str, **kw) -> tuple:
        lo, hi = self.vector(value, key, 2, **kw)
        if lo > hi:
            self.fail(key, f"expected [lo, hi] with lo <= hi, got {value!r}")
        return lo, hi

    def probs(self, value: Any, key: str, n: int) -> tuple:
        p = self.vector(value, key, n, nonneg=True)
        if abs(sum(p) - 1.0) > 1e-9:
            self.fail(key, f"probabilities must sum to 1, got {sum(p)!r}")
        return p


def _scalar_dist(r: _Reader, value: Any, key: str, *, angle: bool) -> ScalarDist:
    """``x`` | ``{uniform: [a, b]}`` | ``{choice: [..], p: [..]}`` (p optional: equal)."""
    if not isinstance(value, Mapping):
        return ScalarDist("const", (r.number(value, key, angle=angle),))
    if "uniform" in value:
        r.mapping(value, key, ["uniform"])
        return ScalarDist("uniform", r.interval(value["uniform"], key + ".uniform", angle=angle))
    if "choice" in value:
        r.mapping(value, key, ["choice", "p"], optional=["p"])
        vals = r.vector(value["choice"], key + ".choice", angle=angle)
        if not vals:
            r.fail(key + ".choice", "expected at least one value")
        p = (r.probs(value["p"], key + ".p", len(vals)) if "p" in value
             else tuple([1.0 / len(vals)] * len(vals)))
        return ScalarDist("choice", vals, p)
    r.fail(key, "expected a number, {uniform: [lo, hi]} or {choice: [...], p: [...]}")


def _point_dist(r: _Reader, value: Any, key: str) -> PointDist:
    """``{point: [x, y]}`` | ``{region: [[x0, x1], [y0, y1]]}`` |
    ``{spots: [[x, y], ...], p: [...], jitter: r}``."""
    if not isinstance(value, Mapping):
        r.fail(key, "expected a mapping with one of point, region, spots")
    if "point" in value:
        r.mapping(value, key, ["point"])
        return PointDist("point", point=r.vector(value["point"], key + ".point", 2))
    if "region" in value:
        r.mapping(value, key, ["region"])
        reg = value["region"]
        if not isinstance(reg, (list, tuple)) or len(reg) != 2:
            r.fail(key + ".region", f"expected [[x0, x1], [y0, y1]], got {reg!r}")
        return PointDist("region", region=(r.interval(reg[0], key + ".region[0]"),
                                           r.interval(reg[1], key + ".region[1]")))
    if "spots" in value:
        r.mapping(value, key, ["spots", "p", "jitter"], optional=["p"])
        spots = value["spots"]
        if not isinstance(spots, (list, tuple)) or not spots:
            r.fail(key + ".spots", "expected a non-empty list of [x, y]")
        pts = tuple(r.vector(s, f"{key}.spots[{i}]", 2) for i, s in enumerate(spots))
        p = (r.probs(value["p"], key + ".p", len(pts)) if "p" in value
             else tuple([1.0 / len(pts)] * len(pts)))
        return PointDist("spots", spots=pts, probs=p,
                         jitter=r.number(value["jitter"], key + ".jitter", nonneg=True))
    r.fail(key, "expected one of point, region, spots")


def _polygon_props(verts: np.ndarray) -> tuple[float, np.ndarray]:
    """Signed area and centroid of a simple polygon ``[V, 2]``."""
    x, y = verts[:, 0], verts[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * cross.sum()
    cx = ((x + xn) * cross).sum() / (6.0 * area)
    cy = ((y + yn) * cross).sum() / (6.0 * area)
    return float(area), np.array([cx, cy])


def _is_convex_ccw(verts: np.ndarray) -> bool:
    d1 = np.roll(verts, -1, 0) - verts
    d2 = np.roll(verts, -2, 0) - np.roll(verts, -1, 0)
    return bool(np.all(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0] > 0))


def mean_distance_from_centroid(verts: np.ndarray, n: int = 200) -> float:
    """Mean distance of the points of a convex polygon ``[V, 2]`` (centroid at the origin) from
    the origin [m], by the midpoint rule on an ``n x n`` grid over its bounding box (relative error
    well below 1e-3 for n = 200). This is ``r_eff`` of a uniform-pressure footprint: the Coulomb
    friction torque of pure rotation about the centroid is ``mu m g r_eff``."""
    lo, hi = verts.min(0), verts.max(0)
    xs = lo[0] + (np.arange(n) + 0.5) * (hi[0] - lo[0]) / n
    ys = lo[1] + (np.arange(n) + 0.5) * (hi[1] - lo[1]) / n
    X, Y = np.meshgrid(xs, ys)
    P = np.stack([X.ravel(), Y.ravel()], 1)
    inside = np.ones(len(P), dtype=bool)
    for a, b in zip(verts, np.roll(verts, -1, 0)):
        e = b - a
        inside &= (e[0] * (P[:, 1] - a[1]) - e[1] * (P[:, 0] - a[0])) >= 0
    return float(np.linalg.norm(P[inside], axis=1).mean())


def _payload(r: _Reader, d: Mapping) -> PayloadSpec:
    base = "payload"
    p, _ = r.section(d, base, ["shape", "mass", "moment", "ground_friction", "contact_friction",
                               "friction_radius", "pin"], optional=["friction_radius", "pin"])
    shp = p["shape"]
    key = base + ".shape"
    if not isinstance(shp, Mapping) or "type" not in shp:
        r.fail(key, "expected a mapping with a 'type' (triangle, box or polygon)")
    kind = shp["type"]
    if kind == "triangle":
        r.mapping(shp, key, ["type", "sides"])
        a, b, c = r.vector(shp["sides"], key + ".sides", 3, positive=True)
        if not (a + b > c and a + c > b and b + c > a):
            r.fail(key + ".sides", f"sides {a}, {b}, {c} violate the triangle inequality")
        # Third side c is the base on the x-axis; the apex opposite it. The body's +x (yaw)
        # axis then points from the centroid to the apex (see _orient_apex below).
        xa = (b * b + c * c - a * a) / (2 * c)
        ya = math.sqrt(max(b * b - xa * xa, 0.0))
        verts = np.array([[0.0, 0.0], [c, 0.0], [xa, ya]])
        dims = (a, b, c)
    elif kind == "box":
        r.mapping(shp, key, ["type", "length", "width"])
        L = r.number(shp["length"], key + ".length", positive=True)
        W = r.number(shp["width"], key + ".width", positive=True)
        verts = np.array([[-L / 2, -W / 2], [L / 2, -W / 2], [L / 2, W / 2], [-L / 2, W / 2]])
        dims = (L, W)
    elif kind == "polygon":
        r.mapping(shp, key, ["type", "vertices"])
        vs = shp["vertices"]
        if not isinstance(vs, (list, tuple)) or len(vs) < 3:
            r.fail(key + ".vertices", "expected a list of at least 3 [x, y]")
        verts = np.array([r.vector(v, f"{key}.vertices[{i}]", 2) for i, v in enumerate(vs)])
        dims = tuple(map(tuple, verts.tolist()))
    else:
        r.fail(key + ".type", f"expected triangle, box or polygon, got {kind!r}")
    area, cen = _polygon_props(verts)
    if area < 0:
        verts = verts[::-1]
        area = -area
    if area <= 0:
        r.fail(key, "degenerate polygon (zero area)")
    verts = verts - cen
    if kind == "triangle":
        # rotate so that the apex (vertex opposite the base) lies on +x
        apex = verts[2]
        ang = math.atan2(apex[1], apex[0])
        c_, s_ = math.cos(-ang), math.sin(-ang)
        verts = verts @ np.array([[c_, s_], [-s_, c_]])
    if not _is_convex_ccw(verts):
        r.fail(key, "polygon must be convex (pymunk Poly)")
    verts = np.where(np.abs(verts) < 1e-12, 0.0, verts)
    fr = (r.num(p, "friction_radius", base, positive=True) if "friction_radius" in p
          else mean_distance_from_centroid(verts))
    pin = p.get("pin")
    if pin is not None:
        pin = r.vector(pin, base + ".pin", 2)
    return PayloadSpec(
        shape=kind, dims=dims, vertices=tuple(map(tuple, verts.tolist())),
        mass=r.num(p, "mass", base, positive=True),
        moment=r.num(p, "moment", base, positive=True),
        ground_friction=r.num(p, "ground_friction", base, nonneg=True),
        contact_friction=r.num(p, "contact_friction", base, nonneg=True),
        friction_radius=fr, pin=pin)


def _parse(raw: Mapping, path: str) -> Task:
    r = _Reader(path)
    r.mapping(raw, "", ["name", "control", "physics", "agents", "payload", "spawn", "goal",
                        "reward", "success", "randomization"])
    name = raw["name"]
    if not isinstance(name, str) or not name:
        r.fail("name", f"expected a non-empty string, got {name!r}")

    c, b = r.section(raw, "control", ["dT", "dt", "k", "steps"])
    control = ControlSpec(dT=r.num(c, "dT", b, positive=True), dt=r.num(c, "dt", b, positive=True),
                          k=r.num(c, "k", b, positive=True),
                          steps=r.integer(c, "steps", b, minimum=1))
    try:
        period_ratio(control.dT, control.dt)
    except ValueError as e:
        r.fail("control.dt", str(e))

    ph, b = r.section(raw, "physics", ["substeps", "iterations", "gravity", "collision_slop"])
    physics = PhysicsSpec(substeps=r.integer(ph, "substeps", b, minimum=1),
                          iterations=r.integer(ph, "iterations", b, minimum=1),
                          gravity=r.num(ph, "gravity", b, positive=True),
                          collision_slop=r.num(ph, "collision_slop", b, nonneg=True))

    a, b = r.section(raw, "agents", ["n_default", "n_range", "K", "radius", "mass", "moment",
                                     "v_max", "w_max", "drive_force", "drive_torque", "friction"])
    n_min, n_max = r.interval(a["n_range"], b + ".n_range", positive=True)
    if not (float(n_min).is_integer() and float(n_max).is_integer()):
        r.fail(b + ".n_range", f"expected two integers, got {a['n_range']!r}")
    team = TeamSpec(n_default=r.integer(a, "n_default", b, minimum=1), n_min=int(n_min),
                    n_max=int(n_max), K=r.integer(a, "K", b, minimum=0))
    if not team.n_min <= team.n_default <= team.n_max:
        r.fail(b + ".n_default", f"{team.n_default} outside n_range [{team.n_min}, {team.n_max}]")
    if team.K >= team.n_min:
        r.fail(b + ".K", f"K={team.K} must be below every allowed N (K <= N - 1), "
                         f"but n_range starts at {team.n_min}")
    agent = AgentSpec(**{k: r.num(a, k, b, positive=(k != "friction"), nonneg=(k == "friction"))
                         for k in ("radius", "mass", "moment", "v_max", "w_max", "drive_force",
                                   "drive_torque", "friction")})

    payload = _payload(r, raw)

    s, b = r.section(raw, "spawn", ["payload_pos", "payload_yaw", "agent_pos", "agent_yaw",
                                    "clearance", "max_tries"])
    spawn = SpawnSpec(payload_pos=_point_dist(r, s["payload_pos"], b + ".payload_pos"),
                      payload_yaw=_scalar_dist(r, s["payload_yaw"], b + ".payload_yaw", angle=True),
                      agent_pos=_point_dist(r, s["agent_pos"], b + ".agent_pos"),
                      agent_yaw=_scalar_dist(r, s["agent_yaw"], b + ".agent_yaw", angle=True),
                      clearance=r.num(s, "clearance", b, nonneg=True),
                      max_tries=r.integer(s, "max_tries", b, minimum=1))
    if payload.pin is not None and (spawn.payload_pos.kind != "point"
                                    or tuple(spawn.payload_pos.point) != tuple(payload.pin)):
        r.fail(b + ".payload_pos", f"a pinned payload must spawn at its pin {list(payload.pin)}")

    g, b = r.section(raw, "goal", ["pos", "yaw", "track_yaw", "yaw_symmetry"],
                     optional=["yaw", "yaw_symmetry"])
    track = r.boolean(g, "track_yaw", b)
    if track and "yaw" not in g:
        r.fail(b + ".yaw", "missing key (required when track_yaw is true)")
    sym = 1
    if "yaw_symmetry" in g:
        v = g["yaw_symmetry"]
        if isinstance(v, bool) or v not in YAW_SYMMETRIES:
            r.fail(b + ".yaw_symmetry", f"expected 1 (the goal yaw is a direction) or 2 (an axis: "
                                        f"yaw and yaw + pi alike), got {v!r}")
        if not track and v != 1:
            r.fail(b + ".yaw_symmetry", "needs goal.track_yaw: true (no yaw error to reduce)")
        sym = int(v)
    goal = GoalSpec(pos=_point_dist(r, g["pos"], b + ".pos"),
                    yaw=_scalar_dist(r, g["yaw"], b + ".yaw", angle=True) if track else None,
                    track_yaw=track, yaw_symmetry=sym)

    rw, b = r.section(raw, "reward", ["lambda1", "lambda2", "delta"])
    reward = RewardSpec(**{k: r.num(rw, k, b, nonneg=True)
                           for k in ("lambda1", "lambda2", "delta")})

    sc, b = r.section(raw, "success", ["position_tol", "yaw_tol_deg"])
    pos_tol = None if sc["position_tol"] is None else r.num(sc, "position_tol", b, positive=True)
    yaw_tol = (None if sc["yaw_tol_deg"] is None
               else math.radians(r.num(sc, "yaw_tol_deg", b, positive=True, hi=180.0)))
    if pos_tol is None and yaw_tol is None:
        r.fail(b, "at least one of position_tol, yaw_tol_deg must be set")
    if yaw_tol is not None and not track:
        r.fail(b + ".yaw_tol_deg", "a yaw criterion needs goal.track_yaw: true")
    if yaw_tol is not None and yaw_tol > math.pi / sym:
        r.fail(b + ".yaw_tol_deg", f"{math.degrees(yaw_tol):g} deg exceeds the largest yaw error "
                                   f"{180.0 / sym:g} deg of goal.yaw_symmetry {sym}")
    success = SuccessSpec(position_tol=pos_tol, yaw_tol=yaw_tol, yaw_symmetry=sym)

    rd, b = r.section(raw, "randomization", ["enabled", "mass_scale", "moment_scale",
                                             "ground_friction_scale", "contact_friction_scale"])
    randomization = RandomizationSpec(
        enabled=r.boolean(rd, "enabled", b),
        **{k: r.interval(rd[k], f"{b}.{k}", positive=True)
           for k in ("mass_scale", "moment_scale", "ground_friction_scale",
                     "contact_friction_scale")})

    return Task(name=name, path=path, control=control, physics=physics, agent=agent, team=team,
                payload=payload, spawn=spawn, goal=goal, reward=reward, success=success,
                randomization=randomization)


def load_task(path) -> Task:
    """Read and validate a task file.

    Args:
        path: a YAML file path, or a task name (``"transport"``, ``"rotation"``) resolved by
            ``task_path``.

    Returns:
        ``Task`` (frozen).

    Raises:
        TaskError: the file is missing, is not YAML, or a key is missing, unknown or invalid;
            the message names the file and the dotted key.
    """
    import yaml  # local: keep `import etcc_agent.core` free of the yaml dependency

    p = task_path(path)
    try:
        text = Path(p).read_text(encoding="utf-8")
    except OSError as exc:
        raise TaskError(f"{p}: cannot read task file: {exc}") from exc
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise TaskError(f"{p}: not valid YAML: {exc}") from exc
    if raw is None:
        raise TaskError(f"{p}: empty task file")
    return _parse(raw, str(p))


def task_dirs() -> list[Path]:
    """Folders searched for ``<name>.yaml``, in order (see the module docstring)."""
    dirs: list[Path] = []
    env = os.environ.get("ETCC_TASK_DIR")
    if env:
        dirs.append(Path(env))
    repo = Path(__file__).resolve().parents[4] / "config" / "tasks"
    dirs.append(repo)
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(sys.prefix)
    for pre in prefixes:
        dirs.append(Path(pre) / "share" / "etcc_agent" / "config" / "tasks")
    return dirs


def task_path(name) -> Path:
    """Resolve a task name or path to an existing YAML file.

    A value that names an existing file (or contains a path separator or ends in ``.yaml``) is
    taken as a path; otherwise ``<name>.yaml`` is looked up in ``task_dirs()``.

    Raises:
        TaskError: nothing found (the message lists where it looked).
    """
    s = os.fspath(name)
    p = Path(s)
    if p.is_file():
        return p
    if os.sep in s or s.endswith((".yaml", ".yml")):
        raise TaskError(f"{s}: task file not found")
    tried = []
    for d in task_dirs():
        cand = d / f"{s}.yaml"
        tried.append(str(cand))
        if cand.is_file():
            return cand
    raise TaskError(f"task {s!r} not found; looked in: {', '.join(tried)}")
