"""Tests for etcc_agent.core.metrics."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from etcc_agent.core import grouping, metrics, trigger

FAST = settings(max_examples=100, deadline=None)


def undirected(n_min=1, n_max=8):
    def sym(g):
        g = np.triu(g, 1)
        return g | g.T
    return st.integers(n_min, n_max).flatmap(lambda n: hnp.arrays(bool, (n, n)).map(sym))


def test_final_error_components():
    e = np.array([[3.0, 4.0, 0.0], [0.0, 0.0, -0.5]])
    np.testing.assert_allclose(metrics.final_error(e), [5.0, 0.5])
    np.testing.assert_allclose(metrics.final_error(e, "position"), [5.0, 0.0])
    np.testing.assert_allclose(metrics.final_error(e, "yaw"), [0.0, 0.5])
    np.testing.assert_allclose(metrics.final_error(e, [0]), [3.0, 0.0])
    # a yaw error of 2 pi - 0.1 is a 0.1 rad error
    assert metrics.final_error([0, 0, 2 * math.pi - 0.1], "yaw") == pytest.approx(0.1)
    with pytest.raises(ValueError, match="components"):
        metrics.final_error(e, "angle")
    # the rotation task's axis (symmetry 2): 170 deg is 10 deg from the far end, 95 deg is 85
    assert math.degrees(metrics.final_error([0, 0, math.radians(170)], "yaw", symmetry=2)) \
        == pytest.approx(10)
    assert math.degrees(metrics.final_error([0, 0, math.radians(95)], "yaw", symmetry=2)) \
        == pytest.approx(85)
    assert math.degrees(metrics.final_error([0, 0, math.radians(170)], "yaw")) \
        == pytest.approx(170)


def test_comm_cost_paper_transport_full():
    """Eq. (C) for the paper's transport settings (N=2, K=1, T=150, dT/dt=2) gives 600."""
    pos = np.array([[2.2, 2.5], [2.8, 2.4]])
    A = trigger.links("full", None, grouping.knn_mask(pos, 1))
    gammas = np.broadcast_to(A, (150, 2, 2))
    assert metrics.comm_cost(gammas, 0.1, 0.05) == 600
    assert metrics.messages(gammas, 2) == 600
    assert metrics.messages(gammas, 1) == 300                  # ETC: one exchange per period
    assert metrics.comm_cost(np.zeros((150, 2, 2)), 0.1, 0.05) == 0


def test_comm_cost_batched_and_ignores_diagonal():
    rng = np.random.default_rng(0)
    g = rng.random((4, 10, 5, 5)) < 0.3
    c = metrics.comm_cost(g, 0.1, 0.02)
    assert c.shape == (4,)
    for m in range(4):
        gm = g[m].copy()
        for t in range(10):
            np.fill_diagonal(gm[t], False)
        assert c[m] == gm.sum() * 5
    rounds = rng.integers(0, 6, (4, 10))
    msg = metrics.messages(g, rounds)
    assert msg[2] == sum(rounds[2, t] * (g[2, t] & ~np.eye(5, dtype=bool)).sum() for t in range(10))
    with pytest.raises(ValueError, match="integer multiple"):
        metrics.comm_cost(g, 0.1, 0.03)


def test_transport_time():
    tol = np.deg2rad(10)
    err = np.array([1.0, 0.5, 0.1, 0.3, 0.1, 0.05, 0.0])       # leaves tolerance at index 3
    assert metrics.transport_time(err, 0.1) == pytest.approx(0.1 + 4 * 0.1)
    assert metrics.transport_time(err, 0.1, t0=0.0) == pytest.approx(0.4)
    assert math.isnan(metrics.transport_time([0.0, 0.0, 1.0], 0.1))
    assert metrics.transport_time([0.0, 0.0], 0.1) == pytest.approx(0.1)
    assert metrics.transport_time([tol, tol], 0.1, t0=0) == 0.0            # inclusive
    assert metrics.transport_time([0.5, 2 * np.pi - 0.01], 0.1) == pytest.approx(0.2)  # wrapped
    # symmetry 2: 175 deg and -178 deg are within 10 deg of the axis's far end (pi)
    near_pi = np.radians([90.0, 175.0, -178.0])
    assert metrics.transport_time(near_pi, 0.1, symmetry=2) == pytest.approx(0.2)
    assert math.isnan(metrics.transport_time(near_pi, 0.1))
    assert metrics.transport_time([1.0, 0.1], 0.1, tol_deg=1) != metrics.transport_time(
        [1.0, 0.1], 0.1, tol_deg=10)
    batched = metrics.transport_time(np.stack([err, np.ones(7)]), 0.1)
    assert batched.shape == (2,) and batched[0] == pytest.approx(0.5) and np.isnan(batched[1])


def test_success():
    np.testing.assert_array_equal(metrics.success([[0.06, 0.08], [0.1, 0.01]]), [True, False])
    assert metrics.success([0.0, 0.2], radius=0.25)
    with pytest.raises(ValueError, match="position error"):
        metrics.success([0.0, 0.0, 0.0])


@FAST
@given(undirected())
def test_rank_criterion_equals_bfs(A):
    assert metrics.laplacian_rank_connected(A) == metrics.is_connected(A)


def test_connectivity_examples():
    path = np.zeros((4, 4), bool)
    for i in range(3):
        path[i, i + 1] = path[i + 1, i] = True
    assert metrics.is_connected(path) and metrics.laplacian_rank_connected(path)
    two = path.copy()
    two[1, 2] = two[2, 1] = False
    assert not metrics.is_connected(two) and not metrics.laplacian_rank_connected(two)
    assert metrics.is_connected(np.zeros((1, 1)))
    np.testing.assert_array_equal(metrics.is_connected(np.stack([path, two])), [True, False])
    np.testing.assert_array_equal(metrics.laplacian_rank_connected(np.stack([path, two])),
                                  [True, False])


def test_connectivity_ratio():
    n = 3
    full = ~np.eye(n, dtype=bool)
    half = np.zeros((n, n), bool)
    half[0, 1] = half[1, 0] = True                           # agent 2 silent, not connected
    empty = np.zeros((n, n), bool)
    seq = np.stack([full, half, empty, full])
    # beta = 2; b_0 = b_1 = 3, b_2 = 2  ->  (2/3 + 2/3 + 2/2) / 3
    assert metrics.connectivity_ratio(seq) == pytest.approx((2 / 3 + 2 / 3 + 1) / 3)
    assert metrics.connectivity_ratio(np.stack([empty] * 5)) == 0.0       # Nocom -> 0
    assert metrics.connectivity_ratio(np.stack([full] * 5)) == pytest.approx(1.0)
    assert metrics.connectivity_ratio(np.stack([full, empty])) == pytest.approx(1.0)  # b_i = 1
    batched = metrics.connectivity_ratio(np.stack([seq, np.stack([full] * 4)]))
    np.testing.assert_allclose(batched, [(2 / 3 + 2 / 3 + 1) / 3, 1.0])


@FAST
@given(st.integers(2, 6).flatmap(lambda n: hnp.arrays(bool, (5, n, n))))
def test_connectivity_ratio_in_unit_interval(g):
    A = trigger.symmetrize(g)
    r = metrics.connectivity_ratio(A)
    assert 0.0 <= r <= 1.0 + 1e-12


def test_summarize():
    s = metrics.summarize({"E": [1.0, 3.0], "P": [2.0, float("nan")], "ok": [True, False]})
    assert s["E"] == {"mean": 2.0, "std": pytest.approx(math.sqrt(2)), "n": 2, "n_total": 2}
    assert s["P"]["mean"] == 2.0 and s["P"]["n"] == 1 and s["P"]["std"] == 0.0
    assert s["ok"]["mean"] == 0.5
    rows = metrics.summarize([{"E": 1.0, "C": 10}, {"E": 3.0, "C": 20}])
    assert rows["C"]["mean"] == 15 and rows["E"]["mean"] == 2.0
    assert math.isnan(metrics.summarize({"P": [float("nan")]})["P"]["mean"])
    with pytest.raises(ValueError, match="same metrics"):
        metrics.summarize([{"E": 1.0}, {"C": 1.0}])


def test_comm_cost_of_links_is_eq_com_by_hand():
    """Eq. (com): C = sum_k sum_ij gamma_ij(k) * dT/dt. By hand: N = 3, two steps, 2 then 6 active
    directed links, dT/dt = 0.1/0.02 = 5 -> (2 + 6) * 5 = 40."""
    g = np.zeros((2, 3, 3), bool)
    g[0, 0, 1] = g[0, 1, 0] = True
    g[1] = ~np.eye(3, dtype=bool)
    assert metrics.comm_cost(g, 0.1, 0.02) == 40
    assert metrics.comm_cost_of_links(8, 0.1, 0.02) == 40
    np.testing.assert_array_equal(metrics.comm_cost_of_links([300, 0, 17], 0.1, 0.05),
                                  [600, 0, 34])
    with pytest.raises(ValueError, match="integer multiple"):
        metrics.comm_cost_of_links(8, 0.1, 0.03)


def test_settle_time_by_hand():
    """P: sample k at dT + k dT; the trailing run of True starts at k = 3 -> 0.1 + 0.3 = 0.4 s."""
    assert metrics.settle_time([False, True, False, True, True], 0.1) == pytest.approx(0.4)
    assert metrics.settle_time([True, True, True], 0.1) == pytest.approx(0.1)
    assert metrics.settle_time([False, False, True], 0.5, t0=0.0) == pytest.approx(1.0)
    assert math.isnan(metrics.settle_time([True, False], 0.1))
    np.testing.assert_allclose(
        metrics.settle_time([[False, True, True], [True, True, False]], 0.1), [0.2, np.nan])
    with pytest.raises(ValueError, match="T >= 1"):
        metrics.settle_time(np.zeros((2, 0), bool), 0.1)
