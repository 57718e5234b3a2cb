"""Does a transport student fail where its teacher is slow? Per world, student vs teacher.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/transport_overlap.py policies/transport_ours policies/transport_full

Per policy: 300 validation worlds (run seed 99's range, episodes 1000..1299, the validation
seeds of benchmarks/transport_finetune_*.md; never the evaluation seeds), the student and then
the teacher for 30 s each from the same reset. The teacher is the policy's own: the
``TransportTeacher`` with the parameters its manifest records (a DAgger run's
``training.teacher.params``, a fine-tune's ``config.teacher_set``; the defaults when it records
none), of the policy's scheme. Prints
success at 15 s of both, the 2 x 2 table of who succeeds, and the student's success by the
teacher's arrival time (first time within 0.1 m). Stdout only.
"""
from __future__ import annotations

import argparse

import numpy as np

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TransportTeacher
from etcc_sim.env import BatchEnv
from etcc_training.train import world_seed


def _run(task, seeds, scheme, act, steps):
    """Final error at the task's horizon and the first arrival [s] (NaN: none in ``steps``)."""
    env = BatchEnv(task, n_envs=len(seeds), scheme=scheme)
    obs = env.reset(seeds)
    st = env.state
    arrive = np.full(len(seeds), np.nan)
    e_T = None
    for t in range(steps):
        obs, _, _, st = env.step(act(obs, st))
        e = np.linalg.norm(st["e"][:, :2], axis=-1)
        arrive = np.where(np.isnan(arrive) & (e <= task.success.position_tol),
                          (t + 1) * task.control.dT, arrive)
        if t + 1 == task.control.steps:
            e_T = e.copy()
    return e_T, arrive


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


def main(paths) -> None:
    task = load_task("transport")
    seeds = [world_seed(99, 1000 + i) for i in range(300)]
    tol, T = task.success.position_tol, task.control.steps
    for path in paths:
        pol = load_policy(path)
        scheme = pol.manifest["scheme"]
        teacher = teacher_of(pol.manifest, task)
        e_s, a_s = _run(task, seeds, scheme,
                        lambda o, st: np.asarray(pol.act(o, st["goal_pos"], st["goal_yaw"])),
                        2 * T)
        e_t, a_t = _run(task, seeds, scheme,
                        lambda o, st: teacher.act(o, st["goal_pos"][:, None, :],
                                                  st["goal_yaw"][:, None]), 2 * T)
        s, t = e_s <= tol, e_t <= tol
        print(f"{path} ({scheme}): student {100 * s.mean():.1f} %, teacher {100 * t.mean():.1f} %"
              f" within {tol} m at {T * task.control.dT:.0f} s; both {int((s & t).sum())}, "
              f"student only {int((s & ~t).sum())}, teacher only {int((~s & t).sum())}, "
              f"neither {int((~s & ~t).sum())}")
        ta = np.nan_to_num(a_t, nan=np.inf)
        for lo, hi in [(0, 6), (6, 9), (9, 12), (12, 15), (15, 30), (30, np.inf)]:
            m = (ta > lo) & (ta <= hi)
            if m.any():
                print(f"  teacher arrives in ({lo}, {hi}] s: {int(m.sum())} worlds, student "
                      f"success {100 * s[m].mean():.0f} %", flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="*", default=["policies/transport_ours"])
    main(ap.parse_args().policies)
