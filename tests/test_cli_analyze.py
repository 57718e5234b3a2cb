"""`etcc analyze` (issue 14): a truncated bag is flagged and its success undetermined; a --task that
does not match the bag is refused (a name) or said (a task file); every printed figure has its unit
(E in degrees for a yaw error, metres for a position error). Synthetic bags (tests/synthbag.py)."""
import json

import pytest

import synthbag as sb
from etcc_tools import analyze
from etcc_tools.bag import BagWriter, open_bag
from test_cli import one_line_error

STEPS = sb.ROTATION_EXPECTED["steps"]     # 10 control steps in the synthetic rotation bag


@pytest.fixture(scope="module")
def rotation_bag(tmp_path_factory):
    return sb.write_rotation(tmp_path_factory.mktemp("rot") / "bag")


def cut_bag(src, dst, t_cut_ns):
    """The bag's messages up to t_cut_ns (what a recorder killed then repaired leaves)."""
    with open_bag(src) as b, BagWriter(dst, custom_data=b.custom_data) as w:
        for topic, typ, t, raw in b.messages(deserialize=False):
            if t <= t_cut_ns:
                w.add_topic(topic, typ)
                w.write(topic, t, raw)
    return dst


def main(capsys, *argv):
    rc = analyze.main([str(a) for a in argv])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_truncated_bag_is_flagged_and_success_undetermined(rotation_bag, tmp_path, capsys):
    # the synthetic run's step k is at 10.05 + 0.1 k s: keep steps 0..5 and the poses up to 10.52 s
    bag = cut_bag(rotation_bag, tmp_path / "cut", 10 * sb.S + 600_000_000)
    rc, out, err = main(capsys, bag, "--out", tmp_path / "a", "--steps", STEPS, "--dT", "0.1",
                        "--dt", "0.02")
    assert rc == 0, err
    assert "success = yes" not in out
    assert f"success = undetermined: truncated at step 5 of {STEPS}" in out
    m = json.loads((tmp_path / "a" / "metrics.json").read_text())
    assert m["success"] is None and m["truncated"] == {"steps": 5, "of": STEPS}
    assert any(w.startswith(f"truncated at step 5 of {STEPS}") for w in m["warnings"])
    assert ("| success | undetermined: truncated at step 5 of 10"
            in (tmp_path / "a" / "metrics.md").read_text())


def test_a_whole_episode_is_not_truncated(rotation_bag, tmp_path, capsys):
    rc, out, err = main(capsys, rotation_bag, "--out", tmp_path / "a", "--steps", STEPS,
                        "--no-figures")
    assert rc == 0 and "success = yes" in out and "truncated" not in out


def test_the_task_file_gives_the_episode_length(rotation_bag, tmp_path, capsys):
    """Without --steps, rotation.yaml's 200 steps: the 10-step bag is a truncated episode."""
    rc, out, _ = main(capsys, rotation_bag, "--out", tmp_path / "a", "--no-figures")
    assert rc == 0 and "truncated at step 10 of 200" in out and "10 of 200 control steps" in out


def test_a_task_name_that_does_not_match_the_bag_is_refused(rotation_bag, tmp_path, capsys):
    rc, _, err = main(capsys, rotation_bag, "--task", "transport", "--out", tmp_path / "a")
    one_line_error(rc, err, "--task transport does not match the bag", "'rotation'", code=1)
    assert not (tmp_path / "a").exists()


def test_a_task_file_that_does_not_match_the_bag_is_said(rotation_bag, tmp_path, capsys):
    from etcc_agent.core.task import task_path
    rc, out, err = main(capsys, rotation_bag, "--task", task_path("transport"), "--out",
                        tmp_path / "a", "--no-figures", "--steps", STEPS)
    assert rc == 0, err
    assert "warning: --task" in out and "does not match the bag" in out


def test_a_task_against_the_data_of_an_unnamed_bag_is_said(tmp_path, capsys):
    bag = sb.write_rotation(tmp_path / "bag", custom={})
    rc, out, err = main(capsys, bag, "--task", "transport", "--out", tmp_path / "a",
                        "--no-figures", "--steps", STEPS, "--dT", "0.1", "--dt", "0.02")
    assert rc == 0, err
    assert "the bag names no task and its data look like rotation" in out


def test_printed_figures_have_units(rotation_bag, tmp_path, capsys):
    rc, out, _ = main(capsys, rotation_bag, "--out", tmp_path / "r", "--no-figures", "--steps",
                      STEPS)
    assert rc == 0 and "E = 1.146 deg (yaw error)" in out and "dT = 0.1 s" in out
    md = (tmp_path / "r" / "metrics.md").read_text()
    assert "| E | 1.146 deg |" in md and "yaw = 1.146 deg" in md
    bag = sb.write_transport(tmp_path / "t")
    rc, out, _ = main(capsys, bag, "--out", tmp_path / "ta", "--no-figures", "--steps", 6,
                      "--dT", "0.1", "--dt", "0.05")
    assert rc == 0 and "E = 0.05 m (position error)" in out


def test_bad_steps_is_one_line(rotation_bag, capsys):
    from etcc_tools import cli
    rc = cli.main(["analyze", str(rotation_bag), "--steps", "0"])
    one_line_error(rc, capsys.readouterr().err, "--steps", "positive", code=2)


def test_the_trajectory_figure_labels_start_end_goal_at_readable_size(rotation_bag, tmp_path,
                                                                      capsys):
    import struct
    rc, _, _ = main(capsys, rotation_bag, "--out", tmp_path / "f", "--steps", STEPS)
    assert rc == 0
    width, height = struct.unpack(">II", (tmp_path / "f" / "trajectories.png").read_bytes()[16:24])
    assert width >= 1100 and height >= 900
    import matplotlib.pyplot as plt
    captured = {}
    orig = plt.Figure.savefig

    def keep(self, p, *a, **k):
        captured[Path(p).name] = [t.get_text() for ax in self.axes if ax.get_legend()
                                  for t in ax.get_legend().get_texts()]
        return orig(self, p, *a, **k)
    import unittest.mock as um
    from pathlib import Path
    with um.patch.object(plt.Figure, "savefig", keep):
        main(capsys, rotation_bag, "--out", tmp_path / "g", "--steps", STEPS)
    labels = captured["trajectories.png"]
    assert {"goal", "payload at start", "payload at end", "goal pose"} <= set(labels)
    assert any(t.startswith("start") for t in labels) and any(t.startswith("end") for t in labels)


def test_a_bag_missing_only_its_last_step_or_two_is_not_truncated(rotation_bag, tmp_path, capsys):
    """END_SLACK = 2: the synthetic 10-step bag read as an 11- or 12-step episode (its last one
    or two steps lost at shutdown) keeps its success, with a warning; as 13 steps it is
    truncated."""
    for steps, trunc in ((STEPS + 1, False), (STEPS + 2, False), (STEPS + 3, True)):
        rc, out, err = main(capsys, rotation_bag, "--out", tmp_path / f"s{steps}", "--steps",
                            steps, "--no-figures")
        assert rc == 0, err
        m = json.loads((tmp_path / f"s{steps}" / "metrics.json").read_text())
        if trunc:
            assert m["success"] is None and m["truncated"] == {"steps": STEPS, "of": steps}
        else:
            assert m["success"] is True and m["truncated"] is None
            assert any(f"holds {STEPS} of {steps} steps" in w for w in m["warnings"])
