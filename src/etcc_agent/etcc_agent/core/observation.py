"""Per-agent observation vector o_i = [e, v, w, x_i, yaw_i, c_i] (paper Sec. IV-B.1, Eq. (policy)).

``OBS_LAYOUT`` fixes the column order (docs/design.md). Positions and velocities are in the world
frame; ``e = [x - x*, y - y*, wrap(theta - theta*)]``.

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


def error(payload_pos, payload_yaw, goal_pos, goal_yaw) -> np.ndarray:
    """Error vector ``e = [x - x*, y - y*, wrap(theta - theta*)]``, shape ``[..., 3]``.

    Args:
        payload_pos, goal_pos: ``[..., 2]``; payload_yaw, goal_yaw: ``[...]`` (radians).
    """
    dp = np.asarray(payload_pos, dtype=float) - np.asarray(goal_pos, dtype=float)
    if dp.shape[-1:] != (2,):
        raise ValueError(f"payload_pos/goal_pos must be [..., 2], got {dp.shape}")
    dyaw = np.asarray(wrap_angle(np.asarray(payload_yaw, float) - np.asarray(goal_yaw, float)))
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
          agent_pos, agent_yaw, c) -> np.ndarray:
    """Stack the observations of all agents.

    Args:
        payload_pos ``[..., 2]``, payload_yaw ``[...]``, payload_vel ``[..., 2]``,
        payload_omega ``[...]``, goal_pos ``[..., 2]``, goal_yaw ``[...]``: shared by every agent.
        agent_pos ``[..., N, 2]``, agent_yaw ``[..., N]``, c ``[..., N, 3]``: per agent.

    Returns:
        float32 ``[..., N, 12]`` in ``OBS_LAYOUT`` order.
    """
    e = error(payload_pos, payload_yaw, goal_pos, goal_yaw).astype(np.float32)
    vel = _last(payload_vel, 2, "payload_vel")
    omega = np.asarray(payload_omega, dtype=np.float32)[..., None]
    shared = _cat([e, vel, omega], "payload quantities")                      # [..., 6]
    pos = _last(agent_pos, 2, "agent_pos")
    yaw = np.asarray(agent_yaw, dtype=np.float32)[..., None]
    own = _cat([pos, yaw, _last(c, 3, "c")], "agent quantities")               # [..., N, 6]
    return _cat([shared[..., None, :], own], "payload vs agent batch dims")


def is_finite_obs(obs) -> np.ndarray:
    """True where a whole observation row is finite; ``[..., N, 12] -> bool [..., N]``."""
    return np.isfinite(np.asarray(obs)).all(-1)


def nonfinite_fields(obs) -> list[str]:
    """Names (``OBS_LAYOUT``) of the columns holding a NaN/inf anywhere in ``obs [..., 12]``."""
    bad = ~np.isfinite(np.asarray(obs)).reshape(-1, OBS_DIM).all(0)
    return [name for name, b in zip(OBS_LAYOUT, bad) if b]
