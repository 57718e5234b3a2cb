"""The message dataclasses: one per NatNet message, the MODELDEF descriptions and the
FRAMEOFDATA contents (frozen; what decode_packet returns and encode takes).
"""
from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Optional, Tuple, Union

from .ids import Quat, Vec3, Version4


@dataclass(frozen=True)
class Connect:
    """CONNECT (client -> server). NatNetLib sends an sSender: a 256-byte name, the application's
    and the NatNet version (264 bytes). NatNet 4.x clients may append a 'subscribed data only'
    byte and a requested bitstream version (4 bytes); short legacy payloads ("Ping") decode with
    Nones."""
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
