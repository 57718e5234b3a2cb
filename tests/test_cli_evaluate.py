"""`etcc evaluate` (issue 14): a wrong invocation is one line and exit 2 before any trial; a small
run never lands on the committed report (default --out for non-default runs is out/evaluate/<time>,
an existing report needs --force); a progress line with an ETA after each job. Toy sizes: one smoke
policy (2 training episodes), 2 trials."""
import argparse
import io
import shutil
import time

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("pymunk")

from etcc_tools import cli  # noqa: E402
from etcc_training import evaluate as ev  # noqa: E402
from test_cli import one_line_error  # noqa: E402


@pytest.fixture
def project(tmp_path, smoke_policy, monkeypatch):
    """A folder laid out like the repository: policies/transport_ours and a committed report."""
    shutil.copytree(smoke_policy, tmp_path / "policies" / "transport_ours")
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "evaluation.md").write_text("the committed report\n")
    (tmp_path / "results" / "evaluation.json").write_text("{}\n")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def evaluate(capsys, *argv):
    rc = cli.main(["evaluate", *[str(a) for a in argv]])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def committed_untouched(project):
    return ((project / "results" / "evaluation.md").read_text() == "the committed report\n"
            and (project / "results" / "evaluation.json").read_text() == "{}\n")


@pytest.mark.parametrize("args, words", [
    (("--tasks", "bogus", "--trials", "1"), ["--tasks bogus", "unknown task"]),
    (("--trials", "0"), ["--trials 0", "at least 1"]),
    (("--workers", "0"), ["--workers 0"]),
    (("--ns", "2", "--tasks", "rotation"), ["--ns 2", "outside"]),
    (("--policies", "nowhere"), ["--policies nowhere", "no such directory"]),
    (("--variants", "nowhere"), ["--variants nowhere", "no such directory"]),
    (("--merge", "--trials", "1"), ["--merge", "no "]),
])
def test_bad_invocation_is_one_line_and_writes_nothing(project, capsys, args, words):
    rc, out, err = evaluate(capsys, *args)
    one_line_error(rc, err, "etcc evaluate: error:", *words, code=2)
    assert committed_untouched(project) and not (project / "out").exists()


def test_no_policy_for_the_task_is_one_line(project, capsys):
    rc, _, err = evaluate(capsys, "--tasks", "rotation", "--trials", "1")
    one_line_error(rc, err, "no policy to evaluate for rotation", code=2)


def test_a_small_run_with_the_default_out_leaves_the_committed_report(project, capsys):
    rc, out, err = evaluate(capsys, "--tasks", "transport", "--trials", "2", "--runs", project)
    assert rc == 0, err
    assert committed_untouched(project)
    reports = list((project / "out" / "evaluate").glob("*/evaluation.md"))
    assert len(reports) == 1 and "## Transport" in reports[0].read_text()
    assert f"report -> out/evaluate/{reports[0].parent.name}" in out


def test_an_existing_report_needs_force(project, capsys):
    rc, _, err = evaluate(capsys, "--tasks", "transport", "--trials", "2", "--out", "results")
    one_line_error(rc, err, "results already holds a report", "--force", code=2)
    assert committed_untouched(project)
    rc, _, err = evaluate(capsys, "--tasks", "transport", "--trials", "2", "--out", "results",
                          "--force", "--runs", project)
    assert rc == 0, err
    assert "## Transport" in (project / "results" / "evaluation.md").read_text()


def test_only_the_full_evaluation_defaults_to_results():
    def ns(**kw):
        a = dict(trials=1000, rotation_trials=None, tasks=["transport", "rotation"],
                 ns=[3, 4, 5, 6, 7, 8], policies="policies", variants=None)
        a.update(kw)
        return argparse.Namespace(**a)
    assert ev.default_out(ns()).as_posix() == "results"
    for kw in (dict(trials=1), dict(rotation_trials=10), dict(tasks=["transport"]), dict(ns=[5]),
               dict(policies="other"), dict(variants=[])):
        assert ev.default_out(ns(**kw)).as_posix().startswith("out/evaluate/"), kw


def test_progress_after_each_job_with_an_eta_from_the_work_done(project, capsys):
    out = io.StringIO()
    p = ev.JobProgress([1.0, 3.0], ["a", "b"], workers=1, out=out)
    p.t0 = time.time() - 10          # the first job (a quarter of the work) took 10 s
    line = p.finished(0, 10.0)
    assert line.startswith("[1/2] a: 10 s; 10 s elapsed, 25 % of the work, ETA 30 s")
    assert p.finished(1, 30.0).endswith("done")
    assert ev.job_work(("rotation", "ours", "ours", 8, 10, 0)) == 10 * 200 * 8
    rc, text, err = evaluate(capsys, "--tasks", "transport", "--trials", "2", "--runs", project)
    assert rc == 0, err
    assert "[1/1] transport ours N=2:" in text and "done" in text
