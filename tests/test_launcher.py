"""The launcher starts processes, streams their output, and stops them on every stop condition."""
import io
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from etcc_tools.launcher import Launcher, LaunchError, ProcessSpec, load_launch_file

PY = sys.executable
SLEEPER = [PY, "-c", "import time, sys\nprint('up', flush=True)\nwhile True: time.sleep(0.1)"]
IGNORES_SIGINT = [PY, "-c", "import signal, time\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"
                  "print('stubborn up', flush=True)\nwhile True: time.sleep(0.1)"]
CRASHES = [PY, "-c", "import sys\nprint('about to crash', flush=True)\nsys.exit(3)"]


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie still answers kill(0); check its state
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except OSError:
        return False


def test_time_limit_stops_everything_and_prefixes_output():
    out = io.StringIO()
    la = Launcher([ProcessSpec("a", cmd=SLEEPER), ProcessSpec("bb", cmd=SLEEPER)],
                  time_limit=1.5, out=out)
    t0 = time.monotonic()
    assert la.run(install_signal_handlers=False) == 0
    assert time.monotonic() - t0 < 10
    text = out.getvalue()
    assert "[a   ] up" in text and "[bb  ] up" in text
    assert "time limit" in text
    assert all(not _alive(p.popen.pid) for p in la.procs)


def test_a_process_that_crashes_on_start_stops_the_rest_and_is_named():
    out = io.StringIO()
    la = Launcher([ProcessSpec("ok", cmd=SLEEPER), ProcessSpec("crasher", cmd=CRASHES)],
                  time_limit=30, out=out)
    t0 = time.monotonic()
    assert la.run(install_signal_handlers=False) == 1
    assert time.monotonic() - t0 < 10, "the failure must stop the launch, not the time limit"
    assert la.failed == "crasher"
    assert "crasher failed (exit code 3)" in out.getvalue()
    assert "[crasher] about to crash" in out.getvalue()
    assert all(not _alive(p.popen.pid) for p in la.procs)


def test_a_process_ignoring_sigint_is_escalated_to_sigterm():
    out = io.StringIO()
    la = Launcher([ProcessSpec("stubborn", cmd=IGNORES_SIGINT)], time_limit=1.0, grace=0.5, out=out)
    assert la.run(install_signal_handlers=False) == 0
    assert "SIGTERM to stubborn" in out.getvalue()
    assert la.procs[0].returncode == -signal.SIGTERM
    assert not _alive(la.procs[0].popen.pid)


def test_required_process_finishing_ends_the_launch_with_success():
    # 2 s: the agent's interpreter must be up (its SIGINT handler installed) when the launcher
    # stops it; on a loaded machine a venv python (the ROS wheels re-exec it once) took > 0.3 s,
    # the SIGINT came first and the launcher escalated to SIGTERM
    done = [PY, "-c", "import time; time.sleep(2.0); print('episode over')"]
    la = Launcher([ProcessSpec("sim", cmd=done, required=True), ProcessSpec("agent", cmd=SLEEPER)],
                  time_limit=30, out=(out := io.StringIO()))
    t0 = time.monotonic()
    assert la.run(install_signal_handlers=False) == 0
    assert time.monotonic() - t0 < 10
    assert la.procs[0].returncode == 0
    # the agent was stopped by the launcher's SIGINT (Python re-raises an uncaught
    # KeyboardInterrupt as death by SIGINT), not escalated to SIGTERM/SIGKILL
    assert la.procs[1].returncode == -signal.SIGINT, la.procs[1].returncode
    assert "SIGTERM to agent" not in out.getvalue()


def test_ignored_failure_does_not_stop_the_launch():
    la = Launcher([ProcessSpec("probe", cmd=CRASHES, on_exit="ignore"),
                   ProcessSpec("s", cmd=SLEEPER)],
                  time_limit=1.0, out=io.StringIO())
    assert la.run(install_signal_handlers=False) == 0
    assert la.failed is None


def test_unknown_package_is_a_clear_error_before_anything_starts():
    la = Launcher([ProcessSpec("s", cmd=SLEEPER), ProcessSpec("x", run=("no_such_pkg", "node"))],
                  out=io.StringIO())
    with pytest.raises(LaunchError, match="no_such_pkg"):
        la.run(install_signal_handlers=False)
    assert la.procs == []


def test_launch_file_validation(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("processes:\n  - name: a\n    cmd: [true]\n    colour: red\n")
    with pytest.raises(LaunchError, match="unknown key"):
        load_launch_file(f)
    f.write_text("processes:\n  - name: a\n    cmd: [true]\n  - name: a\n    cmd: [true]\n")
    with pytest.raises(LaunchError, match="unique"):
        load_launch_file(f)
    f.write_text("processes: []\n")
    with pytest.raises(LaunchError, match="non-empty"):
        load_launch_file(f)


def test_defaults_block_merges_params_and_env_and_the_process_wins(tmp_path):
    f = tmp_path / "l.yaml"
    f.write_text(textwrap.dedent("""\
        defaults:
          agent:
            run: [etcc_agent, agent_node]
            on_exit: ignore
            params: {task: rotation, n_agents: 2, policy: scripted}
            env: {A: "1", B: "2"}
        processes:
          - {name: tb3_1, defaults: agent, params: {robot: tb3_1}}
          - {name: tb3_2, defaults: agent, params: {robot: tb3_2, policy: idle}, env: {B: "3"},
             on_exit: stop_on_failure}
          - {name: other, cmd: [true]}
        """))
    specs, _limit, _env = load_launch_file(f)
    a, b, other = specs
    assert a.run == b.run == ("etcc_agent", "agent_node")
    assert a.params == {"task": "rotation", "n_agents": 2, "policy": "scripted", "robot": "tb3_1"}
    assert b.params == {"task": "rotation", "n_agents": 2, "policy": "idle", "robot": "tb3_2"}
    assert (a.env, b.env) == ({"A": "1", "B": "2"}, {"A": "1", "B": "3"})
    assert (a.on_exit, b.on_exit) == ("ignore", "stop_on_failure")
    assert other.params == {} and other.on_exit == "stop_on_failure" and other.run is None
    a.params["n_agents"] = 3                      # each process has its own copy
    assert b.params["n_agents"] == 2


@pytest.mark.parametrize("defaults, uses, error", [
    ("{agent: {run: [a, b], colour: red}}", "agent", "defaults.agent: unknown key 'colour'"),
    ("{agent: {name: x, cmd: [true]}}", "agent", "defaults.agent: unknown key 'name'"),
    ("{agent: {cmd: [true], params: [1]}}", "agent", "defaults.agent.params must be a mapping"),
    ("[agent]", "agent", "defaults must map a name"),
    ("{agent: {cmd: [true]}}", "agnet", "defaults 'agnet' is not a block.*known: agent"),
])
def test_defaults_block_errors_name_the_key(tmp_path, defaults, uses, error):
    f = tmp_path / "l.yaml"
    f.write_text(f"defaults: {defaults}\nprocesses:\n  - {{name: a, defaults: {uses}}}\n")
    with pytest.raises(LaunchError, match=error):
        load_launch_file(f)


def test_ctrl_c_to_the_launcher_command_stops_children(tmp_path):
    """The real command line: SIGINT to `python -m etcc_tools.launcher FILE` stops both children."""
    f = tmp_path / "l.yaml"
    pidfile = tmp_path / "pids"
    child = (f"import os, time\nopen({str(pidfile)!r}, 'a').write(str(os.getpid()) + '\\n')\n"
             "print('ready', flush=True)\nwhile True: time.sleep(0.1)")
    f.write_text(textwrap.dedent(f"""\
        processes:
          - name: one
            cmd: [{PY}, -c, {child!r}]
          - name: two
            cmd: [{PY}, -c, {child!r}]
        """))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    p = subprocess.Popen([PY, "-m", "etcc_tools.launcher", str(f)], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, env=env)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and (not pidfile.exists()
                                           or len(pidfile.read_text().split()) < 2):
        time.sleep(0.05)
    pids = [int(x) for x in pidfile.read_text().split()]
    assert len(pids) == 2 and all(_alive(x) for x in pids)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=20)
    assert p.returncode == 0, out.decode()
    assert b"stopping 2 process(es): SIGINT" in out
    assert not any(_alive(x) for x in pids)


@pytest.mark.ros
def test_shipped_launch_files_parse_and_name_real_executables():
    from etcc_tools.launcher import find_executable
    files = sorted((Path(__file__).resolve().parents[1] / "launch").glob("*.yaml"))
    assert files
    for f in files:
        specs, limit, env = load_launch_file(f)
        for s in specs:
            if s.run:
                assert Path(find_executable(*s.run)).is_file(), (f, s.name)


def test_add_starts_a_process_while_running_and_stops_it_with_the_rest():
    import threading
    out = io.StringIO()
    la = Launcher([ProcessSpec("a", cmd=SLEEPER)], time_limit=60, out=out)
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and "[a   ] up" not in out.getvalue():
        time.sleep(0.05)
    added = la.add(ProcessSpec("late_joiner", cmd=SLEEPER))
    with pytest.raises(LaunchError, match="exists"):
        la.add(ProcessSpec("late_joiner", cmd=SLEEPER))
    while time.monotonic() < deadline and "[late_joiner] up" not in out.getvalue():
        time.sleep(0.05)
    assert "[late_joiner] up" in out.getvalue() and _alive(added.popen.pid)
    la.request_stop("test done")
    th.join(30)
    assert not th.is_alive() and la.failed is None
    assert all(not _alive(p.popen.pid) for p in la.procs) and added in la.procs
    with pytest.raises(LaunchError, match="stopping"):
        la.add(ProcessSpec("too_late", cmd=SLEEPER))


@pytest.mark.parametrize("key,hint", [("time_limt", "time_limit"), ("evn", "env")])
def test_a_top_level_typo_is_an_error_naming_the_key(tmp_path, key, hint):
    f = tmp_path / "l.yaml"
    f.write_text(f"{key}: 5\nprocesses:\n- {{name: a, cmd: [true]}}\n")
    with pytest.raises(LaunchError, match=f"unknown key '{key}' \\(did you mean '{hint}'\\?\\)"):
        load_launch_file(f)
    p = subprocess.run([PY, "-m", "etcc_tools.launcher", str(f)], capture_output=True, text=True,
                       env=dict(os.environ,
                                PYTHONPATH=str(Path(__file__).parents[1] / "src" / "etcc_tools")))
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and key in p.stderr, \
        p.stderr


def test_children_get_default_sigint_even_when_the_launcher_ignores_it():
    """A launcher started with SIGINT ignored (a shell's background job, or a test run whose
    process ignores it) must not pass SIG_IGN on: its stop is SIGINT first (a full-suite run
    escalated to SIGTERM, -15, before children got the default action back)."""
    done = [PY, "-c", "import time; time.sleep(2.0)"]
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        la = Launcher([ProcessSpec("sim", cmd=done, required=True),
                       ProcessSpec("agent", cmd=SLEEPER)], time_limit=30, out=io.StringIO())
        assert la.run(install_signal_handlers=False) == 0
    finally:
        signal.signal(signal.SIGINT, old)
    assert la.procs[1].returncode == -signal.SIGINT, la.procs[1].returncode


def test_agents_without_key_or_auth_get_one_per_run_team_key(tmp_path):
    """docs/security.md: an agent_node given neither key_file nor auth gets the launch's per-run
    team key (one for all, 0600 in a 0700 folder, named in the output); one given either keeps
    it."""
    import stat

    from etcc_agent.core import auth

    own = tmp_path / "own.key"
    agent = ("etcc_agent", "agent_node")
    specs = [ProcessSpec("a1", run=agent, params={"robot": "tb3_1"}),
             ProcessSpec("a2", run=agent, params={"robot": "tb3_2"}),
             ProcessSpec("keyed", run=agent, params={"robot": "tb3_3", "key_file": str(own)}),
             ProcessSpec("plain", run=agent, params={"robot": "tb3_4", "auth": "none"}),
             ProcessSpec("args", run=agent, ros_args=["-p", "auth:=none"]),
             ProcessSpec("sim", run=("etcc_sim", "sim_node"), params={"robots": ["tb3_1"]})]
    la = Launcher(specs, time_limit=1, out=(out := io.StringIO()))
    assert "key_file" in specs[0].params, specs[0].params
    key = Path(specs[0].params["key_file"])
    assert specs[1].params["key_file"] == str(key)
    assert (stat.S_IMODE(key.stat().st_mode) == 0o600
            and stat.S_IMODE(key.parent.stat().st_mode) == 0o700)
    assert auth.load_key_file(key).key_for("tb3_1", "tb3_2") is not None
    assert f"per-run team key for the agents: {key}" in out.getvalue()
    assert specs[2].params["key_file"] == str(own)
    assert "key_file" not in specs[3].params and "key_file" not in specs[4].params
    assert "key_file" not in specs[5].params
    la._tmp.cleanup()       # (run() removes it at the end; this launch never runs)
