"""recorder: write every etcc topic into a rosbag2 bag (MCAP storage), without rosbag2.

    ros2 run etcc_tools recorder --ros-args -p output:=runs/rotation_1 [-p use_sim_time:=true]
    ./etcc run etcc_tools recorder --ros-args -p output:=runs/rotation_1

Discovers topics by scanning the ROS graph every ``rescan_period`` seconds (robots that join later
are picked up), subscribes to each selected topic with ``raw=True`` and writes the serialised CDR
as received, stamped with the *receive time*: the middleware's reception time (system clock), or,
when ``use_sim_time`` is true, this node's ROS clock (sim time under ``/clock``) when the message
is handled. Stops on SIGINT, SIGTERM, SIGHUP or after ``duration``; the bag is
then closed (``metadata.yaml`` written) and a summary of messages per topic printed; before
closing, it keeps taking messages until the graph has been quiet for 0.25 s (at most 2 s), since
the nodes stopped at the same moment may still be delivering. What survives
a ``kill -9`` is described in ``etcc_tools.bag`` (at most ``flush_period`` of data is lost;
``etcc bag-repair`` restores the index).

QoS per topic (reliability and durability from ``etcc_agent.topics.QOS``, depth raised to
``queue_depth`` so that a busy recorder does not drop what a reliable publisher delivered):

    /mocap/<body>/pose|twist         mocap      best effort
    /mocap/status                    status     best effort
    /<robot>/contact_wrench          wrench     best effort
    /<robot>/cmd_vel                 cmd_vel    reliable
    /<robot>/etcc/telemetry          telemetry  reliable
    /etcc/pair/<a>__<b>/request|estimate  link  reliable (best effort: ETCC_LINK_QOS)
    /etcc/goal, /etcc/estop          latched    reliable + transient local (gets the last value)
    /clock (record_clock)            best effort
    anything else selected           adapted to the publishers (as rosbag2 does)

Offered QoS (``offered_qos_profiles`` in ``metadata.yaml`` and the MCAP channel, what ``ros2 bag
play`` re-offers, e.g. latching): a topic seen before any of its publishers (only subscribers on
the graph yet, such as ``/etcc/goal`` or ``/etcc/estop`` at start) is subscribed at once but
registered in the bag only when its first publisher is discovered or its first message arrives,
with the profiles of the publishers known then; publishers that appear later are added to
``metadata.yaml`` at each rescan. A contract topic that never had a publisher is stored with the
contract's profile (``etcc_agent.topics.QOS``), never with an empty list.

A requested profile that a publisher cannot serve (a best-effort publisher on a reliable topic, a
volatile one on a latched topic) would silently match nothing; the recorder relaxes its
subscription to what every publisher offers and warns instead.

Parameters:
    output (string): bag directory to create; default ``bags/etcc_<YYYYmmdd_HHMMSS>``. Must not
        exist.
    include (string): regular expression (``re.search``) a topic must match; default: the etcc
        topics (``DEFAULT_INCLUDE``).
    exclude (string): topics matching this expression are not recorded; default none.
    record_clock (bool, false): also record ``/clock``.
    duration (double, 0): stop after this many wall-clock seconds; 0 records until stopped.
    rescan_period (double, 0.25 s), flush_period (double, 1.0 s), queue_depth (int, 1000).
    task (string, ""): task name stored in the bag's custom data (``etcc.task``) for analysis.
"""
from __future__ import annotations

import json
import re
import signal
import socket
import sys
import time
import traceback

import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.exceptions import InvalidHandle, ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String

from etcc_agent.topics import CLOCK, RECORDER_MATCHED, qos_settings
from etcc_tools.bag import BagError, BagWriter
from etcc_tools.rosutil import msg_type

#: Topics recorded by default: mocap, goal/estop/links, per-robot telemetry, wrench, cmd_vel.
DEFAULT_INCLUDE = (r"^/(mocap/.+|etcc/.+|[^/]+/etcc/telemetry|[^/]+/contact_wrench"
                   r"|[^/]+/cmd_vel)$")

_KINDS = [
    (re.compile(r"^/mocap/status$"), "status"),
    (re.compile(r"^/mocap/[^/]+/(pose|twist)$"), "mocap"),
    (re.compile(r"^/etcc/(goal|estop)$"), "latched"),
    (re.compile(r"^/etcc/pair/[^/]+/(request|estimate)$"), "link"),
    (re.compile(r"^/[^/]+/etcc/telemetry$"), "telemetry"),
    (re.compile(r"^/[^/]+/contact_wrench$"), "wrench"),
    (re.compile(r"^/[^/]+/cmd_vel$"), "cmd_vel"),
]
_CLOCK_QOS = dict(reliability="best_effort", durability="volatile", depth=10)


def qos_kind(topic: str) -> str | None:
    """The ``topics.QOS`` key of an etcc topic, ``"clock"`` for /clock, None for others."""
    if topic == CLOCK:
        return "clock"
    for rx, kind in _KINDS:
        if rx.match(topic):
            return kind
    return None


def requested_qos(topic: str) -> dict | None:
    """``{"reliability", "durability", "depth"}`` the contract gives a topic (None: adapt)."""
    kind = qos_kind(topic)
    if kind is None:
        return None
    return dict(_CLOCK_QOS) if kind == "clock" else qos_settings(kind)


def selected(topic: str, include: str, exclude: str = "", record_clock: bool = False) -> bool:
    """Whether the recorder records ``topic`` (``include``/``exclude`` are ``re.search``
    expressions; an empty ``exclude`` excludes nothing)."""
    if topic == CLOCK:
        return record_clock and not (exclude and re.search(exclude, topic))
    if not re.search(include, topic):
        return False
    return not (exclude and re.search(exclude, topic))


_REL = {"reliable": ReliabilityPolicy.RELIABLE, "best_effort": ReliabilityPolicy.BEST_EFFORT}
_DUR = {"volatile": DurabilityPolicy.VOLATILE, "transient_local": DurabilityPolicy.TRANSIENT_LOCAL}


def _bag_qos(p: QoSProfile):
    """rclpy QoSProfile -> rosbags Qos (what rosbag2 stores as offered_qos_profiles)."""
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )

    def enum(cls, v):
        try:
            return cls(int(v))
        except ValueError:
            return cls.UNKNOWN

    def t(d):
        ns = int(d.nanoseconds)
        return QosTime(ns // 10**9, ns % 10**9)

    return Qos(enum(QosHistory, p.history), int(p.depth), enum(QosReliability, p.reliability),
               enum(QosDurability, p.durability), t(p.deadline), t(p.lifespan),
               enum(QosLiveliness, p.liveliness), t(p.liveliness_lease_duration),
               bool(p.avoid_ros_namespace_conventions))


class Recorder(Node):
    def __init__(self):
        super().__init__("recorder")
        p = self.declare_parameter

        def num(name, default):  # `duration:=2` and `duration:=2.0` alike
            v = p(name, default, ParameterDescriptor(dynamic_typing=True)).value
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ValueError(f"parameter {name} must be a number, got {v!r}")
            return v

        output = p("output", "").value or time.strftime("bags/etcc_%Y%m%d_%H%M%S")
        self.include = p("include", DEFAULT_INCLUDE).value
        self.exclude = p("exclude", "").value
        self.record_clock = bool(p("record_clock", False).value)
        self.duration = float(num("duration", 0.0))
        rescan = float(num("rescan_period", 0.25))
        flush = float(num("flush_period", 1.0))
        self.queue_depth = int(num("queue_depth", 1000))
        task = p("task", "").value
        for name, rx in (("include", self.include), ("exclude", self.exclude)):
            try:
                re.compile(rx)
            except re.error as e:
                raise ValueError(f"parameter {name}: bad regular expression {rx!r}: {e}") from None
        if rescan <= 0 or flush < 0 or self.queue_depth < 1 or self.duration < 0:
            raise ValueError("rescan_period must be > 0, flush_period >= 0, queue_depth >= 1, "
                             "duration >= 0")
        self.use_sim_time = bool(self.get_parameter("use_sim_time").value)
        custom = {"etcc.recorder": "etcc_tools recorder", "etcc.include": self.include,
                  "etcc.exclude": self.exclude, "etcc.use_sim_time": str(self.use_sim_time).lower(),
                  "etcc.host": socket.gethostname(),
                  "etcc.started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
        if task:
            custom["etcc.task"] = task
        self.bag = BagWriter(output, flush_period=flush, custom_data=custom)
        self.bag.open()
        # topic -> (subscription, type, reliability, durability)
        self.subs: dict[str, tuple] = {}
        # subscribed, not yet in the bag (no publisher known): topic -> type
        self.pending: dict[str, str] = {}
        self.skipped: dict[str, str] = {}     # topic -> why it is not recorded (logged once)
        self._warned_zero_time = False
        self.dropped: dict[str, int] = {}     # topic -> malformed messages not written
        self.t_start = time.monotonic()
        self.get_logger().info(f"recording to {self.bag.path} (include {self.include!r}"
                               + (f", exclude {self.exclude!r}" if self.exclude else "") + ")")
        # discovery and flushing run on wall-clock time, from tick(): a ROS timer would run on
        # sim time under use_sim_time and stand still until the first /clock (a simulator that
        # waits for the recorder before its first frame would then wait forever)
        self.rescan_period, self.flush_period = rescan, flush
        self._next_scan = self._next_flush = self._next_matched = time.monotonic()
        # how many publishers each recorded topic's subscription has actually matched (DDS
        # level, not the graph): a simulator that waits for the recorder waits on this
        self.matched_pub = self.create_publisher(String, RECORDER_MATCHED, 10)
        self.tick()

    def tick(self) -> None:
        """Rescan the graph and flush the bag when their (wall-clock) periods are due."""
        now = time.monotonic()
        if now >= self._next_scan:
            self.scan()
            self._next_scan = time.monotonic() + self.rescan_period
        if self.flush_period > 0 and now >= self._next_flush:
            self.bag.flush()
            self._next_flush = now + self.flush_period
        if now >= self._next_matched:
            counts = {t: v[0].get_publisher_count() for t, v in self.subs.items()}
            self.matched_pub.publish(String(data=json.dumps(counts, sort_keys=True)))
            self._next_matched = now + 0.25

    # ---- discovery --------------------------------------------------------------------------
    def _skip(self, topic: str, why: str) -> None:
        if self.skipped.get(topic) != why:
            self.skipped[topic] = why
            self.get_logger().warning(f"not recording {topic}: {why}")

    def _profile(self, topic: str, pubs) -> tuple[str, str, list[str]]:
        """(reliability, durability, warnings) for a subscription every publisher can serve."""
        want = requested_qos(topic)
        pub_rel = [p.qos_profile.reliability for p in pubs]
        pub_dur = [p.qos_profile.durability for p in pubs]
        if want is None:  # adapt, like rosbag2
            rel = "reliable" if pubs and all(r == ReliabilityPolicy.RELIABLE for r in pub_rel) \
                else "best_effort"
            dur = "transient_local" if pubs and all(d == DurabilityPolicy.TRANSIENT_LOCAL
                                                    for d in pub_dur) else "volatile"
            return rel, dur, []
        rel, dur, warn = want["reliability"], want["durability"], []
        if rel == "reliable" and any(r == ReliabilityPolicy.BEST_EFFORT for r in pub_rel):
            rel = "best_effort"
            warn.append(f"{topic}: a publisher offers best effort where the contract says "
                        "reliable; recording best effort")
        if dur == "transient_local" and any(d == DurabilityPolicy.VOLATILE for d in pub_dur):
            dur = "volatile"
            warn.append(f"{topic}: a publisher is volatile where the contract says transient "
                        "local; recording volatile (a latched value sent earlier is missed)")
        return rel, dur, warn

    def scan(self) -> None:
        """Subscribe to selected topics not yet recorded; re-subscribe where a new publisher
        could not be served by the current subscription."""
        for topic, types in self.get_topic_names_and_types():
            if not selected(topic, self.include, self.exclude, self.record_clock):
                continue
            if len(types) != 1:
                self._skip(topic, f"it carries several types {types}")
                continue
            typ = types[0]
            pubs = self.get_publishers_info_by_topic(topic)
            have = self.subs.get(topic)
            if have is not None:
                _sub, htyp, hrel, hdur = have
                if htyp != typ:
                    self._skip(topic, f"its type changed from {htyp} to {typ}")
                    continue
                self._offered(topic, pubs)
                rel, dur, warn = self._profile(topic, pubs)
                if (rel, dur) != (hrel, hdur) and (
                        hrel == "reliable" and rel == "best_effort"
                        or hdur == "transient_local" and dur == "volatile"):
                    for w in warn:
                        self.get_logger().warning(w)
                    self.destroy_subscription(_sub)
                    self._subscribe(topic, typ, rel, dur)
                continue
            if requested_qos(topic) is None and not pubs:
                continue  # adapt to publishers once there are some
            try:
                cls = msg_type(typ)
            except ValueError as e:
                self._skip(topic, str(e))
                continue
            rel, dur, warn = self._profile(topic, pubs)
            for w in warn:
                self.get_logger().warning(w)
            if pubs:
                try:
                    self.bag.add_topic(topic, typ, [_bag_qos(p.qos_profile) for p in pubs])
                except BagError as e:
                    self._skip(topic, str(e))
                    continue
            else:
                self.pending[topic] = typ   # registered with its publishers' QoS once they show
            self._subscribe(topic, typ, rel, dur, cls)

    def _contract_qos(self, topic: str) -> list:
        want = requested_qos(topic)
        if want is None:
            return []
        return [_bag_qos(QoSProfile(history=HistoryPolicy.KEEP_LAST,
                                    depth=int(want.get("depth", 1)),
                                    reliability=_REL[want["reliability"]],
                                    durability=_DUR[want["durability"]]))]

    def _offered(self, topic: str, pubs=None, final: bool = False) -> None:
        """Register a pending topic once a publisher is known (or, when ``final``, with the
        contract's profile); for a registered one, add the profiles of publishers that appeared
        since (metadata.yaml is written from this list when the bag closes)."""
        if pubs is None:
            try:
                pubs = self.get_publishers_info_by_topic(topic)
            except Exception:   # the context is going down at the end
                pubs = []
        offered = [_bag_qos(p.qos_profile) for p in pubs]
        if topic in self.pending:
            if not offered and not final:
                return
            typ = self.pending.pop(topic)
            try:
                self.bag.add_topic(topic, typ, offered or self._contract_qos(topic))
            except BagError as e:
                self._skip(topic, str(e))
            return
        t = self.bag.topics.get(topic)
        have = getattr(getattr(getattr(t, "connection", None), "ext", None),
                       "offered_qos_profiles", None)
        if isinstance(have, list):
            have.extend(q for q in offered if q not in have)

    def _subscribe(self, topic: str, typ: str, rel: str, dur: str, cls=None) -> None:
        cls = cls or msg_type(typ)
        depth = max(self.queue_depth, int((requested_qos(topic) or {}).get("depth", 1)))
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=_REL[rel],
                         durability=_DUR[dur])
        sub = self.create_subscription(
            cls, topic, lambda data, info, t=topic: self._on_message(t, data, info), qos, raw=True)
        self.subs[topic] = (sub, typ, rel, dur)
        self.skipped.pop(topic, None)
        self.get_logger().info(f"recording {topic} [{typ}] ({rel}, {dur})")

    # ---- messages ---------------------------------------------------------------------------
    def _stamp(self, info) -> int:
        """Receive time: the middleware's reception time on the system clock; under sim time
        the ROS clock when the message is handled."""
        if not self.use_sim_time:
            t = int(info.get("received_timestamp", 0)) if isinstance(info, dict) else 0
            if t > 0:
                return t
        return self.get_clock().now().nanoseconds

    def drain(self, budget: int = 20000) -> int:
        """Take every message already waiting on the subscriptions, without the executor's
        per-message dispatch (which alone cannot keep up with a full graph). Returns the count."""
        n = 0
        for topic, (sub, *_rest) in list(self.subs.items()):
            while n < budget:
                try:
                    with sub.handle:
                        got = sub.handle.take_message(sub.msg_type, True)
                except InvalidHandle:
                    break
                if got is None:
                    break
                self._on_message(topic, got[0], got[1])
                n += 1
        return n

    def drain_until_quiet(self, executor, quiet: float = 0.25, limit: float = 2.0) -> None:
        """On stop: keep taking messages until none arrived for ``quiet`` seconds (at most
        ``limit``), so that what the middleware already delivered, and what the other nodes
        stopped at the same moment still send, lands in the bag."""
        t0 = last = time.monotonic()
        written = sum(self.bag.counts().values())
        while time.monotonic() - t0 < limit:
            executor.spin_once(timeout_sec=0.02)
            self.drain()
            now_written = sum(self.bag.counts().values())
            if now_written != written:
                written, last = now_written, time.monotonic()
            elif time.monotonic() - last >= quiet:
                break

    def _on_message(self, topic: str, data: bytes, info=None) -> None:
        if topic in self.pending:      # the first message: its publisher is (about to be) known
            self._offered(topic, final=True)
        t = self._stamp(info)
        if t == 0 and self.use_sim_time and not self._warned_zero_time:
            self._warned_zero_time = True
            self.get_logger().warning("use_sim_time is true but no /clock yet: messages are "
                                      "stamped 0 until the first clock message")
        try:
            self.bag.write(topic, t, data)
        except ValueError as e:  # one malformed sample must not end the recording
            self.dropped[topic] = self.dropped.get(topic, 0) + 1
            if self.dropped[topic] == 1:
                self.get_logger().warning(f"dropping malformed messages on {topic}: {e}")

    # ---- stop ---------------------------------------------------------------------------------
    def finish(self, reason: str) -> None:
        """Stop receiving, close the bag, print the summary. Idempotent."""
        if not self.bag.is_open:
            return
        for topic in list(self.subs):
            # latecomers' QoS; never-published topics with the contract's
            self._offered(topic, final=True)
        for sub, *_ in list(self.subs.values()):
            try:
                self.destroy_subscription(sub)
            except Exception:
                pass
        counts = self.bag.counts()
        self.bag.close()
        print(summary(self.bag.path, counts, {t: s[1] for t, s in self.subs.items()},
                      time.monotonic() - self.t_start, reason, self.dropped), flush=True)


def summary(path, counts: dict, types: dict, seconds: float, reason: str,
            dropped: dict | None = None) -> str:
    """The exit summary: one line, then messages per topic (and malformed ones dropped)."""
    total = sum(counts.values())
    lines = [f"recorder: {reason}; wrote {total} messages on {len(counts)} topics in "
             f"{seconds:.1f} s to {path}"]
    w = max([len(t) for t in counts] + [5])
    for topic in sorted(counts):
        extra = f"  ({dropped[topic]} malformed dropped)" if dropped and dropped.get(topic) else ""
        lines.append(f"  {topic:<{w}}  {counts[topic]:>8}  {types.get(topic, '')}{extra}")
    return "\n".join(lines)


def main(argv=None) -> int:
    args = list(sys.argv if argv is None else argv)
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop: list[str] = []

    def on_signal(sig, _frame):
        stop.append(signal.Signals(sig).name)

    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, on_signal)
    try:
        node = Recorder()
    except (BagError, ValueError, ParameterException) as e:
        print(f"recorder: error: {e}", file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        return 2
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    rc, reason = 0, ""
    try:
        while not stop:
            executor.spin_once(timeout_sec=0.05)  # /clock (sim time) and one message
            node.drain()
            node.tick()
            if node.duration and time.monotonic() - node.t_start >= node.duration:
                reason = f"duration of {node.duration:g} s reached"
                break
        reason = reason or f"stopped by {stop[0]}"
        node.drain_until_quiet(executor)
    except (KeyboardInterrupt, ExternalShutdownException):
        reason = "interrupted"
    except (BagError, OSError) as e:
        print(f"recorder: error while writing: {e}", file=sys.stderr, flush=True)
        rc, reason = 1, "write error"
    except Exception:
        traceback.print_exc()
        rc, reason = 1, "internal error"
    finally:
        try:
            node.finish(reason or "stopped")
        except BagError as e:
            print(f"recorder: error: {e}", file=sys.stderr, flush=True)
            rc = 1
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    return rc


if __name__ == "__main__":
    sys.exit(main())
