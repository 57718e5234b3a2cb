"""Helpers for tests that run real ROS processes."""
from __future__ import annotations

import os
import random
import re
import time

import numpy as np


def fresh_domain() -> int:
    """A ROS domain for a test's own episode: 20..101, not the run's ROS_DOMAIN_ID. Never above
    101: on Linux, DDS ports of higher domains fall in the ephemeral range (32768-60999), where
    another socket can hold one (ROS 2 docs, "About Domain ID": choose 0..101)."""
    mine = os.environ.get("ROS_DOMAIN_ID")
    return random.choice([d for d in range(20, 102) if str(d) != mine])


def fill_message(cls, seed: int = 0):
    """A message of `cls` with every field set to a non-default, reproducible value."""
    rnd = random.Random(seed)
    msg = cls()
    for name, typ in cls.get_fields_and_field_types().items():
        setattr(msg, name, _value(typ, rnd, name))
    return msg


def _scalar(typ: str, rnd: random.Random, name: str):
    if typ == "string":
        return f"{name}-{rnd.randint(0, 999)}-é"
    if typ == "boolean":
        return True
    if typ in ("double", "float"):
        return float(np.float32(rnd.uniform(-1e3, 1e3)))  # float32-exact so 'float' survives
    m = re.fullmatch(r"(u?)int(8|16|32|64)", typ)
    if m:
        bits = int(m.group(2))
        hi = 2 ** bits - 1 if m.group(1) else 2 ** (bits - 1) - 1
        return rnd.randint(1, hi)
    if typ in ("octet", "byte"):
        return bytes([rnd.randint(1, 255)])
    if typ == "char":
        return rnd.randint(1, 127)
    return None


def _value(typ: str, rnd: random.Random, name: str):
    if typ == "std_msgs/Header":
        from std_msgs.msg import Header
        h = Header()
        h.stamp.sec, h.stamp.nanosec, h.frame_id = (rnd.randint(1, 2**31 - 1),
                                                    rnd.randint(0, 999_999_999), "world")
        return h
    m = re.fullmatch(r"(.+)\[(\d+)\]", typ)
    if m:
        vals = [_scalar(m.group(1), rnd, name) for _ in range(int(m.group(2)))]
        return np.array(vals) if m.group(1) in ("double", "float") else vals
    m = re.fullmatch(r"sequence<(.+)>", typ)
    if m:
        inner = m.group(1)
        vals = [_scalar(inner, rnd, name) for _ in range(3)]
        if inner == "boolean":
            vals = [True, False, True]
        return vals
    v = _scalar(typ, rnd, name)
    if v is None:
        raise NotImplementedError(f"fill_message: field {name} of type {typ}")
    return v


def messages_equal(a, b) -> bool:
    for name in type(a).get_fields_and_field_types():
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            if not np.array_equal(np.asarray(x), np.asarray(y)):
                return False
        elif hasattr(x, "get_fields_and_field_types"):
            if not messages_equal(x, y):
                return False
        elif (list(x) != list(y) if isinstance(x, (list, tuple)) or type(x).__name__ == "array"
              else x != y):
            return False
    return True


def spin_until(node, predicate, timeout: float, executor=None) -> bool:
    import rclpy
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if executor is not None:
            executor.spin_once(timeout_sec=0.05)
        else:
            rclpy.spin_once(node, timeout_sec=0.05)
        if predicate():
            return True
    return predicate()
