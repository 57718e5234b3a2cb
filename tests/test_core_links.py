"""The per-agent handshake and consensus rounds (core.links) agree with the vectorised core when
every message arrives, and degrade safely (a link sits the round out) when messages are lost."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from etcc_agent.core import consensus, grouping, trigger
from etcc_agent.core.links import Handshake, RoundBuffer, random_coin, wants_link


def names(n):
    return [f"tb3_{i + 1}" for i in range(n)]


def run_handshake(pos, alpha, scheme, K, drop=lambda msg: False, seed=0, step=7, max_iter=50):
    """Deliver requests among all agents until quiet; returns ({name: live list}, handshakes)."""
    n = len(pos)
    nm = names(n)
    group_idx = grouping.knn_indices(np.asarray(pos), K)
    hs = {nm[i]: Handshake(nm[i], step, [nm[j] for j in group_idx[i]], scheme, alpha[i], seed)
          for i in range(n)}
    for _ in range(max_iter):
        msgs = [(a, *o) for a, h in hs.items() for o in h.outgoing()]
        if not msgs:
            break
        for sender, peer, on, ack in msgs:
            if not drop((sender, peer, on, ack)):
                hs[peer].receive(sender, peer, step, on, ack)
    return {a: h.live() for a, h in hs.items()}, hs


def live_matrix(live, n):
    nm = names(n)
    A = np.zeros((n, n), bool)
    for a, peers in live.items():
        for b in peers:
            A[nm.index(a), nm.index(b)] = True
    return A


@settings(max_examples=150, deadline=None)
@given(n=st.integers(2, 8), seed=st.integers(0, 10**6),
       scheme=st.sampled_from(["ours", "etc", "full", "nocom"]))
def test_lossless_handshake_equals_vectorised_trigger(n, seed, scheme):
    rng = np.random.default_rng(seed)
    pos = rng.uniform(0, 4, (n, 2))
    alpha = rng.uniform(-1, 1, n)
    K = min(2, n - 1)
    sent = []
    live, hs = run_handshake(pos, alpha, scheme, K, drop=lambda m: sent.append(m) or False)
    A = live_matrix(live, n)
    knn = grouping.knn_mask(pos, K)
    expected = trigger.links(scheme, alpha, knn)
    assert np.array_equal(A, expected)
    assert np.array_equal(A, A.T)
    assert all(h.done for h in hs.values())
    # a message only when (on, heard) changes: to a peer in my group (want, not heard) and then
    # (on, heard); to one that asked me without being in my group only (on, heard). So a pair
    # costs 3 messages where one end groups the other and 4 where both do, on or off alike
    mutual, one_sided = (knn & knn.T).sum() // 2, (knn ^ knn.T).sum() // 2
    assert len(sent) == 4 * mutual + 3 * one_sided, (len(sent), mutual, one_sided)


def test_random_scheme_both_ends_draw_the_same_coin():
    rng = np.random.default_rng(3)
    pos = rng.uniform(0, 4, (6, 2))
    live, _ = run_handshake(pos, np.ones(6), "random", 2, seed=11)
    A = live_matrix(live, 6)
    assert np.array_equal(A, A.T)
    nbr = trigger.symmetrize(grouping.knn_mask(pos, 2))
    nm = names(6)
    for i in range(6):
        for j in range(6):
            if nbr[i, j]:
                assert A[i, j] == random_coin(11, 7, nm[i], nm[j])
    coins = [random_coin(s, 1, "a", "b") for s in range(2000)]
    assert 0.45 < np.mean(coins) < 0.55


def test_a_lost_closing_message_never_makes_a_link_live_where_the_peer_did_not_ask():
    pos = np.array([[0, 0], [1, 0], [5, 5]], float)
    # every message from tb3_2 is lost: nobody can have a live link with it
    live, hs = run_handshake(pos, np.ones(3), "ours", 1, drop=lambda m: m[0] == "tb3_2")
    assert "tb3_2" not in live["tb3_1"]
    assert live["tb3_2"] == []
    assert not hs["tb3_1"].done  # tb3_1 still waits for tb3_2: the node's deadline ends that


def test_requests_for_another_step_or_agent_are_dropped():
    h = Handshake("a", 5, ["b"], "ours", 1.0)
    assert not h.receive("b", "a", 4, True, True)
    assert not h.receive("b", "c", 5, True, True)
    assert not h.receive("a", "a", 5, True, True)
    assert h.dropped == 3 and not h.peers["b"].heard


def test_wants_link_rules():
    assert wants_link("ours", 0.0) and not wants_link("ours", -0.01)
    assert wants_link("ours", None)  # first period: no alpha yet
    assert not wants_link("ours", float("nan"))
    assert wants_link("full", -1.0) and not wants_link("nocom", 1.0)
    with pytest.raises(ValueError):
        wants_link("sometimes", 1.0)


def distributed_consensus(c0, A, gain, rounds, deliver=lambda sender, receiver, r: True):
    n = len(c0)
    nm = names(n)
    live = {nm[i]: [nm[j] for j in range(n) if A[i, j]] for i in range(n)}
    bufs = {nm[i]: RoundBuffer(nm[i], 3, live[nm[i]], rounds) for i in range(n)}
    c = {nm[i]: np.array(c0[i], float) for i in range(n)}
    for r in range(rounds):
        for a in nm:
            for b in live[a]:
                if deliver(a, b, r):
                    bufs[b].receive(a, b, 3, r, c[a])
        c = {a: bufs[a].close_round(c[a], gain)[0] for a in nm}
    return np.array([c[a] for a in nm])


@settings(max_examples=100, deadline=None)
@given(n=st.integers(2, 8), seed=st.integers(0, 10**6), rounds=st.integers(1, 6))
def test_lossless_rounds_equal_matrix_consensus(n, seed, rounds):
    rng = np.random.default_rng(seed)
    A = trigger.symmetrize(rng.random((n, n)) < 0.4)
    np.fill_diagonal(A, False)
    c0 = rng.normal(size=(n, 3))
    got = distributed_consensus(c0, A, 0.2, rounds)
    assert np.allclose(got, consensus.run(c0, A, 0.2, rounds))


def test_a_missing_estimate_sits_the_round_out():
    A = np.array([[0, 1, 0], [1, 0, 1], [0, 1, 0]], bool)
    c0 = np.array([[3.0, 0, 0], [0, 0, 0], [-3.0, 0, 0]])
    # tb3_1 -> tb3_2 lost in round 0: tb3_2 takes only tb3_3's term; tb3_1 still takes tb3_2's
    got = distributed_consensus(c0, A, 0.2, 1,
                                deliver=lambda s, r_, rnd: (s, r_) != ("tb3_1", "tb3_2"))
    assert np.allclose(got[1], 0.2 * (c0[2] - c0[1]))
    assert np.allclose(got[0], c0[0] + 0.2 * (c0[1] - c0[0]))
    assert np.all(np.isfinite(got))


def test_round_buffer_drops_bad_estimates():
    b = RoundBuffer("a", 9, ["b"], rounds=2)
    assert not b.receive("b", "a", 8, 0, [1, 2, 3])          # old step
    assert not b.receive("c", "a", 9, 0, [1, 2, 3])          # not a live neighbour
    assert not b.receive("b", "a", 9, 0, [np.nan, 0, 0])     # non-finite
    assert not b.receive("b", "a", 9, 5, [1, 2, 3])          # round out of range
    assert b.receive("b", "a", 9, 1, [1, 2, 3])              # early round is kept for later
    assert b.receive("b", "a", 9, 0, [1, 2, 3])
    assert not b.receive("b", "a", 9, 0, [1, 2, 3])          # duplicate
    assert b.dropped == {"stale": 2, "not_live": 1, "invalid": 1, "duplicate": 1}
    c, used = b.close_round(np.zeros(3), 0.5)
    assert used == ["b"] and np.allclose(c, [0.5, 1, 1.5])
    assert not b.receive("b", "a", 9, 0, [1, 2, 3])          # round 0 is closed: stale


def test_quiet_peers_are_not_waited_for_but_answered():
    h = Handshake("a", 1, ["b", "c"], "ours", 1.0, quiet={"c"})
    h.outgoing()
    h.receive("b", "a", 1, True, True)
    assert h.done, "a quiet peer does not hold the handshake"
    assert h.live() == ["b"]
    h.receive("c", "a", 1, True, False)     # c comes back
    assert not h.done and ("c", True, True) in h.outgoing()
    h.receive("c", "a", 1, True, True)
    assert h.done and h.live() == ["b", "c"]


def test_closed_reply_ends_the_wait_without_a_live_link():
    h = Handshake("a", 1, ["b"], "ours", 1.0)
    h.outgoing()
    h.receive("b", "a", 1, False, True)     # b closed its step: "off, I heard you"
    assert h.done and h.live() == []
