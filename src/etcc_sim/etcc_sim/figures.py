"""Figures of worlds and episodes (matplotlib, Agg backend; no display needed).

* ``snapshot(world, gamma=None, ax=None)``: the payload polygon, the goal (outline of the payload
  at the goal pose, or a dot and the success circle for a position-only task), the agents (discs
  with a heading tick and their index), the contact forces ``f_i`` as arrows and the active links
  ``gamma`` as red lines.
* ``trajectory(episode, task, path=None)``: an episode recorded with ``record_episode``: payload
  and agent paths, start and end poses, links over time (a strip per agent pair), and the yaw /
  position error over time.
* ``snapshot_rgb(world, gamma)``: the snapshot as an ``uint8 [H, W, 3]`` array (PettingZoo render).
* ``estimates(rec, task, path=None)``: estimated vs true resultant per agent for a record of
  ``etcc evaluate`` (a grid for rotation's many agents).
* ``robustness(conditions, success, target, path=None)``: success per condition and scheme as
  grouped bars with the target as a dashed line (``etcc evaluate --robustness``).
* ``mark_start_end_goal(ax, start, end, goal)``: labelled start/end/goal markers with legend
  entries.
* ``record_episode(world, controller, steps, scheme=...)``: run a world with a controller
  (``act(payload_pos, payload_yaw, goal_pos, goal_yaw, agent_pos, agent_yaw) -> [N, 3]``) and keep
  what ``trajectory`` draws; links are computed like ``BatchEnv`` does.

Units on the axes: metres, seconds, degrees.
"""
from __future__ import annotations

import math
from typing import Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from etcc_agent.core import grouping, trigger  # noqa: E402

__all__ = ["snapshot", "snapshot_rgb", "trajectory", "estimates", "mark_start_end_goal",
           "record_episode", "robustness", "AGENT_COLORS"]

AGENT_COLORS = plt.get_cmap("tab10").colors
#: sizes for a figure shown at the width of a paper column or a README (about 1000-2000 px)
DPI = 150
FONT = 12


def _payload_poly(verts, pos, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.asarray(verts) @ np.array([[c, s], [-s, c]]) + np.asarray(pos)


def _draw_state(ax, task, payload_pos, payload_yaw, goal_pos, goal_yaw, agent_pos, agent_yaw,
                f=None, gamma=None, alpha_payload=1.0, label_agents=True):
    verts = task.payload.vertices_array
    ax.add_patch(Polygon(_payload_poly(verts, payload_pos, payload_yaw), closed=True,
                         fc="0.6", ec="0.2", alpha=alpha_payload, zorder=2))
    ax.plot(*payload_pos, "k.", ms=6, zorder=3)
    if task.goal.track_yaw:
        ax.add_patch(Polygon(_payload_poly(verts, goal_pos, goal_yaw), closed=True, fill=False,
                             ec="k", ls="--", lw=1.0, zorder=1))
    else:
        ax.plot(*goal_pos, "kx", ms=8, zorder=3)
        if task.success.position_tol:
            ax.add_patch(Circle(goal_pos, task.success.position_tol, fill=False, ec="k",
                                ls="--", lw=0.8))
    if task.payload.pin is not None:
        ax.plot(*task.payload.pin, "k+", ms=10, mew=1.5, zorder=4)
    n = len(agent_pos)
    if gamma is not None:
        g = np.asarray(gamma, dtype=bool)
        for i in range(n):
            for j in range(i + 1, n):
                if g[i, j] or g[j, i]:
                    ax.plot(*np.stack([agent_pos[i], agent_pos[j]]).T, "r-", lw=1.5, zorder=5)
    r = task.agent.radius
    for i in range(n):
        col = AGENT_COLORS[i % len(AGENT_COLORS)]
        ax.add_patch(Circle(agent_pos[i], r, fc=col, ec="k", lw=0.6, zorder=6))
        h = agent_pos[i] + r * np.array([math.cos(agent_yaw[i]), math.sin(agent_yaw[i])])
        ax.plot(*np.stack([agent_pos[i], h]).T, "k-", lw=1.0, zorder=7)
        if label_agents:
            ax.text(*(agent_pos[i] + [0, 1.3 * r]), str(i), ha="center", fontsize=7, zorder=8)
        if f is not None and np.linalg.norm(f[i]) > 1e-6:
            ax.annotate("", xy=agent_pos[i] + 0.03 * np.asarray(f[i]), xytext=agent_pos[i],
                        arrowprops=dict(arrowstyle="->", color=col, lw=1.2), zorder=8)


def _frame(ax, task, extra_pts=()):
    pts = [np.asarray(task.spawn.payload_pos.point or (2.5, 2.5))]
    pts.extend(extra_pts)
    pts = np.vstack([np.atleast_2d(p) for p in pts])
    lo, hi = pts.min(0) - 0.8, pts.max(0) + 0.8
    c, half = (lo + hi) / 2, max(hi - lo) / 2
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)


def snapshot(world, gamma=None, ax=None, title: Optional[str] = None):
    """Draw the world's current state; returns the matplotlib Figure."""
    st = world.state
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(5, 5))
    _draw_state(ax, world.task, st.payload_pos, st.payload_yaw, st.goal_pos, st.goal_yaw,
                st.agent_pos, st.agent_yaw, f=st.f, gamma=gamma)
    _frame(ax, world.task, [st.payload_pos, st.goal_pos, st.agent_pos])
    e = st.error()
    ax.set_title(title or f"{world.task.name}  t={st.t:.1f} s  |e_xy|={np.hypot(*e[:2]):.2f} m  "
                          f"e_yaw={math.degrees(e[2]):+.0f} deg", fontsize=9)
    return fig if fig is not None else ax.figure


def snapshot_rgb(world, gamma=None) -> np.ndarray:
    """``snapshot`` rendered to ``uint8 [H, W, 3]``."""
    fig = snapshot(world, gamma=gamma)
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return img


def record_episode(world, controller, steps: Optional[int] = None, scheme: str = "ours",
                   seed: Optional[int] = None) -> dict:
    """Run one episode of ``world`` with ``controller`` and record it for ``trajectory``.

    Returns a dict of arrays: ``payload_pos [T+1, 2]``, ``payload_yaw [T+1]``, ``agent_pos
    [T+1, N, 2]``, ``agent_yaw [T+1, N]``, ``gamma [T, N, N]``, ``e [T+1, 3]``, ``f [T, N, 2]``,
    ``goal_pos``, ``goal_yaw``, ``t [T+1]``.
    """
    task = world.task
    steps = task.control.steps if steps is None else steps
    s = world.reset(seed) if seed is not None else world.state
    rng = np.random.default_rng(0)
    rec = {k: [] for k in ("payload_pos", "payload_yaw", "agent_pos", "agent_yaw", "e", "t")}
    rec.update(gamma=[], f=[])

    def keep(s):
        rec["payload_pos"].append(s.payload_pos)
        rec["payload_yaw"].append(s.payload_yaw)
        rec["agent_pos"].append(s.agent_pos)
        rec["agent_yaw"].append(s.agent_yaw)
        rec["e"].append(s.error())
        rec["t"].append(s.t)

    keep(s)
    for _ in range(steps):
        a = np.asarray(controller.act(s.payload_pos, s.payload_yaw, s.goal_pos, s.goal_yaw,
                                      s.agent_pos, s.agent_yaw))
        s = world.step(a[:, :2])
        nbr = grouping.knn_mask(s.agent_pos, task.team.K)
        rec["gamma"].append(trigger.links(scheme, a[:, 2], nbr, rng))
        rec["f"].append(s.f)
        keep(s)
    out = {k: np.asarray(v) for k, v in rec.items()}
    out["goal_pos"], out["goal_yaw"] = s.goal_pos, s.goal_yaw
    return out


def trajectory(ep: dict, task, path=None, title: Optional[str] = None):
    """Episode figure: paths (left), links over time and error over time (right).

    Args:
        ep: ``record_episode`` output.
        task: the task.
        path: save to this file (PNG/PDF by suffix) when given.

    Returns:
        the Figure.
    """
    fig = plt.figure(figsize=(14, 6.5))
    gs = fig.add_gridspec(2, 2, width_ratios=[1.25, 1.0])
    ax = fig.add_subplot(gs[:, 0])
    n = ep["agent_pos"].shape[1]
    for i in range(n):
        col = AGENT_COLORS[i % len(AGENT_COLORS)]
        ax.plot(ep["agent_pos"][:, i, 0], ep["agent_pos"][:, i, 1], "-", color=col, lw=1.2,
                label=f"agent {i}")
    ax.plot(ep["payload_pos"][:, 0], ep["payload_pos"][:, 1], "b-", lw=1.8,
            label="payload centroid path")
    mark_start_end_goal(ax, ep["payload_pos"][0], ep["payload_pos"][-1], ep["goal_pos"])
    _draw_state(ax, task, ep["payload_pos"][0], ep["payload_yaw"][0], ep["goal_pos"],
                ep["goal_yaw"], ep["agent_pos"][0], ep["agent_yaw"][0], alpha_payload=0.25,
                label_agents=False)
    _draw_state(ax, task, ep["payload_pos"][-1], ep["payload_yaw"][-1], ep["goal_pos"],
                ep["goal_yaw"], ep["agent_pos"][-1], ep["agent_yaw"][-1],
                gamma=ep["gamma"][-1] if len(ep["gamma"]) else None)
    _frame(ax, task, [ep["payload_pos"], ep["agent_pos"].reshape(-1, 2), ep["goal_pos"]])
    ax.set_title(title or f"{task.name}: N={n}, start (faint) and end", fontsize=FONT)
    ax.legend(loc="upper left", fontsize=FONT - 2, framealpha=0.85)

    axl = fig.add_subplot(gs[0, 1])
    g = ep["gamma"]
    t = ep["t"][1:]
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    img = np.array([[g[k, i, j] or g[k, j, i] for k in range(len(g))] for i, j in pairs], float)
    if img.size:
        axl.imshow(img, aspect="auto", cmap="Reds", vmin=0, vmax=1, interpolation="nearest",
                   extent=(t[0] - task.control.dT, t[-1], len(pairs) - 0.5, -0.5))
        axl.set_yticks(range(len(pairs)))
        axl.set_yticklabels([f"{i}-{j}" for i, j in pairs],
                            fontsize=FONT - 3 if n > 5 else FONT - 2)
    axl.set_ylabel("link (agent pair)")
    axl.set_title("active links (red = live)", fontsize=FONT)

    axe = fig.add_subplot(gs[1, 1], sharex=axl)
    e = ep["e"]
    if task.goal.track_yaw:
        axe.plot(ep["t"], np.degrees(e[:, 2]), "k-")
        tol = math.degrees(task.success.yaw_tol or 0)
        if tol:
            axe.axhspan(-tol, tol, color="g", alpha=0.15, label=f"success: within {tol:g} deg")
        axe.set_ylabel("yaw error [deg]")
    else:
        axe.plot(ep["t"], np.hypot(e[:, 0], e[:, 1]), "k-")
        if task.success.position_tol:
            axe.axhline(task.success.position_tol, color="g", ls="--",
                        label=f"success radius {task.success.position_tol:g} m")
        axe.set_ylabel("position error [m]")
    if axe.get_legend_handles_labels()[0]:
        axe.legend(loc="upper right", fontsize=FONT - 2)
    axe.set_xlabel("t [s]")
    axe.grid(True, lw=0.3)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=DPI)
    return fig


def mark_start_end_goal(ax, start, end, goal) -> None:
    """Labelled markers: the payload's start (open circle), end (triangle) and the goal (star)."""
    ax.plot(*start, "o", ms=9, mfc="white", mec="k", mew=2, zorder=9, label="payload start")
    ax.plot(*end, "^", ms=10, color="k", zorder=9, label="payload end")
    ax.plot(*goal, "*", ms=18, color="tab:green", mec="k", mew=0.6, zorder=9, label="goal")
    groups: list[list] = []          # points closer than 5 cm share one label: "start, end"
    for p, text in ((start, "start"), (end, "end"), (goal, "goal")):
        p = np.asarray(p, float)
        for g in groups:
            if np.hypot(*(g[0] - p)) < 0.05:
                g[1].append(text)
                break
        else:
            groups.append([p, [text]])
    for p, texts in groups:
        ax.annotate(" = ".join(texts), p, textcoords="offset points", xytext=(10, -16),
                    fontsize=FONT - 1, zorder=10,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.7))


def estimates(rec: dict, task, path=None, title: Optional[str] = None):
    """Estimated resultant ``N c_i`` against the true ``sum_j`` wrench, per agent, for a record of
    ``etcc evaluate`` (``c [T, N, 3]``, ``f [T, N, 2]``, ``tau [T, N]``, ``gamma [T, N, N]``).
    Rotation (yaw only) lays the agents out on a grid of up to 3 columns so that a 5..8-agent
    figure stays readable; shaded steps: the agent exchanged estimates."""
    c, f, tau, g = rec["c"], rec["f"], rec["tau"], rec["gamma"]
    T, N = c.shape[:2]
    true = np.concatenate([f.sum(1), tau.sum(1)[:, None]], -1)
    yaw_only = bool(task.goal.track_yaw)
    comps = ([(2, "torque T [N m]")] if yaw_only
             else [(0, "F_x [N]"), (1, "F_y [N]"), (2, "T [N m]")])
    t = np.arange(1, T + 1) * task.control.dT
    if yaw_only:
        cols = min(3, N)
        rows = math.ceil(N / cols)
        cells = [(i, 0) for i in range(N)]
    else:
        cols, rows = len(comps), N
        cells = [(i, k) for i in range(N) for k in range(len(comps))]
    fig, axs = plt.subplots(rows, cols, figsize=(4.6 * cols, 2.9 * rows), squeeze=False,
                            sharex=True)
    for i, k in cells:
        ax = axs.flat[i] if yaw_only else axs[i, k]
        ci, lab = comps[k]
        on = g[:, i].any(-1)
        ax.fill_between(t, 0, 1, where=on, color="r", alpha=0.15, lw=0,
                        transform=ax.get_xaxis_transform(), label="exchanging estimates")
        ax.plot(t, true[:, ci], "k-", lw=1.3, label="true resultant")
        ax.plot(t, N * c[:, i, ci], "b-", lw=1.2, label="estimate N c_i")
        own = f[:, i, ci] if ci < 2 else tau[:, i]
        ax.plot(t, N * own, "g:", lw=1.1, label="N x own (no consensus)")
        ax.set_title(f"agent {i}: {lab}" if yaw_only else (lab if i == 0 else ""), fontsize=FONT)
        if not yaw_only and k == 0:
            ax.set_ylabel(f"agent {i}", fontsize=FONT)
        elif yaw_only and i % cols == 0:
            ax.set_ylabel("T [N m]", fontsize=FONT)
        ax.grid(True, lw=0.3)
    for ax in axs.flat[N if yaw_only else rows * cols:]:
        ax.set_visible(False)
    for ax in axs[-1]:
        ax.set_xlabel("t [s]", fontsize=FONT)
    handles, labels = axs.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=FONT - 1, frameon=False,
               bbox_to_anchor=(0.5, -0.01))
    fig.suptitle(title or f"{task.name}: estimated vs true resultant, N = {N}", fontsize=FONT + 1)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    if path is not None:
        fig.savefig(path, dpi=DPI)
    return fig


def robustness(conditions, success: dict, target: Optional[float] = None, path=None,
               title: Optional[str] = None):
    """Grouped bars: ``success[scheme][k]`` (a rate in [0, 1], NaN: not run) for condition
    ``conditions[k]``, one colour per scheme, each bar labelled in percent; ``target`` a dashed
    line. Returns the figure (saved to ``path`` when given)."""
    conditions = list(conditions)
    schemes = list(success)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.6 * len(conditions) + 2), 4.2))
    w = 0.8 / max(1, len(schemes))
    x = np.arange(len(conditions))
    for j, s in enumerate(schemes):
        v = np.asarray(success[s], float) * 100
        bars = ax.bar(x - 0.4 + w * (j + 0.5), np.nan_to_num(v), w, label=s)
        for b, val in zip(bars, v):
            if np.isfinite(val):
                ax.text(b.get_x() + b.get_width() / 2, val + 1, f"{val:.0f}", ha="center",
                        va="bottom", fontsize=FONT - 4)
    if target is not None:
        ax.axhline(100 * target, ls="--", color="k", lw=1,
                   label=f"target {100 * target:.0f} %")
    ax.set_xticks(x, conditions, fontsize=FONT - 2)
    ax.set(ylabel="success [%]", ylim=(0, 122))
    ax.set_title(title or "success under off-nominal payloads", fontsize=FONT)
    ax.legend(fontsize=FONT - 3, loc="upper center", ncol=len(schemes) + 1, framealpha=0.9)
    ax.grid(True, axis="y", lw=0.3)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=DPI)
    return fig
