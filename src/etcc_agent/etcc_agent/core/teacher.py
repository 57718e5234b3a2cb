"""The transport teacher: a decentralised "turn, then push" rule on one agent's own observation.

``TransportTeacher(task).act(obs, goal_pos)`` maps agent i's observation ``o_i`` (the world
layout of ``core.observation``: ``e, v, w, x_i, yaw_i, c_i``) and the goal to ``(u_v, u_w,
alpha)``. It reads nothing else: the payload's pose is ``e + goal`` (the transport goal yaw is
the payload's own, see ``task.goal.track_yaw``), the partner is seen only through the consensus
estimate ``c_i``. So an MLP on the same input can represent it exactly, which is why it serves
as the behaviour-cloning anchor and guide of the transport training (docs/training.md); and it
runs in an agent node as a scripted stand-in.

The rule (dimensions of ``config/tasks/transport.yaml``; one agent's 8.6 N cannot slide the
payload against its 9.8 N floor friction, two can; one agent off-centre can turn it):

1. **Which edge.** Each edge's inward normal is a push direction through the centroid (no
   torque at the foot of the perpendicular from the centroid). The edge whose normal is closest
   to the goal direction ``g`` is the pushing edge; ``delta`` is the signed angle from its normal
   to ``g``. An agent already touching an edge keeps it while its normal is within
   ``edge_hyst_deg`` of the best one's (else the payload's own turn under the push flips the
   choice and both agents travel round for nothing).
2. **Turn** while ``|delta| > turn_deg``: the two long edges give a couple. On the edge whose
   apex-side push turns the payload the wanted way, the slot is at ``turn_apex`` along it; on
   the other long edge the slot is near the base end. Each agent takes the slot with the shorter
   path; forces nearly cancel, so the payload turns on the spot (6 N m against 2.1 N m).
3. **Push** otherwise: two slots on the pushing edge at ``+-lateral`` from the torque-free
   point; the agent on the side whose torque turns the normal towards ``g`` pushes at full speed,
   the other slower (steering). The speed follows ``sqrt(2 a d)`` so that the payload, which
   coasts 8 cm from 0.4 m/s once released, stops at the goal (braking).
4. **Partner.** An agent not touching the payload reads its estimate: with the link on,
   ``c_i = (f_i + f_j) / 2 = f_j / 2`` (two agents, gain 0.5, ``core.consensus``), so a large
   ``c_F`` means the partner pushes, on the edge whose normal ``c_F`` points along, at the
   point of that edge where a push ``c_F`` has the torque ``c_T`` (``partner_locate``); the
   agent then takes the other slot. Without communication ``c_i = f_i = 0`` and both may head
   for the same slot (measured: ``python -m etcc_sim.teacher_eval``).
5. **Travel** to a slot's stand-off point along the shortest path around the payload inflated
   by the agent's radius plus a margin (a convex polygon: straight when the segment is clear,
   else via the hull of the start, the target and the inflated vertices), forward only (a
   reverse option chattered between the two: docs/training.md).

``alpha`` (the communication input) is ``+1`` while the agent is near the payload but not yet
pushing (the moment when which slot is free matters), else ``-1``: the event trigger the
training starts from.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from .observation import OBS_INDEX, TURN_LATCH_V, TURN_LATCH_W

__all__ = ["TransportTeacher", "TeacherParams", "parse_overrides", "hold_turn"]

_EX, _EY = OBS_INDEX["e_x"], OBS_INDEX["e_y"]
_VX, _VY = OBS_INDEX["v_x"], OBS_INDEX["v_y"]
_XI, _YI, _YAW = OBS_INDEX["x_i"], OBS_INDEX["y_i"], OBS_INDEX["yaw_i"]
_CFX, _CFY, _CT = OBS_INDEX["c_Fx"], OBS_INDEX["c_Fy"], OBS_INDEX["c_T"]


def hold_turn(actions, latch) -> np.ndarray:
    """Labels for a student with the ``turn_latch`` memory (``observation.MEMORY_LAYOUTS``):
    where a label ``actions [..., 3]`` (physical units: u_v [m/s], u_w [rad/s], alpha) is a turn
    on the spot (``|u_v| < TURN_LATCH_V``, ``|u_w| > TURN_LATCH_W``) against the latched direction
    ``latch [...]`` (+-1; 0: none), its yaw rate is turned round to that direction; everything
    else is unchanged. A teacher's turn on the spot flips with the sign of a heading error near
    180 deg; with this the labels keep one direction once a turn has begun, a function of the
    student's input (its latch), so DAgger's and the fine-tune's labels stay consistent. The
    teacher's own success is unchanged by it (benchmarks/dagger_turn_memory.md: 97.7 against
    98.3 % on 300 validation worlds)."""
    a = np.array(actions, dtype=float, copy=True)
    d = np.broadcast_to(np.asarray(latch, dtype=float), a.shape[:-1])
    spot = (np.abs(a[..., 0]) < TURN_LATCH_V) & (np.abs(a[..., 1]) > TURN_LATCH_W)
    flip = spot & (d != 0) & (np.sign(a[..., 1]) != np.sign(d))
    a[..., 1] = np.where(flip, np.sign(d) * np.abs(a[..., 1]), a[..., 1])
    return a


def parse_overrides(params_type, pairs, flag: str = "--teacher-set") -> dict:
    """``["route=1", "route_margin=0.6"]`` -> {field: value of the field's type} for the
    dataclass ``params_type`` (``TeacherParams``, or the rotation teacher's); a bool field takes
    true/false. ValueError naming ``flag`` and the fields for an unknown field or a bad value."""
    known = {f.name: f for f in fields(params_type)}
    out = {}
    for pair in pairs or []:
        key, sep, raw = pair.partition("=")
        if not sep or key not in known:
            raise ValueError(f"{flag} {pair!r}: expected FIELD=VALUE with FIELD one of "
                             f"{sorted(known)}")
        default = known[key].default
        try:
            if isinstance(default, bool):
                if raw.lower() not in ("true", "false"):
                    raise ValueError(raw)
                val = raw.lower() == "true"
            else:
                val = type(default)(raw)       # int("0.5") and float("x") raise
        except ValueError:
            raise ValueError(f"{flag} {pair!r}: {raw!r} is not a "
                             f"{type(default).__name__}") from None
        out[key] = val
    return out


@dataclass(frozen=True)
class TeacherParams:
    """Gains and margins (reasons beside each).

    Attributes:
        k_heading: yaw-rate gain [1/s]; saturates at w_max beyond 0.4 rad.
        turn_deg: turn first while the best edge normal is more than this off the goal [deg].
        turn_release_dist: closer than this [m] no turning: push the nearest-aligned edge.
        lateral: push slots at +-this [m] from the torque-free point along the edge.
        turn_apex: turn slot on the apex side, as a fraction of the long edge from its base end.
        turn_base: turn slot on the base side, same measure.
        margin: clearance [m] of the travel path beyond the agent's radius.
        standoff: stand-off distance [m] of the approach point beyond the agent's radius:
            0.09 (was 0.12; dev seeds 1000..1199 at 15 s, scheme ours: 0.12 93.5 %, 0.1
            95.5 %, 0.09 96.0 %, 0.08 96.5 %, 0.065 94.0 %, 0.05 59.5 %: closer than ~0.06 the
            agents clip the payload on their way to the slot; 0.09 keeps away from that edge).
            Most failures at 15 s end 0.1-0.3 m out: a shorter approach leaves more time.
        brake_acc: deceleration [m/s^2] of the braking profile; below the payload's own
            friction deceleration (mu g = 0.98) so it stays pressed against the agents.
        stop_dist: stop pushing within this distance of the goal [m].
        v_min_push: least pushing speed [m/s] (moves the payload against stiction).
        cone_deg: the push direction is the goal direction clipped to within this many degrees
            of the pushing edge's inward normal; the rest of the misalignment is steered out by
            turning the payload (``steer_gain``). 20: a narrower cone steers more by turning,
            which brings heavy payloads in and spins light ones off. Dev seeds 1000..1199,
            full, 15 s, with ``partner_locate`` (nominal / mass x0.7 / x1.3 / floor friction
            x0.6 / x1.3): 20 deg 96.0 / 95.5 / 88.0 / 92.0 / 90.0 %; 15 deg 96.0 / 92.0 / 89.0 /
            85.0 / - %; 10 deg 98.0 / 81.5 / 91.0 / 81.0 / 91.0 %; 0 deg 88.5 % nominal. At 20
            deg the push leans on the contact's tangential friction (mu 0.3: a 16.7 deg cone),
            so the payload slides off the push line a little; most failures of a heavy
            payload pass the goal 0.10-0.13 m to the side (traces of dev seeds,
            docs/training.md).
        partner_force: |c_F| above this [N] means the partner pushes (agent not touching).
        partner_torque: |c_T| above this [N m] tells the partner's side (a partner pushing
            near the torque-free point flips the sign of its small torque step to step); only
            with ``partner_locate`` False.
        partner_locate: the partner's slot is the one nearest the contact point that ``c_T /
            c_F`` puts on the edge (``_partner_slot``; True since 2026-12-22, fourth session).
            False: the first rule, the slots whose torque has the sign of ``c_T``; when the
            steering shift puts both slots on one side of the torque-free point (|shift| >
            ``lateral``) both were marked and the agent headed for the partner's, hovering
            there for seconds. Dev seeds 1000..1199, full, 15 s (nominal / mass x0.7 / x1.3 /
            floor friction x0.6 / x1.3): 93.0 / 93.5 / 79.5 / 89.5 / 82.0 % -> 96.0 / 95.5 /
            88.0 / 92.0 / 90.0 %; nocom (no partner information) the same either way.
        touch_gap: an agent within this gap [m] of the payload counts as touching.
        talk_range: alpha = +1 within this distance [m] of the payload when not touching:
            0.05, the last few cm of the approach, where the slot is settled (0.45 had the
            link on in 69 % of the steps under the ours scheme, dev seeds 1000..1099, with
            98 % success; 0.1: 48 %, 97 %; 0.05: 14 %, 97 %).
        steer_gain: shift [m per rad] of both push slots along the edge, away from the torque-free
            point, per radian of misalignment beyond ``cone_deg``: a torque that turns the
            payload's normal towards the goal; at most ``steer_max`` [m].
        slow_at_goal_only: travel slows down near the stand-off point only (True), not at
            every waypoint of the path around the payload (False, the first version: the
            waypoints lie a few cm apart on the inflated outline, so agents crept at 0.3 v_max
            all the way round; dev seeds 1000..1099 at 15 s: 81 -> 86 %).
            (``k_heading`` 5.0, was 3.0: a faster turn towards the path, 86 -> 92 %; 8.0
            gives the same 92 %; reversing within 70 deg, ``reverse_deg``, 55 %.)
        reverse_deg: back up (instead of turning on the spot) when the target lies within this
            many degrees of straight behind. 0 (off; was 45 until 2026-12-22): at the band's
            edge the label jumps from "turn on the spot at +w_max" to "back up turning at
            -w_max", which a fit averages into "stand still" (the students' stalls). One DAgger
            fit (300 teacher episodes, 20 000 cosine steps, ego_trig, 300 validation
            episodes; ``python benchmarks/dagger_fit.py --variants trig20k --val-episodes 300
            [--teacher-set reverse_deg=0]``): 45 deg teacher 94 %, student 73.7 %; off teacher
            95 %, student 82.7 %.
        edge_hyst_deg: an agent touching an edge keeps pushing it while that edge's normal is
            within this many degrees of the best one's (hysteresis): without it the payload's
            own turn under the push flips the best edge and both agents leave to travel round
            to the new one, 3-4 s each time (92 -> 98 % at 45 deg; 15 deg 94 %, 30 deg 96 %,
            60 deg 98 %). An agent not touching that picks its edge by the angle plus its own
            path to it (1-3 rad per metre, for any edge within 60 or 90 deg of the goal
            direction; tried 2026-12-24 to shorten the 4.5 s median approach) loses: dev seeds
            1000..1199, full, 15 s: 97 % without; 96 % within 60 deg (the triangle's other
            edges are almost never that close); 86.5 / 76.5 % within 90 deg. Not kept.
        route: the way round the payload to a slot that the straight line does not reach:
            0 (default) the shorter of the two; +1 counter-clockwise, -1 clockwise, unless the
            other way is shorter by more than ``route_margin`` [m] (inf: always that way). The
            shorter-way rule flips the heading by ~180 deg where the two ways tie (behind the
            payload); removing the tie was tried to see whether the students fail on it, and
            they do not (always +1: student 20 points below it, as with the default;
            docs/training.md, "What is left"). Dev seeds 1000..1199, ours, 15 s: shorter way
            96 %; +1 with margin 0.3 m 96 %, 0.6 m 95 %; always +1 85 %, always -1 84 %.
            A stateless tie-break by the heading (each way's cost plus 0.2 m, v_max / w_max, per
            radian the agent must turn to face its first leg; tried 2026-12-24 against the
            to-and-fro turning of dev seed 1388) changed nothing: dev seeds 1000..1399, full,
            15 s, with the partner and drift fixes, nominal / mass x1.3: 96.0 / 92.8 % without,
            95.8 / 93.5 % with; not kept.
        back_taper_deg: turning on the spot towards a target behind the agent, the yaw rate
            falls linearly from +-w_max to 0 over the last this many degrees before 180 (0: off,
            the label jumps from +w_max to -w_max at 180 deg, which a fit averages to 0 in a
            band around it). Only where the agent does not back up (``reverse_deg``). Tried
            with ``reverse_deg=0`` (the same fit as there): 30 deg teacher 94 %, student 82.3 %
            (without it 82.7 %): no gain, so off.
        follow_partner_edge: an agent not touching whose estimate shows the partner pushing
            (``partner_force``) takes the partner's edge (``_partner_edge``: the one whose
            inward normal ``c_F`` points along) while the payload is stuck, if that edge is
            within ``edge_hyst_deg`` of its own best. Without it the touching partner keeps its
            edge by the hysteresis while the newcomer picks the best one. The two then push
            different edges, and with a heavy payload neither can slide it. Trace of dev seed
            1023, mass x1.3 (`python benchmarks/teacher_partner_edge.py`): 4-10 s of one agent
            pushing alone. False by default: the shipped students and the runs under way were
            distilled from the teacher without it, and it gains only where the partner
            information hurt (docs/method.md, "The partner's edge"). Held-out seeds 0..199,
            full, 15 s (nominal / mass x0.7 / x1.3 / floor friction x0.6 / x1.3), off -> on
            with ``stuck_speed`` 0.1: 92.5 / 95.5 / 85.5 / 92.5 / 83.0 -> 93.5 / 95.5 / 87.5 /
            92.5 / 87.0 %. nocom without it: 95.0 / 94.5 / 87.5 / 90.5 / 87.5 %.
        stuck_speed: the payload counts as stuck below this speed [m/s] (inf: always). A
            lone push does not slide a heavy payload; on a slippery floor it does, and there
            following the partner cost 3 points (dev seeds 1000..1399, friction x0.6, inf:
            92.0 -> 88.75 %; 0.1: 92.0 %).
        talk_stuck_range: while the payload is stuck, alpha = +1 within this distance [m] of
            the payload (not touching), if it is wider than ``talk_range``. It lets
            ``follow_partner_edge`` work under the ours scheme. 0: off. With 0.3 the teacher's
            alpha is on in about half the agent-steps.
        talk_push_stuck: alpha = +1 also while the agent touches the payload and the payload is
            stuck (``stuck_speed``): a lone push that does not move it calls the partner, whose
            symmetric link then carries the pusher's force to it, so that
            ``follow_partner_edge`` works under the ours scheme without talking all the way in.
            False: off (the shipped teacher).
        talk_push_min_dist: ``talk_push_stuck`` only while the payload is farther than this
            [m] from its goal. Near the goal the payload slows to a stop under the brake, so
            "stuck" there is the brake, not a lone push that cannot move it. 0: anywhere.
        steer_vel_gain: drift steering. The angle from the payload's velocity to the goal
            direction, times this gain, is added to the misalignment that ``steer_gain`` turns
            into a slot shift, while the payload moves faster than ``steer_vel_min`` [m/s]. It
            corrects the sideways drift of a push that the friction cone lets slip; most heavy
            payloads that fail pass the goal 0.11-0.16 m to the side. 0: off (the default, for
            the same reason as ``follow_partner_edge``). The sign is negative: positive gains
            lose 9-20 points. Dev seeds 1000..1199, full (nominal / mass x1.3 / floor friction
            x0.6 / x1.3): 0: 96.0 / 88.0 / 92.0 / 90.0 %; -0.3: - / - / 94.5 / 90.5; -0.5:
            96.0 / 90.5 / 96.0 / 92.0; -1: 93.5 / 89.5 / 96.0 / 89.0; -2: 92.0 / 90.0 / 94.0 /
            90.0 %. Held-out seeds 0..199: docs/method.md, "The partner's edge".
    """
    k_heading: float = 5.0
    turn_deg: float = 90.0
    hold_deg: float = 90.0
    cone_deg: float = 20.0
    steer_gain: float = 2.0
    steer_max: float = 0.3
    k_lateral: float = 2.0
    reverse_deg: float = 0.0
    far_dist: float = 0.1
    turn_release_dist: float = 0.12
    lateral: float = 0.11
    turn_apex: float = 0.85
    turn_base: float = 0.12
    margin: float = 0.04
    standoff: float = 0.09
    brake_acc: float = 0.8
    stop_dist: float = 0.015
    v_min_push: float = 0.06
    partner_force: float = 1.5
    partner_torque: float = 0.3
    touch_gap: float = 0.02
    talk_range: float = 0.05
    slow_at_goal_only: bool = True
    edge_hyst_deg: float = 45.0
    route: int = 0
    route_margin: float = math.inf
    back_taper_deg: float = 0.0
    partner_locate: bool = True
    follow_partner_edge: bool = False
    stuck_speed: float = math.inf
    steer_vel_gain: float = 0.0
    steer_vel_min: float = 0.05
    talk_stuck_range: float = 0.0
    talk_push_stuck: bool = False
    talk_push_min_dist: float = 0.0


@dataclass(slots=True)
class _Scene:
    """One agent's view in the payload frame (``TransportTeacher._scene``): the payload yaw's
    cos and sin, the distance to the goal and its unit direction, the agent's position and yaw,
    its estimate ``c_F`` (payload frame) and ``c_T``."""
    c: float
    s: float
    dist: float
    gbx: float
    gby: float
    abx: float
    aby: float
    ayaw: float
    cfbx: float
    cfby: float
    cT: float
    vbx: float = 0.0
    vby: float = 0.0


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _cross(ax, ay, bx, by) -> float:
    return ax * by - ay * bx


def _pt_seg_dist(px, py, ax, ay, bx, by) -> float:
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    u = 0.0 if L2 <= 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / L2))
    return math.hypot(px - ax - u * dx, py - ay - u * dy)


def _seg_seg_dist(ax, ay, bx, by, cx, cy, dx, dy) -> float:
    """Least distance between segments ab and cd (0 when they cross)."""
    d1 = _cross(bx - ax, by - ay, cx - ax, cy - ay)
    d2 = _cross(bx - ax, by - ay, dx - ax, dy - ay)
    d3 = _cross(dx - cx, dy - cy, ax - cx, ay - cy)
    d4 = _cross(dx - cx, dy - cy, bx - cx, by - cy)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0
    return min(_pt_seg_dist(ax, ay, cx, cy, dx, dy), _pt_seg_dist(bx, by, cx, cy, dx, dy),
               _pt_seg_dist(cx, cy, ax, ay, bx, by), _pt_seg_dist(dx, dy, ax, ay, bx, by))


def _hull(points):
    """Convex hull (Andrew's monotone chain), counter-clockwise, of a list of (x, y, tag)."""
    pts = sorted(points, key=lambda p: (p[0], p[1]))

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-1][0] - out[-2][0], out[-1][1] - out[-2][1],
                                           p[0] - out[-2][0], p[1] - out[-2][1]) <= 0:
                out.pop()
            out.append(p)
        return out
    lower, upper = half(pts), half(pts[::-1])
    return lower[:-1] + upper[:-1]


class TransportTeacher:
    """The decentralised transport rule of the module docstring, one agent at a time."""

    def __init__(self, task, params: TeacherParams | None = None, **overrides):
        if task.payload.pin is not None or task.goal.track_yaw:
            raise ValueError("TransportTeacher is for the free-payload transport task")
        self.task = task
        self.p = replace(params or TeacherParams(), **overrides)
        self.r = float(task.agent.radius)
        self.v_max = float(task.agent.v_max)
        self.w_max = float(task.agent.w_max)
        V = np.asarray(task.payload.vertices_array, dtype=float)
        self.V = V
        E = len(V)
        self.edges = []                      # (A, T, n_out, length, foot) in the body frame
        for k in range(E):
            A, Bv = V[k], V[(k + 1) % E]
            L = float(np.linalg.norm(Bv - A))
            T = (Bv - A) / L
            n_out = np.array([T[1], -T[0]])
            if np.dot(n_out, A) < 0:         # clockwise vertex order: flip
                n_out = -n_out
            self.edges.append((A, T, n_out, L, float(-np.dot(A, T))))
        self.long = sorted(range(E), key=lambda k: -self.edges[k][3])[:2]
        # inflated outline for travel: each vertex offset by a small circle (8 points)
        rad = self.r + self.p.margin
        ang = np.linspace(0, 2 * np.pi, 8, endpoint=False)
        self._ring = np.stack([np.cos(ang), np.sin(ang)], -1) * (rad / math.cos(math.pi / 8))
        self.rad = rad
        self._hull0 = None

    # ------------------------------------------------------------------------------------------
    def act(self, obs, goal_pos, goal_yaw) -> np.ndarray:
        """Actions ``[..., 3]`` = ``(u_v [m/s], u_w [rad/s], alpha)``.

        Args:
            obs: ``[..., 12]`` world-layout observations (``observation.OBS_LAYOUT``).
            goal_pos: ``[..., 2]`` (or one ``[2]``); goal_yaw: ``[...]`` or a scalar. For the
                transport task the reported goal yaw is the payload's yaw (``e_yaw = 0``), which
                is how the agent observes the payload's orientation.
        """
        o = np.asarray(obs, dtype=float)
        lead = o.shape[:-1]
        g = np.broadcast_to(np.asarray(goal_pos, dtype=float), lead + (2,)).reshape(-1, 2)
        gy = np.broadcast_to(np.asarray(goal_yaw, dtype=float), lead).reshape(-1)
        out = [self.act_one(a, b, c) for a, b, c in zip(o.reshape(-1, o.shape[-1]), g, gy)]
        return np.asarray(out, dtype=float).reshape(lead + (3,))

    def act_one(self, o, goal, goal_yaw) -> tuple[float, float, float]:
        """One agent: ``o [12]``, goal ``[2]``, goal yaw -> ``(u_v, u_w, alpha)``: the five
        steps of the module docstring, each a method below."""
        p = self.p
        sc = self._scene(o, goal, goal_yaw)
        if sc.dist < p.stop_dist:
            return 0.0, 0.0, -1.0
        gap, touch_k, touch_t = self._gap(sc.abx, sc.aby)
        touching = gap < p.touch_gap
        partner = (not touching) and math.hypot(sc.cfbx, sc.cfby) > p.partner_force
        stuck = math.hypot(sc.vbx, sc.vby) < p.stuck_speed
        best, delta = self._pushing_edge(sc, touching, touch_k, partner and stuck)  # 1. edge
        hold = touching and touch_k == best          # already pushing the best edge: keep on
        limit = p.hold_deg if hold else p.turn_deg
        turning = abs(delta) > math.radians(limit) and sc.dist > p.turn_release_dist
        if turning:                                                        # 2. turn
            slots = self._turn_slots(1.0 if delta > 0 else -1.0)
        else:                                                              # 3. push
            slots = self._push_slots(best, delta, sc)
        pick = int(np.argmin(self._slot_costs(sc, slots, partner)))       # 4. partner
        if hold and not turning:                # pushing the best edge: keep to my own side
            pick = 0 if touch_t >= 0.5 * (slots[0][1] + slots[1][1]) else 1
        on_edge = hold and not turning and slots[pick][0] == touch_k
        hx, hy, speed, far = self._heading(sc, slots[pick], on_edge, turning)  # 5. travel
        near = gap < max(p.talk_range, p.talk_stuck_range if stuck else 0.0)
        alpha = 1.0 if ((not touching and near)
                        or (p.talk_push_stuck and touching and stuck
                            and sc.dist > p.talk_push_min_dist)) else -1.0
        v, w = self._command(sc, hx, hy, speed, far)
        return v, w, alpha

    def _scene(self, o, goal, goal_yaw) -> _Scene:
        """The payload's pose from ``e + goal``, the goal direction, the agent and its estimate
        in the payload frame."""
        gx, gy = float(goal[0]), float(goal[1])
        px, py = float(o[_EX]) + gx, float(o[_EY]) + gy        # payload centroid
        th = float(o[OBS_INDEX["e_yaw"]]) + float(goal_yaw)    # payload yaw
        ax, ay = float(o[_XI]), float(o[_YI])
        c, s = math.cos(th), math.sin(th)
        dgx, dgy = gx - px, gy - py
        dist = math.hypot(dgx, dgy)
        gbx, gby = ((c * dgx + s * dgy) / dist, (-s * dgx + c * dgy) / dist) if dist > 0 else (
            0.0, 0.0)
        dx, dy = ax - px, ay - py
        cfx, cfy = float(o[_CFX]), float(o[_CFY])
        return _Scene(c=c, s=s, dist=dist, gbx=gbx, gby=gby, abx=c * dx + s * dy,
                      aby=-s * dx + c * dy, ayaw=float(o[_YAW]), cfbx=c * cfx + s * cfy,
                      cfby=-s * cfx + c * cfy, cT=float(o[_CT]),
                      vbx=c * float(o[_VX]) + s * float(o[_VY]),
                      vby=-s * float(o[_VX]) + c * float(o[_VY]))

    def _pushing_edge(self, sc: _Scene, touching: bool, touch_k: int,
                      partner: bool = False) -> tuple[int, float]:
        """(edge, delta): the edge whose inward normal is closest to the goal direction, or
        the touched one while it is within ``edge_hyst_deg`` of that (hysteresis); delta is the
        signed angle from its inward normal to the goal direction. With ``follow_partner_edge``
        an agent not touching whose partner pushes (``partner``) takes the partner's edge (the
        one whose inward normal its estimate ``c_F`` points along) under the same hysteresis:
        the partner keeps that edge by it, so the two agree."""
        deltas = [math.atan2(_cross(-n[0], -n[1], sc.gbx, sc.gby), -n[0] * sc.gbx - n[1] * sc.gby)
                  for (A, T, n, L, foot) in self.edges]
        best = min(range(len(deltas)), key=lambda k: abs(deltas[k]))
        hyst = math.radians(self.p.edge_hyst_deg)
        if touching and abs(deltas[touch_k]) < abs(deltas[best]) + hyst:
            best = touch_k
        elif partner and self.p.follow_partner_edge:
            k = self._partner_edge(sc)
            if k is not None and abs(deltas[k]) < abs(deltas[best]) + hyst:
                best = k
        return best, deltas[best]

    def _partner_edge(self, sc: _Scene):
        """The edge whose inward normal the estimate's force ``c_F`` points along (cos > 0.8:
        a push within the contact's friction cone), or None."""
        fn = math.hypot(sc.cfbx, sc.cfby)
        best = None
        for k, (A, T, n, L, foot) in enumerate(self.edges):
            cos = (-n[0] * sc.cfbx - n[1] * sc.cfby) / fn
            if cos > 0.8 and (best is None or cos > best[0]):
                best = (cos, k)
        return None if best is None else best[1]

    def _turn_slots(self, want: float) -> list:
        """Slots ``(edge, coordinate along it, speed factor, torque, push direction)`` on the
        two long edges whose inward push turns the payload the ``want`` way (CCW +)."""
        slots = []
        for k in self.long:
            Ak, Tk, nk, Lk, _ = self.edges[k]
            for frac in (self.p.turn_apex, self.p.turn_base):
                t = frac * Lk
                qx, qy = Ak[0] + t * Tk[0], Ak[1] + t * Tk[1]
                tau = _cross(qx, qy, -nk[0], -nk[1])   # torque of an inward push there
                if tau * want > 0.05:
                    slots.append((k, t, 1.0, tau, (-nk[0], -nk[1])))
        return slots

    def _push_slots(self, best: int, delta: float, sc: _Scene | None = None) -> list:
        """The two slots at ``+-lateral`` on the pushing edge around its torque-free point,
        shifted to steer out the misalignment the friction cone leaves."""
        p = self.p
        A, T, n, L, foot = self.edges[best]
        # push direction: the goal direction clipped into the contact's friction cone
        cone = math.radians(p.cone_deg)
        d_in = max(-cone, min(cone, delta))
        m = (-n[0], -n[1])
        hb = (math.cos(d_in) * m[0] - math.sin(d_in) * m[1],
              math.sin(d_in) * m[0] + math.cos(d_in) * m[1])
        # where the line through the centroid along hb crosses the edge: no torque there
        den = hb[0] * T[1] - hb[1] * T[0]
        t0 = (A[0] * hb[1] - A[1] * hb[0]) / den if abs(den) > 1e-9 else foot
        # the rest of the misalignment by rotation: shift both slots to make a torque
        tu = _cross(T[0], T[1], hb[0], hb[1])             # torque per metre along T
        resid = delta - d_in
        if p.steer_vel_gain and sc is not None and math.hypot(sc.vbx, sc.vby) > p.steer_vel_min:
            # the payload's own drift: the angle from its velocity to the goal direction
            resid += p.steer_vel_gain * math.atan2(_cross(sc.vbx, sc.vby, sc.gbx, sc.gby),
                                                   sc.vbx * sc.gbx + sc.vby * sc.gby)
        shift = max(-p.steer_max, min(p.steer_max, p.steer_gain * resid)) * (1 if tu > 0 else -1)
        lat = min(p.lateral, 0.5 * L - 0.05)
        lo, hi = 0.8 * self.r + lat, L - 0.8 * self.r - lat
        centre = min(max(t0 + shift, lo), hi) if lo < hi else 0.5 * L
        slots = []
        for side in (1.0, -1.0):
            t = centre + side * lat
            qx, qy = A[0] + t * T[0], A[1] + t * T[1]
            slots.append((best, t, 1.0, _cross(qx, qy, hb[0], hb[1]), hb))
        return slots

    def _slot_costs(self, sc: _Scene, slots: list, partner: bool) -> list:
        """Path length to each slot's stand-off point, + 10 for the slot the partner seems to
        push (its force along the slot's inward normal, its torque of the slot's sign)."""
        p, cost = self.p, []
        for (k, t, f, tau, hb) in slots:
            Ak, Tk, nk, Lk, _ = self.edges[k]
            sx = Ak[0] + t * Tk[0] + nk[0] * (self.r + p.standoff)
            sy = Ak[1] + t * Tk[1] + nk[1] * (self.r + p.standoff)
            cst = self._path_len(sc.abx, sc.aby, sx, sy)
            if partner and not p.partner_locate:
                along = (-nk[0] * sc.cfbx - nk[1] * sc.cfby) / math.hypot(sc.cfbx, sc.cfby)
                if along > 0.8 and sc.cT * tau > 0 and abs(sc.cT) > p.partner_torque:
                    cst += 10.0
            cost.append(cst)
        if partner and p.partner_locate:
            taken = self._partner_slot(sc, slots)
            if taken is not None:
                cost[taken] += 10.0
        return cost

    def _partner_slot(self, sc: _Scene, slots: list):
        """The slot the partner pushes, located from the estimate: a push ``F`` at ``A + t T`` on
        an edge has torque ``cross(A, F) + t cross(T, F)`` about the centroid, so ``c_T`` and
        ``c_F`` (the same share of the partner's wrench, whatever the share) give ``t``; the slot
        on an edge whose inward normal ``c_F`` points along (cos > 0.8) nearest that ``t``, or
        None. (The first rule, ``partner_locate=False``, took the slot whose torque has the sign
        of ``c_T``: when the steering shift puts both slots on one side of the torque-free point
        both have that sign, both were marked, and the agent headed for the partner's.)"""
        fx, fy = sc.cfbx, sc.cfby
        fn = math.hypot(fx, fy)
        best = None
        for idx, (k, t, f, tau, hb) in enumerate(slots):
            Ak, Tk, nk, Lk, _ = self.edges[k]
            den = _cross(Tk[0], Tk[1], fx, fy)
            if (-nk[0] * fx - nk[1] * fy) / fn <= 0.8 or abs(den) < 0.5 * fn:
                continue
            tp = (sc.cT - _cross(Ak[0], Ak[1], fx, fy)) / den
            if best is None or abs(t - tp) < best[0]:
                best = (abs(t - tp), idx)
        return None if best is None else best[1]

    def _heading(self, sc: _Scene, slot, on_edge: bool, turning: bool):
        """``(hx, hy, speed, far)``: the wanted direction (payload frame) and speed, pushing
        (on the edge or in the corridor in front of the slot: push direction, braking towards
        the goal) or travelling to the slot's stand-off point around the payload."""
        p = self.p
        k, t, f, tau, hb = slot
        A, T, n, L, foot = self.edges[k]
        cx, cy = A[0] + t * T[0], A[1] + t * T[1]          # contact point (payload frame)
        rel_x, rel_y = sc.abx - cx, sc.aby - cy
        out = rel_x * n[0] + rel_y * n[1]                  # > 0 outside the edge
        off = rel_x * T[0] + rel_y * T[1]
        if on_edge or (out > -0.02 and abs(off) < 0.5 * out + 0.04):   # corridor: push
            kl = p.k_lateral * off
            if turning:
                speed = self.v_max
            else:                                          # braking profile towards the goal
                speed = min(self.v_max,
                            math.sqrt(2 * p.brake_acc * max(0.0, sc.dist - p.stop_dist)))
                speed = max(p.v_min_push, speed) * f
            return hb[0] - kl * T[0], hb[1] - kl * T[1], speed, False
        sx, sy = cx + n[0] * (self.r + p.standoff), cy + n[1] * (self.r + p.standoff)
        wx, wy = self._waypoint(sc.abx, sc.aby, sx, sy)
        hx, hy = wx - sc.abx, wy - sc.aby
        dw = math.hypot(hx, hy)
        slow = math.hypot(sx - sc.abx, sy - sc.aby) if p.slow_at_goal_only else dw
        return hx, hy, self.v_max * min(1.0, max(0.3, slow / 0.15)), dw > p.far_dist

    def _command(self, sc: _Scene, hx: float, hy: float, speed: float, far: bool):
        """``(u_v, u_w)`` towards the payload-frame direction (hx, hy): a yaw-rate P control,
        forward speed by cos (cos^2 near the payload), backing up when it is well behind."""
        p = self.p
        hwx, hwy = sc.c * hx - sc.s * hy, sc.s * hx + sc.c * hy
        err = _wrap(math.atan2(hwy, hwx) - sc.ayaw)
        sign = 1.0
        if p.reverse_deg > 0 and abs(_wrap(err + math.pi)) < math.radians(p.reverse_deg):
            err, sign = _wrap(err + math.pi), -1.0         # target clearly behind: back up
        w = max(-self.w_max, min(self.w_max, p.k_heading * err))
        if p.back_taper_deg > 0 and sign > 0:          # continuous through 180 deg
            w *= min(1.0, (math.pi - abs(err)) / math.radians(p.back_taper_deg))
        cs = math.cos(err)
        v = sign * speed * (cs if far else cs * cs) if cs > 0 else 0.0
        return v, w

    # ------------------------------------------------------------------------------------------
    def _gap(self, x, y):
        """Distance of point (payload frame) to the polygon (0 inside), nearest edge, coord."""
        best = (math.inf, 0, 0.0)
        inside = True
        for k, (A, T, n, L, foot) in enumerate(self.edges):
            rx, ry = x - A[0], y - A[1]
            t = min(max(rx * T[0] + ry * T[1], 0.0), L)
            d = math.hypot(rx - t * T[0], ry - t * T[1])
            if rx * n[0] + ry * n[1] > 0:
                inside = False
            if d < best[0]:
                best = (d, k, t)
        d, k, t = best
        return (0.0 if inside else d - self.r), k, t

    def _inflated(self):
        """The inflated outline's hull vertices (payload frame), computed once."""
        if self._hull0 is None:
            pts = [(v[0] + q[0], v[1] + q[1], "o") for v in self.V for q in self._ring]
            self._hull0 = [(x, y) for x, y, _ in _hull(pts)]
        return self._hull0

    def _blocked(self, x0, y0, x1, y1) -> bool:
        """Does the open segment come closer than radius + margin to the payload polygon?
        (exact: the least distance between the segment and each edge)"""
        lim = self.rad - 1e-3
        for (A, T, n, L, foot) in self.edges:
            if _seg_seg_dist(x0, y0, x1, y1, A[0], A[1], A[0] + L * T[0], A[1] + L * T[1]) < lim:
                return True
        return False

    def _around(self, x0, y0, x1, y1):
        """Shortest way around the inflated polygon: (length, first waypoint)."""
        pts = [(x, y, "o") for (x, y) in self._inflated()] + [(x0, y0, "a"), (x1, y1, "b")]
        # (the fixed outline's hull plus the two points: a hull of about 14 points)
        h = _hull(pts)
        ia = next((i for i, q in enumerate(h) if q[2] == "a"), None)
        ib = next((i for i, q in enumerate(h) if q[2] == "b"), None)
        if ia is None or ib is None:       # start or target inside the inflated outline
            return None
        n = len(h)
        ways = {}
        for step in (1, -1):                # 1: counter-clockwise (the hull's order)
            L, i, first = 0.0, ia, None
            while i != ib:
                j = (i + step) % n
                L += math.hypot(h[j][0] - h[i][0], h[j][1] - h[i][1])
                if first is None:
                    first = h[j]
                i = j
            ways[step] = (L, first)
        pref = self.p.route
        if pref and ways[-pref][0] >= ways[pref][0] - self.p.route_margin:
            return ways[pref]
        return min(ways.values(), key=lambda w: w[0])

    def _path_len(self, x0, y0, x1, y1) -> float:
        if not self._blocked(x0, y0, x1, y1):
            return math.hypot(x1 - x0, y1 - y0)
        a = self._around(x0, y0, x1, y1)
        return a[0] if a else math.hypot(x1 - x0, y1 - y0) + 1.0

    def _waypoint(self, x0, y0, x1, y1):
        if not self._blocked(x0, y0, x1, y1):
            return x1, y1
        a = self._around(x0, y0, x1, y1)
        if a is None:                      # inside the inflated outline: step straight out
            gap, k, t = self._gap(x0, y0)
            A, T, n, L, foot = self.edges[k]
            return x0 + n[0] * 0.2, y0 + n[1] * 0.2
        return a[1][0], a[1][1]
