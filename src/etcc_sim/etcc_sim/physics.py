"""Top-down rigid-body world of the paper's tasks, on pymunk (no rclpy).

``World(task, n_agents, seed)`` holds one pymunk space: a payload (triangle or bar) lying on the
floor, ``N`` circular agents driven by unicycle velocity commands, and nothing else (no walls).
``reset(seed) -> WorldState`` draws an initial state; ``step(u) -> WorldState`` advances one
control period ``dT`` in ``task.physics.substeps`` fixed sub-steps of ``h = dT / substeps``.
The rest of the public interface (docs/design.md, "Physics API"): ``clip(u)``, ``advance(u)`` +
``finish_batch(worlds, u)`` (a step split in two, so a batch of worlds is read in one numpy pass),
``rebuild(agent_pos, agent_yaw, agent_vel)`` (other agents, the same payload: robots joining or
leaving), ``current_state()`` and ``state``.

Physics choices (reasons beside the values in the task files):

* **Ground friction of the payload** (Coulomb-like, linear and angular). A ``PivotJoint`` and a
  ``GearJoint`` tie the payload to a *ground probe* body with ``max_bias = 0`` (a pure velocity
  constraint, no position correction): each sub-step the solver drives the payload's velocity /
  angular velocity towards 0 with an impulse bounded by ``max_force * h``, which is stiction below
  the limit and kinetic friction at the limit. ``max_force = mu m g`` (the Coulomb limit of the
  whole footprint) and ``max_torque = mu m g r_eff`` with ``r_eff`` the footprint's mean distance
  from its centroid (the friction torque of pure rotation under uniform pressure). The linear and
  angular limits are independent (a "box" limit surface instead of the coupled ellipsoid of a real
  footprint): simple, rate-independent and stable. A pinned payload (rotation task) gets a second
  ``PivotJoint`` with position correction at its pin and no linear friction (the pin holds it).
* **Ground probe.** The other body of these joints is not the static body but a dynamic body of
  mass and moment 1e8 (a million times the payload's, so the joints behave as if anchored to the
  ground to 1e-7) whose velocity is reset to 0 every control period. Constraints apply equal and
  opposite impulses to their two bodies, so ``probe mass * probe velocity`` after the period is,
  with its sign, the impulse the ground (friction + pin) applied to the payload. pymunk itself only
  exposes the *magnitude* of a joint's impulse.
* **Agents.** Each agent is a dynamic disc tied to a kinematic *control body* by a ``PivotJoint``
  (``max_bias = 0``, ``max_force = drive_force``) and a ``GearJoint`` (``max_bias = 0``,
  ``max_force = drive_torque``): the solver makes the disc's velocity and yaw rate track the control
  body's, with bounded force, so contacts can slow or stop an agent, and agents are never
  teleported. For a command ``(v, w)`` the control body is placed at the unicycle's instantaneous
  centre of rotation ``p + (v / w) (-sin th, cos th)`` and spun at ``w``, with the joint's anchor on
  it at the agent's position: the anchor's velocity is then the unicycle velocity ``v (cos, sin)``
  of the *turning* heading throughout the period, i.e. the lateral (non-holonomic) velocity is
  driven to 0 at every sub-step without a Python call per sub-step. Straight motion
  (``|v / w| > 1000 m``) uses a translating control body.
* **Contact force and torque** of agent i on the payload: after every sub-step the space's
  arbiter records (``pymunk.batch``: bodies, ``total_impulse``, contact points; no Python call per
  contact) are appended to a buffer; at the end of the period those touching the payload are
  summed per agent and divided by ``dT``: ``f_i`` [N] and ``tau_i`` [N m] about the payload's
  centre of mass (``r x J``, ``r`` from the centre of mass at that sub-step to the contact point on
  the payload's surface, where pymunk applied the impulse). ``collision_persistence = 1`` keeps
  Chipmunk from re-using a stale arbiter, whose ``total_impulse`` would over-report (see
  ``_new_space``). ``finish_batch`` does this bookkeeping for many worlds in one numpy pass.
* Elasticity 0 everywhere (pushing, no bouncing); no gravity (top-down); no damping; sleeping off.

Arrays follow docs/design.md: one world, ``[N, ...]``; SI units; yaw wrapped to (-pi, pi].
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np
import pymunk
import pymunk.batch
from pymunk._chipmunk import ffi, lib

from etcc_agent.core import observation
from etcc_agent.core.task import Task, load_task

__all__ = ["World", "WorldState", "finish_batch", "PROBE_MASS", "STRAIGHT_RADIUS",
           "point_polygon_distance"]

#: Mass [kg] and moment [kg m^2] of the ground probe (see module docstring).
PROBE_MASS = 1e8
#: Turning radius [m] above which a command is driven as a straight line.
STRAIGHT_RADIUS = 1e3

_AGENT_TYPE = 1
_PAYLOAD_TYPE = 2

_AF = pymunk.batch.ArbiterFields
#: Arbiter record: ints [body A id, body B id, contact count]; floats [J (2), point A1, point B1,
#: point A2, point B2] (pymunk.batch packing order, checked in _check_layout below).
_ARB_FIELDS = (_AF.BODY_A_ID | _AF.BODY_B_ID | _AF.TOTAL_IMPULSE | _AF.CONTACT_COUNT
               | _AF.POINT_A_1 | _AF.POINT_B_1 | _AF.POINT_A_2 | _AF.POINT_B_2)


def _check_layout():
    lay = pymunk.batch.get_arbiter_layout(_ARB_FIELDS)
    want = {_AF.BODY_A_ID: (0, 1), _AF.BODY_B_ID: (1, 1), _AF.CONTACT_COUNT: (2, 1),
            _AF.TOTAL_IMPULSE: (0, 2), _AF.POINT_A_1: (2, 2), _AF.POINT_B_1: (4, 2),
            _AF.POINT_A_2: (6, 2), _AF.POINT_B_2: (8, 2)}
    if dict(lay.fields) != want or lay.int_stride != 3 or lay.float_stride != 10:
        raise ImportError(f"unexpected pymunk.batch arbiter layout {lay.fields}; "
                          f"etcc_sim.physics expects pymunk 7.x's")


_check_layout()

_BF = pymunk.batch.BodyFields
#: Body record (pymunk.batch packing order): angle, position (2), velocity (2), angular velocity.
_BODY_FIELDS = _BF.ANGLE | _BF.POSITION | _BF.VELOCITY | _BF.ANGULAR_VELOCITY


@dataclass(frozen=True)
class WorldState:
    """State after a reset or a control period (docs/design.md, "Physics API").

    Attributes:
        payload_pos ``[2]`` [m], payload_yaw [rad], payload_vel ``[2]`` [m/s],
        payload_omega [rad/s]: payload centroid pose and twist.
        goal_pos ``[2]`` [m], goal_yaw [rad]: desired payload state (with ``track_yaw: false``
            the goal yaw is the payload's yaw).
        agent_pos ``[N, 2]`` [m], agent_yaw ``[N]`` [rad], agent_vel ``[N, 2]`` [m/s],
        agent_omega ``[N]`` [rad/s]: agents.
        f ``[N, 2]`` [N]: mean contact force agent i applied to the payload over the last period.
        tau ``[N]`` [N m]: mean contact torque of agent i about the payload's centre of mass.
        u ``[N, 2]``: the clipped command ``(u_v [m/s], u_w [rad/s])`` of the last period.
        contact_impulse ``[N, 3]`` [N s, N s, N m s]: the period's agent->payload impulses
            ``(Jx, Jy, angular)``; ``f = contact_impulse[:, :2] / dT``.
        other_contact_impulse ``[3]``: impulses on the payload from contacts with no agent
            (always 0 in the shipped scenes, which have no walls).
        friction_impulse ``[3]``: ground-friction impulse on the payload over the period.
        pivot_impulse ``[2]`` [N s]: the pin's reaction on the payload (zero when not pinned).
        t [s]: simulated time since reset.
        yaw_symmetry: the task's ``goal.yaw_symmetry`` (``error()`` reduces the yaw error by it).
    """
    payload_pos: np.ndarray
    payload_yaw: float
    payload_vel: np.ndarray
    payload_omega: float
    goal_pos: np.ndarray
    goal_yaw: float
    agent_pos: np.ndarray
    agent_yaw: np.ndarray
    agent_vel: np.ndarray
    agent_omega: np.ndarray
    f: np.ndarray
    tau: np.ndarray
    u: np.ndarray
    contact_impulse: np.ndarray
    other_contact_impulse: np.ndarray
    friction_impulse: np.ndarray
    pivot_impulse: np.ndarray
    t: float
    yaw_symmetry: int = 1

    @property
    def n_agents(self) -> int:
        return int(self.agent_pos.shape[0])

    def error(self) -> np.ndarray:
        """``e = [x - x*, y - y*, yaw_error(yaw, yaw*, yaw_symmetry)]`` ``[3]``
        (``observation.error``)."""
        return observation.error(self.payload_pos, self.payload_yaw, self.goal_pos,
                                 self.goal_yaw, self.yaw_symmetry)


def _wrap(a: float) -> float:
    """Scalar ``wrap_angle`` without numpy (hot path): (-pi, pi]."""
    w = math.fmod(a + math.pi, 2 * math.pi)
    if w < 0:
        w += 2 * math.pi
    w -= math.pi
    return w + 2 * math.pi if w <= -math.pi else w


def point_polygon_distance(p, verts) -> float:
    """Signed distance [m] from point ``p [2]`` to the convex CCW polygon ``verts [V, 2]``
    (negative inside)."""
    p = np.asarray(p, float)
    v = np.asarray(verts, float)
    a, b = v, np.roll(v, -1, 0)
    e = b - a
    t = np.clip(((p - a) * e).sum(1) / (e * e).sum(1), 0.0, 1.0)
    d = np.linalg.norm(a + t[:, None] * e - p, axis=1).min()
    inside = np.all(e[:, 0] * (p[1] - a[:, 1]) - e[:, 1] * (p[0] - a[:, 0]) >= 0)
    return -d if inside else d


class World:
    """One pymunk world of a task.

    Args:
        task: a ``Task`` or a task name/path for ``load_task``.
        n_agents: N; must lie in the task's ``n_range`` (default: the task's ``n_default``).
        seed: seed of the world's generator (initial states, randomisation).

    The world is ready after construction (it calls ``reset(seed)``); ``state`` holds the latest
    ``WorldState``.
    """

    def __init__(self, task, n_agents: Optional[int] = None, seed: Optional[int] = None):
        self.task: Task = task if isinstance(task, Task) else load_task(task)
        t = self.task
        self.n = t.team.check_n(t.team.n_default if n_agents is None else n_agents)
        self.dT = t.control.dT
        self.substeps = t.physics.substeps
        self.h = t.h
        self.rng = np.random.default_rng(seed)
        self._verts = t.payload.vertices_array
        self._umax = np.array([t.agent.v_max, t.agent.w_max])
        self._state: Optional[WorldState] = None
        self._pending = None
        self.reset(seed)

    # ------------------------------------------------------------------------------------------
    # episode set-up
    # ------------------------------------------------------------------------------------------
    def reset(self, seed: Optional[int] = None) -> WorldState:
        """Draw a new initial state (and payload parameters when randomisation is on) and rebuild
        the space. ``seed`` re-seeds the world's generator; None continues its stream.

        Raises:
            RuntimeError: no non-overlapping placement within ``spawn.max_tries`` draws.
        """
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        t, rng = self.task, self.rng
        pl = t.payload
        # payload parameters of this episode
        self.mass, self.moment = pl.mass, pl.moment
        self.ground_mu, self.contact_mu = pl.ground_friction, pl.contact_friction
        rd = t.randomization
        if rd.enabled:
            self.mass *= rng.uniform(*rd.mass_scale)
            self.moment *= rng.uniform(*rd.moment_scale)
            self.ground_mu *= rng.uniform(*rd.ground_friction_scale)
            self.contact_mu *= rng.uniform(*rd.contact_friction_scale)
        goal_pos = t.goal.pos.sample(rng)
        goal_yaw = t.goal.sample_yaw(rng) if t.goal.track_yaw else None
        ppos, pyaw, apos, ayaw = self._spawn()
        self.goal_pos = goal_pos
        self._goal_arr = np.array(goal_pos, dtype=float)
        self._goal_arr.flags.writeable = False
        self.goal_yaw = goal_yaw
        self._build(ppos, pyaw, apos, ayaw)
        self.t = 0.0
        self.state = self.current_state()
        return self.state

    def _spawn(self):
        t, rng, n = self.task, self.rng, self.n
        sp = t.spawn
        r = t.agent.radius
        gap_pa = r + sp.clearance
        gap_aa = 2 * r + sp.clearance
        draws = 0
        while draws < sp.max_tries:
            ppos = sp.payload_pos.sample(rng)
            pyaw = sp.payload_yaw.sample(rng)
            draws += 1
            c, s = math.cos(pyaw), math.sin(pyaw)
            world_verts = self._verts @ np.array([[c, s], [-s, c]]) + ppos
            apos = np.zeros((n, 2))
            ok = True
            for i in range(n):
                for _ in range(200):
                    if draws >= sp.max_tries:
                        break
                    q = sp.agent_pos.sample(rng)
                    draws += 1
                    if point_polygon_distance(q, world_verts) < gap_pa:
                        continue
                    if i and np.min(np.linalg.norm(apos[:i] - q, axis=1)) < gap_aa:
                        continue
                    apos[i] = q
                    break
                else:
                    ok = False      # agent i found no place: draw the payload anew
                    break
                if draws >= sp.max_tries:
                    ok = False
                    break
            if ok:
                ayaw = np.array([sp.agent_yaw.sample(rng) for _ in range(n)])
                return ppos, pyaw, apos, ayaw
        raise RuntimeError(f"{t.path}: no non-overlapping spawn of {n} agents within "
                           f"spawn.max_tries={sp.max_tries} draws")

    def _release_space(self) -> None:
        """Empty the previous episode's space before it is dropped. pymunk frees a space by
        iterating its constraints through Python callbacks; when the cyclic garbage collector
        frees that space together with its constraints, a constraint's own finaliser can run
        inside that iteration and chipmunk aborts the process (seen once in CI: "Fatal Python
        error: Aborted" in pymunk's spacefree/constraintfree during a reset). An empty space has
        nothing to iterate, and each constraint is then freed alone."""
        old = getattr(self, "space", None)
        if old is None:
            return
        objs = [*old.constraints, *old.shapes, *old.bodies]
        if objs:
            old.remove(*objs)
        self.space = None

    def _build(self, ppos, pyaw, apos, ayaw):
        """A new space with the payload at ``(ppos, pyaw)`` and ``self.n`` agents at
        ``(apos [N, 2], ayaw [N])``, all at rest (``reset`` and ``rebuild`` call it)."""
        self._release_space()
        self.space = self._new_space()
        self._add_payload(ppos, pyaw)
        self._add_ground_joints()
        self._add_agents(apos, ayaw)
        self._cache_handles()

    def _new_space(self) -> pymunk.Space:
        ph = self.task.physics
        space = pymunk.Space()
        space.gravity = (0.0, 0.0)
        space.damping = 1.0
        space.iterations = ph.iterations
        space.collision_slop = ph.collision_slop
        # Keep no arbiter of a pair that stopped touching: Chipmunk copies a cached arbiter's old
        # accumulated impulse into a contact that touches again but skips applying it (first
        # collision), so Arbiter.total_impulse would then over-report what the payload received
        # (seen as a momentum imbalance in tests/test_physics.py). Persistence 1 drops the
        # arbiter after one step without contact; warm starting of continuing contacts is kept.
        space.collision_persistence = 1
        return space

    def _friction_coefficients(self) -> tuple[float, float]:
        """(agent shape, payload shape) friction: pymunk multiplies the two shapes'
        coefficients, agent-agent = fa^2 and agent-payload = fa * fp; so fa = sqrt(mu_aa),
        fp = mu_ap / fa."""
        fa = math.sqrt(self.task.agent.friction)
        return fa, (self.contact_mu / fa if fa > 0 else 0.0)

    def _add_payload(self, ppos, pyaw) -> None:
        body = pymunk.Body(self.mass, self.moment)
        body.position = (float(ppos[0]), float(ppos[1]))
        body.angle = float(pyaw)
        shape = pymunk.Poly(body, [tuple(v) for v in self._verts], radius=0.0)
        shape.friction = self._friction_coefficients()[1]
        shape.elasticity = 0.0
        shape.collision_type = _PAYLOAD_TYPE
        self.space.add(body, shape)
        self.payload, self.payload_shape = body, shape

    def _add_ground_joints(self) -> None:
        """The ground probe and the payload's friction (and pin) joints (module docstring)."""
        pl, g, body = self.task.payload, self.task.physics.gravity, self.payload
        probe = pymunk.Body(PROBE_MASS, PROBE_MASS)
        anchor = pl.pin if pl.pin is not None else (0.0, 0.0)
        probe.position = (float(anchor[0]), float(anchor[1]))
        self.space.add(probe)
        self.probe = probe
        self._probe_home = (float(anchor[0]), float(anchor[1]))
        joints = []
        if pl.pin is None:
            lin = pymunk.PivotJoint(body, probe, (0, 0), (0, 0))
            lin.max_bias = 0.0
            lin.max_force = self.ground_mu * self.mass * g
            lin.collide_bodies = False
            joints.append(lin)
        else:
            pin = pymunk.PivotJoint(body, probe, (0, 0), (0, 0))
            pin.collide_bodies = False
            joints.append(pin)
        rot = pymunk.GearJoint(body, probe, 0.0, 1.0)
        rot.max_bias = 0.0
        rot.max_force = self.ground_mu * self.mass * g * pl.friction_radius
        rot.collide_bodies = False
        joints.append(rot)
        self.space.add(*joints)

    def _add_agents(self, apos, ayaw) -> None:
        """Each agent: a disc driven by a kinematic control body (module docstring)."""
        ag = self.task.agent
        fa = self._friction_coefficients()[0]
        self.agents, self.controls, self.drives, self.yaw_drives = [], [], [], []
        self._shape_index = {}
        for i in range(self.n):
            b = pymunk.Body(ag.mass, ag.moment)
            b.position = (float(apos[i, 0]), float(apos[i, 1]))
            b.angle = float(ayaw[i])
            c = pymunk.Circle(b, ag.radius)
            c.friction = fa
            c.elasticity = 0.0
            c.collision_type = _AGENT_TYPE
            ctl = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            ctl.position = b.position
            drive = pymunk.PivotJoint(ctl, b, (0, 0), (0, 0))
            drive.max_bias = 0.0
            drive.max_force = ag.drive_force
            yaw = pymunk.GearJoint(ctl, b, 0.0, 1.0)
            yaw.max_bias = 0.0
            yaw.max_force = ag.drive_torque
            self.space.add(b, c, ctl, drive, yaw)
            self.agents.append(b)
            self.controls.append(ctl)
            self.drives.append(drive)
            self.yaw_drives.append(yaw)
            self._shape_index[c] = i

    def _cache_handles(self) -> None:
        """Raw chipmunk handles for the hot loop (pymunk's property setters cost ~0.5 us each)
        and the pymunk.batch buffers of the arbiter and body records."""
        space, body, probe = self.space, self.payload, self.probe
        self._space_ptr = space._space
        self._payload_ptr = body._body
        self._probe_ptr = probe._body
        self._agent_ptrs = [b._body for b in self.agents]
        self._ctl_ptrs = [c._body for c in self.controls]
        self._drive_ptrs = [d._constraint for d in self.drives]
        self._payload_id = body.id
        ids = np.array([b.id for b in self.agents], dtype=np.uintp)
        self._agent_order = np.argsort(ids)
        self._agent_ids_sorted = ids[self._agent_order]
        # arbiter records appended after every sub-step (pymunk.batch, no Python per contact)
        self._arb_buf = pymunk.batch.Buffer()
        d = ffi.new("pmBatchedData *")
        d.fields = _ARB_FIELDS.value
        d.floatArray = self._arb_buf._float_arr
        d.intArray = self._arb_buf._int_arr
        self._arb_data = d
        self._arb_fn = ffi.addressof(lib, "pmSpaceArbiterIteratorFuncBatched")
        # rows of the agents in pymunk.batch's body records (native iteration order)
        self._body_buf = pymunk.batch.Buffer()
        pymunk.batch.get_space_bodies(space, _BF.BODY_ID, self._body_buf)
        order = list(np.frombuffer(self._body_buf.int_buf(), dtype=np.uintp))
        self._agent_rows = np.array([order.index(b.id) for b in self.agents], dtype=np.intp)
        self._payload_row = order.index(body.id)
        self._probe_row = order.index(probe.id)
        self._n_bodies = len(order)
        self._layout_key = (self._n_bodies, self._payload_row, self._probe_row,
                            tuple(self._agent_rows.tolist()))
        self._body_buf.clear()
        d = ffi.new("pmBatchedData *")
        d.fields = _BODY_FIELDS.value
        d.floatArray = self._body_buf._float_arr
        d.intArray = self._body_buf._int_arr
        self._body_data = d
        self._body_fn = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        lay = pymunk.batch.get_body_layout(_BODY_FIELDS)
        if lay.float_stride != 6 or lay[_BF.ANGLE] != (0, 1) or lay[_BF.POSITION] != (1, 2):
            raise ImportError(f"unexpected pymunk.batch body layout {lay.fields}")
        self._marks = np.zeros(self.substeps, dtype=np.int64)
        self._sub_pos = np.zeros((self.substeps, 2))

    def rebuild(self, agent_pos, agent_yaw, agent_vel=None) -> WorldState:
        """Replace the agents (a robot joins or leaves mid-episode): a new space with the agents
        at ``agent_pos [M, 2]``, ``agent_yaw [M]`` moving at ``agent_vel [M, 2]`` (default: at
        rest; their yaw rate is 0), the payload keeping its pose and twist, the goal, the
        episode's payload parameters, ``t`` and the generator unchanged. ``n`` becomes ``M``
        (not checked against the task's ``n_range``: the caller decides who may join).

        Returns:
            The new ``state`` (no contact, no command yet: ``current_state()``).
        """
        apos = np.asarray(agent_pos, float).reshape(-1, 2)
        ayaw = np.asarray(agent_yaw, float).reshape(-1)
        if len(ayaw) != len(apos):
            raise ValueError(f"rebuild: {len(apos)} positions but {len(ayaw)} yaws")
        avel = (np.zeros_like(apos) if agent_vel is None
                else np.asarray(agent_vel, float).reshape(-1, 2))
        pl = self.payload
        ppos, pyaw = np.array(pl.position), float(pl.angle)
        pvel, pw = tuple(pl.velocity), float(pl.angular_velocity)
        self.n = len(apos)
        self._build(ppos, pyaw, apos, ayaw)
        self.payload.velocity, self.payload.angular_velocity = pvel, pw
        for b, v in zip(self.agents, avel):
            b.velocity = (float(v[0]), float(v[1]))
        self.state = self.current_state()
        return self.state

    def current_state(self) -> WorldState:
        """A ``WorldState`` of the bodies as they are now, with the period quantities (contact
        and friction impulses, ``f``, ``tau``, ``u``) zero: the state a reset or ``rebuild``
        starts from. It does not change ``state``."""
        z = np.zeros
        return self._make_state(z((self.n, 3)), z(3), z(3), z(2), z((self.n, 2)))

    # ------------------------------------------------------------------------------------------
    # stepping
    # ------------------------------------------------------------------------------------------
    def clip(self, u) -> np.ndarray:
        """Clip commands ``u [N, 2]`` = ``(u_v [m/s], u_w [rad/s])`` to the task's limits.

        Raises:
            ValueError: wrong shape or a non-finite entry.
        """
        u = np.asarray(u, dtype=float)
        if u.shape != (self.n, 2):
            raise ValueError(f"u must have shape [{self.n}, 2], got {u.shape}")
        out = np.minimum(np.maximum(u, -self._umax), self._umax)
        if not np.isfinite(out).all():     # NaN survives min/max
            raise ValueError(f"non-finite command u={u.tolist()}")
        return out

    def _command(self, u: np.ndarray):
        """Place and spin the control bodies for commands ``u [N, 2]`` (see module docstring)."""
        L = lib
        getp, geta = L.cpBodyGetPosition, L.cpBodyGetAngle
        setp, seta, setv, setw = (L.cpBodySetPosition, L.cpBodySetAngle, L.cpBodySetVelocity,
                                  L.cpBodySetAngularVelocity)
        anchor = L.cpPivotJointSetAnchorA
        cos, sin = math.cos, math.sin
        for (v, w), b, ctl, drive in zip(u.tolist(), self._agent_ptrs, self._ctl_ptrs,
                                         self._drive_ptrs):
            pos = getp(b)
            px, py = pos.x, pos.y
            th = geta(b)
            c, s = cos(th), sin(th)
            seta(ctl, 0.0)
            if abs(w) * STRAIGHT_RADIUS <= abs(v):          # straight: translate
                setp(ctl, (px, py))
                setv(ctl, (v * c, v * s))
                setw(ctl, 0.0)
                anchor(drive, (0.0, 0.0))
            else:                                           # turn about the ICR
                R = v / w
                setp(ctl, (px - R * s, py + R * c))
                setv(ctl, (0.0, 0.0))
                setw(ctl, w)
                anchor(drive, (R * s, -R * c))

    def step(self, u, substep_hook: Optional[Callable[["World", int], None]] = None) -> WorldState:
        """Advance one control period ``dT`` with commands ``u [N, 2]`` (clipped).

        Args:
            u: ``(u_v [m/s], u_w [rad/s])`` per agent; clipped to ``|u_v| <= v_max``,
                ``|u_w| <= w_max``.
            substep_hook: optional ``hook(world, k)`` called after sub-step k (tests, figures).

        Returns:
            The new ``WorldState`` (also ``self.state``).
        """
        u = self.clip(u)
        self.advance(u, substep_hook)
        finish_batch([self], u[None])
        return self.state

    def advance(self, u: np.ndarray, substep_hook=None) -> None:
        """Run one control period with commands ``u [N, 2]`` that are already within the limits
        (``clip``), without reading its results: ``finish_batch(worlds, u[B])`` reads them for
        many worlds in one numpy pass and sets each world's ``state`` (``etcc_sim.env.BatchEnv``
        does this). ``step`` is ``clip`` + ``advance`` + ``finish_batch([self])``.

        Each sub-step records the space's arbiters and the payload's position; ``t`` grows by
        ``dT``."""
        self._command(u)
        L = lib
        pr = self._probe_ptr
        L.cpBodySetVelocity(pr, (0.0, 0.0))
        L.cpBodySetAngularVelocity(pr, 0.0)
        L.cpBodySetPosition(pr, self._probe_home)
        L.cpBodySetAngle(pr, 0.0)
        abuf = self._arb_buf
        abuf.clear()
        h = self.h
        sp, fn, data, pp = self._space_ptr, self._arb_fn, self._arb_data, self._payload_ptr
        iarr = abuf._int_arr
        step = L.cpSpaceStep   # pymunk's Space.step adds only deferred add/remove bookkeeping
        get = L.cpBodyGetPosition
        each = L.cpSpaceEachCachedArbiter
        marks, pos = [], []
        for k in range(self.substeps):
            step(sp, h)
            each(sp, fn, data)
            marks.append(iarr.num)
            pos.append(get(pp))
            if substep_hook is not None:
                substep_hook(self, k)
        self._marks[:] = marks
        self._sub_pos[:] = [(q.x, q.y) for q in pos]
        self.t += self.dT
        self._u = u

    @property
    def state(self) -> WorldState:
        """The latest ``WorldState`` (built on first access after a batched step)."""
        if self._state is None:
            batch, b = self._pending
            self._state = _state_from_batch(self, batch, b)
            self._pending = None
        return self._state

    @state.setter
    def state(self, value: WorldState):
        self._state = value
        self._pending = None

    def _make_state(self, acc, other, friction, pivot, u) -> WorldState:
        """A ``WorldState`` of the bodies' current state with the given period quantities."""
        R = self._read_bodies().copy()[None]
        batch = _batch_arrays([self], R, acc[None], np.asarray(other, float)[None],
                              np.asarray(friction, float)[None], np.asarray(pivot, float)[None],
                              np.asarray(u, float)[None])
        return _state_from_batch(self, batch, 0)

    def _read_bodies(self) -> np.ndarray:
        """All bodies' ``[angle, x, y, vx, vy, w]`` rows in native order ``[n_bodies, 6]``
        (a view of a reused buffer: copy it to keep it)."""
        buf = self._body_buf
        buf.clear()
        # what pymunk.batch.get_space_bodies does, with its request struct made once
        lib.cpSpaceEachBody(self._space_ptr, self._body_fn, self._body_data)
        return np.frombuffer(buf.float_buf(), dtype=np.float64).reshape(-1, 6)

    # ------------------------------------------------------------------------------------------
    def payload_momentum(self) -> np.ndarray:
        """``(m vx, m vy, I w)`` of the payload [N s, N s, N m s]."""
        v = self.payload.velocity
        return np.array([self.mass * v[0], self.mass * v[1],
                         self.moment * self.payload.angular_velocity])

    def payload_vertices(self) -> np.ndarray:
        """Payload polygon in the world frame ``[V, 2]`` [m]."""
        b = self.payload
        c, s = math.cos(b.angle), math.sin(b.angle)
        return self._verts @ np.array([[c, s], [-s, c]]) + np.array(b.position)


# ----------------------------------------------------------------------------------------------
# finishing a control period, batched over worlds (BatchEnv calls this for all its worlds)
# ----------------------------------------------------------------------------------------------
def _wrap_arr(a: np.ndarray) -> np.ndarray:
    w = np.mod(a + math.pi, 2 * math.pi) - math.pi
    w[w <= -math.pi] += 2 * math.pi
    return w


def _contact_sums_batch(worlds) -> tuple[np.ndarray, np.ndarray]:
    """Sum the period's arbiter records that touch each world's payload, per agent.

    Returns ``acc [B, N, 3]`` (impulse x, y and angular impulse about the payload's centre of
    mass at the record's sub-step) and ``other [B, 3]`` (contacts with no agent).
    """
    B, n, K = len(worlds), worlds[0].n, worlds[0].substeps
    acc = np.zeros((B * n, 3))
    other = np.zeros((B, 3))
    Is, Fs, counts = [], [], []
    for w in worlds:
        m = w._arb_buf._int_arr.num // 3
        counts.append(m)
        if m:
            Is.append(np.frombuffer(w._arb_buf.int_buf(), dtype=np.uintp))
            Fs.append(np.frombuffer(w._arb_buf.float_buf(), dtype=np.float64))
    if not Is:
        return acc.reshape(B, n, 3), other
    ints = np.concatenate(Is).reshape(-1, 3)
    F = np.concatenate(Fs).reshape(-1, 10)
    counts = np.array(counts)
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    wi = np.repeat(np.arange(B), counts)                         # world of each record
    pids = np.array([w._payload_id for w in worlds], dtype=np.uintp)[wi]
    a_is_p = ints[:, 0] == pids
    sel = a_is_p | (ints[:, 1] == pids)
    if not sel.any():
        return acc.reshape(B, n, 3), other
    # global sub-step index of each record (marks are cumulative record counts per sub-step)
    marks = (np.stack([w._marks for w in worlds]) // 3 + offsets[:, None]).ravel()
    sub = np.searchsorted(marks, np.arange(len(ints)), side="right")
    sub_pos = np.concatenate([w._sub_pos for w in worlds])       # [B * K, 2]
    ints, F, a_is_p, sub, wi = ints[sel], F[sel], a_is_p[sel], sub[sel], wi[sel]
    # total_impulse is what body A received; take the points on the payload's own surface
    J = np.where(a_is_p[:, None], F[:, 0:2], -F[:, 0:2])
    p1 = np.where(a_is_p[:, None], F[:, 2:4], F[:, 4:6])
    p2 = np.where(a_is_p[:, None], F[:, 6:8], F[:, 8:10])
    # a disc touches a convex polygon in one point; two-point records (none in the shipped
    # scenes) are approximated by the mid-point
    pt = np.where((ints[:, 2] >= 2)[:, None], 0.5 * (p1 + p2), p1)
    r = pt - sub_pos[np.minimum(sub, B * K - 1)]
    ang = r[:, 0] * J[:, 1] - r[:, 1] * J[:, 0]
    vals = np.concatenate([J, ang[:, None]], 1)
    oid = np.where(a_is_p, ints[:, 1], ints[:, 0])
    ids = np.concatenate([w._agent_ids_sorted for w in worlds])  # per world sorted
    order = np.concatenate([b * n + w._agent_order for b, w in enumerate(worlds)])
    srt = np.argsort(ids, kind="stable")
    ids, order = ids[srt], order[srt]
    k = np.minimum(np.searchsorted(ids, oid), len(ids) - 1)
    is_agent = ids[k] == oid
    np.add.at(acc, order[k[is_agent]], vals[is_agent])
    if not is_agent.all():
        np.add.at(other, wi[~is_agent], vals[~is_agent])
    return acc.reshape(B, n, 3), other


def _batch_arrays(worlds, R, acc, other, friction, pivot, u) -> dict:
    """Stacked state arrays of B worlds from their body rows ``R [B, n_bodies, 6]``."""
    w0 = worlds[0]
    A = R[:, w0._agent_rows]                                     # [B, N, 6]
    P = R[:, w0._payload_row]                                    # [B, 6]
    pyaw = _wrap_arr(P[:, 0].copy())
    goal_yaw = np.array([pyaw[b] if w.goal_yaw is None else w.goal_yaw
                         for b, w in enumerate(worlds)], dtype=float)
    dT = w0.dT
    return {
        "payload_pos": P[:, 1:3], "payload_yaw": pyaw, "payload_vel": P[:, 3:5],
        "payload_omega": P[:, 5], "goal_pos": np.stack([w._goal_arr for w in worlds]),
        "goal_yaw": goal_yaw, "agent_pos": A[:, :, 1:3], "agent_yaw": _wrap_arr(A[:, :, 0].copy()),
        "agent_vel": A[:, :, 3:5], "agent_omega": A[:, :, 5],
        "f": acc[:, :, :2] / dT, "tau": acc[:, :, 2] / dT, "u": u,
        "contact_impulse": acc, "other_contact_impulse": other, "friction_impulse": friction,
        "pivot_impulse": pivot, "t": np.array([w.t for w in worlds])}


def _state_from_batch(world, batch: dict, b: int) -> WorldState:
    g = {k: v[b] for k, v in batch.items()}
    return WorldState(
        payload_pos=g["payload_pos"], payload_yaw=float(g["payload_yaw"]),
        payload_vel=g["payload_vel"], payload_omega=float(g["payload_omega"]),
        goal_pos=g["goal_pos"], goal_yaw=float(g["goal_yaw"]), agent_pos=g["agent_pos"],
        agent_yaw=g["agent_yaw"], agent_vel=g["agent_vel"], agent_omega=g["agent_omega"],
        f=g["f"], tau=g["tau"], u=g["u"], contact_impulse=g["contact_impulse"],
        other_contact_impulse=g["other_contact_impulse"],
        friction_impulse=g["friction_impulse"], pivot_impulse=g["pivot_impulse"],
        t=float(g["t"]), yaw_symmetry=world.task.goal.yaw_symmetry)


def finish_batch(worlds, u) -> dict:
    """Read the control period that ``World.advance`` just ran in each of ``worlds``.

    All worlds must share task and N. Returns the stacked state arrays (``payload_pos [B, 2]``,
    ``agent_pos [B, N, 2]``, ``f [B, N, 2]``, ``tau [B, N]``, ... the ``WorldState`` fields with a
    leading B) and leaves each world's ``state`` to be built from them on first access.
    """
    B = len(worlds)
    w0 = worlds[0]
    key = w0._layout_key
    if any(w._layout_key != key for w in worlds):
        raise ValueError("finish_batch needs worlds built alike (same task and N)")
    R = np.stack([w._read_bodies() for w in worlds])             # [B, n_bodies, 6]
    acc, other = _contact_sums_batch(worlds)
    Q = R[:, w0._probe_row]
    # the probe received minus what the payload received from the ground
    ground = -Q[:, 3:6] * PROBE_MASS
    if w0.task.payload.pin is None:
        friction, pivot = ground, np.zeros((B, 2))
    else:
        friction = np.zeros((B, 3))
        friction[:, 2] = ground[:, 2]
        pivot = ground[:, :2].copy()
    batch = _batch_arrays(worlds, R, acc, other, friction, pivot, np.asarray(u, float))
    for b, w in enumerate(worlds):
        w._state = None
        w._pending = (batch, b)
    return batch
