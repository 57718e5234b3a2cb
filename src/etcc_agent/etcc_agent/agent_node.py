"""agent_node: one etcc agent per robot (paper Algorithm 1, distributed over ROS 2).

    ros2 run etcc_agent agent_node --ros-args -p robot:=tb3_1 -p task:=rotation \
        -p policy:=policies/rotation_ours -p use_sim_time:=true

The control step itself (frame wait, input checks, grouping, handshake, dT/dt consensus rounds,
policy, telemetry content) is `etcc_agent.core.control_step.ControlStep`, ROS-free; this node is
its adapter: it declares the parameters, turns messages into the plain values the step takes,
feeds it ROS time (every /clock message under sim time, else a wall timer at dT/10) and its
wall-clock timers, and publishes the actions it returns as messages (signing link messages).

Safety: zero velocity on stale or invalid input, on invalid policy output, on e-stop (latched
/etcc/estop, true stops, false releases), on any exception in a step, and on shutdown (SIGINT,
SIGTERM: zero three times, then exit 0; etcc_agent.rosnode). Staleness is judged twice: on the
stamps in ROS time (`stale_after`) and on the wall-clock time since the own and the payload pose
last *arrived* (`wall_stale_after`, checked every 20 ms also between steps), so a dead pose source
or a frozen /clock stops the robot (docs/safety.md). The node is named `etcc_agent_<robot>`.
"""
from __future__ import annotations

import re
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped, WrenchStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Bool

from etcc_agent import topics
from etcc_agent.controller import ControllerError, load_controller
from etcc_agent.core import auth, control_step as cs
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.msgconv import stamp_s
from etcc_agent.qos import profile
from etcc_msgs.msg import AgentTelemetry, Estimate, LinkRequest
from etcc_agent.rosnode import (EXECUTORS, SimModeQuery, check_parameters, ignore_local_endpoints,
                                param_from_args, run_node)

POSE_RE = re.compile(r"^/mocap/([A-Za-z][A-Za-z0-9_]*)/pose$")
WATCHDOG_PERIOD = 0.02  # [s] wall clock: how often staleness is checked between steps
DEADLINE_CHECK = 0.01    # [s] periodic check of the running phase's deadline (backs the one-shot)
# [s] wall clock: how often the graph is searched for new robots. Timed by the agent itself, not by
# a timer of that period: under rclpy's EventsExecutor a timer due while its queue is busy can be
# dispatched several times at once (every timer-manager update enqueues it again), and each call
# moves rcl's next call time one period on, so a burst of n silenced a 1 s discovery timer for
# n s (a CI failure: an agent never saw a robot added 11 s before the end)
DISCOVER_PERIOD = 1.0
REPLAY_WIDTH = 8   # authentic link messages older than the sender's newest step - this are refused
LINK_QUEUE = 1000  # reader queue of a pair topic: 1 s of a 1 kHz flood before real messages are pushed out
LINK_DRAIN = 200   # queued link messages taken per executor wake-up
#: state of the control step that the node shows under its own name (tests and tools read them)
STEP_ATTRS = ("controller", "scheme", "rounds", "k", "K", "dT", "dt", "v_max", "w_max", "stale_after",
              "wall_stale_after", "step_budget", "budget_given", "estop", "bad_inputs", "step_k", "phase",
              "hs", "buf", "early_req", "early_est", "dropped", "prof", "tracks", "sim_mode", "last_cmd",
              "deadline", "t_tick", "budget", "profile_summary", "_set_deadline")


def agent_node_name(robot) -> str:
    """`etcc_agent_<robot>`: every agent its own node (and parameter services); `etcc_agent` when
    the robot is not known yet (the node then refuses to start for want of it)."""
    try:
        return f"etcc_agent_{topics.check_name(robot)}"
    except ValueError:
        return "etcc_agent"


class AgentNode(Node):
    def __init__(self, node_name: str | None = None, **node_kwargs):
        if node_name is None:
            given = [p.value for p in node_kwargs.get("parameter_overrides") or [] if p.name == "robot"]
            node_name = agent_node_name(given[-1] if given else None)
        super().__init__(node_name, **node_kwargs)
        self.sm = self._make_step()
        self.robot = self.sm.robot
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.cmd_pub = self.create_publisher(TwistStamped if self.cmd_is_stamped else Twist,
                                             topics.cmd_vel(self.robot), profile("cmd_vel"))
        self.tel_pub = self.create_publisher(AgentTelemetry, topics.telemetry(self.robot), profile("telemetry"))
        sm, sub = self.sm, self.create_subscription
        sub(WrenchStamped, topics.contact_wrench(self.robot), lambda m: self._feed(
            sm.on_wrench, m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z, stamp_s(m.header.stamp)),
            profile("wrench"))
        sub(TwistStamped, topics.mocap_twist(topics.PAYLOAD), lambda m: self._feed(
            sm.on_payload_twist, m.twist.linear.x, m.twist.linear.y, m.twist.angular.z,
            stamp_s(m.header.stamp)), profile("mocap"))
        sub(PoseStamped, topics.GOAL, lambda m: self._feed(sm.on_goal, *_pose_values(m)), profile("latched"))
        sub(Bool, topics.ESTOP, lambda m: self._feed(sm.on_estop, bool(m.data)), profile("latched"))
        self.pose_subs: dict[str, object] = {}
        self.pair_pubs: dict[str, tuple] = {}
        self._subscribe_pose(topics.PAYLOAD)
        self._subscribe_pose(self.robot)
        self._discover()     # and again every DISCOVER_PERIOD, from _housekeeping and _tick
        # The step starts when ROS time crosses k*dT: on every /clock message under sim time
        # (exact, lockstep-safe), else from a wall timer at dT/10.
        if sm.use_sim_time:
            from rosgraph_msgs.msg import Clock as ClockMsg
            sub(ClockMsg, topics.CLOCK, lambda m: self._tick(stamp_s(m.clock)), 10)
        else:
            self.create_timer(sm.dT / 10.0, self._tick, clock=self.wall)
        # one-shot wake-up at the running phase's deadline (cs.Wake); messages advance the step
        # themselves, so nothing polls while the agent waits
        self.pump = self.create_timer(1.0, self._on_pump, clock=self.wall)
        self.pump.cancel()
        # ... and a coarse periodic check of the same deadline: a re-armed one-shot timer was
        # seen not to fire (agents silent for 2 s until the simulator went on without them,
        # after a partner was SIGKILLed); this bounds such a miss to DEADLINE_CHECK
        self.create_timer(DEADLINE_CHECK, self._housekeeping, clock=self.wall)
        self.create_timer(WATCHDOG_PERIOD, lambda: self._feed(sm.watchdog), clock=self.wall)
        self.sim_query = None
        if sm.use_sim_time and ((not self.wall_stale_given and sm.wall_stale_after > 0)
                                or (not sm.budget_given and sm.step_budget > 0)):
            self.sim_query = SimModeQuery(self, lambda mode: self._feed(
                sm.set_sim_mode, mode, self.wall_stale_given))
        check_parameters(self, "agent_node")

    def _make_step(self) -> cs.ControlStep:
        """Read the parameters and build the control step (ValueError on a bad one)."""
        p = self.declare_parameter
        robot = p("robot", "").value
        if not robot:
            raise ValueError("parameter 'robot' is required (e.g. -p robot:=tb3_1)")
        robot = topics.check_name(robot)
        task = load_task(task_path(p("task", "rotation").value))
        ctl = task.control
        num = {name: p(name, default).value for name, default in (
            ("dT", ctl.dT), ("dt", ctl.dt), ("k", ctl.k), ("K", task.team.K),
            ("v_max", 0.21),                  # TurtleBot3 Burger firmware clamp
            ("w_max", 2.6), ("stale_after", 0.3),
            # wall seconds since the own or the payload pose last arrived (0: off); under a
            # lockstep simulator off unless given (sim time, and the world, stand still there)
            ("wall_stale_after", 0.2),
            # waits of one step (wall clock), each capped by the step budget: the step is over
            # step_budget after its tick (0: no cap; off under a lockstep simulator unless given)
            ("frame_wait", 0.02), ("handshake_timeout", 0.03), ("round_timeout", 0.012),
            ("step_budget", 0.085), ("quiet_after", 3), ("seed", 0), ("n_agents", 0))}
        n_mode = p("n_mode", "param").value           # "param" | "tracked"
        self.executor_kind = p("executor", "events").value      # rosnode.EXECUTORS
        prof = bool(p("profile", False).value)        # PROFILE line (where the periods went) at exit
        missing = p("missing", "skip").value
        cmd_type = p("cmd_vel_type", "TwistStamped").value
        policy = p("policy", "scripted").value
        if cmd_type not in ("Twist", "TwistStamped"):
            raise ValueError(f"cmd_vel_type must be Twist or TwistStamped, got {cmd_type!r}")
        cs.check_settings(float(num["dT"]), n_mode, missing, float(num["step_budget"]))
        if self.executor_kind not in EXECUTORS:
            raise ValueError(f"executor must be one of {EXECUTORS}, got {self.executor_kind!r}")
        controller = load_controller(policy, task)
        scheme = p("scheme", controller.scheme or "ours").value
        self.cmd_is_stamped = cmd_type == "TwistStamped"
        self.wall_stale_given = "wall_stale_after" in self._parameter_overrides
        verifier = self._load_keys(robot, p("auth", "hmac").value, p("key_file", "").value)
        ros_now = lambda: self.get_clock().now().nanoseconds * 1e-9    # noqa: E731
        sm = cs.ControlStep(
            robot, task, controller, ros_now=ros_now, payload=topics.PAYLOAD, dT=num["dT"], dt=num["dt"],
            gain=num["k"], K=num["K"], scheme=scheme, n_mode=n_mode, n_param=num["n_agents"],
            stale_after=num["stale_after"], wall_stale_after=num["wall_stale_after"],
            frame_wait=num["frame_wait"], hs_timeout=num["handshake_timeout"],
            round_timeout=num["round_timeout"], step_budget=num["step_budget"],
            budget_given="step_budget" in self._parameter_overrides,
            use_sim_time=bool(self.get_parameter("use_sim_time").value), quiet_after=num["quiet_after"],
            seed=num["seed"], missing=missing, v_max=num["v_max"], w_max=num["w_max"], verifier=verifier,
            profile=prof)
        self.get_logger().info(
            f"{robot}: task {task.name}, controller {controller.name} ({controller.kind}), scheme {scheme}, "
            f"K={sm.K}, {sm.rounds} rounds/period, limits {sm.v_max} m/s {sm.w_max} rad/s, N from {n_mode}")
        return sm

    def _load_keys(self, robot: str, mode: str, key_file: str):
        """Proof of origin of link traffic (docs/security.md): `auth` hmac (default) needs a
        key file; `auth:=none` runs unauthenticated, said once at start. Returns the verifier."""
        self.signer = None
        if mode in ("none", "off"):    # "off" in-process only: YAML and `-p auth:=off` read it as false
            self.get_logger().warning(
                f"{robot}: link traffic is NOT authenticated (auth:=none): any node on this ROS "
                "domain can impersonate a robot and steer the team (docs/security.md)")
            return None
        if mode != "hmac":
            raise ValueError(f"auth must be 'hmac' (default) or 'none', got {mode!r}")
        if not key_file:
            raise ValueError("no team key: give -p key_file:=PATH (made by `./etcc keys generate`), or "
                             "-p auth:=none to run unauthenticated (anyone on the ROS domain can then steer "
                             "the team; docs/security.md)")
        ring = auth.load_key_file(key_file)     # auth.KeyFileError (a ValueError): exit 2, one line
        verifier = auth.Verifier(ring, robot, width=REPLAY_WIDTH)
        self.signer = verifier.signer
        self.get_logger().info(f"{robot}: link traffic signed and checked with team {ring.team!r} "
                               f"key epoch {ring.epoch} ({ring.scope} key {key_file})")
        return verifier

    # ------------------------------------------------------------------ discovery
    def _discover(self) -> None:
        self.next_discover = time.monotonic() + DISCOVER_PERIOD
        for name, _types in self.get_topic_names_and_types():
            m = POSE_RE.match(name)
            if m and m.group(1) not in self.pose_subs:
                self._subscribe_pose(m.group(1))

    def _subscribe_pose(self, body: str) -> None:
        self.pose_subs[body] = self.create_subscription(
            PoseStamped, topics.mocap_pose(body),
            lambda m, b=body: self._feed(self.sm.on_pose, b, *_pose_values(m), stamp_s(m.header.stamp)),
            profile("mocap"))
        if body not in (topics.PAYLOAD, self.robot):
            key = topics.pair_key(self.robot, body)
            req = self.create_publisher(LinkRequest, topics.pair_request(self.robot, body), profile("link"))
            est = self.create_publisher(Estimate, topics.pair_estimate(self.robot, body), profile("link"))
            self._link_sub(LinkRequest, topics.pair_request(self.robot, body), self.sm.on_request, body)
            self._link_sub(Estimate, topics.pair_estimate(self.robot, body), self.sm.on_estimate, body)
            self.pair_pubs[body] = (req, est)
            self.sm.add_peer(body)
            self.get_logger().info(f"tracking {body} (pair {key})")

    def _link_sub(self, cls, topic: str, handler, partner: str) -> None:
        """A pair-topic subscription that, once woken, takes every message already queued
        (up to LINK_DRAIN) without the executor's per-message dispatch: a flood of refused
        messages then costs a take and a cheap check each, and the queue (LINK_QUEUE deep, a
        reader-side setting) does not overflow and push real messages out (docs/security.md)."""
        qos = profile("link")
        qos.depth = max(qos.depth, LINK_QUEUE)
        box = []

        def on_message(m):
            self._feed(handler, m, partner)
            sub = box[0]
            for _ in range(LINK_DRAIN):
                try:
                    with sub.handle:
                        got = sub.handle.take_message(sub.msg_type, False)
                except Exception:     # destroyed on the way out
                    return
                if got is None:
                    return
                self._feed(handler, got[0], partner)
        box.append(self.create_subscription(cls, topic, on_message, qos))

    # ------------------------------------------------------------------ time
    def _tick(self, now: float | None = None) -> None:
        if time.monotonic() >= self.next_discover + DISCOVER_PERIOD:   # the timer fell behind
            self._discover()
        self._feed(self.sm.tick, self.get_clock().now().nanoseconds * 1e-9 if now is None else now)

    def _housekeeping(self) -> None:
        """Every DEADLINE_CHECK: the running phase's deadline, and discovery when it is due (a
        burst of this timer pushes it on by DEADLINE_CHECK each, not by a whole second)."""
        if time.monotonic() >= self.next_discover:
            self._discover()
        self._feed(self.sm.check_deadline)

    def _on_pump(self) -> None:
        self.pump.cancel()          # one shot; a Wake arms it again
        self._feed(self.sm.on_wake)

    # ------------------------------------------------------------------ actions -> messages
    def _feed(self, fn, *args) -> None:
        """Hand one input to the control step, then publish the actions it returns."""
        fn(*args)
        for a in self.sm.take():
            if isinstance(a, cs.SendRequest):
                self._send_request(a)
            elif isinstance(a, cs.SendEstimate):
                self._send_estimate(a)
            elif isinstance(a, cs.Command):
                self._send_cmd(a.v, a.w)
            elif isinstance(a, cs.Telemetry):
                m = AgentTelemetry(**a.fields)
                m.header.stamp = rclpy.time.Time(seconds=a.stamp).to_msg()
                m.header.frame_id = topics.WORLD_FRAME
                self.tel_pub.publish(m)
            elif isinstance(a, cs.Wake):
                self._arm_pump(a.at)
            else:
                self._log(a)

    def _log(self, a: cs.Log) -> None:
        log = self.get_logger()     # one call site per severity (rclpy refuses a change)
        if a.level == "error":
            log.error(a.text)
        elif a.level == "warning":
            log.warning(a.text)
        else:
            log.info(a.text)

    def _arm_pump(self, at: float | None) -> None:
        if at is None:
            self.pump.cancel()
            return
        self.pump.timer_period_ns = max(200_000, int((at - time.monotonic()) * 1e9))
        self.pump.reset()

    def _send_request(self, a: cs.SendRequest) -> None:
        pubs = self.pair_pubs.get(a.peer)
        if pubs is None:
            return
        msg = LinkRequest(sender=self.robot, receiver=a.peer, step=a.step, on=a.on, ack=a.ack)
        if self.signer is not None:
            msg.seq = self.signer.next_seq(a.peer)
            msg.key_epoch = self.signer.epoch
            msg.mac = list(self.signer.request(a.peer, a.step, msg.seq, a.on, a.ack))
        msg.header.stamp = self.get_clock().now().to_msg()
        pubs[0].publish(msg)

    def _send_estimate(self, a: cs.SendEstimate) -> None:
        msg = Estimate(sender=self.robot, receiver=a.peer, step=a.step, round=a.round, c=a.c,
                       n_assumed=a.n_assumed)
        if self.signer is not None:
            msg.key_epoch = self.signer.epoch
            msg.mac = list(self.signer.estimate(a.peer, a.step, a.round, a.c, a.n_assumed))
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pair_pubs[a.peer][1].publish(msg)

    # ------------------------------------------------------------------ safety
    def _send_cmd(self, v: float, w: float) -> None:
        if self.cmd_is_stamped:
            m = TwistStamped()
            m.header.stamp = self.get_clock().now().to_msg()
            m.header.frame_id = f"{self.robot}/base_footprint"
            m.twist.linear.x, m.twist.angular.z = float(v), float(w)
        else:
            m = Twist()
            m.linear.x, m.angular.z = float(v), float(w)
        self.cmd_pub.publish(m)

    def stop_robot(self, times: int = 3, gap: float = 0.01, ack_timeout: float = 0.1) -> bool:
        """Zero `times` times (`gap` s apart), then wait until the subscribers acknowledged them
        (reliable QoS; at most `ack_timeout`): the last thing an agent does on its way out."""
        for i in range(times):
            if i:
                time.sleep(gap)
            self._send_cmd(0.0, 0.0)
        self.sm.last_cmd = (0.0, 0.0)
        return self.cmd_pub.wait_for_all_acked(rclpy.duration.Duration(seconds=ack_timeout))


def _step_attr(name: str) -> property:
    return property(lambda self: getattr(self.sm, name), lambda self, v: setattr(self.sm, name, v))


for _name in STEP_ATTRS:
    setattr(AgentNode, _name, _step_attr(_name))


def _pose_values(m: PoseStamped) -> tuple:
    p, q = m.pose.position, m.pose.orientation
    return p.x, p.y, q.x, q.y, q.z, q.w


def _stop_robot(node) -> None:
    node.stop_robot()   # acknowledgements may wait for a DDS heartbeat: the zeros went out already
    node.get_logger().info(f"{node.robot}: shutting down, zero cmd_vel sent 3 times")
    if node.sm.profile:    # etcc bench-graph reads this line
        import json
        print("PROFILE " + json.dumps(node.profile_summary()), flush=True)


def main(argv=None) -> int:
    args = sys.argv if argv is None else argv
    name = agent_node_name(param_from_args("robot", args))
    ignore_local_endpoints()    # no DDS echo of the agent's own link messages (rosnode)
    return run_node("agent_node", lambda: AgentNode(node_name=name),
                    (TaskError, ControllerError, ValueError), cleanup=_stop_robot, argv=argv)


if __name__ == "__main__":
    sys.exit(main())
