"""Scripted pushing controllers (no learning): the baseline and bring-up stand-in for policies.

``ScriptedController(task)`` maps what one agent observes -- the payload's pose, the goal and its
own pose -- to an action ``(u_v [m/s], u_w [rad/s], alpha)``. It is stateless and decentralised:
every agent runs the same rule on its own observation, with no knowledge of the other agents, so
it can run in each robot's node as well as vectorised over ``[B, N]`` in the simulator.

Rotation task (bar pinned at its centre). With ``s = sign(goal_yaw - yaw)`` the direction to turn,
a push normal to the bar at axial coordinate ``rho`` (along the bar's +x axis) turns it the right
way if it is applied on the head half (``rho > 0``) from the side ``-s`` of the bar's normal, or on
the tail half (``rho < 0``) from the side ``+s``: two diagonal "pushing quadrants" in the bar frame.
Each agent picks the quadrant with the shorter path (straight along its side of the bar, or around
the tip when it is on the other side), a pushing point at its own axial coordinate clipped into
``[rho_min, rho_max]`` (agents spread out along the bar by themselves), approaches it along a
vector field that converges on the bar normal, and pushes along the normal. Agents in the bar's
sweep (the other two quadrants) veer away from the bar while they leave. Within ``stop_deg`` of
the goal every agent stops; the bar's ground friction stops the bar within a degree.

Transport task (free triangle). The pushing edge is the one whose inward normal is closest to the
goal direction; the agents push it at the foot of the perpendicular from the centroid (no torque),
shifted ``±lateral`` along the edge to each agent's own side, the one whose torque turns the edge
normal towards the goal at full speed and the other slower. When no edge normal is within
``turn_deg`` of the goal direction they first turn the payload, each pushing at the point of some
edge whose lever ``turn_lever`` turns it the right way. An agent not yet in front of its pushing
point orbits the payload at a safe radius towards it. This needs the payload's yaw: with
``track_yaw: false`` pass the payload's yaw as the goal yaw (``WorldState`` does).

``alpha`` is ``+1`` (always ask for estimates) unless given. Vectorised: agent arrays ``[..., 2]``
/ ``[...]``; payload and goal arrays broadcast (a payload ``[..., 2]`` with agents
``[..., N, 2]`` is broadcast over N automatically).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .geometry import wrap_angle
from .observation import OBS_INDEX, yaw_error

__all__ = ["ScriptedController", "ScriptedParams", "AgreeingRotationTeacher", "AgreeParams"]


@dataclass(frozen=True)
class ScriptedParams:
    """Gains and geometry margins (reasons beside each default).

    Attributes:
        k_heading: yaw-rate gain [1/s] on the heading error; 3/s turns 90 deg in about 0.5 s
            (saturating at w_max) without oscillating at the 0.1 s control period.
        reverse: allow driving backwards (the agent is a disc: it pushes equally with its back),
            which halves the turning before a push.
        rho_min, rho_max: band of pushing points along the bar [m] from the pin. 0.45 m keeps
            the torque of one agent (8.6 N * 0.45 = 3.9 N m) useful; 0.95 m stays 0.1 m inside the
            1.045 m tip so the contact does not slide off as the bar turns.
        standoff: clearance [m] from the bar when going around a tip; larger than the tip's sweep
            margin (the agent's radius 0.1 + 0.12) so it is not clipped by the turning bar.
        push_bias: extra normal component [m] of the approach field, so that an agent at its
            pushing point still drives into the bar.
        k_tangent: weight of the axial error in the approach field [-].
        escape: how strongly [-] an agent in the bar's sweep veers away from the bar.
        stop_deg: stop within this yaw error [deg]; the bar overshoots < 1 deg (friction).
        slow_deg: below this yaw error [deg] push at reduced speed (>= 30 % of v_max).
        orbit_margin: transport: orbit radius beyond the payload's bounding circle [m].
        lateral: transport: offset [m] of each pushing agent from the torque-free point along
            the pushing edge, to its own side (two agents side by side; their torques cancel).
        turn_deg: transport: above this angle between the pushing edge's normal and the goal
            direction [deg], push off-centre to turn the payload first.
        turn_lever: transport: offset [m] of that push from the torque-free point: one agent's
            8.6 N there (3.4 N m) exceeds the payload's friction torque (2.1 N m).
        goal_tol: transport: stop within this distance of the goal [m].
    """
    k_heading: float = 3.0
    reverse: bool = True
    rho_min: float = 0.45
    rho_max: float = 0.95
    standoff: float = 0.12
    push_bias: float = 0.08
    k_tangent: float = 2.0
    escape: float = 1.0
    stop_deg: float = 2.0
    slow_deg: float = 12.0
    orbit_margin: float = 0.15
    lateral: float = 0.15
    turn_deg: float = 50.0
    turn_lever: float = 0.4
    goal_tol: float = 0.03


def _from_obs(obs, goal_pos, goal_yaw):
    """``(obs, goal_pos, goal_yaw, payload_pos, payload_yaw)`` as float arrays, the goal given an
    agent axis where it lacks the one of ``obs [..., N, 12]``; the payload's pose is ``e + goal``
    (what a decentralised controller of one agent's ``o_i`` knows)."""
    obs = np.asarray(obs, dtype=float)
    gp = np.asarray(goal_pos, dtype=float)
    gy = np.asarray(goal_yaw, dtype=float)
    if gp.ndim == obs.ndim - 1 and gp.ndim >= 2:
        gp = gp[..., None, :]
    if gy.ndim == obs.ndim - 2 and gy.ndim >= 1:
        gy = gy[..., None]
    return obs, gp, gy, obs[..., 0:2] + gp, obs[..., OBS_INDEX["e_yaw"]] + gy


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.maximum(n, 1e-12)


def _dot(a, b):
    return (a * b).sum(-1)


class ScriptedController:
    """Stateless pushing controller of a task (see the module docstring).

    Args:
        task: a ``Task`` (``etcc_agent.core.task``).
        params: ``ScriptedParams`` (defaults if None); keyword overrides are applied on top.
    """

    def __init__(self, task, params: ScriptedParams | None = None, **overrides):
        self.task = task
        self.p = replace(params or ScriptedParams(), **overrides)
        self.v_max = task.agent.v_max
        self.w_max = task.agent.w_max
        self.r = task.agent.radius
        self.pinned = task.payload.pin is not None
        self.sym = task.goal.yaw_symmetry
        v = task.payload.vertices_array
        if self.pinned:
            self.half_len = float(v[:, 0].max())
            self.half_width = float(v[:, 1].max())
        self.bound = task.payload.bounding_radius
        self._verts = v

    # ------------------------------------------------------------------------------------------
    def act_obs(self, obs, goal_pos, goal_yaw, alpha=1.0) -> np.ndarray:
        """Action from observations ``obs [..., 12]`` (``observation.OBS_LAYOUT``) and the goal.

        The payload pose is recovered as ``e + goal``. ``goal_pos`` ``[..., 2]`` and ``goal_yaw``
        ``[...]`` may lack the agent axis of ``obs`` (they are broadcast over it).

        Returns:
            ``[..., 3]`` = ``(u_v, u_w, alpha)``.
        """
        obs, gp, gy, ppos, pyaw = _from_obs(obs, goal_pos, goal_yaw)
        return self.act(ppos, pyaw, gp, gy, obs[..., 6:8], obs[..., 8], alpha=alpha)

    def act(self, payload_pos, payload_yaw, goal_pos, goal_yaw, agent_pos, agent_yaw,
            alpha=1.0) -> np.ndarray:
        """Action of each agent.

        Args:
            payload_pos ``[..., 2]`` [m], payload_yaw ``[...]`` [rad], goal_pos ``[..., 2]``,
            goal_yaw ``[...]``: broadcast against the agents (an extra agent axis is added when
            the agents have one more dimension).
            agent_pos ``[..., 2]`` [m], agent_yaw ``[...]`` [rad].
            alpha: communication input(s) to return, broadcast to ``[...]``.

        Returns:
            float ``[..., 3]`` = ``(u_v [m/s], u_w [rad/s], alpha)`` within the task's limits.
        """
        ap = np.asarray(agent_pos, dtype=float)
        ay = np.asarray(agent_yaw, dtype=float)
        pp = np.asarray(payload_pos, dtype=float)
        py = np.asarray(payload_yaw, dtype=float)
        gp = np.asarray(goal_pos, dtype=float)
        gy = np.asarray(goal_yaw, dtype=float)
        if pp.ndim == ap.ndim - 1 and pp.ndim >= 2:
            pp = pp[..., None, :]
        if gp.ndim == ap.ndim - 1 and gp.ndim >= 2:
            gp = gp[..., None, :]
        if py.ndim == ay.ndim - 1 and py.ndim >= 1:
            py = py[..., None]
        if gy.ndim == ay.ndim - 1 and gy.ndim >= 1:
            gy = gy[..., None]
        if self.pinned:
            direction, speed = self._rotation(pp, py, gy, ap)
        else:
            direction, speed = self._transport(pp, py, gp, ap)
        u = self._track(direction, speed, ay)
        a = np.broadcast_to(np.asarray(alpha, dtype=float), u.shape[:-1])
        return np.concatenate([u, a[..., None]], -1)

    # ------------------------------------------------------------------------------------------
    def _track(self, direction, speed, yaw):
        """Unicycle commands that drive along unit ``direction [..., 2]`` at ``speed [...]``."""
        p = self.p
        want = np.arctan2(direction[..., 1], direction[..., 0])
        err_f = wrap_angle(want - yaw)
        err = np.asarray(err_f)
        sign = np.ones_like(err)
        if p.reverse:
            err_b = wrap_angle(want + np.pi - yaw)
            back = np.abs(err_b) < np.abs(err_f)
            err = np.where(back, err_b, err_f)
            sign = np.where(back, -1.0, 1.0)
        w = np.clip(p.k_heading * err, -self.w_max, self.w_max)
        c = np.cos(err)
        v = sign * speed * np.where(c > 0, c * c, 0.0)
        return np.stack([np.clip(v, -self.v_max, self.v_max), w], -1)

    def _rotation(self, pp, pyaw, gyaw, ap, turn=None):
        """Directions and speeds of the rotation pushers; ``turn [...]`` (+1 CCW, -1 CW) per
        agent, or None: ``-sign(e_yaw)``, towards the goal (with ``yaw_symmetry: 2`` the nearer
        end of the axis)."""
        p = self.p
        L, W, r = self.half_len, self.half_width, self.r
        e = np.asarray(yaw_error(pyaw, gyaw, self.sym))
        s = np.where(e > 0, -1.0, 1.0) if turn is None else np.asarray(turn, float)
        ax = np.stack([np.cos(pyaw), np.sin(pyaw)], -1)        # bar axis
        nm = np.stack([-np.sin(pyaw), np.cos(pyaw)], -1)       # bar normal
        rel = ap - pp
        rho = _dot(rel, ax)
        mu = _dot(rel, nm)
        touch = W + r                                           # |mu| of a touching agent
        far = L + r + p.standoff                               # axial distance past a tip

        best_cost = None
        for h in (1.0, -1.0):
            side = -s * h                                        # required sign of mu
            rho_t = h * np.clip(h * rho, p.rho_min, p.rho_max)
            q = pp + rho_t[..., None] * ax + (side * touch)[..., None] * nm
            same = np.sign(mu) == side
            tip = pp + (h * far) * ax
            around = np.linalg.norm(ap - tip, axis=-1) + np.linalg.norm(tip - q, axis=-1)
            cost = np.where(same, np.linalg.norm(ap - q, axis=-1), around)
            cost = cost - 0.1 * (np.sign(rho) == h)             # mild preference: stay in half
            if best_cost is None:
                best_cost, H, SIDE, Q = cost, np.full_like(cost, h), side, q
                RHO_T = rho_t
            else:
                pick = cost < best_cost
                best_cost = np.where(pick, cost, best_cost)
                H = np.where(pick, h, H)
                SIDE = np.where(pick, side, SIDE)
                Q = np.where(pick[..., None], q, Q)
                RHO_T = np.where(pick, rho_t, RHO_T)
        push = (-SIDE)[..., None] * nm                          # push direction (unit)
        side_ok = np.sign(mu) == SIDE
        gap = np.abs(mu) - touch                                # >= 0 when not penetrating
        beyond = H * rho > L + 0.5 * r                          # past the chosen tip

        # 1. beside the chosen half, on the pushing side: converge on the bar normal at the
        #    pushing point and push
        field = (p.k_tangent * (RHO_T - rho))[..., None] * ax \
            + (np.maximum(gap, 0.0) + p.push_bias)[..., None] * push
        # 2. past the tip: on the pushing side turn in behind the bar's end, on the other side
        #    first swing out to a point past the tip (outside the bar's sweep), slightly towards
        #    the pushing side
        behind_tip = pp + (H * (L - 0.05))[..., None] * ax \
            + (SIDE * (touch + p.standoff))[..., None] * nm
        swing = pp + (H * far)[..., None] * ax + (SIDE * 0.5 * touch)[..., None] * nm
        past = np.where(side_ok[..., None], behind_tip, swing) - ap
        # 3. on the wrong side of the bar: head for the tip, veering away from the bar while in
        #    its reach (the bar sweeps towards this side)
        tip = pp + (H * far)[..., None] * ax
        away = np.where(mu >= 0, 1.0, -1.0)[..., None] * nm
        near = (np.abs(rho) < L + r) & (np.abs(mu) < touch + p.standoff)
        around = _unit(tip - ap) + (p.escape * near)[..., None] * away
        direction = np.where(beyond[..., None], _unit(past),
                             np.where(side_ok[..., None], _unit(field), _unit(around)))

        err_deg = np.degrees(np.abs(e))
        speed = self.v_max * np.clip(err_deg / p.slow_deg, 0.3, 1.0)
        speed = np.where(err_deg < p.stop_deg, 0.0, speed)
        return direction, speed

    def _transport(self, pp, pyaw, gp, ap):
        """Push the free polygon towards the goal.

        The edge whose inward normal is best aligned with the goal direction is the pushing edge;
        the pushing point is the foot of the perpendicular from the centroid on it (a push there
        along the normal has no torque), shifted by ``±lateral`` along the edge to the agent's own
        side so that two agents push side by side. When the edge normal is more than
        ``turn_deg`` off the goal direction, the agents push near the edge's end that turns the
        payload the right way instead (one agent alone cannot slide the payload, 8.6 N < 9.8 N,
        but it can turn it). An agent not yet behind its pushing point orbits the payload at a
        safe radius towards it.
        """
        p = self.p
        r = self.r
        to_goal = gp - pp
        dist = np.linalg.norm(to_goal, axis=-1)
        g = _unit(to_goal)
        c, s_ = np.cos(pyaw), np.sin(pyaw)
        V = self._verts                                          # [E, 2] body frame
        Vn = np.roll(V, -1, 0)
        # world-frame edge data, shape [..., E, 2]
        def world(v):
            return np.stack([c[..., None] * v[:, 0] - s_[..., None] * v[:, 1],
                             s_[..., None] * v[:, 0] + c[..., None] * v[:, 1]], -1)
        lead = np.broadcast_shapes(ap.shape[:-1], pp.shape[:-1], np.shape(pyaw))
        A = np.broadcast_to(world(V), lead + V.shape)
        Bv = np.broadcast_to(world(Vn), lead + V.shape)
        pp = np.broadcast_to(pp, lead + (2,))
        g = np.broadcast_to(g, lead + (2,))
        dist = np.broadcast_to(dist, lead)
        T = _unit(Bv - A)                                        # edge direction (CCW)
        Nout = np.stack([T[..., 1], -T[..., 0]], -1)             # outward normal
        Lk = np.linalg.norm(Bv - A, axis=-1)                     # edge lengths [..., E]
        foot_t = -_dot(A, T)                                     # centroid's projection on edge
        push_k = -Nout
        # signed angle from each edge's push direction to the goal direction
        dk = np.arctan2(push_k[..., 0] * g[..., None, 1] - push_k[..., 1] * g[..., None, 0],
                        _dot(push_k, g[..., None, :]))
        k = np.argmin(np.abs(dk), -1)
        pick = lambda X: np.take_along_axis(X, k[..., None], -1)[..., 0]  # noqa: E731
        delta = pick(dk)
        turning = np.abs(delta) > np.radians(p.turn_deg)
        rel = ap - pp
        R = self.bound + r + p.orbit_margin
        ang_a = np.arctan2(rel[..., 1], rel[..., 0])
        # candidate pushing point on every edge: torque-free point +- lateral (pushing), or the
        # point turning the payload towards alignment (torque sign = sign(delta), see below)
        along = _dot(rel[..., None, :] - A, T)                   # agent coordinate per edge
        side = np.where(along >= foot_t, 1.0, -1.0)
        x_push = np.clip(foot_t + side * p.lateral, 0.2 * Lk, 0.8 * Lk)
        # torque of a push -n at coordinate x along an edge is (x - foot_t) (t x -n = 1)
        x_turn = np.clip(foot_t + np.sign(delta)[..., None] * p.turn_lever, 0.2 * Lk, 0.8 * Lk)
        lever = (x_turn - foot_t) * np.sign(delta)[..., None]
        contact_k = (pp[..., None, :] + A
                     + np.where(turning[..., None], x_turn, x_push)[..., None] * T)
        appr_k = contact_k + (r + p.orbit_margin) * Nout
        tgt = appr_k - pp[..., None, :]
        dang_k = np.asarray(wrap_angle(np.arctan2(tgt[..., 1], tgt[..., 0]) - ang_a[..., None]))
        cost = R * np.abs(dang_k) + np.linalg.norm(appr_k - ap[..., None, :], axis=-1)
        # pushing: only the best edge; turning: any edge with a useful lever
        E = Lk.shape[-1]
        is_best = np.arange(E) == k[..., None]
        valid = np.where(turning[..., None], lever > 0.15, is_best)
        cost = np.where(valid, cost, np.inf)
        j = np.argmin(cost, -1)
        take = lambda X: np.take_along_axis(X, j[..., None, None], -2)[..., 0, :]  # noqa: E731
        t, n = take(T), take(Nout)
        contact, approach = take(contact_k), take(appr_k)
        # steering while pushing: the agent whose offset turns the payload the right way pushes
        # at full speed, the other slows down with the misalignment
        tau_sign = np.sign(np.take_along_axis(x_push - foot_t, j[..., None], -1)[..., 0])
        helps = tau_sign == np.sign(delta)
        slow = np.clip(1.0 - np.abs(delta) / np.radians(p.turn_deg), 0.3, 1.0)
        steer = np.where(turning | helps, 1.0, slow)
        # in the corridor (outside the edge, near the pushing line): go in and push
        rel_c = ap - contact
        out = _dot(rel_c, n)                                     # > 0 outside the edge
        off = _dot(rel_c, t)
        corridor = (out > 0.0) & (np.abs(off) < out + 0.1)
        push = _unit(-n + (2.0 * (-off))[..., None] * t)
        # else orbit on the circle of radius R towards the approach point
        tgt = approach - pp
        dang = np.asarray(wrap_angle(np.arctan2(tgt[..., 1], tgt[..., 0]) - ang_a))
        near_t = np.abs(dang) < np.radians(40)
        step = np.clip(dang, -np.radians(50), np.radians(50))
        orbit_pt = pp + R * np.stack([np.cos(ang_a + step), np.sin(ang_a + step)], -1)
        orbit = np.where(near_t[..., None], approach - ap, orbit_pt - ap)
        direction = _unit(np.where(corridor[..., None], push, orbit))
        speed = np.where(dist < p.goal_tol, 0.0, self.v_max * np.clip(dist / 0.25, 0.35, 1.0))
        speed = speed * np.where(corridor, steer, 1.0)
        return direction, speed


# ----------------------------------------------------------------------------------------------
# rotation without a told direction
# ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class AgreeParams:
    """Thresholds of ``AgreeingRotationTeacher`` (reasons beside each default).

    Attributes:
        w_moving: the bar "moves" above this yaw rate [rad/s]. Two agents turn it at up to
            ``v_max / 0.8 m = 0.25 rad/s``; one agent alone cannot (6.9 N m < 10.3 N m friction
            torque) and a stalled bar reads ~0 (Coulomb stiction). Chosen among 0.002, 0.005,
            0.01, 0.03, 0.06 on the development seeds 1000..1049 (N = 3, 5, 7, full and nocom):
            the lower, the sooner a minority follows a bar that has started to turn.
        c_pushing: the consensus torque ``|c_T|`` [N m] above which it is read as "the team
            pushes that way". One agent's push (up to 6.9 N m) averaged over N = 8 is 0.86 N m;
            an agent merely touching the bar gives far less.
        talk_until_deg: ``alpha = +1`` (ask for estimates) while the bar does not move and the
            yaw error exceeds this [deg]; else ``-1`` (the direction is settled or the bar is
            there): the paper's "communication while agents determine the direction".
    """
    w_moving: float = 0.005
    c_pushing: float = 0.3
    talk_until_deg: float = 10.0


class AgreeingRotationTeacher:
    """Rotation controller that is never told a direction (``yaw_symmetry: 2`` reading).

    Decentralised like ``ScriptedController.act_obs``: agent i reads only its own observation
    ``o_i = [e, v, w, x_i, yaw_i, c_i]`` (``observation.OBS_LAYOUT``) and the goal (the axis,
    which every agent is given; the payload's pose is ``e + goal``). Each agent picks its turning
    direction ``s_i`` (+1 CCW, -1 CW) by the first rule that applies:

    1. the bar moves (``|w| > w_moving``): ``s_i = sign(w)``, follow it;
    2. the team pushes (``|c_T| > c_pushing``): ``s_i = sign(c_T)``, the sign of agent i's own
       consensus estimate of the resultant torque. With communication ``c_T`` averages the
       torques of i's connected group, so a minority joins the majority; without it ``c_T`` is
       i's own torque (rule 3's choice, kept);
    3. else the side it stands on: ``s_i = -sign(rho_i) sign(mu_i)`` (``rho``, ``mu``: axial and
       normal coordinates of agent i in the bar frame), the direction whose pushing quadrant it
       is already in (at the start: its spawn side).

    It never reads the sign of ``e_yaw`` (the nearer end of the axis): ``|e_yaw|`` only sets the
    speed and the stop (within ``stop_deg`` of either end). Then ``ScriptedController``'s pusher
    geometry drives agent i to its pushing quadrant for ``s_i``. ``alpha = +1`` while the bar is
    still and ``|e| > talk_until_deg``, else ``-1`` (see ``AgreeParams``).

    Args:
        task: a rotation ``Task`` (pinned payload).
        params: ``AgreeParams``; ``scripted``: ``ScriptedParams`` of the pusher geometry.
    """

    def __init__(self, task, params: AgreeParams | None = None,
                 scripted: ScriptedParams | None = None, **overrides):
        if task.payload.pin is None:
            raise ValueError("AgreeingRotationTeacher needs the rotation task (a pinned payload)")
        self.task = task
        self.p = replace(params or AgreeParams(), **overrides)
        self.ctl = ScriptedController(task, scripted)

    def turn(self, obs, goal_pos, goal_yaw) -> np.ndarray:
        """Each agent's turning direction ``s_i`` in {-1, +1} (rules 1-3 above): ``[...]``."""
        obs, gp, gy, pp, pyaw = _from_obs(obs, goal_pos, goal_yaw)
        rel = obs[..., 6:8] - pp
        rho = rel[..., 0] * np.cos(pyaw) + rel[..., 1] * np.sin(pyaw)
        mu = -rel[..., 0] * np.sin(pyaw) + rel[..., 1] * np.cos(pyaw)
        local = -np.where(rho >= 0, 1.0, -1.0) * np.where(mu >= 0, 1.0, -1.0)
        w, cT = obs[..., OBS_INDEX["w"]], obs[..., OBS_INDEX["c_T"]]
        return np.where(np.abs(w) > self.p.w_moving, np.sign(w),
                        np.where(np.abs(cT) > self.p.c_pushing, np.sign(cT), local))

    def act(self, obs, goal_pos, goal_yaw) -> np.ndarray:
        """``obs [..., 12]`` and the goal (``goal_pos [..., 2]``, ``goal_yaw [...]``, broadcast
        over the agent axis) -> ``[..., 3]`` = ``(u_v [m/s], u_w [rad/s], alpha)``."""
        s = self.turn(obs, goal_pos, goal_yaw)
        obs, gp, gy, pp, pyaw = _from_obs(obs, goal_pos, goal_yaw)
        ap, ay = obs[..., 6:8], obs[..., 8]
        direction, speed = self.ctl._rotation(pp, pyaw, gy, ap, turn=s)
        u = self.ctl._track(direction, speed, ay)
        still = np.abs(obs[..., OBS_INDEX["w"]]) <= self.p.w_moving
        far = np.degrees(np.abs(obs[..., OBS_INDEX["e_yaw"]])) > self.p.talk_until_deg
        alpha = np.where(still & far, 1.0, -1.0)
        return np.concatenate([u, alpha[..., None]], -1)
