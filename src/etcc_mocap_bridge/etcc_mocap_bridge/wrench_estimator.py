"""Contact wrench of each robot on the payload without a force sensor (ROS-free, numpy only).

TurtleBot3s measure no force, yet the policy observes ``f_i`` and ``tau_i``: the mean contact force
robot i applied to the payload over the last control period, and its torque about the payload's
centre of mass (what ``etcc_sim.physics`` reports from pymunk's contact impulses). This estimator
computes them from what the hardware has: mocap poses of the robots and the payload at the end of
each period, the payload's geometry and inertia from the task file, and each robot's commanded
velocity (its /<robot>/cmd_vel).

Model, one control period ``[t0, t1]`` (``dT``), everything in the world frame:

1. **Contact.** Robot i touches the payload when the distance from its centre to the payload
   polygon (pose at t1) is at most ``radius + contact_margin``. The contact point ``p_i`` is the
   polygon's closest point and ``n_i`` the outward normal there (from ``p_i`` to the robot centre);
   a robot pushes along ``-n_i``. Tangential (friction) contact forces are neglected.
2. **Drive model (robot side).** A differential drive tracks its commanded velocity with a
   bounded wheel force (``agents.drive_force``: the traction limit). The commanded mean velocity
   over the period is the unicycle's, from the yaw at t0 and the command ``(v, w)`` clipped to the
   limits; the actual mean velocity is the mocap displacement / dT. A robot whose deficit
   ``d = v_cmd - v_actual`` exceeds ``deficit_min`` and points into the payload (``d . -n > 0``) is
   *blocked*: its drive is saturated, so it pushes with ``drive_force`` (the normal component
   ``drive_force * (d/|d|) . -n``). In the simulator a robot slowed by the payload at all pushes
   with the saturated drive all period (8.5 N mean at any deficit, 8.6 N limit), so the force does
   not scale with the deficit. A blocked robot that does not touch the payload but touches a
   touching robot (two robots in a row) pushes through it: its drive force is added to that
   robot's.
3. **Payload side.** A robot that keeps up with its command (not blocked) may still push, with
   an unknown force below the limit: the payload's motion tells how much. Newton-Euler with the
   task's mass, moment and Coulomb ground friction (kinetic, at the limit, whenever the payload
   moves; the static friction of a resting payload is unknown, so its rows are dropped):
   ``sum_i f_i = M a + mu M g v/|v|``, ``sum_i tau_i = I alpha + mu M g r_eff sign(omega)``, with
   velocity and acceleration from a quadratic fitted to the payload's last ``payload_window``
   poses.
   For a pinned payload (rotation task) the pin takes the linear part: only the torque row holds.
4. **Combination.** The normal force magnitudes ``F_i >= 0`` (at most ``force_cap``) of the
   touching robots minimise ``w_payload |A F - W|^2 + w_drive sum_blocked (F_i - F_drive_i)^2 +
   ridge |F|^2`` (``A``: each push's contribution to the payload's wrench; the torque row is
   divided by the payload's bounding radius so that the rows have the same units), solved by
   projected coordinate descent (a few robots; exact enough in 50 sweeps). Then ``f_i = -F_i n_i``
   and ``tau_i = (p_i - c) x f_i`` about the payload's centre ``c``.

Assumptions, and where they fail: the payload's mass, moment and friction are the task file's
(randomised payloads are off by up to +-20 % / +-30 %); no wall or other body touches the payload;
a robot blocked by another robot rather than by the payload (a chain of two) is attributed to the
payload; robot-robot pushing through the payload is not modelled; the acceleration lags by half a
period. Its error against the simulator's true wrench is measured by
``python -m etcc_mocap_bridge.estimator_eval`` (benchmarks/wrench_estimator.md).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional, Sequence, Tuple

import numpy as np

__all__ = ["EstimatorParams", "WrenchEstimator", "closest_point"]


@dataclass(frozen=True)
class EstimatorParams:
    """Tunables (reasons beside each default; chosen on seeds >= 1000 of both tasks, never on the
    evaluation seeds).

    Attributes:
        contact_margin: [m] gap below which a robot counts as touching: 5 mm, above the
            simulator's 2 mm collision slop and within mocap's ~1 mm noise.
        deficit_min: [m/s] velocity deficit below which a robot is not blocked (mocap noise of a
            1 mm pose difference over 0.1 s is 0.01 m/s).
        deficit_floor: [m/s] lower bound of |v_cmd| in the blocked fraction (a robot commanded
            almost nothing is not made to push with the full drive).
        w_drive, w_payload, ridge: weights of the drive prior, the payload's Newton-Euler rows
            and the regulariser (N^-2).
        moving_lin, moving_ang: [m/s], [rad/s] below these the payload counts as resting (static
            friction unknown: the payload rows are not used); above the velocity noise of
            0.5 mm / 0.2 deg mocap noise at 10 Hz.
        force_cap_scale: F_i <= force_cap_scale * drive_force.
        use_payload: use the payload's dynamics (step 3); False: drive model only.
        saturated: a blocked robot pushes with the full drive force (True: what the simulator
            showed, a robot slowed by the payload is saturated all period), or with the blocked
            fraction of the period (False).
        chain: a blocked robot that touches a touching robot but not the payload pushes through
            it (adds its drive force, projected, to that robot's).
        payload_window: poses of the payload in the quadratic fit of its velocity and
            acceleration (3: plain differences; 5 halves the noise at a lag of one period).
    """
    contact_margin: float = 0.005
    deficit_min: float = 0.01
    deficit_floor: float = 0.05
    w_drive: float = 1.0
    w_payload: float = 3.0
    ridge: float = 1e-3
    moving_lin: float = 0.01
    moving_ang: float = 0.03
    force_cap_scale: float = 1.5
    use_payload: bool = True
    saturated: bool = True
    payload_window: int = 5
    chain: bool = True


def closest_point(p: np.ndarray, verts: np.ndarray) -> Tuple[np.ndarray, float, np.ndarray]:
    """Closest point of the convex CCW polygon ``verts [V, 2]`` (its boundary) to ``p [2]``, the
    signed distance (negative inside) and the outward unit normal there."""
    a, b = verts, np.roll(verts, -1, 0)
    e = b - a
    t = np.clip(((p - a) * e).sum(1) / (e * e).sum(1), 0.0, 1.0)
    q = a + t[:, None] * e
    d = np.linalg.norm(q - p, axis=1)
    k = int(np.argmin(d))
    inside = bool(np.all(e[:, 0] * (p[1] - a[:, 1]) - e[:, 1] * (p[0] - a[:, 0]) >= 0))
    if d[k] > 1e-9:
        n = (p - q[k]) / d[k]
        if inside:
            n = -n
    else:  # on the boundary: the edge's outward normal
        n = np.array([e[k, 1], -e[k, 0]]) / np.linalg.norm(e[k])
    return q[k], (-d[k] if inside else d[k]), n


def _box_lsq(H: np.ndarray, g: np.ndarray, hi: float, sweeps: int = 50) -> np.ndarray:
    """argmin_x 0.5 x'Hx - g'x subject to 0 <= x <= hi (projected coordinate descent; H is
    positive definite thanks to the ridge)."""
    n = len(g)
    x = np.zeros(n)
    for _ in range(sweeps):
        for j in range(n):
            r = g[j] - H[j] @ x + H[j, j] * x[j]
            x[j] = min(max(r / H[j, j], 0.0), hi)
    return x


class WrenchEstimator:
    """Per-period estimator for N robots of a task (``etcc_agent.core.task.Task``).

    Call :meth:`update` once per control period with the poses at its end and the commands that
    were in force during it; it returns ``f [N, 2]``, ``tau [N]`` (zeros in the first period and
    for robots without a pose) and per-robot diagnostics.
    """

    def __init__(self, task, n_agents: int, params: Optional[EstimatorParams] = None, **overrides):
        self.task = task
        self.n = int(n_agents)
        self.p = replace(params or EstimatorParams(), **overrides)
        ag, pl = task.agent, task.payload
        self.radius = ag.radius
        self.drive_force = ag.drive_force
        self.v_max, self.w_max = ag.v_max, ag.w_max
        self.mass, self.moment = pl.mass, pl.moment
        self.pinned = pl.pin is not None
        g = task.physics.gravity
        self.f_fric = pl.ground_friction * pl.mass * g
        self.t_fric = pl.ground_friction * pl.mass * g * pl.friction_radius
        self.verts = pl.vertices_array
        self.length = pl.bounding_radius
        self.dT_default = task.control.dT
        self.reset()

    def reset(self) -> None:
        self._prev = None          # (t, payload [3], robots [N, 3] (nan where missing))
        self._phist = []           # the payload's last poses: (t, x, y, unwrapped yaw)

    def payload_polygon(self, x: float, y: float, yaw: float) -> np.ndarray:
        c, s = np.cos(yaw), np.sin(yaw)
        return self.verts @ np.array([[c, s], [-s, c]]) + np.array([x, y])

    def _payload_motion(self, dT: float):
        """The payload's velocity at the middle of the last period and its acceleration, from a
        quadratic fitted to the last ``payload_window`` poses (3 poses: exactly the mean velocity of
        the last period and the difference of the last two mean velocities / dT)."""
        h = np.array(self._phist)
        x = h[:, 0] - h[-1, 0]
        v_last = (h[-1, 1:] - h[-2, 1:]) / dT
        if len(h) < 3:
            return v_last, None
        A = np.stack([np.ones_like(x), x, x * x], 1)
        coef, *_ = np.linalg.lstsq(A, h[:, 1:], rcond=None)
        tm = -0.5 * dT
        return coef[1] + 2 * coef[2] * tm, 2 * coef[2]

    def _cmd_velocity(self, v: float, w: float, yaw0: float, dT: float) -> np.ndarray:
        v = float(np.clip(v, -self.v_max, self.v_max))
        w = float(np.clip(w, -self.w_max, self.w_max))
        if abs(w * dT) < 1e-6:
            return v * np.array([np.cos(yaw0), np.sin(yaw0)])
        y1 = yaw0 + w * dT
        return v * np.array([np.sin(y1) - np.sin(yaw0), np.cos(yaw0) - np.cos(y1)]) / (w * dT)

    def update(self, t: float, payload: Sequence[float], robots, commands):
        """One period ending at ``t`` [s].

        Args:
            payload: ``(x, y, yaw)`` of the payload at ``t`` (NaN: no pose; this period and
                the next return zeros, as the first one does).
            robots: ``[N, 3]`` ``(x, y, yaw)`` per robot at ``t`` (a row of NaN: no pose).
            commands: ``[N, 2]`` ``(v, w)`` in force during the period (NaN: unknown -> 0).

        Returns:
            ``(f [N, 2], tau [N], info)`` with ``info`` a dict of per-robot arrays: ``touching``,
            ``blocked``, ``gap`` [m] and ``F_drive`` [N].
        """
        P = np.asarray(payload, float).reshape(3)
        R = np.asarray(robots, float).reshape(self.n, 3)
        U = np.nan_to_num(np.asarray(commands, float).reshape(self.n, 2))
        f = np.zeros((self.n, 2))
        tau = np.zeros(self.n)
        info = {"touching": np.zeros(self.n, bool), "blocked": np.zeros(self.n, bool),
                "gap": np.full(self.n, np.nan), "F_drive": np.zeros(self.n)}
        period = self._advance(float(t), P, R)
        if period is None:
            return f, tau, info
        R0, dT = period
        pvel, acc = self._payload_motion(dT)
        contacts = self._contacts(P, R, U, R0, dT, info)                 # 1. and 2.
        if self.p.chain:
            self._chain(R, U, R0, dT, info, contacts)
        idx = contacts[0]
        if not idx:
            return f, tau, info
        F, push, torque_arm = self._solve(contacts, pvel, acc)          # 3. and 4.
        for k, i in enumerate(idx):
            f[i] = F[k] * push[k]
            tau[i] = F[k] * torque_arm[k]
        return f, tau, info

    def _advance(self, t: float, P: np.ndarray, R: np.ndarray):
        """Start a period: ``(robot poses at its start [N, 3], dT)``, with the payload's pose
        history extended (yaw unwrapped), or None in the first period, without a payload pose
        at its end or at its start (as in the first period), or after a gap in the data (the
        history starts again)."""
        prev, self._prev = self._prev, (t, P.copy(), R.copy())
        if prev is None or not np.isfinite(P).all() or not np.isfinite(prev[1]).all():
            self._phist = [] if not np.isfinite(P).all() else [(t, P[0], P[1], P[2])]
            return None
        dT = t - prev[0]
        if not 0.2 * self.dT_default < dT < 5.0 * self.dT_default:
            self._phist = [(t, P[0], P[1], P[2])]   # a gap in the data: start again
            return None
        h = self._phist
        yaw_u = h[-1][3] + (P[2] - h[-1][3] + np.pi) % (2 * np.pi) - np.pi if h else P[2]
        h.append((t, P[0], P[1], yaw_u))
        del h[:-max(3, self.p.payload_window)]
        return prev[2], dT

    def _contacts(self, P, R, U, R0, dT: float, info: dict):
        """The touching robots (steps 1 and 2): ``(idx, normals, levers, F_drive, blocked)``,
        lists over them of the robot index, the outward normal at the contact, the contact's
        lever from the payload's centre, the drive force's normal component and whether it is
        blocked; ``info`` filled in."""
        p = self.p
        poly = self.payload_polygon(*P)
        centre = P[:2]
        idx, normals, levers, F_drive, blocked = [], [], [], [], []
        for i in range(self.n):
            if not (np.isfinite(R[i]).all() and np.isfinite(R0[i]).all()):
                continue
            q, dist, n = closest_point(R[i, :2], poly)
            gap = dist - self.radius
            info["gap"][i] = gap
            if gap > p.contact_margin:
                continue
            info["touching"][i] = True
            v_cmd = self._cmd_velocity(U[i, 0], U[i, 1], R0[i][2], dT)
            v_act = (R[i, :2] - R0[i][:2]) / dT
            d = v_cmd - v_act
            dn = float(d @ -n)
            Fd = 0.0
            is_blocked = np.linalg.norm(d) > p.deficit_min and dn > 0.0
            if is_blocked:
                phi = 1.0 if p.saturated else \
                    min(1.0, np.linalg.norm(d) / max(np.linalg.norm(v_cmd), p.deficit_floor))
                Fd = self.drive_force * phi * dn / np.linalg.norm(d)   # its normal component
            info["blocked"][i] = is_blocked
            info["F_drive"][i] = Fd
            idx.append(i)
            normals.append(n)
            levers.append(q - centre)
            F_drive.append(Fd)
            blocked.append(is_blocked)
        return idx, normals, levers, F_drive, blocked

    def _chain(self, R, U, R0, dT: float, info: dict, contacts) -> None:
        """A blocked robot that touches no payload but a touching robot pushes through it: its
        drive force (projected) is added to that robot's (``contacts`` and ``info`` updated)."""
        p = self.p
        idx, normals, _, F_drive, blocked = contacts
        for j in range(self.n):
            if info["touching"][j] or not np.isfinite(info["gap"][j]):
                continue
            v_cmd = self._cmd_velocity(U[j, 0], U[j, 1], R0[j][2], dT)
            d = v_cmd - (R[j, :2] - R0[j][:2]) / dT
            if np.linalg.norm(d) <= p.deficit_min:
                continue
            for k, i in enumerate(idx):
                u = R[i, :2] - R[j, :2]
                dist = np.linalg.norm(u)
                if dist <= 2 * self.radius + p.contact_margin and d @ u > 0:
                    dn = (float(d @ u) / (np.linalg.norm(d) * dist)
                          * float(u @ -normals[k]) / dist)
                    if dn > 0:
                        F_drive[k] += self.drive_force * dn
                        blocked[k] = True
                        info["F_drive"][i] = F_drive[k]
                        info["blocked"][i] = True
                    break

    def _solve(self, contacts, pvel, acc):
        """Steps 3 and 4: the normal force magnitudes ``F [m]`` of the touching robots from the
        drive prior and the payload's Newton-Euler rows, with their unit push directions
        ``[m, 2]`` and torque per unit force ``[m]``."""
        p = self.p
        idx, normals, levers, F_drive, blocked = contacts
        m = len(idx)
        L = np.array(levers)
        push = -np.array(normals)                             # unit push directions [m, 2]
        torque_arm = L[:, 0] * push[:, 1] - L[:, 1] * push[:, 0]   # tau per unit force
        H = p.ridge * np.eye(m)
        g = np.zeros(m)
        for k in range(m):                                    # drive prior of blocked robots
            if blocked[k]:
                H[k, k] += p.w_drive
                g[k] += p.w_drive * F_drive[k]
        if p.use_payload and acc is not None:
            rows = self._payload_rows(push, torque_arm, pvel, acc)
            if rows is not None:
                A, b = rows
                H += p.w_payload * A.T @ A
                g += p.w_payload * A.T @ b
        return _box_lsq(H, g, p.force_cap_scale * self.drive_force), push, torque_arm

    def _payload_rows(self, push, torque_arm, pvel, acc):
        """The payload's Newton-Euler rows ``(A, b)`` (torque row divided by the bounding radius),
        only those whose kinetic friction is known (the payload moves), or None."""
        p = self.p
        rows, rhs = [], []
        omega = pvel[2]
        if abs(omega) > p.moving_ang:
            rows.append(torque_arm / self.length)
            rhs.append((self.moment * acc[2] + self.t_fric * np.sign(omega)) / self.length)
        if not self.pinned:
            speed = float(np.hypot(pvel[0], pvel[1]))
            if speed > p.moving_lin:
                fr = self.f_fric * pvel[:2] / speed
                rows += [push[:, 0], push[:, 1]]
                rhs += [self.mass * acc[0] + fr[0], self.mass * acc[1] + fr[1]]
        return (np.array(rows), np.array(rhs)) if rows else None
