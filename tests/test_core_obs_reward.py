"""Tests for etcc_agent.core.observation and .reward."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from etcc_agent.core import observation as ob, reward

FAST = settings(max_examples=100, deadline=None)
ROOT = Path(__file__).resolve().parents[1]


def world(rng, lead=(), n=3):
    return dict(payload_pos=rng.normal(size=lead + (2,)), payload_yaw=rng.normal(size=lead),
                payload_vel=rng.normal(size=lead + (2,)), payload_omega=rng.normal(size=lead),
                goal_pos=rng.normal(size=lead + (2,)), goal_yaw=rng.normal(size=lead),
                agent_pos=rng.normal(size=lead + (n, 2)), agent_yaw=rng.normal(size=lead + (n,)),
                c=rng.normal(size=lead + (n, 3)))


def test_layout():
    assert ob.OBS_LAYOUT == ("e_x", "e_y", "e_yaw", "v_x", "v_y", "w",
                             "x_i", "y_i", "yaw_i", "c_Fx", "c_Fy", "c_T")
    assert ob.OBS_DIM == 12


def test_error_wraps_yaw():
    e = ob.error([1.0, 2.0], math.pi - 0.1, [0.5, 3.0], -math.pi + 0.1)
    np.testing.assert_allclose(e, [0.5, -1.0, -0.2], atol=1e-12)
    assert ob.error(np.zeros((4, 2)), np.zeros(4), [1.0, 1.0], 0.0).shape == (4, 3)


# hand-computed: the goal axis 0 = pi, the error to the nearer end, in (-90, 90] deg
@pytest.mark.parametrize("yaw_deg, goal_deg, want_deg", [
    (170, 0, -10), (95, 0, -85), (85, 0, 85), (90, 0, 90), (-90, 0, 90), (-170, 0, 10),
    (180, 0, 0), (270, 0, 90), (5, 0, 5), (-95, 0, 85), (100, 180, -80), (10, 180, 10),
    (190, 0, 10), (-5, 180, -5)])
def test_symmetric_yaw_error_hand_values(yaw_deg, goal_deg, want_deg):
    got = ob.yaw_error(math.radians(yaw_deg), math.radians(goal_deg), 2)
    assert math.degrees(got) == pytest.approx(want_deg, abs=1e-9)
    e = ob.error([2.0, 2.0], math.radians(yaw_deg), [2.0, 2.0], math.radians(goal_deg), 2)
    assert math.degrees(e[2]) == pytest.approx(want_deg, abs=1e-9) and e[0] == e[1] == 0.0


@pytest.mark.parametrize("yaw_deg, want_deg", [(170, 170), (95, 95), (-170, -170), (180, 180),
                                                (-180, 180), (190, -170), (270, -90)])
def test_directional_yaw_error_hand_values(yaw_deg, want_deg):
    assert math.degrees(ob.yaw_error(math.radians(yaw_deg), 0.0, 1)) == pytest.approx(want_deg)
    assert math.degrees(ob.yaw_error(math.radians(yaw_deg), 0.0)) == pytest.approx(want_deg)


def test_symmetric_error_ignores_which_end_and_builds_into_obs():
    rng = np.random.default_rng(7)
    yaw = rng.uniform(-4 * math.pi, 4 * math.pi, 1000)
    a = ob.yaw_error(yaw, 0.0, 2)
    np.testing.assert_allclose(a, ob.yaw_error(yaw, math.pi, 2), atol=1e-9)
    np.testing.assert_allclose(a, ob.yaw_error(yaw + math.pi, 0.0, 2), atol=1e-9)
    assert (a > -math.pi / 2).all() and (a <= math.pi / 2 + 1e-12).all()
    # the nearer end: |a| is the smaller of the directional errors to 0 and to pi
    d0, d1 = np.abs(ob.yaw_error(yaw, 0.0, 1)), np.abs(ob.yaw_error(yaw, math.pi, 1))
    np.testing.assert_allclose(np.abs(a), np.minimum(d0, d1), atol=1e-9)
    w = world(np.random.default_rng(0))
    o = ob.build(**w, symmetry=2)
    assert o[0, ob.OBS_INDEX["e_yaw"]] == pytest.approx(
        ob.yaw_error(w["payload_yaw"], w["goal_yaw"], 2), abs=1e-6)
    with pytest.raises(ValueError, match="symmetry"):
        ob.yaw_error(0.0, 0.0, 0)


def test_build_columns():
    w = world(np.random.default_rng(0))
    o = ob.build(**w)
    assert o.shape == (3, 12) and o.dtype == np.float32
    ix = ob.OBS_INDEX
    e = ob.error(w["payload_pos"], w["payload_yaw"], w["goal_pos"], w["goal_yaw"])
    for i in range(3):
        np.testing.assert_allclose(o[i, ix["e_x"]:ix["e_yaw"] + 1], e, rtol=1e-6)
        np.testing.assert_allclose(o[i, ix["v_x"]:ix["v_y"] + 1], w["payload_vel"], rtol=1e-6)
        assert o[i, ix["w"]] == pytest.approx(w["payload_omega"], rel=1e-6)
        np.testing.assert_allclose(o[i, ix["x_i"]:ix["y_i"] + 1], w["agent_pos"][i], rtol=1e-6)
        assert o[i, ix["yaw_i"]] == pytest.approx(w["agent_yaw"][i], rel=1e-6)
        np.testing.assert_allclose(o[i, ix["c_Fx"]:], w["c"][i], rtol=1e-6)


def test_build_batched_equals_loop():
    w = world(np.random.default_rng(1), lead=(4, 2), n=5)
    o = ob.build(**w)
    assert o.shape == (4, 2, 5, 12)
    for b in np.ndindex(4, 2):
        np.testing.assert_array_equal(o[b], ob.build(**{k: v[b] for k, v in w.items()}))


@pytest.mark.parametrize("symmetry", [1, 2])
def test_build_one_equals_build_value_for_value(symmetry):
    """The agent node's single-row builder gives build()'s row bit for bit, wraps included."""
    rng = np.random.default_rng(symmetry)
    for _ in range(2000):
        pp, gp, vel, ap, c = (rng.normal(0, s, k) for s, k in
                              ((3, 2), (3, 2), (0.3, 2), (3, 2), (5, 3)))
        pyaw, gyaw, yaw = rng.uniform(-7, 7, 3)
        om = rng.normal(0, 1)
        want = ob.build(pp, pyaw, vel, om, gp, gyaw, ap[None], np.array([yaw]), c[None],
                        symmetry)[0]
        got = ob.build_one(pp, pyaw, vel, om, gp, gyaw, ap, yaw, c, symmetry)
        assert got.dtype == want.dtype == np.float32 and got.shape == (ob.OBS_DIM,)
        assert np.array_equal(got, want), (got, want)
    half = math.pi / symmetry          # the closed end of the wrap
    assert ob.build_one([0, 0], half, [0, 0], 0, [0, 0], 0, [0, 0], 0, [0, 0, 0], symmetry)[2] \
        == np.float32(half)


def test_build_shape_errors():
    w = world(np.random.default_rng(2))
    with pytest.raises(ValueError, match="c must have last dimension 3"):
        ob.build(**{**w, "c": np.zeros((3, 2))})
    with pytest.raises(ValueError, match="agent_pos"):
        ob.build(**{**w, "agent_pos": np.zeros((3, 3))})
    wb = world(np.random.default_rng(2), lead=(4,))
    with pytest.raises(ValueError, match="broadcast"):
        ob.build(**{**wb, "agent_pos": np.zeros((5, 3, 2))})


def test_finite_checks():
    o = ob.build(**world(np.random.default_rng(3)))
    assert ob.is_finite_obs(o).all() and ob.nonfinite_fields(o) == []
    o[1, ob.OBS_INDEX["c_T"]] = np.nan
    o[2, ob.OBS_INDEX["v_x"]] = np.inf
    np.testing.assert_array_equal(ob.is_finite_obs(o), [True, False, False])
    assert ob.nonfinite_fields(o) == ["v_x", "c_T"]


def test_reward_terms():
    e = np.array([3.0, 4.0, 0.0])
    gamma = np.array([[0, 1, 1], [1, 0, 0], [1, 0, 0]], bool)
    agent_pos = np.array([[0.0, 0.0], [2.0, 0.0], [0.0, 0.5]])
    # whole row (nbr=None, the old charge): agent 0 pays 2 links, 1 and 2 one each
    r = reward.compute(e, gamma, agent_pos, [0.0, 0.0], 0.02, 0.1, 1.2, None)
    np.testing.assert_allclose(r, [-5 - 0.04, -5 - 0.02 - 0.1, -5 - 0.02])
    assert reward.error_term(e) == pytest.approx(-5.0)
    nbr = np.array([[0, 1, 0], [1, 0, 0], [1, 0, 0]], bool)
    np.testing.assert_allclose(reward.comm_term(gamma, 0.02, nbr), [-0.02, -0.02, -0.02])
    # the penalty is strict: exactly delta away is not penalised
    assert reward.distance_penalty([[1.2, 0.0]], [0.0, 0.0], 0.1, 1.2)[0] == 0.0
    with pytest.raises(ValueError, match="lambda1"):
        reward.compute(e, gamma, agent_pos, [0, 0], -1.0, 0.1, 1.2, nbr)


def test_reward_link_charge_is_eq_reward_by_hand():
    """Three agents on a line at x = 0, 1, 3 with K = 1: N_0 = {1}, N_1 = {0}, N_2 = {1}.

    alpha = (-, -, +): Eq. (comdec) gives gamma_21 = 1, Eq. (update) adds gamma_12 = 1. Eq.
    (reward) sums gamma_ij over j in N_i: agent 0: gamma_01 = 0 -> 0; agent 1: N_1 = {0},
    gamma_10 = 0 -> 0 (gamma_12 is on, but 2 is not in N_1); agent 2: gamma_21 = 1 -> 1 link.
    alpha = (+, -, -): gamma_01 = 1, symmetrised gamma_10 = 1: agent 0 pays 1, agent 1 pays 1
    (0 is in N_1 and the link is on, though 1 did not ask), agent 2 pays 0.
    """
    from etcc_agent.core import grouping, trigger
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]])
    nbr = grouping.knn_mask(pos, 1)
    np.testing.assert_array_equal(nbr, [[0, 1, 0], [1, 0, 0], [0, 1, 0]])
    e = np.array([0.0, 0.0, 0.5])                      # ||e|| = 0.5
    lam1 = 0.02
    g = trigger.links("ours", np.array([-1.0, -1.0, 1.0]), nbr)
    np.testing.assert_array_equal(g, [[0, 0, 0], [0, 0, 1], [0, 1, 0]])
    r = reward.compute(e, g, pos, [0.0, 0.0], lam1, 0.1, 10.0, nbr)
    np.testing.assert_allclose(r, [-0.5, -0.5, -0.52])
    # the whole-row charge (before issue 11) would also bill agent 1 for gamma_12
    np.testing.assert_allclose(reward.compute(e, g, pos, [0.0, 0.0], lam1, 0.1, 10.0, None),
                               [-0.5, -0.52, -0.52])
    g = trigger.links("ours", np.array([1.0, -1.0, -1.0]), nbr)
    r = reward.compute(e, g, pos, [0.0, 0.0], lam1, 0.1, 10.0, nbr)
    np.testing.assert_allclose(r, [-0.52, -0.52, -0.5])
    # full: every agent pays its K = 1 neighbour, 1 link each (agent 1 not also for 2)
    g = trigger.links("full", None, nbr)
    np.testing.assert_allclose(reward.compute(e, g, pos, [0.0, 0.0], lam1, 0.1, 10.0, nbr),
                               [-0.52, -0.52, -0.52])


@FAST
@given(st.integers(1, 3), st.integers(1, 6), st.integers(0, 2**31 - 1))
def test_reward_batched_equals_loop(B, n, seed):
    rng = np.random.default_rng(seed)
    e = rng.normal(size=(B, 3))
    gamma = rng.random((B, n, n)) < 0.5
    ap = rng.normal(size=(B, n, 2))
    pp = rng.normal(size=(B, 2))
    nbr = rng.random((B, n, n)) < 0.5
    r = reward.compute(e, gamma, ap, pp, 0.02, 0.1, 1.2, nbr)
    assert r.shape == (B, n)
    for b in range(B):
        np.testing.assert_allclose(r[b], reward.compute(e[b], gamma[b], ap[b], pp[b], 0.02, 0.1,
                                                        1.2, nbr[b]))
        assert (r[b] <= reward.error_term(e[b]) + 1e-12).all()


@FAST
@given(hnp.arrays(float, (3,), elements=st.floats(-1e3, 1e3)))
def test_error_term_is_negative_norm(e):
    assert reward.error_term(e) == pytest.approx(-math.sqrt(float(e @ e)))


def test_core_imports_without_rclpy_or_torch():
    code = ("import sys; sys.modules['rclpy'] = None; sys.modules['torch'] = None\n"
            "import etcc_agent.core.geometry, etcc_agent.core.grouping, etcc_agent.core.trigger\n"
            "import etcc_agent.core.consensus, etcc_agent.core.observation\n"
            "import etcc_agent.core.reward, etcc_agent.core.metrics\n")
    env_path = str(ROOT / "src" / "etcc_agent")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={"PYTHONPATH": env_path, "PATH": "/usr/bin:/bin"})
    assert res.returncode == 0, res.stderr


# ---- the egocentric policy input (observation.policy_input, layout "ego") ---------------------
def _rotate_world(w, phi, centre):
    """The same scene rotated by phi about centre: positions, velocities, yaws, forces."""
    c, s = math.cos(phi), math.sin(phi)
    R = np.array([[c, -s], [s, c]])
    out = dict(w)
    for k in ("payload_pos", "goal_pos", "agent_pos"):
        out[k] = (np.asarray(w[k]) - centre) @ R.T + centre
    out["payload_vel"] = np.asarray(w["payload_vel"]) @ R.T
    for k in ("payload_yaw", "goal_yaw", "agent_yaw"):
        out[k] = ob.wrap_angle(np.asarray(w[k]) + phi)
    cc = np.array(w["c"], dtype=float)
    cc[..., :2] = cc[..., :2] @ R.T
    out["c"] = cc
    return out


def test_ego_columns_are_the_scene_seen_from_the_agent():
    rng = np.random.default_rng(3)
    w = world(rng, lead=(4,), n=3)
    o = ob.build(**w)
    x = ob.policy_input(o, w["goal_pos"], w["goal_yaw"], "ego")
    assert x.shape == o.shape and x.dtype == np.float32
    assert ob.EGO_LAYOUT == ("e_fwd", "e_left", "e_yaw", "v_fwd", "v_left", "w",
                             "p_fwd", "p_left", "yaw_rel", "c_Ffwd", "c_Fleft", "c_T")
    yaw = w["agent_yaw"]
    fwd = np.stack([np.cos(yaw), np.sin(yaw)], -1)
    left = np.stack([-np.sin(yaw), np.cos(yaw)], -1)
    rel = w["payload_pos"][:, None, :] - w["agent_pos"]
    np.testing.assert_allclose(x[..., 6], (rel * fwd).sum(-1), atol=1e-5)   # payload ahead
    np.testing.assert_allclose(x[..., 7], (rel * left).sum(-1), atol=1e-5)  # ... and to the left
    np.testing.assert_allclose(x[..., 8], ob.wrap_angle(w["payload_yaw"][:, None] - yaw), atol=1e-5)
    e = (w["payload_pos"] - w["goal_pos"])[:, None, :]
    np.testing.assert_allclose(x[..., 0], (e * fwd).sum(-1), atol=1e-5)
    np.testing.assert_allclose(x[..., 9], (w["c"][..., :2] * fwd).sum(-1), atol=1e-5)
    np.testing.assert_array_equal(x[..., [2, 5, 11]], o[..., [2, 5, 11]])   # scalars unchanged
    # the world layout is the observation itself; one agent's row works alone
    np.testing.assert_array_equal(ob.policy_input(o, layout="world"), o)
    np.testing.assert_allclose(ob.policy_input(o[1, 2], w["goal_pos"][1], w["goal_yaw"][1], "ego"),
                               x[1, 2], atol=1e-6)


@FAST
@given(st.integers(0, 2**31 - 1), st.floats(-math.pi, math.pi))
def test_ego_input_is_invariant_to_rotating_the_scene(seed, phi):
    """A rotated (and shifted) scene gives the same ego input, the world input does not: the
    property that lets one push rule serve every heading."""
    rng = np.random.default_rng(seed)
    w = world(rng, lead=(3,), n=4)
    w2 = _rotate_world(w, phi, rng.normal(size=2))
    x1 = ob.policy_input(ob.build(**w), w["goal_pos"], w["goal_yaw"], "ego")
    x2 = ob.policy_input(ob.build(**w2), w2["goal_pos"], w2["goal_yaw"], "ego")
    d = x1 - x2
    d[..., [2, 8]] = ob.wrap_angle(d[..., [2, 8]])
    np.testing.assert_allclose(d, 0.0, atol=2e-4)


def test_ego_input_needs_the_goal_and_a_known_layout():
    o = np.zeros((2, 12), np.float32)
    with pytest.raises(ValueError, match="needs the goal"):
        ob.policy_input(o, layout="ego")
    with pytest.raises(ValueError, match="unknown observation layout"):
        ob.policy_input(o, np.zeros(2), 0.0, "polar")
    with pytest.raises(ValueError, match="last dimension 12"):
        ob.policy_input(np.zeros((2, 11)), np.zeros(2), 0.0, "ego")
    assert ob.layout_name(list(ob.EGO_LAYOUT)) == "ego" and ob.layout_name(ob.OBS_LAYOUT) == "world"
    assert ob.layout_name(ob.OBS_LAYOUT[::-1]) is None
