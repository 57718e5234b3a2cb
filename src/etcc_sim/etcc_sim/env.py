"""Batched multi-agent environment: B pymunk worlds + the paper's communication loop (no rclpy).

``BatchEnv(task, n_envs=B, n_agents=N, scheme="ours", seed=0)`` steps B independent
``etcc_sim.physics.World``s in a Python loop and runs the ROS-free core (``etcc_agent.core``),
vectorised over B, in the order of the paper's Algorithm 1. One ``step(action)`` is one control
period ``dT``:

1. every world advances ``dT`` with ``u = action[..., :2]`` (clipped) and measures each agent's
   mean contact force ``f_i`` and torque ``tau_i`` over the period;
2. ``nbr = grouping.knn_mask(agent_pos, K)`` at the new positions;
3. ``gamma = trigger.links(scheme, alpha, nbr)`` with ``alpha = action[..., 2]``: the alpha output
   with this action is the communication input of the next exchange (paper Sec. IV-B.3);
4. ``c <- [f, tau]`` then ``consensus.rounds_for(scheme, dT, dt)`` rounds over ``gamma``
   (``consensus.estimate``): the estimate the agents see in the next observation;
5. ``obs = observation.build(...)``, ``reward = reward.compute(e, gamma, ...)``.

At reset ``c = 0`` (no contact yet), no link has been charged and ``u = 0`` (the last executed
command, in ``state`` and ``info``: what the ``turn_latch`` memory reads). Shapes:
``obs [B, N, 12]`` (``observation.OBS_LAYOUT``), ``reward [B, N]``, ``done [B]``. Actions are
physical: ``u_v`` [m/s], ``u_w`` [rad/s], ``alpha`` in [-1, 1]; all three are clipped.

This module also satisfies ``etcc_training.envs``: ``reset(seeds=...)`` and ``step`` whose
last return value is the info dict.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from etcc_agent.core import consensus, grouping, observation, reward, trigger
from etcc_agent.core.task import Task, load_task
from etcc_sim.physics import World, finish_batch

__all__ = ["BatchEnv"]

_FIELDS = ("payload_pos", "payload_yaw", "payload_vel", "payload_omega", "goal_pos", "goal_yaw",
           "agent_pos", "agent_yaw", "agent_vel", "f", "tau")


def _fast_obs(e, st, c) -> np.ndarray:
    """``observation.build`` for the stacked arrays of one step, without its broadcasting
    machinery (it dominated a step at small B). Bit-identical to ``observation.build``
    (tests/test_env.py checks it); ``e [B, 3]`` is ``observation.error`` of the state."""
    B, N = c.shape[:2]
    obs = np.empty((B, N, 12), dtype=np.float32)
    obs[..., 0:3] = e.astype(np.float32)[:, None, :]
    obs[..., 3:5] = st["payload_vel"].astype(np.float32)[:, None, :]
    obs[..., 5] = st["payload_omega"].astype(np.float32)[:, None]
    obs[..., 6:8] = st["agent_pos"]
    obs[..., 8] = st["agent_yaw"]
    obs[..., 9:12] = c
    return obs


class BatchEnv:
    """B worlds of one task with N agents each.

    Args:
        task: ``Task`` or task name/path.
        n_envs: B.
        n_agents: N (default: the task's ``n_default``).
        scheme: communication scheme (``trigger.SCHEMES``): ours, full, nocom, etc, random.
        seed: base seed; world b draws its episodes from ``default_rng([seed, b])``, the
            ``random`` scheme from ``default_rng([seed, B, 1])``.
        randomize: per-episode payload randomisation (``task.randomization``) on (True) or
            off (False); None (default): as the task says (``task.randomization.enabled``,
            e.g. a trainer's ``task.with_randomization(cfg.randomization)``).
        auto_reset: reset a world as soon as its episode ends; the returned observation is then
            the new episode's first and ``info["terminal_obs"]`` holds the last one.
        run_consensus: False skips the consensus rounds (``c = [f, tau]``): benchmarking only.

    Attributes:
        rounds: consensus rounds per control period of the scheme.
        t: control steps taken in each world's current episode ``[B]``.
    """

    def __init__(self, task, n_envs: int = 1, n_agents: Optional[int] = None,
                 scheme: str = "ours", seed: int = 0, randomize: Optional[bool] = None,
                 auto_reset: bool = False, run_consensus: bool = True):
        task = task if isinstance(task, Task) else load_task(task)
        if randomize is not None and randomize != task.randomization.enabled:
            task = task.with_randomization(randomize)
        self.task = task
        self.B = int(n_envs)
        if self.B < 1:
            raise ValueError(f"n_envs must be >= 1, got {n_envs!r}")
        self.n = self.task.team.check_n(self.task.team.n_default if n_agents is None else n_agents)
        self.scheme = trigger.check_scheme(scheme)
        ctl = self.task.control
        self.rounds = consensus.rounds_for(scheme, ctl.dT, ctl.dt) if run_consensus else 0
        self.k = ctl.k
        self.K = self.task.team.K
        self.steps = ctl.steps
        self.auto_reset = bool(auto_reset)
        self.seed = seed
        self.worlds = [World(self.task, self.n, seed=[int(seed), b]) for b in range(self.B)]
        self.link_rng = np.random.default_rng([int(seed), self.B, 1])
        lo = np.array([-self.task.agent.v_max, -self.task.agent.w_max, -1.0])
        self._amin, self._amax = lo, -lo
        self.t = np.zeros(self.B, dtype=np.int64)
        self.c = np.zeros((self.B, self.n, 3))
        self.gamma = np.zeros((self.B, self.n, self.n), dtype=bool)
        self._st = self._gather([w.state for w in self.worlds])

    # ------------------------------------------------------------------------------------------
    def _gather(self, states) -> dict:
        """The stacked state fields, plus ``u [B, N, 2]`` = zeros: no command executed yet."""
        st = {k: np.stack([getattr(s, k) for s in states]) for k in _FIELDS}
        st["u"] = np.zeros((len(states), self.n, 2))
        return st

    def _obs(self, st: dict, c: np.ndarray) -> np.ndarray:
        return observation.build(st["payload_pos"], st["payload_yaw"], st["payload_vel"],
                                 st["payload_omega"], st["goal_pos"], st["goal_yaw"],
                                 st["agent_pos"], st["agent_yaw"], c, self.task.yaw_symmetry)

    def reset(self, seeds: Optional[Sequence[int]] = None) -> np.ndarray:
        """Start a new episode in every world.

        Args:
            seeds: one seed per world (reproducible episodes), or None to continue each world's
                generator.

        Returns:
            ``obs`` float32 ``[B, N, 12]``.
        """
        if seeds is not None:
            seeds = [int(s) for s in seeds]
            if len(seeds) != self.B:
                raise ValueError(f"reset needs {self.B} seeds, got {len(seeds)}")
        states = [w.reset(None if seeds is None else seeds[b]) for b, w in enumerate(self.worlds)]
        self.t[:] = 0
        self.c[:] = 0.0
        self.gamma[:] = False
        self._st = self._gather(states)
        return self._obs(self._st, self.c)

    def reset_world(self, b: int, seed: Optional[int] = None) -> np.ndarray:
        """Reset world ``b`` only; returns its observation ``[N, 12]``."""
        state = self.worlds[b].reset(seed)
        self.t[b] = 0
        self.c[b] = 0.0
        self.gamma[b] = False
        st = self._gather([state])
        self._st = {k: v.copy() for k, v in self._st.items()}
        for k in (*_FIELDS, "u"):
            self._st[k][b] = st[k][0]
        return self._obs(st, self.c[b:b + 1])[0]

    def clip_action(self, action) -> np.ndarray:
        """``action [B, N, 3]`` clipped to ``|u_v| <= v_max, |u_w| <= w_max, |alpha| <= 1``."""
        a = np.asarray(action, dtype=float)
        if a.shape != (self.B, self.n, 3):
            raise ValueError(f"action must have shape [{self.B}, {self.n}, 3], got {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError("action holds NaN or inf")
        return np.minimum(np.maximum(a, self._amin), self._amax)

    def step(self, action):
        """One control period in every world.

        Args:
            action: ``[B, N, 3]`` = ``(u_v [m/s], u_w [rad/s], alpha)``, clipped.

        Returns:
            ``obs [B, N, 12]`` float32, ``reward [B, N]`` float32, ``done [B]`` bool and ``info``:
            ``e [B, 3]`` (error after the step), ``gamma [B, N, N]`` (links used this period),
            ``nbr [B, N, N]``, ``c [B, N, 3]`` (estimates after consensus), ``f [B, N, 2]``,
            ``tau [B, N]``, ``messages [B]`` (estimates sent this period: rounds * links),
            ``success [B]`` (task criterion on e), ``t [B]`` (steps into the episode), the state
            fields (``payload_pos`` ...), and with auto-reset ``terminal_obs [B, N, 12]``.
        """
        a = self.clip_action(action)
        u = np.ascontiguousarray(a[..., :2])
        for b, w in enumerate(self.worlds):
            w.advance(u[b])
        batch = finish_batch(self.worlds, u)
        self.t += 1
        st = {k: batch[k] for k in _FIELDS}
        st["u"] = u
        nbr = grouping.knn_mask(st["agent_pos"], self.K)
        gamma = trigger.links(self.scheme, a[..., 2], nbr, self.link_rng)
        c = consensus.estimate(st["f"], st["tau"], gamma, self.k, self.rounds)
        e = np.empty((self.B, 3))
        e[:, :2] = st["payload_pos"] - st["goal_pos"]
        e[:, 2] = self.task.yaw_error(st["payload_yaw"], st["goal_yaw"])   # observation.yaw_error
        rw = self.task.reward
        r = reward.compute(e, gamma, st["agent_pos"], st["payload_pos"], rw.lambda1, rw.lambda2,
                           rw.delta, nbr)                      # Eq. (reward): j in N_i
        obs = _fast_obs(e, st, c)
        done = self.t >= self.steps
        self.c, self.gamma, self._st = c, gamma, st
        info = dict(st, e=e, gamma=gamma, nbr=nbr, c=c, alpha=a[..., 2],
                    messages=gamma.sum((-1, -2)) * self.rounds,
                    success=self.task.success.check(e), t=self.t.copy())
        if self.auto_reset and done.any():
            info["terminal_obs"] = obs.copy()
            for b in np.flatnonzero(done):
                obs[b] = self.reset_world(int(b))
        return obs, r.astype(np.float32), done, info

    # ------------------------------------------------------------------------------------------
    @property
    def state(self) -> dict:
        """Stacked state fields of the latest step/reset (``payload_pos [B, 2]`` ...) and ``u
        [B, N, 2]``, the command each agent executed in the last step (clipped; zeros in a world
        just reset): what the ``observation.turn_latch`` memory reads, from the reset on."""
        return self._st
