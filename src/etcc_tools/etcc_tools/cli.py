"""The `etcc` command line. Each sub-command is a module's `main(argv) -> int`, imported lazily
so that `etcc launch` does not import torch and `etcc train` does not import rclpy.

What every command gets from here (whatever its module does):

* its argparse ``prog`` is ``etcc <command>`` (``sys.argv[0]`` is set before the call, so a parser
  without an explicit ``prog`` names itself that way too);
* a wrong invocation is ONE line, ``etcc <command>: error: <what> (etcc <command> -h: options)``,
  exit status 2 (argparse's usage block is left out);
* an exception that escapes the command (a missing file, a bad YAML, ...) is one line
  ``etcc <command>: error: <exception>`` and exit status 1; ``ETCC_TRACEBACK=1`` shows the
  traceback instead. Ctrl-C is one line and exit status 130.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys

# name -> (module:function, one-line help)
COMMANDS = {
    "test": ("etcc_tools.testrun:main", "run the test suite (what .ci/run runs)"),
    "demo": ("etcc_tools.demo:main",
             "the main job: simulator + agents + recorder, rotation and transport"),
    "launch": ("etcc_tools.launcher:main", "start the processes of a launch YAML"),
    "run": ("etcc_tools.runexe:main", "run one executable of a package, like `ros2 run`"),
    "analyze": ("etcc_tools.analyze:main", "metrics (E, C, P, R_c) and figures of a recorded bag"),
    "bag-repair": ("etcc_tools.bag:repair_main",
                   "recover a bag whose recorder was killed (no metadata.yaml)"),
    "bench-graph": ("etcc_tools.bench_graph:main",
                    "benchmark the ROS graph: compute time, latency, sim speed"),
    "keys": ("etcc_tools.keys:main",
             "make, rotate and inspect the team keys that sign link traffic (docs/security.md)"),
    "estop": ("etcc_agent.estop:main",
              "engage (on) / release (off) the e-stop of every agent at once"),
    "reliability": ("etcc_tools.reliability:main",
                    "safety figures + packet loss vs E/C/success: benchmarks/reliability.md"),
    "train": ("etcc_training.train:main",
              "train a policy with MADDPG (torch; see docs/training.md)"),
    "sweep": ("etcc_training.sweep:main",
              "a grid of training runs (task x scheme x seed), resumable, locally or on Ray"),
    "evaluate": ("etcc_training.evaluate:main",
                 "evaluate the shipped policies: report + figures in results/"),
    "estimator-eval": ("etcc_mocap_bridge.estimator_eval:main",
                       "contact-wrench estimator error vs the simulator, and its effect on the "
                       "policies"),
}


def usage() -> str:
    w = max(len(k) for k in COMMANDS)
    lines = ["usage: ./etcc <command> [args]   (./etcc <command> -h for its options)", "",
             f"  {'setup':<{w}}  create the venv, install pinned dependencies, build the workspace"]
    lines += [f"  {k:<{w}}  {h}" for k, (_, h) in COMMANDS.items()]
    return "\n".join(lines)


def _one_line_error(self, message):
    """argparse's error(), as one line naming the command and the problem."""
    self.exit(2, f"{self.prog}: error: {message} ({self.prog} -h: options)\n")


#: exceptions whose message already names the thing and the problem
_SELF_EXPLAINING = {"ValueError", "ConfigError", "TaskError", "PolicyError", "BagError",
                    "AnalysisError", "LaunchError", "ControllerError", "RobotsError"}


def _describe(exc: BaseException) -> str:
    lines = str(exc).strip().splitlines()
    text = lines[0] if lines else ""
    if isinstance(exc, FileNotFoundError) and exc.filename:
        return f"no such file: {exc.filename}"
    if isinstance(exc, OSError) and exc.filename:
        return f"{exc.filename}: {exc.strerror or text}"
    if type(exc).__name__ in _SELF_EXPLAINING and text:
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_command(name: str, rest: list[str]) -> int:
    """Run one sub-command with etcc's conventions (module docstring)."""
    prog = f"etcc {name}"
    argv0, error0 = sys.argv, argparse.ArgumentParser.error
    sys.argv = [prog, *rest]
    argparse.ArgumentParser.error = _one_line_error
    mod, fn = COMMANDS[name][0].split(":")
    try:
        return int(getattr(importlib.import_module(mod), fn)(rest) or 0)
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except SystemExit as e:      # argparse: -h (0) or a bad invocation (2)
        if e.code is None or isinstance(e.code, int):
            return int(e.code or 0)
        print(e.code, file=sys.stderr)
        return 1
    except Exception as exc:  # the safety net: one line, not a traceback
        if os.environ.get("ETCC_TRACEBACK"):
            raise
        print(f"{prog}: error: {_describe(exc)} (ETCC_TRACEBACK=1 for the traceback)",
              file=sys.stderr)
        return 1
    finally:
        sys.argv, argparse.ArgumentParser.error = argv0, error0


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("help", "-h", "--help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"etcc: unknown command {name!r} (./etcc help lists them)", file=sys.stderr)
        return 2
    return run_command(name, rest)


if __name__ == "__main__":
    sys.exit(main())
