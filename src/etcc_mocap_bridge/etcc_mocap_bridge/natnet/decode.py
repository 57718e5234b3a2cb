"""Decoding: one datagram -> a message dataclass, every count bounds-checked (see the
package docstring for the robustness contract).
"""
from __future__ import annotations

import struct
from typing import Optional, Tuple

from .ids import DatasetType, MessageId, NatNetError, Vec3, normalize_version
from .messages import (
    AnalogData,
    AssetData,
    AssetDescription,
    CameraDescription,
    Connect,
    DeviceDescription,
    Disconnect,
    DisconnectByTimeout,
    Discovery,
    EchoRequest,
    EchoResponse,
    ForcePlateDescription,
    FrameOfData,
    KeepAlive,
    LabeledMarker,
    MarkerDescription,
    MarkerSetData,
    MarkerSetDescription,
    Message,
    MessageString,
    ModelDefinitions,
    Request,
    RequestFrameOfData,
    RequestModelDef,
    Response,
    RigidBodyData,
    RigidBodyDescription,
    RigidBodyMarkerDescription,
    ServerInfo,
    SkeletonData,
    SkeletonDescription,
    UnknownDescription,
    UnrecognizedRequest,
)
from .wire import (
    _CAMERA,
    _FP_BODY,
    _HDR,
    _I32,
    _LM,
    _LM_SIZE,
    _MARKER_DESC,
    _PREC,
    _RB,
    _RB_DESC_HEAD,
    _RB_SIZE,
    _SERVER_TAIL,
    _SUFFIX,
    _U16,
    _U64,
)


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
        raise NatNetError("truncated",
                          f"{len(data)}-byte datagram is shorter than the 4-byte header")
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
