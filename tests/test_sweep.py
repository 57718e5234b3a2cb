"""`etcc sweep` (etcc_training.sweep) at toy size: the concurrency limit holds (each run's
start and end time as the trainer itself wrote them), a re-run skips what finished and repeats
what failed, a failed run is reported and does not stop the others, SIGTERM reaches the trainers,
the Ray backend does the same on a local 2-CPU Ray instance (127.0.0.1), and one real `etcc
train` (preset smoke) goes through the sweep into sweep.json, seed_policies and median_seed;
`--export` copies the finished runs into a folder that `etcc evaluate --sweep` reads alone."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
import yaml

from etcc_training import sweep as sw

ROOT = Path(__file__).resolve().parents[1]

FAKE = textwrap.dedent('''
    import json, signal, sys, time, pathlib
    args = dict(zip(sys.argv[1::2], sys.argv[2::2]))
    rd = pathlib.Path(args["--run-dir"]); rd.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    stop = []
    signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
    with open(rd / "starts", "a") as f:
        f.write(f"{t0}\\n")
    dur = float(args.get("--sleep", "1"))
    with open(rd / "progress.csv", "w") as f:
        f.write("episode,wall_s,success\\n")
        ep = 0
        while time.time() - t0 < dur and not stop:
            time.sleep(0.05)
            f.write(f"{ep},{time.time() - t0:.2f},{int(args['--seed']) % 2}\\n"); f.flush(); ep += 1
    with open(rd / "fake-times.jsonl", "a") as f:
        f.write(json.dumps({"start": t0, "end": time.time(), "stopped": bool(stop)}) + "\\n")
    if stop:
        print("fake: got SIGTERM", file=sys.stderr); sys.exit(0)
    if (rd.parent / ("FAIL_" + rd.name)).exists():
        print("boom: simulated failure", file=sys.stderr); sys.exit(3)
    (rd / "DONE").write_text("ok\\n")
''')


def fake_sweep(tmp: Path, seeds, sleep: float = 1.0) -> Path:
    (tmp / "fake.py").write_text(FAKE)
    f = tmp / "toy.yaml"
    f.write_text(yaml.safe_dump({"sweep_dir": str(tmp / "sw"), "grids": [{
        "trainer": "command", "task": "toy", "scheme": "fake", "seeds": list(seeds),
        "threads": 1, "done_file": "DONE", "episodes": 100,
        "command": ["{python}", str(tmp / "fake.py"), "--run-dir", "{run_dir}",
                    "--seed", "{seed}", "--sleep", str(sleep)]}]}))
    (tmp / "sw").mkdir(exist_ok=True)
    return f


def attempts(sweep_dir: Path, since: float = 0.0) -> list[tuple[str, float, float]]:
    """(run, start, end) of every trainer attempt that started after ``since``, from the
    trainers' own files."""
    out = []
    for p in sorted(sweep_dir.glob("*/fake-times.jsonl")):
        for ln in p.read_text().splitlines():
            r = json.loads(ln)
            if r["start"] >= since:
                out.append((p.parent.name, r["start"], r["end"]))
    return out


def max_overlap(spans) -> int:
    ev = sorted([(s, 1) for _, s, _ in spans] + [(e, -1) for _, _, e in spans],
                key=lambda x: (x[0], x[1]))       # an end before a start at the same instant
    n = best = 0
    for _, d in ev:
        n += d
        best = max(best, n)
    return best


def starts(sweep_dir: Path) -> dict[str, int]:
    return {p.parent.name: len(p.read_text().split()) for p in sweep_dir.glob("*/starts")}


def index(sweep_dir: Path) -> dict:
    return {r["name"]: r for r in sw.read_index(sweep_dir)["runs"]}


# ---- the scheduler, local backend ------------------------------------------------------------
def test_local_limit_failure_report_and_resume(tmp_path, capsys):
    f = fake_sweep(tmp_path, range(5))
    sd = tmp_path / "sw"
    (sd / "FAIL_toy_fake_s3").touch()
    t_a = time.time()
    rc = sw.main([str(f), "--max-concurrent", "2", "--interval", "0.5"])
    out = capsys.readouterr()
    assert rc == 1, out.out + out.err                  # one run failed: non-zero
    spans = attempts(sd, t_a)
    assert len(spans) == 5                             # the failure stopped no other run
    assert max_overlap(spans) <= 2, f"more than --max-concurrent 2 runs at once: {spans}"
    assert max_overlap(spans) == 2                     # and it did run two at once
    assert "FAILED toy_fake_s3" in out.out and "exit code 3" in out.out
    assert "boom: simulated failure" in out.out and "toy_fake_s3/sweep-stderr.log" in out.out
    assert "episode" in out.out and "success (last" in out.out and "ETA" in out.out
    assert "1 run(s) failed: toy_fake_s3" in out.err
    idx = index(sd)
    assert idx["toy_fake_s3"]["status"] == "failed" and idx["toy_fake_s3"]["exit_code"] == 3
    assert all(idx[f"toy_fake_s{i}"]["status"] == "done" for i in (0, 1, 2, 4))

    # re-run: the four finished runs are skipped, the failed one runs again
    (sd / "FAIL_toy_fake_s3").unlink()
    t_b = time.time()
    rc = sw.main([str(f), "--interval", "30"])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert starts(sd) == {"toy_fake_s0": 1, "toy_fake_s1": 1, "toy_fake_s2": 1,
                          "toy_fake_s3": 2, "toy_fake_s4": 1}, "a finished run was redone"
    assert [s[0] for s in attempts(sd, t_b)] == ["toy_fake_s3"]
    assert out.count("etcc sweep: skip ") == 4
    assert all(r["status"] == "done" for r in index(sd).values())
    # a third run starts nothing at all
    assert sw.main([str(f)]) == 0 and starts(sd)["toy_fake_s3"] == 2
    assert f"at most {max(1, os.cpu_count() // 1)} at once" in capsys.readouterr().out


def test_sigterm_reaches_the_trainers_and_the_sweep_waits(tmp_path):
    f = fake_sweep(tmp_path, [0, 1], sleep=60)
    sd = tmp_path / "sw"
    p = subprocess.Popen([sys.executable, "-m", "etcc_training.sweep", str(f),
                          "--max-concurrent", "2"], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 30
    while len(starts(sd)) < 2 and time.time() < deadline:
        time.sleep(0.1)
    assert len(starts(sd)) == 2, "the two runs did not start"
    p.send_signal(signal.SIGTERM)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 143, out
    for i in (0, 1):                # each trainer got SIGTERM and ended before the sweep did
        rec = json.loads((sd / f"toy_fake_s{i}" / "fake-times.jsonl").read_text())
        assert rec["stopped"] and rec["end"] - rec["start"] < 30
    assert {r["status"] for r in index(sd).values()} == {"stopped"}
    assert "SIGTERM to 2 running trainer(s)" in out


def test_sweep_file_errors_are_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    for doc, what in [({"grids": [{"tasks": ["rotation"], "schemes": ["ours"], "seeds": [0],
                                   "sed": 1}]}, "unknown key 'sed'"),
                      ({"grids": [{"tasks": ["rotation"], "schemes": ["ours"], "seeds": [100]}]},
                       "seed 100"),
                      ({"grids": [{"tasks": ["rotation"], "schemes": ["ours"], "seeds": [0],
                                   "set": {"lr_actr": 1}}]}, "lr_actr"),
                      ({"grids": [{"tasks": ["rotation"], "schemes": ["ours"], "seeds": [0]}] * 2},
                       "appears twice")]:
        bad.write_text(yaml.safe_dump(doc))
        assert sw.main([str(bad), "--dry-run"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and what in err[0], err


def test_set_values_take_each_runs_task_scheme_seed_and_tag(tmp_path, capsys):
    """One grid, a per-run init_actor: string set values fill {task} {scheme} {seed} {tag};
    other values pass as they are; an unknown placeholder is one error line."""
    f = tmp_path / "ft.yaml"
    f.write_text(yaml.safe_dump({"grids": [{
        "tasks": ["rotation"], "schemes": ["ours", "full"], "seeds": [0, 2], "preset": "smoke",
        "tag": "ft", "set": {"init_actor": "p/{task}_{scheme}_s{seed}_{tag}/policy",
                             "lr_actor": 3e-4, "guide": "teacher"}}]}))
    runs = {r.name: r for r in sw.load_sweep(f).runs}
    assert sorted(runs) == ["rotation_full_s0_ft", "rotation_full_s2_ft", "rotation_ours_s0_ft",
                            "rotation_ours_s2_ft"]
    r = runs["rotation_full_s2_ft"]
    assert r.overrides == {"init_actor": "p/rotation_full_s2_ft/policy", "lr_actor": 3e-4,
                           "guide": "teacher"}
    assert "init_actor=p/rotation_full_s2_ft/policy" in sw.build_argv(r, tmp_path, "new", "py")
    f.write_text(yaml.safe_dump({"grids": [{"tasks": ["rotation"], "schemes": ["ours"],
                                            "seeds": [0], "set": {"init_actor": "p/{n}"}}]}))
    assert sw.main([str(f), "--dry-run"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "init_actor: bad placeholder 'n'" in err[0], err


def test_ray_backend_missing_is_one_line(tmp_path, capsys, monkeypatch):
    f = fake_sweep(tmp_path, [0])
    monkeypatch.setitem(sys.modules, "ray", None)         # as if the extra were not installed
    assert sw.main([str(f), "--backend", "ray", "--address", "local"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["etcc sweep: error: --backend ray needs Ray, an optional extra: ./etcc setup "
                   "--with ray (requirements-ray.in)"]
    assert not (tmp_path / "sw" / "sweep.json").exists()


def test_run_state_of_a_dagger_run_dir_with_a_round_checkpoint(tmp_path):
    """A DAgger run stopped after a round: "resume" (the same argv; dagger.py goes on from its
    checkpoint), not "runs again from the start"."""
    from etcc_training import dagger
    assert sw.DAGGER_CHECKPOINT == dagger.CHECKPOINT
    spec = sw.RunSpec(name="rotation_ours_s0", task="rotation", scheme="ours", seed=0,
                      trainer="dagger", args=("--iterations", "2"))
    rd = tmp_path / spec.name
    rd.mkdir()
    (rd / "dagger_log.json").write_text("[]")
    assert sw.run_state(spec, rd)[0] == "restart"
    (rd / dagger.CHECKPOINT).write_bytes(b"x")
    assert sw.run_state(spec, rd)[0] == "resume"
    assert sw.build_argv(spec, rd, "resume", "python") == sw.build_argv(spec, rd, "new", "python")
    (rd / "policy").mkdir()
    (rd / "policy" / "manifest.yaml").write_text("{}")
    assert sw.run_state(spec, rd)[0] == "done"


# ---- what a train run dir says -----------------------------------------------------------------
def test_run_state_of_train_run_dirs(tmp_path):
    spec = sw.RunSpec(name="rotation_ours_s0", task="rotation", scheme="ours", seed=0,
                      preset="smoke", overrides={"episodes": 8}, episodes=8)
    rd = tmp_path / spec.name
    assert sw.run_state(spec, rd)[0] == "new"
    rd.mkdir()
    (rd / "config.yaml").write_text("episodes: 8\nmax_minutes: 0\n")
    assert sw.run_state(spec, rd)[0] == "restart"       # no checkpoint: --force start over
    assert "--force" in sw.build_argv(spec, rd, "restart", "python")
    (rd / "checkpoint.pt").write_bytes(b"x")
    assert sw.run_state(spec, rd)[0] == "resume"
    argv = sw.build_argv(spec, rd, "resume", "python")
    assert argv[3:5] == ["--resume", str(rd)] and "--preset" not in argv
    (rd / "policy").mkdir()
    (rd / "policy" / "manifest.yaml").write_text("task: rotation\n")
    (rd / "summary.yaml").write_text("episodes: 8\nwall_time_s: 3\nstopped_by: SIGTERM\n")
    assert sw.run_state(spec, rd)[0] == "resume"        # interrupted: not finished
    (rd / "summary.yaml").write_text("episodes: 4\nwall_time_s: 3\nstopped_by: episodes\n")
    assert sw.run_state(spec, rd)[0] == "resume"        # the sweep asks for more episodes now
    (rd / "summary.yaml").write_text("episodes: 8\nwall_time_s: 3\nstopped_by: episodes\n")
    assert sw.run_state(spec, rd)[0] == "done"
    mm = sw.RunSpec(name="x", task="rotation", scheme="ours", seed=0,
                    overrides={"max_minutes": 1, "episodes": 100}, episodes=100, max_minutes=1)
    (rd / "summary.yaml").write_text("episodes: 40\nwall_time_s: 60.3\nstopped_by: max_minutes\n")
    assert sw.run_state(mm, rd)[0] == "done"
    assert sw.set_arg("guide", "scripted") == "guide=scripted"
    assert sw.set_arg("lr_actor", 3e-4) == "lr_actor=0.0003" and sw.set_arg("x", "1") == 'x="1"'


def test_seed_policies_and_median_seed(tmp_path):
    runs = []
    for seed, val in enumerate([0.2, 0.9, 0.5]):
        pol = tmp_path / f"transport_ours_s{seed}" / "policy"
        pol.mkdir(parents=True)
        (pol / "manifest.yaml").write_text("task: transport\n")
        runs.append({"name": f"transport_ours_s{seed}", "task": "transport", "scheme": "ours",
                     "seed": seed, "tag": "", "trainer": "train",
                     "run_dir": f"transport_ours_s{seed}",
                     "policy_dir": f"transport_ours_s{seed}/policy", "status": "done",
                     "validation": {"metric": "m", "value": val}})
    runs.append({**runs[0], "name": "transport_full_s0", "scheme": "full", "status": "failed",
                 "run_dir": "transport_full_s0", "policy_dir": "transport_full_s0/policy"})
    (tmp_path / "sweep.json").write_text(json.dumps({"format": sw.SWEEP_INDEX_FORMAT,
                                                     "runs": runs}))
    got = sw.seed_policies(tmp_path)
    assert list(got) == [("transport", "ours")]         # a failed run has no policy to offer
    dirs = got[("transport", "ours")]
    assert [d.parent.name for d in dirs] == ["transport_ours_s0", "transport_ours_s1",
                                             "transport_ours_s2"]
    assert sw.median_seed(dirs) == dirs[2]              # validation 0.5: the median of 0.2 0.5 0.9
    assert sw.median_seed(dirs, {dirs[0]: 3, dirs[1]: 1, dirs[2]: 2}) == dirs[2]
    assert sw.median_seed(dirs[:2], lambda p: 1.0) == dirs[0]   # ties: the first; even: lower


# ---- one real `etcc train` through the sweep ---------------------------------------------------
def test_train_smoke_run_through_the_sweep(tmp_path, capsys):
    f = tmp_path / "smoke.yaml"
    f.write_text(yaml.safe_dump({"sweep_dir": str(tmp_path / "sw"), "grids": [{
        "tasks": ["transport"], "schemes": ["ours"], "seeds": [0], "preset": "smoke",
        "set": {"episodes": 2, "n_envs": 2, "learning_starts": 100000}}]}))   # no update: fast
    rc = sw.main([str(f)])
    out = capsys.readouterr().out
    rd = tmp_path / "sw" / "transport_ours_s0"
    assert rc == 0, out + (rd / "sweep-stderr.log").read_text()
    assert yaml.safe_load((rd / "summary.yaml").read_text())["stopped_by"] == "episodes"
    r = index(tmp_path / "sw")["transport_ours_s0"]
    assert r["status"] == "done" and r["episodes"] == 2 and r["validation"] is not None
    pols = sw.seed_policies(tmp_path / "sw")
    assert pols == {("transport", "ours"): [rd.resolve() / "policy"]}
    assert sw.median_seed(pols[("transport", "ours")]) == rd.resolve() / "policy"
    cmd = (rd / "command.txt").read_text()
    assert sw.main([str(f)]) == 0                        # finished: skipped, trainer not run
    assert "skip transport_ours_s0" in capsys.readouterr().out
    assert (rd / "command.txt").read_text() == cmd


# ---- the Ray backend ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def local_ray():
    ray = pytest.importorskip("ray", reason="Ray is the optional extra: ./etcc setup --with ray "
                                            "(.ci/run installs it)")
    ray.init(address="local", num_cpus=2, include_dashboard=False, _node_ip_address="127.0.0.1",
             log_to_driver=False, configure_logging=False)
    yield ray
    ray.shutdown()


def test_ray_backend_limit_and_resume(tmp_path, capsys, local_ray):
    f = fake_sweep(tmp_path, range(4))
    sd = tmp_path / "sw"
    (sd / "FAIL_toy_fake_s2").touch()
    t_a = time.time()
    rc = sw.main([str(f), "--backend", "ray", "--address", "local", "--interval", "0.5"])
    out = capsys.readouterr().out
    assert rc == 1, out
    assert "at most 2 at once, backend ray" in out      # the cluster's 2 CPUs // 1 thread
    spans = attempts(sd, t_a)
    assert len(spans) == 4
    assert max_overlap(spans) <= 2, f"more than 2 runs at once: {spans}"
    assert max_overlap(spans) == 2                      # two Ray workers ran at once
    assert "FAILED toy_fake_s2" in out and "boom: simulated failure" in out
    assert index(sd)["toy_fake_s2"]["status"] == "failed"

    # re-run with two more seeds and --max-concurrent 1 (Ray alone would allow 2)
    (sd / "FAIL_toy_fake_s2").unlink()
    g = fake_sweep(tmp_path, range(6))
    assert g == f
    t_b = time.time()
    rc = sw.main([str(f), "--backend", "ray", "--address", "local", "--max-concurrent", "1"])
    out = capsys.readouterr().out
    assert rc == 0, out
    again = attempts(sd, t_b)
    assert sorted(s[0] for s in again) == ["toy_fake_s2", "toy_fake_s4", "toy_fake_s5"], \
        "a finished run was redone, or an unfinished one not run"
    assert max_overlap(again) <= 1, f"more than --max-concurrent 1 at once: {again}"
    assert starts(sd)["toy_fake_s0"] == 1 and starts(sd)["toy_fake_s2"] == 2
    assert all(r["status"] == "done" for r in index(sd).values())


# ---- --export: the finished runs into a folder to commit --------------------------------------
SHIPPER = textwrap.dedent('''
    import json, pathlib, shutil, sys
    src, rd, val = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[4]
    if (rd.parent / ("FAIL_" + rd.name)).exists():
        sys.exit(3)
    shutil.copytree(src, rd / "policy", dirs_exist_ok=True)
    (rd / "dagger_log.json").write_text(json.dumps([{"iteration": 0, "episodes": 1,
        "val_success": float(val), "rollout_success": 0.5, "fit_loss": 0.1, "wall_s": 1.0}]))
    (rd / "progress.csv").write_text("episode,wall_s,success\\n0,0.1," + val + "\\n")
    (rd / "big.bin").write_bytes(b"x" * 1000)      # not a file the export copies
''')


def shipped_sweep(tmp: Path) -> Path:
    """A sweep of three 'command' runs that copy the shipped transport_nocom policy into their
    run dirs (validation 0.9, 0.3, and a run that fails)."""
    (tmp / "ship.py").write_text(SHIPPER)
    f = tmp / "ship.yaml"
    grids = [{"trainer": "command", "task": "transport", "scheme": "nocom", "seeds": [seed],
              "command": ["{python}", str(tmp / "ship.py"), str(ROOT / "policies" /
                          "transport_nocom"), "{run_dir}", "{seed}", val]}
             for seed, val in ((0, "0.9"), (1, "0.3"), (2, "0.5"))]
    f.write_text(yaml.safe_dump({"sweep_dir": str(tmp / "sw"), "grids": grids}))
    (tmp / "sw").mkdir()
    (tmp / "sw" / "FAIL_transport_nocom_s2").touch()
    assert sw.main([str(f)]) == 1                      # s2 failed
    return f


def test_export_copies_the_finished_runs_refuses_to_overwrite_and_force_replaces(
        tmp_path, capsys):
    f = shipped_sweep(tmp_path)
    sd, ex = tmp_path / "sw", tmp_path / "export"
    big = sd / "transport_nocom_s1" / "progress.csv"
    big.write_text("episode,wall_s,success\n" + "0,0.1,0.3\n" * (sw.EXPORT_CSV_MAX // 10 + 1))
    capsys.readouterr()
    assert sw.main([str(f), "--export", str(ex)]) == 0
    out = capsys.readouterr().out
    assert "exported 2 run(s)" in out and "left out transport_nocom_s2: status failed" in out
    assert "transport_nocom_s1: progress.csv left out" in out
    assert sorted(p.name for p in ex.iterdir()) == ["sweep.json", "transport_nocom_s0",
                                                    "transport_nocom_s1"]
    for run in ("transport_nocom_s0", "transport_nocom_s1"):
        got = sorted(str(p.relative_to(ex / run)) for p in (ex / run).rglob("*"))
        want = ["dagger_log.json", "policy", "policy/actor.npz", "policy/manifest.yaml"]
        assert got == sorted(want + (["progress.csv"] if run.endswith("s0") else [])), got
        assert (ex / run / "policy" / "actor.npz").read_bytes() == (
            sd / run / "policy" / "actor.npz").read_bytes()
    idx = {r["name"]: r for r in sw.read_index(ex)["runs"]}
    assert sorted(idx) == ["transport_nocom_s0", "transport_nocom_s1"]
    assert idx["transport_nocom_s0"]["policy_dir"] == "transport_nocom_s0/policy"
    assert idx["transport_nocom_s0"]["validation"]["value"] == 0.9
    assert idx["transport_nocom_s0"]["log"] is None          # the sweep's logs stay behind
    # the copy stands alone: with the sweep dir gone, seed_policies and median_seed read it
    import shutil
    shutil.move(sd, tmp_path / "sw-gone")
    dirs = sw.seed_policies(ex)[("transport", "nocom")]
    assert dirs == [(ex / "transport_nocom_s0" / "policy").resolve(),
                    (ex / "transport_nocom_s1" / "policy").resolve()]
    assert sw.median_seed(dirs) == dirs[1]                   # 0.3 < 0.9: the lower median
    shutil.move(tmp_path / "sw-gone", sd)

    # an existing entry is not replaced without --force (one line, exit 2), and stays as it was
    (ex / "transport_nocom_s0" / "policy" / "manifest.yaml").write_text("mine\n")
    assert sw.main([str(f), "--export", str(ex)]) == 2
    err = capsys.readouterr().err
    assert "already holds transport_nocom_s0, transport_nocom_s1; add --force" in err
    assert len(err.strip().splitlines()) == 1
    assert (ex / "transport_nocom_s0" / "policy" / "manifest.yaml").read_text() == "mine\n"
    with pytest.raises(SystemExit) as e:                      # --force alone: for --export
        sw.main([str(f), "--force"])
    assert e.value.code == 2
    assert "--force is for --export" in capsys.readouterr().err
    # --only: one run, --force replaces it; the other run stays indexed
    (ex / "transport_nocom_s0" / "stale.txt").write_text("old\n")
    assert sw.main([str(f), "--export", str(ex), "--only", "*_s0", "--force"]) == 0
    assert "exported 1 run(s)" in capsys.readouterr().out
    assert (ex / "transport_nocom_s0" / "policy" / "manifest.yaml").read_bytes() == (
        sd / "transport_nocom_s0" / "policy" / "manifest.yaml").read_bytes()
    assert not (ex / "transport_nocom_s0" / "stale.txt").exists()
    assert sorted(r["name"] for r in sw.read_index(ex)["runs"]) == ["transport_nocom_s0",
                                                                   "transport_nocom_s1"]


def test_evaluate_and_the_curves_read_an_export(tmp_path, monkeypatch):
    """`etcc evaluate --sweep EXPORT --ship-median` at toy size on the export alone (the sweep
    dir moved away), and the DAgger curves of the export."""
    from etcc_training import curves, evaluate
    f = shipped_sweep(tmp_path)
    assert sw.main([str(f), "--export", str(tmp_path / "export")]) == 0
    (tmp_path / "sw").rename(tmp_path / "sw-gone")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "pol").mkdir()
    rc = evaluate.main(["--tasks", "transport", "--trials", "2", "--seed-trials", "2",
                        "--sweep", "export", "--ship-median", "--policies", "pol", "--out",
                        "rep", "--variants"])
    assert rc == 0
    rep = json.loads((tmp_path / "rep" / "evaluation.json").read_text())
    sp = rep["seeds_spread"]["transport/nocom"]
    assert sp["n_seeds"] == 2 and sp["median_run"] == "transport_nocom_s1"
    assert "transport_training.png" in rep["figures"]
    assert curves.fig_dagger_training(tmp_path / "export", "transport", tmp_path / "fig")


@pytest.mark.parametrize("name", sorted(p.name for p in (
    Path(__file__).resolve().parents[1] / "config" / "sweeps").glob("*.yaml")))
def test_every_shipped_sweep_file_resolves(name, tmp_path, capsys):
    """Each sweep of config/sweeps builds every run's training config (`--dry-run`, into an
    empty sweep dir), and an init_actor a run starts from is a committed policy."""
    root = Path(__file__).resolve().parents[1]
    f = root / "config" / "sweeps" / name
    assert sw.main([str(f), "--dry-run", "--sweep-dir", str(tmp_path / "sd")]) == 0, \
        capsys.readouterr().err
    for r in sw.load_sweep(f).runs:
        init = r.overrides.get("init_actor")
        if init:
            assert (root / init / "manifest.yaml").is_file(), (r.name, init)


def _one_seed_sweep(d, schemes):
    runs = []
    for scheme in schemes:
        pol = d / f"transport_{scheme}_s0" / "policy"
        pol.mkdir(parents=True)
        (pol / "manifest.yaml").write_text("task: transport\n")
        runs.append({"name": f"transport_{scheme}_s0", "task": "transport", "scheme": scheme,
                     "seed": 0, "tag": "", "trainer": "train",
                     "run_dir": f"transport_{scheme}_s0",
                     "policy_dir": f"transport_{scheme}_s0/policy", "status": "done",
                     "validation": {"metric": "m", "value": 0.5}})
    (d / "sweep.json").write_text(json.dumps({"format": sw.SWEEP_INDEX_FORMAT, "runs": runs}))
    return d


def test_sweep_spec_takes_some_schemes_of_a_folder(tmp_path):
    from etcc_training.curves import _done_runs
    from etcc_training.evaluate import UsageError, sweep_seed_sets
    assert sw.sweep_spec("a/b") == (Path("a/b"), None)
    assert sw.sweep_spec("a/b:ours") == (Path("a/b"), frozenset({"ours"}))
    assert sw.sweep_spec("a/b:full, nocom") == (Path("a/b"), frozenset({"full", "nocom"}))
    assert sw.sweep_spec("a/b:c") == (Path("a/b:c"), None)     # not schemes: part of the path
    new = _one_seed_sweep(tmp_path / "new", ["ours"])
    old = _one_seed_sweep(tmp_path / "old", ["ours", "full", "nocom"])
    both = sweep_seed_sets([str(new), str(old)], ["transport"])
    assert len(both[("transport", "ours")]["dirs"]) == 2          # unfiltered: Ours of both
    sets = sweep_seed_sets([str(new), f"{old}:full,nocom"], ["transport"])
    assert sorted(sets) == [("transport", "full"), ("transport", "nocom"), ("transport", "ours")]
    assert [p.parent.parent for p in sets[("transport", "ours")]["dirs"]] == [new.resolve()]
    assert sets[("transport", "full")]["median"].parent.parent == old.resolve()
    assert [s for s, _seed, _rd in _done_runs([str(new), f"{old}:full"], "transport")] \
        == ["ours", "full"]
    with pytest.raises(UsageError, match="no such directory"):
        sweep_seed_sets([f"{tmp_path / 'gone'}:ours"], ["transport"])
