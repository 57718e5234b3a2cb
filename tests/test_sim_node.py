"""The simulator node publishes the mocap contract (topics, types, frames, QoS, stamps), obeys
cmd_vel (Twist or TwistStamped), stops a robot whose commands stop, and serves reset/add/remove."""
import contextlib
import math
import threading
import time

import pytest

from etcc_agent.msgconv import stamp_s
from rostest_util import spin_until

pytestmark = pytest.mark.ros


@pytest.fixture
def sim():
    import rclpy

    with _sim_alone(None, time_limit=120, mode="realtime", rate=2.0,
                    cmd_vel_type="TwistStamped", cmd_timeout=0.5) as la:
        rclpy.init()
        node = rclpy.create_node("sim_probe")
        yield node
        node.destroy_node()
        rclpy.try_shutdown()
    assert la.failed is None


def test_mocap_contract_and_services(sim):
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import MocapFrame, MocapStatus
    from etcc_msgs.srv import AddRobot, RemoveRobot, ResetEpisode

    node = sim
    frames = []
    node.create_subscription(MocapFrame, topics.MOCAP_FRAME, frames.append, profile("mocap"))
    tb3_1_twists = {}
    poses = {b: [] for b in ("payload", "tb3_1", "tb3_2", "tb3_3", "tb3_9")}
    for b in poses:
        node.create_subscription(
            PoseStamped, topics.mocap_pose(b), poses[b].append, profile("mocap")
        )
    twists = []
    node.create_subscription(TwistStamped, topics.mocap_twist("tb3_1"),
                             lambda m: (twists.append(m), tb3_1_twists.setdefault(
                                 stamp_s(m.header.stamp), m)), profile("mocap"))
    # best effort (docs/ros_graph.md): a reliable subscriber matches no publisher, gets nothing
    reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    reliable_got = {t: [] for t in ("pose", "twist", "wrench", "status", "frame")}
    for kind, cls, name in (("pose", PoseStamped, topics.mocap_pose("payload")),
                            ("frame", MocapFrame, topics.MOCAP_FRAME),
                            ("twist", TwistStamped, topics.mocap_twist("tb3_1")),
                            ("wrench", WrenchStamped, topics.contact_wrench("tb3_1")),
                            ("status", MocapStatus, topics.MOCAP_STATUS)):
        node.create_subscription(cls, name, reliable_got[kind].append, reliable)
    wrenches, status, goal = [], [], []
    node.create_subscription(
        WrenchStamped, topics.contact_wrench("tb3_1"), wrenches.append, profile("wrench")
    )
    node.create_subscription(MocapStatus, topics.MOCAP_STATUS, status.append, profile("status"))
    assert spin_until(node, lambda: len(poses["tb3_1"]) > 5 and status, 30)
    # latched goal reaches a late subscriber
    node.create_subscription(PoseStamped, topics.GOAL, goal.append, profile("latched"))
    assert spin_until(node, lambda: goal, 10)
    assert goal[0].header.frame_id == "world"

    p = poses["payload"][-1]
    assert (
        p.header.frame_id == "world"
        and math.hypot(p.pose.position.x - 2, p.pose.position.y - 2) < 1e-6
    )
    stamps = [stamp_s(m.header.stamp) for m in poses["tb3_1"]]
    assert all(b > a for a, b in zip(stamps, stamps[1:]))
    assert all(abs(round(s / 0.1) * 0.1 - s) < 1e-6 for s in stamps), "stamps are frame times k*dT"
    assert reliable_got == {t: [] for t in reliable_got}, (
        "mocap poses, twists, wrenches and status must be best-effort (a reliable subscriber "
        "gets nothing)"
    )
    assert twists and all(t.header.frame_id == "world" for t in twists)
    assert all(abs(round(stamp_s(t.header.stamp) / 0.1) * 0.1 - stamp_s(t.header.stamp)) < 1e-6
               for t in twists), "twists are stamped with the frame time k*dT"
    assert wrenches and wrenches[-1].header.frame_id == "world"
    assert list(status[-1].bodies) == ["payload", "tb3_1", "tb3_2", "tb3_3"]
    # /mocap/frame: the same bodies, stamps and values as the per-body topics, in one message

    def matched():
        pose_stamps = {stamp_s(m.header.stamp) for m in poses["tb3_1"]}
        return [f for f in frames if stamp_s(f.header.stamp) in pose_stamps
                and stamp_s(f.header.stamp) in tb3_1_twists]
    # the frame, pose and twist readers match the publishers at different moments: wait for
    # frames whose pose and twist came too (CI once had 2 of 5 when the poses were in)
    spin_until(node, lambda: len(matched()) >= 3, 10)
    by_stamp = {b: {stamp_s(m.header.stamp): m for m in ms} for b, ms in poses.items()}
    both = matched()
    assert len(both) >= 3, (len(frames), len(by_stamp["tb3_1"]))
    for f in both:
        t = stamp_s(f.header.stamp)
        assert f.header.frame_id == "world" and list(f.bodies) == list(status[-1].bodies)
        assert len(f.poses) == 7 * len(f.bodies) and len(f.twists) == 6 * len(f.bodies)
        for i, b in enumerate(f.bodies):
            if t not in by_stamp[b]:
                continue
            q = by_stamp[b][t].pose
            assert list(f.poses[7 * i: 7 * i + 7]) == [
                q.position.x, q.position.y, q.position.z, q.orientation.x, q.orientation.y,
                q.orientation.z, q.orientation.w], b
        tw = tb3_1_twists[t].twist
        assert list(f.twists[6:12]) == [tw.linear.x, tw.linear.y, tw.linear.z, tw.angular.x,
                                        tw.angular.y, tw.angular.z]

    # cmd_vel moves the robot; silence stops it (cmd_timeout). Backwards: away from the payload
    # (forwards it soon pushes against the payload, whose contact stops it whatever the command)
    import json

    from rclpy.qos import DurabilityPolicy
    from std_msgs.msg import String
    timeouts = []      # reliable volatile, as docs/ros_graph.md gives /etcc/sim/cmd_timeout
    node.create_subscription(String, "/etcc/sim/cmd_timeout",
                             lambda m: timeouts.append(json.loads(m.data)), reliable)
    cmd = node.create_publisher(TwistStamped, topics.cmd_vel("tb3_1"), profile("cmd_vel"))

    def call(srv_type, srv_name, **kw):
        cli = node.create_client(srv_type, srv_name)
        assert cli.wait_for_service(timeout_sec=10)
        fut = cli.call_async(srv_type.Request(**kw))
        assert spin_until(node, fut.done, 10)
        return fut.result()

    # a fresh episode (20 s of sim time, 10 s of wall time at rate 2) for the 4 s below: an
    # episode ending meanwhile would reset the robots and stop tb3_1 whatever cmd_timeout does
    # (seen: no cmd_timeout message, the robot "stopped" by the reset)
    assert call(ResetEpisode, topics.SIM_RESET, seed=5, n_agents=0).success
    n0 = len(poses["tb3_1"])
    assert spin_until(node, lambda: len(poses["tb3_1"]) > n0 + 2, 10)
    start = poses["tb3_1"][-1].pose.position
    t_end = time.monotonic() + 2.0
    while time.monotonic() < t_end:
        m = TwistStamped()
        m.twist.linear.x = -0.2
        cmd.publish(m)
        spin_until(node, lambda: False, 0.05)
    moved = poses["tb3_1"][-1].pose.position
    assert math.hypot(moved.x - start.x, moved.y - start.y) > 0.05
    q = poses["tb3_1"][-1].pose.orientation
    yaw = 2 * math.atan2(q.z, q.w)
    v = twists[-1].twist.linear
    # the twist in the world frame: the commanded -0.2 m/s (under v_max 0.21) along the heading,
    # reached within 0.03 s (drive_force 8.6 N on 1.1 kg); yaw 0.105 rad here, so a body-frame
    # twist (linear.y = 0) is 0.021 m/s off
    assert (abs(v.x + 0.2 * math.cos(yaw)) < 0.01 and abs(v.y + 0.2 * math.sin(yaw)) < 0.01
            and abs(twists[-1].twist.angular.z) < 0.01), (yaw, twists[-1].twist)
    spin_until(node, lambda: False, 1.5)    # > cmd_timeout of sim time at rate 2
    a = poses["tb3_1"][-1].pose.position
    spin_until(node, lambda: False, 0.5)
    b = poses["tb3_1"][-1].pose.position
    assert math.hypot(b.x - a.x, b.y - a.y) < 1e-3, "robot kept driving after its commands stopped"
    v = twists[-1].twist.linear
    assert math.hypot(v.x, v.y) < 1e-3, "a stopped robot's mocap twist is zero"
    # (more than one only where the test's own publishing stalled for 0.5 s of sim time)
    mine = [m for m in timeouts if m["robot"] == "tb3_1"]
    assert mine and mine[-1]["last_cmd"] == [-0.2, 0.0], timeouts
    assert set(mine[-1]) == {"episode", "step", "t", "robot", "last_cmd", "last_cmd_t"}
    assert 0.5 <= mine[-1]["t"] - mine[-1]["last_cmd_t"] <= 0.5 + 0.1 + 1e-6, mine  # + a period
    for name in ("/clock", "/etcc/sim/cmd_timeout"):   # reliable, volatile (docs/ros_graph.md)
        infos = [i for i in node.get_publishers_info_by_topic(name) if i.node_name == "etcc_sim"]
        assert infos and all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE
                             and i.qos_profile.durability == DurabilityPolicy.VOLATILE
                             for i in infos), (name, [i.qos_profile for i in infos])

    r = call(AddRobot, topics.SIM_ADD_ROBOT, name="tb3_9", x=3.0, y=3.5, yaw=0.0)
    assert r.success, r.message
    assert spin_until(node, lambda: len(poses["tb3_9"]) > 2, 10)
    assert not call(AddRobot, topics.SIM_ADD_ROBOT, name="tb3_9", x=0.0, y=0.0, yaw=0.0).success
    assert not call(AddRobot, topics.SIM_ADD_ROBOT, name="bad name", x=0.0, y=0.0, yaw=0.0).success
    r = call(RemoveRobot, topics.SIM_REMOVE_ROBOT, name="tb3_2")
    assert r.success, r.message
    spin_until(node, lambda: False, 0.5)
    n2 = len(poses["tb3_2"])
    spin_until(node, lambda: False, 1.0)
    assert len(poses["tb3_2"]) == n2, "a removed robot is no longer published"
    assert list(status[-1].bodies) == ["payload", "tb3_1", "tb3_3", "tb3_9"]
    r = call(ResetEpisode, topics.SIM_RESET, seed=42, n_agents=0)
    assert r.success and r.seed == 42
    t_before = stamps[-1]
    spin_until(node, lambda: False, 0.5)
    assert stamp_s(poses["tb3_1"][-1].header.stamp) > t_before, (
        "time never runs backwards across a reset"
    )


def test_per_body_topics_reach_a_subscriber_that_joins_late(sim):
    """The simulator builds a per-body pose / twist and /mocap/status only while something
    subscribes (agents read /mocap/frame): a reader that joins later gets them from the next
    frames on, as from the bridge."""
    from geometry_msgs.msg import PoseStamped, TwistStamped

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import MocapFrame, MocapStatus

    node = sim
    frames = []
    node.create_subscription(MocapFrame, topics.MOCAP_FRAME, frames.append, profile("mocap"))
    assert spin_until(node, lambda: len(frames) > 5, 30)
    poses, twists, status = [], [], []
    node.create_subscription(PoseStamped, topics.mocap_pose("tb3_2"), poses.append,
                             profile("mocap"))
    node.create_subscription(TwistStamped, topics.mocap_twist("payload"), twists.append,
                             profile("mocap"))
    node.create_subscription(MocapStatus, topics.MOCAP_STATUS, status.append, profile("status"))
    assert spin_until(node, lambda: len(poses) > 2 and len(twists) > 2 and len(status) > 2, 15), (
        len(poses), len(twists), len(status))

    def matched():     # frames whose tb3_2 pose also came on its own topic
        got = {stamp_s(m.header.stamp): m for m in poses}
        return [(f, got[stamp_s(f.header.stamp)]) for f in frames
                if stamp_s(f.header.stamp) in got]
    assert spin_until(node, lambda: matched(), 10), (len(frames), len(poses))
    for f, m in matched():
        i = list(f.bodies).index("tb3_2")
        assert [m.pose.position.x, m.pose.position.y] == list(f.poses[7 * i: 7 * i + 2])


@contextlib.contextmanager
def _sim_alone(log_dir, time_limit=60, **params):
    """The simulator on its own (rotation, 3 robots, no agent), for the duration of the block;
    yields its Launcher."""
    from etcc_tools.launcher import Launcher, ProcessSpec

    spec = ProcessSpec("sim", run=("etcc_sim", "sim_node"),
                       params=dict(task="rotation", n_agents=3, seed=3, **params))
    la = Launcher([spec], time_limit=time_limit, grace=3.0, log_dir=log_dir)
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    try:
        yield la
    finally:
        la.request_stop("test done")
        th.join(20)


def test_lockstep_max_rate_caps_sim_time_against_the_wall_clock(tmp_path):
    """`max_rate` caps a lockstep run at that many times real time. No agent answers here, so
    after the first step's wait the world runs as fast as it can (many times real time) unless
    capped: at max_rate 0.5 sim time moves at most half as fast as the wall clock. Only an upper
    bound on speed is asserted, which a loaded machine cannot break."""
    import rclpy
    from rosgraph_msgs.msg import Clock

    def sim_speed(max_rate):
        node = rclpy.create_node("max_rate_probe")
        seen = []          # (wall s, sim s)
        node.create_subscription(Clock, "/clock",
                                 lambda m: seen.append((time.monotonic(), stamp_s(m.clock))), 100)
        try:
            with _sim_alone(tmp_path / f"logs{max_rate}", mode="lockstep", start_timeout=0.5,
                            settle=0.0, lockstep_timeout=0.2, max_rate=max_rate):
                # from 1 s of sim time on (past the first step's wait), for 2 wall s
                assert spin_until(node, lambda: seen and seen[-1][1] >= 1.0, 60), seen[-3:]
                i0 = len(seen) - 1
                spin_until(node, lambda: time.monotonic() - seen[i0][0] >= 2.0, 10)
                (w0, s0), (w1, s1) = seen[i0], seen[-1]
                return (s1 - s0) / (w1 - w0)
        finally:
            node.destroy_node()

    rclpy.init()
    try:
        capped, free = sim_speed(0.5), sim_speed(0.0)
    finally:
        rclpy.try_shutdown()
    # at 0.5 x real time: 2 wall s are at most 1 s of sim time and a step (the first at once)
    assert 0.0 < capped <= 0.5 + 0.1 / 2.0, capped
    print(f"FIGURE lockstep sim speed without agents: {free:.1f} x real time free, "
          f"{capped:.2f} x with max_rate 0.5")


def test_realtime_waits_for_its_agents_only_when_asked(tmp_path):
    """wait_for_agents in realtime: frame 0 (the first /clock) only once every robot's agent is
    up, here never, so after start_timeout (2 s); without it the clock starts at once. An
    episode asks for it in realtime (etcc_tools.episode.specs_for)."""
    import rclpy
    from rosgraph_msgs.msg import Clock

    from etcc_tools.episode import EpisodeConfig, specs_for

    sim = next(s for s in specs_for(EpisodeConfig(mode="realtime")) if s.name == "sim")
    assert sim.params["wait_for_agents"] is True

    def first_clock_after(**extra):
        node = rclpy.create_node("wait_probe")
        seen = []
        node.create_subscription(Clock, "/clock", lambda m: seen.append(time.monotonic()), 10)
        t0 = time.monotonic()
        try:
            with _sim_alone(tmp_path / f"logs{len(extra)}", mode="realtime", start_timeout=2.0,
                            settle=0.0, **extra):
                assert spin_until(node, lambda: seen, 60)
                return seen[0] - t0
        finally:
            node.destroy_node()

    rclpy.init()
    try:
        waited, free = first_clock_after(wait_for_agents=True), first_clock_after()
    finally:
        rclpy.try_shutdown()
    assert waited >= 2.0, waited            # start_timeout passed without agents
    print(f"FIGURE realtime first /clock: {free:.2f} s free, {waited:.2f} s with "
          "wait_for_agents and no agents (start_timeout 2 s)")
