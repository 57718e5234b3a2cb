"""The topic table of docs/ros_graph.md is what the nodes create: every publisher and subscription
of the simulator, two agents (with their pair topics), the command watchdog, the mocap bridge,
the wrench estimator and the goal node, built in one process, has the reliability, durability and
history depth the table's QoS column gives for its topic; every row is used by some endpoint;
every etcc endpoint has a row.

The expected values are read from the document (the independent statement of the contract), not
from ``etcc_agent.topics.QOS``: a depth changed in the code, or a node that builds its own
profile, fails here. Endpoint QoS is read from the live rclpy objects (``Node.publishers``,
``Node.subscriptions``): DDS discovery does not carry a remote endpoint's depth, so a graph probe
could not see it.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "ros_graph.md"
ROS_INTERNAL = ("/rosout", "/parameter_events")


def doc_rows() -> list[dict]:
    """The table's rows: topic pattern, and the QoS column parsed by hand-written rules."""
    rows = []
    for line in DOC.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 4 or not cells[0].startswith("`/"):
            continue
        topic, qos = cells[0].strip("`"), cells[2]
        pattern = re.escape(topic).replace(re.escape("<"), "<").replace(re.escape(">"), ">")
        pattern = re.sub(r"<[a-z]+>", "[A-Za-z][A-Za-z0-9_]*", pattern)
        words = qos.lower()
        rel = "best_effort" if words.startswith("best effort") else (
            "reliable" if words.startswith("reliable") else None)
        assert rel, f"{DOC.name}: cannot read the reliability of {topic!r}: {qos!r}"
        m = re.search(r"(?:keep last|depth) (\d+)", words)
        readers = re.search(r"readers (\d+)", words)
        rows.append(dict(topic=topic, regex=re.compile(pattern), reliability=rel,
                         durability="transient_local" if "transient local" in words
                         else "volatile", depth=int(m.group(1)) if m else None,
                         reader_depth=int(readers.group(1)) if readers else None))
    return rows


def test_the_table_is_read():
    rows = {r["topic"]: r for r in doc_rows()}
    # the parser itself, against three rows as they are written
    assert rows["/mocap/<body>/pose"]["reliability"] == "best_effort"
    assert rows["/mocap/<body>/pose"]["depth"] == 1
    assert rows["/etcc/goal"]["durability"] == "transient_local"
    pair = rows["/etcc/pair/<a>__<b>/estimate"]
    assert pair["regex"].fullmatch("/etcc/pair/tb3_1__tb3_2/estimate")
    assert (pair["depth"], pair["reader_depth"]) == (100, 1000)
    assert len(rows) >= 12


@pytest.fixture
def graph(tmp_path):
    """The nodes of a simulated run and of a mocap run, built (not spun) in one process, each in
    a context of its own (the default context is left to other tests)."""
    import rclpy
    from rclpy.parameter import Parameter

    from etcc_agent.agent_node import AgentNode
    from etcc_agent.cmd_watchdog import CmdWatchdog
    from etcc_mocap_bridge.bridge_node import BridgeNode
    from etcc_mocap_bridge.goal_node import GoalNode
    from etcc_mocap_bridge.wrench_node import WrenchNode
    from etcc_sim.sim_node import SimNode

    robots = str(ROOT / "config" / "robots" / "lab_example.yaml")
    made, contexts = [], []

    def ctx_for(args=None):
        c = rclpy.Context()
        rclpy.init(context=c, args=args)
        contexts.append(c)
        return c

    def over(**kw):
        return [Parameter(k, value=v) for k, v in kw.items()]

    try:
        made.append(SimNode(context=ctx_for(), parameter_overrides=over(
            task="rotation", n_agents=3, mode="realtime", wait_for_recorder=True)))
        for r in ("tb3_1", "tb3_2"):
            a = AgentNode(context=ctx_for(), parameter_overrides=over(
                robot=r, task="rotation", n_agents=3, use_sim_time=True, auth="off"))
            peer = "tb3_2" if r == "tb3_1" else "tb3_1"
            if peer not in a.pose_subs:        # what discovery does once the peer's pose shows
                a._subscribe_pose(peer)
            made.append(a)
        made.append(CmdWatchdog(context=ctx_for(), parameter_overrides=over(robot="tb3_1")))
        made.append(BridgeNode(context=ctx_for(), parameter_overrides=over(
            robots=robots, server_address="127.0.0.1", local_address="127.0.0.1")))
        made.append(WrenchNode(context=ctx_for(), parameter_overrides=over(robots=robots)))
        made.append(GoalNode(context=ctx_for(), parameter_overrides=over(task="rotation")))
        yield made
    finally:
        for n in made:
            client = getattr(n, "client", None)
            if client is not None and hasattr(client, "close"):
                client.close()
            n.destroy_node()
        for c in contexts:
            rclpy.try_shutdown(context=c)


def _endpoints(nodes):
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, ReliabilityPolicy

    rel = {ReliabilityPolicy.RELIABLE: "reliable", ReliabilityPolicy.BEST_EFFORT: "best_effort"}
    dur = {DurabilityPolicy.VOLATILE: "volatile",
           DurabilityPolicy.TRANSIENT_LOCAL: "transient_local"}
    for n in nodes:
        # rclpy's own /clock reader under use_sim_time (best effort, keep last 1; not ours)
        time_sub = getattr(getattr(n, "_time_source", None), "_clock_sub", None)
        for kind, eps in (("publisher", n.publishers), ("subscription", n.subscriptions)):
            for e in eps:
                if e is time_sub:
                    continue
                q = e.qos_profile
                assert q.history == HistoryPolicy.KEEP_LAST, (n.get_name(), e.topic_name)
                yield (n.get_name(), kind, e.topic_name, rel.get(q.reliability, q.reliability),
                       dur.get(q.durability, q.durability), q.depth)


def test_every_endpoint_has_the_qos_of_its_row(graph):
    rows = doc_rows()
    used, wrong, undocumented = set(), [], []
    for node, kind, topic, rel, dur, depth in _endpoints(graph):
        if topic in ROS_INTERNAL:
            continue
        row = next((r for r in rows if r["regex"].fullmatch(topic)), None)
        if row is None:
            undocumented.append((node, kind, topic))
            continue
        used.add(row["topic"])
        want_depth = row["depth"]
        if kind == "subscription" and row["reader_depth"] is not None:
            want_depth = row["reader_depth"]
        got, want = (rel, dur, depth), (row["reliability"], row["durability"], want_depth)
        if want_depth is None:          # the row names no depth (latched topics): any
            got, want = got[:2], want[:2]
        if got != want:
            wrong.append(f"{node} {kind} {topic}: {got}, {DOC.name} says {want}")
    assert not undocumented, f"endpoints without a row in {DOC.name}: {undocumented}"
    assert not wrong, "\n".join(wrong)
    unused = {r["topic"] for r in rows} - used
    assert not unused, f"rows no node uses: {unused}"
