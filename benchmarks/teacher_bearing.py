"""Where the transport teacher loses time: success and arrival by the goal's bearing in the
payload frame at the start of an episode.

    python benchmarks/teacher_bearing.py                       # dev seeds 1000..1399, ours
    python benchmarks/teacher_bearing.py --seeds 1000:1400 --scheme ours \
        --out benchmarks/teacher_bearing

The bearing is the goal direction from the payload's centroid, measured from the payload's +x
axis (towards the apex), folded to 0..180 deg. The pushing edges' inward normals point at 0 deg
(the base pushed towards the apex) and +-101.5 deg (the long edges); a push slides the payload
within about 20 deg of a normal (``TeacherParams.cone_deg``), so goals at 20..81.5 deg and past
121.5 deg need the payload turned or pushed in two legs. Writes OUT.json and OUT.md.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

BINS = [(0.0, 20.0), (20.0, 50.0), (50.0, 81.5), (81.5, 121.5), (121.5, 150.0), (150.0, 180.01)]


def rollout(task, scheme: str, seeds, steps: int, long_steps: int, batch: int = 50):
    """Per episode: |bearing| [deg], start distance [m], first arrival within the tolerance
    [s] (nan: none within ``long_steps``) and the error after ``steps``."""
    from etcc_agent.core.teacher import TransportTeacher
    from etcc_sim.env import BatchEnv
    teacher, tol, dT = TransportTeacher(task), task.success.position_tol, task.control.dT
    rows = []
    for i in range(0, len(seeds), batch):
        ss = seeds[i:i + batch]
        env = BatchEnv(task, n_envs=len(ss), scheme=scheme)
        obs = env.reset(ss)
        st = env.state
        d = st["goal_pos"] - st["payload_pos"]
        b = np.degrees(np.arctan2(d[:, 1], d[:, 0]) - st["payload_yaw"])
        b = np.abs((b + 180.0) % 360.0 - 180.0)
        d0 = np.linalg.norm(d, axis=-1)
        arrive, at_h = np.full(len(ss), np.nan), np.full(len(ss), np.nan)
        for t in range(long_steps):
            a = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
            obs, _, _, st = env.step(a)
            en = np.linalg.norm(st["e"][:, :2], axis=-1)
            arrive = np.where(np.isnan(arrive) & (en <= tol), (t + 1) * dT, arrive)
            if t + 1 == steps:
                at_h = en.copy()
        rows += [dict(seed=s, bearing=float(x), bearing_deg=round(float(x), 1),
                      d0_m=round(float(y), 3),
                      arrival_s=None if np.isnan(z) else round(float(z), 1),
                      error_at_horizon_m=round(float(w), 3))
                 for s, x, y, z, w in zip(ss, b, d0, arrive, at_h)]
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python benchmarks/teacher_bearing.py",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="1000:1400")
    ap.add_argument("--scheme", default="ours")
    ap.add_argument("--out", default="benchmarks/teacher_bearing")
    a = ap.parse_args(argv)
    # the seed syntax ('a:b' or 'a,b,c') of teacher_eval
    from etcc_agent.core.task import load_task
    from etcc_sim.teacher_eval import _seeds
    task = load_task("transport")
    steps = task.control.steps
    rows = rollout(task, a.scheme, _seeds(a.seeds), steps, 2 * steps)
    tol = task.success.position_tol
    table = []
    for lo, hi in BINS:
        sel = [r for r in rows if lo <= r["bearing"] < hi]     # binned unrounded
        if not sel:
            continue
        arr = np.array([np.nan if r["arrival_s"] is None else r["arrival_s"] for r in sel])
        table.append(dict(bearing=f"{lo:g}-{min(hi, 180):g}", episodes=len(sel),
                          success_pct=round(100.0 * float(np.mean(
                              [r["error_at_horizon_m"] <= tol for r in sel])), 1),
                          arrival_median_s=float(np.nanmedian(arr)) if np.isfinite(arr).any()
                          else None,
                          d0_mean_m=round(float(np.mean([r["d0_m"] for r in sel])), 3)))
    cmd = "python benchmarks/teacher_bearing.py " + " ".join(argv if argv is not None
                                                             else sys.argv[1:])
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    head = json.dumps(dict(command=cmd.strip(), scheme=a.scheme,
                           horizon_s=steps * task.control.dT, table=table), indent=1)
    # one line per episode: the file stays small and diffable
    body = ",\n".join(json.dumps({k: v for k, v in r.items() if k != "bearing"}) for r in rows)
    out.with_suffix(".json").write_text(head[:-2] + ',\n "episodes": [\n' + body + "\n ]\n}\n")
    lines = [f"# Transport teacher by the goal's bearing (scheme {a.scheme})", "",
             f"Command: `{cmd.strip()}`. Success: within {tol} m after {steps} steps; arrival: "
             f"first within {tol} m in {2 * steps} steps.", "",
             "| bearing [deg] | episodes | success | median arrival [s] | mean start "
             "distance [m] |",
             "|---|---|---|---|---|"]
    for r in table:
        arr = "-" if r["arrival_median_s"] is None else f"{r['arrival_median_s']:.1f}"
        lines.append(f"| {r['bearing']} | {r['episodes']} | {r['success_pct']:.1f} % | {arr} | "
                     f"{r['d0_mean_m']:.2f} |")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
