"""Plain numbers from ROS message fields: stamps in seconds or nanoseconds, yaw of a quaternion.

Duck-typed (no rclpy import): anything with ``sec``/``nanosec`` is a stamp
(``builtin_interfaces/Time``, a ``header.stamp``, ``rosgraph_msgs/Clock.clock``), anything with
``x``/``y``/``z``/``w`` a quaternion, so the analysis of a bag and the tests use the same helpers
as the nodes. The geometry itself is ``etcc_agent.core.geometry.quat_to_yaw``.
"""
from __future__ import annotations

from etcc_agent.core.geometry import quat_to_yaw

NS_PER_S = 1_000_000_000


def stamp_s(stamp) -> float:
    """``stamp.sec + stamp.nanosec * 1e-9`` [s]."""
    return stamp.sec + stamp.nanosec * 1e-9


def stamp_ns(stamp) -> int:
    """The stamp as an int of nanoseconds (exact, for bag times)."""
    return int(stamp.sec) * NS_PER_S + int(stamp.nanosec)


def yaw_of(q) -> float:
    """Yaw about +z of a ``geometry_msgs/Quaternion`` (``geometry.quat_to_yaw``), in (-pi, pi]."""
    return quat_to_yaw((q.x, q.y, q.z, q.w))
