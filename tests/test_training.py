"""Training smoke test: the MADDPG loop runs on both tasks, checkpoints and resumes from the same
episode, writes its CSV, and its export loads with the torch-free core.policy (agreeing with the
torch actor to 1e-5). Tiny sizes (preset ``smoke``): a few seconds on one core."""
import csv
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("pymunk")

from etcc_agent.core.observation import OBS_LAYOUT  # noqa: E402
from etcc_agent.core.policy import PolicyError, load_policy  # noqa: E402
from etcc_training.config import ConfigError, make_config, parse_set  # noqa: E402
from etcc_training.train import CSV_FIELDS, train  # noqa: E402


@pytest.fixture(autouse=True)
def _one_thread():
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


def _rows(run):
    with open(run / "progress.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_train_checkpoint_resume_export(tmp_path):
    run = tmp_path / "transport_ours"
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "ours", "episodes": 4})
    s1 = train(cfg, run, command="test")
    assert s1["episodes"] == 4 and s1["gradient_updates"] > 0
    rows = _rows(run)
    assert [int(r["episode"]) for r in rows] == [0, 1, 2, 3]
    assert set(rows[0]) == set(CSV_FIELDS)
    for r in rows:
        assert float(r["reward1"]) < 0 and 0 <= float(r["comm_rate"]) <= 1
    ck = torch.load(run / "checkpoint.pt", weights_only=False)
    assert ck["episode"] == 4 and ck["replay"]["size"] == 4 * 150

    # resume: continues at episode 4 with the same replay and counters
    cfg2 = make_config(base=cfg.to_dict(), overrides={"episodes": 8})
    s2 = train(cfg2, run, resume=True, command="test resume")
    assert s2["episodes"] == 8 and s2["gradient_updates"] > s1["gradient_updates"]
    assert [int(r["episode"]) for r in _rows(run)] == list(range(8))
    assert torch.load(run / "checkpoint.pt", weights_only=False)["replay"]["size"] == 8 * 150

    # what progress.csv reports, recomputed from the stored transitions (replay row
    # (episode // B) * T * B + t * B + episode % B holds world episode % B at step t; world
    # layout, so o_i[0:3] is the goal error e of the state after the step)
    B, T = cfg.n_envs, 150
    nxt = ck["replay"]["nxt"]
    for ep, r in enumerate(rows):
        at = [(ep // B) * T * B + t * B + ep % B for t in range(T)]
        e = nxt[at, 0, :3].astype(float)
        # reward1 = sum_k -||e(k)||_2 (the paper's first reward term), error = ||e_xy(T)||
        assert float(r["reward1"]) == pytest.approx(-np.linalg.norm(e, axis=1).sum(), abs=2e-3)
        assert float(r["error"]) == pytest.approx(np.linalg.norm(e[-1, :2]), abs=1e-4)
        # Eq. (com) at N = 2, K = 1: both directed links are available every step (300 in
        # all), comm_rate = links / 300 and C = links * dT/dt = 600 * comm_rate
        assert float(r["C"]) == pytest.approx(600 * float(r["comm_rate"]), abs=0.6)
        assert int(r["success"]) == (np.linalg.norm(e[-1, :2]) <= 0.1)

    # export -> numpy policy agrees with the torch actor
    pol = load_policy(run / "policy")
    man = pol.manifest
    assert man["task"] == "transport" and man["scheme"] == "ours"
    assert man["n_agents_trained"] == 2 and man["K_trained"] == 1
    assert man["training"]["episodes"] == 8
    assert tuple(man["observation"]["layout"]) == OBS_LAYOUT
    from etcc_training.maddpg import Actor
    actor = Actor(cfg.hidden, cfg.layers)
    actor.load_state_dict(torch.load(run / "checkpoint.pt", weights_only=False)["agent"]["actor"])
    obs = np.random.default_rng(0).normal(2.0, 1.5, (64, 3, 12)).astype(np.float32)
    with torch.no_grad():
        ref = actor(torch.as_tensor(obs)).numpy() * pol.action_scale
    np.testing.assert_allclose(pol.act(obs), ref, atol=1e-5)
    # one agent's observation alone gives that agent's action (decentralised execution)
    np.testing.assert_allclose(pol.act(obs[5, 2]), ref[5, 2], atol=1e-5)
    # the action scale is the task's (transport: v_max 0.4 m/s); tanh bounds it
    assert pol.action_scale[0] == pytest.approx(0.4)
    assert np.all(np.abs(pol.act(obs)[..., 0]) <= 0.4 + 1e-6)


def test_rotation_runs(tmp_path):
    cfg = make_config("smoke", overrides={"task": "rotation", "scheme": "etc", "episodes": 2})
    s = train(cfg, tmp_path / "r", command="test")
    assert s["episodes"] == 2
    pol = load_policy(tmp_path / "r" / "policy")
    assert pol.manifest["n_agents_trained"] == 5
    # a policy trained at N=5 acts for any N: agent i's action is a function of o_i alone
    obs = np.random.default_rng(2).normal(0.0, 1.0, (8, 12)).astype(np.float32)
    for n in (3, 8):
        a = pol.act(obs[:n])
        assert a.shape == (n, 3)
        np.testing.assert_allclose(a, [pol.act(o) for o in obs[:n]], atol=1e-6)
    assert not np.allclose(pol.act(obs[0]), pol.act(obs[1]))       # and it reads o_i


class _ScriptedEnv:
    """Rotation, N = 3, two worlds with hand-built link and error histories (T = 200):
    world 0: links 0-1, 1-2 for k < 100 (connected), 0-1 alone for 100 <= k < 150, none after;
    yaw error 1.0 rad for k < 120, then 0.05 rad. World 1: no link ever, yaw error 1.0 rad."""

    def __init__(self, B):
        self.B, self.t = B, 0

    def _info(self):
        g = np.zeros((self.B, 3, 3), bool)
        if self.t < 150:
            g[0, 0, 1] = g[0, 1, 0] = True
        if self.t < 100:
            g[0, 1, 2] = g[0, 2, 1] = True
        e = np.zeros((self.B, 3))
        e[:, 2] = 1.0
        if self.t >= 120:
            e[0, 2] = 0.05
        return {"gamma": g, "e": e, "goal_pos": np.zeros((self.B, 2)), "goal_yaw": np.zeros(self.B)}

    def reset(self, seeds):
        self.t = 0
        return np.zeros((self.B, 3, 12), np.float32)

    def state(self):
        return self._info()

    def step(self, a):
        info = self._info()
        self.t += 1
        return np.zeros((self.B, 3, 12), np.float32), np.zeros((self.B, 3)), info


@pytest.mark.parametrize("scheme, rounds", [("ours", 5), ("etc", 1)])
def test_evaluate_metrics_from_the_paper_definitions(monkeypatch, scheme, rounds):
    """evaluate.run_trials' C, R_c, P, messages, success and E on the scripted histories above,
    each computed by hand from the paper's definitions (rotation: dT = 0.1 s, dT/dt = 5)."""
    from etcc_agent.core.task import load_task
    from etcc_training import evaluate
    monkeypatch.setattr(evaluate, "make_env", lambda task, n, B, scheme: _ScriptedEnv(B))

    class Zero:
        def act(self, obs, gp, gy):
            return np.zeros(obs.shape[:-1] + (3,), np.float32)

    r, _ = evaluate.run_trials(load_task("rotation"), Zero(), scheme, 3, 2, batch=2)
    # Eq. (com): (100 steps x 4 directed links + 50 x 2) x dT/dt = 500 x 5, whatever the scheme
    np.testing.assert_array_equal(r["C"], [2500, 0])
    # messages sent: 500 directed links x the scheme's rounds (ours 5, etc 1)
    np.testing.assert_array_equal(r["messages"], [500 * rounds, 0])
    # R_c = (1/N) sum_i sum_k beta(k) / sum_k b_i(k): beta = 100, b = (150, 150, 100)
    np.testing.assert_allclose(r["R_c"], [(100 / 150 + 100 / 150 + 100 / 100) / 3, 0.0])
    # P: within 10 deg from sample k = 120 on, at time dT + 120 dT = 12.1 s; world 1 never
    assert r["P"][0] == pytest.approx(12.1) and np.isnan(r["P"][1])
    np.testing.assert_array_equal(r["success"], [1.0, 0.0])
    np.testing.assert_allclose(r["E"], [0.05, 1.0])
    np.testing.assert_allclose(r["E_deg"], np.degrees([0.05, 1.0]))


def test_policy_errors(tmp_path):
    cfg = make_config("smoke", overrides={"task": "transport", "scheme": "nocom", "episodes": 2,
                                          "checkpoint_replay": False})
    train(cfg, tmp_path / "run", command="test")
    src = tmp_path / "run" / "policy"
    import shutil

    import yaml

    def fresh(name):
        d = tmp_path / name
        shutil.copytree(src, d)
        return d

    d = fresh("missing")
    (d / "actor.npz").unlink()
    with pytest.raises(PolicyError, match="actor.npz: missing file"):
        load_policy(d)
    with pytest.raises(PolicyError, match="missing file"):
        load_policy(tmp_path / "nowhere")

    d = fresh("trunc")
    data = (d / "actor.npz").read_bytes()
    (d / "actor.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(PolicyError, match="actor.npz: truncated or corrupt"):
        load_policy(d)

    d = fresh("shape")
    man = yaml.safe_load((d / "manifest.yaml").read_text())
    man["network"]["hidden"] = [32] * 4
    (d / "manifest.yaml").write_text(yaml.safe_dump(man))
    with pytest.raises(PolicyError, match="W0 has shape"):
        load_policy(d)

    d = fresh("layout")
    man = yaml.safe_load((d / "manifest.yaml").read_text())
    lay = man["observation"]["layout"]
    lay[0], lay[1] = lay[1], lay[0]
    (d / "manifest.yaml").write_text(yaml.safe_dump(man))
    with pytest.raises(PolicyError, match="manifest.yaml: observation.layout"):
        load_policy(d)

    d = fresh("nan")
    with np.load(d / "actor.npz") as z:
        arr = {k: z[k].copy() for k in z.files}
    arr["W2"][0, 0] = np.nan
    np.savez(d / "actor.npz", **arr)
    with pytest.raises(PolicyError, match="W2 holds non-finite"):
        load_policy(d)


def test_config_overrides():
    assert parse_set(["lr_actor=0.0003", "obs_norm=false", "scheme=full"]) == {
        "lr_actor": 3e-4, "obs_norm": False, "scheme": "full"}
    assert make_config("fast", overrides=parse_set(["lr_actor=3e-4"])).lr_actor == 3e-4
    cfg = make_config("paper", overrides=parse_set(["batch_size=128"]))
    assert cfg.batch_size == 128 and cfg.gamma == 0.99 and cfg.hidden == 64 and cfg.layers == 4
    assert make_config("paper").batch_size == 4096 and make_config("paper").buffer_size == 10**6
    with pytest.raises(ConfigError, match="unknown training key"):
        make_config("fast", overrides={"nope": 1})
    with pytest.raises(ConfigError, match="scheme"):
        make_config("fast", overrides={"scheme": "bogus"})
    with pytest.raises(ConfigError, match="unknown preset"):
        make_config("nope")


#: What each kept preset sets over the dataclass defaults: the values of the shipped policies'
#: runs (their manifests' training.config), written out so a change of a preset fails here.
_FAST = dict(n_envs=16, obs_norm=True, twin_critic=True, policy_delay=2, target_noise=0.2,
             lr_actor=1e-3, lr_critic=1e-3, batch_size=512, buffer_size=300_000,
             learning_starts=5_000, update_every=1, updates_per_round=1, noise_std=0.3,
             noise_std_final=0.05, noise_decay_episodes=4_000, random_episodes=32, tau=0.005,
             grad_clip=1.0)
_FAST_GUIDED = dict(_FAST, noise="ou", ou_theta=0.05, noise_std=0.05, noise_std_final=0.02,
                    noise_decay_episodes=3_000, random_episodes=0, guide_fraction=0.25,
                    guide_episodes=1_500, guide_noise=0.05, guide_all_episodes=128,
                    bc_pretrain_steps=5_000, bc_weight=2.5)
PRESET_VALUES = {
    "paper": {}, "fast": _FAST, "fast_guided": _FAST_GUIDED,
    "fast_guided_ego": dict(_FAST_GUIDED, obs_layout="ego"),
    "smoke": dict(n_envs=2, batch_size=32, buffer_size=2_000, learning_starts=64, update_every=1,
                  updates_per_round=1, episodes=4, hidden=16, lr_actor=1e-3, lr_critic=1e-3,
                  obs_norm=True, twin_critic=True, policy_delay=2, target_noise=0.2,
                  checkpoint_minutes=0.0, progress=False)}


@pytest.mark.parametrize("preset", sorted(PRESET_VALUES))
def test_presets_keep_their_values(preset):
    from etcc_training.config import TrainConfig
    assert make_config(preset) == TrainConfig(**PRESET_VALUES[preset]).validate()


def test_every_preset_is_used_and_derives_from_another():
    """A preset that no shipped policy, sweep file or test uses goes (issue 15); each names the
    preset it derives from and changes only keys that differ from it."""
    import re

    import yaml

    from etcc_training.config import PRESET_BASES, PRESETS, TrainConfig
    root = Path(__file__).resolve().parents[1]
    used = {"paper", "smoke"}                      # the paper's values; the tests
    manifests = ("policies/*/manifest.yaml", "policies/variants/*/manifest.yaml",
                 "policies/sweeps/*/*/policy/manifest.yaml")
    for m in [f for g in manifests for f in root.glob(g)]:
        used.add((yaml.safe_load(m.read_text()).get("training") or {}).get("preset"))
    for f in root.glob("config/sweeps/*.yaml"):
        used.update(re.findall(r"^\s*preset:\s*(\S+)", f.read_text(), re.M))
    assert set(PRESETS) <= used, f"presets nothing uses: {sorted(set(PRESETS) - used)}"
    assert sorted(PRESETS) == sorted(PRESET_BASES)
    for name, (base, changes) in PRESET_BASES.items():
        parent = TrainConfig(**PRESETS[base]) if base else TrainConfig()
        same = [k for k, v in changes.items() if getattr(parent, k) == v]
        assert not same, f"{name} repeats {same} of {base}"


def test_exploration_schedule_of_a_batch():
    """The noise std decays linearly over noise_decay_episodes; every world is guided in the
    first guide_all_episodes, then guide_fraction of them until guide_episodes, then none."""
    from etcc_training.train import _exploration_std, _n_guided
    cfg = make_config("fast_guided")            # 0.05 -> 0.02 over 3000; all 128, 1/4 to 1500
    assert [_exploration_std(cfg, e) for e in (0, 1500, 3000, 9000)] == pytest.approx(
        [0.05, 0.035, 0.02, 0.02])
    assert [_n_guided(cfg, e, 16) for e in (0, 127, 128, 1499, 1500)] == [16, 16, 4, 4, 0]
    assert _n_guided(make_config("fast"), 0, 16) == 0


def test_guided_pusher_turns_the_bar():
    """The exploration pusher (rotation), on the env state as the trainer feeds it, turns the bar
    towards the goal."""
    from etcc_agent.core.task import load_task
    from etcc_training.envs import make_env
    from etcc_training.guide import GUIDES, draw_arms
    task = load_task("rotation")
    env = make_env(task, 5, 4, "nocom")
    rng = np.random.default_rng(0)
    obs = env.reset([10**9 - 1 - b for b in range(4)])
    st = env.state()
    arms = draw_arms(task, 4, 5, rng)
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    e0 = np.abs(obs[:, 0, 2])
    np.testing.assert_allclose(np.abs(st["e"][:, 2]), e0, atol=1e-6)
    for _ in range(task.control.steps):
        obs, _, st = env.step(GUIDES["pusher"](task, st, rng, arms) * scale)
    assert (np.abs(st["e"][:, 2]) < 0.5 * e0).sum() >= 3


def test_guided_warm_start_runs(tmp_path):
    """fast_guided's code paths at smoke size: pusher worlds, BC warm start, TD3+BC term."""
    cfg = make_config("smoke", overrides={
        "task": "rotation", "scheme": "ours", "episodes": 4, "noise": "ou", "guide_fraction": 0.5,
        "guide_episodes": 4, "guide_all_episodes": 2, "bc_pretrain_steps": 20, "bc_weight": 2.5})
    s = train(cfg, tmp_path / "g", command="test")
    assert s["episodes"] == 4 and s["gradient_updates"] > 0
    ck = torch.load(tmp_path / "g" / "checkpoint.pt", weights_only=False)
    g = ck["replay"]["guided"]
    assert g[: 2 * 200].all()                      # first batch: every world guided
    assert 0 < g[2 * 200:].mean() < 1              # then one of the two worlds
    load_policy(tmp_path / "g" / "policy")


def test_ego_policy_export_and_inference(tmp_path):
    """obs_layout=ego: the manifest names the layout, the numpy policy re-expresses the world
    observation itself (given the goal) and agrees with the torch actor on that input; the
    transport guide 'scripted' drives the first episodes."""
    from etcc_agent.core import observation as ob
    from etcc_training.maddpg import Actor
    cfg = make_config("smoke", overrides={
        "task": "transport", "scheme": "ours", "episodes": 4, "obs_layout": "ego",
        "guide": "scripted", "guide_fraction": 0.5, "guide_episodes": 4, "guide_all_episodes": 2,
        "bc_pretrain_steps": 10, "bc_weight": 2.5})
    train(cfg, tmp_path / "e", command="test")
    pol = load_policy(tmp_path / "e" / "policy")
    assert pol.layout == "ego" and pol.manifest["observation"]["name"] == "ego"
    assert tuple(pol.manifest["observation"]["layout"]) == ob.EGO_LAYOUT
    ck = torch.load(tmp_path / "e" / "checkpoint.pt", weights_only=False)
    assert ck["replay"]["guided"][: 2 * 150].all()
    actor = Actor(cfg.hidden, cfg.layers)
    actor.load_state_dict(ck["agent"]["actor"])
    rng = np.random.default_rng(1)
    obs = rng.normal(2.0, 1.0, (8, 2, 12)).astype(np.float32)
    gp, gy = rng.uniform(2, 3, (8, 2)), rng.uniform(-3, 3, 8)
    with torch.no_grad():
        ref = actor(torch.as_tensor(ob.policy_input(obs, gp, gy, "ego"))).numpy() * pol.action_scale
    np.testing.assert_allclose(pol.act(obs, gp, gy), ref, atol=1e-5)
    with pytest.raises(ValueError, match="needs the goal"):
        pol.act(obs)
    # the controller the agent node uses passes its goal
    from etcc_agent.controller import PolicyDriver
    from etcc_agent.core.task import load_task
    drv = PolicyDriver(tmp_path / "e" / "policy", load_task("transport"))
    np.testing.assert_allclose(drv.act(obs[0, 1], (gp[0], gy[0])), ref[0, 1], atol=1e-5)


def test_scripted_guide_moves_the_transport_payload():
    from etcc_agent.core.task import load_task
    from etcc_training.envs import make_env
    from etcc_training.guide import GUIDES
    task = load_task("transport")
    env = make_env(task, 2, 8, "full")
    rng = np.random.default_rng(0)
    env.reset([10**9 - 100 - b for b in range(8)])
    st = env.state()
    e0 = np.linalg.norm(st["e"][:, :2], axis=-1)
    scale = np.array([task.agent.v_max, task.agent.w_max, 1.0])
    for _ in range(task.control.steps):
        a = GUIDES["scripted"](task, st, rng)
        assert a.shape == (8, 2, 3) and np.all(np.abs(a) <= 1)
        _, _, st = env.step(a * scale)
    assert np.mean(np.linalg.norm(st["e"][:, :2], axis=-1)) < 0.8 * e0.mean()
    with pytest.raises(ConfigError, match="guide"):
        make_config("fast", overrides={"guide": "nope"})
    with pytest.raises(ConfigError, match="obs_layout"):
        make_config("fast", overrides={"obs_layout": "polar"})


def test_evaluate_report_with_variants(tmp_path):
    """`etcc evaluate` at toy size: policies of smoke runs, one shipped and one variant, give the
    markdown + JSON report with the scheme table, the variant beside the shipped policy, the
    provenance of each, the targets and the figures; manifests get their figures."""
    import json
    import shutil

    import yaml

    from etcc_training.evaluate import main as evaluate
    pol = tmp_path / "policies"
    for scheme, layout in (("ours", "ego"), ("nocom", "world")):
        cfg = make_config("smoke", overrides={"task": "transport", "scheme": scheme,
                                              "episodes": 2, "obs_layout": layout})
        train(cfg, tmp_path / f"run_{scheme}", command=f"test {scheme}", preset="smoke")
        shutil.copytree(tmp_path / f"run_{scheme}" / "policy", pol / f"transport_{scheme}")
    shutil.copytree(pol / "transport_nocom", pol / "variants" / "transport_ours_world")
    man = yaml.safe_load((pol / "variants" / "transport_ours_world" / "manifest.yaml").read_text())
    man["scheme"] = "ours"
    (pol / "variants" / "transport_ours_world" / "manifest.yaml").write_text(yaml.safe_dump(man))
    out = tmp_path / "results"
    assert evaluate(["--policies", str(pol), "--out", str(out), "--trials", "3", "--tasks",
                     "transport", "--runs", str(tmp_path), "--update-manifests"]) == 0
    rep = json.loads((out / "evaluation.json").read_text())
    assert set(rep["transport"]) == {"ours", "nocom"}
    assert rep["transport"]["ours"]["success"]["n"] == 3
    assert rep["provenance"]["transport_ours"]["variant"] == "smoke, obs ego, no guide"
    assert rep["variants"]["transport_ours_world"]["variant"] == "smoke, obs world, no guide"
    md = (out / "evaluation.md").read_text()
    for needle in ("## Transport (N = 2, K = 1)", "## Variants", "variants/transport_ours_world",
                   "transport_ours (shipped)", "## Policies", "## Targets",
                   "transport Ours E <= 0.05 m", "transport_ours_trajectory.png"):
        assert needle in md, needle
    for f in rep["figures"]:
        assert (out / f).stat().st_size > 1000
    ev = yaml.safe_load((pol / "transport_ours" / "manifest.yaml").read_text())["evaluation"]
    assert ev["trials"] == 3 and 0 <= ev["success"] <= 1


def test_sigterm_stops_after_a_batch_with_checkpoint_and_export(tmp_path):
    """kill (SIGTERM) mid-run: the trainer finishes its batch of episodes, checkpoints, exports
    and exits 0 with stopped_by SIGTERM (resume from such a checkpoint: test above)."""
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    import yaml
    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(root / "src" / p) for p in ("etcc_agent", "etcc_sim", "etcc_training")]
        + [os.environ.get("PYTHONPATH", "")]), OMP_NUM_THREADS="1")
    run = tmp_path / "sig"
    cmd = [sys.executable, "-m", "etcc_training.train", "--task", "transport", "--scheme",
           "ours", "--preset", "smoke", "--set", "episodes=100000", "--run-dir", str(run)]
    p = subprocess.Popen(cmd, env=env, cwd=root, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    try:
        t0 = time.time()
        while time.time() - t0 < 120 and not (
                (run / "progress.csv").exists() and len(_rows(run)) >= 4):
            time.sleep(0.2)
        p.send_signal(signal.SIGTERM)
        out, _ = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, out
    assert "SIGTERM: stopping after episode" in out
    summ = yaml.safe_load((run / "summary.yaml").read_text())
    assert summ["stopped_by"] == "SIGTERM" and summ["episodes"] >= 4
    ck = torch.load(run / "checkpoint.pt", weights_only=False)
    assert ck["episode"] == summ["episodes"] == len(_rows(run))
    assert load_policy(run / "policy").manifest["training"]["episodes"] == summ["episodes"]


def test_export_only_carries_the_provenance(tmp_path):
    from etcc_training.train import main
    run, out = tmp_path / "run", tmp_path / "exported"
    assert main(["--task", "transport", "--scheme", "nocom", "--preset", "smoke", "--set",
                 "episodes=2", "--run-dir", str(run)]) == 0
    assert main(["--export-only", str(run), "--export-to", str(out)]) == 0
    tr = load_policy(out).manifest["training"]
    assert tr["preset"] == "smoke" and tr["episodes"] == 2
    assert tr["command"].startswith("etcc train --task transport --scheme nocom --preset smoke")
    assert tr["exported_from"] == "checkpoint.pt"


# --- MADDPG.update on a fixed toy batch, checked against an independent numpy computation -----

def _np_mlp(sd, prefix, x):
    """Forward of ``maddpg.mlp`` from its state dict (ReLU hidden layers, linear output)."""
    ws = sorted({int(k.split(".")[-2]) for k in sd
                 if k.startswith(prefix) and k.endswith("weight")})
    for j, i in enumerate(ws):
        x = x @ sd[f"{prefix}{i}.weight"].T + sd[f"{prefix}{i}.bias"]
        if j < len(ws) - 1:
            x = np.maximum(x, 0.0)
    return x


def _np_critic_loss(agent, obs, act, rew, nxt, gamma):
    """Twin-critic TD loss for N = 2 (ego views [o_i, o_j, a_i, a_j]), no target noise."""
    def f64(m):
        return {k: v.detach().double().numpy() for k, v in m.state_dict().items()}

    def norm(sd, o):
        return np.clip((o - sd["obs_mean"]) / sd["obs_std"], -10, 10)

    a_sd, c_sd = f64(agent.actor), f64(agent.critic)
    at_sd, ct_sd = f64(agent.actor_t), f64(agent.critic_t)
    on, nn_ = norm(a_sd, obs.astype(float)), norm(at_sd, nxt.astype(float))
    a2 = np.tanh(_np_mlp(at_sd, "net.", nn_))

    def ego(o, a):   # [B, 2, 30]: agent 0 sees (0, 1), agent 1 sees (1, 0)
        return np.stack([np.concatenate([o[:, 0], o[:, 1], a[:, 0], a[:, 1]], -1),
                         np.concatenate([o[:, 1], o[:, 0], a[:, 1], a[:, 0]], -1)], 1)
    xt = ego(nn_, a2)
    y = rew + gamma * np.minimum(_np_mlp(ct_sd, "q1.", xt), _np_mlp(ct_sd, "q2.", xt))[..., 0]
    x = ego(on, act.astype(float))
    return sum(((_np_mlp(c_sd, h, x)[..., 0] - y) ** 2).mean() for h in ("q1.", "q2."))


def _toy_agent(**over):
    from etcc_training.maddpg import MADDPG
    cfg = make_config("smoke", overrides={"twin_critic": True, "policy_delay": 1,
                                          "target_noise": 0.0, "grad_clip": 0.0, "tau": 0.05,
                                          **over})
    torch.manual_seed(3)
    return MADDPG(2, cfg, torch.device("cpu")), cfg


def _toy_batch(b=64):
    r = np.random.default_rng(7)
    return (r.standard_normal((b, 2, 12)).astype(np.float32),
            r.uniform(-1, 1, (b, 2, 3)).astype(np.float32),
            r.standard_normal((b, 2)).astype(np.float32),
            r.standard_normal((b, 2, 12)).astype(np.float32),
            np.zeros(b, np.float32))


@pytest.mark.parametrize("adam", ["fused", "single"])
def test_update_lowers_the_critic_loss_and_moves_targets_by_tau(adam):
    agent, cfg = _toy_agent(adam=adam)
    batch = _toy_batch()
    with torch.no_grad():     # targets differ from the online nets, so the soft step is visible
        for p in list(agent.actor_t.parameters()) + list(agent.critic_t.parameters()):
            p.add_(0.1 * torch.randn_like(p))
    loss0 = _np_critic_loss(agent, *batch[:4], cfg.gamma)
    before_t = {k: v.detach().double().numpy().copy() for net in ("actor_t", "critic_t")
                for k, v in [(f"{net}.{n}", p) for n, p in getattr(agent, net).named_parameters()]}
    agent.update(tuple(torch.as_tensor(x) for x in batch))
    # the reported loss is the pre-step loss, computed here without torch
    assert agent.last["q_loss"] == pytest.approx(loss0, rel=1e-5)
    for net, src in (("actor_t", agent.actor), ("critic_t", agent.critic)):
        online = dict(src.named_parameters())
        for n, p in getattr(agent, net).named_parameters():
            want = ((1 - cfg.tau) * before_t[f"{net}.{n}"]
                    + cfg.tau * online[n].detach().double().numpy())
            np.testing.assert_allclose(p.detach().double().numpy(), want, rtol=0, atol=1e-6)
            assert not np.allclose(p.detach().numpy(), before_t[f"{net}.{n}"], atol=1e-7)
    for _ in range(150):
        agent.update(tuple(torch.as_tensor(x) for x in batch))
    loss1 = _np_critic_loss(agent, *batch[:4], cfg.gamma)
    assert np.isfinite(loss1) and loss1 < 0.5 * loss0, (loss0, loss1)
    assert agent.n_updates == 151


def test_actor_step_leaves_critic_gradients_alone():
    """The actor step reads dQ1/da only: it neither changes the critic nor leaves it frozen."""
    agent, _ = _toy_agent(adam="fused")
    agent.update(tuple(torch.as_tensor(x) for x in _toy_batch()))
    assert all(p.requires_grad for p in agent.critic.parameters())
    assert all(p.grad is not None for p in agent.critic.parameters())


def test_critic_warmup_holds_the_actor_then_lets_it_learn():
    """critic_warmup = W: the first W updates move the critic only (a fine-tuned actor is not
    pulled by an untrained critic); update W + 1 is the actor's first step."""
    agent, _ = _toy_agent(adam="fused", critic_warmup=3)
    batch = tuple(torch.as_tensor(x) for x in _toy_batch())
    a0 = [p.detach().clone() for p in agent.actor.parameters()]
    c0 = [p.detach().clone() for p in agent.critic.parameters()]
    for _ in range(3):
        agent.update(batch)
    assert all(torch.equal(p, q) for p, q in zip(agent.actor.parameters(), a0))
    assert not all(torch.equal(p, q) for p, q in zip(agent.critic.parameters(), c0))
    assert np.isnan(agent.last["pi_loss"])
    agent.update(batch)
    assert not all(torch.equal(p, q) for p, q in zip(agent.actor.parameters(), a0))
    assert np.isfinite(agent.last["pi_loss"])
    with pytest.raises(ConfigError, match="critic_warmup"):
        make_config("smoke", overrides={"critic_warmup": -1})


def test_replay_sample_is_the_stored_rows_and_state_round_trips():
    from etcc_training.maddpg import ReplayBuffer
    buf = ReplayBuffer(50, 2)
    data = _toy_batch(70)                       # wraps the ring once
    buf.add(*data[:4], guided=(np.arange(70) % 3 == 0).astype(np.float32))
    assert buf.size == 50 and buf.ptr == 20
    rng, ref = np.random.default_rng(1), np.random.default_rng(1)
    got = buf.sample(16, rng)
    idx = ref.integers(0, 50, size=16)
    for g, arr in zip(got, (buf.obs, buf.act, buf.rew, buf.nxt, buf.guided)):
        np.testing.assert_array_equal(g.numpy(), arr[idx])
    ring = (np.arange(50) - 20) % 50 + 20      # slot s holds transition 20 + (s - 20) % 50
    np.testing.assert_array_equal(buf.obs[idx], data[0][ring[idx]])
    np.testing.assert_array_equal(buf.nxt[idx], data[3][ring[idx]])
    b2 = ReplayBuffer(50, 2)
    b2.load_state_dict(buf.state_dict())
    for k in ("obs", "act", "rew", "nxt", "guided"):
        np.testing.assert_array_equal(getattr(b2, k), getattr(buf, k))


def test_checkpoint_of_the_single_tensor_adam_loads_into_fused():
    """An agent state saved with ``adam: single`` (what checkpoints before fused Adam hold)
    loads into a fused-Adam agent, which then keeps its own implementation."""
    a, _ = _toy_agent(adam="single")
    a.update(tuple(torch.as_tensor(x) for x in _toy_batch()))
    b, _ = _toy_agent(adam="fused")
    b.load_state_dict(a.state_dict())
    assert b.opt_c.param_groups[0]["fused"] == b.adam["fused"]
    b.update(tuple(torch.as_tensor(x) for x in _toy_batch()))
    assert np.isfinite(b.last["q_loss"]) and b.n_updates == 2


def test_randomization_reaches_the_training_worlds(tmp_path):
    """`randomization: true` draws each training world's payload from the task file's ranges
    (it once stopped at the env, whose randomize=False default turned it off again: a
    randomised run trained on nominal payloads, step for step the nominal run)."""
    from etcc_training.train import _start_run, world_seed
    masses = {}
    for on in (False, True):
        cfg = make_config("smoke", overrides={"task": "transport", "scheme": "ours",
                                              "episodes": 1, "randomization": on})
        run = _start_run(cfg, tmp_path / f"r{on}", False, "test")
        env = run.env.env
        assert env.task.randomization.enabled is on
        run.env.reset([world_seed(0, b) for b in range(env.B)])
        masses[on] = [w.mass for w in env.worlds] + [w.ground_mu for w in env.worlds]
    nominal = run.task.payload
    assert masses[False] == [nominal.mass] * env.B + [nominal.ground_friction] * env.B
    lo, hi = run.task.randomization.mass_scale
    ms = np.array(masses[True][:env.B]) / nominal.mass
    assert ((ms >= lo) & (ms <= hi)).all() and len(set(ms)) == env.B


def test_bc_distance_squared_or_absolute_with_alpha_weighted():
    """By hand: error (0.5, -1, 2) on (u_v, u_w, alpha): mse 0.25 + 1 (+ 0.5 * 4 with alpha
    weight 0.5), l1 0.5 + 1 (+ 0.5 * 2); bc_loss other than mse|l1 is a config error."""
    import torch

    from etcc_training.maddpg import bc_distance
    own = torch.tensor([[0.5, -1.0, 2.0]])
    label = torch.zeros(1, 3)
    assert float(bc_distance(own, label)[0]) == pytest.approx(1.25)
    assert float(bc_distance(own, label, 0.5)[0]) == pytest.approx(3.25)
    assert float(bc_distance(own, label, 0.0, "l1")[0]) == pytest.approx(1.5)
    assert float(bc_distance(own, label, 0.5, "l1")[0]) == pytest.approx(2.5)
    with pytest.raises(ConfigError, match="bc_loss"):
        make_config("smoke", overrides={"bc_loss": "huber"})
