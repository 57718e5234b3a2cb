"""Planar geometry helpers shared by every part of etcc.

Conventions (docs/design.md): world frame ENU/Z-up, yaw about +z, counter-clockwise positive,
angles wrapped to the half-open interval (-pi, pi]. All functions accept any number of leading
batch dimensions and return numpy arrays (or a Python float for a scalar angle).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

TWO_PI = 2.0 * np.pi


def wrap_angle(a):
    """Wrap angle(s) in radians to (-pi, pi].

    ``-pi`` maps to ``+pi`` (the interval is closed on the right). NaN stays NaN.

    Args:
        a: float or array ``[...]``.

    Returns:
        Same shape as ``a``; a Python float when ``a`` is a scalar.
    """
    arr = np.asarray(a, dtype=float)
    w = np.mod(arr + np.pi, TWO_PI) - np.pi          # [-pi, pi)
    w = np.where(w <= -np.pi, w + TWO_PI, w)          # -pi -> +pi
    return float(w) if w.ndim == 0 else w


def rot2(theta) -> np.ndarray:
    """Rotation matrices ``R(theta)``, shape ``[..., 2, 2]``, mapping body to world vectors."""
    th = np.asarray(theta, dtype=float)
    c, s = np.cos(th), np.sin(th)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def rotate(v, theta) -> np.ndarray:
    """Rotate 2D vectors ``v [..., 2]`` by ``theta [...]`` (counter-clockwise), broadcasting."""
    v = np.asarray(v, dtype=float)
    th = np.asarray(theta, dtype=float)
    c, s = np.cos(th), np.sin(th)
    x, y = v[..., 0], v[..., 1]
    return np.stack([c * x - s * y, s * x + c * y], -1)


def to_body(v_world, yaw) -> np.ndarray:
    """Express world-frame vectors ``[..., 2]`` in a frame with heading ``yaw [...]``."""
    return rotate(v_world, -np.asarray(yaw, dtype=float))


def to_world(v_body, yaw) -> np.ndarray:
    """Express body-frame vectors ``[..., 2]`` (frame heading ``yaw``) in the world frame."""
    return rotate(v_body, yaw)


def quat_to_yaw(quat: Sequence[float]) -> float:
    """Heading about +z (ZYX yaw) of a Z-up quaternion ``(qx, qy, qz, qw)``, in (-pi, pi].

    Not normalised first: atan2 is scale-invariant for the two terms, so any non-zero quaternion
    gives the yaw of its normalised self (the all-zero quaternion gives 0). ROS messages:
    ``etcc_agent.msgconv.yaw_of(msg.orientation)``.
    """
    x, y, z, w = (float(c) for c in quat)
    n2 = x * x + y * y + z * z + w * w
    yaw = math.atan2(2.0 * (w * z + x * y), n2 - 2.0 * (y * y + z * z))
    return math.pi if yaw <= -math.pi else yaw
