"""Summarise trainer throughput runs (benchmarks/trainer_throughput_run.sh) into rows.

    python benchmarks/trainer_throughput_table.py RUNS_DIR NAME [NAME ...] [--json out.json]

Per run: the trainer's own session figures (summary.yaml: env steps/s and updates/s over the
session's wall time), the steady part (progress.csv, from the first batch after which updates
had started to the last: rates over wall time once warm-up phases are over), and the process's
CPU time (GNU time: user + sys, imports and the final export included), i.e. env steps and
updates per CPU-second, which a shared machine disturbs less than wall time.
"""
from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import yaml


def row(run: Path) -> dict:
    s = yaml.safe_load((run / "summary.yaml").read_text())
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    user, sys_, wall = (float(x) for x in (run / "cpu.txt").read_text().split())
    with open(run / "progress.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    ends = {}                                   # last row of each batch (same wall_s)
    for r in rows:
        ends[(int(r["env_steps"]), float(r["wall_s"]))] = r
    pts = sorted((int(r["env_steps"]), int(r["updates"]), float(r["wall_s"]))
                 for r in ends.values())
    warm = [p for p in pts if p[1] > 0]
    steady = {}
    if len(warm) >= 3:
        (e0, u0, w0), (e1, u1, w1) = warm[0], warm[-1]
        steady = {"from_wall_s": w0, "to_wall_s": w1,
                  "env_steps_per_s": round((e1 - e0) / (w1 - w0), 1),
                  "updates_per_s": round((u1 - u0) / (w1 - w0), 2)}
    cpu = user + sys_
    ses = s["session"]
    return {"run": run.name, "n_envs": cfg["n_envs"], "batch_size": cfg["batch_size"],
            "update_every": cfg["update_every"], "updates_per_round": cfg["updates_per_round"],
            "adam": cfg.get("adam", "single (HEAD: torch default)"),
            "replayed_per_env_step": round(cfg["batch_size"] * cfg["updates_per_round"]
                                           / (cfg["update_every"] * cfg["n_envs"]), 2),
            "episodes": s["episodes"], "env_steps": s["env_steps"],
            "updates": s["gradient_updates"], "session_s": ses["seconds"],
            "env_steps_per_s": ses["env_steps_per_s"], "updates_per_s": ses["updates_per_s"],
            "env_seconds": ses["env_seconds"], "update_seconds": ses["update_seconds"],
            "update_only_per_s": ses["update_only_per_s"], "steady": steady,
            "cpu_s": round(cpu, 1), "process_wall_s": wall,
            "env_steps_per_cpu_s": round(s["env_steps"] / cpu, 1),
            "updates_per_cpu_s": round(s["gradient_updates"] / cpu, 2),
            "replayed_per_cpu_s": round(s["gradient_updates"] * cfg["batch_size"] / cpu, 0),
            "cpu_share": round(cpu / wall, 2)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("names", nargs="+")
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    out = [row(Path(a.runs) / n) for n in a.names]
    for r in out:
        st = r["steady"]
        print(f"{r['run']:20s} env {r['env_steps_per_s']:7.1f}/s upd {r['updates_per_s']:6.2f}/s | "
              f"steady env {st.get('env_steps_per_s', float('nan')):7.1f}/s upd "
              f"{st.get('updates_per_s', float('nan')):6.2f}/s | per CPU-s env "
              f"{r['env_steps_per_cpu_s']:7.1f} upd {r['updates_per_cpu_s']:6.2f} | "
              f"cpu share {r['cpu_share']:.2f} | {r['env_steps']} steps {r['updates']} upd")
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
