"""Rotation students before and after a MADDPG fine-tune (config/sweeps/rotation_ft.yaml).

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/rotation_finetune.py --group dagger policies/sweeps/rotation_dagger_mixn \
        --group ft runs/sweeps/rotation_ft --runs rotation_ours_s0 rotation_etc_s0 \
        --ns 3 5 8 --trials 300 --out benchmarks/rotation_finetune

Per group (a folder holding ``<run>/policy``), run and N: success (within 10 deg at T), E [deg],
Eq. (C), the estimates actually sent, R_c and P all (every trial, one that never settles
counted as 20 s), on validation seeds: world seeds ``world_seed(99, 1000 + m)`` (run seed 99's
range, which no training run uses and the evaluation's 10^9 + m never meets). Writes
``OUT.json`` and ``OUT.md``.
"""
from __future__ import annotations

import argparse
import json
import subprocess
from pathlib import Path

import numpy as np

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_sim.reports import report_paths
from etcc_training.evaluate import run_trials
from etcc_training.train import world_seed

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--group", nargs=2, action="append", metavar=("NAME", "DIR"), required=True)
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--ns", nargs="+", type=int, default=[3, 5, 8])
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    task = load_task("rotation")
    base = world_seed(99, 1000)
    rows = []
    for name, folder in a.group:
        for run in a.runs:
            pol = load_policy(Path(folder) / run / "policy")
            scheme = pol.manifest["scheme"]
            for n in a.ns:
                m, _ = run_trials(task, pol, scheme, n, a.trials, seed_base=base)
                row = {"group": name, "run": run, "scheme": scheme, "N": n,
                       **{k: float(np.nanmean(np.asarray(m[k], float)))
                          for k in ("success", "E_deg", "C", "messages", "R_c", "P_all")}}
                rows.append(row)
                print(json.dumps(row), flush=True)
    git = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                         capture_output=True, text=True).stdout.strip()
    cmd = "python benchmarks/rotation_finetune.py " + " ".join(
        [f"--group {g} {d}" for g, d in a.group] + ["--runs", *a.runs, "--ns", *map(str, a.ns),
                                                     "--trials", str(a.trials), "--out", a.out])
    js, md = report_paths(a.out)
    js.write_text(json.dumps({"command": cmd, "git": git, "rows": rows}, indent=1) + "\n")
    lines = ["# Rotation students before / after the fine-tune (validation seeds)", "",
             f"`{cmd}` (git {git}); {a.trials} trials per row on validation seeds "
             "`world_seed(99, 1000 + m)`.", "",
             "| group | run | N | success | E [deg] | C | sent | R_c | P all [s] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['group']} | {r['run']} | {r['N']} | {100 * r['success']:.1f} % | "
                     f"{r['E_deg']:.1f} | {r['C']:.0f} | {r['messages']:.0f} | {r['R_c']:.2f} | "
                     f"{r['P_all']:.2f} |")
    md.write_text("\n".join(lines) + "\n")
    print(f"wrote {js} and {md}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
