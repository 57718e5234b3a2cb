"""Paired A/B of the link topics' reliability (ETCC_LINK_QOS) in the lockstep benchmark episode.

    python benchmarks/link_qos_ab.py --ns 8 5 --pairs 4   (in the workspace: .venv and
                                                           install/setup.bash sourced)

For each N, alternates `reliable` and `best_effort` runs of
`etcc_tools.bench_graph.measure_episode(n, 150, seed=3)` (rotation, scripted, lockstep: what
`./etcc bench-graph --phases lockstep` runs) and prints speed [x real time] and CPU per agent
and period [ms] of each. Only the pairs' ratios mean much on a shared machine
(benchmarks/graph_bench.md, "2026-12-23").
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ns", type=int, nargs="+", default=[8, 5])
    ap.add_argument("--pairs", type=int, default=4)
    ap.add_argument("--steps", type=int, default=150)
    a = ap.parse_args(argv)
    from etcc_agent.topics import LINK_QOS_ENV
    from etcc_tools.bench_graph import measure_episode
    kept = os.environ.get(LINK_QOS_ENV)
    try:
        for n in a.ns:
            got = {"reliable": [], "best_effort": []}
            for _ in range(a.pairs):
                for q in got:
                    os.environ[LINK_QOS_ENV] = q      # EpisodeRun hands it to every process
                    r = measure_episode(n, a.steps, seed=3)
                    cpu = (r.get("cpu_ms_per_period") or {}).get("agent_mean")
                    got[q].append((r.get("speed_x_realtime"), cpu))
                    print(f"N = {n} {q:11s} {r.get('speed_x_realtime') or float('nan'):.2f}x  "
                          f"CPU per agent {cpu or float('nan'):.2f} ms", flush=True)
            for q, rows in got.items():
                sp = [s for s, _ in rows if s]
                print(f"N = {n} {q:11s} mean {statistics.mean(sp):.2f}x over {len(sp)} runs")
    finally:
        if kept is None:
            os.environ.pop(LINK_QOS_ENV, None)
        else:
            os.environ[LINK_QOS_ENV] = kept
    return 0


if __name__ == "__main__":
    sys.exit(main())
