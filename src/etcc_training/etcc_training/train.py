"""`etcc train`: MADDPG training of the shared actor, one readable loop (CleanRL style).

    etcc train --task transport --scheme ours --preset fast --run-dir runs/transport_ours \\
               [--config extra.yaml] [--set key=value ...] [--export-to policies/transport_ours]
    etcc train --resume runs/transport_ours [--set max_minutes=30 ...]
    etcc train --export-only runs/transport_ours --export-to policies/transport_ours

Nothing is overwritten without a flag: a run dir that holds a run needs ``--resume`` (continue)
or ``--force`` (start over: its files are deleted first); ``--resume`` needs the dir's
``checkpoint.pt``; ``--export-to`` a directory holding a policy needs ``--force``. Everything is
checked (task file, N, keys, values) before the run dir is created; a problem is one line and
exit status 2. Progress lines (stderr) read the run's ``progress.csv`` and give an ETA counting
both ``episodes`` and ``max_minutes``; the end is a short summary (``summary.yaml`` has it all).

A run directory holds ``config.yaml`` (the resolved ``TrainConfig``), ``command.txt``,
``progress.csv`` (one row per world-episode), ``checkpoint.pt`` (networks, optimisers,
normaliser, counters, RNG states and optionally the replay buffer; written to a temporary file and
renamed, every ``checkpoint_minutes`` and at the end) and ``policy/`` (the exported actor, see
``etcc_agent.core.policy``).

Seeds: run seed ``s`` in 0..99 trains on world seeds ``s * 10^7 + episode`` (episode < 10^7), all
below 10^9; ``etcc evaluate`` uses world seeds from 10^9 up, so the two never overlap.

Loop: all ``n_envs`` worlds start together and run the task's fixed horizon (time limit only: the
TD target always bootstraps). Every parallel step adds ``n_envs`` joint transitions; every
``update_every`` parallel steps, ``updates_per_round`` gradient updates (once the buffer holds
``learning_starts`` transitions). ``train()`` is that loop in a dozen lines; its parts follow it
in the order they run (``_start_run``, ``_run_batch`` with ``_Exploration``, ``_act`` and
``_learn``, ``_bc_warm_start``, ``_ProgressLog``, ``_checkpoint``, ``_finish``). Every
hyper-parameter is a field of ``config.TrainConfig``.
"""
from __future__ import annotations

import argparse
import contextlib
import csv
import dataclasses
import math
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from .guide import GUIDE_KEYS  # the state keys the guides read (etcc_training/guide.py)

TRAIN_SEED_STRIDE = 10_000_000
EVAL_SEED_BASE = 1_000_000_000
CSV_FIELDS = ("episode", "env_steps", "updates", "wall_s", "reward1", "reward", "error",
              "comm_rate", "C", "success")


def world_seed(run_seed: int, episode: int) -> int:
    """Training world seed of world-episode ``episode`` of a run with seed ``run_seed``."""
    if episode >= TRAIN_SEED_STRIDE:
        raise ValueError("more than 10^7 episodes in one run would overlap the next seed range")
    return run_seed * TRAIN_SEED_STRIDE + episode


def git_commit(root: Path) -> str:
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                             text=True, timeout=10).stdout.strip()
        return sha or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def error_norm(task, e: np.ndarray) -> np.ndarray:
    """The task's control error ||e(T)||: position for transport, |yaw| for rotation."""
    from etcc_agent.core import metrics
    comp = "yaw" if task.goal.track_yaw and task.success.position_tol is None else (
        "position" if not task.goal.track_yaw else "all")
    return metrics.final_error(e, comp)


def init_actor_from(agent, cfg, path: Path) -> None:
    """Load an exported actor (``actor.npz`` + ``manifest.yaml``: e.g. a DAgger run's
    ``policy/``) into ``agent``'s actor and target actor, and its normaliser into the running
    statistics (kept frozen by the loop). The layout and shape must match ``cfg``."""
    import torch
    import yaml
    from torch import nn

    from .config import ConfigError
    path = Path(path)
    try:
        man = yaml.safe_load((path / "manifest.yaml").read_text())
        arrays = dict(np.load(path / "actor.npz"))
    except (OSError, ValueError, yaml.YAMLError) as e:
        raise ConfigError(f"init_actor: cannot read {path}: {e}") from None
    if man.get("observation", {}).get("name") != cfg.obs_layout:
        raise ConfigError(f"init_actor: {path} reads layout "
                          f"{man.get('observation', {}).get('name')!r}, "
                          f"this run {cfg.obs_layout!r}")
    lins = [m for m in agent.actor.net if isinstance(m, nn.Linear)]
    if len(lins) != sum(1 for k in arrays if k.startswith("W")):
        raise ConfigError(f"init_actor: {path} has another number of layers than this run")
    with torch.no_grad():
        for i, m in enumerate(lins):
            W, b = arrays[f"W{i}"], arrays[f"b{i}"]
            if tuple(W.shape) != tuple(m.weight.shape):
                raise ConfigError(f"init_actor: {path} W{i} is {W.shape}, this run "
                                  f"{tuple(m.weight.shape)} (hidden/layers)")
            m.weight.copy_(torch.as_tensor(W))
            m.bias.copy_(torch.as_tensor(b))
    mean = np.asarray(man["observation"]["mean"], float)
    std = np.asarray(man["observation"]["std"], float)
    agent.norm.mean, agent.norm.var = mean, np.maximum(std - agent.norm.eps, 0.0) ** 2
    agent.norm.count = 1e12
    agent.sync_norm()
    agent.actor_t.load_state_dict(agent.actor.state_dict())


def _device(name: str):
    import torch
    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    return torch.device(name)


def _atomic_save(obj, path: Path) -> None:
    import torch
    tmp = path.with_name(path.name + ".tmp")
    torch.save(obj, tmp)
    os.replace(tmp, path)


def _truncate_csv(path: Path, episode: int) -> None:
    """Drop rows written after the checkpoint (a run killed between checkpoints)."""
    if not path.exists():
        return
    with open(path, newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if int(r["episode"]) < episode]
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, CSV_FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def export_policy(agent, cfg, task, n_agents: int, out_dir: Path, training: dict) -> Path:
    """Write the actor to ``out_dir`` in the torch-free format of ``core.policy``."""
    from etcc_agent.core.observation import LAYOUTS
    from etcc_agent.core.policy import ACTION_LAYOUT, save_policy

    from .maddpg import OBS_CLIP

    arrays = agent.actor_arrays()
    mean, std = arrays.pop("obs_mean"), arrays.pop("obs_std")
    manifest = {
        "task": task.name, "scheme": cfg.scheme,
        "n_agents_trained": int(n_agents), "K_trained": int(task.team.K),
        "task_file": str(Path(task.path).name),
        "observation": {"name": cfg.obs_layout, "layout": list(LAYOUTS[cfg.obs_layout]),
                        "mean": [float(x) for x in mean],
                        "std": [float(x) for x in std], "clip": float(OBS_CLIP)},
        "action": {"layout": list(ACTION_LAYOUT),
                   "scale": [float(task.agent.v_max), float(task.agent.w_max), 1.0],
                   "note": "actor outputs tanh in [-1, 1]; multiplied by scale; alpha >= 0 "
                           "triggers communication"},
        "network": {"type": "mlp", "hidden": [cfg.hidden] * cfg.layers, "activation": "relu",
                    "output_activation": "tanh", "inputs": len(LAYOUTS[cfg.obs_layout]),
                    "outputs": len(ACTION_LAYOUT)},
        "training": training,
    }
    # a manifest of an earlier export is replaced whole: its evaluation figures belong to other
    # weights (`etcc evaluate --update-manifests` writes them again)
    save_policy(out_dir, arrays, manifest)
    return Path(out_dir)


# ----------------------------------------------------------------------------------------------
# the training loop: train() below, in the order it runs; every part is a few lines
# ----------------------------------------------------------------------------------------------
@dataclasses.dataclass
class _Run:
    """What one training run holds while ``train()`` runs: the fixed parts (config, task, agent,
    replay buffer, env, generator) and the counters that a checkpoint saves."""
    cfg: Any
    run_dir: Path
    task: Any
    N: int
    dev: Any
    rng: np.random.Generator
    agent: Any
    buf: Any
    teacher: Any = None
    env: Any = None
    episode: int = 0             # world-episodes done (the next batch starts at this one)
    env_steps: int = 0           # joint transitions collected
    par_steps: int = 0           # parallel steps (each adds B transitions)
    wall_prev: float = 0.0       # run wall time of earlier sessions [s]
    t_start: float = 0.0         # this session's start (time.time())
    t_ckpt: float = 0.0          # the last checkpoint's time
    t_env: float = 0.0           # this session's time in env.reset/step [s]
    t_upd: float = 0.0           # ... in gradient updates [s]
    n_upd_session: int = 0
    steps_session: int = 0

    @property
    def B(self) -> int:
        return self.cfg.n_envs

    @property
    def T(self) -> int:
        return self.task.control.steps

    @property
    def scale(self) -> np.ndarray:
        """Actor units [-1, 1] -> the env's physical action (u_v [m/s], u_w [rad/s], alpha)."""
        return np.array([self.task.agent.v_max, self.task.agent.w_max, 1.0], np.float32)

    @property
    def learning_starts(self) -> int:
        return self.cfg.learning_starts or self.cfg.batch_size * self.T

    @property
    def ckpt_path(self) -> Path:
        return self.run_dir / "checkpoint.pt"

    @property
    def csv_path(self) -> Path:
        return self.run_dir / "progress.csv"

    def wall(self) -> float:
        """The run's wall time so far [s] (all sessions)."""
        return self.wall_prev + time.time() - self.t_start


def _start_run(cfg, run_dir: Path, resume: bool, command: str) -> _Run:
    """Seed, build the agent, replay buffer and env; restore the checkpoint on resume; write
    ``config.yaml`` and append ``command.txt``."""
    import torch
    import yaml

    from etcc_agent.core.task import load_task

    from .envs import make_env
    from .maddpg import MADDPG, ReplayBuffer, obs_dim

    run_dir.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.threads)
    task = load_task(cfg.task).with_randomization(cfg.randomization)
    N = cfg.n_agents or task.team.n_default
    task.team.check_n(N)
    dev = _device(cfg.device)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng([cfg.seed, 0xE7CC])
    run = _Run(cfg, run_dir, task, N, dev, rng, MADDPG(N, cfg, dev),
               ReplayBuffer(cfg.buffer_size, N, obs_dim(cfg)))
    resuming = resume and run.ckpt_path.exists()
    if cfg.init_actor and not resuming:
        init_actor_from(run.agent, cfg, Path(cfg.init_actor))
    if cfg.bc_target == "teacher" or cfg.guide == "teacher":
        from . import guide
        from .config import ConfigError
        from .dagger import make_teacher, teacher_settings

        # the task's own decentralised teacher (dagger.make_teacher: transport's TransportTeacher,
        # rotation's AgreeingRotationTeacher), so a DAgger student of either task is fine-tuned
        # against the rule it was taught by
        try:
            settings = teacher_settings(task, cfg.teacher_set.split(), flag="teacher_set")
        except ValueError as e:
            raise ConfigError(str(e)) from None
        run.teacher = make_teacher(task, settings)
        guide.use_teacher(task, run.teacher)        # the guide acts with the same parameters
    if resuming:
        _restore(run)
    elif run.csv_path.exists():
        run.csv_path.unlink()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(cfg.to_dict(), sort_keys=False))
    with open(run_dir / "command.txt", "a") as fh:
        fh.write(command + "\n")
    run.env = make_env(task, N, run.B, cfg.scheme)
    run.t_start = run.t_ckpt = time.time()
    run.agent.sync_norm()
    return run


def _restore(run: _Run) -> None:
    """Networks, optimisers, normaliser, replay buffer, counters and RNG states from the
    checkpoint; progress rows written after it are dropped."""
    import torch
    ck = torch.load(run.ckpt_path, map_location=run.dev, weights_only=False)
    run.agent.load_state_dict(ck["agent"])
    if ck.get("replay") is not None:
        run.buf.load_state_dict(ck["replay"])
    run.episode, run.env_steps, run.par_steps, run.wall_prev = (
        ck["episode"], ck["env_steps"], ck["par_steps"], ck["wall_s"])
    run.rng.bit_generator.state = ck["rng"]
    torch.set_rng_state(ck["torch_rng"])
    _truncate_csv(run.csv_path, run.episode)


def _checkpoint(run: _Run) -> None:
    import torch
    _atomic_save({"agent": run.agent.state_dict(),
                  "replay": run.buf.state_dict() if run.cfg.checkpoint_replay else None,
                  "episode": run.episode, "env_steps": run.env_steps, "par_steps": run.par_steps,
                  "wall_s": run.wall(), "rng": run.rng.bit_generator.state,
                  "torch_rng": torch.get_rng_state(), "config": run.cfg.to_dict(),
                  "env_backend": _backend(run.env)}, run.ckpt_path)
    run.t_ckpt = time.time()


def _checkpoint_due(run: _Run) -> bool:
    m = run.cfg.checkpoint_minutes
    return m > 0 and time.time() - run.t_ckpt >= 60 * m


def _backend(env) -> str:
    return getattr(env, "backend", type(env).__name__)


@contextlib.contextmanager
def _stop_requests():
    """SIGTERM / SIGINT (kill, Ctrl-C, a session ending) ask the loop to stop after the current
    batch of episodes, then checkpoint and export as at the end. Yields a dict that holds
    ``"signal"`` once one came (handlers only in the main thread: tests call train() directly)."""
    got, old = {}, {}

    def _stop(signum, _frame):
        got["signal"] = signal.Signals(signum).name

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGTERM, signal.SIGINT):
            old[sig] = signal.signal(sig, _stop)
    try:
        yield got
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)


def _exploration_std(cfg, episode: int) -> float:
    """Exploration noise std of a batch starting at ``episode``: linear from ``noise_std`` to
    ``noise_std_final`` over ``noise_decay_episodes``."""
    frac = min(1.0, episode / max(1, cfg.noise_decay_episodes))
    return cfg.noise_std + frac * (cfg.noise_std_final - cfg.noise_std)


def _n_guided(cfg, episode: int, B: int) -> int:
    """How many of the batch's worlds (the first ones) a guide drives."""
    if episode < cfg.guide_all_episodes:
        return B
    return int(round(B * cfg.guide_fraction)) if episode < cfg.guide_episodes else 0


class _Exploration:
    """The exploration of one batch of episodes: Gaussian or OU noise with the scheduled std,
    random actions in the first ``random_episodes``, and the guided worlds (guide.py)."""

    def __init__(self, cfg, task, episode: int, B: int, N: int, rng):
        from .guide import draw_arms
        self.cfg, self.task, self.rng = cfg, task, rng
        self.sigma = _exploration_std(cfg, episode)
        # OU state starts from its stationary distribution (std sigma / sqrt(2 theta))
        self.ou = (self.sigma / math.sqrt(2 * cfg.ou_theta) * rng.standard_normal((B, N, 3))
                   ).astype(np.float32)
        self.random_phase = episode < cfg.random_episodes
        self.n_guided = _n_guided(cfg, episode, B)
        self.guided = (np.arange(B) < self.n_guided).astype(np.float32)
        self.arms = draw_arms(task, B, N, rng) if self.n_guided else None

    def action(self, agent, obs) -> np.ndarray:
        """The actor's action plus noise (or, in the random phase, the noise alone)."""
        cfg, rng, shape = self.cfg, self.rng, self.ou.shape
        if cfg.noise == "ou":       # temporally correlated: agents drive, not jitter
            self.ou += -cfg.ou_theta * self.ou + self.sigma * rng.standard_normal(shape)
        if self.random_phase:        # no policy yet: uniform (gaussian) or the OU process
            return self.ou.copy() if cfg.noise == "ou" else rng.uniform(-1, 1, shape)
        return agent.act(obs) + (self.ou if cfg.noise == "ou"
                                 else self.sigma * rng.standard_normal(shape))

    def guide(self, a: np.ndarray, st: dict, label) -> None:
        """Replace the guided worlds' actions in ``a`` by the guide's plus ``guide_noise`` (the
        guides read the env's state; the teacher guide its labels)."""
        from .guide import GUIDES
        n, cfg = self.n_guided, self.cfg
        if not n:
            return
        if cfg.guide == "teacher" and label is not None:
            g_a = label[:n]
        else:
            g_a = GUIDES[cfg.guide](self.task, {k: np.asarray(st[k])[:n]
                                                for k in GUIDE_KEYS if k in st},
                                    self.rng, self.arms[:n])
        a[:n] = g_a + cfg.guide_noise * self.rng.standard_normal(g_a.shape)


def _teacher_label(run: _Run, st: dict):
    """``bc_target: teacher``: the teacher's action for every world, in actor units; else None.
    With the ``turn_latch`` memory (``st["latch"]``) a turn on the spot keeps the latched
    direction (``teacher.hold_turn``), as in DAgger."""
    if run.teacher is None or run.cfg.bc_target != "teacher":
        return None
    act = run.teacher.act(st["obs"], np.asarray(st["goal_pos"])[:, None, :],
                          np.asarray(st["goal_yaw"])[:, None])
    if st.get("latch") is not None:
        from etcc_agent.core.teacher import hold_turn
        act = hold_turn(act, st["latch"])
    return np.clip(act / run.scale, -1.0, 1.0).astype(np.float32)


def _act(run: _Run, obs, st: dict, explore: _Exploration):
    """The batch's action in actor units [-1, 1] and its BC label (None: the action itself)."""
    a = explore.action(run.agent, obs)
    label = _teacher_label(run, st)
    explore.guide(a, st, label)
    return np.clip(a, -1.0, 1.0).astype(np.float32), label


def _learn(run: _Run) -> None:
    """``updates_per_round`` gradient updates every ``update_every`` parallel steps, once the
    buffer holds ``learning_starts`` transitions."""
    cfg = run.cfg
    if run.buf.size < run.learning_starts or run.par_steps % cfg.update_every:
        return
    t0 = time.time()
    run.agent.sync_norm()
    for _ in range(cfg.updates_per_round):
        run.agent.update(run.buf.sample(cfg.batch_size, run.rng))
        run.n_upd_session += 1
    run.t_upd += time.time() - t0


@dataclasses.dataclass
class _BatchStats:
    """Per-world sums over one batch of episodes ``[B]``: R1 (-||e|| per step), the mean reward
    over agents, the links used and the links available (the K-nearest, symmetrised)."""
    r1: np.ndarray
    reward: np.ndarray
    links: np.ndarray
    avail: np.ndarray

    @classmethod
    def zeros(cls, B: int) -> "_BatchStats":
        return cls(*(np.zeros(B) for _ in range(4)))

    def add(self, info: dict, rew: np.ndarray) -> None:
        self.r1 += -np.linalg.norm(info["e"], axis=-1)
        self.reward += rew.mean(-1)
        self.links += np.asarray(info["gamma"], bool).sum((-2, -1))
        nb = np.asarray(info["nbr"], bool)
        self.avail += (nb | np.swapaxes(nb, -1, -2)).sum((-2, -1))


def _run_batch(run: _Run):
    """B episodes side by side over the task's horizon: act, step, store, learn. Returns their
    ``_BatchStats`` and the last step's info. A layout with the ``turn_latch`` memory gets each
    agent's latch of its previous executed command (0 at the reset), in ``obs`` and ``nxt``
    alike, so the replay holds what the actor read."""
    from etcc_agent.core.observation import MEMORY_LAYOUTS, policy_input, turn_latch
    cfg, B, env = run.cfg, run.B, run.env
    t0 = time.time()
    raw = env.reset([world_seed(cfg.seed, run.episode + b) for b in range(B)])
    memory = cfg.obs_layout in MEMORY_LAYOUTS
    st = env.state()
    latch = turn_latch(st["u"]) if memory else None      # zeros after the reset
    st = dict(st, obs=raw, latch=latch)
    obs = policy_input(raw, st["goal_pos"], st["goal_yaw"], cfg.obs_layout, latch=latch)
    run.t_env += time.time() - t0
    explore = _Exploration(cfg, run.task, run.episode, B, run.N, run.rng)
    stats = _BatchStats.zeros(B)
    for _ in range(run.T):
        a, label = _act(run, obs, st, explore)
        t0 = time.time()
        raw, rew, info = env.step(a * run.scale)
        latch = turn_latch(info["u"]) if memory else None
        nxt = policy_input(raw, info["goal_pos"], info["goal_yaw"], cfg.obs_layout, latch=latch)
        st = dict(info, obs=raw, latch=latch)
        run.t_env += time.time() - t0
        run.buf.add(obs, a, rew, nxt,
                    np.ones(B, np.float32) if label is not None else explore.guided, label)
        if cfg.obs_norm and not cfg.init_actor:    # an initial actor's stats stay
            run.agent.norm.update(obs)
        stats.add(info, rew)
        obs = nxt
        run.env_steps += B
        run.steps_session += B
        run.par_steps += 1
        _learn(run)
    return stats, info


def _bc_warm_start(run: _Run) -> None:
    """After the batch that ends the all-guided episodes: ``bc_pretrain_steps`` actor-only
    behaviour-cloning steps on the guided transitions (a warm start of the pusher's motion)."""
    cfg, agent, buf = run.cfg, run.agent, run.buf
    if not (cfg.bc_pretrain_steps > 0 and run.episode < cfg.guide_all_episodes
            <= run.episode + run.B):
        return
    agent.sync_norm()
    gidx = np.flatnonzero(buf.guided[:buf.size] > 0)
    for _ in range(cfg.bc_pretrain_steps):
        j = gidx[run.rng.integers(0, gidx.size, cfg.batch_size)]
        bc_loss = agent.bc_update(buf.obs[j], buf.label[j])
    agent.actor_t.load_state_dict(agent.actor.state_dict())
    print(f"behaviour cloning: {cfg.bc_pretrain_steps} steps on {gidx.size} "
          f"guided transitions, final loss {bc_loss:.4f}", file=sys.stderr)


class _ProgressLog:
    """``progress.csv`` (one row per world-episode, flushed after each batch) and the tqdm bar."""

    def __init__(self, run: _Run):
        from tqdm import tqdm
        new = not run.csv_path.exists()
        self.fh = open(run.csv_path, "a", newline="")
        self.writer = csv.DictWriter(self.fh, CSV_FIELDS)
        if new:
            self.writer.writeheader()
        cfg = run.cfg
        self.bar = tqdm(total=cfg.episodes, initial=min(run.episode, cfg.episodes), unit="ep",
                        disable=not cfg.progress, dynamic_ncols=True, mininterval=2.0)

    def __enter__(self) -> "_ProgressLog":
        return self

    def __exit__(self, *exc) -> None:
        self.bar.close()
        self.fh.close()

    def write(self, run: _Run, stats: _BatchStats, info: dict) -> None:
        """The rows of the batch that starts at ``run.episode``, and the bar."""
        from etcc_agent.core import metrics
        task, B = run.task, run.B
        C = metrics.comm_cost_of_links(stats.links, task.control.dT, task.control.dt)  # Eq. (com)
        err = error_norm(task, info["e"])
        succ = task.success.check(info["e"])
        rate = np.divide(stats.links, stats.avail, out=np.zeros(B), where=stats.avail > 0)
        w = run.wall()
        for b in range(B):
            self.writer.writerow({
                "episode": run.episode + b, "env_steps": run.env_steps,
                "updates": run.agent.n_updates, "wall_s": f"{w:.1f}",
                "reward1": f"{stats.r1[b]:.4f}", "reward": f"{stats.reward[b]:.4f}",
                "error": f"{err[b]:.5f}", "comm_rate": f"{rate[b]:.4f}", "C": f"{C[b]:.0f}",
                "success": int(succ[b])})
        self.fh.flush()
        dt = max(1e-9, time.time() - run.t_start)
        self.bar.update(min(B, run.cfg.episodes - self.bar.n))
        self.bar.set_postfix(R1=f"{stats.r1.mean():.1f}", err=f"{err.mean():.3f}",
                             comm=f"{rate.mean():.2f}", sps=f"{run.steps_session / dt:.0f}",
                             ups=f"{run.n_upd_session / dt:.0f}", refresh=False)


def _finish(run: _Run, stopped: str, command: str, preset: str) -> dict:
    """Export the policy (``policy/``, with its provenance) and write ``summary.yaml``; returns
    the summary."""
    import yaml
    cfg, dt = run.cfg, max(1e-9, time.time() - run.t_start)
    summary = {"episodes": int(run.episode), "env_steps": int(run.env_steps),
               "gradient_updates": int(run.agent.n_updates), "wall_time_s": round(run.wall(), 1),
               "stopped_by": stopped,
               "session": {"seconds": round(dt, 1),
                           "env_steps_per_s": round(run.steps_session / dt, 1),
                           "updates_per_s": round(run.n_upd_session / dt, 2),
                           "env_seconds": round(run.t_env, 1),
                           "update_seconds": round(run.t_upd, 1),
                           "env_only_steps_per_s": round(run.steps_session / max(1e-9, run.t_env),
                                                         1),
                           "update_only_per_s": round(run.n_upd_session / max(1e-9, run.t_upd),
                                                      2)}}
    training = {"command": command, "preset": preset, "config": cfg.to_dict(),
                "episodes": summary["episodes"], "env_steps": summary["env_steps"],
                "gradient_updates": summary["gradient_updates"],
                "wall_time_s": summary["wall_time_s"], "seed": cfg.seed,
                "train_world_seeds": [world_seed(cfg.seed, 0),
                                      world_seed(cfg.seed, max(0, run.episode - 1))],
                "git_commit": git_commit(Path(__file__).resolve().parents[3]),
                "env_backend": _backend(run.env), "device": str(run.dev),
                "run_dir": str(run.run_dir)}
    export_policy(run.agent, cfg, run.task, run.N, run.run_dir / "policy", training)
    with open(run.run_dir / "summary.yaml", "w") as fh:
        yaml.safe_dump(summary, fh, sort_keys=False)
    return summary


def train(cfg, run_dir, resume: bool = False, command: str = "", preset: str = "") -> dict:
    """Train (or continue) the run in ``run_dir``; returns a summary dict.

    The whole loop: batches of ``n_envs`` episodes until ``episodes`` (or ``max_minutes``, or a
    SIGTERM/SIGINT); each batch explores, steps, stores and learns (``_run_batch``), then logs;
    a checkpoint every ``checkpoint_minutes`` and at the end, then the policy is exported."""
    run = _start_run(cfg, Path(run_dir), resume, command)
    stopped = "episodes"
    with _stop_requests() as got, _ProgressLog(run) as log:
        while run.episode < cfg.episodes:
            if got:
                stopped = got["signal"]
                print(f"{stopped}: stopping after episode {run.episode}", file=sys.stderr)
                break
            stats, info = _run_batch(run)          # B episodes: act, step, store, learn
            _bc_warm_start(run)                    # once, after the all-guided episodes
            log.write(run, stats, info)            # progress.csv rows, the bar
            run.episode += run.B
            if _checkpoint_due(run):
                _checkpoint(run)
            if cfg.max_minutes > 0 and run.wall() >= 60 * cfg.max_minutes:
                stopped = "max_minutes"
                break
    _checkpoint(run)
    return _finish(run, stopped, command, preset)


def _load_agent_from_run(run_dir: Path):
    """(agent, cfg, task, N, summary) from a run directory's checkpoint (for --export-only)."""
    import torch

    from etcc_agent.core.task import load_task

    from .config import make_config
    from .maddpg import MADDPG

    ck = torch.load(run_dir / "checkpoint.pt", map_location="cpu", weights_only=False)
    cfg = make_config(base=ck["config"])
    task = load_task(cfg.task)
    N = cfg.n_agents or task.team.n_default
    agent = MADDPG(N, cfg, torch.device("cpu"))
    agent.load_state_dict(ck["agent"])
    return agent, cfg, task, N, ck


def training_meta(cfg, ck: dict, run_dir: Path, agent, backend: str = "") -> dict:
    """Provenance for the manifest from a checkpoint (``--export-only``, also mid-run)."""
    cmd = run_dir / "command.txt"
    cmds = [c for c in cmd.read_text().splitlines() if c] if cmd.exists() else []
    ep = int(ck["episode"])
    return {"command": " && ".join(cmds), "preset": _preset_of(cmds[0] if cmds else ""),
            "config": cfg.to_dict(),
            "episodes": ep,
            "env_steps": int(ck["env_steps"]), "gradient_updates": int(agent.n_updates),
            "wall_time_s": round(float(ck["wall_s"]), 1), "seed": cfg.seed,
            "train_world_seeds": [world_seed(cfg.seed, 0), world_seed(cfg.seed, max(0, ep - 1))],
            "git_commit": git_commit(Path(__file__).resolve().parents[3]),
            "env_backend": backend or ck.get("env_backend", "not recorded in the checkpoint"),
            "device": "cpu",
            "run_dir": str(run_dir), "exported_from": "checkpoint.pt"}


# ---- command line (etcc train): validation, run-dir protection, progress, summary ------------
RUN_FILES = ("checkpoint.pt", "progress.csv", "config.yaml", "summary.yaml", "command.txt",
             "policy")


class UsageError(Exception):
    """A wrong invocation or a bad file: one line naming the thing and the problem (exit 2)."""


def _one_line(exc) -> str:
    return " ".join(str(exc).split())


def check_task(cfg):
    """Load the run's task file and check its N before anything is created (UsageError)."""
    from etcc_agent.core.task import TASK_NAMES, TaskError, load_task
    try:
        task = load_task(cfg.task)
    except TaskError as e:
        msg = _one_line(e)
        if msg.startswith(f"task {cfg.task!r} not found"):
            msg = (f"--task {cfg.task!r}: no such task (known: {', '.join(TASK_NAMES)}, or the "
                   "path of a task YAML)")
        raise UsageError(msg) from None
    try:
        task.team.check_n(cfg.n_agents or task.team.n_default)
    except ValueError as e:
        raise UsageError(f"n_agents: {_one_line(e)}") from None
    from etcc_agent.core.observation import check_layout
    try:
        check_layout(cfg.obs_layout, task)
    except ValueError as e:
        raise UsageError(f"obs_layout: {_one_line(e)}") from None
    return task


def _holds_a_run(d: Path) -> list[str]:
    return [f for f in RUN_FILES if (d / f).exists()]


def check_export_target(dst: Path, force: bool) -> None:
    """``--export-to DIR`` must not replace a policy there (a shipped one!) without --force."""
    if dst.exists() and not dst.is_dir():
        raise UsageError(f"--export-to {dst}: exists and is not a directory")
    have = [f for f in ("manifest.yaml", "actor.npz") if (dst / f).exists()]
    if have and not force:
        raise UsageError(f"--export-to {dst}: holds a policy ({', '.join(have)}); add --force to "
                         "replace it, or export elsewhere")


def fmt_minutes(s: float) -> str:
    return f"{s / 60:.1f} min" if s >= 60 else f"{s:.0f} s"


def eta_text(episode: int, episodes: int, wall_s: float, max_minutes: float,
             episodes_per_s: float) -> str:
    """The remaining time of a run: by its episode budget or by ``max_minutes`` (which counts the
    run's total wall time), whichever stops it first; names the limit."""
    by_ep = (episodes - episode) / episodes_per_s if episodes_per_s > 0 else math.inf
    by_time = 60 * max_minutes - wall_s if max_minutes > 0 else math.inf
    if not math.isfinite(min(by_ep, by_time)):
        return "ETA unknown (no episode finished yet)"
    if by_time < by_ep:
        return f"ETA {fmt_minutes(max(0.0, by_time))} (max_minutes={max_minutes:g} stops it)"
    return f"ETA {fmt_minutes(max(0.0, by_ep))} (episodes={episodes} stops it)"


class ProgressReporter(threading.Thread):
    """Progress of a run read from its ``progress.csv`` (flushed after each batch of worlds):
    episode, wall time and an ETA that counts both the episode budget and ``max_minutes``.
    A line every ``interval`` seconds (on a terminal the line is rewritten in place)."""

    def __init__(self, csv_path: Path, cfg, interval: float | None = None, out=None,
                 resumed: bool = False):
        super().__init__(daemon=True)
        self.resumed = resumed
        self.path, self.cfg, self.out = Path(csv_path), cfg, out or sys.stderr
        self.tty = bool(getattr(self.out, "isatty", lambda: False)())
        self.interval = interval if interval is not None else (2.0 if self.tty else 30.0)
        self.stop_event = threading.Event()
        self.t0 = time.time()
        self.first = None            # (episode, time) of the first row this session saw
        self.last = None             # (episode, env_steps, wall_s)
        self._pos = 0
        self.printed = 0

    def _read(self) -> None:
        try:
            if self.path.stat().st_size < self._pos:   # truncated (a resume drops rows)
                self._pos = 0
            with open(self.path, newline="") as fh:
                fh.seek(self._pos)
                chunk = fh.read()
        except OSError:
            return
        seen = None
        lines = chunk.split("\n")
        if lines and lines[-1] != "":      # a partial last line: read it next time
            chunk = chunk[: len(chunk) - len(lines[-1])]
            lines = lines[:-1]
        self._pos += len(chunk.encode())
        for ln in lines:
            parts = ln.split(",")
            if len(parts) < 4 or not parts[0].isdigit():
                continue
            try:
                ep, steps, wall = int(parts[0]) + 1, int(parts[1]), float(parts[3])
            except ValueError:
                continue
            self.last = seen = (ep, steps, wall)
        if self.first is None and seen is not None:   # the rate counts from here on
            self.first = (seen[0], time.time())

    def line(self) -> str:
        cfg = self.cfg
        if self.last is None:
            return (f"etcc train: running, {fmt_minutes(time.time() - self.t0)} in; the first "
                    f"progress comes after the first batch of {cfg.n_envs} episode(s)")
        ep, steps, wall = self.last
        e0, t0 = self.first
        rate = (ep - e0) / (time.time() - t0) if ep > e0 and time.time() > t0 else 0.0
        if rate == 0 and not self.resumed and ep > 0:   # one batch seen: from the start
            rate = ep / max(1e-9, time.time() - self.t0)
        limit = f" of {cfg.max_minutes:g}" if cfg.max_minutes > 0 else ""
        return (f"etcc train: episode {ep} of {cfg.episodes}, {steps} env steps, "
                f"{wall / 60:.1f}{limit} min, "
                f"{eta_text(ep, cfg.episodes, wall, cfg.max_minutes, rate)}")

    def emit(self) -> None:
        self._read()
        text = self.line()
        if self.tty:
            self.out.write("\r" + text[:200].ljust(100))
        else:
            self.out.write(text + "\n")
        self.out.flush()
        self.printed += 1

    def run(self) -> None:
        while not self.stop_event.wait(self.interval):
            self.emit()

    def stop(self) -> None:
        self.stop_event.set()
        self.join(5)
        if self.tty and self.printed:
            self.out.write("\n")
            self.out.flush()


def summary_text(summary: dict, run_dir: Path, export_to=None) -> str:
    """``train()``'s summary dict as a few readable lines (any key may be missing)."""
    g = summary.get
    stop = {"episodes": "the episode budget", "max_minutes": "max_minutes"}.get(
        g("stopped_by"), g("stopped_by") or "?")
    lines = [f"etcc train: done, stopped by {stop}: {g('episodes', '?')} episodes, "
             f"{g('env_steps', '?')} env steps, {g('gradient_updates', '?')} gradient updates, "
             f"{fmt_minutes(float(g('wall_time_s', 0) or 0))} of run wall time"]
    s = g("session") or {}
    if s:
        lines.append(f"  this session: {fmt_minutes(float(s.get('seconds', 0) or 0))}, "
                     f"{s.get('env_steps_per_s', '?')} env steps/s, "
                     f"{s.get('updates_per_s', '?')} gradient updates/s (env alone "
                     f"{s.get('env_only_steps_per_s', '?')} steps/s, updates alone "
                     f"{s.get('update_only_per_s', '?')}/s)")
    lines.append(f"  run: {run_dir} (progress.csv, checkpoint.pt, summary.yaml); policy: "
                 f"{Path(run_dir) / 'policy'}" + (f", copied to {export_to}" if export_to else ""))
    lines.append(f"  continue: etcc train --resume {run_dir} --set max_minutes=...")
    return "\n".join(lines)


def _config_message(e) -> str:
    """A ConfigError as one line; an unknown key gets the nearest known ones, not all 45."""
    import difflib
    import re

    from .config import TrainConfig
    msg = _one_line(e)
    m = re.match(r"unknown training key '([^']*)'", msg)
    if not m:
        return msg
    known = [f.name for f in dataclasses.fields(TrainConfig)]
    near = difflib.get_close_matches(m.group(1), known, n=3, cutoff=0.6)
    return (f"unknown training key {m.group(1)!r} (--set / --config)"
            + (f"; did you mean {' or '.join(near)}?" if near else "")
            + " Keys: TrainConfig in etcc_training/config.py")


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        return _main(argv)
    except UsageError as e:
        print(f"etcc train: error: {e}", file=sys.stderr)
        return 2


def _parser() -> argparse.ArgumentParser:
    from .config import PRESETS
    p = argparse.ArgumentParser(prog="etcc train", description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--task", help="transport | rotation | path to a task YAML")
    p.add_argument("--scheme", help="ours | full | nocom | etc | random")
    p.add_argument("--preset", choices=sorted(PRESETS), help="default fast")
    p.add_argument("--config", help="YAML file of TrainConfig keys (over the preset)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one TrainConfig key (repeatable)")
    p.add_argument("--seed", type=int)
    p.add_argument("--device", choices=["auto", "cpu", "cuda"])
    p.add_argument("--run-dir", help="default runs/<task>_<scheme>_s<seed>; must not hold a run "
                                     "(see --resume, --force)")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR (needs its "
                                                       "checkpoint.pt)")
    p.add_argument("--force", action="store_true",
                   help="start over in a run dir that holds a run (deletes its progress.csv, "
                        "replaces its checkpoint), or replace the policy at --export-to")
    p.add_argument("--export-to", metavar="DIR", help="also copy the exported policy to DIR "
                                                      "(a policy there needs --force)")
    p.add_argument("--export-only", metavar="RUN_DIR",
                   help="export RUN_DIR's last checkpoint (needs --export-to) and exit")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    return p


def _export_only(a) -> int:
    """``--export-only RUN_DIR --export-to DIR``: the run's last checkpoint as a policy."""
    rd = Path(a.export_only)
    if not (rd / "checkpoint.pt").is_file():
        raise UsageError(f"--export-only {rd}: no checkpoint.pt there (not a run dir, or the "
                         "run wrote no checkpoint yet)")
    agent, cfg, task, N, ck = _load_agent_from_run(rd)
    export_policy(agent, cfg, task, N, Path(a.export_to), training_meta(cfg, ck, rd, agent))
    print(f"etcc train: exported {rd} (episode {ck['episode']}) -> {a.export_to}")
    return 0


def _resumed_config(a, overrides: dict):
    """``--resume RUN_DIR``: the run's ``config.yaml`` with ``--config``/``--set`` over it
    (keys that fix the networks or the task cannot change)."""
    import yaml

    from .config import make_config
    rd = Path(a.resume)
    if a.run_dir and Path(a.run_dir) != rd:
        raise UsageError(f"--run-dir {a.run_dir} and --resume {rd} name different run dirs")
    if a.preset:
        raise UsageError(f"--preset {a.preset} does not apply to --resume (the run's "
                         "config.yaml is continued; --set changes single keys)")
    if not (rd / "config.yaml").is_file():
        raise UsageError(f"--resume {rd}: no config.yaml there (not a run dir)")
    if not (rd / "checkpoint.pt").is_file():
        raise UsageError(f"--resume {rd}: no checkpoint.pt there, nothing to continue "
                         f"(start over with --run-dir {rd} --force)")
    base = yaml.safe_load((rd / "config.yaml").read_text())
    if not isinstance(base, dict):
        raise UsageError(f"{rd / 'config.yaml'}: expected a mapping of training keys")
    for k in ("task", "scheme", "n_agents", "obs_layout", "hidden", "layers"):
        if k in overrides and k in base and overrides[k] != base[k]:
            raise UsageError(f"--resume {rd}: the run has {k}={base[k]!r}; it cannot "
                             f"continue with {k}={overrides[k]!r}")
    return make_config(base=base, yaml_path=a.config, overrides=overrides), rd


def _preset_of(command: str) -> str:
    """The preset a recorded ``etcc train`` command line started its run with ('' when the
    line cannot be read): a resumed run's and an ``--export-only`` export keep it in their
    provenance."""
    try:
        argv = shlex.split(command)
    except ValueError:
        return ""
    if not argv:
        return ""
    for i, x in enumerate(argv):
        if x == "--preset" and i + 1 < len(argv):
            return argv[i + 1]
        if x.startswith("--preset="):
            return x.split("=", 1)[1]
    return "" if "--resume" in argv else "fast"      # fast: the --preset default


def _resolve_config(a):
    """``(cfg, run_dir, preset, resume)`` from the command line: where every value of the
    run's config comes from (docs/training.md, "Where a config value comes from")."""
    import yaml

    from .config import ConfigError, make_config, parse_set
    rd = Path(a.resume or a.run_dir or ".")
    try:
        overrides = parse_set(a.set)
        for k in ("task", "scheme", "seed", "device"):
            if getattr(a, k) is not None:
                overrides[k] = getattr(a, k)
        if a.resume:
            cfg, rd = _resumed_config(a, overrides)
            return cfg, rd, "", True
        preset = a.preset or "fast"
        cfg = make_config(preset, a.config, overrides)
        rd = Path(a.run_dir or f"runs/{Path(cfg.task).stem}_{cfg.scheme}_s{cfg.seed}")
        return cfg, rd, preset, False
    except ConfigError as e:
        raise UsageError(_config_message(e)) from None
    except yaml.YAMLError as e:
        raise UsageError(f"{a.config or rd / 'config.yaml'}: not valid YAML: "
                         f"{_one_line(e)}") from None
    except OSError as e:
        raise UsageError(f"{e.filename or a.config}: {e.strerror or e}") from None


def _claim_run_dir(rd: Path, force: bool) -> None:
    """A new run's dir must not hold a run; with ``--force`` the old run's files go first, so
    nothing of it mixes into the new one."""
    if rd.exists() and not rd.is_dir():
        raise UsageError(f"--run-dir {rd}: exists and is not a directory")
    held = _holds_a_run(rd) if rd.is_dir() else []
    if held and not force:
        raise UsageError(f"run dir {rd} holds a run ({', '.join(held)}): --resume {rd} "
                         "continues it, --force starts it over (deletes its progress), or "
                         "give another --run-dir")
    if held:
        import shutil
        for f in held:
            (shutil.rmtree if (rd / f).is_dir() else os.unlink)(rd / f)
        print(f"etcc train: --force: deleted {', '.join(held)} of the run in {rd}",
              file=sys.stderr)


def copy_policy(src: Path, dst: Path) -> None:
    """Copy an exported policy (``actor.npz``, ``manifest.yaml`` of the policy dir ``src``) to
    ``dst``, atomically per file (``--export-to``, ``etcc evaluate --ship-median``)."""
    import shutil
    dst.mkdir(parents=True, exist_ok=True)
    for f in ("actor.npz", "manifest.yaml"):
        shutil.copy2(Path(src) / f, dst / (f + ".tmp"))
        os.replace(dst / (f + ".tmp"), dst / f)


def _main(argv) -> int:
    p = _parser()
    a = p.parse_args(argv)
    command = "etcc train " + " ".join(shlex.quote(x) for x in argv)
    if a.export_to:
        check_export_target(Path(a.export_to), a.force)
    if a.export_only:
        if not a.export_to:
            p.error("--export-only needs --export-to")
        return _export_only(a)
    cfg, rd, preset, resume = _resolve_config(a)
    check_task(cfg)
    if resume:
        cmd_file = rd / "command.txt"
        prev = cmd_file.read_text().splitlines() if cmd_file.exists() else []
        command = " && ".join([c for c in prev if c] + [command])
        preset = preset or _preset_of(prev[0] if prev else "")
    else:
        _claim_run_dir(rd, a.force)
    reporter = None
    if not a.quiet:
        print(f"etcc train: {cfg.task} / {cfg.scheme}, preset {preset or '(resumed)'}, run dir "
              f"{rd}; stops at {cfg.episodes} episodes"
              + (f" or {cfg.max_minutes:g} min of run wall time, whichever comes first"
                 if cfg.max_minutes > 0 else ""), file=sys.stderr)
        reporter = ProgressReporter(rd / "progress.csv", cfg, resumed=resume)
        reporter.start()
    # train()'s own tqdm bar would count its ETA towards `episodes` only: the reporter replaces it
    run_cfg = dataclasses.replace(cfg, progress=False) if reporter else cfg
    try:
        summary = train(run_cfg, rd, resume=resume, command=command, preset=preset)
    finally:
        if reporter:
            reporter.stop()
    if a.export_to:
        copy_policy(rd / "policy", Path(a.export_to))
    print(summary_text(summary, rd, a.export_to))
    return 0


if __name__ == "__main__":
    sys.exit(main())
