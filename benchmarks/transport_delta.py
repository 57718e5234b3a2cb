"""How far transport agents get from the payload under the teacher: picks Eq. (reward)'s delta.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/transport_delta.py          # dev seeds 1000..1099, the teacher, ours

Prints the distance |x_i - x| (agent to payload centroid) at the start and over all steps, and
the share of agent-steps beyond candidate deltas (config/tasks/transport.yaml's reward block
quotes it). Stdout only.
"""
import numpy as np

from etcc_agent.core.observation import OBS_INDEX as I
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TransportTeacher
from etcc_sim.env import BatchEnv


def main() -> None:
    task = load_task("transport")
    teacher = TransportTeacher(task)
    seeds = list(range(1000, 1100))
    env = BatchEnv(task, n_envs=len(seeds), scheme="ours")
    obs = env.reset(seeds)
    st = env.state
    D = []
    for _ in range(task.control.steps):
        a = teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])
        payload = obs[..., [I["e_x"], I["e_y"]]] + st["goal_pos"][:, None, :]
        D.append(np.linalg.norm(obs[..., [I["x_i"], I["y_i"]]] - payload, axis=-1))
        obs, _, _, st = env.step(a)
    D = np.array(D)
    print(f"at the start: max {D[0].max():.2f} m, p95 {np.percentile(D[0], 95):.2f} m; every step: "
          f"p99 {np.percentile(D, 99):.2f} m; after 3 s: p99 {np.percentile(D[30:], 99):.2f} m")
    for d in (1.2, 1.0, 0.9, 0.8):
        print(f"delta {d} m: {100 * (D > d).mean():.2f} % of agent-steps beyond, "
              f"{100 * (D[30:] > d).mean():.2f} % after 3 s")


if __name__ == "__main__":
    main()
