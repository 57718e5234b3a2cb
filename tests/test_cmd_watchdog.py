"""cmd_watchdog (issue 7, docs/safety.md): a robot without a command timeout (TurtleBot3) must end
stopped when its agent dies.

In-process: the watchdog stays quiet while telemetry flows and before it ever heard the agent,
publishes zero once the telemetry stops, re-arms when it resumes, and holds zero during an e-stop.
Real processes: simulator in real time with its command timeout disabled (a TurtleBot3), agents,
and a watchdog for every robot but the last; the agents are killed with SIGKILL one after another.
The watched robots end stopped; the unwatched one keeps its last command (the hazard).
"""
import time

import pytest

pytestmark = pytest.mark.ros


@pytest.fixture
def wd():
    import rclpy
    from geometry_msgs.msg import TwistStamped
    from rclpy.parameter import Parameter
    from std_msgs.msg import Bool

    from etcc_agent import topics
    from etcc_agent.cmd_watchdog import CmdWatchdog
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    # no timeout given: the tests exercise the default (docs/safety.md: 0.5 s)
    node = CmdWatchdog(context=ctx, parameter_overrides=[Parameter("robot", value="tb3_1")])
    peer = rclpy.create_node("fake_agent", context=ctx)
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    ex.add_node(peer)

    class R:
        cmds = []
        tel = peer.create_publisher(AgentTelemetry, topics.telemetry("tb3_1"), profile("telemetry"))
        estop = peer.create_publisher(Bool, topics.ESTOP, profile("latched"))
        Bool_ = Bool

        def spin(self, seconds, telemetry=False):
            end = time.monotonic() + seconds
            nxt = 0.0
            while time.monotonic() < end:
                if telemetry and time.monotonic() >= nxt:
                    self.tel.publish(AgentTelemetry(robot="tb3_1"))
                    self.last_pub = time.monotonic()
                    nxt = self.last_pub + 0.1
                ex.spin_once(timeout_sec=0.01)

    r = R()
    r.node = node
    peer.create_subscription(TwistStamped, topics.cmd_vel("tb3_1"),
                             lambda m: r.cmds.append((time.monotonic(), m.twist.linear.x,
                                                      m.twist.angular.z)),
                             profile("cmd_vel"))
    r.spin(1.0)
    yield r
    node.destroy_node()
    peer.destroy_node()
    rclpy.shutdown(context=ctx)


def test_quiet_before_armed_and_while_telemetry_flows(wd):
    wd.spin(1.5)
    assert wd.cmds == [] and not wd.node.tripped, "tripped before the agent was ever heard"
    wd.spin(2.0, telemetry=True)
    assert wd.cmds == [] and wd.node.last_heard is not None


def test_zero_after_telemetry_stops_then_rearms(wd):
    wd.spin(1.0, telemetry=True)
    t_last = wd.last_pub     # the last telemetry sent: up to 0.1 s before the spin ended
    wd.spin(1.5)
    zeros = [c for c in wd.cmds if c[1:] == (0.0, 0.0)]
    assert zeros and len(zeros) == wd.node.zero_count, wd.cmds
    # the documented defaults: 0.5 s of silence, then zero 5 times, one per 50 ms check
    assert (wd.node.timeout, wd.node.check_period, wd.node.zero_count) == (0.5, 0.05, 5)
    # never before the timeout: the watchdog heard the last telemetry after it was sent, and
    # trips when its age exceeds 0.5 s (10 ms for the ROS vs monotonic clock); at most 0.5 s +
    # one check period (0.55 s), plus 0.45 s for scheduling on a loaded 2-core machine
    assert 0.49 < zeros[0][0] - t_last < 1.0, zeros[0][0] - t_last
    assert wd.node.trips == 1
    wd.spin(1.0, telemetry=True)                 # the agent is back: re-armed, quiet
    n = len(wd.cmds)
    wd.spin(0.3, telemetry=True)
    assert len(wd.cmds) == n and not wd.node.tripped
    wd.spin(1.5)                                 # and silent again: trips again
    assert wd.node.trips == 2


def test_estop_holds_zero_even_with_the_agent_alive(wd):
    wd.spin(0.5, telemetry=True)
    wd.estop.publish(wd.Bool_(data=True))
    wd.spin(1.0, telemetry=True)
    assert len([c for c in wd.cmds if c[1:] == (0.0, 0.0)]) >= 10
    wd.estop.publish(wd.Bool_(data=False))
    wd.spin(0.3, telemetry=True)
    n = len(wd.cmds)
    wd.spin(0.5, telemetry=True)
    assert len(wd.cmds) == n


@pytest.fixture(params=["realtime", "lockstep"])
def wd_sim(request):
    """The watchdog under use_sim_time, beside a fake simulator node (etcc_sim, parameter mode)
    whose /clock stands still at 5 s: a dead simulator (realtime), or one waiting for a slow agent
    step (lockstep)."""
    import rclpy
    from geometry_msgs.msg import TwistStamped
    from rclpy.parameter import Parameter
    from rosgraph_msgs.msg import Clock

    from etcc_agent import topics
    from etcc_agent.cmd_watchdog import CmdWatchdog
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    sim = rclpy.create_node("etcc_sim", context=ctx)
    sim.declare_parameter("mode", request.param)
    clock = sim.create_publisher(Clock, topics.CLOCK, 10)
    node = CmdWatchdog(context=ctx, parameter_overrides=[Parameter("robot", value="tb3_1"),
                                                         Parameter("use_sim_time", value=True)])
    peer = rclpy.create_node("fake_agent", context=ctx)
    tel = peer.create_publisher(AgentTelemetry, topics.telemetry("tb3_1"), profile("telemetry"))
    cmds = []
    peer.create_subscription(TwistStamped, topics.cmd_vel("tb3_1"),
                             lambda m: cmds.append(time.monotonic()), profile("cmd_vel"))
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    for n in (sim, node, peer):
        ex.add_node(n)

    def spin(seconds, telemetry=False):
        end, nxt = time.monotonic() + seconds, 0.0
        while time.monotonic() < end:
            if time.monotonic() >= nxt:
                m = Clock()
                m.clock.sec = 5              # frozen
                clock.publish(m)
                if telemetry:
                    tel.publish(AgentTelemetry(robot="tb3_1"))
                nxt = time.monotonic() + 0.1
            ex.spin_once(timeout_sec=0.01)
    end = time.monotonic() + 10
    while time.monotonic() < end and not node.sim_query.answered:
        spin(0.1)
    assert node.sim_query.answered and node.sim_query.timer.is_canceled(), \
        "the simulator's mode was not read"
    yield request.param, node, spin, cmds
    for n in (sim, node, peer):
        n.destroy_node()
    rclpy.shutdown(context=ctx)


def test_silence_under_a_frozen_clock_trips_the_watchdog_except_in_lockstep(wd_sim):
    """Silence is measured on the wall clock: with /clock frozen (the simulator died) the robot is
    still stopped; a lockstep simulator (time stands still while it waits) is asked for its mode
    and the watchdog then waits in sim time, as the simulator itself does."""
    mode, node, spin, cmds = wd_sim
    spin(1.0, telemetry=True)
    assert node.last_heard is not None and not cmds
    spin(1.5)
    if mode == "realtime":
        assert node.trips == 1 and len(cmds) == node.zero_count, (node.trips, cmds)
    else:
        assert node.sim_mode == "lockstep" and node.trips == 0 and not cmds, (node.trips, cmds)


@pytest.mark.slow
def test_sigkilled_agents_robot_ends_stopped(tmp_path):
    from etcc_tools import safety
    _watched_robots_end_stopped(safety.measure_crash(tmp_path, watchdog=True, n_agents=3))


@pytest.mark.slow
def test_hung_agents_robot_ends_stopped(tmp_path, monkeypatch):
    """docs/safety.md: an agent that hangs (SIGSTOP: alive, silent) is stopped like a killed one:
    its telemetry, the watchdog's heartbeat, stops. The launcher's SIGKILL ends it afterwards."""
    import os
    import signal

    from etcc_tools import safety

    def hang(run, r):
        p = next(p for p in run.launcher.procs if p.spec.name == f"agent_{r}")
        os.killpg(p.popen.pid, signal.SIGSTOP)
    monkeypatch.setattr(safety, "_kill", hang)
    _watched_robots_end_stopped(safety.measure_crash(tmp_path, watchdog=True, n_agents=3))


def test_ended_stopped_excuses_a_push_only_with_the_watchdogs_zero_in_force():
    """safety._ended_stopped: under the simulator's cmd_timeout a robot must be at rest (its
    agent's last command stays on cmd_vel); under cmd_watchdog its zero must be in force, and
    a push after that zero excuses motion."""
    from etcc_tools.safety import _ended_stopped
    rest = {"kill_to_rest_sim_s": 0.6, "moving_3s_after": False, "pushed_after_zero": []}
    moving = {"kill_to_rest_sim_s": None, "moving_3s_after": True, "pushed_after_zero": []}
    pushed = {**moving, "pushed_after_zero": ["tb3_3"]}
    for s, want in ((rest, True), (moving, False), (pushed, False)):
        assert _ended_stopped({**s, "watchdog": False, "last_cmd_in_force": [0.2, 0.0]}) is want
    for s, want in ((rest, True), (moving, False), (pushed, True)):
        assert _ended_stopped({**s, "watchdog": True, "last_cmd_in_force": [0.0, 0.0]}) is want
        assert not _ended_stopped({**s, "watchdog": True, "last_cmd_in_force": [0.2, 0.0]})


def _watched_robots_end_stopped(r):
    print(r)
    guarded = [s for s in r["samples"] if s["watchdog"]]
    control = [s for s in r["samples"] if not s["watchdog"]]
    assert len(guarded) == 2 and len(control) == 1, r["samples"]
    for s in guarded:
        # docs/safety.md: zero 0.55 s (wall) after the kill, measured. The agent's last telemetry
        # went out at most one control period (0.1 s) before the kill, so the watchdog trips
        # 0.4-0.55 s after it (timeout 0.5 s + one 50 ms check); up to 0.95 s more for
        # scheduling on a loaded 2-core machine (CI measured 1.01 s once beside its other tests;
        # the figure itself: benchmarks/reliability.md). The bound still fails a watchdog that
        # trips early, never, or on a timeout of 1.5 s or more.
        t = s["kill_to_zero_cmd_wall_s"]
        assert t is not None and 0.35 < t < 1.5, s
        assert s["last_cmd_in_force"] == [0.0, 0.0], s
        # at rest, unless something pushed it after its zero command: once (CI) the control,
        # spinning at 2 rad/s, and the bar it turned swept both stopped robots along
        pushed = s["pushed_after_zero"]
        assert pushed or (s["kill_to_rest_sim_s"] is not None and not s["moving_3s_after"]), s
        assert set(pushed) <= {"payload", *(x["robot"] for x in r["samples"])}, s
    assert r["all_stopped"], r
    # the control: nothing stops a robot whose agent died when it has neither a timeout nor a
    # watchdog
    assert control[0]["kill_to_zero_cmd_wall_s"] is None
    assert control[0]["last_cmd_in_force"] != [0.0, 0.0], control[0]
