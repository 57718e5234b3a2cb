"""What K = 2 does to each rotation scheme at N = 6..8: success when the team's graph is connected
and when it is split (issue 11's question about the paper's scalability result).

    source .venv/bin/activate && source install/setup.bash     # ./etcc's environment
    python benchmarks/k2_split.py [--trials 300] [--ns 6 7 8]

The rotation spawn puts each agent at one of two spots 2 m apart (the paper's), and the
symmetrised 2-nearest graph of 6-8 agents at two spots often has one component per spot. Per
trial the split is read from the *Full* scheme's run on the same world seed: Full's links are
always on, so its R_c (appendix) is 1 exactly when the graph stayed connected at every step.
Every scheme runs on the same seeds (evaluation seeds 10^9 + m, never trained on), so each
trial of Ours, Nocom and ETC is classed by the same spawn. Writes
benchmarks/k2_split.{json,md}.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_training.evaluate import run_trials

ROOT = Path(__file__).resolve().parents[1]
SCHEMES = ("full", "ours", "nocom", "etc")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--ns", type=int, nargs="*", default=[6, 7, 8])
    ap.add_argument("--policies", default=str(ROOT / "policies"))
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "k2_split"))
    a = ap.parse_args(argv)
    task = load_task("rotation")
    pols = {s: load_policy(Path(a.policies) / f"rotation_{s}") for s in SCHEMES}
    res = {"command": "python benchmarks/k2_split.py " + " ".join(argv or sys.argv[1:]),
           "trials": a.trials, "rows": []}
    t0 = time.perf_counter()
    for n in a.ns:
        runs = {s: run_trials(task, pols[s], s, n, a.trials)[0] for s in SCHEMES}
        split = runs["full"]["R_c"] < 1.0 - 1e-9
        for s in SCHEMES:
            ok = runs[s]["success"] > 0.5
            row = {"N": n, "scheme": s, "split_share": float(split.mean()),
                   "success": float(ok.mean()),
                   "success_connected": float(ok[~split].mean()) if (~split).any() else None,
                   "success_split": float(ok[split].mean()) if split.any() else None,
                   "n_connected": int((~split).sum()), "n_split": int(split.sum())}
            res["rows"].append(row)
            print(f"N={n} {s:6s} split {100 * row['split_share']:.0f} %: success "
                  f"{100 * row['success']:.1f} % (connected {row['success_connected']}, "
                  f"split {row['success_split']}) ({time.perf_counter() - t0:.0f} s)", flush=True)
    out = Path(a.out)
    out.with_suffix(".json").write_text(json.dumps(res, indent=2) + "\n")

    def pct(x):
        return "-" if x is None else f"{100 * x:.1f} %"
    lines = ["# K = 2 at N = 6..8: success on connected and split teams (rotation)", "",
             f"Command: `{res['command']}`; M = {a.trials} evaluation seeds per N (10^9 + m). "
             "A trial is *split* when Full's always-on 2-nearest graph was disconnected at some "
             "step (Full's R_c < 1) on that world seed; every scheme is classed by the same seed.",
             "", "| N | scheme | split share | success | on connected | on split |",
             "|---|---|---|---|---|---|"]
    for r in res["rows"]:
        lines.append(f"| {r['N']} | {r['scheme']} | {pct(r['split_share'])} | "
                     f"{pct(r['success'])} | {pct(r['success_connected'])} "
                     f"({r['n_connected']}) | {pct(r['success_split'])} ({r['n_split']}) |")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out.with_suffix('.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
