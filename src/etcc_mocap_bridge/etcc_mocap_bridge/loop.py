"""The hardware path in closed loop on one machine: simulator -> NatNet packets -> bridge -> agents
-> cmd_vel -> simulator, as launcher ProcessSpecs (ROS-free to build; used by
tests/test_closed_loop_natnet.py and launch/sim_natnet_rotation.yaml documents the same set).

The simulator publishes its truth under ``truth_prefix`` (sim_node parameter), the NatNet emulator
streams it as Motive would, bridge_node turns the stream back into the contract topics, and
wrench_estimator replaces the simulator's true contact wrench by the estimate the hardware would
have. Agents are unchanged: they cannot tell this from the plain simulator (or from the robots).
"""
from __future__ import annotations

import socket
from pathlib import Path

import yaml

TRUTH = "/sim/truth"


def free_udp_port(host: str = "127.0.0.1") -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind((host, 0))
        return s.getsockname()[1]
    finally:
        s.close()


def write_robots_yaml(path: Path, robots, *, up_axis="y", multicast=False, command_port=1510,
                      data_port=1511, cmd_vel_type="TwistStamped") -> Path:
    """A robots file for the simulated robots: payload id 1 (``Payload``), robot i id i + 1."""
    doc = {"format": "etcc-robots-1",
           "mocap": {"server_address": "127.0.0.1", "local_address": "127.0.0.1",
                     "multicast": multicast, "command_port": command_port, "data_port": data_port,
                     "up_axis": up_axis},
           "payload": {"rigid_body": "Payload", "id": 1},
           "robots": [{"name": r, "rigid_body": r.upper(), "id": i + 2,
                       "cmd_vel_type": cmd_vel_type}
                      for i, r in enumerate(robots)]}
    path = Path(path)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def specs(robots_yaml, robots, *, task="rotation", seed=0, policy="scripted", version="4.1",
          multicast=False, sim_params=None, agent_params=None, rate_hz=10.0):
    """ProcessSpecs of the closed loop (lockstep simulator, like etcc_tools.episode)."""
    from etcc_tools.launcher import ProcessSpec
    y = str(robots_yaml)
    sim = dict(task=task, robots=list(robots), seed=seed, mode="lockstep", episodes=1,
               lockstep_timeout=4.0, truth_prefix=TRUTH)
    sim.update(sim_params or {})
    out = [ProcessSpec("sim", run=("etcc_sim", "sim_node"), params=sim, required=True),
           # as the launch files (and etcc_tools.episode) do: `./etcc estop on` reaches every agent
           # at once; on_exit ignore: another estop_node on this ROS domain serves it just as well
           ProcessSpec("estop", run=("etcc_agent", "estop_node"), on_exit="ignore"),
           ProcessSpec("natnet", run=("etcc_mocap_bridge", "natnet_emulator"),
                       params=dict(robots=y, source_prefix=TRUTH, version=version,
                                   multicast=multicast, rate_hz=rate_hz, use_sim_time=True)),
           ProcessSpec("bridge", run=("etcc_mocap_bridge", "bridge_node"),
                       params=dict(robots=y, stamp_source="server", clock_offset=0.0,
                                   use_sim_time=True, silence_timeout=2.0)),
           ProcessSpec("wrench", run=("etcc_mocap_bridge", "wrench_estimator"),
                       params=dict(robots=y, task=task, use_sim_time=True))]
    for r in robots:
        p = dict(robot=r, task=task, policy=policy, use_sim_time=True, n_agents=len(robots),
                 handshake_timeout=1.0, round_timeout=1.0, frame_wait=1.0)
        p.update(agent_params or {})
        out.append(ProcessSpec(f"agent_{r}", run=("etcc_agent", "agent_node"), params=p))
    return out
