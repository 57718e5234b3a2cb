"""Message ids, NatNet versions, the error type (NatNetError) and the type aliases.
"""
from __future__ import annotations

import enum
from typing import Tuple

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]  # (qx, qy, qz, qw), as on the wire
Version4 = Tuple[int, int, int, int]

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
    "version",     # no, an unsupported or a malformed NatNet version (version-dependent messages)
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
        supported = ", ".join("%d.%d" % v for v in SUPPORTED_VERSIONS)
        raise NatNetError("version", f"NatNet {major}.{minor} is not supported "
                                     f"(supported: {supported})")
    return major, minor
