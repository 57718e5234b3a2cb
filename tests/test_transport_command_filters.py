"""`benchmarks/transport_command_filters.py` (issue 10): the two filters it puts between a
transport student and the robot do what its docstring says."""
import sys

import numpy as np
import pytest

from test_cli import ROOT

pytest.importorskip("pymunk")
sys.path.insert(0, str(ROOT / "benchmarks"))

import transport_command_filters as tcf  # noqa: E402


def _a(v, w):
    return np.array([[[v, w, -1.0]]])


def test_turn_latch_keeps_the_direction_of_a_turn_on_the_spot_until_the_agent_drives():
    f, dT = tcf.TurnLatch(), 0.1
    assert f(_a(0.0, 0.1), dT)[0, 0, 1] == pytest.approx(0.1)   # too slow to start a turn
    assert f(_a(0.0, 1.5), dT)[0, 0, 1] == pytest.approx(1.5)   # starts one, counter-clockwise
    assert f(_a(0.0, -1.5), dT)[0, 0, 1] == pytest.approx(1.5)  # a flip: kept
    assert f(_a(0.01, 0.2), dT)[0, 0, 1] == pytest.approx(1.0)  # slowing down: at least 1 rad/s
    out = f(_a(0.3, -1.5), dT)                                  # drives: released
    assert out[0, 0, 1] == pytest.approx(-1.5) and out[0, 0, 0] == pytest.approx(0.3)
    assert f(_a(0.0, -1.5), dT)[0, 0, 1] == pytest.approx(-1.5)  # a new turn, the other way
    assert f(_a(0.0, 2.0), dT)[0, 0, 1] == pytest.approx(-2.0)


def test_accel_limit_moves_each_command_by_at_most_the_nav2_limits_per_step():
    f, dT = tcf.AccelLimit(), 0.1
    out = f(_a(0.4, -2.0), dT)
    assert out[0, 0, :2] == pytest.approx([0.25, -0.32])      # from rest: 2.5 m/s^2, 3.2 rad/s^2
    assert out[0, 0, 2] == -1.0                                # alpha untouched
    out = f(_a(0.4, 2.0), dT)
    assert out[0, 0, :2] == pytest.approx([0.4, 0.0])          # v reached; w reverses slowly
    for _ in range(10):
        out = f(_a(0.4, 2.0), dT)
    assert out[0, 0, :2] == pytest.approx([0.4, 2.0])


def test_no_filter_is_the_policy_as_it_is():
    a = _a(0.2, -0.7)
    assert tcf.make_filter("none")(a, 0.1) is a
    assert {type(tcf.make_filter(n)).__name__ for n in tcf.FILTERS[1:]} == {"TurnLatch",
                                                                            "AccelLimit"}


def test_merge_keeps_what_was_measured_and_the_command_names_every_row(tmp_path, monkeypatch):
    import json
    pol = str(ROOT / "policies" / "transport_ours")
    out = tmp_path / "cf"
    calls = []
    real = tcf.measure

    def counting(path, trials, teacher=False):
        calls.append((path, teacher))
        return real(path, trials, teacher)
    monkeypatch.setattr(tcf, "measure", counting)
    assert tcf.main([pol, "--trials", "1", "--out", str(out)]) == 0
    assert tcf.main(["--teacher-of", pol, "--trials", "1", "--out", str(out), "--merge"]) == 0
    assert calls == [(pol, False), (pol, True)]            # the policy was not measured again
    rep = json.loads(out.with_suffix(".json").read_text())
    assert list(rep["policies"]) == [pol, f"teacher of {pol}"]
    assert rep["command"].endswith(f"{pol} --teacher-of {pol} --trials 1 --out {out}")
    for r in rep["policies"].values():
        assert set(r) == {"scheme", "nominal", "mass", "ground_friction"}
        assert all(set(c) == set(tcf.FILTERS) for k, c in r.items() if k != "scheme")
    md = out.with_suffix(".md").read_text()
    assert f"| teacher of `{pol}` |" in md and "| ours (1) |" in md
