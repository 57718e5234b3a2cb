"""Decode the real Motive 2.1 / NatNet 3.0 packets and check the values published with them
(shared/testdata/natnet-v3/README.md), plus the whole captured session (traffic.pcapng)."""
import collections

import numpy as np
import pytest

from etcc_mocap_bridge import natnet as nn
from natnet_testdata import PcapngStats, packet, read_udp, require_testdata

V3 = (3, 0)


def approx(x, rel=1e-6, abs=1e-9):
    return pytest.approx(x, rel=rel, abs=abs)


def test_server_info():
    m = nn.decode_packet(packet("serverinfo_packet_v3.bin"))
    assert isinstance(m, nn.ServerInfo)
    # the 256-byte name field carries stale buffer bytes after the NUL; only "Motive" is the name
    assert m.name == "Motive"
    assert m.app_version == (2, 1, 0, 0)
    assert m.natnet_version == (3, 0, 0, 0)
    assert m.version == (3, 0)
    assert m.clock_frequency == 3_312_787
    assert m.data_port == 1511
    assert m.multicast is True
    assert m.multicast_group == "239.255.42.99"


def test_model_definitions():
    m = nn.decode_packet(packet("modeldef_packet_v3.bin"), V3)
    assert isinstance(m, nn.ModelDefinitions)
    assert len(m.models) == 3
    rb, ms1, ms2 = m.models
    assert isinstance(rb, nn.RigidBodyDescription)
    assert (rb.name, rb.id, rb.parent_id, rb.offset) == ("RaceQuad", 2, -1, (0.0, 0.0, 0.0))
    assert len(rb.markers) == 5
    assert rb.markers[0].offset == approx((0.16115899, 0.0350516, -0.0321813))
    assert all(mk.name is None and mk.active_label == 0 for mk in rb.markers)  # 3.0: no names
    assert ms1 == nn.MarkerSetDescription("RaceQuad", tuple(f"Marker{i}" for i in range(1, 6)))
    assert ms2 == nn.MarkerSetDescription("all", tuple(f"RaceQuad_{i}" for i in range(1, 6)))
    assert m.rigid_body_names() == {2: "RaceQuad"}


def test_frame_of_data():
    raw = packet("mocapframe_packet_v3.bin")
    assert len(raw) == 336
    f = nn.decode_packet(raw, V3)
    assert isinstance(f, nn.FrameOfData)
    assert f.frame_number == 162734
    assert f.markersets == ()
    assert len(f.rigid_bodies) == 1
    rb = f.rigid_bodies[0]
    assert rb.id == 2
    assert rb.pos == approx((0.1744466, 1.4471314, -0.7343040))
    assert rb.quat == approx((-0.05459423, 0.5099482, 0.04370357, -0.8573577))
    assert rb.mean_error == approx(0.0005152203)
    assert rb.tracking_valid
    assert f.rigid_body(2) is rb and f.rigid_body(3) is None
    assert f.skeletons == () and f.assets == ()
    assert len(f.labeled_markers) == 6
    lm = f.labeled_markers[0]
    assert (lm.model_id, lm.marker_id) == (2, 1)
    assert lm.pos == approx((0.1272162, 1.5050275, -0.8858284))
    assert lm.size == approx(0.02143982)
    assert lm.params == 10 and lm.point_cloud_solved and lm.has_model and not lm.occluded
    assert lm.residual == approx(0.0002074828)
    assert f.force_plates == () and f.devices == ()
    assert (f.timecode, f.timecode_subframe) == (0, 0)
    assert f.timestamp == approx(1356.117, rel=0, abs=5e-4)
    assert f.stamp_camera_mid_exposure == 1416497730518
    assert f.stamp_data_received == 1416497745808
    assert f.stamp_transmit == 1416497748722
    assert f.precision_timestamp_secs is None and f.precision_timestamp_frac_secs is None
    assert f.params == 0 and not f.is_recording and not f.tracked_models_changed
    # the legacy "other markers" list repeats the five rigid-body markers
    assert len(f.other_markers) == 5 and f.other_markers[0] == lm.pos


def test_occluded_frame():
    f = nn.decode_packet(packet("mocapframe_packet_occluded_v3.bin"), V3)
    assert f.frame_number == 269007
    assert [ms.name for ms in f.markersets] == ["FakeTree", "all"]
    assert all(len(ms.markers) == 5 for ms in f.markersets)
    assert [rb.id for rb in f.rigid_bodies] == [7]
    assert f.rigid_bodies[0].tracking_valid
    assert len(f.labeled_markers) == 4  # one of FakeTree's five markers is occluded
    assert {m.model_id for m in f.labeled_markers} == {7}
    assert sorted(m.marker_id for m in f.labeled_markers) == [2, 3, 4, 5]
    assert f.timestamp == approx(8966.9, rel=0, abs=1e-6)


def test_small_messages():
    c = nn.decode_packet(packet("connect_packet_v3.bin"))
    assert c == nn.Connect("NatNetLib", (3, 0, 0, 0), (3, 0, 0, 0))
    d = nn.decode_packet(packet("discovery_packet_v3.bin"))
    assert isinstance(d, nn.Discovery) and d.name == "NatNetLib"
    assert nn.decode_packet(packet("requestmodeldef_packet_v3.bin")) == nn.RequestModelDef()
    e = nn.decode_packet(packet("echorequest_packet_v3.bin"))
    r = nn.decode_packet(packet("echoresponse_packet_v3.bin"))
    assert isinstance(e, nn.EchoRequest) and isinstance(r, nn.EchoResponse)
    assert r.request_stamp == e.stamp
    # the server stamp is on the same high-resolution clock as the frames' stamps
    assert abs(r.server_stamp - 1416497748722) < 3_312_787 * 60


@pytest.mark.parametrize("name", ["connect_packet_v3.bin", "discovery_packet_v3.bin",
                                  "echorequest_packet_v3.bin", "echoresponse_packet_v3.bin",
                                  "mocapframe_packet_v3.bin", "mocapframe_packet_occluded_v3.bin",
                                  "modeldef_packet_v3.bin", "requestmodeldef_packet_v3.bin"])
def test_reencoding_is_byte_identical(name):
    """Our encoder reproduces Motive's bytes exactly (server info differs only in the stale bytes
    after the name's NUL), which pins the layout, including the int32 end tag after the params."""
    raw = packet(name)
    assert nn.encode(nn.decode_packet(raw, V3), V3) == raw


def test_server_info_reencoding_differs_only_in_name_padding():
    raw = packet("serverinfo_packet_v3.bin")
    again = nn.encode(nn.decode_packet(raw))
    assert len(again) == len(raw)
    assert again[:4 + 7] == raw[:4 + 7]            # header + "Motive\0"
    assert again[4 + 256:] == raw[4 + 256:]        # versions and connection info


def _rot(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_quaternion_convention_against_the_markers():
    """The labelled markers of the frame, the rigid-body pose and the MODELDEF marker offsets
    agree when the quaternion is read (qx, qy, qz, qw) and rotates body vectors into the world,
    *and* the offsets' x is negated: Motive 2.1's MODELDEF offsets are mirrored in x relative to the
    streamed pose (docs/natnet.md). As stored, they miss by centimetres."""
    md = nn.decode_packet(packet("modeldef_packet_v3.bin"), V3)
    f = nn.decode_packet(packet("mocapframe_packet_v3.bin"), V3)
    rb, desc = f.rigid_bodies[0], md.rigid_bodies[0]
    offsets = np.array([m.offset for m in desc.markers])
    world = np.array([m.pos for m in f.labeled_markers if m.model_id == desc.id])
    order = [m.marker_id - 1 for m in f.labeled_markers if m.model_id == desc.id]
    offsets = offsets[order]
    R, p = _rot(rb.quat), np.array(rb.pos)
    mirrored = p + (offsets * [-1, 1, 1]) @ R.T
    as_stored = p + offsets @ R.T
    assert np.abs(mirrored - world).max() < 1.5e-3          # within the 0.5 mm mean marker error
    assert np.abs(as_stored - world).max() > 0.05
    # and the same holds after converting everything to Z-up
    pz, qz = nn.yup_to_zup(rb.pos, rb.quat)
    wz = np.array([nn.yup_to_zup_vector(w) for w in world])
    oz = np.array([nn.yup_to_zup_vector(o) for o in offsets * [-1, 1, 1]])
    assert np.abs(np.array(pz) + oz @ _rot(qz).T - wz).max() < 1.5e-3


def test_version_is_required_and_checked():
    raw = packet("mocapframe_packet_v3.bin")
    for bad in (None, (2, 9), (5, 0), (3,), "x", (4, 2)):
        with pytest.raises(nn.NatNetError) as ei:
            nn.decode_packet(raw, bad)
        assert ei.value.kind == "version"
    # 4-tuples (ServerInfo.natnet_version) are accepted
    assert nn.decode_packet(raw, (3, 0, 0, 0)).frame_number == 162734
    # 3.1 has the 3.0 frame layout
    assert nn.decode_packet(raw, (3, 1)).frame_number == 162734


def test_decoding_as_4_1_fails_cleanly():
    """A 3.0 frame read with the 4.1 layout runs into the byte counts, not into garbage."""
    with pytest.raises(nn.NatNetError):
        nn.decode_packet(packet("mocapframe_packet_v3.bin"), (4, 1))


def test_pcapng_session_decodes_completely():
    d = require_testdata()
    stats = PcapngStats()
    dgrams = read_udp(d / "traffic.pcapng", stats)
    assert stats.fragments == 0 and stats.truncated == 0
    natnet = [g for g in dgrams if 1510 in (g.sport, g.dport) or 1511 in (g.sport, g.dport)]
    assert len(natnet) == len(dgrams) == 550
    kinds = collections.Counter()
    frames = []
    version = None
    for g in natnet:
        assert len(g.payload) == 4 + int.from_bytes(g.payload[2:4], "little")
        m = nn.decode_packet(g.payload, version)
        if isinstance(m, nn.ServerInfo):
            version = m.version
        kinds[type(m).__name__] += 1
        if isinstance(m, nn.FrameOfData):
            frames.append((g, m))
    assert kinds == {"FrameOfData": 518, "EchoRequest": 9, "EchoResponse": 9, "Request": 4,
                     "Response": 3, "ServerInfo": 2, "Discovery": 1, "Connect": 1,
                     "RequestModelDef": 1, "ModelDefinitions": 1, "UnrecognizedRequest": 1}
    # frames are multicast from the server's data port to the default group
    assert {(g.sport, g.dst, g.dport) for g, _ in frames} == {(1511, "239.255.42.99", 1511)}
    numbers = [m.frame_number for _, m in frames]
    assert numbers == sorted(numbers)
    assert all(m.rigid_bodies and m.rigid_bodies[0].id == 2 for _, m in frames)
    # the session's requests, as the SDK's sample client sends them
    requests = [nn.decode_packet(g.payload).command for g in natnet
                if nn.peek_message_id(g.payload) == nn.NAT_REQUEST]
    assert requests[1:] == ["FrameRate", "AnalogSamplesPerMocapFrame", "TestRequest"]
    assert requests[0].startswith("service20,-1,")
    responses = [nn.decode_packet(g.payload) for g in natnet
                 if nn.peek_message_id(g.payload) == nn.NAT_RESPONSE]
    assert responses[1].float32 == 120.0          # FrameRate
    assert responses[2].int32 == 0                # AnalogSamplesPerMocapFrame
    # timestamps advance at the frame rate
    ts = np.array([m.timestamp for _, m in frames])
    fn = np.array(numbers)
    assert np.allclose(np.diff(ts) * 120.0, np.diff(fn), atol=1e-3)


def test_header_errors():
    raw = packet("mocapframe_packet_v3.bin")
    for bad in (b"", b"\x07", b"\x07\x00\x4c"):
        with pytest.raises(nn.NatNetError) as ei:
            nn.decode_packet(bad, V3)
        assert ei.value.kind == "truncated"
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(raw[:-1], V3)   # header promises one more byte than arrived
    assert ei.value.kind == "truncated"
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(b"\x63\x00\x00\x00")
    assert ei.value.kind == "message_id"
    # bytes beyond the header's length are ignored
    assert nn.decode_packet(raw + b"junk", V3).frame_number == 162734
    assert isinstance(nn.NatNetError("count", "x"), ValueError)


def test_huge_counts_are_rejected_before_allocation():
    raw = bytearray(packet("mocapframe_packet_v3.bin"))
    raw[12:16] = (0x7FFFFFFF).to_bytes(4, "little")   # other-marker count
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(bytes(raw), V3)
    assert ei.value.kind == "count"
    raw[12:16] = (-5 & 0xFFFFFFFF).to_bytes(4, "little")
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(bytes(raw), V3)
    assert ei.value.kind == "count"
    md = bytearray(packet("modeldef_packet_v3.bin"))
    md[4:8] = (10 ** 9).to_bytes(4, "little")
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(bytes(md), V3)
    assert ei.value.kind == "count"
    md = bytearray(packet("modeldef_packet_v3.bin"))
    md[8:12] = (9).to_bytes(4, "little")               # unknown description type, no size in 3.0
    with pytest.raises(nn.NatNetError) as ei:
        nn.decode_packet(bytes(md), V3)
    assert ei.value.kind == "dataset"
