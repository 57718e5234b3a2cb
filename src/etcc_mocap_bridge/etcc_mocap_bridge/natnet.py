"""NatNet 3.0 / 3.1 / 4.0 / 4.1 decoder and encoder (pure Python, struct-based, no rclpy).

OptiTrack Motive streams over UDP; every datagram is ``uint16 message_id, uint16 payload_bytes``
followed by the payload, all little-endian. :func:`decode_packet` turns one datagram into a typed,
frozen dataclass; the ``encode_*`` functions build datagrams (the emulator and the tests use them).
The layouts, the evidence behind them and the open questions are in ``docs/natnet.md``.

Robustness contract: for *any* input ``decode_packet`` either returns a message or raises
:class:`NatNetError` (a ``ValueError``) whose ``kind`` says what was wrong. Every count read from the
wire is checked against the bytes that remain before anything is allocated or looped over, so the work
done is bounded by the datagram's length.

Frames: Motive's default stream is Y-up; ROS (REP-103) is Z-up. :func:`yup_to_zup` converts a pose
(see its docstring for the mapping and why it is a proper rotation); :func:`quat_to_yaw` extracts the
heading about +z (``etcc_agent.core.geometry.quat_to_yaw``, re-exported here).
"""
from __future__ import annotations

import enum
import struct
from dataclasses import dataclass
from typing import Iterable, Optional, Sequence, Tuple, Union

from etcc_agent.core.geometry import quat_to_yaw  # noqa: F401 (re-exported: part of this API)

__all__ = [
    # ids and versions
    "MessageId", "NAT_CONNECT", "NAT_SERVERINFO", "NAT_REQUEST", "NAT_RESPONSE",
    "NAT_REQUEST_MODELDEF", "NAT_MODELDEF", "NAT_REQUEST_FRAMEOFDATA", "NAT_FRAMEOFDATA",
    "NAT_MESSAGESTRING", "NAT_DISCONNECT", "NAT_KEEPALIVE", "NAT_DISCONNECTBYTIMEOUT",
    "NAT_ECHOREQUEST", "NAT_ECHORESPONSE", "NAT_DISCOVERY", "NAT_UNRECOGNIZED_REQUEST",
    "SUPPORTED_VERSIONS", "DatasetType", "NatNetError", "ERROR_KINDS", "normalize_version",
    # messages
    "Connect", "Discovery", "ServerInfo", "Request", "Response", "RequestModelDef",
    "RequestFrameOfData", "MessageString", "Disconnect", "KeepAlive", "DisconnectByTimeout",
    "EchoRequest", "EchoResponse", "UnrecognizedRequest",
    "MarkerSetDescription", "RigidBodyMarkerDescription", "RigidBodyDescription",
    "SkeletonDescription", "ForcePlateDescription", "DeviceDescription", "CameraDescription",
    "MarkerDescription", "AssetDescription", "UnknownDescription", "ModelDefinitions",
    "MarkerSetData", "RigidBodyData", "SkeletonData", "LabeledMarker", "AssetData",
    "AnalogData", "FrameOfData",
    # codec
    "decode_packet", "peek_message_id", "encode", "encode_packet", "encode_connect",
    "encode_discovery", "encode_server_info", "encode_request", "encode_response",
    "encode_request_modeldef", "encode_request_frame_of_data", "encode_keep_alive",
    "encode_disconnect", "encode_message_string", "encode_echo_request", "encode_echo_response",
    "encode_unrecognized", "encode_model_definitions", "encode_frame",
    # frames
    "YUP_TO_ZUP", "yup_to_zup", "zup_to_yup", "yup_to_zup_vector", "zup_to_yup_vector",
    "quat_to_yaw",
]

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]  # (qx, qy, qz, qw), as on the wire
Version4 = Tuple[int, int, int, int]


# --------------------------------------------------------------------------------------------
# Message ids, versions, errors
# --------------------------------------------------------------------------------------------

class MessageId(enum.IntEnum):
    CONNECT = 0
    SERVERINFO = 1
    REQUEST = 2
    RESPONSE = 3
    REQUEST_MODELDEF = 4
    MODELDEF = 5
    REQUEST_FRAMEOFDATA = 6
    FRAMEOFDATA = 7
    MESSAGESTRING = 8
    DISCONNECT = 9
    KEEPALIVE = 10
    DISCONNECTBYTIMEOUT = 11
    ECHOREQUEST = 12
    ECHORESPONSE = 13
    DISCOVERY = 14
    UNRECOGNIZED_REQUEST = 100


NAT_CONNECT = MessageId.CONNECT
NAT_SERVERINFO = MessageId.SERVERINFO
NAT_REQUEST = MessageId.REQUEST
NAT_RESPONSE = MessageId.RESPONSE
NAT_REQUEST_MODELDEF = MessageId.REQUEST_MODELDEF
NAT_MODELDEF = MessageId.MODELDEF
NAT_REQUEST_FRAMEOFDATA = MessageId.REQUEST_FRAMEOFDATA
NAT_FRAMEOFDATA = MessageId.FRAMEOFDATA
NAT_MESSAGESTRING = MessageId.MESSAGESTRING
NAT_DISCONNECT = MessageId.DISCONNECT
NAT_KEEPALIVE = MessageId.KEEPALIVE
NAT_DISCONNECTBYTIMEOUT = MessageId.DISCONNECTBYTIMEOUT
NAT_ECHOREQUEST = MessageId.ECHOREQUEST
NAT_ECHORESPONSE = MessageId.ECHORESPONSE
NAT_DISCOVERY = MessageId.DISCOVERY
NAT_UNRECOGNIZED_REQUEST = MessageId.UNRECOGNIZED_REQUEST

_KNOWN_IDS = frozenset(int(m) for m in MessageId)

#: The bitstream versions whose layouts this module implements (major, minor).
SUPPORTED_VERSIONS = ((3, 0), (3, 1), (4, 0), (4, 1))


class DatasetType(enum.IntEnum):
    """Kinds of description in a MODELDEF packet."""
    MARKERSET = 0
    RIGID_BODY = 1
    SKELETON = 2
    FORCE_PLATE = 3
    DEVICE = 4
    CAMERA = 5
    ASSET = 6


#: Every value NatNetError.kind can take.
ERROR_KINDS = (
    "truncated",   # the datagram ends before a field, or the header promises more than arrived
    "count",       # a count is negative or larger than the bytes that remain could hold
    "bytecount",   # a 4.1 data-set byte count disagrees with its content or the packet
    "version",     # no, an unsupported or a malformed NatNet version for a version-dependent message
    "message_id",  # unknown message id
    "dataset",     # unknown description type where the layout gives no way to skip it (< 4.1)
)


class NatNetError(ValueError):
    """Malformed or undecodable NatNet input. ``kind`` is one of :data:`ERROR_KINDS`."""

    def __init__(self, kind: str, message: str):
        super().__init__(f"{kind}: {message}")
        self.kind = kind


def normalize_version(version) -> Tuple[int, int]:
    """(major, minor) from a 2- or 4-sequence (e.g. ServerInfo.natnet_version); NatNetError if
    missing, malformed or not in :data:`SUPPORTED_VERSIONS`."""
    if version is None:
        raise NatNetError("version", "this message needs the server's NatNet version")
    try:
        major, minor = int(version[0]), int(version[1])
    except (TypeError, ValueError, IndexError) as exc:
        raise NatNetError("version", f"malformed version {version!r}") from exc
    if (major, minor) not in SUPPORTED_VERSIONS:
        raise NatNetError("version", f"NatNet {major}.{minor} is not supported "
                                     f"(supported: {', '.join('%d.%d' % v for v in SUPPORTED_VERSIONS)})")
    return major, minor


# --------------------------------------------------------------------------------------------
# Messages
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Connect:
    """CONNECT (client -> server). NatNetLib sends an sSender: a 256-byte name, the application's and
    the NatNet version (264 bytes). NatNet 4.x clients may append a 'subscribed data only' byte and
    a requested bitstream version (4 bytes); short legacy payloads ("Ping") decode with Nones."""
    name: str = ""
    app_version: Optional[Version4] = None
    natnet_version: Optional[Version4] = None
    subscribed_only: Optional[bool] = None
    requested_version: Optional[Version4] = None


@dataclass(frozen=True)
class Discovery(Connect):
    """DISCOVERY broadcast (client -> any server on the subnet); same payload as CONNECT."""


@dataclass(frozen=True)
class ServerInfo:
    """SERVERINFO (server -> client), the answer to CONNECT. The last four fields exist from 3.0
    (sSender_Server); a 264-byte payload (2.x servers) leaves them None."""
    name: str
    app_version: Version4
    natnet_version: Version4
    clock_frequency: Optional[int] = None  # high-resolution clock, ticks per second
    data_port: Optional[int] = None
    multicast: Optional[bool] = None
    multicast_group: Optional[str] = None  # dotted quad

    @property
    def version(self) -> Tuple[int, int]:
        """The bitstream version (major, minor) to decode this server's frames with."""
        return self.natnet_version[0], self.natnet_version[1]


@dataclass(frozen=True)
class Request:
    """REQUEST: a text command, e.g. ``FrameRate`` or ``TimelinePlay``."""
    command: str


@dataclass(frozen=True)
class Response:
    """RESPONSE to a REQUEST. The payload depends on the command (float32 frame rate, int32 result,
    text, or opaque bytes), so it is kept raw with typed views."""
    data: bytes = b""

    @property
    def int32(self) -> Optional[int]:
        return struct.unpack("<i", self.data)[0] if len(self.data) == 4 else None

    @property
    def float32(self) -> Optional[float]:
        return struct.unpack("<f", self.data)[0] if len(self.data) == 4 else None

    @property
    def text(self) -> str:
        return self.data.split(b"\0", 1)[0].decode("utf-8", "replace")


@dataclass(frozen=True)
class RequestModelDef:
    pass


@dataclass(frozen=True)
class RequestFrameOfData:
    pass


@dataclass(frozen=True)
class MessageString:
    text: str


@dataclass(frozen=True)
class Disconnect:
    pass


@dataclass(frozen=True)
class KeepAlive:
    pass


@dataclass(frozen=True)
class DisconnectByTimeout:
    pass


@dataclass(frozen=True)
class EchoRequest:
    """ECHOREQUEST: the client's timestamp (its own clock), echoed back by the server."""
    stamp: int


@dataclass(frozen=True)
class EchoResponse:
    """ECHORESPONSE: the request's stamp and the server's high-resolution clock at reply."""
    request_stamp: int
    server_stamp: int


@dataclass(frozen=True)
class UnrecognizedRequest:
    """UNRECOGNIZED_REQUEST (id 100): Motive 2.1 answers an unknown REQUEST with an sSender-like
    payload; kept raw."""
    data: bytes = b""


# ---- model definitions (MODELDEF) ----

@dataclass(frozen=True)
class MarkerSetDescription:
    name: str
    marker_names: Tuple[str, ...] = ()


@dataclass(frozen=True)
class RigidBodyMarkerDescription:
    offset: Vec3                 # in the rigid body's frame (see docs/natnet.md on its sign)
    active_label: int = 0
    name: Optional[str] = None   # 4.0+; None in 3.x


@dataclass(frozen=True)
class RigidBodyDescription:
    name: str
    id: int
    parent_id: int = -1
    offset: Vec3 = (0.0, 0.0, 0.0)
    markers: Tuple[RigidBodyMarkerDescription, ...] = ()


@dataclass(frozen=True)
class SkeletonDescription:
    name: str
    id: int
    rigid_bodies: Tuple[RigidBodyDescription, ...] = ()


@dataclass(frozen=True)
class ForcePlateDescription:
    id: int
    serial: str
    width: float
    length: float
    origin: Vec3
    calibration_matrix: Tuple[float, ...]  # 12 x 12, row-major
    corners: Tuple[float, ...]             # 4 x 3, row-major
    plate_type: int
    channel_data_type: int
    channel_names: Tuple[str, ...] = ()


@dataclass(frozen=True)
class DeviceDescription:
    id: int
    name: str
    serial: str
    device_type: int
    channel_data_type: int
    channel_names: Tuple[str, ...] = ()


@dataclass(frozen=True)
class CameraDescription:
    name: str
    position: Vec3
    orientation: Quat


@dataclass(frozen=True)
class MarkerDescription:
    name: str
    id: int
    position: Vec3
    size: float
    params: int


@dataclass(frozen=True)
class AssetDescription:
    name: str
    asset_type: int
    id: int
    rigid_bodies: Tuple[RigidBodyDescription, ...] = ()
    markers: Tuple[MarkerDescription, ...] = ()


@dataclass(frozen=True)
class UnknownDescription:
    """A description of a type this module does not know, skipped by its 4.1 byte count."""
    type: int
    data: bytes


Description = Union[MarkerSetDescription, RigidBodyDescription, SkeletonDescription,
                    ForcePlateDescription, DeviceDescription, CameraDescription,
                    AssetDescription, UnknownDescription]


@dataclass(frozen=True)
class ModelDefinitions:
    """MODELDEF: the descriptions in the server's order."""
    models: Tuple[Description, ...] = ()

    def _of(self, cls):
        return tuple(m for m in self.models if isinstance(m, cls))

    @property
    def rigid_bodies(self) -> Tuple[RigidBodyDescription, ...]:
        return self._of(RigidBodyDescription)

    @property
    def markersets(self) -> Tuple[MarkerSetDescription, ...]:
        return self._of(MarkerSetDescription)

    @property
    def skeletons(self) -> Tuple[SkeletonDescription, ...]:
        return self._of(SkeletonDescription)

    @property
    def force_plates(self) -> Tuple[ForcePlateDescription, ...]:
        return self._of(ForcePlateDescription)

    @property
    def devices(self) -> Tuple[DeviceDescription, ...]:
        return self._of(DeviceDescription)

    @property
    def cameras(self) -> Tuple[CameraDescription, ...]:
        return self._of(CameraDescription)

    @property
    def assets(self) -> Tuple[AssetDescription, ...]:
        return self._of(AssetDescription)

    def rigid_body_names(self) -> dict:
        """{streaming id: name} of the top-level rigid bodies."""
        return {rb.id: rb.name for rb in self.rigid_bodies}


# ---- frame of data (FRAMEOFDATA) ----

TRACKING_VALID = 0x01  # rigid-body params bit 0


@dataclass(frozen=True)
class MarkerSetData:
    name: str
    markers: Tuple[Vec3, ...] = ()


@dataclass(frozen=True)
class RigidBodyData:
    """One rigid body of a frame (38 bytes on the wire). ``params`` bit 0 = tracking valid; the
    default marks the body tracked."""
    id: int
    pos: Vec3
    quat: Quat  # (qx, qy, qz, qw): rotates body-frame vectors into the stream's world frame
    mean_error: float = 0.0  # mean marker error, metres
    params: int = TRACKING_VALID

    @property
    def tracking_valid(self) -> bool:
        return bool(self.params & TRACKING_VALID)


@dataclass(frozen=True)
class SkeletonData:
    id: int
    rigid_bodies: Tuple[RigidBodyData, ...] = ()  # bone ids: skeleton id << 16 | bone id


@dataclass(frozen=True)
class LabeledMarker:
    """A labelled marker (26 bytes). For legacy assets ``id`` = model id << 16 | marker id."""
    id: int
    pos: Vec3
    size: float = 0.0
    params: int = 0
    residual: float = 0.0  # metres per ray, raw (the official Python sample prints it x1000)

    @property
    def model_id(self) -> int:
        return (self.id >> 16) & 0xFFFF

    @property
    def marker_id(self) -> int:
        return self.id & 0xFFFF

    occluded = property(lambda self: bool(self.params & 0x01))
    point_cloud_solved = property(lambda self: bool(self.params & 0x02))
    model_solved = property(lambda self: bool(self.params & 0x04))
    has_model = property(lambda self: bool(self.params & 0x08))
    unlabeled = property(lambda self: bool(self.params & 0x10))
    active = property(lambda self: bool(self.params & 0x20))


@dataclass(frozen=True)
class AssetData:
    """An asset of a 4.1+ frame: its rigid bodies and markers."""
    id: int
    rigid_bodies: Tuple[RigidBodyData, ...] = ()
    markers: Tuple[LabeledMarker, ...] = ()


@dataclass(frozen=True)
class AnalogData:
    """A force plate or a device: per channel, the analog sub-frames of this mocap frame."""
    id: int
    channels: Tuple[Tuple[float, ...], ...] = ()


@dataclass(frozen=True)
class FrameOfData:
    frame_number: int
    markersets: Tuple[MarkerSetData, ...] = ()
    other_markers: Tuple[Vec3, ...] = ()  # legacy 'other' (unlabelled) markers
    rigid_bodies: Tuple[RigidBodyData, ...] = ()
    skeletons: Tuple[SkeletonData, ...] = ()
    assets: Tuple[AssetData, ...] = ()    # 4.1+
    labeled_markers: Tuple[LabeledMarker, ...] = ()
    force_plates: Tuple[AnalogData, ...] = ()
    devices: Tuple[AnalogData, ...] = ()
    timecode: int = 0
    timecode_subframe: int = 0
    timestamp: float = 0.0                # seconds since Motive started
    stamp_camera_mid_exposure: int = 0    # high-resolution clock ticks (ServerInfo.clock_frequency)
    stamp_data_received: int = 0
    stamp_transmit: int = 0
    precision_timestamp_secs: Optional[int] = None  # 4.1+ (and 4.0 when present), e.g. PTP
    precision_timestamp_frac_secs: Optional[int] = None
    params: int = 0

    @property
    def is_recording(self) -> bool:
        return bool(self.params & 0x01)

    @property
    def tracked_models_changed(self) -> bool:
        return bool(self.params & 0x02)

    def rigid_body(self, body_id: int) -> Optional[RigidBodyData]:
        for rb in self.rigid_bodies:
            if rb.id == body_id:
                return rb
        return None


Message = Union[Connect, Discovery, ServerInfo, Request, Response, RequestModelDef,
                RequestFrameOfData, MessageString, Disconnect, KeepAlive, DisconnectByTimeout,
                EchoRequest, EchoResponse, UnrecognizedRequest, ModelDefinitions, FrameOfData]


# --------------------------------------------------------------------------------------------
# Decoding
# --------------------------------------------------------------------------------------------

_HDR = struct.Struct("<HH")
_I32 = struct.Struct("<i")
_U32 = struct.Struct("<I")
_U16 = struct.Struct("<H")
_F32 = struct.Struct("<f")
_U64 = struct.Struct("<Q")
_VEC3 = struct.Struct("<3f")
_QUAT = struct.Struct("<4f")
_RB = struct.Struct("<i3f4ffH")       # 38 bytes
_LM = struct.Struct("<i3ffHf")        # 26 bytes
_SUFFIX = struct.Struct("<IIdQQQ")    # timecode, subframe, timestamp, 3 stamps (3.0+)
_PREC = struct.Struct("<II")
_RB_DESC_HEAD = struct.Struct("<ii3fi")  # id, parent, offset, marker count
_MARKER_DESC = struct.Struct("<i3ffH")   # id, position, size, params (after the name)
_FP_BODY = struct.Struct("<ff3f144f12fii")  # width .. channel data type (after id and serial)
_CAMERA = struct.Struct("<3f4f")
_SERVER_TAIL = struct.Struct("<QHB4B")     # clock, data port, multicast, group (3.0+)

_RB_SIZE = _RB.size
_LM_SIZE = _LM.size


class _Reader:
    """Bounds-checked little-endian reader over buf[pos:end]."""
    __slots__ = ("buf", "pos", "end")

    def __init__(self, buf: bytes, pos: int, end: int):
        self.buf = buf
        self.pos = pos
        self.end = end

    def remaining(self) -> int:
        return self.end - self.pos

    def _short(self, n: int, what: str):
        return NatNetError("truncated", f"{what}: needs {n} bytes at offset {self.pos}, "
                                        f"{self.end - self.pos} left")

    def unpack(self, st: struct.Struct, what: str) -> tuple:
        p = self.pos
        e = p + st.size
        if e > self.end:
            raise self._short(st.size, what)
        self.pos = e
        return st.unpack_from(self.buf, p)

    def one(self, st: struct.Struct, what: str):
        p = self.pos
        e = p + st.size
        if e > self.end:
            raise self._short(st.size, what)
        self.pos = e
        return st.unpack_from(self.buf, p)[0]

    def take(self, n: int, what: str) -> bytes:
        p = self.pos
        if n < 0 or p + n > self.end:
            raise self._short(n, what)
        self.pos = p + n
        return self.buf[p:p + n]

    def count(self, what: str, min_item: int) -> int:
        """An int32 item count, checked against the bytes left (each item >= min_item bytes)."""
        n = self.one(_I32, what + " count")
        if n < 0:
            raise NatNetError("count", f"{what} count {n} is negative")
        if n * min_item > self.end - self.pos:
            raise NatNetError("count", f"{what} count {n} needs at least {n * min_item} bytes, "
                                       f"{self.end - self.pos} left")
        return n

    def cstring(self, what: str) -> str:
        p = self.pos
        i = self.buf.find(b"\0", p, self.end)
        if i < 0:
            raise NatNetError("truncated", f"{what}: string at offset {p} has no terminating NUL")
        self.pos = i + 1
        return self.buf[p:i].decode("utf-8", "replace")

    def fixed_string(self, n: int, what: str) -> str:
        raw = self.take(n, what)
        return raw.split(b"\0", 1)[0].decode("utf-8", "replace")


def peek_message_id(data: bytes) -> Optional[int]:
    """The message id of a datagram, or None if it is shorter than the 4-byte header."""
    if len(data) < 4:
        return None
    return _U16.unpack_from(data, 0)[0]


def decode_packet(data: bytes, version=None) -> Message:
    """Decode one NatNet datagram.

    ``version`` is the server's bitstream version, (major, minor) or ServerInfo.natnet_version; it
    is needed for FRAMEOFDATA and MODELDEF only (others decode without it). Bytes past the header's
    payload length are ignored. Raises :class:`NatNetError` on any malformed input, never anything
    else.
    """
    if not isinstance(data, bytes):
        try:
            data = bytes(data)
        except (TypeError, ValueError) as exc:
            raise NatNetError("truncated", f"not a byte string: {type(data).__name__}") from exc
    if len(data) < 4:
        raise NatNetError("truncated", f"{len(data)}-byte datagram is shorter than the 4-byte header")
    message_id, size = _HDR.unpack_from(data, 0)
    end = 4 + size
    if end > len(data):
        raise NatNetError("truncated", f"header announces {size} payload bytes, "
                                       f"{len(data) - 4} arrived")
    decoder = _DECODERS.get(message_id)
    if decoder is None:
        raise NatNetError("message_id", f"unknown message id {message_id}")
    return decoder(_Reader(data, 4, end), version)


def _sender_fields(r: _Reader):
    n = r.remaining()
    name = r.fixed_string(min(256, n), "sender name")
    app = tuple(r.take(4, "app version")) if r.remaining() >= 4 else None
    nn = tuple(r.take(4, "NatNet version")) if r.remaining() >= 4 else None
    subscribed = requested = None
    if r.remaining() >= 5:  # NatNet 4.x connection options
        subscribed = bool(r.take(1, "subscribed-only flag")[0])
        requested = tuple(r.take(4, "requested bitstream version"))
    return name, app, nn, subscribed, requested


def _dec_connect(r: _Reader, version) -> Connect:
    return Connect(*_sender_fields(r))


def _dec_discovery(r: _Reader, version) -> Discovery:
    return Discovery(*_sender_fields(r))


def _dec_server_info(r: _Reader, version) -> ServerInfo:
    name = r.fixed_string(256, "server name")
    app = tuple(r.take(4, "app version"))
    nn = tuple(r.take(4, "NatNet version"))
    if r.remaining() == 0:
        return ServerInfo(name, app, nn)
    clock, port, mcast, a, b, c, d = r.unpack(_SERVER_TAIL, "server connection info")
    return ServerInfo(name, app, nn, clock, port, bool(mcast), f"{a}.{b}.{c}.{d}")


def _text(r: _Reader) -> str:
    raw = r.take(r.remaining(), "text")
    return raw.split(b"\0", 1)[0].decode("utf-8", "replace")


def _dec_request(r, version):
    return Request(_text(r))


def _dec_response(r, version):
    return Response(r.take(r.remaining(), "response"))


def _dec_message_string(r, version):
    return MessageString(_text(r))


def _dec_echo_request(r, version):
    return EchoRequest(r.one(_U64, "echo stamp"))


def _dec_echo_response(r, version):
    a = r.one(_U64, "echo request stamp")
    b = r.one(_U64, "echo server stamp")
    return EchoResponse(a, b)


def _dec_unrecognized(r, version):
    return UnrecognizedRequest(r.take(r.remaining(), "unrecognized"))


def _empty(cls):
    def dec(r, version):
        return cls()
    return dec


# ---- MODELDEF ----

def _dec_rb_description(r: _Reader, major: int) -> RigidBodyDescription:
    name = r.cstring("rigid body name")
    body_id, parent, ox, oy, oz, n = r.unpack(_RB_DESC_HEAD, "rigid body description")
    per_marker = 16 + (1 if major >= 4 else 0)  # offset + label (+ at least a NUL name)
    if n < 0 or n * per_marker > r.remaining():
        raise NatNetError("count", f"rigid body {body_id}: marker count {n} does not fit in "
                                   f"{r.remaining()} bytes")
    offsets = struct.unpack_from(f"<{3 * n}f", r.buf, r.pos)
    r.pos += 12 * n
    labels = struct.unpack_from(f"<{n}i", r.buf, r.pos)
    r.pos += 4 * n
    if major >= 4:
        names = [r.cstring("rigid body marker name") for _ in range(n)]
    else:
        names = [None] * n
    markers = tuple(RigidBodyMarkerDescription(offsets[3 * i:3 * i + 3], labels[i], names[i])
                    for i in range(n))
    return RigidBodyDescription(name, body_id, parent, (ox, oy, oz), markers)


def _dec_markerset_description(r: _Reader, major: int) -> MarkerSetDescription:
    name = r.cstring("markerset name")
    n = r.count("markerset marker", 1)
    return MarkerSetDescription(name, tuple(r.cstring("marker name") for _ in range(n)))


def _dec_skeleton_description(r: _Reader, major: int) -> SkeletonDescription:
    name = r.cstring("skeleton name")
    sid = r.one(_I32, "skeleton id")
    n = r.count("skeleton bone", 1 + _RB_DESC_HEAD.size)
    return SkeletonDescription(name, sid, tuple(_dec_rb_description(r, major) for _ in range(n)))


def _dec_force_plate_description(r: _Reader, major: int) -> ForcePlateDescription:
    fid = r.one(_I32, "force plate id")
    serial = r.cstring("force plate serial")
    v = r.unpack(_FP_BODY, "force plate description")
    n = r.count("force plate channel", 1)
    names = tuple(r.cstring("channel name") for _ in range(n))
    return ForcePlateDescription(fid, serial, v[0], v[1], tuple(v[2:5]), tuple(v[5:149]),
                                 tuple(v[149:161]), v[161], v[162], names)


def _dec_device_description(r: _Reader, major: int) -> DeviceDescription:
    did = r.one(_I32, "device id")
    name = r.cstring("device name")
    serial = r.cstring("device serial")
    dtype = r.one(_I32, "device type")
    ctype = r.one(_I32, "device channel data type")
    n = r.count("device channel", 1)
    names = tuple(r.cstring("channel name") for _ in range(n))
    return DeviceDescription(did, name, serial, dtype, ctype, names)


def _dec_camera_description(r: _Reader, major: int) -> CameraDescription:
    name = r.cstring("camera name")
    v = r.unpack(_CAMERA, "camera pose")
    return CameraDescription(name, tuple(v[:3]), tuple(v[3:]))


def _dec_asset_description(r: _Reader, major: int) -> AssetDescription:
    name = r.cstring("asset name")
    atype = r.one(_I32, "asset type")
    aid = r.one(_I32, "asset id")
    n = r.count("asset rigid body", 1 + _RB_DESC_HEAD.size)
    rbs = tuple(_dec_rb_description(r, major) for _ in range(n))
    m = r.count("asset marker", 1 + _MARKER_DESC.size)
    markers = []
    for _ in range(m):
        mname = r.cstring("asset marker name")
        mid, x, y, z, size, params = r.unpack(_MARKER_DESC, "asset marker description")
        markers.append(MarkerDescription(mname, mid, (x, y, z), size, params))
    return AssetDescription(name, atype, aid, rbs, tuple(markers))


_DESC_DECODERS = {
    DatasetType.MARKERSET: _dec_markerset_description,
    DatasetType.RIGID_BODY: _dec_rb_description,
    DatasetType.SKELETON: _dec_skeleton_description,
    DatasetType.FORCE_PLATE: _dec_force_plate_description,
    DatasetType.DEVICE: _dec_device_description,
    DatasetType.CAMERA: _dec_camera_description,
    DatasetType.ASSET: _dec_asset_description,
}


def _dec_modeldef(r: _Reader, version) -> ModelDefinitions:
    major, minor = normalize_version(version)
    sized = (major, minor) >= (4, 1)
    n = r.count("dataset", 8 if sized else 4)
    models = []
    for _ in range(n):
        dtype = r.one(_I32, "dataset type")
        decoder = _DESC_DECODERS.get(dtype)
        if sized:
            nbytes = r.one(_I32, "dataset byte count")
            if nbytes < 0 or nbytes > r.remaining():
                raise NatNetError("bytecount", f"description byte count {nbytes} with "
                                               f"{r.remaining()} bytes left")
            sub = _Reader(r.buf, r.pos, r.pos + nbytes)
            r.pos += nbytes
            if decoder is None:
                models.append(UnknownDescription(dtype, sub.take(nbytes, "unknown description")))
                continue
            models.append(decoder(sub, major))
            if sub.pos != sub.end:
                raise NatNetError("bytecount", f"description type {dtype}: byte count {nbytes}, "
                                               f"content {sub.pos - (sub.end - nbytes)} bytes")
        else:
            if decoder is None:
                raise NatNetError("dataset", f"unknown description type {dtype} (NatNet "
                                             f"{major}.{minor} gives no size to skip it)")
            models.append(decoder(r, major))
    return ModelDefinitions(tuple(models))


# ---- FRAMEOFDATA ----

def _rb_from(v) -> RigidBodyData:
    return RigidBodyData(v[0], (v[1], v[2], v[3]), (v[4], v[5], v[6], v[7]), v[8], v[9])


def _rigid_bodies(r: _Reader, n: int, what: str) -> Tuple[RigidBodyData, ...]:
    if n * _RB_SIZE > r.remaining():  # callers checked a lower bound; this is exact
        raise NatNetError("count", f"{what} count {n} needs {n * _RB_SIZE} bytes, "
                                   f"{r.remaining()} left")
    buf, p = r.buf, r.pos
    unpack = _RB.unpack_from
    out = tuple(_rb_from(unpack(buf, p + i * _RB_SIZE)) for i in range(n))
    r.pos = p + n * _RB_SIZE
    return out


def _labeled_markers(r: _Reader, n: int, what: str) -> Tuple[LabeledMarker, ...]:
    if n * _LM_SIZE > r.remaining():
        raise NatNetError("count", f"{what} count {n} needs {n * _LM_SIZE} bytes, "
                                   f"{r.remaining()} left")
    buf, p = r.buf, r.pos
    unpack = _LM.unpack_from
    out = []
    for i in range(n):
        v = unpack(buf, p + i * _LM_SIZE)
        out.append(LabeledMarker(v[0], (v[1], v[2], v[3]), v[4], v[5], v[6]))
    r.pos = p + n * _LM_SIZE
    return tuple(out)


def _vec3s(r: _Reader, n: int, what: str) -> Tuple[Vec3, ...]:
    if 12 * n > r.remaining():
        raise NatNetError("count", f"{what} count {n} needs {12 * n} bytes, {r.remaining()} left")
    flat = struct.unpack_from(f"<{3 * n}f", r.buf, r.pos)
    r.pos += 12 * n
    return tuple(flat[3 * i:3 * i + 3] for i in range(n))


def _analog(r: _Reader, what: str) -> AnalogData:
    aid = r.one(_I32, what + " id")
    nch = r.count(what + " channel", 4)
    channels = []
    for _ in range(nch):
        nf = r.count(what + " channel frame", 4)
        channels.append(struct.unpack_from(f"<{nf}f", r.buf, r.pos))
        r.pos += 4 * nf
    return AnalogData(aid, tuple(channels))


def _ds_markersets(r, n):
    out = []
    for _ in range(n):
        name = r.cstring("markerset name")
        m = r.count("markerset marker", 12)
        out.append(MarkerSetData(name, _vec3s(r, m, "markerset marker")))
    return tuple(out)


def _ds_other_markers(r, n):
    return _vec3s(r, n, "other marker")


def _ds_rigid_bodies(r, n):
    return _rigid_bodies(r, n, "rigid body")


def _ds_skeletons(r, n):
    out = []
    for _ in range(n):
        sid = r.one(_I32, "skeleton id")
        m = r.count("skeleton rigid body", _RB_SIZE)
        out.append(SkeletonData(sid, _rigid_bodies(r, m, "skeleton rigid body")))
    return tuple(out)


def _ds_assets(r, n):
    out = []
    for _ in range(n):
        aid = r.one(_I32, "asset id")
        m = r.count("asset rigid body", _RB_SIZE)
        rbs = _rigid_bodies(r, m, "asset rigid body")
        k = r.count("asset marker", _LM_SIZE)
        out.append(AssetData(aid, rbs, _labeled_markers(r, k, "asset marker")))
    return tuple(out)


def _ds_labeled_markers(r, n):
    return _labeled_markers(r, n, "labeled marker")


def _ds_force_plates(r, n):
    return tuple(_analog(r, "force plate") for _ in range(n))


def _ds_devices(r, n):
    return tuple(_analog(r, "device") for _ in range(n))


# (name, parser, smallest item in bytes); assets only from 4.1
_DATASETS = (
    ("markersets", _ds_markersets, 5),
    ("other_markers", _ds_other_markers, 12),
    ("rigid_bodies", _ds_rigid_bodies, _RB_SIZE),
    ("skeletons", _ds_skeletons, 8),
    ("assets", _ds_assets, 12),
    ("labeled_markers", _ds_labeled_markers, _LM_SIZE),
    ("force_plates", _ds_force_plates, 8),
    ("devices", _ds_devices, 8),
)


def _dec_frame(r: _Reader, version) -> FrameOfData:
    major, minor = normalize_version(version)
    sized = (major, minor) >= (4, 1)
    fields = {"frame_number": r.one(_I32, "frame number")}
    for name, parse, min_item in _DATASETS:
        if name == "assets" and not sized:
            continue
        n = r.count(name, min_item)
        if sized:
            nbytes = r.one(_I32, name + " byte count")
            if nbytes < 0 or nbytes > r.remaining():
                raise NatNetError("bytecount", f"{name} byte count {nbytes} with "
                                               f"{r.remaining()} bytes left")
            sub = _Reader(r.buf, r.pos, r.pos + nbytes)
            fields[name] = parse(sub, n)
            if sub.pos != sub.end:
                raise NatNetError("bytecount", f"{name}: byte count {nbytes}, content "
                                               f"{sub.pos - r.pos} bytes")
            r.pos += nbytes
        else:
            fields[name] = parse(r, n)
    tc, tcs, ts, s1, s2, s3 = r.unpack(_SUFFIX, "frame suffix")
    # Precision timestamp: always in 4.1; in 4.0 only when the bytes are there (the official
    # samples disagree, see docs/natnet.md): 2 params + 8 precision (+ 4 end tag) >= 10 bytes.
    if sized or (major == 4 and r.remaining() >= 10):
        ps, pf = r.unpack(_PREC, "precision timestamp")
    else:
        ps = pf = None
    params = r.one(_U16, "frame params")
    # What follows (Motive sends an int32 end-of-data tag, 0) is ignored.
    return FrameOfData(timecode=tc, timecode_subframe=tcs, timestamp=ts,
                       stamp_camera_mid_exposure=s1, stamp_data_received=s2, stamp_transmit=s3,
                       precision_timestamp_secs=ps, precision_timestamp_frac_secs=pf,
                       params=params, **fields)


_DECODERS = {
    MessageId.CONNECT: _dec_connect,
    MessageId.SERVERINFO: _dec_server_info,
    MessageId.REQUEST: _dec_request,
    MessageId.RESPONSE: _dec_response,
    MessageId.REQUEST_MODELDEF: _empty(RequestModelDef),
    MessageId.MODELDEF: _dec_modeldef,
    MessageId.REQUEST_FRAMEOFDATA: _empty(RequestFrameOfData),
    MessageId.FRAMEOFDATA: _dec_frame,
    MessageId.MESSAGESTRING: _dec_message_string,
    MessageId.DISCONNECT: _empty(Disconnect),
    MessageId.KEEPALIVE: _empty(KeepAlive),
    MessageId.DISCONNECTBYTIMEOUT: _empty(DisconnectByTimeout),
    MessageId.ECHOREQUEST: _dec_echo_request,
    MessageId.ECHORESPONSE: _dec_echo_response,
    MessageId.DISCOVERY: _dec_discovery,
    MessageId.UNRECOGNIZED_REQUEST: _dec_unrecognized,
}
_DECODERS = {int(k): v for k, v in _DECODERS.items()}


# --------------------------------------------------------------------------------------------
# Encoding (the emulator's side). Invalid arguments raise ValueError.
# --------------------------------------------------------------------------------------------

MAX_PAYLOAD = 0xFFFF


def encode_packet(message_id: int, payload: bytes = b"") -> bytes:
    """Header + payload. ValueError if the payload does not fit the uint16 length field."""
    if len(payload) > MAX_PAYLOAD:
        raise ValueError(f"payload of {len(payload)} bytes exceeds NatNet's {MAX_PAYLOAD}")
    return _HDR.pack(int(message_id), len(payload)) + payload


def _cstr(s: Optional[str]) -> bytes:
    raw = (s or "").encode("utf-8")
    if b"\0" in raw:
        raise ValueError(f"NatNet strings cannot contain NUL: {s!r}")
    return raw + b"\0"


def _fixed(s: str, n: int) -> bytes:
    raw = (s or "").encode("utf-8")[:n - 1]
    if b"\0" in raw:
        raise ValueError(f"NatNet strings cannot contain NUL: {s!r}")
    return raw.ljust(n, b"\0")


def _v4(v) -> bytes:
    if v is None:
        return b"\0\0\0\0"
    v = tuple(v) + (0,) * (4 - len(tuple(v)))
    return bytes(int(x) & 0xFF for x in v[:4])


def _sender(name, app_version, natnet_version) -> bytes:
    return _fixed(name, 256) + _v4(app_version) + _v4(natnet_version)


def encode_connect(name: str = "etcc", app_version=(0, 1, 0, 0), natnet_version=(3, 0, 0, 0),
                   requested_version=None, subscribed_only: bool = False) -> bytes:
    """CONNECT as NatNetLib sends it (sSender, 264 bytes); with ``requested_version`` the NatNet 4.x
    connection options (subscribed-only byte, requested bitstream version) follow."""
    payload = _sender(name, app_version, natnet_version)
    if requested_version is not None:
        payload += bytes([1 if subscribed_only else 0]) + _v4(requested_version)
    return encode_packet(MessageId.CONNECT, payload)


def encode_discovery(name: str = "etcc", app_version=(0, 1, 0, 0),
                     natnet_version=(3, 0, 0, 0)) -> bytes:
    return encode_packet(MessageId.DISCOVERY, _sender(name, app_version, natnet_version))


def encode_server_info(info: ServerInfo) -> bytes:
    payload = _sender(info.name, info.app_version, info.natnet_version)
    if info.clock_frequency is not None:
        try:
            group = [int(x) for x in (info.multicast_group or "0.0.0.0").split(".")]
            if len(group) != 4 or not all(0 <= x <= 255 for x in group):
                raise ValueError
        except ValueError:
            raise ValueError(f"bad multicast group {info.multicast_group!r}") from None
        payload += _SERVER_TAIL.pack(int(info.clock_frequency), int(info.data_port or 0),
                                     1 if info.multicast else 0, *group)
    return encode_packet(MessageId.SERVERINFO, payload)


def encode_request(command: str) -> bytes:
    """REQUEST with a NUL-terminated command string (e.g. ``FrameRate``)."""
    return encode_packet(MessageId.REQUEST, _cstr(command))


def encode_response(data: Union[bytes, int, float, str]) -> bytes:
    """RESPONSE: raw bytes, an int (int32), a float (float32) or a string (NUL-terminated)."""
    if isinstance(data, bool) or isinstance(data, int):
        payload = _I32.pack(int(data))
    elif isinstance(data, float):
        payload = _F32.pack(data)
    elif isinstance(data, str):
        payload = _cstr(data)
    else:
        payload = bytes(data)
    return encode_packet(MessageId.RESPONSE, payload)


def encode_request_modeldef() -> bytes:
    return encode_packet(MessageId.REQUEST_MODELDEF)


def encode_request_frame_of_data() -> bytes:
    return encode_packet(MessageId.REQUEST_FRAMEOFDATA)


def encode_keep_alive() -> bytes:
    return encode_packet(MessageId.KEEPALIVE)


def encode_disconnect() -> bytes:
    return encode_packet(MessageId.DISCONNECT)


def encode_message_string(text: str) -> bytes:
    return encode_packet(MessageId.MESSAGESTRING, _cstr(text))


def encode_echo_request(stamp: int) -> bytes:
    return encode_packet(MessageId.ECHOREQUEST, _U64.pack(stamp))


def encode_echo_response(request_stamp: int, server_stamp: int) -> bytes:
    return encode_packet(MessageId.ECHORESPONSE, _U64.pack(request_stamp) + _U64.pack(server_stamp))


def encode_unrecognized(data: bytes = b"") -> bytes:
    return encode_packet(MessageId.UNRECOGNIZED_REQUEST, bytes(data))


# ---- MODELDEF ----

def _enc_rb_description(d: RigidBodyDescription, major: int) -> bytes:
    n = len(d.markers)
    out = [_cstr(d.name), _RB_DESC_HEAD.pack(d.id, d.parent_id, *d.offset, n)]
    out.append(struct.pack(f"<{3 * n}f", *(c for m in d.markers for c in m.offset)))
    out.append(struct.pack(f"<{n}i", *(m.active_label for m in d.markers)))
    if major >= 4:
        out.extend(_cstr(m.name) for m in d.markers)
    return b"".join(out)


def _enc_description(d, major: int) -> Tuple[int, bytes]:
    if isinstance(d, MarkerSetDescription):
        return DatasetType.MARKERSET, (_cstr(d.name) + _I32.pack(len(d.marker_names))
                                       + b"".join(_cstr(m) for m in d.marker_names))
    if isinstance(d, RigidBodyDescription):
        return DatasetType.RIGID_BODY, _enc_rb_description(d, major)
    if isinstance(d, SkeletonDescription):
        return DatasetType.SKELETON, (_cstr(d.name) + _I32.pack(d.id) + _I32.pack(len(d.rigid_bodies))
                                      + b"".join(_enc_rb_description(b, major) for b in d.rigid_bodies))
    if isinstance(d, ForcePlateDescription):
        if len(d.calibration_matrix) != 144 or len(d.corners) != 12:
            raise ValueError("force plate: calibration matrix needs 144 values, corners 12")
        return DatasetType.FORCE_PLATE, (
            _I32.pack(d.id) + _cstr(d.serial)
            + _FP_BODY.pack(d.width, d.length, *d.origin, *d.calibration_matrix, *d.corners,
                            d.plate_type, d.channel_data_type)
            + _I32.pack(len(d.channel_names)) + b"".join(_cstr(c) for c in d.channel_names))
    if isinstance(d, DeviceDescription):
        return DatasetType.DEVICE, (
            _I32.pack(d.id) + _cstr(d.name) + _cstr(d.serial) + _I32.pack(d.device_type)
            + _I32.pack(d.channel_data_type) + _I32.pack(len(d.channel_names))
            + b"".join(_cstr(c) for c in d.channel_names))
    if isinstance(d, CameraDescription):
        return DatasetType.CAMERA, _cstr(d.name) + _CAMERA.pack(*d.position, *d.orientation)
    if isinstance(d, AssetDescription):
        return DatasetType.ASSET, (
            _cstr(d.name) + _I32.pack(d.asset_type) + _I32.pack(d.id)
            + _I32.pack(len(d.rigid_bodies))
            + b"".join(_enc_rb_description(b, major) for b in d.rigid_bodies)
            + _I32.pack(len(d.markers))
            + b"".join(_cstr(m.name) + _MARKER_DESC.pack(m.id, *m.position, m.size, m.params)
                       for m in d.markers))
    if isinstance(d, UnknownDescription):
        return d.type, bytes(d.data)
    raise ValueError(f"not a NatNet description: {d!r}")


def encode_model_definitions(models: Union[ModelDefinitions, Iterable[Description]],
                             version=(3, 0)) -> bytes:
    """MODELDEF for the given descriptions, laid out for ``version``."""
    major, minor = normalize_version(version)
    sized = (major, minor) >= (4, 1)
    if isinstance(models, ModelDefinitions):
        models = models.models
    models = tuple(models)
    out = [_I32.pack(len(models))]
    for d in models:
        dtype, body = _enc_description(d, major)
        if isinstance(d, UnknownDescription) and not sized:
            raise ValueError("unknown descriptions can only be sent with NatNet 4.1+ byte counts")
        out.append(_I32.pack(int(dtype)))
        if sized:
            out.append(_I32.pack(len(body)))
        out.append(body)
    return encode_packet(MessageId.MODELDEF, b"".join(out))


# ---- FRAMEOFDATA ----

def _enc_rbs(rbs) -> bytes:
    pack = _RB.pack
    return b"".join(pack(b.id, *b.pos, *b.quat, b.mean_error, b.params & 0xFFFF) for b in rbs)


def _enc_lms(lms) -> bytes:
    pack = _LM.pack
    return b"".join(pack(m.id, *m.pos, m.size, m.params & 0xFFFF, m.residual) for m in lms)


def _enc_analog(items) -> bytes:
    out = []
    for a in items:
        out.append(_I32.pack(a.id) + _I32.pack(len(a.channels)))
        for ch in a.channels:
            out.append(_I32.pack(len(ch)) + struct.pack(f"<{len(ch)}f", *ch))
    return b"".join(out)


def _enc_datasets(f: FrameOfData, sized: bool):
    yield len(f.markersets), b"".join(
        _cstr(ms.name) + _I32.pack(len(ms.markers))
        + struct.pack(f"<{3 * len(ms.markers)}f", *(c for p in ms.markers for c in p))
        for ms in f.markersets)
    yield len(f.other_markers), struct.pack(f"<{3 * len(f.other_markers)}f",
                                            *(c for p in f.other_markers for c in p))
    yield len(f.rigid_bodies), _enc_rbs(f.rigid_bodies)
    yield len(f.skeletons), b"".join(
        _I32.pack(s.id) + _I32.pack(len(s.rigid_bodies)) + _enc_rbs(s.rigid_bodies)
        for s in f.skeletons)
    if sized:
        yield len(f.assets), b"".join(
            _I32.pack(a.id) + _I32.pack(len(a.rigid_bodies)) + _enc_rbs(a.rigid_bodies)
            + _I32.pack(len(a.markers)) + _enc_lms(a.markers) for a in f.assets)
    yield len(f.labeled_markers), _enc_lms(f.labeled_markers)
    yield len(f.force_plates), _enc_analog(f.force_plates)
    yield len(f.devices), _enc_analog(f.devices)


def encode_frame(frame: FrameOfData, version=(3, 0), end_tag: bool = True) -> bytes:
    """FRAMEOFDATA laid out for ``version``. Assets need 4.1+ (ValueError otherwise). The
    precision timestamp is written for 4.1 (0 when None) and for 4.0 only when the frame has one;
    3.x has none. ``end_tag`` appends the int32 0 that Motive sends after the frame params."""
    major, minor = normalize_version(version)
    sized = (major, minor) >= (4, 1)
    if frame.assets and not sized:
        raise ValueError(f"assets need NatNet 4.1+, not {major}.{minor}")
    out = [_I32.pack(frame.frame_number)]
    for n, body in _enc_datasets(frame, sized):
        out.append(_I32.pack(n))
        if sized:
            out.append(_I32.pack(len(body)))
        out.append(body)
    out.append(_SUFFIX.pack(frame.timecode, frame.timecode_subframe, frame.timestamp,
                            frame.stamp_camera_mid_exposure, frame.stamp_data_received,
                            frame.stamp_transmit))
    if sized or (major == 4 and frame.precision_timestamp_secs is not None):
        out.append(_PREC.pack(frame.precision_timestamp_secs or 0,
                              frame.precision_timestamp_frac_secs or 0))
    out.append(_U16.pack(frame.params & 0xFFFF))
    if end_tag:
        out.append(_I32.pack(0))
    return encode_packet(MessageId.FRAMEOFDATA, b"".join(out))


def encode(message: Message, version=None) -> bytes:
    """Encode any message dataclass (``version`` is needed for frames and model definitions)."""
    m = message
    if isinstance(m, FrameOfData):
        return encode_frame(m, version)
    if isinstance(m, ModelDefinitions):
        return encode_model_definitions(m, version)
    if isinstance(m, ServerInfo):
        return encode_server_info(m)
    if isinstance(m, (Connect, Discovery)):
        payload = _fixed(m.name, 256)
        if m.app_version is not None:
            payload += _v4(m.app_version)
            if m.natnet_version is not None:
                payload += _v4(m.natnet_version)
                if m.requested_version is not None:
                    payload += bytes([1 if m.subscribed_only else 0]) + _v4(m.requested_version)
        return encode_packet(MessageId.DISCOVERY if isinstance(m, Discovery) else MessageId.CONNECT,
                             payload)
    if isinstance(m, Request):
        return encode_request(m.command)
    if isinstance(m, Response):
        return encode_response(m.data)
    if isinstance(m, MessageString):
        return encode_message_string(m.text)
    if isinstance(m, EchoRequest):
        return encode_echo_request(m.stamp)
    if isinstance(m, EchoResponse):
        return encode_echo_response(m.request_stamp, m.server_stamp)
    if isinstance(m, UnrecognizedRequest):
        return encode_unrecognized(m.data)
    for cls, mid in ((RequestModelDef, MessageId.REQUEST_MODELDEF),
                     (RequestFrameOfData, MessageId.REQUEST_FRAMEOFDATA),
                     (Disconnect, MessageId.DISCONNECT), (KeepAlive, MessageId.KEEPALIVE),
                     (DisconnectByTimeout, MessageId.DISCONNECTBYTIMEOUT)):
        if isinstance(m, cls):
            return encode_packet(mid)
    raise ValueError(f"not a NatNet message: {m!r}")


# --------------------------------------------------------------------------------------------
# Frames: Motive Y-up -> ROS Z-up (REP-103)
# --------------------------------------------------------------------------------------------

#: Rotation taking Motive Y-up world coordinates to Z-up: v_zup = YUP_TO_ZUP @ v_yup, i.e.
#: (x, y, z) -> (x, -z, y). It is +90 degrees about x, det +1.
YUP_TO_ZUP = ((1.0, 0.0, 0.0),
              (0.0, 0.0, -1.0),
              (0.0, 1.0, 0.0))


def yup_to_zup_vector(v: Sequence[float]) -> Vec3:
    """A position or a free vector (e.g. a marker offset) from Y-up to Z-up: (x, y, z) -> (x, -z, y)."""
    return (float(v[0]), -float(v[2]), float(v[1]))


def zup_to_yup_vector(v: Sequence[float]) -> Vec3:
    """Inverse of :func:`yup_to_zup_vector`: (x, y, z) -> (x, z, -y)."""
    return (float(v[0]), float(v[2]), -float(v[1]))


def yup_to_zup(pos: Sequence[float], quat: Sequence[float]) -> Tuple[Vec3, Quat]:
    """Convert a Motive Y-up pose to ROS Z-up (REP-103).

    Motive's default world: y up, x and z on the floor (right-handed; with the calibration square
    the ground-plane axes follow the square). REP-103: z up, x forward, y left. The mapping
    (x, y, z) -> (x, -z, y) is the rotation R = Rx(+90 deg) (det +1, a proper rotation; a mere
    swap of y and z would be a reflection and turn right-handed poses into left-handed ones). It
    keeps x, sends the up axis y to z, and z to -y; it is the Z-up right-handed convention
    OptiTrack documents for its C3D export (export x = +x, y = -z, z = +y). Any other proper
    rotation about z differs only in where the arena's x axis points (mocap_optitrack for ROS 1
    uses (-x, z, y), ours turned by 180 degrees); whether Motive's own "Up Axis: Z" streaming
    option uses exactly this mapping is not verified (docs/natnet.md).

    The orientation is converted consistently: the body frame is re-expressed with the same R
    (a body modelled in Motive with its local y up gets its local z up), q' = r * q * r^-1 with
    r the quaternion of R. For a unit quaternion that is the vector part rotated by R and the
    scalar part unchanged: (qx, qy, qz, qw) -> (qx, -qz, qy, qw). Then for any body-frame vector v,
    rot(q', R v) = R rot(q, v), so positions, marker offsets and orientations stay consistent.
    """
    return ((float(pos[0]), -float(pos[2]), float(pos[1])),
            (float(quat[0]), -float(quat[2]), float(quat[1]), float(quat[3])))


def zup_to_yup(pos: Sequence[float], quat: Sequence[float]) -> Tuple[Vec3, Quat]:
    """Inverse of :func:`yup_to_zup` (what the emulator uses to stream Motive's default Y-up)."""
    return ((float(pos[0]), float(pos[2]), -float(pos[1])),
            (float(quat[0]), float(quat[2]), -float(quat[1]), float(quat[3])))
