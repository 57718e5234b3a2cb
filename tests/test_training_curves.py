"""DAgger training curves (training/curves.py): which runs are read, the mean over seeds by hand."""
import json

import numpy as np
import pytest

from etcc_training.curves import curve_data, fig_dagger_training, read_logs


def _sweep(tmp_path, runs):
    """A sweep dir: runs = [(task, scheme, seed, status, rows)]."""
    index = {"format": "etcc-sweep/1", "runs": []}
    for task, scheme, seed, status, rows in runs:
        name = f"{task}_{scheme}_s{seed}"
        (tmp_path / name).mkdir()
        (tmp_path / name / "dagger_log.json").write_text(json.dumps(rows))
        index["runs"].append({"name": name, "task": task, "scheme": scheme, "seed": seed,
                              "status": status, "run_dir": name})
    (tmp_path / "sweep.json").write_text(json.dumps(index))
    return tmp_path


def _rows(succ, r1=None):
    return [dict(iteration=i, samples=100 * (i + 1), val_success=s, episodes=300 * (i + 1),
                 **({} if r1 is None else {"val_reward1": r1[i]})) for i, s in enumerate(succ)]


def test_mean_over_seeds_and_what_is_left_out(tmp_path):
    d = _sweep(tmp_path, [
        ("transport", "ours", 0, "done", _rows([0.2, 0.6, 0.8], [-50, -30, -20])),
        ("transport", "ours", 1, "done", _rows([0.4, 0.8], [-40, -20])),     # one iteration less
        ("transport", "ours", 2, "failed", _rows([1.0, 1.0, 1.0])),          # not finished: out
        ("rotation", "ours", 0, "done", _rows([0.9])),                       # other task: out
        ("transport", "nocom", 0, "done", _rows([0.1, 0.3])),                # no val_reward1
    ])
    logs = read_logs(d, "transport")
    assert sorted(logs) == ["nocom", "ours"] and [s for s, _ in logs["ours"]] == [0, 1]
    curves, (x, mean) = curve_data(logs["ours"], "val_success")
    assert len(curves) == 2
    # (0.2 + 0.4) / 2, (0.6 + 0.8) / 2
    assert x.tolist() == [300, 600] and mean == pytest.approx([0.3, 0.7])
    _c, (x, mean) = curve_data(logs["ours"], "val_reward1")
    assert mean == pytest.approx([-45, -25])
    curves, mean = curve_data(logs["nocom"], "val_reward1")
    assert curves == [] and mean is None


def test_figure_written_or_none(tmp_path):
    (tmp_path / "s").mkdir()
    d = _sweep(tmp_path / "s", [("transport", "ours", 0, "done", _rows([0.2, 0.6], [-50, -30]))])
    assert fig_dagger_training(d, "transport", tmp_path / "out") == "transport_training.png"
    assert (tmp_path / "out" / "transport_training.png").stat().st_size > 10_000
    assert fig_dagger_training(d, "rotation", tmp_path / "out") is None


def test_old_logs_fall_back_to_iterations():
    rows = [dict(iteration=i, samples=10 * (i + 1), val_success=0.5) for i in range(3)]
    curves, (x, mean) = curve_data([(0, rows)], "val_success")
    assert x.tolist() == [0, 1, 2] and np.allclose(mean, 0.5)


def _maddpg_sweep(tmp_path, runs):
    """A sweep dir of MADDPG runs: runs = [(scheme, seed, status, reward1 list)]."""
    index = {"format": "etcc-sweep/1", "runs": []}
    for scheme, seed, status, r1 in runs:
        name = f"transport_{scheme}_s{seed}"
        (tmp_path / name).mkdir()
        lines = ["episode,env_steps,updates,wall_s,reward1,reward,error,comm_rate,C,success"]
        lines += [f"{i},0,0,0,{r},{r},0.1,{0.5 if scheme == 'ours' else 1},0,{int(r > -30)}"
                  for i, r in enumerate(r1)]
        (tmp_path / name / "progress.csv").write_text("\n".join(lines) + "\n")
        index["runs"].append({"name": name, "task": "transport", "scheme": scheme, "seed": seed,
                              "status": status, "run_dir": name})
    (tmp_path / "sweep.json").write_text(json.dumps(index))
    return tmp_path


def test_maddpg_curves_moving_mean_per_seed_then_mean_over_seeds(tmp_path):
    from etcc_training.curves import (
        fig_maddpg_training,
        fig_sweep_training,
        progress_curves,
        read_progress,
        window,
    )
    assert [window(n) for n in (5, 16, 100, 400, 2720)] == [5, 16, 16, 20, 136]
    a = [-40.0] * 16 + [-20.0] * 16            # 32 episodes: window 16
    b = [-50.0] * 32
    d = _maddpg_sweep(tmp_path, [("ours", 0, "done", a), ("ours", 1, "done", b),
                                 ("ours", 2, "running", [0.0] * 32),   # not finished: out
                                 ("full", 0, "done", b[:20])])         # shorter run
    runs = read_progress(d, "transport")
    assert sorted(runs) == ["full", "ours"] and [s for s, _ in runs["ours"]] == [0, 1]
    curves, (x, mean) = progress_curves(runs["ours"], "reward1")
    # seed 0's moving mean over 16: -40 at episode 15, then +20/16 per episode up to -20 at 31
    assert x[0] == 15 and x[-1] == 31 and curves[0][1][0] == -40 and curves[0][1][-1] == -20
    assert mean == pytest.approx((curves[0][1] + curves[1][1]) / 2)
    assert mean[0] == -45 and mean[-1] == -35
    curves, (x, mean) = progress_curves(runs["full"], "comm_rate")
    assert len(x) == 20 - 16 + 1 and np.allclose(mean, 1.0)
    # the figure, and the dispatcher: no DAgger logs here, so the MADDPG figure
    assert fig_maddpg_training(d, "transport", tmp_path / "out") == "transport_training.png"
    assert (tmp_path / "out" / "transport_training.png").stat().st_size > 10_000
    assert fig_maddpg_training(d, "rotation", tmp_path / "out") is None
    assert fig_sweep_training(d, "transport", tmp_path / "o2") == "transport_training.png"
