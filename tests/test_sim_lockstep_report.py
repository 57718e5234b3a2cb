"""The lockstep simulator never goes on without an agent silently (docs/security.md, "What the
analysis and the simulator report"): the step it advances without an agent's telemetry is logged
once when it starts and once when the agent is back, published on /etcc/sim/agents_dropped (JSON),
and counted per robot in the episode summary. Real processes: simulator + 3 agents in lockstep,
one agent hung (SIGSTOP) until the simulator has gone on without it for 5 steps, then resumed
(SIGCONT). The hang is timed by the simulator's own reports, in steps, not by the clock: without
the hung agent a step takes 5 to 120 ms (it depends on the machine), so a fixed 6 s hang, and
later a fixed 1 s of going on without it (CI, 2026-12-24: 110 steps in that second, the episode
over 0.7 s after SIGCONT, before the agent had caught up), let a fast machine finish the episode
before the agent was back."""
import io
import json
import os
import signal
import time

import pytest

pytestmark = [pytest.mark.ros, pytest.mark.slow]


def test_lockstep_sim_reports_the_agent_it_goes_on_without(tmp_path):
    import rclpy
    from std_msgs.msg import String

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry
    from etcc_tools.episode import EpisodeConfig, EpisodeRun

    domain = int(os.environ.get("ROS_DOMAIN_ID", "0"))     # the run's own (etcc test isolates it)
    # the others' waits for the hung peer: 0.2 s a phase (<= 1.4 s a step), well below the
    # simulator's lockstep_timeout (4 s)
    # settle: step 0 waits 4 s after the agents are up, so that this probe has found their
    # telemetry before the episode runs (CI, 2026-12-24: with the default 1 s it first saw tb3_2
    # at step 178 of 200, 12 ms a step, and the episode ended before the hung agent was back)
    cfg = EpisodeConfig(n_agents=3, policy="scripted", mode="lockstep", time_limit=180,
                        domain_id=domain, estop=False, sim_params=dict(settle=4.0),
                        agent_params=dict(frame_wait=0.2, handshake_timeout=0.2, round_timeout=0.2))
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = rclpy.create_node("lockstep_report_probe", context=ctx)
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    reports, steps = [], {r: -1 for r in cfg.robot_names()}
    node.create_subscription(String, "/etcc/sim/agents_dropped",
                             lambda m: reports.append(json.loads(m.data)), 1000)
    for r in steps:
        node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                 lambda m, r=r: steps.__setitem__(r, max(steps[r], m.step)),
                                 profile("telemetry"))

    def spin_until(pred, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not pred():
            ex.spin_once(timeout_sec=0.01)
        return pred()

    out = io.StringIO()
    run = EpisodeRun(cfg, out=out, log_dir=tmp_path / "logs").start()
    try:
        # early in the episode (200 steps), so that it goes on long after the agent is back
        assert spin_until(lambda: steps["tb3_2"] >= 3, 120), (steps, out.getvalue()[-3000:])
        stopped_at = steps["tb3_2"]
        hung = next(p for p in run.launcher.procs if p.spec.name == "agent_tb3_2")
        os.killpg(hung.popen.pid, signal.SIGSTOP)
        try:   # the simulator's wait for it (lockstep_timeout, 4 s), then 5 steps without it
            assert spin_until(lambda: len(reports) >= 5, 30), out.getvalue()[-3000:]
        finally:
            os.killpg(hung.popen.pid, signal.SIGCONT)
        spin_until(lambda: not run.thread.is_alive(), 150)      # every report received meanwhile
        rc, summaries = run.wait(1)
    finally:
        run.launcher.request_stop("test over")
        run.wait(60)
        node.destroy_node()
        rclpy.shutdown(context=ctx)
    text = out.getvalue()
    assert rc == 0 and summaries, text[-3000:]
    dropped = summaries[-1].get("agents_dropped")
    assert dropped and dropped.get("tb3_2", 0) >= 1, (dropped, text[-2000:])
    # published: one message per step advanced without an agent, naming it and why
    per_robot = {r: sum(r in m["dropped"] for m in reports) for r in steps}
    # a report of the episode's very last step can be lost as the simulator exits (seen once in
    # CI, 158 received against 159 counted, every robot): at most one less than the summary
    assert all(0 <= dropped.get(r, 0) - per_robot[r] <= 1 for r in steps), (per_robot, dropped)
    assert all(set(m["dropped"]) == set(m["why"]) for m in reports), reports
    assert [m["step"] for m in reports] == sorted({m["step"] for m in reports}), reports
    # logged when it starts (and when the agent is back), not once per step
    going = [ln for ln in text.splitlines() if "going on without" in ln]
    assert going and "'tb3_2'" in going[0], going
    assert all(any(f"'{r}'" in ln for ln in going) for r in dropped), going
    assert len(going) <= 3 < max(dropped.values()), (going, dropped)
    if set(dropped) != {"tb3_2"}:
        others = sorted(set(dropped) - {"tb3_2"})
        pytest.xfail(f"the simulator also went on without {others}: their last telemetry aged "
                     "during its own wait for tb3_2 (docs/testing.md, Bugs)")
    assert stopped_at < 150, (f"the probe first saw tb3_2 at step {stopped_at} of 200: too late "
                              "for it to be back before the end (discovery slower than settle)")
    assert text.count("['tb3_2'] reported again") == 1, text[-3000:]
