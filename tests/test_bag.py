"""Bags written by etcc_tools.bag and the recorder node open in independent readers.

The MCAP side is checked with the `mcap` package (not rosbags, which wrote it): schemas are
ros2msg and carry the full definition text (the installed .msg files, dependencies included),
channels have the right topics and types, counts match, and the CDR payloads deserialise with
rclpy. metadata.yaml is read with PyYAML. The crash tests kill a writing process with SIGKILL.
"""
import os
import re
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

import synthbag as sb
from etcc_tools.bag import (
    SEPARATOR,
    BagError,
    BagWriter,
    MessageDefinitions,
    bag_info,
    read_bag,
    repair_bag,
)

ROOT = Path(__file__).resolve().parents[1]


# ---- independent readers ----------------------------------------------------------------------
def mcap_contents(bag: Path):
    """(channels {topic: (type, schema encoding, schema text, message encoding)}, counts,
    raw payloads {topic: [bytes]}) read with the mcap package."""
    from mcap.reader import make_reader

    files = list(Path(bag).glob("*.mcap"))
    assert len(files) == 1, files
    with open(files[0], "rb") as f:
        r = make_reader(f)
        summary = r.get_summary()
        assert summary is not None, "no MCAP summary: the bag was not closed"
        assert r.get_header().profile == "ros2"
        channels = {}
        for ch in summary.channels.values():
            sc = summary.schemas[ch.schema_id]
            channels[ch.topic] = (sc.name, sc.encoding, sc.data.decode(), ch.message_encoding)
        counts = {summary.channels[c].topic: n
                  for c, n in summary.statistics.channel_message_counts.items()}
        payloads = {}
        for _sc, ch, msg in r.iter_messages(log_time_order=True):
            payloads.setdefault(ch.topic, []).append((msg.log_time, bytes(msg.data)))
    return channels, counts, payloads


def msg_file(msgtype: str) -> Path:
    pkg, _, name = msgtype.split("/")
    for d in MessageDefinitions().search_dirs:
        if (d / pkg / "msg" / f"{name}.msg").is_file():
            return d / pkg / "msg" / f"{name}.msg"
    raise AssertionError(f"no .msg for {msgtype}")


def expected_closure(msgtype: str) -> set:
    """Dependent types of a .msg file, found by a plain scan of the files (independent of the
    writer's parser). Constants and defaults only exist for primitive types, so the first token
    of every non-comment line decides."""
    prim = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
            "int32", "uint32", "int64", "uint64", "string", "wstring"}
    out, todo = set(), [msgtype]
    while todo:
        t = todo.pop()
        pkg = t.split("/")[0]
        for line in msg_file(t).read_text().splitlines():
            tokens = line.split("#")[0].split()
            if len(tokens) < 2:
                continue
            base = re.sub(r"<=\d+$", "", re.sub(r"\[[^\]]*\]$", "", tokens[0]))
            if base in prim:
                continue
            p, n = (base.split("/")[0], base.split("/")[-1]) if "/" in base else (pkg, base)
            if f"{p}/msg/{n}" not in out:
                out.add(f"{p}/msg/{n}")
                todo.append(f"{p}/msg/{n}")
    return out


def check_definition(msgtype: str, text: str):
    """The schema text is the .msg file, then one `MSG: pkg/Type` section per dependency whose
    body is that type's .msg file."""
    parts = text.split("\n" + SEPARATOR)
    assert parts[0] == msg_file(msgtype).read_text(), f"{msgtype}: top-level text differs"
    seen = set()
    for p in parts[1:]:
        head, body = p.split("\n", 1)
        assert head.startswith("MSG: "), head
        pkg, name = head[5:].split("/")
        dep = f"{pkg}/msg/{name}"
        assert body == msg_file(dep).read_text(), f"{msgtype}: section {dep} differs"
        seen.add(dep)
    assert seen == expected_closure(msgtype), f"{msgtype}: dependencies {seen}"


def rosidl_hash(msgtype: str) -> str | None:
    """The RIHS01 hash rosidl generated next to the .msg file (None without a built workspace)."""
    import json

    f = msg_file(msgtype).with_suffix(".json")
    if not f.is_file():
        return None
    j = json.loads(f.read_text())
    return next(x["hash_string"] for x in j["type_hashes"] if x["type_name"] == msgtype)


# ---- ROS-free writer tests ------------------------------------------------------------------
TYPES = {  # topic -> type: every etcc message and the standard ones the graph uses
    "/etcc/pair/tb3_1__tb3_2/estimate": "etcc_msgs/msg/Estimate",
    "/etcc/pair/tb3_1__tb3_2/request": "etcc_msgs/msg/LinkRequest",
    "/tb3_1/etcc/telemetry": "etcc_msgs/msg/AgentTelemetry",
    "/mocap/status": "etcc_msgs/msg/MocapStatus",
    "/mocap/payload/pose": "geometry_msgs/msg/PoseStamped",
    "/mocap/payload/twist": "geometry_msgs/msg/TwistStamped",
    "/tb3_1/contact_wrench": "geometry_msgs/msg/WrenchStamped",
    "/tb3_1/cmd_vel": "geometry_msgs/msg/TwistStamped",
    "/tb3_2/cmd_vel": "geometry_msgs/msg/Twist",
    "/etcc/estop": "std_msgs/msg/Bool",
    "/clock": "rosgraph_msgs/msg/Clock",
}


def test_writer_bag_reads_back_in_mcap_and_rosbags(tmp_path):
    f = sb.Factory()
    msgs = {
        "/tb3_1/etcc/telemetry": f.telemetry(5, "tb3_1", 7, "ours", ["tb3_2", "tb3_3"],
                                             [True, False], [1, 2, 3], [4, 5, 6], 3, sent=5),
        "/etcc/pair/tb3_1__tb3_2/estimate": f.estimate(6, "tb3_1", "tb3_2", 7, 2, [1.5, -2, 3], 3),
        "/mocap/payload/pose": f.pose(7, 2.0, 2.5, 0.7),
        "/tb3_1/contact_wrench": f.wrench(8, 1.0, -2.0, 0.5),
    }
    bag = tmp_path / "bag"
    raws = {}
    with BagWriter(bag, custom_data={"etcc.task": "rotation"}, definitions=f.d) as w:
        for topic, msg in msgs.items():
            typ = TYPES[topic]
            w.add_topic(topic, typ)
            raws[topic] = [f.ser(msg, typ)]
            for i in range(3):
                w.write(topic, 1000 * (i + 1), raws[topic][0])
        w.add_topic("/etcc/estop", "std_msgs/msg/Bool")  # a topic without messages
    channels, counts, payloads = mcap_contents(bag)
    assert set(channels) == set(msgs) | {"/etcc/estop"}
    for topic, (name, enc, text, menc) in channels.items():
        assert (name, enc, menc) == (TYPES[topic], "ros2msg", "cdr")
        check_definition(name, text)
    assert counts == {**{t: 3 for t in msgs}, "/etcc/estop": 0}
    for topic in msgs:
        assert [d for _t, d in payloads[topic]] == raws[topic] * 3   # bytes as written
    # rosbags, through read_bag: deserialised from the definitions stored in the bag
    got = {}
    for topic, typ, t, m in read_bag(bag):
        got.setdefault(topic, []).append((t, m))
    assert [t for t, _ in got["/tb3_1/etcc/telemetry"]] == [1000, 2000, 3000]
    tel = got["/tb3_1/etcc/telemetry"][0][1]
    assert tel.neighbors == ["tb3_2", "tb3_3"] and list(tel.gamma) == [True, False]
    assert np.array_equal(tel.c, [1, 2, 3]) and tel.step == 7 and tel.n_assumed == 3
    est = got["/etcc/pair/tb3_1__tb3_2/estimate"][0][1]
    assert (est.sender, est.receiver, est.round) == ("tb3_1", "tb3_2", 2)
    # metadata.yaml as rosbag2 (ros2 bag info) reads it
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    assert meta["relative_file_paths"] == ["bag.mcap"] and meta["message_count"] == 12
    assert meta["custom_data"]["etcc.task"] == "rotation" and "etcc.writer" in meta["custom_data"]
    assert meta["starting_time"]["nanoseconds_since_epoch"] == 1000
    assert meta["duration"]["nanoseconds"] == 2000
    tm = {x["topic_metadata"]["name"]: x for x in meta["topics_with_message_count"]}
    for topic, x in tm.items():
        md = x["topic_metadata"]
        assert md["type"] == TYPES[topic] and md["serialization_format"] == "cdr"
        assert md["type_description_hash"].startswith("RIHS01_")
        h = rosidl_hash(md["type"])
        if h is not None:
            assert md["type_description_hash"] == h, topic
    assert bag_info(bag)["topics"]["/mocap/payload/pose"] == {"type": TYPES["/mocap/payload/pose"],
                                                               "count": 3}


def test_every_type_has_a_complete_definition_and_the_rosidl_hash():
    d = MessageDefinitions()
    for typ in sorted(set(TYPES.values())):
        text, h = d.definition(typ)
        check_definition(typ, text)
        ref = rosidl_hash(typ)
        assert ref is None or h == ref, typ


def test_bad_writes_raise_and_leave_the_bag_intact(tmp_path):
    f = sb.Factory()
    raw = f.ser(f.pose(1, 1, 2, 0), sb.POSE)
    with BagWriter(tmp_path / "b", definitions=f.d) as w:
        w.add_topic("/mocap/payload/pose", sb.POSE)
        w.write("/mocap/payload/pose", 10, raw)
        for bad in [("/nope", 11, raw), ("/mocap/payload/pose", -1, raw),
                    ("/mocap/payload/pose", 1.5, raw), ("/mocap/payload/pose", 12, "text"),
                    ("/mocap/payload/pose", 13, b"\x07\x07\x00\x00xx"),
                    ("/mocap/payload/pose", 14, b"")]:
            with pytest.raises(ValueError):
                w.write(*bad)
        with pytest.raises(BagError, match="already recorded as"):
            w.add_topic("/mocap/payload/pose", "std_msgs/msg/Bool")
        with pytest.raises(BagError, match="no definition"):
            w.add_topic("/x", "nonexistent_msgs/msg/Nope")
        w.write("/mocap/payload/pose", 20, raw)
    assert [t for _, _, t, _ in read_bag(tmp_path / "b")] == [10, 20]
    with pytest.raises(BagError, match="exists already"):
        BagWriter(tmp_path / "b").open()


def test_an_exception_while_writing_still_closes_the_bag(tmp_path):
    f = sb.Factory()
    raw = f.ser(f.pose(1, 1, 2, 0), sb.POSE)
    with pytest.raises(RuntimeError):
        with BagWriter(tmp_path / "b", definitions=f.d) as w:
            w.add_topic("/mocap/payload/pose", sb.POSE)
            for i in range(50):
                w.write("/mocap/payload/pose", i + 1, raw)
            raise RuntimeError("the program fails mid-recording")
    assert (tmp_path / "b" / "metadata.yaml").is_file()
    _, counts, _ = mcap_contents(tmp_path / "b")
    assert counts == {"/mocap/payload/pose": 50}


KILLED_WRITER = textwrap.dedent("""
    import os, signal, sys
    import synthbag as sb
    from etcc_tools.bag import BagWriter
    f = sb.Factory()
    raw = f.ser(f.pose(1, 1.0, 2.0, 0.3), sb.POSE)
    w = BagWriter(sys.argv[1], definitions=f.d, flush_period=3600)
    w.open()
    w.add_topic("/mocap/payload/pose", sb.POSE)
    for i in range(200):
        w.write("/mocap/payload/pose", 1000 + i, raw)
    w.flush()                                  # 200 messages reach the file
    w.add_topic("/etcc/goal", sb.POSE)
    for i in range(30):
        w.write("/etcc/goal", 5000 + i, raw)   # never flushed: lost with the process
    print("flushed", flush=True)
    os.kill(os.getpid(), signal.SIGKILL)
""")


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "tests"), str(ROOT / "src" / "etcc_tools"),
                                         str(ROOT / "src" / "etcc_agent"),
                                         env.get("PYTHONPATH", "")])
    return env


def test_kill_9_keeps_the_flushed_messages_and_bag_repair_restores_the_bag(tmp_path):
    bag = tmp_path / "killed"
    p = subprocess.run([sys.executable, "-c", KILLED_WRITER, str(bag)], env=_env(),
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == -signal.SIGKILL and "flushed" in p.stdout, p.stderr
    assert not (bag / "metadata.yaml").exists()
    with pytest.raises(BagError, match=f"etcc bag-repair {bag}"):
        list(read_bag(bag))
    rep = repair_bag(bag)
    assert rep.dst == tmp_path / "killed-repaired" and rep.stopped
    assert rep.counts == {"/mocap/payload/pose": 200}
    channels, counts, payloads = mcap_contents(rep.dst)
    assert counts == {"/mocap/payload/pose": 200}
    check_definition(sb.POSE, channels["/mocap/payload/pose"][2])
    assert [t for t, _ in payloads["/mocap/payload/pose"]] == list(range(1000, 1200))
    msgs = list(read_bag(rep.dst))
    assert len(msgs) == 200 and msgs[0][3].pose.position.y == 2.0
    # the command line says the same, and a second repair into the same place is refused
    from etcc_tools.bag import repair_main
    assert repair_main([str(bag), "--out", str(tmp_path / "again")]) == 0
    # an existing output is refused as a usage error (exit 2) unless --force (etcc's rules)
    assert repair_main([str(bag), "--out", str(tmp_path / "again")]) == 2
    assert repair_main([str(bag), "--out", str(tmp_path / "again"), "--force"]) == 0
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "junk.mcap").write_bytes(os.urandom(100))
    with pytest.raises(BagError, match="not an MCAP file"):
        repair_bag(junk)
    assert not (tmp_path / "junk-repaired").exists()


# ---- the recorder, a real ROS graph ---------------------------------------------------------
def _wait(pred, timeout, node=None, what=""):
    import rclpy
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if node is not None:
            rclpy.spin_once(node, timeout_sec=0.05)
        else:
            time.sleep(0.05)
        if pred():
            return
    raise AssertionError(f"timed out waiting for {what}")


@pytest.mark.ros
def test_recorder_records_every_etcc_topic_with_its_qos(tmp_path):
    import io

    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.serialization import deserialize_message

    from etcc_agent.qos import profile
    from etcc_tools.launcher import Launcher, ProcessSpec
    from etcc_tools.rosutil import msg_type
    from rostest_util import fill_message, messages_equal

    bag = tmp_path / "rec"
    contract = {  # topic -> (type, QoS kind of topics.QOS)
        "/mocap/payload/pose": ("geometry_msgs/msg/PoseStamped", "mocap"),
        "/mocap/payload/twist": ("geometry_msgs/msg/TwistStamped", "mocap"),
        "/mocap/status": ("etcc_msgs/msg/MocapStatus", "status"),
        "/etcc/goal": ("geometry_msgs/msg/PoseStamped", "latched"),
        "/etcc/estop": ("std_msgs/msg/Bool", "latched"),
        "/etcc/pair/tb3_1__tb3_2/estimate": ("etcc_msgs/msg/Estimate", "link"),
        "/etcc/pair/tb3_1__tb3_2/request": ("etcc_msgs/msg/LinkRequest", "link"),
        "/tb3_1/etcc/telemetry": ("etcc_msgs/msg/AgentTelemetry", "telemetry"),
        "/tb3_1/contact_wrench": ("geometry_msgs/msg/WrenchStamped", "wrench"),
        "/tb3_1/cmd_vel": ("geometry_msgs/msg/TwistStamped", "cmd_vel"),
        "/clock": ("rosgraph_msgs/msg/Clock", None),
    }
    best_effort = {"/mocap/payload/pose", "/mocap/payload/twist", "/mocap/status",
                   "/tb3_1/contact_wrench", "/clock", "/tb3_2/cmd_vel"}
    rclpy.init()
    node = rclpy.create_node("recorder_test_pub")
    pubs, sent = {}, {}
    qos_be = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
    for i, (topic, (typ, kind)) in enumerate(contract.items()):
        cls = msg_type(typ)
        pubs[topic] = node.create_publisher(cls, topic, profile(kind) if kind else qos_be)
        sent[topic] = [fill_message(cls, seed=10 * i + k) if typ.startswith("etcc")
                       else _std(cls, k) for k in range(5)]
    # a best-effort publisher where the contract says reliable: recorded anyway (relaxed)
    pubs["/tb3_2/cmd_vel"] = node.create_publisher(msg_type("geometry_msgs/msg/Twist"),
                                                   "/tb3_2/cmd_vel", qos_be)
    sent["/tb3_2/cmd_vel"] = [_std(msg_type("geometry_msgs/msg/Twist"), k) for k in range(5)]
    contract["/tb3_2/cmd_vel"] = ("geometry_msgs/msg/Twist", None)
    # not recorded: outside the default include, and excluded by the parameter
    from std_msgs.msg import String
    other = node.create_publisher(String, "/chatter", 10)
    excluded = node.create_publisher(String, "/etcc/debug/text", 10)
    # latched values published before the recorder exists
    pubs["/etcc/goal"].publish(sent["/etcc/goal"][0])
    pubs["/etcc/estop"].publish(sent["/etcc/estop"][0])

    out = io.StringIO()
    spec = ProcessSpec(name="recorder", run=("etcc_tools", "recorder"),
                       params={"output": str(bag), "exclude": "^/etcc/debug", "record_clock": True,
                               "rescan_period": 0.2, "task": "rotation"})
    launcher = Launcher([spec], time_limit=60, grace=5.0, out=out)
    th = threading.Thread(target=launcher.run, kwargs={"install_signal_handlers": False},
                          daemon=True)
    th.start()
    late = None
    try:
        def subscribed(topics):
            return all(any(s.node_name == "recorder" for s in
                           node.get_subscriptions_info_by_topic(t)) for t in topics)

        _wait(lambda: subscribed(list(contract)), 30, node, "the recorder's subscriptions")
        # the graph shows the recorder's readers before every writer has matched them (DDS
        # discovery per process pair): wait for the match itself
        _wait(lambda: all(p.get_subscription_count() >= 1 for p in pubs.values()), 20, node,
              "every publisher to match the recorder")
        # the recorder's readers request the contract's QoS (recorder.py, docs/ros_graph.md),
        # relaxed to best effort only where a publisher offers no more (/tb3_2/cmd_vel)
        be, rel = ("best_effort", "volatile"), ("reliable", "volatile")
        latched = ("reliable", "transient_local")
        want = {"/mocap/payload/pose": be, "/mocap/payload/twist": be, "/mocap/status": be,
                "/etcc/goal": latched, "/etcc/estop": latched,
                "/etcc/pair/tb3_1__tb3_2/estimate": rel, "/etcc/pair/tb3_1__tb3_2/request": rel,
                "/tb3_1/etcc/telemetry": rel, "/tb3_1/contact_wrench": be, "/tb3_1/cmd_vel": rel,
                "/clock": be, "/tb3_2/cmd_vel": be}
        assert set(want) == set(contract)
        rel_name = {ReliabilityPolicy.RELIABLE: "reliable",
                    ReliabilityPolicy.BEST_EFFORT: "best_effort"}
        dur_name = {DurabilityPolicy.VOLATILE: "volatile",
                    DurabilityPolicy.TRANSIENT_LOCAL: "transient_local"}
        readers = {t: [(rel_name[s.qos_profile.reliability], dur_name[s.qos_profile.durability])
                       for s in node.get_subscriptions_info_by_topic(t)
                       if s.node_name == "recorder"]
                   for t in want}
        assert readers == {t: [q] for t, q in want.items()}, readers
        # a robot joins after the recorder started
        late = node.create_publisher(msg_type("etcc_msgs/msg/AgentTelemetry"),
                                     "/tb3_9/etcc/telemetry", profile("telemetry"))
        sent["/tb3_9/etcc/telemetry"] = [fill_message(msg_type("etcc_msgs/msg/AgentTelemetry"),
                                                      seed=900 + k) for k in range(5)]
        contract["/tb3_9/etcc/telemetry"] = ("etcc_msgs/msg/AgentTelemetry", "telemetry")
        pubs["/tb3_9/etcc/telemetry"] = late
        _wait(lambda: subscribed(["/tb3_9/etcc/telemetry"]) and late.get_subscription_count() >= 1,
              20, node, "the late robot")
        for k in range(5):
            for topic, pub in pubs.items():
                if topic in ("/etcc/goal", "/etcc/estop") and k == 0:
                    continue  # already published (latched)
                pub.publish(sent[topic][k])
            other.publish(String(data="not recorded"))
            excluded.publish(String(data="excluded"))
            rclpy.spin_once(node, timeout_sec=0.02)
        t_end = time.monotonic() + 1.0
        while time.monotonic() < t_end:
            rclpy.spin_once(node, timeout_sec=0.05)
    finally:
        launcher.request_stop("test done")
        th.join(timeout=30)
        node.destroy_node()
        rclpy.try_shutdown()
    log = out.getvalue()
    assert not th.is_alive() and launcher.failed is None, log
    assert "recorder: stopped by SIGINT; wrote" in log, log
    # the only contract topic relaxed: the mocap, status, wrench and /clock readers asked for
    # best effort themselves, as their publishers offer
    relaxed = set(re.findall(r"(\S+): a publisher offers best effort", log))
    assert relaxed == {"/tb3_2/cmd_vel"}, log

    channels, counts, payloads = mcap_contents(bag)
    assert set(channels) == set(contract), sorted(channels)
    for topic, (typ, _kind) in contract.items():
        name, enc, text, menc = channels[topic]
        assert (name, enc, menc) == (typ, "ros2msg", "cdr"), topic
        check_definition(typ, text)
        n = counts[topic]
        if topic in best_effort:
            assert 1 <= n <= 5, (topic, n)
        else:
            assert n == 5, (topic, n)
        cls = msg_type(typ)
        for _t, data in payloads[topic]:  # (CDR padding bytes differ between serialisers)
            got = deserialize_message(data, cls)
            assert any(messages_equal(got, m) for m in sent[topic]), f"{topic}: {got}"
        ts = [t for t, _ in payloads[topic]]
        assert ts == sorted(ts) and ts[0] > 1_600_000_000 * 10**9, topic  # receive time, ROS clock
    # the latched goal and estop were published before the recorder started
    goal_cls = msg_type(contract["/etcc/goal"][0])
    assert messages_equal(deserialize_message(payloads["/etcc/goal"][0][1], goal_cls),
                          sent["/etcc/goal"][0])
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["custom_data"]["etcc.task"] == "rotation"
    tm = {x["topic_metadata"]["name"]: x for x in meta["topics_with_message_count"]}
    assert {t: x["message_count"] for t, x in tm.items()} == counts
    qos = tm["/etcc/goal"]["topic_metadata"]["offered_qos_profiles"]
    assert qos and qos[0]["durability"] == "transient_local" and qos[0]["reliability"] == "reliable"
    # rosbags, without rclpy types: the same counts
    got = {}
    for topic, _typ, _t, _m in read_bag(bag):
        got[topic] = got.get(topic, 0) + 1
    assert got == {t: n for t, n in counts.items() if n}


def _std(cls, k):
    """A standard message with distinct, non-default values."""
    m = cls()
    name = cls.__name__
    if name in ("PoseStamped",):
        m.header.frame_id = "world"
        m.header.stamp.sec = 100 + k
        m.pose.position.x, m.pose.position.y = 1.0 + k, 2.0
        m.pose.orientation.z, m.pose.orientation.w = 0.6, 0.8
    elif name in ("TwistStamped",):
        m.header.stamp.sec = 100 + k
        m.twist.linear.x, m.twist.angular.z = 0.1 * (k + 1), -0.2
    elif name == "Twist":
        m.linear.x, m.angular.z = 0.05 * (k + 1), 0.3
    elif name == "WrenchStamped":
        m.header.stamp.sec = 100 + k
        m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z = 1.0 + k, -2.0, 0.5
    elif name == "Bool":
        m.data = True
    elif name == "Clock":
        m.clock.sec, m.clock.nanosec = 50 + k, 1000
    else:
        raise NotImplementedError(name)
    return m


@pytest.mark.ros
def test_recorder_closes_the_bag_on_sigterm_and_after_its_duration(tmp_path):
    """Also: on sim time with no /clock yet the recorder still discovers topics (its rescans run
    on wall-clock time: a simulator may wait for the recorder before its first /clock), and once
    /clock runs it stamps with sim time."""
    import rclpy
    from rosgraph_msgs.msg import Clock

    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry
    from etcc_tools.launcher import find_executable
    from rostest_util import fill_message

    exe = find_executable("etcc_tools", "recorder")
    a = subprocess.Popen([exe, "--ros-args", "-p", f"output:={tmp_path / 'term'}",
                          "-p", "use_sim_time:=true", "-p", "rescan_period:=0.2"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    b = subprocess.Popen([exe, "--ros-args", "-p", f"output:={tmp_path / 'dur'}",
                          "-p", "duration:=1.5", "-p", "exclude:=."],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node("recorder_sim_time_test")
    try:
        deadline = time.monotonic() + 30
        while not (tmp_path / "term").exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        # a topic that appears after the recorder started, while sim time stands at 0
        pub = node.create_publisher(AgentTelemetry, "/tb3_7/etcc/telemetry", profile("telemetry"))
        clock = node.create_publisher(Clock, "/clock", 10)
        _wait(lambda: any(x.node_name == "recorder" for x in
                          node.get_subscriptions_info_by_topic("/tb3_7/etcc/telemetry")),
              20, node, "the recorder to find a topic before any /clock")
        _wait(lambda: pub.get_subscription_count() >= 1, 10, node, "the DDS match")
        for _ in range(5):
            c = Clock()
            c.clock.sec = 123
            clock.publish(c)
            rclpy.spin_once(node, timeout_sec=0.05)
        time.sleep(0.3)
        for k in range(3):
            pub.publish(fill_message(AgentTelemetry, seed=k))
        time.sleep(0.5)
        a.send_signal(signal.SIGTERM)
        out_a, _ = a.communicate(timeout=20)
        out_b, _ = b.communicate(timeout=30)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        for p in (a, b):
            if p.poll() is None:
                p.kill()
    assert a.returncode == 0 and "stopped by SIGTERM" in out_a, out_a
    assert b.returncode == 0 and "duration of 1.5 s reached" in out_b, out_b
    _channels, counts, payloads = mcap_contents(tmp_path / "term")
    assert counts == {"/tb3_7/etcc/telemetry": 3}, out_a
    assert all(t == 123 * 10**9 for t, _ in payloads["/tb3_7/etcc/telemetry"])  # sim time
    meta = yaml.safe_load((tmp_path / "dur" / "metadata.yaml").read_text())
    assert meta["rosbag2_bagfile_information"]["message_count"] == 0
    mcap_contents(tmp_path / "dur")
    # an existing output is refused with a clear message (exit status 2)
    p = subprocess.run([exe, "--ros-args", "-p", f"output:={tmp_path / 'term'}"],
                       capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "exists already" in p.stderr
