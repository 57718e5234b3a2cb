"""A process launcher for machines without `ros2 launch`.

Starts a set of processes (ROS nodes or any command), each in its own process group, prefixes and
streams their output, and stops them all cleanly:

- on Ctrl-C / SIGTERM to the launcher,
- when the time limit passes,
- when one of them fails (exits non-zero, or is killed by a signal): the launcher then exits
  non-zero and names it,
- when a process marked `required` exits with 0 (for instance the simulator at the end of its
  episode).

Stopping is SIGINT to every process group, then SIGTERM after `grace` seconds, then SIGKILL, so a
node that ignores SIGINT still goes. `Launcher.add(spec)` starts one more process while the
launch runs (a robot joining); it is supervised and stopped like the others. A launch file is YAML:

    time_limit: 60            # seconds, optional
    env: {ROS_DOMAIN_ID: "7"} # added to every process, optional
    processes:
      - name: sim
        run: [etcc_sim, sim_node]        # package + executable, found like `ros2 run`
        params: {task: rotation}         # ROS parameters, passed as a --params-file
        params_file: config/sim.yaml     # or an existing ROS parameter file (both may be given)
        ros_args: [-r, __ns:=/tb3_1]     # more --ros-args
        args: []                         # arguments before --ros-args
        required: true                   # stop everything when it exits 0
      - name: probe
        cmd: [python3, -c, "print('hi')"]  # a plain command instead of `run`
        on_exit: ignore                   # its exit, even non-zero, stops nothing

Processes alike (the agents) share a named block of ``defaults:``; a process names it and gives
what differs. ``params`` and ``env`` merge key by key (the process's value wins), every other key
the process gives replaces the block's:

    defaults:
      agent:                             # any process key but `name`
        run: [etcc_agent, agent_node]
        on_exit: ignore
        params: {task: rotation, policy: scripted, n_agents: 5}
    processes:
      - {name: tb3_1, defaults: agent, params: {robot: tb3_1}}
      - {name: tb3_2, defaults: agent, params: {robot: tb3_2, policy: idle}}

`on_exit: ignore` is what the simulation launch files give their agents: one agent dying (its
robot is then stopped by the simulator's command timeout, on a TurtleBot3 by cmd_watchdog) lets
the others go on, as robots leave and join (docs/safety.md); `on_exit: stop_on_failure` (the
default) stops everything instead, each agent sending zero on its way out. A key the launcher
does not know, at the top, in a process or in a defaults block, is an error naming it (exit 2).
"""
from __future__ import annotations

import copy
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, TextIO

import yaml

TOP_KEYS = ("time_limit", "env", "defaults", "processes")
MERGED_KEYS = ("params", "env")   # a process's value merges into its defaults block's


def _unknown(keys, known, where: str) -> str | None:
    import difflib
    bad = sorted(set(map(str, keys)) - set(known))
    if not bad:
        return None
    hints = [f"{k!r} (did you mean {m[0]!r}?)"
             if (m := difflib.get_close_matches(k, known, n=1)) else repr(k)
             for k in bad]
    return (f"{where}: unknown key{'s' if len(bad) > 1 else ''} {', '.join(hints)}; "
            f"known: {', '.join(known)}")



def _default_stop_signals() -> None:
    """In the child before exec: SIGINT and SIGTERM back to their default action. A launcher
    started in the background by a shell (``./etcc launch ... &``) or by a process that ignores
    SIGINT would otherwise pass SIG_IGN on, and a child Python then never sees the launcher's
    SIGINT (seen: a test suite whose process ignored SIGINT; the stop escalated to SIGTERM)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)

class LaunchError(Exception):
    """A launch description that cannot be started (bad file, unknown package, ...)."""


@dataclass
class ProcessSpec:
    name: str
    cmd: list[str] | None = None
    run: tuple[str, str] | None = None
    args: list[str] = field(default_factory=list)
    params: dict = field(default_factory=dict)
    params_file: str | None = None
    ros_args: list[str] = field(default_factory=list)
    env: dict = field(default_factory=dict)
    required: bool = False
    on_exit: str = "stop_on_failure"  # or "ignore"

    def __post_init__(self):
        if not self.name or not isinstance(self.name, str):
            raise LaunchError("every process needs a non-empty 'name'")
        if (self.cmd is None) == (self.run is None):
            raise LaunchError(f"process {self.name!r}: give exactly one of 'cmd' and 'run'")
        if self.on_exit not in ("stop_on_failure", "ignore"):
            raise LaunchError(f"process {self.name!r}: on_exit must be 'stop_on_failure' or "
                              "'ignore'")


def find_executable(package: str, executable: str) -> str:
    """Where `ros2 run package executable` would look: <prefix>/lib/<package>/<executable>."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_prefix
    except ImportError as e:  # pragma: no cover - only without the workspace
        raise LaunchError(f"cannot look up package {package!r}: {e}") from None
    try:
        prefix = get_package_prefix(package)
    except (PackageNotFoundError, ValueError):
        raise LaunchError(f"package {package!r} not found "
                          "(is the workspace built? ./etcc setup)") from None
    path = Path(prefix) / "lib" / package / executable
    if not (path.is_file() and os.access(path, os.X_OK)):
        raise LaunchError(f"package {package!r} has no executable {executable!r} "
                          f"(looked at {path})")
    return str(path)


def _defaults_blocks(doc: dict, path: Path) -> dict:
    """The file's ``defaults:`` blocks {name: process keys}, each key checked."""
    blocks = doc.get("defaults")
    if blocks is None:
        return {}
    if not isinstance(blocks, dict) or not all(isinstance(b, dict) for b in blocks.values()):
        raise LaunchError(f"{path}: defaults must map a name to process keys "
                          "(defaults: {agent: {run: [pkg, exe], params: {...}}})")
    known = [k for k in ProcessSpec.__dataclass_fields__ if k != "name"]
    for name, block in blocks.items():
        if why := _unknown(block, known, f"{path}: defaults.{name}"):
            raise LaunchError(why)
        for k in MERGED_KEYS:
            if k in block and not isinstance(block[k], dict):
                raise LaunchError(f"{path}: defaults.{name}.{k} must be a mapping")
    return blocks


def _with_defaults(p: dict, blocks: dict, where: str) -> dict:
    """Process keys ``p`` over the defaults block it names (a new dict; nothing shared)."""
    if "defaults" not in p:
        return copy.deepcopy(p)
    name = p["defaults"]
    if not isinstance(name, str) or name not in blocks:
        raise LaunchError(f"{where}: defaults {name!r} is not a block of the file's defaults "
                          f"(known: {', '.join(map(str, blocks)) or 'none'})")
    out = copy.deepcopy(blocks[name])
    for k, v in p.items():
        if k in MERGED_KEYS and isinstance(v, dict) and k in out:
            out[k] = {**out[k], **copy.deepcopy(v)}
        elif k != "defaults":
            out[k] = copy.deepcopy(v)
    return out


def load_launch_file(path: str | Path) -> tuple[list[ProcessSpec], float | None, dict]:
    """Read a launch YAML: (process specs, time limit or None, common env)."""
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as e:
        raise LaunchError(f"{path}: cannot read launch file: {e}") from None
    if isinstance(doc, dict) and (why := _unknown(doc, TOP_KEYS, str(path))):
        raise LaunchError(why)
    if (not isinstance(doc, dict) or not isinstance(doc.get("processes"), list)
            or not doc["processes"]):
        raise LaunchError(f"{path}: needs a non-empty 'processes' list")
    blocks = _defaults_blocks(doc, path)
    specs = []
    for i, p in enumerate(doc["processes"]):
        if not isinstance(p, dict):
            raise LaunchError(f"{path}: processes[{i}] is not a mapping")
        why = _unknown(p, [*ProcessSpec.__dataclass_fields__, "defaults"],
                       f"{path}: processes[{i}]")
        if why:
            raise LaunchError(why)
        p = _with_defaults(p, blocks, f"{path}: processes[{i}]")
        if "run" in p:
            if not (isinstance(p["run"], list) and len(p["run"]) == 2):
                raise LaunchError(f"{path}: processes[{i}].run must be [package, executable]")
            p["run"] = tuple(p["run"])
        try:
            specs.append(ProcessSpec(**p))
        except TypeError as e:
            raise LaunchError(f"{path}: processes[{i}]: {e}") from None
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise LaunchError(f"{path}: process names must be unique, got {names}")
    limit = doc.get("time_limit")
    if limit is not None and (not isinstance(limit, (int, float)) or limit <= 0):
        raise LaunchError(f"{path}: time_limit must be a positive number of seconds")
    if doc.get("env") is not None and not isinstance(doc["env"], dict):
        raise LaunchError(f"{path}: env must be a mapping of variable: value")
    env = {str(k): str(v) for k, v in (doc.get("env") or {}).items()}
    return specs, limit, env


class _Proc:
    def __init__(self, spec: ProcessSpec, argv: list[str], popen: subprocess.Popen):
        self.spec, self.argv, self.popen = spec, argv, popen
        self.reader: threading.Thread | None = None
        self.returncode: int | None = None


class Launcher:
    """Run ProcessSpecs until one of the stop conditions; `run()` returns the exit status."""

    def __init__(self, specs: list[ProcessSpec], time_limit: float | None = None,
                 env: dict | None = None, grace: float = 5.0, out: TextIO | None = None,
                 log_dir: str | Path | None = None):
        self.specs = specs
        self.time_limit = time_limit
        self.env = env or {}
        self.grace = grace
        self.out = out or sys.stdout
        self.log_dir = Path(log_dir) if log_dir else None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._stop_reason = ""
        self.procs: list[_Proc] = []
        self.failed: str | None = None
        self.stop_started: float | None = None   # time.monotonic() when stop_all began
        self.died: list[str] = []                # processes with on_exit: ignore that failed
        self._tmp = tempfile.TemporaryDirectory(prefix="etcc-launch-")
        self.width = max([len(s.name) for s in specs] + [4])
        self._run_key: Path | None = None
        for s in specs:
            self._team_key(s)

    def _team_key(self, spec: ProcessSpec) -> None:
        """An agent_node given neither `key_file` nor `auth` gets this launch's per-run team key,
        made in the launch's private temp dir (0700, file 0600) and removed at the end, so a
        simulated team signs its link traffic without key files to manage (docs/security.md)."""
        if spec.run != ("etcc_agent", "agent_node") or {"key_file", "auth"} & set(spec.params):
            return
        if any(str(a).startswith(("key_file:=", "auth:=")) for a in spec.ros_args):
            return
        if spec.params_file:
            try:
                text = Path(spec.params_file).read_text()
            except OSError:
                text = ""
            if "key_file" in text or "auth:" in text:
                return
        if self._run_key is None:
            from etcc_agent.core.auth import per_run_key
            self._run_key = per_run_key(self._tmp.name)
            self.say("launch", f"per-run team key for the agents: {self._run_key} "
                     "(removed at the end)")
        spec.params["key_file"] = str(self._run_key)

    # ---- output -------------------------------------------------------------------------
    def say(self, name: str, line: str) -> None:
        with self._lock:
            self.out.write(f"[{name:<{self.width}}] {line}\n")
            self.out.flush()

    def _pump(self, proc: _Proc) -> None:
        log = open(self.log_dir / f"{proc.spec.name}.log", "w") if self.log_dir else None
        try:
            for raw in iter(proc.popen.stdout.readline, b""):
                line = raw.decode(errors="replace").rstrip("\n")
                self.say(proc.spec.name, line)
                if log:
                    log.write(line + "\n")
        finally:
            if log:
                log.close()

    # ---- start ---------------------------------------------------------------------------
    def argv_for(self, spec: ProcessSpec) -> list[str]:
        argv = list(spec.cmd) if spec.cmd else [find_executable(*spec.run)]
        argv += [str(a) for a in spec.args]
        ros = []
        if spec.params_file:
            if not Path(spec.params_file).is_file():
                raise LaunchError(f"process {spec.name!r}: params_file {spec.params_file} "
                                  "not found")
            ros += ["--params-file", str(spec.params_file)]
        if spec.params:
            f = Path(self._tmp.name) / f"{spec.name}.params.yaml"
            f.write_text(yaml.safe_dump({"/**": {"ros__parameters": spec.params}}))
            ros += ["--params-file", str(f)]
        ros += [str(a) for a in spec.ros_args]
        if ros:
            argv += ["--ros-args", *ros]
        return argv

    def start(self) -> None:
        if self.log_dir:
            self.log_dir.mkdir(parents=True, exist_ok=True)
        argvs = [(s, self.argv_for(s)) for s in self.specs]  # resolve all before starting any
        for spec, argv in argvs:
            self._start_one(spec, argv)

    def add(self, spec: ProcessSpec) -> _Proc:
        """Start one more process while running (a robot joining); supervised like the others."""
        if self._stop.is_set():
            raise LaunchError(f"cannot add {spec.name!r}: the launch is stopping")
        if any(s.name == spec.name for s in self.specs):
            raise LaunchError(f"cannot add {spec.name!r}: a process of that name exists")
        self._team_key(spec)
        argv = self.argv_for(spec)
        self.specs.append(spec)
        self.width = max(self.width, len(spec.name))
        return self._start_one(spec, argv, added=True)

    def _start_one(self, spec: ProcessSpec, argv: list[str], added: bool = False) -> _Proc:
        env = dict(os.environ)
        env.update(self.env)
        env.update({str(k): str(v) for k, v in spec.env.items()})
        env.setdefault("PYTHONUNBUFFERED", "1")
        env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
        try:
            popen = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, env=env, start_new_session=True,
                                     preexec_fn=_default_stop_signals)
        except OSError as e:
            self.say("launch", f"cannot start {spec.name!r}: {e}")
            if not added:   # at start-up: nothing half-started is left running
                self.failed = spec.name
                self.stop_all(f"{spec.name} could not start")
            raise LaunchError(f"cannot start {spec.name!r}: {e}") from None
        proc = _Proc(spec, argv, popen)
        proc.reader = threading.Thread(target=self._pump, args=(proc,), daemon=True)
        proc.reader.start()
        self.procs.append(proc)
        self.say("launch", f"started {spec.name} (pid {popen.pid}): {' '.join(argv)}")
        return proc

    # ---- stop ----------------------------------------------------------------------------
    def request_stop(self, reason: str) -> None:
        if not self._stop.is_set():
            self._stop_reason = reason
            self._stop.set()

    def _signal_all(self, sig: int, procs) -> None:
        for p in procs:
            if p.popen.poll() is None:
                try:
                    os.killpg(p.popen.pid, sig)
                except ProcessLookupError:
                    pass

    def stop_all(self, reason: str) -> None:
        self.stop_started = time.monotonic()
        alive = [p for p in self.procs if p.popen.poll() is None]
        if alive:
            self.say("launch", f"stopping {len(alive)} process(es): {reason}")
        for sig, wait in ((signal.SIGINT, self.grace), (signal.SIGTERM, 2.0),
                          (signal.SIGKILL, 2.0)):
            alive = [p for p in alive if p.popen.poll() is None]
            if not alive:
                break
            if sig != signal.SIGINT:
                self.say("launch", f"{signal.Signals(sig).name} to "
                         + ", ".join(p.spec.name for p in alive))
            self._signal_all(sig, alive)
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline and any(p.popen.poll() is None for p in alive):
                time.sleep(0.02)
        for p in self.procs:
            p.returncode = p.popen.wait()
            if p.reader:
                p.reader.join(timeout=2.0)
        # also reap anything left in the groups (grandchildren of a killed shell, ...)
        for p in self.procs:
            try:
                os.killpg(p.popen.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass

    # ---- main loop -------------------------------------------------------------------------
    def run(self, install_signal_handlers: bool = True,
            on_tick: Callable[["Launcher"], None] | None = None) -> int:
        """Start, supervise, stop. Returns 0, or 1 when a process failed (self.failed names it)."""
        old = {}
        if install_signal_handlers and threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                old[sig] = signal.signal(
                    sig, lambda s, f: self.request_stop(signal.Signals(s).name))
        t0 = time.monotonic()
        try:
            self.start()
            while not self._stop.is_set():
                for p in self.procs:
                    rc = p.popen.poll()
                    if rc is None or p.returncode is not None:
                        continue
                    p.returncode = rc
                    if p.spec.on_exit == "ignore":
                        if rc != 0:
                            self.died.append(p.spec.name)
                            why = (f"signal {signal.Signals(-rc).name}" if rc < 0
                                   else f"exit code {rc}")
                            self.say("launch", f"{p.spec.name} failed ({why}); the others go on "
                                     "(on_exit: ignore)")
                        else:
                            self.say("launch", f"{p.spec.name} exited (0); ignored")
                    elif rc != 0:
                        self.failed = p.spec.name
                        why = f"signal {signal.Signals(-rc).name}" if rc < 0 else f"exit code {rc}"
                        self.say("launch", f"{p.spec.name} failed ({why})")
                        self.request_stop(f"{p.spec.name} failed")
                    elif p.spec.required:
                        self.say("launch", f"{p.spec.name} finished")
                        self.request_stop(f"{p.spec.name} finished")
                    else:
                        self.say("launch", f"{p.spec.name} exited (0)")
                if self.procs and all(p.returncode is not None for p in self.procs):
                    self.request_stop("every process has exited")
                if self.time_limit is not None and time.monotonic() - t0 >= self.time_limit:
                    self.request_stop(f"time limit of {self.time_limit:g} s")
                if on_tick:
                    on_tick(self)
                self._stop.wait(0.05)
            self.stop_all(self._stop_reason)
        except LaunchError:
            self.stop_all("launch error")
            raise
        finally:
            for sig, h in old.items():
                signal.signal(sig, h)
            self._tmp.cleanup()
        if self.failed:
            self.say("launch", f"FAILED: {self.failed}")
            return 1
        self.say("launch", f"done ({self._stop_reason})"
                 + (f"; went on without {', '.join(self.died)}" if self.died else ""))
        return 0


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="etcc launch", description=__doc__.split("\n\n")[0])
    ap.add_argument("file", help="launch YAML")
    ap.add_argument("--time-limit", type=float, help="seconds; overrides the file's")
    ap.add_argument("--grace", type=float, default=5.0, help="seconds between SIGINT and SIGTERM")
    ap.add_argument("--log-dir", help="also write each process's output to DIR/<name>.log")
    a = ap.parse_args(argv)
    try:
        specs, limit, env = load_launch_file(a.file)
        return Launcher(specs, a.time_limit or limit, env, a.grace, log_dir=a.log_dir).run()
    except LaunchError as e:
        print(f"etcc launch: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
