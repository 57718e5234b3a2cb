"""Frames: Motive Y-up -> ROS Z-up (REP-103). quat_to_yaw is etcc_agent.core.geometry's.
"""
from __future__ import annotations

from typing import Sequence, Tuple

from etcc_agent.core.geometry import quat_to_yaw  # noqa: F401 (part of this API)

from .ids import Quat, Vec3

#: Rotation taking Motive Y-up world coordinates to Z-up: v_zup = YUP_TO_ZUP @ v_yup, i.e.
#: (x, y, z) -> (x, -z, y). It is +90 degrees about x, det +1.
YUP_TO_ZUP = ((1.0, 0.0, 0.0),
              (0.0, 0.0, -1.0),
              (0.0, 1.0, 0.0))


def yup_to_zup_vector(v: Sequence[float]) -> Vec3:
    """A position or a free vector (e.g. a marker offset) from Y-up to Z-up:
    (x, y, z) -> (x, -z, y)."""
    return (float(v[0]), -float(v[2]), float(v[1]))


def zup_to_yup_vector(v: Sequence[float]) -> Vec3:
    """Inverse of :func:`yup_to_zup_vector`: (x, y, z) -> (x, z, -y)."""
    return (float(v[0]), float(v[2]), -float(v[1]))


def yup_to_zup(pos: Sequence[float], quat: Sequence[float]) -> Tuple[Vec3, Quat]:
    """Convert a Motive Y-up pose to ROS Z-up (REP-103).

    Motive's default world: y up, x and z on the floor (right-handed; with the calibration square
    the ground-plane axes follow the square). REP-103: z up, x forward, y left. The mapping
    (x, y, z) -> (x, -z, y) is the rotation R = Rx(+90 deg) (det +1, a proper rotation; a mere
    swap of y and z would be a reflection and turn right-handed poses into left-handed ones). It
    keeps x, sends the up axis y to z, and z to -y; it is the Z-up right-handed convention
    OptiTrack documents for its C3D export (export x = +x, y = -z, z = +y). Any other proper
    rotation about z differs only in where the arena's x axis points (mocap_optitrack for ROS 1
    uses (-x, z, y), ours turned by 180 degrees); whether Motive's own "Up Axis: Z" streaming
    option uses exactly this mapping is not verified (docs/natnet.md).

    The orientation is converted consistently: the body frame is re-expressed with the same R
    (a body modelled in Motive with its local y up gets its local z up), q' = r * q * r^-1 with
    r the quaternion of R. For a unit quaternion that is the vector part rotated by R and the
    scalar part unchanged: (qx, qy, qz, qw) -> (qx, -qz, qy, qw). Then for any body-frame vector v,
    rot(q', R v) = R rot(q, v), so positions, marker offsets and orientations stay consistent.
    """
    return ((float(pos[0]), -float(pos[2]), float(pos[1])),
            (float(quat[0]), -float(quat[2]), float(quat[1]), float(quat[3])))


def zup_to_yup(pos: Sequence[float], quat: Sequence[float]) -> Tuple[Vec3, Quat]:
    """Inverse of :func:`yup_to_zup` (what the emulator uses to stream Motive's default Y-up)."""
    return ((float(pos[0]), float(pos[2]), -float(pos[1])),
            (float(quat[0]), float(quat[2]), -float(quat[1]), float(quat[3])))
