"""Encoding (the emulator's side): message dataclasses -> datagrams. Invalid arguments raise
ValueError.
"""
from __future__ import annotations

import struct
from typing import Iterable, Optional, Tuple, Union

from .ids import DatasetType, MessageId, normalize_version
from .messages import (
    AssetDescription,
    CameraDescription,
    Connect,
    Description,
    DeviceDescription,
    Disconnect,
    DisconnectByTimeout,
    Discovery,
    EchoRequest,
    EchoResponse,
    ForcePlateDescription,
    FrameOfData,
    KeepAlive,
    MarkerSetDescription,
    Message,
    MessageString,
    ModelDefinitions,
    Request,
    RequestFrameOfData,
    RequestModelDef,
    Response,
    RigidBodyDescription,
    ServerInfo,
    SkeletonDescription,
    UnknownDescription,
    UnrecognizedRequest,
)
from .wire import (
    _CAMERA,
    _F32,
    _FP_BODY,
    _HDR,
    _I32,
    _LM,
    _MARKER_DESC,
    _PREC,
    _RB,
    _RB_DESC_HEAD,
    _SERVER_TAIL,
    _SUFFIX,
    _U16,
    _U64,
)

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
        rbs = b"".join(_enc_rb_description(b, major) for b in d.rigid_bodies)
        return DatasetType.SKELETON, (_cstr(d.name) + _I32.pack(d.id)
                                      + _I32.pack(len(d.rigid_bodies)) + rbs)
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
