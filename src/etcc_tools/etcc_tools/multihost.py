"""One simulated episode with every agent on its own emulated host (etcc_tools.netns), under a
given packet loss and delay; E, C and success from the recorded bag (etcc analyze).

The simulator and the recorder share host ``sim``; each agent runs alone on host ``<robot>``.
What an agent host sends (its estimates, link requests, telemetry and cmd_vel) is dropped with
probability ``loss`` and delayed by ``delay``, as netem on that host's interface would do; the
simulator's mocap stream is not impaired. The simulator runs in lockstep (sim time stands still
while agents talk, so the result does not depend on how loaded the machine is), but the agents
keep real-time deadlines (``AGENT_TIMEOUTS``: the defaults, a little larger for the 20 ms delay),
so a lost or late message shows up as a link that sits a round out, not as waiting.
"""
from __future__ import annotations

import io
import os
import random
import time
from pathlib import Path

from etcc_agent.topics import LINK_QOS_ENV
from etcc_tools import netns
from etcc_tools.episode import EpisodeConfig, EpisodeRun
from etcc_tools.launcher import find_executable

# node defaults: frame_wait 0.05, handshake_timeout 0.05, round_timeout 0.03 s. A live link takes
# two one-way trips (40 ms at 20 ms delay) and a round one, plus the user-space switch and a
# loaded machine: hence a little larger.
AGENT_TIMEOUTS = {"frame_wait": 0.1, "handshake_timeout": 0.1, "round_timeout": 0.05}


def dds_profile(name: str) -> dict:
    """Environment for a DDS profile: "lossy" (config/dds/fastdds_lossy.xml: 20 ms heartbeats)
    or "default" (Fast DDS as shipped: 3 s heartbeats)."""
    if name == "default":
        return {}
    if name == "lossy":
        root = Path(os.environ.get("ETCC_ROOT", Path(__file__).resolve().parents[3]))
        return {"FASTRTPS_DEFAULT_PROFILES_FILE":
                str(root / "config" / "dds" / "fastdds_lossy.xml")}
    raise ValueError(f"DDS profile must be 'lossy' or 'default', got {name!r}")


def run_trial(out_dir: str | Path, loss: float, delay: float, seed: int = 0, task: str = "rotation",
              n_agents: int = 5, backend: str = "auto", agent_params: dict | None = None,
              time_limit: float = 400.0, log=None, dds: str = "lossy") -> dict:
    """Run one episode; returns the row of the loss table (see keys below)."""
    from etcc_tools import analyze

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    bag = out_dir / "bag"
    params = dict(AGENT_TIMEOUTS)
    params.update(agent_params or {})
    # robots on a network: the link topics' default reliability, not the one-host best effort
    # of EpisodeRun (docs/ros_graph.md), unless the caller chose
    link_qos = os.environ.get(LINK_QOS_ENV) or "reliable"
    cfg = EpisodeConfig(task=task, n_agents=n_agents, policy="scripted", seed=seed, record=bag,
                        agent_params=params, time_limit=time_limit, link_qos=link_qos,
                        domain_id=random.Random(f"{os.getpid()}/{seed}/{loss}").randint(20, 99))
    robots = cfg.robot_names()
    t0 = time.monotonic()
    with netns.Net(["sim", *robots], impaired=robots, loss=loss, delay=delay, backend=backend,
                   seed=seed, workdir=out_dir) as net:
        buf = io.StringIO()
        run = EpisodeRun(cfg, out=_Tee(buf, log), log_dir=out_dir / "logs")
        for spec in run.launcher.specs:
            host = spec.params.get("robot", "sim") if spec.name.startswith("agent_") else "sim"
            spec.cmd, spec.run = net.wrap(host, [find_executable(*spec.run)]), None
            spec.env.update(net.ros_env())
            spec.env.update(dds_profile(dds))
        rc = run.launcher.run(install_signal_handlers=False)
        summaries = run.summaries
        stats = net.stats()
        backend_used = net.backend
    wall = time.monotonic() - t0
    row = {"loss": loss, "delay_s": delay, "seed": seed, "task": task, "n_agents": n_agents,
           "switch": backend_used, "dds": dds, "link_qos": link_qos, "rc": rc,
           "wall_s": round(wall, 1),
           "agent_timeouts": params, "switch_stats": stats}
    if rc != 0 or not summaries:
        row.update(ok=False, why=f"episode failed (rc {rc}); logs in {out_dir / 'logs'}")
        return row
    s = summaries[-1]
    try:
        m, _ = analyze.analyze(analyze.load_run(bag))
    except Exception as e:  # an unreadable bag is a result too
        row.update(ok=False, why=f"analysis failed: {e}", summary=s)
        return row
    sent = sum(a["messages_sent_telemetry"] for a in m["per_agent"].values())
    used = sum(a["messages_received_telemetry"] for a in m["per_agent"].values())
    row.update(ok=True, steps=s["steps"], success=bool(m["success"]), E=m["E"],
               E_deg=None if m["E"] is None else round(m["E"] * 57.29577951308232, 3),
               C=m["C"]["messages"], C_paper=m["C"]["paper"], R_c=m["R_c"], P=m["P"],
               estimates_sent=sent, estimates_used=used,
               used_fraction=None if not sent else round(used / sent, 4),
               asymmetric_warnings=[w for w in m["warnings"] if "not matched" in w],
               summary=s)
    if backend_used == "hub" and stats:
        rx = sum(v["rx"] for v in stats.values() if v.get("impaired"))
        dropped = sum(v["dropped"] for v in stats.values() if v.get("impaired"))
        row.update(frames_from_agents=rx, frames_dropped=dropped,
                   measured_loss=None if not rx else round(dropped / rx, 4))
    return row


class _Tee:
    def __init__(self, buf, out):
        self.buf, self.out = buf, out

    def write(self, text):
        self.buf.write(text)
        if self.out is not None:
            self.out.write(text)

    def flush(self):
        if self.out is not None:
            self.out.flush()
