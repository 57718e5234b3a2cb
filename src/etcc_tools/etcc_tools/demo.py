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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc demo", description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", default="rotation:5,transport:2",
                    help="comma-separated task:N list (default rotation:5,transport:2)")
    ap.add_argument("--policy", help="policy for every task (default: <task>_ours, else scripted)")
    ap.add_argument("--seed", type=int, default=7, help="episode seed (default 7)")
    ap.add_argument("--out", help="output folder (default out/demo/<time>)")
    a = ap.parse_args(argv)
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    out = Path(a.out) if a.out else root / "out" / "demo" / time.strftime("%Y%m%d-%H%M%S")
    results, rc_all = [], 0
    for item in a.tasks.split(","):
        task, _, n = item.partition(":")
        n = int(n or 0) or (5 if task == "rotation" else 2)
        policy = pick_policy(task, a.policy)
        d = out / task
        d.mkdir(parents=True, exist_ok=True)
        print(f"\n=== {task}, N = {n}, driven by {policy}"
              + (" (scripted controller: no trained policy found)" if policy == "scripted" else " (trained policy)")
              + f", seed {a.seed} ===", flush=True)
        cfg = EpisodeConfig(task=task, n_agents=n, policy=policy, seed=a.seed, record=d / "bag",
                            agent_params={} if task == "rotation" else {"v_max": 0.4, "w_max": 2.0})
        rc, summaries = EpisodeRun(cfg, log_dir=d / "logs").run()
        if rc != 0 or not summaries:
            print(f"etcc demo: the {task} episode failed (exit {rc}); logs in {d / 'logs'}", file=sys.stderr)
            rc_all = 1
            continue
        from etcc_tools import analyze
        arc = analyze.main([str(d / "bag"), "--out", str(d)])
        results.append((task, n, policy, summaries[-1], d))
        rc_all |= int(arc != 0)
    print("\n=== summary ===")
    for task, n, policy, s, d in results:
        P = "n/a (never within 10 deg)" if s["P"] is None else f"{s['P']:.1f} s"
        err = (f"yaw error {s['error_yaw_deg']:.1f} deg, P = {P}" if task == "rotation"
               else f"position error {s['error_pos']:.3f} m")
        print(f"{task:9s} N={n} {policy:18s} success={s['success']}, {err} -> {d}")
    print(f"bags, metrics and figures: {out}")
    return rc_all
