"""NatNet 3.0 / 3.1 / 4.0 / 4.1 decoder and encoder (pure Python, struct-based, no rclpy).

OptiTrack Motive streams over UDP; every datagram is ``uint16 message_id, uint16 payload_bytes``
followed by the payload, all little-endian. :func:`decode_packet` turns one datagram into a typed,
frozen dataclass; the ``encode_*`` functions build datagrams (the emulator and the tests use them).
The layouts, the evidence behind them and the open questions are in ``docs/natnet.md``.

Robustness contract: for *any* input ``decode_packet`` either returns a message or raises
:class:`NatNetError` (a ``ValueError``) whose ``kind`` says what was wrong. Every count read from
the wire is checked against the bytes that remain before anything is allocated or looped over, so
the work done is bounded by the datagram's length.

Frames: Motive's default stream is Y-up; ROS (REP-103) is Z-up. :func:`yup_to_zup` converts a pose
(see its docstring for the mapping and why it is a proper rotation); :func:`quat_to_yaw` extracts
the heading about +z (``etcc_agent.core.geometry.quat_to_yaw``, re-exported here).

Modules, along the layers of a datagram: ``ids`` (message ids, versions, NatNetError),
``messages`` (the dataclasses), ``wire`` (header and struct layouts), ``decode``, ``encode``,
``frames`` (Y-up -> Z-up). Import from the package (``from etcc_mocap_bridge import natnet as
nn``): every name below is re-exported here.
"""
from __future__ import annotations

from .decode import decode_packet, peek_message_id
from .encode import (
    MAX_PAYLOAD as MAX_PAYLOAD,
    encode,
    encode_connect,
    encode_disconnect,
    encode_discovery,
    encode_echo_request,
    encode_echo_response,
    encode_frame,
    encode_keep_alive,
    encode_message_string,
    encode_model_definitions,
    encode_packet,
    encode_request,
    encode_request_frame_of_data,
    encode_request_modeldef,
    encode_response,
    encode_server_info,
    encode_unrecognized,
)
from .frames import (
    YUP_TO_ZUP,
    quat_to_yaw,
    yup_to_zup,
    yup_to_zup_vector,
    zup_to_yup,
    zup_to_yup_vector,
)
from .ids import (
    _KNOWN_IDS as _KNOWN_IDS,
    ERROR_KINDS,
    NAT_CONNECT,
    NAT_DISCONNECT,
    NAT_DISCONNECTBYTIMEOUT,
    NAT_DISCOVERY,
    NAT_ECHOREQUEST,
    NAT_ECHORESPONSE,
    NAT_FRAMEOFDATA,
    NAT_KEEPALIVE,
    NAT_MESSAGESTRING,
    NAT_MODELDEF,
    NAT_REQUEST,
    NAT_REQUEST_FRAMEOFDATA,
    NAT_REQUEST_MODELDEF,
    NAT_RESPONSE,
    NAT_SERVERINFO,
    NAT_UNRECOGNIZED_REQUEST,
    SUPPORTED_VERSIONS,
    DatasetType,
    MessageId,
    NatNetError,
    Quat as Quat,
    Vec3 as Vec3,
    Version4 as Version4,
    normalize_version,
)
from .messages import (
    TRACKING_VALID as TRACKING_VALID,
    AnalogData,
    AssetData,
    AssetDescription,
    CameraDescription,
    Connect,
    Description as Description,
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
    Message as Message,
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

# Re-exported outside __all__ (the ``X as X`` imports above), for callers and tests: the type
# aliases Vec3/Quat/Version4, the unions Message/Description, TRACKING_VALID, MAX_PAYLOAD and
# _KNOWN_IDS.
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
