"""Success of the transport teacher (``etcc_agent.core.teacher``) in the batched env, per scheme.

    python -m etcc_sim.teacher_eval                        # seeds 0..199, full and nocom, 150 steps
    python -m etcc_sim.teacher_eval --steps 150 300        # also the 30 s ceiling
    python -m etcc_sim.teacher_eval --seeds 1000:1100      # development seeds
    python -m etcc_sim.teacher_eval --teacher-set brake_acc=0.5   # a TeacherParams field changed
    python -m etcc_sim.teacher_eval --schemes full --conditions mass=0.7 mass=1.3 \
        friction=0.6 friction=1.3 --out benchmarks/teacher_transport_robustness

The teacher acts on each agent's own observation o_i and the goal only; the scheme decides what
its estimate c_i holds: ``full`` = the pair's mean force/torque (the partner is visible),
``nocom`` = its own. The gap between the two is what communication is worth to this rule.
Writes ``benchmarks/teacher_transport.json`` and ``.md`` (``--out`` changes the stem).

Seeds: the teacher's gains were chosen on seeds 1000..1099 (the development range, also of the
scripted controller); 0..199 are never tuned on here.
"""
from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TeacherParams, TransportTeacher, parse_overrides
from etcc_sim.env import BatchEnv
from etcc_sim.reports import report_paths

ROOT = Path(__file__).resolve().parents[3]


def _seeds(spec: str) -> list[int]:
    if ":" in spec:
        a, b = spec.split(":")
        return list(range(int(a), int(b)))
    return [int(x) for x in spec.split(",")]


def scaled(task, cond: str):
    """The task with one payload property scaled: ``mass=F`` (mass and moment x F) or
    ``friction=F`` (payload-floor friction x F)."""
    key, _, f = cond.partition("=")
    field = {"mass": "mass", "friction": "ground_friction"}.get(key)
    if field is None:
        raise ValueError(f"condition {cond!r}: use mass=F or friction=F")
    return task.with_payload_scaled(field, float(f))


def rollout(task, teacher, scheme: str, seeds, steps: int, batch: int = 50) -> dict:
    """Run the teacher on ``seeds``; per-episode final error, first arrival and talk rate."""
    final, first, talk, both, msgs = [], [], [], [], []
    for i in range(0, len(seeds), batch):
        ss = seeds[i:i + batch]
        env = BatchEnv(task, n_envs=len(ss), scheme=scheme)
        obs = env.reset(ss)
        st = env.state
        arrive = np.full(len(ss), np.nan)
        n_talk = np.zeros(len(ss))
        n_both = np.zeros(len(ss))
        n_msgs = np.zeros(len(ss))
        for t in range(steps):
            a = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
            n_talk += (a[..., 2] >= 0).mean(-1)
            obs, _, _, st = env.step(a)
            en = np.linalg.norm(st["e"][:, :2], axis=-1)
            arrive = np.where(np.isnan(arrive) & (en <= task.success.position_tol), (t + 1) *
                              task.control.dT, arrive)
            n_both += (np.linalg.norm(st["f"], axis=-1) > 1.0).all(-1)
            n_msgs += st["messages"]
        final += list(np.linalg.norm(st["e"][:, :2], axis=-1))
        first += list(arrive)
        talk += list(n_talk / steps)
        both += list(n_both / steps)
        msgs += list(n_msgs)
    final = np.array(final)
    ok = final <= task.success.position_tol
    return {"episodes": len(seeds), "successes": int(ok.sum()), "success_rate": float(ok.mean()),
            "final_error_median_m": float(np.median(final)),
            "final_error_mean_m": float(final.mean()),
            "first_arrival_median_s": float(np.nanmedian(first)) if np.isfinite(first).any()
            else None,
            "alpha_on_share": float(np.mean(talk)),
            "both_pushing_share": float(np.mean(both)),
            "C": float(np.mean(msgs)),
            "failed_seeds": [s for s, k in zip(seeds, ok) if not k]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m etcc_sim.teacher_eval", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--task", default="transport")
    ap.add_argument("--schemes", nargs="*", default=["full", "nocom"])
    ap.add_argument("--steps", type=int, nargs="*", help="horizons (default: the task's)")
    ap.add_argument("--seeds", default="0:200", help="'a:b' (range) or 'a,b,c' (default 0:200)")
    ap.add_argument("--out", help="output stem (default benchmarks/teacher_<task>)")
    ap.add_argument("--conditions", nargs="*", default=["nominal"],
                    help="payload conditions, each 'nominal', 'mass=F' or 'friction=F'")
    ap.add_argument("--teacher-set", nargs="+", default=[], metavar="FIELD=VALUE",
                    help="teacher parameters (TeacherParams fields), e.g. brake_acc=0.5")
    args = ap.parse_args(argv)
    try:
        task = load_task(args.task)
        over = parse_overrides(TeacherParams, args.teacher_set)
        teacher = TransportTeacher(task, **over)    # its params go into the report
        seeds = _seeds(args.seeds)
    except (OSError, ValueError) as e:
        print(f"teacher_eval: {e}", file=sys.stderr)
        return 2
    steps = args.steps or [task.control.steps]
    res = {"task": task.name, "seeds": [min(seeds), max(seeds)], "episodes": len(seeds),
           "criterion_m": task.success.position_tol, "params": teacher.p.__dict__, "results": []}
    t0 = time.perf_counter()
    try:
        tasks = {c: task if c == "nominal" else scaled(task, c) for c in args.conditions}
    except ValueError as e:
        print(f"teacher_eval: {e}", file=sys.stderr)
        return 2
    for (cond, tk), T, sch in ((c, T, s) for c in tasks.items() for T in steps
                               for s in args.schemes):
        r = rollout(tk, TransportTeacher(tk, **over), sch, seeds, T)
        r.update(scheme=sch, steps=T, condition=cond)
        res["results"].append(r)
        print(f"{cond:12s} {sch:6s} {T * task.control.dT:4.0f} s: {r['successes']}/"
              f"{r['episodes']} = {100 * r['success_rate']:.1f} %  median final error "
              f"{r['final_error_median_m']:.3f} m  ({time.perf_counter() - t0:.0f} s)", flush=True)
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    cmd = ("python -m etcc_sim.teacher_eval " + " ".join(argv if argv is not None
                                                          else sys.argv[1:])).strip()
    res.update(command=cmd, commit=commit, python=platform.python_version())
    stem = Path(args.out) if args.out else ROOT / "benchmarks" / f"teacher_{task.name}"
    stem.parent.mkdir(parents=True, exist_ok=True)
    json_path, md_path = report_paths(stem)
    json_path.write_text(json.dumps(res, indent=2) + "\n")
    lines = ["# Transport teacher (`core/teacher.py`), by scheme", "", f"Command: `{cmd}` "
             f"(commit {commit or '?'})", "",
             f"Success: final position error <= {task.success.position_tol} m; seeds "
             f"{res['seeds']} ({len(seeds)} episodes), never tuned on "
             "(gains chosen on 1000..1099).",
             "", "| condition | scheme | horizon [s] | success | median final error [m] | median "
             "first arrival [s] | alpha >= 0 share | both pushing share | C |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in res["results"]:
        fa = r["first_arrival_median_s"]
        horizon = r['steps'] * task.control.dT
        lines.append(f"| {r['condition']} | {r['scheme']} | {horizon:.0f} | {r['successes']}/"
                     f"{r['episodes']} = {100 * r['success_rate']:.1f} % | "
                     f"{r['final_error_median_m']:.3f} | {'-' if fa is None else f'{fa:.1f}'} | "
                     f"{r['alpha_on_share']:.2f} | {r['both_pushing_share']:.2f} | "
                     f"{r['C']:.0f} |")
    lines += ["", "full: c_i is the pair's mean (the partner is visible to the rule); nocom: c_i "
              "is the agent's own force/torque. alpha >= 0 share: the teacher's own trigger "
              "(near the payload, not yet pushing). C: estimates sent in an episode (rounds x "
              "links used, summed over its steps; `etcc evaluate`'s C for ours and full). "
              "condition: mass=F "
              "scales the payload's mass and moment, friction=F its floor friction.", ""]
    md_path.write_text("\n".join(lines))
    print(f"wrote {json_path} and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
