"""`etcc demo`: the main job, on the real ROS graph.

For each of a rotation episode (N = 5) and a transport episode (N = 2): start the simulator, one
agent process per robot with the shipped policy (`policies/<task>_ours`; the scripted controller
when no trained policy is there, and the output says so), and the recorder; run the episode in
lockstep; then analyse the bag and print the metrics. Bags, metrics and figures stay under
`out/demo/<time>/<task>/` (printed at the end).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from etcc_tools.episode import EpisodeConfig, EpisodeRun


def pick_policy(task: str, wanted: str | None) -> str:
    if wanted:
        return wanted
    from etcc_agent.controller import ControllerError, resolve_policy
    try:
        resolve_policy(f"{task}_ours")
        return f"{task}_ours"
    except ControllerError:
        return "scripted"


class DemoError(Exception):
    """A wrong invocation: one line, before any process starts."""


def parse_tasks(text: str) -> list[tuple[str, int]]:
    """``"rotation:5,transport:2"`` -> ``[("rotation", 5), ("transport", 2)]``, each task file
    loaded and N checked against its range (DemoError naming the item and the problem)."""
    from etcc_agent.core.task import TASK_NAMES, TaskError, load_task

    items = []
    for item in [x.strip() for x in text.split(",")]:
        task, _, n = item.partition(":")
        if not task:
            raise DemoError(f"--tasks {text!r}: an empty item (expected task:N,task:N)")
        try:
            spec = load_task(task)
        except TaskError as e:
            msg = " ".join(str(e).split())
            if msg.startswith(f"task {task!r} not found"):
                msg = f"no such task (known: {', '.join(TASK_NAMES)}, or a task YAML path)"
            raise DemoError(f"--tasks {item}: {msg}") from None
        try:
            n = int(n) if n else spec.team.n_default
            spec.team.check_n(n)
        except ValueError as e:
            raise DemoError(f"--tasks {item}: N must be an integer in the task's range "
                            f"{spec.team.n_min}..{spec.team.n_max} "
                            f"({' '.join(str(e).split())})") from None
        items.append((task, n))
    return items


def _eta(done_work: float, left_work: float, secs: float) -> str:
    return f"about {secs / done_work * left_work:.0f} s" if done_work > 0 else "unknown"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc demo", description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", default="rotation:5,transport:2",
                    help="comma-separated task:N list (default rotation:5,transport:2)")
    ap.add_argument("--policy", help="policy for every task (default: <task>_ours, else scripted)")
    ap.add_argument("--seed", type=int, default=7, help="episode seed (default 7)")
    ap.add_argument("--out", help="output folder (default out/demo/<time>)")
    ap.add_argument("--force", action="store_true",
                    help="replace the bags already in --out (they are deleted)")
    a = ap.parse_args(argv)
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    out = Path(a.out) if a.out else root / "out" / "demo" / time.strftime("%Y%m%d-%H%M%S")
    try:
        tasks = parse_tasks(a.tasks)
        if a.policy and a.policy not in ("scripted", "idle"):
            from etcc_agent.controller import ControllerError, resolve_policy
            try:
                resolve_policy(a.policy)
            except ControllerError as e:
                raise DemoError(f"--policy {a.policy}: {' '.join(str(e).split())}") from None
        old = [out / t / "bag" for t, _ in tasks if (out / t / "bag").exists()]
        if old and not a.force:
            raise DemoError(f"--out {out} already holds bag(s) {', '.join(str(b) for b in old)}: "
                            "add --force to replace them, or give another --out")
    except DemoError as e:
        print(f"etcc demo: error: {e}", file=sys.stderr)
        return 2
    import shutil
    for b in old:
        shutil.rmtree(b)
    from etcc_agent.core.task import load_task
    works = [load_task(t).control.steps * n for t, n in tasks]   # agent-steps: the episode's cost
    results, rc_all, t_start = [], 0, time.time()
    for k, (task, n) in enumerate(tasks):
        policy = pick_policy(task, a.policy)
        d = out / task
        d.mkdir(parents=True, exist_ok=True)
        done = sum(works[:k])
        eta = ("" if k == 0 else
               f"; ETA {_eta(done, sum(works[k:]), time.time() - t_start)} for the rest")
        print(f"\n=== episode {k + 1} of {len(tasks)}: {task}, N = {n}, driven by {policy}"
              + (" (scripted controller: no trained policy found)" if policy == "scripted"
                 else " (trained policy)")
              + f", seed {a.seed}{eta} ===", flush=True)
        cfg = EpisodeConfig(task=task, n_agents=n, policy=policy, seed=a.seed, record=d / "bag",
                            agent_params={} if task == "rotation" else {"v_max": 0.4, "w_max": 2.0})
        rc, summaries = EpisodeRun(cfg, log_dir=d / "logs").run()
        if rc != 0 or not summaries:
            print(f"etcc demo: the {task} episode failed (exit {rc}); logs in {d / 'logs'}",
                  file=sys.stderr)
            rc_all = 1
            continue
        from etcc_tools import analyze
        arc = analyze.main([str(d / "bag"), "--out", str(d)])
        results.append((task, n, policy, summaries[-1], d))
        rc_all |= int(arc != 0)
    print(f"\n=== summary ({time.time() - t_start:.0f} s) ===")
    for task, n, policy, s, d in results:
        P = "n/a (never within 10 deg)" if s["P"] is None else f"{s['P']:.1f} s"
        err = (f"yaw error {s['error_yaw_deg']:.1f} deg, P = {P}" if task == "rotation"
               else f"position error {s['error_pos']:.3f} m")
        print(f"{task:9s} N={n} {policy:18s} success={s['success']}, {err} -> {d}")
    print(f"bags, metrics and figures: {out}")
    return rc_all
