"""natnet_emulator: stream the simulator's world as OptiTrack Motive would, for closed-loop tests of
the hardware path (simulator -> NatNet packets -> bridge_node -> agents -> cmd_vel -> simulator).

    ros2 run etcc_mocap_bridge natnet_emulator --ros-args \
        -p robots:=config/robots/sim_loopback.yaml \
        -p source_prefix:=/sim/truth -p version:=4.1 -p up_axis:=y -p use_sim_time:=true

It subscribes to the simulator's poses under `source_prefix` (sim_node with `truth_prefix`
publishes `<prefix>/mocap/<body>/pose` instead of the contract names, so that only the bridge
publishes `/mocap/...`) and serves them with etcc_mocap_bridge.emulator.NatNetEmulator: SERVERINFO,
MODELDEF with the rigid-body names and ids of the robots YAML, and FRAMEOFDATA

* at once when the simulator has published a complete frame (every body with the same stamp), and
* otherwise every 1/`rate_hz` wall seconds, repeating the latest complete frame (Motive streams
  continuously; a simulator in lockstep stands still while the agents think). A repeated frame has
  a new frame number but the same timestamp, which the bridge recognises as no new data.

The frame's timestamp is the simulator's stamp (ROS time, seconds, double): run the bridge with
`stamp_source:=server` and it stamps poses with exactly the simulator's frame time. NatNet carries
float32, so the bridge's poses equal the simulator's rounded to float32 (Y-up conversion is exact:
it only swaps and negates components). A body without a pose in the latest frame is streamed
untracked (params 0), as Motive streams a body it has lost. Version (3.0, 3.1, 4.0, 4.1), unicast or
multicast, bind address and ports are parameters; defaults suit a single machine (127.0.0.1).
"""
from __future__ import annotations

import sys
import threading
import time

from geometry_msgs.msg import PoseStamped
from rclpy.node import Node

from etcc_agent import topics
from etcc_agent.msgconv import stamp_s
from etcc_agent.qos import profile
from etcc_agent.rosnode import run_node
from etcc_mocap_bridge import natnet as nn
from etcc_mocap_bridge.emulator import EmulatedBody, NatNetEmulator
from etcc_mocap_bridge.robots import RobotsError, load_robots, robots_path


class EmulatorNode(Node):
    def __init__(self, **kw):
        super().__init__("etcc_natnet_emulator", **kw)
        p = self.declare_parameter
        spec = p("robots", "").value
        if not spec:
            raise ValueError("parameter 'robots' is required (the robots YAML the bridge reads)")
        self.cfg = load_robots(robots_path(spec))
        prefix = p("source_prefix", "/sim/truth").value.rstrip("/")
        version = tuple(int(x) for x in str(p("version", "3.0").value).split("."))
        self.assemble_timeout = float(p("assemble_timeout", 0.05).value)
        # streaming ids: the file's, else the next free ones
        used = {b.id for b in self.cfg.bodies if b.id is not None}
        nxt = iter(i for i in range(1, 10**6) if i not in used)
        self.ids = {b.name: (b.id if b.id is not None else next(nxt)) for b in self.cfg.bodies}
        bodies = [EmulatedBody(self.ids[b.name], b.rigid_body or b.name) for b in self.cfg.bodies]
        m = self.cfg.mocap
        self.emu = NatNetEmulator(
            bodies, self._snapshot, version=version, rate_hz=float(p("rate_hz", 10.0).value),
            multicast=bool(p("multicast", False).value),
            multicast_group=p("multicast_group", m["multicast_group"]).value,
            multicast_interface=p("multicast_interface", "127.0.0.1").value,
            bind_address=p("bind_address", "127.0.0.1").value,
            command_port=int(p("command_port", m["command_port"]).value),
            data_port=int(p("data_port", m["data_port"]).value),
            up_axis=p("up_axis", "y").value, frame_time=lambda: self._frame_stamp)
        self._lock = threading.Lock()
        self._frame: dict = {}             # id -> (pos, quat) of the latest complete frame
        self._frame_stamp = 0.0
        self._pending: dict = {}           # stamp -> {name: (pos, quat)}
        self._pending_since: dict = {}     # stamp -> wall time of its first pose
        self.frames_from_source = 0
        for b in self.cfg.bodies:
            self.create_subscription(PoseStamped, prefix + topics.mocap_pose(b.name),
                                     lambda msg, n=b.name: self._on_pose(n, msg), profile("mocap"))
        self.create_timer(0.01, self._flush_partial)
        self.get_logger().info(
            f"NatNet {version[0]}.{version[1]} emulator of {[b.name for b in self.cfg.bodies]} "
            f"from {prefix}/mocap/<body>/pose")

    def _snapshot(self):
        with self._lock:
            return dict(self._frame)

    def _on_pose(self, name: str, m: PoseStamped) -> None:
        s = stamp_s(m.header.stamp)
        pp, q = m.pose.position, m.pose.orientation
        with self._lock:
            if s <= self._frame_stamp:
                return                       # older than what was streamed already
            d = self._pending.setdefault(s, {})
            self._pending_since.setdefault(s, time.monotonic())
            d[name] = ((pp.x, pp.y, pp.z), (q.x, q.y, q.z, q.w))
            complete = len(d) == len(self.cfg.bodies)
        if complete:
            self._commit(s)

    def _commit(self, s: float) -> None:
        with self._lock:
            d = self._pending.pop(s, None)
            if d is None:
                return
            for old in [t for t in self._pending if t <= s]:
                self._pending.pop(old)
            self._pending_since = {t: w for t, w in self._pending_since.items()
                                   if t in self._pending}
            self._frame = {self.ids[n]: pose for n, pose in d.items()}
            self._frame_stamp = s
            self.frames_from_source += 1
        self.emu.push_frame()

    def _flush_partial(self) -> None:
        """A frame some body never completes (removed, or its message lost) goes out after
        assemble_timeout with the bodies it has; the others are streamed untracked."""
        now = time.monotonic()
        with self._lock:
            due = sorted(s for s, w in self._pending_since.items()
                         if now - w > self.assemble_timeout)
        if due:
            self._commit(due[-1])

    def start(self) -> None:
        self.emu.start()

    def stop(self) -> None:
        self.emu.close()


def _make():
    node = EmulatorNode()
    node.start()
    return node


def _stop(node) -> None:
    node.stop()


def main(argv=None) -> int:
    return run_node("natnet_emulator", _make, (RobotsError, ValueError, OSError, nn.NatNetError),
                    cleanup=_stop, argv=argv)

if __name__ == "__main__":
    sys.exit(main())
