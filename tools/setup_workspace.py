#!/usr/bin/env python3
"""Idempotent set-up of the etcc workspace on a machine with only CPython.

Steps (each is skipped when its inputs have not changed since it last succeeded):
  1. venv      create .venv with this interpreter
  2. pip       install requirements.in, constrained to the exact versions of requirements.lock
  3. cmake-fix rewrite the manylinux build paths baked into the ROS wheels' CMake files
  4. colcon    build src/ with colcon (settings in colcon.meta / colcon defaults below)
  5. ray       only with `--with ray`: the optional extra requirements-ray.in, constrained to
               requirements-ray.lock and requirements.lock (for `etcc sweep --backend ray`)

A failing step prints one line `etcc setup: step '<name>' failed: <why>` (plus the log file to
read) and exits non-zero. Standard library only: it runs before the venv exists.
"""
from __future__ import annotations

import hashlib
import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv"
VPY = VENV / "bin" / "python"
STAMPS = VENV / ".etcc-setup.json"
LOGDIR = ROOT / "log" / "setup"


class StepFailed(Exception):
    def __init__(self, step: str, why: str, log: Path | None = None):
        super().__init__(why)
        self.step, self.why, self.log = step, why, log


def _digest(paths) -> str:
    h = hashlib.sha256()
    for p in sorted(paths):
        p = Path(p)
        h.update(str(p.relative_to(ROOT)).encode())
        h.update(p.read_bytes() if p.is_file() else b"<missing>")
    return h.hexdigest()


def _load_stamps() -> dict:
    try:
        return json.loads(STAMPS.read_text())
    except (OSError, ValueError):
        return {}


def _save_stamp(step: str, value: str) -> None:
    stamps = _load_stamps()
    stamps[step] = value
    STAMPS.write_text(json.dumps(stamps, indent=1))


def _run(step: str, cmd: list[str], env: dict | None = None, quiet: bool = True) -> None:
    LOGDIR.mkdir(parents=True, exist_ok=True)
    log = LOGDIR / f"{step}.log"
    with open(log, "w") as fh:
        fh.write("$ " + " ".join(cmd) + "\n")
        fh.flush()
        proc = subprocess.run(cmd, cwd=ROOT, env=env, stdout=fh if quiet else None,
                              stderr=subprocess.STDOUT if quiet else None)
    if proc.returncode != 0:
        text = log.read_text(errors="replace").splitlines()
        # the most telling line: pip's/CMake's error lines, else the last line
        why = next((ln.strip() for ln in reversed(text)
                    if re.search(r"error|not find|could not|no matching", ln, re.I)), None)
        why = why or (text[-1].strip() if text else f"exit code {proc.returncode}")
        raise StepFailed(step, f"{why[:300]} (exit {proc.returncode})", log)


def step_checks() -> None:
    if sys.version_info < (3, 10) or sys.version_info >= (3, 14):
        raise StepFailed("checks", f"Python {platform.python_version()} found; the ROS 2 Jazzy wheels "
                         "exist for CPython 3.10-3.13")
    if platform.machine() != "x86_64":
        raise StepFailed("checks", f"this is {platform.machine()}; the ROS 2 wheels exist for x86_64 "
                         "only: on a robot use a full ROS 2 Jazzy install and colcon build there "
                         "(docs/bringup.md)")


def step_venv() -> bool:
    if VPY.exists():
        return False
    _run("venv", [sys.executable, "-m", "venv", str(VENV)])
    return True


def step_pip() -> bool:
    key = _digest([ROOT / "requirements.in", ROOT / "requirements.lock"]) + sys.version
    if _load_stamps().get("pip") == key:
        return False
    _run("pip", [str(VPY), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                 "pip==25.3", "setuptools==79.0.1"])
    _run("pip", [str(VPY), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                 "-r", str(ROOT / "requirements.in"), "-c", str(ROOT / "requirements.lock")])
    _save_stamp("pip", key)
    _save_stamp("cmake-fix", "")  # a fresh install brings the unfixed files back
    return True


_BAD_INCLUDE = re.compile(r"/opt/python/cp3\d+-cp3\d+m?/include/python3\.\d+")
_BAD_NUMPY = re.compile(r"/opt/python/cp3\d+-cp3\d+m?/lib/python3\.\d+/site-packages/numpy/_core/include")


def step_cmake_fix() -> bool:
    """Point the wheels' exported CMake targets at this interpreter's headers and numpy."""
    if _load_stamps().get("cmake-fix") == "done":
        return False
    out = subprocess.run([str(VPY), "-c", "import sysconfig, numpy; print(sysconfig.get_paths()['include']);"
                          " print(numpy.get_include())"], capture_output=True, text=True)
    if out.returncode != 0:
        raise StepFailed("cmake-fix", "cannot ask the venv for its include dirs: " + out.stderr.strip()[-200:])
    py_inc, np_inc = out.stdout.split()
    changed = 0
    for f in (VENV / "share").rglob("*.cmake"):
        try:
            text = f.read_text()
        except (OSError, UnicodeDecodeError):
            continue
        new = _BAD_NUMPY.sub(np_inc, text)
        new = _BAD_INCLUDE.sub(py_inc, new)
        if new != text:
            f.write_text(new)
            changed += 1
    _save_stamp("cmake-fix", "done")
    print(f"  cmake-fix: rewrote build paths in {changed} CMake files")
    return True


def _ros_env() -> dict:
    env = dict(os.environ)
    prefix = str(VENV)
    env["VIRTUAL_ENV"] = prefix
    env["PATH"] = f"{VENV / 'bin'}:{env.get('PATH', '')}"
    env["AMENT_PREFIX_PATH"] = prefix
    env["CMAKE_PREFIX_PATH"] = prefix
    env.pop("PYTHONHOME", None)
    return env


def step_colcon() -> bool:
    inputs = [p for p in (ROOT / "src").rglob("*")
              if p.is_file() and "__pycache__" not in p.parts
              and (p.name in {"package.xml", "CMakeLists.txt", "setup.py", "setup.cfg"}
                   or p.suffix in {".msg", ".srv"}
                   or (p.parent.name == "resource"))]
    inputs.append(ROOT / "colcon.meta")
    key = _digest(inputs) + _load_stamps().get("pip", "")
    if _load_stamps().get("colcon") == key and (ROOT / "install" / "setup.bash").exists():
        return False
    _run("colcon", [str(VENV / "bin" / "colcon"), "--log-base", "log/colcon", "build",
                    "--base-paths", "src", "--symlink-install", "--metas", "colcon.meta",
                    "--event-handlers", "console_direct-", "console_cohesion-"],
         env=_ros_env())
    _save_stamp("colcon", key)
    return True


def step_extra(name: str):
    """Install the optional extra ``requirements-<name>.in`` (pinned by its own lock and the
    main lock); a no-op when its files have not changed since it last succeeded."""
    files = [ROOT / f"requirements-{name}.in", ROOT / f"requirements-{name}.lock"]

    def step() -> bool:
        key = _digest(files + [ROOT / "requirements.lock"]) + sys.version
        if _load_stamps().get(f"extra-{name}") == key:
            return False
        _run(name, [str(VPY), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                    "-r", str(files[0]), "-c", str(files[1]), "-c", str(ROOT / "requirements.lock")])
        _save_stamp(f"extra-{name}", key)
        return True
    return step


STEPS = [("checks", step_checks), ("venv", step_venv), ("pip", step_pip),
         ("cmake-fix", step_cmake_fix), ("colcon", step_colcon)]
EXTRAS = ("ray",)     # ./etcc setup --with NAME: requirements-NAME.in/.lock


USAGE = ("usage: ./etcc setup [--with ray]   (-h: this help; --with ray adds the optional Ray "
         "extra for `etcc sweep --backend ray`)")


def main(argv=None) -> int:
    argv = list(argv or [])
    if argv and argv[0] in ("-h", "--help"):
        print(USAGE + "\n\n" + __doc__.strip())
        return 0
    extras, rest = [], []
    while argv:
        a = argv.pop(0)
        if a == "--with" and argv:
            extras += [x for x in argv.pop(0).split(",") if x]
        elif a.startswith("--with="):
            extras += [x for x in a.split("=", 1)[1].split(",") if x]
        else:
            rest.append(a)
    bad = [x for x in extras if x not in EXTRAS]
    if rest or bad:
        what = (f"unknown argument(s) {' '.join(rest)}" if rest else
                f"unknown extra(s) {', '.join(bad)} for --with (known: {', '.join(EXTRAS)})")
        print(f"etcc setup: error: {what} (./etcc setup -h)", file=sys.stderr)
        return 2
    t0 = time.monotonic()
    for name, fn in STEPS + [(x, step_extra(x)) for x in dict.fromkeys(extras)]:
        t = time.monotonic()
        try:
            did = fn()
        except StepFailed as e:
            where = f" (log: {e.log.relative_to(ROOT)})" if e.log else ""
            print(f"etcc setup: step '{e.step}' failed: {e.why}{where}", file=sys.stderr)
            return 1
        except OSError as e:
            print(f"etcc setup: step '{name}' failed: {e}", file=sys.stderr)
            return 1
        if did:
            print(f"  {name}: done in {time.monotonic() - t:.1f} s")
    print(f"etcc setup: workspace ready in {time.monotonic() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
