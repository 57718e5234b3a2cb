"""Guided exploration: a hand-written pusher that drives data into the replay buffer early on.

With the paper's reward (-||e|| plus communication and distance terms) nothing changes until two
or more agents push the payload coherently; random exploration rarely does (rotation: the bar's
friction torque exceeds one agent's push, and agents start 0.6 m away). The paper trained 6-8e5
episodes; a CPU budget of minutes cannot wait for luck. Preset variants ``*_guided`` therefore run
this pusher, with exploration noise, in a fraction ``guide_fraction`` of the worlds during the
first ``guide_episodes`` episodes. It reads the *privileged* world state (payload pose, shape);
its transitions are ordinary off-policy data for MADDPG, the actor still sees only ``o_i`` and is
trained only from the critic. ``alpha`` of guided actions is uniform in [-1, 1] (the pusher has
no opinion on communication).

Pusher: agent i picks a contact point and a push direction, drives to a stand-off point behind
it (unicycle go-to: turn towards, drive when roughly facing), then pushes.

* transport: push direction ``g = -(x - x*) / ||x - x*||``; stand-off at the payload's support
  distance in ``-g`` plus the agent's radius, offset sideways by ``+-0.15 m`` (agent parity);
* rotation: needed turn ``s = -sign(e_yaw)``; agent i pushes the bar at arm ``l_i`` (0.4..1.0 m,
  either half of the bar) along ``s * sign(l_i) * n`` with ``n`` the bar's normal. With the
  rotation task's axis goal (``goal.yaw_symmetry: 2``) ``e_yaw`` is the error to the nearer end,
  so ``s`` is "the nearer end", which every agent reads alike from the shared error; no guide is
  told which end was drawn (the draw always reports 0).

Guide ``agree`` (rotation): ``core.scripted.AgreeingRotationTeacher`` on each agent's own
observation and consensus estimate, never reading the sign of ``e_yaw``: follow the bar's yaw
rate if it moves, else the sign of the own consensus torque ``c_T``, else the own side of the
bar. It needs the env's ``payload_omega`` and ``c`` (``GUIDE_KEYS``).
"""
from __future__ import annotations

import numpy as np

from etcc_agent.core.geometry import wrap_angle


def _rot(yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    return c, s


def guided_action(task, info: dict, rng: np.random.Generator, arms=None) -> np.ndarray:
    """Actions ``[B, N, 3]`` in [-1, 1] (unscaled) for the current state in ``info``.

    ``info`` needs ``payload_pos [B,2]``, ``payload_yaw [B]``, ``goal_pos [B,2]``, ``agent_pos
    [B,N,2]``, ``agent_yaw [B,N]``, ``e [B,3]``. ``arms [B, N]`` (rotation): each agent's signed arm
    on the bar; drawn per episode by the caller (``draw_arms``).
    """
    pp, pyaw = np.asarray(info["payload_pos"]), np.asarray(info["payload_yaw"])
    ap, ayaw = np.asarray(info["agent_pos"]), np.asarray(info["agent_yaw"])
    e = np.asarray(info["e"])
    B, N = ap.shape[:2]
    r = task.agent.radius
    verts = task.payload.vertices_array                       # body frame [V, 2]
    if task.goal.track_yaw:                                   # rotation: push the bar's arm
        c, s = _rot(pyaw)
        d = np.stack([c, s], -1)[:, None, :]                  # [B,1,2] bar axis
        n = np.stack([-s, c], -1)[:, None, :]                 # bar normal
        turn = -np.sign(e[:, 2])[:, None, None]               # desired omega sign
        turn = np.where(turn == 0, 1.0, turn)
        side = np.sign(((ap - pp[:, None, :]) * n).sum(-1, keepdims=True))
        side = np.where(side == 0, 1.0, side)                 # agent's side of the bar
        arm = np.abs(arms[..., None]) * -side * turn           # [B,N,1]: reachable from there
        push = turn * np.sign(arm) * n                        # tangential direction for omega
        half_w = float(np.abs(verts[:, 1]).max())
        contact = pp[:, None, :] + arm * d
        stand = contact - push * (half_w + r + 0.05)
    else:                                                     # transport: push towards the goal
        g = -e[:, None, :2]
        g = g / np.maximum(np.linalg.norm(g, axis=-1, keepdims=True), 1e-6)   # [B,1,2]
        c, s = _rot(pyaw)
        # vertices in the world frame [B, V, 2]; support distance along -g
        vw = np.stack([verts[:, 0] * c[:, None] - verts[:, 1] * s[:, None],
                       verts[:, 0] * s[:, None] + verts[:, 1] * c[:, None]], -1)
        h = (vw * -g).sum(-1).max(-1)[:, None, None]          # [B,1,1]
        side = np.stack([-g[..., 1], g[..., 0]], -1)
        off = np.where(np.arange(N) % 2 == 0, 0.15, -0.15)[None, :, None]
        push = np.broadcast_to(g, (B, N, 2))
        stand = pp[:, None, :] - g * (h + r + 0.03) + off * side
        contact = stand + g * 0.5
    to_stand = stand - ap
    dist = np.linalg.norm(to_stand, axis=-1)
    if not task.goal.track_yaw:             # go around the payload, not through it
        q = pp[:, None, :] - ap
        qn = np.linalg.norm(q, axis=-1, keepdims=True)
        R = task.payload.bounding_radius + r + 0.05
        perp = np.stack([-q[..., 1], q[..., 0]], -1) / np.maximum(qn, 1e-6)
        perp = perp * np.sign((perp * to_stand).sum(-1, keepdims=True) + 1e-9)
        blocked = (qn[..., 0] < R) & ((to_stand * q).sum(-1) > 0) & (dist > 0.15)
        to_stand = np.where(blocked[..., None], perp * 0.3, to_stand)
    # aligned behind the contact point: push; else drive to the stand-off point
    pushing = dist < 0.08
    target = np.where(pushing[..., None], contact - ap, to_stand)
    head = np.arctan2(target[..., 1], target[..., 0])
    phi = wrap_angle(head - ayaw)
    uw = np.clip(3.0 * phi / task.agent.w_max, -1, 1)
    if task.goal.track_yaw:
        slow = np.clip(np.abs(e[:, 2]) / 0.5, 0.2, 1.0)[:, None]
    else:                                   # a gliding payload: ease off near the goal
        en = np.linalg.norm(e[:, :2], axis=-1)
        slow = np.where(en < 0.02, 0.0, np.clip(en / 0.4, 0.15, 1.0))[:, None]
    uv = np.clip(np.cos(phi), 0, 1) * np.where(pushing, slow, np.clip(dist / 0.2, 0.3, 1.0))
    alpha = rng.uniform(-1, 1, (B, N))
    return np.stack([uv, uw, alpha], -1).astype(np.float32)


def scripted_action(task, info: dict, rng: np.random.Generator, arms=None) -> np.ndarray:
    """The guide ``scripted``: ``core.scripted.ScriptedController`` (the deployable scripted
    baseline: 32 % transport success, benchmarks/scripted_transport.md; the pusher above was
    written for the pinned bar and moves the transport payload much less) on the privileged
    state, scaled to [-1, 1]; ``alpha`` uniform in [-1, 1] as for the pusher."""
    from etcc_agent.core.scripted import ScriptedController
    ctl = ScriptedController(task)   # stateless; building it costs microseconds, a step ms
    yaw_goal = info["payload_yaw"] if not task.goal.track_yaw else info.get("goal_yaw")
    a = np.asarray(ctl.act(info["payload_pos"], info["payload_yaw"], info["goal_pos"], yaw_goal,
                           info["agent_pos"], info["agent_yaw"]), dtype=float)
    B, N = a.shape[:2]
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    out = np.clip(a / scale, -1.0, 1.0)
    out[..., 2] = rng.uniform(-1, 1, (B, N))
    return out.astype(np.float32)


def agree_action(task, info: dict, rng: np.random.Generator, arms=None) -> np.ndarray:
    """The guide ``agree`` (rotation): ``core.scripted.AgreeingRotationTeacher``, decentralised on
    each agent's own observation ``o_i`` (rebuilt from ``info`` with ``Task.error``) and its
    consensus estimate ``c_i`` (``info["c"]``; zeros at a reset, as in the env). It is never told
    which way to turn: it follows the bar's yaw rate, else the sign of its ``c_T``, else its own
    side, so what it does depends on what the scheme lets it hear. Scaled to [-1, 1]; ``alpha``
    is the teacher's own (+1 while the bar is still and the error large, else -1), so the guided
    worlds talk while the direction is being settled."""
    from etcc_agent.core.observation import build
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    ap = np.asarray(info["agent_pos"], float)
    B, N = ap.shape[:2]
    c = np.asarray(info["c"], float) if info.get("c") is not None else np.zeros((B, N, 3))
    vel = np.asarray(info.get("payload_vel", np.zeros((B, 2))), float)
    omega = np.asarray(info["payload_omega"], float)
    obs = build(info["payload_pos"], info["payload_yaw"], vel, omega, info["goal_pos"],
                info["goal_yaw"], ap, info["agent_yaw"], c, task.yaw_symmetry)
    a = AgreeingRotationTeacher(task).act(obs, info["goal_pos"], info["goal_yaw"])
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    return np.clip(a / scale, -1.0, 1.0).astype(np.float32)


#: Guides by name (``TrainConfig.guide``). ``pusher`` and ``scripted`` turn towards
#: ``-sign(e_yaw)``: with the rotation task's axis (``yaw_symmetry: 2``) the nearer end, a
#: convention every agent can read from the shared error (docs/method.md); ``agree`` reads no
#: sign of ``e_yaw`` and needs ``c_i`` (``payload_omega`` and ``c`` among the keys it is given).
def teacher_action(task, info: dict, rng: np.random.Generator, arms=None) -> np.ndarray:
    """The guide ``teacher``: the task's decentralised teacher (``train.py`` registers the run's
    own with ``use_teacher``: ``dagger.make_teacher``, transport's ``core.teacher.TransportTeacher``
    or rotation's ``core.scripted.AgreeingRotationTeacher``; unregistered, a default
    ``TransportTeacher``) on each agent's own world-layout observation ``info["obs"]`` and the
    goal (nothing privileged), scaled to [-1, 1], its own trigger as alpha. ``train.py`` passes
    ``obs``; the same rule labels every transition when ``TrainConfig.bc_target`` is
    ``teacher``."""
    from etcc_agent.core.teacher import TransportTeacher
    t = _TEACHERS.get(id(task))
    if t is None or t.task is not task:
        t = _TEACHERS[id(task)] = TransportTeacher(task)
    a = t.act(info["obs"], np.asarray(info["goal_pos"])[:, None, :],
              np.asarray(info["goal_yaw"])[:, None])
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    return np.clip(a / scale, -1.0, 1.0).astype(np.float32)


_TEACHERS: dict = {}


def use_teacher(task, teacher) -> None:
    """The guide ``teacher`` acts with ``teacher`` on ``task`` from now on (a trainer's
    ``teacher_set``), not a default ``TransportTeacher``."""
    _TEACHERS[id(task)] = teacher


GUIDES = {"pusher": guided_action, "scripted": scripted_action, "agree": agree_action,
          "teacher": teacher_action}

#: State keys the guides read (``train.py`` passes these of the env's state/info; ``c`` is absent
#: right after a reset, where it is zero).
GUIDE_KEYS = ("payload_pos", "payload_yaw", "payload_vel", "payload_omega", "goal_pos",
              "goal_yaw", "agent_pos", "agent_yaw", "e", "c", "obs")


def draw_arms(task, B: int, N: int, rng: np.random.Generator) -> np.ndarray:
    """Arm lengths ``[B, N]`` on the bar (rotation); the half is chosen from the agent's side."""
    L = float(np.abs(task.payload.vertices_array[:, 0]).max())
    mag = rng.uniform(0.4, 0.95, (B, N)) * L
    sign = rng.choice([-1.0, 1.0], (B, N))
    return mag * sign

