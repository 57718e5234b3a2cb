"""The environment interface the trainer and the evaluator use, and how it is obtained.

``make_env(task, n_agents, n_envs, scheme)`` returns an object with

    reset(seeds: list[int]) -> obs float32 [B, N, 12]
    step(action [B, N, 3])  -> (obs [B, N, 12], reward [B, N], info)

where ``action = [u_v, u_w, alpha]`` is already scaled to the task's limits and ``info`` holds at
least ``e [B, 3]`` (error after the step), ``gamma [B, N, N]`` (the symmetric links that carried
estimates this period), ``nbr [B, N, N]`` (the K-nearest mask), ``f [B, N, 2]``, ``tau [B, N]``
(each agent's measured contact force/torque), ``c [B, N, 3]`` (the estimates after consensus),
``payload_pos [B, 2]``, ``payload_yaw [B]``, ``agent_pos [B, N, 2]``, ``goal_pos [B, 2]``,
``u [B, N, 2]`` (the executed, clipped command: what the ``turn_latch`` memory reads), and

    state() -> dict of the current state (``payload_pos``, ``payload_yaw``, ``goal_pos``,
               ``goal_yaw``, ``agent_pos``, ``agent_yaw``, ..., ``u``: zeros after a reset)
               and ``e [B, 3]``

so a caller feeds a memory policy ``turn_latch(st["u"])`` with ``st`` the reset's ``state()``
and then each step's ``info``, with no special case at the start.

which the trainer uses for the goal of ``ego`` policy inputs and for the pusher's privileged
state (guided exploration).

It is ``etcc_sim.env.BatchEnv`` (the simulator package's batched env, which runs the paper's
Algorithm 1 over B worlds) behind a thin adapter.
"""
from __future__ import annotations

import numpy as np

__all__ = ["make_env", "env_backend"]


def _with_error(st: dict, task) -> dict:
    """``st`` plus its error vector ``e [B, 3]`` (``task.error``: ``observation.error`` with the
    task's yaw symmetry), for ``state()``."""
    return dict(st, e=task.error(st["payload_pos"], st["payload_yaw"], st["goal_pos"],
                                 st["goal_yaw"]))


def env_backend() -> str:
    """Which implementation ``make_env`` returns (for manifests and logs)."""
    return _BatchEnvAdapter.backend


def make_env(task, n_agents: int, n_envs: int, scheme: str):
    """The batched env for the trainer/evaluator (see the module docstring)."""
    from etcc_sim.env import BatchEnv
    return _BatchEnvAdapter(BatchEnv, task, n_agents, n_envs, scheme)


class _BatchEnvAdapter:
    """Thin adapter from ``etcc_sim.env.BatchEnv`` to the interface above."""

    backend = "etcc_sim.env.BatchEnv"

    def __init__(self, cls, task, n_agents, n_envs, scheme):
        self.env = cls(task, n_agents=n_agents, n_envs=n_envs, scheme=scheme)
        self.n, self.B = n_agents, n_envs

    def state(self) -> dict:
        return _with_error({k: np.asarray(v) for k, v in self.env.state.items()}, self.env.task)

    def reset(self, seeds):
        out = self.env.reset(seeds=list(seeds))
        return np.asarray(out[0] if isinstance(out, tuple) else out, np.float32)

    def step(self, action):
        out = self.env.step(np.asarray(action, float))
        obs, rew, info = out[0], out[1], out[-1]
        return np.asarray(obs, np.float32), np.asarray(rew, np.float32), dict(info)
