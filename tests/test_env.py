"""etcc_sim.env.BatchEnv and the PettingZoo wrapper."""
import numpy as np
import pytest

from etcc_agent.core import consensus, grouping, observation, reward, trigger
from etcc_agent.core.task import load_task
from etcc_sim.env import BatchEnv
from etcc_sim.pz_env import EtccParallelEnv


def _push_actions(env, alpha):
    """Drive every agent at the payload centre (so that contact forces are non-zero)."""
    st = env.state
    d = st["payload_pos"][:, None, :] - st["agent_pos"]
    ang = np.arctan2(d[..., 1], d[..., 0])
    err = (ang - st["agent_yaw"] + np.pi) % (2 * np.pi) - np.pi
    a = np.stack([np.where(np.abs(err) < 0.6, 1.0, 0.0), 4 * err,
                  np.broadcast_to(alpha, err.shape)], -1)
    return a


def test_reset_and_observation_layout():
    env = BatchEnv("rotation", n_envs=3, n_agents=4, seed=1)
    obs = env.reset(seeds=[5, 6, 7])
    assert obs.shape == (3, 4, 12) and obs.dtype == np.float32
    st = env.state
    e = observation.error(st["payload_pos"], st["payload_yaw"], st["goal_pos"], st["goal_yaw"],
                          env.task.yaw_symmetry)
    assert env.task.yaw_symmetry == 2                      # rotation: the goal is the bar's axis
    assert np.allclose(obs[:, 0, :3], e, atol=1e-6)
    assert np.all(st["goal_yaw"] == 0.0)                   # 0 and pi are one axis: always 0
    assert np.all(np.abs(obs[..., 2]) <= np.pi / 2)        # error to the nearer end
    assert np.allclose(obs[..., 6:8], st["agent_pos"], atol=1e-6)
    assert np.all(obs[..., 9:] == 0)                       # c = 0 at reset
    again = BatchEnv("rotation", n_envs=3, n_agents=4, seed=99).reset(seeds=[5, 6, 7])
    assert np.array_equal(obs, again)                      # seeds fix episodes
    with pytest.raises(ValueError, match="3 seeds"):
        env.reset(seeds=[1])


@pytest.mark.parametrize("scheme", ["ours", "full", "nocom", "etc", "random"])
def test_step_follows_algorithm_1(scheme):
    task = load_task("rotation")
    env = BatchEnv(task, n_envs=2, n_agents=5, scheme=scheme, seed=3)
    env.reset()
    rng = np.random.default_rng(0)
    pushed = 0.0
    for k in range(40):
        alpha = rng.uniform(-1, 1, (2, 5))
        a = _push_actions(env, alpha)
        obs, r, done, info = env.step(a)
        nbr = grouping.knn_mask(info["agent_pos"], task.team.K)
        assert np.array_equal(info["nbr"], nbr)
        g = info["gamma"]
        assert np.array_equal(g, np.swapaxes(g, 1, 2)) and not g[:, range(5), range(5)].any()
        if scheme in ("ours", "etc"):
            assert np.array_equal(g, trigger.links(scheme, np.clip(alpha, -1, 1), nbr))
        elif scheme == "full":
            assert np.array_equal(g, trigger.symmetrize(nbr))
        elif scheme == "nocom":
            assert not g.any()
        else:
            assert not (g & ~trigger.symmetrize(nbr)).any()
        rounds = consensus.rounds_for(scheme, task.control.dT, task.control.dt)
        c = consensus.estimate(info["f"], info["tau"], g, task.control.k, rounds)
        assert np.allclose(info["c"], c)
        assert np.allclose(obs[..., 9:], c, atol=1e-4 * (1 + np.abs(c)))
        # the env's fast observation is bit-identical to the core's builder
        ref = observation.build(info["payload_pos"], info["payload_yaw"], info["payload_vel"],
                                info["payload_omega"], info["goal_pos"], info["goal_yaw"],
                                info["agent_pos"], info["agent_yaw"], info["c"], task.yaw_symmetry)
        assert np.array_equal(obs, ref)
        assert np.array_equal(info["e"], observation.error(
            info["payload_pos"], info["payload_yaw"], info["goal_pos"], info["goal_yaw"],
            task.yaw_symmetry))
        # consensus keeps the sum: sum_i c_i = resultant [F, T]
        ft = np.concatenate([info["f"], info["tau"][..., None]], -1)
        assert np.allclose(info["c"].sum(1), ft.sum(1))
        assert np.array_equal(info["messages"], g.sum((1, 2)) * rounds)
        rw = task.reward
        assert np.allclose(r, reward.compute(info["e"], g, info["agent_pos"], info["payload_pos"],
                                             rw.lambda1, rw.lambda2, rw.delta, nbr), atol=1e-6)
        # Eq. (reward) charges j in N_i only: lambda1 times the K-nearest links that are on
        charged = (g & nbr).sum(-1)
        assert np.allclose(r + rw.lambda1 * charged,
                           reward.error_term(info["e"])[:, None]
                           + reward.distance_penalty(info["agent_pos"], info["payload_pos"],
                                                     rw.lambda2, rw.delta), atol=1e-6)
        assert not done.any()
        pushed += np.abs(info["f"]).sum()
    assert pushed > 1.0


def test_full_consensus_moves_estimates_towards_the_mean():
    env = BatchEnv("rotation", n_envs=4, n_agents=5, scheme="full", seed=4)
    env.reset()
    spread_raw, spread_c = 0.0, 0.0
    for _ in range(60):
        obs, r, done, info = env.step(_push_actions(env, 1.0))
        ft = np.concatenate([info["f"], info["tau"][..., None]], -1)
        mean = ft.mean(1, keepdims=True)
        spread_raw += np.abs(ft - mean).sum()
        spread_c += np.abs(info["c"] - mean).sum()
    assert spread_raw > 1.0 and spread_c < 0.8 * spread_raw


def test_actions_clipped_and_checked():
    env = BatchEnv("transport", n_envs=2, seed=0)
    env.reset()
    obs, r, done, info = env.step(np.full((2, 2, 3), 100.0))
    assert np.allclose(info["u"], [0.4, 2.0]) and np.all(info["alpha"] == 1.0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros((2, 3, 3)))
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.full((2, 2, 3), np.nan))


def test_state_carries_the_last_executed_command_from_the_reset_on():
    """``state["u"]`` is what the turn_latch memory reads: zeros after a reset (so no caller
    special-cases the first step), then the clipped command of the last step; a world reset
    alone gets zeros again while the others keep theirs."""
    env = BatchEnv("transport", n_envs=2, seed=0)
    env.reset([1, 2])
    assert env.state["u"].shape == (2, 2, 2) and not env.state["u"].any()
    a = np.zeros((2, 2, 3))
    a[..., 0], a[..., 1] = 100.0, -0.5
    _, _, _, info = env.step(a)
    assert np.allclose(env.state["u"], [0.4, -0.5]) and np.array_equal(info["u"], env.state["u"])
    env.reset_world(1, seed=3)
    assert np.allclose(env.state["u"][0], [0.4, -0.5]) and not env.state["u"][1].any()
    assert np.allclose(info["u"][1], [0.4, -0.5])       # the step's info is not rewritten
    env.reset([1, 2])
    assert not env.state["u"].any()


def test_episode_end_and_auto_reset():
    env = BatchEnv("transport", n_envs=2, seed=0, auto_reset=True)
    env.reset()
    zero = np.zeros((2, 2, 3))
    for k in range(149):
        _, _, done, _ = env.step(zero)
        assert not done.any()
    obs, _, done, info = env.step(zero)
    assert done.all() and "terminal_obs" in info
    assert np.all(env.t == 0) and not np.array_equal(obs, info["terminal_obs"])
    assert np.all(obs[..., 9:] == 0)


def test_deterministic_for_a_seed():
    def run():
        env = BatchEnv("rotation", n_envs=2, n_agents=3, scheme="random", seed=7)
        env.reset()
        out = []
        for _ in range(20):
            obs, r, d, info = env.step(_push_actions(env, 0.3))
            out.append(obs.ravel())
            out.append(info["gamma"].astype(np.float32).ravel())
        return np.concatenate(out)
    assert np.array_equal(run(), run())


def test_training_adapter_uses_batch_env():
    from etcc_training.envs import env_backend, make_env
    assert env_backend() == "etcc_sim.env.BatchEnv"
    env = make_env(load_task("rotation"), 5, 2, "ours")
    obs = env.reset([1, 2])
    obs2, r, info = env.step(np.zeros((2, 5, 3)))
    assert obs.shape == obs2.shape == (2, 5, 12) and r.shape == (2, 5)
    for key in ("e", "gamma", "nbr", "f", "tau", "c", "payload_pos", "payload_yaw", "agent_pos",
                "goal_pos"):
        assert key in info


@pytest.mark.parametrize("task,n", [("transport", None), ("rotation", 3)])
def test_pettingzoo_parallel_api(task, n):
    from pettingzoo.test import parallel_api_test
    env = EtccParallelEnv(task, n_agents=n)
    parallel_api_test(env, num_cycles=300)


def test_pettingzoo_episode_truncates():
    env = EtccParallelEnv("transport")
    obs, infos = env.reset(seed=3)
    assert set(obs) == {"agent_0", "agent_1"}
    assert env.action_space("agent_0").high.tolist() == pytest.approx([0.4, 2.0, 1.0])
    steps = 0
    while env.agents:
        obs, rew, term, trunc, infos = env.step({a: np.zeros(3) for a in env.agents})
        steps += 1
    assert steps == 150 and all(trunc.values()) and not any(term.values())


def test_batched_step_equals_single_worlds():
    """finish_batch over B worlds gives exactly what World.step gives for each world alone."""
    from etcc_sim.physics import World
    task = load_task("rotation")
    env = BatchEnv(task, n_envs=3, n_agents=6, seed=5)
    env.reset(seeds=[10, 11, 12])
    solo = [World(task, 6, seed=0) for _ in range(3)]
    for w, s in zip(solo, (10, 11, 12)):
        w.reset(s)
    contact = 0.0
    for _ in range(60):
        a = _push_actions(env, 1.0)
        obs, r, d, info = env.step(a)
        for b, w in enumerate(solo):
            s = w.step(a[b, :, :2])
            for k in ("agent_pos", "agent_yaw", "payload_yaw", "f", "tau"):
                assert np.array_equal(info[k][b], getattr(s, k)), k
            assert np.array_equal(env.worlds[b].state.f, s.f)
        contact += np.abs(info["f"]).sum()
    assert contact > 1.0
