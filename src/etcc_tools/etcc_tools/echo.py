"""echo: republish every message of one topic on another (a DDS loop-back probe).

    ros2 run etcc_tools echo --ros-args -p type:=etcc_msgs/msg/Estimate -p in:=/a -p out:=/b

Used by the tests to prove that every etcc message survives a trip through another process, and
handy on a robot network to check that a type really crosses between two hosts.
"""
from __future__ import annotations

import sys

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from etcc_tools.rosutil import msg_type


class Echo(Node):
    def __init__(self):
        super().__init__("echo")
        name = self.declare_parameter("type", "std_msgs/msg/String").value
        src = self.declare_parameter("in", "echo_in").value
        dst = self.declare_parameter("out", "echo_out").value
        cls = msg_type(name)
        qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)
        self._pub = self.create_publisher(cls, dst, qos)
        self.create_subscription(cls, src, self._pub.publish, qos)
        self.get_logger().info(f"echo {name}: {src} -> {dst}")


def main(argv=None) -> int:
    rclpy.init(args=argv if argv is not None else sys.argv)
    try:
        node = Echo()
    except ValueError as e:
        print(f"echo: {e}", file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
