"""Real-process rig of the safety tests (tests/test_safety_stops.py, etcc_tools.safety).

`python tests/safety_rig.py feed ROBOT...` is a stand-in pose source (what the simulator or the
mocap bridge publishes: every robot's and the payload's pose, the payload twist, each robot's
contact wrench, the latched goal), at 10 Hz on the wall clock, with `--clock` also /clock (sim
time, stamps on it). Signals drive it: SIGUSR1 stops the poses of the first robot (the mocap
lost it; the others go on), SIGSTOP freezes everything (a hung simulator: /clock frozen),
SIGKILL ends it (the simulator or bridge killed).

`Agents` starts agent_node processes on it, `CmdLog` records every cmd_vel with its wall time of
arrival (time.monotonic(), the same clock in every process of this machine).
"""
from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time

# robot i stands behind the payload's end and pushes it: the scripted controller commands a
# non-zero velocity there (so a zero afterwards is the stop, not the controller's choice)
PAYLOAD_XY = (2.0, 2.0)


def robot_xy(i: int):
    return 2.0 + 0.3 * i, 1.75


def feed(robots, clock: bool, rate: float = 10.0) -> int:
    import rclpy
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from rosgraph_msgs.msg import Clock

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import MocapFrame

    drop = {"on": False}
    signal.signal(signal.SIGUSR1, lambda *_: drop.update(on=True))
    rclpy.init()
    node = rclpy.create_node("safety_rig_feed")
    pose = {b: node.create_publisher(PoseStamped, topics.mocap_pose(b), profile("mocap"))
            for b in ["payload", *robots]}
    twist = node.create_publisher(TwistStamped, topics.mocap_twist("payload"), profile("mocap"))
    frame = node.create_publisher(MocapFrame, topics.MOCAP_FRAME, profile("mocap"))
    wrench = {r: node.create_publisher(WrenchStamped, topics.contact_wrench(r), profile("wrench"))
              for r in robots}
    goal = node.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
    clk = node.create_publisher(Clock, topics.CLOCK, 10) if clock else None
    g = PoseStamped()
    g.header.frame_id = topics.WORLD_FRAME
    g.pose.position.x, g.pose.position.y = PAYLOAD_XY
    g.pose.orientation.z, g.pose.orientation.w = math.sin(0.5), math.cos(0.5)   # yaw 1 rad to go
    goal.publish(g)
    t0 = time.monotonic()
    k = 0
    print("feeding", flush=True)
    try:
        while True:
            k += 1
            nxt = t0 + k / rate
            while time.monotonic() < nxt:
                rclpy.spin_once(node, timeout_sec=max(0.0, nxt - time.monotonic()))
            stamp = (rclpy.time.Time(seconds=1.0 + k / rate).to_msg() if clock
                     else node.get_clock().now().to_msg())
            if clk:
                c = Clock()
                c.clock = stamp
                clk.publish(c)
            fm = MocapFrame()          # as the simulator and the bridge: both forms
            fm.header.stamp, fm.header.frame_id = stamp, topics.WORLD_FRAME
            for i, (b, pub) in enumerate(pose.items()):
                if drop["on"] and b == robots[0]:
                    continue
                m = PoseStamped()
                m.header.stamp, m.header.frame_id = stamp, topics.WORLD_FRAME
                m.pose.position.x, m.pose.position.y = (PAYLOAD_XY if b == "payload"
                                                        else robot_xy(i - 1))
                m.pose.orientation.z, m.pose.orientation.w = math.sin(0.75), math.cos(0.75)
                pub.publish(m)
                fm.bodies.append(b)
                fm.poses.extend([m.pose.position.x, m.pose.position.y, 0.0, 0.0, 0.0,
                                 m.pose.orientation.z, m.pose.orientation.w])
                fm.twists.extend([0.0] * 6)
            frame.publish(fm)
            tw = TwistStamped()
            tw.header.stamp = stamp
            twist.publish(tw)
            for r, pub in wrench.items():
                w = WrenchStamped()
                w.header.stamp, w.header.frame_id = stamp, topics.WORLD_FRAME
                w.wrench.force.x = 0.5
                pub.publish(w)
    except KeyboardInterrupt:
        return 0
    finally:
        rclpy.try_shutdown()


def exe(pkg: str, name: str) -> str:
    from etcc_tools.launcher import find_executable
    return find_executable(pkg, name)


def start_feed(robots, clock=False) -> subprocess.Popen:
    p = subprocess.Popen([sys.executable, __file__, "feed", *robots]
                         + (["--clock"] if clock else []),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p


def agent_args(robot: str, sim_time: bool, extra=()) -> list[str]:
    args = [exe("etcc_agent", "agent_node"), "--ros-args", "-p", f"robot:={robot}",
            "-p", "policy:=scripted",
            "-p", f"use_sim_time:={'true' if sim_time else 'false'}", "-p", "n_agents:=2",
            # link authentication (docs/security.md) is not what these tests check
            "-p", "auth:='off'"]
    for a in extra:
        args += ["-p", a]
    return args


def start_agent(robot: str, sim_time=False, extra=()) -> subprocess.Popen:
    return subprocess.Popen(agent_args(robot, sim_time, extra), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


class CmdLog:
    """cmd_vel of every robot, pose arrivals, telemetry (wall clock of arrival), in its own
    context."""

    def __init__(self, robots):
        from etcc_tools.safety import Probe
        self.p = Probe(robots, int(os.environ.get("ROS_DOMAIN_ID", "0")))

    def driving(self, r) -> bool:
        c = self.p.cmd[r]
        return bool(c) and (c[-1][1] != 0.0 or c[-1][2] != 0.0)

    def wait_driving(self, robots, timeout=60.0) -> bool:
        return self.p.spin_until(lambda: all(self.driving(r) for r in robots), timeout)

    def zeros_after(self, r, t0):
        return [c for c in self.p.cmd[r] if c[0] >= t0 and c[1] == 0.0 and c[2] == 0.0]

    def first_zero_after(self, r, t0):
        z = self.zeros_after(r, t0)
        return None if not z else z[0][0] - t0

    def close(self):
        self.p.close()


def stop(p: subprocess.Popen, sig=signal.SIGINT, timeout=20.0) -> tuple[int, str]:
    if p.poll() is None:
        p.send_signal(sig)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    return p.returncode, out or ""


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "feed":
        names = [a for a in sys.argv[2:] if not a.startswith("--")]
        sys.exit(feed(names, clock="--clock" in sys.argv))
    print(__doc__)
    sys.exit(2)
