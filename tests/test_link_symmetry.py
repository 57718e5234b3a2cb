"""gamma_ij = gamma_ji at both ends when a handshake message is late (issue 12, realtime timing).

A link is live at an agent once it has seen the peer's `on, ack`; the peer's last answer can be
late, so one end may go live while the other closes its handshake without the link. The agent
therefore (1) tells a peer it asked for but did not take live "closed, off" when it closes its
handshake, (2) drops a live link for the rest of the step when such a "closed, off" arrives during
its rounds (core: RoundBuffer.drop_link), and (3) never waits past its step budget. Live cases
use the one-agent rig of test_bad_input (a fake world and a fake peer tb3_2 in-process).
"""
import time

import numpy as np
import pytest

from etcc_agent.core.links import RoundBuffer, k_nearest


# ---- ROS-free core ------------------------------------------------------------------------------
def test_drop_link_takes_the_peer_out_of_the_open_rounds_only():
    buf = RoundBuffer("a", 3, ["b", "c"], rounds=3)
    assert buf.receive("b", "a", 3, 0, [1.0, 0, 0]) and buf.receive("c", "a", 3, 0, [2.0, 0, 0])
    c, used = buf.close_round(np.zeros(3), 0.2)
    assert used == ["b", "c"]
    assert buf.receive("b", "a", 3, 1, [5.0, 0, 0])          # b's round-1 estimate, then b closes
    assert buf.drop_link("b") and buf.live == ["c"]
    assert not buf.drop_link("b"), "dropped twice"
    assert not buf.complete(1)
    assert buf.receive("c", "a", 3, 1, [2.0, 0, 0]) and buf.complete(1)
    c1, used = buf.close_round(c, 0.2)
    assert used == ["c"], "an estimate of the dropped link was used after the drop"
    assert not buf.receive("b", "a", 3, 2, [1.0, 0, 0]) and buf.dropped["not_live"] == 1


def test_k_nearest_orders_by_distance_then_name():
    others = {"b": np.array([1.0, 0]), "c": np.array([0, 1.0]), "d": np.array([0.5, 0]),
              "e": np.array([3.0, 0])}
    assert k_nearest(np.zeros(2), others, 2) == ["d", "b"]    # b and c tie: by name
    assert k_nearest(np.zeros(2), others, 9) == ["d", "b", "c", "e"]
    assert k_nearest(np.zeros(2), {}, 2) == [] and k_nearest(np.zeros(2), others, 0) == []


# ---- the agent node -----------------------------------------------------------------------------
pytest.importorskip("rclpy")
import test_bad_input  # noqa: E402  (the one-agent rig and its helpers)

# bound, not imported by name: an imported fixture reads as redefined (F811) by every test's
# `rig` argument
_ok, rig = test_bad_input._ok, test_bad_input.rig


def _requests_from_agent(rig):
    got = []
    from etcc_agent import topics
    from etcc_agent.qos import profile
    rig.world.create_subscription(rig.LinkRequest, topics.pair_request("tb3_1", "tb3_2"),
                                  lambda m: got.append(m) if m.sender == "tb3_1" else None,
                                  profile("link"))
    rig.spin(0.5)
    return got


@pytest.mark.ros
def test_agent_tells_a_peer_whose_answer_is_late_that_the_link_is_off(rig):
    """tb3_2 asked (on, not ack) and never confirms: tb3_1 answered "on, ack" (its round-0
    estimate), so tb3_2 may take the link live; at its handshake deadline tb3_1 must say "closed,
    off" for that step, once."""
    from etcc_agent import topics
    from etcc_agent.qos import profile
    acks = []
    rig.world.create_subscription(rig.Estimate, topics.pair_estimate("tb3_1", "tb3_2"),
                                  lambda m: acks.append((m.step, m.round))
                                  if m.sender == "tb3_1" else None, profile("link"))
    sent = _requests_from_agent(rig)
    _ok(rig)
    rig.peer_c = None                         # the fake peer stops answering on its own
    k = rig.agent.step_k + 1
    rig.send_request("tb3_2", "tb3_1", k, True, False)
    rig.spin(0.2)
    n0 = len(sent)
    rig.run_steps(1)
    rig.spin(0.3)
    mine = [(m.on, m.ack) for m in sent[n0:] if m.step == k]
    assert rig.last().step == k and list(rig.last().gamma) == [False]
    assert (k, 0) in acks, f"tb3_1 never answered the request: {mine}, estimates {acks}"
    assert (True, True) not in mine, "the ack went as a request, not as round 0's estimate"
    assert mine[-1] == (False, True) and mine.count((False, True)) == 1, \
        f"no single 'closed, off' after the handshake deadline: {mine}"


@pytest.mark.ros
def test_a_late_closed_off_drops_a_live_link_at_this_end_too(rig):
    """tb3_2's (on, ack) made the link live at tb3_1; then tb3_2's "closed, off" for the same step
    arrives while tb3_1 waits in its rounds: the link is off at tb3_1 too (telemetry gamma false,
    no estimate of tb3_2 used), and the step ends without waiting out the round deadline."""
    _ok(rig)
    rig.peer_c = None
    k = rig.agent.step_k + 1
    rig.send_request("tb3_2", "tb3_1", k, True, True)      # live at tb3_1 as soon as step k begins
    rig.spin(0.2)
    rig.frame()
    end = time.monotonic() + 10
    while time.monotonic() < end and not (rig.agent.step_k == k and rig.agent.phase == "rounds"):
        rig.spin(0.005)
    assert rig.agent.buf is not None and rig.agent.buf.live == ["tb3_2"], "the link did not go live"
    n0 = len(rig.tel)
    rig.send_request("tb3_2", "tb3_1", k, False, True)
    end = time.monotonic() + 10
    while time.monotonic() < end and len(rig.tel) == n0:
        rig.spin(0.01)
    m = rig.last()
    assert m.step == k and list(m.neighbors) == ["tb3_2"]
    assert list(m.gamma) == [False], \
        "the link stayed live at this end after the peer closed without it"
    assert m.messages_received == 0 and list(m.c) == pytest.approx(list(m.c_reset))
    assert rig.agent.prof["links_dropped_late"] == 1


@pytest.mark.ros
def test_every_wait_of_a_step_ends_within_the_step_budget(rig):
    """With a step budget, no deadline lies past tick + budget, however long the timeouts."""
    a = rig.agent
    _ok(rig)
    a.budget_given, a.step_budget = True, 0.06                  # timeouts of the rig: 0.5 / 0.4 s
    # nothing answers: every wait runs out
    rig.peer_c = None
    deadlines = []
    orig = a._set_deadline

    def spy(timeout):
        orig(timeout)
        deadlines.append(a.deadline - a.t_tick)
    a._set_deadline = spy
    rig.run_steps(2)
    assert deadlines and max(deadlines) <= 0.06 + 1e-9, deadlines
    assert rig.last().status == rig.AgentTelemetry.STATUS_OK



class _NoLinks:
    """Drives but never asks for links (alpha < 0): the agent says "on" only where the peer does."""
    kind, scheme, name = "test", None, "no-links"

    def act(self, obs, goal):
        return np.array([0.1, 0.5, -1.0])


@pytest.mark.ros
def test_an_estimate_from_a_peer_not_live_here_is_answered_closed_off_once(rig):
    """docs/ros_graph.md: an estimate from a robot that is not live here is answered "closed, off",
    once per step. tb3_1 asks nobody (alpha < 0) and takes tb3_2's link live because tb3_2 asks;
    tb3_3 is tracked but silent, so tb3_1 never said "on" to it and its handshake close tells it
    nothing. While tb3_1's rounds 1.. of step k run, tb3_3 sends an estimate per round as if the
    link were live: tb3_1 answers "closed, off" for step k once, and uses none of them. (Round
    0's estimate to tb3_2 is tb3_1's handshake ack: an estimate then would be tb3_3's "on, heard
    you", a link it may ask for.)"""
    from etcc_agent import topics
    from etcc_agent.qos import profile
    from test_bad_input import _consensus_by_hand

    rig.bodies["tb3_3"] = (1.4, 1.8)
    end = time.monotonic() + 20
    while time.monotonic() < end and not (
            "tb3_3" in rig.agent.pair_pubs
            and rig.world.count_subscribers(topics.pair_estimate("tb3_1", "tb3_3")) >= 1):
        rig.run_steps(1)
    rig.agent.controller = _NoLinks()
    rig.run_steps(2)                          # alpha < 0 is in force from the next step on
    m = rig.last()
    assert "tb3_3" in m.tracked and [j for j, g in zip(m.neighbors, m.gamma) if g] == ["tb3_2"], m
    answers, sent = [], []
    target = {"k": None}

    def during_rounds(e):                     # tb3_1's estimate to tb3_2: its rounds are running
        if e.sender == "tb3_1" and e.step == target["k"] and e.round >= 1:
            rig.send_estimate("tb3_3", "tb3_1", e.step, e.round, [500.0, 0.0, 0.0], pair="tb3_3")
            sent.append(e.round)
    rig.world.create_subscription(rig.LinkRequest, topics.pair_request("tb3_1", "tb3_3"),
                                  lambda a: answers.append(a) if a.sender == "tb3_1" else None,
                                  profile("link"))
    rig.world.create_subscription(rig.Estimate, topics.pair_estimate("tb3_1", "tb3_2"),
                                  during_rounds, profile("link"))
    rig.spin(0.5)
    target["k"] = k = rig.agent.step_k + 1
    rig.run_steps(1)
    rig.spin(0.3)
    assert len(sent) == rig.agent.rounds - 1, \
        f"tb3_1 ran {len(sent) + 1} rounds with tb3_2 in step {k}"
    mine = [(a.on, a.ack) for a in answers if a.step == k]
    assert mine.count((False, True)) == 1 and not any(on for on, _ack in mine), \
        f"not one 'closed, off' to tb3_3 for step {k}: {mine}"
    m = rig.last()
    assert m.step == k
    want = _consensus_by_hand(m.c_reset, rig.peer_c, rig.agent.k, rig.agent.rounds)
    assert list(m.c) == pytest.approx(want.tolist(), abs=1e-6), "tb3_3's estimate was used"
