"""Where the transport teacher's 15 s go: the approach, the push, the stalls (issue 10).

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/teacher_timing.py 1000 1400                       # the shipped teacher
    python benchmarks/teacher_timing.py 1000 1400 follow_partner_edge=true stuck_speed=0.1 \\
        steer_vel_gain=-0.5                                              # with both fixes

Arguments: a range of world seeds (dev seeds 1000..1399 are the teacher's tuning range), then
``TeacherParams`` fields as FIELD=VALUE. Scheme ``full``, nominal payload, 30 s per episode.
Per episode: when the payload first moves (> 0.05 m/s: both agents must push, one alone cannot
slide it), when it first comes within 0.1 m, the time it stands (< 0.03 m/s) and moves between
those, and per agent its first contact, the time before it spent turning on the spot
(|u_v| < 0.05), slow (< 0.3 m/s) and fast, and its path length. Success at 15 s and at 30 s.
Medians and means over the successes at 15 s, means over the failures. Stdout only.
"""
from __future__ import annotations

import sys
from dataclasses import replace

import numpy as np

from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TeacherParams, TransportTeacher, parse_overrides
from etcc_sim.env import BatchEnv


def main(argv) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    seeds = list(range(int(argv[0]), int(argv[1])))
    task = load_task("transport")
    params = replace(TeacherParams(), **parse_overrides(TeacherParams, argv[2:]))
    teacher = TransportTeacher(task, params)
    dT, steps, tol = task.control.dT, 2 * task.control.steps, task.success.position_tol
    ep, ag = [], []
    for i in range(0, len(seeds), 50):
        ss = seeds[i:i + 50]
        env = BatchEnv(task, n_envs=len(ss), scheme="full")
        obs = env.reset(ss)
        st = env.state
        n = len(ss)
        start, arrive = np.full(n, np.nan), np.full(n, np.nan)
        stand, move = np.zeros(n), np.zeros(n)
        e15 = np.zeros(n)
        touch = np.full((n, 2), np.nan)
        spin, slow, fast, path = (np.zeros((n, 2)) for _ in range(4))
        prev = st["agent_pos"].copy()
        for t in range(steps):
            a = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
            obs, _, _, st = env.step(a)
            now = (t + 1) * dT
            sp = np.linalg.norm(st["payload_vel"], axis=-1)
            en = np.linalg.norm(st["e"][:, :2], axis=-1)
            start = np.where(np.isnan(start) & (sp > 0.05), now, start)
            arrive = np.where(np.isnan(arrive) & (en <= tol), now, arrive)
            going = ~np.isnan(start) & np.isnan(arrive)
            stand += going & (sp < 0.03)
            move += going & (sp >= 0.03)
            if t == task.control.steps - 1:
                e15 = en.copy()
            pre = np.isnan(touch)
            v = np.abs(a[..., 0])
            spin += pre & (v < 0.05)
            slow += pre & (v >= 0.05) & (v < 0.3)
            fast += pre & (v >= 0.3)
            path += pre * np.linalg.norm(st["agent_pos"] - prev, axis=-1)
            prev = st["agent_pos"].copy()
            touch = np.where(pre & (np.linalg.norm(st["f"], axis=-1) > 0.5), now, touch)
        ok15 = e15 <= tol
        ep.append(np.stack([start, arrive, stand * dT, move * dT, ok15, en <= tol], 1))
        ag.append(np.stack([touch, spin * dT, slow * dT, fast * dT, path,
                            np.repeat(ok15[:, None], 2, 1)], -1).reshape(-1, 6))
    E, A = np.concatenate(ep), np.concatenate(ag)
    ok = E[:, 4] > 0
    what = " ".join(argv[2:]) or "as shipped"
    print(f"seeds {seeds[0]}..{seeds[-1]}, full, nominal, teacher {what}")
    print(f"success: {100 * ok.mean():.1f} % at 15 s, {100 * E[:, 5].mean():.1f} % at 30 s")
    print("episode [s]                       success at 15 s: median / mean | failures: mean")
    for name, j in (("payload first moves", 0), ("within 0.1 m first", 1),
                    ("stands, from moving to arrival", 2), ("moves, the same span", 3)):
        print(f"  {name:32s} {np.nanmedian(E[ok, j]):5.2f} / {np.nanmean(E[ok, j]):5.2f}"
              f"            | {np.nanmean(E[~ok, j]) if (~ok).any() else float('nan'):5.2f}")
    m = ~np.isnan(A[:, 0]) & (A[:, 5] > 0)
    print("agent, before its first contact    median / mean / p90 (successes' agents that touched)")
    for name, j in (("first contact [s]", 0), ("turning on the spot [s]", 1),
                    ("slow, < 0.3 m/s [s]", 2), ("fast [s]", 3), ("path [m]", 4)):
        x = A[m, j]
        print(f"  {name:32s} {np.median(x):5.2f} / {x.mean():5.2f} / {np.percentile(x, 90):5.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
