"""Test-wide set-up: make the ROS-free packages importable straight from src/.

The ROS-free core (etcc_agent.core, etcc_sim.physics/env, etcc_mocap_bridge.natnet) must import
without a colcon install, so tests put the package source folders first on sys.path. Tests that
need rclpy or the generated etcc_msgs are marked `ros` and skip with a reason when the workspace
is not built (run them through `./etcc test`, which sources the workspace).
"""
import importlib.util
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
for pkg in ("etcc_agent", "etcc_sim", "etcc_mocap_bridge", "etcc_tools"):
    p = str(ROOT / "src" / pkg)
    if p not in sys.path:
        sys.path.insert(0, p)


def _have(mod: str) -> bool:
    try:
        return importlib.util.find_spec(mod) is not None
    except (ImportError, ValueError):
        return False


def pytest_configure(config):
    config.addinivalue_line("markers", "ros: needs rclpy and the built etcc_msgs workspace")
    config.addinivalue_line("markers", "slow: takes more than ~20 s")


def pytest_collection_modifyitems(config, items):
    if _have("rclpy") and _have("etcc_msgs"):
        return
    if os.environ.get("ETCC_REQUIRE_ROS") == "1":
        raise pytest.UsageError("ETCC_REQUIRE_ROS=1 but rclpy/etcc_msgs do not import: "
                                "the workspace is not built or not sourced (./etcc setup)")
    skip = pytest.mark.skip(reason="rclpy/etcc_msgs not importable: run through ./etcc test")
    for item in items:
        if "ros" in item.keywords:
            item.add_marker(skip)
