"""A NatNet server that impersonates OptiTrack Motive (no rclpy), for tests and the simulator.

It answers CONNECT (and DISCOVERY) with SERVERINFO for the chosen bitstream version (3.0, 3.1, 4.0,
4.1), REQUEST_MODELDEF with MODELDEF for its rigid bodies, ECHOREQUEST, REQUEST_FRAMEOFDATA, a few
text REQUESTs (``FrameRate``, ``AnalogSamplesPerMocapFrame``; others get UNRECOGNIZED_REQUEST as
from Motive 2.1), and streams FRAMEOFDATA at a fixed rate from a callable that returns the current
poses:

* unicast: to every client that sent CONNECT, at the address the CONNECT came from (NatNet's
  unicast clients read frames on their command socket; see docs/natnet.md);
* multicast: to ``multicast_group:data_port`` on ``multicast_interface`` (loopback by default).

Poses come in the ROS world frame (Z-up, REP-103), as the simulator has them; ``up_axis="y"``
streams them as Motive does by default (Y-up, converted with :func:`natnet.zup_to_yup`), ``"z"`` as
Motive does when told to stream Z-up.

Drive it without threads with :meth:`NatNetEmulator.poll` (tests), or :meth:`start` a background
thread. ``python -m etcc_mocap_bridge.emulator --help`` runs one from the command line.
"""
from __future__ import annotations

import argparse
import collections
import logging
import math
import select
import socket
import threading
import time
from dataclasses import dataclass
from typing import Callable, Dict, Mapping, Optional, Sequence, Tuple

from . import natnet as nn

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]
PoseSource = Callable[[], Mapping[int, Tuple[Sequence[float], Sequence[float]]]]

DEFAULT_MULTICAST_GROUP = "239.255.42.99"


@dataclass(frozen=True)
class EmulatedBody:
    """A rigid body the emulator announces: streaming id, name and marker offsets (body frame,
    Z-up convention like the poses; converted with the stream when ``up_axis="y"``)."""
    id: int
    name: str
    markers: Tuple[Vec3, ...] = ()


def _app_version_for(version) -> Tuple[int, int, int, int]:
    # Motive releases that first shipped each bitstream (2.1 -> 3.0 as in the capture)
    return {(3, 0): (2, 1, 0, 0), (3, 1): (2, 2, 0, 0), (4, 0): (3, 0, 0, 0),
            (4, 1): (3, 1, 0, 0)}[tuple(version)]


class NatNetEmulator:
    """Motive-like NatNet server. Bind to 127.0.0.1 with ``command_port=0`` for an ephemeral port
    (read it back from :attr:`command_address`)."""

    def __init__(self, bodies: Sequence[EmulatedBody], pose_source: PoseSource, *,
                 version=(3, 0), rate_hz: float = 120.0, multicast: bool = False,
                 multicast_group: str = DEFAULT_MULTICAST_GROUP,
                 multicast_interface: str = "127.0.0.1", multicast_ttl: int = 1,
                 bind_address: str = "127.0.0.1", command_port: int = 1510, data_port: int = 1511,
                 up_axis: str = "z", server_name: str = "Motive",
                 app_version: Optional[Sequence[int]] = None, clock_frequency: int = 10_000_000,
                 mean_error: float = 2e-4, stream_markers: bool = False,
                 unicast_timeout: Optional[float] = None,
                 clock: Callable[[], float] = time.monotonic,
                 frame_time: Optional[Callable[[], float]] = None,
                 logger: Optional[logging.Logger] = None):
        self.version = nn.normalize_version(version)
        if up_axis not in ("y", "z"):
            raise ValueError(f"up_axis must be 'y' or 'z', not {up_axis!r}")
        if not rate_hz > 0:
            raise ValueError("rate_hz must be positive")
        self.bodies = tuple(bodies)
        self.pose_source = pose_source
        self.rate_hz = float(rate_hz)
        self.multicast = bool(multicast)
        self.multicast_group = multicast_group
        self.multicast_interface = multicast_interface
        self.multicast_ttl = int(multicast_ttl)
        self.bind_address = bind_address
        self.up_axis = up_axis
        self.server_name = server_name
        self.app_version = tuple(app_version) if app_version else _app_version_for(self.version)
        self.clock_frequency = int(clock_frequency)
        self.mean_error = float(mean_error)
        self.stream_markers = bool(stream_markers)
        self.unicast_timeout = unicast_timeout
        self.clock = clock
        self.frame_time = frame_time
        self.log = logger or logging.getLogger("etcc_mocap_bridge.emulator")
        self.counters: collections.Counter = collections.Counter()
        self.clients: Dict[Tuple[str, int], float] = {}  # unicast client address -> last heard
        self.frame_number = 0
        self._want_command_port = command_port
        self._data_port = data_port
        self._cmd: Optional[socket.socket] = None
        self._data: Optional[socket.socket] = None
        self._t0 = 0.0
        self._next_frame = 0.0
        self._models_changed = False
        self._thread: Optional[threading.Thread] = None
        self._stop = threading.Event()
        self._lock = threading.RLock()

    # ------------------------------------------------------------------ life cycle

    def open(self) -> "NatNetEmulator":
        if self._cmd is not None:
            return self
        cmd = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            cmd.bind((self.bind_address, self._want_command_port))
            cmd.setblocking(False)
            data = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            data.bind((self.bind_address, 0))
            if self.multicast:
                data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, self.multicast_ttl)
                data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
                data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF,
                                socket.inet_aton(self.multicast_interface))
        except OSError:
            cmd.close()
            raise
        self._cmd, self._data = cmd, data
        self._t0 = self.clock()
        self._next_frame = self._t0
        self.log.info("NatNet emulator %s on %s:%d (NatNet %d.%d, %s, %s-up, %.0f Hz)",
                      self.server_name, *self.command_address, *self.version,
                      f"multicast {self.multicast_group}:{self._data_port}" if self.multicast
                      else "unicast", self.up_axis, self.rate_hz)
        return self

    def close(self) -> None:
        self.stop()
        for s in (self._cmd, self._data):
            if s is not None:
                s.close()
        self._cmd = self._data = None

    def __enter__(self):
        return self.open()

    def __exit__(self, *exc):
        self.close()

    @property
    def command_address(self) -> Tuple[str, int]:
        return self._cmd.getsockname()

    @property
    def data_port(self) -> int:
        """The port multicast frames are sent to (announced in SERVERINFO). Settable, so that a
        test can point it at a client's ephemeral data port."""
        return self._data_port

    @data_port.setter
    def data_port(self, port: int) -> None:
        self._data_port = int(port)

    # ------------------------------------------------------------------ configuration

    def set_bodies(self, bodies: Sequence[EmulatedBody], announce: bool = False) -> None:
        """Change the set of rigid bodies. The next frame carries the 'tracked models changed'
        flag (as Motive's does); ``announce`` also sends the new MODELDEF to every client."""
        with self._lock:
            self.bodies = tuple(bodies)
            self._models_changed = True
            if announce:
                self.send_model_definitions()

    # ------------------------------------------------------------------ messages

    def server_info(self) -> nn.ServerInfo:
        return nn.ServerInfo(self.server_name, self.app_version, self.version + (0, 0),
                             self.clock_frequency, self._data_port, self.multicast,
                             self.multicast_group)

    def _convert(self, pos, quat):
        if self.up_axis == "y":
            return nn.zup_to_yup(pos, quat)
        return (tuple(float(c) for c in pos), tuple(float(c) for c in quat))

    def _convert_vec(self, v):
        return nn.zup_to_yup_vector(v) if self.up_axis == "y" else tuple(float(c) for c in v)

    def model_definitions(self) -> nn.ModelDefinitions:
        four = self.version[0] >= 4
        models = []
        for b in self.bodies:
            markers = tuple(nn.RigidBodyMarkerDescription(
                self._convert_vec(o), i + 1, f"Marker{i + 1}" if four else None)
                for i, o in enumerate(b.markers))
            models.append(nn.RigidBodyDescription(b.name, b.id, -1, (0.0, 0.0, 0.0), markers))
        for b in self.bodies:
            models.append(nn.MarkerSetDescription(
                b.name, tuple(f"Marker{i + 1}" for i in range(len(b.markers)))))
        return nn.ModelDefinitions(tuple(models))

    def ticks(self, t: Optional[float] = None) -> int:
        return int((self.clock() if t is None else t) * self.clock_frequency)

    def build_frame(self, now: Optional[float] = None) -> nn.FrameOfData:
        now = self.clock() if now is None else now
        try:
            poses = self.pose_source() or {}
        except Exception:  # noqa: BLE001 - a broken pose source must not stop the server
            self.log.exception("pose source failed; streaming untracked bodies")
            self.counters["pose_source_errors"] += 1
            poses = {}
        rbs, markersets, labeled = [], [], []
        for b in self.bodies:
            pose = poses.get(b.id)
            if pose is None:  # not tracked this frame
                rbs.append(nn.RigidBodyData(b.id, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), 0.0, 0))
                continue
            pos, quat = self._convert(*pose)
            rbs.append(nn.RigidBodyData(b.id, pos, quat, self.mean_error, nn.TRACKING_VALID))
            if self.stream_markers and b.markers:
                world = [_add(pos, _rotate(quat, self._convert_vec(o))) for o in b.markers]
                markersets.append(nn.MarkerSetData(b.name, tuple(world)))
                labeled += [nn.LabeledMarker((b.id << 16) | (i + 1), w, 0.014, 0x0A,
                                             self.mean_error)
                            for i, w in enumerate(world)]
        with self._lock:
            self.frame_number += 1
            params = 0x02 if self._models_changed else 0
            self._models_changed = False
        if self.frame_time is not None:
            # stamps from another clock (the simulator's): the poses were true at ts, so ts is
            # the timestamp and the mid-exposure stamp; transmission follows 4 ms later
            ts = float(self.frame_time())
            timestamp = ts
            stamp = int(round(ts * self.clock_frequency)) + int(0.004 * self.clock_frequency)
        else:
            timestamp, stamp = now - self._t0, self.ticks(now)
        prec = None
        if self.version >= (4, 1):
            wall = time.time() if self.frame_time is None else timestamp
            prec = (int(wall), int((wall % 1.0) * 2 ** 32))
        return nn.FrameOfData(
            frame_number=self.frame_number, markersets=tuple(markersets),
            rigid_bodies=tuple(rbs), labeled_markers=tuple(labeled),
            timestamp=timestamp,
            stamp_camera_mid_exposure=stamp - int(0.004 * self.clock_frequency),
            stamp_data_received=stamp - int(0.001 * self.clock_frequency), stamp_transmit=stamp,
            precision_timestamp_secs=prec and prec[0],
            precision_timestamp_frac_secs=prec and prec[1], params=params)

    # ------------------------------------------------------------------ sending

    def _sendto(self, sock, data: bytes, addr) -> None:
        try:
            sock.sendto(data, addr)
        except OSError as exc:
            self.counters["send_errors"] += 1
            self.log.debug("send to %s failed: %s", addr, exc)

    def _targets(self):
        if self.multicast:
            return [(self.multicast_group, self._data_port)]
        return list(self.clients)

    def send_raw(self, data: bytes, addr=None) -> None:
        """Send arbitrary bytes (fault injection): to ``addr``, or wherever frames go."""
        for a in ([addr] if addr else self._targets()):
            self._sendto(self._data, bytes(data), a)

    def send_frame(self, frame: Optional[nn.FrameOfData] = None) -> nn.FrameOfData:
        """Build (unless given) and send one frame now."""
        frame = frame or self.build_frame()
        raw = nn.encode_frame(frame, self.version)
        for a in self._targets():
            self._sendto(self._data, raw, a)
        self.counters["frames_sent"] += 1
        return frame

    def push_frame(self) -> nn.FrameOfData:
        """Send a frame now (new data arrived) and restart the rate timer from here, as a
        stream that is driven by its source rather than by its own clock."""
        with self._lock:
            frame = self.send_frame(self.build_frame())
            self._next_frame = self.clock() + 1.0 / self.rate_hz
        return frame

    def send_model_definitions(self, addr=None) -> None:
        raw = nn.encode_model_definitions(self.model_definitions(), self.version)
        if addr is not None:
            self._sendto(self._cmd, raw, addr)
        elif self.multicast:
            self._sendto(self._data, raw, (self.multicast_group, self._data_port))
        else:
            for a in list(self.clients):
                self._sendto(self._cmd, raw, a)
        self.counters["modeldefs_sent"] += 1

    # ------------------------------------------------------------------ receiving

    def _handle(self, data: bytes, addr, now: float) -> None:
        try:
            msg = nn.decode_packet(data)  # commands need no version
        except nn.NatNetError as exc:
            self.counters["bad_packets"] += 1
            self.counters["error_" + exc.kind] += 1
            self.log.debug("bad command packet from %s: %s", addr, exc)
            return
        kind = type(msg).__name__
        self.counters["cmd_" + kind] += 1
        if addr in self.clients:
            self.clients[addr] = now
        if isinstance(msg, nn.Discovery):
            self._sendto(self._cmd, nn.encode_server_info(self.server_info()), addr)
        elif isinstance(msg, nn.Connect):
            self.clients[addr] = now
            self._sendto(self._cmd, nn.encode_server_info(self.server_info()), addr)
        elif isinstance(msg, nn.RequestModelDef):
            self.send_model_definitions(addr)
        elif isinstance(msg, nn.RequestFrameOfData):
            self._sendto(self._cmd, nn.encode_frame(self.build_frame(now), self.version), addr)
        elif isinstance(msg, nn.EchoRequest):
            self._sendto(self._cmd, nn.encode_echo_response(msg.stamp, self.ticks(now)), addr)
        elif isinstance(msg, nn.Disconnect):
            self.clients.pop(addr, None)
        elif isinstance(msg, nn.Request):
            cmd = msg.command.split(",", 1)[0]
            if cmd == "FrameRate":
                self._sendto(self._cmd, nn.encode_response(float(self.rate_hz)), addr)
            elif cmd == "AnalogSamplesPerMocapFrame":
                self._sendto(self._cmd, nn.encode_response(0), addr)
            else:
                self._sendto(self._cmd, nn.encode_unrecognized(
                    nn.encode_connect(self.server_name, self.app_version, self.version)[4:]), addr)

    def _expire_clients(self, now: float) -> None:
        if self.unicast_timeout is None:
            return
        for addr, seen in list(self.clients.items()):
            if now - seen > self.unicast_timeout:
                del self.clients[addr]
                self.counters["clients_timed_out"] += 1
                self.log.info("unicast client %s timed out", addr)

    def poll(self, timeout: float = 0.0) -> int:
        """Serve commands and send the frames that are due, for up to ``timeout`` seconds.
        Returns the number of frames sent. Never raises on bad input."""
        if self._cmd is None:
            raise RuntimeError("emulator is not open")
        deadline = self.clock() + max(0.0, timeout)
        sent = 0
        period = 1.0 / self.rate_hz
        while True:
            now = self.clock()
            if now >= self._next_frame:
                with self._lock:
                    self.send_frame(self.build_frame(now))
                sent += 1
                self._next_frame += period
                if self._next_frame < now:  # fell behind: skip, do not burst
                    self.counters["frames_skipped"] += int((now - self._next_frame) / period) + 1
                    self._next_frame = now + period
            wait = max(0.0, min(deadline, self._next_frame) - self.clock())
            try:
                ready, _, _ = select.select([self._cmd], [], [], wait)
            except (OSError, ValueError):
                break
            if ready:
                for _ in range(1000):
                    try:
                        data, addr = self._cmd.recvfrom(65536)
                    except (BlockingIOError, InterruptedError):
                        break
                    except OSError as exc:  # e.g. ICMP port unreachable from a closed client
                        self.counters["socket_errors"] += 1
                        self.log.debug("command socket: %s", exc)
                        continue
                    with self._lock:
                        self._handle(data, addr, self.clock())
            self._expire_clients(self.clock())
            if self.clock() >= deadline:
                break
        return sent

    # ------------------------------------------------------------------ background thread

    def start(self) -> "NatNetEmulator":
        """Serve from a background thread until :meth:`stop`."""
        self.open()
        if self._thread is None:
            self._stop.clear()
            self._thread = threading.Thread(target=self._run, name="natnet-emulator", daemon=True)
            self._thread.start()
        return self

    def _run(self) -> None:
        while not self._stop.is_set():
            self.poll(0.05)

    def stop(self) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            self._thread = None


def _rotate(q, v) -> Vec3:
    x, y, z, w = q
    vx, vy, vz = v
    # v + 2w (u x v) + 2 u x (u x v), u = (x, y, z)
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    ccx, ccy, ccz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (vx + 2 * (w * cx + ccx), vy + 2 * (w * cy + ccy), vz + 2 * (w * cz + ccz))


def _add(a, b) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def circling_poses(n: int, radius: float = 1.0, period: float = 20.0,
                   clock: Callable[[], float] = time.monotonic) -> PoseSource:
    """A pose source for demos and tests: ``n`` bodies (ids 1..n) on a circle, facing along it."""
    t0 = clock()

    def poses():
        t = clock() - t0
        out = {}
        for i in range(n):
            a = 2 * math.pi * (t / period + i / max(n, 1))
            yaw = a + math.pi / 2
            out[i + 1] = ((radius * math.cos(a), radius * math.sin(a), 0.0),
                          (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)))
        return out
    return poses


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="NatNet server emulator: bodies circling in the arena")
    ap.add_argument("--bodies", type=int, default=3)
    ap.add_argument("--version", default="3.0",
                    choices=[f"{a}.{b}" for a, b in nn.SUPPORTED_VERSIONS])
    ap.add_argument("--rate", type=float, default=120.0)
    ap.add_argument("--multicast", action="store_true")
    ap.add_argument("--group", default=DEFAULT_MULTICAST_GROUP)
    ap.add_argument("--interface", default="127.0.0.1", help="multicast interface address")
    ap.add_argument("--bind", default="127.0.0.1")
    ap.add_argument("--command-port", type=int, default=1510)
    ap.add_argument("--data-port", type=int, default=1511)
    ap.add_argument("--up-axis", default="y", choices=["y", "z"])
    ap.add_argument("--duration", type=float, default=0.0, help="seconds; 0 = until Ctrl-C")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    bodies = [EmulatedBody(i + 1, f"tb3_{i + 1}", ((0.05, 0.0, 0.1), (-0.03, 0.04, 0.1),
                                                   (-0.03, -0.04, 0.12)))
              for i in range(args.bodies)]
    emu = NatNetEmulator(bodies, circling_poses(args.bodies),
                         version=tuple(int(x) for x in args.version.split(".")),
                         rate_hz=args.rate, multicast=args.multicast, multicast_group=args.group,
                         multicast_interface=args.interface, bind_address=args.bind,
                         command_port=args.command_port, data_port=args.data_port,
                         up_axis=args.up_axis, stream_markers=True)
    end = time.monotonic() + args.duration if args.duration > 0 else math.inf
    with emu:
        try:
            while time.monotonic() < end:
                emu.poll(min(1.0, end - time.monotonic()))
        except KeyboardInterrupt:
            pass
    print(dict(emu.counters))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
