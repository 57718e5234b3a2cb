"""sim_node: the pymunk world on ROS 2, impersonating the OptiTrack bridge.

    ros2 run etcc_sim sim_node --ros-args -p task:=rotation -p n_agents:=5 -p mode:=lockstep

Publishes, every control period, exactly what etcc_mocap_bridge publishes (etcc_agent.topics):
/mocap/<body>/pose (PoseStamped, frame `world`, best-effort keep-last 1, stamped with the frame
time), /mocap/<body>/twist, /mocap/status; plus each robot's true contact wrench on
/<robot>/contact_wrench (the topic the hardware estimator publishes), the goal on /etcc/goal
(latched) and /clock. It drives robot i from /<robot>/cmd_vel (Twist or TwistStamped, a
parameter) and stops a robot whose last command is older than `cmd_timeout` (sim seconds): like the
TurtleBot3 firmware's heartbeat, a dead agent leaves its robot stopped (marked on
/etcc/sim/cmd_timeout, CMD_TIMEOUT, so the bag shows it).

Modes: `realtime` (wall clock x `rate`), `fast` (as fast as it can), `lockstep` (the world advances
to step k+1 only once every live agent has published its telemetry for step k, or after
`lockstep_timeout` wall seconds: deterministic tests; `max_rate` > 0 caps it at that many times real
time). Services: /sim/reset, /sim/add_robot,
/sim/remove_robot. With `episodes` > 0 the node exits 0 after that many episodes (printing each
episode's metrics), so a launch can end on it. With `truth_prefix` (e.g. /sim/truth) the mocap
topics and true contact wrenches go under that prefix instead, and etcc_mocap_bridge's NatNet
emulator, bridge and wrench estimator publish the contract topics (the hardware path, closed loop).
"""
from __future__ import annotations

import json
import math
import re
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped, WrenchStamped
from rclpy.node import Node
from rclpy.time import Time
from rosgraph_msgs.msg import Clock

from etcc_agent import topics
from etcc_agent.core import metrics
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.qos import profile
from etcc_agent.rosnode import EXECUTORS, make_executor, run_node, spin_for
from etcc_msgs.msg import AgentTelemetry, MocapFrame, MocapStatus
from etcc_msgs.srv import AddRobot, RemoveRobot, ResetEpisode
from etcc_sim.physics import World

#: std_msgs/String, JSON {"step", "episode", "dropped": [robots], "why": {robot: reason}}: published
#: (reliable) for every lockstep step the world advanced without an agent's telemetry, so the bag
#: shows which steps ran without whom (the recorder records /etcc/...).
AGENTS_DROPPED = "/etcc/sim/agents_dropped"

#: std_msgs/String, JSON {"episode", "step", "t", "robot", "last_cmd": [v, w], "last_cmd_t"}:
#: published (reliable) once each time `cmd_timeout` zeroes a robot's command (t, last_cmd_t: sim
#: seconds), so the bag shows from which step the simulator applied zero to it; the command stays
#: zero until that robot's next /<robot>/cmd_vel (also in the bag).
CMD_TIMEOUT = "/etcc/sim/cmd_timeout"


def _quat(yaw: float):
    return 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


class SimNode(Node):
    def __init__(self, **node_kwargs):
        super().__init__("etcc_sim", **node_kwargs)
        p = self.declare_parameter
        self.task = load_task(task_path(p("task", "rotation").value))
        n = int(p("n_agents", 0).value) or self.task.team.n_default
        robots = list(p("robots", [""]).value)
        robots = [r for r in robots if r] or [f"tb3_{i + 1}" for i in range(n)]
        self.robots = [topics.check_name(r) for r in robots]
        self.seed = int(p("seed", 0).value)
        self._timing_params()
        # events (default): rclpy's EventsExecutor, half the simulator's CPU per period
        # (benchmarks/graph_bench.md); single: the SingleThreadedExecutor
        self.executor_kind = p("executor", "events").value
        if self.executor_kind not in EXECUTORS:
            raise ValueError(f"executor must be one of {EXECUTORS}, got {self.executor_kind!r}")
        self.wait_recorder = bool(p("wait_for_recorder", False).value)
        self.recorder_matched: dict[str, int] = {}
        if self.wait_recorder:
            from std_msgs.msg import String

            def on_matched(m):
                try:
                    self.recorder_matched = {str(k): int(v) for k, v in json.loads(m.data).items()}
                except (ValueError, TypeError, AttributeError):
                    self.get_logger().warning("ignoring a malformed recorder status")
            self.create_subscription(String, topics.RECORDER_MATCHED, on_matched, 10)
        self.episodes = int(p("episodes", 0).value)
        self.cmd_type = p("cmd_vel_type", "TwistStamped").value
        # "" (default): publish the mocap contract topics. A prefix such as "/sim/truth" publishes
        # poses, twists, status and true contact wrenches under it instead (<prefix>/mocap/...,
        # <prefix>/<robot>/contact_wrench), so that a NatNet emulator + bridge_node + wrench
        # estimator stand in for them (the hardware path in closed loop, etcc_mocap_bridge).
        self.truth_prefix = str(p("truth_prefix", "").value).rstrip("/")
        if self.truth_prefix and not re.fullmatch(r"(/[A-Za-z][A-Za-z0-9_]*)+", self.truth_prefix):
            raise ValueError(
                f"truth_prefix must be empty or like /sim/truth, got {self.truth_prefix!r}"
            )
        if self.cmd_type not in ("Twist", "TwistStamped"):
            raise ValueError(f"cmd_vel_type must be Twist or TwistStamped, got {self.cmd_type!r}")
        if len(set(self.robots)) != len(self.robots):
            raise ValueError(f"robot names must be unique: {self.robots}")
        self.world = World(self.task, n_agents=len(self.robots), seed=self.seed)
        self.dT = self.task.control.dT

        self.clock_pub = self.create_publisher(Clock, topics.CLOCK, 10)
        self.goal_pub = self.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
        self.frame_pub = self.create_publisher(
            MocapFrame, self.truth_prefix + topics.MOCAP_FRAME, profile("mocap")
        )
        self.status_pub = self.create_publisher(
            MocapStatus, self.truth_prefix + topics.MOCAP_STATUS, profile("status")
        )
        self.pose_pubs, self.twist_pubs, self.wrench_pubs, self.cmd_subs = {}, {}, {}, {}
        self._body_pubs(topics.PAYLOAD)
        self.cmd: dict[str, tuple[float, float, float]] = {}   # robot -> (v, w, sim time received)
        self.timed_out: set[str] = set()
        self.telemetry_step: dict[str, int] = {}
        self._all_in = None    # lockstep: a Future done once every live agent reported _wait_k
        self._wait_k = -1
        self.telemetry_seen: dict[str, float] = {}             # robot -> wall time last heard
        # lockstep: agents a step timed out on and that have not reported since; not waited for
        # again until they report (judged by steps, not by the age of their last telemetry: the
        # simulator's own wait for one hung agent ages everyone else's telemetry too)
        self.given_up: set[str] = set()
        from std_msgs.msg import String
        self._String = String
        self.dropped_pub = self.create_publisher(String, AGENTS_DROPPED, 10)
        self.cmd_timeout_pub = self.create_publisher(String, CMD_TIMEOUT, 10)
        # robot -> steps of this episode advanced without it
        self.dropped_steps: dict[str, int] = {}
        self.dropped_now: set[str] = set()        # robots the last step went on without
        for r in self.robots:
            self._robot_interfaces(r)
        self.create_service(ResetEpisode, topics.SIM_RESET, self._srv_reset)
        self.create_service(AddRobot, topics.SIM_ADD_ROBOT, self._srv_add)
        self.create_service(RemoveRobot, topics.SIM_REMOVE_ROBOT, self._srv_remove)
        self.frame = 0
        self.episode = 0
        # ROS time = t_base + world.t. It starts at 1 s (0 means "no clock yet" to every node)
        # and never runs backwards: a reset moves t_base past the old episode's end.
        self.t_base = float(p("time_offset", 1.0).value)
        self.history: list[np.ndarray] = []
        self.get_logger().info(
            f"task {self.task.name}, robots {self.robots}, mode {self.mode}, seed {self.seed}"
        )

    def _timing_params(self) -> None:
        """The timing mode and its waits (docs/ros_graph.md, "Timing modes of the simulator")."""
        p = self.declare_parameter
        self.mode = p("mode", "lockstep").value
        if self.mode not in ("realtime", "fast", "lockstep"):
            raise ValueError(f"mode must be realtime, fast or lockstep, got {self.mode!r}")
        self.rate = float(p("rate", 1.0).value)
        # lockstep: at most this many times real time (0: as fast as the agents answer). 1.0 paces
        # a lockstep run like the robots (a viewer, or a process joining at wall-clock speed)
        self.max_rate = float(p("max_rate", 0.0).value)
        if not (math.isfinite(self.max_rate) and self.max_rate >= 0.0):
            raise ValueError(f"max_rate must be >= 0 (0: no cap), got {self.max_rate!r}")
        self.cmd_timeout = float(p("cmd_timeout", 0.5).value)
        self.lockstep_timeout = float(p("lockstep_timeout", 2.0).value)
        # before frame 0, wait (at most start_timeout) until every robot's agent is up and knows
        # every other robot (wait_for_start); lockstep by default. Episodes (etcc_tools.episode)
        # ask for it in realtime too: without it the agents' discovery fell into the first
        # control steps
        self.wait_for_agents = bool(p("wait_for_agents", self.mode == "lockstep").value)
        self.start_timeout = float(p("start_timeout", 30.0).value)
        # wall s after all agents are up, before frame 0
        self.settle = float(p("settle", 1.0).value)

    # ------------------------------------------------------------------ interfaces
    def _body_pubs(self, body: str) -> None:
        pre = self.truth_prefix
        self.pose_pubs[body] = self.create_publisher(
            PoseStamped, pre + topics.mocap_pose(body), profile("mocap")
        )
        self.twist_pubs[body] = self.create_publisher(
            TwistStamped, pre + topics.mocap_twist(body), profile("mocap")
        )

    def _robot_interfaces(self, r: str) -> None:
        self._body_pubs(r)
        self.wrench_pubs[r] = self.create_publisher(
            WrenchStamped, self.truth_prefix + topics.contact_wrench(r), profile("wrench")
        )
        cls = TwistStamped if self.cmd_type == "TwistStamped" else Twist
        self.cmd_subs[r] = self.create_subscription(
            cls, topics.cmd_vel(r), lambda m, r=r: self._on_cmd(r, m), profile("cmd_vel")
        )
        self.create_subscription(
            AgentTelemetry, topics.telemetry(r), self._on_telemetry, profile("telemetry")
        )

    def _drop_robot_interfaces(self, r: str) -> None:
        for d in (self.pose_pubs, self.twist_pubs, self.wrench_pubs):
            self.destroy_publisher(d.pop(r))
        self.destroy_subscription(self.cmd_subs.pop(r))
        self.cmd.pop(r, None)
        self.telemetry_step.pop(r, None)
        self.telemetry_seen.pop(r, None)
        self.given_up.discard(r)

    def _on_cmd(self, r: str, m) -> None:
        tw = m.twist if isinstance(m, TwistStamped) else m
        v, w = tw.linear.x, tw.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            self.get_logger().warning(f"{r}: non-finite cmd_vel ignored; robot stopped")
            v, w = 0.0, 0.0
        self.cmd[r] = (float(v), float(w), self.sim_time())

    def _on_telemetry(self, m: AgentTelemetry) -> None:
        if m.robot in self.robots:
            self.telemetry_step[m.robot] = max(self.telemetry_step.get(m.robot, -1), int(m.step))
            self.telemetry_seen[m.robot] = time.monotonic()
            self.given_up.discard(m.robot)
            f = self._all_in
            if f is not None and not f.done() and not self._waiting(self._wait_k):
                f.set_result(True)      # ends wait_agents' spin at once

    def _waiting(self, k: int) -> list[str]:
        return [r for r in self.live_agents() if self.telemetry_step.get(r, -1) < k]

    # ------------------------------------------------------------------ services
    def _srv_reset(self, req, res):
        if req.n_agents and req.n_agents != len(self.robots):
            res.success, res.message = False, "changing N on reset: use add_robot / remove_robot"
            return res
        seed = int(req.seed) if req.seed >= 0 else int(self.world.rng.integers(2**31))
        self._reset(seed)
        res.success, res.message, res.seed = True, f"episode reset with seed {seed}", seed
        return res

    def _srv_add(self, req, res):
        try:
            name = topics.check_name(req.name)
        except ValueError as e:
            res.success, res.message = False, str(e)
            return res
        if name in self.robots or name == topics.PAYLOAD:
            res.success, res.message = False, f"{name} exists already"
            return res
        if not all(math.isfinite(x) for x in (req.x, req.y, req.yaw)):
            res.success, res.message = False, "non-finite pose"
            return res
        st = self.world.state
        if len(self.robots) + 1 > self.task.team.n_max:
            res.success, res.message = (
                False,
                f"the task allows at most {self.task.team.n_max} robots",
            )
            return res
        apos = np.vstack([st.agent_pos, [[req.x, req.y]]])
        ayaw = np.append(st.agent_yaw, req.yaw)
        avel = np.vstack([st.agent_vel, [[0.0, 0.0]]])
        self.world.rebuild(apos, ayaw, avel)
        self.robots.append(name)
        self._robot_interfaces(name)
        res.success, res.message = True, f"added {name} at ({req.x:.2f}, {req.y:.2f})"
        self.get_logger().info(res.message)
        return res

    def _srv_remove(self, req, res):
        if req.name not in self.robots:
            res.success, res.message = False, f"no robot {req.name!r}"
            return res
        if len(self.robots) - 1 < 1:
            res.success, res.message = False, "cannot remove the last robot"
            return res
        i = self.robots.index(req.name)
        st = self.world.state
        keep = [j for j in range(len(self.robots)) if j != i]
        self.world.rebuild(st.agent_pos[keep], st.agent_yaw[keep], st.agent_vel[keep])
        self.robots.pop(i)
        self._drop_robot_interfaces(req.name)
        res.success, res.message = True, f"removed {req.name}"
        self.get_logger().info(res.message)
        return res

    # ------------------------------------------------------------------ publishing
    def sim_time(self) -> float:
        return self.t_base + self.world.t

    def global_step(self) -> int:
        """The control-step index agents compute from ROS time: round(time / dT)."""
        return int(round(self.sim_time() / self.dT))

    def _stamp(self):
        return Time(seconds=self.sim_time()).to_msg()

    def _publish_goal(self) -> None:
        st = self.world.state
        m = PoseStamped()
        m.header.stamp, m.header.frame_id = self._stamp(), topics.WORLD_FRAME
        m.pose.position.x, m.pose.position.y = float(st.goal_pos[0]), float(st.goal_pos[1])
        m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = (
            _quat(st.goal_yaw)
        )
        self.goal_pub.publish(m)

    def _publish_body(self, body, pos, yaw, vel, omega, stamp) -> None:
        """The body's PoseStamped and TwistStamped, each only while something subscribes to it
        (agents read /mocap/frame; a message nobody reads costs ~18 us to build and publish, 18
        a frame at N = 8): a subscriber that joins gets the next frame, as from the bridge."""
        if self.pose_pubs[body].get_subscription_count():
            self._publish_pose(body, pos, yaw, stamp)
        if self.twist_pubs[body].get_subscription_count():
            self._publish_twist(body, vel, omega, stamp)

    def _publish_pose(self, body, pos, yaw, stamp) -> None:
        m = PoseStamped()
        m.header.stamp, m.header.frame_id = stamp, topics.WORLD_FRAME
        m.pose.position.x, m.pose.position.y = float(pos[0]), float(pos[1])
        m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = (
            _quat(yaw)
        )
        self.pose_pubs[body].publish(m)

    def _publish_twist(self, body, vel, omega, stamp) -> None:
        t = TwistStamped()
        t.header.stamp, t.header.frame_id = stamp, topics.WORLD_FRAME
        t.twist.linear.x, t.twist.linear.y, t.twist.angular.z = (
            float(vel[0]),
            float(vel[1]),
            float(omega),
        )
        self.twist_pubs[body].publish(t)

    def _bodies(self, st) -> list:
        """``(name, position, yaw, velocity, yaw rate)`` of the payload and every robot: what the
        per-body topics and the frame publish, built once per frame."""
        payload = (topics.PAYLOAD, st.payload_pos, st.payload_yaw, st.payload_vel, st.payload_omega)
        return [payload] + [
            (r, st.agent_pos[i], st.agent_yaw[i], st.agent_vel[i], st.agent_omega[i])
            for i, r in enumerate(self.robots)
        ]

    def _frame_msg(self, bodies, stamp) -> MocapFrame:
        """The frame as one MocapFrame: the same bodies, values and stamp as the per-body topics."""
        m = MocapFrame()
        m.header.stamp, m.header.frame_id = stamp, topics.WORLD_FRAME
        m.frame = self.frame & 0xFFFFFFFF
        m.bodies = [b[0] for b in bodies]
        poses, twists = [], []
        for _, pos, yaw, vel, omega in bodies:  # the values _publish_body puts in its messages
            poses += [float(pos[0]), float(pos[1]), 0.0, *_quat(yaw)]
            twists += [float(vel[0]), float(vel[1]), 0.0, 0.0, 0.0, float(omega)]
        m.poses, m.twists = poses, twists
        return m

    def publish_frame(self) -> None:
        st, stamp = self.world.state, self._stamp()
        bodies = self._bodies(st)
        for name, pos, yaw, vel, omega in bodies:
            self._publish_body(name, pos, yaw, vel, omega, stamp)
        self.frame_pub.publish(self._frame_msg(bodies, stamp))
        for i, r in enumerate(self.robots):
            w = WrenchStamped()
            w.header.stamp, w.header.frame_id = stamp, topics.WORLD_FRAME
            w.wrench.force.x, w.wrench.force.y = float(st.f[i, 0]), float(st.f[i, 1])
            w.wrench.torque.z = float(st.tau[i])
            self.wrench_pubs[r].publish(w)
        if self.status_pub.get_subscription_count():
            s = MocapStatus()
            s.header.stamp, s.header.frame_id = stamp, topics.WORLD_FRAME
            s.frame = self.frame
            s.bodies = [topics.PAYLOAD, *self.robots]
            s.tracked = [True] * len(s.bodies)
            s.rate_hz = float(1.0 / self.dT)
            self.status_pub.publish(s)
        c = Clock()
        c.clock = stamp
        self.clock_pub.publish(c)
        self.frame += 1

    # ------------------------------------------------------------------ stepping
    def _reset(self, seed: int) -> None:
        if self.world.t > 0:
            self.t_base = self.dT * (self.global_step() + 1)
        self.world.reset(seed)
        if len(self.robots) != self.world.n:
            raise RuntimeError("internal: robot list and world disagree")
        self.history = []
        self.step_k = 0
        self.dropped_steps, self.dropped_now = {}, set()
        self.cmd.clear()
        self._publish_goal()
        self.get_logger().info(
            f"episode {self.episode} (seed {seed}): goal yaw {self.world.state.goal_yaw:+.3f} rad"
        )

    def commands(self) -> np.ndarray:
        """The commands for the next period; a robot whose last cmd_vel is older than
        `cmd_timeout` gets zero (one log line and one CMD_TIMEOUT message when it happens)."""
        u = np.zeros((len(self.robots), 2))
        for i, r in enumerate(self.robots):
            v, w, t_rx = self.cmd.get(r, (0.0, 0.0, -1e9))
            if self.sim_time() - t_rx <= self.cmd_timeout + 1e-9:
                u[i] = v, w
                self.timed_out.discard(r)
            elif r in self.cmd and r not in self.timed_out:
                self.timed_out.add(r)
                self.get_logger().warning(
                    f"{r}: no cmd_vel for {self.sim_time() - t_rx:.2f} s: robot stopped"
                )
                self.cmd_timeout_pub.publish(self._String(data=json.dumps(
                    {"episode": self.episode, "step": self.step_k, "t": round(self.sim_time(), 6),
                     "robot": r, "last_cmd": [v, w], "last_cmd_t": round(t_rx, 6)})))
        return u

    def live_agents(self) -> list[str]:
        """Agents a lockstep step waits for: heard of, and not given up on (a step timed out on
        them and they have not reported since)."""
        return [r for r in self.robots if r in self.telemetry_seen and r not in self.given_up]

    def spin_for(self, executor, seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            left = end - time.monotonic()
            if left <= 0:
                break
            spin_for(executor, min(left, 0.05))    # every event until then, in one call

    def wait_agents(self, executor) -> None:
        """lockstep: until every live agent reported step k (or the timeout). Never silently: an
        agent the step goes on without (timed out now, or silent for longer than the timeout
        already) is logged when it happens, marked on AGENTS_DROPPED and counted in the summary."""
        from rclpy.task import Future

        k = self.global_step()
        t0 = time.monotonic()
        while rclpy.ok():
            waiting = self._waiting(k)
            if not waiting:
                break
            left = self.lockstep_timeout - (time.monotonic() - t0)
            if left < 0:
                self.given_up.update(waiting)
                break
            # one executor call until the last telemetry of step k is in (_on_telemetry), not
            # one call per message: at N = 8 a lockstep period handles ~20 messages here
            self._all_in, self._wait_k = Future(), k
            spin_for(executor, min(left + 1e-3, 0.05), self._all_in)
        self._all_in = None
        now = time.monotonic()
        why = {}
        for r in self.robots:
            if r not in self.telemetry_seen or self.telemetry_step.get(r, -1) >= k:
                continue   # an agent never heard of (a robot added without one) is not waited for
            age = now - self.telemetry_seen[r]
            why[r] = (
                f"silent for {age:.1f} s (given up on at an earlier step)"
                if r in self.given_up and age > self.lockstep_timeout + 0.5
                else f"no telemetry for step {k} within {self.lockstep_timeout} s"
            )
        self._mark_dropped(k, why)

    def _mark_dropped(self, k: int, why: dict) -> None:
        new = sorted(set(why) - self.dropped_now)
        back = sorted(self.dropped_now - set(why))
        if new:
            self.get_logger().warning(f"step {k}: going on without {new} ("
                                      + "; ".join(f"{r}: {why[r]}" for r in new) + ")")
        if back:
            self.get_logger().info(f"step {k}: {back} reported again")
        self.dropped_now = set(why)
        for r in why:
            self.dropped_steps[r] = self.dropped_steps.get(r, 0) + 1
        if why:
            self.dropped_pub.publish(self._String(data=json.dumps(
                {"step": k, "episode": self.episode, "dropped": sorted(why), "why": why})))

    def wait_for_start(self, executor) -> None:
        """wait_for_agents: before the first frame, wait until every robot's agent is on the graph
        (it publishes telemetry), then `settle` more seconds so that late joiners (a recorder
        rescanning the graph) subscribe to everything before the first control step."""
        def not_ready():
            out = [r for r in self.robots if self.count_publishers(topics.telemetry(r)) == 0]
            # every agent has found every other robot: both ends publish on each pair topic
            out += [f"{a}<->{b}" for i, a in enumerate(self.robots) for b in self.robots[i + 1:]
                    if self.count_publishers(topics.pair_estimate(a, b)) < 2]
            if self.wait_recorder:  # the recorder's subscriptions matched every agent publisher
                m = self.recorder_matched
                out += [
                    f"recorder on {a}<->{b}"
                    for i, a in enumerate(self.robots)
                    for b in self.robots[i + 1 :]
                    if m.get(topics.pair_estimate(a, b), 0) < 2
                    or m.get(topics.pair_request(a, b), 0) < 2
                ]
                out += [f"recorder on {r}" for r in self.robots
                        if m.get(topics.telemetry(r), 0) < 1 or m.get(topics.cmd_vel(r), 0) < 1]
            return out

        t0 = time.monotonic()
        while rclpy.ok() and time.monotonic() - t0 < self.start_timeout:
            if not not_ready():
                self.get_logger().info("all agents are up and know each other")
                break
            self.spin_for(executor, 0.1)
        else:
            self.get_logger().warning(f"starting although not ready: {not_ready()}")
        self.spin_for(executor, self.settle)
        for r in self.robots:   # they count as live from now on (so that step 0 waits for them)
            self.telemetry_seen.setdefault(r, time.monotonic())
        self.given_up.clear()

    def episode_summary(self) -> dict:
        st = self.world.state
        e = st.error()
        yaw_err = np.array([h[2] for h in self.history]) if self.history else np.zeros(1)
        # P (time to within 10 deg) is defined for a task that tracks yaw (rotation)
        P = (
            metrics.transport_time(yaw_err, self.dT, 10.0)
            if self.task.goal.track_yaw
            else float("nan")
        )
        out = {
            "episode": self.episode,
            "task": self.task.name,
            "robots": list(self.robots),
            "steps": self.step_k,
            "t": round(st.t, 3),
            "error_pos": float(np.hypot(e[0], e[1])),
            "error_yaw_deg": float(np.degrees(abs(e[2]))),
            "P": None if not np.isfinite(P) else float(P),
            "success": bool(self.task.success.check(e)),
        }
        if self.mode == "lockstep":  # robot -> steps the world advanced without its telemetry
            out["agents_dropped"] = dict(sorted(self.dropped_steps.items()))
        return out

    def run(self, executor) -> int:
        self._reset(self.seed)
        if self.wait_for_agents:
            self.wait_for_start(executor)
        steps = self.task.control.steps
        t_wall0 = time.monotonic()
        sim0 = self.world.t
        while rclpy.ok():
            self.publish_frame()
            if self.mode == "lockstep":
                self.wait_agents(executor)
                if self.max_rate > 0.0:
                    self.spin_for(executor, t_wall0 + (self.world.t - sim0 + self.dT)
                                  / self.max_rate - time.monotonic())
            elif self.mode == "realtime":
                self.spin_for(
                    executor,
                    max(
                        0.0,
                        t_wall0 + (self.world.t - sim0 + self.dT) / self.rate - time.monotonic(),
                    ),
                )
            else:
                executor.spin_once(timeout_sec=0.0)
            if self.step_k >= steps:
                summary = self.episode_summary()
                print("EPISODE " + json.dumps(summary), flush=True)
                self.episode += 1
                if self.episodes and self.episode >= self.episodes:
                    return 0
                self.seed += 1
                self._reset(self.seed)
                t_wall0, sim0 = time.monotonic(), self.world.t
                continue
            self.world.step(self.commands())
            self.history.append(self.world.state.error())
            self.step_k += 1
        return 0


def _run(node) -> int:
    ex = make_executor(node.executor_kind, context=node.context)
    ex.add_node(node)
    return node.run(ex)


def main(argv=None) -> int:
    return run_node(
        "sim_node", SimNode, (TaskError, ValueError, RuntimeError), spin=_run, argv=argv
    )


if __name__ == "__main__":
    sys.exit(main())
