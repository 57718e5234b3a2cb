"""The `etcc` command line. Each sub-command is a module's `main(argv) -> int`, imported lazily
so that `etcc launch` does not import torch and `etcc train` does not import rclpy."""
from __future__ import annotations

import importlib
import sys

# name -> (module:function, one-line help)
COMMANDS = {
    "test": ("etcc_tools.testrun:main", "run the test suite (what .ci/run runs)"),
    "demo": ("etcc_tools.demo:main", "the main job: simulator + agents + recorder, rotation and transport"),
    "launch": ("etcc_tools.launcher:main", "start the processes of a launch YAML"),
    "run": ("etcc_tools.runexe:main", "run one executable of a package, like `ros2 run`"),
    "analyze": ("etcc_tools.analyze:main", "metrics (E, C, P, R_c) and figures of a recorded bag"),
    "bag-repair": ("etcc_tools.bag:repair_main", "recover a bag whose recorder was killed (no metadata.yaml)"),
    "bench-graph": ("etcc_tools.bench_graph:main", "benchmark the ROS graph: compute time, latency, sim speed"),
    "reliability": ("etcc_tools.reliability:main", "safety figures + packet loss vs E/C/success: benchmarks/reliability.md"),
    "train": ("etcc_agent.training.train:main", "train a policy with MADDPG (torch; see docs/training.md)"),
    "evaluate": ("etcc_agent.training.evaluate:main", "evaluate the shipped policies: report + figures in results/"),
    "estimator-eval": ("etcc_mocap_bridge.estimator_eval:main", "contact-wrench estimator error vs the simulator, and its effect on the policies"),
}


def usage() -> str:
    w = max(len(k) for k in COMMANDS)
    lines = ["usage: ./etcc <command> [args]   (./etcc <command> -h for its options)", "",
             f"  {'setup':<{w}}  create the venv, install pinned dependencies, build the workspace"]
    lines += [f"  {k:<{w}}  {h}" for k, (_, h) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("help", "-h", "--help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"etcc: unknown command {name!r}\n\n{usage()}", file=sys.stderr)
        return 2
    mod, fn = COMMANDS[name][0].split(":")
    return int(getattr(importlib.import_module(mod), fn)(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
