"""Where a transport student fails: stalls, and whether the teacher gets out of them.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/transport_stalls.py policies/transport_ours [more policy dirs]

Per policy: 200 episodes on validation seeds (run seed 99's range, episodes 100..299: past the
100 that DAgger validates on, never the evaluation seeds), 15 s each. A failure is "stalled" when
the payload ends >= 0.3 m from the goal having come < 0.1 m closer. Then the teacher
(`core.teacher`) takes over every world for 15 s more: how many stalled worlds it brings in.
Also the mean |student - teacher| action (m/s, rad/s) over the last 5 s, stalled vs the rest.
Stdout only.
"""
from __future__ import annotations

import argparse

import numpy as np
from transport_overlap import policy_act

from etcc_agent.core.observation import OBS_INDEX as I
from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TransportTeacher
from etcc_sim.env import BatchEnv
from etcc_training.train import world_seed


def main(paths) -> None:
    task = load_task("transport")
    teacher = TransportTeacher(task)
    seeds = [world_seed(99, 100 + i) for i in range(200)]
    exy = [I["e_x"], I["e_y"]]
    for path in paths:
        pol = load_policy(path)
        act = policy_act(pol)
        env = BatchEnv(task, n_envs=len(seeds), scheme=pol.manifest["scheme"])
        obs = env.reset(seeds)
        st = env.state
        e0 = np.linalg.norm(obs[:, 0, exy], axis=-1)
        diff = []
        for k in range(task.control.steps):
            a = act(obs, st)
            if k >= task.control.steps - 50:
                t = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
                diff.append(np.abs(a - t)[..., :2])
            obs, _, _, st = env.step(a)
        e = np.linalg.norm(obs[:, 0, exy], axis=-1)
        stalled = (e >= 0.3) & (e0 - e < 0.1)
        d = np.array(diff)
        for _ in range(task.control.steps):
            t = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
            obs, _, _, st = env.step(t)
        e2 = np.linalg.norm(obs[:, 0, exy], axis=-1)
        d_st, d_ok = d[:, stalled].mean((0, 1, 2)).round(3), d[:, ~stalled].mean((0, 1, 2)).round(3)
        print(f"{path}: success {100 * (e <= 0.1).mean():.1f} %, failures ending 0.1-0.3 m "
              f"{int(((e > 0.1) & (e < 0.3)).sum())}, stalled {int(stalled.sum())}; "
              f"|student - teacher| (v, w) last 5 s: stalled {d_st}, others {d_ok}; "
              "the teacher then brings in "
              f"{int((e2[stalled] <= 0.1).sum())} of the {int(stalled.sum())} stalled in 15 s",
              flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="*", default=["policies/transport_ours"],
                    help="policy directories (default: policies/transport_ours)")
    main(ap.parse_args().policies)
