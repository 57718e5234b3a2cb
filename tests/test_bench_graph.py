"""etcc bench-graph's figures from telemetry (link_figures) and its before/after table (render)."""
from types import SimpleNamespace as T

from etcc_tools.bench_graph import link_figures, render


def _m(robot, step, peers, gamma, sent=0, got=0, status=0):
    return T(robot=robot, step=step, neighbors=peers, gamma=gamma, messages_sent=sent,
             messages_received=got, estimates_dropped=sent - got, status=status)


def test_link_figures_count_one_sided_links_missed_steps_and_delivery():
    tel = {
        4: {"a": _m("a", 4, ["b"], [True])},                                   # before b is up
        5: {"a": _m("a", 5, ["b"], [True], 5, 5), "b": _m("b", 5, ["a"], [True], 5, 5)},
        6: {"a": _m("a", 6, ["b"], [True], 5, 0), "b": _m("b", 6, ["a"], [False])},  # one-sided
        7: {"a": _m("a", 7, ["b"], [False])},                                  # b missed step 7
        8: {"a": _m("a", 8, ["b"], [True], 5, 4), "b": _m("b", 8, ["a"], [True], 5, 5)},
        9: {"a": _m("a", 9, [], [])},                                          # after the window
    }
    f = link_figures(tel, ["a", "b"])
    assert f["window"] == [5, 8] and f["steps"] == 4
    assert f["one_sided"] == 1 and f["directed_live"] == 5
    assert f["missed_steps"] == {"b": 1} and f["missed_total"] == 1
    assert (f["estimates_sent"], f["estimates_used"]) == (25, 19)
    assert abs(f["delivered_pct"] - 76.0) < 1e-9


def test_render_puts_before_and_after_side_by_side():
    def run(one_sided, speed):
        return {"command": "./etcc bench-graph", "git": "x", "machine": "x86_64, 2 cores",
                "loadavg_before": (1.0, 1, 1), "loadavg_after": (2.0, 2, 2),
                "realtime": {"n_agents": 8, "loadavg": [1.0, 2.0],
                             "links": {"one_sided": one_sided}},
                "episodes": [{"n_agents": 8, "speed_x_realtime": speed, "compute_time": {},
                              "mocap_to_cmd_vel": {},
                              "links": {"one_sided": 0, "missed_total": 0}}]}
    text = "\n".join(render(run(0, 2.5), run(422, 0.5)))
    assert "| figure | before | after |" in text
    assert "| **one-sided links** (target 0) | 422 | 0 |" in text
    assert "| 8 | **speed [x real time]** (target >= 3 at N = 8) | 0.50 | 2.50 |" in text
