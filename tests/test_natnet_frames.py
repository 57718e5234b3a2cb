"""Motive Y-up -> ROS Z-up (REP-103): a proper rotation, applied consistently to positions and
quaternions; heading extraction."""
import math

import numpy as np
from hypothesis import given, settings, strategies as st

from etcc_mocap_bridge import natnet as nn

coord = st.floats(-100, 100, allow_nan=False)
unit = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4).filter(
    lambda q: sum(c * c for c in q) > 1e-3).map(lambda q: tuple(np.array(q) / np.linalg.norm(q)))


def rot(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


R = np.array(nn.YUP_TO_ZUP)


def test_mapping_is_a_proper_rotation():
    assert np.allclose(R @ R.T, np.eye(3))
    assert np.isclose(np.linalg.det(R), 1.0)
    # it is +90 degrees about x: the quaternion (sin 45, 0, 0, cos 45)
    s = math.sqrt(0.5)
    assert np.allclose(rot((s, 0.0, 0.0, s)), R)
    # Motive's up (+y) becomes ROS up (+z); x is kept; Motive +z (towards the viewer) becomes -y
    assert nn.yup_to_zup_vector((0, 1, 0)) == (0, 0, 1)
    assert nn.yup_to_zup_vector((1, 0, 0)) == (1, 0, 0)
    assert nn.yup_to_zup_vector((0, 0, 1)) == (0, -1, 0)
    # a mere swap of y and z would be a reflection
    assert np.isclose(np.linalg.det(np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]])), -1.0)


@settings(max_examples=200, deadline=None)
@given(st.tuples(coord, coord, coord), unit, st.tuples(coord, coord, coord))
def test_pose_conversion_is_consistent(p, q, v):
    pz, qz = nn.yup_to_zup(p, q)
    assert np.allclose(pz, R @ np.array(p))
    assert np.allclose(pz, nn.yup_to_zup_vector(p))
    # the quaternion is conjugated by R: r q r^-1, i.e. R rot(q) R^T
    assert np.allclose(rot(qz), R @ rot(q) @ R.T, atol=1e-9)
    s = math.sqrt(0.5)
    assert np.allclose(qz, qmul(qmul((s, 0, 0, s), q), (-s, 0, 0, s)), atol=1e-12)
    # a point given in the body frame lands on the same world point in both frames
    world_y = np.array(p) + rot(q) @ np.array(v)
    world_z = np.array(pz) + rot(qz) @ (R @ np.array(v))
    assert np.allclose(world_z, R @ world_y, atol=1e-9)
    # unit norm kept, and the inverse undoes it exactly
    assert np.isclose(np.linalg.norm(qz), 1.0)
    back_p, back_q = nn.zup_to_yup(pz, qz)
    assert back_p == tuple(float(c) for c in p) and back_q == tuple(float(c) for c in q)


def test_identity_and_headings():
    ident = (0.0, 0.0, 0.0, 1.0)
    assert nn.yup_to_zup((0, 0, 0), ident)[1] == ident  # Motive's unrotated body stays unrotated
    for yaw in np.linspace(-math.pi + 1e-9, math.pi, 13):
        # a body turned by yaw about Motive's up axis (+y) ...
        q_y = (0.0, math.sin(yaw / 2), 0.0, math.cos(yaw / 2))
        _, q_z = nn.yup_to_zup((0, 0, 0), q_y)
        # ... is turned by the same yaw about ROS's up axis (+z)
        assert np.allclose(q_z, (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)))
        assert math.isclose(nn.quat_to_yaw(q_z), yaw, abs_tol=1e-9)


def test_quat_to_yaw_range_and_scale():
    assert nn.quat_to_yaw((0, 0, 1, 0)) == math.pi          # half turn: +pi, never -pi
    assert nn.quat_to_yaw((0, 0, -1, 0)) == math.pi
    assert nn.quat_to_yaw((0, 0, 0, 1)) == 0.0
    q = (0.0, 0.0, math.sin(0.3), math.cos(0.3))
    assert math.isclose(nn.quat_to_yaw(tuple(5 * c for c in q)), 0.6)
    assert math.isclose(nn.quat_to_yaw(tuple(-c for c in q)), 0.6)  # q and -q: same rotation
    # roll and pitch do not leak into the heading (ZYX yaw)
    roll = (math.sin(0.2), 0.0, 0.0, math.cos(0.2))
    yaw = (0.0, 0.0, math.sin(0.5), math.cos(0.5))
    assert math.isclose(nn.quat_to_yaw(qmul(yaw, roll)), 1.0)


def test_real_frame_heading_in_zup():
    """The RaceQuad of the capture, converted: a proper unit quaternion and a finite heading."""
    q = (-0.05459423, 0.5099482, 0.04370357, -0.8573577)
    p = (0.1744466, 1.4471314, -0.7343040)
    pz, qz = nn.yup_to_zup(p, q)
    assert pz[2] == p[1]  # height above the floor is Motive's y
    assert math.isclose(nn.quat_to_yaw(qz), math.atan2(*(rot(qz)[1::-1, 0])), abs_tol=1e-6)
