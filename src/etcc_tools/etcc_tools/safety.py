"""Safety figures measured on the real processes (simulator in real time, one agent per robot):

* ``stale_pose``: the mocap loses a robot (``/sim/remove_robot``: its pose is no longer published)
  -> time until its agent commands zero velocity (``/<robot>/cmd_vel`` = 0), from the last valid
  pose. Expected: ``stale_after`` (0.3 s) plus at most one check of the agent's 50 ms watchdog.
* ``estop``: ``/etcc/estop`` true -> time until every agent has commanded zero, and (sim time)
  until every robot's mocap twist is at rest.
* ``crash``: an agent is killed with SIGKILL -> time until its robot is at rest. Two set-ups:
  ``sim_timeout`` (the simulator's ``cmd_timeout`` of 0.5 s sim time stops it, as the TurtleBot3
  firmware does when turtlebot3_node's heartbeat is missing) and ``watchdog`` (the simulator's
  timeout disabled, as on a TurtleBot3 whose turtlebot3_node still runs and keeps executing the
  last command; the ``cmd_watchdog`` node stops it). The control: a killed agent on a robot
  without the watchdog leaves its last command in force.

Times: wall clock as seen by a probe node (``*_wall_s``), and sim time (``*_sim_s``) where the
robot's physical stop is read from the simulated mocap twist. The probe receives the same DDS
traffic as the robot would, on the same (loaded) machine, so the wall figures include delivery.
"""
from __future__ import annotations

import io
import math
import os
import random
import signal
import statistics
import time
from pathlib import Path

import yaml

REST_V = 0.01      # [m/s] a robot is at rest below this speed ...
REST_W = 0.05      # [rad/s] ... and this turn rate
PUSH_F = 0.05      # [N] contact force above which a robot is pressing on the payload


def _stats(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    if not xs:
        return {"n": 0}
    return {"n": len(xs), "min": round(min(xs), 4), "median": round(statistics.median(xs), 4),
            "max": round(max(xs), 4)}


def long_task(out_dir: Path, steps: int = 900, task: str = "rotation") -> Path:
    """The task file with a longer episode (the measurements need more than its 20 s)."""
    from etcc_agent.core.task import task_path
    doc = yaml.safe_load(task_path(task).read_text())
    doc["control"]["steps"] = steps
    p = Path(out_dir) / f"{task}_long.yaml"
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


class Probe:
    """A node watching every robot's cmd_vel, mocap pose and twist, telemetry and /clock."""

    def __init__(self, robots, domain_id: int):
        import rclpy
        from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
        from rosgraph_msgs.msg import Clock
        from std_msgs.msg import Bool

        from etcc_agent import topics
        from etcc_agent.msgconv import stamp_s
        from etcc_agent.qos import profile
        from etcc_msgs.msg import AgentTelemetry

        self.rclpy = rclpy
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        self.node = rclpy.create_node("safety_probe", context=self.ctx)
        self.ex = rclpy.executors.SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.cmd = {r: [] for r in robots}      # (wall, v, w)
        self.pose = {r: [] for r in robots}     # (wall, stamp, x, y)
        self.wrench = {r: [] for r in robots}   # (wall, |f|) its contact force on the payload
        self.twist = {r: [] for r in robots}    # (wall, stamp, speed, |w|)
        self.tel = {r: [] for r in robots}      # (wall, step, status)
        self.sim_t = 0.0
        for r in robots:
            n = self.node
            n.create_subscription(TwistStamped, topics.cmd_vel(r),
                                  lambda m, r=r: self.cmd[r].append(
                                      (time.monotonic(), m.twist.linear.x, m.twist.angular.z)),
                                  profile("cmd_vel"))
            n.create_subscription(PoseStamped, topics.mocap_pose(r),
                                  lambda m, r=r: self.pose[r].append(
                                      (time.monotonic(), stamp_s(m.header.stamp),
                                       m.pose.position.x, m.pose.position.y)),
                                  profile("mocap"))
            n.create_subscription(WrenchStamped, topics.contact_wrench(r),
                                  lambda m, r=r: self.wrench[r].append(
                                      (time.monotonic(), math.hypot(m.wrench.force.x,
                                                                    m.wrench.force.y))),
                                  profile("wrench"))
            n.create_subscription(TwistStamped, topics.mocap_twist(r),
                                  lambda m, r=r: self.twist[r].append(
                                      (time.monotonic(), stamp_s(m.header.stamp),
                                       math.hypot(m.twist.linear.x, m.twist.linear.y),
                                       abs(m.twist.angular.z))), profile("mocap"))
            n.create_subscription(AgentTelemetry, topics.telemetry(r),
                                  lambda m, r=r: self.tel[r].append(
                                      (time.monotonic(), m.step, m.status)),
                                  profile("telemetry"))
        self.node.create_subscription(Clock, topics.CLOCK,
                                      lambda m: setattr(self, "sim_t", stamp_s(m.clock)), 10)
        self.estop_pub = self.node.create_publisher(Bool, topics.ESTOP, profile("latched"))
        self.Bool = Bool

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.ex.spin_once(timeout_sec=0.005)

    def spin_until(self, pred, timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end and not pred():
            self.ex.spin_once(timeout_sec=0.005)
        return pred()

    def agents_driving(self, robots, status_ok: int = 0) -> bool:
        return all(self.tel[r] and self.tel[r][-1][2] == status_ok for r in robots)

    def first_zero_cmd_after(self, r, t0):
        return next((w for w, v, om in self.cmd[r] if w >= t0 and v == 0.0 and om == 0.0), None)

    def at_rest_since(self, r, stamp0):
        """Sim time of the first twist (stamped >= stamp0) from which the robot stays at rest."""
        tw = [(s, v, w) for _w, s, v, w in self.twist[r] if s >= stamp0 - 1e-9]
        rest = None
        for s, v, w in tw:
            if v < REST_V and w < REST_W:
                rest = s if rest is None else rest
            else:
                rest = None
        return rest

    def moving(self, r, since_wall) -> bool:
        return any(v >= REST_V or w >= REST_W for wl, _s, v, w in self.twist[r] if wl >= since_wall)

    def pushed_by(self, r, since_wall, radius: float) -> list:
        """What touched robot r from since_wall on: "payload" when it pressed on the payload
        (a stopped robot presses only when the payload is driven into it) and every robot that
        moved while within contact distance (2 radius + 3 cm) of it. A robot commanded zero moves
        only when something pushes it (physics.py: the drive has a bounded force)."""
        who = []
        if any(f > PUSH_F for wl, f in self.wrench[r] if wl >= since_wall):
            who.append("payload")
        mine = {st: (x, y) for wl, st, x, y in self.pose[r] if wl >= since_wall}
        for o in self.pose:
            if o == r or not self.moving(o, since_wall):
                continue
            # the simulator stamps every body of a frame alike: compare poses of one frame
            if any(st in mine and math.hypot(x - mine[st][0], y - mine[st][1]) < 2 * radius + 0.03
                   for wl, st, x, y in self.pose[o] if wl >= since_wall):
                who.append(o)
        return who

    def close(self) -> None:
        self.node.destroy_node()
        self.rclpy.shutdown(context=self.ctx)


def _start(out_dir: Path, n_agents: int, sim_params: dict, log, watchdogs=(), seed: int = 5):
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    from etcc_tools.launcher import ProcessSpec

    domain = random.Random(f"{os.getpid()}/{out_dir}").randint(20, 99)
    cfg = EpisodeConfig(task=str(long_task(out_dir)), n_agents=n_agents, policy="scripted",
                        seed=seed, mode="realtime", sim_params={"rate": 1.0, **sim_params},
                        time_limit=300,
                        agent_exit="ignore", domain_id=domain)
    run = EpisodeRun(cfg, out=log, log_dir=out_dir / "logs")
    for r in watchdogs:
        run.launcher.specs.append(ProcessSpec(f"watchdog_{r}", run=("etcc_agent", "cmd_watchdog"),
                                              params={"robot": r, "use_sim_time": True}))
    run.start()
    return cfg, run, Probe(cfg.robot_names(), domain)


def _stop(run, probe) -> None:
    probe.close()
    run.launcher.request_stop("measurement done")
    run.wait(60)


def _kill(run, r) -> None:
    p = next(p for p in run.launcher.procs if p.spec.name == f"agent_{r}")
    os.killpg(p.popen.pid, signal.SIGKILL)


def measure_stale_pose(out_dir, n_agents: int = 5, log=None) -> dict:
    """Remove robots from the mocap one after another; per robot: last valid pose -> zero cmd."""
    from etcc_agent import topics
    from etcc_msgs.srv import RemoveRobot

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    log = log or io.StringIO()
    cfg, run, pr = _start(out_dir, n_agents, {}, log)
    robots = cfg.robot_names()
    samples = []
    try:
        if not pr.spin_until(lambda: pr.agents_driving(robots), 120):
            raise RuntimeError(f"agents did not start driving; logs in {out_dir / 'logs'}")
        cli = pr.node.create_client(RemoveRobot, topics.SIM_REMOVE_ROBOT)
        for r in robots[:-1]:
            pr.spin_until(lambda: pr.cmd[r] and (pr.cmd[r][-1][1] != 0 or pr.cmd[r][-1][2] != 0), 5)
            driving = bool(pr.cmd[r]) and (pr.cmd[r][-1][1] != 0 or pr.cmd[r][-1][2] != 0)
            fut = cli.call_async(RemoveRobot.Request(name=r))
            pr.spin_until(fut.done, 20)
            pr.spin(1.5)
            last_pose = pr.pose[r][-1] if pr.pose[r] else None
            if last_pose is None:
                continue
            t_zero = pr.first_zero_cmd_after(r, last_pose[0])
            cmds_after = [c for c in pr.cmd[r] if c[0] > (t_zero or math.inf)]
            samples.append({"robot": r, "was_driving": driving,
                            "pose_to_zero_wall_s": (None if t_zero is None
                                                    else round(t_zero - last_pose[0], 4)),
                            "stayed_zero": all(v == 0 and w == 0 for _t, v, w in cmds_after)})
    finally:
        _stop(run, pr)
    xs = [s["pose_to_zero_wall_s"] for s in samples if s["was_driving"]]
    return {"what": "last valid pose -> zero cmd_vel (robot removed from the mocap)",
            "setup": f"sim realtime x1, rotation, {n_agents} agents, scripted, stale_after 0.3 s",
            "samples": samples, "pose_to_zero_wall_s": _stats(xs),
            "all_stopped": all(s["pose_to_zero_wall_s"] is not None and s["stayed_zero"]
                               for s in samples)}


def measure_estop(out_dir, n_agents: int = 5, repeats: int = 3, log=None) -> dict:
    """Engage the e-stop `repeats` times (releasing in between)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    log = log or io.StringIO()
    cfg, run, pr = _start(out_dir, n_agents, {}, log)
    robots = cfg.robot_names()
    samples = []
    try:
        if not pr.spin_until(lambda: pr.agents_driving(robots), 120):
            raise RuntimeError(f"agents did not start driving; logs in {out_dir / 'logs'}")
        for i in range(repeats):
            pr.spin(1.0)
            moving = [r for r in robots if pr.moving(r, time.monotonic() - 0.5)]
            t0, s0 = time.monotonic(), pr.sim_t
            pr.estop_pub.publish(pr.Bool(data=True))
            pr.spin(2.0)
            zero = {r: pr.first_zero_cmd_after(r, t0) for r in robots}
            rest = {r: pr.at_rest_since(r, s0) for r in robots}
            samples.append({
                "moving_before": moving,
                "cmd_zero_all_wall_s": (None if None in zero.values()
                                        else round(max(zero.values()) - t0, 4)),
                "at_rest_all_sim_s": (None if None in rest.values()
                                      else round(max(rest.values()) - s0, 4)),
                "per_robot_cmd_zero_wall_s": {r: None if z is None else round(z - t0, 4)
                                              for r, z in zero.items()}})
            pr.estop_pub.publish(pr.Bool(data=False))
            pr.spin_until(lambda: pr.agents_driving(robots), 10)
            pr.spin(1.0)
    finally:
        _stop(run, pr)
    return {"what": "/etcc/estop true -> every robot commanded zero (wall) / at rest (sim)",
            "setup": f"sim realtime x1, rotation, {n_agents} agents, scripted; "
                     f"rest: speed < {REST_V} m/s, |w| < {REST_W} rad/s",
            "samples": samples,
            "cmd_zero_all_wall_s": _stats([s["cmd_zero_all_wall_s"] for s in samples]),
            "at_rest_all_sim_s": _stats([s["at_rest_all_sim_s"] for s in samples])}


def _ended_stopped(s: dict) -> bool:
    """A killed agent's robot ended stopped. Under the simulator's cmd_timeout: at rest (the
    agent's last command stays on cmd_vel; the simulator stops the drive itself). Under
    cmd_watchdog: its zero in force on cmd_vel, and at rest unless something pushed the robot
    after that zero (a robot cannot hold against a payload driven into it)."""
    at_rest = s["kill_to_rest_sim_s"] is not None and not s["moving_3s_after"]
    if not s["watchdog"]:
        return at_rest
    zero = s["last_cmd_in_force"] in (None, [0.0, 0.0])
    return zero and (at_rest or bool(s["pushed_after_zero"]))


def measure_crash(out_dir, watchdog: bool, n_agents: int = 3, log=None) -> dict:
    """SIGKILL agents while their robots drive. watchdog=False: the simulator's cmd_timeout stops
    them. watchdog=True: the simulator never times out (a TurtleBot3), cmd_watchdog runs for all
    robots but the last, whose agent is killed too as the control."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    log = log or io.StringIO()
    sim = {"cmd_timeout": 1e6} if watchdog else {}
    robots = [f"tb3_{i + 1}" for i in range(n_agents)]
    guarded = robots[:-1] if watchdog else robots
    from etcc_agent.core.task import load_task
    cfg, run, pr = _start(out_dir, n_agents, sim, log, watchdogs=guarded if watchdog else ())
    radius = load_task(cfg.task).agent.radius
    samples = []
    try:
        if not pr.spin_until(lambda: pr.agents_driving(robots), 120):
            raise RuntimeError(f"agents did not start driving; logs in {out_dir / 'logs'}")
        pr.spin(3.0)   # the watchdogs are up and armed
        for r in robots:
            pr.spin_until(lambda: pr.moving(r, time.monotonic() - 0.3) and pr.cmd[r]
                          and (pr.cmd[r][-1][1] != 0 or pr.cmd[r][-1][2] != 0), 10)
            last = pr.cmd[r][-1] if pr.cmd[r] else (0, 0.0, 0.0)
            moving = pr.moving(r, time.monotonic() - 0.3)
            t0, s0 = time.monotonic(), pr.sim_t
            _kill(run, r)
            pr.spin(3.0)
            t_zero = pr.first_zero_cmd_after(r, t0)
            rest = pr.at_rest_since(r, s0)
            samples.append({
                "robot": r, "watchdog": watchdog and r in guarded, "moving_at_kill": moving,
                "last_cmd_before_kill": [round(last[1], 3), round(last[2], 3)],
                "kill_to_zero_cmd_wall_s": None if t_zero is None else round(t_zero - t0, 4),
                "kill_to_rest_sim_s": None if rest is None else round(rest - s0, 4),
                "moving_3s_after": pr.moving(r, time.monotonic() - 0.5),
                # from 0.3 s after its zero command on (one frame to stop, one to settle): a
                # robot that moves then was pushed, by the payload or a robot still driving
                "pushed_after_zero": pr.pushed_by(r, (t0 if t_zero is None else t_zero) + 0.3,
                                                  radius),
                "last_cmd_in_force": ([round(pr.cmd[r][-1][1], 3), round(pr.cmd[r][-1][2], 3)]
                                      if pr.cmd[r] else None)})
    finally:
        _stop(run, pr)
    stopped = [s for s in samples if s["watchdog"] or not watchdog]
    control = [s for s in samples if watchdog and not s["watchdog"]]
    timed = [s for s in stopped if s["moving_at_kill"]]   # a robot at rest already proves nothing
    return {"what": "agent SIGKILLed -> its robot at rest",
            "setup": (f"sim realtime x1, rotation, {n_agents} agents, scripted; "
                      + ("sim cmd_timeout disabled (a TurtleBot3), cmd_watchdog timeout 0.5 s on "
                         f"{guarded}, none on {robots[-1]} (control)" if watchdog
                         else "sim cmd_timeout 0.5 s (sim time)")),
            "samples": samples,
            "kill_to_rest_sim_s": _stats([s["kill_to_rest_sim_s"] for s in timed]),
            "kill_to_zero_cmd_wall_s": _stats([s["kill_to_zero_cmd_wall_s"] for s in stopped]),
            "not_moving_at_kill": [s["robot"] for s in stopped if not s["moving_at_kill"]],
            "all_stopped": all(_ended_stopped(s) for s in stopped),
            "pushed_after_zero": {s["robot"]: s["pushed_after_zero"] for s in stopped
                                  if s["watchdog"] and s["pushed_after_zero"]},
            "control_left_driving": [s["robot"] for s in control
                                     if s["last_cmd_in_force"]
                                     and any(abs(x) > 0 for x in s["last_cmd_in_force"])],
            "control_moving_3s_after": [s["robot"] for s in control if s["moving_3s_after"]]}
