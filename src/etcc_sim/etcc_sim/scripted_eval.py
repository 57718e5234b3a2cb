"""Success rate of the hand-written controllers in the batched env (``etcc_sim.env.BatchEnv``).

    python -m etcc_sim.scripted_eval                       # rotation, N = 3..8, seeds 5000..5099
    python -m etcc_sim.scripted_eval --task transport      # N = 2, seeds 0..49
    python -m etcc_sim.scripted_eval --seeds 1000:1050     # development seeds
    python -m etcc_sim.scripted_eval --rows agree/full agree/nocom scripted/nocom/1

Each row is ``controller/scheme[/yaw_symmetry]``:

* controller ``scripted``: ``core.scripted.ScriptedController`` on each agent's own observation
  (``act_obs``). It turns towards ``-sign(e_yaw)``: with ``yaw_symmetry: 2`` (the rotation
  task's default) that is the nearer end of the goal axis, with ``1`` the end that was drawn and
  told (the reading before issue 11).
* controller ``agree``: ``core.scripted.AgreeingRotationTeacher``, which is never told a
  direction and never reads the sign of ``e_yaw``: it follows the bar's yaw rate if the bar
  moves, else the sign of its own consensus torque ``c_T``, else the side it stands on; its
  ``alpha`` asks for estimates while the bar is still.
* scheme: what the env's consensus puts in ``c_i`` (``full``: the group's mean force/torque,
  ``nocom``: the agent's own, ``ours``: links where the controller's ``alpha >= 0``), so ``full``
  vs ``nocom`` is what communication is worth to a rule.
* yaw_symmetry: the task file's (absent) or ``1`` / ``2`` (``Task.with_yaw_symmetry``); the same
  seed gives the same episode (spawn and goal draw) under either.

Writes ``benchmarks/scripted_<task>.json`` and ``.md`` (``--out`` changes the stem). Success is
the task's criterion at the last step (rotation: ``|yaw error| <= 10 deg``, the error to the
nearer end of the axis with symmetry 2; transport: position error ``<= 0.1 m``). Also: final
error (median, worst), the paper's transport time P over the successful episodes, Eq. (C) per
trial, messages actually sent and ``R_c`` (``core.metrics``).

Seeds: the rotation rules were tuned on seeds 1000..1049 (the development range; also of the
scripted controller), the default evaluation seeds 5000..5099 never (the earlier benchmark used
0..49, which earlier notes may have looked at). Transport keeps 0..49.
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from etcc_agent.core import metrics
from etcc_agent.core.scripted import AgreeingRotationTeacher, ScriptedController
from etcc_agent.core.task import load_task
from etcc_sim.env import BatchEnv
from etcc_sim.reports import report_paths

ROOT = Path(__file__).resolve().parents[3]

CONTROLLERS = ("scripted", "agree")
DEFAULT_ROWS = {"rotation": ["agree/full", "agree/ours", "agree/nocom", "scripted/nocom",
                             "scripted/nocom/1"],
                "transport": ["scripted/nocom"]}
DEFAULT_SEEDS = {"rotation": "5000:5100", "transport": "0:50"}


def _seeds(spec: str) -> list[int]:
    if ":" in spec:
        a, b = spec.split(":")
        return list(range(int(a), int(b)))
    return [int(x) for x in spec.split(",")]


def parse_row(spec: str) -> tuple[str, str, int | None]:
    """``"controller/scheme[/symmetry]"`` -> (controller, scheme, symmetry or None)."""
    parts = spec.split("/")
    if len(parts) not in (2, 3) or parts[0] not in CONTROLLERS:
        raise ValueError(f"row {spec!r}: expected controller/scheme[/yaw_symmetry] with "
                         f"controller in {CONTROLLERS}")
    sym = int(parts[2]) if len(parts) == 3 else None
    return parts[0], parts[1], sym


def make_controller(name: str, task):
    """The controller of a row; ``act(obs, goal_pos, goal_yaw) -> [B, N, 3]``."""
    if name == "agree":
        return AgreeingRotationTeacher(task)
    ctl = ScriptedController(task)
    return type("Scripted", (), {"act": staticmethod(ctl.act_obs), "p": ctl.p})()


def rollout(task, controller, scheme: str, n: int, seeds) -> list[dict]:
    """One episode per seed in one ``BatchEnv``; per-episode results."""
    env = BatchEnv(task, n_envs=len(seeds), n_agents=n, scheme=scheme)
    obs = env.reset(seeds=seeds)
    st = env.state
    errs, gammas, talk = [], [], []
    for _ in range(task.control.steps):
        a = controller.act(obs, st["goal_pos"], st["goal_yaw"])
        talk.append((a[..., 2] >= 0).mean(-1))
        obs, _, _, st = env.step(a)
        errs.append(st["e"])
        gammas.append(st["gamma"])
    errs = np.stack(errs, 1)                                   # [B, T, 3]
    gammas = np.stack(gammas, 1)                               # [B, T, N, N]
    ctl = task.control
    ok = task.success.check(errs[:, -1])
    C = metrics.comm_cost(gammas, ctl.dT, ctl.dt)
    msgs = metrics.messages(gammas, env.rounds)
    Rc = metrics.connectivity_ratio(gammas)
    talk = np.stack(talk, 1).mean(1)
    out = []
    for b, seed in enumerate(seeds):
        e = errs[b, -1]
        out.append({"seed": int(seed), "success": bool(ok[b]),
                    "yaw_err_deg": math.degrees(abs(e[2])), "pos_err": float(np.hypot(e[0], e[1])),
                    "P": float(metrics.transport_time(errs[b, :, 2], ctl.dT,
                                                      symmetry=task.yaw_symmetry))
                    if task.goal.track_yaw else float("nan"),
                    "C": float(C[b]), "messages": float(msgs[b]),
                    "R_c": float(np.atleast_1d(Rc)[b]), "talk": float(talk[b])})
    return out


def evaluate(task_name: str, ns, seeds, rows) -> dict:
    base = load_task(task_name)
    out = {"task": base.name, "task_file": str(Path(base.path).resolve().relative_to(ROOT))
           if Path(base.path).resolve().is_relative_to(ROOT) else base.path,
           "criterion": ("|yaw error| <= %.1f deg at the last step"
                         % math.degrees(base.success.yaw_tol))
           if base.success.yaw_tol else ("position error <= %.2f m at the last step"
                                         % base.success.position_tol),
           "seeds": [min(seeds), max(seeds)] if seeds == list(range(min(seeds), max(seeds) + 1))
           else seeds,
           "episodes_per_n": len(seeds), "steps": base.control.steps, "rows": {}}
    for spec in rows:
        name, scheme, sym = parse_row(spec)
        task = base if sym is None else base.with_yaw_symmetry(sym)
        ctl = make_controller(name, task)
        row = {"controller": name, "scheme": scheme, "yaw_symmetry": task.yaw_symmetry,
               "params": dict(ctl.p.__dict__), "results": {}}
        key = "yaw_err_deg" if task.goal.track_yaw else "pos_err"
        for n in ns:
            t0 = time.perf_counter()
            eps = rollout(task, ctl, scheme, n, seeds)
            wall = time.perf_counter() - t0
            good = [e for e in eps if e["success"]]
            fe = np.array([e[key] for e in eps])
            P = np.array([e["P"] for e in good]) if good else np.array([np.nan])
            r = {"n_agents": n, "episodes": len(eps), "successes": len(good),
                 "success_rate": len(good) / len(eps),
                 f"final_{key}_median": float(np.median(fe)), f"final_{key}_max": float(fe.max()),
                 "transport_time_P_mean_s": float(np.nanmean(P)) if np.isfinite(P).any() else None,
                 "C_mean": float(np.mean([e["C"] for e in eps])),
                 "messages_mean": float(np.mean([e["messages"] for e in eps])),
                 "R_c_mean": float(np.mean([e["R_c"] for e in eps])),
                 "talk_fraction": float(np.mean([e["talk"] for e in eps])),
                 "failed_seeds": [e["seed"] for e in eps if not e["success"]],
                 "wall_s": round(wall, 2)}
            row["results"][str(n)] = r
            print(f"{spec} N={n}: {r['successes']}/{r['episodes']} = "
                  f"{100 * r['success_rate']:.0f} %  median final {key} "
                  f"{r[f'final_{key}_median']:.3g}  C {r['C_mean']:.0f}  ({wall:.0f} s)",
                  flush=True)
        out["rows"][spec] = row
    return out


_ROW_TEXT = {
    ("scripted", 1): "scripted, direction given (`yaw_symmetry: 1`, the reading before issue 11)",
    ("scripted", 2): ("scripted, towards the nearer end of the axis (`-sign(e_yaw)`, symmetric "
                      "error)"),
    ("agree", 2): "agree (never told a direction)",
    ("agree", 1): "agree, on the directional reading",
}


def _markdown(res: dict, cmd: str) -> str:
    task = res["task"]
    key = "yaw_err_deg" if "yaw" in res["criterion"] else "pos_err"
    unit = "deg" if key == "yaw_err_deg" else "m"
    rows = res["rows"]
    ns = list(next(iter(rows.values()))["results"])
    lines = [f"# Hand-written controllers on the {task} task", "",
             f"Command: `{cmd}`", "",
             f"Success: {res['criterion']}; {res['episodes_per_n']} episodes per N "
             f"(seeds {res['seeds']}), {res['steps']} control steps each; task file "
             f"`{res['task_file']}`, env `etcc_sim.env.BatchEnv` (runs the scheme's consensus). "
             "The rules (`etcc_agent/core/scripted.py`) were tuned on seeds 1000..1049, never on "
             "these.", "",
             "## Successes per N", "",
             "| row | controller | " + " | ".join(f"N={n}" for n in ns) + " |",
             "|---|---|" + "---|" * len(ns)]
    for spec, row in rows.items():
        text = _ROW_TEXT.get((row["controller"], row["yaw_symmetry"]), row["controller"])
        lines.append(f"| `{spec}` | {text}, scheme {row['scheme']} | " + " | ".join(
            f"{r['successes']}/{r['episodes']}" for r in row["results"].values()) + " |")
    lines += ["", "## Details", "",
              f"| row | N | rate | median final error [{unit}] | worst [{unit}] | mean P [s] | "
              "C (Eq. C) | messages | R_c | talk | failed seeds |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for spec, row in rows.items():
        for n, r in row["results"].items():
            P = r["transport_time_P_mean_s"]
            failed = r["failed_seeds"]
            fs = (", ".join(map(str, failed[:12]))
                  + (f" (+{len(failed) - 12})" if len(failed) > 12 else ""))
            lines.append(f"| `{spec}` | {n} | {100 * r['success_rate']:.0f} % | "
                         f"{r[f'final_{key}_median']:.3g} | {r[f'final_{key}_max']:.3g} | "
                         f"{'-' if P is None else f'{P:.1f}'} | {r['C_mean']:.0f} | "
                         f"{r['messages_mean']:.0f} | {r['R_c_mean']:.2f} | "
                         f"{r['talk_fraction']:.2f} | {fs or '-'} |")
    lines += ["", "P: the paper's transport time, the time after which the yaw error stays within "
              "10 deg, averaged over the successful episodes. C: Eq. (C) per trial; messages: what "
              "was sent (rounds x links); R_c: the appendix's connectivity ratio; talk: share of "
              "agent-steps with alpha >= 0 (the scripted controller always asks).", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--task", default="rotation")
    ap.add_argument("--n", type=int, nargs="*", help="agent counts (default: the task's range)")
    ap.add_argument("--seeds", help="'a:b' (range) or 'a,b,c' (default: rotation 5000:5100, "
                                    "transport 0:50)")
    ap.add_argument("--rows", nargs="*", help="controller/scheme[/yaw_symmetry] ... (default: "
                                              "rotation " + " ".join(DEFAULT_ROWS["rotation"])
                                              + ")")
    ap.add_argument("--out", help="output stem (default benchmarks/scripted_<task>)")
    args = ap.parse_args(argv)
    task = load_task(args.task)
    ns = args.n or list(range(task.team.n_min, task.team.n_max + 1))
    seeds = _seeds(args.seeds or DEFAULT_SEEDS.get(task.name, "0:50"))
    rows = args.rows or DEFAULT_ROWS.get(task.name, ["scripted/nocom"])
    try:
        for r in rows:
            parse_row(r)
    except ValueError as exc:
        ap.error(str(exc))
    res = evaluate(args.task, ns, seeds, rows)
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    cmd = "python -m etcc_sim.scripted_eval " + " ".join(argv if argv is not None else sys.argv[1:])
    res.update(command=cmd.strip(), commit=commit, python=platform.python_version())
    stem = Path(args.out) if args.out else ROOT / "benchmarks" / f"scripted_{task.name}"
    stem.parent.mkdir(parents=True, exist_ok=True)
    json_path, md_path = report_paths(stem)
    json_path.write_text(json.dumps(res, indent=2) + "\n")
    md_path.write_text(_markdown(res, cmd.strip()))
    print(f"wrote {json_path} and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
