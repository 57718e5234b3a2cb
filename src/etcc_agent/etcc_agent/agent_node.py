"""agent_node: one etcc agent per robot (paper Algorithm 1, distributed over ROS 2).

    ros2 run etcc_agent agent_node --ros-args -p robot:=tb3_1 -p task:=rotation \
        -p policy:=policies/rotation_ours -p use_sim_time:=true

The control step (frame wait, input checks, grouping, handshake, consensus rounds, policy, the stop
decisions, telemetry content) is `etcc_agent.core.control_step.ControlStep`, ROS-free; this node is
its adapter: parameters, discovery of robots (from /mocap/frame, or with `pose_input:=topics` from
the per-body /mocap/<body>/pose topics), messages in as plain values, ROS time in (every /clock
message under sim time, else a wall timer at dT/10), wall-clock timers (deadlines, the 20 ms
staleness watchdog), and the actions out as messages. On SIGINT/SIGTERM it sends zero three times,
then exits 0 (etcc_agent.rosnode; docs/safety.md). Node name: `etcc_agent_<robot>`.
"""
from __future__ import annotations

import math
import re
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped, WrenchStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Bool

from etcc_agent import rosnode, topics
from etcc_agent.controller import ControllerError, load_controller
from etcc_agent.core import control_step as cs
from etcc_agent.core.task import TaskError, load_task, task_path
from etcc_agent.msgconv import stamp_s
from etcc_agent.qos import profile
from etcc_msgs.msg import AgentTelemetry, Estimate, LinkRequest, MocapFrame

POSE_RE = re.compile(r"^/mocap/([A-Za-z][A-Za-z0-9_]*)/pose$")
WATCHDOG_PERIOD = 0.02  # [s] wall clock: how often staleness is checked between steps
DEADLINE_CHECK = 0.01    # [s] periodic check of the running phase's deadline (backs the one-shot)
# [s] the same checks once the simulator said it runs in lockstep (and the wall-clock staleness
# check is off): sim time, and with it ROS-time staleness, only moves on /clock, which ticks the
# step anyway, and a deadline there only backs a lost message. Every wake-up of an idle agent costs
# CPU that lockstep's speed is made of (benchmarks/graph_bench.md)
LOCKSTEP_HOUSEKEEPING = 0.05
# [s] wall clock: how often the graph is searched for new robots, timed here, not by a 1 s timer:
# rclpy's EventsExecutor can dispatch a due timer n times at once, each rcl call moving it one
# period on (a CI failure: discovery silent for n s, a robot added late never seen)
DISCOVER_PERIOD = 1.0
REPLAY_WIDTH = 8   # authentic link messages older than the sender's newest step - this are refused
LINK_QUEUE = 1000  # reader queue of a pair topic: 1 s of a 1 kHz flood before real ones are lost
LINK_DRAIN = 200   # queued link messages taken per executor wake-up
#: state of the control step that the node shows under its own name (tests and tools read them)
POSE_INPUTS = ("frame", "topics")   # parameter pose_input
STEP_ATTRS = ("controller", "scheme", "rounds", "k", "K", "dT", "dt", "v_max", "w_max",
              "stale_after", "wall_stale_after", "step_budget", "budget_given", "estop",
              "bad_inputs", "step_k", "phase", "hs", "buf", "early_req", "early_est", "dropped",
              "prof", "tracks", "sim_mode", "last_cmd", "deadline", "t_tick", "budget",
              "profile_summary", "_set_deadline")


def agent_node_name(robot) -> str:
    """`etcc_agent_<robot>`, or `etcc_agent` without a valid robot (the node then refuses)."""
    try:
        return f"etcc_agent_{topics.check_name(robot)}"
    except ValueError:
        return "etcc_agent"


class AgentNode(Node):
    def __init__(self, node_name: str | None = None, **node_kwargs):
        if node_name is None:
            given = [p.value for p in node_kwargs.get("parameter_overrides") or []
                     if p.name == "robot"]
            node_name = agent_node_name(given[-1] if given else None)
        super().__init__(node_name, **node_kwargs)
        # team-wide, from the environment (topics.LINK_QOS_ENV); a bad value: exit 2, one line
        self.link_reliability = topics.link_reliability()
        self.sm = self._make_step()
        self.robot = self.sm.robot
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.cmd_pub = self.create_publisher(TwistStamped if self.cmd_is_stamped else Twist,
                                             topics.cmd_vel(self.robot), profile("cmd_vel"))
        self.tel_pub = self.create_publisher(AgentTelemetry, topics.telemetry(self.robot),
                                             profile("telemetry"))
        self._do = {cs.SendRequest: self._send_link, cs.SendEstimate: self._send_link,
                    cs.Command: self._send_cmd, cs.Telemetry: self._publish_telemetry,
                    cs.Wake: self._arm_pump, cs.Log: self._log}
        sm, sub = self.sm, self.create_subscription
        sub(WrenchStamped, topics.contact_wrench(self.robot), lambda m: self._feed(
            sm.on_wrench, m.wrench.force.x, m.wrench.force.y, m.wrench.torque.z,
            stamp_s(m.header.stamp)), profile("wrench"))
        self.pose_subs, self.pair_pubs = {}, {}   # body -> sub; peer -> (request, estimate) pubs
        self.link_msgs: dict = {}   # peer -> (LinkRequest, Estimate) to fill (_send_link)
        self._stamp = None
        self.bad_frame_bodies: set = set()         # names in /mocap/frame that are not valid
        if self.pose_input == "frame":
            # every body of a mocap frame in one message; robots are found in it
            sub(MocapFrame, topics.MOCAP_FRAME, self._on_frame, profile("mocap"))
        else:
            sub(TwistStamped, topics.mocap_twist(topics.PAYLOAD), lambda m: self._feed(
                sm.on_payload_twist, m.twist.linear.x, m.twist.linear.y, m.twist.angular.z,
                stamp_s(m.header.stamp)), profile("mocap"))
        sub(PoseStamped, topics.GOAL, lambda m: self._feed(sm.on_goal, *_pose_values(m)),
            profile("latched"))
        sub(Bool, topics.ESTOP, lambda m: self._feed(sm.on_estop, bool(m.data)), profile("latched"))
        if self.pose_input == "topics":
            self._subscribe_pose(topics.PAYLOAD)
            self._subscribe_pose(self.robot)
        self._discover()     # and again every DISCOVER_PERIOD, from _housekeeping and _tick
        # ROS time in: every /clock message under sim time (exact, lockstep-safe), else dT/10
        if sm.use_sim_time:
            self._tick_on_clock()
        else:
            self.create_timer(sm.dT / 10.0, self._tick, clock=self.wall)
        # one-shot wake-up at the running phase's deadline (cs.Wake; messages advance the step
        # themselves), and a periodic check of it: a re-armed one-shot was seen not to fire
        # (agents silent for 2 s after a partner was SIGKILLed); this bounds a miss to 10 ms
        self.pump = self.create_timer(1.0, self._on_pump, clock=self.wall)
        self.pump.cancel()
        # one wall timer for the deadline check, the staleness watchdog (every WATCHDOG_PERIOD)
        # and discovery (every DISCOVER_PERIOD): one wake-up instead of three
        self.next_watchdog = 0.0
        self.housekeeping = self.create_timer(DEADLINE_CHECK, self._housekeeping, clock=self.wall)
        self.sim_query = None
        if sm.use_sim_time and ((not self.wall_stale_given and sm.wall_stale_after > 0)
                                or (not sm.budget_given and sm.step_budget > 0)):
            self.sim_query = rosnode.SimModeQuery(self, self._on_sim_mode)
        rosnode.check_parameters(self, "agent_node")
        self.get_logger().info(f"link topics {self.link_reliability} ({topics.LINK_QOS_ENV})")

    def _make_step(self) -> cs.ControlStep:
        """Read the parameters and build the control step (ValueError on a bad one)."""
        p = self.declare_parameter
        robot = p("robot", "").value
        if not robot:
            raise ValueError("parameter 'robot' is required (e.g. -p robot:=tb3_1)")
        robot = topics.check_name(robot)
        task = load_task(task_path(p("task", "rotation").value))
        settings = {name: p(name, default).value for name, default in cs.settings_for(task).items()}
        self.executor_kind = p("executor", "events").value      # rosnode.EXECUTORS
        # where poses come from: "frame", /mocap/frame (one message per mocap frame, every body;
        # the simulator and etcc's bridge publish it), or "topics", /mocap/<body>/pose and the
        # payload's /twist (a mocap driver that publishes only per-body topics)
        self.pose_input = p("pose_input", "frame").value
        if self.pose_input not in POSE_INPUTS:
            raise ValueError(f"pose_input must be one of {POSE_INPUTS}, got {self.pose_input!r}")
        prof = bool(p("profile", False).value)        # PROFILE line (where the time went) at exit
        cmd_type = p("cmd_vel_type", "TwistStamped").value
        policy = p("policy", "scripted").value
        if cmd_type not in ("Twist", "TwistStamped"):
            raise ValueError(f"cmd_vel_type must be Twist or TwistStamped, got {cmd_type!r}")
        cs.check_settings(float(settings["dT"]), settings["n_mode"], settings["missing"],
                          float(settings["step_budget"]))
        if self.executor_kind not in rosnode.EXECUTORS:
            raise ValueError(f"executor must be one of {rosnode.EXECUTORS}, "
                             f"got {self.executor_kind!r}")
        controller = load_controller(policy, task)
        scheme = p("scheme", controller.scheme or "ours").value
        self.cmd_is_stamped = cmd_type == "TwistStamped"
        self.wall_stale_given = "wall_stale_after" in self._parameter_overrides
        verifier, said = cs.link_auth(robot, p("auth", "hmac").value, p("key_file", "").value,
                                      REPLAY_WIDTH)
        sm = cs.ControlStep(
            robot, task, controller, ros_now=lambda: self.get_clock().now().nanoseconds * 1e-9,
            payload=topics.PAYLOAD, scheme=scheme, verifier=verifier, profile=prof,
            budget_given="step_budget" in self._parameter_overrides,
            use_sim_time=bool(self.get_parameter("use_sim_time").value), **settings)
        self.get_logger().info(
            f"{robot}: task {task.name}, controller {controller.name} ({controller.kind}), scheme "
            f"{scheme}, K={sm.K}, {sm.rounds} rounds/period, limits {sm.v_max} m/s "
            f"{sm.w_max} rad/s, N from {sm.n_mode}")
        self._log(said)
        return sm

    # ------------------------------------------------------------------ discovery
    def _discover(self) -> None:
        self.next_discover = time.monotonic() + DISCOVER_PERIOD
        for name, _types in self.get_topic_names_and_types():
            m = POSE_RE.match(name)
            if not m:
                continue
            if self.pose_input == "topics" and m.group(1) not in self.pose_subs:
                self._subscribe_pose(m.group(1))
            elif self.pose_input == "frame":
                # the poses come in /mocap/frame, which finds robots too; the pair topics are
                # opened here as well, as soon as a robot's pose topic exists, so that they exist
                # before its first frame (a recorder started with the run then has them from the
                # first step: tests/test_integration_rotation.py counts every estimate in the bag)
                self._track(m.group(1))

    def _subscribe_pose(self, body: str) -> None:
        self.pose_subs[body] = self.create_subscription(
            PoseStamped, topics.mocap_pose(body),
            lambda m, b=body: self._feed(self.sm.on_pose, b, *_pose_values(m),
                                         stamp_s(m.header.stamp)),
            profile("mocap"))
        self._track(body)

    def _on_frame(self, m) -> None:
        """A MocapFrame: every body's pose (and the payload's twist) into the control step, then
        its actions out once. A robot seen for the first time gets its pair topics. A frame whose
        arrays do not match its bodies is dropped whole (its poses then age, as a lost frame's)."""
        sm, stamp, n = self.sm, stamp_s(m.header.stamp), len(m.bodies)
        poses, twists = m.poses, m.twists
        if len(poses) != topics.POSE_ROW * n or len(twists) != topics.TWIST_ROW * n:
            sm.on_bad_input("frame:shape", f"dropping a mocap frame of {n} bodies with "
                            f"{len(poses)} pose and {len(twists)} twist values (want "
                            f"{topics.POSE_ROW} and {topics.TWIST_ROW} per body)")
            return self._flush()
        for i, body in enumerate(m.bodies):
            if body not in self.pair_pubs and body not in (topics.PAYLOAD, self.robot):
                if body in self.bad_frame_bodies:
                    continue
                try:
                    self._track(topics.check_name(body))
                except ValueError as e:
                    self.bad_frame_bodies.add(body)
                    self.get_logger().warning(f"/mocap/frame: {e}; that body is ignored")
                    continue
            p = poses[topics.POSE_ROW * i: topics.POSE_ROW * (i + 1)]       # x y z qx qy qz qw
            sm.on_pose(body, p[0], p[1], p[3], p[4], p[5], p[6], stamp)
            if body == topics.PAYLOAD:
                t = twists[topics.TWIST_ROW * i: topics.TWIST_ROW * (i + 1)]  # vx vy vz wx wy wz
                if not (math.isnan(t[0]) and math.isnan(t[1]) and math.isnan(t[5])):
                    sm.on_payload_twist(t[0], t[1], t[5], stamp)   # NaN: not known yet
        self._flush()

    def _track(self, body: str) -> None:
        """`body` is a robot other than this one: its pair topics, and a peer of the step."""
        if body not in (topics.PAYLOAD, self.robot) and body not in self.pair_pubs:
            rq, es = topics.pair_request(self.robot, body), topics.pair_estimate(self.robot, body)
            req = self.create_publisher(LinkRequest, rq, profile("link"))
            est = self.create_publisher(Estimate, es, profile("link"))
            self._link_sub(LinkRequest, rq, self.sm.on_request, body)
            self._link_sub(Estimate, es, self.sm.on_estimate, body)
            self.pair_pubs[body] = (req, est)
            self.sm.add_peer(body)
            self.get_logger().info(f"tracking {body} (pair {topics.pair_key(self.robot, body)})")

    def _link_sub(self, cls, topic: str, handler, partner: str) -> None:
        """A pair-topic subscription that, once woken, takes what is queued (up to LINK_DRAIN):
        a flood costs a take and a cheap check per message, and the queue (LINK_QUEUE deep)
        does not overflow and push real messages out (docs/security.md)."""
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

    def _tick_on_clock(self) -> None:
        """Tick at every /clock message, taken by rclpy's own /clock subscription (the node's
        TimeSource, which sets the ROS clock from it): one DDS reader of /clock per agent instead
        of two (the simulator delivers each message once per reader), and the ROS clock is set
        before the step ticks. Where rclpy's internals are not as expected, a subscription of
        our own, as before."""
        ts = getattr(self, "_time_source", None)
        sub, orig = getattr(ts, "_clock_sub", None), getattr(ts, "clock_callback", None)
        if sub is None or orig is None or not hasattr(sub, "callback"):
            from rosgraph_msgs.msg import Clock as ClockMsg
            self.create_subscription(ClockMsg, topics.CLOCK,
                                     lambda m: self._tick(stamp_s(m.clock)), 10)
            return

        def on_clock(m):
            orig(m)
            self._tick(stamp_s(m.clock))
        sub.callback = on_clock
        ts.clock_callback = on_clock    # a re-made reader (use_sim_time set again) ticks too

    def _tick(self, now: float | None = None) -> None:
        if time.monotonic() >= self.next_discover + DISCOVER_PERIOD:   # the timer fell behind
            self._discover()
        self._feed(self.sm.tick, self.get_clock().now().nanoseconds * 1e-9 if now is None else now)

    def _housekeeping(self) -> None:
        """Every DEADLINE_CHECK (LOCKSTEP_HOUSEKEEPING in lockstep): the running phase's deadline,
        the staleness watchdog every WATCHDOG_PERIOD, and discovery when it is due."""
        now = time.monotonic()
        if now >= self.next_discover:
            self._discover()
        if now >= self.next_watchdog:
            self.next_watchdog = now + WATCHDOG_PERIOD - 0.5 * DEADLINE_CHECK
            self._feed(self.sm.watchdog)
        self._feed(self.sm.check_deadline)

    def _on_sim_mode(self, mode) -> None:
        self._feed(self.sm.set_sim_mode, mode, self.wall_stale_given)
        if self.sm.sim_mode == "lockstep" and self.sm.wall_stale_after <= 0:
            self.housekeeping.timer_period_ns = int(LOCKSTEP_HOUSEKEEPING * 1e9)
            self.housekeeping.reset()

    def _on_pump(self) -> None:
        self.pump.cancel()          # one shot; a Wake arms it again
        self._feed(self.sm.on_wake)

    # ------------------------------------------------------------------ actions -> messages
    def _feed(self, fn, *args) -> None:
        """Hand one input to the control step, then publish the actions it returns."""
        fn(*args)
        self._flush()

    def _flush(self) -> None:
        actions = self.sm.take()
        if not actions:
            return
        self._stamp = None      # one "time of sending" per batch (_link_stamp)
        for a in actions:
            self._do[type(a)](a)

    def _publish_telemetry(self, a: cs.Telemetry) -> None:
        m = AgentTelemetry(**a.fields)
        m.header.stamp = rclpy.time.Time(seconds=a.stamp).to_msg()
        m.header.frame_id = topics.WORLD_FRAME
        self.tel_pub.publish(m)

    def _log(self, a: cs.Log) -> None:
        log = self.get_logger()     # one call site per severity (rclpy refuses a change)
        if a.level == "error":
            log.error(a.text)
        elif a.level == "warning":
            log.warning(a.text)
        else:
            log.info(a.text)

    def _arm_pump(self, a: cs.Wake) -> None:
        if a.at is None:
            return self.pump.cancel()
        self.pump.timer_period_ns = max(200_000, int((a.at - time.monotonic()) * 1e9))
        self.pump.reset()

    def _link_stamp(self):
        """The header stamp of the link messages of one flush: they leave within microseconds of
        each other, so one clock read serves the batch (a read and its Time message cost about
        as much as filling the rest of a message)."""
        if self._stamp is None:
            self._stamp = self.get_clock().now().to_msg()
        return self._stamp

    def _send_link(self, a) -> None:
        """A SendRequest or SendEstimate as a message on the pair topic with `a.peer`. Each pair
        topic keeps one message object per kind (names, frame and defaults set once) that is
        filled and published: publish() serializes it before it returns."""
        peer = a.peer
        slot = self.link_msgs.get(peer)
        if slot is None:
            slot = self.link_msgs[peer] = (
                LinkRequest(sender=self.robot, receiver=peer),
                Estimate(sender=self.robot, receiver=peer),
            )
        if type(a) is cs.SendEstimate:
            m = slot[1]
            m.step, m.round, m.c, m.n_assumed = a.step, a.round, a.c, a.n_assumed
            i = 1
        else:
            m = slot[0]
            m.step, m.on, m.ack, m.seq = a.step, a.on, a.ack, a.seq
            i = 0
        m.key_epoch = a.key_epoch
        m.mac = _mac_array(a.mac)
        m.header.stamp = self._link_stamp()
        self.pair_pubs[peer][i].publish(m)

    def _send_cmd(self, a: cs.Command) -> None:
        if self.cmd_is_stamped:
            m = TwistStamped()
            m.header.stamp = self.get_clock().now().to_msg()
            m.header.frame_id = f"{self.robot}/base_footprint"
            m.twist.linear.x, m.twist.angular.z = a.v, a.w
        else:
            m = Twist()
            m.linear.x, m.angular.z = a.v, a.w
        self.cmd_pub.publish(m)

    def stop_robot(self, times: int = 3, gap: float = 0.01, ack_timeout: float = 0.1) -> bool:
        """Zero `times` times (`gap` s apart), then wait (at most `ack_timeout`) for the acks."""
        for i in range(times):
            if i:
                time.sleep(gap)
            self._send_cmd(cs.Command(0.0, 0.0))
        self.sm.last_cmd = (0.0, 0.0)
        return self.cmd_pub.wait_for_all_acked(rclpy.duration.Duration(seconds=ack_timeout))


def _step_attr(name: str) -> property:
    return property(lambda self: getattr(self.sm, name), lambda self, v: setattr(self.sm, name, v))


for _name in STEP_ATTRS:
    setattr(AgentNode, _name, _step_attr(_name))


_NO_MAC = bytes(32)


def _mac_array(mac) -> np.ndarray:
    """A message's uint8[32] mac from the signer's bytes (or () unsigned: all zero)."""
    return np.frombuffer(bytes(mac) if mac else _NO_MAC, dtype=np.uint8)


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
    name = agent_node_name(rosnode.param_from_args("robot", args))
    rosnode.ignore_local_endpoints()    # no DDS echo of the agent's own link messages (rosnode)
    return rosnode.run_node("agent_node", lambda: AgentNode(node_name=name),
                    (TaskError, ControllerError, ValueError), cleanup=_stop_robot, argv=argv)


if __name__ == "__main__":
    sys.exit(main())
