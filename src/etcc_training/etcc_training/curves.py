"""Training curves of a sweep: every seed of every scheme in one figure (the paper's training
figure shows the first reward term per episode for its three schemes).

    fig_dagger_training(sweep_dir, "transport", out_dir)  ->  "<task>_training.png" or None
    fig_maddpg_training(sweep_dir, "transport", out_dir)  ->  the same for MADDPG runs
    fig_sweep_training(sweep_dir, "transport", out_dir)   ->  whichever the sweep holds

A DAgger run (``etcc_training/dagger.py``) logs one row per iteration in ``dagger_log.json``:
``episodes`` (cumulative training episodes), ``val_reward1`` (mean over the validation episodes
of sum_t -||e||, Eq. (reward)'s first term), ``val_success`` and ``val_talk`` (share of
agent-steps with alpha >= 0). Logs written before those keys existed have only
``val_success``; a panel leaves out the runs that lack its key. The validation episodes (run
seed 99's range) are the same for every run and iteration, so the curves compare like with like.

A MADDPG run (``etcc train``, and its export) logs one row per training world-episode in
``progress.csv`` (docs/training.md, "Files of a run"): ``reward1``, ``success``, ``comm_rate``.
These are training episodes (exploration noise on, and the guided worlds of a guided preset
among them), so each seed's curve is a moving mean over ``window(n)`` episodes; the scheme's
curve is the mean of its seeds' over the episodes all of them reached.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

PANELS = (("val_reward1", "validation sum_t -||e|| (first reward term)"),
          ("val_success", "validation success"),
          ("val_talk", "validation share of agent-steps with alpha >= 0"))
COLORS = {"ours": "tab:green", "full": "tab:blue", "nocom": "tab:orange", "etc": "tab:purple",
          "random": "tab:gray"}


def _done_runs(sweep_dirs, task: str):
    """``(scheme, seed, run dir)`` of every finished run of ``task`` in one sweep folder or a
    list of them (each folder's index ``sweep.json``, by scheme and seed; ``DIR:ours,full``
    takes only those schemes, ``sweep.sweep_spec``)."""
    from .sweep import sweep_spec
    dirs = [sweep_dirs] if isinstance(sweep_dirs, (str, Path)) else list(sweep_dirs)
    for d, only in map(sweep_spec, dirs):
        index = json.loads((d / "sweep.json").read_text())
        for r in sorted(index["runs"], key=lambda r: (r["scheme"], r["seed"])):
            if (Path(r["task"]).stem == task and r.get("status") == "done"
                    and (only is None or r["scheme"] in only)):
                yield r["scheme"], int(r["seed"]), d / r["run_dir"]


def read_logs(sweep_dirs, task: str) -> dict:
    """``{scheme: [(seed, rows), ...]}`` of the finished DAgger runs of ``task`` in one sweep
    folder or a list of them."""
    out: dict = {}
    for scheme, seed, rd in _done_runs(sweep_dirs, task):
        log = rd / "dagger_log.json"
        rows = json.loads(log.read_text()) if log.is_file() else []
        if rows:
            out.setdefault(scheme, []).append((seed, rows))
    return out


def _x(rows) -> tuple[np.ndarray, bool]:
    """Cumulative training episodes after each iteration, True; logs written before the
    ``episodes`` key existed: the iteration number (each adds the same episodes), False."""
    if all("episodes" in r for r in rows):
        return np.array([r["episodes"] for r in rows], float), True
    return np.array([r["iteration"] for r in rows], float), False


def curve_data(runs, key: str):
    """``([(x, y) per seed], (x, mean over seeds) or None)`` of one scheme's runs for one
    logged key; runs without the key are left out, the mean covers the iterations all have."""
    curves = [(_x(rows)[0], np.array([r[key] for r in rows], float))
              for _s, rows in runs if all(key in r for r in rows)]
    return curves, _mean_over_seeds(curves)


def _mean_over_seeds(curves):
    """``(x, mean of y)`` over the points every curve has (the first curve's x), or None."""
    n = min((len(y) for _x0, y in curves), default=0)
    if not n:
        return None
    return curves[0][0][:n], np.mean([y[:n] for _x0, y in curves], 0)


def pyplot():
    """matplotlib's pyplot on the non-interactive Agg backend (figures go to files)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, out, task: str, title: str) -> str:
    """Title, layout, ``out/<task>_training.png``; closes the figure, returns the file name."""
    plt = pyplot()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    name = f"{task}_training.png"
    fig.savefig(out / name, dpi=130)
    plt.close(fig)
    return name


def fig_dagger_training(sweep_dirs, task: str, out: Path) -> str | None:
    """One panel per logged quantity, a thin line per seed and a thick line for the scheme's
    mean over seeds; returns the file name written into ``out`` (None: no DAgger logs)."""
    logs = read_logs(sweep_dirs, task)
    if not logs:
        return None
    plt = pyplot()
    panels = [(k, lab) for k, lab in PANELS
              if any(k in rows[0] for runs in logs.values() for _s, rows in runs)]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.2), squeeze=False)
    for ax, (key, label) in zip(axes[0], panels):
        by_episode = True
        for scheme, runs in logs.items():
            col = COLORS.get(scheme)
            curves, mean = curve_data(runs, key)
            by_episode &= all(_x(rows)[1] for _s, rows in runs)
            for x, y in curves:
                ax.plot(x, y, color=col, lw=0.8, alpha=0.45)
            if mean is not None:
                ax.plot(*mean, color=col, lw=2.2, marker="o", ms=3.5,
                        label=f"{scheme} ({len(curves)} seeds)")
        xlabel = "training episodes" if by_episode else "DAgger iteration (equal episodes each)"
        ax.set(xlabel=xlabel, ylabel=label)
        ax.grid(alpha=0.3)
        if key != "val_reward1":
            ax.set_ylim(-0.03, 1.03)
        ax.legend(fontsize=8)
    return _save(fig, out, task, f"{task}: DAgger, each seed (thin), mean over seeds (thick)")


# ---- MADDPG runs: progress.csv --------------------------------------------------------------
MADDPG_PANELS = (("reward1", "training sum_t -||e|| (first reward term)"),
                 ("success", "training success"),
                 ("comm_rate", "communication rate (links / K-nearest links)"))


def window(n: int) -> int:
    """Moving-mean length for a curve of ``n`` episodes: a twentieth of it, at least 16 (one
    batch of parallel worlds or more), at most ``n``."""
    return min(n, max(16, n // 20))


def read_progress(sweep_dirs, task: str) -> dict:
    """``{scheme: [(seed, {column: array}), ...]}`` of the finished MADDPG runs of ``task``
    (those with a ``progress.csv`` and no ``dagger_log.json``) in one sweep folder or a list."""
    out: dict = {}
    for scheme, seed, rd in _done_runs(sweep_dirs, task):
        if (rd / "dagger_log.json").exists() or not (rd / "progress.csv").is_file():
            continue
        with open(rd / "progress.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        if rows:
            cols = {k: np.array([float(x[k]) for x in rows]) for k in
                    ("episode", *(k for k, _l in MADDPG_PANELS))}
            out.setdefault(scheme, []).append((seed, cols))
    return out


def moving_mean(x, y):
    """``(x, y)`` smoothed over ``window(len(y))`` points: the moving mean, each at the last x
    of its window."""
    w = window(len(y))
    return np.asarray(x)[w - 1:], np.convolve(y, np.ones(w) / w, "valid")


def progress_curves(runs, key: str):
    """``([(x, moving mean) per seed], (x, mean over seeds) or None)`` of one scheme's runs;
    the moving mean of a run of n episodes over ``window(n)``, x its last episode; the mean
    over seeds covers the points every seed has."""
    curves = [moving_mean(cols["episode"], cols[key]) for _s, cols in runs]
    return curves, _mean_over_seeds(curves)


def fig_maddpg_training(sweep_dirs, task: str, out: Path) -> str | None:
    """One panel per progress column, a thin line per seed and a thick line for the scheme's
    mean over seeds; returns the file name written into ``out`` (None: no MADDPG runs)."""
    runs_by = read_progress(sweep_dirs, task)
    if not runs_by:
        return None
    plt = pyplot()
    fig, axes = plt.subplots(1, len(MADDPG_PANELS), figsize=(15.0, 4.2), squeeze=False)
    for ax, (key, label) in zip(axes[0], MADDPG_PANELS):
        for scheme, runs in runs_by.items():
            col = COLORS.get(scheme)
            curves, mean = progress_curves(runs, key)
            for x, y in curves:
                ax.plot(x, y, color=col, lw=0.7, alpha=0.4)
            if mean is not None:
                ax.plot(*mean, color=col, lw=2.0, label=f"{scheme} ({len(curves)} seeds)")
        ax.set(xlabel="training world-episodes", ylabel=label)
        ax.grid(alpha=0.3)
        if key != "reward1":
            ax.set_ylim(-0.03, 1.03)
        ax.legend(fontsize=8)
    return _save(fig, out, task, f"{task}: MADDPG training episodes, each seed (thin, moving "
                 "mean), mean over seeds (thick)")


def fig_sweep_training(sweep_dirs, task: str, out: Path) -> str | None:
    """The DAgger figure when the sweep holds DAgger runs of ``task``, else the MADDPG one."""
    return fig_dagger_training(sweep_dirs, task, out) or fig_maddpg_training(sweep_dirs, task, out)
