"""`etcc analyze` recomputes E, C, P, success and R_c from a bag alone, and refuses bad bags
with one clear line (exit status 1, no traceback). The bags are synthetic (tests/synthbag.py),
built so that every number is known by hand; no ROS process is needed."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import synthbag as sb
from etcc_tools import analyze
from etcc_tools.bag import BagWriter

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def rotation_bag(tmp_path_factory):
    return sb.write_rotation(tmp_path_factory.mktemp("rot") / "bag")


@pytest.fixture(scope="module")
def rotation_result(rotation_bag, tmp_path_factory):
    out = tmp_path_factory.mktemp("rot_out")
    rc = analyze.main([str(rotation_bag), "--out", str(out), "--dT", "0.1", "--dt", "0.02",
                       "--tol-deg", "10", "--steps", str(sb.ROTATION_EXPECTED["steps"])])
    assert rc == 0
    return out, json.loads((out / "metrics.json").read_text())


def test_rotation_metrics_match_the_hand_computed_answers(rotation_result):
    _, m = rotation_result
    x = sb.ROTATION_EXPECTED
    assert m["task"] == "rotation" and m["task_source"] == "bag custom_data etcc.task"
    assert m["criterion"] == "yaw" and m["scheme"] == "ours"
    assert m["robots"] == sb.ROBOTS3 and m["steps"] == x["steps"]
    assert m["E"] == pytest.approx(x["E"], abs=1e-9)
    assert m["P"] == pytest.approx(x["P"], abs=1e-9)
    assert m["success"] is x["success"]
    assert m["R_c"] == pytest.approx(x["R_c"], abs=1e-12)
    c = m["C"]
    assert c["messages"] == x["C_messages"]
    assert c["paper"] == pytest.approx(x["C_paper"])
    assert c["expected"] == x["C_messages"] and c["rounds_per_step"] == 5
    assert c["agree"] is True and c["agree_expected"] is True
    assert c["telemetry_messages_sent"] == x["C_messages"]


def test_rotation_per_agent_communication_and_estimation(rotation_result):
    _, m = rotation_result
    a = m["per_agent"]
    # directed live links per agent: tb3_1 1 link x 5 steps, tb3_2 2x3 + 1x2, tb3_3 1x3
    assert [a[r]["live_links"] for r in sb.ROBOTS3] == [5, 8, 3]
    assert [a[r]["steps_communicating"] for r in sb.ROBOTS3] == [5, 5, 3]
    assert [a[r]["estimates_sent_bag"] for r in sb.ROBOTS3] == [25, 40, 15]
    # tb3_1 reports c = resultant / N exactly: its N c equals the summed contact wrenches
    assert a["tb3_1"]["estimate_rmse"] == pytest.approx([0, 0, 0], abs=1e-12)
    # tb3_3 reports its own force: N c_3 - sum_j f_j = 3 f_3 - 6 f_avg (hand: Fx = 3 (1 + 0.1k))
    import numpy as np
    k = np.arange(10)
    assert a["tb3_3"]["estimate_rmse"][0] == pytest.approx(
        float(np.sqrt(np.mean((3 * (1 + 0.1 * k)) ** 2))))
    assert a["tb3_3"]["no_consensus_rmse"] == a["tb3_3"]["estimate_rmse"]
    assert m["warnings"] == []


def test_rotation_writes_markdown_and_every_figure(rotation_result):
    out, m = rotation_result
    md = (out / "metrics.md").read_text()
    assert ("| E | 1.146 deg" in md and "| success | yes" in md and "| R_c | 0.7333" in md
            and "| agree | yes" in md)
    names = ["trajectories.png", "communication.png", "error.png"] + \
            [f"estimates_{r}.png" for r in sb.ROBOTS3]
    for n in names:
        data = (out / n).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000, n


def test_transport_metrics_and_etc_communication(tmp_path):
    bag = sb.write_transport(tmp_path / "bag")
    m, _ = analyze.analyze(analyze.load_run(bag), dT=0.1, dt=0.05, steps=6)
    x = sb.TRANSPORT_EXPECTED
    # no --task and no custom data: the controller's name says transport
    assert m["task"] == "transport" and m["task_source"].startswith("telemetry controller")
    assert m["criterion"] == "position"
    assert m["E"] == pytest.approx(x["E"], abs=1e-9)
    assert m["success"] is True and m["P"] is None
    assert m["P_position"] == pytest.approx(x["P_position"], abs=1e-9)
    assert m["R_c"] == pytest.approx(x["R_c"])
    c = m["C"]
    assert c["messages"] == x["C_messages"] and c["paper"] == pytest.approx(x["C_paper"])
    assert c["expected"] == x["C_expected"] and c["rounds_per_step"] == 1
    # etc sends one round where Eq. (com) counts dT/dt: they differ, and the note says why
    assert c["agree"] is False and c["agree_expected"] is True and "etc" in c["note"]
    assert any("contact_wrench" in w for w in m["warnings"])
    assert m["unapplied_steps"] == 0 and m["C"]["after_last_step"] == 0


def test_steps_after_the_last_frame_are_not_control_steps(tmp_path):
    """The agents answer the simulator's final frame with one more step that is never applied:
    it has no later payload pose and does not count (its estimates are reported apart)."""
    bag = sb.write_transport(tmp_path / "bag", extra_steps=3)
    m, _ = analyze.analyze(analyze.load_run(bag), dT=0.1, dt=0.05, steps=7)
    # steps 0..6 applied (the pose at 0.72 s follows step 6 at 0.65 s); steps 7, 8 not
    assert (m["steps"], m["last_step"], m["unapplied_steps"]) == (7, 6, 2)
    assert m["C"]["messages"] == 6 + 2 and m["C"]["after_last_step"] == 4
    assert m["E"] == pytest.approx(sb.TRANSPORT_EXPECTED["E"]) and m["warnings"] == [
        w for w in m["warnings"] if "contact_wrench" in w]


def test_task_and_periods_come_from_the_telemetry(tmp_path):
    if "task" not in sb.Factory().d.new(sb.TELEMETRY).__dataclass_fields__:
        pytest.skip("this AgentTelemetry definition has no task/control_period fields")
    bag = sb.write_transport(tmp_path / "bag", controller="scripted", task="transport",
                             dT=0.1, dt=0.05)
    m, _ = analyze.analyze(analyze.load_run(bag))
    assert (m["task"], m["task_source"]) == ("transport", "telemetry task")
    assert ((m["dT"], m["dT_source"], m["dt"], m["dt_source"])
            == (0.1, "telemetry", 0.05, "telemetry"))
    assert m["C"]["paper"] == pytest.approx(sb.TRANSPORT_EXPECTED["C_paper"])


def test_lost_estimates_are_reported_as_disagreement(tmp_path):
    src = sb.write_rotation(tmp_path / "full")
    # drop one pair topic's estimates by rewriting the bag without it
    from etcc_tools.bag import open_bag
    dst = tmp_path / "lossy"
    with open_bag(src) as b, BagWriter(dst, custom_data={"etcc.task": "rotation"}) as w:
        for topic, typ, t, raw in b.messages(deserialize=False):
            if topic == sb.pair("tb3_2", "tb3_3"):
                continue
            w.add_topic(topic, typ)
            w.write(topic, t, raw)
    m, _ = analyze.analyze(analyze.load_run(dst), dT=0.1, dt=0.02)
    assert m["C"]["messages"] == 80 - 30 and m["C"]["agree"] is False
    assert "lost" in m["C"]["note"]
    assert m["R_c"] == pytest.approx(sb.ROTATION_EXPECTED["R_c"])  # telemetry still says linked


def test_copies_in_the_bag_are_counted_as_forged_not_in_c(tmp_path):
    """docs/security.md: estimates in the bag that the named sender's telemetry does not account
    for (here a second copy of every message on one pair topic, as a replay would leave) are
    `C.forged_in_bag`, not C, and not loss."""
    src = sb.write_rotation(tmp_path / "full")
    from etcc_tools.bag import open_bag
    dst = tmp_path / "copies"
    copies = 0
    with open_bag(src) as b, BagWriter(dst, custom_data={"etcc.task": "rotation"}) as w:
        for topic, typ, t, raw in b.messages(deserialize=False):
            w.add_topic(topic, typ)
            w.write(topic, t, raw)
            if topic == sb.pair("tb3_2", "tb3_3"):
                w.write(topic, t + 1, raw)
                copies += 1
    assert copies == 30                          # the pair's share of the 80 (see the test above)
    m, _ = analyze.analyze(analyze.load_run(dst), dT=0.1, dt=0.02)
    assert m["C"]["messages"] == 80 and m["C"]["agree"] is True
    assert m["C"]["forged_in_bag"] == copies and m["C"]["lost"] == 0


def test_header_stamps_align_the_series_when_receive_times_lag(rotation_bag, tmp_path):
    """Under sim time the recorder stamps a frame with the previous /clock (the simulator sends
    /clock after the frame): receive times lag one step. The header stamps are exact."""
    from etcc_tools.bag import open_bag
    lagged = tmp_path / "lagged"
    with open_bag(rotation_bag) as b, BagWriter(lagged, custom_data=b.custom_data) as w:
        for topic, typ, t, raw in b.messages(deserialize=False):
            w.add_topic(topic, typ)
            w.write(topic, t - 100_000_000 if topic == "/mocap/payload/pose" else t, raw)
    run = analyze.load_run(lagged)
    assert analyze.choose_time_base(run) == "header"
    m, _ = analyze.analyze(run, dT=0.1, dt=0.02, tol_deg=10, steps=10)
    assert m["time_base"] == "header"
    assert m["E"] == pytest.approx(sb.ROTATION_EXPECTED["E"]) and m["P"] == pytest.approx(0.6)
    # on the receive times the state one step later is taken (pose 11: yaw 0.5, outside 10 deg)
    m2, _ = analyze.analyze(run, dT=0.1, dt=0.02, tol_deg=10, time_base="receive", steps=10)
    assert m2["E"] == pytest.approx(0.5) and m2["P"] is None and m2["success"] is False
    assert m2["C"] == m["C"] and m2["R_c"] == m["R_c"]   # matched by step, not by time


def test_task_inferred_from_the_data_when_nothing_names_it(tmp_path):
    bag = sb.write_rotation(tmp_path / "bag", custom={})
    run = analyze.load_run(bag)
    for tel in run.telemetry.values():
        for x in tel:
            x.controller = "scripted"
    m, _ = analyze.analyze(run, dT=0.1, dt=0.02)
    assert m["task"] == "rotation" and m["task_source"].startswith("inferred")
    assert any("give --task" in w for w in m["warnings"])


def test_a_second_episode_in_the_bag_is_analysed_alone(tmp_path):
    """Steps restarting from 0 mark a new episode; the metrics use the last one only."""
    bag = tmp_path / "two"
    w = sb.SynthWriter(bag, {"etcc.task": "transport"})
    f = w.f
    for ep, t0 in enumerate((sb.S, 5 * sb.S)):
        w.put("/etcc/goal", sb.POSE, t0, f.pose(t0, 3.0, 2.5, 0.0))
        for k in range(4):
            tk = t0 + k * sb.S // 10 + 50_000_000
            w.put("/mocap/payload/pose", sb.POSE, tk + 70_000_000,
                  f.pose(tk + 70_000_000, 2.0 + ep + 0.1 * k, 2.5, 0.0))
            for r, o in (("tb3_1", "tb3_2"), ("tb3_2", "tb3_1")):
                w.put(f"/{r}/etcc/telemetry", sb.TELEMETRY, tk,
                      f.telemetry(tk, r, k, "full", [o], [True], [0, 0, 0], [0, 0, 0], 2))
    w.close()
    m, _ = analyze.analyze(analyze.load_run(bag), dT=0.1, dt=0.05)
    assert m["steps"] == 4
    assert m["E"] == pytest.approx(abs(3.3 - 3.0), abs=1e-9)   # episode 2 ends at x = 3.3
    assert any("2 episodes" in w for w in m["warnings"])


def test_a_new_goal_starts_a_new_episode(tmp_path):
    """The simulator keeps counting steps across episodes and publishes a new goal for each."""
    bag = tmp_path / "goals"
    w = sb.SynthWriter(bag, {"etcc.task": "transport"})
    f = w.f
    for ep, (t0, goal_x) in enumerate(((sb.S, 3.0), (5 * sb.S, 2.0))):
        w.put("/etcc/goal", sb.POSE, t0, f.pose(t0, goal_x, 2.5, 0.0))
        for k in range(4):
            step = 10 * ep + k
            tk = t0 + k * sb.S // 10 + 50_000_000
            w.put("/mocap/payload/pose", sb.POSE, tk + 70_000_000,
                  f.pose(tk + 70_000_000, 2.5, 2.5, 0.0))
            for r, o in (("tb3_1", "tb3_2"), ("tb3_2", "tb3_1")):
                w.put(f"/{r}/etcc/telemetry", sb.TELEMETRY, tk,
                      f.telemetry(tk, r, step, "full", [o], [k < 1], [0, 0, 0], [0, 0, 0], 2))
    w.close()
    m, _ = analyze.analyze(analyze.load_run(bag), dT=0.1, dt=0.05)
    assert (m["steps"], m["first_step"]) == (4, 10)
    assert m["E"] == pytest.approx(0.5)                        # against the second goal
    assert m["C"]["paper"] == pytest.approx(2 * 2)             # one step linked, 2 directions
    assert any("2 episodes" in w for w in m["warnings"])


# ---- bad bags -------------------------------------------------------------------------------
def _run_main(argv, capsys):
    rc = analyze.main([str(a) for a in argv])
    cap = capsys.readouterr()
    return rc, cap.err


def test_empty_bag_is_a_clear_error(tmp_path, capsys):
    with BagWriter(tmp_path / "empty"):
        pass
    rc, err = _run_main([tmp_path / "empty"], capsys)
    assert rc == 1 and "no messages" in err and err.count("\n") == 1


def test_missing_topics_are_named(tmp_path, capsys):
    w = sb.SynthWriter(tmp_path / "partial", {})
    w.put("/tb3_1/etcc/telemetry", sb.TELEMETRY, sb.S,
          w.f.telemetry(sb.S, "tb3_1", 0, "ours", [], [], [0, 0, 0], [0, 0, 0], 1))
    w.close()
    rc, err = _run_main([tmp_path / "partial"], capsys)
    assert rc == 1
    assert "missing /mocap/payload/pose, /etcc/goal" in err and "/tb3_1/etcc/telemetry" in err


def test_truncated_bag_is_a_clear_error(rotation_bag, tmp_path, capsys):
    bag = tmp_path / "cut"
    shutil.copytree(rotation_bag, bag)
    mcap = next(bag.glob("*.mcap"))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: len(data) * 2 // 3])
    rc, err = _run_main([bag], capsys)
    assert rc == 1 and "cannot read bag" in err and "etcc bag-repair" in err


def test_unclosed_bag_points_to_bag_repair(rotation_bag, tmp_path, capsys):
    bag = tmp_path / "killed"
    shutil.copytree(rotation_bag, bag)
    (bag / "metadata.yaml").unlink()
    rc, err = _run_main([bag], capsys)
    assert rc == 1 and "no metadata.yaml" in err and f"etcc bag-repair {bag}" in err


def test_not_a_bag(tmp_path, capsys):
    rc, err = _run_main([tmp_path], capsys)
    assert rc == 1 and "not a rosbag2 bag" in err
    rc, err = _run_main([tmp_path / "nope"], capsys)
    assert rc == 1 and "no such file" in err


def test_command_line_exits_1_without_traceback(tmp_path):
    """The real `etcc analyze` entry point (cli.py), as the demo calls it, on an empty bag."""
    with BagWriter(tmp_path / "empty"):
        pass
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "src" / p)
                                         for p in ("etcc_tools", "etcc_agent")]
                                        + [env.get("PYTHONPATH", "")])
    p = subprocess.run([sys.executable, "-m", "etcc_tools.cli", "analyze", str(tmp_path / "empty")],
                       capture_output=True, text=True, env=env, timeout=60)
    assert p.returncode == 1, p.stderr
    assert "Traceback" not in p.stderr and "etcc analyze: error:" in p.stderr
