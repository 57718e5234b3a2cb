"""`etcc train`: MADDPG training of the shared actor, one readable loop (CleanRL style).

    etcc train --task transport --scheme ours --preset fast --run-dir runs/transport_ours \\
               [--config extra.yaml] [--set key=value ...] [--export-to policies/transport_ours]
    etcc train --resume runs/transport_ours [--set max_minutes=30 ...]
    etcc train --export-only runs/transport_ours --export-to policies/transport_ours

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
``learning_starts`` transitions).
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

TRAIN_SEED_STRIDE = 10_000_000
EVAL_SEED_BASE = 1_000_000_000
GUIDE_KEYS = ("payload_pos", "payload_yaw", "goal_pos", "goal_yaw", "agent_pos", "agent_yaw", "e")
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
    from ..core import metrics
    comp = "yaw" if task.goal.track_yaw and task.success.position_tol is None else (
        "position" if not task.goal.track_yaw else "all")
    return metrics.final_error(e, comp)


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
    from ..core.observation import LAYOUTS
    from ..core.policy import ACTION_LAYOUT, save_policy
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
    old = Path(out_dir) / "manifest.yaml"
    if old.exists():   # keep evaluation figures of an earlier export of the same weights? no:
        pass           # a new export invalidates them; `etcc evaluate` writes them again
    save_policy(out_dir, arrays, manifest)
    return Path(out_dir)


# ----------------------------------------------------------------------------------------------
def train(cfg, run_dir, resume: bool = False, command: str = "", preset: str = "") -> dict:
    """Train (or continue) the run in ``run_dir``; returns a summary dict."""
    import torch
    import yaml
    from tqdm import tqdm

    from ..core.task import load_task
    from .envs import make_env
    from ..core.observation import policy_input
    from .guide import GUIDES, draw_arms
    from .maddpg import MADDPG, ReplayBuffer

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.threads)
    task = load_task(cfg.task).with_randomization(cfg.randomization)
    N = cfg.n_agents or task.team.n_default
    task.team.check_n(N)
    T, B = task.control.steps, cfg.n_envs
    dev = _device(cfg.device)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng([cfg.seed, 0xE7CC])
    agent = MADDPG(N, cfg, dev)
    buf = ReplayBuffer(cfg.buffer_size, N)
    episode, env_steps, par_steps, wall_prev = 0, 0, 0, 0.0
    ckpt_path, csv_path = run_dir / "checkpoint.pt", run_dir / "progress.csv"

    if resume and ckpt_path.exists():
        ck = torch.load(ckpt_path, map_location=dev, weights_only=False)
        agent.load_state_dict(ck["agent"])
        if ck.get("replay") is not None:
            buf.load_state_dict(ck["replay"])
        episode, env_steps, par_steps, wall_prev = (ck["episode"], ck["env_steps"],
                                                    ck["par_steps"], ck["wall_s"])
        rng.bit_generator.state = ck["rng"]
        torch.set_rng_state(ck["torch_rng"])
        _truncate_csv(csv_path, episode)
    else:
        if csv_path.exists():
            csv_path.unlink()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(cfg.to_dict(), sort_keys=False))
    with open(run_dir / "command.txt", "a") as fh:
        fh.write(command + "\n")
    new_csv = not csv_path.exists()
    fcsv = open(csv_path, "a", newline="")
    writer = csv.DictWriter(fcsv, CSV_FIELDS)
    if new_csv:
        writer.writeheader()

    env = make_env(task, N, B, cfg.scheme)
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0], np.float32)
    learning_starts = cfg.learning_starts or cfg.batch_size * T
    t_start, t_ckpt = time.time(), time.time()
    t_env = t_upd = 0.0
    n_upd_session = 0
    steps_session = 0
    agent.sync_norm()

    def wall() -> float:
        return wall_prev + time.time() - t_start

    def checkpoint():
        _atomic_save({"agent": agent.state_dict(),
                      "replay": buf.state_dict() if cfg.checkpoint_replay else None,
                      "episode": episode, "env_steps": env_steps, "par_steps": par_steps,
                      "wall_s": wall(), "rng": rng.bit_generator.state,
                      "torch_rng": torch.get_rng_state(), "config": cfg.to_dict(),
                      "env_backend": getattr(env, "backend", type(env).__name__)}, ckpt_path)

    bar = tqdm(total=cfg.episodes, initial=min(episode, cfg.episodes), unit="ep",
               disable=not cfg.progress, dynamic_ncols=True, mininterval=2.0)
    stopped = "episodes"
    # SIGTERM / SIGINT (kill, Ctrl-C, a session ending): finish the current batch of episodes,
    # then checkpoint and export as at the end (main thread only; tests call train() directly)
    signals = {}

    def _stop(signum, _frame):
        signals["got"] = signal.Signals(signum).name

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGTERM, signal.SIGINT):
            signals[sig] = signal.signal(sig, _stop)
    try:
        while episode < cfg.episodes:
            if "got" in signals:
                stopped = signals["got"]
                print(f"{stopped}: stopping after episode {episode}", file=sys.stderr)
                break
            # ---- one batch of B episodes ------------------------------------------------
            t0 = time.time()
            raw = env.reset([world_seed(cfg.seed, episode + b) for b in range(B)])
            st = env.state()
            obs = policy_input(raw, st["goal_pos"], st["goal_yaw"], cfg.obs_layout)
            t_env += time.time() - t0
            frac = min(1.0, episode / max(1, cfg.noise_decay_episodes))
            sigma = cfg.noise_std + frac * (cfg.noise_std_final - cfg.noise_std)
            # OU state starts from its stationary distribution (std sigma / sqrt(2 theta))
            ou = (sigma / math.sqrt(2 * cfg.ou_theta) * rng.standard_normal((B, N, 3))
                  ).astype(np.float32)
            r1 = np.zeros(B)
            rsum = np.zeros(B)
            links = np.zeros(B)
            avail = np.zeros(B)
            C = np.zeros(B)
            random_phase = episode < cfg.random_episodes
            n_guided = int(round(B * cfg.guide_fraction)) if episode < cfg.guide_episodes else 0
            if episode < cfg.guide_all_episodes:
                n_guided = B
            guided = (np.arange(B) < n_guided).astype(np.float32)
            if n_guided:
                arms = draw_arms(task, B, N, rng)
            for t in range(T):
                if cfg.noise == "ou":   # temporally correlated: agents drive, not jitter
                    ou += -cfg.ou_theta * ou + sigma * rng.standard_normal(ou.shape)
                    noise = ou
                if random_phase:        # no policy yet: uniform (gaussian) or the OU process
                    a = (noise.copy() if cfg.noise == "ou" else rng.uniform(-1, 1, (B, N, 3)))
                else:
                    a = agent.act(obs) + (noise if cfg.noise == "ou"
                                          else sigma * rng.standard_normal((B, N, 3)))
                if n_guided:     # the pusher reads the (privileged) state, see training/guide.py
                    g_a = GUIDES[cfg.guide](task, {k: np.asarray(st[k])[:n_guided] for k in GUIDE_KEYS},
                                        rng, arms[:n_guided])
                    a[:n_guided] = g_a + cfg.guide_noise * rng.standard_normal(g_a.shape)
                a = np.clip(a, -1.0, 1.0).astype(np.float32)
                t0 = time.time()
                nxt, rew, info = env.step(a * scale)
                nxt = policy_input(nxt, info["goal_pos"], info["goal_yaw"], cfg.obs_layout)
                st = info
                t_env += time.time() - t0
                buf.add(obs, a, rew, nxt, guided)
                if cfg.obs_norm:
                    agent.norm.update(obs)
                e = info["e"]
                r1 += -np.linalg.norm(e, axis=-1)
                rsum += rew.mean(-1)
                g = np.asarray(info["gamma"], bool)
                links += g.sum((-2, -1))
                nb = np.asarray(info["nbr"], bool)
                avail += (nb | np.swapaxes(nb, -1, -2)).sum((-2, -1))
                obs = nxt
                env_steps += B
                steps_session += B
                par_steps += 1
                if buf.size >= learning_starts and par_steps % cfg.update_every == 0:
                    t0 = time.time()
                    agent.sync_norm()
                    for _ in range(cfg.updates_per_round):
                        agent.update(buf.sample(cfg.batch_size, rng))
                        n_upd_session += 1
                    t_upd += time.time() - t0
            if (cfg.bc_pretrain_steps > 0 and episode < cfg.guide_all_episodes
                    <= episode + B):      # warm start: behaviour cloning of the pusher's motion
                agent.sync_norm()
                gidx = np.flatnonzero(buf.guided[:buf.size] > 0)
                for _ in range(cfg.bc_pretrain_steps):
                    j = gidx[rng.integers(0, gidx.size, cfg.batch_size)]
                    bc_loss = agent.bc_update(buf.obs[j], buf.act[j])
                agent.actor_t.load_state_dict(agent.actor.state_dict())
                print(f"behaviour cloning: {cfg.bc_pretrain_steps} steps on {gidx.size} "
                      f"guided transitions, final loss {bc_loss:.4f}", file=sys.stderr)
            C = links * task.control.rounds                  # paper Eq. (com), one trial each
            err = error_norm(task, info["e"])
            succ = task.success.check(info["e"])
            rate = np.divide(links, avail, out=np.zeros(B), where=avail > 0)
            w = wall()
            for b in range(B):
                writer.writerow({"episode": episode + b, "env_steps": env_steps,
                                 "updates": agent.n_updates, "wall_s": f"{w:.1f}",
                                 "reward1": f"{r1[b]:.4f}", "reward": f"{rsum[b]:.4f}",
                                 "error": f"{err[b]:.5f}", "comm_rate": f"{rate[b]:.4f}",
                                 "C": f"{C[b]:.0f}", "success": int(succ[b])})
            fcsv.flush()
            episode += B
            bar.update(min(B, cfg.episodes - bar.n))
            bar.set_postfix(R1=f"{r1.mean():.1f}", err=f"{err.mean():.3f}",
                            comm=f"{rate.mean():.2f}", sps=f"{steps_session / max(1e-9, time.time() - t_start):.0f}",
                            ups=f"{n_upd_session / max(1e-9, time.time() - t_start):.0f}",
                            refresh=False)
            if cfg.checkpoint_minutes > 0 and time.time() - t_ckpt >= 60 * cfg.checkpoint_minutes:
                checkpoint()
                t_ckpt = time.time()
            if cfg.max_minutes > 0 and wall() >= 60 * cfg.max_minutes:
                stopped = "max_minutes"
                break
    finally:
        bar.close()
        fcsv.close()
        for sig, old in signals.items():
            if sig != "got":
                signal.signal(sig, old)
    checkpoint()
    dt = max(1e-9, time.time() - t_start)
    summary = {"episodes": int(episode), "env_steps": int(env_steps),
               "gradient_updates": int(agent.n_updates), "wall_time_s": round(wall(), 1),
               "stopped_by": stopped,
               "session": {"seconds": round(dt, 1), "env_steps_per_s": round(steps_session / dt, 1),
                           "updates_per_s": round(n_upd_session / dt, 2),
                           "env_seconds": round(t_env, 1), "update_seconds": round(t_upd, 1),
                           "env_only_steps_per_s": round(steps_session / max(1e-9, t_env), 1),
                           "update_only_per_s": round(n_upd_session / max(1e-9, t_upd), 2)}}
    training = {"command": command, "preset": preset, "config": cfg.to_dict(),
                "episodes": summary["episodes"], "env_steps": summary["env_steps"],
                "gradient_updates": summary["gradient_updates"],
                "wall_time_s": summary["wall_time_s"], "seed": cfg.seed,
                "train_world_seeds": [world_seed(cfg.seed, 0), world_seed(cfg.seed, max(0, episode - 1))],
                "git_commit": git_commit(Path(__file__).resolve().parents[4]),
                "env_backend": getattr(env, "backend", type(env).__name__),
                "device": str(dev), "run_dir": str(run_dir)}
    export_policy(agent, cfg, task, N, run_dir / "policy", training)
    with open(run_dir / "summary.yaml", "w") as fh:
        yaml.safe_dump(summary, fh, sort_keys=False)
    return summary


def _load_agent_from_run(run_dir: Path):
    """(agent, cfg, task, N, summary) from a run directory's checkpoint (for --export-only)."""
    import torch

    from ..core.task import load_task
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
    first = shlex.split(cmds[0]) if cmds else []
    preset = first[first.index("--preset") + 1] if "--preset" in first[:-1] else (
        "fast" if first else "")                     # fast: the --preset default
    return {"command": " && ".join(cmds), "preset": preset, "config": cfg.to_dict(),
            "episodes": ep,
            "env_steps": int(ck["env_steps"]), "gradient_updates": int(agent.n_updates),
            "wall_time_s": round(float(ck["wall_s"]), 1), "seed": cfg.seed,
            "train_world_seeds": [world_seed(cfg.seed, 0), world_seed(cfg.seed, max(0, ep - 1))],
            "git_commit": git_commit(Path(__file__).resolve().parents[4]),
            "env_backend": backend or ck.get("env_backend", "not recorded in the checkpoint"),
            "device": "cpu",
            "run_dir": str(run_dir), "exported_from": "checkpoint.pt"}


def main(argv=None) -> int:
    from .config import PRESETS, make_config, parse_set

    p = argparse.ArgumentParser(prog="etcc train", description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--task", help="transport | rotation | path to a task YAML")
    p.add_argument("--scheme", help="ours | full | nocom | etc | random")
    p.add_argument("--preset", default="fast", choices=sorted(PRESETS))
    p.add_argument("--config", help="YAML file of TrainConfig keys (over the preset)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one TrainConfig key (repeatable)")
    p.add_argument("--seed", type=int)
    p.add_argument("--device", choices=["auto", "cpu", "cuda"])
    p.add_argument("--run-dir", help="default runs/<task>_<scheme>_s<seed>")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR")
    p.add_argument("--export-to", metavar="DIR", help="also copy the exported policy to DIR")
    p.add_argument("--export-only", metavar="RUN_DIR",
                   help="export RUN_DIR's last checkpoint (needs --export-to) and exit")
    a = p.parse_args(argv)
    command = "etcc train " + " ".join(shlex.quote(x) for x in (argv if argv is not None
                                                                 else sys.argv[1:]))
    if a.export_only:
        if not a.export_to:
            p.error("--export-only needs --export-to")
        rd = Path(a.export_only)
        agent, cfg, task, N, ck = _load_agent_from_run(rd)
        export_policy(agent, cfg, task, N, Path(a.export_to), training_meta(cfg, ck, rd, agent))
        print(f"exported {rd} (episode {ck['episode']}) -> {a.export_to}")
        return 0

    overrides = parse_set(a.set)
    for k in ("task", "scheme", "seed", "device"):
        if getattr(a, k) is not None:
            overrides[k] = getattr(a, k)
    if a.resume:
        import yaml
        rd = Path(a.resume)
        base = yaml.safe_load((rd / "config.yaml").read_text())
        cfg = make_config(base=base, yaml_path=a.config, overrides=overrides)
        preset = ""
        resume = True
    else:
        cfg = make_config(a.preset, a.config, overrides)
        rd = Path(a.run_dir or f"runs/{Path(cfg.task).stem}_{cfg.scheme}_s{cfg.seed}")
        preset = a.preset
        resume = False
    if resume:
        prev = (rd / "command.txt").read_text().splitlines() if (rd / "command.txt").exists() else []
        command = " && ".join([c for c in prev if c] + [command])
    summary = train(cfg, rd, resume=resume, command=command, preset=preset)
    print({k: v for k, v in summary.items()})
    if a.export_to:
        import shutil
        dst = Path(a.export_to)
        dst.mkdir(parents=True, exist_ok=True)
        for f in ("actor.npz", "manifest.yaml"):
            shutil.copy2(rd / "policy" / f, dst / (f + ".tmp"))
            os.replace(dst / (f + ".tmp"), dst / f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
