"""Does training on randomised payloads keep transport students up off-nominal? (issue 10)

    source .venv/bin/activate && source install/setup.bash
    S=policies/sweeps
    python benchmarks/transport_randomize.py \
        --group rev0 $S/transport_dagger_rev0/transport_ours_s{0,1,2}/policy \
        --group v3 $S/transport_dagger_v3/transport_ours_s{0,1,2}/policy \
        --out benchmarks/transport_randomize

Every policy runs M episodes (default 300) at its training N under the nominal payload and under
the four fixed conditions of `etcc evaluate --robustness` (payload mass and moment x0.7 / x1.3,
floor friction x0.6 / x1.3; `evaluate.scaled_task`, randomisation off), on validation seeds:
run seed 99's range, episodes 1000.. (past the 100 DAgger validates on and the 100..299 of
`transport_stalls.py`; never the evaluation seeds, so choosing a sweep by this does not tune the
shipped evaluation). The same worlds for every policy and condition. Writes OUT.json and OUT.md:
success within 0.1 m per policy and condition, C (Eq. (C)) on the nominal worlds, and per group
the mean and standard deviation over its seeds. A difference of two 300-trial rates near 90 %
has a standard error of ~2.4 points.
`--workers 2` measures two policies at once (the same figures: each policy's worlds are fixed);
`--title` names the comparison in OUT.md.
"""
from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from report_io import write_report

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_training.evaluate import ROBUSTNESS, condition_label, run_trials, scaled_task
from etcc_training.train import git_commit, world_seed

SEED_BASE = world_seed(99, 1000)


def _conditions():
    conds = ROBUSTNESS["transport"]["conditions"]
    return [("nominal", None, None)] + [(condition_label("transport", f, x), f, x)
                                        for f, x in conds]


def measure(path: str, trials: int) -> dict:
    base = load_task("transport")
    pol = load_policy(path)
    n = int(pol.manifest.get("n_agents_trained") or base.team.n_default)
    out = {}
    for label, field, factor in _conditions():
        task = base.with_randomization(False) if field is None else scaled_task(base, field, factor)
        res, _ = run_trials(task, pol, pol.manifest["scheme"], n, trials, seed_base=SEED_BASE)
        out[label] = float(res["success"].mean())
        if field is None:                      # Eq. (C) on the nominal worlds (Full: 600)
            out["C_nominal"] = float(np.mean(res["C"]))
    return out


def _md(report: dict) -> str:
    labels = [c[0] for c in _conditions()]
    L = [f"# Transport students off-nominal: {report.get('title') or 'randomised training or not'}",
         "",
         f"`{report['command']}` at {report['git_commit']}, {report['trials']} episodes per "
         "policy and condition on validation seeds (run 99, episodes "
         f"{report['episodes'][0]}..{report['episodes'][1]}), {report['minutes']:.0f} min.", "",
         "Success within 0.1 m at 15 s [%], and C (Eq. (C), the nominal worlds' mean; "
         "Full's is 600):", "",
         "| group | policy | " + " | ".join(labels) + " | C nominal |",
         "|---" * (len(labels) + 3) + "|"]
    for g, rows in report["groups"].items():
        for path, r in rows.items():
            L.append(f"| {g} | `{path}` | " + " | ".join(f"{100 * r[k]:.1f}" for k in labels)
                     + f" | {r['C_nominal']:.0f} |")
        m = {k: np.array([r[k] for r in rows.values()]) for k in labels}
        cs = np.array([r["C_nominal"] for r in rows.values()])
        L.append(f"| **{g}** | mean +- sd over {len(rows)} | "
                 + " | ".join(f"**{100 * v.mean():.1f}** +- {100 * v.std():.1f}"
                              for v in m.values()) + f" | **{cs.mean():.0f}** +- {cs.std():.0f} |")
    return "\n".join(L) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--group", nargs="+", action="append", required=True,
                    metavar=("NAME", "POLICY"), help="a name and its policy directories")
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/transport_randomize"))
    ap.add_argument("--workers", type=int, default=1, help="policies measured at once")
    ap.add_argument("--title", default="", help="what the groups compare (OUT.md's title)")
    a = ap.parse_args(argv)
    t0 = time.time()
    jobs = []
    for name, *paths in a.group:
        if not paths:
            ap.error(f"--group {name}: no policy directories")
        jobs += [(name, p) for p in paths]
    groups = {name: {} for name, *_ in a.group}
    with ProcessPoolExecutor(max_workers=max(1, a.workers)) as pool:
        futs = [(name, p, pool.submit(measure, p, a.trials)) for name, p in jobs]
        for name, p, fut in futs:
            groups[name][p] = fut.result()
            print(f"{name} {p}: " + ", ".join(f"{k} {v:.0f}" if k == "C_nominal" else
                                              f"{k} {100 * v:.1f} %"
                                              for k, v in groups[name][p].items()), flush=True)
    commit = git_commit(Path(__file__).resolve().parents[1])[:7]
    report = {"command": "python benchmarks/transport_randomize.py "
                         + " ".join(f"--group {g} " + " ".join(r) for g, r in groups.items())
                         + f" --trials {a.trials}"
                         + (f" --title '{a.title}'" if a.title else ""),
              "git_commit": commit, "trials": a.trials, "title": a.title,
              "episodes": [SEED_BASE % 10**7, SEED_BASE % 10**7 + a.trials - 1],
              "minutes": (time.time() - t0) / 60, "groups": groups}
    write_report(a.out, report, _md(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
