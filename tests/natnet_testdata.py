"""Test helpers for the NatNet tests: where the real Motive captures live, and a tiny pcapng reader.

The captures (shared/testdata/natnet-v3, BSD-3 test data of python_natnet) live in the project's
shared/ folder, which sits beside the clone in CI and may sit inside it on a developer's machine;
``ETCC_NATNET_TESTDATA`` overrides both.

The pcapng reader understands what a Wireshark/dumpcap capture holds: section headers (either byte
order), interface descriptions (link type per interface), enhanced and simple packet blocks, and the
obsolete packet block; Ethernet (with 802.1Q tags), raw IPv4, BSD loopback and Linux cooked link
layers; IPv4 + UDP. Fragmented IP datagrams are reported, not reassembled (the capture has none).
"""
from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, List, Optional

import pytest

ROOT = Path(__file__).resolve().parents[1]
_CANDIDATES = (ROOT / "shared" / "testdata" / "natnet-v3",
               ROOT.parent / "shared" / "testdata" / "natnet-v3")


def natnet_dir() -> Optional[Path]:
    env = os.environ.get("ETCC_NATNET_TESTDATA")
    for p in ([Path(env)] if env else []) + list(_CANDIDATES):
        if (p / "mocapframe_packet_v3.bin").is_file():
            return p
    return None


def require_testdata() -> Path:
    d = natnet_dir()
    if d is None:
        pytest.skip("NatNet captures not found: expected shared/testdata/natnet-v3 inside or "
                    "beside the repository (or set ETCC_NATNET_TESTDATA)")
    return d


def packet(name: str) -> bytes:
    return (require_testdata() / name).read_bytes()


# ------------------------------------------------------------------------------------ pcapng

@dataclass(frozen=True)
class UdpDatagram:
    timestamp: int  # raw pcapng timestamp units (microseconds unless if_tsresol says otherwise)
    src: str
    sport: int
    dst: str
    dport: int
    payload: bytes


@dataclass
class PcapngStats:
    blocks: int = 0
    packets: int = 0
    non_ipv4: int = 0
    non_udp: int = 0
    fragments: int = 0
    truncated: int = 0


_SHB = 0x0A0D0D0A
_IDB, _PB, _SPB, _EPB = 1, 2, 3, 6


def _blocks(data: bytes) -> Iterator[tuple]:
    off, endian = 0, "<"
    while off + 12 <= len(data):
        btype = struct.unpack_from("<I", data, off)[0]
        if btype == _SHB:  # the byte-order magic decides how this section is read
            endian = "<" if data[off + 8:off + 12] == b"\x4d\x3c\x2b\x1a" else ">"
        btype, blen = struct.unpack_from(endian + "II", data, off)
        if blen < 12 or off + blen > len(data):
            raise ValueError(f"pcapng block at {off} has bad length {blen}")
        yield btype, data[off + 8:off + blen - 4], endian
        off += blen


def _frames(data: bytes, stats: PcapngStats) -> Iterator[tuple]:
    links: List[tuple] = []  # (linktype, snaplen) per interface of the current section
    for btype, body, e in _blocks(data):
        stats.blocks += 1
        if btype == _SHB:
            links = []
        elif btype == _IDB:
            linktype, _, snaplen = struct.unpack_from(e + "HHI", body, 0)
            links.append((linktype, snaplen))
        elif btype == _EPB:
            iface, th, tl, cap, orig = struct.unpack_from(e + "IIIII", body, 0)
            yield links[iface][0], (th << 32) | tl, body[20:20 + cap], cap < orig
        elif btype == _PB:
            iface, _drops, th, tl, cap, orig = struct.unpack_from(e + "HHIIII", body, 0)
            yield links[iface][0], (th << 32) | tl, body[20:20 + cap], cap < orig
        elif btype == _SPB:
            orig = struct.unpack_from(e + "I", body, 0)[0]
            linktype, snaplen = links[0]
            cap = min(orig, snaplen) if snaplen else orig
            yield linktype, 0, body[4:4 + cap], cap < orig


def _ipv4(linktype: int, frame: bytes) -> Optional[bytes]:
    if linktype == 1:  # Ethernet
        off, ethertype = 14, struct.unpack_from(">H", frame, 12)[0]
        while ethertype in (0x8100, 0x88A8):  # VLAN tags
            ethertype = struct.unpack_from(">H", frame, off + 2)[0]
            off += 4
        return frame[off:] if ethertype == 0x0800 else None
    if linktype in (101, 228):  # raw IP / raw IPv4
        return frame if frame[:1] and frame[0] >> 4 == 4 else None
    if linktype == 0:  # BSD loopback: 4-byte address family in host order
        return frame[4:] if frame[4:5] and frame[4] >> 4 == 4 else None
    if linktype == 113:  # Linux cooked v1
        return frame[16:] if struct.unpack_from(">H", frame, 14)[0] == 0x0800 else None
    if linktype == 276:  # Linux cooked v2
        return frame[20:] if struct.unpack_from(">H", frame, 0)[0] == 0x0800 else None
    return None


def read_udp(path, stats: Optional[PcapngStats] = None) -> List[UdpDatagram]:
    """Every complete, unfragmented IPv4/UDP datagram of a pcapng file, in capture order."""
    stats = stats if stats is not None else PcapngStats()
    out = []
    for linktype, ts, frame, snapped in _frames(Path(path).read_bytes(), stats):
        stats.packets += 1
        if snapped:
            stats.truncated += 1
            continue
        ip = _ipv4(linktype, frame)
        if ip is None or len(ip) < 20:
            stats.non_ipv4 += 1
            continue
        ihl = (ip[0] & 0x0F) * 4
        total = struct.unpack_from(">H", ip, 2)[0]
        flags_frag = struct.unpack_from(">H", ip, 6)[0]
        if ip[9] != 17:
            stats.non_udp += 1
            continue
        if flags_frag & 0x3FFF:  # more-fragments flag or a fragment offset
            stats.fragments += 1
            continue
        ip = ip[:total]
        sport, dport, ulen = struct.unpack_from(">HHH", ip, ihl)
        src = ".".join(str(b) for b in ip[12:16])
        dst = ".".join(str(b) for b in ip[16:20])
        out.append(UdpDatagram(ts, src, sport, dst, dport, bytes(ip[ihl + 8:ihl + ulen])))
    return out
