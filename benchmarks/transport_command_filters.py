"""How much of a transport student's miss is yaw-rate chatter? The students behind a command filter.

    source .venv/bin/activate && source install/setup.bash
    S=policies/sweeps/transport_ft_v4
    python benchmarks/transport_command_filters.py $S/transport_{ours,full,nocom}_s{0,1,2}/policy \
        --out benchmarks/transport_command_filters

`benchmarks/transport_overlap.md`: in the worlds a student stalls, one agent pushes the payload
alone (which one agent cannot move) while the other turns on the spot and flips its yaw rate about
five times a second. This runs every policy unchanged and behind two filters between its output
and the robot, from the same resets (validation seeds: run 99, episodes 1000..; never the
evaluation seeds), nominal and in the two harder conditions of `etcc evaluate --robustness`:

* ``turn_latch``: an agent that turns on the spot (|u_v| < 0.05 m/s) keeps the direction of the
  turn it started (its first |u_w| > 0.3 rad/s there), at |u_w| >= 1 rad/s, until it drives again.
  A diagnostic of the chatter, written before it was run and not tuned; it is in no deployed path.
* ``accel_limit``: each agent's command changes by at most 2.5 m/s^2 and 3.2 rad/s^2 (Nav2's
  ``velocity_smoother`` defaults, ``max_accel [2.5, 0.0, 3.2]``): what a real robot stack puts
  between a controller and a TurtleBot3, which the simulator does not model (its unicycle takes
  each command at once).

Success: within 0.1 m at 15 s. Writes OUT.json and OUT.md (per policy, and per scheme the mean
and spread over its seeds).
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
from report_io import write_report

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_training.evaluate import scaled_task
from etcc_training.train import git_commit, world_seed

FILTERS = ("none", "turn_latch", "accel_limit")
SPOT_MPS, START_RADPS, LATCH_RADPS = 0.05, 0.3, 1.0
ACCEL = (2.5, 3.2)       # m/s^2, rad/s^2


class TurnLatch:
    """``turn_latch`` (module docstring), per world and agent."""

    def __init__(self):
        self.d = None

    def __call__(self, a: np.ndarray, dT: float) -> np.ndarray:
        a = a.copy()
        if self.d is None:
            self.d = np.zeros(a.shape[:-1])
        spot = np.abs(a[..., 0]) < SPOT_MPS
        start = spot & (self.d == 0) & (np.abs(a[..., 1]) > START_RADPS)
        self.d = np.where(start, np.sign(a[..., 1]), np.where(spot, self.d, 0.0))
        a[..., 1] = np.where(self.d != 0, self.d * np.maximum(np.abs(a[..., 1]), LATCH_RADPS),
                             a[..., 1])
        return a


class AccelLimit:
    """``accel_limit`` (module docstring): from rest, each command moves towards the policy's by
    at most ``ACCEL * dT``."""

    def __init__(self):
        self.u = None

    def __call__(self, a: np.ndarray, dT: float) -> np.ndarray:
        a = a.copy()
        if self.u is None:
            self.u = np.zeros(a.shape[:-1] + (2,))
        step = np.asarray(ACCEL) * dT
        self.u = self.u + np.clip(a[..., :2] - self.u, -step, step)
        a[..., :2] = self.u
        return a


def make_filter(name: str):
    return {"none": lambda a, dT: a, "turn_latch": TurnLatch(),
            "accel_limit": AccelLimit()}[name]


def success(task, scheme: str, act, seeds, filt) -> np.ndarray:
    """Within tolerance at the task's horizon, per world, with ``filt`` on ``act``'s commands
    (``act(obs, state)``, ``transport_overlap.policy_act``/``teacher_act``)."""
    from transport_horizon import errors_at
    e = errors_at(task, seeds, scheme, lambda o, st: filt(np.asarray(act(o, st), float),
                                                           task.control.dT),
                  (task.control.steps * task.control.dT,))
    return e[0] <= task.success.position_tol


def conditions():
    from transport_horizon import CONDITIONS  # benchmarks/ is on sys.path when run as a script
    return CONDITIONS


def measure(path: str, trials: int, teacher: bool = False) -> dict:
    """Success per condition and filter of the policy at ``path`` (``teacher``: of its own
    teacher instead)."""
    from transport_overlap import policy_act, teacher_act, teacher_of
    base = load_task("transport")
    pol = load_policy(path)
    scheme = pol.manifest["scheme"]
    act = teacher_act(teacher_of(pol.manifest, base)) if teacher else policy_act(pol)
    seeds = [world_seed(99, 1000 + i) for i in range(trials)]
    out = {"scheme": scheme}
    for label, field, factor in conditions():
        task = base.with_randomization(False) if field is None else scaled_task(base, field, factor)
        out[label] = {f: float(success(task, scheme, act, seeds, make_filter(f)).mean())
                      for f in FILTERS}
    return out


def _md(rep: dict) -> str:
    from transport_horizon import _label
    conds = conditions()
    L = ["# Transport students behind a command filter", "",
         f"`{rep['command']}` at {rep['git_commit']}, {rep['trials']} episodes per policy, "
         f"condition and filter on validation seeds (run 99, episodes 1000..{999 + rep['trials']}),"
         f" {rep['minutes']:.0f} min. Filters: `benchmarks/transport_command_filters.py`'s "
         "docstring (`turn_latch`: an agent turning on the spot keeps its direction; "
         "`accel_limit`: Nav2's velocity-smoother limits).", "",
         "Within 0.1 m at 15 s [%], " + " / ".join(FILTERS) + ":", "",
         "| policy | " + " | ".join(_label(*c) for c in conds) + " |",
         "|---" * (len(conds) + 1) + "|"]
    for path, r in rep["policies"].items():
        name = (f"teacher of `{path[len('teacher of '):]}`" if path.startswith("teacher of ")
                else f"`{path}`")
        L.append(f"| {name} | " + " | ".join(
            " / ".join(f"{100 * r[c[0]][f]:.1f}" for f in FILTERS) for c in conds) + " |")
    L += ["", "Per scheme, mean +- sd over its seeds [%], " + " / ".join(FILTERS) + ":", "",
          "| scheme | " + " | ".join(_label(*c) for c in conds) + " |",
          "|---" * (len(conds) + 1) + "|"]
    for scheme in sorted({r["scheme"] for k, r in rep["policies"].items()
                          if not k.startswith("teacher of ")}):
        rows = [r for k, r in rep["policies"].items()
                if r["scheme"] == scheme and not k.startswith("teacher of ")]
        cells = []
        for c in conds:
            cells.append(" / ".join(
                f"{100 * np.mean([r[c[0]][f] for r in rows]):.1f} +- "
                f"{100 * np.std([r[c[0]][f] for r in rows], ddof=1) if len(rows) > 1 else 0:.1f}"
                for f in FILTERS))
        L.append(f"| {scheme} ({len(rows)}) | " + " | ".join(cells) + " |")
    return "\n".join(L) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="*")
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/transport_command_filters"))
    ap.add_argument("--workers", type=int, default=1, help="policies measured at once")
    ap.add_argument("--teacher-of", nargs="+", default=[], metavar="POLICY",
                    help="also measure these policies' own teachers (rows 'teacher of POLICY')")
    ap.add_argument("--merge", action="store_true",
                    help="keep what OUT.json holds (same --trials) and measure only the rest")
    a = ap.parse_args(argv)
    t0 = time.time()
    rows = {p: (p, False) for p in a.policies}
    rows.update({f"teacher of {p}": (p, True) for p in a.teacher_of})
    old, old_minutes = {}, 0.0
    if a.merge and a.out.with_suffix(".json").exists():
        prev = json.loads(a.out.with_suffix(".json").read_text())
        if prev.get("trials") == a.trials:
            old, old_minutes = prev["policies"], prev.get("minutes", 0.0)
    keys = list(old) + [k for k in rows if k not in old]
    pols = [k for k in keys if not k.startswith("teacher of ")]
    teach = [k[len("teacher of "):] for k in keys if k.startswith("teacher of ")]
    rep = {"command": "python benchmarks/transport_command_filters.py " + " ".join(pols)
           + (" --teacher-of " + " ".join(teach) if teach else "")
           + (f" --trials {a.trials}" if a.trials != 300 else "") + f" --out {a.out}",
           "git_commit": git_commit(Path(__file__).resolve().parents[1])[:7],
           "trials": a.trials, "filters": list(FILTERS), "policies": {}}
    todo = [k for k in rows if k not in old]
    jobs = [(rows[k][0], a.trials, rows[k][1]) for k in todo]
    if a.workers > 1:
        import multiprocessing as mp
        with mp.get_context("spawn").Pool(a.workers) as pool:
            done = pool.starmap(measure, jobs)
    else:
        done = [measure(*j) for j in jobs]
    got = dict(old, **dict(zip(todo, done)))
    for k in keys:
        rep["policies"][k] = got[k]
        if k in todo:
            print(k, {c: v for c, v in got[k].items() if c != "scheme"}, flush=True)
    rep["minutes"] = (time.time() - t0) / 60 + old_minutes
    write_report(a.out, rep, _md(rep))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
