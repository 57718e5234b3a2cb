"""Integration: the real processes (simulator + 5 agents + recorder) through a rotation episode.

Checks from the recorded bag alone: the payload reaches the goal; every live link is symmetric at
every step; C counted from the Estimate messages in the bag equals the count in the telemetry; and
killing one agent process mid-run leaves the others running and its robot stopped.
The scripted controller drives (deterministic, no trained policy needed); a trained policy runs
through exactly the same node code (see test_agent_node / the demo).
"""
import collections
import math
import os
import signal
import time

import numpy as np
import pytest

from etcc_agent.msgconv import stamp_s

pytestmark = [pytest.mark.ros, pytest.mark.slow]


def _telemetry(bag):
    from etcc_tools.bag import read_bag
    tel = collections.defaultdict(dict)       # step -> robot -> msg
    n_est = 0
    est_pairs = collections.Counter()
    for topic, _t, _ns, m in read_bag(bag):
        if topic.endswith("/etcc/telemetry"):
            tel[m.step][m.robot] = m
        elif topic.endswith("/estimate"):
            n_est += 1
            est_pairs[(m.step, m.round, m.sender, m.receiver)] += 1
    return tel, n_est, est_pairs


def test_rotation_episode_five_agents(tmp_path):
    from etcc_tools import analyze
    from etcc_tools.episode import EpisodeConfig, EpisodeRun

    bag = tmp_path / "bag"
    cfg = EpisodeConfig(task="rotation", n_agents=5, policy="scripted", seed=7, record=bag,
                        time_limit=400)
    rc, summaries = EpisodeRun(cfg, log_dir=tmp_path / "logs").run()
    assert rc == 0 and summaries, f"episode failed, logs in {tmp_path / 'logs'}"
    s = summaries[-1]
    assert s["steps"] == 200
    assert s["success"], f"payload did not reach the goal: {s}"
    assert s["error_yaw_deg"] <= 10.0

    tel, n_est, est_pairs = _telemetry(bag)
    steps = sorted(k for k, v in tel.items() if len(v) == 5)
    assert len(steps) >= 195, f"only {len(steps)} steps with telemetry from all 5 agents"
    asym = 0
    live_total = 0
    for k in steps:
        live = {(m.robot, j) for m in tel[k].values() for j, g in zip(m.neighbors, m.gamma) if g}
        live_total += len(live)
        asym += sum((j, i) not in live for i, j in live)
    assert live_total > 0, "no link was ever live: the test would prove nothing"
    assert asym == 0, f"{asym} directed live links without their reverse"
    # every estimate i -> j has its j -> i in the same step and round
    unmatched = [(k, r, i, j, c, est_pairs[(k, r, j, i)]) for (k, r, i, j), c in list(est_pairs.items())
                 if est_pairs[(k, r, j, i)] != c]
    assert not unmatched, f"(step, round, i, j, n i->j, n j->i): {unmatched[:20]}"
    sent = sum(m.messages_sent for v in tel.values() for m in v.values())
    by_sender = collections.Counter()
    for (k, _r, i, _j), c in est_pairs.items():
        by_sender[(k, i)] += c
    diff = [(k, i, m.messages_sent, by_sender[(k, i)]) for k, v in tel.items() for i, m in v.items()
            if m.messages_sent != by_sender[(k, i)]]
    assert n_est == sent, f"{n_est} estimates in the bag, {sent} in the telemetry; (step, robot, telemetry, bag): {diff[:20]}"

    m, _ = analyze.analyze(analyze.load_run(bag))
    assert m["success"] and m["E"] <= math.radians(10)
    in_range = sum(c for (k, _r, _i, _j), c in est_pairs.items() if m["first_step"] <= k <= m["last_step"])
    assert m["C"]["messages"] == in_range > 0


def test_killing_one_agent_leaves_the_others_running_and_its_robot_stopped(tmp_path):
    import rclpy
    from geometry_msgs.msg import TwistStamped
    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry
    from etcc_tools.episode import EpisodeConfig, EpisodeRun

    cfg = EpisodeConfig(task="rotation", n_agents=5, policy="scripted", seed=11, time_limit=400,
                        agent_exit="ignore", domain_id=int(os.environ.get("ROS_DOMAIN_ID", "33")))
    import io
    log = io.StringIO()
    run = EpisodeRun(cfg, out=log, log_dir=tmp_path / "logs").start()
    rclpy.init()
    node = rclpy.create_node("kill_probe")
    last_step, twist = {}, {}
    for r in cfg.robot_names():
        node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                 lambda m: last_step.__setitem__(m.robot, m.step), profile("telemetry"))
        node.create_subscription(TwistStamped, topics.mocap_twist(r),
                                 lambda m, r=r: twist.__setitem__(r, (stamp_s(m.header.stamp),
                                                                      m.twist.linear.x, m.twist.linear.y, m.twist.angular.z)),
                                 profile("mocap"))

    def spin_until(pred, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not pred():
            rclpy.spin_once(node, timeout_sec=0.05)
        return pred()

    try:
        assert spin_until(lambda: len(last_step) == 5 and min(last_step.values()) >= 40, 200), last_step
        victim = next(p for p in run.launcher.procs if p.spec.name == "agent_tb3_3")
        os.killpg(victim.popen.pid, signal.SIGKILL)
        k_kill = max(last_step.values())
        others = [r for r in cfg.robot_names() if r != "tb3_3"]
        assert spin_until(lambda: all(last_step[r] >= k_kill + 40 for r in others), 200), last_step
        assert victim.popen.poll() is not None
        assert last_step["tb3_3"] <= k_kill + 1, "the killed agent kept publishing"
        # the simulator (like the robot's own heartbeat watchdog) zeroed the dead agent's command
        assert "tb3_3: no cmd_vel for" in log.getvalue() and "robot stopped" in log.getvalue()
        stopped_line = next(l for l in log.getvalue().splitlines() if "tb3_3: no cmd_vel for" in l)
        assert "[sim" in stopped_line
        assert run.launcher.failed is None
        assert all(p.popen.poll() is None for p in run.launcher.procs if p.spec.name != "agent_tb3_3")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        run.launcher.request_stop("test done")
        run.wait(60)
