"""Success rate of the scripted controller (``etcc_agent.core.scripted``) in the pymunk world.

    python -m etcc_sim.scripted_eval                       # rotation, N = 3..8, seeds 0..49
    python -m etcc_sim.scripted_eval --task transport      # N = 2
    python -m etcc_sim.scripted_eval --seeds 1000:1100     # development seeds

Writes ``benchmarks/scripted_<task>.json`` and ``.md`` (``--out`` changes the stem). One episode
per (N, seed): ``World(task, N).reset(seed)``, then ``task.control.steps`` control periods with
every agent acting on its own observation. Success is the task's criterion at the last step
(rotation: ``|yaw error| <= 10 deg``; transport: position error ``<= 0.1 m``). Also reported:
the final error (median, mean, worst) and the paper's transport time P (time after which the yaw
error stays within 10 deg) over the successful episodes.

Seeds 0..49 are the evaluation seeds; the controller was developed on seeds from 1000 on.
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from etcc_agent.core import metrics
from etcc_agent.core.scripted import ScriptedController
from etcc_agent.core.task import load_task
from etcc_sim.physics import World

ROOT = Path(__file__).resolve().parents[3]


def _seeds(spec: str) -> list[int]:
    if ":" in spec:
        a, b = spec.split(":")
        return list(range(int(a), int(b)))
    return [int(x) for x in spec.split(",")]


def run_episode(world: World, ctl: ScriptedController, seed: int) -> dict:
    """One episode; returns final error, success and the error history."""
    task = world.task
    s = world.reset(seed)
    errs = []
    for _ in range(task.control.steps):
        a = ctl.act(s.payload_pos, s.payload_yaw, s.goal_pos, s.goal_yaw, s.agent_pos,
                    s.agent_yaw)
        s = world.step(a[:, :2])
        errs.append(s.error())
    errs = np.array(errs)
    e = errs[-1]
    return {"seed": seed, "success": bool(task.success.check(e)), "e": e.tolist(),
            "yaw_err_deg": math.degrees(abs(e[2])), "pos_err": float(np.hypot(e[0], e[1])),
            "P": float(metrics.transport_time(errs[:, 2], task.control.dT))
            if task.goal.track_yaw else float("nan")}


def evaluate(task_name: str, ns, seeds) -> dict:
    task = load_task(task_name)
    ctl = ScriptedController(task)
    out = {"task": task.name, "task_file": str(Path(task.path).resolve().relative_to(ROOT))
           if Path(task.path).resolve().is_relative_to(ROOT) else task.path,
           "criterion": ("|yaw error| <= %.1f deg at the last step" % math.degrees(task.success.yaw_tol))
           if task.success.yaw_tol else ("position error <= %.2f m at the last step"
                                         % task.success.position_tol),
           "seeds": [min(seeds), max(seeds)] if seeds == list(range(min(seeds), max(seeds) + 1))
           else seeds,
           "episodes_per_n": len(seeds), "steps": task.control.steps,
           "params": ctl.p.__dict__, "results": {}}
    for n in ns:
        w = World(task, n_agents=n, seed=0)
        t0 = time.perf_counter()
        eps = [run_episode(w, ctl, s) for s in seeds]
        wall = time.perf_counter() - t0
        ok = [e for e in eps if e["success"]]
        key = "yaw_err_deg" if task.goal.track_yaw else "pos_err"
        fe = np.array([e[key] for e in eps])
        P = np.array([e["P"] for e in ok]) if ok else np.array([np.nan])
        out["results"][str(n)] = {
            "n_agents": n, "episodes": len(eps), "successes": len(ok),
            "success_rate": len(ok) / len(eps),
            f"final_{key}_median": float(np.median(fe)), f"final_{key}_mean": float(fe.mean()),
            f"final_{key}_max": float(fe.max()),
            "transport_time_P_mean_s": float(np.nanmean(P)) if np.isfinite(P).any() else None,
            "failed_seeds": [e["seed"] for e in eps if not e["success"]],
            "wall_s": round(wall, 2)}
        r = out["results"][str(n)]
        print(f"N={n}: {r['successes']}/{r['episodes']} = {100 * r['success_rate']:.0f} %  "
              f"median final {key} {r[f'final_{key}_median']:.3g}  failed {r['failed_seeds']}",
              flush=True)
    return out


def _markdown(res: dict, cmd: str) -> str:
    task = res["task"]
    key = "yaw_err_deg" if "yaw" in res["criterion"] else "pos_err"
    unit = "deg" if key == "yaw_err_deg" else "m"
    lines = [f"# Scripted controller on the {task} task", "",
             f"Command: `{cmd}`", "",
             f"Success: {res['criterion']}; {res['episodes_per_n']} episodes per N "
             f"(seeds {res['seeds']}), {res['steps']} control steps each; task file "
             f"`{res['task_file']}`. The controller (`etcc_agent/core/scripted.py`) was developed "
             "on seeds >= 1000, never on these.", "",
             f"| N | success | rate | median final error [{unit}] | worst [{unit}] | mean P [s] | failed seeds |",
             "|---|---|---|---|---|---|---|"]
    for n, r in res["results"].items():
        P = r["transport_time_P_mean_s"]
        lines.append(f"| {n} | {r['successes']}/{r['episodes']} | {100 * r['success_rate']:.0f} % | "
                     f"{r[f'final_{key}_median']:.3g} | {r[f'final_{key}_max']:.3g} | "
                     f"{'-' if P is None else f'{P:.1f}'} | "
                     f"{', '.join(map(str, r['failed_seeds'])) or '-'} |")
    lines += ["", "P: the paper's transport time, the time after which the yaw error stays within "
              "10 deg, averaged over the successful episodes.", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--task", default="rotation")
    ap.add_argument("--n", type=int, nargs="*", help="agent counts (default: the task's range)")
    ap.add_argument("--seeds", default="0:50", help="'a:b' (range) or 'a,b,c' (default 0:50)")
    ap.add_argument("--out", help="output stem (default benchmarks/scripted_<task>)")
    args = ap.parse_args(argv)
    task = load_task(args.task)
    ns = args.n or list(range(task.team.n_min, task.team.n_max + 1))
    seeds = _seeds(args.seeds)
    res = evaluate(args.task, ns, seeds)
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    cmd = "python -m etcc_sim.scripted_eval " + " ".join(argv if argv is not None else sys.argv[1:])
    res.update(command=cmd.strip(), commit=commit, python=platform.python_version())
    stem = Path(args.out) if args.out else ROOT / "benchmarks" / f"scripted_{task.name}"
    stem.parent.mkdir(parents=True, exist_ok=True)
    stem.with_suffix(".json").write_text(json.dumps(res, indent=2) + "\n")
    stem.with_suffix(".md").write_text(_markdown(res, cmd.strip()))
    print(f"wrote {stem.with_suffix('.json')} and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
