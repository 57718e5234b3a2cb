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
