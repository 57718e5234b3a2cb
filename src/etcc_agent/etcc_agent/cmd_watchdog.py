"""cmd_watchdog: stops a robot whose agent died, hangs or cannot be heard (docs/safety.md).

    ros2 run etcc_agent cmd_watchdog --ros-args -p robot:=tb3_1

A TurtleBot3 keeps executing its last cmd_vel for as long as turtlebot3_node runs (there is no
command timeout on the robot: shared/notes/hardware-facts.md), so an agent killed with SIGKILL
would leave its robot driving. The watchdog runs beside turtlebot3_node (on the robot) and:

- watches the agent's heartbeat, /<robot>/etcc/telemetry: the agent publishes it once every
  control period, also while it holds the robot stopped, so silence means the agent process died,
  hangs, or its network is gone;
- once armed (after the first telemetry), when the last telemetry is older than `timeout`
  (0.5 s, the TurtleBot3 firmware's own heartbeat limit), publishes zero on /<robot>/cmd_vel
  `zero_count` times, one per check period (reliable QoS, like the agent's commands), logs one line,
  and stays quiet until the telemetry resumes (then it re-arms; a teleop may drive meanwhile);
- while the e-stop (/etcc/estop, latched) is engaged, publishes zero every check period, so the
  e-stop holds even when the agent hangs.

The agent keeps publishing straight to /<robot>/cmd_vel (no relay, no added latency); the watchdog
only speaks when the agent is silent. Silence is measured on the wall clock (time.monotonic() of
each telemetry's arrival, checked from a wall-clock timer every `check_period`), so a frozen /clock
(a dead simulator) does not stop it from tripping. Only under a lockstep simulator (asked for its
`mode` under use_sim_time, like the agent) is it measured in ROS time: there the world stands still
while the agents talk, a slow step is not silence, and the simulator's own command timeout stops a
dead agent's robot.
"""
from __future__ import annotations

import sys
import time

from geometry_msgs.msg import Twist, TwistStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Bool

from etcc_agent import topics
from etcc_agent.qos import profile
from etcc_agent.rosnode import SimModeQuery, check_parameters, param_from_args, run_node
from etcc_msgs.msg import AgentTelemetry


def watchdog_node_name(robot) -> str:
    """`etcc_cmd_watchdog_<robot>`: one node (and parameter services) per robot."""
    try:
        return f"etcc_cmd_watchdog_{topics.check_name(robot)}"
    except ValueError:
        return "etcc_cmd_watchdog"


class CmdWatchdog(Node):
    def __init__(self, node_name: str | None = None, **node_kwargs):
        if node_name is None:
            given = [p.value for p in node_kwargs.get("parameter_overrides") or []
                     if p.name == "robot"]
            node_name = watchdog_node_name(given[-1] if given else None)
        super().__init__(node_name, **node_kwargs)
        p = self.declare_parameter
        name = p("robot", "").value
        if not name:
            raise ValueError("parameter 'robot' is required (e.g. -p robot:=tb3_1)")
        self.robot = topics.check_name(name)
        self.timeout = float(p("timeout", 0.5).value)
        self.check_period = float(p("check_period", 0.05).value)
        self.zero_count = int(p("zero_count", 5).value)
        cmd_type = p("cmd_vel_type", "TwistStamped").value
        if cmd_type not in ("Twist", "TwistStamped"):
            raise ValueError(f"cmd_vel_type must be Twist or TwistStamped, got {cmd_type!r}")
        if not (self.timeout > 0 and self.check_period > 0 and self.zero_count >= 1):
            raise ValueError("timeout and check_period must be > 0, zero_count >= 1")
        self.stamped = cmd_type == "TwistStamped"
        self.pub = self.create_publisher(TwistStamped if self.stamped else Twist,
                                         topics.cmd_vel(self.robot), profile("cmd_vel"))
        self.create_subscription(AgentTelemetry, topics.telemetry(self.robot), self._on_telemetry,
                                 profile("telemetry"))
        self.create_subscription(Bool, topics.ESTOP, self._on_estop, profile("latched"))
        self.last_heard: float | None = None   # _now() of the last telemetry
        self.sim_mode = None      # the simulator's mode under use_sim_time; lockstep: ROS time
        self.sim_query = (SimModeQuery(self, self._on_sim_mode)
                          if self.get_parameter("use_sim_time").value else None)
        self.tripped = False
        self.zeros_left = 0
        self.estop = False
        self.trips = 0
        self.create_timer(self.check_period, self._check,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"watching {topics.telemetry(self.robot)}: "
                               f"zero {topics.cmd_vel(self.robot)} "
                               f"after {self.timeout} s of silence")
        check_parameters(self, "cmd_watchdog")

    def _now(self) -> float:
        """Wall clock (monotonic); the node's ROS time under a lockstep simulator."""
        if self.sim_mode == "lockstep":
            return self.get_clock().now().nanoseconds * 1e-9
        return time.monotonic()

    def _on_sim_mode(self, mode: str | None) -> None:
        if mode == "lockstep":
            self.sim_mode = mode
            if self.last_heard is not None:
                self.last_heard = self._now()   # restart the count on the new clock
            self.get_logger().info(f"the simulator runs in lockstep: silence of {self.robot}'s "
                                   "agent measured in sim time")

    def _on_telemetry(self, m: AgentTelemetry) -> None:
        if m.robot and m.robot != self.robot:
            return
        if self.tripped:
            self.get_logger().info(f"telemetry from {self.robot} resumed: watchdog re-armed")
        elif self.last_heard is None:
            self.get_logger().info(f"agent of {self.robot} is up: watchdog armed")
        self.last_heard = self._now()
        self.tripped, self.zeros_left = False, 0

    def _on_estop(self, m: Bool) -> None:
        self.estop = bool(m.data)
        if self.estop:
            self.send_zero()

    def send_zero(self) -> None:
        if self.stamped:
            m = TwistStamped()
            m.header.stamp = self.get_clock().now().to_msg()
            m.header.frame_id = f"{self.robot}/base_footprint"
        else:
            m = Twist()
        self.pub.publish(m)

    def _check(self) -> None:
        if self.estop:
            self.send_zero()
        if self.last_heard is None:
            return
        age = self._now() - self.last_heard
        if not self.tripped and age > self.timeout:
            self.tripped, self.zeros_left = True, self.zero_count
            self.trips += 1
            self.get_logger().warning(f"no telemetry from the agent of {self.robot} for "
                                      f"{age:.2f} s: robot stopped (zero cmd_vel)")
        if self.zeros_left > 0:
            self.send_zero()
            self.zeros_left -= 1


def main(argv=None) -> int:
    name = watchdog_node_name(param_from_args("robot", sys.argv if argv is None else argv))
    return run_node("cmd_watchdog", lambda: CmdWatchdog(node_name=name), (ValueError,), argv=argv)

if __name__ == "__main__":
    sys.exit(main())
