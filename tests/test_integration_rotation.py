"""Integration: the real processes (simulator + 5 agents + recorder) through a rotation episode.

Checks from the recorded bag alone: the payload reaches the goal; every live link is symmetric at
every step, and its estimates go both ways in every round; C counted from the Estimate messages
in the bag equals the count in the telemetry; and killing one agent process mid-run leaves the
others running and its robot stopped.
The scripted controller drives (deterministic, no trained policy needed); a trained policy runs
through exactly the same node code (see test_agent_node / the demo).
"""
import collections
import math
import os
import signal
import time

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


def _ends(tel, unmatched) -> list:
    """For a failure message: what each end of an unmatched link said in its telemetry that step
    (status, its peers with gamma and rounds exchanged, messages sent, compute time), so that a
    one-way exchange can be told from a recorder loss or an overrun without rerunning."""
    out = []
    for k, _r, i, j, _a, _b in unmatched:
        for who in (i, j):
            m = tel.get(k, {}).get(who)
            out.append((k, who, None if m is None else {
                "status": m.status, "peers": list(m.neighbors), "gamma": list(m.gamma),
                "rounds": list(m.rounds_exchanged), "sent": m.messages_sent,
                "compute_ms": round(1e3 * m.compute_time, 1)}))
    return out


def test_rotation_episode_five_agents(tmp_path):
    from etcc_tools import analyze
    from etcc_tools.episode import EpisodeConfig, EpisodeRun

    bag = tmp_path / "bag"
    # reliable link topics: the checks below read every estimate from the bag, and a best-effort
    # recorder can drop some on a loaded machine. CI at 55dc5d7: tb3_1's rounds 1-2 of step 42
    # were missing from the bag while every live link was symmetric by the telemetry; the bag was
    # not yet checked against the telemetry first, so a recorder loss is likelier but unproven
    # (a real one-sided exchange would still fail the round check below)
    cfg = EpisodeConfig(task="rotation", n_agents=5, policy="scripted", seed=7, record=bag,
                        time_limit=400, link_qos="reliable")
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
    # the bag holds what the agents say they sent (else the checks below read a lossy record)
    sent = sum(m.messages_sent for v in tel.values() for m in v.values())
    by_sender = collections.Counter()
    for (k, _r, i, _j), c in est_pairs.items():
        by_sender[(k, i)] += c
    diff = [(k, i, m.messages_sent, by_sender[(k, i)]) for k, v in tel.items() for i, m in v.items()
            if m.messages_sent != by_sender[(k, i)]]
    assert n_est == sent, (f"{n_est} estimates in the bag, {sent} in the telemetry; "
                           f"(step, robot, telemetry, bag): {diff[:20]}")
    # on every link live at either end, each estimate i -> j has its j -> i in the same step and
    # round. A one-way estimate is allowed only on a link live at neither end by the step's
    # telemetry: the round-0 estimate that acknowledges a request (core.links: the estimate is
    # the ack) to a peer whose handshake closed before it arrived, or rounds sent before a late
    # "closed, off" dropped the link at the sender. The receiver drops them ("not live"), so
    # nothing uses them; they cost messages, so they must stay rare. Seen under load: step 16
    # round 0, tb3_4 and tb3_1 acked tb3_2, whose handshake took its 0.3 s timeout (2026-12-24)
    live = {k: {(m.robot, j) for m in v.values() for j, g in zip(m.neighbors, m.gamma) if g}
            for k, v in tel.items()}
    unmatched = [(k, r, i, j, c, est_pairs[(k, r, j, i)])
                 for (k, r, i, j), c in list(est_pairs.items())
                 if est_pairs[(k, r, j, i)] != c]
    on_live = [u for u in unmatched if {(u[2], u[3]), (u[3], u[2])} & live.get(u[0], set())]
    assert not on_live, (f"(step, round, i, j, n i->j, n j->i) on live links: {on_live[:20]}; "
                         f"both ends' telemetry: {_ends(tel, on_live[:4])}")
    one_way = sum(c - n for *_, c, n in unmatched if c > n)
    assert one_way <= max(4, 0.02 * n_est), (
        f"{one_way} of {n_est} estimates went one way on links that did not go live: "
        f"{unmatched[:20]}; both ends' telemetry: {_ends(tel, unmatched[:4])}")

    m, _ = analyze.analyze(analyze.load_run(bag))
    assert m["success"] and m["E"] <= math.radians(10)
    in_range = sum(c for (k, _r, _i, _j), c in est_pairs.items()
                   if m["first_step"] <= k <= m["last_step"])
    assert m["C"]["messages"] == in_range > 0


def _victim_record(bag, victim):
    """From the bag: the simulator's cmd_timeout events, the victim's cmd_vel (stamp, v, w) and its
    mocap twist (stamp, speed, |w|)."""
    import json

    from etcc_sim.sim_node import CMD_TIMEOUT
    from etcc_tools.bag import read_bag
    events, cmds, twist = [], [], []
    for topic, _t, _ns, m in read_bag(bag):
        if topic == CMD_TIMEOUT:
            events.append(json.loads(m.data))
        elif topic == f"/{victim}/cmd_vel":
            cmds.append((stamp_s(m.header.stamp), m.twist.linear.x, m.twist.angular.z))
        elif topic == f"/mocap/{victim}/twist":
            twist.append((stamp_s(m.header.stamp), math.hypot(m.twist.linear.x, m.twist.linear.y),
                          abs(m.twist.angular.z)))
    return events, cmds, twist


def test_killing_one_agent_leaves_the_others_running_and_its_robot_stopped(tmp_path):
    """The others run on: alive, stepping, and no command timeout of theirs in the bag. The dead
    agent's robot stopped, from the bag: the simulator marked its command timeout
    (/etcc/sim/cmd_timeout) after 0.5 s (cmd_timeout) plus at most one period after the last
    cmd_vel it got, that last command (in the bag) was not zero, nothing re-armed it, and its
    mocap twist is at rest in the periods right after the timeout. A run where the others stalled
    (a known bug, below) is an expected failure once the dead agent's checks have passed."""
    import rclpy
    from geometry_msgs.msg import TwistStamped

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry
    from etcc_tools.episode import EpisodeConfig, EpisodeRun

    bag = tmp_path / "bag"
    cfg = EpisodeConfig(task="rotation", n_agents=5, policy="scripted", seed=11, time_limit=400,
                        agent_exit="ignore", record=bag,
                        domain_id=int(os.environ.get("ROS_DOMAIN_ID", "33")))
    import io
    log = io.StringIO()
    run = EpisodeRun(cfg, out=log, log_dir=tmp_path / "logs").start()
    rclpy.init()
    node = rclpy.create_node("kill_probe")
    last_step, last_cmd = {}, {}
    for r in cfg.robot_names():
        node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                 lambda m: last_step.__setitem__(m.robot, m.step),
                                 profile("telemetry"))
        node.create_subscription(TwistStamped, topics.cmd_vel(r),
                                 lambda m, r=r: last_cmd.__setitem__(r, (m.twist.linear.x,
                                                                         m.twist.angular.z)),
                                 profile("cmd_vel"))

    def spin_until(pred, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not pred():
            rclpy.spin_once(node, timeout_sec=0.05)
        return pred()

    victim_name = "tb3_3"
    others = [r for r in cfg.robot_names() if r != victim_name]
    try:
        assert spin_until(lambda: len(last_step) == 5 and min(last_step.values()) >= 40, 200), \
            last_step
        # killed while driving: a robot that stood still anyway would prove nothing
        assert spin_until(lambda: last_cmd.get(victim_name, (0, 0)) != (0.0, 0.0), 60), last_cmd
        victim = next(p for p in run.launcher.procs if p.spec.name == f"agent_{victim_name}")
        os.killpg(victim.popen.pid, signal.SIGKILL)
        k_kill = max(last_step.values())
        assert spin_until(lambda: all(last_step[r] >= k_kill + 40 for r in others), 200), last_step
        assert victim.popen.poll() is not None
        assert last_step[victim_name] <= k_kill + 1, "the killed agent kept publishing"
        assert run.launcher.failed is None
        assert all(p.popen.poll() is None for p in run.launcher.procs
                   if p.spec.name != f"agent_{victim_name}")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        run.launcher.request_stop("test done")
        run.wait(60)

    events, cmds, twist = _victim_record(bag, victim_name)
    assert cmds and twist, f"no cmd_vel or twist of {victim_name} in the bag"
    mine = [e for e in events if e["robot"] == victim_name]
    assert len(mine) == 1, events
    ev = mine[0]
    t_last, v_last, w_last = cmds[-1]
    assert (v_last, w_last) != (0.0, 0.0), cmds[-3:]       # it was driving when it died
    assert ev["last_cmd"] == pytest.approx([v_last, w_last])  # the command the simulator held ...
    assert abs(ev["last_cmd_t"] - t_last) <= 0.1 + 1e-6, (ev, t_last)
    # ... and zeroed it after cmd_timeout (0.5 s sim time) plus at most one period (dT = 0.1 s)
    assert 0.5 < ev["t"] - ev["last_cmd_t"] <= 0.6 + 1e-6, ev
    assert t_last < ev["t"], "a cmd_vel after the timeout re-armed the robot"
    # physically: moving in the second before its last command, at rest in the three periods
    # after the timeout (rest: safety.REST_V / REST_W, 0.01 m/s and 0.05 rad/s). Later a robot
    # without power can still be pushed by the payload (0.057 m/s, no turn, in one run here).
    before = [(s, v, w) for s, v, w in twist if t_last - 1.0 < s <= t_last]
    assert any(v >= 0.01 or w >= 0.05 for _s, v, w in before), before
    after = [(s, v, w) for s, v, w in twist if ev["t"] + 1e-6 < s <= ev["t"] + 0.3 + 1e-6]
    # the recorder may miss one best-effort mocap twist under load (seen once at load 10): at
    # least two of the three periods must be in the bag, every one of them at rest
    assert len(after) >= 2, after
    assert all(v < 0.01 and w < 0.05 for _s, v, w in after), after
    # the others drove on: no command timeout of theirs. A known bug (docs/testing.md, "Bugs these
    # tests found"): in some runs (2 of 5 here, under load 9-12) the others stall for seconds
    # right after the kill, the simulator goes on without them and zeroes their commands too.
    stalled = sorted({e["robot"] for e in events if e["robot"] != victim_name})
    if stalled:
        pytest.xfail(f"known bug: killing {victim_name} stalled {stalled} (the simulator went on "
                     f"without them and timed out their commands at steps "
                     f"{sorted({e['step'] for e in events if e['robot'] != victim_name})})")
