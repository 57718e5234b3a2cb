"""etcc_sim.figures: the snapshot and episode figures render (Agg) and show what they claim."""
import numpy as np

from etcc_agent.core.scripted import ScriptedController
from etcc_agent.core.task import load_task
from etcc_sim.figures import record_episode, snapshot, snapshot_rgb, trajectory
from etcc_sim.physics import World
from etcc_sim.pz_env import EtccParallelEnv


def test_snapshot_and_trajectory(tmp_path):
    task = load_task("rotation")
    w = World(task, n_agents=4, seed=1)
    ep = record_episode(w, ScriptedController(task), steps=30, scheme="full", seed=1)
    assert ep["agent_pos"].shape == (31, 4, 2) and ep["gamma"].shape == (30, 4, 4)
    assert ep["gamma"].any()                        # "full": K-nearest links are drawn
    fig = trajectory(ep, task, tmp_path / "traj.png")
    assert (tmp_path / "traj.png").stat().st_size > 20_000
    assert len(fig.axes) == 3
    gamma = np.ones((4, 4), bool) & ~np.eye(4, dtype=bool)
    fig = snapshot(w, gamma=gamma)
    ax = fig.axes[0]
    # payload polygon + goal outline + 4 agent discs
    assert len(ax.patches) >= 6
    # 6 undirected links drawn as red lines
    reds = [ln for ln in ax.lines if ln.get_color() == "r"]
    assert len(reds) == 6
    fig.savefig(tmp_path / "snap.png")


def test_transport_snapshot_and_render():
    task = load_task("transport")
    w = World(task, seed=2)
    fig = snapshot(w)
    assert "transport" in fig.axes[0].get_title()
    img = snapshot_rgb(w)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    env = EtccParallelEnv("transport", render_mode="rgb_array")
    env.reset(seed=0)
    assert env.render().shape == img.shape


def _png_size(path):
    import struct
    return struct.unpack(">II", open(path, "rb").read(24)[16:24])


def test_trajectory_labels_start_end_and_goal_and_is_large(tmp_path):
    """Issue 14: readable at paper/README size, start and goal labelled, a legend."""
    task = load_task("transport")
    w = World(task, seed=2)
    ep = record_episode(w, ScriptedController(task), steps=40, scheme="full", seed=2)
    fig = trajectory(ep, task, tmp_path / "t.png")
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert {"payload start", "payload end", "goal", "payload centroid path"} <= set(labels)
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("start" in t for t in texts) and any("goal" in t for t in texts)
    width, height = _png_size(tmp_path / "t.png")
    assert width >= 1800 and height >= 900


def test_estimates_of_many_agents_use_a_grid(tmp_path):
    from etcc_sim.figures import estimates
    task = load_task("rotation")
    T, N = 20, 5
    rng = np.random.default_rng(0)
    rec = {"c": rng.normal(size=(T, N, 3)), "f": rng.normal(size=(T, N, 2)),
           "tau": rng.normal(size=(T, N)), "gamma": rng.random((T, N, N)) > 0.5}
    fig = estimates(rec, task, tmp_path / "e.png")
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == N
    width, height = _png_size(tmp_path / "e.png")
    assert width >= 1500 and height >= 600 and width > height   # not a 280x560 column
    assert any("exchanging" in t.get_text() for t in fig.legends[0].get_texts())
