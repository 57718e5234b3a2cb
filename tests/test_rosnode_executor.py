"""rosnode.make_executor: the EventsExecutor (agents' and simulator's default) and signals.

SIGINT/SIGTERM raise Stopped (rosnode). Under the EventsExecutor a Python handler that raises
inside a callback unwinds through the C++ executor (which logs it as FATAL; once in a real-process
run the agent then did not exit for 20 s); so there the signal is only noted and spin_once raises
it in the main loop, after the callback has finished.
"""
import os
import signal
import time

import pytest

pytestmark = pytest.mark.ros


@pytest.fixture
def ros():
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    from etcc_agent import rosnode
    ctx = rclpy.Context()
    rclpy.init(context=ctx, signal_handler_options=SignalHandlerOptions.NO)
    old = rosnode.install_stop_handlers()
    yield ctx
    rosnode._defer[0] = False
    rosnode._deferred.clear()
    for sig, h in old.items():
        signal.signal(sig, h)
    rclpy.shutdown(context=ctx)


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_under_the_events_executor_stops_the_spin_after_the_callback(ros, sig):
    import rclpy
    from std_msgs.msg import String
    from etcc_agent import rosnode

    node = rclpy.create_node("sig_probe", context=ros)
    pub = node.create_publisher(String, "/sig_probe", 10)
    done = []

    def cb(_m):
        if not done:
            os.kill(os.getpid(), sig)
            sum(range(200000))          # bytecode after the signal: a raising handler runs here
            done.append(time.monotonic())
    node.create_subscription(String, "/sig_probe", cb, 10)
    ex = rosnode.make_executor("events", context=ros)
    ex.add_node(node)
    end = time.monotonic() + 20
    with pytest.raises(rosnode.Stopped) as e:
        while time.monotonic() < end:
            pub.publish(String(data="x"))
            ex.spin_once(timeout_sec=0.05)
    assert e.value.signum == sig
    assert done, "the signal was raised inside the callback (it did not finish)"
    node.destroy_node()


def test_unknown_executor_is_refused():
    from etcc_agent import rosnode
    with pytest.raises(ValueError, match="executor must be one of"):
        rosnode.make_executor("threads")
