"""The README's status quotes the evaluation that is shipped (issue 17): every figure it gives for
the shipped policies is recomputed here from ``results/evaluation.json`` (the file ``etcc
evaluate`` writes) and must appear in the README as written, and every table of that file must
have measured the policies now in ``policies/`` (their actor's sha256). A re-evaluation, or a
policy replaced without one, fails here until the README (or the evaluation) is brought along.

That the evaluation itself measured the shipped policies right is the policy smoke test's job
(``tests/test_policy_smoke.py``: each manifest against a fresh 50-trial rollout at every N of
its evaluation).
"""
from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _results():
    return json.loads((ROOT / "results" / "evaluation.json").read_text())


def _readme_status() -> str:
    text = (ROOT / "README.md").read_text()
    status = text.split("## Status", 1)[1].split("\n## ", 1)[0]
    return re.sub(r"\s+", " ", status)


def _sha(policy: str) -> str:
    return hashlib.sha256((ROOT / "policies" / policy / "actor.npz").read_bytes()).hexdigest()[:12]


def _pct(x: float) -> str:
    return f"{100 * x:.1f}"


def _int_half_up(x: float) -> int:
    """52.5 -> 53 as a person rounds (Python's format rounds half to even: 52)."""
    return math.floor(x + 0.5 + 1e-9)


def expected_quotes(d: dict) -> list[str]:
    """The README's figures, formatted from the evaluation by the README's own conventions."""
    rot, tr = d["rotation"], d["transport"]
    ns = sorted(rot["ours"], key=int)
    s = {n: rot["ours"][n]["success"]["mean"] for n in ns}
    miss = [(n, 0.9 - v) for n, v in s.items() if v < 0.9]
    ratio = [rot["ours"][n]["C"]["mean"] / rot["full"][n]["C"]["mean"] for n in ns]
    full_big = [100 * rot["full"][n]["success"]["mean"] for n in ns if int(n) >= 6]
    rob = d["robustness"]["rotation"]["conditions"]
    q = [
        f"{_pct(min(s.values()))}-{_pct(max(s.values()))} % of 1000 trials for "
        f"N = {ns[0]}..{ns[-1]}",
        f"C {min(ratio):.2f}-{max(ratio):.2f} x Full's",
        f"Nocom {_pct(rot['nocom'][ns[0]]['success']['mean'])} % at N = {ns[0]}",
        f"{_int_half_up(min(full_big))}-{_int_half_up(max(full_big))} % at N >= 6",
        f"{_pct(rob['bar mass x1.3']['results']['ours']['success']['mean'])} / "
        f"{_pct(rob['floor friction x1.25']['results']['ours']['success']['mean'])} % at N = 3",
        f"Ours {_pct(tr['ours']['success']['mean'])} % success, "
        f"E {tr['ours']['E']['mean']:.3f} m",
        f"C {tr['ours']['C']['mean'] / tr['full']['C']['mean']:.2f} x Full's (target 0.4",
        f"Nocom {_pct(tr['nocom']['success']['mean'])} % is not clearly worse",
    ]
    if miss:
        q.append("missed by " + " and ".join(f"{100 * m:.1f}" for _n, m in miss) + " points at N = "
                 + " and ".join(n for n, _m in miss))
    return q


def test_the_quotes_are_built_by_hand_rules():
    # a two-N evaluation written by hand: 0.879 and 0.987 success, C 300 / 2000 and 900 / 3000
    cell = lambda **kw: {k: {"mean": v} for k, v in kw.items()}  # noqa: E731
    d = {"rotation": {"ours": {"3": cell(success=0.879, C=300.0),
                               "6": cell(success=0.987, C=900.0)},
                      "full": {"3": cell(success=0.85, C=2000.0),
                               "6": cell(success=0.525, C=3000.0)},
                      "nocom": {"3": cell(success=0.622), "6": cell(success=0.9)}},
         "transport": {"ours": cell(success=0.745, E=0.1371, C=136.0),
                       "full": cell(success=0.7, E=0.2, C=600.0), "nocom": cell(success=0.723)},
         "robustness": {"rotation": {"conditions": {
             "bar mass x1.3": {"results": {"ours": cell(success=0.658)}},
             "floor friction x1.25": {"results": {"ours": cell(success=0.709)}}}}}}
    assert expected_quotes(d) == [
        "87.9-98.7 % of 1000 trials for N = 3..6", "C 0.15-0.30 x Full's", "Nocom 62.2 % at N = 3",
        "53-53 % at N >= 6", "65.8 / 70.9 % at N = 3", "Ours 74.5 % success, E 0.137 m",
        "C 0.23 x Full's (target 0.4", "Nocom 72.3 % is not clearly worse",
        "missed by 2.1 points at N = 3"]


def test_readme_status_quotes_the_shipped_evaluation():
    status = _readme_status()
    missing = [q for q in expected_quotes(_results()) if q not in status]
    assert not missing, ("README.md's status does not quote results/evaluation.json: "
                         f"{missing} (re-write the status from results/evaluation.md)")


def test_the_evaluation_measured_the_shipped_policies():
    d = _results()
    stale = []
    for task in ("rotation", "transport"):
        for scheme in ("ours", "full", "nocom"):
            sha, name = _sha(f"{task}_{scheme}"), f"{task}_{scheme}"
            prov = d["provenance"].get(name) or {}
            if prov.get("actor_sha256") != sha:
                stale.append(f"{name}: main table measured {prov.get('actor_sha256')}, "
                             f"shipped {sha}")
            rob = d["robustness"][task]["actors"].get(scheme)
            if rob != sha:
                stale.append(f"{name}: robustness table measured {rob}, shipped {sha}")
    assert not stale, stale
