"""The recorder stores every topic's offered QoS, also for publishers that appear after it
subscribed (issue 13): before, a topic the recorder saw with subscribers only (an agent subscribing
to /etcc/estop or /etcc/goal before anyone published) was stored with `offered_qos_profiles: []`
for good, and a replay lost the latching."""
import threading
import time

import pytest
import yaml

pytestmark = pytest.mark.ros


def _wait(pred, timeout, node, what):
    import rclpy
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return
        rclpy.spin_once(node, timeout_sec=0.05)
    raise AssertionError(f"timed out waiting for {what}")


def test_late_publishers_get_their_offered_qos_in_the_bag(tmp_path):
    import io

    import rclpy
    from geometry_msgs.msg import PoseStamped
    from std_msgs.msg import Bool

    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry, LinkRequest
    from etcc_tools.launcher import Launcher, ProcessSpec

    bag = tmp_path / "rec"
    rclpy.init()
    node = rclpy.create_node("late_qos_test")
    # like agents at start: subscribers only, no publisher yet
    node.create_subscription(Bool, "/etcc/estop", lambda m: None, profile("latched"))
    node.create_subscription(PoseStamped, "/etcc/goal", lambda m: None, profile("latched"))
    node.create_subscription(LinkRequest, "/etcc/pair/tb3_1__tb3_7/request", lambda m: None,
                             profile("link"))
    node.create_subscription(LinkRequest, "/etcc/pair/tb3_1__tb3_8/request", lambda m: None,
                             profile("link"))
    out = io.StringIO()
    launcher = Launcher([ProcessSpec(name="recorder", run=("etcc_tools", "recorder"),
                                     params={"output": str(bag), "rescan_period": 0.2})],
                        time_limit=60, grace=5.0, out=out)
    th = threading.Thread(target=launcher.run, kwargs={"install_signal_handlers": False},
                          daemon=True)
    th.start()
    try:
        def subscribed(topics):
            return all(any(s.node_name == "recorder"
                           for s in node.get_subscriptions_info_by_topic(t))
                       for t in topics)
        _wait(lambda: subscribed(["/etcc/estop", "/etcc/goal", "/etcc/pair/tb3_1__tb3_7/request",
                                  "/etcc/pair/tb3_1__tb3_8/request"]), 30,
              node, "the recorder to subscribe to the publisher-less topics")
        time.sleep(0.5)
        # now the operator's e-stop, the goal and a late robot's telemetry appear
        estop = node.create_publisher(Bool, "/etcc/estop", profile("latched"))
        goal = node.create_publisher(PoseStamped, "/etcc/goal", profile("latched"))
        tel = node.create_publisher(AgentTelemetry, "/tb3_9/etcc/telemetry", profile("telemetry"))
        # a late publisher offering other than the contract (transient local on a volatile topic,
        # still matched): the bag keeps what was offered, not the contract's profile
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        odd = node.create_publisher(LinkRequest, "/etcc/pair/tb3_1__tb3_8/request",
                                    QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                                               durability=DurabilityPolicy.TRANSIENT_LOCAL))
        _wait(lambda: odd.get_subscription_count() >= 2, 30, node,
              "the recorder to match the odd publisher")
        _wait(lambda: all(p.get_subscription_count() >= 2 if p is not tel
                          else p.get_subscription_count() >= 1
                          for p in (estop, goal, tel)), 30, node,
              "the recorder to match the late publishers")
        estop.publish(Bool(data=True))
        g = PoseStamped()
        g.pose.orientation.w = 1.0
        goal.publish(g)
        tel.publish(AgentTelemetry(robot="tb3_9"))
        # a second, volatile publisher of the goal appears later still: its profile is added too
        goal2 = node.create_publisher(PoseStamped, "/etcc/goal", profile("link"))
        _wait(lambda: goal2.get_subscription_count() >= 1, 30, node, "the second goal publisher")
        time.sleep(1.0)      # a few rescans
    finally:
        launcher.request_stop("test done")
        th.join(timeout=30)
        node.destroy_node()
        rclpy.try_shutdown()
    assert launcher.failed is None, out.getvalue()
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    tm = {x["topic_metadata"]["name"]: x for x in meta["topics_with_message_count"]}

    def offered(t):
        q = tm[t]["topic_metadata"]["offered_qos_profiles"]
        return yaml.safe_load(q) if isinstance(q, str) else q

    for t in ("/etcc/estop", "/etcc/goal"):
        q = offered(t)
        assert q, f"{t}: offered_qos_profiles is empty"
        assert q[0]["durability"] == "transient_local" and q[0]["reliability"] == "reliable", (t, q)
        assert tm[t]["message_count"] == 1, t
    assert {x["durability"] for x in offered("/etcc/goal")} == {"transient_local", "volatile"}, \
        "the later publisher's profile is missing"
    q = offered("/tb3_9/etcc/telemetry")
    # (depth is not discovered: 0, as rosbag2 stores it)
    assert q and q[0]["reliability"] == "reliable", q
    q = offered("/etcc/pair/tb3_1__tb3_8/request")
    assert q and q[0]["durability"] == "transient_local", q   # offered; the contract says volatile
    # never published: stored with the contract's profile, not an empty list
    q = offered("/etcc/pair/tb3_1__tb3_7/request")
    assert (q and q[0]["reliability"] == "reliable"
            and tm["/etcc/pair/tb3_1__tb3_7/request"]["message_count"] == 0)
    # and the MCAP channel (what `ros2 bag play` reads) carries a profile too
    from mcap.reader import make_reader
    with open(next(bag.glob("*.mcap")), "rb") as f:
        chans = {c.topic: c for c in make_reader(f).get_summary().channels.values()}
    for t in ("/etcc/estop", "/etcc/goal"):
        assert "transient_local" in chans[t].metadata.get("offered_qos_profiles", ""), t
