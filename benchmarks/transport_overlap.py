"""Does a transport student fail where its teacher is slow? Per world, student vs teacher.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/transport_overlap.py policies/transport_ours policies/transport_full \
        [--out benchmarks/transport_overlap]

Per policy: 300 validation worlds (run seed 99's range, episodes 1000..1299, the validation
seeds of benchmarks/transport_finetune_*.md; never the evaluation seeds), the student and then
the teacher for 30 s each from the same reset. The teacher is the policy's own: the
``TransportTeacher`` with the parameters its manifest records (a DAgger run's
``training.teacher.params``, a fine-tune's ``config.teacher_set``; the defaults when it records
none), of the policy's scheme. Prints
success at 15 s of both, the 2 x 2 table of who succeeds, the student's success by the
teacher's arrival time (first time within 0.1 m), and why the student misses the worlds only the
teacher brings in (``classify``: a stall, a detour or a late arrival; for a stall, whether one
agent pushes alone while the other turns on the spot, flipping its yaw rate). With ``--out``
also OUT.json and OUT.md.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from report_io import write_report

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TransportTeacher
from etcc_sim.env import BatchEnv
from etcc_training.train import git_commit, world_seed

#: a world the student misses is a *stall* when the payload moved less than this over the horizon
STALL_PATH_M = 0.05
#: ... a *detour* when the student's agents drove at least this much more than the teacher's
DETOUR_M = 1.0
#: an agent drives when |u_v| is above this [m/s] (else it turns on the spot or stands)
DRIVE_MPS = 0.05


def _run(task, seeds, scheme, act, steps):
    """One rollout of ``act`` for ``steps``: the final error at the task's horizon, the first
    arrival [s] (NaN: none in ``steps``) and, over the task's horizon, the payload's path [m],
    each agent's path [m, N], the share of steps an agent is in contact alone, and of the agent
    not in contact then: the share turning on the spot and its yaw-rate sign changes per second."""
    env = BatchEnv(task, n_envs=len(seeds), scheme=scheme)
    obs = env.reset(seeds)
    st = env.state
    B, T, dT = len(seeds), task.control.steps, task.control.dT
    arrive = np.full(B, np.nan)
    e_T = None
    pp, ap = np.asarray(st["payload_pos"], float).copy(), np.asarray(st["agent_pos"], float).copy()
    ppath, apath = np.zeros(B), np.zeros(ap.shape[:2])
    alone = np.zeros(B)
    spot, flips, last_w = np.zeros(B), np.zeros(B), np.zeros(B)
    for t in range(steps):
        a = np.asarray(act(obs, st))
        obs, _, _, st = env.step(a)
        e = np.linalg.norm(st["e"][:, :2], axis=-1)
        arrive = np.where(np.isnan(arrive) & (e <= task.success.position_tol),
                          (t + 1) * dT, arrive)
        if t < T:
            p2, a2 = np.asarray(st["payload_pos"], float), np.asarray(st["agent_pos"], float)
            ppath += np.linalg.norm(p2 - pp, axis=-1)
            apath += np.linalg.norm(a2 - ap, axis=-1)
            pp, ap = p2.copy(), a2.copy()
            touch = np.linalg.norm(np.asarray(st["f"], float).reshape(B, -1, 2), axis=-1) > 1e-3
            one = touch.sum(1) == 1
            alone += one
            # the agent not in contact while the other pushes alone (N = 2: the other one)
            free = np.argmin(touch, axis=1)
            w = a[np.arange(B), free, 1]
            v = a[np.arange(B), free, 0]
            spot += one & (np.abs(v) < DRIVE_MPS)
            flips += one & (np.sign(w) * np.sign(last_w) < 0)
            last_w = np.where(one, w, 0.0)
        if t + 1 == T:
            e_T = e.copy()
    return dict(e=e_T, arrive=arrive, payload_path=ppath, agent_path=apath,
                alone=alone / T, spot=spot / np.maximum(alone, 1),
                flips_per_s=flips / np.maximum(alone * dT, dT))


def classify(student: dict, teacher: dict, tol: float) -> np.ndarray:
    """Per world: "both", "student only", "neither", or why a world only the teacher brings
    in is missed: "stall" (the payload moved < STALL_PATH_M), "detour" (the student's agents
    drove >= DETOUR_M more than the teacher's) or "late" (the rest: under way at the horizon)."""
    s, t = student["e"] <= tol, teacher["e"] <= tol
    out = np.where(s & t, "both", np.where(s, "student only", "neither")).astype(object)
    extra = student["agent_path"].sum(-1) - teacher["agent_path"].sum(-1)
    miss = ~s & t
    out[miss] = "late"
    out[miss & (extra >= DETOUR_M)] = "detour"
    out[miss & (student["payload_path"] < STALL_PATH_M)] = "stall"
    return out


def policy_act(pol):
    """``act(obs, state)`` of a loaded policy, for the rollouts here and in the scripts beside.
    A policy with the ``turn_latch`` memory reads it from the last step's executed command
    (``st["u"]``: ``BatchEnv.state`` holds zeros there after a reset, then each step's info)."""
    from etcc_agent.core.observation import turn_latch

    def act(o, st):
        if not pol.memory:
            return np.asarray(pol.act(o, st["goal_pos"], st["goal_yaw"]))
        latch = turn_latch(st["u"])          # zeros after a reset (BatchEnv.state)
        return np.asarray(pol.act(o, st["goal_pos"], st["goal_yaw"], latch=latch))
    return act


def teacher_act(teacher):
    """``act(obs, state)`` of a ``TransportTeacher`` (it takes the goal per agent)."""
    return lambda o, st: teacher.act(o, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])


def teacher_of(manifest: dict, task) -> TransportTeacher:
    """The teacher a policy was trained from, by its manifest (see the module docstring)."""
    from dataclasses import fields

    from etcc_agent.core.teacher import TeacherParams
    from etcc_training.dagger import make_teacher, teacher_settings
    tr = manifest.get("training") or {}
    params = (tr.get("teacher") or {}).get("params")
    if params:
        names = {f.name for f in fields(TeacherParams)}
        return TransportTeacher(task, TeacherParams(**{k: v for k, v in params.items()
                                                       if k in names}))
    ts = (tr.get("config") or {}).get("teacher_set") or ""
    return make_teacher(task, teacher_settings(task, ts.split()))


ARRIVAL_BINS = [(0, 6), (6, 9), (9, 12), (12, 15), (15, 30), (30, np.inf)]
KINDS = ("stall", "detour", "late")


def measure(path: str, trials: int) -> dict:
    """The student at ``path`` and its own teacher, 30 s each from the same ``trials``
    validation resets: the 2 x 2 table, the student's success by the teacher's arrival, and the
    worlds only the teacher brings in by kind (``classify``)."""
    task = load_task("transport")
    seeds = [world_seed(99, 1000 + i) for i in range(trials)]
    tol, T = task.success.position_tol, task.control.steps
    pol = load_policy(path)
    scheme = pol.manifest["scheme"]
    teacher = teacher_of(pol.manifest, task)
    S = _run(task, seeds, scheme, policy_act(pol), 2 * T)
    Tt = _run(task, seeds, scheme, teacher_act(teacher), 2 * T)
    kind = classify(S, Tt, tol)
    s, t = S["e"] <= tol, Tt["e"] <= tol
    ta = np.nan_to_num(Tt["arrive"], nan=np.inf)
    bins = []
    for lo, hi in ARRIVAL_BINS:
        m = (ta > lo) & (ta <= hi)
        if m.any():
            bins.append({"from_s": lo, "to_s": None if np.isinf(hi) else hi,
                         "worlds": int(m.sum()), "student_success": float(s[m].mean())})
    extra = S["agent_path"].sum(-1) - Tt["agent_path"].sum(-1)
    kinds = {}
    for k in KINDS:
        m = kind == k
        kinds[k] = {"worlds": [int(i) for i in np.flatnonzero(m)],
                    "student_final_error_m": float(np.median(S["e"][m])) if m.any() else None,
                    "extra_agent_path_m": float(np.median(extra[m])) if m.any() else None,
                    "alone_share": float(np.mean(S["alone"][m])) if m.any() else None,
                    "spot_share": float(np.mean(S["spot"][m])) if m.any() else None,
                    "flips_per_s": float(np.mean(S["flips_per_s"][m])) if m.any() else None}
    ok = s & t
    return {"scheme": scheme, "trials": trials, "horizon_s": T * task.control.dT,
            "student": float(s.mean()), "teacher": float(t.mean()),
            "both": int(ok.sum()), "student_only": int((s & ~t).sum()),
            "teacher_only": int((~s & t).sum()), "neither": int((~s & ~t).sum()),
            "by_teacher_arrival": bins, "teacher_only_by_kind": kinds,
            "both_arrival_s": {"student": float(np.mean(S["arrive"][ok])),
                               "teacher": float(np.mean(Tt["arrive"][ok]))},
            "teacher_alone_share": float(np.mean(Tt["alone"]))}


def _print(path: str, r: dict) -> None:
    print(f"{path} ({r['scheme']}): student {100 * r['student']:.1f} %, teacher "
          f"{100 * r['teacher']:.1f} % within 0.1 m at {r['horizon_s']:.0f} s; both {r['both']}, "
          f"student only {r['student_only']}, teacher only {r['teacher_only']}, "
          f"neither {r['neither']}")
    for b in r["by_teacher_arrival"]:
        print(f"  teacher arrives in ({b['from_s']}, {b['to_s'] or 'inf'}] s: {b['worlds']} worlds,"
              f" student success {100 * b['student_success']:.0f} %")
    for k, v in r["teacher_only_by_kind"].items():
        print(f"  teacher only, {k}: {len(v['worlds'])} worlds {v['worlds']}", flush=True)


def _md(rep: dict) -> str:
    L = ["# Transport students against their own teachers, world by world", "",
         f"`{rep['command']}` at {rep['git_commit']}, {rep['trials']} validation worlds per "
         f"policy (run 99, episodes 1000..{999 + rep['trials']}; never the evaluation seeds), "
         f"{rep['minutes']:.0f} min. Success: within 0.1 m at 15 s. The teacher is the policy's "
         "own (the parameters its manifest records), with the policy's scheme.", "",
         "| policy | student | teacher | both | student only | teacher only: stall / detour / "
         "late | neither |", "|---|---|---|---|---|---|---|"]
    for path, r in rep["policies"].items():
        k = r["teacher_only_by_kind"]
        L.append(f"| `{path}` | {100 * r['student']:.1f} % | {100 * r['teacher']:.1f} % | "
                 f"{r['both']} | {r['student_only']} | {r['teacher_only']}: "
                 + " / ".join(str(len(k[x]["worlds"])) for x in KINDS) + f" | {r['neither']} |")
    L += ["", f"Kinds (`classify`): *stall*, the payload moved less than {STALL_PATH_M} m in 15 s; "
          f"*detour*, the student's agents drove at least {DETOUR_M} m more than the teacher's; "
          "*late*, the rest (under way at 15 s).", "",
          "Per kind, over the policies (worlds; medians of the student's final error and of its "
          "agents' extra path over the teacher's; means of the share of steps one agent is in "
          "contact alone, of the share of those the other agent turns on the spot (|u_v| < "
          f"{DRIVE_MPS} m/s), and of that agent's yaw-rate sign changes per second):", "",
          "| kind | worlds | final error [m] | extra path [m] | one pushing alone | the other on "
          "the spot | its yaw-rate flips [1/s] |", "|---|---|---|---|---|---|---|"]
    for k in KINDS:
        rows = [r["teacher_only_by_kind"][k] for r in rep["policies"].values()]
        n = sum(len(x["worlds"]) for x in rows)

        def mean(f, rows=rows):
            v = [x[f] for x in rows if x[f] is not None]
            w = [len(x["worlds"]) for x in rows if x[f] is not None]
            return f"{np.average(v, weights=w):.2f}" if v else "-"
        L.append(f"| {k} | {n} | {mean('student_final_error_m')} | {mean('extra_agent_path_m')} "
                 f"| {mean('alone_share')} | {mean('spot_share')} | {mean('flips_per_s')} |")
    L += ["", "Where both arrive, mean first arrival student / teacher [s]: " + ", ".join(
        f"`{p}` {r['both_arrival_s']['student']:.2f} / {r['both_arrival_s']['teacher']:.2f}"
        for p, r in rep["policies"].items()) + "."]
    return "\n".join(L) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="*", default=["policies/transport_ours"])
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--out", type=Path, help="write OUT.json and OUT.md (else stdout only)")
    a = ap.parse_args(argv)
    t0 = time.time()
    rep = {"command": "python benchmarks/transport_overlap.py " + " ".join(a.policies)
           + (f" --trials {a.trials}" if a.trials != 300 else "")
           + (f" --out {a.out}" if a.out else ""),
           "git_commit": git_commit(Path(__file__).resolve().parents[1])[:7],
           "trials": a.trials, "policies": {}}
    for p in a.policies:
        rep["policies"][p] = measure(p, a.trials)
        _print(p, rep["policies"][p])
    rep["minutes"] = (time.time() - t0) / 60
    if a.out:
        write_report(a.out, rep, _md(rep))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
