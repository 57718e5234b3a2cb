"""One place for each concept (issue 15): the message helpers and a guard against new copies.

Quaternion -> yaw is ``etcc_agent.core.geometry.quat_to_yaw`` (natnet re-exports it), a stamp in
seconds ``etcc_agent.msgconv.stamp_s``, the dT/dt round count ``consensus.period_ratio`` /
``rounds_for``. The guard walks src/ and tests/ (ast) for the formulas written out again.
"""
import ast
import math
from pathlib import Path
from types import SimpleNamespace as NS

import pytest

from etcc_agent import msgconv
from etcc_agent.core import consensus, geometry
from etcc_agent.core.task import load_task, task_path
from etcc_mocap_bridge import natnet

ROOT = Path(__file__).resolve().parents[1]

#: Files others are changing now (issue 15, pending): their copies go in a later change.
PENDING: set[str] = set()      # none left



def _name(node) -> str:
    if isinstance(node, ast.Name):
        return node.id
    return node.attr if isinstance(node, ast.Attribute) else ""


def _copy_of(node) -> str | None:
    """What concept ``node`` writes out again, or None."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult) \
            and "nanosec" in (_name(node.left), _name(node.right)):
        return "stamp to seconds (msgconv.stamp_s)"
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div) \
            and _name(node.left) == "dT" and _name(node.right) == "dt":
        return "dT/dt ratio (consensus.period_ratio / rounds_for)"
    if isinstance(node, ast.Call) and _name(node.func) == "atan2" and node.args \
            and {"w", "z"} <= {_name(n) for n in ast.walk(node.args[0])}:
        return "quaternion to yaw (geometry.quat_to_yaw, msgconv.yaw_of)"
    return None


HOME = {"src/etcc_agent/etcc_agent/msgconv.py", "src/etcc_agent/etcc_agent/core/geometry.py",
        "src/etcc_agent/etcc_agent/core/consensus.py", "tests/test_one_source.py"}


def test_stamp_helpers():
    st = NS(sec=12, nanosec=345_000_000)
    assert msgconv.stamp_s(st) == pytest.approx(12.345, abs=1e-12)
    assert msgconv.stamp_ns(st) == 12_345_000_000
    big = NS(sec=2**31 - 1, nanosec=999_999_999)
    assert msgconv.stamp_ns(big) == (2**31 - 1) * 10**9 + 999_999_999


def test_yaw_of_a_message_is_the_geometry_function():
    assert natnet.quat_to_yaw is geometry.quat_to_yaw
    for yaw in (-3.0, -1.0, 0.0, 0.7, 3.1):
        q = NS(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))
        assert msgconv.yaw_of(q) == pytest.approx(yaw, abs=1e-12)
    assert msgconv.yaw_of(NS(x=0.0, y=0.0, z=1.0, w=0.0)) == math.pi     # never -pi
    assert msgconv.yaw_of(NS(x=0.0, y=0.0, z=0.0, w=0.0)) == 0.0         # degenerate: no turn


def test_rounds_come_from_one_function():
    task = load_task(task_path("rotation"))
    c = task.control
    assert c.rounds == consensus.period_ratio(c.dT, c.dt) == 5
    schemes = ("ours", "full", "random", "etc", "nocom")
    assert [consensus.rounds_for(s, c.dT, c.dt) for s in schemes] == [5, 5, 5, 1, 0]


def test_no_new_copies():
    found = []
    for path in sorted([*(ROOT / "src").rglob("*.py"), *(ROOT / "tests").rglob("*.py")]):
        rel = path.relative_to(ROOT).as_posix()
        if rel in PENDING or rel in HOME:
            continue
        for node in ast.walk(ast.parse(path.read_text(), rel)):
            what = _copy_of(node)
            if what:
                found.append(f"{rel}:{node.lineno}: {what}")
    assert not found, "use the one helper (see this file's docstring):\n" + "\n".join(found)
