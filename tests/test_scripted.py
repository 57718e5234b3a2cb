"""Scripted controller: limits, vectorisation, obs-based entry point, and that it solves episodes.

The success rates over 50 evaluation seeds per N are measured by ``python -m
etcc_sim.scripted_eval`` (benchmarks/scripted_rotation.md); here a few development seeds (>= 1000,
as during development) keep the test fast while still failing if the controller breaks.
"""
import math

import numpy as np
import pytest

from etcc_agent.core import observation
from etcc_agent.core.scripted import ScriptedController
from etcc_agent.core.task import load_task
from etcc_sim.env import BatchEnv
from etcc_sim.physics import World


@pytest.fixture(scope="module")
def rotation():
    return load_task("rotation")


def test_actions_within_limits_and_shapes(rotation):
    ctl = ScriptedController(rotation)
    rng = np.random.default_rng(0)
    B, N = 4, 6
    a = ctl.act(np.full((B, 2), 2.0), rng.uniform(-np.pi, np.pi, B), np.full((B, 2), 2.0),
                rng.choice([0.0, np.pi], B), rng.uniform(0, 4, (B, N, 2)),
                rng.uniform(-np.pi, np.pi, (B, N)))
    assert a.shape == (B, N, 3)
    assert np.all(np.abs(a[..., 0]) <= rotation.agent.v_max + 1e-12)
    assert np.all(np.abs(a[..., 1]) <= rotation.agent.w_max + 1e-12)
    assert np.all(a[..., 2] == 1.0)
    # one agent at a time gives the same answer (decentralised, stateless)
    single = ctl.act(np.full(2, 2.0), 0.3, np.full(2, 2.0), 0.0, np.array([1.2, 2.7]), 0.5)
    batch = ctl.act(np.full(2, 2.0), 0.3, np.full(2, 2.0), 0.0, np.array([[1.2, 2.7], [3, 1]]),
                    np.array([0.5, 0.0]))
    assert np.allclose(single, batch[0])


def test_stops_at_the_goal(rotation):
    ctl = ScriptedController(rotation)
    a = ctl.act(np.array([2.0, 2.0]), math.radians(1.0), np.array([2.0, 2.0]), 0.0,
                np.array([[2.5, 2.3], [1.5, 1.8]]), np.array([0.0, 1.0]))
    assert np.all(a[:, 0] == 0.0)


def test_act_obs_matches_act(rotation):
    env = BatchEnv(rotation, n_envs=2, n_agents=4, seed=0)
    obs = env.reset(seeds=[1001, 1002])
    st = env.state
    ctl = ScriptedController(rotation)
    a1 = ctl.act_obs(obs, st["goal_pos"], st["goal_yaw"])
    a2 = ctl.act(st["payload_pos"], st["payload_yaw"], st["goal_pos"], st["goal_yaw"],
                 st["agent_pos"], st["agent_yaw"])
    assert np.allclose(a1, a2, atol=1e-4)
    # controller.py's call: one agent's obs [12] with goal (pos [2], yaw)
    one = ctl.act_obs(np.asarray(obs[0, 2])[None], st["goal_pos"][0], st["goal_yaw"][0])[0]
    assert np.allclose(one, a2[0, 2], atol=1e-4)
    assert observation.OBS_LAYOUT[6:9] == ("x_i", "y_i", "yaw_i")


@pytest.mark.parametrize("n,seed", [(3, 1001), (5, 1002), (8, 1003)])
def test_solves_rotation_episodes(rotation, n, seed):
    w = World(rotation, n_agents=n, seed=0)
    ctl = ScriptedController(rotation)
    s = w.reset(seed)
    e0 = abs(s.error()[2])
    for _ in range(rotation.control.steps):
        a = ctl.act(s.payload_pos, s.payload_yaw, s.goal_pos, s.goal_yaw, s.agent_pos,
                    s.agent_yaw)
        s = w.step(a[:, :2])
    assert e0 > math.radians(60)
    assert rotation.success.check(s.error()), math.degrees(s.error()[2])


def test_transport_makes_progress():
    task = load_task("transport")
    w = World(task, seed=0)
    ctl = ScriptedController(task)
    gains = []
    for seed in range(1000, 1006):
        s = w.reset(seed)
        d0 = np.linalg.norm(s.error()[:2])
        for _ in range(task.control.steps):
            a = ctl.act(s.payload_pos, s.payload_yaw, s.goal_pos, s.goal_yaw, s.agent_pos,
                        s.agent_yaw)
            s = w.step(a[:, :2])
        gains.append(d0 - np.linalg.norm(s.error()[:2]))
    assert np.mean(gains) > 0.1 and max(gains) > 0.2, gains


# ----------------------------------------------------------------------------------------------
# the axis goal (goal.yaw_symmetry: 2): nobody is told a direction
# ----------------------------------------------------------------------------------------------
def _obs_at(task, yaw, agents, omega=0.0, cT=0.0):
    """World-layout observations of agents ``[(x, y, heading)]`` with the bar at ``yaw``."""
    ap = np.array([a[:2] for a in agents], float)
    c = np.zeros((len(agents), 3))
    c[:, 2] = cT
    return observation.build([2.0, 2.0], yaw, [0.0, 0.0], omega, [2.0, 2.0], 0.0, ap,
                             np.array([a[2] for a in agents], float), c, task.yaw_symmetry)


def test_agree_teacher_turn_rules_by_hand(rotation):
    """Bar vertical (yaw 90 deg, its +x axis pointing up). Agent A at (1.35, 1.0): rho = -1.0
    (tail half), mu = +0.65 (left of the bar = +normal side), so its own side says
    s = -sign(rho) sign(mu) = +1 (CCW: pushing the lower half to the right turns it CCW).
    Agent B at (1.35, 3.0): rho = +1.0, mu = +0.65 -> s = -1 (CW)."""
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    t = AgreeingRotationTeacher(rotation)
    agents = [(1.35, 1.0, 0.0), (1.35, 3.0, 0.0)]
    yaw = math.radians(90)
    np.testing.assert_array_equal(t.turn(_obs_at(rotation, yaw, agents), [2, 2], 0.0), [1, -1])
    # rule 2: a consensus torque above c_pushing wins over the own side (both follow it)
    np.testing.assert_array_equal(t.turn(_obs_at(rotation, yaw, agents, cT=-0.5), [2, 2], 0.0),
                                  [-1, -1])
    np.testing.assert_array_equal(t.turn(_obs_at(rotation, yaw, agents, cT=0.1), [2, 2], 0.0),
                                  [1, -1])                        # below the threshold
    # rule 1: a turning bar wins over c_T
    np.testing.assert_array_equal(
        t.turn(_obs_at(rotation, yaw, agents, omega=0.05, cT=-0.5), [2, 2], 0.0), [1, 1])
    # talk while the bar is still and far from the axis; quiet once it turns or is there
    assert np.all(t.act(_obs_at(rotation, yaw, agents), [2, 2], 0.0)[:, 2] == 1.0)
    assert np.all(t.act(_obs_at(rotation, yaw, agents, omega=0.05), [2, 2], 0.0)[:, 2] == -1.0)
    assert np.all(t.act(_obs_at(rotation, math.radians(3), agents), [2, 2], 0.0)[:, 2] == -1.0)
    # within stop_deg (2 deg) of either end: stop; 178.5 deg is 1.5 deg from the far end
    a = t.act(_obs_at(rotation, math.radians(178.5), agents, omega=0.1), [2, 2], 0.0)
    assert np.all(a[:, 0] == 0.0)


def test_agree_teacher_never_reads_the_sign_of_e(rotation):
    """Mirror the bar about the vertical (yaw 80 <-> 100 deg: e = +80 vs -80 deg to the nearer
    end) with the agents mirrored too: the teacher's choices mirror (s -> -s); with the agents
    *not* mirrored and the bar still, the own-side rule gives the same s for both yaws although
    the nearer end differs -- it does not follow sign(e)."""
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    t = AgreeingRotationTeacher(rotation)
    agents = [(1.35, 1.0, 0.0), (1.35, 3.0, 0.0), (2.6, 1.2, 1.0)]
    s80 = t.turn(_obs_at(rotation, math.radians(80), agents), [2, 2], 0.0)
    s100 = t.turn(_obs_at(rotation, math.radians(100), agents), [2, 2], 0.0)
    np.testing.assert_array_equal(s80, s100)
    e80 = _obs_at(rotation, math.radians(80), agents)[0, 2]
    e100 = _obs_at(rotation, math.radians(100), agents)[0, 2]
    assert math.degrees(e80) == pytest.approx(80, abs=1e-4)
    assert math.degrees(e100) == pytest.approx(-80, abs=1e-4)
    mirrored = [(4.0 - x, y, math.pi - h) for x, y, h in agents]
    s100m = t.turn(_obs_at(rotation, math.radians(100), mirrored), [2, 2], 0.0)
    np.testing.assert_array_equal(s100m, -s80)


def _guide_info(task, goal_yaw, seed=1004, n=5):
    """A guide's input for the env state of ``seed`` with the goal yaw replaced by ``goal_yaw``
    and ``e`` recomputed by the task's error function (as the env does)."""
    env = BatchEnv(task, n_envs=1, n_agents=n, scheme="full", seed=0)
    env.reset(seeds=[seed])
    rng = np.random.default_rng(0)
    for _ in range(15):   # some steps so that the bar turns and c is non-zero
        from etcc_agent.core.scripted import AgreeingRotationTeacher
        st = env.state
        obs = observation.build(st["payload_pos"], st["payload_yaw"], st["payload_vel"],
                                st["payload_omega"], st["goal_pos"], st["goal_yaw"],
                                st["agent_pos"], st["agent_yaw"], env.c, task.yaw_symmetry)
        a = AgreeingRotationTeacher(task).act(obs, st["goal_pos"], st["goal_yaw"])
        _, _, _, info = env.step(a + 0.01 * rng.standard_normal(a.shape))
    info = {k: np.asarray(v).copy() for k, v in info.items() if not isinstance(v, (int, float))}
    info["goal_yaw"] = np.full(1, goal_yaw)
    info["e"] = task.error(info["payload_pos"], info["payload_yaw"], info["goal_pos"],
                           info["goal_yaw"])
    return info


@pytest.mark.parametrize("name", ["pusher", "scripted", "agree"])
def test_no_guide_is_given_the_direction(rotation, name):
    """With the axis goal, telling a guide the other end of the axis (goal yaw pi instead of 0)
    changes nothing it does: it is not given a direction. Under the directional reading
    (yaw_symmetry 1) the same swap flips the direction-following guides, so this test fails if
    the error a guide reads (Task.error) ever carries the drawn end again."""
    from etcc_training.guide import GUIDE_KEYS, GUIDES, draw_arms
    guide = GUIDES[name]
    arms = draw_arms(rotation, 1, 5, np.random.default_rng(3))

    def run(task, gy):
        info = _guide_info(task, gy)
        info = {k: info[k] for k in GUIDE_KEYS if k in info}
        return guide(task, info, np.random.default_rng(9), arms)

    a0, api = run(rotation, 0.0), run(rotation, math.pi)
    np.testing.assert_allclose(a0, api, atol=1e-6)
    if name != "agree":       # the directional reading tells them: the same swap changes them
        one = rotation.with_yaw_symmetry(1)
        assert not np.allclose(run(one, 0.0)[..., :2], run(one, math.pi)[..., :2])


def test_agree_guide_keys_are_passed_by_the_trainer():
    from etcc_training import train as train_mod
    from etcc_training.guide import GUIDE_KEYS
    assert train_mod.GUIDE_KEYS is GUIDE_KEYS
    assert {"payload_omega", "c"} <= set(GUIDE_KEYS)


@pytest.mark.parametrize("n,seed", [(3, 1001), (5, 1002)])
def test_agree_teacher_solves_with_communication(rotation, n, seed):
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    from etcc_sim.scripted_eval import rollout
    eps = rollout(rotation, AgreeingRotationTeacher(rotation), "full", n, [seed, seed + 10])
    assert all(e["success"] for e in eps), eps
