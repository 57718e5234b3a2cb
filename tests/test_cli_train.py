"""`etcc train` (issue 14): a wrong invocation or a bad file is one line, exit 2, and leaves no run
dir behind; a run dir that holds a run is never overwritten without --resume/--force; the ETA counts
max_minutes; the end is a readable summary. Tiny sizes (preset smoke, 2-4 episodes)."""
import io
import time

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("pymunk")

from etcc_tools import cli  # noqa: E402
from etcc_training import train as T  # noqa: E402
from test_cli import one_line_error  # noqa: E402


@pytest.fixture(autouse=True)
def _one_thread():
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


def train(capsys, *argv):
    rc = cli.main(["train", *[str(a) for a in argv]])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


SMOKE = ("--preset", "smoke", "--task", "transport", "--set", "episodes=2", "--quiet")


@pytest.fixture
def run_dir(tmp_path, capsys):
    rd = tmp_path / "run"
    rc, out, err = train(capsys, *SMOKE, "--run-dir", rd)
    assert rc == 0, err
    return rd


# ---- bad invocations: one line, exit 2, no run dir --------------------------------------------
@pytest.mark.parametrize("args, words", [
    (("--task", "bogus"), ["--task 'bogus'", "no such task"]),
    (("--scheme", "bad"), ["scheme", "'bad'"]),
    (("--set", "lr_actr=1e-3"), ["unknown training key 'lr_actr'", "lr_actor"]),
    (("--set", "episodes=many"), ["episodes", "integer"]),
    (("--set", "n_agents=7"), ["n_agents", "range"]),
    (("--config", "/nonexistent/extra.yaml"), ["/nonexistent/extra.yaml"]),
])
def test_bad_invocation_is_one_line_and_creates_no_run_dir(tmp_path, capsys, args, words):
    rd = tmp_path / "run"
    rc, _, err = train(capsys, "--preset", "smoke", *args, "--run-dir", rd)
    one_line_error(rc, err, "etcc train: error:", *words, code=2)
    assert not rd.exists()


def test_bad_task_yaml_is_one_line_naming_the_file(tmp_path, capsys):
    bad = tmp_path / "mytask.yaml"
    bad.write_text("control: [1\n")
    rd = tmp_path / "run"
    rc, _, err = train(capsys, "--preset", "smoke", "--task", bad, "--run-dir", rd)
    one_line_error(rc, err, str(bad), "YAML", code=2)
    assert not rd.exists()


def test_task_yaml_with_a_bad_key_is_one_line(tmp_path, capsys):
    from etcc_agent.core.task import task_path
    text = task_path("transport").read_text()
    bad = tmp_path / "typo.yaml"
    bad.write_text(text.replace("control:", "contrl:", 1))
    rc, _, err = train(capsys, "--preset", "smoke", "--task", bad, "--run-dir", tmp_path / "run")
    one_line_error(rc, err, str(bad), "contrl", code=2)
    assert not (tmp_path / "run").exists()


# ---- run dirs -------------------------------------------------------------------------------
def test_existing_run_dir_is_refused_and_left_alone(run_dir, capsys):
    before = {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()}
    rc, _, err = train(capsys, *SMOKE, "--run-dir", run_dir)
    one_line_error(rc, err, f"run dir {run_dir} holds a run", "--resume", "--force", code=2)
    assert {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()} == before


def test_force_starts_the_run_over(run_dir, capsys):
    (run_dir / "command.txt").write_text("an old command\n")
    rc, _, err = train(capsys, *SMOKE, "--run-dir", run_dir, "--force")
    assert rc == 0, err
    assert "an old command" not in (run_dir / "command.txt").read_text()
    assert len((run_dir / "progress.csv").read_text().splitlines()) == 1 + 2


def test_resume_without_checkpoint_is_one_line(run_dir, capsys):
    (run_dir / "checkpoint.pt").unlink()
    csv_before = (run_dir / "progress.csv").read_bytes()
    rc, _, err = train(capsys, "--resume", run_dir, "--set", "episodes=4", "--quiet")
    one_line_error(rc, err, f"--resume {run_dir}", "no checkpoint.pt", code=2)
    assert (run_dir / "progress.csv").read_bytes() == csv_before


def test_resume_of_a_missing_dir_is_one_line(tmp_path, capsys):
    rc, _, err = train(capsys, "--resume", tmp_path / "nope")
    one_line_error(rc, err, "--resume", "no config.yaml", code=2)
    assert not (tmp_path / "nope").exists()


def test_a_resumed_runs_export_keeps_its_preset(run_dir, capsys):
    """The policy exported at the end of a resumed run names the preset the run started with
    (it said '' before: a resume takes no --preset)."""
    import yaml
    rc, _, err = train(capsys, "--resume", run_dir, "--set", "episodes=4", "--quiet")
    assert rc == 0, err
    man = yaml.safe_load((run_dir / "policy" / "manifest.yaml").read_text())
    assert man["training"]["preset"] == "smoke" and man["training"]["episodes"] == 4
    assert T._preset_of("etcc train --task transport") == "fast"        # the default preset
    assert T._preset_of("python -m etcc_training.train --preset=paper") == "paper"
    assert T._preset_of("etcc train 'unbalanced") == ""


def test_resume_cannot_change_the_task(run_dir, capsys):
    rc, _, err = train(capsys, "--resume", run_dir, "--task", "rotation", "--quiet")
    one_line_error(rc, err, "task='transport'", "task='rotation'", code=2)


def test_export_to_an_existing_policy_needs_force(run_dir, tmp_path, capsys):
    dst = tmp_path / "shipped"
    dst.mkdir()
    (dst / "manifest.yaml").write_text("keep me\n")
    rc, _, err = train(capsys, "--export-only", run_dir, "--export-to", dst)
    one_line_error(rc, err, f"--export-to {dst}", "--force", code=2)
    assert (dst / "manifest.yaml").read_text() == "keep me\n"
    rc, out, err = train(capsys, "--export-only", run_dir, "--export-to", dst, "--force")
    assert rc == 0 and "exported" in out
    assert "format: etcc-policy-1" in (dst / "manifest.yaml").read_text()


def test_a_run_with_export_to_copies_its_policy(tmp_path, capsys):
    rd, dst = tmp_path / "run", tmp_path / "shipped"
    rc, out, err = train(capsys, *SMOKE, "--run-dir", rd, "--export-to", dst)
    assert rc == 0, err
    assert sorted(p.name for p in dst.iterdir()) == ["actor.npz", "manifest.yaml"]
    for f in ("actor.npz", "manifest.yaml"):
        assert (dst / f).read_bytes() == (rd / "policy" / f).read_bytes()


def test_export_only_without_checkpoint_is_one_line(tmp_path, capsys):
    rc, _, err = train(capsys, "--export-only", tmp_path, "--export-to", tmp_path / "p")
    one_line_error(rc, err, "no checkpoint.pt", code=2)


# ---- progress and summary -------------------------------------------------------------------
def test_eta_counts_max_minutes_when_it_stops_the_run():
    # 1e6 episodes at 2 episodes/s would be ~5.8 days; max_minutes=48 with 12 min gone: 36 min
    text = T.eta_text(1_000, 1_000_000, 12 * 60, 48, 2.0)
    assert text.startswith("ETA 36.0 min") and "max_minutes=48" in text
    text = T.eta_text(1_000, 2_000, 12 * 60, 48, 2.0)     # the budget ends first: 500 s
    assert text.startswith("ETA 8.3 min") and "episodes=2000" in text


def test_progress_reporter_reads_the_csv_and_shows_the_max_minutes_eta(tmp_path):
    from etcc_training.config import make_config
    cfg = make_config("smoke", overrides={"episodes": 1_000_000, "max_minutes": 10, "n_envs": 2})
    csv = tmp_path / "progress.csv"
    csv.write_text(",".join(T.CSV_FIELDS) + "\n")
    out = io.StringIO()
    rep = T.ProgressReporter(csv, cfg, interval=3600, out=out)
    rep.emit()
    assert "first progress comes after the first batch" in out.getvalue()
    with open(csv, "a") as fh:
        for ep in range(4):
            fh.write(f"{ep},{150 * (ep + 1)},0,{120.0 + ep},-1,-1,0.5,0,0,0\n")
    time.sleep(0.05)
    rep.emit()
    last = out.getvalue().splitlines()[-1]
    assert "episode 4 of 1000000" in last and "2.0 of 10 min" in last
    assert "max_minutes=10 stops it" in last and "ETA 8.0 min" in last


def test_train_ends_with_a_readable_summary_not_a_dict(tmp_path, capsys):
    rc, out, err = train(capsys, *SMOKE[:-1], "--run-dir", tmp_path / "r")
    assert rc == 0, err
    assert not out.lstrip().startswith("{") and "'episodes'" not in out
    assert out.startswith("etcc train: done, stopped by the episode budget: 2 episodes")
    assert f"--resume {tmp_path / 'r'}" in out
    assert "stops at 2 episodes" in err          # the start line says what stops the run
