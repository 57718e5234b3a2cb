"""A socket-level NatNet client (no rclpy, no threads): connect, learn the version, keep the model
definitions, receive frames unicast or multicast, survive anything the network delivers.

    client = NatNetClient("192.168.0.106", local_address="192.168.0.100", multicast=True,
                          up_axis="y")
    with client:
        while running:
            for frame in client.poll(0.1):
                poses = client.poses(frame)   # {id: RigidBodyPose} in ROS Z-up
            if client.silent: ...

What it does on its own, from :meth:`NatNetClient.poll`:

* sends CONNECT (every ``connect_interval`` until SERVERINFO arrives) and decodes everything with
  the server's NatNet version from then on (``assume_version`` decodes frames before that, e.g. when
  the command port is firewalled);
* requests MODELDEF after SERVERINFO, again while none has arrived, when a frame carries a
  rigid-body id the definitions do not name, and when a frame says "tracked models changed" (all
  rate-limited by ``modeldef_interval``); a MODELDEF the server sends by itself replaces the old
  one;
* in unicast mode sends KEEPALIVE every ``keepalive_interval``; frames arrive on the command socket
  (multicast frames on the data socket: both are read, whatever arrives where);
* reports silence: :attr:`silent` once no frame has arrived for ``silence_timeout`` seconds (logged,
  counted, ``on_silence(True/False)``), and reconnects while silent (a restarted Motive forgets its
  unicast clients and may come back with another version);
* never raises on bad input: undecodable packets, stale and duplicate frames, socket errors (ICMP
  "port unreachable" surfaces as ConnectionRefusedError on Linux) are counted in :attr:`counters`
  and logged at a limited rate.

Sockets bind to any address and port, 127.0.0.1 and port 0 (ephemeral) included, so tests run on
loopback next to :mod:`etcc_mocap_bridge.emulator`.
"""
from __future__ import annotations

import collections
import logging
import select
import socket
import sys
import time
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Tuple

from . import natnet as nn

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]

DEFAULT_MULTICAST_GROUP = "239.255.42.99"


@dataclass(frozen=True)
class RigidBodyPose:
    """One rigid body of a frame, in the ROS world frame (Z-up, REP-103)."""
    id: int
    name: Optional[str]       # from MODELDEF; None until the definitions name this id
    pos: Vec3
    quat: Quat                # (qx, qy, qz, qw)
    yaw: float                # heading about +z, (-pi, pi]
    tracking_valid: bool
    mean_error: float
    frame_number: int
    received: float           # client clock (``clock``, monotonic by default) at receipt
    server_latency: Optional[float]  # seconds, camera mid-exposure -> transmit, server clock


class NatNetClient:
    """NatNet client driven by :meth:`poll`. ``up_axis`` is the axis Motive streams as up ('y' is
    Motive's default, 'z' when "Up Axis: Z" is set in its streaming pane); it decides how
    :meth:`poses` converts to ROS Z-up and must be given, as a wrong guess silently tilts every
    pose."""

    #: A frame at most this many numbers behind the latest is a network reordering (dropped);
    #: further back, the server restarted or its playback looped (accepted, counted).
    REORDER_WINDOW = 10

    def __init__(self, server_address: str = "127.0.0.1", *, up_axis: str,
                 local_address: str = "0.0.0.0", multicast: bool = True,
                 multicast_group: str = DEFAULT_MULTICAST_GROUP, command_port: int = 1510,
                 data_port: int = 1511, local_command_port: int = 0,
                 assume_version=None, silence_timeout: float = 1.0, connect_interval: float = 1.0,
                 keepalive_interval: float = 1.0, modeldef_interval: float = 1.0,
                 recv_buffer_bytes: int = 1 << 22, max_packets_per_poll: int = 2000,
                 name: str = "etcc", clock: Callable[[], float] = time.monotonic,
                 logger: Optional[logging.Logger] = None,
                 on_frame: Optional[Callable[[nn.FrameOfData], None]] = None,
                 on_model_definitions: Optional[Callable[[nn.ModelDefinitions], None]] = None,
                 on_server_info: Optional[Callable[[nn.ServerInfo], None]] = None,
                 on_silence: Optional[Callable[[bool], None]] = None):
        if up_axis not in ("y", "z"):
            raise ValueError(f"up_axis must be 'y' or 'z', not {up_axis!r}")
        self.server_address = server_address
        self.up_axis = up_axis
        self.local_address = local_address
        self.multicast = bool(multicast)
        self.multicast_group = multicast_group
        self.command_port = int(command_port)
        self.data_port = int(data_port)
        self.local_command_port = int(local_command_port)
        self.assume_version = nn.normalize_version(assume_version) if assume_version else None
        self.silence_timeout = float(silence_timeout)
        self.connect_interval = float(connect_interval)
        self.keepalive_interval = float(keepalive_interval)
        self.modeldef_interval = float(modeldef_interval)
        self.recv_buffer_bytes = int(recv_buffer_bytes)
        self.max_packets_per_poll = int(max_packets_per_poll)
        self.name = name
        self.clock = clock
        self.log = logger or logging.getLogger("etcc_mocap_bridge.client")
        self.on_frame = on_frame
        self.on_model_definitions = on_model_definitions
        self.on_server_info = on_server_info
        self.on_silence = on_silence

        self.counters: collections.Counter = collections.Counter()
        self.server_info: Optional[nn.ServerInfo] = None
        self.version: Optional[Tuple[int, int]] = None     # the version frames are decoded with
        self.models: Optional[nn.ModelDefinitions] = None
        self.rigid_body_names: Dict[int, str] = {}
        self.last_frame: Optional[nn.FrameOfData] = None
        self.last_frame_time: Optional[float] = None
        self.last_response: Optional[object] = None
        self._cmd: Optional[socket.socket] = None
        self._data: Optional[socket.socket] = None
        self._server_ip: Optional[str] = None
        self._opened_at = 0.0
        self._next_connect = 0.0
        self._next_keepalive = 0.0
        self._next_modeldef = 0.0
        self._modeldef_wanted = False
        self._silent = False
        self._error_logs: collections.Counter = collections.Counter()
        self._awaiting_names: set = set()  # unnamed ids seen since the last MODELDEF request
        self._receipts: collections.deque = collections.deque(maxlen=4096)  # frame receipt times
        self._undefined_ids: set = set()   # ids a MODELDEF answered without naming them

    # ------------------------------------------------------------------ sockets

    def open(self) -> "NatNetClient":
        """Create and bind the sockets (and join the multicast group). Raises OSError if the
        network set-up itself fails: that is configuration, not input."""
        if self._cmd is not None:
            return self
        self._server_ip = socket.gethostbyname(self.server_address)
        cmd = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        data = None
        try:
            self._rcvbuf(cmd)
            cmd.bind((self.local_address, self.local_command_port))
            cmd.setblocking(False)
            if self.multicast:
                data = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                data.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                if hasattr(socket, "SO_REUSEPORT"):
                    try:
                        data.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
                    except OSError:
                        pass
                self._rcvbuf(data)
                # On Linux, binding to the group keeps other traffic to the port out; Windows
                # cannot bind to a multicast address.
                data.bind((self.multicast_group if sys.platform != "win32" else "", self.data_port))
                iface = (self.local_address if self.local_address not in ("", "0.0.0.0")
                         else "0.0.0.0")
                data.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                                socket.inet_aton(self.multicast_group) + socket.inet_aton(iface))
                data.setblocking(False)
        except OSError:
            cmd.close()
            if data is not None:
                data.close()
            raise
        self._cmd, self._data = cmd, data
        now = self.clock()
        self._opened_at = now
        self._next_connect = now
        self._next_keepalive = now
        self.log.info("NatNet client: server %s:%d, %s, command socket %s:%d",
                      self._server_ip, self.command_port,
                      f"multicast {self.multicast_group}:{self.data_address[1]}" if self.multicast
                      else "unicast", *self.command_address)
        self._tick(now)
        return self

    def _rcvbuf(self, s: socket.socket) -> None:
        try:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, self.recv_buffer_bytes)
        except OSError:
            self.counters["rcvbuf_refused"] += 1

    def close(self) -> None:
        if self._cmd is not None and self.server_info is not None and not self.multicast:
            self._send(nn.encode_disconnect())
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
    def data_address(self) -> Optional[Tuple[str, int]]:
        return self._data.getsockname() if self._data is not None else None

    # ------------------------------------------------------------------ state

    @property
    def connected(self) -> bool:
        """SERVERINFO received with a supported version."""
        return self.server_info is not None and self.version is not None

    @property
    def silent(self) -> bool:
        return self._silent

    def seconds_since_last_frame(self, now: Optional[float] = None) -> float:
        now = self.clock() if now is None else now
        return now - (self.last_frame_time if self.last_frame_time is not None else self._opened_at)

    def frame_rate_hz(self, window: float = 1.0, now: Optional[float] = None) -> float:
        """Frames received per second over the last ``window`` seconds (drops lower it)."""
        now = self.clock() if now is None else now
        times = [t for t in self._receipts if now - t <= window]
        if len(times) < 2 or times[-1] <= times[0]:
            return 0.0
        return (len(times) - 1) / (times[-1] - times[0])

    def status(self) -> dict:
        """A summary for diagnostics (the bridge node's status message)."""
        return {
            "connected": self.connected,
            "server": self.server_info.name if self.server_info else None,
            "natnet_version": self.version,
            "silent": self.silent,
            "seconds_since_last_frame": self.seconds_since_last_frame(),
            "last_frame_number": self.last_frame.frame_number if self.last_frame else None,
            "frame_rate_hz": self.frame_rate_hz(),
            "rigid_bodies": dict(self.rigid_body_names),
            "counters": dict(self.counters),
        }

    # ------------------------------------------------------------------ sending

    def _send(self, data: bytes) -> None:
        if self._cmd is None:
            return
        try:
            self._cmd.sendto(data, (self._server_ip, self.command_port))
        except OSError as exc:
            self.counters["send_errors"] += 1
            self._log_limited("send_error", "send to %s:%d failed: %s", self._server_ip,
                              self.command_port, exc)

    def request_model_definitions(self) -> None:
        self._send(nn.encode_request_modeldef())
        self.counters["modeldef_requests"] += 1
        self._next_modeldef = self.clock() + self.modeldef_interval

    def send_request(self, command: str) -> None:
        """A text command (``FrameRate``, ``TimelinePlay``...); the answer lands in
        :attr:`last_response`."""
        self._send(nn.encode_request(command))

    def _want_modeldef(self, now: float, why: str) -> None:
        self._modeldef_wanted = True
        if now >= self._next_modeldef and self.connected:
            self.log.info("requesting model definitions (%s)", why)
            self.request_model_definitions()

    # ------------------------------------------------------------------ timers

    def _tick(self, now: float) -> None:
        if self._cmd is None:
            return
        silent_for = self.seconds_since_last_frame(now)
        if not self._silent and silent_for > self.silence_timeout:
            self._silent = True
            self.counters["silences"] += 1
            self.log.warning("no NatNet frame for %.1f s (server %s)", silent_for, self._server_ip)
            if self.on_silence:
                self.on_silence(True)
        # CONNECT until SERVERINFO; again while silent (Motive restarted, unicast client lost)
        if (self.server_info is None or self._silent) and now >= self._next_connect:
            self._send(nn.encode_connect(self.name, (0, 1, 0, 0), (4, 1, 0, 0)))
            self.counters["connect_sent"] += 1
            self._next_connect = now + self.connect_interval
        if self.connected and (self.models is None or self._modeldef_wanted) \
                and now >= self._next_modeldef:
            self.request_model_definitions()
        if not self.multicast and self.server_info is not None and now >= self._next_keepalive:
            self._send(nn.encode_keep_alive())
            self.counters["keepalive_sent"] += 1
            self._next_keepalive = now + self.keepalive_interval

    def _next_timer(self) -> float:
        """When :meth:`_tick` next has something to do (silence, CONNECT, MODELDEF, KEEPALIVE)."""
        events = []
        if not self._silent:
            last = self.last_frame_time if self.last_frame_time is not None else self._opened_at
            events.append(last + self.silence_timeout + 1e-3)
        if self.server_info is None or self._silent:
            events.append(self._next_connect)
        if self.connected and (self.models is None or self._modeldef_wanted):
            events.append(self._next_modeldef)
        if not self.multicast and self.server_info is not None:
            events.append(self._next_keepalive)
        return min(events) if events else float("inf")

    # ------------------------------------------------------------------ receiving

    def poll(self, timeout: float = 0.0) -> List[nn.FrameOfData]:
        """Wait up to ``timeout`` seconds for packets, handle every packet available (at most
        ``max_packets_per_poll``), run the timers, and return the new frames in arrival order.
        Returns as soon as something was received. Never raises on bad input."""
        if self._cmd is None:
            raise RuntimeError("client is not open")
        frames: List[nn.FrameOfData] = []
        socks = [s for s in (self._cmd, self._data) if s is not None]
        deadline = self.clock() + max(0.0, timeout)
        handled = 0
        while True:
            now = self.clock()
            self._tick(now)
            # sleep until the deadline or the next timer, whichever comes first
            wait = max(0.0, min(deadline, self._next_timer()) - now)
            try:
                ready, _, _ = select.select(socks, [], [], wait)
            except (OSError, ValueError) as exc:
                self.counters["socket_errors"] += 1
                self._log_limited("select", "select failed: %s", exc)
                break
            for s in ready:
                while handled < self.max_packets_per_poll:
                    try:
                        data, addr = s.recvfrom(65536)
                    except (BlockingIOError, InterruptedError):
                        break
                    except OSError as exc:  # ICMP errors from earlier sends, among others
                        self.counters["socket_errors"] += 1
                        self._log_limited("recv", "receive failed: %s", exc)
                        continue
                    handled += 1
                    frame = self._handle(data, addr, "command" if s is self._cmd else "data")
                    if frame is not None:
                        frames.append(frame)
            self._tick(self.clock())
            if handled or self.clock() >= deadline:
                break
        return frames

    def _log_limited(self, key: str, fmt: str, *args) -> None:
        n = self._error_logs[key]
        self._error_logs[key] += 1
        if n < 3 or n % 1000 == 0:
            self.log.warning(fmt + (f" [{n + 1} so far]" if n >= 3 else ""), *args)

    def _decode_version(self):
        return self.version or self.assume_version

    def _handle(self, data: bytes, addr, where: str) -> Optional[nn.FrameOfData]:
        now = self.clock()
        self.counters["packets"] += 1
        if addr[0] != self._server_ip:
            self.counters["packets_from_other_hosts"] += 1
        mid = nn.peek_message_id(data)
        version = self._decode_version()
        if mid in (nn.NAT_FRAMEOFDATA, nn.NAT_MODELDEF) and version is None:
            self.counters["dropped_before_server_info"] += 1
            return None
        try:
            msg = nn.decode_packet(data, version)
        except nn.NatNetError as exc:
            self.counters["bad_packets"] += 1
            self.counters["error_" + exc.kind] += 1
            self._log_limited("bad_" + exc.kind, "bad NatNet packet (%d bytes, id %s) from %s: %s",
                              len(data), mid, addr, exc)
            return None
        except Exception as exc:  # noqa: BLE001 - a decoder bug must not take the bridge down
            self.counters["bad_packets"] += 1
            self.counters["decoder_exceptions"] += 1
            self.log.exception("NatNet decoder failed on a %d-byte packet: %s", len(data), exc)
            return None

        if isinstance(msg, nn.FrameOfData):
            return self._on_frame(msg, now, where)
        if isinstance(msg, nn.ModelDefinitions):
            self._on_models(msg)
        elif isinstance(msg, nn.ServerInfo):
            self._on_server_info(msg, now)
        elif isinstance(msg, nn.MessageString):
            self.counters["message_strings"] += 1
            self.log.info("server message: %s", msg.text)
        elif isinstance(msg, (nn.Response, nn.UnrecognizedRequest, nn.EchoResponse)):
            self.counters[type(msg).__name__] += 1
            self.last_response = msg
        else:
            self.counters["ignored_" + type(msg).__name__] += 1
        return None

    def _on_server_info(self, info: nn.ServerInfo, now: float) -> None:
        self.counters["server_info"] += 1
        previous = self.server_info
        self.server_info = info
        try:
            version = nn.normalize_version(info.natnet_version)
        except nn.NatNetError as exc:
            self.counters["unsupported_version"] += 1
            self._log_limited("version", "server %s speaks NatNet %s: %s", info.name,
                              ".".join(map(str, info.natnet_version)), exc)
            self.version = None
            return
        if previous is None or version != self.version:
            self.log.info("NatNet server %s %s, NatNet %d.%d, clock %s Hz, data port %s, %s",
                          info.name, ".".join(map(str, info.app_version)), *version,
                          info.clock_frequency, info.data_port,
                          f"multicast {info.multicast_group}" if info.multicast else "unicast")
            if previous is not None:  # restarted with another bitstream: forget what we knew
                self.models, self.rigid_body_names, self.last_frame = None, {}, None
                self._undefined_ids.clear()
        self.version = version
        if self.multicast and info.multicast is not None:
            if not info.multicast:
                self._log_limited("mode", "server streams unicast but this client listens for "
                                          "multicast")
            elif info.multicast_group != self.multicast_group or \
                    (info.data_port and self.data_port and info.data_port != self.data_port):
                self._log_limited("group", "server announces %s:%s, client listens on %s:%s",
                                  info.multicast_group, info.data_port, self.multicast_group,
                                  self.data_port)
        if self.on_server_info:
            self.on_server_info(info)
        if self.models is None:
            self._next_modeldef = now
            self._want_modeldef(now, "after SERVERINFO")

    def _on_models(self, models: nn.ModelDefinitions) -> None:
        self.counters["modeldefs"] += 1
        self.models = models
        self.rigid_body_names = models.rigid_body_names()
        self._modeldef_wanted = False
        self.log.info("model definitions: rigid bodies %s", self.rigid_body_names)
        still = self._awaiting_names - set(self.rigid_body_names)
        if still:  # streamed but not defined: do not ask again for them until the models change
            self._undefined_ids |= still
            self.log.warning("rigid bodies %s are streamed but not in the model definitions",
                             sorted(still))
        self._awaiting_names.clear()
        if self.on_model_definitions:
            self.on_model_definitions(models)

    def _on_frame(self, frame: nn.FrameOfData, now: float, where: str) -> Optional[nn.FrameOfData]:
        last = self.last_frame
        if last is not None:
            if frame.frame_number == last.frame_number:
                self.counters["duplicate_frames"] += 1
                return None
            behind = last.frame_number - frame.frame_number
            if 0 < behind <= self.REORDER_WINDOW and not self._silent:
                self.counters["stale_frames"] += 1  # reordered by the network: keep the newest
                return None
            if behind > 0:
                self.counters["frame_number_resets"] += 1  # Motive restarted or playback looped
        self.counters["frames"] += 1
        self.counters["frames_on_" + where + "_socket"] += 1
        self.last_frame, self.last_frame_time = frame, now
        self._receipts.append(now)
        if self._silent:
            self._silent = False
            self.log.info("NatNet frames are back")
            if self.on_silence:
                self.on_silence(False)
        if frame.tracked_models_changed:
            self._undefined_ids.clear()
            self._want_modeldef(now, "tracked models changed")
        unknown = [rb.id for rb in frame.rigid_bodies if rb.id not in self.rigid_body_names]
        if unknown:
            self.counters["frames_with_unknown_bodies"] += 1
            new = set(unknown) - self._undefined_ids
            if new:
                self._awaiting_names |= new
                self._want_modeldef(now, f"unknown rigid body ids {sorted(new)}")
        if self.on_frame:
            self.on_frame(frame)
        return frame

    # ------------------------------------------------------------------ poses

    def poses(self, frame: Optional[nn.FrameOfData] = None) -> Dict[int, RigidBodyPose]:
        """The rigid bodies of ``frame`` (default: the latest) in ROS Z-up, keyed by id."""
        frame = frame or self.last_frame
        if frame is None:
            return {}
        received = self.last_frame_time if frame is self.last_frame else self.clock()
        freq = self.server_info.clock_frequency if self.server_info else None
        latency = ((frame.stamp_transmit - frame.stamp_camera_mid_exposure) / freq
                   if freq and frame.stamp_transmit >= frame.stamp_camera_mid_exposure else None)
        out = {}
        for rb in frame.rigid_bodies:
            if self.up_axis == "y":
                pos, quat = nn.yup_to_zup(rb.pos, rb.quat)
            else:
                pos, quat = tuple(rb.pos), tuple(rb.quat)
            out[rb.id] = RigidBodyPose(rb.id, self.rigid_body_names.get(rb.id), pos, quat,
                                       nn.quat_to_yaw(quat), rb.tracking_valid, rb.mean_error,
                                       frame.frame_number, received, latency)
        return out
