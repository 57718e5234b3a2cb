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

from rostest_util import fresh_domain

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


def _publish_and_spin_until_stopped(ex, pub, msg_type, timeout: float = 20.0):
    """Publish and spin until the executor's spin raises Stopped (pytest.raises' ExceptionInfo);
    fails when nothing is raised within `timeout` s."""
    from etcc_agent import rosnode
    end = time.monotonic() + timeout
    with pytest.raises(rosnode.Stopped) as e:
        while time.monotonic() < end:
            pub.publish(msg_type(data="x"))
            ex.spin_once(timeout_sec=0.05)
    return e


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
    e = _publish_and_spin_until_stopped(ex, pub, String)
    assert e.value.signum == sig
    assert done, "the signal was raised inside the callback (it did not finish)"
    node.destroy_node()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_under_the_single_executor_raises_stopped_from_the_spin(ros, sig):
    """`executor:=single`: no deferral; the handler raises Stopped where the signal lands (inside
    the callback here), and the SingleThreadedExecutor passes it out of spin_once."""
    import rclpy
    from std_msgs.msg import String

    from etcc_agent import rosnode

    node = rclpy.create_node("sig_probe_single", context=ros)
    pub = node.create_publisher(String, "/sig_probe_single", 10)
    sent = []

    def cb(_m):
        if not sent:
            sent.append(time.monotonic())
            os.kill(os.getpid(), sig)
            sum(range(200000))
    node.create_subscription(String, "/sig_probe_single", cb, 10)
    ex = rosnode.make_executor("single", context=ros)
    ex.add_node(node)
    e = _publish_and_spin_until_stopped(ex, pub, String)
    assert e.value.signum == sig and sent
    assert time.monotonic() - sent[0] < 5.0, "Stopped came only long after the signal"
    ex.shutdown()
    node.destroy_node()


def test_unknown_executor_is_refused():
    from etcc_agent import rosnode
    with pytest.raises(ValueError, match="executor must be one of"):
        rosnode.make_executor("threads")


def test_ignore_local_endpoints_sets_a_profile_unless_the_user_gave_one(tmp_path):
    from etcc_agent import rosnode
    env = {}
    assert "own link echoes off" in rosnode.ignore_local_endpoints(env)
    xml = open(env["FASTRTPS_DEFAULT_PROFILES_FILE"]).read()
    assert "fastdds.ignore_local_endpoints" in xml and 'is_default_profile="true"' in xml
    mine = {"FASTRTPS_DEFAULT_PROFILES_FILE": str(tmp_path / "user.xml")}
    assert "kept" in rosnode.ignore_local_endpoints(mine)
    assert mine == {"FASTRTPS_DEFAULT_PROFILES_FILE": str(tmp_path / "user.xml")}
    other = {"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"}
    assert ("kept" in rosnode.ignore_local_endpoints(other)
            and "FASTRTPS_DEFAULT_PROFILES_FILE" not in other)


_ECHO = """
import sys, time, rclpy
from std_msgs.msg import String
from etcc_agent import rosnode
if sys.argv[1] == "on":
    rosnode.ignore_local_endpoints()
rclpy.init()
n = rclpy.create_node("echo_probe")
got = []
pub = n.create_publisher(String, "/echo_probe", 10)
n.create_subscription(String, "/echo_probe", got.append, 10)
ex = rosnode.make_executor("events")
ex.add_node(n)
end = time.monotonic() + 3
while time.monotonic() < end:
    pub.publish(String(data="x"))
    ex.spin_once(timeout_sec=0.05)
print("RECEIVED", len(got), "GRAPH", n.count_publishers("/echo_probe"),
      n.count_subscribers("/echo_probe"))
"""


def test_an_agent_process_gets_no_echo_of_its_own_messages(tmp_path):
    """With the profile a process's own writers do not match its own readers (an agent no longer
    receives every link message it sent), while the ROS graph still lists them."""
    import subprocess
    import sys
    env = dict(os.environ, ROS_DOMAIN_ID=str(fresh_domain()),
               ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)
    out = {}
    for mode in ("off", "on"):
        p = subprocess.run([sys.executable, "-c", _ECHO, mode], env=env, capture_output=True,
                           text=True, timeout=60)
        line = [ln for ln in p.stdout.splitlines() if ln.startswith("RECEIVED")]
        assert line, p.stdout + p.stderr
        out[mode] = line[0].split()
    assert int(out["off"][1]) > 10, out          # the control: without it the echo arrives
    assert int(out["on"][1]) == 0, out
    # graph queries (count_publishers/subscribers) unchanged
    assert out["on"][3:] == ["1", "1"], out


def test_sim_mode_query_asks_again_when_an_answer_is_lost(ros):
    """The first get_parameters never completes (its response lost on the network): after
    retry_after s the query is sent again, and the second answer is delivered once."""
    import rclpy
    from rclpy.task import Future

    from etcc_agent import rosnode

    node = rclpy.create_node("mode_probe", context=ros)
    got, t = [], [0.0]
    q = rosnode.SimModeQuery(node, got.append, retry_after=1.0, now=lambda: t[0])
    q.timer.cancel()                          # driven by hand below

    class Val:
        string_value = "lockstep"

    class Client:
        def __init__(self):
            self.futures = []

        def services_are_ready(self):
            return True

        def get_parameters(self, names):
            assert names == ["mode"]
            self.futures.append(Future())
            return self.futures[-1]
    q._client = Client()
    q._poll()                                 # request 1 sent at t = 0
    t[0] = 0.9
    q._poll()                                 # not answered, not yet late
    assert len(q._client.futures) == 1 and not got
    t[0] = 1.2
    q._poll()                                 # late: asked again
    assert len(q._client.futures) == 2 and q.retries == 1 and q._client.futures[0].cancelled()

    class Res:
        values = [Val()]
    q._client.futures[1].set_result(Res())
    q._poll()
    q._poll()
    assert got == ["lockstep"] and q.answered
    node.destroy_node()
