"""Task files: the shipped YAMLs carry the paper's values; every bad value fails naming file+key."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from etcc_agent.core.task import (
    TaskError,
    load_task,
    mean_distance_from_centroid,
    task_dirs,
    task_path,
)

ROOT = Path(__file__).resolve().parents[1]


def test_paths_resolve_to_repo_files():
    assert task_path("transport") == ROOT / "config/tasks/transport.yaml"
    assert task_path("rotation") == ROOT / "config/tasks/rotation.yaml"
    assert ROOT / "config/tasks" in task_dirs()
    with pytest.raises(TaskError, match="not found"):
        task_path("no_such_task")


def test_env_dir_takes_precedence(tmp_path, monkeypatch):
    src = (ROOT / "config/tasks/rotation.yaml").read_text()
    (tmp_path / "rotation.yaml").write_text(src.replace("steps: 200", "steps: 7"))
    monkeypatch.setenv("ETCC_TASK_DIR", str(tmp_path))
    assert load_task("rotation").control.steps == 7


def test_transport_values_from_paper():
    t = load_task("transport")
    assert (t.control.dT, t.control.dt, t.control.k, t.control.steps) == (0.1, 0.05, 0.5, 150)
    assert t.control.rounds == 2
    assert (t.team.n_default, t.team.K) == (2, 1)
    assert (t.agent.radius, t.agent.mass, t.agent.moment) == (0.10, 1.1, 5.3)
    assert (t.agent.v_max, t.agent.w_max) == (0.4, 2.0)
    assert (t.payload.mass, t.payload.moment) == (10.0, 0.06)
    v = t.payload.vertices_array
    sides = sorted(np.linalg.norm(v - np.roll(v, -1, 0), axis=1))
    assert np.allclose(sides, [0.4, 1.0, 1.0])
    assert np.allclose(v.mean(0), 0.0, atol=1e-12)          # centroid at the body origin
    assert np.argmax(v[:, 0]) == np.argmax(np.linalg.norm(v, axis=1))  # apex on +x
    assert t.spawn.payload_pos.region == ((2.0, 3.0), (2.0, 3.0))
    assert t.goal.pos.region == ((2.0, 3.0), (2.0, 3.0)) and not t.goal.track_yaw
    assert t.success.position_tol == 0.1
    assert not t.randomization.enabled


def test_rotation_values_from_paper():
    t = load_task("rotation")
    assert (t.control.dT, t.control.dt, t.control.k, t.control.steps) == (0.1, 0.02, 0.2, 200)
    assert t.control.rounds == 5
    assert (t.team.n_default, t.team.n_min, t.team.n_max, t.team.K) == (5, 3, 8, 2)
    assert (t.agent.v_max, t.agent.w_max) == (0.2, 2.0)
    assert (t.payload.mass, t.payload.moment, t.payload.pin) == (20.0, 7.3, (2.0, 2.0))
    L, W = t.payload.dims
    # the bar's size is consistent with m and I (I = m (L^2 + W^2) / 12)
    assert math.isclose(t.payload.mass * (L * L + W * W) / 12, 7.3, rel_tol=5e-3)
    assert t.spawn.payload_yaw.values == pytest.approx((0.4 * math.pi, 0.6 * math.pi))
    assert t.goal.yaw.values == (0.0, math.pi) and t.goal.yaw.probs == (0.5, 0.5)
    # the goal is the bar's axis (issue 11): yaw 0 = pi, success within 10 deg of either end
    assert t.goal.yaw_symmetry == 2 and t.success.yaw_symmetry == 2 and t.yaw_symmetry == 2
    assert t.spawn.agent_pos.spots == ((1.35, 1.0), (1.35, 3.0))
    assert (t.reward.lambda1, t.reward.lambda2, t.reward.delta) == (0.02, 0.1, 1.2)
    assert t.success.yaw_tol == pytest.approx(math.radians(10))
    # r_eff of a thin bar ~ L / 4
    assert t.payload.friction_radius == pytest.approx(L / 4, rel=0.02)


def test_mean_distance_of_square():
    sq = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
    # exact: (sqrt(2) + asinh(1)) / 6 = 0.38260
    assert mean_distance_from_centroid(sq) == pytest.approx(0.38260, abs=2e-4)


def _write(tmp_path, mutate, base="rotation"):
    raw = yaml.safe_load((ROOT / f"config/tasks/{base}.yaml").read_text())
    mutate(raw)
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(raw))
    return p


def _set(path, value):
    def m(raw):
        d = raw
        keys = path.split(".")
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return m


def _del(path):
    def m(raw):
        d = raw
        keys = path.split(".")
        for k in keys[:-1]:
            d = d[k]
        del d[keys[-1]]
    return m


@pytest.mark.parametrize("mutate,key,msg", [
    (_del("agents.radius"), "agents.radius", "missing key"),
    (_del("control"), "control", "missing key"),
    (_set("agents.radius", -0.1), "agents.radius", "positive"),
    (_set("agents.radius", "big"), "agents.radius", "expected a number"),
    (_set("agents.mass", float("nan")), "agents.mass", "finite"),
    (_set("payload.moment", float("inf")), "payload.moment", "finite"),
    (_set("control.dt", 0.03), "control.dt", "integer multiple"),
    (_set("agents.K", 3), "agents.K", "K=3"),
    (_set("agents.n_range", [8, 3]), "agents.n_range", "lo <= hi"),
    (_set("agents.n_default", 9), "agents.n_default", "outside n_range"),
    (_set("control.steps", 2.5), "control.steps", "integer"),
    (_set("control.bogus", 1), "control.bogus", "unknown key"),
    (_set("spawn.payload_yaw", {"uniform": ["0.4pie", 1]}), "spawn.payload_yaw.uniform[0]",
     "angle"),
    (_set("goal.yaw", {"choice": [0, 1], "p": [0.7, 0.7]}), "goal.yaw.p", "sum to 1"),
    (_set("payload.shape", {"type": "circle"}), "payload.shape.type", "triangle, box or polygon"),
    (_set("payload.pin", [2.0, 2.5]), "spawn.payload_pos", "pin"),
    (_set("goal.track_yaw", "yes"), "goal.track_yaw", "true or false"),
    (_set("goal.yaw_symmetry", 3), "goal.yaw_symmetry",
     "expected 1 (the goal yaw is a direction) or 2"),
    (_set("goal.yaw_symmetry", "axis"), "goal.yaw_symmetry", "got 'axis'"),
    (_set("goal.yaw_symmetry", True), "goal.yaw_symmetry", "expected 1"),
    (_set("success.yaw_tol_deg", 120.0), "success.yaw_tol_deg", "exceeds the largest yaw error 90"),
    (_set("randomization.mass_scale", [0, 1]), "randomization.mass_scale[0]", "positive"),
])
def test_bad_values_name_file_and_key(tmp_path, mutate, key, msg):
    p = _write(tmp_path, mutate)
    with pytest.raises(TaskError) as ei:
        load_task(p)
    text = str(ei.value)
    assert str(p) in text and f": {key}:" in text and msg in text, text


def test_triangle_inequality_and_unreadable(tmp_path):
    p = _write(tmp_path, _set("payload.shape", {"type": "triangle", "sides": [1, 1, 3]}),
               base="transport")
    with pytest.raises(TaskError, match="triangle inequality"):
        load_task(p)
    q = tmp_path / "broken.yaml"
    q.write_text("name: [unclosed\n")
    with pytest.raises(TaskError, match="not valid YAML"):
        load_task(q)
    with pytest.raises(TaskError, match="not found"):
        load_task(tmp_path / "missing.yaml")


def test_angles_in_pi_units(tmp_path):
    p = _write(tmp_path, _set("spawn.payload_yaw", {"uniform": ["-pi/2", "0.25pi"]}))
    t = load_task(p)
    assert t.spawn.payload_yaw.values == pytest.approx((-math.pi / 2, math.pi / 4))


def test_yaw_symmetry_reading(tmp_path):
    """The default reading (2) reports the axis (always 0) and judges the error to the nearer
    end; the named option 1 is the directional reading (0 or pi drawn and told)."""
    axis = load_task("rotation")
    one = load_task(_write(tmp_path, _set("goal.yaw_symmetry", 1)))
    assert one.goal.yaw_symmetry == 1 and one.success.yaw_symmetry == 1
    assert axis.with_yaw_symmetry(1).goal == one.goal
    assert axis.with_yaw_symmetry(1).success == one.success
    rng_a, rng_b = np.random.default_rng(3), np.random.default_rng(3)
    drawn_a = [axis.goal.sample_yaw(rng_a) for _ in range(200)]
    drawn_b = [one.goal.sample_yaw(rng_b) for _ in range(200)]
    assert set(drawn_a) == {0.0}                              # one axis, whichever end is drawn
    assert set(drawn_b) == {0.0, math.pi}                     # the directional draw is kept
    assert rng_a.random() == rng_b.random()                   # same draws: same episodes
    # yaw 170 deg: 10 deg from the axis's far end (success), 170 deg from the told 0 (failure)
    e = np.array([0.0, 0.0, math.radians(170)])
    assert axis.success.check(e) and not one.success.check(e)
    assert math.degrees(axis.yaw_error(math.radians(170), 0.0)) == pytest.approx(-10)
    assert math.degrees(one.yaw_error(math.radians(170), 0.0)) == pytest.approx(170)
    np.testing.assert_allclose(axis.error([2, 2], math.radians(95), [2, 2], math.pi),
                               [0, 0, math.radians(-85)], atol=1e-12)
    assert load_task("transport").goal.yaw_symmetry == 1      # the key is optional (default 1)
    p = _write(tmp_path, _set("goal.yaw_symmetry", 2), base="transport")
    with pytest.raises(TaskError, match="goal.yaw_symmetry: needs goal.track_yaw: true"):
        load_task(p)
    with pytest.raises(ValueError, match="yaw_symmetry"):
        axis.with_yaw_symmetry(3)


def test_tasks_are_frozen():
    t = load_task("rotation")
    with pytest.raises(Exception):
        t.control.dT = 0.2  # type: ignore[misc]
    assert t.with_randomization(True).randomization.enabled and not t.randomization.enabled
