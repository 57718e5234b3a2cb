"""A joint search over the transport teacher's gains (issue 10: the students' ceiling).

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/teacher_search.py --budget 160              # search, resumable (the log)
    python benchmarks/teacher_search.py --confirm 5               # the best 5 on fresh dev seeds

Every gain of ``TeacherParams`` was tuned one at a time (its docstring has the grids). This asks
whether a joint change of many of them finds a faster teacher: a (1 + 2) evolution strategy in
the normalised box ``SPACE``. Each generation perturbs 2..5 random coordinates of the incumbent
(Gaussian, sd 0.15 of the range) in two children; a child replaces the incumbent if it scores
higher on the same episodes. Score: mean success within 0.1 m at 15 s over ``CELLS`` (scheme x
payload condition) on the search seeds 1000..1199 (development seeds; the teacher's gains were
always chosen there). Two processes, one per child's cell.

Selecting the best of ~160 candidates on the same 1 200 episodes overfits them, so ``--confirm K``
runs the K best on fresh development seeds 1200..1599 (all five payload conditions and the three
schemes), and only the held-out seeds 0..199 (``python -m etcc_sim.teacher_eval --teacher-set
...``) say what a change is worth. Writes ``--log`` (one line per candidate, the search
log under ``runs/exp/``; a rerun resumes from it), and with ``--confirm`` ``<out>.json`` and ``.md``
(``benchmarks/teacher_search``).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

# name: (low, high)  -- a box around the shipped values, wide enough to leave them
SPACE = {
    "k_heading": (3.0, 8.0),
    "turn_deg": (60.0, 120.0),
    "hold_deg": (60.0, 120.0),
    "cone_deg": (10.0, 25.0),
    "steer_gain": (1.0, 4.0),
    "steer_max": (0.15, 0.4),
    "k_lateral": (1.0, 4.0),
    "far_dist": (0.05, 0.2),
    "turn_release_dist": (0.05, 0.2),
    "lateral": (0.07, 0.15),
    "turn_apex": (0.7, 0.95),
    "turn_base": (0.05, 0.25),
    "margin": (0.02, 0.08),
    "standoff": (0.07, 0.12),
    "brake_acc": (0.5, 0.95),
    "stop_dist": (0.005, 0.03),
    "v_min_push": (0.03, 0.12),
    "edge_hyst_deg": (30.0, 70.0),
    "steer_vel_gain": (-1.0, 0.0),
    "stuck_speed": (0.05, 0.2),       # only read with follow_partner_edge
    "partner_force": (1.0, 3.0),
    "talk_stuck_range": (0.0, 0.4),   # ours: lets the newcomer hear a stuck partner
}
FIXED = {"follow_partner_edge": True}       # the partner fix on: stuck_speed is searched
CELLS = [(s, c) for s in ("full", "ours") for c in ("nominal", "mass=1.3", "friction=1.3")]
SEARCH_SEEDS = list(range(1000, 1200))
CONFIRM_SEEDS = list(range(1200, 1600))
CONFIRM_CELLS = [(s, c) for s in ("full", "ours", "nocom")
                 for c in ("nominal", "mass=0.7", "mass=1.3", "friction=0.6", "friction=1.3")]


def _cell(args):
    """Success count of one (params, scheme, condition, seeds) cell; runs in a worker."""
    params, scheme, cond, seeds = args
    from etcc_agent.core.task import load_task
    from etcc_agent.core.teacher import TransportTeacher
    from etcc_sim.teacher_eval import rollout, scaled
    task = load_task("transport")
    tk = task if cond == "nominal" else scaled(task, cond)
    r = rollout(tk, TransportTeacher(tk, **params), scheme, seeds, tk.control.steps)
    return r["successes"], r["episodes"]


def to_params(x: np.ndarray) -> dict:
    out = dict(FIXED)
    for (k, (lo, hi)), u in zip(SPACE.items(), x):
        out[k] = round(lo + float(u) * (hi - lo), 4)
    return out


def from_params(p: dict) -> np.ndarray:
    return np.array([(min(max(p[k], lo), hi) - lo) / (hi - lo)
                     for k, (lo, hi) in SPACE.items()])


def evaluate(pool, cands: list[dict], cells, seeds) -> list[dict]:
    jobs = [(p, s, c, seeds) for p in cands for s, c in cells]
    res = list(pool.map(_cell, jobs))
    out = []
    for i, p in enumerate(cands):
        per = res[i * len(cells):(i + 1) * len(cells)]
        rates = {f"{s}/{c}": k / n for (s, c), (k, n) in zip(cells, per)}
        out.append({"params": p, "cells": rates, "score": float(np.mean(list(rates.values())))})
    return out


def _log(log: Path, rows: list, r: dict) -> None:
    """Keep candidate ``r``: in ``rows`` and as one line of the search log."""
    rows.append(r)
    with log.open("a") as f:
        f.write(json.dumps(r) + "\n")


def search(a) -> int:
    from etcc_agent.core.teacher import TeacherParams
    log = Path(a.log)
    rows = [json.loads(x) for x in log.read_text().splitlines()] if log.exists() else []
    rng = np.random.default_rng(a.seed + len(rows))
    base = {k: getattr(TeacherParams(), k) for k in SPACE}
    base["stuck_speed"] = 0.1
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.workers) as pool:
        if not rows:      # the shipped teacher and its drift/partner variant: the two starts
            starts = [{**FIXED, **base, "follow_partner_edge": False, "steer_vel_gain": 0.0},
                      {**FIXED, **base, "steer_vel_gain": -0.5}]
            for r in evaluate(pool, starts, CELLS, SEARCH_SEEDS):
                r.update(gen=0, accepted=True)
                _log(log, rows, r)
        while len(rows) < a.budget:
            inc = max((r for r in rows if r["accepted"]), key=lambda r: r["score"])
            x0 = from_params(inc["params"])
            kids = []
            for _ in range(2):
                x = x0.copy()
                idx = rng.choice(len(x), size=int(rng.integers(2, 6)), replace=False)
                x[idx] = np.clip(x[idx] + rng.normal(0, 0.15, len(idx)), 0, 1)
                kids.append(to_params(x))
            gen = max(r["gen"] for r in rows) + 1
            for r in evaluate(pool, kids, CELLS, SEARCH_SEEDS):
                r.update(gen=gen, accepted=r["score"] > inc["score"])
                _log(log, rows, r)
            best = max(rows, key=lambda r: r["score"])
            kid_scores = [round(r["score"], 4) for r in rows[-2:]]
            print(f"gen {gen}: {len(rows)} candidates, kids {kid_scores}, best "
                  f"{best['score']:.4f} ({time.perf_counter() - t0:.0f} s)", flush=True)
    return 0


def confirm(a) -> int:
    log = Path(a.log)
    rows = [json.loads(x) for x in log.read_text().splitlines()]
    top, seen = [], set()
    for r in sorted(rows, key=lambda r: -r["score"]):
        key = json.dumps(r["params"], sort_keys=True)
        if key not in seen:
            seen.add(key)
            top.append(r)
    top = top[:a.confirm]
    shipped = [r for r in rows if r["gen"] == 0]
    cands = shipped + [r for r in top if r not in shipped]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.workers) as pool:
        res = evaluate(pool, [r["params"] for r in cands], CONFIRM_CELLS, CONFIRM_SEEDS)
    for i, (r, c) in enumerate(zip(res, cands)):
        r["search_score"] = c["score"]
        r["start"] = c["gen"] == 0
        r["name"] = "start" if r["start"] else f"#{i}"
    out = {"command": "python benchmarks/teacher_search.py " + " ".join(sys.argv[1:]),
           "search_seeds": [SEARCH_SEEDS[0], SEARCH_SEEDS[-1]],
           "confirm_seeds": [CONFIRM_SEEDS[0], CONFIRM_SEEDS[-1]],
           "candidates_searched": len(rows), "results": res,
           "seconds": round(time.perf_counter() - t0)}
    Path(f"{a.out}.json").write_text(json.dumps(out, indent=2) + "\n")
    cols = [f"{s}/{c}" for s, c in CONFIRM_CELLS]
    md = ["# Transport teacher: a joint search over its gains", "",
          f"`{out['command']}`; {len(rows)} candidates searched on seeds 1000..1199 "
          f"({', '.join(f'{s} {c}' for s, c in CELLS)}), the best {a.confirm} and the two starts "
          f"run again on fresh development seeds 1200..1599 ({out['seconds']} s).", "",
          "Success within 0.1 m at 15 s [%]; *start*: the shipped teacher (first) and it with "
          "the partner and drift fixes (second).", "",
          "| candidate | search score | confirm mean | " + " | ".join(cols) + " |",
          "|---|---|---|" + "---|" * len(cols)]
    for r in res:
        md.append(f"| {r['name']} | {100 * r['search_score']:.1f} | {100 * r['score']:.1f} | "
                  + " | ".join(f"{100 * r['cells'][c]:.1f}" for c in cols) + " |")
    md += ["", "Parameters (only those that differ from `TeacherParams`' defaults):", ""]
    from etcc_agent.core.teacher import TeacherParams
    d = asdict(TeacherParams())
    for r in res:
        diff = {k: v for k, v in r["params"].items() if not (isinstance(d[k], float) and
                math.isclose(d[k], v, rel_tol=1e-3)) and d[k] != v}
        md.append(f"- {r['name']}: "
                  + (" ".join(f"{k}={v}" for k, v in diff.items()) or "(defaults)"))
    Path(f"{a.out}.md").write_text("\n".join(md) + "\n")
    print(f"wrote {a.out}.json and .md")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--log", default=str(ROOT / "runs" / "exp" / "teacher_search.jsonl"),
                    help="the search log (git-ignored; a rerun resumes from it)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "teacher_search"),
                    help="report stem of --confirm")
    ap.add_argument("--budget", type=int, default=160, help="candidates in all (log included)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--confirm", type=int, help="run the best K on fresh dev seeds, then stop")
    a = ap.parse_args(argv)
    return confirm(a) if a.confirm else search(a)


if __name__ == "__main__":
    sys.exit(main())
