"""Tests for etcc_agent.core.geometry, .grouping and .trigger."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from etcc_agent.core import geometry, grouping, trigger

FAST = settings(max_examples=100, deadline=None)


def positions(n_min=1, n_max=8, batch=()):
    return st.integers(n_min, n_max).flatmap(lambda n: hnp.arrays(
        float, batch + (n, 2), elements=st.floats(-5, 5, allow_nan=False, width=32)))


def gammas(n_min=1, n_max=8):
    return st.integers(n_min, n_max).flatmap(lambda n: hnp.arrays(bool, (n, n)))


# ---------------------------------------------------------------- geometry
def test_wrap_angle_boundaries():
    assert geometry.wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert geometry.wrap_angle(math.pi) == pytest.approx(math.pi)
    assert geometry.wrap_angle(3 * math.pi) == pytest.approx(math.pi)
    assert geometry.wrap_angle(2 * math.pi) == pytest.approx(0.0)
    assert geometry.wrap_angle(-0.5) == pytest.approx(-0.5)
    assert isinstance(geometry.wrap_angle(1.0), float)
    np.testing.assert_allclose(geometry.wrap_angle(np.array([-np.pi, 7.0])), [np.pi, 7 - 2 * np.pi])


@FAST
@given(st.floats(-100, 100, allow_nan=False))
def test_wrap_angle_range_and_equivalence(a):
    w = geometry.wrap_angle(a)
    assert -math.pi < w <= math.pi
    assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-9)
    assert math.sin(w) == pytest.approx(math.sin(a), abs=1e-9)


def test_rotation_helpers():
    R = geometry.rot2(np.array([0.0, np.pi / 2]))
    assert R.shape == (2, 2, 2)
    np.testing.assert_allclose(R[1] @ [1.0, 0.0], [0.0, 1.0], atol=1e-12)
    v = np.array([[1.0, 2.0], [-3.0, 0.5]])
    yaw = np.array([0.3, -2.0])
    np.testing.assert_allclose(geometry.rotate(v, yaw),
                               np.einsum("bij,bj->bi", geometry.rot2(yaw), v))
    np.testing.assert_allclose(geometry.to_world(geometry.to_body(v, yaw), yaw), v)
    np.testing.assert_allclose(geometry.to_body([1.0, 0.0], np.pi / 2), [0.0, -1.0], atol=1e-12)


# ---------------------------------------------------------------- grouping
def brute_knn(pos, K):
    n = len(pos)
    k = min(K, n - 1)
    mask = np.zeros((n, n), bool)
    for i in range(n):
        d = [(float(np.sum((pos[i] - pos[j]) ** 2)), j) for j in range(n) if j != i]
        for _, j in sorted(d)[:k]:          # by distance, then by index
            mask[i, j] = True
    return mask


@FAST
@given(positions(), st.integers(0, 9))
def test_knn_mask_matches_brute_force(pos, K):
    np.testing.assert_array_equal(grouping.knn_mask(pos, K), brute_knn(pos, K))


@FAST
@given(positions(), st.integers(0, 9))
def test_knn_mask_properties(pos, K):
    m = grouping.knn_mask(pos, K)
    n = len(pos)
    assert m.dtype == bool and m.shape == (n, n)
    assert not m.diagonal().any()
    assert (m.sum(1) == min(K, n - 1)).all()


@FAST
@given(st.integers(1, 4).flatmap(lambda b: positions(batch=(b, 2))), st.integers(0, 4))
def test_knn_batched_equals_loop(pos, K):
    m = grouping.knn_mask(pos, K)
    idx = grouping.knn_indices(pos, K)
    for b in np.ndindex(pos.shape[:-2]):
        np.testing.assert_array_equal(m[b], grouping.knn_mask(pos[b], K))
        np.testing.assert_array_equal(idx[b], grouping.knn_indices(pos[b], K))


def test_knn_ties_by_index_and_order():
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, 3.0]])
    np.testing.assert_array_equal(grouping.knn_indices(pos, 2)[0], [1, 2])
    np.testing.assert_array_equal(grouping.knn_indices(pos, 3)[0], [1, 2, 3])
    np.testing.assert_array_equal(grouping.knn_indices(pos, 1)[4], [3])
    assert grouping.knn_mask(pos[:1], 3).shape == (1, 1)


def test_knn_rejects_bad_input():
    with pytest.raises(ValueError, match="N, 2"):
        grouping.knn_mask(np.zeros((3, 3)), 1)
    with pytest.raises(ValueError, match="non-negative"):
        grouping.knn_mask(np.zeros((3, 2)), -1)
    with pytest.raises(ValueError, match="integer"):
        grouping.knn_mask(np.zeros((3, 2)), 1.5)


# ---------------------------------------------------------------- trigger
def test_decide_law():
    nbr = np.array([[0, 1, 1], [1, 0, 0], [0, 1, 0]], bool)
    g = trigger.decide(np.array([0.0, -0.1, 0.7]), nbr)
    np.testing.assert_array_equal(g, [[0, 1, 1], [0, 0, 0], [0, 1, 0]])
    assert not trigger.decide(np.array([np.nan, 1, 1]), nbr)[0].any()
    with pytest.raises(ValueError, match="disagree"):
        trigger.decide(np.zeros(2), nbr)


@FAST
@given(gammas())
def test_symmetrize_symmetric_and_contains(g):
    s = trigger.symmetrize(g)
    np.testing.assert_array_equal(s, s.T)
    assert (s | ~g).all()                       # g implies s
    assert (s == (g | g.T)).all()
    assert s.sum() <= 2 * g.sum()


@FAST
@given(positions(n_min=1, batch=(3,)), st.integers(0, 4),
       st.sampled_from(trigger.SCHEMES), st.integers(0, 2**31 - 1))
def test_links_symmetric_and_within_neighbours(pos, K, scheme, seed):
    rng = np.random.default_rng(seed)
    nbr = grouping.knn_mask(pos, K)
    alpha = rng.uniform(-1, 1, pos.shape[:-1])
    A = trigger.links(scheme, alpha, nbr, rng)
    sym = trigger.symmetrize(nbr)
    assert A.shape == nbr.shape and A.dtype == bool
    np.testing.assert_array_equal(A, np.swapaxes(A, -1, -2))
    assert not (A & ~sym).any()                 # never a link outside the symmetrised K-nearest
    assert not np.diagonal(A, axis1=-2, axis2=-1).any()
    if scheme == "full":
        np.testing.assert_array_equal(A, sym)
    if scheme == "nocom":
        assert not A.any()
    if scheme in ("ours", "etc"):
        np.testing.assert_array_equal(A, trigger.symmetrize(trigger.decide(alpha, nbr)))


def test_links_ours_batched_equals_loop():
    rng = np.random.default_rng(3)
    pos = rng.uniform(0, 3, (6, 5, 2))
    alpha = rng.uniform(-1, 1, (6, 5))
    nbr = grouping.knn_mask(pos, 2)
    A = trigger.links("ours", alpha, nbr)
    for b in range(6):
        np.testing.assert_array_equal(A[b], trigger.links("ours", alpha[b], nbr[b]))


def test_links_random_skips_half_of_undirected_links():
    rng = np.random.default_rng(0)
    n, B = 6, 4000
    nbr = np.ones((B, n, n), bool)
    A = trigger.links("random", None, nbr, rng)
    frac = A[:, np.triu_indices(n, 1)[0], np.triu_indices(n, 1)[1]].mean()
    assert abs(frac - 0.5) < 0.01
    # independent across pairs: the two directions of a pair always agree, but pairs do not
    iu = np.triu_indices(n, 1)
    pairs = A[:, iu[0], iu[1]]
    assert abs(np.corrcoef(pairs[:, 0], pairs[:, 1])[0, 1]) < 0.05
    # reproducible with the same seed
    np.testing.assert_array_equal(trigger.links("random", None, nbr[:5], np.random.default_rng(7)),
                                  trigger.links("random", None, nbr[:5], np.random.default_rng(7)))


def test_links_errors():
    nbr = np.ones((3, 3), bool)
    with pytest.raises(ValueError, match="unknown communication scheme 'fulll'"):
        trigger.links("fulll", None, nbr)
    with pytest.raises(ValueError, match="needs alpha"):
        trigger.links("ours", None, nbr)
    with pytest.raises(ValueError, match="Generator"):
        trigger.links("random", None, nbr, rng=None)
    assert trigger.SCHEMES == ("ours", "full", "nocom", "etc", "random")


def test_symmetrize_hand_built():
    """Eq. (update) ``gamma_ij <- 1 if gamma_ji = 1`` on matrices written out by hand."""
    g = np.array([[0, 1, 0, 0],        # 0 asked 1
                  [0, 0, 0, 0],        # 1 asked nobody
                  [1, 0, 0, 1],        # 2 asked 0 and 3
                  [0, 0, 0, 0]], bool)
    want = np.array([[0, 1, 1, 0],     # 0: its own ask (1) and 2's ask of it
                     [1, 0, 0, 0],     # 1: answers 0
                     [1, 0, 0, 1],
                     [0, 0, 1, 0]], bool)
    before = g.copy()
    np.testing.assert_array_equal(trigger.symmetrize(g), want)
    np.testing.assert_array_equal(g, before)                       # input left alone
    # batched: an already symmetric world stays as it is, an empty one empty, one-sided -> both
    one_sided = np.zeros((4, 4), bool)
    one_sided[3, 1] = True
    both = np.zeros((4, 4), bool)
    both[3, 1] = both[1, 3] = True
    out = trigger.symmetrize(np.stack([want, np.zeros((4, 4), bool), one_sided]))
    np.testing.assert_array_equal(out, np.stack([want, np.zeros((4, 4), bool), both]))
