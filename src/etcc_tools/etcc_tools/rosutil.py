"""Small rclpy helpers shared by the etcc nodes (message types by name, QoS profiles)."""
from __future__ import annotations

import importlib


def msg_type(name: str):
    """Import a message class from 'pkg/msg/Name' (or 'pkg/Name'); ValueError when unknown."""
    parts = name.strip().split("/")
    if len(parts) == 2:
        parts = [parts[0], "msg", parts[1]]
    if len(parts) != 3 or not all(parts):
        raise ValueError(f"message type {name!r}: expected 'package/msg/Name'")
    pkg, kind, cls = parts
    try:
        module = importlib.import_module(f"{pkg}.{kind}")
        return getattr(module, cls)
    except (ImportError, AttributeError) as e:
        raise ValueError(f"message type {name!r} is not available: {e}") from None


def type_name(cls) -> str:
    """'pkg/msg/Name' of a message class (the inverse of msg_type)."""
    module = cls.__module__.split(".")
    return f"{module[0]}/{module[1]}/{cls.__name__}"
