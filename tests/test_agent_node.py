"""The agent node in-process against a fake mocap/sim: it drives from valid input and stops the
robot on stale poses, invalid input, invalid controller output, e-stop and shutdown."""
import math

import numpy as np
import pytest

from etcc_agent.msgconv import stamp_s

pytestmark = pytest.mark.ros


class FakeController:
    kind, scheme, name = "test", None, "fake"

    def __init__(self):
        self.out = np.array([0.1, 0.5, 1.0])

    def act(self, obs, goal):
        return self.out


@pytest.fixture
def rig(agent_world, request):
    """The agent beside a fake world. Poses go out as one /mocap/frame per step (the agent's
    default pose_input), or with ``@pytest.mark.parametrize("rig", ["topics"], indirect=True)``
    on the per-body /mocap/<body>/pose topics and the payload's /twist."""
    import rclpy
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Bool

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry, MocapFrame

    pose_input = getattr(request, "param", "frame")
    agent, world, ex = agent_world(
        dict(robot="tb3_1", policy="idle", use_sim_time=True, n_agents=3, pose_input=pose_input,
             auth="off"),   # link authentication is not what these tests check
        FakeController())

    class Rig:
        cmds, tel = [], []
        t = 1.0
        pose_ok = {"tb3_1": True, "payload": True}
        pose_override = {}

        def __init__(self):
            self.pose_input = pose_input
            self.pubs = {b: world.create_publisher(PoseStamped, topics.mocap_pose(b),
                                                   profile("mocap"))
                         for b in ("payload", "tb3_1")}
            self.frame_pub = world.create_publisher(MocapFrame, topics.MOCAP_FRAME,
                                                    profile("mocap"))
            self.extra_bodies = {}        # body -> (x, y): more bodies in the frames
            self.twist = world.create_publisher(TwistStamped, topics.mocap_twist("payload"),
                                                profile("mocap"))
            self.wrench = world.create_publisher(WrenchStamped, topics.contact_wrench("tb3_1"),
                                                 profile("wrench"))
            self.goal = world.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
            self.estop = world.create_publisher(Bool, topics.ESTOP, profile("latched"))
            self.clock = world.create_publisher(Clock, topics.CLOCK, 10)
            world.create_subscription(TwistStamped, topics.cmd_vel("tb3_1"),
                                      lambda m: self.cmds.append((self.t, m.twist.linear.x,
                                                                  m.twist.angular.z)),
                                      profile("cmd_vel"))
            world.create_subscription(AgentTelemetry, topics.telemetry("tb3_1"), self.tel.append,
                                      profile("telemetry"))
            g = PoseStamped()
            g.pose.orientation.w = 1.0
            self.goal.publish(g)

        def stamp(self):
            return rclpy.time.Time(seconds=self.t).to_msg()

        def body_pose(self, b):
            x, y = (2.0, 2.0) if b == "payload" else self.extra_bodies.get(b, (1.4, 1.0))
            return self.pose_override.get(b, x), y, math.sin(0.75), math.cos(0.75)

        def frame(self):
            if self.pose_input == "frame":
                fm = MocapFrame()
                fm.header.stamp = self.stamp()
                bodies = [b for b in self.pubs if self.pose_ok[b]] + list(self.extra_bodies)
                fm.bodies = bodies
                poses = []
                for b in bodies:
                    x, y, qz, qw = self.body_pose(b)
                    poses += [x, y, 0.0, 0.0, 0.0, qz, qw]
                fm.poses, fm.twists = poses, [0.0] * (6 * len(bodies))
                self.frame_pub.publish(fm)
            else:
                for b, pub in self.pubs.items():
                    if not self.pose_ok[b]:
                        continue
                    m = PoseStamped()
                    m.header.stamp = self.stamp()
                    x, y, qz, qw = self.body_pose(b)
                    m.pose.position.x, m.pose.position.y = x, y
                    m.pose.orientation.z, m.pose.orientation.w = qz, qw
                    pub.publish(m)
                tw = TwistStamped()
                tw.header.stamp = self.stamp()
                self.twist.publish(tw)
            w = WrenchStamped()
            w.header.stamp = self.stamp()
            w.wrench.force.x = 1.5
            self.wrench.publish(w)
            c = Clock()
            c.clock = self.stamp()
            self.clock.publish(c)

        def run_steps(self, n, wait=0.25):
            for _ in range(n):
                self.frame()
                n0 = len(self.tel)
                end = __import__("time").monotonic() + wait
                while __import__("time").monotonic() < end and len(self.tel) == n0:
                    ex.spin_once(timeout_sec=0.01)
                for _ in range(5):
                    ex.spin_once(timeout_sec=0.005)
                self.t += 0.1

        def last(self):
            return self.tel[-1]

        def last_cmd(self):
            return self.cmds[-1][1:]

    r = Rig()
    r.agent, r.world, r.ex, r.AgentTelemetry, r.Bool = agent, world, ex, AgentTelemetry, Bool
    # let discovery settle
    for _ in range(50):
        ex.spin_once(timeout_sec=0.02)
    return r


def test_status_codes_of_the_core_are_the_messages(rig):
    from etcc_agent.core import control_step as cs
    S = rig.AgentTelemetry
    assert (cs.OK, cs.WAITING, cs.STALE_POSE, cs.INVALID_INPUT, cs.INVALID_OUTPUT, cs.ESTOP) == (
        S.STATUS_OK, S.STATUS_WAITING, S.STATUS_STALE_POSE, S.STATUS_INVALID_INPUT,
        S.STATUS_INVALID_OUTPUT, S.STATUS_ESTOP)


@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
def test_drives_from_valid_input(rig):
    rig.run_steps(4)
    ok = [m for m in rig.tel if m.status == rig.AgentTelemetry.STATUS_OK]
    assert ok, [m.status for m in rig.tel]
    assert rig.last_cmd() == pytest.approx((0.1, 0.5))
    m = ok[-1]
    assert list(m.c_reset) == pytest.approx([1.5, 0.0, 0.0])
    assert list(m.u) == pytest.approx([0.1, 0.5])
    assert m.controller == "fake"


def test_velocity_is_clipped_to_the_robot_limits(rig):
    rig.agent.controller.out = np.array([5.0, -9.0, 1.0])
    rig.run_steps(4)
    assert rig.last_cmd() == pytest.approx((0.21, -2.6))
    assert list(rig.last().u_policy) == pytest.approx([5.0, -9.0])


@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
def test_stale_own_pose_stops_the_robot(rig):
    rig.run_steps(3)
    assert rig.last_cmd() != (0.0, 0.0)
    rig.pose_ok["tb3_1"] = False
    rig.run_steps(6)
    assert rig.last().status == rig.AgentTelemetry.STATUS_STALE_POSE
    assert rig.last_cmd() == (0.0, 0.0)


@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
def test_nan_pose_is_dropped_and_the_robot_stops(rig):
    rig.run_steps(3)
    rig.pose_override["payload"] = float("nan")
    rig.run_steps(6)
    assert rig.agent.bad_inputs >= 1
    assert rig.last().status == rig.AgentTelemetry.STATUS_STALE_POSE
    assert rig.last_cmd() == (0.0, 0.0)


def test_invalid_controller_output_stops_the_robot(rig):
    rig.run_steps(3)
    rig.agent.controller.out = np.array([np.nan, 0.0, 1.0])
    rig.run_steps(2)
    assert rig.last().status == rig.AgentTelemetry.STATUS_INVALID_OUTPUT
    assert rig.last_cmd() == (0.0, 0.0)


def test_estop_stops_and_release_resumes(rig):
    rig.run_steps(3)
    rig.estop.publish(rig.Bool(data=True))
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_ESTOP
    assert rig.last_cmd() == (0.0, 0.0)
    rig.estop.publish(rig.Bool(data=False))
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK
    assert rig.last_cmd() == pytest.approx((0.1, 0.5))


def test_shutdown_cleanup_publishes_three_zeros_on_a_live_context(rig):
    """What this covers: the cleanup that main() hands to rosnode.run_node
    (agent_node._stop_robot -> AgentNode.stop_robot), called directly while the context is live,
    publishes exactly three zero commands. It delivers no signal, so it does not show that a real
    SIGINT/SIGTERM reaches that cleanup with the context still up; that is
    tests/test_safety_stops.py::test_signal_sends_zero_three_times_and_exits_0 (real processes)."""
    from etcc_agent.agent_node import _stop_robot
    rig.run_steps(3)
    assert rig.last_cmd() == pytest.approx((0.1, 0.5))   # driving: a zero is news
    n = len(rig.cmds)
    _stop_robot(rig.agent)
    for _ in range(20):
        rig.ex.spin_once(timeout_sec=0.01)
    assert [c[1:] for c in rig.cmds[n:]] == [(0.0, 0.0)] * 3


# --- claims of docs/safety.md without a test before issue 17 ----------------------------------

def test_exception_in_a_step_stops_the_robot_with_invalid_output(rig):
    """docs/safety.md: "invalid controller output, an exception in a step -> zero, INVALID_OUTPUT";
    the node keeps running and drives again once the step works."""
    rig.run_steps(3)
    assert rig.last_cmd() == pytest.approx((0.1, 0.5))

    def boom(obs, goal):
        raise RuntimeError("controller bug")
    good = rig.agent.controller.act
    rig.agent.controller.act = boom
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_INVALID_OUTPUT
    assert rig.last_cmd() == (0.0, 0.0)
    rig.agent.controller.act = good
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK
    assert rig.last_cmd() == pytest.approx((0.1, 0.5))


def test_non_finite_observation_stops_the_robot_with_invalid_input(rig, monkeypatch):
    """docs/safety.md: a non-finite observation (inputs pass their checks, the observation built
    from them does not) -> zero, INVALID_INPUT; the controller is not asked."""
    from etcc_agent.core import control_step
    rig.run_steps(3)
    real = control_step.observation.build_one     # what ControlStep._act builds with

    def nan_c(*a, **kw):
        o = real(*a, **kw)
        o[..., 9] = np.nan
        return o
    monkeypatch.setattr(control_step.observation, "build_one", nan_c)
    asked = []
    rig.agent.controller.act = lambda obs, goal: asked.append(obs) or np.array([0.1, 0.5, 1.0])
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_INVALID_INPUT
    assert rig.last_cmd() == (0.0, 0.0)
    assert asked == []


def test_no_pose_yet_is_waiting_and_zero(rig):
    """docs/ros_graph.md step 2: an input that never arrived -> zero velocity, STATUS_WAITING
    (not STALE_POSE: nothing went stale)."""
    rig.pose_ok["payload"] = False
    rig.run_steps(4)
    assert rig.tel, "no telemetry while waiting"
    assert all(m.status == rig.AgentTelemetry.STATUS_WAITING for m in rig.tel), \
        [m.status for m in rig.tel]
    assert rig.cmds and all(c[1:] == (0.0, 0.0) for c in rig.cmds)
    rig.pose_ok["payload"] = True
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK


def test_estop_is_latched(rig):
    """docs/safety.md: /etcc/estop true is latched: one message holds every later step until
    false, and an agent started after it was sent is stopped from its first step (transient
    local QoS)."""
    from rclpy.parameter import Parameter

    from etcc_agent.agent_node import AgentNode
    rig.run_steps(2)
    rig.estop.publish(rig.Bool(data=True))
    rig.run_steps(10)
    assert [m.status for m in rig.tel[-9:]] == [rig.AgentTelemetry.STATUS_ESTOP] * 9
    assert rig.last_cmd() == (0.0, 0.0)
    late = AgentNode(context=rig.agent.context, parameter_overrides=[
        Parameter("robot", value="tb3_9"), Parameter("policy", value="idle"),
        Parameter("use_sim_time", value=True), Parameter("n_agents", value=3),
        Parameter("auth", value="off")])
    try:
        rig.ex.add_node(late)
        end = __import__("time").monotonic() + 5
        while __import__("time").monotonic() < end and not late.estop:
            rig.ex.spin_once(timeout_sec=0.02)
        assert late.estop, "an agent started after the e-stop did not get it"
    finally:
        rig.ex.remove_node(late)
        late.destroy_node()


@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
def test_stale_pose_stops_at_the_first_step_older_than_stale_after(rig):
    """docs/safety.md: an input older than stale_after (default 0.3 s) stops the robot. Pinned on
    the stamps (sim time, so no wall-clock margin): every step whose own pose is at most 0.25 s
    old drives, every step where it is more than 0.35 s old is STALE_POSE with zero (the step at
    exactly 0.3 s may go either way: 0.1 s steps in floating point)."""
    assert rig.agent.stale_after == 0.3
    rig.agent.wall_stale_after = 0.0   # the stamp check alone (wall clock: test_safety_stops.py)
    rig.run_steps(3)
    t_last = rig.t - 0.1               # stamp of the last pose of tb3_1
    rig.pose_ok["tb3_1"] = False
    n0, c0 = len(rig.tel), len(rig.cmds)
    rig.run_steps(7)
    S = rig.AgentTelemetry
    seen = {"ok": 0, "stale": 0}
    for m in rig.tel[n0:]:
        age = stamp_s(m.header.stamp) - t_last
        if age < 0.25:
            assert m.status == S.STATUS_OK, (age, m.status)
            seen["ok"] += 1
        elif age > 0.35:
            assert m.status == S.STATUS_STALE_POSE, (age, m.status)
            seen["stale"] += 1
    assert seen["ok"] >= 1 and seen["stale"] >= 2, seen
    assert rig.cmds[c0:] and rig.last_cmd() == (0.0, 0.0)


@pytest.mark.parametrize("rig", ["topics"], indirect=True)
def test_discovery_goes_on_after_a_burst_of_timer_calls(rig):
    """A CI failure (an agent never tracked a robot added 11 s before the end): rclpy's
    EventsExecutor can dispatch a due timer several times at once, and each rcl_timer_call moves
    that timer's next call one period on (a 1 s discovery timer went silent for as many seconds
    as the burst was long). Here every running timer of the agent gets such a burst of 8 calls;
    a robot whose pose topic appears after it must still be tracked within 2.5 s."""
    import time

    from geometry_msgs.msg import PoseStamped

    from etcc_agent import topics
    from etcc_agent.qos import profile
    for t in rig.agent.timers:
        if not t.is_canceled():
            for _ in range(8):
                with t.handle:
                    t.handle.call_timer()
    rig.world.create_publisher(PoseStamped, topics.mocap_pose("tb3_7"), profile("mocap"))
    end = time.monotonic() + 2.5
    while time.monotonic() < end and "tb3_7" not in rig.agent.pose_subs:
        rig.ex.spin_once(timeout_sec=0.01)
    assert "tb3_7" in rig.agent.pose_subs and "tb3_7" in rig.agent.pair_pubs


def test_a_robot_is_found_in_the_mocap_frame(rig):
    """pose_input:=frame (the default): a body that appears in /mocap/frame gets its pair topics
    and is a peer; the agent subscribes to no per-body pose topic."""
    rig.run_steps(2)
    assert "tb3_7" not in rig.agent.pair_pubs
    rig.extra_bodies["tb3_7"] = (1.6, 1.2)
    rig.run_steps(2)
    assert "tb3_7" in rig.agent.pair_pubs and "tb3_7" in rig.agent.sm.peers
    assert "tb3_7" in rig.agent.sm.tracks
    assert rig.agent.pose_subs == {}
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK


def test_a_malformed_mocap_frame_is_dropped_and_the_robot_stops(rig):
    """A frame whose pose array does not match its bodies is dropped whole and counted; a body
    name that is not a ROS name is ignored (no pair topics); a payload twist that is NaN in one
    component only is invalid input. Poses that stop coming stop the robot (stale)."""
    from etcc_msgs.msg import MocapFrame
    rig.run_steps(3)
    assert rig.last_cmd() != (0.0, 0.0)
    bad0 = rig.agent.bad_inputs
    rig.extra_bodies["bad name!"] = (1.0, 1.0)
    rig.run_steps(1)
    assert "bad name!" not in rig.agent.pair_pubs and rig.agent.pair_pubs.keys() <= {"tb3_2"}
    del rig.extra_bodies["bad name!"]
    fm = MocapFrame()
    fm.header.stamp = rig.stamp()
    fm.bodies = ["payload", "tb3_1"]
    fm.poses, fm.twists = [0.0] * 13, [0.0] * 12          # 13 != 2 x 7
    real_frame = rig.frame
    rig.frame = lambda: (rig.frame_pub.publish(fm), rig.clock.publish(
        __import__("rosgraph_msgs.msg", fromlist=["Clock"]).Clock(clock=rig.stamp())))
    rig.run_steps(6)
    assert rig.agent.bad_inputs > bad0
    assert rig.last().status == rig.AgentTelemetry.STATUS_STALE_POSE
    assert rig.last_cmd() == (0.0, 0.0)
    rig.frame = real_frame
    rig.run_steps(3)
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK
    bad1 = rig.agent.bad_inputs
    fm.poses = [2.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.4, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    fm.twists = [float("nan"), 0.0, 0.0, 0.0, 0.0, 0.0] + [0.0] * 6
    rig.frame_pub.publish(fm)
    for _ in range(20):
        rig.ex.spin_once(timeout_sec=0.01)
    assert rig.agent.bad_inputs == bad1 + 1


def test_one_clock_reader_per_agent_and_its_ticks_step_the_agent(rig):
    """Under sim time the agent ticks from rclpy's own /clock subscription (the TimeSource's):
    one reader of /clock per agent, not two (benchmarks/graph_bench.md, 2026-12-24), and the
    steps still run, one per /clock period."""
    rig.run_steps(4)
    infos = [i for i in rig.world.get_subscriptions_info_by_topic("/clock")
             if i.node_name == rig.agent.get_name()]
    assert len(infos) == 1, infos
    steps = [m.step for m in rig.tel]
    assert len(steps) >= 4 and steps == sorted(steps), steps
    # the ROS clock is set before the tick: the telemetry's step stamp is this period's
    assert rig.agent.get_clock().now().nanoseconds * 1e-9 == pytest.approx(rig.t - 0.1, abs=1e-6)
