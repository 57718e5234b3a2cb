"""The ``ego_trig_latch`` layout: one number of memory (``observation.turn_latch``), the labels
that keep it (``teacher.hold_turn``), and every place that has to feed it: ``Policy.act``, the
evaluator's trials, the trainer's replay, DAgger, and the agent's control step (the last command
it sent). A memory fed wrongly is silent, so each test checks the values, not just the shapes."""
import numpy as np
import pytest
import yaml

from etcc_agent.core.observation import (
    LAYOUTS,
    MEMORY_LAYOUTS,
    check_layout,
    policy_input,
    turn_latch,
)
from etcc_agent.core.policy import load_policy, save_policy
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import hold_turn


def test_latch_is_the_direction_of_the_previous_turn_on_the_spot_else_zero():
    prev = np.array([[[0.0, 2.0, -1], [0.0, -1.0, 1], [0.3, 2.0, -1], [0.0, 0.2, -1],
                      [0.049, -0.31, 0], [-0.049, 0.31, 0]]])
    assert turn_latch(prev).tolist() == [[1.0, -1.0, 0.0, 0.0, -1.0, 1.0]]
    assert turn_latch(prev[..., :2]).dtype == np.float32
    assert float(turn_latch([0.0, -2.0])) == -1.0          # one command, as the node has it
    with pytest.raises(ValueError, match="commands"):
        turn_latch(np.zeros(3)[:1])


def test_held_labels_keep_the_direction_only_while_the_teacher_turns_on_the_spot():
    lab = np.array([[[0.0, -2.0, -1], [0.0, -2.0, -1], [0.2, -2.0, -1], [0.0, 2.0, 1],
                     [0.0, 0.2, -1]]])
    d = np.array([[1.0, 0.0, 1.0, 1.0, -1.0]])
    out = hold_turn(lab, d)
    # flipped / no memory / drives / agrees already / too slow a turn to count
    assert out[..., 1].tolist() == [[2.0, -2.0, -2.0, 2.0, 0.2]]
    assert np.array_equal(out[..., [0, 2]], lab[..., [0, 2]])
    assert lab[0, 0, 1] == -2.0             # the labels passed in are not changed


def test_latch_layout_is_ego_trig_and_the_latch():
    rng = np.random.default_rng(3)
    obs = rng.normal(size=(4, 2, 12)).astype(np.float32)
    gp, gy = rng.normal(size=(4, 2)), rng.normal(size=4)
    lat = np.array([[1, 0], [0, -1], [1, 1], [0, 0]], np.float32)
    x = policy_input(obs, gp, gy, "ego_trig_latch", latch=lat)
    assert x.shape == (4, 2, 13) and LAYOUTS["ego_trig_latch"][-1] == "turn_latch"
    np.testing.assert_array_equal(x[..., :12], policy_input(obs, gp, gy, "ego_trig"))
    np.testing.assert_array_equal(x[..., 12], lat)
    one = policy_input(obs[0, 1], gp[0], gy[0], "ego_trig_latch", latch=np.float32(-1))
    assert one.shape == (13,) and one[12] == -1.0
    np.testing.assert_allclose(one[:12], x[0, 1, :12], atol=1e-6)
    with pytest.raises(ValueError, match="needs latch"):
        policy_input(obs, gp, gy, "ego_trig_latch")
    with pytest.raises(ValueError, match="latch must have shape"):
        policy_input(obs, gp, gy, "ego_trig_latch", latch=np.zeros(4))
    assert policy_input(obs, gp, gy, "ego_trig", latch=lat).shape == (4, 2, 12)   # ignored
    assert MEMORY_LAYOUTS == {"ego_trig_latch"}
    check_layout("ego_trig_latch", load_task("transport"))
    with pytest.raises(ValueError, match="no e_yaw"):
        check_layout("ego_trig_latch", load_task("rotation"))


def _memory_policy(path, w_latch=5.0, scheme="ours"):
    """A one-hidden-layer policy of the latch layout whose u_w follows the latch input alone
    (tanh(w_latch * latch) * w_max), u_v 0, alpha -1: what it was fed shows in what it does."""
    lay = list(LAYOUTS["ego_trig_latch"])
    n = len(lay)
    W0 = np.zeros((2, n), np.float32)
    W0[0, n - 1], W0[1, n - 1] = 1.0, -1.0                  # relu(+d), relu(-d)
    W1 = np.zeros((3, 2), np.float32)
    W1[1] = [w_latch, -w_latch]
    b1 = np.array([0.0, 0.0, -20.0], np.float32)
    save_policy(path, {"W0": W0, "b0": np.zeros(2), "W1": W1, "b1": b1},
                {"task": "transport", "scheme": scheme, "n_agents_trained": 2, "K_trained": 1,
                 "observation": {"name": "ego_trig_latch", "layout": lay, "mean": [0.0] * n,
                                 "std": [1.0] * n, "clip": 10.0},
                 "action": {"layout": ["u_v", "u_w", "alpha"], "scale": [0.4, 2.0, 1.0]},
                 "network": {"hidden": [2], "activation": "relu", "output_activation": "tanh",
                             "inputs": n, "outputs": 3}})
    return load_policy(path)


def test_a_memory_policy_needs_its_latch_and_reads_it(tmp_path):
    pol = _memory_policy(tmp_path / "p")
    assert pol.memory and pol.layout == "ego_trig_latch"
    obs = np.zeros((1, 2, 12), np.float32)
    gp, gy = np.full((1, 2), 2.5), np.zeros(1)
    with pytest.raises(ValueError, match="needs latch"):
        pol.act(obs, gp, gy)
    a = pol.act(obs, gp, gy, latch=np.array([[1.0, -1.0]]))
    assert a[0, 0, 1] > 1.9 and a[0, 1, 1] < -1.9 and np.all(a[..., 0] == 0)
    assert np.all(pol.act(obs, gp, gy, latch=np.zeros((1, 2)))[..., 1] == 0)


def test_trials_feed_the_latch_of_the_executed_command(tmp_path):
    """The first step turns the two agents on the spot, +2 and -2 rad/s; from then on the
    policy turns the way its latch says. Fed turn_latch of what was executed, the latch is 0 at
    the reset and (+1, -1) ever after."""
    from etcc_training.evaluate import run_trials
    pol = _memory_policy(tmp_path / "p")
    seen = []

    class Spy:
        memory = True
        manifest = pol.manifest

        def act(self, obs, gp, gy, latch=None):
            seen.append(np.array(latch))
            a = pol.act(obs, gp, gy, latch=latch)
            if len(seen) == 1:                        # first step: turn on the spot, +-2 rad/s
                a[..., 1] = np.array([2.0, -2.0])
            return a
    task = load_task("transport")
    run_trials(task, Spy(), "ours", 2, 2, batch=2)
    assert np.all(seen[0] == 0)                                   # the reset
    np.testing.assert_array_equal(seen[1], [[1.0, -1.0], [1.0, -1.0]])   # the executed turn
    np.testing.assert_array_equal(seen[2], seen[1])               # the policy kept turning
    assert len(seen) == task.control.steps and all(np.array_equal(s, seen[1]) for s in seen[1:])


def test_trainer_stores_the_latch_it_acted_on(tmp_path, monkeypatch):
    """Replay rows of the latch layout: the last input of o is turn_latch of the command executed
    one step before (0 at the reset), and that of o' the latch of the row's own action."""
    from etcc_training.config import make_config
    from test_training_teacher import _train_and_keep_the_buffer
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "ours",
                                          "obs_layout": "ego_trig_latch", "episodes": 2,
                                          "learning_starts": 10 ** 6, "bc_target": "teacher"})
    buf = _train_and_keep_the_buffer(cfg, tmp_path / "run", monkeypatch)
    task = load_task("transport")
    scale = np.array([task.agent.v_max, task.agent.w_max])
    B, T = 2, task.control.steps
    obs = buf.obs[:B * T].reshape(T, B, 2, 13)
    nxt = buf.nxt[:B * T].reshape(T, B, 2, 13)
    act = buf.act[:B * T].reshape(T, B, 2, 3)
    assert np.all(obs[0, ..., 12] == 0)
    want = turn_latch(np.clip(act[..., :2], -1, 1) * scale)
    np.testing.assert_array_equal(nxt[..., 12], want)
    np.testing.assert_array_equal(obs[1:, ..., 12], want[:-1])
    assert np.any(want != 0)                 # random exploration turns on the spot sometimes
    pol = load_policy(tmp_path / "run" / "policy")
    assert pol.memory and len(pol.manifest["observation"]["layout"]) == 13


def test_dagger_with_the_latch_exports_a_memory_policy(tmp_path):
    from etcc_training import dagger
    rd = tmp_path / "d"
    assert dagger.main(["--scheme", "ours", "--layout", "ego_trig_latch", "--iterations", "1",
                        "--episodes", "2", "--val-episodes", "2", "--fit-steps", "5",
                        "--batch", "64", "--hidden", "16", "--run-dir", str(rd)]) == 0
    pol = load_policy(rd / "policy")
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert pol.memory and man["observation"]["name"] == "ego_trig_latch"
    assert man["network"]["inputs"] == 13


def test_dagger_rollout_labels_hold_the_latched_turn():
    """DAgger's rows: the latch column is turn_latch of the previous executed command, and every
    label is the teacher's action with hold_turn applied on that latch."""
    from etcc_agent.core.teacher import TransportTeacher
    from etcc_training.dagger import rollout
    task = load_task("transport")
    teacher = TransportTeacher(task)
    X, Y, ok, _ = rollout(task, teacher, None, "ours", [5, 6], 1.0, np.random.default_rng(0),
                          "ego_trig_latch")
    T = task.control.steps
    lat = X[:, 12].reshape(T, 2, 2)
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    lab = Y.reshape(T, 2, 2, 3) * scale               # the teacher drives every world (beta 1)
    assert np.all(lat[0] == 0)
    np.testing.assert_array_equal(lat[1:], turn_latch(np.clip(lab[:-1], -scale, scale)))
    assert np.any(lat != 0)
    # a held label never turns on the spot against its latch
    spot = (np.abs(lab[..., 0]) < 0.05) & (np.abs(lab[..., 1]) > 0.3)
    assert not np.any(spot & (lat != 0) & (np.sign(lab[..., 1]) != lat))


def test_the_agent_feeds_a_memory_policy_the_last_command_it_sent(tmp_path):
    from etcc_agent.controller import PolicyDriver
    task = load_task("transport")
    _memory_policy(tmp_path / "transport_ours")
    drv = PolicyDriver(tmp_path / "transport_ours", task)
    assert drv.memory
    obs = np.zeros(12, np.float32)
    goal = (np.array([2.5, 2.5]), 0.0)
    assert drv.act(obs, goal)[1] == 0.0                          # no command yet: latch 0
    assert drv.act(obs, goal, prev_cmd=(0.0, -2.0))[1] < -1.9    # turning right: keeps on
    assert drv.act(obs, goal, prev_cmd=(0.2, -2.0))[1] == 0.0    # driving: no latch


def test_the_control_step_passes_a_memory_controller_the_command_it_sent():
    """What the robot was last commanded, clipped, and (0, 0) after a stop; a controller
    without memory is called as before (obs, goal)."""
    from etcc_agent.core import control_step as cs
    from test_core_control_step import Rig, of

    class Remembers:
        kind, scheme, name, memory = "test", None, "remembers", True

        def __init__(self):
            self.out, self.prev = np.array([5.0, -9.0, 1.0]), []

        def act(self, obs, goal, prev_cmd=None):
            self.prev.append(prev_cmd)
            return self.out
    r = Rig()
    r.ctl = r.sm.controller = Remembers()
    assert of(cs.Command, r.step(1.0)) == [cs.Command(0.21, -2.6)]
    r.step(1.1)
    assert r.ctl.prev == [(0.0, 0.0), (0.21, -2.6)]
    for t in (1.2, 1.3, 1.4, 1.5):                 # the own pose stops coming: a stop
        r.step(t, bodies=("payload",))
        r.later(0.021)
    assert r.sm.last_cmd == (0.0, 0.0)
    r.step(1.6)
    assert r.ctl.prev[-1] == (0.0, 0.0)
