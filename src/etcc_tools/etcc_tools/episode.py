"""Run one simulated episode on the real ROS graph: simulator + one agent process per robot (+ the
recorder), through the launcher. Used by `etcc demo`, the integration tests and the benchmarks.
"""
from __future__ import annotations

import json
import os
import random
import re
import sys
import threading
from dataclasses import dataclass, field
from pathlib import Path

from etcc_agent.topics import LINK_QOS_ENV
from etcc_tools.launcher import Launcher, ProcessSpec


@dataclass
class EpisodeConfig:
    task: str = "rotation"
    n_agents: int = 5
    policy: str = "scripted"          # a policies/ name or dir, "scripted" or "idle"
    scheme: str | None = None         # None: the policy's own
    seed: int = 0
    mode: str = "lockstep"
    robots: list[str] | None = None
    record: Path | None = None        # bag directory (must not exist); None: no recorder
    agent_params: dict = field(default_factory=dict)
    sim_params: dict = field(default_factory=dict)
    time_limit: float = 300.0
    domain_id: int | None = None
    episodes: int = 1
    agent_exit: str = "stop_on_failure"   # "ignore": an agent dying does not stop the episode
    # start estop_node, as the launch files do (`./etcc estop on|off`)
    estop: bool = True
    # reliability of the link topics (etcc_agent.topics.LINK_QOS_ENV) for every process; None:
    # the caller's ETCC_LINK_QOS, else best effort (one host: shared memory loses nothing)
    link_qos: str | None = None

    def robot_names(self) -> list[str]:
        return self.robots or [f"tb3_{i + 1}" for i in range(self.n_agents)]


def specs_for(cfg: EpisodeConfig) -> list[ProcessSpec]:
    robots = cfg.robot_names()
    sim = dict(task=cfg.task, robots=robots, seed=cfg.seed, mode=cfg.mode, episodes=cfg.episodes)
    if cfg.mode == "lockstep":
        sim["lockstep_timeout"] = 4.0   # longer than one agent step can take (timeouts below)
    if cfg.mode in ("lockstep", "realtime"):
        # frame 0 once every agent is up and knows the others (and the recorder records): in
        # realtime, the agents' DDS discovery otherwise fell into the first control steps (300 ms
        # steps, lost estimates; benchmarks/graph_bench.md 2026-12-24 second session)
        sim["wait_for_agents"] = True
        sim["wait_for_recorder"] = cfg.record is not None
    sim.update(cfg.sim_params)
    specs = [ProcessSpec("sim", run=("etcc_sim", "sim_node"), params=sim, required=True)]
    if cfg.estop:
        specs.append(estop_spec())
    for r in robots:
        params = dict(robot=r, task=cfg.task, policy=cfg.policy, use_sim_time=True,
                      n_agents=len(robots))
        if cfg.scheme:
            params["scheme"] = cfg.scheme
        if cfg.mode == "lockstep":
            # sim time stands still while agents talk: the waits bind only when a message is
            # lost or a partner is dead. 0.3 s as in the launch files: a dead partner (waited for
            # until it counts as quiet, quiet_after = 3 steps) then costs each step at most
            # 0.3 s + rounds x 0.3 s, well inside the simulator's lockstep_timeout (4 s); with
            # 1.0 s waits a rotation step (5 rounds) could take 6 s and the simulator went on
            # without the live agents (the "killing one agent stalled the others" bug)
            params.update(handshake_timeout=0.3, round_timeout=0.3, frame_wait=0.3)
        params.update(cfg.agent_params)
        specs.append(ProcessSpec(f"agent_{r}", run=("etcc_agent", "agent_node"), params=params,
                                 on_exit=cfg.agent_exit))
    if cfg.record is not None:
        specs.append(ProcessSpec("recorder", run=("etcc_tools", "recorder"),
                                 params={"output": str(cfg.record), "use_sim_time": True}))
    return specs


def estop_spec() -> ProcessSpec:
    """estop_node, as every launch file starts it, so that `./etcc estop on` reaches the agents at
    once (docs/safety.md). on_exit ignore: it exits 2 when another estop_node already serves this
    ROS domain's socket, and that one reaches these agents just as well."""
    return ProcessSpec("estop", run=("etcc_agent", "estop_node"), on_exit="ignore")


class EpisodeRun:
    """Launch an episode; `start()` returns at once, `wait()` gives (exit code, episode
    summaries)."""

    def __init__(self, cfg: EpisodeConfig, out=None, log_dir=None):
        self.cfg = cfg
        env = {"ROS_AUTOMATIC_DISCOVERY_RANGE": os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE",
                                                               "LOCALHOST"),
               "ROS_DOMAIN_ID": str(cfg.domain_id if cfg.domain_id is not None
                                    else os.environ.get("ROS_DOMAIN_ID", random.randint(20, 99))),
               LINK_QOS_ENV: cfg.link_qos or os.environ.get(LINK_QOS_ENV) or "best_effort"}
        self.summaries: list[dict] = []
        self._out = out or sys.stdout
        self.launcher = Launcher(specs_for(cfg), time_limit=cfg.time_limit, env=env,
                                 out=_Tap(self._out, self.summaries), log_dir=log_dir)
        self.thread: threading.Thread | None = None
        self.rc: int | None = None

    def start(self) -> "EpisodeRun":
        def target():
            self.rc = self.launcher.run(install_signal_handlers=False)
        self.thread = threading.Thread(target=target, daemon=True)
        self.thread.start()
        return self

    def wait(self, timeout: float | None = None) -> tuple[int | None, list[dict]]:
        self.thread.join(timeout)
        return self.rc, self.summaries

    def run(self) -> tuple[int, list[dict]]:
        self.rc = self.launcher.run()
        return self.rc, self.summaries


class _Tap:
    """A stream that forwards the launcher's lines and picks the simulator's EPISODE summaries."""
    _re = re.compile(r"^\[sim\s*\] EPISODE (\{.*\})$")

    def __init__(self, out, sink: list):
        self.out, self.sink = out, sink

    def write(self, text: str) -> None:
        for line in text.splitlines():
            m = self._re.match(line)
            if m:
                try:
                    self.sink.append(json.loads(m.group(1)))
                except ValueError:
                    pass
        self.out.write(text)

    def flush(self) -> None:
        self.out.flush()
