"""Every way out stops the robot (issue 12), on real processes: agent_node subprocesses driven by a
stand-in pose source (tests/safety_rig.py), real signals, every cmd_vel recorded with its wall
time of arrival.

Bounds. The requirement is a zero cmd_vel within 0.3 s (0.25 s for a stale pose); `./etcc
reliability` measures it and benchmarks/reliability.md states it against that bound. These tests
assert BOUND + MARGIN with MARGIN = 0.45 s: on a loaded 2-core machine (training runs beside the
tests) one process may wait a scheduler slice or two (tens of ms each) and DDS delivery on top,
and a test that fails when the machine is busy proves nothing. The margin still separates the fix
from the bug: without it no zero arrives at all (SIGINT/SIGTERM: the context is gone before the
cleanup), or only after the ROS-time check that a frozen /clock never reaches (23.7 s measured).
"""
import signal
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import safety_rig as R  # noqa: E402

pytestmark = pytest.mark.ros
MARGIN = 0.45
# The agent judges staleness twice: stamps in ROS time (stale_after, 0.3 s, checked every 20 ms:
# zero after ~0.32-0.35 s, inside BOUND + MARGIN) and arrival on the wall clock (wall_stale_after,
# 0.2 s). To see the second, the one that meets 0.25 s and the only one a frozen clock reaches,
# the pose-loss tests move the first out of the window.
SLOW_ROS_CHECK = ("stale_after:=2.0",)
ROBOTS = ["tb3_1", "tb3_2"]


@pytest.fixture
def rig():
    procs = []

    class Rig:
        def feed(self, clock=False):
            self.feeder = R.start_feed(ROBOTS, clock=clock)
            procs.append(self.feeder)
            return self.feeder

        def agent(self, robot, sim_time=False, extra=()):
            p = R.start_agent(robot, sim_time, extra)
            procs.append(p)
            return p

    r = Rig()
    r.log = R.CmdLog(ROBOTS)
    yield r
    r.log.close()
    for p in procs:
        if p.poll() is None:
            p.kill()
            p.communicate()


def _driving(rig, robots):
    assert rig.log.wait_driving(robots, 90), {r: rig.log.p.cmd[r][-3:] for r in robots}
    rig.log.p.spin(1.0)
    assert all(rig.log.driving(r) for r in robots)
    # the probe's own pose readers too (agents read /mocap/frame and may drive before the probe's
    # per-body subscriptions have matched, on a loaded machine)
    assert rig.log.p.spin_until(lambda: all(rig.log.p.pose[r] for r in robots), 30), \
        {r: len(rig.log.p.pose[r]) for r in robots}


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_signal_sends_zero_three_times_and_exits_0(rig, sig):
    rig.feed()
    a = rig.agent("tb3_1")
    _driving(rig, ["tb3_1"])
    t0 = time.monotonic()
    a.send_signal(sig)
    rig.log.p.spin_until(lambda: a.poll() is not None, 20)   # record arrivals while it exits
    rc, out = R.stop(a, sig)
    rig.log.p.spin(0.5)
    zeros = rig.log.zeros_after("tb3_1", t0)
    assert rc == 0 and "Traceback" not in out, out[-2000:]
    assert len(zeros) >= 3, (rig.log.p.cmd["tb3_1"][-5:], out[-1500:])
    print(f"FIGURE {signal.Signals(sig).name} -> zero {zeros[0][0] - t0:.3f} s, {len(zeros)} zeros")
    assert zeros[0][0] - t0 < 0.3 + MARGIN, zeros[0][0] - t0
    assert rig.log.p.cmd["tb3_1"][-1][1:] == (0.0, 0.0)   # nothing non-zero after the zeros


def test_pose_source_killed_stops_every_agent(rig):
    """The simulator or the mocap bridge dies (SIGKILL): poses stop, on the wall clock."""
    f = rig.feed()
    for r in ROBOTS:
        rig.agent(r, extra=SLOW_ROS_CHECK)
    _driving(rig, ROBOTS)
    f.send_signal(signal.SIGKILL)
    f.wait()
    rig.log.p.spin(1.5)
    for r in ROBOTS:
        last_pose = rig.log.p.pose[r][-1][0]
        dt = rig.log.first_zero_after(r, last_pose)
        print(f"FIGURE pose source SIGKILLed: {r} last pose -> zero {dt} s")
        assert dt is not None and dt < 0.25 + MARGIN, (r, dt, rig.log.p.cmd[r][-4:])
        assert rig.log.p.cmd[r][-1][1:] == (0.0, 0.0)


def test_frozen_clock_stops_the_robot(rig):
    """Sim time: the pose source hangs (SIGSTOP: /clock and the poses freeze, the process and its
    DDS participant live on). Ages in ROS time never grow; the wall-clock check stops the robot.
    SIGCONT: the clock runs again and the agent drives again."""
    f = rig.feed(clock=True)
    rig.agent("tb3_1", sim_time=True)
    _driving(rig, ["tb3_1"])
    f.send_signal(signal.SIGSTOP)
    try:
        t_freeze = time.monotonic()
        rig.log.p.spin(1.5)
        last_pose = max(p[0] for p in rig.log.p.pose["tb3_1"] if p[0] <= t_freeze + 0.05)
        dt = rig.log.first_zero_after("tb3_1", last_pose)
        print(f"FIGURE frozen clock (SIGSTOP): last pose -> zero {dt} s")
        assert dt is not None and dt < 0.3 + MARGIN, (dt, rig.log.p.cmd["tb3_1"][-4:])
        assert rig.log.p.cmd["tb3_1"][-1][1:] == (0.0, 0.0)
    finally:
        f.send_signal(signal.SIGCONT)
    assert rig.log.p.spin_until(lambda: rig.log.driving("tb3_1"), 20), "did not resume"


def test_stale_own_pose_stops_the_robot_others_drive_on(rig):
    """The mocap loses tb3_1 (its pose no longer published; tb3_2's still is)."""
    f = rig.feed()
    for r in ROBOTS:
        rig.agent(r, extra=SLOW_ROS_CHECK)
    _driving(rig, ROBOTS)
    f.send_signal(signal.SIGUSR1)
    rig.log.p.spin(1.5)
    last_pose = rig.log.p.pose["tb3_1"][-1][0]
    dt = rig.log.first_zero_after("tb3_1", last_pose)
    print(f"FIGURE stale own pose: last pose -> zero {dt} s")
    assert dt is not None and dt < 0.25 + MARGIN, (dt, rig.log.p.cmd["tb3_1"][-4:])
    assert rig.log.p.cmd["tb3_1"][-1][1:] == (0.0, 0.0)
    assert rig.log.driving("tb3_2")


def test_launcher_time_limit_and_stop_send_zero(tmp_path):
    """The launcher's time limit (and so its stop after a failure, the same stop_all): SIGINT to
    every process; each agent's zero arrives within the bound of the launcher's stop."""
    import io
    import threading

    from etcc_tools.launcher import Launcher, ProcessSpec

    specs = [ProcessSpec("feed", cmd=[sys.executable, R.__file__, "feed", *ROBOTS])]
    for r in ROBOTS:
        a = R.agent_args(r, False)
        specs.append(ProcessSpec(r, cmd=a))
    log = R.CmdLog(ROBOTS)
    try:
        la = Launcher(specs, time_limit=600, out=io.StringIO())
        th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
        th.start()
        assert log.wait_driving(ROBOTS, 90), la.out.getvalue()[-3000:]
        log.p.spin(1.0)
        la.request_stop("test: time limit")        # what the time limit and a failure do
        log.p.spin_until(lambda: la.stop_started is not None, 5)
        t0 = la.stop_started
        log.p.spin(1.5)
        th.join(30)
        for r in ROBOTS:
            dt = log.first_zero_after(r, t0)
            print(f"FIGURE launcher stop: {r} stop -> zero {dt} s")
            assert dt is not None and dt < 0.3 + MARGIN, (r, dt, log.p.cmd[r][-4:],
                                                          la.out.getvalue()[-2000:])
            assert len(log.zeros_after(r, t0)) >= 3, (r, log.p.cmd[r][-5:],
                                                      la.out.getvalue()[-2000:])
        assert all(p.returncode == 0 for p in la.procs if p.spec.name in ROBOTS), \
            ([(p.spec.name, p.returncode) for p in la.procs], la.out.getvalue()[-3000:])
    finally:
        log.close()


def test_agents_have_their_own_node_names(rig):
    rig.feed()
    for r in ROBOTS:
        rig.agent(r)
    ok = rig.log.p.spin_until(lambda: {"etcc_agent_tb3_1", "etcc_agent_tb3_2"}
                              <= set(rig.log.p.node.get_node_names()), 30)
    assert ok, rig.log.p.node.get_node_names()
    assert "etcc_agent" not in rig.log.p.node.get_node_names()


def test_estop_command_reaches_every_agent_at_once(rig, tmp_path):
    """`./etcc estop on` talks to the launch's estop_node, whose /etcc/estop publisher every agent
    matched long ago: no DDS discovery on the way (a fresh publisher: 0.75-0.94 s)."""
    import os
    import subprocess

    from etcc_agent import estop

    sock = tmp_path / "estop.sock"
    env = dict(os.environ, ETCC_ESTOP_SOCKET=str(sock))
    node = subprocess.Popen([R.exe("etcc_agent", "estop_node")], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        rig.feed()
        for r in ROBOTS:
            rig.agent(r)
        _driving(rig, ROBOTS)
        cli = [sys.executable, "-m", "etcc_tools.cli", "estop"]
        figures = {}
        for how in ("command", "socket"):
            t0 = time.monotonic()
            if how == "command":       # what a person types, python start-up included
                p = subprocess.Popen(cli + ["on", "--socket", str(sock)], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
                rig.log.p.spin_until(lambda: p.poll() is not None, 30)   # record arrivals meanwhile
                p.stdout, p.stderr = p.communicate()
                assert p.returncode == 0 and "ok engaged subscribers=" in p.stdout, (p.stdout,
                                                                                      p.stderr)
            else:                      # the request itself
                assert estop.request("on", sock).startswith("ok engaged")
            rig.log.p.spin(1.0)
            dts = [rig.log.first_zero_after(r, t0) for r in ROBOTS]
            assert None not in dts, (how, p.stdout if how == "command" else "",
                                     {r: [(round(c[0] - t0, 3), c[1]) for c in rig.log.p.cmd[r]
                                          if c[0] > t0 - 0.3]
                                      for r in ROBOTS})
            figures[how] = max(dts)
            assert all(not rig.log.driving(r) for r in ROBOTS)
            assert estop.request("status", sock).startswith("ok engaged")
            p = subprocess.run(cli + ["off", "--socket", str(sock)], capture_output=True, text=True,
                               timeout=30)
            assert p.returncode == 0 and "ok released" in p.stdout, p.stdout
            assert rig.log.wait_driving(ROBOTS, 20), "not released"
        print(f"FIGURE estop: command -> every agent zero {figures['command']:.3f} s, "
              f"socket request -> every agent zero {figures['socket']:.3f} s")
        assert figures["socket"] < 0.3 + MARGIN, figures
        assert figures["command"] < 0.3 + 2 * MARGIN, figures   # + python start-up of the command
    finally:
        node.send_signal(signal.SIGINT)
        out, _ = node.communicate(timeout=20)
    assert node.returncode == 0 and "ENGAGED" in out and not sock.exists(), out[-2000:]
    # no estop_node: `status` says so (exit 1); `on` would fall back to a fresh publisher
    p = subprocess.run([sys.executable, "-m", "etcc_tools.cli", "estop", "status", "--socket",
                        str(sock)], capture_output=True, text=True, timeout=30)
    assert p.returncode == 1 and "no estop_node" in p.stderr, p.stderr


def test_second_estop_node_refuses_and_the_command_falls_back_without_one(rig, tmp_path):
    """docs/safety.md: a second estop_node on the same socket refuses to start (exit 2, one line)
    and leaves the first serving; with no estop_node, `./etcc estop on|off` publishes from a fresh
    publisher of its own (slow: DDS discovery) and still reaches every agent."""
    import os
    import subprocess

    from etcc_agent import estop

    sock = tmp_path / "estop.sock"
    env = dict(os.environ, ETCC_ESTOP_SOCKET=str(sock))
    first = subprocess.Popen([R.exe("etcc_agent", "estop_node")], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
    try:
        end = time.monotonic() + 60
        while time.monotonic() < end and not sock.exists():
            time.sleep(0.1)
        assert estop.request("status", sock).startswith("ok unset")
        second = subprocess.Popen([R.exe("etcc_agent", "estop_node")], env=env,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            _out, err = second.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            second.kill()
            _out, err = second.communicate()
            pytest.fail(f"a second estop_node on {sock} kept running: {err[-1500:]}")
        lines = [ln for ln in err.splitlines() if ln.startswith("estop_node:")]
        assert (second.returncode == 2 and len(lines) == 1
                and "another estop_node already serves" in lines[0]), err
        assert "Traceback" not in err
        assert estop.request("status", sock).startswith("ok unset"), \
            "the first one no longer serves"
    finally:
        rc, out = R.stop(first)
    assert rc == 0 and not sock.exists(), out[-2000:]

    rig.feed()
    for r in ROBOTS:
        rig.agent(r)
    _driving(rig, ROBOTS)
    cli = [sys.executable, "-m", "etcc_tools.cli", "estop"]
    t0 = time.monotonic()
    p = subprocess.Popen(cli + ["on", "--socket", str(sock), "--wait", "10"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    rig.log.p.spin_until(lambda: p.poll() is not None, 60)      # record arrivals meanwhile
    out, err = p.communicate()
    assert p.returncode == 0 and "from a fresh publisher" in err and "no estop_node" in err, \
        (out, err)
    rig.log.p.spin(1.0)
    assert all(rig.log.first_zero_after(r, t0) is not None for r in ROBOTS), \
        {r: rig.log.p.cmd[r][-3:] for r in ROBOTS}
    assert all(not rig.log.driving(r) for r in ROBOTS)
    p = subprocess.run(cli + ["off", "--socket", str(sock), "--wait", "10"], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 0 and "from a fresh publisher" in p.stderr, (p.stdout, p.stderr)
    assert rig.log.wait_driving(ROBOTS, 20), f"not released: {p.stderr.strip()[-300:]}"


def test_parameter_typo_is_an_error_unknown_parameter_a_warning():
    import subprocess
    try:
        p = subprocess.run(R.agent_args("tb3_1", False, ["polciy:=idle"]), capture_output=True,
                           text=True, timeout=60)
    except subprocess.TimeoutExpired as e:      # it started, running the default policy
        pytest.fail(f"the agent took the typo 'polciy' and ran on: {(e.stderr or b'')[-1500:]!r}")
    assert p.returncode == 2, (p.returncode, p.stderr[-1500:])
    err = [ln for ln in p.stderr.splitlines() if ln.startswith("agent_node:")]
    assert len(err) == 1 and "'polciy'" in err[0] and "did you mean 'policy'" in err[0], p.stderr
    assert "Traceback" not in p.stderr
    a = R.start_agent("tb3_1", False, ["no_such_knob:=3"])
    time.sleep(0.5)
    deadline = time.monotonic() + 60
    rc = None
    while time.monotonic() < deadline and rc is None:
        rc = a.poll()
        time.sleep(0.2)
        if rc is None and time.monotonic() > deadline - 55:   # running for 5 s: it started
            break
    rc, out = R.stop(a)
    assert rc == 0 and "unknown parameter 'no_such_knob' ignored" in out, out[-2000:]


def test_bridge_node_exits_0_on_ctrl_c(tmp_path):
    import subprocess
    robots = Path(__file__).parents[1] / "config" / "robots" / "sim_tb3x5.yaml"
    p = subprocess.Popen([R.exe("etcc_mocap_bridge", "bridge_node"), "--ros-args", "-p",
                          f"robots:={robots}"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(4.0)
    assert p.poll() is None, p.communicate()[0]
    rc, out = R.stop(p, signal.SIGINT)
    assert rc == 0 and "Traceback" not in out, out[-2000:]


def test_shipped_sim_launch_files_let_the_others_go_on():
    from etcc_tools.launcher import load_launch_file
    root = Path(__file__).parents[1] / "launch"
    for f in sorted(root.glob("*.yaml")):
        specs, _limit, _env = load_launch_file(f)
        agents = [s for s in specs if s.run == ("etcc_agent", "agent_node")]
        assert agents and any(s.run == ("etcc_agent", "estop_node") for s in specs), f
        want = "ignore" if f.name.startswith("sim_") else "stop_on_failure"
        assert all(s.on_exit == want for s in agents), (f, [(s.name, s.on_exit) for s in agents])


@pytest.mark.slow
def test_one_agent_dies_the_others_go_on(tmp_path):
    """launch/sim_rotation5.yaml cut to 3 robots (no recorder): tb3_2's agent is SIGKILLed; the
    launch goes on, the other agents keep driving, tb3_2's robot is stopped (the simulator's
    command timeout, as a TurtleBot3's cmd_watchdog would)."""
    import io
    import os
    import threading

    from etcc_tools.launcher import Launcher, load_launch_file

    specs, _limit, env = load_launch_file(Path(__file__).parents[1] / "launch"
                                          / "sim_rotation5.yaml")
    robots = ["tb3_1", "tb3_2", "tb3_3"]
    specs = [s for s in specs if s.name in ("sim", "estop", *robots)]
    for s in specs:
        if s.name == "sim":      # episodes 0: run until stopped (the lockstep runs 2-5x real
            # time, so the file's one 20 s episode can end before the kill and the 8 s after it)
            s.params.update(robots=robots, wait_for_recorder=False, episodes=0)
        elif s.name in robots:
            s.params.update(n_agents=3, auth="none")
    env = dict(env, ETCC_ESTOP_SOCKET=str(tmp_path / "estop.sock"))
    log = R.CmdLog(robots)
    la = Launcher(specs, time_limit=300, env=env, out=io.StringIO())
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    try:
        assert log.p.spin_until(lambda: log.p.agents_driving(robots), 120), \
            la.out.getvalue()[-3000:]
        log.p.spin(2.0)
        victim = next(p for p in la.procs if p.spec.name == "tb3_2")
        t_kill = time.monotonic()
        os.killpg(victim.popen.pid, signal.SIGKILL)
        log.p.spin(8.0)
        text = la.out.getvalue()
        assert "tb3_2 failed (signal SIGKILL); the others go on" in text, text[-3000:]
        assert th.is_alive() and la.stop_started is None, text[-3000:]
        for r in ("tb3_1", "tb3_3"):
            after = [t for t in log.p.tel[r] if t[0] > t_kill + 5.0]
            assert len(after) >= 5, (r, log.p.tel[r][-3:])
        # the simulator's command timeout stopped it (its twist may still move: others push it)
        assert "tb3_2: no cmd_vel for" in text and "robot stopped" in text, text[-3000:]
    finally:
        la.request_stop("test over")
        th.join(60)
        log.close()
    assert la.died == ["tb3_2"]
