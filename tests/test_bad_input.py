"""Bad input on every interface of the agent (issue 7): each case gives one clear log line and a
safe behaviour (the input ignored, or the robot stopped), never a crash.

Interfaces: mocap poses and the payload twist, the contact wrench, the goal, estimates and link
requests on the per-pair topics, and the files a node reads at start (robot parameter YAML, task
YAML, policy directory). The live cases run one agent node in-process against a fake world and a
fake peer (tb3_2) that answers the handshake and echoes estimates; the file cases start the real
executables and check their exit status and stderr.
"""
import math
import os
import subprocess
import time

import numpy as np
import pytest

pytestmark = pytest.mark.ros

BAD = {"nan": float("nan"), "inf": float("inf"), "huge": 1e12}


class FakeController:
    kind, scheme, name = "test", None, "fake"

    def act(self, obs, goal):
        return np.array([0.1, 0.5, 1.0])   # drives, and always asks for links


@pytest.fixture
def rig(tmp_path, agent_world, request):
    """Poses as one /mocap/frame per step (the agent's default), or with
    ``@pytest.mark.parametrize("rig", ["topics"], indirect=True)`` on the per-body topics."""
    import rclpy
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from rosgraph_msgs.msg import Clock

    from etcc_agent import topics
    from etcc_agent.core import auth
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry, Estimate, LinkRequest, MocapFrame

    pose_input = getattr(request, "param", "frame")
    key_file = auth.per_run_key(tmp_path)       # the fake peers sign with the team's key
    ring = auth.load_key_file(key_file)
    agent, world, ex = agent_world(dict(
        robot="tb3_1", policy="idle", key_file=str(key_file),
        # the fake world steps only when the agent has answered (like lockstep): no wall-clock
        # staleness, or a round that waits out its deadline would stop the robot
        wall_stale_after=0.0,
        use_sim_time=True, n_mode="tracked", pose_input=pose_input,
        # generous deadlines: the fake peer answers from the same (loaded) process
        handshake_timeout=0.5, round_timeout=0.4), FakeController())

    class Rig:
        def __init__(self):
            self.t = 1.0
            self.cmds, self.tel = [], []
            self.bodies = {"payload": (2.0, 2.0), "tb3_1": (1.4, 1.0), "tb3_2": (1.4, 1.4)}
            self.override = {}          # body -> {field: value} for the next frames
            self.twist_bad = self.wrench_bad = None
            self.peer_c = [1.0, 1.0, 0.0]   # what the fake peer tb3_2 sends (None: silent)
            self.peer_estimates = 0
            self.signers = {}               # sender -> auth.Signer (the team key, as a real peer)
            self.pose_pubs = {}
            for b in ("payload", "tb3_1", "tb3_2", "tb3_3"):
                self.pose_pubs[b] = world.create_publisher(PoseStamped, topics.mocap_pose(b),
                                                           profile("mocap"))
            self.frame_pub = world.create_publisher(MocapFrame, topics.MOCAP_FRAME,
                                                    profile("mocap"))
            self.twist = world.create_publisher(TwistStamped, topics.mocap_twist("payload"),
                                                profile("mocap"))
            self.wrench = world.create_publisher(WrenchStamped, topics.contact_wrench("tb3_1"),
                                                 profile("wrench"))
            self.goal = world.create_publisher(PoseStamped, topics.GOAL, profile("latched"))
            self.clock = world.create_publisher(Clock, topics.CLOCK, 10)
            self.req = {j: world.create_publisher(LinkRequest, topics.pair_request("tb3_1", j),
                                                  profile("link"))
                        for j in ("tb3_2", "tb3_3")}
            self.est = {j: world.create_publisher(Estimate, topics.pair_estimate("tb3_1", j),
                                                  profile("link"))
                        for j in ("tb3_2", "tb3_3")}
            world.create_subscription(TwistStamped, topics.cmd_vel("tb3_1"),
                                      lambda m: self.cmds.append((m.twist.linear.x,
                                                                  m.twist.angular.z)),
                                      profile("cmd_vel"))
            world.create_subscription(AgentTelemetry, topics.telemetry("tb3_1"), self.tel.append,
                                      profile("telemetry"))
            world.create_subscription(LinkRequest, topics.pair_request("tb3_1", "tb3_2"),
                                      self._peer_request, profile("link"))
            world.create_subscription(Estimate, topics.pair_estimate("tb3_1", "tb3_2"),
                                      self._peer_estimate, profile("link"))
            self.publish_goal(0.0, 0.0, 0.0)

        # ---- the fake peer tb3_2: answers every request, echoes every round
        def _peer_request(self, m):
            if m.sender == "tb3_1" and self.peer_c is not None and not m.ack:
                self.send_request("tb3_2", "tb3_1", m.step, True, True)

        def _peer_estimate(self, m):
            if m.sender == "tb3_1" and self.peer_c is not None:
                self.send_estimate("tb3_2", "tb3_1", m.step, m.round, self.peer_c)
                self.peer_estimates += 1

        def signer(self, sender):
            if sender not in self.signers:
                self.signers[sender] = auth.Signer(ring, sender)
            return self.signers[sender]

        def request_msg(self, sender, receiver, step, on, ack, sign=True):
            m = LinkRequest(sender=sender, receiver=receiver, step=int(step), on=on, ack=ack)
            if sign:
                s = self.signer(sender)
                m.seq, m.key_epoch = s.next_seq(receiver), s.epoch
                m.mac = list(s.request(receiver, m.step, m.seq, on, ack))
            return m

        def estimate_msg(self, sender, receiver, step, rnd, c, sign=True):
            c = [float(x) for x in c]
            m = Estimate(sender=sender, receiver=receiver, step=int(step), round=int(rnd), c=c,
                         n_assumed=2)
            if sign:
                s = self.signer(sender)
                m.key_epoch, m.mac = s.epoch, list(s.estimate(receiver, m.step, m.round, c, 2))
            return m

        def send_request(self, sender, receiver, step, on, ack, pair="tb3_2", sign=True):
            self.req[pair].publish(self.request_msg(sender, receiver, step, on, ack, sign))

        def send_estimate(self, sender, receiver, step, rnd, c, pair="tb3_2", sign=True):
            self.est[pair].publish(self.estimate_msg(sender, receiver, step, rnd, c, sign))

        def publish_goal(self, x, y, yaw):
            g = PoseStamped()
            g.pose.position.x, g.pose.position.y = float(x), float(y)
            g.pose.orientation.z, g.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            self.goal.publish(g)

        def stamp(self):
            return rclpy.time.Time(seconds=self.t).to_msg()

        def frame(self):
            fm = MocapFrame()           # the same poses in one message, as sim and bridge do
            fm.header.stamp, fm.header.frame_id = self.stamp(), "world"
            fm.bodies = list(self.bodies)
            for b, (x, y) in self.bodies.items():
                m = PoseStamped()
                m.header.stamp, m.header.frame_id = self.stamp(), "world"
                m.pose.position.x, m.pose.position.y = x, y
                m.pose.orientation.z, m.pose.orientation.w = math.sin(0.75), math.cos(0.75)
                for f, v in self.override.get(b, {}).items():
                    obj, attr = f.split(".")
                    setattr(getattr(m.pose, obj), attr, v)
                self.pose_pubs[b].publish(m)
                p, o = m.pose.position, m.pose.orientation
                fm.poses.extend([p.x, p.y, p.z, o.x, o.y, o.z, o.w])
                fm.twists.extend([0.0] * 5 + ([self.twist_bad] if b == "payload"
                                              and self.twist_bad is not None else [0.0]))
            self.frame_pub.publish(fm)
            tw = TwistStamped()
            tw.header.stamp = self.stamp()
            if self.twist_bad is not None:
                tw.twist.angular.z = self.twist_bad
            self.twist.publish(tw)
            w = WrenchStamped()
            w.header.stamp = self.stamp()
            w.wrench.force.x = 1.5 if self.wrench_bad is None else self.wrench_bad
            self.wrench.publish(w)
            c = Clock()
            c.clock = self.stamp()
            self.clock.publish(c)

        def spin(self, seconds):
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                ex.spin_once(timeout_sec=0.01)

        def run_steps(self, n, wait=10.0):
            """n control steps: a frame, then until the agent's telemetry for it arrived."""
            for _ in range(n):
                self.frame()
                n0 = len(self.tel)
                end = time.monotonic() + wait
                while time.monotonic() < end and len(self.tel) == n0:
                    ex.spin_once(timeout_sec=0.01)
                assert len(self.tel) > n0, "the agent published no telemetry for a step (crashed?)"
                self.spin(0.02)
                self.t = round(self.t + 0.1, 6)

        def last(self):
            return self.tel[-1]

    Rig.AgentTelemetry, Rig.LinkRequest, Rig.Estimate = AgentTelemetry, LinkRequest, Estimate
    r = Rig()
    r.agent, r.world = agent, world
    end = time.monotonic() + 20       # until the agent has found tb3_2 and both ends are matched
    while time.monotonic() < end and not (
            "tb3_2" in agent.pair_pubs
            and world.count_subscribers(topics.pair_estimate("tb3_1", "tb3_2")) >= 2
            and world.count_publishers(topics.pair_estimate("tb3_1", "tb3_2")) >= 2):
        r.spin(0.05)
    r.spin(0.3)
    return r


def _ok(rig, n=3):
    rig.run_steps(n)
    m = rig.last()
    assert m.status == rig.AgentTelemetry.STATUS_OK, m.status
    assert rig.cmds[-1] == pytest.approx((0.1, 0.5))
    return m


def _lines(err: str, needle: str) -> list[str]:
    return [ln for ln in err.splitlines() if needle in ln]


def _stopped(rig, status):
    assert rig.last().status == status, (rig.last().status, status)
    assert rig.cmds[-1] == (0.0, 0.0), "the robot was not stopped"


# ------------------------------------------------------------------------------------------------
# live inputs
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
@pytest.mark.parametrize("body", ["payload", "tb3_1"])
@pytest.mark.parametrize("bad", sorted(BAD))
def test_bad_pose_is_dropped_and_stops_the_robot(rig, capfd, body, bad):
    _ok(rig)
    rig.override[body] = {"position.x": BAD[bad]}
    rig.run_steps(6)
    _stopped(rig, rig.AgentTelemetry.STATUS_STALE_POSE)
    err = capfd.readouterr().err
    assert len(_lines(err, f"dropping invalid pose of {body}")) == 1, err
    assert rig.agent.bad_inputs >= 6


def test_zero_quaternion_pose_is_dropped_and_stops_the_robot(rig, capfd):
    _ok(rig)
    rig.override["tb3_1"] = {"orientation.z": 0.0, "orientation.w": 0.0}
    rig.run_steps(6)
    _stopped(rig, rig.AgentTelemetry.STATUS_STALE_POSE)
    assert len(_lines(capfd.readouterr().err, "dropping invalid pose of tb3_1")) == 1


@pytest.mark.parametrize("rig", ["frame", "topics"], indirect=True)
@pytest.mark.parametrize("bad", sorted(BAD))
def test_bad_payload_twist_is_dropped_and_stops_the_robot(rig, capfd, bad):
    _ok(rig)
    rig.twist_bad = BAD[bad]
    rig.run_steps(6)
    _stopped(rig, rig.AgentTelemetry.STATUS_STALE_POSE)
    assert len(_lines(capfd.readouterr().err, "dropping invalid payload twist")) == 1


@pytest.mark.parametrize("bad", sorted(BAD))
def test_bad_contact_wrench_is_dropped_and_stops_the_robot(rig, capfd, bad):
    _ok(rig)
    rig.wrench_bad = BAD[bad]
    rig.run_steps(6)
    _stopped(rig, rig.AgentTelemetry.STATUS_STALE_POSE)
    assert len(_lines(capfd.readouterr().err, "dropping invalid contact wrench")) == 1


@pytest.mark.parametrize("bad", sorted(BAD))
def test_bad_goal_is_ignored_and_the_previous_goal_kept(rig, capfd, bad):
    m0 = _ok(rig)
    for _ in range(3):
        rig.publish_goal(BAD[bad], 0.0, 0.0)
        rig.run_steps(1)
    m = _ok(rig, 2)
    assert list(m.error) == pytest.approx(list(m0.error)), "the goal changed"
    assert len(_lines(capfd.readouterr().err, "ignoring an invalid goal")) == 1


def test_links_work_with_the_fake_peer(rig):
    """The baseline of the estimate cases: the fake peer's estimates are used."""
    m = _ok(rig, 4)
    assert list(m.neighbors) == ["tb3_2"] and list(m.gamma) == [True] and m.n_nearest == 1
    assert list(m.tracked) == ["tb3_2"] and m.n_assumed == 2
    assert m.messages_received == rig.agent.rounds == 5 and m.estimates_dropped == 0
    assert not np.allclose(m.c, m.c_reset)
    # and the value is the update's, not just a change (a sign-flipped update would also change c)
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6)


@pytest.mark.parametrize("bad", sorted(BAD))
def test_bad_estimate_values_are_dropped(rig, capfd, bad):
    _ok(rig)
    rig.peer_c = [BAD[bad], 0.0, 0.0]
    rig.run_steps(3)
    m = rig.last()
    assert m.status == rig.AgentTelemetry.STATUS_OK and list(m.gamma) == [True]
    assert m.messages_received == 0 and m.estimates_dropped == rig.agent.rounds
    assert list(m.c) == pytest.approx(list(m.c_reset)), "a bad estimate entered consensus"
    assert np.all(np.isfinite(m.c)) and rig.cmds[-1] == pytest.approx((0.1, 0.5))
    assert len(_lines(capfd.readouterr().err,
                      "dropping estimate from 'tb3_2': non-finite or huge c")) == 1


def test_estimate_from_a_robot_that_is_not_a_live_neighbour_is_dropped(rig, capfd):
    rig.bodies["tb3_3"] = (1.4, 1.8)      # tracked, but its agent never answers: never live
    end = time.monotonic() + 20
    while time.monotonic() < end and not (
            "tb3_3" in rig.agent.pair_pubs
            and rig.world.count_subscribers("/etcc/pair/tb3_1__tb3_3/estimate") >= 1):
        rig.run_steps(1)
    rig.spin(0.5)
    _ok(rig)
    assert "tb3_3" in rig.last().tracked and "tb3_3" not in [
        j for j, g in zip(rig.last().neighbors, rig.last().gamma) if g]
    k = rig.agent.step_k + 1
    for r in range(3):
        rig.send_estimate("tb3_3", "tb3_1", k, r, [500.0, 500.0, 500.0], pair="tb3_3")
    rig.spin(0.2)
    rig.run_steps(1)
    m = rig.last()
    assert m.step == k and m.status == rig.AgentTelemetry.STATUS_OK
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6), \
        "the non-neighbour's estimate was used"
    assert m.estimates_dropped == 3
    assert len(_lines(capfd.readouterr().err,
                      "dropping estimate from 'tb3_3': tb3_3 is not a live neighbour")) == 1


def test_estimate_for_a_stale_step_or_round_is_dropped(rig, capfd):
    _ok(rig)
    k = rig.agent.step_k
    rig.send_estimate("tb3_2", "tb3_1", k - 3, 0, [500.0, 0.0, 0.0])      # a step long closed
    rig.spin(0.2)
    m = _ok(rig, 1)
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6), "the stale estimate was used"
    assert m.estimates_dropped >= 1
    assert len(_lines(capfd.readouterr().err, "arrived after that step's rounds closed")) == 1


def test_estimate_for_a_round_out_of_range_is_dropped(rig, capfd):
    _ok(rig)
    k = rig.agent.step_k + 1
    rig.send_estimate("tb3_2", "tb3_1", k, 99, [500.0, 0.0, 0.0])          # no round 99
    rig.spin(0.2)
    m = _ok(rig, 1)
    # not used: one round with c_j = 500 would put c_x above 40; c stays within [c_j, c_reset]
    # (and the peer's real rounds of that step still count: see the test of that below)
    assert m.step == k and min(rig.peer_c[0], m.c_reset[0]) - 1e-9 <= m.c[0] <= m.c_reset[0] + 1e-9
    assert len(_lines(capfd.readouterr().err, "round 99 of step")) == 1


@pytest.mark.parametrize("kind", ["request", "estimate"])
def test_message_from_an_unknown_robot_is_ignored(rig, capfd, kind):
    _ok(rig)
    k = rig.agent.step_k + 1
    for _ in range(3):   # tb3_9 is no robot this agent knows; it writes on tb3_1__tb3_2's topic
        if kind == "request":
            rig.send_request("tb3_9", "tb3_1", k, True, False)
        else:
            rig.send_estimate("tb3_9", "tb3_1", k, 0, [500.0, 0.0, 0.0])
    rig.spin(0.2)
    _ok(rig, 2)
    m = next(t for t in rig.tel if t.step == k)        # the step the stranger wrote for
    assert "tb3_9" not in m.neighbors and list(m.neighbors) == ["tb3_2"]
    # only the real peer's estimates entered: c_500 from tb3_9 in one round would move c_x by
    # k * 500
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6), "the stranger's message was used"
    assert rig.agent.dropped[f"{kind}:unknown_sender"] == 3
    assert len(_lines(capfd.readouterr().err, f"dropping {kind} from 'tb3_9'")) == 1


def test_request_from_an_untracked_robot_gets_no_link(rig, capfd):
    """tb3_3 has a pair topic with tb3_1, but tb3_1 has no fresh pose of it: no link, answered
    off."""
    rig.bodies["tb3_3"] = (1.4, 1.8)
    end = time.monotonic() + 20
    while time.monotonic() < end and "tb3_3" not in rig.agent.pair_pubs:
        rig.run_steps(1)
    del rig.bodies["tb3_3"]               # mocap loses it
    rig.run_steps(6)                      # its pose goes stale (0.3 s)
    assert "tb3_3" not in rig.last().tracked
    answers = []
    from etcc_agent.qos import profile
    rig.world.create_subscription(rig.LinkRequest, "/etcc/pair/tb3_1__tb3_3/request",
                                  lambda m: answers.append(m) if m.sender == "tb3_1" else None,
                                  profile("link"))
    rig.spin(0.5)
    k = rig.agent.step_k + 1
    rig.send_request("tb3_3", "tb3_1", k, True, False, pair="tb3_3")
    rig.spin(0.2)
    m = _ok(rig, 2)
    assert "tb3_3" not in m.neighbors and list(m.neighbors) == ["tb3_2"]
    assert any(a.step == k and not a.on and a.ack for a in answers), "the asker got no 'off' answer"
    assert len(_lines(capfd.readouterr().err,
                      "dropping request from 'tb3_3': tb3_3 is not tracked")) == 1


# ------------------------------------------------------------------------------------------------
# proof of origin (issue 13, docs/security.md): the foreign node writes the partner's name
# ------------------------------------------------------------------------------------------------
def _other_team_signer(tmp_path, sender):
    from etcc_agent.core import auth
    d = tmp_path / "other_team"
    d.mkdir()
    return auth.Signer(auth.load_key_file(auth.per_run_key(d)), sender)


@pytest.mark.parametrize("forgery", ["unsigned", "other_key"])
def test_estimate_impersonating_the_peer_is_dropped_and_the_real_one_used(rig, capfd, tmp_path,
                                                                          forgery):
    """Before the real tb3_2 speaks, a forger sends c = 500 as 'tb3_2' for every round of the next
    step: without the check these were used and the real estimates dropped as duplicates."""
    _ok(rig)
    other = _other_team_signer(tmp_path, "tb3_2")
    k = rig.agent.step_k + 1
    for r in range(rig.agent.rounds):
        m = rig.estimate_msg("tb3_2", "tb3_1", k, r, [500.0, 500.0, 500.0], sign=False)
        if forgery == "other_key":
            m.key_epoch, m.mac = 1, list(other.estimate("tb3_1", k, r, [500.0, 500.0, 500.0], 2))
        rig.est["tb3_2"].publish(m)
    rig.spin(0.2)
    rig.run_steps(1)
    m = rig.last()
    assert m.step == k and m.status == rig.AgentTelemetry.STATUS_OK and list(m.gamma) == [True]
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6), "a forged estimate was used"
    assert m.messages_received == rig.agent.rounds, "the real estimates were not used"
    assert m.forged_dropped == rig.agent.rounds and m.estimates_dropped == 0
    why = {"unsigned": "carries no proof of origin", "other_key": "MAC does not verify"}[forgery]
    assert len(_lines(capfd.readouterr().err,
                      f"dropping estimate claiming to be from 'tb3_2': its {why}"
                      if forgery == "other_key"
                      else f"dropping estimate claiming to be from 'tb3_2': it {why}")) == 1


def test_forged_closed_off_request_does_not_close_the_link(rig, capfd):
    """'closed, off' from a forger as tb3_2 for the next step: without the check the handshake took
    it and the link was off (one-sided, since the real tb3_2 still wanted it)."""
    _ok(rig)
    k = rig.agent.step_k + 1
    for _ in range(3):
        rig.send_request("tb3_2", "tb3_1", k, False, True, sign=False)
    rig.spin(0.2)
    rig.run_steps(1)
    m = rig.last()
    assert m.step == k and list(m.gamma) == [True], "the forged 'closed, off' closed the link"
    assert m.messages_received == rig.agent.rounds and m.forged_dropped == 3
    assert len(_lines(capfd.readouterr().err, "dropping request claiming to be from 'tb3_2'")) == 1


def test_replayed_request_is_dropped(rig, capfd):
    """The real tb3_2's 'closed, off' of the next step, sent once, then replayed: only the first
    is taken; the copies are counted as replays (not as forgeries)."""
    _ok(rig)
    k = rig.agent.step_k + 1
    msg = rig.request_msg("tb3_2", "tb3_1", k, False, True)
    for _ in range(3):
        rig.req["tb3_2"].publish(msg)
    rig.spin(0.2)
    rig.peer_c = None                     # the real tb3_2 says nothing else this step
    rig.run_steps(1)
    m = rig.last()
    assert m.step == k and list(m.gamma) == [False]
    assert (rig.agent.dropped["request:replay"] == 2 and m.replays_dropped == 2
            and m.forged_dropped == 0)
    assert len(_lines(capfd.readouterr().err, "an authentic message taken already (replayed)")) == 1


# ------------------------------------------------------------------------------------------------
# files read at start
# ------------------------------------------------------------------------------------------------
def _exe(pkg, name):
    from etcc_tools.launcher import find_executable
    return find_executable(pkg, name)


def _start(pkg, exe, ros_args, timeout=90):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    p = subprocess.run([_exe(pkg, exe), "--ros-args", *ros_args], capture_output=True, text=True,
                       timeout=timeout, env=env)
    return p.returncode, p.stdout + p.stderr


def _one_clear_line(out: str, prefix: str, needle: str) -> str:
    assert "Traceback" not in out, out
    lines = [ln for ln in out.splitlines() if ln.startswith(prefix)]
    assert len(lines) == 1, out
    assert needle in lines[0], lines[0]
    return lines[0]


def _params(tmp_path, text):
    f = tmp_path / "robot.yaml"
    f.write_text(text)
    return str(f)


ROBOT_YAML = {
    "missing": (None, "cannot start ROS"),
    "truncated": ("/**:\n  ros__parameters:\n    robot: [tb3_1\n    task: {", "cannot start ROS"),
    "wrong_type": ("/**:\n  ros__parameters:\n    robot: 5\n", "robot"),
    "invalid_name": ("/**:\n  ros__parameters:\n    robot: 'tb3 1'\n", "invalid robot/body name"),
    "no_robot": ("/**:\n  ros__parameters:\n    task: rotation\n", "parameter 'robot' is required"),
}


@pytest.mark.parametrize("case", sorted(ROBOT_YAML))
def test_malformed_robot_yaml_exits_with_one_line(tmp_path, case):
    text, needle = ROBOT_YAML[case]
    path = str(tmp_path / "absent.yaml") if text is None else _params(tmp_path, text)
    rc, out = _start("etcc_agent", "agent_node", ["--params-file", path])
    assert rc == 2, out
    _one_clear_line(out, "agent_node:", needle)


@pytest.mark.parametrize("case", ["duplicate", "wrong_type"])
def test_malformed_robot_list_of_the_simulator_exits_with_one_line(tmp_path, case):
    text = {"duplicate": "/**:\n  ros__parameters:\n    robots: [tb3_1, tb3_1]\n",
            "wrong_type": "/**:\n  ros__parameters:\n    robots: tb3_1\n"}[case]
    rc, out = _start("etcc_sim", "sim_node", ["--params-file", _params(tmp_path, text)])
    assert rc == 2, out
    _one_clear_line(out, "sim_node:", "robot")


@pytest.mark.parametrize("case", ["missing", "truncated", "mismatched"])
def test_malformed_task_yaml_exits_with_one_line(tmp_path, case):
    if case == "missing":
        path = tmp_path / "nosuch.yaml"
    else:
        path = tmp_path / "task.yaml"
        if case == "truncated":
            path.write_text("control:\n  dT: 0.1\n  dt: [0.02\n")
        else:   # a real task file with one value of the wrong type
            src = (_repo() / "config" / "tasks" / "rotation.yaml").read_text()
            path.write_text(src.replace("dT: 0.1 ", "dT: fast "))
    for pkg, exe in (("etcc_agent", "agent_node"), ("etcc_sim", "sim_node")):
        args = ["-p", f"task:={path}"] + (["-p", "robot:=tb3_1"] if exe == "agent_node" else [])
        rc, out = _start(pkg, exe, args)
        assert rc == 2, out
        _one_clear_line(out, f"{exe}:", str(path.name))


def test_agent_without_a_key_refuses_to_start_with_one_line():
    rc, out = _start("etcc_agent", "agent_node", ["-p", "robot:=tb3_1"])
    assert rc == 2, out
    _one_clear_line(out, "agent_node:", "no team key: give -p key_file:=PATH")


def test_agent_with_auth_off_says_so(tmp_path):
    """auth:=none is the explicit opt-out: the agent starts and logs that link traffic is not
    authenticated (stopped by the time limit of the run: it waits for a world forever)."""
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    try:
        p = subprocess.run([_exe("etcc_agent", "agent_node"), "--ros-args", "-p", "robot:=tb3_1",
                            "-p", "auth:=none"], capture_output=True, text=True, timeout=15,
                           env=env)
        out = p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode() + (e.stderr or b"").decode()
    assert "link traffic is NOT authenticated (auth:=none)" in out, out


@pytest.mark.parametrize("case", ["world_readable", "missing", "garbage"])
def test_bad_key_file_exits_with_one_line(tmp_path, case):
    from etcc_agent.core import auth
    path = auth.per_run_key(tmp_path)
    needle = {"world_readable": "accessible by group/others (mode 0644)", "missing": "No such file",
              "garbage": "not an etcc key file"}[case]
    if case == "world_readable":
        os.chmod(path, 0o644)
    elif case == "missing":
        path = tmp_path / "nosuch.key"
    else:
        path.write_text("hello: world\n")
    rc, out = _start("etcc_agent", "agent_node", ["-p", "robot:=tb3_1", "-p", f"key_file:={path}"])
    assert rc == 2, out
    _one_clear_line(out, "agent_node:", needle)


def _repo():
    from pathlib import Path
    return Path(__file__).resolve().parents[1]


def _good_policy(d, task="rotation"):
    from etcc_agent.core.observation import OBS_LAYOUT
    from etcc_agent.core.policy import save_policy
    rng = np.random.default_rng(0)
    sizes = [12, 8, 3]
    w = {}
    for i in range(2):
        w[f"W{i}"] = rng.normal(size=(sizes[i + 1], sizes[i])) * 0.1
        w[f"b{i}"] = np.zeros(sizes[i + 1])
    save_policy(d, w, {"task": task, "scheme": "ours",
                       "observation": {"layout": list(OBS_LAYOUT), "mean": [0.0] * 12,
                                       "std": [1.0] * 12, "clip": 10.0},
                       "action": {"layout": ["u_v", "u_w", "alpha"], "scale": [0.2, 2.0, 1.0]},
                       "network": {"hidden": [8], "activation": "relu",
                                   "output_activation": "tanh"}})


POLICY = {
    "missing": "policy 'nosuch_policy' not found",
    "truncated": "truncated or corrupt npz",
    "wrong_task": "trained for task 'transport'",
    "wrong_shape": "has shape",
    "no_manifest": "manifest.yaml: missing file",
}


@pytest.mark.parametrize("case", sorted(POLICY))
def test_malformed_policy_exits_with_one_line(tmp_path, case):
    d = tmp_path / "pol"
    if case != "missing":
        _good_policy(d, task="transport" if case == "wrong_task" else "rotation")
    if case == "truncated":
        data = (d / "actor.npz").read_bytes()
        (d / "actor.npz").write_bytes(data[: len(data) // 2])
    elif case == "wrong_shape":
        import yaml
        man = yaml.safe_load((d / "manifest.yaml").read_text())
        man["network"]["hidden"] = [16]
        (d / "manifest.yaml").write_text(yaml.safe_dump(man))
    elif case == "no_manifest":
        (d / "manifest.yaml").unlink()
    spec = "nosuch_policy" if case == "missing" else str(d)
    rc, out = _start("etcc_agent", "agent_node", ["-p", "robot:=tb3_1", "-p", f"policy:={spec}"])
    assert rc == 2, out
    _one_clear_line(out, "agent_node:", POLICY[case])


def test_a_good_policy_file_loads(tmp_path):
    """The control case of the policy tests: the same file, unbroken, starts an agent."""
    from etcc_agent.controller import load_controller
    from etcc_agent.core.task import load_task
    _good_policy(tmp_path / "pol")
    ctl = load_controller(str(tmp_path / "pol"), load_task("rotation"))
    assert ctl.kind == "policy" and np.all(np.isfinite(ctl.act(np.zeros(12), (np.zeros(2), 0.0))))


# --- claims of docs/safety.md and docs/ros_graph.md without a test before issue 17 ------------

def test_zero_quaternion_goal_is_ignored_and_the_previous_goal_kept(rig, capfd):
    from geometry_msgs.msg import PoseStamped
    m0 = _ok(rig)
    g = PoseStamped()
    g.pose.position.x, g.pose.position.y = 3.0, 3.0
    g.pose.orientation.w = 0.0                 # (x, y, z, w) = 0: the message's default w is 1
    for _ in range(3):
        rig.goal.publish(g)
        rig.run_steps(1)
    m = _ok(rig, 2)
    assert list(m.error) == pytest.approx(list(m0.error)), "the goal changed"
    assert len(_lines(capfd.readouterr().err, "ignoring an invalid goal")) == 1


def _consensus_by_hand(c0, peer, k, rounds):
    """One live peer that sends the same c_j every round: c <- c + k (c_j - c), so after R rounds
    c = c_j + (1 - k)^R (c0 - c_j) (docs/method.md, missing = skip)."""
    c0, peer = np.asarray(c0, float), np.asarray(peer, float)
    return peer + (1 - k) ** rounds * (c0 - peer)


def test_consensus_with_the_fake_peer_is_the_hand_computed_value(rig):
    m = _ok(rig, 4)
    assert m.messages_received == rig.agent.rounds == 5
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6)


def test_duplicate_estimates_are_dropped_and_used_once(rig, capfd):
    """docs/safety.md: a duplicate estimate (same sender, step and round) is dropped; used twice
    it would double the peer's term in the consensus update."""
    _ok(rig)
    plain = rig.send_estimate

    def twice(sender, receiver, step, rnd, c, pair="tb3_2", sign=True):
        msg = rig.estimate_msg(sender, receiver, step, rnd, c, sign)
        rig.est[pair].publish(msg)
        rig.est[pair].publish(msg)
    rig.send_estimate = twice
    try:
        rig.run_steps(3)
    finally:
        rig.send_estimate = plain
    m = rig.last()
    assert m.status == rig.AgentTelemetry.STATUS_OK and list(m.gamma) == [True]
    # each second copy is dropped: with link signing on, an identical copy is caught as a replay
    # (replays_dropped) before the buffer's own duplicate check (estimates_dropped, auth off)
    assert m.messages_received == 5 and m.estimates_dropped + m.replays_dropped == 5
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6)


@pytest.mark.parametrize("ahead, kept", [(50, True), (51, False)])
def test_messages_more_than_50_steps_ahead_are_ignored(rig, capfd, ahead, kept):
    """docs/safety.md: requests and estimates for a step more than 50 steps ahead are ignored
    (bounded buffers); up to 50 ahead they are kept for their step."""
    _ok(rig)
    k = rig.agent.step_k + ahead
    rig.send_estimate("tb3_2", "tb3_1", k, 0, [1.0, 1.0, 0.0])
    rig.send_request("tb3_2", "tb3_1", k, True, True)
    rig.spin(0.3)
    far = rig.agent.dropped.get("estimate:future", 0), rig.agent.dropped.get("request:future", 0)
    err = capfd.readouterr().err
    if kept:
        assert far == (0, 0) and k in rig.agent.early_est
    else:
        assert far == (1, 1) and k not in rig.agent.early_est
        assert len(_lines(err, "is far ahead of mine")) == 2, err
    _ok(rig, 1)


def test_link_left_live_here_after_the_peer_closed_is_dropped_at_both_ends(rig, capfd):
    """docs/ros_graph.md: a live link is live at both ends unless the closing message is lost or
    late. Here the peer answered the handshake (the link is live at tb3_1), then closed the step
    without the link ("closed, off") instead of sending estimates: tb3_1 must take the link off
    for that step too (no waiting out the round deadlines, no term from the peer)."""
    _ok(rig)
    plain = rig.send_estimate

    def closes(sender, receiver, step, rnd, c, pair="tb3_2", sign=True):
        rig.send_request("tb3_2", "tb3_1", step, False, True)       # 'closed, off'
    rig.send_estimate = closes
    try:
        rig.run_steps(1)
    finally:
        rig.send_estimate = plain
    m = rig.last()
    assert m.status == rig.AgentTelemetry.STATUS_OK
    assert m.messages_received == 0
    assert list(m.c) == pytest.approx(list(m.c_reset)), "a term from a closed link"
    assert rig.agent.prof["links_dropped_late"] >= 1
    assert len(_lines(capfd.readouterr().err, "link off at both ends for that step")) == 1
    m = _ok(rig, 2)                                   # the next steps use the link again
    assert list(m.gamma) == [True] and m.messages_received == 5


def test_an_out_of_range_round_does_not_block_the_real_rounds_of_that_step(rig):
    _ok(rig)
    k = rig.agent.step_k + 1
    rig.send_estimate("tb3_2", "tb3_1", k, 99, [500.0, 0.0, 0.0])
    rig.spin(0.2)
    m = _ok(rig, 1)
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert m.step == k and m.replays_dropped == 0
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6)
