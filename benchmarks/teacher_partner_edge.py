"""Trace one transport teacher episode: which edge and slot each agent heads for, every 0.5 s.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/teacher_partner_edge.py mass=1.3 1023                          # as shipped
    python benchmarks/teacher_partner_edge.py mass=1.3 1023 follow_partner_edge=true stuck_speed=0.1

Arguments: a payload condition (``nominal``, ``mass=F``, ``friction=F``: as
``python -m etcc_sim.teacher_eval --conditions``), a world seed, then ``TeacherParams`` fields
as FIELD=VALUE. Scheme ``full``. Per line: time, the payload's distance to the goal, speed and
yaw rate, each agent's contact force on it, then per agent the edge and the coordinate along it
of its slot, EDGE when it pushes on that edge, TURN when it is in the turning phase, far1 while
it travels, and its command (u_v, u_w). Stdout only. This is how the edge disagreement behind
``follow_partner_edge`` was found (docs/method.md, "The partner's edge").
"""
from __future__ import annotations

import sys

import numpy as np

from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TeacherParams, TransportTeacher, parse_overrides
from etcc_sim.env import BatchEnv
from etcc_sim.teacher_eval import scaled


def main(argv) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    cond, seed = argv[0], int(argv[1])
    task = load_task("transport")
    tk = task if cond == "nominal" else scaled(task, cond)
    teacher = TransportTeacher(tk, **parse_overrides(TeacherParams, argv[2:], flag="FIELD=VALUE"))
    seen = []
    heading = teacher._heading

    def record(sc, slot, on_edge, turning):        # what act_one decided, per agent
        out = heading(sc, slot, on_edge, turning)
        seen.append((slot[0], slot[1], on_edge, turning, out[3]))
        return out

    teacher._heading = record
    env = BatchEnv(tk, n_envs=1, scheme="full")
    obs = env.reset([seed])
    st = env.state
    for t in range(tk.control.steps):
        seen.clear()
        a = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
        obs, _, _, st = env.step(a)
        if t % 5:
            continue
        e = np.linalg.norm(st["payload_pos"][0] - st["goal_pos"][0])
        f = np.linalg.norm(st["f"][0], axis=-1)
        agents = " | ".join(
            f"edge{k} t{tt:.2f} {'EDGE' if on else ''}{'TURN' if turn else 'push'} far{int(far)}"
            f" u=({a[0, i, 0]:+.2f},{a[0, i, 1]:+.2f})"
            for i, (k, tt, on, turn, far) in enumerate(seen))
        v = np.linalg.norm(st["payload_vel"][0])
        print(f"{(t + 1) * tk.control.dT:5.1f}s e={e:.2f} v={v:.2f}"
              f" w={st['payload_omega'][0]:+.2f} f={np.round(f, 1)} {agents}")
    print(f"final error {np.linalg.norm(st['payload_pos'][0] - st['goal_pos'][0]):.3f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
