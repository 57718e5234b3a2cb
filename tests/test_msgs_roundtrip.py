"""Every etcc message type survives a trip over DDS through a second process and back."""
import threading

import pytest

from rostest_util import fill_message, messages_equal, spin_until

pytestmark = pytest.mark.ros

TYPES = ["Estimate", "LinkRequest", "AgentTelemetry", "MocapStatus"]


def test_every_message_type_roundtrips_through_another_process():
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    import etcc_msgs.msg as m
    from etcc_tools.launcher import Launcher, ProcessSpec

    specs = [ProcessSpec(name=f"echo_{t}", run=("etcc_tools", "echo"),
                         params={"type": f"etcc_msgs/msg/{t}", "in": f"/rt/{t}/in",
                                 "out": f"/rt/{t}/out"})
             for t in TYPES]
    launcher = Launcher(specs, time_limit=60, grace=3.0)
    th = threading.Thread(target=launcher.run, kwargs={"install_signal_handlers": False},
                          daemon=True)
    th.start()
    rclpy.init()
    node = rclpy.create_node("roundtrip_test")
    qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    sent, got, pubs = {}, {}, {}
    try:
        for i, t in enumerate(TYPES):
            cls = getattr(m, t)
            sent[t] = fill_message(cls, seed=i)
            pubs[t] = node.create_publisher(cls, f"/rt/{t}/in", qos)
            node.create_subscription(cls, f"/rt/{t}/out", lambda msg, t=t: got.setdefault(t, msg),
                                     qos)

        def republish_and_check():
            for t in TYPES:
                if t not in got:
                    pubs[t].publish(sent[t])
            return len(got) == len(TYPES)

        ok = spin_until(node, republish_and_check, timeout=40.0)
        assert ok, f"no echo for {sorted(set(TYPES) - set(got))}"
        for t in TYPES:
            assert messages_equal(sent[t], got[t]), f"{t} changed on the way: {sent[t]} != {got[t]}"
        # the filled messages really are not defaults, so equality means something
        for t in TYPES:
            assert not messages_equal(sent[t], getattr(m, t)()), t
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        launcher.request_stop("test done")
        th.join(timeout=20)
    assert not th.is_alive()
    assert launcher.failed is None
