"""core.control_step.ControlStep without ROS or DDS: the agent's control step fed by hand with
inputs, link messages and the two clocks, asserting the actions it returns.

Agent "a" at (1, 0), payload at (0, 0), peers "b" at (2, 0) and "c" at (5, 0), all yaw 0; own
contact wrench (1.5, 0, 0); dT = 0.1, dt = 0.02 (5 rounds for "ours"), consensus gain 0.25.
"""
from types import SimpleNamespace as NS

import numpy as np
import pytest

from etcc_agent.core import control_step as cs
from etcc_agent.core.task import load_task, task_path

TASK = load_task(task_path("rotation"))
POS = {"a": (1.0, 0.0), "payload": (0.0, 0.0), "b": (2.0, 0.0), "c": (5.0, 0.0)}
C_B = [0.5, 1.0, 0.0]      # what b sends in every round


class Fixed:
    kind, scheme, name = "test", None, "fixed"

    def __init__(self):
        self.out = np.array([0.1, 0.5, 1.0])

    def act(self, obs, goal):
        return self.out


class Rig:
    def __init__(self, **kw):
        self.ros, self.wall = 0.0, 100.0
        self.ctl = Fixed()
        opts = dict(dT=0.1, dt=0.02, k=0.25, K=2, scheme="ours", n_agents=3, wall_stale_after=0.0)
        opts.update(kw)
        self.sm = cs.ControlStep("a", TASK, self.ctl, ros_now=lambda: self.ros,
                                 wall_now=lambda: self.wall, **opts)
        self.sm.add_peer("b")
        self.sm.add_peer("c")
        self.sm.on_goal(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)

    def inputs(self, t, bodies=("a", "payload")):
        self.sm.on_payload_twist(0.0, 0.0, 0.0, t)
        self.sm.on_wrench(1.5, 0.0, 0.0, t)
        for body in bodies:
            self.sm.on_pose(body, *POS[body], 0.0, 0.0, 0.0, 1.0, t)

    def step(self, t, bodies=("a", "payload")):
        """Inputs stamped t, then ROS time reaches t: the actions."""
        self.ros = t
        self.inputs(t, bodies)
        self.sm.take()
        self.sm.tick(t)
        return self.sm.take()

    def later(self, seconds):
        """The wall clock moves on; the periodic deadline check runs."""
        self.wall += seconds
        self.sm.check_deadline()
        return self.sm.take()


def request(step, on=True, ack=True, sender="b"):
    return NS(sender=sender, receiver="a", step=step, seq=0, on=on, ack=ack, key_epoch=0, mac=[])


def estimate(step, rnd, c=C_B, sender="b"):
    return NS(sender=sender, receiver="a", step=step, round=rnd, c=list(c), n_assumed=3,
              key_epoch=0, mac=[])


def of(kind, actions):
    return [a for a in actions if isinstance(a, kind)]


def telemetry(actions):
    (t,) = of(cs.Telemetry, actions)
    return t.fields


def test_alone_it_acts_at_once_and_clips_to_the_limits():
    r = Rig()
    out = r.step(1.0)
    assert of(cs.Command, out) == [cs.Command(0.1, 0.5)]
    f = telemetry(out)
    assert f["status"] == cs.OK and f["step"] == 10 and f["neighbors"] == [] and f["n_assumed"] == 3
    assert f["c_reset"] == [1.5, 0.0, 0.0] and f["c"] == [1.5, 0.0, 0.0]
    assert r.sm.phase == "idle" and of(cs.Wake, out)[-1] == cs.Wake(None)
    r.ctl.out = np.array([5.0, -9.0, 1.0])
    out = r.step(1.1)
    assert of(cs.Command, out) == [cs.Command(0.21, -2.6)]
    assert telemetry(out)["u_policy"] == [5.0, -9.0]


def test_a_stale_own_pose_stops_the_robot():
    """stale_after 0.3: the own pose last stamped 1.0 still drives at 1.2, stops at 1.4 (at
    exactly 0.3 s old either may happen: 0.1 s steps in floating point)."""
    r = Rig()
    r.step(1.0)
    for t in (1.1, 1.2, 1.3):
        r.step(t, bodies=("payload",))      # the own pose stops coming: the frame wait ends
        out = r.later(0.021)                # ... at frame_wait (0.02 s)
        if t < 1.25:
            assert of(cs.Command, out) == [cs.Command(0.1, 0.5)], t
    r.step(1.4, bodies=("payload",))
    out = r.later(0.021)
    assert of(cs.Command, out) == [cs.Command(0.0, 0.0)]
    f = telemetry(out)
    assert f["status"] == cs.STALE_POSE and np.all(np.isnan(f["error"]))


def test_the_frame_wait_ends_when_the_own_and_payload_poses_arrive():
    r = Rig()
    r.ros = 1.0
    r.sm.tick(1.0)
    assert r.sm.phase == "frame" and not of(cs.Command, r.sm.take())
    r.inputs(1.0)
    assert of(cs.Command, r.sm.take()) == [cs.Command(0.1, 0.5)]


def test_a_link_is_live_only_when_both_ends_say_on():
    r = Rig()
    out = r.step(1.0, bodies=("a", "payload", "b"))
    assert of(cs.SendRequest, out) == [cs.SendRequest("b", 10, True, False)]   # alpha unknown: on
    r.sm.on_request(request(10, on=False), "b")       # b says off (and heard me)
    out = r.sm.take()
    assert not of(cs.SendEstimate, out)
    f = telemetry(out)
    assert f["neighbors"] == ["b"] and f["requested"] == [True] and f["gamma"] == [False]
    assert f["c"] == [1.5, 0.0, 0.0] and f["messages_received"] == 0


def test_consensus_rounds_over_a_live_link_by_hand():
    """Each round c <- c + 0.25 (c_b - c): from (1.5, 0, 0) towards c_b = (0.5, 1, 0), after 5
    rounds c = c_b + 0.75^5 (c0 - c_b) = (0.5 + 0.2373046875, 1 - 0.2373046875, 0)."""
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))
    r.sm.on_request(request(10), "b")
    out = r.sm.take()
    # my answer "on, heard you" is round 0's estimate itself: no second request
    assert of(cs.SendRequest, out) == []
    assert of(cs.SendEstimate, out) == [cs.SendEstimate("b", 10, 0, [1.5, 0.0, 0.0], 3)]
    for rnd in range(5):
        r.sm.on_estimate(estimate(10, rnd), "b")
        out = r.sm.take()
        if rnd == 0:
            assert of(cs.SendEstimate, out) == [cs.SendEstimate("b", 10, 1, [1.25, 0.25, 0.0], 3)]
    f = telemetry(out)
    assert f["gamma"] == [True] and f["rounds_exchanged"] == [5] and f["messages_received"] == 5
    assert f["messages_sent"] == 5
    assert f["c"] == pytest.approx([0.7373046875, 0.7626953125, 0.0], abs=1e-12)


def test_an_estimate_in_my_handshake_is_the_peers_ack_and_is_answered_with_mine():
    """b heard my request and sent round 0's estimate as its "on, heard you": the link is live
    here, my own round-0 estimate goes back as my ack, and b's value closes round 0."""
    r = Rig()
    out = r.step(1.0, bodies=("a", "payload", "b"))
    assert of(cs.SendRequest, out) == [cs.SendRequest("b", 10, True, False)]
    r.sm.on_estimate(estimate(10, 0), "b")
    out = r.sm.take()
    assert of(cs.SendRequest, out) == []
    assert of(cs.SendEstimate, out) == [cs.SendEstimate("b", 10, 0, [1.5, 0.0, 0.0], 3),
                                        cs.SendEstimate("b", 10, 1, [1.25, 0.25, 0.0], 3)]
    assert r.sm.phase == "rounds" and r.sm.buf.live == ["b"]


def test_an_estimate_before_i_asked_is_no_ack():
    """c was never asked (it is not tracked, so not in my group) and never asked me: its
    estimate in my handshake cannot answer a request of mine; it waits and is dropped as not
    live, and no link to c goes live."""
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))
    r.sm.on_estimate(estimate(10, 0, sender="c"), "c")
    assert of(cs.SendEstimate, r.sm.take()) == [] and r.sm.phase == "handshake"
    r.sm.on_request(request(10), "b")
    r.sm.take()
    assert r.sm.buf.live == ["b"] and r.sm.dropped["estimate:not_live"] == 1


def _exchange(a, b):
    """Deliver every link message between ControlSteps a and b until both are quiet; returns
    the actions each sent, by kind."""
    sent = {a.robot: [], b.robot: []}
    queue = [(a, x) for x in a.take()] + [(b, x) for x in b.take()]
    while queue:
        src, x = queue.pop(0)
        sent[src.robot].append(x)
        dst = b if src is a else a
        if isinstance(x, cs.SendRequest):
            dst.on_request(NS(sender=src.robot, receiver=x.peer, step=x.step, seq=x.seq, on=x.on,
                              ack=x.ack, key_epoch=x.key_epoch, mac=x.mac), src.robot)
        elif isinstance(x, cs.SendEstimate):
            dst.on_estimate(NS(sender=src.robot, receiver=x.peer, step=x.step, round=x.round,
                               c=list(x.c), n_assumed=x.n_assumed, key_epoch=x.key_epoch,
                               mac=x.mac), src.robot)
        else:
            continue
        queue += [(dst, y) for y in dst.take()]
    return sent


@pytest.mark.parametrize("scheme,rounds", [("full", 5), ("etc", 1), ("nocom", 0)])
def test_one_request_and_the_rounds_per_link_end_and_period(scheme, rounds):
    """Two agents, both on: each sends one request and `rounds` estimates a period (the ack
    rides on round 0), and consensus runs as by hand: a pair's gap halves each round (k = 0.25),
    c = 1 +- 0.5 * 0.5^rounds. nocom: "off", then "off, heard you" (which ends the other's wait
    when the first was lost), no estimate."""
    clock = {"t": 0.0}
    sms = {}
    for me, other in (("a", "b"), ("b", "a")):
        sm = cs.ControlStep(me, TASK, Fixed(), ros_now=lambda: clock["t"],
                            wall_now=lambda: 100.0, scheme=scheme, n_agents=2,
                            wall_stale_after=0.0, dT=0.1, dt=0.02, k=0.25, K=1)
        sm.add_peer(other)
        sm.on_goal(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
        sms[me] = sm
    for step in (10, 11):
        clock["t"] = t = step * 0.1
        for me, sm in sms.items():
            sm.on_payload_twist(0.0, 0.0, 0.0, t)
            sm.on_wrench(1.5 if me == "a" else 0.5, 0.0, 0.0, t)
            for body, xy in (("payload", (0.0, 0.0)), ("a", (1.0, 0.0)), ("b", (-1.0, 0.0))):
                sm.on_pose(body, *xy, 0.0, 0.0, 0.0, 1.0, t)
            sm.take()
            sm.tick(t)
        sent = _exchange(sms["a"], sms["b"])
        for me in ("a", "b"):
            assert len(of(cs.SendRequest, sent[me])) == (1 if rounds else 2)
            assert len(of(cs.SendEstimate, sent[me])) == rounds
            (f,) = [x.fields for x in sent[me] if isinstance(x, cs.Telemetry)]
            assert f["gamma"] == [rounds > 0] and f["messages_sent"] == rounds
            assert f["messages_received"] == rounds
        ca, cb = (next(x.fields["c"] for x in sent[m] if isinstance(x, cs.Telemetry))
                  for m in ("a", "b"))
        gap = 0.5 * 0.5 ** rounds
        assert ca == pytest.approx([1 + gap, 0, 0]) and cb == pytest.approx([1 - gap, 0, 0])


class _Coin:
    """Drives nowhere; alpha from its own coin each period (so links go on and off)."""
    kind, scheme, name = "test", None, "coin"

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def act(self, obs, goal):
        return np.array([0.0, 0.0, self.rng.choice([-1.0, 1.0])])


@pytest.mark.parametrize("seed", range(4))
def test_links_stay_symmetric_and_consensus_keeps_the_sum_under_any_delivery_order(seed):
    """Five agents, K = 2, alpha from a coin, link messages delivered in a random interleaving
    (none lost, so no deadline matters), in order per writer, i.e. per sender, receiver and
    topic, as DDS delivers them, but requests and estimates of one sender in any order with each
    other (two topics): each period every link is live at both ends or at neither, each end
    used what the other sent, and the rounds keep sum_i c_i (Laplacian consensus over a
    symmetric graph)."""
    rng = np.random.default_rng(seed)
    names = ["a", "b", "c", "d", "e"]
    pos = {n: (np.cos(2 * np.pi * i / 5), np.sin(2 * np.pi * i / 5)) for i, n in enumerate(names)}
    clock = {"t": 0.0}
    sms = {}
    for i, me in enumerate(names):
        sm = cs.ControlStep(me, TASK, _Coin(100 * seed + i), ros_now=lambda: clock["t"],
                            wall_now=lambda: 100.0, scheme="ours", n_agents=5,
                            wall_stale_after=0.0, dT=0.1, dt=0.02, k=0.2, K=2)
        for o in names:
            if o != me:
                sm.add_peer(o)
        sm.on_goal(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
        sms[me] = sm
    live_links = 0
    for step in range(10, 30):
        clock["t"] = t = step * 0.1
        queues: dict = {}            # (sender, receiver, kind) -> FIFO: one DDS writer -> reader
        tel = {}

        def post(src, actions):
            for x in actions:
                if isinstance(x, cs.Telemetry):
                    tel[src] = x.fields
                elif isinstance(x, (cs.SendRequest, cs.SendEstimate)):
                    queues.setdefault((src, x.peer, type(x).__name__), []).append(x)
        for me, sm in sms.items():
            sm.on_payload_twist(0.0, 0.0, 0.0, t)
            sm.on_wrench(*rng.normal(0, 1, 3), t)
            sm.on_pose("payload", 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, t)
            for o in names:
                sm.on_pose(o, *pos[o], 0.0, 0.0, 0.0, 1.0, t)
            sm.take()
            sm.tick(t)
            post(me, sm.take())
        while any(queues.values()):
            busy = sorted(k for k, q in queues.items() if q)
            key = busy[int(rng.integers(len(busy)))]
            src, x = key[0], queues[key].pop(0)
            dst = sms[x.peer]
            if isinstance(x, cs.SendRequest):
                dst.on_request(NS(sender=src, receiver=x.peer, step=x.step, seq=x.seq, on=x.on,
                                  ack=x.ack, key_epoch=0, mac=b""), src)
            else:
                dst.on_estimate(NS(sender=src, receiver=x.peer, step=x.step, round=x.round,
                                   c=list(x.c), n_assumed=x.n_assumed, key_epoch=0, mac=b""), src)
            post(x.peer, dst.take())
        assert sorted(tel) == names, f"step {step}: not every agent acted"
        live = {me: {j for j, g in zip(f["neighbors"], f["gamma"]) if g} for me, f in tel.items()}
        for i in names:
            for j in live[i]:
                assert i in live[j], f"step {step}: {i}-{j} live at {i} only"
        live_links += sum(len(v) for v in live.values())
        assert sum(f["messages_sent"] for f in tel.values()) == \
            sum(f["messages_received"] for f in tel.values())
        total0 = np.sum([f["c_reset"] for f in tel.values()], 0)
        total = np.sum([f["c"] for f in tel.values()], 0)
        assert total == pytest.approx(total0, abs=1e-9)
    assert live_links > 0, "no link ever went live: the test checked nothing"


def test_the_handshake_deadline_finishes_the_phase_and_closes_the_link_i_offered():
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))       # b never answers
    assert r.sm.phase == "handshake"
    assert r.later(0.02) == [] and r.sm.phase == "handshake"    # handshake_timeout 0.03
    out = r.later(0.011)
    assert cs.SendRequest("b", 10, False, True) in out     # told "on" before: now "closed, off"
    assert of(cs.Command, out) == [cs.Command(0.1, 0.5)] and telemetry(out)["gamma"] == [False]
    assert r.sm.prof["handshake_deadline"] == 1


def test_an_off_request_after_my_step_closed_is_answered_so_its_sender_need_not_wait():
    """nocom: a alone finishes step 10 at once (b is not tracked, so not in a's group); b has a
    among its nearest and asks "off, not heard you" after that. Without an answer b would sit out
    its whole handshake timeout (0.3 s in lockstep); a answers "closed, off", and only requests
    that have not heard from a: an answer (ack) is never answered, so no ping-pong."""
    r = Rig(scheme="nocom")
    out = r.step(1.0)
    assert of(cs.Command, out) and r.sm.phase == "idle"
    r.sm.on_request(request(10, on=False, ack=False), "b")
    assert of(cs.SendRequest, r.sm.take()) == [cs.SendRequest("b", 10, False, True)]
    r.sm.on_request(request(10, on=False, ack=True), "b")
    assert of(cs.SendRequest, r.sm.take()) == []
    # the same while a is in its rounds with another peer: b is not live there
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "c"))
    r.sm.on_request(request(10, sender="c"), "c")
    r.sm.take()
    assert r.sm.phase == "rounds"
    r.sm.on_request(request(10, on=False, ack=False), "b")
    assert of(cs.SendRequest, r.sm.take()) == [cs.SendRequest("b", 10, False, True)]


def test_early_messages_are_queued_and_used_at_their_step():
    r = Rig()
    r.step(1.0)
    r.sm.on_request(request(11), "b")          # step 11 has not begun here
    r.sm.on_estimate(estimate(11, 0), "b")
    assert list(r.sm.early_req) == [11] and list(r.sm.early_est) == [11] and r.sm.take() == []
    out = r.step(1.1, bodies=("a", "payload", "b"))
    # the queued request made the link live at once, the queued round-0 estimate closed round 0
    assert of(cs.SendEstimate, out) == [cs.SendEstimate("b", 11, 0, [1.5, 0.0, 0.0], 3),
                                        cs.SendEstimate("b", 11, 1, [1.25, 0.25, 0.0], 3)]
    assert r.sm.early_req == {} and r.sm.early_est == {} and r.sm.phase == "rounds"


def test_far_future_and_foreign_link_messages_are_dropped():
    r = Rig()
    r.step(1.0)
    r.sm.on_request(request(10 + cs.EARLY_STEPS + 1), "b")
    r.sm.on_estimate(estimate(11, 0, sender="c"), "b")       # c writing on the pair topic of b
    assert r.sm.early_req == {} and r.sm.early_est == {}
    assert r.sm.dropped["request:future"] == 1 and r.sm.dropped["estimate:unknown_sender"] == 1


def test_a_request_from_an_untracked_robot_is_answered_off():
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))    # c has no fresh pose
    r.sm.on_request(request(10, ack=False, sender="c"), "c")
    assert of(cs.SendRequest, r.sm.take()) == [cs.SendRequest("c", 10, False, True)]
    assert r.sm.dropped["request:untracked"] == 1


def test_the_k_nearest_are_grouped_and_n_counts_the_tracked():
    r = Rig(K=1, n_mode="tracked")
    out = r.step(1.0, bodies=("a", "payload", "b", "c"))
    assert of(cs.SendRequest, out) == [cs.SendRequest("b", 10, True, False)]   # b at 1 m, c at 4 m
    assert r.sm.n_assumed == 3 and r.sm.tracked_now == {"b", "c"}


def test_n_nearest_is_the_group_size_not_k():
    """K = 2 with one other robot tracked: the group, and telemetry's n_nearest, is 1 (min(K,
    N - 1), docs/safety.md); with b and c tracked it is 2."""
    r = Rig(n_mode="tracked")
    r.step(1.0, bodies=("a", "payload", "b"))
    f = telemetry(r.later(0.031))                        # the handshake deadline (0.03 s)
    assert f["n_nearest"] == 1 and f["neighbors"] == ["b"] and f["n_assumed"] == 2
    r = Rig(n_mode="tracked")
    r.step(1.0, bodies=("a", "payload", "b", "c"))
    f = telemetry(r.later(0.031))
    assert f["n_nearest"] == 2 and sorted(f["neighbors"]) == ["b", "c"] and f["n_assumed"] == 3


def test_a_peer_silent_for_quiet_after_steps_is_no_longer_waited_for_but_still_asked():
    """b is tracked but never answers (its agent died): steps 10, 11, 12 wait for it until the
    handshake deadline (0.03 s); after quiet_after = 3 silent steps, step 13 acts at its tick
    without waiting, still asks b (on) and, closing at once, tells it "closed, off"."""
    r = Rig()
    for k, t in ((10, 1.0), (11, 1.1), (12, 1.2)):
        out = r.step(t, bodies=("a", "payload", "b"))
        assert of(cs.SendRequest, out) == [cs.SendRequest("b", k, True, False)]
        assert not of(cs.Command, out) and r.sm.phase == "handshake", k
        assert of(cs.Command, r.later(0.031)) == [cs.Command(0.1, 0.5)], k
    out = r.step(1.3, bodies=("a", "payload", "b"))
    assert of(cs.Command, out) == [cs.Command(0.1, 0.5)] and r.sm.phase == "idle"
    assert of(cs.SendRequest, out) == [cs.SendRequest("b", 13, True, False),
                                       cs.SendRequest("b", 13, False, True)]
    f = telemetry(out)
    assert f["neighbors"] == ["b"] and f["gamma"] == [False]


def test_a_quiet_peer_that_speaks_after_my_handshake_closed_is_waited_for_again():
    """b was silent for quiet_after steps (quiet: my handshake closes at once). Its request for
    step 13 comes after that, answered "closed, off". It speaks again, so step 14 waits for it
    and the link goes live. (Before, "heard" counted only inside my handshake, so b stayed quiet
    and the link off at every step while b answered every one.)"""
    r = Rig()
    for t in (1.0, 1.1, 1.2):
        r.step(t, bodies=("a", "payload", "b"))
        r.later(0.031)
    r.step(1.3, bodies=("a", "payload", "b"))
    assert r.sm.phase == "idle"                          # b quiet: step 13 acted at once
    r.sm.on_request(request(13, ack=False), "b")         # b's request, after my close
    assert of(cs.SendRequest, r.sm.take()) == [cs.SendRequest("b", 13, False, True)]
    out = r.step(1.4, bodies=("a", "payload", "b"))
    assert r.sm.phase == "handshake" and not of(cs.Command, out)   # waits for b again
    r.sm.on_request(request(14), "b")
    out = r.sm.take()
    assert of(cs.SendEstimate, out)[0] == cs.SendEstimate("b", 14, 0, [1.5, 0.0, 0.0], 3)
    assert r.sm.phase == "rounds" and r.sm.buf.live == ["b"]


def test_an_off_from_a_live_peer_drops_the_link_at_my_end_too():
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))
    r.sm.on_request(request(10), "b")
    r.sm.take()
    r.sm.on_request(request(10, on=False), "b")    # b closed its handshake without the link
    out = r.sm.take()
    assert telemetry(out)["gamma"] == [False] and r.sm.prof["links_dropped_late"] == 1


def test_estop_stops_at_once_and_holds_until_released():
    r = Rig()
    r.step(1.0)
    r.sm.on_estop(True)
    out = r.sm.take()
    assert of(cs.Command, out) == [cs.Command(0.0, 0.0)] and of(cs.Log, out)[0].level == "warning"
    out = r.step(1.1)
    assert telemetry(out)["status"] == cs.ESTOP and of(cs.Command, out) == [cs.Command(0.0, 0.0)]
    r.sm.on_estop(False)
    assert telemetry(r.step(1.2))["status"] == cs.OK


def test_invalid_inputs_are_dropped_and_counted():
    r = Rig()
    r.sm.on_pose("a", float("nan"), 0.0, 0.0, 0.0, 0.0, 1.0, 1.0)
    r.sm.on_wrench(1e5, 0.0, 0.0, 1.0)
    r.sm.on_goal(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)      # zero quaternion: the old goal stays
    assert r.sm.bad_inputs == 3 and "a" not in r.sm.tracks and r.sm.wrench is None
    assert r.sm.goal is not None


def test_no_input_yet_is_waiting():
    r = Rig()
    r.ros = 1.0
    r.sm.tick(1.0)
    out = r.later(0.021)
    assert telemetry(out)["status"] == cs.WAITING and of(cs.Command, out) == [cs.Command(0.0, 0.0)]


def test_each_reason_for_waiting_is_logged_once_figures_aside():
    """A robot that waits first for its pose and then for its contact wrench says both (the log
    once said only the first "no ..." reason); a reason that differs only in its figures (a pose
    older each step) is one reason, logged once."""
    r = Rig()
    logs = []

    def tick(t):
        r.ros = t
        r.sm.tick(t)
        out = r.later(0.021)
        logs.extend(x.text for x in of(cs.Log, out))
        return telemetry(out)["status"]

    assert tick(1.0) == cs.WAITING and tick(1.1) == cs.WAITING
    r.sm.on_payload_twist(0.0, 0.0, 0.0, 1.15)
    for body in ("a", "payload"):
        r.sm.on_pose(body, *POS[body], 0.0, 0.0, 0.0, 1.0, 1.15)
    assert tick(1.2) == cs.WAITING and tick(1.3) == cs.WAITING
    assert tick(1.8) == cs.STALE_POSE and tick(1.9) == cs.STALE_POSE
    stops = [t for t in logs if "stopped:" in t]
    assert stops == ["a stopped: no pose of a yet", "a stopped: no contact wrench yet",
                     "a stopped: pose of a is 0.65 s old"], logs


def test_an_exception_in_the_step_stops_the_robot():
    r = Rig()

    def boom(obs, goal):
        raise RuntimeError("bug")
    r.ctl.act = boom
    out = r.step(1.0)
    assert telemetry(out)["status"] == cs.INVALID_OUTPUT
    assert of(cs.Command, out) == [cs.Command(0.0, 0.0)]
    assert of(cs.Log, out)[0].level == "error"


def test_the_watchdog_stops_a_robot_whose_pose_stopped_arriving():
    r = Rig(wall_stale_after=0.2)
    r.step(1.0)
    r.wall += 0.15
    r.sm.watchdog()
    assert r.sm.take() == []
    r.wall += 0.1
    r.sm.watchdog()
    out = r.sm.take()
    assert of(cs.Command, out) == [cs.Command(0.0, 0.0)] and r.sm.last_cmd == (0.0, 0.0)


def test_the_step_budget_caps_the_waits():
    """step_budget 0.04 s after the tick (wall 100.0): the handshake waits its 0.03 s; b answers
    at 100.035, so the first round's 0.012 s would end at 100.047: cut to 100.04, and at the
    budget every round closes with what arrived (nothing) and the robot acts."""
    r = Rig(step_budget=0.04)
    out = r.step(1.0, bodies=("a", "payload", "b"))
    assert of(cs.Wake, out)[-1] == cs.Wake(pytest.approx(100.03))
    r.wall += 0.035
    r.sm.on_request(request(10), "b")
    out = r.sm.take()
    assert r.sm.phase == "rounds" and of(cs.Wake, out)[-1] == cs.Wake(pytest.approx(100.04))
    assert r.sm.prof["budget_capped"] == 1
    out = r.later(0.006)
    f = telemetry(out)
    assert f["gamma"] == [True] and f["rounds_exchanged"] == [0] and f["c"] == [1.5, 0.0, 0.0]
    assert r.sm.prof["round_deadline"] == 5


def test_a_new_tick_finishes_a_step_still_running():
    r = Rig()
    r.step(1.0, bodies=("a", "payload", "b"))      # waits for b
    out = r.step(1.1, bodies=("a", "payload", "b"))
    statuses = [t.fields["step"] for t in of(cs.Telemetry, out)]
    assert statuses == [10] and r.sm.step_k == 11 and r.sm.prof["overruns"] == 1


def test_link_messages_are_signed_and_forged_ones_refused(tmp_path):
    """With a team key, a's requests carry a MAC that b's verifier takes; an estimate whose MAC
    does not verify is counted as forged and never reaches the step (nor its early queue)."""
    from etcc_agent.core import auth
    key = auth.write_key_file(tmp_path / "team.key", auth.team_document("t", ["a", "b"]))
    verifier, said = cs.link_auth("a", "hmac", str(key), 8)
    assert said.level == "info"
    r = Rig(verifier=verifier)
    out = r.step(1.0, bodies=("a", "payload", "b"))
    (req,) = of(cs.SendRequest, out)
    assert req.key_epoch == verifier.epoch and len(req.mac) == 32
    at_b = auth.Verifier(auth.load_key_file(key), "b")
    assert at_b.check_request("a", "b", req.step, req.seq, req.on, req.ack, req.key_epoch,
                              req.mac) is None
    forged = estimate(11, 0)
    forged.key_epoch, forged.mac = verifier.epoch, [0] * 32
    r.sm.on_estimate(forged, "b")
    assert r.sm.early_est == {} and r.sm.forged_since == 1 and r.sm.dropped["estimate:mac"] == 1
    with pytest.raises(ValueError, match="no team key"):
        cs.link_auth("a", "hmac", "", 8)
    assert cs.link_auth("a", "none", "", 8)[0] is None
