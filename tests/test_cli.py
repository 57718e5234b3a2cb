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
    one_line_error(rc, err, f"etcc {name}: error:", "--no-such-option-xyz", code=2)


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
    assert p.returncode == 2 and "unknown argument" in p.stderr and "workspace ready" not in p.stdout


def test_test_help_is_etccs_own_and_short(capsys):
    rc, out, _ = run(capsys, "test", "--help")
    assert rc == 0 and out.startswith("usage: etcc test")
    assert len(out.splitlines()) < 25 and "pytest" in out and "pass" in out


def test_test_help_through_the_script_skips_setup():
    p = subprocess.run([str(ROOT / "etcc"), "test", "-h"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and p.stdout.startswith("usage: etcc test")
    assert "workspace ready" not in p.stdout
