"""wrench_estimator: each robot's contact wrench on the payload, without a force sensor, on the
topic the simulator publishes its true one (/<robot>/contact_wrench, WrenchStamped, frame `world`,
best effort keep-last 1), from the mocap poses and the commanded velocities.

    ros2 run etcc_mocap_bridge wrench_estimator --ros-args \
        -p robots:=config/robots/lab_example.yaml -p task:=rotation

Once per control period (`period`, the task's dT by default) of mocap frames it runs
etcc_mocap_bridge.wrench_estimator.WrenchEstimator (model and assumptions in its docstring) on the
payload's and every robot's pose of that frame and the latest /<robot>/cmd_vel of each robot
(Twist or TwistStamped per the robots file), and publishes one wrench per robot stamped with the
frame's stamp. A frame's poses are gathered by stamp; a robot whose pose did not come within
`assemble_timeout` wall seconds (lost tracking) gets no wrench, so its agent's input goes stale
as its pose does.
"""
from __future__ import annotations

import math
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped, WrenchStamped
from rclpy.node import Node

from etcc_agent import topics
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.msgconv import stamp_s, yaw_of
from etcc_agent.qos import profile
from etcc_agent.rosnode import run_node
from etcc_mocap_bridge.robots import RobotsError, load_robots, robots_path
from etcc_mocap_bridge.wrench_estimator import EstimatorParams, WrenchEstimator


class WrenchNode(Node):
    def __init__(self, **kw):
        super().__init__("etcc_wrench_estimator", **kw)
        p = self.declare_parameter
        spec = p("robots", "").value
        if not spec:
            raise ValueError("parameter 'robots' is required (the robots YAML)")
        self.cfg = load_robots(robots_path(spec))
        self.task = load_task(task_path(p("task", "rotation").value))
        self.period = float(p("period", self.task.control.dT).value)
        self.assemble_timeout = float(p("assemble_timeout", 0.03).value)
        in_pre = str(p("input_prefix", "").value).rstrip("/")
        out_pre = str(p("output_prefix", "").value).rstrip("/")
        cmd_override = p("cmd_vel_type", "").value
        overrides = {}
        for name, default in EstimatorParams().__dict__.items():
            v = p(f"estimator.{name}", default).value
            overrides[name] = type(default)(v)
        self.robots = list(self.cfg.robot_names)
        self.est = WrenchEstimator(self.task, len(self.robots), EstimatorParams(**overrides))
        self.poses: dict[str, tuple] = {}          # body -> (stamp, x, y, yaw)
        self.cmds = np.zeros((len(self.robots), 2))
        self.last_eval: float | None = None
        self.pending: float | None = None          # stamp of the payload frame to evaluate
        self.pending_since = 0.0
        self.evaluations = 0
        self.pubs = {r: self.create_publisher(WrenchStamped, out_pre + topics.contact_wrench(r),
                                              profile("wrench")) for r in self.robots}
        for b in [topics.PAYLOAD] + self.robots:
            self.create_subscription(PoseStamped, in_pre + topics.mocap_pose(b),
                                     lambda m, b=b: self._on_pose(b, m), profile("mocap"))
        for i, r in enumerate(self.robots):
            kind = cmd_override or self.cfg.robot(r).cmd_vel_type
            cls = TwistStamped if kind == "TwistStamped" else Twist
            self.create_subscription(cls, topics.cmd_vel(r), lambda m, i=i: self._on_cmd(i, m),
                                     profile("cmd_vel"))
        self.create_timer(0.01, self._check_timeout)
        self.get_logger().info(f"contact wrench estimator for {self.robots} on task "
                               f"{self.task.name}, every {self.period} s of mocap time")

    def _on_cmd(self, i: int, m) -> None:
        tw = m.twist if isinstance(m, TwistStamped) else m
        v, w = tw.linear.x, tw.angular.z
        self.cmds[i] = (v, w) if math.isfinite(v) and math.isfinite(w) else (0.0, 0.0)

    def _on_pose(self, body: str, m: PoseStamped) -> None:
        s = stamp_s(m.header.stamp)
        pp, q = m.pose.position, m.pose.orientation
        vals = (pp.x, pp.y, q.x, q.y, q.z, q.w)
        if not all(math.isfinite(v) for v in vals):
            return
        self.poses[body] = (s, pp.x, pp.y, yaw_of(q))
        if body == topics.PAYLOAD:
            if self.last_eval is not None and s < self.last_eval - 1.0:
                self.est.reset()                   # time ran backwards (a new run): start again
                self.last_eval = None
            if self.last_eval is None or s >= self.last_eval + self.period - 1e-3:
                if self.pending is None:
                    self.pending_since = time.monotonic()
                self.pending = s
        if self.pending is not None and all(self.poses.get(r, (-1,))[0] >= self.pending - 1e-6
                                            for r in self.robots) \
                and self.poses[topics.PAYLOAD][0] >= self.pending - 1e-6:
            self._evaluate()

    def _check_timeout(self) -> None:
        if (self.pending is not None
                and time.monotonic() - self.pending_since > self.assemble_timeout):
            self._evaluate()

    def _evaluate(self) -> None:
        s = self.pending
        self.pending = None
        pl = self.poses.get(topics.PAYLOAD)
        if pl is None or abs(pl[0] - s) > 1e-6:
            return
        R = np.full((len(self.robots), 3), np.nan)
        for i, r in enumerate(self.robots):
            rp = self.poses.get(r)
            if rp is not None and abs(rp[0] - s) < 1e-6:
                R[i] = rp[1:]
        f, tau, _info = self.est.update(s, pl[1:], R, self.cmds)
        self.last_eval = s
        self.evaluations += 1
        stamp = rclpy.time.Time(nanoseconds=int(round(s * 1e9))).to_msg()
        for i, r in enumerate(self.robots):
            if not np.isfinite(R[i]).all():
                continue                             # no pose this frame: no wrench either
            w = WrenchStamped()
            w.header.stamp, w.header.frame_id = stamp, topics.WORLD_FRAME
            w.wrench.force.x, w.wrench.force.y = float(f[i, 0]), float(f[i, 1])
            w.wrench.torque.z = float(tau[i])
            self.pubs[r].publish(w)


def main(argv=None) -> int:
    return run_node("wrench_estimator", WrenchNode, (RobotsError, TaskError, ValueError), argv=argv)

if __name__ == "__main__":
    sys.exit(main())
