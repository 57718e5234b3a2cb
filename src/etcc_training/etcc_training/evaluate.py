"""`etcc evaluate`: the paper's metrics for the shipped policies, a report and figures.

    etcc evaluate [--policies policies] [--runs runs] [--out DIR] [--force] [--trials 1000]
                  [--rotation-trials M] [--tasks transport rotation] [--update-manifests]
                  [--variants DIR ...] [--workers 2] [--robustness | --robustness-only]

Output: the full evaluation (default trials, tasks, N and policies) writes to ``results/``; any
other run (fewer trials, one task, ...) to ``out/evaluate/<time>/`` unless ``--out`` says
otherwise. A folder that already holds ``evaluation.md``/``.json`` (the committed report!) is
replaced only with ``--force``. Everything is checked before the first trial; a problem is one
line and exit status 2. A progress line after each job (scheme x N x policy) gives an ETA from
the work done so far (trials x steps x N).

Variants: earlier or alternative training variants (another preset, observation layout or guide)
are kept as policy directories under ``policies/variants/`` and evaluated on the same seeds (the
task's training N only), so that each improvement stands beside the configuration it improves on
in the report's "Variants" table.

Robustness (``--robustness``; ``--robustness-only --merge`` adds it to an existing report
without re-running the rest): the shipped Ours, Full and Nocom policies with one payload
parameter off nominal (``ROBUSTNESS``; issues 10 and 11): transport at N = 2 with payload mass
x0.7 and x1.3 and floor friction x0.6 and x1.3, rotation at N = 3 with bar mass x1.3 and floor
friction x0.6 and x1.25 (``scaled_task``: a mass factor scales mass and moment of inertia, the
friction factor the payload-floor coefficient; randomisation off), on the main table's seeds and
M, each Ours row against its target (>= 90 % transport, >= 85 % rotation).

Uses only the torch-free export (``core.policy.load_policy``): what is evaluated is exactly what
the agent node loads. Trial ``m`` runs on world seed ``10^9 + m`` (``train.EVAL_SEED_BASE``);
training uses world seeds below 10^9 (run seed s: ``s * 10^7 + episode``), so the sets are
disjoint. Every scheme and every N sees the same seeds (paired comparison).

Per trial (docs/method.md, core.metrics):

* ``E``: ``||e(T)||`` at the last step: position [m] for transport, |yaw| [rad] (also in degrees)
  for rotation (Eq. (control) before the mean over trials);
* ``C``: ``sum_k sum_ij gamma_ij(k) dT/dt`` (Eq. (com));
* ``success``: the task file's success criterion at the last step (transport: within 0.1 m;
  rotation: |yaw error| <= 10 deg);
* ``P``: the time after which the success criterion holds until the end (rotation: the paper's
  transport time, |yaw error| <= 10 deg; transport: within 0.1 m); trials that never settle are
  left out of P's mean and counted (``n`` of ``n_total``);
* ``R_c``: the appendix connectivity ratio (rotation, per trial, then averaged).

Schemes: each scheme's own policy (``policies/<task>_<scheme>``); ``random`` runs the ``ours``
policy's control actions with every K-nearest link kept with probability 0.5 (the ``random``
scheme of the env). Rotation: policies trained at N = 5, K = 2 run for N = 3..8.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from etcc_agent.core import metrics
from etcc_agent.core.observation import turn_latch
from etcc_agent.core.policy import PolicyError, load_policy
from etcc_agent.core.task import load_task

from .envs import make_env
from .train import EVAL_SEED_BASE, copy_policy

#: Paper Table III (transport) and Table IV (R_c, rotation); rotation E/P/C are plotted only.
PAPER = {
    "transport": {"full": {"E": 0.05, "C": 400.0}, "nocom": {"E": 0.22, "C": 0.0},
                  "ours": {"E": 0.05, "C": 150.0}},
    "rotation_Rc": {"nocom": 0.0, "etc": 0.0, "random": 0.23, "ours": 0.7},
}


def run_trials(task, policy, scheme: str, n_agents: int, trials: int, batch: int = 100,
               record: int = 0, seed_base: int = EVAL_SEED_BASE):
    """Run ``trials`` episodes; returns (per-trial metric dict, recorded episodes).

    ``record`` > 0 keeps the full time series of the first ``record`` trials (figures).
    """
    T, dT = task.control.steps, task.control.dT
    out = {k: [] for k in ("E", "E_deg", "C", "success", "P", "P_all", "R_c", "messages")}
    recs = []
    done = 0
    env = None
    while done < trials:
        B = min(batch, trials - done)
        if env is None or env.B != B:
            env = make_env(task, n_agents, B, scheme)
        obs = env.reset([seed_base + done + b for b in range(B)])
        g_hist = np.zeros((B, T, n_agents, n_agents), bool)    # gamma(k) of every step
        ok_hist = np.zeros((B, T), bool)
        rec = [] if len(recs) < record else None
        st = env.state()
        # a policy with the turn_latch memory reads each agent's previous executed command,
        # st["u"]: zeros after the reset, then each step's info
        memory = getattr(policy, "memory", False)
        for t in range(T):
            a = (policy.act(obs, st["goal_pos"], st["goal_yaw"], latch=turn_latch(st["u"]))
                 if memory else policy.act(obs, st["goal_pos"], st["goal_yaw"]))
            obs, _, info = env.step(a)
            st = info
            g_hist[:, t] = np.asarray(info["gamma"], bool)
            ok_hist[:, t] = task.success.check(info["e"])
            if rec is not None:
                rec.append({k: np.array(info[k][: record - len(recs)]) for k in
                            ("payload_pos", "payload_yaw", "agent_pos", "goal_pos", "gamma", "c",
                             "f", "tau", "e")} | {"alpha": a[: record - len(recs), :, 2].copy()})
        e_T = info["e"]
        from .train import error_norm
        E = error_norm(task, e_T)
        P = metrics.settle_time(ok_hist, dT)
        Rc = metrics.connectivity_ratio(g_hist)
        out["E"] += E.tolist()
        out["E_deg"] += np.degrees(np.abs(e_T[:, 2])).tolist()
        out["C"] += metrics.comm_cost(g_hist, dT, task.control.dt).tolist()
        out["success"] += ok_hist[:, -1].astype(float).tolist()
        out["P"] += P.tolist()
        out["P_all"] += settle_all(P, T * dT).tolist()
        out["R_c"] += Rc.tolist()
        out["messages"] += metrics.messages(g_hist, env_rounds(task, scheme)).tolist()
        if rec is not None:
            nrec = min(B, record - len(recs))
            for i in range(nrec):
                recs.append({k: np.stack([r[k][i] for r in rec]) for k in rec[0]})
        done += B
    return {k: np.asarray(v) for k, v in out.items()}, recs


def settle_all(P, horizon: float) -> np.ndarray:
    """P over every trial: a trial that never settles (NaN) counts the whole episode,
    ``horizon`` = T dT, a lower bound of its settle time."""
    P = np.asarray(P, dtype=float)
    return np.where(np.isfinite(P), P, float(horizon))


def _job(arg):
    """One (task, scheme, N) evaluation in a worker process; a fourth element ``(field,
    factor)`` runs it on ``scaled_task`` (a robustness condition)."""
    (task_name, scheme, _ps, n, M, rec), pol_path, batch, *cond = arg
    t0 = time.time()
    task = load_task(task_name)
    if cond and cond[0]:
        task = scaled_task(task, *cond[0])
    r, recs = run_trials(task, load_policy(pol_path), scheme, n, M, batch, record=rec)
    return _summ(r), recs, time.time() - t0


def _indexed_job(item):
    """(index, _job(arg)) for a pool's imap_unordered (progress in completion order)."""
    i, arg = item
    return i, _job(arg)


def env_rounds(task, scheme: str) -> int:
    from etcc_agent.core.consensus import rounds_for
    return rounds_for(scheme, task.control.dT, task.control.dt)


def _summ(res: dict) -> dict:
    s = metrics.summarize(res)
    return {k: {kk: (round(vv, 6) if isinstance(vv, float) and math.isfinite(vv) else vv)
                for kk, vv in v.items()} for k, v in s.items()}


# ----------------------------------------------------------------------------------------------
# figures
# ----------------------------------------------------------------------------------------------
def _plt():
    from .curves import pyplot
    return pyplot()


def fig_training(runs: Path, task: str, out: Path, schemes, run_dirs=None) -> str | None:
    """Training curves of each scheme's run: ``run_dirs[scheme]`` (the policy manifest's
    ``training.run_dir``) when that folder still exists, else ``runs/<task>_<scheme>``."""
    from .curves import moving_mean
    plt = _plt()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    any_ = False
    for s in schemes:
        p = runs / f"{task}_{s}" / "progress.csv"
        rd = (run_dirs or {}).get(s)
        if rd and (Path(rd) / "progress.csv").exists():
            p = Path(rd) / "progress.csv"
        if not p.exists():
            continue
        with open(p, newline="") as fh:
            rows = list(csv.DictReader(fh))
        if not rows:
            continue
        any_ = True
        ep = np.array([int(r["episode"]) for r in rows])
        for i, col in enumerate(("reward1", "comm_rate")):
            ax[i].plot(*moving_mean(ep, np.array([float(r[col]) for r in rows])), label=s)
    if not any_:
        plt.close(fig)
        return None
    ax[0].set(xlabel="episode", ylabel="sum_t -||e|| (first reward term)",
              title=f"{task}: training")
    ax[1].set(xlabel="episode", ylabel="communication rate (links / K-nearest links)",
              ylim=(-0.05, 1.05))
    ax[0].legend()
    fig.tight_layout()
    f = out / f"{task}_training.png"
    fig.savefig(f, dpi=130)
    plt.close(fig)
    return f.name


def fig_trajectory(task, rec: dict, out: Path, name: str) -> str:
    """Paths of the payload and the agents, the payload's outline at the start and the end, and
    *when* the agents talked: a red segment joins a pair at every step its link was on, and a
    red dot marks each agent's position at the steps it exchanged estimates (the paper's
    trajectory figures)."""
    plt = _plt()
    from etcc_sim.figures import mark_start_end_goal
    fig, ax = plt.subplots(figsize=(7.5, 7.0))
    pp, ap, g = rec["payload_pos"], rec["agent_pos"], rec["gamma"]
    T, N = ap.shape[:2]
    for t in range(T):
        for i in range(N):
            for j in range(i + 1, N):
                if g[t, i, j] or g[t, j, i]:
                    ax.plot([ap[t, i, 0], ap[t, j, 0]], [ap[t, i, 1], ap[t, j, 1]], "r-",
                            lw=0.5, alpha=0.25)
    verts = np.asarray(task.payload.vertices_array)
    for t, alpha in ((0, 0.15), (T - 1, 0.35)):
        c, s = math.cos(rec["payload_yaw"][t]), math.sin(rec["payload_yaw"][t])
        v = verts @ np.array([[c, s], [-s, c]]) + pp[t]
        ax.fill(v[:, 0], v[:, 1], color="tab:blue", alpha=alpha, ec="k", lw=0.8)
    for i in range(N):
        line, = ax.plot(ap[:, i, 0], ap[:, i, 1], lw=1.4, label=f"agent {i + 1}")
        talk = g[:, i].any(-1) | g[:, :, i].any(-1)
        ax.plot(ap[talk, i, 0], ap[talk, i, 1], "o", ms=3.5, color="r", alpha=0.7,
                label="exchanging estimates" if i == 0 else None)
        ax.plot(*ap[0, i], "s", ms=7, color=line.get_color(), mec="k")
    ax.plot(pp[:, 0], pp[:, 1], "b-", lw=2.2, label="payload centroid")
    mark_start_end_goal(ax, pp[0], pp[-1], rec["goal_pos"][0])
    ax.set_aspect("equal")
    n_talk = int(g.any(-1).any(-1).sum())
    ax.set_title(f"{name}: one trial, links on in {n_talk} of {T} steps (red)", fontsize=12)
    ax.set(xlabel="x [m]", ylabel="y [m]")
    ax.legend(fontsize=9, loc="best", framealpha=0.85)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    f = out / f"{name}_trajectory.png"
    fig.savefig(f, dpi=130)
    plt.close(fig)
    return f.name


def fig_estimates(task, rec: dict, out: Path, name: str) -> str:
    """Estimated resultant (N c_i) vs true resultant (sum_j [f_j, tau_j]) per agent, shaded
    where agent i exchanged estimates (``etcc_sim.figures.estimates``)."""
    plt = _plt()
    from etcc_sim.figures import estimates
    f_ = out / f"{name}_estimates.png"
    fig = estimates(rec, task, path=f_, title=f"{name}: estimated vs true resultant")
    plt.close(fig)
    return f_.name


def fig_scalability(rot: dict, out: Path) -> str:
    plt = _plt()
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.4))
    for s, per_n in rot.items():
        ns = sorted(int(n) for n in per_n)
        E = [per_n[str(n)]["E_deg"]["mean"] for n in ns]
        P = [per_n[str(n)]["P"]["mean"] for n in ns]
        C = [per_n[str(n)]["C"]["mean"] for n in ns]
        ax[0].plot(ns, E, "o-", label=s)
        ax[1].plot(ns, P, "o-", label=s)
        ax[2].plot(ns, C, "o-", label=s)
    ax[0].set(xlabel="N", ylabel="E: |yaw error| at T [deg]")
    ax[1].set(xlabel="N", ylabel="P: time to stay within 10 deg [s]")
    ax[2].set(xlabel="N", ylabel="C (Eq. com)")
    ax[0].legend()
    fig.tight_layout()
    f = out / "rotation_scalability.png"
    fig.savefig(f, dpi=130)
    plt.close(fig)
    return f.name


# ----------------------------------------------------------------------------------------------
def _fmt(m: dict, key: str, scale: float = 1.0, digits: int = 3) -> str:
    v = m.get(key)
    if v is None:           # an evaluation.json written before this metric existed
        return "-"
    if v["n"] == 0:
        return "n/a"
    s = f"{v['mean'] * scale:.{digits}f}"
    if v["n"] < v["n_total"]:
        s += f" ({v['n']}/{v['n_total']})"
    return s


def variant_label(manifest: dict) -> str:
    """What trained a policy, from its manifest's provenance.

    MADDPG (``training.preset``): ``preset, obs <layout>, guide <g>|no guide``, and ``,
    fine-tuned from <sweep>/<run>`` when it started from another policy's actor
    (``config.init_actor``; that policy's manifest says how it was trained). Behaviour cloning
    with DAgger (``training.method: dagger``; its ``preset`` is only the config it was built
    from, not what trained it): ``dagger (teacher <class>), obs <layout>, <layers>x<width>``."""
    tr = manifest.get("training") or {}
    cfg = tr.get("config") or {}
    layout = (manifest.get("observation") or {}).get("name") or cfg.get("obs_layout") or "world"
    if tr.get("method") == "dagger":
        teacher = str((tr.get("teacher") or {}).get("class") or "?").rsplit(".", 1)[-1]
        return f"dagger (teacher {teacher}), obs {layout}, {_net_label(manifest)}"
    guided = (cfg.get("guide_fraction", 0) or 0) > 0 or (cfg.get("guide_all_episodes", 0) or 0) > 0
    g = f"guide {cfg.get('guide', 'pusher')}" if guided else "no guide"
    label = f"{tr.get('preset') or '?'}, obs {layout}, {g}"
    init = cfg.get("init_actor")
    if init:
        parts = Path(str(init)).parts
        parts = parts[:-1] if parts and parts[-1] == "policy" else parts
        label += f", fine-tuned from {'/'.join(parts[-2:])}"
    return label


def _net_label(manifest: dict) -> str:
    """``4x256`` for four hidden layers of 256, ``256-128`` for unequal ones, ``?`` if unknown."""
    hidden = [int(h) for h in (manifest.get("network") or {}).get("hidden") or ()]
    if not hidden:
        return "?"
    if len(set(hidden)) == 1:
        return f"{len(hidden)}x{hidden[0]}"
    return "-".join(map(str, hidden))


def is_paper_preset(prov: dict) -> bool:
    """A policy trained by MADDPG with ``--preset paper`` (a report's provenance entry; entries
    of reports written before ``preset`` was recorded: their label)."""
    if prov.get("method") == "dagger":
        return False
    if "preset" in prov:
        return prov["preset"] == "paper"
    return str(prov.get("variant", "")).startswith("paper,")


def actor_sha(path) -> str:
    """First 12 hex digits of the sha256 of ``actor.npz`` (which weights a row measured)."""
    import hashlib
    try:
        return hashlib.sha256((Path(path) / "actor.npz").read_bytes()).hexdigest()[:12]
    except OSError:
        return "?"


def _prov(pol) -> dict:
    tr = pol.manifest.get("training") or {}
    return {"variant": variant_label(pol.manifest),
            "n_trained": pol.manifest.get("n_agents_trained"),
            "episodes": tr.get("episodes", "?"),
            "wall_min": round(float(tr.get("wall_time_s", 0.0)) / 60, 1),
            "updates": tr.get("gradient_updates", "?"), "run_dir": tr.get("run_dir"),
            "command": tr.get("command", ""), "method": tr.get("method", "maddpg"),
            "preset": tr.get("preset"), "actor_sha256": actor_sha(pol.path)}


# ----------------------------------------------------------------------------------------------
# robustness: the shipped policies under fixed off-nominal payload conditions (issues 10, 11)
# ----------------------------------------------------------------------------------------------
#: Per task: the team size (None: the task's training N), the success Ours must keep under
#: every condition, and the conditions, each one payload parameter times a factor.
ROBUSTNESS = {
    "transport": {"n": None, "target": 0.90,
                  "conditions": (("mass", 0.7), ("mass", 1.3), ("ground_friction", 0.6),
                                 ("ground_friction", 1.3))},
    "rotation": {"n": 3, "target": 0.85,
                 "conditions": (("mass", 1.3), ("ground_friction", 0.6),
                                ("ground_friction", 1.25))},
}
#: Schemes run under every condition: Ours, with Full and Nocom beside it for comparison.
ROBUST_SCHEMES = ("ours", "full", "nocom")
_PAYLOAD_NAME = {"transport": "payload", "rotation": "bar"}


def condition_label(task_name: str, field: str, factor: float) -> str:
    """``payload mass x1.3`` (transport), ``bar mass x1.3`` (rotation), ``floor friction x0.6``."""
    if field == "mass":
        return f"{_PAYLOAD_NAME.get(task_name, 'payload')} mass x{factor:g}"
    if field == "ground_friction":
        return f"floor friction x{factor:g}"
    raise ValueError(f"unknown robustness field {field!r} (mass, ground_friction)")


def scaled_task(task, field: str, factor: float):
    """``task`` with one payload parameter scaled and per-episode randomisation off.

    ``mass``: the payload's mass and moment of inertia together (the same shape, denser: the
    physics' friction limits ``mu m g`` follow the mass). ``ground_friction``: the payload-floor
    Coulomb coefficient (linear and torsional limit alike, ``etcc_sim.physics.World``)."""
    condition_label("", field, factor)          # the field's check
    if not factor > 0:
        raise ValueError(f"robustness factor must be positive, got {factor!r}")
    return task.with_payload_scaled(field, factor).with_randomization(False)


def robustness_jobs(tasks, pols: dict, Mt: int, Mr: int) -> list:
    """``[((task, scheme, scheme, N, M, 0), (field, factor))]``: every condition of ROBUSTNESS
    for each task in ``tasks`` and each of ROBUST_SCHEMES that has a shipped policy."""
    out = []
    for t in tasks:
        spec = ROBUSTNESS[t]
        n = spec["n"] or load_task(t).team.n_default
        M = Mt if t == "transport" else Mr
        for cond in spec["conditions"]:
            out += [((t, s, s, n, M, 0), tuple(cond)) for s in ROBUST_SCHEMES if (t, s) in pols]
    return out


def robustness_section(rjobs, outs, pols, meta: dict) -> dict:
    """``{task: {n, trials, target, command, time, git_commit, actors, conditions: {label:
    {field, factor, results: {scheme: summary}}}}}`` from the finished robustness jobs."""
    rob: dict = {}
    for (job, (field, factor)), (summ, _recs, secs) in zip(rjobs, outs):
        t, s, _ps, n, M, _rec = job
        r = rob.setdefault(t, dict(meta, n=n, trials=M, target=ROBUSTNESS[t]["target"],
                                   actors={}, conditions={}, job_seconds=0.0))
        r["job_seconds"] = round(r["job_seconds"] + secs, 1)
        r["actors"][s] = actor_sha(pols[(t, s)].path)
        c = r["conditions"].setdefault(condition_label(t, field, factor),
                                       {"field": field, "factor": factor, "results": {}})
        c["results"][s] = summ
    return rob


def _robust_lines(report: dict) -> list[str]:
    """The report's "Robustness" section (markdown lines)."""
    rob = report.get("robustness") or {}
    if not rob:
        return []
    L = ["## Robustness (payload parameters off nominal)", "",
         "The shipped policies with one payload parameter scaled and everything else as in the "
         "task file (randomisation off), on the main table's world seeds (10^9 + m): a mass "
         "factor scales the payload's mass and moment of inertia together (the same shape, "
         "denser), a floor friction factor the payload-floor Coulomb coefficient. Targets "
         "(issues 10 and 11): Ours keeps >= 90 % success in transport (N = 2) and >= 85 % in "
         "rotation at N = 3 under every condition; Full and Nocom are shown beside it. "
         "`nominal` repeats the main table's row.", "",
         "| task | N | condition | scheme | success | E | C | P [s] | target (Ours) |",
         "|---|---|---|---|---|---|---|---|---|"]
    for t, r in rob.items():
        ek, dg, unit = ("E", 3, "m") if t == "transport" else ("E_deg", 1, "deg")
        nominal = report.get(t, {})
        rows = [("nominal", {s: (nominal.get(s) if t == "transport" else
                                 (nominal.get(s) or {}).get(str(r["n"]))) for s in ROBUST_SCHEMES})]
        rows += [(lab, c["results"]) for lab, c in r["conditions"].items()]
        for lab, res in rows:
            for s in ROBUST_SCHEMES:
                m = res.get(s)
                if not m:
                    continue
                tgt = "-"
                if s == "ours" and lab != "nominal":
                    S = m["success"]["mean"]
                    tgt = f">= {100 * r['target']:.0f} %: " + (
                        "met" if S >= r["target"] else
                        f"missed by {100 * (r['target'] - S):.1f} points")
                L.append(f"| {t} | {r['n']} | {lab} | {s} | {_fmt(m, 'success')} | "
                         f"{_fmt(m, ek, digits=dg)} {unit} | {_fmt(m, 'C', digits=0)} | "
                         f"{_fmt(m, 'P', digits=2)} | {tgt} |")
    L.append("")
    for t, r in rob.items():
        secs = f"; its jobs took {r['job_seconds']:.0f} s" if "job_seconds" in r else ""
        L.append(f"- {t}: M = {r['trials']} per scheme and condition, by `{r['command']}` at "
                 f"{r['time']} (git {r['git_commit']}){secs}.")
        for s, sha in r.get("actors", {}).items():
            pv = report.get("provenance", {}).get(f"{t}_{s}") or {}
            if pv.get("actor_sha256") not in (None, "?", sha):
                L.append(f"  - {t}_{s}: these rows measured actor {sha}, the main table "
                         f"{pv['actor_sha256']} (the policy changed in between).")
    return L + [""]


def fig_robustness(report: dict, task_name: str, out: Path) -> str:
    """Success of each scheme at nominal (the main table, when there) and under each condition
    (``etcc_sim.figures.robustness``), Ours' target dashed."""
    plt = _plt()
    from etcc_sim.figures import robustness
    r = report["robustness"][task_name]
    nominal = report.get(task_name) or {}
    if task_name != "transport":
        nominal = {s: v.get(str(r["n"])) for s, v in nominal.items()}
    labels = ["nominal"] + list(r["conditions"])
    succ = {}
    for s in ROBUST_SCHEMES:
        vals = [((nominal.get(s) or {}).get("success") or {}).get("mean", math.nan)]
        vals += [(c["results"].get(s) or {}).get("success", {}).get("mean", math.nan)
                 for c in r["conditions"].values()]
        if any(math.isfinite(v) for v in vals):
            succ[s] = vals
    f = out / f"{task_name}_robustness.png"
    fig = robustness(labels, succ, r["target"], path=f,
                     title=f"{task_name} (N = {r['n']}, M = {r['trials']}): success off nominal")
    plt.close(fig)
    return f.name


def _robust_targets(report: dict) -> list[str]:
    lines = []
    for t, r in (report.get("robustness") or {}).items():
        for lab, c in r["conditions"].items():
            m = c["results"].get("ours")
            if m:
                S = m["success"]["mean"]
                lines.append(f"- {t} N={r['n']} Ours >= {100 * r['target']:.0f} % with {lab}: "
                             f"{100 * S:.1f} % -> " + ("met" if S >= r["target"] else
                                                       f"missed by {100 * (r['target'] - S):.1f} "
                                                       "points"))
    return lines


def _targets(report: dict) -> list[str]:
    """The targets of docs/training.md, each met or missed and by how much."""
    lines = []
    tr = report.get("transport", {})
    if "ours" in tr:
        o = tr["ours"]
        E, S, C = o["E"]["mean"], o["success"]["mean"], o["C"]["mean"]
        lines.append(f"- transport Ours E <= 0.05 m: E = {E:.3f} m -> "
                     + ("met" if E <= 0.05 else f"missed by {E - 0.05:.3f} m"))
        lines.append(f"- transport Ours success >= 95 %: {100 * S:.1f} % -> "
                     + ("met" if S >= 0.95 else f"missed by {100 * (0.95 - S):.1f} points"))
        if "full" in tr:
            Cf = tr["full"]["C"]["mean"]
            lines.append(f"- transport Ours C <= 0.4 x Full: {C:.0f} vs 0.4 x {Cf:.0f} = "
                         f"{0.4 * Cf:.0f} -> " + ("met" if C <= 0.4 * Cf else
                                                  f"missed by {C - 0.4 * Cf:.0f}"))
        if "nocom" in tr:
            En = tr["nocom"]["E"]["mean"]
            lines.append(f"- transport Nocom clearly worse than Ours: E {En:.3f} m vs {E:.3f} m -> "
                         + ("met" if En > 1.5 * E and En - E > 0.02 else "not met"))
    rot = report.get("rotation", {})
    if "ours" in rot:
        for n, m in sorted(rot["ours"].items(), key=lambda kv: int(kv[0])):
            S = m["success"]["mean"]
            line = f"- rotation N={n} Ours within 10 deg in >= 90 %: {100 * S:.1f} % -> " + (
                "met" if S >= 0.9 else f"missed by {100 * (0.9 - S):.1f} points")
            if "full" in rot and n in rot["full"]:
                C, Cf = m["C"]["mean"], rot["full"][n]["C"]["mean"]
                line += (f"; C <= 0.5 x Full: {C:.0f} vs 0.5 x {Cf:.0f} = {0.5 * Cf:.0f} -> "
                         + ("met" if C <= 0.5 * Cf else "missed"))
            lines.append(line)
        lines += _rotation_order_targets(rot)
    return lines


def _get(rot: dict, scheme: str, n: str, key: str):
    m = rot.get(scheme, {}).get(n, {}).get(key)
    return m.get("mean") if isinstance(m, dict) else None


def _diff_se(rot: dict, a: str, b: str, n: str, key: str):
    """Standard error of the difference of two schemes' means of ``key`` at N = ``n``, as if their
    trials were independent (they share the worlds, so a paired one is smaller); None without
    each one's std and n."""
    ma, mb = (rot.get(s, {}).get(n, {}).get(key) for s in (a, b))
    if not all(isinstance(m, dict) and m.get("std") is not None and (m.get("n") or 0) > 1
               for m in (ma, mb)):
        return None
    return float(np.hypot(ma["std"] / np.sqrt(ma["n"]), mb["std"] / np.sqrt(mb["n"])))


def _rotation_order_targets(rot: dict) -> list[str]:
    """Issue 11's orderings against ETC and Nocom, per N: R_c at N = 5, Nocom at N = 3, ETC's C
    below Ours' (by Eq. (C) and by what is sent) and Full's and Ours' P shorter than ETC's (over
    the settled trials and over all; with the difference and its standard error where the
    summaries carry std and n: a verdict inside one or two of them is noise)."""
    lines = []
    rc = _get(rot, "ours", "5", "R_c")
    if rc is not None:
        lines.append(f"- rotation N=5 Ours R_c >= 0.5: {rc:.2f} -> "
                     + ("met" if rc >= 0.5 else "missed"))
    so, sn = _get(rot, "ours", "3", "success"), _get(rot, "nocom", "3", "success")
    if so is not None and sn is not None:
        d = 100 * (so - sn)
        lines.append(f"- rotation N=3 Nocom >= 10 points below Ours: {100 * sn:.1f} vs "
                     f"{100 * so:.1f} % ({d:.1f} points) -> " + ("met" if d >= 10 else "missed"))
    ns = sorted(set(rot.get("ours", {})) & set(rot.get("etc", {})), key=int)
    for n in ns:
        parts = []
        for key, what in (("C", "Eq. (C)"), ("messages", "sent")):
            e, o = _get(rot, "etc", n, key), _get(rot, "ours", n, key)
            if e is not None and o is not None:
                parts.append(f"{what} {e:.0f} vs {o:.0f} "
                             + ("(below)" if e < o else "(NOT below)"))
        if parts:
            lines.append(f"- rotation N={n} ETC's C below Ours': " + "; ".join(parts))
        parts = []
        for key, what in (("P", "settled trials"), ("P_all", "all trials")):
            e = _get(rot, "etc", n, key)
            if e is None:
                continue
            cmp = []
            for s in ("full", "ours"):
                v = _get(rot, s, n, key)
                if v is not None:
                    verdict = "shorter" if v < e else "NOT shorter"
                    se = _diff_se(rot, "etc", s, n, key)
                    cmp.append(f"{s} {v:.2f} ({verdict}" + ("" if se is None else
                               f", ETC - {s} {e - v:+.2f} +- {se:.2f} s") + ")")
            parts.append(f"{what}: ETC {e:.2f} s, " + ", ".join(cmp))
        if parts:
            lines.append(f"- rotation N={n} Full's and Ours' P shorter than ETC's: "
                         + "; ".join(parts))
    return lines


def _paper_rows(report: dict, task: str) -> list:
    """``[(name, variant entry)]``: the variants of ``task`` trained with ``--preset paper``."""
    return [(n, v) for n, v in (report.get("variants") or {}).items()
            if v.get("task") == task and is_paper_preset(v)]


def _transport_lines(report: dict) -> list[str]:
    L = ["## Transport (N = 2, K = 1)", "",
         "| scheme | episodes trained | E [m] | C | success | P [s] | paper E | paper C |",
         "|---|---|---|---|---|---|---|---|"]
    for s, m in report["transport"].items():
        pe = PAPER["transport"].get(s, {})
        L.append(f"| {s} | {report['trained'].get('transport_' + s, '?')} | {_fmt(m, 'E')} | "
                 f"{_fmt(m, 'C', digits=0)} | {_fmt(m, 'success')} | {_fmt(m, 'P', digits=2)} "
                 f"| {pe.get('E', '-')} | {pe.get('C', '-')} |")
    paper = _paper_rows(report, "transport")
    for name, v in paper:
        m, pe = v["summary"], PAPER["transport"].get(v["scheme"], {})
        L.append(f"| {v['scheme']}, paper preset (`variants/{name}`) | {v['episodes']} | "
                 f"{_fmt(m, 'E')} | {_fmt(m, 'C', digits=0)} | {_fmt(m, 'success')} | "
                 f"{_fmt(m, 'P', digits=2)} | {pe.get('E', '-')} | {pe.get('C', '-')} |")
    L.append("")
    L.append(_paper_note(report, "transport", paper))
    return L + [""]


def _paper_note(report: dict, task: str, paper: list) -> str:
    what = "shipped policies (how each was trained: the Policies table)"
    if paper:
        names = ", ".join(f"`variants/{n}`" for n, _ in paper)
        return (f"Rows named by scheme are the {what}. The paper-preset row(s) ({names}) are "
                "MADDPG from the reward alone with `etcc train --preset paper` (the paper's "
                "hyper-parameters), on the same seeds; the exact command is in the manifest.")
    return (f"Rows are the {what}. No {task} policy trained with `etcc train --preset paper` "
            "is among the evaluated variants (the default ones: `policies/variants/`), so this "
            "table has no paper-preset row.")


def _rotation_lines(report: dict) -> list[str]:
    L = ["## Rotation (trained N = 5, K = 2; run at N = 3..8)", "",
         "E = |yaw error| at T [deg]; success = within 10 deg at T; P = time after which the "
         "yaw error stays within 10 deg (trials that never settle left out, counted as "
         "n/total); P all = the same over every trial, one that never settles counted as the "
         "whole episode (20 s; the paper's P is 'the average time ... for 1000 trials'); C = "
         "Eq. (com), which counts dT/dt messages per live link and period for every scheme; "
         "sent = the estimates actually sent (metrics.messages: ETC sends one per live link and "
         "period, so its C is dT/dt = 5 times what it sends); R_c = appendix connectivity "
         "ratio. The paper plots these (no table) except R_c.", "",
         "| scheme | N | E [deg] | success | P [s] | P all [s] | C | sent | R_c |",
         "|---|---|---|---|---|---|---|---|---|"]
    for s, per_n in report["rotation"].items():
        for n, m in sorted(per_n.items(), key=lambda kv: int(kv[0])):
            L.append(f"| {s} | {n} | {_fmt(m, 'E_deg', digits=1)} | {_fmt(m, 'success')} | "
                     f"{_fmt(m, 'P', digits=2)} | {_fmt(m, 'P_all', digits=2)} | "
                     f"{_fmt(m, 'C', digits=0)} | {_fmt(m, 'messages', digits=0)} | "
                     f"{_fmt(m, 'R_c', digits=2)} |")
    paper = _paper_rows(report, "rotation")
    for name, v in paper:
        m = v["summary"]
        L.append(f"| {v['scheme']}, paper preset (`variants/{name}`) | {v.get('n_trained')} | "
                 f"{_fmt(m, 'E_deg', digits=1)} | {_fmt(m, 'success')} | "
                 f"{_fmt(m, 'P', digits=2)} | {_fmt(m, 'C', digits=0)} | "
                 f"{_fmt(m, 'R_c', digits=2)} |")
    L += ["", _paper_note(report, "rotation", paper), "",
          "R_c at N = 5 beside the paper's Table IV:", "",
          "| scheme | R_c (ours, N=5) | paper |", "|---|---|---|"]
    for s in ("nocom", "etc", "random", "ours"):
        if s in report["rotation"] and "5" in report["rotation"][s]:
            L.append(f"| {s} | {_fmt(report['rotation'][s]['5'], 'R_c', digits=2)} | "
                     f"{PAPER['rotation_Rc'][s]} |")
    return L + [""]


def _variant_lines(report: dict) -> list[str]:
    L = ["## Variants", "",
         "Each training variant on the same seeds at the task's training N (transport N = 2; "
         "rotation N = 5), beside the shipped policy of the same task and scheme. E: metres "
         "(transport), degrees (rotation).", "",
         "| policy | task | scheme | variant | episodes | wall [min] | E | success | C |",
         "|---|---|---|---|---|---|---|---|---|"]
    rows = [(v["task"], v["scheme"], f"variants/{name}", v)
            for name, v in report["variants"].items()]
    for key, pv in report.get("provenance", {}).items():
        t, sch = key.split("_", 1)
        if any(r[0] == t and r[1] == sch for r in rows):
            nd = str(pv.get("n_trained") or load_task(t).team.n_default)
            m = report.get(t, {}).get(sch)
            m = m if t == "transport" else (m or {}).get(nd)
            if m:
                rows.append((t, sch, f"{key} (shipped)", dict(pv, summary=m)))
    for t, sch, name, v in sorted(rows, key=lambda r: (r[0], r[1], r[2])):
        m = v["summary"]
        ek, dg = ("E", 3) if t == "transport" else ("E_deg", 1)
        L.append(f"| {name} | {t} | {sch} | {v['variant']} | {v['episodes']} | "
                 f"{v['wall_min']} | {_fmt(m, ek, digits=dg)} | {_fmt(m, 'success')} | "
                 f"{_fmt(m, 'C', digits=0)} |")
    return L + [""]


def _provenance_lines(report: dict) -> list[str]:
    L = ["## Policies", "", "| policy | variant | episodes | gradient updates | wall [min] |",
         "|---|---|---|---|---|"]
    for key, pv in report["provenance"].items():
        L.append(f"| {key} | {pv['variant']} | {pv['episodes']} | {pv['updates']} | "
                 f"{pv['wall_min']} |")
    return L + ["", "The exact training command of each is in its `manifest.yaml` "
                "(`training.command`).", ""]


def _spread_lines(report: dict) -> list[str]:
    L = ["## Spread over training seeds", "",
         "Every finished seed of the sweep(s), each at its training N on the same world seeds "
         "(M per seed below); success and E per seed, their mean +- standard deviation and "
         "range, and the seed shipped: the median by validation (run seed 99's range, never "
         "these seeds), not the best.", "",
         "| task | scheme | seeds | M per seed | success per seed | success mean +- sd [min, max] "
         "| E mean +- sd | C mean | median seed (shipped?) |",
         "|---|---|---|---|---|---|---|---|---|"]
    for key, sp in report["seeds_spread"].items():
        t, sch = key.split("/", 1)
        unit = "m" if t == "transport" else "deg"
        per = ", ".join(f"{100 * x:.1f}" for x in sp["success"])
        L.append(f"| {t} | {sch} | {sp['n_seeds']} | {sp['trials']} | {per} % | "
                 f"{100 * sp['success_mean']:.1f} +- {100 * sp['success_sd']:.1f} % "
                 f"[{100 * min(sp['success']):.1f}, {100 * max(sp['success']):.1f}] | "
                 f"{sp['E_mean']:.3f} +- {sp['E_sd']:.3f} {unit} | {sp['C_mean']:.0f} | "
                 f"{sp['median_run']} ({'yes' if sp['shipped_is_median'] else 'no'}) |")
    return L + [""]


def write_report(report: dict, out: Path) -> Path:
    tr = report.get("trials") or {}
    L = ["# etcc evaluation report", "",
         f"Generated by `{report['command']}` at {report['time']} (git {report['git_commit']}).",
         f"Trials: transport M = {tr.get('transport', '?')}, rotation M = "
         f"{tr.get('rotation', '?')} per scheme and N; world seeds {EVAL_SEED_BASE} + m "
         "(training uses seeds below 10^9). Policies: the torch-free exports in "
         f"`{report.get('policies', 'policies')}`.", ""]
    for k, e in (report.get("earlier") or {}).items():
        if e and e.get("command") and e.get("command") != report["command"]:
            L += [f"The {k} results were kept from `{e['command']}` at {e.get('time')} "
                  f"(git {e.get('git_commit')}).", ""]
    sections = (("transport", _transport_lines), ("rotation", _rotation_lines),
                ("robustness", _robust_lines), ("variants", _variant_lines),
                ("provenance", _provenance_lines), ("seeds_spread", _spread_lines))
    for key, fn in sections:
        if report.get(key):
            L += fn(report)
    L += ["## Targets", ""] + _targets(report) + _robust_targets(report) + [""]
    if report.get("figures"):
        L += ["## Figures", ""] + [f"![{f}]({f})" for f in report["figures"]] + [""]
    p = out / "evaluation.md"
    p.write_text("\n".join(L))
    return p


def sweep_seed_sets(sweeps, tasks) -> dict:
    """``{(task, scheme): {"dirs": [policy dirs], "median": policy dir}}`` of the sweep folders
    (``training.sweep.seed_policies``; median by validation, ``sweep.median_seed``)."""
    from .sweep import median_seed, seed_policies, sweep_spec
    sets: dict = {}
    for spec in sweeps:
        sd, only = sweep_spec(spec)
        if not sd.is_dir():
            raise UsageError(f"--sweep {spec}: no such directory {sd}")
        try:
            found = seed_policies(sd)
        except (ValueError, OSError) as e:
            raise UsageError(f"--sweep {spec}: {e}") from None
        for (t, s), dirs in found.items():
            if t in tasks and (only is None or s in only):
                sets.setdefault((t, s), {"dirs": []})["dirs"] += list(dirs)
    for key, info in sets.items():
        try:
            info["median"] = median_seed(info["dirs"])
        except ValueError as e:
            raise UsageError(f"--sweep: {key[0]}/{key[1]}: {e}") from None
    return sets


def _same_actor(a: Path, b: Path) -> bool:
    import hashlib
    try:
        return (hashlib.sha256((a / "actor.npz").read_bytes()).digest()
                == hashlib.sha256((b / "actor.npz").read_bytes()).digest())
    except OSError:
        return False


def seed_spread(seed_sets: dict, pol_dir: Path, trials: int) -> dict:
    """Per (task, scheme): success/E/C of every seed, mean, sd, range, the median seed."""
    out = {}
    for (t, s), info in seed_sets.items():
        res = [info["results"][str(d)] for d in info["dirs"] if str(d) in info.get("results", {})]
        if not res:
            continue
        ek = "E" if t == "transport" else "E_deg"
        succ = np.array([r["success"]["mean"] for r in res])
        E = np.array([r[ek]["mean"] for r in res])
        C = np.array([r["C"]["mean"] for r in res])
        out[f"{t}/{s}"] = {
            "n_seeds": len(res), "trials": trials, "runs": [d.parent.name for d in info["dirs"]],
            "success": succ.tolist(), "success_mean": float(succ.mean()),
            "success_sd": float(succ.std(ddof=1)) if len(succ) > 1 else 0.0,
            "E": E.tolist(), "E_mean": float(E.mean()),
            "E_sd": float(E.std(ddof=1)) if len(E) > 1 else 0.0, "C_mean": float(C.mean()),
            "median_run": Path(info["median"]).parent.name,
            "shipped_is_median": _same_actor(Path(info["median"]), pol_dir / f"{t}_{s}")}
    return out


DEFAULT_TRIALS = 1000
DEFAULT_NS = (3, 4, 5, 6, 7, 8)
TASKS = ("transport", "rotation")


class UsageError(Exception):
    """A wrong invocation: one line naming the thing and the problem (exit 2)."""


def default_out(a, root: Path = Path(".")) -> Path:
    """``results/`` for the full evaluation (default trials, tasks, N and policies), which is what
    results/ holds; any other run goes to ``out/evaluate/<time>/`` so that it never lands on the
    committed report by accident."""
    full = (a.trials == DEFAULT_TRIALS and a.rotation_trials in (None, DEFAULT_TRIALS)
            and sorted(a.tasks) == sorted(TASKS) and tuple(a.ns) == DEFAULT_NS
            and a.policies == "policies" and a.variants is None
            and not getattr(a, "robustness_only", False))
    return root / "results" if full else root / "out" / "evaluate" / time.strftime("%Y%m%d-%H%M%S")


def job_work(job) -> float:
    """Relative cost of one (task, scheme, policy scheme, N, M, record) job: M x steps x N."""
    task_name, _s, _ps, n, M, _rec = job
    return float(M) * load_task(task_name).control.steps * n


def _fmt_s(s: float) -> str:
    return f"{s / 60:.1f} min" if s >= 90 else f"{s:.0f} s"


class JobProgress:
    """One line per finished job: its time, the elapsed time and an ETA from the work done so far
    (work of a job = trials x steps x N, so a rotation N = 8 job counts 4x a transport job)."""

    def __init__(self, works, labels, workers: int, out=None):
        self.works, self.labels, self.out = list(works), list(labels), out or sys.stdout
        self.total, self.done_work, self.done = float(sum(self.works)) or 1.0, 0.0, 0
        self.t0, self.workers = time.time(), workers

    def start_line(self) -> str:
        return (f"etcc evaluate: {len(self.works)} jobs (scheme x N x policy) on {self.workers} "
                f"worker(s); a progress line after each job, the ETA from the work done so far")

    def finished(self, i: int, secs: float) -> str:
        self.done += 1
        self.done_work += self.works[i]
        el = time.time() - self.t0
        left = el / self.done_work * (self.total - self.done_work) if self.done_work else math.inf
        eta = "done" if self.done == len(self.works) else f"ETA {_fmt_s(left)}"
        line = (f"[{self.done:>{len(str(len(self.works)))}}/{len(self.works)}] {self.labels[i]}: "
                f"{secs:.0f} s; {_fmt_s(el)} elapsed, {100 * self.done_work / self.total:.0f} % "
                f"of the work, {eta}")
        print(line, file=self.out, flush=True)
        return line


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        return _main(argv)
    except UsageError as e:
        print(f"etcc evaluate: error: {e}", file=sys.stderr)
        return 2


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="etcc evaluate", description=__doc__.split("\n")[0])
    ap.add_argument("--policies", default="policies")
    ap.add_argument("--runs", default="runs", help="training run folders (for training curves)")
    ap.add_argument("--out", help="report folder (default: results/ for the full evaluation, "
                                  "out/evaluate/<time>/ for any other; a report there needs "
                                  "--force)")
    ap.add_argument("--force", action="store_true",
                    help="replace the evaluation.md/.json (and figures) already in --out")
    ap.add_argument("--trials", type=int, default=DEFAULT_TRIALS, help="M per scheme (paper: 1000)")
    ap.add_argument("--rotation-trials", type=int, help="M per scheme and N (default --trials)")
    ap.add_argument("--tasks", nargs="+", default=list(TASKS), metavar="TASK",
                    help="transport and/or rotation (default both)")
    ap.add_argument("--ns", nargs="+", type=int, default=list(DEFAULT_NS),
                    help="rotation team sizes (default 3..8)")
    ap.add_argument("--batch", type=int, default=100, help="worlds stepped together")
    ap.add_argument("--merge", action="store_true",
                    help="keep from OUT/evaluation.json what this run does not evaluate (the "
                         "other task's tables; with --robustness-only everything but the "
                         "robustness rows of --tasks)")
    ap.add_argument("--workers", type=int, default=1, help="processes (one job per scheme and N)")
    ap.add_argument("--variants", nargs="*", metavar="DIR",
                    help="extra policy directories to compare (default: POLICIES/variants/*)")
    ap.add_argument("--update-manifests", action="store_true",
                    help="write the figures into each evaluated policy's manifest.yaml")
    ap.add_argument("--sweep", action="append", default=[], metavar="DIR[:SCHEMES]",
                    help="a sweep folder (etcc sweep): every finished seed's policy is evaluated "
                         "at the training N and the report gives the spread over seeds and the "
                         "median seed by validation (repeatable; DIR:ours or DIR:full,nocom takes "
                         "only those schemes' runs from DIR)")
    ap.add_argument("--seed-trials", type=int, default=500,
                    help="M per seed policy of --sweep (default 500)")
    ap.add_argument("--ship-median", action="store_true",
                    help="copy each (task, scheme)'s median seed of --sweep into POLICIES/"
                         "<task>_<scheme> (replacing what is there) before evaluating")
    ap.add_argument("--robustness", action="store_true",
                    help="also run the Robustness table: the shipped ours/full/nocom policies "
                         "under fixed off-nominal payloads on the same seeds and M (transport "
                         "N = 2: payload mass x0.7, x1.3, floor friction x0.6, x1.3; rotation "
                         "N = 3: bar mass x1.3, floor friction x0.6, x1.25)")
    ap.add_argument("--robustness-only", action="store_true",
                    help="run only the Robustness table (no main table, variants or seeds); "
                         "with --merge it is added to the report already in --out")
    return ap


def _check_args(a) -> None:
    bad = [t for t in a.tasks if t not in TASKS]
    if bad:
        raise UsageError(f"--tasks {' '.join(bad)}: unknown task (known: {', '.join(TASKS)})")
    a.tasks = list(dict.fromkeys(a.tasks))
    for name in ("trials", "rotation_trials", "batch", "workers", "seed_trials"):
        v = getattr(a, name)
        if v is not None and v < 1:
            raise UsageError(f"--{name.replace('_', '-')} {v}: must be at least 1")
    if "rotation" in a.tasks and not a.robustness_only:
        team = load_task("rotation").team
        out_of = [n for n in a.ns if not team.n_min <= n <= team.n_max]
        if out_of:
            raise UsageError(f"--ns {' '.join(map(str, out_of))}: outside rotation's "
                             f"{team.n_min}..{team.n_max}")
    if not Path(a.policies).is_dir():
        raise UsageError(f"--policies {a.policies}: no such directory")
    if a.ship_median and not a.sweep:
        raise UsageError("--ship-median needs --sweep DIR")
    if a.robustness_only and (a.sweep or a.variants or a.update_manifests):
        raise UsageError("--robustness-only runs the robustness rows alone: drop --sweep, "
                         "--variants and --update-manifests")
    a.robustness = a.robustness or a.robustness_only
    a.main_tasks = [] if a.robustness_only else list(a.tasks)
    for v in a.variants or ():
        if not Path(v).is_dir():
            raise UsageError(f"--variants {v}: no such directory")


def _load_shipped(tasks, pol_dir: Path, report: dict) -> dict:
    """``{(task, scheme): Policy}`` of ``pol_dir/<task>_<scheme>``; fills the report's
    ``trained`` and ``provenance``."""
    pols = {}
    for task_name in tasks:
        for s in ("ours", "full", "nocom", "etc"):
            d = pol_dir / f"{task_name}_{s}"
            if d.is_dir():
                try:
                    pols[(task_name, s)] = load_policy(d)
                except PolicyError as exc:
                    print(f"etcc evaluate: warning: skipping {d}: {exc}", file=sys.stderr)
                    continue
                tr = pols[(task_name, s)].manifest.get("training", {})
                report["trained"][f"{task_name}_{s}"] = tr.get("episodes", "?")
                report["provenance"][f"{task_name}_{s}"] = _prov(pols[(task_name, s)])
    return pols


def _load_variants(a, pol_dir: Path) -> dict:
    if a.robustness_only:
        return {}
    var_dirs = ([Path(v) for v in a.variants] if a.variants is not None else
                sorted(d for d in (pol_dir / "variants").glob("*") if d.is_dir()))
    variants = {}
    for d in var_dirs:
        try:
            vp = load_policy(d)
        except PolicyError as exc:
            if a.variants is not None:      # named on the command line: an error
                raise UsageError(f"--variants {d}: {' '.join(str(exc).split())}") from None
            print(f"etcc evaluate: warning: skipping variant {d}: {exc}", file=sys.stderr)
            continue
        if vp.task in a.tasks:
            name = variant_name(d)
            if name in variants:
                raise UsageError(f"--variants {d}: a second variant named {name!r} (the "
                                 "report keys variants by their directory name)")
            variants[name] = vp
    return variants


def variant_name(d: Path) -> str:
    """A variant's name in the report: its directory's, or for a run's or a sweep export's
    ``RUN/policy`` the run's (``transport_ours_s0``, not ``policy``)."""
    d = Path(d)
    return d.parent.name if d.name == "policy" and d.parent.name else d.name


def _main_jobs(a, pols: dict, Mt: int, Mr: int) -> list:
    """(task, scheme, policy scheme, N, M, record) of the main tables."""
    jobs = []
    if "transport" in a.main_tasks:
        nd = load_task("transport").team.n_default
        jobs += [("transport", s, s, nd, Mt, int(s == "ours")) for s in ("full", "nocom", "ours")
                 if ("transport", s) in pols]
    if "rotation" in a.main_tasks:
        nd = load_task("rotation").team.n_default
        for s in ("full", "nocom", "etc", "ours", "random"):
            ps = "ours" if s == "random" else s
            if ("rotation", ps) in pols:
                jobs += [("rotation", s, ps, n, Mr, int(s == "ours" and n == nd)) for n in a.ns]
    return jobs


def _run_jobs(args, labels, workers: int) -> list:
    prog = JobProgress([job_work(x[0]) for x in args], labels, workers)
    print(prog.start_line(), flush=True)
    outs = [None] * len(args)
    if workers > 1:
        import multiprocessing as mp
        with mp.get_context("fork").Pool(workers) as pool:
            for i, res in pool.imap_unordered(_indexed_job, list(enumerate(args))):
                outs[i] = res
                prog.finished(i, res[2])
    else:
        for i, x in enumerate(args):
            outs[i] = _job(x)
            prog.finished(i, outs[i][2])
    return outs


def _record_main(report: dict, jobs, outs, out: Path) -> None:
    for (task_name, s, ps, n, M, rec), (summ, recs, secs) in zip(jobs, outs):
        task = load_task(task_name)
        if task_name == "transport":
            report.setdefault("transport", {})[s] = summ
            print(f"transport {s}: E={summ['E']['mean']:.3f} m C={summ['C']['mean']:.0f} "
                  f"success={100 * summ['success']['mean']:.1f} % ({secs:.0f} s)")
        else:
            report.setdefault("rotation", {}).setdefault(s, {})[str(n)] = summ
            print(f"rotation {s} N={n}: E={summ['E_deg']['mean']:.1f} deg "
                  f"success={100 * summ['success']['mean']:.1f} % C={summ['C']['mean']:.0f} "
                  f"({secs:.0f} s)")
        if recs:
            report["figures"].append(fig_trajectory(task, recs[0], out, f"{task_name}_ours"))
            report["figures"].append(fig_estimates(task, recs[0], out, f"{task_name}_ours"))


def _record_variants(report: dict, variants: dict, vjobs, outs) -> None:
    for name, (summ, _recs, secs) in zip(vjobs, outs):
        vp = variants[name]
        report.setdefault("variants", {})[name] = dict(_prov(vp), task=vp.task, scheme=vp.scheme,
                                                       summary=summ)
        ek, unit = ("E", "m") if vp.task == "transport" else ("E_deg", "deg")
        print(f"variant {name}: E={summ[ek]['mean']:.3f} {unit} success="
              f"{100 * summ['success']['mean']:.1f} % C={summ['C']['mean']:.0f} ({secs:.0f} s)")


def _figures_after(report: dict, a, out: Path) -> None:
    if report.get("rotation"):
        report["figures"].append(fig_scalability(report["rotation"], out))
    for task_name, schemes in (("transport", ("full", "nocom", "ours")),
                               ("rotation", ("full", "nocom", "etc", "ours"))):
        if task_name in a.main_tasks:
            rds = {s: (report["provenance"].get(f"{task_name}_{s}") or {}).get("run_dir")
                   for s in schemes}
            f = None
            if a.sweep:            # every seed's curves of the sweep (curves.py)
                from .curves import fig_sweep_training
                f = fig_sweep_training(a.sweep, task_name, out)
            f = f or fig_training(Path(a.runs), task_name, out, schemes, rds)
            if f:
                report["figures"].append(f)


def merge_report(report: dict, old: dict, main_tasks, robust_tasks) -> None:
    """Keep from ``old`` (the evaluation.json already in --out) what this run did not evaluate:
    tables, trials, variants, figures and seed spread of the tasks not in ``main_tasks``, and
    the robustness rows of the tasks not in ``robust_tasks``. A shipped policy's provenance is
    re-read from its manifest now unless the old entry measured other weights (actor hash)."""
    for k in TASKS:
        if k in main_tasks or k not in old:
            continue
        report[k] = old[k]
        report["trials"][k] = old["trials"][k]
        for n, v in old.get("trained", {}).items():
            if n.startswith(k):
                report["trained"].setdefault(n, v)
        for n, v in old.get("provenance", {}).items():
            new = report["provenance"].get(n)
            if n.startswith(k) and (new is None or v.get("actor_sha256") not in
                                    (None, new.get("actor_sha256"))):
                report["provenance"][n] = v
        report.setdefault("variants", {}).update(
            {n: v for n, v in old.get("variants", {}).items() if v.get("task") == k})
        report.setdefault("seeds_spread", {}).update(
            {n: v for n, v in (old.get("seeds_spread") or {}).items() if n.startswith(k + "/")})
        report.setdefault("earlier", {})[k] = (old.get("earlier") or {}).get(k) or {
            x: old.get(x) for x in ("command", "time", "git_commit")}
    kept = [k for k in TASKS if k not in main_tasks and k in old]
    kept_rob = [f"{k}_robustness.png" for k in (old.get("robustness") or {})
                if k not in robust_tasks]
    figs = [f for f in old.get("figures", [])         # in the old order
            if any(f.startswith(k) for k in kept) or f in kept_rob] + report["figures"]
    report["figures"] = list(dict.fromkeys(figs))
    for k, v in (old.get("robustness") or {}).items():
        if k not in robust_tasks:
            report.setdefault("robustness", {}).setdefault(k, v)


def _stds(m: dict, keys) -> dict:
    """The per-trial standard deviation of each figure over the evaluation's M trials: what a
    check on fewer trials (tests/test_policy_smoke.py) needs to size its tolerance for a
    heavy-tailed figure (C, E), whose spread a small sample understates."""
    return {k: m[k]["std"] for k in keys if k in m and m[k].get("std") is not None}


def _update_manifests(report: dict, pols: dict, tasks, Mt: int, Mr: int) -> None:
    import yaml
    for (task_name, s), pol in pols.items():
        ev = {"command": report["command"], "time": report["time"], "seeds": report["seeds"]}
        if task_name not in tasks:
            continue
        if task_name == "transport" and s in report.get("transport", {}):
            m = report["transport"][s]
            ev.update({"trials": Mt, **{k: m[k]["mean"] for k in ("E", "C", "success")},
                       "P": m["P"]["mean"], "std": _stds(m, ("E", "C", "P"))})
        elif task_name == "rotation" and s in report.get("rotation", {}):
            ev.update({"trials_per_N": Mr, "per_N": {
                n: {"E_deg": m["E_deg"]["mean"], "success": m["success"]["mean"],
                    "C": m["C"]["mean"], "P": m["P"]["mean"], "R_c": m["R_c"]["mean"],
                    "std": _stds(m, ("E_deg", "C", "P", "R_c"))}
                for n, m in report["rotation"][s].items()}})
        else:
            continue
        mp = Path(pol.path) / "manifest.yaml"
        man = yaml.safe_load(mp.read_text())
        man["evaluation"] = json.loads(json.dumps(ev, default=float))
        tmp = mp.with_name("manifest.yaml.tmp")
        tmp.write_text(yaml.safe_dump(man, sort_keys=False, width=100))
        tmp.replace(mp)


def _prepare(a, argv):
    """Checks, shipping, the report's head and the policies: (out, report, pols, variants,
    seed_sets)."""
    from .train import git_commit
    pol_dir = Path(a.policies)
    seed_sets = sweep_seed_sets(a.sweep, a.tasks)
    if a.ship_median:
        for (task_name, s), info in seed_sets.items():
            copy_policy(info["median"], pol_dir / f"{task_name}_{s}")
            print(f"etcc evaluate: shipped {info['median']} -> {pol_dir / f'{task_name}_{s}'} "
                  f"(median of {len(info['dirs'])} seeds by validation)", flush=True)
    out = Path(a.out) if a.out else default_out(a)
    have = [f for f in ("evaluation.md", "evaluation.json") if (out / f).exists()]
    if have and not a.force:
        raise UsageError(f"{out} already holds a report ({', '.join(have)}): add --force to "
                         "replace it, or give another --out")
    if a.merge and not (out / "evaluation.json").exists():
        raise UsageError(f"--merge: no {out / 'evaluation.json'} to merge with")
    Mt, Mr = a.trials, a.rotation_trials or a.trials
    report = {"command": "etcc evaluate " + " ".join(argv),
              "time": time.strftime("%Y-%m-%d %H:%M:%S"), "git_commit": git_commit(Path.cwd()),
              "policies": str(pol_dir), "trials": {"transport": Mt, "rotation": Mr},
              "seeds": [EVAL_SEED_BASE, EVAL_SEED_BASE + max(Mt, Mr) - 1], "trained": {},
              "provenance": {}, "figures": []}
    pols = _load_shipped(a.tasks, pol_dir, report)
    variants = _load_variants(a, pol_dir)
    if not pols and not variants:
        raise UsageError(f"no policy to evaluate for {', '.join(a.tasks)} in {pol_dir} "
                         f"(expected {pol_dir}/<task>_<scheme>/manifest.yaml)")
    if not Path(a.runs).is_dir() and a.main_tasks:
        print(f"etcc evaluate: warning: --runs {a.runs}: no such directory; training curves "
              "only from the manifests' run_dir", file=sys.stderr)
    return out, report, pols, variants, seed_sets


def _main(argv) -> int:
    a = _parser().parse_args(argv)
    _check_args(a)
    out, report, pols, variants, seed_sets = _prepare(a, argv)
    Mt, Mr = report["trials"]["transport"], report["trials"]["rotation"]
    out.mkdir(parents=True, exist_ok=True)
    print(f"etcc evaluate: report -> {out}", flush=True)
    t0 = time.time()
    jobs = _main_jobs(a, pols, Mt, Mr)
    args = [(j, str(pols[(j[0], j[2])].path), a.batch) for j in jobs]
    labels = [f"{j[0]} {j[1]} N={j[3]}" for j in jobs]
    vjobs = list(variants)
    for name, vp in variants.items():
        n_tr = int(vp.manifest.get("n_agents_trained") or load_task(vp.task).team.n_default)
        args.append(((vp.task, vp.scheme, vp.scheme, n_tr, Mt if vp.task == "transport" else Mr,
                      0), str(vp.path), a.batch))
        labels.append(f"variant {name}")
    sjobs = [(t, s, d) for (t, s), info in seed_sets.items() for d in info["dirs"]]
    for task_name, s, d in sjobs:
        sp = load_policy(d)
        n_tr = int(sp.manifest.get("n_agents_trained") or load_task(task_name).team.n_default)
        args.append(((task_name, s, s, n_tr, a.seed_trials, 0), str(d), a.batch))
        labels.append(f"seed policy {task_name} {s} {d.parent.name}")
    rjobs = robustness_jobs(a.tasks, pols, Mt, Mr) if a.robustness else []
    for job, cond in rjobs:
        args.append((job, str(pols[(job[0], job[2])].path), a.batch, cond))
        labels.append(f"robustness {job[0]} {job[1]} N={job[3]} "
                      f"{condition_label(job[0], *cond)}")
    outs = _run_jobs(args, labels, a.workers)
    i1, i2, i3 = len(jobs), len(jobs) + len(vjobs), len(jobs) + len(vjobs) + len(sjobs)
    for (task_name, s, d), (summ, _recs, _secs) in zip(sjobs, outs[i2:i3]):
        seed_sets[(task_name, s)].setdefault("results", {})[str(d)] = summ
    if seed_sets:
        report["seeds_spread"] = seed_spread(seed_sets, Path(a.policies), a.seed_trials)
    _record_variants(report, variants, vjobs, outs[i1:i2])
    _record_main(report, jobs, outs[:i1], out)
    if rjobs:
        meta = {x: report[x] for x in ("command", "time", "git_commit")}
        report["robustness"] = robustness_section(rjobs, outs[i3:], pols, meta)
    _figures_after(report, a, out)
    report["eval_seconds"] = round(time.time() - t0, 1)
    if a.merge:
        old = json.loads((out / "evaluation.json").read_text())
        merge_report(report, old, a.main_tasks, [j[0][0] for j in rjobs])
        if not a.main_tasks:      # robustness rows alone: the report's head stays the old one
            for x in ("command", "time", "git_commit", "policies", "seeds", "eval_seconds"):
                report[x] = old.get(x, report[x])
    for t in dict.fromkeys(j[0][0] for j in rjobs):
        r = report["robustness"][t]
        if report.get(t) and report["trials"][t] != r["trials"]:
            print(f"etcc evaluate: warning: robustness {t} M = {r['trials']}, the main table's "
                  f"M = {report['trials'][t]}", file=sys.stderr)
        report["figures"] = list(dict.fromkeys(report["figures"] + [
            fig_robustness(report, t, out)]))
    (out / "evaluation.json").write_text(json.dumps(report, indent=1, default=float))
    p = write_report(report, out)
    print(f"wrote {p} and {out / 'evaluation.json'}")
    if a.update_manifests:
        _update_manifests(report, pols, a.main_tasks, Mt, Mr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
