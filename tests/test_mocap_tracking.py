"""The bridge's ROS-free frame handling (etcc_mocap_bridge.tracking): how server time maps to ROS
time in each stamp mode, velocities from successive poses, and the tracked/untracked decision."""
import math

import pytest

from etcc_mocap_bridge.client import RigidBodyPose
from etcc_mocap_bridge.tracking import ClockMapper, FrameProcessor, VelocityEstimator


def test_receive_and_server_modes():
    assert ClockMapper("receive").map(5.0, 100.0, 0.004) == pytest.approx(99.996)
    assert ClockMapper("receive").map(5.0, 100.0, None) == 100.0
    assert ClockMapper("server", clock_offset=2.5).map(5.0, 100.0, 0.004) == 7.5
    with pytest.raises(ValueError):
        ClockMapper("gps")


def test_auto_takes_the_least_delayed_frame_and_follows_jumps():
    m = ClockMapper("auto", offset_window=1.0, jump=0.5)
    # server clock = ROS time - 1000 s; receipt delays 3, 1, 7, 2 ms on top of a 4 ms latency
    delays = [0.003, 0.001, 0.007, 0.002]
    stamps = [m.map(10.0 + 0.1 * k, 1010.0 + 0.1 * k + 0.004 + d, 0.004)
              for k, d in enumerate(delays)]
    assert stamps[0] == pytest.approx(1010.003)
    for k in range(1, 4):                       # the offset is the smallest delay so far: 1 ms
        assert stamps[k] == pytest.approx(1010.001 + 0.1 * k)
    # after the window the 1 ms frame is forgotten
    s = [m.map(10.4 + 0.1 * k, 1010.4 + 0.1 * k + 0.004 + 0.002, 0.004) for k in range(12)]
    assert s[-1] == pytest.approx(1010.4 + 1.1 + 0.002)
    # Motive restarted: its clock starts again at 0; the offset is re-estimated, counted
    assert m.map(0.0, 1020.0 + 0.004, 0.004) == pytest.approx(1020.0)
    assert m.resets == 1


def test_velocity_estimator():
    v = VelocityEstimator(window=0.1)
    assert v.add(0.0, (0, 0, 0), 3.1) is None
    out = None
    # 120 Hz, 0.2 m/s along x, yaw rate 1 rad/s across +-pi
    for k in range(1, 30):
        t = k / 120
        out = v.add(t, (0.2 * t, -0.1 * t, 0.0), math.remainder(3.1 + t, 2 * math.pi))
    assert out == pytest.approx((0.2, -0.1, 0.0, 1.0), abs=1e-9)
    assert len(v._h) == 13                       # 0.1 s of 120 Hz frames
    assert v.add(1.0, (0, 0, 0), 0.0) is None   # a gap: a new track
    assert v.add(0.9, (0, 0, 0), 0.0) is None   # time went backwards: a new track


def _pose(i, pos=(1.0, 2.0, 0.0), valid=True, quat=(0.0, 0.0, 0.0, 1.0)):
    return RigidBodyPose(i, f"b{i}", pos, quat, 0.0, valid, 0.0, 0, 0.0, 0.004)


def test_frame_processor_flags_and_repeats():
    fp = FrameProcessor(["payload", "tb3_1", "tb3_2", "tb3_3"], ClockMapper("server"))
    fp.ids = {"payload": 1, "tb3_1": 2, "tb3_2": 3}            # tb3_3 not in MODELDEF
    poses = {1: _pose(1), 2: _pose(2, valid=False), 3: _pose(3, pos=(float("nan"), 0.0, 0.0))}
    r = fp.process(1, 5.0, 0.004, 0.0, poses)
    assert r.publish and r.stamp == 5.0
    assert [b.tracked for b in r.bodies] == [True, False, False, False]
    assert [b.reason for b in r.bodies[1:]] == ["tracking lost", "invalid pose",
                                                "not in the model definitions"]
    assert r.bodies[0].velocity is None
    r = fp.process(2, 5.1, 0.004, 0.0, {1: _pose(1, pos=(1.02, 2.0, 0.0))})
    assert r.bodies[0].velocity == pytest.approx((0.2, 0.0, 0.0))
    assert r.bodies[1].reason == "id 2 not in the frame"
    r = fp.process(3, 5.1, 0.004, 0.0, {1: _pose(1)})            # same timestamp: nothing new
    assert not r.publish and fp.counters["repeated_timestamps"] == 1
    r = fp.process(4, 0.5, 0.004, 0.0, {1: _pose(1)})            # server clock reset
    assert r.publish and fp.counters["server_clock_resets"] == 1 and r.bodies[0].velocity is None
