"""The rotation report's orderings of issue 11 (results/evaluation.md, "Targets"), on hand-made
summaries: ETC's C against Ours' by Eq. (C) and by what is sent, Full's and Ours' P against ETC's
over the settled trials and over all (a trial that never settles counts the whole episode)."""
import math

import numpy as np
import pytest

ev = pytest.importorskip("etcc_training.evaluate")


def test_a_trial_that_never_settles_counts_the_whole_episode():
    got = ev.settle_all([3.1, math.nan, 20.0, math.nan], 20.0)
    assert got.tolist() == [3.1, 20.0, 20.0, 20.0]
    assert np.mean(got) == pytest.approx((3.1 + 60.0) / 4)


def _m(**means):
    return {k: {"mean": v} for k, v in means.items()}


def test_orderings_name_each_reading_and_each_verdict():
    rot = {
        "ours": {"3": _m(success=0.98, C=1400, messages=1400, P=11.5, P_all=11.6, R_c=1.0),
                 "5": _m(success=0.98, C=1900, messages=1900, P=9.7, P_all=9.9, R_c=0.6)},
        "etc": {"3": _m(success=0.96, C=1500, messages=300, P=11.4, P_all=11.7),
                "5": _m(success=0.93, C=1800, messages=360, P=9.5, P_all=10.3)},
        "full": {"3": _m(success=0.98, C=6000, messages=6000, P=11.5, P_all=11.69),
                 "5": _m(success=0.99, C=12600, messages=12600, P=9.8, P_all=9.95)},
        "nocom": {"3": _m(success=0.70, C=0, messages=0, P=10.1, P_all=13.1)},
    }
    lines = ev._rotation_order_targets(rot)
    text = "\n".join(lines)
    assert "- rotation N=5 Ours R_c >= 0.5: 0.60 -> met" in lines
    assert "- rotation N=3 Nocom >= 10 points below Ours: 70.0 vs 98.0 % (28.0 points) -> met" \
        in lines
    assert "N=3 ETC's C below Ours': Eq. (C) 1500 vs 1400 (NOT below); sent 300 vs 1400 (below)" \
        in text
    assert "N=5 ETC's C below Ours': Eq. (C) 1800 vs 1900 (below); sent 360 vs 1900 (below)" \
        in text
    (p3,) = [x for x in lines if x.startswith("- rotation N=3 Full's and Ours' P")]
    assert "settled trials: ETC 11.40 s, full 11.50 (NOT shorter), ours 11.50 (NOT shorter)" in p3
    assert "all trials: ETC 11.70 s, full 11.69 (shorter), ours 11.60 (shorter)" in p3
    rot["ours"]["5"]["R_c"]["mean"] = 0.4
    assert "- rotation N=5 Ours R_c >= 0.5: 0.40 -> missed" in ev._rotation_order_targets(rot)


def test_an_old_report_without_p_all_still_renders():
    rot = {"ours": {"3": _m(success=0.98, C=1, messages=1, P=11.5)},
           "etc": {"3": _m(success=0.96, C=2, messages=2, P=11.4)}}
    (line,) = [x for x in ev._rotation_order_targets(rot) if " P shorter" in x]
    assert "settled trials" in line and "all trials" not in line


def test_an_old_report_without_p_all_renders_its_table_with_a_dash():
    """An evaluation.json written before P all / sent existed: its rotation rows show "-" there
    (write_report raised KeyError before)."""
    full = {"mean": 0.9, "std": 0.0, "n": 100, "n_total": 100}
    m = {k: dict(full) for k in ("E_deg", "success", "P", "C", "R_c")}
    lines = ev._rotation_lines({"rotation": {"ours": {"3": m}}})
    (row,) = [x for x in lines if x.startswith("| ours | 3 |")]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[5] == "-" and cells[7] == "-" and cells[4] == "0.90"


def test_variants_from_run_dirs_are_named_by_their_run_and_a_clash_is_one_error(tmp_path):
    """--variants SWEEP/transport_ours_s0/policy SWEEP/transport_ours_s1/policy: each keeps its
    run's name (keyed by "policy", the second replaced the first in the report before)."""
    import argparse
    import shutil
    from pathlib import Path

    shipped = Path(__file__).resolve().parents[1] / "policies" / "transport_ours"
    dirs = []
    for where in ("a/transport_ours_s0", "a/transport_ours_s1", "b/transport_ours_s1"):
        d = tmp_path / where / "policy"
        shutil.copytree(shipped, d)
        dirs.append(str(d))
    a = argparse.Namespace(robustness_only=False, tasks=["transport"], variants=dirs[:2])
    assert sorted(ev._load_variants(a, tmp_path)) == ["transport_ours_s0", "transport_ours_s1"]
    assert ev.variant_name(tmp_path / "variants" / "transport_ours_paper") == "transport_ours_paper"
    a.variants = dirs[1:]
    with pytest.raises(ev.UsageError, match="a second variant named 'transport_ours_s1'"):
        ev._load_variants(a, tmp_path)


def test_p_orderings_give_the_difference_and_its_standard_error():
    """ETC 11.39 +- 2.6 s over 980 settled trials against Ours 11.46 +- 2.7 s over 984: Ours is
    not shorter, by 0.07 s, and the line says that this is inside a standard error of 0.12 s."""
    def m(mean, std, n):
        return {"mean": mean, "std": std, "n": n, "n_total": 1000}
    rot = {"ours": {"3": {"P": m(11.46, 2.7, 984)}}, "etc": {"3": {"P": m(11.39, 2.6, 980)}},
           "full": {"3": {"P": m(11.20, 2.5, 990)}}}
    (line,) = [x for x in ev._rotation_order_targets(rot) if " P shorter" in x]
    se = math.hypot(2.7 / math.sqrt(984), 2.6 / math.sqrt(980))
    assert f"ours 11.46 (NOT shorter, ETC - ours -0.07 +- {se:.2f} s)" in line
    assert "full 11.20 (shorter, ETC - full +0.19 +- " in line
    assert ev._diff_se(rot, "etc", "ours", "3", "P") == pytest.approx(se)
    rot["etc"]["3"]["P"]["n"] = 1                    # no spread from one trial: no error given
    assert ev._diff_se(rot, "etc", "ours", "3", "P") is None
