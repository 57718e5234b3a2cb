"""The `etcc` command line protects what a user made and speaks in one line (issue 14).

Each test fails if the behaviour it names is removed. Commands are called in-process through
`etcc_tools.cli.main` (what `./etcc <command>` runs) unless the shell script itself is the subject;
toy sizes only.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from etcc_tools import cli

ROOT = Path(__file__).resolve().parents[1]


def run(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def one_line_error(rc, err, *words, code=None):
    """A non-zero exit and exactly one stderr line holding every word."""
    assert rc != 0 and (code is None or rc == code), (rc, err)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert "Traceback" not in err
    return lines[0]


# ---- every command ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(cli.COMMANDS))
def test_every_command_help_names_itself_etcc_command(name, capsys):
    rc, out, _ = run(capsys, name, "--help")
    assert rc == 0
    assert out.startswith(f"usage: etcc {name}"), out[:200]
    assert "usage: cli.py" not in out and "usage: __main__" not in out


@pytest.mark.parametrize("name", sorted(set(cli.COMMANDS) - {"test", "run"}))
def test_every_command_rejects_an_unknown_option_in_one_line(name, capsys):
    rc, _, err = run(capsys, name, "--no-such-option-xyz", "x")   # x: a positional, if any
    line = one_line_error(rc, err, f"etcc {name}: error:", code=2)
    assert "--no-such-option-xyz" in line or "'x'" in line, line   # names what is wrong


def test_unknown_command_is_one_line(capsys):
    rc, _, err = run(capsys, "trian")
    one_line_error(rc, err, "unknown command 'trian'", code=2)


def test_an_escaping_exception_is_one_line_not_a_traceback(capsys, monkeypatch):
    import etcc_tools.runexe as runexe

    def boom(argv):
        raise FileNotFoundError(2, "No such file or directory", "/nowhere/x.yaml")
    monkeypatch.setattr(runexe, "main", boom)
    monkeypatch.delenv("ETCC_TRACEBACK", raising=False)
    rc, _, err = run(capsys, "run", "a", "b")
    one_line_error(rc, err, "etcc run: error:", "/nowhere/x.yaml", code=1)


def test_the_argparse_patch_does_not_outlive_the_command(capsys):
    import argparse
    before = argparse.ArgumentParser.error
    run(capsys, "bag-repair", "--bogus")
    assert argparse.ArgumentParser.error is before


# ---- setup and test ---------------------------------------------------------------------------
def test_setup_help_prints_help_and_does_not_set_up(tmp_path):
    """Through the real ./etcc script: setup -h prints the help and runs no step."""
    p = subprocess.run([str(ROOT / "etcc"), "setup", "--help"], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("usage: ./etcc setup")
    assert "workspace ready" not in p.stdout + p.stderr


def test_setup_rejects_unknown_arguments():
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "setup_workspace.py"), "--bogus"],
                       capture_output=True, text=True, timeout=60)
    assert (p.returncode == 2 and "unknown argument" in p.stderr
            and "workspace ready" not in p.stdout)


def test_test_help_is_etccs_own_and_short(capsys):
    rc, out, _ = run(capsys, "test", "--help")
    assert rc == 0 and out.startswith("usage: etcc test")
    assert len(out.splitlines()) < 25 and "pytest" in out and "pass" in out


def test_test_help_through_the_script_skips_setup():
    p = subprocess.run([str(ROOT / "etcc"), "test", "-h"], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0 and p.stdout.startswith("usage: etcc test")
    assert "workspace ready" not in p.stdout


def test_ros_isolation_picks_a_domain_from_the_pid_and_keeps_one_already_set():
    from etcc_tools.testrun import isolate_ros
    env = {}
    isolate_ros(env)
    assert env == {"ROS_DOMAIN_ID": str(10 + os.getpid() % 90),
                   "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    env = {"ROS_DOMAIN_ID": "3", "ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}
    isolate_ros(env)
    assert env == {"ROS_DOMAIN_ID": "3", "ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}


# ---- run ----------------------------------------------------------------------------------------
def test_run_without_arguments_is_one_line_on_stderr(capsys):
    rc, out, err = run(capsys, "run")
    one_line_error(rc, err, "etcc run: error:", "PACKAGE EXECUTABLE", code=2)
    assert out == ""


def test_run_of_an_unknown_package_is_one_line(capsys):
    rc, _, err = run(capsys, "run", "no_such_pkg", "exe")
    one_line_error(rc, err, "etcc run: error:", "no_such_pkg", code=2)


# ---- demo ---------------------------------------------------------------------------------------
@pytest.fixture
def no_episode(monkeypatch):
    """Any demo episode started is a test failure (the checks come before any process)."""
    import etcc_tools.demo as demo

    class Boom:
        def __init__(self, *a, **k):
            raise AssertionError("an episode was started")
    monkeypatch.setattr(demo, "EpisodeRun", Boom)


@pytest.mark.parametrize("tasks, words", [
    ("bogus:5", ["--tasks bogus:5", "no such task"]),
    ("rotation:99", ["--tasks rotation:99", "3..8"]),
    ("rotation:five", ["--tasks rotation:five", "integer"]),
    ("rotation:5,,", ["empty item"]),
])
def test_demo_bad_tasks_fail_once_before_any_process(no_episode, tmp_path, capsys, tasks, words):
    rc, out, err = run(capsys, "demo", "--tasks", tasks, "--out", tmp_path / "d")
    one_line_error(rc, err, "etcc demo: error:", *words, code=2)
    assert not (tmp_path / "d").exists()


def test_demo_unknown_policy_fails_before_any_process(no_episode, tmp_path, capsys):
    rc, _, err = run(capsys, "demo", "--policy", "no_such_policy", "--out", tmp_path / "d")
    one_line_error(rc, err, "--policy no_such_policy", "not found", code=2)


def test_demo_does_not_overwrite_bags_in_out(no_episode, tmp_path, capsys):
    bag = tmp_path / "d" / "rotation" / "bag"
    bag.mkdir(parents=True)
    (bag / "metadata.yaml").write_text("keep\n")
    rc, _, err = run(capsys, "demo", "--tasks", "rotation:5", "--out", tmp_path / "d")
    one_line_error(rc, err, "already holds bag", "--force", code=2)
    assert (bag / "metadata.yaml").read_text() == "keep\n"


# ---- bag-repair ---------------------------------------------------------------------------------
def test_bag_repair_does_not_overwrite_an_existing_output(tmp_path, capsys):
    src, dst = tmp_path / "bag", tmp_path / "bag-repaired"
    src.mkdir()
    (src / "bag_0.mcap").write_bytes(b"\x89MCAP0\r\n")
    dst.mkdir()
    (dst / "metadata.yaml").write_text("a bag the user made\n")
    rc, _, err = run(capsys, "bag-repair", src)
    one_line_error(rc, err, f"{dst} exists", "--force", code=2)
    assert (dst / "metadata.yaml").read_text() == "a bag the user made\n"


def test_bag_repair_never_writes_the_original(tmp_path, capsys):
    (tmp_path / "bag").mkdir()
    rc, _, err = run(capsys, "bag-repair", tmp_path / "bag", "--out", tmp_path / "bag")
    one_line_error(rc, err, "is the bag being repaired", code=2)


def test_bag_repair_of_a_missing_bag_is_one_line(tmp_path, capsys):
    rc, _, err = run(capsys, "bag-repair", tmp_path / "nope")
    one_line_error(rc, err, "no such file", code=1)


# ---- bench-graph --------------------------------------------------------------------------------
def test_bench_graph_refuses_to_replace_the_committed_benchmark(capsys, monkeypatch):
    import etcc_tools.bench_graph as bg
    monkeypatch.setattr(bg, "measure_episode", lambda *a, **k: pytest.fail("measured"))
    monkeypatch.setenv("ETCC_ROOT", str(ROOT))
    before = (ROOT / "benchmarks" / "graph_bench.md").read_bytes()
    rc, _, err = run(capsys, "bench-graph")
    one_line_error(rc, err, "graph_bench", "--force", code=2)
    assert (ROOT / "benchmarks" / "graph_bench.md").read_bytes() == before


@pytest.mark.parametrize("args, words", [(("--ns", "2"), ["--ns 2", "3..8"]),
                                         (("--steps", "0"), ["--steps 0"])])
def test_bench_graph_bad_values_are_one_line(capsys, tmp_path, args, words):
    rc, _, err = run(capsys, "bench-graph", *args, "--out", tmp_path)
    one_line_error(rc, err, *words, code=2)
