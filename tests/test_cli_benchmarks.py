"""`etcc reliability` and `etcc estimator-eval` follow the common rules (issue 14): the committed
benchmarks/*.md/.json are not replaced without --force (checked before any measurement), a run with
non-default sizes writes elsewhere, a wrong option is one line and exit 2, and a progress line after
each item gives an ETA from the work done so far.

The experiments themselves (real processes, network namespaces, thousands of episodes) are stubbed
with monkeypatch: a stub that fails the test shows a refusal comes before any work; a stub that
returns a fixed row lets the report be written in seconds.
"""
import json
from pathlib import Path

import pytest

from test_cli import ROOT, one_line_error, run

pytest.importorskip("pymunk")

from etcc_mocap_bridge import estimator_eval as ee  # noqa: E402
from etcc_tools import multihost, netns, reliability as rel, safety  # noqa: E402


# ---- reliability ------------------------------------------------------------------------------
@pytest.fixture
def no_measurement(monkeypatch):
    """Every measurement of `etcc reliability` fails the test if it is started."""
    for name in ("measure_stale_pose", "measure_estop", "measure_crash"):
        monkeypatch.setattr(safety, name, lambda *a, **k: pytest.fail("a safety measurement ran"))
    monkeypatch.setattr(multihost, "run_trial", lambda *a, **k: pytest.fail("a loss trial ran"))
    monkeypatch.setattr(netns, "available", lambda: (True, ""))
    monkeypatch.setattr(netns, "cleanup_stale", lambda: None)


@pytest.fixture
def fake_measurements(monkeypatch):
    """Measurements that return at once (a loss trial: a fixed row); records what ran."""
    ran = []

    def safety_fn(name):
        def fn(out_dir, **kw):
            ran.append(name)
            return {"error": f"stub {name}"}   # a failed measurement is reported, not hidden
        return fn
    monkeypatch.setattr(safety, "measure_stale_pose", safety_fn("stale_pose"))
    monkeypatch.setattr(safety, "measure_estop", safety_fn("estop"))
    monkeypatch.setattr(safety, "measure_crash",
                        lambda d, watchdog: safety_fn(f"crash watchdog={watchdog}")(d))

    def trial(out_dir, loss, delay, seed=0, n_agents=5, dds="lossy", **kw):
        ran.append(("trial", loss, dds, seed))
        return {"ok": True, "success": True, "E_deg": 1.0, "C": 10, "used_fraction": 1.0,
                "R_c": 0.5, "wall_s": 1.0, "switch": "hub"}
    monkeypatch.setattr(multihost, "run_trial", trial)
    monkeypatch.setattr(netns, "available", lambda: (True, ""))
    monkeypatch.setattr(netns, "cleanup_stale", lambda: None)
    return ran


def test_reliability_refuses_to_replace_the_committed_benchmark(capsys, monkeypatch,
                                                                no_measurement):
    monkeypatch.setenv("ETCC_ROOT", str(ROOT))
    before = [(ROOT / "benchmarks" / f).read_bytes()
              for f in ("reliability.md", "reliability.json")]
    rc, _, err = run(capsys, "reliability")
    one_line_error(rc, err, "etcc reliability: error:", "reliability.md", "--force", code=2)
    assert [(ROOT / "benchmarks" / f).read_bytes()
            for f in ("reliability.md", "reliability.json")] == before


def test_reliability_with_non_default_sizes_writes_into_its_work_folder(
        capsys, monkeypatch, tmp_path, fake_measurements):
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "reliability.md").write_text("the committed report\n")
    rc, out, err = run(capsys, "reliability", "--trials", "1", "--default-dds-trials", "0",
                       "--losses", "0,0.2", "--skip-safety")
    assert rc == 0, err
    assert (tmp_path / "benchmarks" / "reliability.md").read_text() == "the committed report\n"
    assert not (tmp_path / "benchmarks" / "reliability.json").exists()
    reports = list((tmp_path / "out" / "reliability").glob("*/reliability.md"))
    assert len(reports) == 1, out
    doc = json.loads((reports[0].parent / "reliability.json").read_text())
    assert [s["loss"] for s in doc["loss_table"]["settings"]] == [0.0, 0.2]
    assert fake_measurements == [("trial", 0.0, "lossy", 0), ("trial", 0.2, "lossy", 0)]


def test_reliability_force_replaces_the_report_and_keeps_the_stops_section(
        capsys, monkeypatch, tmp_path, fake_measurements):
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "reliability.md").write_text(
        f"old figures\n\n{rel.STOPS_MARK}\n\nfrom the safety tests\n")
    rc, out, err = run(capsys, "reliability", "--force")
    assert rc == 0, err
    md = (tmp_path / "benchmarks" / "reliability.md").read_text()
    assert "old figures" not in md and md.startswith("# Reliability report")
    assert md.endswith(f"{rel.STOPS_MARK}\n\nfrom the safety tests\n")
    assert "**crash_watchdog: measurement failed:** stub crash watchdog=True" in md
    assert len(fake_measurements) == 4 + 3 * 4 + 1 * 4      # the default sizes ran


@pytest.mark.parametrize("args, words", [
    (("--trials", "0"), ["--trials 0", "at least 1"]),
    (("--default-dds-trials", "-1"), ["--default-dds-trials -1"]),
    (("--losses", "0,x"), ["--losses 0,x", "'x' is not a number"]),
    (("--losses", "0.1,1.5"), ["--losses 0.1,1.5", "1.5", "[0, 1)"]),
    (("--delay", "-0.1"), ["--delay -0.1"]),
    (("--n-agents", "2"), ["--n-agents 2", "3..8"]),
    (("--skip-safety", "--skip-loss"), ["nothing to measure"]),
])
def test_reliability_bad_options_are_one_line(capsys, monkeypatch, tmp_path, no_measurement, args,
                                              words):
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    rc, _, err = run(capsys, "reliability", *args)
    one_line_error(rc, err, "etcc reliability: error:", *words, code=2)
    assert not (tmp_path / "out").exists()


def test_reliability_prints_a_progress_line_with_an_eta_after_each_item(
        capsys, monkeypatch, tmp_path, fake_measurements):
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    rc, out, err = run(capsys, "reliability", "--trials", "2", "--default-dds-trials", "0",
                       "--losses", "0.1")
    assert rc == 0, err
    lines = [ln for ln in out.splitlines() if ln.startswith("etcc reliability: [")]
    assert [ln.split("]")[0] for ln in lines] == [f"etcc reliability: [{k}/6" for k in range(1, 7)]
    assert all("ETA" in ln for ln in lines[:-1]) and lines[-1].endswith("done"), lines


def test_work_progress_eta_is_elapsed_over_work_done_times_work_left():
    """By hand: works 25, 25, 90, 90 (total 230). The first item ends after 10 s: 10/25 x 205 =
    82 s left; the second at 30 s: 30/50 x 180 = 108 s (the machine turned out slower)."""
    now = [100.0]
    p = rel.WorkProgress("x", [25, 25, 90, 90], clock=lambda: now[0], out=open("/dev/null", "w"))
    assert p.eta_s() is None
    now[0] = 110.0
    line = p.finished("a")
    assert p.eta_s() == pytest.approx(82.0) and "[1/4] a: 10 s" in line and "ETA 82 s" in line
    assert "11 % of the work" in line
    now[0] = 130.0
    line = p.finished("b")
    assert p.eta_s() == pytest.approx(108.0) and "ETA 1.8 min" in line
    now[0], _ = 200.0, p.finished("c")
    now[0] = 260.0
    assert p.finished("d").endswith("100 % of the work, done")


# ---- estimator-eval ---------------------------------------------------------------------------
def _fake_episode(task, n, seed, **kw):
    import numpy as np
    w = np.ones((3, n, 3))     # [periods, N, (fx, fy, tau)]: pushing, with torque
    w[0, :, 2] = 0.0
    return {"true": w, "est": w + 0.1, "E": 0.1, "success": True, "C": 4}


def test_estimator_eval_refuses_to_replace_the_committed_benchmark(capsys, monkeypatch):
    monkeypatch.setattr(ee, "run_episode", lambda *a, **k: pytest.fail("an episode ran"))
    monkeypatch.setenv("ETCC_ROOT", str(ROOT))
    files = [ROOT / "benchmarks" / f for f in ("wrench_estimator.md", "wrench_estimator.json")]
    before = [f.read_bytes() for f in files]
    rc, _, err = run(capsys, "estimator-eval")
    one_line_error(rc, err, "etcc estimator-eval: error:", "wrench_estimator", "--force", code=2)
    assert [f.read_bytes() for f in files] == before


def test_estimator_eval_with_non_default_sizes_writes_to_out(capsys, monkeypatch, tmp_path):
    monkeypatch.setattr(ee, "run_episode", _fake_episode)
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "wrench_estimator.md").write_text("the committed report\n")
    (tmp_path / "policies").mkdir()
    rc, out, err = run(capsys, "estimator-eval", "--episodes", "2")
    assert rc == 0, err
    assert (tmp_path / "benchmarks" / "wrench_estimator.md").read_text() == "the committed report\n"
    assert not (tmp_path / "benchmarks" / "wrench_estimator.json").exists()
    reports = list((tmp_path / "out" / "estimator-eval").glob("*/wrench_estimator.md"))
    assert len(reports) == 1, out
    assert "seeds 0..1" in reports[0].read_text()


def test_estimator_eval_force_replaces_an_existing_report(capsys, monkeypatch, tmp_path):
    monkeypatch.setattr(ee, "run_episode", _fake_episode)
    prefix = tmp_path / "rep" / "wrench_estimator"
    prefix.parent.mkdir()
    prefix.with_suffix(".json").write_text("{}\n")
    rc, _, err = run(capsys, "estimator-eval", "--episodes", "1", "--policies", tmp_path,
                     "--out", prefix)
    one_line_error(rc, err, "wrench_estimator.json", "--force", code=2)
    assert prefix.with_suffix(".json").read_text() == "{}\n"
    rc, _, err = run(capsys, "estimator-eval", "--episodes", "1", "--policies", tmp_path,
                     "--out", prefix, "--force")
    assert rc == 0, err
    assert json.loads(prefix.with_suffix(".json").read_text())["errors"]


@pytest.mark.parametrize("args, words", [
    (("--episodes", "0"), ["--episodes 0", "at least 1"]),
    (("--policy-episodes", "0"), ["--policy-episodes 0"]),
    (("--rotation-policy-episodes", "-3"), ["--rotation-policy-episodes -3"]),
    (("--policies", "/no/such/dir"), ["--policies /no/such/dir", "no such directory"]),
])
def test_estimator_eval_bad_options_are_one_line(capsys, monkeypatch, tmp_path, args, words):
    monkeypatch.setattr(ee, "run_episode", lambda *a, **k: pytest.fail("an episode ran"))
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    rc, _, err = run(capsys, "estimator-eval", *args)
    one_line_error(rc, err, "etcc estimator-eval: error:", *words, code=2)


def test_estimator_eval_prints_a_progress_line_with_an_eta_after_each_block(capsys, monkeypatch,
                                                                            tmp_path):
    """2 tasks x (3 noise levels + randomised payload) = 8 blocks here (no policy)."""
    monkeypatch.setattr(ee, "run_episode", _fake_episode)
    monkeypatch.setenv("ETCC_ROOT", str(tmp_path))
    rc, out, err = run(capsys, "estimator-eval", "--episodes", "1", "--policies", tmp_path)
    assert rc == 0, err
    lines = [ln for ln in out.splitlines() if ln.startswith("etcc estimator-eval: [")]
    assert [ln.split("]")[0] for ln in lines] == [f"etcc estimator-eval: [{k}/8"
                                                   for k in range(1, 9)]
    assert all("ETA" in ln for ln in lines[:-1]) and lines[-1].endswith("done"), lines


def test_report_paths_keep_every_dot_of_a_stem_but_a_known_file_type():
    from etcc_sim.reports import report_paths
    assert report_paths("runs/floor_0.085") == (Path("runs/floor_0.085.json"),
                                                Path("runs/floor_0.085.md"))
    assert report_paths("runs/floor_0.085") != report_paths("runs/floor_0.07")
    assert report_paths(Path("b/x.md")) == report_paths("b/x.json") == report_paths("b/x")


def test_teacher_eval_two_dotted_stems_write_two_reports(tmp_path):
    """--out floor_0.085 and --out floor_0.07 once both wrote floor_0.json / .md (the second
    overwrote the first)."""
    from etcc_sim import teacher_eval
    for stem in ("floor_0.085", "floor_0.07"):
        assert teacher_eval.main(["--schemes", "nocom", "--steps", "2", "--seeds", "0:1",
                                  "--out", str(tmp_path / stem)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "floor_0.07.json", "floor_0.07.md", "floor_0.085.json", "floor_0.085.md"]


# ---- dagger_fit ---------------------------------------------------------------------------------
def test_dagger_fit_merge_writes_one_report_of_variants_run_apart(tmp_path):
    """`benchmarks/dagger_fit.py --merge A.json B.json --out X` (variants run as two processes)
    writes X.json with both rows and X.md with a row each and the one command that runs both."""
    import subprocess
    import sys
    row = {"variant": "trig20k", "teacher_set": ["brake_acc=0.5"], "layout": "ego_trig",
           "fit_steps": 20000, "schedule": "cos", "loss": "mse", "teacher_success": 0.98,
           "val_episodes": 300, "mse_u_v": 0.01, "mse_u_w": 0.02, "mse_alpha": 0.03,
           "val_success": 0.8, "val_error_m": 0.1, "fit_s": 1}
    (tmp_path / "a.json").write_text(json.dumps([row]))
    (tmp_path / "b.json").write_text(json.dumps([{**row, "variant": "trig20k_l1", "loss": "l1",
                                                  "val_success": 0.887}]))
    out = tmp_path / "m"
    p = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "dagger_fit.py"), "--merge",
                        str(tmp_path / "a.json"), str(tmp_path / "b.json"), "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert [r["variant"] for r in json.loads(out.with_suffix(".json").read_text())] == [
        "trig20k", "trig20k_l1"]
    md = out.with_suffix(".md").read_text()
    assert "--variants trig20k trig20k_l1 --val-episodes 300 --teacher-set brake_acc=0.5" in md
    assert "| trig20k | ego_trig | 20000 | cos | mse |" in md
    assert "| l1 |" in md and "88.7 %" in md
