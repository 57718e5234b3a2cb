"""rclpy QoS profiles for the settings in etcc_agent.topics.QOS (the only rclpy import for QoS)."""
from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from etcc_agent.topics import qos_settings

_REL = {"reliable": ReliabilityPolicy.RELIABLE, "best_effort": ReliabilityPolicy.BEST_EFFORT}
_DUR = {"volatile": DurabilityPolicy.VOLATILE, "transient_local": DurabilityPolicy.TRANSIENT_LOCAL}


def profile(kind: str) -> QoSProfile:
    """The profile of ``kind`` (``topics.QOS``; the link reliability from ETCC_LINK_QOS)."""
    s = qos_settings(kind)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=s["depth"],
                      reliability=_REL[s["reliability"]], durability=_DUR[s["durability"]])
