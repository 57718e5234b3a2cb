"""The wire layouts both directions share: the 4-byte header and the little-endian structs.
"""
from __future__ import annotations

import struct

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
