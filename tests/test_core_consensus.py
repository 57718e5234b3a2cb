"""Tests for etcc_agent.core.consensus."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from etcc_agent.core import consensus, grouping, trigger
from etcc_agent.core.metrics import is_connected

FAST = settings(max_examples=100, deadline=None)


@st.composite
def connected_graph(draw, n_min=2, n_max=6):
    """A connected undirected graph: a random spanning tree plus random extra edges."""
    n = draw(st.integers(n_min, n_max))
    A = np.zeros((n, n), bool)
    order = draw(st.permutations(range(n)))
    for t in range(1, n):
        parent = order[draw(st.integers(0, t - 1))]
        A[order[t], parent] = A[parent, order[t]] = True
    extra = draw(hnp.arrays(bool, (n, n)))
    A |= np.triu(extra, 1) | np.triu(extra, 1).T
    return A


def estimates(n, d=3):
    return hnp.arrays(float, (n, d), elements=st.floats(-10, 10, allow_nan=False))


def rounds_to_converge(A, gain, tol=1e-9):
    lam = np.sort(np.linalg.eigvalsh(consensus.laplacian(A)))[1:]
    rho = max(np.max(np.abs(1 - gain * lam)), 1e-3)
    return int(np.ceil(np.log(tol) / np.log(rho))) + 1


@FAST
@given(connected_graph(), st.data())
def test_converges_to_average_and_keeps_sum(A, data):
    n = len(A)
    gain = data.draw(st.floats(0.2, 0.9)) * 2 / n         # 0 < gain < 2/N
    c = data.draw(estimates(n))
    mean, total = c.mean(0), c.sum(0)
    scale = max(1.0, np.abs(c).max())
    for _ in range(rounds_to_converge(A, gain)):
        c = consensus.step_matrix(c, A, gain)
        np.testing.assert_allclose(c.sum(0), total, atol=1e-9 * scale * n)
    np.testing.assert_allclose(c, np.broadcast_to(mean, c.shape), atol=1e-6 * scale)


def test_diverges_when_gain_too_large():
    """The 0 < gain < 2/N condition matters: the complete graph with gain > 2/N blows up."""
    n = 4
    A = ~np.eye(n, dtype=bool)
    c = np.random.default_rng(0).normal(size=(n, 3))
    out = consensus.run(c, A, 2.2 / n, 200)
    assert np.abs(out - c.mean(0)).max() > 1e3


def test_disconnected_graph_averages_per_component():
    A = np.zeros((4, 4), bool)
    A[0, 1] = A[1, 0] = A[2, 3] = A[3, 2] = True
    c = np.array([[0.0], [2.0], [10.0], [20.0]])
    out = consensus.run(c, A, 0.25, 200)
    np.testing.assert_allclose(out.ravel(), [1, 1, 15, 15], atol=1e-9)


@FAST
@given(st.integers(1, 7).flatmap(lambda n: st.tuples(hnp.arrays(bool, (n, n)), estimates(n))),
       st.floats(0.01, 0.5))
def test_step_agent_matches_step_matrix(gc, gain):
    g, c = gc
    A = trigger.symmetrize(g)
    np.fill_diagonal(A, False)
    expected = consensus.step_matrix(c, A, gain)
    for i in range(len(c)):
        received = [c[j] for j in np.flatnonzero(A[i])]
        np.testing.assert_allclose(consensus.step_agent(c[i], received, gain), expected[i],
                                   atol=1e-9)


@FAST
@given(st.integers(2, 6).flatmap(lambda n: st.tuples(
    hnp.arrays(bool, (n, n)), hnp.arrays(bool, (n, n)), estimates(n))), st.floats(0.01, 0.3))
def test_missing_zero_per_agent_matches_matrix(gnc, gain):
    g, nbr, c = gnc
    np.fill_diagonal(nbr, False)
    A = trigger.symmetrize(g & nbr)
    expected = consensus.step_matrix(c, A, gain, nbr=nbr, missing="zero")
    for i in range(len(c)):
        received = [c[j] for j in np.flatnonzero(A[i])]
        n_missing = int((nbr[i] & ~A[i]).sum())
        np.testing.assert_allclose(consensus.step_agent(c[i], received, gain, n_missing),
                                   expected[i], atol=1e-9)


def test_missing_zero_literal_reading_drags_towards_zero():
    nbr = ~np.eye(3, dtype=bool)
    A = np.zeros((3, 3), bool)
    c = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]])
    gain = 0.2
    skip = consensus.run(c, A, gain, 3, nbr=nbr, missing="skip")
    zero = consensus.run(c, A, gain, 3, nbr=nbr, missing="zero")
    np.testing.assert_allclose(skip, c)                        # no link: estimate unchanged
    np.testing.assert_allclose(zero, c * (1 - 2 * gain) ** 3)     # two off links per agent
    # partial links: the literal reading loses the sum, the default keeps it
    A[0, 1] = A[1, 0] = True
    z = consensus.step_matrix(c, A, gain, nbr=nbr, missing="zero")
    s = consensus.step_matrix(c, A, gain, nbr=nbr, missing="skip")
    np.testing.assert_allclose(s.sum(0), c.sum(0))
    assert np.all(np.abs(z.sum(0)) < np.abs(c.sum(0)))


def test_batched_equals_loop():
    rng = np.random.default_rng(1)
    pos = rng.uniform(0, 3, (5, 2, 6, 2))
    alpha = rng.uniform(-1, 1, (5, 2, 6))
    nbr = grouping.knn_mask(pos, 2)
    A = trigger.links("ours", alpha, nbr)
    f = rng.normal(size=(5, 2, 6, 2))
    tau = rng.normal(size=(5, 2, 6))
    for missing in ("skip", "zero"):
        out = consensus.estimate(f, tau, A, 0.2, 5, nbr=nbr, missing=missing)
        assert out.shape == (5, 2, 6, 3)
        for b in np.ndindex(5, 2):
            np.testing.assert_allclose(
                out[b], consensus.estimate(f[b], tau[b], A[b], 0.2, 5, nbr=nbr[b], missing=missing))


def test_estimate_resets_to_measurement_not_divided_by_n():
    f = np.array([[1.0, 0.0], [3.0, 2.0]])
    tau = np.array([0.5, -0.5])
    A = np.array([[0, 1], [1, 0]], bool)
    np.testing.assert_allclose(consensus.estimate(f, tau, A, 0.5, 0), [[1, 0, 0.5], [3, 2, -0.5]])
    # k = 0.5 with N = 2 reaches the mean (= resultant / N) in one round
    np.testing.assert_allclose(consensus.estimate(f, tau, A, 0.5, 1), [[2, 1, 0]] * 2)
    with pytest.raises(ValueError, match="tau"):
        consensus.estimate(f, tau[:1], A, 0.5, 1)


def test_laplacian():
    A = np.array([[0, 1, 1], [1, 0, 0], [1, 0, 1]], bool)    # a self-loop is ignored
    np.testing.assert_array_equal(consensus.laplacian(A), [[2, -1, -1], [-1, 1, 0], [-1, 0, 1]])
    assert consensus.laplacian(np.zeros((4, 3, 3))).shape == (4, 3, 3)
    # directed: D holds row sums (how many agents i receives from)
    D = np.array([[0, 1, 1], [0, 0, 0], [0, 1, 0]], bool)
    np.testing.assert_array_equal(consensus.laplacian(D), [[2, -1, -1], [0, 0, 0], [0, -1, 1]])


def test_rounds_for():
    assert consensus.rounds_for("ours", 0.1, 0.05) == 2
    assert consensus.rounds_for("full", 0.1, 0.02) == 5        # 0.1/0.02 = 5.000000000000001
    assert consensus.rounds_for("random", 0.1, 0.02) == 5
    assert consensus.rounds_for("etc", 0.1, 0.02) == 1
    assert consensus.rounds_for("nocom", 0.1, 0.02) == 0
    with pytest.raises(ValueError, match="integer multiple"):
        consensus.rounds_for("ours", 0.1, 0.03)
    with pytest.raises(ValueError, match="integer multiple"):
        consensus.rounds_for("ours", 0.01, 0.02)
    with pytest.raises(ValueError, match="positive"):
        consensus.rounds_for("ours", 0.1, 0.0)
    with pytest.raises(ValueError, match="unknown communication scheme"):
        consensus.rounds_for("Ours", 0.1, 0.05)


def test_argument_errors():
    c = np.zeros((3, 3))
    A = np.zeros((3, 3), bool)
    with pytest.raises(ValueError, match="missing"):
        consensus.step_matrix(c, A, 0.1, missing="literal")
    with pytest.raises(ValueError, match="needs nbr"):
        consensus.step_matrix(c, A, 0.1, missing="zero")
    with pytest.raises(ValueError, match="positive"):
        consensus.step_matrix(c, A, -0.1)
    with pytest.raises(ValueError, match="rounds"):
        consensus.run(c, A, 0.1, -1)
    with pytest.raises(ValueError, match="n_missing"):
        consensus.step_agent(c[0], [], 0.1, n_missing=-1)
    np.testing.assert_array_equal(consensus.step_agent(np.ones(3), [], 0.1), np.ones(3))


def test_float32_is_kept():
    c = np.ones((2, 3), np.float32)
    A = np.array([[0, 1], [1, 0]], bool)
    assert consensus.step_matrix(c, A, 0.2).dtype == np.float32


def test_connected_graph_strategy_is_connected():
    """Guard for the property test above: its graphs must really be connected."""
    @settings(max_examples=50, deadline=None)
    @given(connected_graph())
    def check(A):
        assert is_connected(A)
        np.testing.assert_array_equal(A, A.T)
    check()
