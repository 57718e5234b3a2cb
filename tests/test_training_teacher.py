"""Teacher-labelled training (bc_target: teacher), the teacher guide, init_actor, and DAgger.

The labels are checked against the teacher itself recomputed on the stored observations'
states: a transition's label must be what core.teacher says at that state, not the executed
(noisy) action.
"""
import json

import numpy as np
import pytest
import yaml

from etcc_agent.core.policy import load_policy
from etcc_agent.core.task import load_task
from etcc_training import dagger
from etcc_training.config import ConfigError, make_config
from etcc_training.maddpg import ReplayBuffer
from etcc_training.train import init_actor_from, train


def test_buffer_label_defaults_to_the_action_and_keeps_a_given_one():
    buf = ReplayBuffer(8, 2)
    o = np.zeros((2, 2, 12), np.float32)
    a = np.full((2, 2, 3), 0.5, np.float32)
    lab = np.full((2, 2, 3), -0.25, np.float32)
    buf.add(o, a, np.zeros((2, 2), np.float32), o)
    buf.add(o, a, np.zeros((2, 2), np.float32), o, np.ones(2, np.float32), lab)
    assert np.all(buf.label[:2] == 0.5) and np.all(buf.label[2:4] == -0.25)
    assert np.all(buf.guided[2:4] == 1.0)
    st = buf.state_dict()
    del st["label"]                                   # a checkpoint from before labels
    b2 = ReplayBuffer(8, 2)
    b2.load_state_dict(st)
    assert np.all(b2.label[:4] == 0.5)


def test_bad_bc_target_is_a_config_error():
    with pytest.raises(ConfigError, match="bc_target"):
        make_config("smoke", overrides={"bc_target": "oracle"})


def _train_and_keep_the_buffer(cfg, run_dir, monkeypatch) -> ReplayBuffer:
    """Train ``cfg`` into ``run_dir``; the run's replay buffer."""
    seen = {}
    import etcc_training.maddpg as md  # train() imports it from there at call time

    class Spy(md.ReplayBuffer):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            seen["buf"] = self
    monkeypatch.setattr(md, "ReplayBuffer", Spy)
    train(cfg, run_dir)
    return seen["buf"]


def _first_world(task_name: str, scheme: str, n_agents=None):
    """(task, obs0, label) of world seed 0 (run seed 0's episode 0): ``label(Teacher,
    **params)`` is that teacher's first action in actor units, as the trainer stores it."""
    from etcc_sim.env import BatchEnv
    task = load_task(task_name)
    env = BatchEnv(task, n_envs=1, n_agents=n_agents, scheme=scheme)
    obs0 = env.reset([0])
    st = env.state
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])

    def label(teacher_cls, **kw):
        a = teacher_cls(task, **kw).act(obs0, st["goal_pos"][:, None, :],
                                        st["goal_yaw"][:, None])[0]
        return np.clip(a / scale, -1, 1)
    return task, obs0, label


def test_teacher_labels_every_transition(tmp_path, monkeypatch):
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "full",
                                          "bc_target": "teacher", "guide": "teacher",
                                          "guide_fraction": 0.5, "guide_episodes": 10,
                                          "obs_layout": "world", "episodes": 2,
                                          "learning_starts": 10 ** 6})
    buf = _train_and_keep_the_buffer(cfg, tmp_path / "run", monkeypatch)
    n = buf.size
    assert n == 2 * 150                               # 2 worlds x 150 steps
    task = load_task("transport")
    from etcc_agent.core.teacher import TransportTeacher
    from etcc_sim.env import BatchEnv
    # replay the first world's episode: world seed of run seed 0, episode 0
    env = BatchEnv(task, n_envs=1, scheme="full")
    obs0 = env.reset([0])
    st = env.state
    t = TransportTeacher(task)
    want = t.act(obs0, st["goal_pos"][:, None, :], st["goal_yaw"][:, None])[0]
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    np.testing.assert_allclose(buf.obs[0], obs0[0], atol=1e-6)
    np.testing.assert_allclose(buf.label[0], np.clip(want / scale, -1, 1), atol=1e-5)
    assert np.all(buf.guided[:n] == 1.0)              # the BC term covers every sample
    # guided worlds execute the label plus guide noise; the others their own (random) action
    assert not np.allclose(buf.act[:n], buf.label[:n])


def test_teacher_set_reaches_the_labels_and_a_bad_one_is_a_config_error(tmp_path, monkeypatch):
    """`teacher_set` gives the training's teacher its parameters (dagger's --teacher-set): the
    first label is the re-parametrised teacher's, not the default one's."""
    with pytest.raises(ConfigError, match="teacher_set 'no_such=1'"):
        make_config("smoke", overrides={"teacher_set": "no_such=1"})
    with pytest.raises(ConfigError, match="is not a float"):
        make_config("smoke", overrides={"teacher_set": "k_heading=fast"})
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "full",
                                          "bc_target": "teacher", "guide": "teacher",
                                          "guide_fraction": 0.5, "guide_episodes": 10,
                                          "obs_layout": "world", "episodes": 2,
                                          "learning_starts": 10 ** 6,
                                          "teacher_set": "k_heading=0.5 v_min_push=0.05"})
    buf = _train_and_keep_the_buffer(cfg, tmp_path / "run", monkeypatch)
    from etcc_agent.core.teacher import TransportTeacher
    _, _, label = _first_world("transport", "full")
    got = buf.label[0]
    np.testing.assert_allclose(got, label(TransportTeacher, k_heading=0.5, v_min_push=0.05),
                               atol=1e-5)
    assert not np.allclose(got, label(TransportTeacher), atol=1e-3)


def test_rotation_training_is_labelled_by_the_rotation_teacher(tmp_path, monkeypatch):
    """`bc_target: teacher` on the rotation task labels with the task's own teacher
    (dagger.make_teacher: AgreeingRotationTeacher, which a rotation DAgger student was taught
    by), with its `teacher_set` (AgreeParams fields); a transport teacher's field is refused."""
    from etcc_agent.core.scripted import AgreeingRotationTeacher
    over = {"task": "rotation", "scheme": "ours", "bc_target": "teacher", "guide": "teacher",
            "guide_fraction": 0.5, "guide_episodes": 10, "obs_layout": "world", "episodes": 2,
            "n_agents": 5, "learning_starts": 10 ** 6, "teacher_set": "talk_until_deg=5.0"}
    buf = _train_and_keep_the_buffer(make_config("smoke", overrides=over), tmp_path / "run",
                                     monkeypatch)
    task, obs0, label = _first_world("rotation", "ours", n_agents=5)
    assert buf.size == 2 * task.control.steps
    np.testing.assert_allclose(buf.obs[0], obs0[0], atol=1e-6)
    np.testing.assert_allclose(buf.label[0], label(AgreeingRotationTeacher, talk_until_deg=5.0),
                               atol=1e-5)
    assert np.all(buf.guided[:buf.size] == 1.0)
    with pytest.raises(ConfigError, match="teacher_set 'k_heading=5.0'"):
        train(make_config("smoke", overrides={**over, "teacher_set": "k_heading=5.0"}),
              tmp_path / "bad")


def test_init_actor_loads_weights_and_frozen_normaliser(tmp_path):
    cfg = make_config("smoke", overrides={"task": "transport", "episodes": 2})
    train(cfg, tmp_path / "a")
    pol = tmp_path / "a" / "policy"
    cfg2 = make_config("smoke", overrides={"task": "transport", "episodes": 2,
                                           "init_actor": str(pol), "learning_starts": 10 ** 6,
                                           "bc_pretrain_steps": 0})
    train(cfg2, tmp_path / "b")          # no update: the exported actor is the loaded one
    p1, p2 = load_policy(pol), load_policy(tmp_path / "b" / "policy")
    x = np.random.default_rng(0).normal(size=(5, 12)).astype(np.float32)
    g = np.full((5, 2), 2.5)
    np.testing.assert_allclose(p1.act(x, g, np.zeros(5)), p2.act(x, g, np.zeros(5)), atol=1e-6)
    m1 = yaml.safe_load((pol / "manifest.yaml").read_text())["observation"]
    m2 = yaml.safe_load((tmp_path / "b" / "policy" / "manifest.yaml").read_text())["observation"]
    np.testing.assert_allclose(m1["mean"], m2["mean"], atol=1e-6)
    np.testing.assert_allclose(m1["std"], m2["std"], atol=1e-6)


def test_init_actor_rejects_a_mismatched_policy(tmp_path):
    cfg = make_config("smoke", overrides={"task": "transport", "episodes": 2})
    train(cfg, tmp_path / "a")
    import torch

    from etcc_training.maddpg import MADDPG
    big = make_config("smoke", overrides={"task": "transport", "hidden": 32})
    with pytest.raises(ConfigError, match="hidden/layers"):
        init_actor_from(MADDPG(2, big, torch.device("cpu")), big, tmp_path / "a" / "policy")
    ego = make_config("smoke", overrides={"task": "transport", "obs_layout": "ego"})
    with pytest.raises(ConfigError, match="layout"):
        init_actor_from(MADDPG(2, ego, torch.device("cpu")), ego, tmp_path / "a" / "policy")


def test_dagger_smoke_exports_a_loadable_policy(tmp_path):
    rd = tmp_path / "d"
    rc = dagger.main(["--scheme", "nocom", "--iterations", "1", "--episodes", "2",
                      "--val-episodes", "2", "--fit-steps", "5", "--batch", "64",
                      "--hidden", "16", "--run-dir", str(rd)])
    assert rc == 0
    pol = load_policy(rd / "policy")
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert man["training"]["method"] == "dagger" and man["scheme"] == "nocom"
    assert [r["iteration"] for r in man["training"]["dagger_log"]] == [0, 1]
    out = pol.act(np.zeros((1, 2, 12), np.float32), np.full((1, 2), 2.5), np.zeros(1))
    assert out.shape == (1, 2, 3)
    # a second run into the same dir is refused without --force
    assert dagger.main(["--iterations", "0", "--episodes", "1", "--val-episodes", "1",
                        "--run-dir", str(rd)]) == 2


def test_ego_abs_layout_is_ego_with_the_unsigned_yaw_error():
    from etcc_agent.core.observation import policy_input
    rng = np.random.default_rng(3)
    obs = rng.normal(size=(4, 5, 12)).astype(np.float32)
    gp, gy = rng.normal(size=(4, 2)), np.zeros(4)
    ego, ab = policy_input(obs, gp, gy, "ego"), policy_input(obs, gp, gy, "ego_abs")
    np.testing.assert_array_equal(ab[..., 2], np.abs(obs[..., 2]))
    np.testing.assert_array_equal(np.delete(ab, 2, -1), np.delete(ego, 2, -1))
    # the sign of e_yaw reaches no column: flipping it changes only yaw_rel (by the flip of the
    # bar's world yaw, which the agent cannot tell from its own heading without x_i, yaw_i)
    flipped = obs.copy()
    flipped[..., 2] *= -1
    np.testing.assert_array_equal(policy_input(flipped, gp, gy, "ego_abs")[..., 2], ab[..., 2])


def test_dagger_rotation_uses_the_agreeing_teacher(tmp_path):
    rd = tmp_path / "r"
    assert dagger.main(["--task", "rotation", "--scheme", "ours", "--layout", "ego_abs",
                        "--iterations", "0", "--episodes", "2", "--val-episodes", "1",
                        "--fit-steps", "2", "--batch", "32", "--hidden", "8",
                        "--run-dir", str(rd)]) == 0
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert man["training"]["teacher"]["class"] == "core.scripted.AgreeingRotationTeacher"
    assert man["observation"]["name"] == "ego_abs" and man["n_agents_trained"] == 5


def test_dagger_at_several_n_rolls_out_and_validates_at_each(tmp_path, monkeypatch):
    """``--n-agents 3 5``: every round rolls --episodes episodes out at N = 3 and at N = 5, on
    disjoint world seeds, validates at both, and the manifest names the first as the trained N."""
    calls = []
    real = dagger.rollout

    def rollout(task, teacher, policy_fn, scheme, seeds, beta, rng, layout, n_agents=None,
                randomize=False):
        calls.append((int(n_agents), list(seeds), beta))
        return real(task, teacher, policy_fn, scheme, seeds, beta, rng, layout, n_agents,
                    randomize)

    monkeypatch.setattr(dagger, "rollout", rollout)
    rd = tmp_path / "r"
    assert dagger.main(["--task", "rotation", "--scheme", "ours", "--layout", "ego_abs",
                        "--n-agents", "3", "5", "--iterations", "1", "--episodes", "2",
                        "--val-episodes", "1", "--fit-steps", "2", "--batch", "32",
                        "--hidden", "8", "--run-dir", str(rd)]) == 0
    train = [c for c in calls if c[2] > 0]          # validation rolls out with beta 0
    assert [c[0] for c in train] == [3, 5, 3, 5]
    seeds = [s for c in train for s in c[1]]
    assert len(seeds) == len(set(seeds)) == 8       # no world seen twice
    assert sorted(c[0] for c in calls if c[2] == 0) == [3, 3, 5, 5]
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert man["n_agents_trained"] == 3 and man["training"]["n_agents"] == [3, 5]
    row = man["training"]["dagger_log"][-1]
    assert set(row["val_success_n"]) == {"3", "5"}
    assert row["val_success"] == sum(row["val_success_n"].values()) / 2
    assert row["episodes"] == 8
    assert dagger.main(["--task", "rotation", "--n-agents", "5", "5", "--run-dir",
                        str(tmp_path / "x")]) == 2


def _stop_in_round_1(monkeypatch, args, rd, calls: list) -> None:
    """Run dagger.main(args) into ``rd`` with a fit that raises at its second call (round 1), so
    that the run dir keeps round 0's checkpoint; ``calls`` gets one entry per fit."""
    real_fit = dagger.fit

    def failing_fit(*a, **kw):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt("stopped in round 1")
        return real_fit(*a, **kw)

    monkeypatch.setattr(dagger, "fit", failing_fit)
    with pytest.raises(KeyboardInterrupt):
        dagger.main(args + ["--run-dir", str(rd)])


def test_dagger_resumes_after_the_last_finished_round_as_if_never_stopped(tmp_path, monkeypatch):
    """A run stopped in round 1 (here: its fit raises) and started again with the same arguments
    goes on from round 1 and exports the actor an uninterrupted run exports; other arguments are
    refused, --force starts over; the export removes the checkpoint."""
    args = ["--scheme", "ours", "--iterations", "2", "--episodes", "2", "--val-episodes", "1",
            "--fit-steps", "3", "--batch", "32", "--hidden", "8"]
    assert dagger.main(args + ["--run-dir", str(tmp_path / "whole")]) == 0
    real_fit, calls = dagger.fit, []
    rd = tmp_path / "cut"
    _stop_in_round_1(monkeypatch, args, rd, calls)
    assert (rd / dagger.CHECKPOINT).exists() and not (rd / "policy").exists()
    calls.clear()
    monkeypatch.setattr(dagger, "fit", lambda *a, **kw: (calls.append(1), real_fit(*a, **kw))[1])
    assert dagger.main(args[:-1] + ["16", "--run-dir", str(rd)]) == 2     # other --hidden
    assert dagger.main(args + ["--run-dir", str(rd)]) == 0
    assert len(calls) == 2, "resumed: rounds 1 and 2 fit, round 0 not again"
    assert not (rd / dagger.CHECKPOINT).exists()
    whole = np.load(tmp_path / "whole" / "policy" / "actor.npz")
    cut = np.load(rd / "policy" / "actor.npz")
    assert sorted(whole.files) == sorted(cut.files)
    for k in whole.files:
        np.testing.assert_array_equal(whole[k], cut[k])
    strip = lambda log: [{k: v for k, v in r.items() if k != "wall_s"} for r in log]  # noqa: E731
    assert strip(json.loads((rd / "dagger_log.json").read_text())) == strip(
        json.loads((tmp_path / "whole" / "dagger_log.json").read_text()))


def test_evaluate_sweep_spread_and_ship_median(tmp_path, monkeypatch):
    """Three tiny DAgger seeds through `etcc sweep`, then `etcc evaluate --sweep --ship-median`:
    the report has one row per scheme with three per-seed figures, and the shipped policy is the
    median seed by validation (here forced by writing the validation figures)."""
    import json

    from etcc_training import evaluate, sweep
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sw.yaml").write_text(yaml.safe_dump({
        "sweep_dir": "sw", "grids": [{"trainer": "dagger", "tasks": ["transport"],
                                      "schemes": ["nocom"], "seeds": [0, 1, 2],
                                      "args": ["--iterations", "0", "--episodes", "1",
                                               "--val-episodes", "1", "--fit-steps", "1",
                                               "--batch", "8", "--hidden", "8"]}]}))
    assert sweep.main([str(tmp_path / "sw.yaml"), "--max-concurrent", "2"]) == 0
    for seed, val in ((0, 0.9), (1, 0.1), (2, 0.5)):       # median by validation: seed 2
        log = tmp_path / "sw" / f"transport_nocom_s{seed}" / "dagger_log.json"
        rows = json.loads(log.read_text())
        rows[-1]["val_success"] = val
        log.write_text(json.dumps(rows))
    idx = json.loads((tmp_path / "sw" / "sweep.json").read_text())
    for r in idx["runs"]:
        r.pop("validation", None)                          # recomputed from the logs
    (tmp_path / "sw" / "sweep.json").write_text(json.dumps(idx))
    (tmp_path / "pol").mkdir()
    rc = evaluate.main(["--tasks", "transport", "--trials", "2", "--seed-trials", "2",
                        "--sweep", "sw", "--ship-median", "--policies", "pol", "--out", "rep",
                        "--variants"])
    assert rc == 0
    rep = json.loads((tmp_path / "rep" / "evaluation.json").read_text())
    sp = rep["seeds_spread"]["transport/nocom"]
    assert sp["n_seeds"] == 3 and len(sp["success"]) == 3
    assert sp["median_run"] == "transport_nocom_s2" and sp["shipped_is_median"]
    assert (tmp_path / "pol" / "transport_nocom" / "actor.npz").read_bytes() == (
        tmp_path / "sw" / "transport_nocom_s2" / "policy" / "actor.npz").read_bytes()
    assert "## Spread over training seeds" in (tmp_path / "rep" / "evaluation.md").read_text()
    # the training figure is the sweep's DAgger curves (every seed), not an old progress.csv
    assert "transport_training.png" in rep["figures"]
    assert (tmp_path / "rep" / "transport_training.png").is_file()


def test_ego_trig_layout_is_ego_with_the_relative_yaw_as_sin_cos():
    """By hand: agent at the origin facing +y (yaw pi/2), payload centroid at (1, 0) with yaw pi:
    relative yaw pi/2, so sin 1 and cos 0 where ego has e_yaw and yaw_rel; the rest as ego."""
    import math

    from etcc_agent.core.observation import OBS_INDEX, policy_input
    obs = np.zeros(12, np.float32)
    obs[OBS_INDEX["e_x"]], obs[OBS_INDEX["yaw_i"]] = 1.0, math.pi / 2   # goal at the origin
    ego = policy_input(obs, np.zeros(2), math.pi, "ego")
    trig = policy_input(obs, np.zeros(2), math.pi, "ego_trig")
    assert trig[2] == pytest.approx(1.0, abs=1e-6) and trig[8] == pytest.approx(0.0, abs=1e-6)
    assert ego[8] == pytest.approx(math.pi / 2, abs=1e-6)
    keep = [i for i in range(12) if i not in (2, 8)]
    np.testing.assert_allclose(trig[keep], ego[keep], atol=1e-6)
    assert trig[6] == pytest.approx(0.0, abs=1e-6) and trig[7] == pytest.approx(-1.0, abs=1e-6)


def test_ego_trig_layout_is_refused_for_a_task_that_tracks_the_yaw(tmp_path, capsys):
    from etcc_agent.core.observation import check_layout
    from etcc_agent.core.task import load_task
    check_layout("ego_trig", load_task("transport"))
    with pytest.raises(ValueError, match="track_yaw"):
        check_layout("ego_trig", load_task("rotation"))
    assert dagger.main(["--task", "rotation", "--layout", "ego_trig", "--iterations", "0",
                        "--run-dir", str(tmp_path / "r")]) == 2
    assert "track_yaw" in capsys.readouterr().err


@pytest.mark.parametrize("select, want", [("best", 1), ("last", 2)])
def test_dagger_select_exports_the_chosen_rounds_actor(tmp_path, monkeypatch, select, want):
    """Validation success 0.5, 0.9, 0.2 over rounds 0-2 (forced): --select best exports round 1's
    actor, last round 2's. Each fit marks the actor: every output bias = 0.1 x its round."""
    import torch
    real_rollout, val = dagger.rollout, iter([0.5, 0.9, 0.2])
    rounds = iter(range(3))

    def rollout(task, teacher, policy_fn, scheme, seeds, beta, *args, **kw):
        X, Y, ok, figs = real_rollout(task, teacher, policy_fn, scheme, seeds, beta, *args, **kw)
        if beta == 0.0:                                   # the validation rollout
            ok = np.full(10, next(val))
        return X, Y, ok, figs

    def fit(agent, *args, **kw):
        with torch.no_grad():
            agent.actor.net[-1].bias.fill_(0.1 * next(rounds))
        return 0.0

    monkeypatch.setattr(dagger, "rollout", rollout)
    monkeypatch.setattr(dagger, "fit", fit)
    rd = tmp_path / select
    assert dagger.main(["--scheme", "full", "--iterations", "2", "--episodes", "2",
                        "--val-episodes", "2", "--hidden", "8", "--select", select,
                        "--run-dir", str(rd)]) == 0
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert man["training"]["selected_iteration"] == want
    assert [r["val_success"] for r in man["training"]["dagger_log"]] == [0.5, 0.9, 0.2]
    b = np.load(rd / "policy" / "actor.npz")["b4"]
    np.testing.assert_allclose(b, 0.1 * want, atol=1e-6)


def test_dagger_randomize_draws_payloads_for_training_only_and_records_it(tmp_path, monkeypatch):
    """--randomize: the training rollouts' env draws the task file's payload ranges, the
    validation rollouts stay nominal; the manifest records the ranges and the teacher settings."""
    from etcc_sim import env as env_mod
    made = []
    real = env_mod.BatchEnv

    class Spy(real):
        def __init__(self, *a, **kw):
            super().__init__(*a, **kw)
            made.append(self)

    monkeypatch.setattr(env_mod, "BatchEnv", Spy)
    rd = tmp_path / "rand"
    assert dagger.main(["--scheme", "nocom", "--iterations", "0", "--episodes", "2",
                        "--val-episodes", "1", "--fit-steps", "2", "--batch", "32",
                        "--hidden", "8", "--randomize", "--teacher-set", "route=1",
                        "route_margin=0.3", "--run-dir", str(rd)]) == 0
    assert [e.task.randomization.enabled for e in made] == [True, False]   # train, validation
    nominal = float(made[1].task.payload.mass)
    assert all(float(w.mass) == nominal for w in made[1].worlds)
    assert all(abs(float(w.mass) - nominal) > 1e-9 for w in made[0].worlds)
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    lo, hi = man["training"]["randomization"]["mass_scale"]
    assert (lo, hi) == tuple(load_task("transport").randomization.mass_scale)
    assert man["training"]["teacher"]["params"]["route"] == 1
    assert man["training"]["teacher"]["params"]["route_margin"] == 0.3
    rd2 = tmp_path / "nominal"
    assert dagger.main(["--scheme", "nocom", "--iterations", "0", "--episodes", "1",
                        "--val-episodes", "1", "--fit-steps", "2", "--batch", "32",
                        "--hidden", "8", "--run-dir", str(rd2)]) == 0
    man2 = yaml.safe_load((rd2 / "policy" / "manifest.yaml").read_text())
    assert man2["training"]["randomization"] is None
    assert man2["training"]["teacher"]["params"]["route"] == 0


def test_sample_rows_follows_the_weights():
    rng = np.random.default_rng(0)
    w = np.array([1.0, 0.0, 3.0, 0.0])             # rows 1 and 3 never, row 2 three times row 0
    j = dagger.sample_rows(4, 40_000, rng, np.cumsum(w) / w.sum())
    counts = np.bincount(j, minlength=4)
    assert counts[1] == 0 and counts[3] == 0
    assert counts[2] / counts[0] == pytest.approx(3.0, rel=0.05)
    assert set(dagger.sample_rows(4, 1000, rng)) == {0, 1, 2, 3}


def test_fail_weight_draws_failed_episodes_rows_more_often(tmp_path, monkeypatch):
    """--fail-weight 5: in round 1 the rows of the episodes that failed get weight 5 (round 0's,
    the teacher's, and the successful ones 1); the fit receives them in that order."""
    got = []
    real_rollout = dagger.rollout

    def rollout(task, teacher, policy_fn, scheme, seeds, beta, *args, **kw):
        X, Y, ok, figs = real_rollout(task, teacher, policy_fn, scheme, seeds, beta, *args, **kw)
        if beta < 1.0 and beta > 0.0:               # round 1's training rollout: world 0 fails
            ok = np.array([False] + [True] * (len(seeds) - 1))
        return X, Y, ok, figs

    def fit(agent, X, Y, *args, weights=None, **kw):
        got.append(None if weights is None else np.asarray(weights))
        return 0.0

    monkeypatch.setattr(dagger, "rollout", rollout)
    monkeypatch.setattr(dagger, "fit", lambda agent, X, Y, steps, batch, rng, lr, sched, w=None,
                        loss="mse": fit(agent, X, Y, weights=w))
    assert dagger.main(["--scheme", "nocom", "--iterations", "1", "--episodes", "3",
                        "--val-episodes", "1", "--hidden", "8", "--fail-weight", "5",
                        "--run-dir", str(tmp_path / "fw")]) == 0
    T, N = load_task("transport").control.steps, 2
    w0, w1 = got
    assert w0.shape == (T * 3 * N,) and np.all(w0 == 1.0)          # round 0: the teacher's
    r1 = w1[T * 3 * N:].reshape(T, 3, N)                            # round 1: [step][world][agent]
    assert np.all(r1[:, 0] == 5.0) and np.all(r1[:, 1:] == 1.0)
    assert dagger.main(["--iterations", "0", "--episodes", "1", "--fail-weight", "0",
                        "--run-dir", str(tmp_path / "bad")]) == 2


def test_l1_fit_takes_the_labels_median_where_mse_takes_their_mean():
    """One input, labels +1 in 70 % of the rows and -1 in 30 %: the squared error's fit is their
    mean (0.4), the absolute error's their median (+1): the stall an MSE fit makes between two
    opposite turns on the spot (docs/training.md) is what --loss l1 is for."""
    from types import SimpleNamespace

    import torch
    X = np.zeros((1000, 1), np.float32)
    Y = np.zeros((1000, 3), np.float32)
    Y[:700, 1], Y[700:, 1] = 1.0, -1.0
    got = {}
    for loss in ("mse", "l1"):
        torch.manual_seed(0)
        agent = SimpleNamespace(actor=torch.nn.Linear(1, 3))
        dagger.fit(agent, X, Y, 1500, 256, np.random.default_rng(0), 0.01, "cos", loss=loss)
        with torch.no_grad():
            got[loss] = float(agent.actor(torch.zeros(1, 1))[0, 1])
    assert got["mse"] == pytest.approx(0.4, abs=0.08)
    assert got["l1"] == pytest.approx(1.0, abs=0.08)
    with pytest.raises(ValueError, match="loss"):
        dagger.fit(agent, X, Y, 1, 8, np.random.default_rng(0), 0.01, loss="huber")


def test_a_checkpoint_from_before_the_loss_option_resumes_as_mse(tmp_path, monkeypatch):
    """A round checkpoint whose arguments lack --loss (written before it existed) resumes with
    the default (mse) and is refused with --loss l1."""
    import torch
    args = ["--scheme", "ours", "--iterations", "1", "--episodes", "2", "--val-episodes", "1",
            "--fit-steps", "3", "--batch", "32", "--hidden", "8"]
    real_fit = dagger.fit
    rd = tmp_path / "old"
    _stop_in_round_1(monkeypatch, args, rd, [])
    monkeypatch.setattr(dagger, "fit", real_fit)
    path = rd / dagger.CHECKPOINT
    st = torch.load(path, weights_only=False)
    del st["args"]["loss"]
    torch.save(st, path)
    assert dagger.main(args + ["--loss", "l1", "--run-dir", str(rd)]) == 2
    assert dagger.main(args + ["--run-dir", str(rd)]) == 0
    assert yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())["training"][
        "fit_loss"] == "mse"
