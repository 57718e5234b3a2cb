"""Smoke test of every shipped policy (issue 17): each directory under ``policies/`` and
``policies/variants/`` loads with the torch-free ``core.policy`` and runs a short rollout on
``etcc_sim.env.BatchEnv`` (``M`` trials on the evaluation's first world seeds, at the training N),
whose figures must agree with the manifest's ``evaluation`` block within a confidence interval.
The shipped rotation policies, evaluated at every N = 3..8 (``per_N``), are also run at every
other N of that block, with the same comparison.

What is compared, and why that way (the expectations are read from the manifests, never written
here, so the test holds when the lead replaces the policies):

* ``success``: the manifest's rate must lie in the Wilson score interval of the rollout's
  ``k`` successes out of ``M`` at z = 3.29 (two-sided 99.9 %).
* ``E`` (transport, m) / ``E_deg`` (rotation), ``C``, ``P``, ``R_c``: the manifest holds only the
  mean over its trials, no spread, so the interval is the rollout's own: mean +- z s / sqrt(n)
  (z = 3.29, s the rollout's sample standard deviation, n >= 10 its finite values; P leaves out
  trials that never settle, as the evaluation does, and is not compared when fewer than 10
  settle). A figure with no spread in the rollout (C of ``full``/``nocom``) must equal the
  manifest's to its rounding; for R_c, bounded by [0, 1], no spread in M trials still allows a
  population share of other values up to the Wilson upper bound of 0/M (0.178). The half-width
  is at least ``FLOOR`` (E 0.05 m, E_deg 5 deg, P 1 s, R_c 0.05), and for C at least
  ``C_FLOOR`` (20 %) of the manifest's value: 50 trials of a heavy-tailed figure understate its
  spread (C of rotation_etc at N = 8: std 2 265 over the evaluation's 1000 trials, mean 2 260,
  against 724 over the first 50, whose mean 1 888 missed the manifest's by 1.1 x the 50-trial
  half-width). A broken trigger is off by far more (0, or Full's C).
* Rotation manifests evaluated before the goal became the bar's axis (e860c9f) are stale in P:
  a P outside its interval there is an expected failure (xfail, naming the figures) until
  ``./etcc evaluate --update-manifests`` is re-run; every other figure is still checked.
* A policy whose manifest has no ``evaluation`` block is loaded and run (finite figures) and then
  skipped with that reason: there is nothing to check it against.

The rollouts are deterministic (fixed seeds), so the test is not flaky: it fails when a policy,
the env or the metrics change the figure beyond what M trials can resolve. With M = 50 a success
rate of 1.0 in the manifest fails below 43/50 successes; a policy that broke (success 0, E at its
start value) fails every check.
"""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("pymunk")

from etcc_agent.core.policy import load_policy  # noqa: E402
from etcc_agent.core.task import load_task  # noqa: E402
from etcc_training import envs, evaluate  # noqa: E402
from etcc_training.train import EVAL_SEED_BASE  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
M = 50          # trials per policy: about 4 s for rotation (N = 5), 2 s for transport on one core
Z = 3.29        # two-sided 99.9 %
MIN_N = 10      # a mean is compared only over >= 10 finite values (P of rarely settling policies)
#: e860c9f made the rotation goal the bar's axis (success within 10 deg of either end), which
#: settles sooner: P of the shipped rotation policies at N = 5 fell from 9.9-10.1 s (50 trials at
#: 98dea89, matching the manifests) to 9.3-9.7 s. Manifests evaluated before it are stale in P.
ROTATION_AXIS_GOAL = "2026-12-15 18:54:47"


def _policies():
    dirs = sorted(p.parent for p in (ROOT / "policies").glob("*/manifest.yaml"))
    dirs += sorted(p.parent for p in (ROOT / "policies" / "variants").glob("*/manifest.yaml"))
    return dirs


def wilson(k: int, n: int, z: float = Z) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k/n."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def test_wilson_interval_by_hand():
    # 9/10 at z = 1.96: centre (0.9 + 0.19208) / 1.38416 = 0.78904, half 0.19973
    lo, hi = wilson(9, 10, 1.96)
    assert (lo, hi) == (pytest.approx(0.5958, abs=1e-4), pytest.approx(0.9821, abs=1e-4))
    lo, hi = wilson(50, 50)                     # all successes: upper end 1, lower 50/(50+z^2)
    assert hi == 1.0 and lo == pytest.approx(50 / (50 + Z * Z))
    assert wilson(0, 50)[0] == 0.0


#: least half-width per figure: 50 trials of a heavy-tailed figure (E of a policy that fails 3 %
#: of trials at ~80 deg and settles at ~1.5 deg otherwise) often hold no failure, so the
#: rollout's own spread understates the population's (seen: E_deg 1.58 +- 0.14 vs 4.18 over
#: 1000). A broken policy (wrong layout, weights) is off by far more than these.
FLOOR = {"E": 0.05, "E_deg": 5.0, "P": 1.0, "R_c": 0.05}
C_FLOOR = 0.2


def _mean_ci(v, key: str | None = None):
    v = np.asarray(v, float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return None
    half = Z * v.std(ddof=1) / math.sqrt(v.size) if v.size > 1 else 0.0
    return v.mean(), max(half, FLOOR.get(key, 0.0))


def test_every_shipped_policy_is_found():
    names = {p.name for p in _policies()}
    for task in ("rotation", "transport"):
        for scheme in ("full", "nocom", "ours"):
            assert f"{task}_{scheme}" in names, f"policies/{task}_{scheme} is missing"


@pytest.mark.parametrize("pdir", _policies(), ids=lambda p: str(p.relative_to(ROOT / "policies")))
def test_policy_rollout_agrees_with_its_manifest(pdir):
    _check_rollout(pdir, int(load_policy(pdir).manifest["n_agents_trained"]))


def _other_ns(pdir) -> list[int]:
    """The N of the manifest's per-N evaluation other than the training N."""
    man = yaml.safe_load((pdir / "manifest.yaml").read_text())
    per_n = (man.get("evaluation") or {}).get("per_N") or {}
    return sorted(int(k) for k in per_n if int(k) != int(man["n_agents_trained"]))


def _shipped_rotation():
    return [p for p in _policies()
            if p.parent.name == "policies" and p.name.startswith("rotation_")]


def _rotation_cases():
    cases = [(p, n) for p in _shipped_rotation() for n in _other_ns(p)]
    return cases or [(p, None) for p in _shipped_rotation()]


@pytest.mark.parametrize("pdir,n", _rotation_cases(),
                         ids=lambda v: v.name if isinstance(v, Path) else f"N{v}")
def test_rotation_policy_at_another_n_agrees_with_its_manifest(pdir, n):
    """The shipped rotation policies run at every N = 3..8 (docs/training.md; the README's status
    quotes their figures over N), trained at one: the same comparison at every other N of the
    manifest's evaluation (about 3-8 s each on one core)."""
    if n is None:
        pytest.skip(f"{pdir.name}: the manifest's evaluation has no N other than the training N")
    _check_rollout(pdir, n)


def _check_rollout(pdir, n: int):
    """M trials of the policy at N = n against the manifest's figures for that N."""
    assert envs.env_backend() == "etcc_sim.env.BatchEnv"
    pol = load_policy(pdir)
    man = pol.manifest
    task = load_task(man["task"])
    r, _ = evaluate.run_trials(task, pol, man["scheme"], n, M, batch=M, seed_base=EVAL_SEED_BASE)
    for k in ("E", "C", "success"):
        assert r[k].shape == (M,) and np.all(np.isfinite(r[k])), (k, r[k])
    ev = man.get("evaluation")
    if not ev:
        pytest.skip(f"{pdir.name}: manifest.yaml has no evaluation block (loaded and ran only)")
    assert ev["seeds"][0] == EVAL_SEED_BASE, "the manifest was evaluated on other seeds"
    if "per_N" not in ev:
        assert n == int(man["n_agents_trained"]), "a single-N evaluation is of the training N"
    fig = ev["per_N"][str(n)] if "per_N" in ev else ev
    keys = {"success": "success", "C": "C", "P": "P", "R_c": "R_c",
            "E_deg" if "per_N" in ev else "E": "E_deg" if "per_N" in ev else "E"}
    checked, bad = [], []
    for mkey, rkey in keys.items():
        if mkey not in fig:
            continue
        want = float(fig[mkey])
        if mkey == "success":
            k = int(r["success"].sum())
            lo, hi = wilson(k, M)
            ok = lo - 1e-9 <= want <= hi + 1e-9
            got = f"{k}/{M}, Wilson 99.9 % [{lo:.3f}, {hi:.3f}]"
        else:
            ci = _mean_ci(r[rkey], mkey)
            if ci is None:            # no trial settled (P): nothing to compare
                continue
            vals = np.asarray(r[rkey], float)
            if np.isfinite(vals).sum() < MIN_N:
                continue
            mean, half = ci
            # the evaluation's own per-trial spread, where the manifest has it: the half-width
            # of a mean of M trials drawn from those 1000 (a 50-trial sample of a heavy tail
            # understates it: Ours at N = 8, C std 2621 over 1000 trials, 746 over the first 50)
            sd = (fig.get("std") or {}).get(mkey)
            if sd is not None and half > 0:
                half = max(half, Z * float(sd) / math.sqrt(np.isfinite(vals).sum()))
            if mkey == "C" and half > 0:     # no spread (full, nocom): exact, as below
                half = max(half, C_FLOOR * abs(want))
            if half == 0 and mkey == "R_c":                 # bounded in [0, 1]
                half = wilson(0, M)[1]
            tol = half + 1e-6 * max(1.0, abs(want))       # the manifest rounds to 6 decimals
            ok = abs(mean - want) <= tol
            got = f"{mean:.4g} +- {half:.3g}"
        checked.append(mkey)
        if not ok:
            bad.append(f"{mkey}: manifest {want:.4g}, rollout {got}")
    assert "success" in checked and ("E" in checked or "E_deg" in checked), (checked, fig)
    msg = f"{pdir.name} (N = {n}, {M} trials): " + "; ".join(bad)
    stale_p = man["task"] == "rotation" and str(ev.get("time", "")) < ROTATION_AXIS_GOAL
    if bad and stale_p and all(b.startswith("P:") for b in bad):
        pytest.xfail("manifest evaluated before the axis goal (e860c9f), P stale: " + msg)
    assert not bad, msg
