"""`etcc bench-graph`: timing of the ROS graph (not a test; figures go to benchmarks/).

Phases (`--phases`, default all):
  lockstep  for each N in --ns (rotation, scripted controller, lockstep): per-agent compute time
            per control period (AgentTelemetry.compute_time: from the control tick to cmd_vel out,
            including the handshake and consensus rounds over DDS), mocap-in -> cmd_vel-out latency
            (a probe's receipt of robot i's pose stamped t_k to its receipt of robot i's cmd_vel
            stamped t_k: one clock), and the lockstep speed (simulated over wall seconds);
  realtime  N = --realtime-n (rotation, scheme full, realtime mode, 200 periods): directed links
            live at one end only (gamma_ij != gamma_ji in the same step), control steps without
            telemetry, estimates sent vs used, and where each agent's period went (the agents'
            PROFILE lines, agent parameter `profile`);
  core      one agent's own work per period without DDS (grouping, handshake, HMAC, consensus
            rounds, observation, policy), from the ROS-free core (benchmark_core);
  fast      the simulator's real-time factor in fast mode (no agents).
Writes benchmarks/graph_bench.json and .md (with --baseline, a before/after table). These are
wall-clock figures on a shared machine: the load average is written beside each.
"""
from __future__ import annotations

import argparse
import collections
import io
import json
import os
import platform
import re
import subprocess
import time
from pathlib import Path

import numpy as np

from etcc_agent.msgconv import stamp_s
from etcc_tools.episode import EpisodeConfig, EpisodeRun
from etcc_tools.launcher import Launcher, ProcessSpec

PHASES = ("lockstep", "realtime", "core", "fast")
NOTES = "## Notes"   # graph_bench.md from this heading on is kept when the figures are regenerated
PROFILE_RE = re.compile(r"^\[agent_(\S+?)\s*\] PROFILE (\{.*\})$")


def _stamp(h) -> float:
    """Seconds of a Header's stamp (or of a Time), rounded to the microsecond (a dict key)."""
    return round(stamp_s(getattr(h, "stamp", h)), 6)


def stats(x, scale=1e3):
    x = np.asarray(x, dtype=float) * scale
    return {"n": int(len(x)), "p50_ms": float(np.percentile(x, 50)),
            "p99_ms": float(np.percentile(x, 99)),
            "max_ms": float(x.max()), "mean_ms": float(x.mean())} if len(x) else {"n": 0}


def _cpu_s(pid: int) -> float | None:
    """utime + stime of a process and its threads [s] (/proc), None when gone."""
    try:
        f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
        return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def _cpu_snapshot(run) -> dict:
    return {p.spec.name: _cpu_s(p.popen.pid) for p in run.launcher.procs}


class _Lines(io.StringIO):
    """The launcher's output, kept (for the agents' PROFILE lines and the EPISODE summary)."""


def link_figures(tel: dict, robots: list[str]) -> dict:
    """From telemetry {step: {robot: msg}}: one-sided links, missed steps, estimates sent/used.

    The window runs from the first to the last step every robot reported (the probe stops while
    the last steps are under way); a (robot, step) of the window without telemetry is a missed
    step."""
    full = [k for k, v in tel.items() if len(v) == len(robots)]
    if not full:
        return {"window": None}
    k0, k1 = min(full), max(full)
    one_sided = live_total = sent = used = dropped = not_ok = 0
    missed = collections.Counter()
    for k in range(k0, k1 + 1):
        v = tel.get(k, {})
        for r in robots:
            if r not in v:
                missed[r] += 1
        live = {(m.robot, j) for m in v.values() for j, g in zip(m.neighbors, m.gamma) if g}
        live_total += len(live)
        # a live link whose other end reported the step but not the link
        one_sided += sum((j, i) not in live for i, j in live if j in v)
        for m in v.values():
            sent += m.messages_sent
            used += m.messages_received
            dropped += m.estimates_dropped
            not_ok += m.status != 0
    return {"window": [k0, k1], "steps": k1 - k0 + 1, "directed_live": live_total,
            "one_sided": one_sided,
            "missed_steps": dict(missed), "missed_total": int(sum(missed.values())),
            "estimates_sent": sent, "estimates_used": used, "estimates_dropped": dropped,
            "delivered_pct": 100.0 * used / sent if sent else float("nan"),
            "not_ok_reports": not_ok}


def measure_episode(n: int, steps: int, seed: int, mode: str = "lockstep",
                    scheme: str | None = None, agent_params: dict | None = None,
                    episodes: int = 1, sim_params: dict | None = None) -> dict:
    import rclpy
    from geometry_msgs.msg import TwistStamped
    from rclpy.experimental import EventsExecutor
    from rosgraph_msgs.msg import Clock

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry, MocapFrame

    params = dict(agent_params or {})
    params.setdefault("profile", True)
    cfg = EpisodeConfig(task="rotation", n_agents=n, policy="scripted", seed=seed, time_limit=600,
                        mode=mode, scheme=scheme, agent_params=params, episodes=episodes,
                        sim_params=dict(sim_params or {}),
                        domain_id=int(os.environ.get("ROS_DOMAIN_ID", "0")))
    lines = _Lines()
    run = EpisodeRun(cfg, out=lines).start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("bench_probe", context=ctx)
    pose_rx: dict = {}
    lat, compute = [], []
    tel: dict = collections.defaultdict(dict)
    clock = []                                   # (wall, sim) of every /clock message
    robots = cfg.robot_names()
    # the probe takes what the agents take, /mocap/frame (one message a period, not a PoseStamped
    # per robot), and runs rclpy's EventsExecutor: it shares the 2 cores with what it measures
    # (benchmarks/graph_bench.md, 2026-12-24)
    node.create_subscription(MocapFrame, topics.MOCAP_FRAME,
                             lambda m: pose_rx.setdefault(_stamp(m.header), time.perf_counter()),
                             profile("mocap"))

    def on_cmd(m):          # a frame's stamp -> the first cmd_vel stamped with it, every robot
        t0 = pose_rx.get(_stamp(m.header))
        if t0 is not None and (m.twist.linear.x or m.twist.angular.z):
            lat.append(time.perf_counter() - t0)
    for r in robots:
        node.create_subscription(TwistStamped, topics.cmd_vel(r), on_cmd, profile("cmd_vel"))

        def on_tel(m):
            tel[m.step][m.robot] = m
            if m.status == 0:
                compute.append(m.compute_time)
        node.create_subscription(AgentTelemetry, topics.telemetry(r), on_tel, profile("telemetry"))
    node.create_subscription(Clock, topics.CLOCK,
                             lambda m: clock.append((time.perf_counter(), _stamp(m.clock))), 100)
    ex = EventsExecutor(context=ctx)
    ex.add_node(node)
    load0 = os.getloadavg()[0]
    t_end = time.monotonic() + 600
    cpu0 = cpu1 = None          # (step, {process: CPU s}) once all report, and at the end
    next_snap = 0.0
    try:
        while time.monotonic() < t_end and len(compute) < steps * n and run.thread.is_alive():
            ex.spin_once(timeout_sec=0.05)
            if time.monotonic() < next_snap:
                continue
            next_snap = time.monotonic() + 0.5
            full = [k for k, v in list(tel.items()) if len(v) == n]
            if full:
                snap = (max(full), _cpu_snapshot(run))
                if cpu0 is None:
                    cpu0 = snap
                elif all(v is not None for v in snap[1].values()):
                    cpu1 = snap
    finally:
        load1 = os.getloadavg()[0]
        run.launcher.request_stop("benchmark done")
        run.wait(60)
        node.destroy_node()
        rclpy.shutdown(context=ctx)
    out = {"n_agents": n, "mode": mode, "scheme": scheme or "policy's", "loadavg": [load0, load1],
           "compute_time": stats(compute), "mocap_to_cmd_vel": stats(lat),
           "links": link_figures(tel, robots)}
    if cpu0 and cpu1 and cpu1[0] > cpu0[0]:     # CPU per control period, steady state (/proc)
        per = {k: 1e3 * (cpu1[1][k] - cpu0[1][k]) / (cpu1[0] - cpu0[0]) for k in cpu1[1]
               if cpu0[1].get(k) is not None and cpu1[1].get(k) is not None}
        agents = [v for k, v in per.items() if k.startswith("agent_")]
        out["cpu_ms_per_period"] = {"agent_mean": float(np.mean(agents)) if agents else None,
                                    "agents_total": float(np.sum(agents)) if agents else None,
                                    "sim": per.get("sim"), "periods": cpu1[0] - cpu0[0]}
    # speed: simulated over wall seconds while every agent reported (between the window's ends)
    w = out["links"].get("window")
    if w and len(clock) > 2:
        sim = np.array([c[1] for c in clock])
        wall = np.array([c[0] for c in clock])
        sel = (sim >= w[0] * 0.1 - 1e-6) & (sim <= w[1] * 0.1 + 1e-6)
        if sel.sum() > 2:
            out["speed_x_realtime"] = float((sim[sel][-1] - sim[sel][0])
                                            / (wall[sel][-1] - wall[sel][0]))
            out["period_wall"] = stats(np.diff(wall[sel]))
    prof = _profile_means(lines.getvalue())
    if prof:
        out["profile"] = prof
    return out


def _profile_means(text: str) -> dict:
    """The mean of each figure over the agents' PROFILE lines in the launcher's output."""
    prof = collections.defaultdict(list)
    for line in text.splitlines():
        m = PROFILE_RE.match(line)
        if m:
            d = json.loads(m.group(2))
            for key, val in d.items():
                prof[key].append(val)
    return {key: float(np.mean(v)) for key, v in prof.items()}


def sim_rtf(seconds: float) -> dict:
    """Fast mode, no agents: simulated time over wall time, from the simulator's /clock."""
    import threading

    import rclpy
    from rosgraph_msgs.msg import Clock

    la = Launcher([ProcessSpec("sim", run=("etcc_sim", "sim_node"),
                               params=dict(task="rotation", n_agents=5, mode="fast", seed=0))],
                  time_limit=seconds + 30, out=io.StringIO())
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("rtf_probe", context=ctx)
    samples = []
    node.create_subscription(Clock, "/clock",
                             lambda m: samples.append((time.perf_counter(), _stamp(m.clock))), 100)
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    while len(samples) < 2:
        ex.spin_once(timeout_sec=0.1)
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        ex.spin_once(timeout_sec=0.05)
    la.request_stop("done")
    th.join(30)
    node.destroy_node()
    rclpy.shutdown(context=ctx)
    w0, w1 = samples[1][0], samples[-1][0]
    # a reset moves sim time forward by one period: count steps from clock messages instead
    n_steps = len(samples) - 2
    return {"wall_s": w1 - w0, "sim_s": n_steps * 0.1, "rtf": n_steps * 0.1 / (w1 - w0)}


def benchmark_core(n: int = 8, periods: int = 3000, policy: str = "scripted",
                   seed: int = 0) -> dict:
    """One agent's own work per control period, without DDS: what agent_node does between messages.

    Agent tb3_1 in a team of n (rotation, scheme full, K nearest, 5 rounds), HMAC keys on; its
    peers' messages are made here before each period's clock starts (signed as they would be) and
    handed to the same core calls the node makes: grouping (links.k_nearest), the handshake
    (Handshake, signing and checking every request; each side's ack is its round-0 estimate, as
    ControlStep sends it), the consensus rounds (RoundBuffer, signing and checking every
    estimate), the observation (observation.build_one) and the controller. Times every period
    with time.perf_counter."""
    from etcc_agent.controller import load_controller
    from etcc_agent.core import auth, consensus, observation
    from etcc_agent.core.links import Handshake, RoundBuffer, k_nearest
    from etcc_agent.core.task import load_task, task_path

    task = load_task(task_path("rotation"))
    ctl = task.control
    rounds = consensus.rounds_for("full", ctl.dT, ctl.dt)
    robots = [f"tb3_{i + 1}" for i in range(n)]
    me = robots[0]
    ring = auth.KeyRing("bench", 1, "team", master=os.urandom(32))
    mine = auth.Verifier(ring, me)
    theirs = {r: auth.Verifier(ring, r) for r in robots[1:]}
    controller = load_controller(policy, task)
    rng = np.random.default_rng(seed)
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False)
    times, cpu = [], []
    parts = collections.defaultdict(list)
    for step in range(periods):
        pos = np.c_[np.cos(ang), np.sin(ang)] * 0.5 + rng.normal(0, 0.01, (n, 2))
        others = {r: pos[i] for i, r in enumerate(robots) if r != me}
        # what the peers send this period, signed by them (not my work: made before the clock runs)
        near = k_nearest(pos[0], others, task.team.K)
        reqs = {j: [] for j in near}
        for j in near:            # each peer's request (on, not yet heard); its ack is its
            seq = theirs[j].signer.next_seq(me)           # round-0 estimate (checked below)
            reqs[j].append((seq, False, theirs[j].signer.request(me, step, seq, True, False)))
        ests = {(j, rnd): (cj, theirs[j].signer.estimate(me, step, rnd, cj, n))
                for j in near for rnd in range(rounds)
                for cj in [[float(x) for x in rng.normal(0, 1, 3)]]}
        c = rng.normal(0, 1, 3)
        c0 = time.thread_time()
        t0 = time.perf_counter()
        group = k_nearest(pos[0], others, task.team.K)
        t1 = time.perf_counter()
        hs = Handshake(me, step, group, "full", 0.0, seed)
        for peer, on, ack in hs.outgoing():
            seq = mine.signer.next_seq(peer)
            mine.signer.request(peer, step, seq, on, ack)
        for peer in group:
            for seq, ack, mac in reqs[peer]:
                assert mine.check_request(peer, me, step, seq, True, ack, ring.epoch, mac) is None
                hs.receive(peer, me, step, True, ack)
                for p2, on, a2 in hs.outgoing():   # "on, heard you": my round-0 estimate,
                    if not (on and a2):            # signed below
                        mine.signer.request(p2, step, mine.signer.next_seq(p2), on, a2)
        for peer in group:        # its round-0 estimate acks my request (ControlStep)
            hs.receive(peer, me, step, True, True)
        assert hs.done
        live = hs.live()
        t2 = time.perf_counter()
        buf = RoundBuffer(me, step, live, rounds)
        for rnd in range(rounds):
            cl = [float(x) for x in c]
            for peer in live:
                mine.signer.estimate(peer, step, rnd, cl, n)
            for peer in live:
                cj, mac = ests[(peer, rnd)]
                assert mine.check_estimate(peer, me, step, rnd, cj, n, ring.epoch, mac) is None
                buf.receive(peer, me, step, rnd, cj)
            c, _ = buf.close_round(c, ctl.k, "skip", len(group))
        t3 = time.perf_counter()
        obs = observation.build_one(np.zeros(2), 0.1, np.zeros(2), 0.0, np.zeros(2), 1.0,
                                    pos[0], 0.3, c, task.goal.yaw_symmetry)
        assert observation.is_finite_obs(obs)
        a = np.asarray(controller.act(obs, (np.zeros(2), 1.0)), dtype=float).reshape(-1)
        np.clip(a[0], -0.21, 0.21), np.clip(a[1], -2.6, 2.6)
        t4 = time.perf_counter()
        cpu.append(time.thread_time() - c0)
        times.append(t4 - t0)
        for key, dt in (("grouping", t1 - t0), ("handshake", t2 - t1), ("rounds", t3 - t2),
                        ("policy", t4 - t3)):
            parts[key].append(dt)
    warm = slice(min(100, periods // 10), None)     # the first periods import and warm caches
    return {"n_agents": n, "periods": periods, "policy": controller.name, "rounds": rounds,
            "per_period": stats(times[warm]), "per_period_cpu": stats(cpu[warm]),
            "parts": {k: stats(v[warm]) for k, v in parts.items()}}


def _f(d, key, fmt="{:.1f}"):
    v = d.get(key) if isinstance(d, dict) else None
    return fmt.format(v) if isinstance(v, (int, float)) else "-"


def _realtime_table(runs, cols) -> list[str]:
    """render's realtime section ([] when no run has one)."""
    lines = []

    def row(label, get):
        return f"| {label} | " + " | ".join(get(r) for _, r in runs) + " |"
    rt = [(n, r.get("realtime")) for n, r in runs]
    if any(x for _, x in rt):
        lines += [f"## Realtime, N = {next(x for _, x in rt if x)['n_agents']}, rotation, "
                  "scheme full", "",
                  f"| figure | {cols} |", "|---|" + "---|" * len(runs)]

        def g(path, fmt="{:.0f}"):
            def get(r):
                x = r.get("realtime") or {}
                for p in path:
                    x = x.get(p, {}) if isinstance(x, dict) else {}
                return fmt.format(x) if isinstance(x, (int, float)) else "-"
            return get
        lines += [row("load average (1 min) at start / end",
                      lambda r: "/".join(f"{v:.1f}"
                                         for v in (r.get("realtime") or {}).get("loadavg", []))),
                  row("steps in the window", g(("links", "steps"))),
                  row("directed live links", g(("links", "directed_live"))),
                  row("**one-sided links** (target 0)", g(("links", "one_sided"))),
                  row("**missed steps**, all robots (target 0)", g(("links", "missed_total"))),
                  row("estimates sent", g(("links", "estimates_sent"))),
                  row("estimates used by the receiver", g(("links", "estimates_used"))),
                  row("**delivered %** (target >= 99.9)", g(("links", "delivered_pct"), "{:.2f}")),
                  row("reports not OK (stale, waiting)", g(("links", "not_ok_reports"))),
                  row("CPU per period, one agent (mean) / all agents / simulator [ms]",
                      lambda r: f"{g(('cpu_ms_per_period', 'agent_mean'), '{:.1f}')(r)} / "
                                f"{g(('cpu_ms_per_period', 'agents_total'), '{:.1f}')(r)} / "
                                f"{g(('cpu_ms_per_period', 'sim'), '{:.1f}')(r)}"),
                  row("compute per period p50 / p99 [ms]",
                      lambda r: f"{g(('compute_time', 'p50_ms'), '{:.1f}')(r)} / "
                                f"{g(('compute_time', 'p99_ms'), '{:.1f}')(r)}"),
                  row("mocap-in -> cmd_vel-out p50 / p99 [ms]",
                      lambda r: f"{g(('mocap_to_cmd_vel', 'p50_ms'), '{:.1f}')(r)} / "
                                f"{g(('mocap_to_cmd_vel', 'p99_ms'), '{:.1f}')(r)}")]
        keys = sorted({k for _, x in rt if x for k in x.get("profile", {})})
        # *_ms: mean wall ms per step; the others: counts per agent over the run (mean)
        for k in keys:
            label = (f"agent profile: {k[:-3]} [ms per step]" if k.endswith("_ms")
                     else f"agent profile: {k} [count per agent]")
            lines.append(row(label, lambda r, k=k: _f(
                (r.get("realtime") or {}).get("profile", {}), k,
                "{:.2f}" if k.endswith("_ms") else "{:.0f}")))
        lines.append("")
    return lines


def render(res: dict, base: dict | None) -> list[str]:
    runs = [("before", base), ("after", res)] if base else [("", res)]
    lines = ["# ROS graph benchmark", ""]
    for name, r in runs:
        lines.append(f"{name + ': ' if name else ''}`{r['command']}` at {r.get('git', '?')}, "
                     f"{r['machine']}, load average {r['loadavg_before'][0]:.1f} before, "
                     f"{r['loadavg_after'][0]:.1f} after.")
    lines.append("")
    cols = " | ".join(n or "value" for n, _ in runs)
    lines += _realtime_table(runs, cols)
    eps = {n: {e["n_agents"]: e for e in r.get("episodes", [])} for n, r in runs}
    ns = sorted({k for d in eps.values() for k in d})
    if ns:
        lines += ["## Lockstep, rotation, scripted controller", "",
                  f"| N | figure | {cols} |", "|---|---|" + "---|" * len(runs)]
        for n in ns:
            def cell(name, f):
                e = eps[name].get(n)
                return f(e) if e else "-"
            for label, f in (
                    ("load average at start / end",
                     lambda e: "/".join(f"{v:.1f}" for v in e.get("loadavg", []))),
                    ("**speed [x real time]** (target >= 3 at N = 8)",
                     lambda e: _f(e, "speed_x_realtime", "{:.2f}")),
                    ("wall time per period p50 / p99 [ms]",
                     lambda e: f"{_f(e.get('period_wall', {}), 'p50_ms')} / "
                               f"{_f(e.get('period_wall', {}), 'p99_ms')}"),
                    ("compute per period p50 / p99 [ms]",
                     lambda e: f"{_f(e['compute_time'], 'p50_ms')} / "
                               f"{_f(e['compute_time'], 'p99_ms')}"),
                    ("mocap-in -> cmd_vel-out p50 / p99 [ms]",
                     lambda e: f"{_f(e['mocap_to_cmd_vel'], 'p50_ms')} / "
                               f"{_f(e['mocap_to_cmd_vel'], 'p99_ms')}"),
                    ("one-sided links / missed steps",
                     lambda e: f"{e['links'].get('one_sided', '-')} / "
                               f"{e['links'].get('missed_total', '-')}"),
                    ("CPU per period, one agent (mean) / all agents / simulator [ms]",
                     lambda e: "/".join(_f(e.get("cpu_ms_per_period", {}), k)
                                        for k in ("agent_mean", "agents_total", "sim")))):
                lines.append(f"| {n} | {label} | "
                             + " | ".join(cell(name, f) for name, _ in runs) + " |")
        lines.append("")
    cores = [(n, r.get("core")) for n, r in runs]
    if any(c for _, c in cores):
        lines += ["## One agent's own work per period, no DDS (benchmark_core)", "",
                  f"| figure | {cols} |", "|---|" + "---|" * len(runs)]
        for cname in sorted({k for _, c in cores if c for k in c}):
            for label, f in (("per period, wall p50 / p99 / max [ms] (target p99 <= 1)",
                              lambda c: f"{c['per_period']['p50_ms']:.3f} / "
                                        f"{c['per_period']['p99_ms']:.3f} / "
                                        f"{c['per_period']['max_ms']:.3f}"),
                             ("per period, thread CPU p50 / p99 / max [ms]",
                              lambda c: f"{c['per_period_cpu']['p50_ms']:.3f} / "
                                        f"{c['per_period_cpu']['p99_ms']:.3f} / "
                                        f"{c['per_period_cpu']['max_ms']:.3f}"
                              if "per_period_cpu" in c else "-"),
                             *[(f"  {p} p50 / p99 [ms]",
                                lambda c, p=p: f"{c['parts'][p]['p50_ms']:.3f} / "
                                               f"{c['parts'][p]['p99_ms']:.3f}")
                               for p in ("grouping", "handshake", "rounds", "policy")]):
                lines.append(f"| {cname}: {label} | "
                             + " | ".join(f(c[cname]) if c and cname in c else "-"
                                          for _, c in cores) + " |")
        lines.append("")
    fast = [(n, r.get("sim_fast_mode")) for n, r in runs]
    if any(f for _, f in fast):
        lines += ["Simulator, fast mode, rotation N=5, no agents: real-time factor "
                  + ", ".join(f"{n + ' ' if n else ''}{f['rtf']:.1f}" for n, f in fast if f)
                  + ".", ""]
    lines += [
        "Compute time runs from the control tick to cmd_vel out and includes the handshake and",
        "the dT/dt consensus rounds over DDS (5 rounds for rotation), i.e. mostly waiting for",
        "the neighbours' messages; in lockstep the simulator waits for the slowest agent."]
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc bench-graph", description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=150,
                    help="control periods measured per N (lockstep)")
    ap.add_argument("--ns", type=int, nargs="+", default=[5, 8],
                    help="rotation team sizes (lockstep)")
    ap.add_argument("--phases", nargs="+", default=list(PHASES), choices=PHASES,
                    help="what to measure")
    ap.add_argument("--realtime-n", type=int, default=8, help="team size of the realtime phase")
    ap.add_argument("--core-periods", type=int, default=3000, help="periods of the core phase")
    ap.add_argument("--baseline", default=None,
                    help="a graph_bench.json to show as 'before' beside this run")
    ap.add_argument("--out", default=None,
                    help="folder (default benchmarks/); graph_bench.md/.json already there need "
                         "--force")
    ap.add_argument("--force", action="store_true", help="replace graph_bench.md/.json in --out")
    a = ap.parse_args(argv)
    if a.steps < 1:
        ap.error(f"--steps {a.steps}: must be at least 1")
    from etcc_agent.core.task import load_task
    team = load_task("rotation").team
    bad = [n for n in a.ns + [a.realtime_n] if not team.n_min <= n <= team.n_max]
    if bad:
        ap.error(f"--ns {' '.join(map(str, bad))}: outside rotation's {team.n_min}..{team.n_max}")
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    out = Path(a.out) if a.out else root / "benchmarks"
    have = [f for f in ("graph_bench.md", "graph_bench.json") if (out / f).exists()]
    if have and not a.force:
        ap.error(f"{out} already holds {', '.join(have)}: add --force to replace them, or give "
                 "another --out")
    base = None
    if a.baseline:
        try:
            base = json.loads(Path(a.baseline).read_text())
        except (OSError, ValueError) as e:
            ap.error(f"--baseline {a.baseline}: {e}")
    out.mkdir(parents=True, exist_ok=True)
    res = {"command": "./etcc bench-graph " + " ".join(argv or []),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores",
           "loadavg_before": os.getloadavg()}
    t_start = time.monotonic()

    def say(text):
        print(f"etcc bench-graph: {text} (load {os.getloadavg()[0]:.1f}, "
              f"{time.monotonic() - t_start:.0f} s in)", flush=True)
    if "core" in a.phases:
        say(f"core, {a.core_periods} periods per controller")
        res["core"] = {"scripted": benchmark_core(8, a.core_periods, "scripted")}
        try:
            res["core"]["rotation_ours"] = benchmark_core(8, a.core_periods, "rotation_ours")
        except Exception as e:  # noqa: BLE001 - no trained policy shipped: scripted only
            say(f"no trained policy for the core phase ({e})")
    if "realtime" in a.phases:
        say(f"realtime, N = {a.realtime_n}, two episodes of 200 periods, ETA about 50 s")
        # two episodes: the agents start while the first runs (the window begins once all report)
        res["realtime"] = measure_episode(a.realtime_n, 10 ** 6, seed=3, mode="realtime",
                                          scheme="full", episodes=2)
    if "lockstep" in a.phases:
        res["episodes"] = []
        for k, n in enumerate(a.ns):
            say(f"lockstep episode {k + 1} of {len(a.ns)}: N = {n}, {a.steps} control periods")
            res["episodes"].append(measure_episode(n, a.steps, seed=3))
    if "fast" in a.phases:
        say("simulator fast mode, 10 s")
        res["sim_fast_mode"] = sim_rtf(10.0)
    res["loadavg_after"] = os.getloadavg()
    try:
        res["git"] = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                                    text=True, cwd=root).stdout.strip()
    except OSError:
        pass
    (out / "graph_bench.json").write_text(json.dumps(res, indent=1))
    lines = render(res, base)
    md = out / "graph_bench.md"
    notes = md.read_text().split(NOTES, 1) if md.exists() else []
    if len(notes) == 2:        # a hand-written reading of the figures is kept on regeneration
        lines += ["", NOTES + notes[1].rstrip("\n")]
    md.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0
