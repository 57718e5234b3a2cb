"""goal_publisher: the operator's goal for the hardware path (the simulator publishes its own).

    ros2 run etcc_mocap_bridge goal_publisher --ros-args -p task:=rotation \
        -p goal:="[2.0, 2.0, 0.0]"

Publishes /etcc/goal (PoseStamped, frame `world`, reliable + transient local, so agents that start
later get it) once, and stays up to serve it. `goal` is [x, y, yaw] in metres and radians; empty,
it is drawn from the task file with `seed`, as the simulator draws it (for a task with
`track_yaw: false` the yaw is ignored by the agents). Publish a new goal by restarting it.
"""
from __future__ import annotations

import math
import sys

import numpy as np
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node

from etcc_agent import topics
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.qos import profile
from etcc_agent.rosnode import run_node


class GoalNode(Node):
    def __init__(self, **kw):
        super().__init__("etcc_goal", **kw)
        task = load_task(task_path(self.declare_parameter("task", "rotation").value))
        goal = list(self.declare_parameter("goal", [0.0]).value)
        seed = int(self.declare_parameter("seed", 0).value)
        if goal == [0.0] or not goal:
            rng = np.random.default_rng(seed)
            pos = task.goal.pos.sample(rng)
            yaw = task.goal.sample_yaw(rng) if task.goal.track_yaw else 0.0
            goal = [float(pos[0]), float(pos[1]), float(yaw)]
        if len(goal) != 3 or not all(math.isfinite(float(v)) for v in goal):
            raise ValueError(f"goal must be [x, y, yaw] (finite), got {goal}")
        self.pub = self.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
        m = PoseStamped()
        m.header.stamp, m.header.frame_id = self.get_clock().now().to_msg(), topics.WORLD_FRAME
        m.pose.position.x, m.pose.position.y = float(goal[0]), float(goal[1])
        m.pose.orientation.z, m.pose.orientation.w = math.sin(goal[2] / 2), math.cos(goal[2] / 2)
        self.pub.publish(m)
        self.get_logger().info(f"goal of task {task.name}: x {goal[0]:.3f} m, y {goal[1]:.3f} m, "
                               f"yaw {math.degrees(goal[2]):.1f} deg")


def main(argv=None) -> int:
    return run_node("goal_publisher", GoalNode, (TaskError, ValueError), argv=argv)

if __name__ == "__main__":
    sys.exit(main())
