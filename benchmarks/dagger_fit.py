"""How well one behaviour-cloning fit copies the transport teacher: picks the DAgger fit recipe.

    source .venv/bin/activate && source install/setup.bash
    python benchmarks/dagger_fit.py                      # the four variants below, ~30 min
    python benchmarks/dagger_fit.py --variants trig20k   # one of them
    python benchmarks/dagger_fit.py --merge A.json B.json --out benchmarks/X  # one report of two

One DAgger round 0 (``etcc_training.dagger``): 300 teacher episodes (train seeds of run seed 0),
one fit of the 4 x 256 actor from scratch, then 100 validation episodes of the student alone
(run seed 99's range, as dagger.py). Reported per variant: the mean squared error of each
normalised output (u_v, u_w, alpha) on the training data, validation success and mean final
error. Variants: ``const6k`` (6 000 constant-lr steps: the shipped policies' recipe until
a0a9215), ``cos20k`` (20 000 cosine steps), ``cos40k``, ``trig20k`` (20 000 cosine steps on
the ``ego_trig`` input), ``trig60k`` (60 000) and ``trig20k_l1`` (trig20k with the absolute
error: ``dagger.py --loss l1``). Writes benchmarks/dagger_fit.json and .md. One
training seed and 100
validation episodes: a difference below ~10 points of success is within the noise.
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

VARIANTS = {"const6k": ("ego", 6000, "const", "mse"), "cos20k": ("ego", 20000, "cos", "mse"),
            "cos40k": ("ego", 40000, "cos", "mse"), "trig20k": ("ego_trig", 20000, "cos", "mse"),
            "trig60k": ("ego_trig", 60000, "cos", "mse"),
            "trig20k_l1": ("ego_trig", 20000, "cos", "l1")}
HERE = Path(__file__).resolve().parent


def run_variant(name: str, episodes: int, teacher_set=(), val_episodes: int = 100) -> dict:
    import torch

    from etcc_agent.core.task import load_task
    from etcc_training.config import make_config
    from etcc_training.dagger import VAL_SEED, fit, make_teacher, rollout, teacher_settings
    from etcc_training.maddpg import MADDPG
    from etcc_training.train import world_seed

    layout, steps, schedule, loss = VARIANTS[name]
    torch.manual_seed(0)
    torch.set_num_threads(1)
    task = load_task("transport")
    teacher = make_teacher(task, teacher_settings(task, teacher_set))
    N = task.team.n_default
    rng = np.random.default_rng(0)
    cfg = make_config("fast_guided_ego", overrides={"task": "transport", "scheme": "ours",
                                                    "seed": 0, "obs_layout": layout,
                                                    "hidden": 256, "layers": 4, "n_agents": N})
    agent = MADDPG(N, cfg, torch.device("cpu"))
    X, Y, ok, _ = rollout(task, teacher, None, "ours",
                          [world_seed(0, i) for i in range(episodes)], 1.0, rng, layout, N)
    agent.norm.update(X.reshape(-1, 1, X.shape[-1]))
    agent.sync_norm()
    t0 = time.time()
    fit(agent, X, Y, steps, 1024, rng, 1e-3, schedule, loss=loss)
    fit_s = time.time() - t0
    with torch.no_grad():
        mse = ((agent.actor(torch.as_tensor(X)) - torch.as_tensor(Y)) ** 2).mean(0).numpy()

    def policy_fn(x):
        with torch.no_grad():
            return agent.actor(torch.as_tensor(x, dtype=torch.float32)).numpy()

    val = [world_seed(VAL_SEED, i) for i in range(val_episodes)]
    _, _, vok, vf = rollout(task, teacher, policy_fn, "ours", val, 0.0, rng, layout, N)
    return {"variant": name, "teacher_set": list(teacher_set), "layout": layout,
            "fit_steps": steps, "schedule": schedule, "loss": loss,
            "teacher_success": float(ok.mean()), "val_episodes": val_episodes,
            "mse_u_v": round(float(mse[0]), 4), "mse_u_w": round(float(mse[1]), 4),
            "mse_alpha": round(float(mse[2]), 4), "val_success": float(vok.mean()),
            "val_error_m": round(float(vf["error"].mean()), 3), "fit_s": round(fit_s)}


def _rel(p: Path) -> str:
    try:
        return str(p.resolve().relative_to(HERE.parent))
    except ValueError:
        return str(p)


def write_report(rows: list, out: Path, episodes: int, val_episodes: int, teacher_set) -> None:
    """benchmarks/<out>.json and .md from the variants' rows."""
    out.with_suffix(".json").write_text(json.dumps(rows, indent=2) + "\n")
    ts = " --teacher-set " + " ".join(teacher_set) if teacher_set else ""
    names = " ".join(r["variant"] for r in rows)
    lines = ["# One DAgger fit of the transport teacher", "",
             f"`python benchmarks/dagger_fit.py --variants {names} --val-episodes {val_episodes}"
             f"{ts} --out {_rel(out)}` ({episodes} teacher episodes, run seed 0, "
             "4 x 256 actor, batch 1024; validation: "
             f"{val_episodes} episodes of the student alone).", "",
             "| variant | input | fit steps | lr | loss | MSE u_v | MSE u_w | MSE alpha "
             "| val success | val error [m] | fit [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['variant']} | {r['layout']} | {r['fit_steps']} | {r['schedule']} | "
                     f"{r.get('loss', 'mse')} | "
                     f"{r['mse_u_v']} | {r['mse_u_w']} | {r['mse_alpha']} | "
                     f"{100 * r['val_success']:.1f} % | {r['val_error_m']} | {r['fit_s']} |")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--out", default=str(HERE / "dagger_fit"))
    ap.add_argument("--val-episodes", type=int, default=100)
    ap.add_argument("--teacher-set", nargs="+", default=[], metavar="FIELD=VALUE",
                    help="teacher parameters, as etcc_training.dagger's --teacher-set")
    ap.add_argument("--merge", nargs="+", metavar="JSON",
                    help="run nothing: write --out from the rows of these outputs (variants run "
                         "as separate processes, one per core)")
    a = ap.parse_args()
    if a.merge:
        rows = [r for f in a.merge for r in json.loads(Path(f).read_text())]
        teacher_set = rows[0]["teacher_set"] if rows else []
        write_report(rows, Path(a.out), a.episodes, rows[0]["val_episodes"], teacher_set)
        return
    rows = []
    for v in a.variants:
        rows.append(run_variant(v, a.episodes, a.teacher_set, a.val_episodes))
        print(json.dumps(rows[-1]), flush=True)
    write_report(rows, Path(a.out), a.episodes, a.val_episodes, a.teacher_set)

if __name__ == "__main__":
    main()
