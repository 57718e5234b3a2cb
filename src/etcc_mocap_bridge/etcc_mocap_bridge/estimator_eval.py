"""How good is the force-sensor-free contact wrench estimate, and what does its error do to a \
policy?

    python -m etcc_mocap_bridge.estimator_eval [--episodes 50] [--policy-episodes 100]
        [--out benchmarks/wrench_estimator]

ROS-free. Episodes run in ``etcc_sim.physics.World``; after every control period the estimator
(``wrench_estimator.WrenchEstimator``) gets what the hardware would have: the poses of the payload
and every robot at the end of the period as float32 (what NatNet carries) at the control rate (10
Hz, as the paper streamed), optionally with Gaussian mocap noise, and the commands of the period.
Its output is compared with the simulator's true contact wrench of the same period.

1. **Error** (scripted controller, which does not look at f/tau, so the episode is the same
   whatever is fed): per robot and period, RMSE of f (vector, N) and tau (N m) against the truth,
   beside the RMSE of an estimator that always says 0 (the scale of the signal); RMSE of the team
   sums (what consensus drives every c_i towards, times N); sign agreement of tau where the true
   |tau| >= 0.5 N m, and the rate of false torques (|tau_est| >= 0.5 where |tau_true| < 0.1).
   Seeds 0..episodes-1; the estimator was tuned on seeds 1000..1009.
2. **Effect on trained policies** (every ``policies/<task>_<scheme>`` present): the same episodes
   (seeds 10^9 + m, as ``etcc evaluate``) with the policy observing c computed from the true f/tau,
   and from the estimate; E, success and C side by side. The loop follows
   ``etcc_sim.env.BatchEnv.step`` (step, K-nearest, trigger, consensus, observation);
   everything but f/tau (poses, velocities) is the truth in both, so the difference is the
   estimator's alone.

Writes ``<out>.json`` and ``<out>.md``: ``benchmarks/wrench_estimator`` for the full run (default
sizes and policies; replacing the committed report needs ``--force``), else
``out/estimator-eval/<time>/wrench_estimator``. A progress line after each block of episodes (task x
noise, policy x feed) gives an ETA from the work done so far.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

from etcc_agent.core import consensus, grouping, observation, trigger
from etcc_agent.core.scripted import ScriptedController
from etcc_agent.core.task import load_task, task_path
from etcc_mocap_bridge.wrench_estimator import EstimatorParams, WrenchEstimator
from etcc_sim.reports import report_paths

EVAL_SEED_BASE = 1_000_000_000          # = etcc_training.train.EVAL_SEED_BASE
NOISE = {"none": (0.0, 0.0), "0.2mm/0.05deg": (2e-4, math.radians(0.05)),
         "0.5mm/0.2deg": (5e-4, math.radians(0.2))}
TASKS = (("rotation", 5), ("transport", 2))


def _measure(st, n, rng, noise):
    sp, sy = noise
    P = np.r_[st.payload_pos, st.payload_yaw]
    A = np.c_[st.agent_pos, st.agent_yaw]
    if sp or sy:
        P = P + rng.normal(0, 1, 3) * [sp, sp, sy]
        A = A + rng.normal(0, 1, (n, 3)) * [sp, sp, sy]
    return np.float32(P).astype(float), np.float32(A).astype(float)


def error_norm(task, e) -> float:
    """||e(T)||: |yaw| for the rotation task, position for transport (as etcc evaluate)."""
    if task.goal.track_yaw and task.success.position_tol is None:
        return float(abs(e[2]))
    if not task.goal.track_yaw:
        return float(np.hypot(e[0], e[1]))
    return float(np.linalg.norm(e))


def run_episode(task, n, seed, *, policy=None, scheme="ours", feed="true", noise=(0.0, 0.0),
                params: EstimatorParams | None = None, randomized: bool = False):
    """One episode. ``feed``: what the agents' consensus starts from, the simulator's true f/tau
    ("true"), the estimate ("estimated") or nothing ("zero": c from zero wrenches, a control that
    shows how much the policy uses f/tau at all). ``randomized``: the world draws the payload's
    mass, moment and frictions per episode (task file ranges) while the estimator keeps the
    nominal values. Returns a dict of the period-wise true and estimated wrenches and the episode's
    metrics."""
    from etcc_sim.physics import World
    world = World(task.with_randomization(True) if randomized else task, n, seed=seed)
    st = world.reset(seed)
    est = WrenchEstimator(task, n, params)
    meas_rng = np.random.default_rng([seed, 0xE57])
    link_rng = np.random.default_rng([seed, 0x5EED])
    est.update(st.t, *_measure(st, n, meas_rng, noise), np.zeros((n, 2)))
    ctl = ScriptedController(task) if policy is None else None
    rounds = consensus.rounds_for(scheme, task.control.dT, task.control.dt)
    c = np.zeros((n, 3))
    links = 0
    true_w, est_w = [], []
    ok_T = False
    u = np.zeros((n, 2))          # the executed command, for a policy with the turn_latch memory
    for _ in range(task.control.steps):
        if policy is None:
            a = ctl.act(st.payload_pos, st.payload_yaw, st.goal_pos, st.goal_yaw, st.agent_pos,
                        st.agent_yaw)
        else:
            obs = observation.build(st.payload_pos, st.payload_yaw, st.payload_vel,
                                    st.payload_omega, st.goal_pos, st.goal_yaw, st.agent_pos,
                                    st.agent_yaw, c, task.goal.yaw_symmetry)
            latch = observation.turn_latch(u) if getattr(policy, "memory", False) else None
            a = np.asarray(policy.act(obs, st.goal_pos, st.goal_yaw, latch=latch), float)
        u = world.clip(a[:, :2])
        st = world.step(u)
        f_e, tau_e, _ = est.update(st.t, *_measure(st, n, meas_rng, noise), u)
        true_w.append(np.c_[st.f, st.tau])
        est_w.append(np.c_[f_e, tau_e])
        if policy is not None:
            f, tau = {"true": (st.f, st.tau), "estimated": (f_e, tau_e),
                      "zero": (0 * st.f, 0 * st.tau)}[feed]
            nbr = grouping.knn_mask(st.agent_pos, task.team.K)
            gamma = trigger.links(scheme, a[:, 2], nbr, link_rng)
            links += int(gamma.sum())
            c = consensus.estimate(f, tau, gamma, task.control.k, rounds)
    e = st.error()
    ok_T = bool(task.success.check(e[None])[0])
    return {"true": np.array(true_w), "est": np.array(est_w), "E": error_norm(task, e),
            "success": ok_T, "C": links * task.control.rounds}


def error_stats(true_w: np.ndarray, est_w: np.ndarray) -> dict:
    """``true_w``, ``est_w``: ``[periods, N, 3]`` (fx, fy, tau)."""
    T = true_w.reshape(-1, 3)
    E = est_w.reshape(-1, 3)
    d = E - T
    act = np.abs(T[:, 2]) >= 0.5
    quiet = np.abs(T[:, 2]) < 0.1
    ST, SE = true_w.sum(1), est_w.sum(1)
    ds = SE - ST
    contact_true = np.linalg.norm(T[:, :2], axis=1) > 0.5
    contact_est = np.linalg.norm(E[:, :2], axis=1) > 0.5
    r = lambda x: round(float(x), 4)  # noqa: E731
    return {
        "samples": int(len(T)),
        "rmse_f": r(np.sqrt((d[:, :2] ** 2).sum(1).mean())),
        "rmse_f_zero": r(np.sqrt((T[:, :2] ** 2).sum(1).mean())),
        "rmse_tau": r(np.sqrt((d[:, 2] ** 2).mean())),
        "rmse_tau_zero": r(np.sqrt((T[:, 2] ** 2).mean())),
        "rmse_f_pushing": (r(np.sqrt((d[contact_true, :2] ** 2).sum(1).mean()))
                           if contact_true.any() else None),
        "rmse_team_f": r(np.sqrt((ds[:, :2] ** 2).sum(1).mean())),
        "rmse_team_f_zero": r(np.sqrt((ST[:, :2] ** 2).sum(1).mean())),
        "rmse_team_tau": r(np.sqrt((ds[:, 2] ** 2).mean())),
        "rmse_team_tau_zero": r(np.sqrt((ST[:, 2] ** 2).mean())),
        "tau_sign_agreement": (r((np.sign(E[act, 2]) == np.sign(T[act, 2])).mean())
                               if act.any() else None),
        "tau_sign_samples": int(act.sum()),
        "false_torque_rate": r((np.abs(E[quiet, 2]) >= 0.5).mean()) if quiet.any() else None,
        "pushing_detected": r((contact_est & contact_true).sum() / max(contact_true.sum(), 1)),
        "pushing_false": r((contact_est & ~contact_true).sum() / max((~contact_true).sum(), 1)),
    }


def policy_dirs(root: Path):
    out = []
    for d in sorted(root.glob("*_*")):
        if (d / "manifest.yaml").is_file() and (d / "actor.npz").is_file():
            out.append(d)
    return out


DEFAULTS = {"episodes": 50, "policy_episodes": 100, "rotation_policy_episodes": 50}


def _parse(argv):
    """The options, checked: a wrong one is one line (ap.error: exit 2) before any episode."""
    ap = argparse.ArgumentParser(prog="etcc estimator-eval", description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=DEFAULTS["episodes"],
                    help="scripted episodes per task and noise (default 50)")
    ap.add_argument("--policy-episodes", type=int, default=DEFAULTS["policy_episodes"],
                    help="episodes per transport policy and feed (default 100)")
    ap.add_argument("--rotation-policy-episodes", type=int,
                    default=DEFAULTS["rotation_policy_episodes"],
                    help="episodes per rotation policy and feed (N = 5, 200 steps: slower; "
                         "default 50)")
    ap.add_argument("--policies", default=None, help="policies directory (default: the repo's)")
    ap.add_argument("--out", default=None,
                    help="output prefix (default benchmarks/wrench_estimator for the full run with "
                         "default sizes, out/estimator-eval/<time>/wrench_estimator for any "
                         "other); an existing <out>.md/.json needs --force")
    ap.add_argument("--force", action="store_true", help="replace <out>.md/.json if they exist")
    a = ap.parse_args(argv)
    for name in DEFAULTS:
        if getattr(a, name) < 1:
            ap.error(f"--{name.replace('_', '-')} {getattr(a, name)}: must be at least 1")
    if a.policies is not None and not Path(a.policies).is_dir():
        ap.error(f"--policies {a.policies}: no such directory")
    a.full = a.policies is None and all(getattr(a, k) == v for k, v in DEFAULTS.items())
    return ap, a


def default_out(a, root: Path) -> Path:
    """benchmarks/wrench_estimator for the full run (what the committed report holds); any other
    run goes to out/estimator-eval/<time>/, so that it never lands on the committed report."""
    if a.full:
        return root / "benchmarks" / "wrench_estimator"
    return root / "out" / "estimator-eval" / time.strftime("%Y%m%d-%H%M%S") / "wrench_estimator"


def episode_work(task, n: int, episodes: int) -> float:
    """Relative cost of ``episodes`` episodes: steps x (1 + N / 10) each (measured on one core:
    0.19 s CPU per rotation episode, N = 5, 200 steps; 0.12 s per transport one, N = 2, 150 steps;
    a policy episode costs the same as a scripted one)."""
    return float(episodes) * task.control.steps * (1.0 + 0.1 * n)


FEEDS = (("true", (0.0, 0.0)), ("estimated", (0.0, 0.0)),
         ("estimated 0.2mm/0.05deg", NOISE["0.2mm/0.05deg"]), ("zero", (0.0, 0.0)))


def _policy_row(d, pol, args, prog) -> dict:
    """One policy's episodes under every feed (true, estimated, estimated + noise, zero)."""
    import hashlib
    man = pol.manifest
    task = load_task(task_path(man["task"]))
    n = int(man.get("n_agents_trained") or task.team.n_default)
    scheme = man.get("scheme", "ours")
    M = args.rotation_policy_episodes if task.name == "rotation" else args.policy_episodes
    row = {"task": task.name, "scheme": scheme, "N": n, "episodes": M,
           "actor_sha256": hashlib.sha256((d / "actor.npz").read_bytes()).hexdigest()[:16]}
    E_true = None
    for feed, noise in FEEDS:
        res = [run_episode(task, n, EVAL_SEED_BASE + m, policy=pol, scheme=scheme,
                           feed=feed.split(" ")[0], noise=noise)
               for m in range(M)]
        Es = np.array([x["E"] for x in res])
        if E_true is None:
            E_true = Es
        dE = Es - E_true
        row[feed] = {"E": round(float(Es.mean()), 4),
                     "dE": round(float(dE.mean()), 4),
                     "dE_2se": (round(float(2 * dE.std(ddof=1) / math.sqrt(len(dE))), 4)
                                if len(dE) > 1 else None),
                     "E_deg": (round(float(np.degrees(Es.mean())), 3)
                               if task.name == "rotation" else None),
                     "success": round(float(np.mean([x["success"] for x in res])), 4),
                     "C": round(float(np.mean([x["C"] for x in res])), 2)}
        if feed.startswith("estimated"):
            row[feed]["error"] = error_stats(np.concatenate([x["true"] for x in res]),
                                             np.concatenate([x["est"] for x in res]))
        prog.finished(f"policy {d.name}, feed {feed}, {M} episodes")
    return row


def main(argv=None) -> int:
    from etcc_tools.reliability import WorkProgress

    ap, args = _parse(argv)
    root = Path(os.environ.get("ETCC_ROOT") or Path(__file__).resolve().parents[3])
    out = Path(args.out) if args.out else default_out(args, root)
    json_path, md_path = report_paths(out)
    have = [f.name for f in (md_path, json_path) if f.exists()]
    if have and not args.force:
        ap.error(f"{out.parent} already holds {', '.join(have)}: add --force to replace them, or "
                 "give another --out")
    pol_root = Path(args.policies) if args.policies else root / "policies"
    from etcc_agent.core.policy import load_policy
    pols = [(d, load_policy(d)) for d in policy_dirs(pol_root)]
    tasks = [(load_task(task_path(tn)), n) for tn, n in TASKS]
    works = [episode_work(t, n, args.episodes) for t, n in tasks for _ in range(len(NOISE) + 1)]
    for _d, pol in pols:
        t = load_task(task_path(pol.manifest["task"]))
        n = int(pol.manifest.get("n_agents_trained") or t.team.n_default)
        M = args.rotation_policy_episodes if t.name == "rotation" else args.policy_episodes
        works += [episode_work(t, n, M)] * len(FEEDS)
    prog = WorkProgress("etcc estimator-eval", works)
    print(f"etcc estimator-eval: {len(works)} blocks of episodes ({len(tasks)} tasks x "
          f"{len(NOISE) + 1} inputs, {len(pols)} policies x {len(FEEDS)} feeds); a progress line "
          f"after each, the ETA from the work done so far; report -> {out}.md", flush=True)
    t0 = time.time()
    load0 = os.getloadavg()
    args_text = " ".join(argv if argv is not None else sys.argv[1:])
    report = {"command": ("./etcc estimator-eval " + args_text).strip()
              + "  (= python -m etcc_mocap_bridge.estimator_eval)",
              "params": EstimatorParams().__dict__, "errors": {}, "policies": {}}

    def collect(task, n, **kw):
        """error_stats over args.episodes scripted episodes run with ``run_episode(**kw)``."""
        runs = [run_episode(task, n, s, **kw) for s in range(args.episodes)]
        return error_stats(np.concatenate([r["true"] for r in runs]),
                           np.concatenate([r["est"] for r in runs]))

    for task, n in tasks:
        tn = task.name
        for nk, noise in NOISE.items():
            stats = collect(task, n, noise=noise)
            report["errors"][f"{tn}/N={n}/{nk}"] = stats
            print(f"{tn} N={n} noise {nk}: {stats}", flush=True)
            prog.finished(f"{tn} N={n} noise {nk}, {args.episodes} scripted episodes")
        stats = collect(task, n, randomized=True)
        report["errors"][f"{tn}/N={n}/none, payload randomised"] = stats
        print(f"{tn} N={n} randomised payload: {stats}", flush=True)
        prog.finished(f"{tn} N={n} randomised payload, {args.episodes} scripted episodes")
    for d, pol in pols:
        row = _policy_row(d, pol, args, prog)
        report["policies"][d.name] = row
        print(f"policy {d.name}: {row}", flush=True)
    report["wall_s"] = round(time.time() - t0, 1)
    report["machine"] = {"platform": platform.platform(), "cpus": os.cpu_count(),
                         "loadavg_before": [round(x, 2) for x in load0],
                         "loadavg_after": [round(x, 2) for x in os.getloadavg()]}
    out.parent.mkdir(parents=True, exist_ok=True)
    json_path.write_text(json.dumps(report, indent=1) + "\n")
    md_path.write_text(markdown(report, args))
    print(f"wrote {json_path} and {md_path}")
    return 0


def markdown(rep: dict, args) -> str:
    L = ["# Contact wrench estimator: error against the simulator's true wrench, and its effect on "
         "the trained policies", "",
         f"Command: `{rep['command']}` ({rep['wall_s']} s; load average before/after "
         f"{rep['machine']['loadavg_before']} / {rep['machine']['loadavg_after']})", "",
         "Model: `src/etcc_mocap_bridge/etcc_mocap_bridge/wrench_estimator.py` (module docstring). "
         "Inputs per control period: float32 poses of the payload and the robots at 10 Hz (+ "
         "Gaussian mocap noise per column: position sigma / yaw sigma), the period's commands, the "
         "task file's payload geometry, mass, moment and friction. Truth: `World.step`'s f_i, "
         "tau_i (mean over the period, pymunk contact impulses).", "",
         f"## 1. Error (scripted controller, seeds 0..{args.episodes - 1}; tuned on seeds "
         "1000..1009)", "",
         "Per robot and period; `zero` is the RMSE of an estimate that is always 0 (the size of "
         "the signal). Team: the sum over robots (consensus drives every c_i to it / N). Sign: "
         "tau_est has the sign of tau_true where |tau_true| >= 0.5 N m; false: |tau_est| >= 0.5 "
         "N m where |tau_true| < 0.1 N m.", "",
         "`payload randomised`: the world draws mass and moment (+-20 %) and frictions (+-30 %) "
         "per episode, the estimator keeps the task file's nominal values.", "",
         "| task | noise | RMSE f [N] (zero) | RMSE f while pushing | RMSE tau [N m] (zero) "
         "| team RMSE f (zero) | team RMSE tau (zero) | tau sign agrees | false torque |",
         "|---|---|---|---|---|---|---|---|---|"]
    for k, s in rep["errors"].items():
        tn, nn, nk = k.split("/", 2)
        L.append(f"| {tn} {nn} | {nk} | {s['rmse_f']:.2f} ({s['rmse_f_zero']:.2f}) | "
                 f"{s['rmse_f_pushing']:.2f} | {s['rmse_tau']:.2f} ({s['rmse_tau_zero']:.2f}) | "
                 f"{s['rmse_team_f']:.2f} ({s['rmse_team_f_zero']:.2f}) | {s['rmse_team_tau']:.2f} "
                 f"({s['rmse_team_tau_zero']:.2f}) | {100 * s['tau_sign_agreement']:.1f} % "
                 f"(n={s['tau_sign_samples']}) | {100 * s['false_torque_rate']:.1f} % |")
    L += ["", f"## 2. Effect on the trained policies ({args.policy_episodes} episodes per "
          f"transport policy, {args.rotation_policy_episodes} per rotation policy, seeds 10^9 + m "
          "as `etcc evaluate`)", ""]
    if not rep["policies"]:
        L.append("No trained policy was found in policies/: only the error figures above.")
    else:
        L += ["The policy's consensus starts from the true f/tau, from the estimate (noise-free "
              "float32 mocap, and with 0.2 mm / 0.05 deg noise), or from zero (a control: how much "
              "the policy uses f/tau at all). Same seeds in every column. E: final error (rotation "
              "|yaw| in degrees, transport position in metres), mean over episodes, with the "
              "paired difference to `true` +- 2 standard errors; success: the task file's "
              "criterion at the last step; C: links x dT/dt, mean.", "",
              "| policy | N | E true | E estimated (diff) | E est. + noise (diff) | E zero (diff) "
              "| success true / est. / est.+noise / zero | C true / est. / zero | RMSE tau of the "
              "estimate in these episodes |",
              "|---|---|---|---|---|---|---|---|---|"]
        for name, r in rep["policies"].items():
            a, b, c, z = r["true"], r["estimated"], r["estimated 0.2mm/0.05deg"], r["zero"]
            k = 180 / math.pi if r["task"] == "rotation" else 1.0   # rotation in degrees
            u = " deg" if r["task"] == "rotation" else " m"
            d = lambda x: (f"{k * x['E']:.3f}{u} ({k * x['dE']:+.3f} +- "  # noqa: E731
                           f"{k * (x['dE_2se'] or 0):.3f})")
            L.append(f"| {name} | {r['N']} | {k * a['E']:.3f}{u} | {d(b)} | {d(c)} | {d(z)} | "
                     f"{100 * a['success']:.0f} / {100 * b['success']:.0f} / "
                     f"{100 * c['success']:.0f} / {100 * z['success']:.0f} % | "
                     f"{a['C']:.0f} / {b['C']:.0f} / {z['C']:.0f} | "
                     f"{b['error']['rmse_tau']:.2f} (zero {b['error']['rmse_tau_zero']:.2f}) |")
        L += ["", "Policies (sha256 of actor.npz): " + ", ".join(
            f"{k} `{v['actor_sha256']}`" for k, v in rep["policies"].items())]
        missing = [t for t, _ in TASKS if not any(r["task"] == t for r in rep["policies"].values())]
        if missing:
            L += ["", f"No trained policy for {missing} in policies/ when this ran: for them only "
                  "the error figures (scripted controller) above."]
    L += ["", "Estimator parameters: `" + json.dumps(rep["params"]) + "`", ""]
    return "\n".join(L)


if __name__ == "__main__":
    raise SystemExit(main())
