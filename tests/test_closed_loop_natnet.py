"""The hardware path in closed loop: simulator -> NatNet 4.1 packets (Y-up, unicast on loopback)
-> bridge_node -> agents -> cmd_vel -> simulator, with the wrench estimator standing in for the
simulator's true contact wrench. A rotation episode (N = 3, scripted controller) reaches the goal,
and every pose the bridge published equals the simulator's, rounded to float32, with the same
stamp (etcc_mocap_bridge.loop)."""
import collections
import io
import threading
import time

import numpy as np
import pytest

from etcc_agent.msgconv import stamp_s

pytestmark = [pytest.mark.ros, pytest.mark.slow]

ROBOTS = ["tb3_1", "tb3_2", "tb3_3"]


def test_rotation_through_natnet_reaches_the_goal(tmp_path):
    import rclpy
    from geometry_msgs.msg import PoseStamped, WrenchStamped

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_mocap_bridge import loop
    from etcc_msgs.msg import MocapStatus
    from etcc_tools.episode import _Tap
    from etcc_tools.launcher import Launcher

    port = loop.free_udp_port()
    yml = loop.write_robots_yaml(tmp_path / "robots.yaml", ROBOTS, up_axis="y", command_port=port)
    specs = loop.specs(yml, ROBOTS, task="rotation", seed=3, version="4.1")
    summaries, log = [], io.StringIO()

    class Out:
        def write(self, s):
            log.write(s)
            _Tap(io.StringIO(), summaries).write(s)

        def flush(self):
            pass
    la = Launcher(specs, time_limit=420, grace=5.0, out=Out(), log_dir=tmp_path / "logs")
    rc = []
    th = threading.Thread(target=lambda: rc.append(la.run(install_signal_handlers=False)),
                          daemon=True)

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("loop_probe", context=ctx)
    truth = collections.defaultdict(dict)     # body -> stamp -> (x, y, z, qx, qy, qz, qw)
    bridged = collections.defaultdict(dict)
    w_true, w_est = {}, {}
    status = []

    def pose(store, b):
        def cb(m):
            p, q = m.pose.position, m.pose.orientation
            store[b][round(stamp_s(m.header.stamp), 6)] = (p.x, p.y, p.z, q.x, q.y, q.z, q.w)
        return cb
    for b in ["payload"] + ROBOTS:
        node.create_subscription(PoseStamped, loop.TRUTH + topics.mocap_pose(b), pose(truth, b),
                                 profile("mocap"))
        node.create_subscription(PoseStamped, topics.mocap_pose(b), pose(bridged, b),
                                 profile("mocap"))
    for r in ROBOTS:
        node.create_subscription(WrenchStamped, loop.TRUTH + topics.contact_wrench(r),
                                 lambda m, r=r: w_true.__setitem__(
                                     (r, round(stamp_s(m.header.stamp), 6)),
                                     (m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z)),
                                 profile("wrench"))
        node.create_subscription(WrenchStamped, topics.contact_wrench(r),
                                 lambda m, r=r: w_est.__setitem__(
                                     (r, round(stamp_s(m.header.stamp), 6)),
                                     (m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z)),
                                 profile("wrench"))
    node.create_subscription(MocapStatus, topics.MOCAP_STATUS, status.append, profile("status"))
    # what the agents read comes from the bridge and the estimator alone: the simulator's own
    # mocap topics, status and true wrenches are under loop.TRUTH (its truth_prefix)
    agent_side = {topics.MOCAP_STATUS: "etcc_mocap_bridge"}
    for b in ["payload"] + ROBOTS:
        agent_side[topics.mocap_pose(b)] = agent_side[topics.mocap_twist(b)] = "etcc_mocap_bridge"
    for r in ROBOTS:
        agent_side[topics.contact_wrench(r)] = "etcc_wrench_estimator"
    writers = collections.defaultdict(set)     # topic -> node names seen publishing on it
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    th.start()
    next_scan = 0.0
    try:
        while th.is_alive():
            ex.spin_once(timeout_sec=0.05)
            if time.monotonic() >= next_scan:
                next_scan = time.monotonic() + 0.5
                for t in agent_side:   # (a writer seen before its node's name: not counted)
                    writers[t] |= {i.node_name for i in node.get_publishers_info_by_topic(t)
                                   if i.node_name != "_NODE_NAME_UNKNOWN_"}
    finally:
        th.join(60)
        node.destroy_node()
        ex.shutdown()
        rclpy.try_shutdown(context=ctx)
    text = log.getvalue()
    assert rc == [0] and summaries, \
        f"episode failed (rc {rc}); logs in {tmp_path / 'logs'}\n{text[-3000:]}"
    s = summaries[-1]
    assert s["steps"] == 200
    assert s["success"] and s["error_yaw_deg"] <= 10.0, f"payload did not reach the goal: {s}"

    # poses: the bridge's equal the simulator's rounded to float32, stamp for stamp
    compared = 0
    for b in ["payload"] + ROBOTS:
        common = sorted(set(truth[b]) & set(bridged[b]))
        # the test's own probes are best-effort subscribers: under load they miss frames (seen:
        # 135-149 of 200); half the episode is plenty to compare stamps and poses
        assert len(common) >= 100, f"{b}: only {len(common)} frames seen on both sides"
        for st in common:
            want = np.float32(truth[b][st]).astype(float)
            got = np.array(bridged[b][st])
            assert np.array_equal(got, want), f"{b} at {st}: bridge {got} != float32(sim) {want}"
            compared += 1
        # the bridge invents no frame: every stamp is a simulator frame time (a multiple of dT in
        # the episode's range). The probe's best-effort copy of the truth may miss a frame under
        # load, so this is checked against the frame grid, not against what the probe received.
        lo, hi = 1.0, 1.0 + 200 * 0.1   # sim time starts at 1 s (sim_node time_offset), 200 steps
        invented = [st for st in bridged[b]
                    if abs(st / 0.1 - round(st / 0.1)) > 1e-6 or not (lo - 1e-9 <= st <= hi + 1e-9)]
        assert not invented, f"{b}: the bridge stamped frames the sim never had: {invented[:10]}"
    assert {t: writers[t] for t in agent_side} == {t: {n} for t, n in agent_side.items()}
    assert status and list(status[-1].bodies) == ["payload"] + ROBOTS
    assert status[-1].bad_packets == 0

    # the estimator published for every robot; how close it was (reported, loosely checked)
    keys = sorted(set(w_true) & set(w_est))
    assert len(keys) >= 300, f"only {len(keys)} wrench pairs"
    T = np.array([w_true[k] for k in keys])
    E = np.array([w_est[k] for k in keys])
    rmse_tau = float(np.sqrt(((E[:, 2] - T[:, 2]) ** 2).mean()))
    zero_tau = float(np.sqrt((T[:, 2] ** 2).mean()))
    print(f"closed loop: {compared} poses compared, wrench pairs {len(keys)}, "
          f"RMSE tau {rmse_tau:.2f} N m (zero estimate {zero_tau:.2f}), episode {s}")
    assert rmse_tau < zero_tau, "the estimate is no better than saying 0"
