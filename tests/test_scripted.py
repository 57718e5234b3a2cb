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
