"""PettingZoo ``ParallelEnv`` wrapper of ``BatchEnv`` with one world (B = 1).

    from etcc_sim.pz_env import EtccParallelEnv
    env = EtccParallelEnv("rotation", n_agents=5, scheme="ours")
    obs, infos = env.reset(seed=0)
    obs, rew, term, trunc, infos = env.step({a: env.action_space(a).sample() for a in env.agents})

Agents are named ``agent_0 .. agent_{N-1}`` (index i of docs/design.md). Spaces (gymnasium
``Box``, float32): observation ``[12]`` in ``OBS_LAYOUT`` order, unbounded; action
``[u_v, u_w, alpha]`` with bounds ``[-v_max, v_max] x [-w_max, w_max] x [-1, 1]`` (physical units,
clipped). Episodes end by time limit only (``truncations`` after ``task.control.steps``).
Per-agent ``infos`` carry the agent's ``f``, ``tau``, ``c`` and the world's ``e`` and
``messages``.
"""
from __future__ import annotations

import functools
from typing import Optional

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from etcc_sim.env import BatchEnv

__all__ = ["EtccParallelEnv"]


class EtccParallelEnv(ParallelEnv):
    """One world of a task as a PettingZoo parallel environment.

    Args:
        task: ``Task`` or task name/path.
        n_agents: N (default: the task's ``n_default``).
        scheme: communication scheme (``ours``, ``full``, ``nocom``, ``etc``, ``random``).
        randomize: per-episode payload randomisation on/off; None: as the task says.
        render_mode: None or ``"rgb_array"`` (a matplotlib snapshot, ``etcc_sim.figures``).
    """

    metadata = {"name": "etcc_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, task="rotation", n_agents: Optional[int] = None, scheme: str = "ours",
                 randomize: Optional[bool] = None, render_mode: Optional[str] = None):
        self.env = BatchEnv(task, n_envs=1, n_agents=n_agents, scheme=scheme, randomize=randomize)
        self.task = self.env.task
        self.possible_agents = [f"agent_{i}" for i in range(self.env.n)]
        self.agents: list[str] = []
        self.render_mode = render_mode
        ag = self.task.agent
        self._act_low = np.array([-ag.v_max, -ag.w_max, -1.0], dtype=np.float32)
        self._last_obs = None

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent):
        return spaces.Box(-np.inf, np.inf, shape=(12,), dtype=np.float32)

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent):
        return spaces.Box(self._act_low, -self._act_low, dtype=np.float32)

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        obs = self.env.reset(seeds=None if seed is None else [seed])[0]
        self.agents = list(self.possible_agents)
        self._last_obs = obs
        return ({a: obs[i] for i, a in enumerate(self.agents)},
                {a: {} for a in self.agents})

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() after the episode ended: call reset()")
        a = np.zeros((1, self.env.n, 3))
        for i, name in enumerate(self.possible_agents):
            if name in actions:
                a[0, i] = np.asarray(actions[name], dtype=float).reshape(3)
        obs, rew, done, info = self.env.step(a)
        obs, rew = obs[0], rew[0]
        self._last_obs = obs
        names = list(self.agents)
        trunc = bool(done[0])
        observations = {n: obs[i] for i, n in enumerate(names)}
        rewards = {n: float(rew[i]) for i, n in enumerate(names)}
        terminations = {n: False for n in names}
        truncations = {n: trunc for n in names}
        infos = {n: {"f": info["f"][0, i], "tau": float(info["tau"][0, i]),
                     "c": info["c"][0, i], "e": info["e"][0],
                     "messages": int(info["messages"][0])} for i, n in enumerate(names)}
        if trunc:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from etcc_sim.figures import snapshot_rgb
        return snapshot_rgb(self.env.worlds[0], gamma=self.env.gamma[0])

    def close(self):
        pass

    def state(self) -> np.ndarray:
        """Global state: all agents' observations concatenated ``[N * 12]``."""
        return np.asarray(self._last_obs, dtype=np.float32).reshape(-1)
