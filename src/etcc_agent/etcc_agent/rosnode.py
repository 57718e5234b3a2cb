"""`run_node`: the one `main` of every etcc node (init, build, spin, clean exit codes).

Exit codes: 0 on a normal stop (Ctrl-C, SIGTERM, shutdown, the node's own end), 2 with ONE line on
stderr when ROS cannot start (malformed --params-file or --ros-args) or the node refuses its
parameters or files (the `errors` given, plus rclpy's ParameterException).

Signals: rclpy's own SIGINT handler shuts the context down at once, before any cleanup, so a node
could not publish a last message on its way out (an agent's zero cmd_vel). Here rclpy installs no
handler (`SignalHandlerOptions.NO`); SIGINT and SIGTERM raise KeyboardInterrupt in the main thread
instead (as Python does for SIGINT), the spin ends, and `cleanup(node)` runs while the context is
still valid (the agent sends zero velocity there), with further SIGINT/SIGTERM ignored until it is
done. The default spin wakes every 50 ms so that a signal is acted on within that time even when
the node has nothing to do; a custom `spin` must not block for long either. `cleanup`'s own
failure is logged on stderr and ignored so that shutdown always completes.

Executors (`make_executor`): `single` (rclpy's SingleThreadedExecutor, rebuilds its wait set over
every entity on each wake-up) or `events` (rclpy.experimental.EventsExecutor, a C++ event queue:
the agents' and the simulator's default, benchmarks/graph_bench.md). Under `events` a signal is
only noted by the handler and raised by the executor's spin_once, never inside a callback (the C++
executor would have to unwind it).
"""
from __future__ import annotations

import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Callable

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException
from rclpy.signals import SignalHandlerOptions

SPIN_WAKE = 0.05   # [s] the default spin's longest wait: how late a signal may be acted on


def one_line(e: BaseException) -> str:
    return " ".join(str(e).split())


class Stopped(KeyboardInterrupt):
    """Raised in the main thread by SIGINT or SIGTERM (a KeyboardInterrupt, so that every
    `except KeyboardInterrupt` of a node's own loop treats both alike)."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


_deferred: list[int] = []    # signals noted while an EventsExecutor spins (see _raise_stopped)
_defer = [False]


def _raise_stopped(signum, _frame):
    """Raise Stopped, or under an EventsExecutor note the signal: there the handler may run inside
    a callback that the C++ executor calls, which catches and logs the exception and spins on (the
    stop was lost); the executor's spin_once (_StopChecking) raises it in the main loop instead."""
    if _defer[0]:
        _deferred.append(signum)
        return
    raise Stopped(signum)


class _StopChecking:
    """An executor whose spin_once raises a signal's Stopped noted meanwhile (EventsExecutor)."""

    def __init__(self, ex):
        from rclpy.task import Future
        self._ex = ex
        self._never = Future()      # never completed: spin_for runs for its whole time

    def __getattr__(self, name):
        return getattr(self._ex, name)

    @staticmethod
    def _check() -> None:
        if _deferred:
            raise Stopped(_deferred[0])

    def spin_once(self, timeout_sec: float | None = None) -> None:
        self._check()
        self._ex.spin_once(timeout_sec=-1.0 if timeout_sec is None else timeout_sec)
        self._check()

    def spin_for(self, seconds: float, until=None) -> None:
        """Run every event that comes for `seconds`, or until the future `until` is done (one C++
        call: no per-event return to Python, which costs more than most callbacks), then raise a
        signal noted meanwhile."""
        self._check()
        self._ex.spin_until_future_complete(until or self._never, timeout_sec=seconds)
        self._check()


def spin_for(ex, seconds: float, until=None) -> None:
    """Spin executor `ex` (make_executor's) for `seconds`, or until the rclpy Future `until` is
    done; under `events` in one call (_StopChecking.spin_for)."""
    if isinstance(ex, _StopChecking):
        ex.spin_for(seconds, until)
    elif until is not None:
        ex.spin_until_future_complete(until, timeout_sec=seconds)
    else:
        ex.spin_once(timeout_sec=seconds)


def install_stop_handlers() -> dict:
    """SIGINT/SIGTERM -> Stopped in the main thread; returns the previous handlers."""
    old = {}
    _deferred.clear()
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            old[sig] = signal.signal(sig, _raise_stopped)
    return old


def _ignore_stop_signals() -> None:
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)


EXECUTORS = ("events", "single")


def make_executor(kind: str = "single", context=None):
    """`events`: rclpy's EventsExecutor (C++ event queue: a callback costs a few tens of us instead
    of a wait-set rebuild over every entity; benchmarks/graph_bench.md); `single`: the
    SingleThreadedExecutor."""
    if kind == "events":
        from rclpy.experimental import EventsExecutor
        _defer[0] = True      # from now on SIGINT/SIGTERM are raised from spin_once, not a callback
        return _StopChecking(EventsExecutor(context=context))
    if kind == "single":
        return rclpy.executors.SingleThreadedExecutor(context=context)
    raise ValueError(f"executor must be one of {EXECUTORS}, got {kind!r}")


def spin_until_stopped(node, executor: str = "single") -> None:
    """Spin `node` until a signal (or a shutdown): wakes at least every SPIN_WAKE seconds. Under
    `events` the executor runs all events of SPIN_WAKE s in one call (`_StopChecking.spin_for`)."""
    ex = make_executor(executor, context=node.context)
    ex.add_node(node)
    try:
        if isinstance(ex, _StopChecking):
            while rclpy.ok(context=node.context):
                ex.spin_for(SPIN_WAKE)
        else:
            while rclpy.ok(context=node.context):
                ex.spin_once(timeout_sec=SPIN_WAKE)
    finally:
        ex.remove_node(node)


def run_node(prog: str, make: Callable[[], object], errors: tuple = (ValueError,),
             spin: Callable[[object], int | None] | None = None,
             cleanup: Callable[[object], None] | None = None, argv=None) -> int:
    try:
        rclpy.init(args=argv if argv is not None else sys.argv,
                   signal_handler_options=SignalHandlerOptions.NO)
    except Exception as e:  # an unreadable or malformed --params-file, bad --ros-args
        print(f"{prog}: cannot start ROS: {one_line(e)}", file=sys.stderr)
        return 2
    old = install_stop_handlers()
    node = None
    try:
        node = make()
        if spin is None:   # a node may name its executor (`executor_kind`: EXECUTORS)
            spin_until_stopped(node, getattr(node, "executor_kind", "single"))
            return 0
        return int(spin(node) or 0)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 0
    except (*errors, ParameterException) as e:
        print(f"{prog}: {one_line(e)}", file=sys.stderr)
        return 2
    finally:
        _ignore_stop_signals()      # a second Ctrl-C must not cut the cleanup short
        if node is not None:
            if cleanup is not None:
                try:
                    cleanup(node)
                except Exception as e:  # noqa: BLE001 - shutdown must complete
                    print(f"{prog}: cleanup failed: {one_line(e)}", file=sys.stderr)
            try:
                node.destroy_node()
            except Exception:  # noqa: BLE001
                pass
        rclpy.try_shutdown()
        for sig, h in old.items():
            signal.signal(sig, h)


SIM_NODE = "etcc_sim"   # the simulator node, asked for its `mode` parameter (SimModeQuery)


class SimModeQuery:
    """Ask the simulator for its `mode` without blocking (the agent and the watchdog under
    use_sim_time): a wall-clock timer polls every `period` s until the parameter service of
    `SIM_NODE` is up and has answered, then calls `on_mode(mode)` once (None when the answer
    holds no mode or the call failed) and stops. `answered`: whether that happened. A request
    unanswered after `retry_after` s is sent again (`retries` counts them): on a lossy network
    the service's response can be lost for good ("failed to send response (timeout)"), and an
    agent that never learns of lockstep keeps its wall-clock staleness stop on while the world
    stands still, so its robot never moves (the multi-host test at 10 % and 30 % loss)."""

    def __init__(self, node, on_mode, period: float = 0.2, sim_node: str = SIM_NODE,
                 retry_after: float = 1.0, now=time.monotonic):
        from rclpy.clock import Clock, ClockType
        from rclpy.parameter_client import AsyncParameterClient
        self._client = AsyncParameterClient(node, sim_node)
        self._future = None
        self._sent_at = 0.0
        self._now = now
        self.retry_after = retry_after
        self.retries = 0
        self._on_mode = on_mode
        self.answered = False
        self.timer = node.create_timer(period, self._poll,
                                       clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _poll(self) -> None:
        if (self._future is not None and not self._future.done()
                and self._now() - self._sent_at > self.retry_after):
            self._future.cancel()           # its answer was lost: ask again
            self._future = None
            self.retries += 1
        if self._future is None:
            if self._client.services_are_ready():
                self._future = self._client.get_parameters(["mode"])
                self._sent_at = self._now()
            return
        if self.answered or not self._future.done():
            return
        self.timer.cancel()
        self.answered = True
        try:
            vals = self._future.result().values
            mode = vals[0].string_value if vals else None
        except Exception:  # noqa: BLE001 - no answer: as if there were no simulator
            mode = None
        self._on_mode(mode)


_IGNORE_LOCAL_XML = """<?xml version="1.0" encoding="UTF-8" ?>
<!-- written by etcc_agent.rosnode.ignore_local_endpoints: a node's own writers do not match its own
     readers (etcc agents share each pair topic with the other end: no echo of their own \
messages) -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="etcc_ignore_local_endpoints" is_default_profile="true">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>fastdds.ignore_local_endpoints</name><value>true</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
"""


def ignore_local_endpoints(env=None) -> str:
    """Before rclpy.init: have Fast DDS leave this process's own writers unmatched with its own
    readers (participant property fastdds.ignore_local_endpoints, through a default participant
    profile in FASTRTPS_DEFAULT_PROFILES_FILE). An agent publishes and subscribes on the same pair
    topics, so without it DDS hands every link message back to its sender (about 40 % of what an
    agent receives at N = 8, each a deserialisation and a wake-up; benchmarks/graph_bench.md).
    Not done when the user gave a profiles file or chose another RMW. Returns what was done."""
    env = os.environ if env is None else env
    rmw = env.get("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
    if rmw != "rmw_fastrtps_cpp":
        return f"kept own link echoes ({rmw})"
    if env.get("FASTRTPS_DEFAULT_PROFILES_FILE"):
        return ("kept own link echoes "
                f"(FASTRTPS_DEFAULT_PROFILES_FILE={env['FASTRTPS_DEFAULT_PROFILES_FILE']})")
    import tempfile
    d = Path(tempfile.gettempdir()) / f"etcc-{os.getuid()}"
    d.mkdir(mode=0o700, parents=True, exist_ok=True)
    path = d / "dds-ignore-local-endpoints.xml"
    if not path.is_file() or path.read_text() != _IGNORE_LOCAL_XML:
        tmp = d / f".{path.name}.{os.getpid()}"
        tmp.write_text(_IGNORE_LOCAL_XML)
        os.replace(tmp, path)
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(path)
    return f"own link echoes off (fastdds.ignore_local_endpoints, {path})"


def param_from_args(name: str, argv, node_names=()) -> object | None:
    """The value ROS will give parameter `name`, read from the command line before any node exists
    (so that a node can be named after it): `-p/--param name:=value` and `--params-file FILE`
    sections `/**` (or a node name in `node_names`), the last one given winning as in rcl. None when
    not given or unreadable (the node then reports it itself)."""
    import yaml

    argv = list(argv or [])
    found = None
    in_ros = False
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--ros-args":
            in_ros = True
        elif a == "--" and in_ros:
            in_ros = False
        elif in_ros and a in ("-p", "--param") and i + 1 < len(argv):
            key, sep, val = argv[i + 1].partition(":=")
            if sep and key == name:
                try:
                    found = yaml.safe_load(val)
                except yaml.YAMLError:
                    found = val
            i += 1
        elif in_ros and a == "--params-file" and i + 1 < len(argv):
            try:
                doc = yaml.safe_load(open(argv[i + 1]).read())
            except (OSError, yaml.YAMLError, UnicodeDecodeError):
                doc = None
            for key, sec in (doc.items() if isinstance(doc, dict) else ()):
                if str(key).lstrip("/") in ("**", "*", *node_names) and isinstance(sec, dict):
                    params = sec.get("ros__parameters")
                    if isinstance(params, dict) and name in params:
                        found = params[name]
            i += 1
        i += 1
    return found


def unknown_parameters(node, declared_extra=("use_sim_time",)) -> list[str]:
    """Parameters given to `node` (command line, parameter files) that it never declared."""
    known = set(node._parameters) | set(declared_extra)
    return sorted(n for n in node._parameter_overrides
                  if n not in known and not n.startswith("qos_overrides."))


def check_parameters(node, prog: str) -> None:
    """Refuse a likely typo of a declared parameter (`polciy:=` for `policy`): ValueError, so that
    run_node exits 2 with one line; warn once about any other parameter the node does not know."""
    import difflib

    known = sorted(set(node._parameters))
    for n in unknown_parameters(node):
        close = difflib.get_close_matches(n, known, n=1, cutoff=0.75)
        if close:
            raise ValueError(f"unknown parameter {n!r}: did you mean {close[0]!r}? "
                             f"({prog} takes: "
                             f"{', '.join(k for k in known if k != 'use_sim_time')})")
        node.get_logger().warning(f"unknown parameter {n!r} ignored ({prog} does not use it)")
