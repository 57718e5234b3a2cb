"""What the bridge does with a decoded frame, without ROS: stamps, velocities, tracking flags.

* :class:`ClockMapper` maps a frame's server time to ROS time (three modes, below).
* :class:`VelocityEstimator` estimates a body's world-frame velocity from its successive poses.
* :class:`FrameProcessor` turns a frame (``NatNetClient.poses``) into one :class:`BodySample` per
  configured body: tracked (a valid pose, to publish) or not (flagged, never published).

Time. A frame's *server time* is its ``timestamp`` field (seconds, Motive's frame clock: it steps
by exactly 1/rate, so velocity differences carry no network jitter). Its *latency* is
``(stamp_transmit - stamp_camera_mid_exposure) / clock_frequency``: exposure to transmission on the
Motive PC. ``stamp_source`` picks how a frame is stamped in ROS time:

``auto`` (hardware default)
    ``stamp = server_time + offset`` with ``offset = min over the last `offset_window` seconds of
    (receipt - latency - server_time)``, receipt read from the bridge's ROS clock. The network and
    scheduling delays are >= 0, so the least-delayed frame gives the tightest offset; the window
    follows clock drift (Motive's PC and ours drift by tens of ppm). An offset that jumps by more
    than ``jump`` seconds (Motive restarted, its clock reset, playback looped) restarts the
    estimate (counted in ``resets``). The stamp is the mid-exposure instant: the moment the poses
    were true, up to the one-way network delay of the least-delayed frame (sub-millisecond on a
    wired LAN).
``receive``
    ``stamp = receipt - latency``: no state, but every frame carries its own network and
    scheduling jitter.
``server``
    ``stamp = server_time + clock_offset`` (a fixed parameter, 0 by default): for a server whose
    clock *is* ROS time, e.g. the NatNet emulator serving the simulator's sim time.

Stamps of successive frames never go backwards: a mapped stamp at or before the previous one is
counted (``non_monotonic``) and the frame is not published (the caller skips it).
"""
from __future__ import annotations

import collections
import math
from dataclasses import dataclass
from typing import Deque, Dict, Mapping, Optional, Sequence, Tuple

STAMP_SOURCES = ("auto", "receive", "server")


class ClockMapper:
    def __init__(self, mode: str = "auto", clock_offset: float = 0.0, offset_window: float = 10.0,
                 jump: float = 0.5):
        if mode not in STAMP_SOURCES:
            raise ValueError(f"stamp_source must be one of {STAMP_SOURCES}, not {mode!r}")
        self.mode = mode
        self.fixed_offset = float(clock_offset)
        self.window = float(offset_window)
        self.jump = float(jump)
        self._samples: Deque[Tuple[float, float]] = collections.deque()  # (server time, offset)
        self.offset: Optional[float] = None
        self.resets = 0

    def reset(self) -> None:
        self._samples.clear()
        self.offset = None

    def map(self, server_time: float, receipt: float, latency: Optional[float]) -> float:
        """ROS time [s] of the frame (see the module docstring)."""
        lat = latency if latency is not None and 0.0 <= latency < 1.0 else 0.0
        if self.mode == "receive":
            return receipt - lat
        if self.mode == "server":
            return server_time + self.fixed_offset
        sample = receipt - lat - server_time
        if self.offset is not None and abs(sample - self.offset) > self.jump:
            self.resets += 1
            self.reset()
        s = self._samples
        s.append((server_time, sample))
        while s and (s[0][0] < server_time - self.window or s[0][0] > server_time):
            s.popleft()
        self.offset = min(o for _, o in s)
        return server_time + self.offset


class VelocityEstimator:
    """World-frame velocity of one body: the least-squares slope of position and (unwrapped) yaw
    over the samples of the last ``window`` seconds of server time (at least the last two).

    At 10 Hz with the default window 0.1 s this is the finite difference of the last two frames,
    the body's mean velocity over the last period; at 120 Hz the same window fits a line through
    13 frames, which averages the per-frame position noise down (noise of the slope ~ sigma /
    (window * sqrt(n/12))) at a lag of half the window."""

    def __init__(self, window: float = 0.1, max_gap: float = 0.5):
        self.window = float(window)
        self.max_gap = float(max_gap)
        self._h: Deque[Tuple[float, float, float, float, float]] = collections.deque()
        self._yaw_unwrapped = 0.0

    def reset(self) -> None:
        self._h.clear()

    def add(self, t: float, pos: Sequence[float], yaw: float):
        """Add a sample; returns ``(vx, vy, vz, yaw_rate)`` or None (fewer than two samples)."""
        h = self._h
        if h and (t <= h[-1][0] or t - h[-1][0] > self.max_gap):
            h.clear()                         # time went backwards or a gap: a new track
        if h:
            prev_yaw = h[-1][4]
            yaw_u = prev_yaw + math.remainder(yaw - prev_yaw, 2 * math.pi)
        else:
            yaw_u = yaw
        h.append((t, float(pos[0]), float(pos[1]), float(pos[2]), yaw_u))
        while len(h) > 2 and h[0][0] < t - self.window - 1e-9:
            h.popleft()
        if len(h) < 2:
            return None
        n = len(h)
        tm = sum(s[0] for s in h) / n
        den = sum((s[0] - tm) ** 2 for s in h)
        if den <= 0.0:
            return None
        out = []
        for k in (1, 2, 3, 4):
            m = sum(s[k] for s in h) / n
            out.append(sum((s[0] - tm) * (s[k] - m) for s in h) / den)
        return tuple(out)


@dataclass(frozen=True)
class BodySample:
    """One configured body in one frame."""
    name: str
    tracked: bool                     # a valid pose this frame (published); False: flagged only
    reason: str = ""                  # why not tracked
    pos: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: Tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    yaw: float = 0.0
    velocity: Optional[Tuple[float, float, float]] = None   # None until two samples
    yaw_rate: Optional[float] = None


@dataclass(frozen=True)
class FrameResult:
    frame_number: int
    server_time: float
    stamp: float                      # ROS time [s]
    bodies: Tuple[BodySample, ...]    # configured order (payload first)
    publish: bool                     # False: a repeated or non-monotonic frame (nothing new)


class FrameProcessor:
    """Configured bodies -> samples, frame by frame. ``ids`` maps body names to streaming ids
    (``robots.resolve_ids``); update it when the model definitions change."""

    MAX_ABS = 1e4     # |position| [m] beyond which a 'valid' pose is treated as corrupt

    def __init__(self, names: Sequence[str], clock: ClockMapper, velocity_window: float = 0.1):
        self.names = tuple(names)
        self.clock = clock
        self.ids: Dict[str, int] = {}
        self.vel = {n: VelocityEstimator(velocity_window) for n in self.names}
        self.last_server_time: Optional[float] = None
        self.last_stamp: Optional[float] = None
        self.counters: collections.Counter = collections.Counter()

    def process(self, frame_number: int, server_time: float, latency: Optional[float],
                receipt: float, poses: Mapping[int, object]) -> FrameResult:
        """``poses``: ``{id: RigidBodyPose}`` of the frame (ROS Z-up, client.poses)."""
        c = self.counters
        if self.last_server_time is not None and server_time < self.last_server_time - 1.0:
            c["server_clock_resets"] += 1      # Motive restarted or playback looped
            self.clock.reset()
            for v in self.vel.values():
                v.reset()
            self.last_stamp = None
            self.last_server_time = None
        repeated = self.last_server_time is not None and server_time <= self.last_server_time
        if repeated:
            c["repeated_timestamps"] += 1
            stamp = self.last_stamp if self.last_stamp is not None else 0.0
        else:
            stamp = self.clock.map(server_time, receipt, latency)
            if self.last_stamp is not None and stamp <= self.last_stamp:
                c["non_monotonic"] += 1
                repeated = True
                stamp = self.last_stamp
            else:
                self.last_server_time = server_time
                self.last_stamp = stamp
        out = []
        for name in self.names:
            bid = self.ids.get(name)
            rb = poses.get(bid) if bid is not None else None
            if bid is None:
                out.append(BodySample(name, False, "not in the model definitions"))
            elif rb is None:
                out.append(BodySample(name, False, f"id {bid} not in the frame"))
            elif not rb.tracking_valid:
                out.append(BodySample(name, False, "tracking lost"))
            elif not (all(math.isfinite(x) and abs(x) < self.MAX_ABS for x in rb.pos)
                      and all(math.isfinite(x) for x in rb.quat)
                      and sum(x * x for x in rb.quat) > 0.5):
                c["invalid_poses"] += 1
                out.append(BodySample(name, False, "invalid pose"))
            else:
                vel = None if repeated else self.vel[name].add(server_time, rb.pos, rb.yaw)
                out.append(BodySample(name, True, "", tuple(rb.pos), tuple(rb.quat), rb.yaw,
                                      None if vel is None else vel[:3],
                                      None if vel is None else vel[3]))
                continue
            self.vel[name].reset()             # a gap in tracking starts a new velocity track
        return FrameResult(frame_number, server_time, stamp, tuple(out), not repeated)
