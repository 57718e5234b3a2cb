"""The contact wrench estimator's core (etcc_mocap_bridge.wrench_estimator): geometry, the drive
model on a static contact, silence when nothing touches, and on simulated episodes an error well
below the signal's size (the full figures: python -m etcc_mocap_bridge.estimator_eval)."""
import math

import numpy as np
import pytest

from etcc_agent.core.task import load_task, task_path
from etcc_mocap_bridge.wrench_estimator import WrenchEstimator, closest_point


def test_closest_point():
    sq = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    q, d, n = closest_point(np.array([2.0, 0.5]), sq)
    assert q == pytest.approx([1.0, 0.5]) and d == pytest.approx(1.0) and n == pytest.approx([1, 0])
    q, d, n = closest_point(np.array([0.0, 0.8]), sq)
    assert d == pytest.approx(-0.2) and n == pytest.approx([0, 1])
    q, d, n = closest_point(np.array([2.0, 2.0]), sq)
    assert q == pytest.approx([1, 1]) and n == pytest.approx([math.sqrt(0.5)] * 2)


def test_blocked_robot_pushes_with_its_drive_force():
    task = load_task(task_path("rotation"))
    est = WrenchEstimator(task, 2)
    # bar along x at (2, 2); robot 0 below it at x = 2.8 touching, driving +y (into the bar) but
    # not moving; robot 1 far away
    R = np.array([[2.8, 2.0 - 0.05 - 0.1, math.pi / 2], [0.5, 0.5, 0.0]])
    P = (2.0, 2.0, 0.0)
    u = np.array([[0.2, 0.0], [0.2, 0.0]])
    f, tau, _ = est.update(0.0, P, R, u)
    assert not f.any() and not tau.any()                   # first period: no velocities yet
    R1 = R.copy()
    R1[1, 0] += 0.02                                      # robot 1 drives freely
    f, tau, info = est.update(0.1, P, R1, u)
    assert info["touching"].tolist() == [True, False] and info["blocked"][0]
    assert f[0] == pytest.approx([0.0, task.agent.drive_force], abs=0.02)   # ridge: 0.1 %
    assert tau[0] == pytest.approx(0.8 * task.agent.drive_force, abs=0.02)   # r x f about (2, 2)
    assert not f[1].any() and tau[1] == 0.0


def test_missing_robot_and_data_gap():
    task = load_task(task_path("transport"))
    est = WrenchEstimator(task, 2)
    R = np.array([[2.0, 2.0, 0.0], [np.nan] * 3])
    est.update(0.0, (2.5, 2.5, 0.0), R, np.zeros((2, 2)))
    f, tau, info = est.update(0.1, (2.5, 2.5, 0.0), R, np.zeros((2, 2)))
    assert np.isnan(info["gap"][1]) and not f.any()
    f, tau, _ = est.update(3.0, (2.5, 2.5, 0.0), R, np.zeros((2, 2)))   # 2.9 s gap
    assert not f.any()


@pytest.mark.parametrize("task_name, n", [("rotation", 4), ("transport", 2)])
def test_error_is_well_below_the_signal(task_name, n):
    from etcc_mocap_bridge.estimator_eval import error_stats, run_episode
    task = load_task(task_path(task_name))
    rs = [run_episode(task, n, s) for s in (0, 1)]
    st = error_stats(np.concatenate([r["true"] for r in rs]),
                     np.concatenate([r["est"] for r in rs]))
    assert st["rmse_tau"] < 0.6 * st["rmse_tau_zero"], st
    assert st["rmse_f"] < 0.7 * st["rmse_f_zero"], st
    assert st["tau_sign_agreement"] > 0.85, st


def test_a_lost_payload_pose_restarts_like_the_first_period():
    """A period without the payload's pose, then one with it: zeros twice (no velocities yet,
    as in the first period), then the blocked robot's drive force again (this crashed on the
    one-pose history once)."""
    task = load_task(task_path("rotation"))
    est = WrenchEstimator(task, 1)
    R = np.array([[2.8, 2.0 - 0.05 - 0.1, math.pi / 2]])
    P, u = (2.0, 2.0, 0.0), np.array([[0.2, 0.0]])
    for k, pose in enumerate([P, P, (np.nan,) * 3, P, P]):
        f, tau, _ = est.update(0.1 * k, pose, R, u)
        if k in (2, 3):
            assert not f.any() and not tau.any(), k
    assert f[0] == pytest.approx([0.0, task.agent.drive_force], abs=0.02)
