"""Throughput of ``BatchEnv`` against bare pymunk stepping of the same scenes (one core).

    python -m etcc_sim.bench                    # N = 2 (transport), 5, 8 (rotation); B = 1, 16, 64
    python -m etcc_sim.bench --steps 200 --repeats 5

Writes ``benchmarks/env_bench.json`` and ``.md``. Not a test: numbers depend on the machine. Times
are this process's CPU time (``time.process_time``), so other processes on a shared machine do not
inflate them (the load average is recorded anyway); each figure is the best of ``--repeats`` runs.

Three ways of advancing B worlds by one control period (``dT``, ``substeps`` physics steps), all
driven by the scripted controller so that agents move and push (the controller's own time is not
counted):

* ``bare``: only ``cpSpaceStep`` x substeps per world, with the commands set beforehand
  (untimed): the floor pymunk itself imposes on this scene;
* ``bare_commands``: the same plus setting the commands (``World._command``, timed);
* ``env_noconsensus``: ``BatchEnv.step`` with the consensus rounds switched off (physics,
  contact bookkeeping, grouping, links, observation, reward);
* ``env``: ``BatchEnv.step`` with scheme ``ours`` and its ``dT/dt`` consensus rounds.

Figures are world control steps per second: ``B * steps / seconds``.
"""
from __future__ import annotations

import os

# one core: no BLAS thread pools (set before numpy is imported)
for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from etcc_agent.core.scripted import ScriptedController  # noqa: E402
from etcc_sim.env import BatchEnv  # noqa: E402
from etcc_sim.reports import report_paths  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
SCENES = ((2, "transport"), (5, "rotation"), (8, "rotation"))

#: CPU time of this process (ns resolution): unlike wall time it does not count the time other
#: processes hold the core, so figures stay comparable on a shared, loaded machine.
_clock = time.process_time


def _pin_one_core() -> str:
    try:
        cores = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cores[-1]})
        return f"pinned to core {cores[-1]} of {len(cores)}"
    except (AttributeError, OSError):
        return "not pinned (no sched_setaffinity)"


def _actions(ctl, st, B, N):
    a = ctl.act(st["payload_pos"], st["payload_yaw"], st["goal_pos"], st["goal_yaw"],
                st["agent_pos"], st["agent_yaw"])
    return a.reshape(B, N, 3)


def _time_env(task, N, B, steps, run_consensus, seed=0) -> float:
    env = BatchEnv(task, n_envs=B, n_agents=N, scheme="ours", seed=seed,
                   run_consensus=run_consensus)
    env.reset(seeds=list(range(seed, seed + B)))
    ctl = ScriptedController(env.task)
    total = 0.0
    for _ in range(steps):
        a = _actions(ctl, env.state, B, N)
        t0 = _clock()
        env.step(a)
        total += _clock() - t0
    return total


def _time_bare(task, N, B, steps, seed=0, with_commands=False) -> float:
    from pymunk._chipmunk import lib
    env = BatchEnv(task, n_envs=B, n_agents=N, scheme="nocom", seed=seed)
    env.reset(seeds=list(range(seed, seed + B)))
    ctl = ScriptedController(env.task)
    worlds = env.worlds
    h, sub = worlds[0].h, worlds[0].substeps
    step = lib.cpSpaceStep
    total = 0.0
    for _ in range(steps):
        a = _actions(ctl, env.state, B, N)
        u = [w.clip(a[b, :, :2]) for b, w in enumerate(worlds)]
        if not with_commands:
            for w, ub in zip(worlds, u):
                w._command(ub)
        sp = [w._space_ptr for w in worlds]
        t0 = _clock()
        for w, p, ub in zip(worlds, sp, u):
            if with_commands:
                w._command(ub)
            for _k in range(sub):
                step(p, h)
        total += _clock() - t0
        # refresh the state the controller reads (untimed)
        env._st = env._gather([w._make_state(np.zeros((N, 3)), np.zeros(3), np.zeros(3),
                                             np.zeros(2), np.zeros((N, 2))) for w in worlds])
    return total


def run(steps: int, batches, repeats: int) -> dict:
    from etcc_agent.core.task import load_task
    res = {"steps": steps, "repeats": repeats, "batches": list(batches), "rows": []}
    for N, task_name in SCENES:
        task = load_task(task_name)
        for B in batches:
            row = {"task": task_name, "N": N, "B": B}
            for name, fn in (("bare", lambda: _time_bare(task, N, B, steps)),
                             ("bare_commands", lambda: _time_bare(task, N, B, steps, True)),
                             ("env_noconsensus", lambda: _time_env(task, N, B, steps, False)),
                             ("env", lambda: _time_env(task, N, B, steps, True))):
                best = min(fn() for _ in range(repeats))
                row[name] = B * steps / best
            row["env_over_bare_time"] = row["bare"] / row["env"]
            row["env_over_bare_commands_time"] = row["bare_commands"] / row["env"]
            res["rows"].append(row)
            print(f"{task_name:9s} N={N} B={B:2d}: bare {row['bare']:8.0f}  "
                  f"bare+commands {row['bare_commands']:8.0f}  "
                  f"env(no consensus) {row['env_noconsensus']:8.0f}  env {row['env']:8.0f} "
                  f"world-steps/s  (env takes {row['env_over_bare_time']:.2f}x bare)", flush=True)
    return res


def _markdown(res: dict) -> str:
    lines = ["# BatchEnv throughput", "",
             f"Command: `{res['command']}`  ", f"Machine: {res['machine']}; {res['pinning']}; "
             f"load average before/after: {res['load_before']} / {res['load_after']}  ",
             f"Python {res['python']}, pymunk {res['pymunk']}, numpy {res['numpy']}; "
             f"best of {res['repeats']} runs of {res['steps']} control steps.", "",
             "World control steps per CPU second (B worlds x steps / process CPU time); one "
             "control step is one "
             "dT = 0.1 s of 10 physics sub-steps. `bare`: cpSpaceStep only; `bare + commands`: "
             "plus placing the agents' control bodies for the period's commands "
             "(`World._command`, the least a velocity-driven scene needs); `env (no consensus)`: "
             "BatchEnv.step without the consensus rounds; `env`: BatchEnv.step, scheme ours "
             "(2 rounds for transport, 5 for rotation).", "",
             "| task | N | B | bare pymunk | bare + commands | env (no consensus) | env "
             "| env time / bare | env time / (bare + commands) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        lines.append(f"| {r['task']} | {r['N']} | {r['B']} | {r['bare']:.0f} | "
                     f"{r['bare_commands']:.0f} | {r['env_noconsensus']:.0f} | {r['env']:.0f} | "
                     f"{r['env_over_bare_time']:.2f} | {r['env_over_bare_commands_time']:.2f} |")
    lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--batches", type=int, nargs="*", default=[1, 16, 64])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", help="output stem (default benchmarks/env_bench)")
    ap.add_argument("--pin", action="store_true",
                    help="pin to one CPU (sched_setaffinity); the run is single-threaded anyway")
    args = ap.parse_args(argv)
    pin = _pin_one_core() if args.pin else "single-threaded, not pinned"
    import pymunk
    load0 = [round(x, 2) for x in os.getloadavg()]
    res = run(args.steps, args.batches, args.repeats)
    res.update(command=("python -m etcc_sim.bench " + " ".join(
        argv if argv is not None else sys.argv[1:])).strip(),
        machine=f"{platform.machine()}, {os.cpu_count()} CPUs", pinning=pin,
        load_before=load0, load_after=[round(x, 2) for x in os.getloadavg()],
        python=platform.python_version(), pymunk=pymunk.version, numpy=np.__version__)
    stem = Path(args.out) if args.out else ROOT / "benchmarks" / "env_bench"
    stem.parent.mkdir(parents=True, exist_ok=True)
    json_path, md_path = report_paths(stem)
    json_path.write_text(json.dumps(res, indent=2) + "\n")
    md_path.write_text(_markdown(res))
    print(f"wrote {json_path} and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
