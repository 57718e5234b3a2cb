"""Behaviour cloning with DAgger from a decentralised teacher into the shipped actor format.

    python -m etcc_training.dagger --scheme ours --run-dir runs/transport_dagger_ours
    python -m etcc_training.dagger --scheme nocom --iterations 6 --episodes 400

The teacher -- ``core.teacher.TransportTeacher`` for transport, ``core.scripted.
AgreeingRotationTeacher`` for rotation (never told a direction) -- is a function of agent i's own
observation and the goal, so it can label *any* state, also those the learner visits (DAgger,
Ross et al. 2011):

1. iteration 0 rolls the teacher out (its actions are executed);
2. every later iteration rolls the current actor out, with the teacher's action executed in a
   share ``beta`` of the worlds (halved each iteration), and the teacher labels every visited
   (observation, goal) pair;
3. the actor (4 x 64 ReLU, tanh out: the paper's Table I, ``maddpg.Actor``) is fit to all labels
   gathered so far: ``(u_v / v_max, u_w / w_max, alpha)``, mean squared error. For ``ours`` the
   alpha target is the teacher's trigger (talk while near the payload and not yet pushing); for
   ``full``/``nocom`` alpha does nothing in the env and is fit all the same.

The scheme decides what c_i holds in the rollouts (full: the pair's mean, nocom: own force), so
a ``nocom`` actor is cloned from what the teacher does without the partner's information. The
result is a starting point for MADDPG (``etcc train --init-actor``) or a policy on its own; its
manifest says which (``training.method: dagger``). World seeds follow ``train.world_seed`` (run
seed ``s``: ``s * 10^7 + episode``); validation uses run seed 99's range, never evaluation seeds.

A run checkpoints after every round (``dagger_checkpoint.pt`` in its run dir: the data gathered so
far, the actor, the normaliser, the generators' states, the log). Started again with the same
arguments (``etcc sweep`` does) it goes on with the next round and ends where an uninterrupted
run would; with other arguments it refuses, ``--force`` starts over. The export removes it.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import shlex
import sys
import time
from pathlib import Path

import numpy as np

VAL_SEED = 99
CHECKPOINT = "dagger_checkpoint.pt"   # in the run dir after every round; removed at the export


def make_teacher(task, settings: dict | None = None):
    """The task's decentralised teacher (transport: free payload; rotation: pinned bar), its
    parameters overridden by ``settings`` ({field: value}, e.g. from ``--teacher-set``)."""
    if task.payload.pin is None:
        from etcc_agent.core.teacher import TransportTeacher
        return TransportTeacher(task, **(settings or {}))
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    return AgreeingRotationTeacher(task, **(settings or {}))


def teacher_settings(task, pairs, flag: str = "--teacher-set") -> dict:
    """``["route=1", "route_margin=0.6"]`` -> {field: value of the field's type} for the task's
    teacher (``core.teacher.parse_overrides``); ValueError naming ``flag`` and the teacher's
    fields for an unknown one or a bad value."""
    from etcc_agent.core.teacher import parse_overrides
    return parse_overrides(type(make_teacher(task).p), pairs, flag=flag)


def rollout(task, teacher, policy_fn, scheme: str, seeds, beta: float, rng, layout: str,
            n_agents: int | None = None, randomize: bool = False):
    """Episodes on ``seeds``; returns inputs [M, n_in] (actor layout), labels [M, 3], success
    [E] and per-episode figures: ``reward1`` (sum over steps of -||e||, Eq. (reward)'s first
    term, as train.py's progress.csv), ``error`` (final ||e||) and ``talk`` (share of
    agent-steps whose executed alpha >= 0). A layout with the ``turn_latch`` memory
    (``observation.MEMORY_LAYOUTS``) gets each agent's latch of its previous executed command,
    and the teacher's labels (and its own actions, where it drives) keep that turn direction
    (``teacher.hold_turn``)."""
    from etcc_agent.core.observation import MEMORY_LAYOUTS, policy_input, turn_latch
    from etcc_agent.core.teacher import hold_turn
    from etcc_sim.env import BatchEnv
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    env = BatchEnv(task, n_envs=len(seeds), scheme=scheme, n_agents=n_agents, randomize=randomize)
    obs = env.reset(list(seeds))
    st = env.state
    X, Y = [], []
    use_teacher = rng.random(len(seeds)) < beta
    r1 = np.zeros(len(seeds))
    talk = np.zeros(len(seeds))
    memory = layout in MEMORY_LAYOUTS
    for _ in range(task.control.steps):
        gp, gy = st["goal_pos"], st["goal_yaw"]
        latch = turn_latch(st["u"]) if memory else None    # zeros after the reset
        lab = np.asarray(teacher.act(obs, gp[:, None, :], gy[:, None]), float)   # physical
        if memory:
            lab = hold_turn(lab, latch)
        x = policy_input(obs, gp, gy, layout, latch=latch)
        X.append(x.reshape(-1, x.shape[-1]))
        Y.append((lab / scale).reshape(-1, 3))
        a = lab.copy()
        if policy_fn is not None and not use_teacher.all():
            pa = policy_fn(x) * scale
            a[~use_teacher] = pa[~use_teacher]
        talk += (a[..., 2] >= 0).mean(-1) / task.control.steps
        obs, _, _, st = env.step(a)
        r1 -= np.linalg.norm(st["e"], axis=-1)
    ok = np.asarray(task.success.check(st["e"]), bool)
    figs = {"reward1": r1, "error": np.linalg.norm(st["e"], axis=-1), "talk": talk}
    return np.concatenate(X).astype(np.float32), np.concatenate(Y).astype(np.float32), ok, figs


def sample_rows(n: int, batch: int, rng, cdf=None) -> np.ndarray:
    """``batch`` row indices of ``n``: uniform, or drawn by the cumulative weights ``cdf``
    (``[n]``, ending at 1)."""
    if cdf is None:
        return rng.integers(0, n, batch)
    return np.minimum(np.searchsorted(cdf, rng.random(batch), side="right"), n - 1)


LOSSES = ("mse", "l1")


def fit(agent, X, Y, steps: int, batch: int, rng, lr: float, schedule: str = "const",
        weights=None, loss: str = "mse") -> float:
    """``steps`` Adam steps of the actor on (X, Y), the error summed over the three outputs:
    squared (``loss="mse"``, a fit to the labels' conditional mean) or absolute (``"l1"``, to
    their median: where neighbouring states carry opposite labels, a turn on the spot at +w_max
    beside one at -w_max, the mean is a standstill and the median one of the two; docs/training.md);
    returns the last batch's loss. ``schedule``: ``const`` (lr throughout) or ``cos`` (cosine
    from lr down to lr / 100 within this fit: measured on one round of 300 teacher episodes,
    20 000 cosine steps fit u_w 3x closer than 6 000 constant ones, docs/training.md).
    ``weights`` (``[len(X)]``, >= 0): rows are drawn in proportion to them (default: alike)."""
    import torch

    from .maddpg import bc_distance
    if loss not in LOSSES:
        raise ValueError(f"loss must be one of {LOSSES}, got {loss!r}")
    opt = torch.optim.Adam(agent.actor.parameters(), lr=lr)
    sched = (torch.optim.lr_scheduler.CosineAnnealingLR(opt, steps, eta_min=lr / 100)
             if schedule == "cos" else None)
    Xt, Yt = torch.as_tensor(X), torch.as_tensor(Y)
    cdf = None
    if weights is not None:
        w = np.asarray(weights, dtype=float)
        if w.shape != (len(X),) or not np.all(w >= 0) or w.sum() <= 0:
            raise ValueError("weights must be [len(X)], >= 0, not all 0")
        cdf = np.cumsum(w) / w.sum()
    last = float("nan")
    for _ in range(steps):
        j = torch.as_tensor(sample_rows(len(X), batch, rng, cdf))
        out = agent.actor(Xt[j])
        lt = bc_distance(out, Yt[j], 1.0, loss).mean()    # all three outputs alike
        opt.zero_grad(set_to_none=True)
        lt.backward()
        opt.step()
        if sched is not None:
            sched.step()
        last = float(lt.detach())
    return last


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m etcc_training.dagger",
                                 description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--task", default="transport")
    ap.add_argument("--scheme", default="ours", choices=["ours", "full", "nocom", "etc"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--iterations", type=int, default=5)
    ap.add_argument("--episodes", type=int, default=300, help="episodes per iteration")
    ap.add_argument("--val-episodes", type=int, default=100)
    ap.add_argument("--fit-steps", type=int, default=3000)
    ap.add_argument("--batch", type=int, default=1024)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--schedule", default="const", choices=["const", "cos"],
                    help="learning rate within each fit: const, or cos (cosine to lr/100)")
    ap.add_argument("--beta", type=float, default=0.5, help="teacher share in iteration 1")
    ap.add_argument("--loss", default="mse", choices=LOSSES,
                    help="fit loss: mse (default) or l1 (the labels' median where they jump "
                         "between neighbouring states: docs/training.md)")
    ap.add_argument("--hidden", type=int, default=256,
                    help="units per hidden layer (paper: 64; 256 fits the teacher far better: "
                         "docs/training.md)")
    ap.add_argument("--layers", type=int, default=4)
    ap.add_argument("--layout", default="ego", help="actor input (observation.LAYOUTS): ego, "
                    "ego_abs (|e_yaw|: rotation without the nearer-end convention), ego_trig "
                    "(relative yaw as sin/cos; tasks that do not track the yaw), world")
    ap.add_argument("--n-agents", type=int, nargs="+", metavar="N",
                    help="N of the rollouts (default: the task's). Several: every round rolls "
                         "--episodes episodes out at each N (the actor sees only local inputs "
                         "and c_i, so one actor serves every N) and validates at each; the "
                         "round's val_success is their mean, val_success_n the per-N figures; "
                         "the manifest's n_agents_trained is the first")
    ap.add_argument("--select", default="last", choices=["last", "best"],
                    help="the actor exported: the last round's (default), or the round's with the "
                         "highest validation success (validation seeds only; latest on a tie)")
    ap.add_argument("--fail-weight", type=float, default=1.0,
                    help="rows from the rounds >= 1 episodes that failed are drawn this many "
                         "times as often in every later fit (1: all alike; the students stall "
                         "where the teacher recovers: docs/training.md)")
    ap.add_argument("--randomize", action="store_true",
                    help="training rollouts with the task file's payload randomisation "
                         "(randomization: mass, moment, floor and contact friction ranges); "
                         "validation stays nominal")
    ap.add_argument("--teacher-set", nargs="+", default=[], metavar="FIELD=VALUE",
                    help="teacher parameters (core.teacher.TeacherParams, core.scripted."
                         "AgreeParams), e.g. route=1 route_margin=0.3; they go into the manifest")
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--force", action="store_true", help="overwrite a run dir holding a policy")
    return ap


def _collect(task, teacher, policy_fn, a, seeds, beta, rng, layout, n, first, data):
    """One round's rollouts at N = ``n``: their rows appended to ``data`` = (X, Y, W) lists (W:
    the draw weight of a failed episode's rows, --fail-weight, from round 1 on); returns the
    episodes' success and Eq. (reward)'s first term."""
    X, Y, ok, rf = rollout(task, teacher, policy_fn, a.scheme, seeds, beta, rng, layout, n,
                           randomize=a.randomize)
    data[0].append(X)
    data[1].append(Y)
    # rows are ordered [step][world][agent]: world b's rows are every (len(seeds) * n)-th
    per_world = np.where(ok | first, 1.0, a.fail_weight)
    data[2].append(np.tile(np.repeat(per_world, n), len(X) // (len(seeds) * n)))
    return ok, rf["reward1"]


def _training_record(a, cmd, cfg, task, teacher, Ns, ep, t0, val_seeds, best, log) -> dict:
    """The manifest's ``training`` section of a DAgger run."""
    from .train import git_commit, world_seed
    return {"method": "dagger", "command": cmd, "preset": "fast_guided_ego",
            "config": cfg.to_dict(), "episodes": ep, "env_steps": ep * task.control.steps,
            "gradient_updates": a.fit_steps * (a.iterations + 1),
            "wall_time_s": round(time.time() - t0, 1), "seed": a.seed, "n_agents": Ns,
            "train_world_seeds": [world_seed(a.seed, 0), world_seed(a.seed, ep - 1)],
            "validation_world_seeds": [val_seeds[0], val_seeds[-1]],
            "teacher": {"class": type(teacher).__module__.replace("etcc_agent.", "")
                        + "." + type(teacher).__name__, "params": dict(teacher.p.__dict__)},
            "git_commit": git_commit(Path(__file__).resolve().parents[3]),
            "selected_iteration": best[1], "select": a.select, "fit_loss": a.loss,
            "randomization": ({k: list(v) for k, v in
                               dataclasses.asdict(task.randomization).items()
                               if k != "enabled"} if a.randomize else None),
            "env_backend": "etcc_sim.env.BatchEnv", "device": "cpu",
            "run_dir": str(Path(a.run_dir)), "dagger_log": log}


def _val_figures(val: dict) -> dict:
    """A round's validation figures from ``{N: rollout(...)}``: the means over the Ns, and the
    per-N success where there are several."""
    ns = list(val)
    out = {"val_success": float(np.mean([val[n][2].mean() for n in ns]))}
    out.update({f"val_{k}": float(np.mean([val[n][3][k].mean() for n in ns]))
                for k in ("reward1", "error", "talk")})
    if len(ns) > 1:
        out["val_success_n"] = {str(n): float(val[n][2].mean()) for n in ns}
    return out


def _signature(a) -> dict:
    """The arguments a checkpoint must have been made with (all but --run-dir and --force)."""
    return {k: v for k, v in vars(a).items() if k not in ("run_dir", "force")}


def _saved_signature(st: dict) -> dict:
    """A checkpoint's arguments, an option added since it was written at its default (a run
    checkpointed before ``--loss`` existed fitted with mse, and resumes)."""
    defaults = _signature(_parser().parse_args(["--run-dir", "-"]))
    return {**defaults, **st.get("args", {})}


def _save_checkpoint(rd: Path, a, it: int, ep: int, data, log, best, agent, rng,
                     elapsed: float) -> None:
    import torch
    state = {"args": _signature(a), "iteration": it, "episodes": ep, "data": data, "log": log,
             "best": best, "actor": agent.actor.state_dict(), "norm": agent.norm.state_dict(),
             "rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state(),
             "elapsed_s": elapsed}
    tmp = rd / (CHECKPOINT + ".tmp")
    torch.save(state, tmp)
    tmp.replace(rd / CHECKPOINT)      # a run stopped while writing keeps the previous round's


def _resume(rd: Path, a, agent, rng):
    """The state of the round a checkpoint in ``rd`` ended, put back into ``agent`` and ``rng``:
    None without one; ValueError when it was made with other arguments."""
    path = rd / CHECKPOINT
    if not path.exists():
        return None
    import torch
    st = torch.load(path, weights_only=False)
    saved = _saved_signature(st)
    if saved != _signature(a):
        diff = sorted(k for k in set(saved) | set(_signature(a))
                      if saved.get(k) != _signature(a).get(k))
        raise ValueError(f"{path} was made with other arguments ({', '.join(diff)}): run with "
                         "those, or --force to start over")
    agent.actor.load_state_dict(st["actor"])
    agent.norm.load_state_dict(st["norm"])
    agent.sync_norm()
    rng.bit_generator.state = st["rng"]
    torch.set_rng_state(st["torch_rng"])
    print(f"dagger: resuming {rd} after round {st['iteration']} ({st['episodes']} episodes)",
          flush=True)
    return st


def main(argv=None) -> int:
    a = _parser().parse_args(argv)
    import torch

    from etcc_agent.core.observation import check_layout
    from etcc_agent.core.task import load_task

    from .config import make_config
    from .maddpg import MADDPG
    from .train import export_policy, world_seed

    rd = Path(a.run_dir)
    if (rd / "policy" / "manifest.yaml").exists() and not a.force:
        print(f"dagger: {rd} holds a policy already (use --force to overwrite)", file=sys.stderr)
        return 2
    try:
        task = load_task(a.task)
        teacher = make_teacher(task, teacher_settings(task, a.teacher_set))
        Ns = [task.team.check_n(n) for n in (a.n_agents or [task.team.n_default])]
        if len(set(Ns)) != len(Ns):
            raise ValueError(f"--n-agents lists an N twice: {Ns}")
        N = Ns[0]
        if not a.fail_weight > 0:
            raise ValueError(f"--fail-weight must be > 0, got {a.fail_weight}")
        check_layout(a.layout, task)
    except (OSError, ValueError) as e:
        print(f"dagger: {e}", file=sys.stderr)
        return 2
    torch.manual_seed(a.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng([a.seed, 0xDA66])
    cfg = make_config("fast_guided_ego", overrides={"task": a.task, "scheme": a.scheme,
                                                    "seed": a.seed, "hidden": a.hidden,
                                                    "layers": a.layers, "obs_layout": a.layout,
                                                    "n_agents": N})
    agent = MADDPG(N, cfg, torch.device("cpu"))
    rd.mkdir(parents=True, exist_ok=True)
    cmd = "python -m etcc_training.dagger " + " ".join(
        shlex.quote(x) for x in (argv if argv is not None else sys.argv[1:]))
    if a.force:
        (rd / CHECKPOINT).unlink(missing_ok=True)
    try:
        st = _resume(rd, a, agent, rng)
    except (OSError, ValueError, RuntimeError) as e:
        print(f"dagger: {e}", file=sys.stderr)
        return 2
    X_all, Y_all, W_all = st["data"] if st else ([], [], [])
    log, ep, t0 = (st["log"], st["episodes"], time.time() - st["elapsed_s"]) if st else (
        [], 0, time.time())

    def policy_fn(x):
        with torch.no_grad():
            return agent.actor(torch.as_tensor(x, dtype=torch.float32)).numpy()

    val_seeds = [world_seed(VAL_SEED, i) for i in range(a.val_episodes)]
    best = st["best"] if st else (-1.0, -1, None)   # (validation success, round, weights)
    for it in range(st["iteration"] + 1 if st else 0, a.iterations + 1):
        beta = 1.0 if it == 0 else a.beta * 0.5 ** (it - 1)
        oks, r1s = [], []
        for n in Ns:
            seeds = [world_seed(a.seed, ep + i) for i in range(a.episodes)]
            ep += a.episodes
            ok, r1 = _collect(task, teacher, None if it == 0 else policy_fn, a, seeds, beta,
                              rng, cfg.obs_layout, n, it == 0, (X_all, Y_all, W_all))
            oks.append(ok)
            r1s.append(r1)
        ok, r1 = np.concatenate(oks), np.concatenate(r1s)
        Xc, Yc = np.concatenate(X_all), np.concatenate(Y_all)
        if it == 0:                       # input normalisation from the teacher's data, frozen
            agent.norm.update(Xc.reshape(-1, 1, Xc.shape[-1]))
            agent.sync_norm()
        loss = fit(agent, Xc, Yc, a.fit_steps, a.batch, rng, a.lr, a.schedule,
                   None if a.fail_weight == 1.0 else np.concatenate(W_all), loss=a.loss)
        val = {n: rollout(task, teacher, policy_fn, a.scheme, val_seeds, 0.0, rng,
                          cfg.obs_layout, n) for n in Ns}
        row = {"iteration": it, "beta": beta, "samples": int(len(Xc)), "episodes": ep,
               "rollout_success": float(ok.mean()),
               "rollout_reward1": float(r1.mean()), "fit_loss": loss, **_val_figures(val),
               "wall_s": round(time.time() - t0, 1)}
        log.append(row)
        print(f"iteration {it}/{a.iterations}: beta {beta:.2f}, {len(Xc)} samples, fit loss "
              f"{loss:.4f}, rollout success {100 * ok.mean():.0f} %, validation success "
              f"{100 * row['val_success']:.0f} %"
              + ("".join(f", N = {n} {100 * v:.0f} %" for n, v in row["val_success_n"].items())
                 if "val_success_n" in row else "") + f" ({row['wall_s']:.0f} s)", flush=True)
        (rd / "dagger_log.json").write_text(json.dumps(log, indent=2) + "\n")
        if a.select == "best" and row["val_success"] >= best[0]:
            best = (row["val_success"], it, copy.deepcopy(agent.actor.state_dict()))
        _save_checkpoint(rd, a, it, ep, (X_all, Y_all, W_all), log, best, agent, rng,
                         time.time() - t0)
    if a.select == "last":
        best = (log[-1]["val_success"], a.iterations, None)
    else:
        agent.actor.load_state_dict(best[2])
    training = _training_record(a, cmd, cfg, task, teacher, Ns, ep, t0, val_seeds, best, log)
    export_policy(agent, cfg, task, N, rd / "policy", training)
    (rd / CHECKPOINT).unlink(missing_ok=True)
    print(f"exported {rd / 'policy'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
