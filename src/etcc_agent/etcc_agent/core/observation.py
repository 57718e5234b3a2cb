"""Per-agent observation vector o_i = [e, v, w, x_i, yaw_i, c_i] (paper Sec. IV-B.1, Eq. (policy)).

``OBS_LAYOUT`` fixes the column order (docs/design.md). Positions and velocities are in the world
frame; ``e = [x - x*, y - y*, yaw_error(theta, theta*, s)]`` with ``s`` the task's
``goal.yaw_symmetry``: 1 wraps to ``(-pi, pi]``; 2 (the rotation task: the goal is the bar's axis,
yaw 0 = pi) gives the error to the nearer end, in ``(-pi/2, pi/2]``. Then ``e_yaw + theta*`` is
the bar's yaw modulo pi, which is all there is to know about a symmetric bar's pose, and the sign
of ``e_yaw`` says which end is nearer -- a convention every agent reads alike, not a direction
anyone was told (docs/method.md, "Rotation: the goal is an axis").

Policy inputs (``LAYOUTS``): a policy reads either this world-frame vector as it is (layout
``world``, the paper's o_i) or its egocentric re-expression ``policy_input(obs, goal, "ego")``
(layout ``ego``, ``EGO_LAYOUT``): the same information, rotated into agent i's body frame
(forward, left), with the payload's centroid and yaw *relative to the agent*. Nothing is added
that agent i does not observe (it observes x and theta, paper Sec. III): the world vector holds
``e = x - x*`` and ``e_yaw = theta - theta*``, so with the goal (which every agent is given)
``x = e + x*`` and ``theta = e_yaw + theta*`` exactly (transport: the reported goal yaw follows the
payload's, so theta is the goal yaw). Why: in the world layout an agent sees its own position and
the payload's error but not where the payload *is*, so a transport agent cannot know which way to
drive to reach it (docs/training.md, "observation layouts"). The estimate's force part is rotated
as well (the consensus itself runs in the world frame, where sums of forces mean something).

Non-finite inputs are *not* rejected here: ``build`` is called every step for B worlds in
training, so validation is left to the caller via ``is_finite_obs`` / ``nonfinite_fields``
(the ROS node checks and logs; the trainer may drop or reset a world).
"""
from __future__ import annotations

import numpy as np

from .geometry import wrap_angle

OBS_LAYOUT = ("e_x", "e_y", "e_yaw", "v_x", "v_y", "w",
              "x_i", "y_i", "yaw_i", "c_Fx", "c_Fy", "c_T")
OBS_DIM = len(OBS_LAYOUT)
OBS_INDEX = {name: i for i, name in enumerate(OBS_LAYOUT)}
EGO_LAYOUT = ("e_fwd", "e_left", "e_yaw", "v_fwd", "v_left", "w",
              "p_fwd", "p_left", "yaw_rel", "c_Ffwd", "c_Fleft", "c_T")
#: ``ego`` with ``|e_yaw|``: for the rotation task's axis goal the sign of ``e_yaw`` names the
#: nearer end, a convention every agent could follow without talking (docs/method.md); without
#: it (and with no absolute heading, as in ``ego``) the bar's yaw rate and ``c_T`` are the only
#: ways a team can agree on a direction.
EGO_ABS_LAYOUT = ("e_fwd", "e_left", "abs_e_yaw", "v_fwd", "v_left", "w",
                  "p_fwd", "p_left", "yaw_rel", "c_Ffwd", "c_Fleft", "c_T")
#: ``ego`` with the payload's relative yaw as ``(sin, cos)`` in place of ``(e_yaw, yaw_rel)``:
#: the wrapped angle jumps by 2 pi where the payload points straight back at the agent, and an
#: MLP fits the transport teacher across that jump badly (one round of 300 teacher episodes:
#: u_w fit 0.022 -> 0.015, validation success 0.69 -> 0.75, docs/training.md). It drops
#: ``e_yaw``, so it is only for a task whose goal does not track the yaw (``e_yaw`` is always 0:
#: transport); ``check_layout`` refuses it elsewhere.
EGO_TRIG_LAYOUT = ("e_fwd", "e_left", "sin_yaw_rel", "v_fwd", "v_left", "w",
                   "p_fwd", "p_left", "cos_yaw_rel", "c_Ffwd", "c_Fleft", "c_T")
#: ``ego_trig`` plus one number of memory, ``turn_latch``: the direction of the agent's own
#: previous *executed* command if that was a turn on the spot (``turn_latch``), else 0. The
#: transport students stall where the teacher turns on the spot: its label is +-w_max, the fitted
#: yaw rate has a zero between the two, and an agent that sits on it neither turns nor drives
#: (docs/training.md, "What the students miss"). Knowing which way it was already turning lets
#: the actor keep turning that way; the labels it is fitted to keep that direction too
#: (``teacher.hold_turn``). Not the paper's o_i: an input of the agent's own past, nothing
#: another agent would have to send. The caller keeps the memory (``Policy.act(..., latch=)``).
EGO_TRIG_LATCH_LAYOUT = EGO_TRIG_LAYOUT + ("turn_latch",)
LAYOUTS = {"world": OBS_LAYOUT, "ego": EGO_LAYOUT, "ego_abs": EGO_ABS_LAYOUT,
           "ego_trig": EGO_TRIG_LAYOUT, "ego_trig_latch": EGO_TRIG_LATCH_LAYOUT}
#: layouts with the ``turn_latch`` memory input: ``policy_input`` needs ``latch=``
MEMORY_LAYOUTS = frozenset({"ego_trig_latch"})
#: a command is a turn on the spot when ``|u_v| <`` this [m/s] and ``|u_w| >`` ``TURN_LATCH_W``
TURN_LATCH_V = 0.05
#: [rad/s], see ``TURN_LATCH_V``
TURN_LATCH_W = 0.3


def turn_latch(u) -> np.ndarray:
    """The ``turn_latch`` input from the previous executed command ``u [..., >= 2]`` =
    ``(u_v [m/s], u_w [rad/s], ...)`` in physical units: ``sign(u_w)`` where that command was a
    turn on the spot (``|u_v| < TURN_LATCH_V`` and ``|u_w| > TURN_LATCH_W``), else 0. float32
    ``[...]``. At the start of an episode, and after a stop, the previous command is (0, 0)."""
    u = np.asarray(u, dtype=np.float64)
    if u.shape[-1:] == () or u.shape[-1] < 2:
        raise ValueError(f"turn_latch needs commands [..., >= 2], got shape {u.shape}")
    spot = (np.abs(u[..., 0]) < TURN_LATCH_V) & (np.abs(u[..., 1]) > TURN_LATCH_W)
    return np.where(spot, np.sign(u[..., 1]), 0.0).astype(np.float32)


def check_layout(layout: str, task) -> None:
    """ValueError when policy input ``layout`` cannot serve ``task`` (unknown, or ``ego_trig`` /
    ``ego_trig_latch`` for a task whose goal tracks the yaw: they have no ``e_yaw``)."""
    if layout not in LAYOUTS:
        raise ValueError(f"unknown observation layout {layout!r} (known: {sorted(LAYOUTS)})")
    if layout in ("ego_trig", "ego_trig_latch") and task.goal.track_yaw:
        raise ValueError(f"observation layout {layout!r} has no e_yaw, and task {task.name!r} "
                         "controls the yaw (goal.track_yaw: true)")


def layout_name(columns) -> str | None:
    """``"world"`` / ``"ego"`` for a column list that is one of ``LAYOUTS``, else None."""
    cols = tuple(columns or ())
    for name, lay in LAYOUTS.items():
        if cols == lay:
            return name
    return None


def policy_input(obs, goal_pos=None, goal_yaw=None, layout: str = "world",
                 latch=None) -> np.ndarray:
    """The actor's input for ``layout`` from world observations ``obs [..., N, 12]`` (or one
    ``[12]``) and the goal (``goal_pos [..., 2]``, ``goal_yaw [...]``, shared by the N agents).

    ``world``: ``obs`` unchanged (the goal is not needed). ``ego`` (``EGO_LAYOUT``), with ``R_i``
    the rotation by ``-yaw_i``: ``R_i e_xy``, ``e_yaw``, ``R_i v``, ``w``, ``R_i (x - x_i)``
    (payload centroid seen from the agent), ``wrap(theta - yaw_i)``, ``R_i c_F``, ``c_T``.
    ``ego_abs`` (``EGO_ABS_LAYOUT``): ``ego`` with ``|e_yaw|`` in place of ``e_yaw``. ``ego_trig``
    (``EGO_TRIG_LAYOUT``): ``ego`` with ``sin(theta - yaw_i)`` in place of ``e_yaw`` and
    ``cos(theta - yaw_i)`` in place of ``yaw_rel``. ``ego_trig_latch``: ``ego_trig`` and then
    ``latch [..., N]`` (or ``[]`` for one ``[12]``), the agents' ``turn_latch`` of their previous
    executed commands; required for that layout, ignored by the others. float32.
    """
    x = np.asarray(obs, dtype=np.float32)
    if x.shape[-1:] != (OBS_DIM,):
        raise ValueError(f"obs must have last dimension {OBS_DIM}, got shape {x.shape}")
    if layout == "world":
        return x
    if layout not in LAYOUTS:
        raise ValueError(f"unknown observation layout {layout!r} (known: {sorted(LAYOUTS)})")
    if goal_pos is None or goal_yaw is None:
        raise ValueError(f"the {layout!r} observation layout needs the goal (goal_pos, goal_yaw)")
    if layout in MEMORY_LAYOUTS:
        if latch is None:
            raise ValueError(f"the {layout!r} observation layout needs latch= (the agents' "
                             "turn_latch of their previous executed commands; 0 at the start)")
        lat = np.asarray(latch, dtype=np.float32)
        if lat.shape != x.shape[:-1]:
            raise ValueError(f"latch must have shape {x.shape[:-1]} (obs without its last "
                             f"dimension), got {lat.shape}")
        base = policy_input(x, goal_pos, goal_yaw, "ego_trig")
        return np.concatenate([base, lat[..., None]], axis=-1)
    single = x.ndim == 1
    if single:
        x = x[None]
    gp = np.asarray(goal_pos, dtype=np.float64)[..., None, :]          # [..., 1, 2]
    gy = np.asarray(goal_yaw, dtype=np.float64)[..., None]             # [..., 1]
    xd = x.astype(np.float64)
    yaw = xd[..., 8]
    c, s = np.cos(yaw), np.sin(yaw)

    def rot(vx, vy):             # world -> agent body frame (forward, left)
        return c * vx + s * vy, -s * vx + c * vy

    ppos = xd[..., 0:2] + gp                                           # payload centroid
    pyaw = xd[..., 2] + gy
    out = np.empty(np.broadcast_shapes(xd.shape, gp.shape[:-1] + (OBS_DIM,)), np.float64)
    out[..., 0], out[..., 1] = rot(xd[..., 0], xd[..., 1])
    out[..., 2] = np.abs(xd[..., 2]) if layout == "ego_abs" else xd[..., 2]
    out[..., 3], out[..., 4] = rot(xd[..., 3], xd[..., 4])
    out[..., 5] = xd[..., 5]
    out[..., 6], out[..., 7] = rot(ppos[..., 0] - xd[..., 6], ppos[..., 1] - xd[..., 7])
    out[..., 8] = wrap_angle(pyaw - yaw)
    if layout == "ego_trig":
        out[..., 2], out[..., 8] = np.sin(pyaw - yaw), np.cos(pyaw - yaw)
    out[..., 9], out[..., 10] = rot(xd[..., 9], xd[..., 10])
    out[..., 11] = xd[..., 11]
    out = out.astype(np.float32)
    return out[0] if single else out


def yaw_error(payload_yaw, goal_yaw, symmetry: int = 1):
    """Yaw error ``theta - theta*`` wrapped to ``(-pi/s, pi/s]`` for a payload whose pose repeats
    every ``2 pi / s`` (``s = symmetry``, the task's ``goal.yaw_symmetry``).

    ``s = 1`` (a directional goal): ``wrap(theta - theta*)`` in ``(-pi, pi]``. ``s = 2`` (the goal
    is an *axis*: the rotation task's bar, where ``theta*`` and ``theta* + pi`` are one pose): the
    error to the nearer of the two, in ``(-pi/2, pi/2]``; e.g. ``theta = 170 deg``, ``theta* = 0``
    -> ``-10 deg``; ``95 deg -> -85 deg``; ``90 deg -> +90 deg`` (the closed end). This is the one
    function every consumer uses (env, agent node, metrics, scripted controllers, guides,
    analyze): see docs/method.md, "Rotation: the goal is an axis".

    Returns a Python float for scalar inputs, else an array ``[...]``.
    """
    s = int(symmetry)
    if s != symmetry or s < 1:
        raise ValueError(f"symmetry must be a positive integer, got {symmetry!r}")
    d = np.asarray(payload_yaw, float) - np.asarray(goal_yaw, float)
    if s == 1:
        return wrap_angle(d)
    half = np.pi / s
    w = half - np.mod(half - d, 2.0 * half)            # (-pi/s, pi/s]
    w = np.asarray(w)
    return float(w) if w.ndim == 0 else w


def error(payload_pos, payload_yaw, goal_pos, goal_yaw, symmetry: int = 1) -> np.ndarray:
    """Error vector ``e = [x - x*, y - y*, yaw_error(theta, theta*, symmetry)]``, ``[..., 3]``.

    Args:
        payload_pos, goal_pos: ``[..., 2]``; payload_yaw, goal_yaw: ``[...]`` (radians).
        symmetry: the task's ``goal.yaw_symmetry`` (``Task.error`` passes it): 1 wraps the yaw
            error to ``(-pi, pi]``, 2 to ``(-pi/2, pi/2]`` (the error to the nearer end of an
            axis), see ``yaw_error``.
    """
    dp = np.asarray(payload_pos, dtype=float) - np.asarray(goal_pos, dtype=float)
    if dp.shape[-1:] != (2,):
        raise ValueError(f"payload_pos/goal_pos must be [..., 2], got {dp.shape}")
    dyaw = np.asarray(yaw_error(payload_yaw, goal_yaw, symmetry))
    return _cat([dp, dyaw[..., None]])


def _cat(parts, what: str = "inputs") -> np.ndarray:
    """Concatenate on the last axis after broadcasting the leading dimensions only."""
    try:
        lead = np.broadcast_shapes(*(p.shape[:-1] for p in parts))
    except ValueError as exc:
        raise ValueError(f"{what}: leading dimensions {[p.shape[:-1] for p in parts]} "
                         f"do not broadcast") from exc
    return np.concatenate([np.broadcast_to(p, lead + p.shape[-1:]) for p in parts], -1)


def _last(x, size: int, name: str) -> np.ndarray:
    x = np.asarray(x, dtype=np.float32)
    if x.shape[-1:] != (size,):
        raise ValueError(f"{name} must have last dimension {size}, got shape {x.shape}")
    return x


def build(payload_pos, payload_yaw, payload_vel, payload_omega, goal_pos, goal_yaw,
          agent_pos, agent_yaw, c, symmetry: int = 1) -> np.ndarray:
    """Stack the observations of all agents.

    Args:
        payload_pos ``[..., 2]``, payload_yaw ``[...]``, payload_vel ``[..., 2]``,
        payload_omega ``[...]``, goal_pos ``[..., 2]``, goal_yaw ``[...]``: shared by every agent.
        agent_pos ``[..., N, 2]``, agent_yaw ``[..., N]``, c ``[..., N, 3]``: per agent.
        symmetry: the task's ``goal.yaw_symmetry`` (see ``error``).

    Returns:
        float32 ``[..., N, 12]`` in ``OBS_LAYOUT`` order.
    """
    e = error(payload_pos, payload_yaw, goal_pos, goal_yaw, symmetry).astype(np.float32)
    vel = _last(payload_vel, 2, "payload_vel")
    omega = np.asarray(payload_omega, dtype=np.float32)[..., None]
    shared = _cat([e, vel, omega], "payload quantities")                      # [..., 6]
    pos = _last(agent_pos, 2, "agent_pos")
    yaw = np.asarray(agent_yaw, dtype=np.float32)[..., None]
    own = _cat([pos, yaw, _last(c, 3, "c")], "agent quantities")               # [..., N, 6]
    return _cat([shared[..., None, :], own], "payload vs agent batch dims")


def build_one(payload_pos, payload_yaw, payload_vel, payload_omega, goal_pos, goal_yaw,
              agent_pos, agent_yaw, c, symmetry: int = 1) -> np.ndarray:
    """``build`` for one agent of one world, as the agent node calls it every period: the same
    ``[12]`` float32 row, value for value (every entry is one float64 -> float32 cast in both;
    tests/test_core_obs_reward.py checks them equal on random inputs), without ``build``'s
    broadcasting, which costs ten times as much for a single row."""
    ex = float(payload_pos[0]) - float(goal_pos[0])
    ey = float(payload_pos[1]) - float(goal_pos[1])
    eyaw = float(yaw_error(float(payload_yaw), float(goal_yaw), symmetry))
    return np.array([ex, ey, eyaw, float(payload_vel[0]), float(payload_vel[1]),
                     float(payload_omega), float(agent_pos[0]), float(agent_pos[1]),
                     float(agent_yaw), float(c[0]), float(c[1]), float(c[2])], dtype=np.float32)


def is_finite_obs(obs) -> np.ndarray:
    """True where a whole observation row is finite; ``[..., N, 12] -> bool [..., N]``."""
    return np.isfinite(np.asarray(obs)).all(-1)


def nonfinite_fields(obs) -> list[str]:
    """Names (``OBS_LAYOUT``) of the columns holding a NaN/inf anywhere in ``obs [..., 12]``."""
    bad = ~np.isfinite(np.asarray(obs)).reshape(-1, OBS_DIM).all(0)
    return [name for name, b in zip(OBS_LAYOUT, bad) if b]
