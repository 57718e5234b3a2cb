"""`benchmarks/transport_overlap.py` (issue 10): why a student misses a world its teacher brings in.

`classify` sorts the worlds only the teacher brings in into stalls (the payload did not move),
detours (the student's agents drove much further) and late arrivals (the rest); `_run` measures
what it reads from a rollout: the payload's and the agents' paths, an agent pushing alone while
the other turns on the spot, and that agent's yaw-rate sign changes.
"""
import sys

import numpy as np
import pytest

from test_cli import ROOT

pytest.importorskip("pymunk")
sys.path.insert(0, str(ROOT / "benchmarks"))

import transport_overlap as to  # noqa: E402

from etcc_agent.core.task import load_task  # noqa: E402
from etcc_training.train import world_seed  # noqa: E402


def _r(e, payload_path, agent_path):
    return {"e": np.asarray(e, float), "payload_path": np.asarray(payload_path, float),
            "agent_path": np.asarray(agent_path, float)}


def test_classify_sorts_the_teachers_worlds_into_stall_detour_late():
    tol = 0.1
    #          both  s-only neither stall   detour  late   stall+detour(stall wins)
    stu = _r([0.05, 0.05, 0.5, 0.5, 0.3, 0.2, 0.5],
             [0.6, 0.6, 0.0, 0.01, 0.6, 0.5, 0.02],
             [[2, 2], [2, 2], [1, 1], [1, 1], [3.0, 2.6], [2, 2.4], [3, 3]])
    tea = _r([0.05, 0.5, 0.5, 0.05, 0.05, 0.05, 0.05],
             [0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6],
             [[2, 2], [2, 2], [2, 2], [2, 2], [2.2, 2.4], [2, 2], [2, 2]])
    assert list(to.classify(stu, tea, tol)) == [
        "both", "student only", "neither", "stall", "detour", "late", "stall"]
    # the detour threshold is the summed extra path: 1.0 m more is a detour, 0.99 m is late
    stu["agent_path"][5] = [2.5, 2.49]
    assert to.classify(stu, tea, tol)[5] == "late"
    stu["agent_path"][5] = [2.5, 2.5]
    assert to.classify(stu, tea, tol)[5] == "detour"


def test_run_reads_paths_pushing_alone_and_yaw_flips_from_the_rollout():
    from etcc_agent.core.teacher import TransportTeacher
    task = load_task("transport").with_randomization(False)
    seeds = [world_seed(99, 1000)]
    teacher = TransportTeacher(task)
    # agent 0 is the teacher, which reaches the payload and pushes; agent 1 turns on the spot,
    # flipping its yaw rate every step: it never moves, so agent 0 pushes alone and the payload,
    # which one agent cannot move, stays where it is (the stalls the script counts)

    def act(obs, st):
        a = np.asarray(teacher.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None]))
        a[:, 1, :2] = 0.0, task.agent.w_max * (1 if act.k % 2 else -1)
        act.k += 1
        return a
    act.k = 0
    T = task.control.steps
    r = to._run(task, seeds, "nocom", act, T)
    assert r["e"].shape == r["arrive"].shape == r["payload_path"].shape == (1,)
    assert r["agent_path"][0, 1] < 0.02 < 1.0 < r["agent_path"][0, 0], r["agent_path"]
    assert r["payload_path"][0] < to.STALL_PATH_M and np.isnan(r["arrive"][0])
    assert 0.5 < r["alone"][0] < 1.0                  # from the moment agent 0 touches it
    assert r["spot"][0] == 1.0
    assert r["flips_per_s"][0] > 0.9 / task.control.dT   # a flip every step
    # and the teacher alone on both agents moves it: a stall is the student's
    r2 = to._run(task, seeds, "nocom", lambda o, st: teacher.act(
        o, st["goal_pos"][:, None, :], st["goal_yaw"][:, None]), T)
    assert r2["payload_path"][0] > 0.3 and r2["alone"][0] < r["alone"][0]
    assert list(to.classify(r, r2, task.success.position_tol)) == (
        ["stall"] if r2["e"][0] <= task.success.position_tol else ["neither"])
