"""Paired A/B of the lockstep episode: another tree's agent, simulator and tools against this one.

    source .venv/bin/activate && source install/setup.bash
    mkdir /tmp/old && git archive <commit> src | tar -x -C /tmp/old
    python benchmarks/lockstep_ab.py --old /tmp/old --pairs 4 --n 8 --steps 200

Each pair runs ``etcc_tools.bench_graph.measure_episode(n, steps, seed=3)`` (lockstep, rotation,
the scripted controller: what ``./etcc bench-graph --phases lockstep`` runs) twice, in a fresh
process each time: first with ``--old``'s ``src/etcc_{agent,sim,tools}`` first on PYTHONPATH (the
launched agents and simulator inherit it), then with this tree. ``--old-packages`` picks which of
the three come from the old tree (e.g. ``etcc_tools`` alone: the old probe around the new
agents). On a shared machine only the pairs mean something, not the level: run it with nothing
else running. Stdout only: one line per run and the means.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

_RUN = """
import json, sys, time
from etcc_tools.bench_graph import measure_episode
t0 = time.process_time()
r = measure_episode({n}, {steps}, seed=3)
cpu = r.get("cpu_ms_per_period") or {{}}
print("RESULT " + json.dumps({{"speed": r.get("speed_x_realtime"),
      "agent_ms": cpu.get("agent_mean"),
      "sim_ms": cpu.get("sim"), "probe_cpu_s": time.process_time() - t0,
      "period_p50_ms": (r.get("period_wall") or {{}}).get("p50_ms"),
      "one_sided": r["links"].get("one_sided"), "missed": r["links"].get("missed_total")}}))
"""


def _one(code: str, env: dict) -> dict:
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=900)
    for line in out.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    raise RuntimeError(f"no result (rc {out.returncode}): {out.stderr[-2000:]}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True, help="a tree with src/etcc_agent, etcc_sim, etcc_tools")
    ap.add_argument("--old-packages", nargs="+", default=["etcc_agent", "etcc_sim", "etcc_tools"])
    ap.add_argument("--pairs", type=int, default=4)
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--steps", type=int, default=200)
    a = ap.parse_args(argv)
    for pkg in a.old_packages:
        if not os.path.isdir(os.path.join(a.old, "src", pkg, pkg)):
            ap.error(f"--old {a.old}: no src/{pkg}/{pkg}")
    code = _RUN.format(n=a.n, steps=a.steps)
    new_env = dict(os.environ)
    old_env = dict(os.environ)
    old_env["PYTHONPATH"] = os.pathsep.join(
        [os.path.join(a.old, "src", p) for p in a.old_packages]
        + [os.environ.get("PYTHONPATH", "")])
    runs = {"old": [], "new": []}
    for k in range(a.pairs):
        for name, env in (("old", old_env), ("new", new_env)):
            r = _one(code, env)
            runs[name].append(r)
            print(f"pair {k + 1} {name}: speed {r['speed']:.2f}x, CPU per period agent "
                  f"{r['agent_ms']:.2f} ms, simulator {r['sim_ms']:.2f} ms, probe CPU "
                  f"{r['probe_cpu_s']:.2f} s, one-sided {r['one_sided']}, missed {r['missed']}",
                  flush=True)
            time.sleep(1.0)
    for name, rs in runs.items():
        sp = [r["speed"] for r in rs]
        print(f"{name}: speed {min(sp):.2f}-{max(sp):.2f}x, mean {sum(sp) / len(sp):.2f}")
    wins = sum(n["speed"] > o["speed"] for o, n in zip(runs["old"], runs["new"]))
    print(f"new faster in {wins} of {a.pairs} pairs")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
