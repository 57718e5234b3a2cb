"""bridge_node against an in-process NatNet emulator on loopback: it publishes the mocap contract
(topics, types, frame, QoS) with the streamed poses to float32 precision, stamps mapped from the
server clock, velocities from successive poses; a body that loses tracking is flagged and not
published; garbage UDP on its socket is counted and survived; a silent server is reported and the
poses go stale so that an agent stops its robot."""
import math
import random
import socket
import struct
import threading
import time

import numpy as np
import pytest

from rostest_util import spin_until

pytestmark = pytest.mark.ros

from etcc_agent.msgconv import stamp_s  # noqa: E402
from etcc_mocap_bridge import natnet as nn  # noqa: E402
from etcc_mocap_bridge.emulator import EmulatedBody, NatNetEmulator  # noqa: E402

BODIES = [EmulatedBody(7, "Payload_Bar"), EmulatedBody(11, "TB3_one"), EmulatedBody(12, "TB3_two")]
ROBOTS_YAML = """\
format: etcc-robots-1
mocap: {up_axis: y, multicast: false}
payload: {rigid_body: Payload_Bar}
robots:
  - {name: tb3_1, rigid_body: TB3_one}
  - {name: tb3_2, id: 12, cmd_vel_type: Twist}
  - {name: tb3_3, rigid_body: TB3_three}
"""
V_PAYLOAD, W_PAYLOAD = (0.1, -0.05), 0.2


class Source:
    """Bodies moving at known velocities (ROS Z-up). Remembers every pose it served, as float32
    after the Y-up round trip the wire applies, so received poses can be matched exactly."""

    def __init__(self):
        self.t0 = self.sampled_at = time.monotonic()
        self.hide = set()
        self.served = set()
        self.lock = threading.Lock()

    def __call__(self):
        # the emulator stamps each frame with the moment its poses were sampled (frame_time):
        # a thread preempted between the emulator's clock read and this one under load must
        # not turn into a velocity error the bridge is blamed for
        self.sampled_at = time.monotonic()
        t = self.sampled_at - self.t0
        yaw = 0.3 + W_PAYLOAD * t
        out = {7: ((1.0 + V_PAYLOAD[0] * t, 2.0 + V_PAYLOAD[1] * t, 0.05),
                   (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))),
               11: ((0.5, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
               12: ((3.0, 1.5, 0.0), (0.0, 0.0, math.sin(0.5), math.cos(0.5))),
               13: ((2.0, 0.5, 0.0), (0.0, 0.0, 0.0, 1.0))}
        with self.lock:
            for bid in self.hide:
                out.pop(bid, None)
            for bid, (p, q) in out.items():
                yp, yq = nn.zup_to_yup(p, q)
                f = lambda v: tuple(float(np.float32(x)) for x in v)  # noqa: E731
                self.served.add((bid, nn.yup_to_zup(f(yp), f(yq))))
        return out


@pytest.fixture
def rig(tmp_path):
    import rclpy

    from etcc_tools.launcher import Launcher, ProcessSpec

    src = Source()
    emu = NatNetEmulator(BODIES, src, version=(4, 1), rate_hz=50.0, command_port=0, up_axis="y",
                         frame_time=lambda: src.sampled_at)
    emu.start()
    yaml_path = tmp_path / "robots.yaml"
    yaml_path.write_text(ROBOTS_YAML)
    spec = ProcessSpec("bridge", run=("etcc_mocap_bridge", "bridge_node"),
                       params=dict(robots=str(yaml_path), server_address="127.0.0.1",
                                   command_port=emu.command_address[1], local_address="127.0.0.1",
                                   silence_timeout=0.5, connect_interval=0.2,
                                   modeldef_interval=0.2))
    la = Launcher([spec], time_limit=150, grace=3.0, log_dir=tmp_path / "logs")
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("bridge_probe", context=ctx)
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)

    class Rig:
        pass
    r = Rig()
    r.src, r.emu, r.la, r.node, r.ex, r.ctx, r.logs = src, emu, la, node, ex, ctx, tmp_path / "logs"
    yield r
    node.destroy_node()
    ex.shutdown()
    rclpy.try_shutdown(context=ctx)
    la.request_stop("test done")
    th.join(20)
    emu.close()


def test_contract_tracking_loss_and_garbage(rig):
    from geometry_msgs.msg import PoseStamped, TwistStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import MocapFrame, MocapStatus

    node, ex = rig.node, rig.ex
    clock = rclpy_clock(node)
    frames = []
    node.create_subscription(MocapFrame, topics.MOCAP_FRAME, frames.append, profile("mocap"))
    poses = {b: [] for b in ("payload", "tb3_1", "tb3_2", "tb3_3")}
    twists, status = [], []
    reliable = {"pose": [], "twist": [], "status": []}   # best effort: a reliable one gets nothing
    for b in poses:
        node.create_subscription(PoseStamped, topics.mocap_pose(b),
                                 lambda m, b=b: poses[b].append((clock(), m)), profile("mocap"))
    node.create_subscription(TwistStamped, topics.mocap_twist("payload"), twists.append,
                             profile("mocap"))
    node.create_subscription(MocapStatus, topics.MOCAP_STATUS, status.append, profile("status"))
    rel = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(PoseStamped, topics.mocap_pose("payload"), reliable["pose"].append,
                             rel)
    node.create_subscription(TwistStamped, topics.mocap_twist("payload"), reliable["twist"].append,
                             rel)
    node.create_subscription(MocapStatus, topics.MOCAP_STATUS, reliable["status"].append, rel)
    assert spin_until(node, lambda: len(poses["payload"]) > 20 and len(twists) > 10, 60, ex), \
        f"no poses from the bridge; logs in {rig.logs}"

    # contract: frame, values (float32 of what was streamed), stamps (server clock -> ROS time)
    for b, bid in (("payload", 7), ("tb3_1", 11), ("tb3_2", 12)):
        for rx, m in poses[b][-10:]:
            assert m.header.frame_id == "world"
            p, q = m.pose.position, m.pose.orientation
            assert (bid, ((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))) in rig.src.served, \
                f"{b}: pose {p} is not one the server streamed (float32-exact)"
            assert abs(rx - stamp_s(m.header.stamp)) < 0.25, "stamp far from the receipt time"
            assert stamp_s(m.header.stamp) <= rx + 0.01, "stamp in the future"
    st = [stamp_s(m.header.stamp) for _rx, m in poses["payload"]]
    assert all(b > a for a, b in zip(st, st[1:])), "stamps must increase"
    gaps = np.diff(st[-15:])   # the frame clock is the sampling time: jitter under load
    assert abs(np.median(gaps) - 0.02) < 0.003, f"stamps follow the server's frame clock: {gaps}"
    tw = twists[-1]
    assert tw.header.frame_id == "world"
    assert tw.twist.linear.x == pytest.approx(V_PAYLOAD[0], abs=2e-3)
    assert tw.twist.linear.y == pytest.approx(V_PAYLOAD[1], abs=2e-3)
    assert tw.twist.angular.z == pytest.approx(W_PAYLOAD, abs=2e-3)
    s = status[-1]
    # tb3_3's rigid body is not defined in Motive yet: flagged, not published
    assert list(s.bodies) == ["payload", "tb3_1", "tb3_2", "tb3_3"]
    assert list(s.tracked) == [True, True, True, False] and poses["tb3_3"] == []
    # /mocap/frame: the tracked bodies with the poses and twists of their own topics
    pose_at = {(b, stamp_s(m.header.stamp)): m for b, ms in poses.items() for _rx, m in ms}
    tw_at = {stamp_s(m.header.stamp): m for m in twists}
    checked = 0
    for f in frames[-10:]:
        t = stamp_s(f.header.stamp)
        assert f.header.frame_id == "world" and list(f.bodies) == ["payload", "tb3_1", "tb3_2"]
        assert len(f.poses) == 21 and len(f.twists) == 18
        for i, b in enumerate(f.bodies):
            if (b, t) in pose_at:
                p, q = pose_at[(b, t)].pose.position, pose_at[(b, t)].pose.orientation
                assert list(f.poses[7 * i: 7 * i + 7]) == [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
                checked += 1
        if t in tw_at:
            w = tw_at[t].twist
            assert list(f.twists[:6]) == [w.linear.x, w.linear.y, w.linear.z, 0.0, 0.0,
                                          w.angular.z]
    assert checked >= 6, checked
    assert 25 < s.rate_hz < 80 and not s.silent and s.bad_packets == 0
    assert reliable == {"pose": [], "twist": [], "status": []}, \
        "mocap poses, twists and status must be best effort (a reliable subscriber gets nothing)"

    # the model set changes (a rigid body added in Motive): the bridge asks again and finds it
    rig.emu.set_bodies(BODIES + [EmulatedBody(13, "TB3_three")])
    assert spin_until(node, lambda: len(poses["tb3_3"]) > 5, 15, ex), \
        "new rigid body never published"
    assert list(status[-1].tracked) == [True] * 4

    # tracking lost: flagged in the status, its pose no longer published; back when found again
    with rig.src.lock:
        rig.src.hide.add(12)
    assert spin_until(node,
                      lambda: status and list(status[-1].tracked) == [True, True, False, True],
                      10, ex)
    spin_until(node, lambda: False, 0.3, ex)
    n2, n1 = len(poses["tb3_2"]), len(poses["tb3_1"])
    spin_until(node, lambda: False, 1.0, ex)
    assert len(poses["tb3_2"]) == n2, "an untracked body must not be published"
    assert len(poses["tb3_1"]) > n1 + 20
    with rig.src.lock:
        rig.src.hide.clear()
    assert spin_until(node, lambda: len(poses["tb3_2"]) > n2 + 5, 10, ex)

    # garbage on the bridge's socket: truncated, oversized, wrong-version, random, bit-flipped
    (addr,) = list(rig.emu.clients)
    good = nn.encode_frame(rig.emu.build_frame(), (4, 1))
    rnd = random.Random(6)
    junk = [good[:n] for n in range(0, len(good), 7)]                       # truncated
    junk += [bytes(rnd.getrandbits(8) for _ in range(rnd.randint(1, 300))) for _ in range(300)]
    junk += [struct.pack("<HH", 7, 65000) + bytes(65000)]                    # oversized claim
    junk += [bytes(60000)]                                                  # big datagram
    junk += [nn.encode_frame(rig.emu.build_frame(), (3, 0))] * 20           # wrong bitstream
    junk += [nn.encode_packet(7, bytes(rnd.getrandbits(8) for _ in range(100))) for _ in range(200)]
    for _ in range(300):
        b = bytearray(good)
        i = rnd.randrange(4, len(b))
        b[i] ^= 1 << rnd.randrange(8)
        junk.append(bytes(b))
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        for j in junk:
            sock.sendto(j, addr)
            rig.emu.send_raw(j[:65000], addr)
    finally:
        sock.close()
    n0 = len(poses["payload"])
    assert spin_until(node, lambda: status and status[-1].bad_packets > 100, 20, ex), \
        f"bad packets not counted: {status[-1].bad_packets if status else None}"
    assert spin_until(node, lambda: len(poses["payload"]) > n0 + 20, 20, ex), "stream did not go on"
    assert rig.la.failed is None and all(p.popen.poll() is None for p in rig.la.procs), \
        f"the bridge died; logs in {rig.logs}"
    for _rx, m in poses["payload"][-5:]:
        p, q = m.pose.position, m.pose.orientation
        assert (7, ((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))) in rig.src.served
    print(f"garbage packets sent: {2 * len(junk)}, counted bad: {status[-1].bad_packets}")


def rclpy_clock(node):
    return lambda: node.get_clock().now().nanoseconds * 1e-9


def test_silent_server_is_reported_and_the_agent_stops(rig):
    """The server goes silent: /mocap/status says so, poses stop, an agent's inputs go stale and it
    commands zero."""
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from rclpy.parameter import Parameter

    from etcc_agent import topics
    from etcc_agent.agent_node import AgentNode
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry, MocapStatus

    class Constant:
        kind, scheme, name = "test", None, "constant"

        def act(self, obs, goal):
            return np.array([0.1, 0.0, -1.0])

    node, ex = rig.node, rig.ex
    agent = AgentNode(context=rig.ctx, parameter_overrides=[
        Parameter("robot", value="tb3_1"), Parameter("policy", value="idle"),
        Parameter("task", value="transport"), Parameter("n_agents", value=2),
        Parameter("auth", value="none")])   # no link traffic here
    agent.controller = Constant()
    ex.add_node(agent)
    try:
        clock = rclpy_clock(node)
        status, tel, cmds = [], [], []
        node.create_subscription(MocapStatus, topics.MOCAP_STATUS, status.append, profile("status"))
        node.create_subscription(AgentTelemetry, topics.telemetry("tb3_1"), tel.append,
                                 profile("telemetry"))
        node.create_subscription(TwistStamped, topics.cmd_vel("tb3_1"),
                                 lambda m: cmds.append((clock(), m.twist.linear.x)),
                                 profile("cmd_vel"))
        goal = node.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
        g = PoseStamped()
        g.header.frame_id = "world"
        g.pose.position.x, g.pose.position.y, g.pose.orientation.w = 2.5, 2.5, 1.0
        goal.publish(g)
        wrench = node.create_publisher(WrenchStamped, topics.contact_wrench("tb3_1"),
                                       profile("wrench"))

        def pub_wrench():
            w = WrenchStamped()
            w.header.stamp = node.get_clock().now().to_msg()
            w.header.frame_id = "world"
            wrench.publish(w)
        node.create_timer(0.05, pub_wrench)

        ok = lambda: any(m.status == AgentTelemetry.STATUS_OK for m in tel[-3:])  # noqa: E731
        assert spin_until(node, ok, 60, ex), \
            f"the agent never ran on the bridge's poses: {[(m.status) for m in tel[-5:]]}"
        assert spin_until(node, lambda: cmds and cmds[-1][1] > 0.05, 10, ex)

        rig.emu.stop()                      # Motive stops streaming (sockets stay open)
        t_stop = clock()
        assert spin_until(node, lambda: status and status[-1].silent, 10, ex), \
            "silence not reported"
        s = status[-1]
        assert list(s.tracked) == [False] * 4 and s.seconds_since_frame >= 0.5
        stale = lambda: tel and tel[-1].status == AgentTelemetry.STATUS_STALE_POSE  # noqa: E731
        assert spin_until(node, stale, 10, ex), f"agent status {[m.status for m in tel[-5:]]}"
        t_stale = clock()
        spin_until(node, lambda: False, 1.0, ex)
        late = [v for t, v in cmds if t > t_stale]
        assert late and all(v == 0.0 for v in late), f"robot kept driving: {late[-5:]}"
        assert t_stale - t_stop < 2.5, "the agent took too long to notice"

        rig.emu.start()                     # the stream comes back: so does the agent
        assert spin_until(node, lambda: status and not status[-1].silent
                          and list(status[-1].tracked) == [True, True, True, False], 15, ex)
        assert spin_until(node, ok, 15, ex)
    finally:
        ex.remove_node(agent)
        agent.destroy_node()


def _multicast_works(group: str) -> bool:
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        rx.bind((group, 0))
        rx.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                      socket.inet_aton(group) + socket.inet_aton("127.0.0.1"))
        tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
        tx.sendto(b"probe", (group, rx.getsockname()[1]))
        rx.settimeout(0.5)
        return rx.recv(16) == b"probe"
    except OSError:
        return False
    finally:
        rx.close()
        tx.close()


def test_multicast_natnet_3_0_z_up(tmp_path):
    """Motive's default transmission (multicast), an old bitstream (3.0) and a Z-up stream."""
    import rclpy
    from geometry_msgs.msg import PoseStamped

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_mocap_bridge.loop import free_udp_port
    from etcc_tools.launcher import Launcher, ProcessSpec

    group = "239.255.42.%d" % random.randint(100, 250)
    if not _multicast_works(group):
        pytest.skip("this machine does not deliver IPv4 multicast on the loopback interface")
    port = free_udp_port()
    emu = NatNetEmulator(BODIES,
                         lambda: {7: ((1.5, -0.5, 0.0), (0.0, 0.0, math.sin(0.2), math.cos(0.2)))},
                         version=(3, 0), rate_hz=50.0, command_port=0, up_axis="z", multicast=True,
                         multicast_group=group, data_port=port)
    emu.start()
    y = tmp_path / "robots.yaml"
    y.write_text(ROBOTS_YAML.replace("{up_axis: y, multicast: false}",
                                     f"{{up_axis: z, multicast: true, multicast_group: '{group}', "
                                     f"data_port: {port}, local_address: 127.0.0.1}}"))
    la = Launcher([ProcessSpec("bridge", run=("etcc_mocap_bridge", "bridge_node"),
                               params=dict(robots=str(y), command_port=emu.command_address[1]))],
                  time_limit=60, grace=3.0)
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("mcast_probe", context=ctx)
    got = []
    node.create_subscription(PoseStamped, topics.mocap_pose("payload"), got.append,
                             profile("mocap"))
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    try:
        assert spin_until(node, lambda: len(got) > 5, 30, ex), "no poses over multicast"
        p, q = got[-1].pose.position, got[-1].pose.orientation
        assert (p.x, p.y, p.z) == (float(np.float32(1.5)), -0.5, 0.0)
        assert (q.z, q.w) == (float(np.float32(math.sin(0.2))), float(np.float32(math.cos(0.2))))
    finally:
        node.destroy_node()
        ex.shutdown()
        rclpy.try_shutdown(context=ctx)
        la.request_stop("test done")
        th.join(20)
        emu.close()
