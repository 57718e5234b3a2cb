"""`etcc bench-graph`: timing of the ROS graph (not a test; figures go to benchmarks/).

For N = 5 and N = 8 (rotation, scripted controller, lockstep):
  - per-agent compute time per control period (AgentTelemetry.compute_time: from the control
    tick to cmd_vel out, including the handshake and consensus rounds over DDS);
  - mocap-in -> cmd_vel-out latency: wall time from a probe's receipt of robot i's pose stamped
    t_k to its receipt of robot i's cmd_vel stamped t_k (the same probe, so no clock offsets);
and the simulator's real-time factor in fast mode (simulated seconds per wall second, no agents).
Writes benchmarks/graph_bench.json and .md. Run on a quiet machine; these are wall-clock figures.
"""
from __future__ import annotations

import argparse
import io
import json
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from etcc_tools.episode import EpisodeConfig, EpisodeRun
from etcc_tools.launcher import Launcher, ProcessSpec


def _stamp(h) -> float:
    """Seconds of a Header's stamp (or of a Time)."""
    t = getattr(h, "stamp", h)
    return round(t.sec + t.nanosec * 1e-9, 6)


def measure_episode(n: int, steps: int, seed: int) -> dict:
    import rclpy
    from geometry_msgs.msg import PoseStamped, TwistStamped
    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry

    cfg = EpisodeConfig(task="rotation", n_agents=n, policy="scripted", seed=seed, time_limit=600,
                        domain_id=int(os.environ.get("ROS_DOMAIN_ID", "0")))
    run = EpisodeRun(cfg, out=io.StringIO()).start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("bench_probe", context=ctx)
    pose_rx: dict = {}
    lat, compute = [], []
    for r in cfg.robot_names():
        node.create_subscription(PoseStamped, topics.mocap_pose(r),
                                 lambda m, r=r: pose_rx.setdefault((r, _stamp(m.header)), time.perf_counter()),
                                 profile("mocap"))

        def on_cmd(m, r=r):
            t0 = pose_rx.get((r, _stamp(m.header)))
            if t0 is not None and (m.twist.linear.x or m.twist.angular.z):
                lat.append(time.perf_counter() - t0)
        node.create_subscription(TwistStamped, topics.cmd_vel(r), on_cmd, profile("cmd_vel"))
        node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                 lambda m: compute.append(m.compute_time) if m.status == 0 else None,
                                 profile("telemetry"))
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    t_end = time.monotonic() + 600
    try:
        while time.monotonic() < t_end and len(compute) < steps * n and run.thread.is_alive():
            ex.spin_once(timeout_sec=0.05)
    finally:
        run.launcher.request_stop("benchmark done")
        run.wait(60)
        node.destroy_node()
        rclpy.shutdown(context=ctx)

    def stats(x):
        x = np.asarray(x) * 1e3
        return {"n": int(len(x)), "p50_ms": float(np.percentile(x, 50)), "p99_ms": float(np.percentile(x, 99)),
                "mean_ms": float(x.mean())} if len(x) else {"n": 0}
    return {"n_agents": n, "compute_time": stats(compute), "mocap_to_cmd_vel": stats(lat)}


def sim_rtf(seconds: float) -> dict:
    """Fast mode, no agents: simulated time over wall time, from the simulator's /clock."""
    import rclpy
    from rosgraph_msgs.msg import Clock

    la = Launcher([ProcessSpec("sim", run=("etcc_sim", "sim_node"),
                               params=dict(task="rotation", n_agents=5, mode="fast", seed=0))],
                  time_limit=seconds + 30, out=io.StringIO())
    import threading
    th = threading.Thread(target=la.run, kwargs={"install_signal_handlers": False}, daemon=True)
    th.start()
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("rtf_probe", context=ctx)
    samples = []
    node.create_subscription(Clock, "/clock", lambda m: samples.append((time.perf_counter(), _stamp(m.clock))), 100)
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc bench-graph", description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=150, help="control periods measured per N")
    ap.add_argument("--ns", type=int, nargs="+", default=[5, 8], help="rotation team sizes")
    ap.add_argument("--out", default=None, help="folder (default benchmarks/); graph_bench.md/.json "
                                                "already there need --force")
    ap.add_argument("--force", action="store_true", help="replace graph_bench.md/.json in --out")
    a = ap.parse_args(argv)
    if a.steps < 1:
        ap.error(f"--steps {a.steps}: must be at least 1")
    from etcc_agent.core.task import load_task
    team = load_task("rotation").team
    bad = [n for n in a.ns if not team.n_min <= n <= team.n_max]
    if bad:
        ap.error(f"--ns {' '.join(map(str, bad))}: outside rotation's {team.n_min}..{team.n_max}")
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    out = Path(a.out) if a.out else root / "benchmarks"
    have = [f for f in ("graph_bench.md", "graph_bench.json") if (out / f).exists()]
    if have and not a.force:
        ap.error(f"{out} already holds {', '.join(have)}: add --force to replace them, or give "
                 "another --out")
    out.mkdir(parents=True, exist_ok=True)
    load0 = os.getloadavg()
    # progress: one line per phase; the ETA scales the time taken so far by agent-steps
    works = [n * a.steps for n in a.ns]
    t_start, episodes = time.monotonic(), []
    for k, n in enumerate(a.ns):
        el = time.monotonic() - t_start
        eta = "" if k == 0 else f", ETA about {el / sum(works[:k]) * sum(works[k:]) + 10:.0f} s"
        print(f"etcc bench-graph: episode {k + 1} of {len(a.ns)}: N = {n}, {a.steps} control "
              f"periods{eta}", flush=True)
        episodes.append(measure_episode(n, a.steps, seed=3))
    print("etcc bench-graph: simulator fast mode, 10 s", flush=True)
    res = {"command": "./etcc bench-graph " + " ".join(argv or []),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores", "loadavg_before": load0,
           "episodes": episodes,
           "sim_fast_mode": sim_rtf(10.0), "loadavg_after": os.getloadavg()}
    try:
        res["git"] = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                    cwd=root).stdout.strip()
    except OSError:
        pass
    (out / "graph_bench.json").write_text(json.dumps(res, indent=1))
    lines = ["# ROS graph benchmark", "", f"Command: `{res['command']}`, {res['machine']}, "
             f"load average before {load0[0]:.1f}, after {res['loadavg_after'][0]:.1f}.", "",
             "| N | compute per period p50 / p99 [ms] | mocap-in -> cmd_vel-out p50 / p99 [ms] | samples |",
             "|---|---|---|---|"]
    for e in res["episodes"]:
        c, l = e["compute_time"], e["mocap_to_cmd_vel"]
        lines.append(f"| {e['n_agents']} | {c.get('p50_ms', float('nan')):.1f} / {c.get('p99_ms', float('nan')):.1f} | "
                     f"{l.get('p50_ms', float('nan')):.1f} / {l.get('p99_ms', float('nan')):.1f} | {c['n']} / {l['n']} |")
    r = res["sim_fast_mode"]
    lines += ["", f"Simulator, fast mode, rotation N=5, no agents: real-time factor {r['rtf']:.1f} "
              f"({r['sim_s']:.1f} simulated s in {r['wall_s']:.1f} wall s).", "",
              "Compute time runs from the control tick to cmd_vel out and includes the handshake and",
              "the dT/dt consensus rounds over DDS (5 rounds for rotation), i.e. mostly waiting for",
              "the neighbours' messages; in lockstep the simulator waits for the slowest agent."]
    (out / "graph_bench.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0
