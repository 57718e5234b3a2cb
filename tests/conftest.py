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
# the isolation `./etcc test` sets up (etcc_tools.testrun), also for a plain `pytest`: several tests
# start an episode on ROS_DOMAIN_ID (or a default of their own) and probe it from this process on
# rclpy's default domain, which without the variable is 0 - the probe then sees nothing ("the
# episode did not reach 5 s: {}", a local run of test_faults_join_leave on 2026-12-22)
for pkg in ("etcc_agent", "etcc_sim", "etcc_training", "etcc_mocap_bridge", "etcc_tools"):
    p = str(ROOT / "src" / pkg)
    if p not in sys.path:
        sys.path.insert(0, p)
from etcc_tools.testrun import isolate_ros  # noqa: E402  (needs the src/ paths above)

isolate_ros()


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


@pytest.fixture(scope="module")
def smoke_policy(tmp_path_factory):
    """A policy dir from a 2-episode `smoke` training run (transport, ours): an actor the
    evaluation tests can load and run (test_cli_evaluate, test_evaluate_robustness)."""
    import torch

    from etcc_training.config import make_config
    from etcc_training.train import train
    d = tmp_path_factory.mktemp("pol")
    torch.set_num_threads(1)
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "ours", "episodes": 2})
    train(cfg, d / "run", command="test", preset="smoke")
    return d / "run" / "policy"


@pytest.fixture
def agent_world():
    """One agent node in-process beside a fake world node, on one executor (tests marked ros).

    ``make(parameters, controller=None) -> (agent, world, executor)``: ``parameters`` are the
    agent's ROS parameter overrides ({name: value}); ``controller`` replaces its driver. Each file
    builds its own publishers and stepping on ``world`` (test_agent_node, test_bad_input); the
    nodes and the context are torn down after the test.
    """
    made = []

    def make(parameters: dict, controller=None):
        import rclpy
        from rclpy.parameter import Parameter

        from etcc_agent.agent_node import AgentNode

        ctx = rclpy.Context()
        rclpy.init(context=ctx)
        agent = AgentNode(context=ctx, parameter_overrides=[
            Parameter(k, value=v) for k, v in parameters.items()])
        made.append((ctx, agent))
        if controller is not None:
            agent.controller = controller
        world = rclpy.create_node("fake_world", context=ctx)
        made.append((ctx, world))
        ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
        ex.add_node(agent)
        ex.add_node(world)
        return agent, world, ex

    yield make
    import rclpy
    for _ctx, node in made:
        node.destroy_node()
    for ctx in dict.fromkeys(c for c, _n in made):
        rclpy.shutdown(context=ctx)
