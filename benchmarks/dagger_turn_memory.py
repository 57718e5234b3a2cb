"""Pilot: does a one-number memory of the turn on the spot let a DAgger student copy its teacher
without the yaw-rate chatter that stalls it? (docs/training.md, "What the students miss")

    source .venv/bin/activate && source install/setup.bash
    D=benchmarks/dagger_turn_memory
    python benchmarks/dagger_turn_memory.py --memory latch --seed 0 --out $D/latch_s0.json
    python benchmarks/dagger_turn_memory.py --memory none --seed 0 --out $D/none_s0.json
    python benchmarks/dagger_turn_memory.py --report $D/*_s*.json --out $D   # -> $D.md

Arms (Ours; the same seeds, data budget, network and fit as config/sweeps/transport_dagger_v4.yaml:
3 rounds of 300 episodes, 16 000 cosine steps a fit, ego_trig, 4 x 256, mse, its teacher gains):
  none:  the v4 recipe (input ego_trig, labels from the teacher)
  latch: input ego_trig + d, d = sign(u_w) of the agent's previous executed command if that was a
         turn on the spot (|u_v| < 0.05 m/s, |u_w| > 0.3 rad/s), else 0; labels from the teacher
         whose own turn on the spot keeps the direction d (a function of the input, so DAgger's
         labels stay consistent)
Validation after every round: 300 worlds, run 99 episodes 1000..1299 (the benchmarks' validation
seeds; never the evaluation seeds), success at 15 s and stalls (the payload moved < 5 cm); the
teacher of the arm on the same worlds first. A standalone actor and loop (the shipped policy format
has no memory input yet), about 20 min a run on one core; ``--weights`` keeps the actor.
"""
import argparse
import glob
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from etcc_agent.core.observation import policy_input, turn_latch
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import hold_turn
from etcc_sim.env import BatchEnv
from etcc_training.dagger import fit, make_teacher, teacher_settings
from etcc_training.train import world_seed

TS = ("follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 "
      "cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 "
      "turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413 "
      "stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 "
      "stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125").split()
# The memory and the labels are the core's since the layout ego_trig_latch shipped
# (observation.turn_latch, teacher.hold_turn: the same thresholds, 0.05 m/s and 0.3 rad/s).
latch_state = turn_latch
latched = hold_turn


class Agent:
    def __init__(self, n_in, hidden=256, layers=4):
        mods, k = [], n_in
        for _ in range(layers):
            mods += [torch.nn.Linear(k, hidden), torch.nn.ReLU()]
            k = hidden
        mods += [torch.nn.Linear(k, 3), torch.nn.Tanh()]
        self.net = torch.nn.Sequential(*mods)
        self.mu = torch.zeros(n_in)
        self.sd = torch.ones(n_in)
        self.actor = lambda x: self.net((x - self.mu) / self.sd)
        self.actor.parameters = self.net.parameters

    def __call__(self, x):
        with torch.no_grad():
            return self.actor(torch.as_tensor(x, dtype=torch.float32)).numpy()


def rollout(task, teacher, pol, seeds, beta, rng, memory, collect=True):
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    env = BatchEnv(task, n_envs=len(seeds), scheme="ours")
    obs = env.reset(list(seeds))
    st = env.state
    X, Y = [], []
    use_t = rng.random(len(seeds)) < beta
    prev = np.zeros(obs.shape[:2] + (3,))
    pp = np.asarray(st["payload_pos"], float).copy()
    ppath = np.zeros(len(seeds))
    for _ in range(task.control.steps):
        gp, gy = st["goal_pos"], st["goal_yaw"]
        lab = np.asarray(teacher.act(obs, gp[:, None, :], gy[:, None]), float)
        x = policy_input(obs, gp, gy, "ego_trig")
        if memory == "latch":
            d = latch_state(prev)
            lab = latched(lab, d)
            x = np.concatenate([x, d[..., None]], -1)
        if collect:
            X.append(x.reshape(-1, x.shape[-1]))
            Y.append((lab / scale).reshape(-1, 3))
        a = lab.copy()
        if pol is not None and not use_t.all():
            pa = pol(x) * scale
            a[~use_t] = pa[~use_t]
        prev = a
        obs, _, _, st = env.step(a)
        p2 = np.asarray(st["payload_pos"], float)
        ppath += np.linalg.norm(p2 - pp, axis=-1)
        pp = p2.copy()
    ok = np.linalg.norm(st["e"][:, :2], axis=-1) <= task.success.position_tol
    return (np.concatenate(X).astype(np.float32) if collect else None,
            np.concatenate(Y).astype(np.float32) if collect else None, ok, ppath)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--memory", choices=["none", "latch"])
    ap.add_argument("--report", nargs="+", metavar="JSON", help="write OUT.md from these runs")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--fit-steps", type=int, default=16000)
    ap.add_argument("--val", type=int, default=300)
    ap.add_argument("--out", required=True)
    ap.add_argument("--weights", help="also save the actor here after every round (torch .pt)")
    a = ap.parse_args()
    if a.report:
        return report(a.report, Path(a.out))
    if not a.memory:
        ap.error("--memory is needed to run an arm")
    torch.manual_seed(a.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng([a.seed, 0xDA66])
    task = load_task("transport")
    teacher = make_teacher(task, teacher_settings(task, TS))
    val_seeds = [world_seed(99, 1000 + i) for i in range(a.val)]
    t0 = time.time()
    log = {"args": vars(a), "rounds": [],
           "command": "python benchmarks/dagger_turn_memory.py " + " ".join(sys.argv[1:])}
    _, _, tok, tpp = rollout(task, teacher, None, val_seeds, 1.0, rng, a.memory, collect=False)
    log["teacher_val"] = {"success": float(tok.mean()), "stalls": int((tpp < 0.05).sum())}
    print("teacher", log["teacher_val"], flush=True)
    Xs, Ys, agent, ep = [], [], None, 0
    for it in range(a.rounds):
        beta = 1.0 if it == 0 else 0.5 * 0.5 ** (it - 1)
        seeds = [world_seed(a.seed, ep + i) for i in range(a.episodes)]
        ep += a.episodes
        X, Y, ok, _ = rollout(task, teacher, agent, seeds, beta, rng, a.memory)
        Xs.append(X)
        Ys.append(Y)
        Xc, Yc = np.concatenate(Xs), np.concatenate(Ys)
        if agent is None:
            agent = Agent(Xc.shape[-1])
            agent.mu = torch.as_tensor(Xc.mean(0))
            agent.sd = torch.as_tensor(Xc.std(0) + 1e-6)
            if a.memory == "latch":          # d in {-1, 0, 1}: not rescaled
                agent.mu[-1], agent.sd[-1] = 0.0, 1.0
        loss = fit(agent, Xc, Yc, a.fit_steps, 1024, rng, 1e-3, "cos")
        _, _, vok, vpp = rollout(task, teacher, agent, val_seeds, 0.0, rng, a.memory,
                                 collect=False)
        row = {"round": it, "samples": len(Xc), "fit_loss": loss,
               "rollout_success": float(ok.mean()),
               "val_success": float(vok.mean()), "val_stalls": int((vpp < 0.05).sum()),
               "wall_s": round(time.time() - t0)}
        log["rounds"].append(row)
        print(row, flush=True)
        json.dump(log, open(a.out, "w"), indent=1)
        if a.weights:
            torch.save({"net": agent.net.state_dict(), "mu": agent.mu, "sd": agent.sd},
                       a.weights)
    return 0


def report(paths, out: Path) -> int:
    """OUT.md (and OUT.json: the runs' logs) from the arms' JSON logs."""
    from report_io import write_report

    from etcc_training.train import git_commit
    files = sorted({q for p in paths for q in glob.glob(p)})
    runs = [json.loads(Path(p).read_text()) for p in files]
    runs = [r for r in runs if len(r["rounds"]) == r["args"]["rounds"]]     # finished only
    L = ["# Pilot: a one-number memory of the turn on the spot (DAgger, transport, Ours)", "",
         f"`python benchmarks/dagger_turn_memory.py --report ...` at "
         f"{git_commit(Path(__file__).resolve().parents[1])[:7]}; each arm's command is in "
         f"`{out}.json`. 300 validation worlds (run 99, episodes 1000..1299), success within "
         "0.1 m at 15 s; stalls: the payload moved less than 5 cm. The arms: the module "
         "docstring.", "",
         "| arm | seed | teacher | round 0 | round 1 | round 2 | minutes |",
         "|---|---|---|---|---|---|---|"]
    for r in sorted(runs, key=lambda r: (r["args"]["memory"], r["args"]["seed"])):
        t = r["teacher_val"]
        L.append(f"| {r['args']['memory']} | {r['args']['seed']} | {100 * t['success']:.1f} % "
                 f"({t['stalls']} stalls) | " + " | ".join(
                     f"{100 * x['val_success']:.1f} % ({x['val_stalls']})" for x in r["rounds"])
                 + f" | {r['rounds'][-1]['wall_s'] / 60:.0f} |")
    L += ["", "After the last round, mean over seeds (success %, stalls of 300):", ""]
    for arm in ("none", "latch"):
        last = [r["rounds"][-1] for r in runs if r["args"]["memory"] == arm]
        if last:
            L.append(f"- {arm}: {100 * np.mean([x['val_success'] for x in last]):.1f} %, "
                     f"{np.mean([x['val_stalls'] for x in last]):.1f} stalls "
                     f"({len(last)} seed{'s' if len(last) > 1 else ''})")
    write_report(out, {"runs": runs}, "\n".join(L) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
