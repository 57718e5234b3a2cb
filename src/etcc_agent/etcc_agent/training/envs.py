"""The environment interface the trainer and the evaluator use, and how it is obtained.

``make_env(task, n_agents, n_envs, scheme)`` returns an object with

    reset(seeds: list[int]) -> obs float32 [B, N, 12]
    step(action [B, N, 3])  -> (obs [B, N, 12], reward [B, N], info)

where ``action = [u_v, u_w, alpha]`` is already scaled to the task's limits and ``info`` holds at
least ``e [B, 3]`` (error after the step), ``gamma [B, N, N]`` (the symmetric links that carried
estimates this period), ``nbr [B, N, N]`` (the K-nearest mask), ``f [B, N, 2]``, ``tau [B, N]``
(each agent's measured contact force/torque), ``c [B, N, 3]`` (the estimates after consensus),
``payload_pos [B, 2]``, ``payload_yaw [B]``, ``agent_pos [B, N, 2]``, ``goal_pos [B, 2]``, and

    state() -> dict of the current state (``payload_pos``, ``payload_yaw``, ``goal_pos``,
               ``goal_yaw``, ``agent_pos``, ``agent_yaw``, ...) and ``e [B, 3]``

which the trainer uses for the goal of ``ego`` policy inputs and for the pusher's privileged
state (guided exploration).

``etcc_sim.env.BatchEnv`` is used when it is importable (the simulator package's batched env).
Otherwise ``CoreBatchEnv`` below is used: ``etcc_sim.physics.World`` per world plus the core
functions in the order of the paper's Algorithm 1, so training does not wait for the batched env.
Each control period:

1. every world advances one period with ``u`` (``World.step``) and reports ``f_i, tau_i``;
2. ``nbr`` = K-nearest mask of the new positions; ``gamma = trigger.links(scheme, alpha, nbr)``
   with the alpha just output (the trigger decides the exchange of the *next* decision);
3. ``c = consensus.estimate(f, tau, gamma, k, rounds_for(scheme))``;
4. ``obs = observation.build(...)``; ``reward = reward.compute(e, gamma, ...)`` from the task file.

At reset ``c = 0`` (no contact yet) and no link is charged.
"""
from __future__ import annotations

import numpy as np

from ..core import consensus, grouping, observation, reward, trigger

__all__ = ["make_env", "CoreBatchEnv", "env_backend"]


class CoreBatchEnv:
    """B independent ``World``s stepped in a loop, communication and reward vectorised."""

    backend = "etcc_agent.training.envs.CoreBatchEnv"

    def __init__(self, task, n_agents: int, n_envs: int, scheme: str):
        from etcc_sim.physics import World  # noqa: local import keeps core importable alone

        self.task, self.n, self.B = task, int(n_agents), int(n_envs)
        self.scheme = trigger.check_scheme(scheme)
        self.rounds = consensus.rounds_for(scheme, task.control.dT, task.control.dt)
        self.worlds = [World(task, self.n) for _ in range(self.B)]
        self.rngs = [np.random.default_rng(0) for _ in range(self.B)]
        self.states = [None] * self.B

    def _gather(self):
        S = self.states
        g = lambda k: np.stack([np.asarray(getattr(s, k), float) for s in S])  # noqa: E731
        return {k: g(k) for k in ("payload_pos", "payload_yaw", "payload_vel", "payload_omega",
                                  "goal_pos", "goal_yaw", "agent_pos", "agent_yaw", "f", "tau")}

    def _obs(self, st, c):
        return observation.build(st["payload_pos"], st["payload_yaw"], st["payload_vel"],
                                 st["payload_omega"], st["goal_pos"], st["goal_yaw"],
                                 st["agent_pos"], st["agent_yaw"], c, self.task.yaw_symmetry)

    def state(self) -> dict:
        return _with_error(self._gather(), self.task)

    def reset(self, seeds):
        seeds = [int(s) for s in seeds]
        if len(seeds) != self.B:
            raise ValueError(f"reset needs {self.B} seeds, got {len(seeds)}")
        for b, s in enumerate(seeds):
            self.states[b] = self.worlds[b].reset(s)
            self.rngs[b] = np.random.default_rng([s, 0x5EED])
        st = self._gather()
        return self._obs(st, np.zeros((self.B, self.n, 3)))

    def step(self, action):
        action = np.asarray(action, dtype=float)
        if action.shape != (self.B, self.n, 3):
            raise ValueError(f"action must be [{self.B}, {self.n}, 3], got {action.shape}")
        for b in range(self.B):
            self.states[b] = self.worlds[b].step(action[b, :, :2])
        st = self._gather()
        nbr = grouping.knn_mask(st["agent_pos"], self.task.team.K)
        if self.scheme == "random":
            gamma = np.stack([trigger.links("random", None, nbr[b], self.rngs[b])
                              for b in range(self.B)])
        else:
            gamma = trigger.links(self.scheme, action[..., 2], nbr)
        c = consensus.estimate(st["f"], st["tau"], gamma, self.task.control.k, self.rounds)
        e = self.task.error(st["payload_pos"], st["payload_yaw"], st["goal_pos"],
                            st["goal_yaw"])
        rw = self.task.reward
        r = reward.compute(e, gamma, st["agent_pos"], st["payload_pos"], rw.lambda1, rw.lambda2,
                           rw.delta, nbr)                      # Eq. (reward): j in N_i
        info = dict(st, e=e, gamma=gamma, nbr=nbr, c=c)
        return self._obs(st, c), r.astype(np.float32), info


def _with_error(st: dict, task) -> dict:
    """``st`` plus its error vector ``e [B, 3]`` (``task.error``: ``observation.error`` with the
    task's yaw symmetry), for ``state()``."""
    return dict(st, e=task.error(st["payload_pos"], st["payload_yaw"], st["goal_pos"],
                                 st["goal_yaw"]))


def env_backend() -> str:
    """Which implementation ``make_env`` returns (for manifests and logs)."""
    try:
        from etcc_sim.env import BatchEnv  # noqa: F401
        return "etcc_sim.env.BatchEnv"
    except ImportError:
        return CoreBatchEnv.backend


def make_env(task, n_agents: int, n_envs: int, scheme: str):
    """The batched env for the trainer/evaluator (see the module docstring)."""
    try:
        from etcc_sim.env import BatchEnv
    except ImportError:
        return CoreBatchEnv(task, n_agents, n_envs, scheme)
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
