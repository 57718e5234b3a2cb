"""`benchmarks/transport_randomize.py` (issue 10): a policy on the nominal worlds and the four
robustness conditions, with C (Eq. (C)) on the nominal worlds; the table's per-group mean."""
import json
import sys

import pytest

from test_cli import ROOT

pytest.importorskip("pymunk")
sys.path.insert(0, str(ROOT / "benchmarks"))

import transport_randomize as tr  # noqa: E402


def test_two_policies_five_conditions_and_C(tmp_path):
    ours, nocom = ROOT / "policies" / "transport_ours", ROOT / "policies" / "transport_nocom"
    out = tmp_path / "r"
    assert tr.main(["--group", "g", str(ours), str(nocom), "--trials", "2",
                    "--out", str(out)]) == 0
    rep = json.loads(out.with_suffix(".json").read_text())
    rows = rep["groups"]["g"]
    assert list(rows) == [str(ours), str(nocom)]
    for r in rows.values():
        assert set(r) == {c[0] for c in tr._conditions()} | {"C_nominal"}
        assert all(0.0 <= r[c[0]] <= 1.0 for c in tr._conditions())
    assert rows[str(nocom)]["C_nominal"] == 0.0          # Nocom never sends
    assert rows[str(ours)]["C_nominal"] > 0.0            # Ours talks on its approach
    md = out.with_suffix(".md").read_text()
    assert "| C nominal |" in md and "mean +- sd over 2" in md
    mean_c = (rows[str(ours)]["C_nominal"] + rows[str(nocom)]["C_nominal"]) / 2
    assert f"**{mean_c:.0f}**" in md
