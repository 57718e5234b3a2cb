"""Are a transport student's failures at 15 s stalls or late arrivals? Success against the horizon.

    source .venv/bin/activate && source install/setup.bash
    S=policies/sweeps/transport_ft_v4
    python benchmarks/transport_horizon.py $S/transport_{ours,full,nocom}_s{0,1,2}/policy \
        --out benchmarks/transport_horizon

Every policy, and its own teacher (`transport_overlap.teacher_of`: the parameters its manifest
records), runs 30 s from the same resets: the nominal payload and the two conditions of
`etcc evaluate --robustness` that the students miss (payload mass and moment x1.3, floor
friction x1.3; randomisation off), on validation seeds (run seed 99, episodes 1000..; never the
evaluation seeds). A trial counts as a success at horizon t when its position error at t is within
the task's tolerance (0.1 m), as if the episode ended at t; 15 s is the paper's horizon. Writes
OUT.json and OUT.md (per policy; per scheme the mean over its seeds).
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from report_io import write_report

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_sim.env import BatchEnv
from etcc_training.evaluate import ROBUSTNESS, condition_label, scaled_task
from etcc_training.train import git_commit, world_seed

HORIZONS_S = (10, 15, 20, 25, 30)
#: (key in OUT.json, field, factor): the nominal payload and `etcc evaluate --robustness`'s
#: transport conditions that make the push harder (factor > 1: mass x1.3, floor friction x1.3)
CONDITIONS = (("nominal", None, None),) + tuple(
    (f, f, x) for f, x in ROBUSTNESS["transport"]["conditions"] if x > 1)


def errors_at(task, seeds, scheme, act, horizons_s) -> np.ndarray:
    """Position error [len(horizons), B] of ``act`` at each horizon (seconds), one rollout."""
    dT = task.control.dT
    ks = [int(round(h / dT)) for h in horizons_s]
    env = BatchEnv(task, n_envs=len(seeds), scheme=scheme)
    obs = env.reset(seeds)
    st = env.state
    out = np.full((len(ks), len(seeds)), np.nan)
    for t in range(1, max(ks) + 1):
        obs, _, _, st = env.step(act(obs, st))
        if t in ks:
            out[ks.index(t)] = np.linalg.norm(st["e"][:, :2], axis=-1)
    return out


def measure(path: str, trials: int) -> dict:
    # benchmarks/ is on sys.path when run as a script
    from transport_overlap import policy_act, teacher_act, teacher_of
    base = load_task("transport")
    pol = load_policy(path)
    scheme = pol.manifest["scheme"]
    seeds = [world_seed(99, 1000 + i) for i in range(trials)]
    teacher = teacher_of(pol.manifest, base)    # the nominal task: told nothing of the scaling
    out = {"scheme": scheme}
    for label, field, factor in CONDITIONS:
        task = base.with_randomization(False) if field is None else scaled_task(base, field, factor)
        tol = task.success.position_tol
        e_s = errors_at(task, seeds, scheme, policy_act(pol), HORIZONS_S)
        e_t = errors_at(task, seeds, scheme, teacher_act(teacher), HORIZONS_S)
        out[label] = {"student": (e_s <= tol).mean(1).tolist(),
                      "teacher": (e_t <= tol).mean(1).tolist()}
    return out


def _md(rep: dict) -> str:
    hs = rep["horizons_s"]
    L = ["# Transport: success against the horizon, students and their teachers", "",
         f"`{rep['command']}` at {rep['git_commit']}, {rep['trials']} episodes per policy and "
         f"condition on validation seeds (run 99, episodes 1000..{999 + rep['trials']}), "
         f"{rep['minutes']:.0f} min.", "",
         "Within 0.1 m at each horizon [%] (15 s is the paper's; the student / its teacher):", "",
         "| policy | condition | " + " | ".join(f"{h} s" for h in hs) + " |",
         "|---" * (len(hs) + 2) + "|"]
    for path, r in rep["policies"].items():
        for label, field, factor in CONDITIONS:
            cell = r[label]
            L.append(f"| `{path}` | {_label(label, field, factor)} | " + " | ".join(
                f"{100 * s:.1f} / {100 * t:.1f}" for s, t in zip(cell["student"], cell["teacher"]))
                + " |")
    L += ["", "Mean over each scheme's policies (student / teacher) [%]:", "",
          "| scheme | condition | " + " | ".join(f"{h} s" for h in hs) + " |",
          "|---" * (len(hs) + 2) + "|"]
    for scheme in sorted({r["scheme"] for r in rep["policies"].values()}):
        rows = [r for r in rep["policies"].values() if r["scheme"] == scheme]
        for label, field, factor in CONDITIONS:
            s = np.mean([r[label]["student"] for r in rows], 0)
            t = np.mean([r[label]["teacher"] for r in rows], 0)
            L.append(f"| {scheme} ({len(rows)}) | {_label(label, field, factor)} | " + " | ".join(
                f"{100 * a:.1f} / {100 * b:.1f}" for a, b in zip(s, t)) + " |")
    return "\n".join(L) + "\n"


def _label(label: str, field, factor) -> str:
    return label if field is None else condition_label("transport", field, factor)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/transport_horizon"))
    a = ap.parse_args(argv)
    t0 = time.time()
    rep = {"command": "python benchmarks/transport_horizon.py " + " ".join(a.policies)
           + (f" --trials {a.trials}" if a.trials != 300 else "") + f" --out {a.out}",
           "git_commit": git_commit(Path(__file__).resolve().parents[1])[:7],
           "trials": a.trials, "horizons_s": list(HORIZONS_S),
           "policies": {}}
    for p in a.policies:
        rep["policies"][p] = measure(p, a.trials)
        print(p, {k: v for k, v in rep["policies"][p].items() if k != "scheme"}, flush=True)
    rep["minutes"] = (time.time() - t0) / 60
    write_report(a.out, rep, _md(rep))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
