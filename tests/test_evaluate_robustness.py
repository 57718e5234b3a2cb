"""`etcc evaluate --robustness` (issues 10 and 11), the provenance labels and the paper-preset
row: the off-nominal factors reach the pymunk world (payload mass, moment and floor-friction
limits read back from the bodies and joints, against the task files' nominal values), the
conditions are the issues' and are named by what the physics got, the table is written and
merged into an existing report without touching the rest; DAgger policies are labelled as such.
Toy sizes: a smoke policy (2 training episodes), 2 trials."""
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

torch = pytest.importorskip("torch")
pymunk = pytest.importorskip("pymunk")

from etcc_agent.core.task import load_task  # noqa: E402
from etcc_tools import cli  # noqa: E402
from etcc_training import evaluate as ev  # noqa: E402
from etcc_training.envs import make_env  # noqa: E402
from test_cli import one_line_error  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

#: The conditions as the issues state them: (task, N, payload word, field, factor).
ISSUE_CONDITIONS = [("transport", 2, "payload", "mass", 0.7),
                    ("transport", 2, "payload", "mass", 1.3),
                    ("transport", 2, "floor", "friction", 0.6),
                    ("transport", 2, "floor", "friction", 1.3),
                    ("rotation", 3, "bar", "mass", 1.3), ("rotation", 3, "floor", "friction", 0.6),
                    ("rotation", 3, "floor", "friction", 1.25)]


def yaml_payload(task_name: str) -> dict:
    return yaml.safe_load((ROOT / "config" / "tasks" / f"{task_name}.yaml").read_text())["payload"]


def world_of(env):
    """The first pymunk world behind ``make_env``'s object (either backend)."""
    inner = getattr(env, "env", env)
    return inner.worlds[0]


def physics_readback(world) -> dict:
    """Mass and moment of the payload body and the friction limits of its ground joints."""
    body = world.payload
    lims = {type(c).__name__: c.max_force for c in world.space.constraints
            if {c.a, c.b} == {body, world.probe}}
    return {"mass": body.mass, "moment": body.moment, "gear": lims["GearJoint"],
            "pivot": lims.get("PivotJoint")}


def parse_label(label: str):
    """``payload mass x1.3`` -> ("mass", 1.3); ``floor friction x0.6`` -> ("friction", 0.6)."""
    m = re.fullmatch(r"(payload|bar|floor) (mass|friction) x([0-9.]+)", label)
    assert m, label
    return m.group(1), m.group(2), float(m.group(3))


def test_the_conditions_are_the_issues_and_named_by_what_they_scale():
    got = []
    for t, spec in ev.ROBUSTNESS.items():
        n = spec["n"] or load_task(t).team.n_default
        for field, factor in spec["conditions"]:
            word, what, x = parse_label(ev.condition_label(t, field, factor))
            got.append((t, n, word, what, x))
            assert x == factor
    assert sorted(got) == sorted(ISSUE_CONDITIONS)
    assert ev.ROBUSTNESS["transport"]["target"] == 0.90
    assert ev.ROBUSTNESS["rotation"]["target"] == 0.85
    with pytest.raises(ValueError):
        ev.condition_label("transport", "contact_friction", 1.1)


@pytest.mark.parametrize("task_name, n, word, what, factor", ISSUE_CONDITIONS)
def test_each_factor_reaches_the_physics(task_name, n, word, what, factor):
    nominal = yaml_payload(task_name)
    g = yaml.safe_load((ROOT / "config" / "tasks" / f"{task_name}.yaml").read_text())[
        "physics"]["gravity"]
    task = load_task(task_name)
    field = "mass" if what == "mass" else "ground_friction"
    env0 = make_env(task, n, 1, "ours")
    env = make_env(ev.scaled_task(task, field, factor), n, 1, "ours")
    env0.reset([ev.EVAL_SEED_BASE])
    env.reset([ev.EVAL_SEED_BASE])
    p0, p = physics_readback(world_of(env0)), physics_readback(world_of(env))
    m_x, mu_x = (factor, 1.0) if what == "mass" else (1.0, factor)
    assert p["mass"] == pytest.approx(nominal["mass"] * m_x, rel=1e-9)
    assert p["moment"] == pytest.approx(nominal["moment"] * m_x, rel=1e-9)
    # friction limits mu m g (linear) and mu m g r_eff (torsional), r_eff as in the nominal world
    assert p["gear"] == pytest.approx(p0["gear"] * m_x * mu_x, rel=1e-9)
    if nominal.get("pin") is None:
        assert p["pivot"] == pytest.approx(nominal["ground_friction"] * mu_x * nominal["mass"]
                                           * m_x * g, rel=1e-9)
    # the same world seed gives the same start: only the payload differs
    s0, s = env0.state(), env.state()
    for k in ("payload_pos", "agent_pos", "goal_pos"):
        assert s[k] == pytest.approx(s0[k])


def test_a_heavier_payload_moves_less_under_the_same_push():
    """Behaviour, not only parameters: the scripted pushes of one seed move a x1.3 payload less
    far than the nominal one (transport, both agents driving forward the same way)."""
    task = load_task("transport")
    moved = {}
    for factor in (1.0, 1.3):
        env = make_env(ev.scaled_task(task, "mass", factor), 2, 8, "nocom")
        env.reset([ev.EVAL_SEED_BASE + b for b in range(8)])
        p0 = env.state()["payload_pos"].copy()
        a = make_pushes(env, task)
        for _ in range(60):
            env.step(a(env.state()))
        moved[factor] = float(abs(env.state()["payload_pos"] - p0).sum())
    assert moved[1.3] < moved[1.0]


def make_pushes(env, task):
    """Steer each agent at the payload's centroid and drive at full speed."""
    import numpy as np

    def act(st):
        d = st["payload_pos"][:, None, :] - st["agent_pos"]
        head = np.arctan2(d[..., 1], d[..., 0]) - st["agent_yaw"]
        head = (head + np.pi) % (2 * np.pi) - np.pi
        u = np.zeros(d.shape[:2] + (3,))
        u[..., 0] = task.agent.v_max * np.clip(np.cos(head), 0, 1)
        u[..., 1] = np.clip(3 * head, -task.agent.w_max, task.agent.w_max)
        u[..., 2] = -1.0
        return u
    return act


# ----------------------------------------------------------------------------------------------
# the command: written, merged, rows named by what ran
# ----------------------------------------------------------------------------------------------
@pytest.fixture
def project(tmp_path, smoke_policy, monkeypatch):
    """policies/transport_ours and transport_nocom (the smoke actor) in a fresh folder."""
    for s in ("ours", "nocom"):
        d = tmp_path / "policies" / f"transport_{s}"
        shutil.copytree(smoke_policy, d)
        man = yaml.safe_load((d / "manifest.yaml").read_text())
        man["scheme"] = s
        (d / "manifest.yaml").write_text(yaml.safe_dump(man))
    monkeypatch.chdir(tmp_path)
    return tmp_path


def evaluate(capsys, *argv):
    rc = cli.main(["evaluate", *[str(a) for a in argv]])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def section(md: str, title: str) -> str:
    i = md.index(title)
    j = md.find("\n## ", i + 1)
    return md[i: j if j > 0 else len(md)]


def test_robustness_only_merges_into_the_report_and_names_rows_by_the_physics(
        project, capsys, monkeypatch):
    rc, _, err = evaluate(capsys, "--tasks", "transport", "--trials", "2", "--out", "rep",
                          "--runs", project, "--variants")
    assert rc == 0, err
    md0 = (project / "rep" / "evaluation.md").read_text()
    rep0 = json.loads((project / "rep" / "evaluation.json").read_text())
    assert "## Robustness" not in md0

    seen = []                       # what each job's world really got
    real = ev.make_env

    def spy(task, n, B, scheme):
        env = real(task, n, B, scheme)
        p = physics_readback(world_of(env))
        seen.append((scheme, n, p["mass"], p["gear"]))
        return env
    monkeypatch.setattr(ev, "make_env", spy)
    rc, out, err = evaluate(capsys, "--robustness-only", "--merge", "--force", "--tasks",
                            "transport", "--trials", "2", "--out", "rep")
    assert rc == 0, err
    rep = json.loads((project / "rep" / "evaluation.json").read_text())
    md = (project / "rep" / "evaluation.md").read_text()
    # the rest of the report is the first run's
    assert rep["transport"] == rep0["transport"] and rep["command"] == rep0["command"]
    assert section(md, "## Transport") == section(md0, "## Transport")
    rob = rep["robustness"]["transport"]
    assert rob["n"] == 2 and rob["trials"] == 2 and "--robustness-only" in rob["command"]
    conds = list(rob["conditions"])
    assert len(conds) == 4 and len(seen) == 4 * 2           # conditions x (ours, nocom)
    nominal = yaml_payload("transport")
    gear0 = physics_readback(world_of(real(load_task("transport"), 2, 1, "ours")))["gear"]
    for k, label in enumerate(conds):                       # jobs run in the table's order
        _, what, x = parse_label(label)
        m_x, mu_x = (x, 1.0) if what == "mass" else (1.0, x)
        for scheme, n, mass, gear in seen[2 * k: 2 * k + 2]:
            assert n == 2 and mass == pytest.approx(nominal["mass"] * m_x)
            assert gear == pytest.approx(gear0 * m_x * mu_x)
        assert {s for s, *_ in seen[2 * k: 2 * k + 2]} == {"ours", "nocom"}
        assert set(rob["conditions"][label]["results"]) == {"ours", "nocom"}
        assert rob["conditions"][label]["results"]["ours"]["success"]["n_total"] == 2
    rows = section(md, "## Robustness")
    for label in conds:
        assert f"| transport | 2 | {label} | ours |" in rows and f"| {label} | nocom |" in rows
    assert "| transport | 2 | nominal | ours |" in rows
    assert "Ours >= 90 % with payload mass x1.3" in section(md, "## Targets")
    assert "[8/8] robustness transport nocom N=2 floor friction x1.3" in out
    assert "transport_robustness.png" in rep["figures"]
    assert set(rep0["figures"]) <= set(rep["figures"])
    assert (project / "rep" / "transport_robustness.png").stat().st_size > 1000


def test_the_robustness_figure_draws_each_rate():
    import math

    from etcc_sim.figures import robustness
    fig = robustness(["nominal", "mass x1.3"], {"ours": [0.9, 0.5], "nocom": [0.6, math.nan]},
                     target=0.85)
    heights = sorted(round(p.get_height(), 6) for p in fig.axes[0].patches)
    assert heights == [0.0, 50.0, 60.0, 90.0]              # NaN: an empty bar
    assert any(abs(ln.get_ydata()[0] - 85.0) < 1e-9 for ln in fig.axes[0].lines)


def test_robustness_alone_or_beside_the_main_table(project, capsys):
    rc, _, err = evaluate(capsys, "--robustness-only", "--tasks", "transport", "--trials", "1",
                          "--out", "rob")
    assert rc == 0, err
    md = (project / "rob" / "evaluation.md").read_text()
    assert "## Robustness" in md and "## Transport" not in md
    rc, _, err = evaluate(capsys, "--robustness", "--tasks", "transport", "--trials", "1",
                          "--out", "both", "--variants")
    assert rc == 0, err
    rep = json.loads((project / "both" / "evaluation.json").read_text())
    assert set(rep["transport"]) == {"ours", "nocom"} and len(
        rep["robustness"]["transport"]["conditions"]) == 4
    md = (project / "both" / "evaluation.md").read_text()
    assert "## Transport" in md and "## Robustness" in md
    rc, _, err = evaluate(capsys, "--robustness-only", "--update-manifests", "--trials", "1")
    one_line_error(rc, err, "--robustness-only", "--update-manifests", code=2)


# ----------------------------------------------------------------------------------------------
# labels and the paper-preset row
# ----------------------------------------------------------------------------------------------
def test_a_dagger_policy_is_labelled_dagger_with_its_teacher_and_net(tmp_path):
    rd = tmp_path / "dag"
    p = subprocess.run([sys.executable, "-m", "etcc_training.dagger", "--task", "transport",
                        "--scheme", "ours", "--iterations", "0", "--episodes", "1",
                        "--val-episodes", "1", "--fit-steps", "1", "--batch", "8", "--hidden",
                        "8", "--layers", "3", "--run-dir", str(rd)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    man = yaml.safe_load((rd / "policy" / "manifest.yaml").read_text())
    assert man["training"]["method"] == "dagger"
    assert ev.variant_label(man) == "dagger (teacher TransportTeacher), obs ego, 3x8"
    # a MADDPG manifest keeps its preset / guide label
    maddpg = {"observation": {"name": "world"}, "network": {"hidden": [64] * 4},
              "training": {"preset": "paper", "config": {"guide": "pusher", "guide_fraction": 0}}}
    assert ev.variant_label(maddpg) == "paper, obs world, no guide"
    # a fine-tune names the policy it started from (its run dir, without the trailing policy/)
    maddpg["training"]["config"]["init_actor"] = "policies/sweeps/tr_dag/transport_ours_s1/policy"
    assert ev.variant_label(maddpg) == ("paper, obs world, no guide, fine-tuned from "
                                        "tr_dag/transport_ours_s1")


def summary(success: float, E: float, C: float, M: int = 100) -> dict:
    import numpy as np
    k = int(round(success * M))
    return ev._summ({"E": np.full(M, E), "E_deg": np.full(M, E), "C": np.full(M, C),
                     "success": np.r_[np.ones(k), np.zeros(M - k)],
                     "P": np.r_[np.full(k, 5.0), np.full(M - k, np.nan)], "R_c": np.ones(M),
                     "messages": np.zeros(M)})


def test_paper_preset_row_and_robustness_targets_in_the_report(tmp_path):
    rep = {"command": "etcc evaluate (test)", "time": "t", "git_commit": "g",
           "policies": "policies", "trials": {"transport": 100, "rotation": 100},
           "trained": {"transport_ours": 10},
           "transport": {"ours": summary(0.5, 0.2, 500)},
           "rotation": {"ours": {"3": summary(0.9, 4.0, 1800)}},
           "variants": {"transport_ours_paper": {
               "task": "transport", "scheme": "ours", "variant": "paper, obs world, no guide",
               "episodes": 9482, "wall_min": 75.3, "summary": summary(0.03, 0.53, 0)},
               "transport_ours_dagger_paperish": {
               "task": "transport", "scheme": "ours", "method": "dagger", "preset": "paper",
               "variant": "dagger (teacher T), obs ego, 4x256", "episodes": 1, "wall_min": 1,
               "summary": summary(0.5, 0.2, 500)}},
           "robustness": {
               "transport": {"n": 2, "trials": 100, "target": 0.9, "command": "c", "time": "t",
                             "git_commit": "g", "actors": {}, "conditions": {
                                 "payload mass x1.3": {"field": "mass", "factor": 1.3, "results": {
                                     "ours": summary(0.95, 0.04, 150)}},
                                 "floor friction x0.6": {"field": "ground_friction",
                                                         "factor": 0.6, "results": {
                                     "ours": summary(0.80, 0.1, 150)}}}}},
           "figures": []}
    md = ev.write_report(rep, tmp_path).read_text()
    tr = section(md, "## Transport")
    assert ("| ours, paper preset (`variants/transport_ours_paper`) | 9482 | 0.530 | 0 | 0.030 |"
            in tr)
    assert "dagger_paperish" not in tr                      # DAgger is never the paper preset
    assert "No rotation policy trained with `etcc train --preset paper`" in section(
        md, "## Rotation")
    rows = section(md, "## Robustness")
    assert "| payload mass x1.3 | ours | 0.950 | 0.040 m | 150 |" in rows
    assert ">= 90 %: met |" in rows and ">= 90 %: missed by 10.0 points |" in rows
    assert "| transport | 2 | nominal | ours | 0.500 |" in rows
    tg = section(md, "## Targets")
    assert "transport N=2 Ours >= 90 % with floor friction x0.6: 80.0 % -> missed by 10.0" in tg
