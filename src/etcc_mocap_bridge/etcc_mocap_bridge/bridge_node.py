"""bridge_node: OptiTrack Motive (NatNet 3.x/4.x) -> the etcc mocap topics, exactly as sim_node
publishes them (etcc_agent.topics), so that agents cannot tell the robots from the simulator.

    ros2 run etcc_mocap_bridge bridge_node --ros-args -p robots:=config/robots/lab_example.yaml \
        -p server_address:=192.168.0.106 -p local_address:=192.168.0.100 -p up_axis:=z

For every frame of Motive's stream (a thin adapter over etcc_mocap_bridge.client, tracking.py):

* /mocap/<body>/pose (PoseStamped, frame `world`, best effort keep-last 1) for the payload and
  every robot of the robots YAML whose rigid body is tracked in this frame; a body whose tracking
  is lost (or that Motive does not define) is flagged in /mocap/status and **not published**, so
  the agents see its pose go stale and stop;
* /mocap/<body>/twist (TwistStamped, world frame): the velocity estimated from successive poses
  (tracking.VelocityEstimator: least-squares slope over `velocity_window` seconds of frames);
* /mocap/frame (MocapFrame): the tracked bodies of the frame with the same poses and
  velocities (NaN while a body's velocity is not known yet) in one message, what the agents read;
* /mocap/status (MocapStatus): bodies in file order (payload first), tracked flags, the received
  frame rate, the bad-packet count; `silent` while the server has sent nothing for
  `silence_timeout` (then one status every `status_period` wall seconds, every body untracked).

Stamps: the frame's mid-exposure time in ROS time (`stamp_source`, tracking.ClockMapper: `auto`
estimates the server's clock offset, `receive` takes receipt minus the reported latency, `server`
takes the server clock as ROS time plus `clock_offset`, for the emulator on sim time).

Parameters default to the robots file's `mocap` section; a ROS parameter overrides it. Bad packets
are counted and logged at a limited rate by the client and never stop the node; a configuration
that cannot work (no robots file, bad parameter, sockets that cannot bind) exits with status 2 and
one line naming the problem.
"""
from __future__ import annotations

import logging
import math
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped, TwistStamped
from rclpy.node import Node
from rclpy.time import Time

from etcc_agent import topics
from etcc_agent.qos import profile
from etcc_agent.rosnode import run_node
from etcc_mocap_bridge import natnet as nn
from etcc_mocap_bridge.client import NatNetClient
from etcc_mocap_bridge.robots import RobotsError, load_robots, resolve_ids, robots_path
from etcc_mocap_bridge.tracking import STAMP_SOURCES, ClockMapper, FrameProcessor
from etcc_msgs.msg import MocapFrame, MocapStatus


class _RosLogHandler(logging.Handler):
    """The client's Python logging -> the node's ROS logger."""

    def __init__(self, ros_logger):
        super().__init__()
        self.ros = ros_logger

    def emit(self, record):
        msg = record.getMessage()
        if record.levelno >= logging.ERROR:
            self.ros.error(msg)
        elif record.levelno >= logging.WARNING:
            self.ros.warning(msg)
        else:
            self.ros.info(msg)


def stamp_msg(t: float):
    """ROS Time message of ``t`` seconds, rounded to the nanosecond (not truncated)."""
    ns = int(round(t * 1e9))
    return Time(nanoseconds=max(ns, 0)).to_msg()


class BridgeNode(Node):
    def __init__(self, **kw):
        super().__init__("etcc_mocap_bridge", **kw)
        spec = self.declare_parameter("robots", "").value
        if not spec:
            raise ValueError("parameter 'robots' is required (a robots YAML, e.g. "
                             "config/robots/lab_example.yaml)")
        self.cfg = load_robots(robots_path(spec))
        m = self.cfg.mocap
        p = self.declare_parameter
        up_default = m.get("up_axis") or ""
        self.up_axis = p("up_axis", up_default).value
        if self.up_axis not in ("y", "z"):
            raise ValueError("up_axis must be 'y' (Motive's default) or 'z' (\"Up Axis: Z\" in "
                             f"Motive's streaming pane), got {self.up_axis!r}: set it in the "
                             "robots file's mocap section or as a parameter")
        self.stamp_source = p("stamp_source", "auto").value
        if self.stamp_source not in STAMP_SOURCES:
            raise ValueError(f"stamp_source must be one of {STAMP_SOURCES}, "
                             f"got {self.stamp_source!r}")
        assume = p("assume_version", "").value
        silence = float(p("silence_timeout", 1.0).value)
        self.status_period = float(p("status_period", 0.5).value)
        self.client = NatNetClient(
            p("server_address", m["server_address"]).value, up_axis=self.up_axis,
            local_address=p("local_address", m["local_address"]).value,
            multicast=bool(p("multicast", m["multicast"]).value),
            multicast_group=p("multicast_group", m["multicast_group"]).value,
            command_port=int(p("command_port", m["command_port"]).value),
            data_port=int(p("data_port", m["data_port"]).value),
            local_command_port=int(p("local_command_port", 0).value),
            assume_version=tuple(int(x) for x in assume.split(".")) if assume else None,
            silence_timeout=silence,
            connect_interval=float(p("connect_interval", 1.0).value),
            keepalive_interval=float(p("keepalive_interval", 1.0).value),
            modeldef_interval=float(p("modeldef_interval", 1.0).value),
            name="etcc_bridge", logger=self._client_logger(),
            on_model_definitions=lambda _m: self._resolve())
        self.proc = FrameProcessor(
            [b.name for b in self.cfg.bodies],
            ClockMapper(self.stamp_source, float(p("clock_offset", 0.0).value),
                        float(p("offset_window", 10.0).value)),
            float(p("velocity_window", 0.1).value))
        self._resolve()
        self.pose_pubs, self.twist_pubs = {}, {}
        for b in self.cfg.bodies:
            self.pose_pubs[b.name] = self.create_publisher(PoseStamped, topics.mocap_pose(b.name),
                                                           profile("mocap"))
            self.twist_pubs[b.name] = self.create_publisher(TwistStamped,
                                                            topics.mocap_twist(b.name),
                                                            profile("mocap"))
        self.frame_pub = self.create_publisher(MocapFrame, topics.MOCAP_FRAME, profile("mocap"))
        self.status_pub = self.create_publisher(MocapStatus, topics.MOCAP_STATUS, profile("status"))
        self._last_status_wall = 0.0
        self._untracked_logged: dict[str, str] = {}
        self.frames_published = 0
        self.get_logger().info(
            f"robots file {self.cfg.path}: payload + {list(self.cfg.robot_names)}; "
            f"{self.up_axis}-up stream, stamps {self.stamp_source}")

    def _client_logger(self) -> logging.Logger:
        log = logging.getLogger(f"etcc_mocap_bridge.client.{id(self)}")
        log.propagate = False
        log.setLevel(logging.INFO)
        log.addHandler(_RosLogHandler(self.get_logger()))
        return log

    def _resolve(self) -> None:
        ids, problems = resolve_ids(self.cfg, self.client.rigid_body_names)
        self.proc.ids = ids
        for line in problems:
            if self.client.models is not None or "no MODELDEF" not in line:
                self.get_logger().warning(line)

    # ------------------------------------------------------------------ frames
    def open(self) -> None:
        self.client.open()

    def close(self) -> None:
        self.client.close()

    def ros_now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def on_frame(self, frame: nn.FrameOfData) -> None:
        poses = self.client.poses(frame)
        latency = next(iter(poses.values())).server_latency if poses else None
        if latency is None:
            freq = self.client.server_info.clock_frequency if self.client.server_info else None
            if freq and frame.stamp_transmit >= frame.stamp_camera_mid_exposure:
                latency = (frame.stamp_transmit - frame.stamp_camera_mid_exposure) / freq
        res = self.proc.process(frame.frame_number, float(frame.timestamp), latency, self.ros_now(),
                                poses)
        if not res.publish:
            return
        stamp = stamp_msg(res.stamp)
        fm = MocapFrame()          # the same bodies and values as the per-body topics below
        fm.header.stamp, fm.header.frame_id = stamp, topics.WORLD_FRAME
        fm.frame = int(res.frame_number) & 0xFFFFFFFF
        bodies, poses, twists = [], [], []
        for s in res.bodies:
            if not s.tracked:
                if self._untracked_logged.get(s.name) != s.reason:
                    self._untracked_logged[s.name] = s.reason
                    self.get_logger().warning(f"{s.name} is not tracked ({s.reason}): its pose is "
                                              "not published")
                continue
            if s.name in self._untracked_logged:
                del self._untracked_logged[s.name]
                self.get_logger().info(f"{s.name} is tracked again")
            m = PoseStamped()
            m.header.stamp, m.header.frame_id = stamp, topics.WORLD_FRAME
            m.pose.position.x, m.pose.position.y, m.pose.position.z = s.pos
            o = m.pose.orientation
            o.x, o.y, o.z, o.w = s.quat
            self.pose_pubs[s.name].publish(m)
            if s.velocity is not None:
                t = TwistStamped()
                t.header.stamp, t.header.frame_id = stamp, topics.WORLD_FRAME
                t.twist.linear.x, t.twist.linear.y, t.twist.linear.z = s.velocity
                t.twist.angular.z = s.yaw_rate
                self.twist_pubs[s.name].publish(t)
            bodies.append(s.name)
            poses += [*(float(v) for v in s.pos), *(float(v) for v in s.quat)]
            twists += ([*(float(v) for v in s.velocity), 0.0, 0.0, float(s.yaw_rate)]
                       if s.velocity is not None else [math.nan] * topics.TWIST_ROW)
        fm.bodies, fm.poses, fm.twists = bodies, poses, twists
        self.frame_pub.publish(fm)
        self.frames_published += 1
        self._publish_status(stamp, res.frame_number, [s.tracked for s in res.bodies], False)

    def _publish_status(self, stamp, frame_number, tracked, silent) -> None:
        st = MocapStatus()
        st.header.stamp, st.header.frame_id = stamp, topics.WORLD_FRAME
        st.frame = int(frame_number) & 0xFFFFFFFF
        st.bodies = [b.name for b in self.cfg.bodies]
        st.tracked = list(tracked)
        st.rate_hz = float(self.client.frame_rate_hz())
        st.bad_packets = min(int(self.client.counters["bad_packets"]), 2**32 - 1)
        st.silent = bool(silent)
        st.seconds_since_frame = float(min(self.client.seconds_since_last_frame(), 1e9))
        self.status_pub.publish(st)
        self._last_status_wall = time.monotonic()

    def idle(self) -> None:
        """Between frames: while the server is silent, report it every status_period."""
        if self.client.silent and time.monotonic() - self._last_status_wall >= self.status_period:
            last = self.client.last_frame
            self._publish_status(stamp_msg(max(self.ros_now(), 0.0)),
                                 last.frame_number if last else 0,
                                 [False] * len(self.cfg.bodies), True)
            for v in self.proc.vel.values():
                v.reset()

    def spin(self, executor) -> None:
        errors = 0
        while rclpy.ok():
            for frame in self.client.poll(0.02):
                try:
                    self.on_frame(frame)
                except Exception as e:  # noqa: BLE001 - a bug on one frame must not stop the stream
                    errors += 1
                    if errors <= 3 or errors % 1000 == 0:
                        self.get_logger().error(f"frame {frame.frame_number} not published "
                                                f"({errors} so far): {e!r}")
            self.idle()
            executor.spin_once(timeout_sec=0.0)


def _make():
    node = BridgeNode()
    node.open()
    return node


def _spin(node) -> int:
    ex = rclpy.executors.SingleThreadedExecutor()
    ex.add_node(node)
    node.spin(ex)
    return 0


def main(argv=None) -> int:
    return run_node("bridge_node", _make, (RobotsError, ValueError, OSError), spin=_spin,
                    cleanup=lambda node: node.close(), argv=argv)

if __name__ == "__main__":
    sys.exit(main())
