"""Encoder/decoder round trips (hypothesis) for the NatNet 3.0 and 4.1 layouts (3.1 and 4.0 too),
and a hand-checked 4.1 frame: byte counts after every data-set count."""
import struct

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from etcc_mocap_bridge import natnet as nn

f32 = st.floats(width=32, allow_nan=False)
i32 = st.integers(-2**31, 2**31 - 1)
u16 = st.integers(0, 0xFFFF)
u32 = st.integers(0, 2**32 - 1)
u64 = st.integers(0, 2**64 - 1)
vec3 = st.tuples(f32, f32, f32)
quat = st.tuples(f32, f32, f32, f32)
name = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\0"), max_size=12)
small = dict(max_size=3)

rigid_body = st.builds(nn.RigidBodyData, i32, vec3, quat, f32, u16)
labeled = st.builds(nn.LabeledMarker, i32, vec3, f32, u16, f32)
analog = st.builds(nn.AnalogData, i32,
                   st.lists(st.lists(f32, **small).map(tuple), **small).map(tuple))


def frames(version):
    sized = version >= (4, 1)
    prec = st.tuples(u32, u32) if sized else (st.one_of(st.none(), st.tuples(u32, u32))
                                              if version[0] == 4 else st.none())
    return st.builds(
        lambda fn, ms, om, rbs, sk, assets, lms, fps, devs, tc, tcs, ts, s, p, params: (
            nn.FrameOfData(fn, tuple(ms), tuple(om), tuple(rbs), tuple(sk), tuple(assets),
                           tuple(lms), tuple(fps), tuple(devs), tc, tcs, ts, *s,
                           *(p or (None, None)), params)),
        i32,
        st.lists(st.builds(nn.MarkerSetData, name, st.lists(vec3, **small).map(tuple)), **small),
        st.lists(vec3, **small),
        st.lists(rigid_body, max_size=4),
        st.lists(st.builds(nn.SkeletonData, i32, st.lists(rigid_body, **small).map(tuple)),
                 **small),
        st.lists(st.builds(nn.AssetData, i32, st.lists(rigid_body, **small).map(tuple),
                           st.lists(labeled, **small).map(tuple)), **small)
        if sized else st.just([]),
        st.lists(labeled, max_size=4),
        st.lists(analog, **small),
        st.lists(analog, **small),
        u32, u32, st.floats(allow_nan=False), st.tuples(u64, u64, u64), prec, u16)


def rb_descriptions(version):
    mname = name if version[0] >= 4 else st.none()
    marker = st.builds(nn.RigidBodyMarkerDescription, vec3, i32, mname)
    return st.builds(nn.RigidBodyDescription, name, i32, i32, vec3,
                     st.lists(marker, max_size=4).map(tuple))


def model_defs(version):
    rbd = rb_descriptions(version)
    kinds = [
        st.builds(nn.MarkerSetDescription, name, st.lists(name, **small).map(tuple)),
        rbd,
        st.builds(nn.SkeletonDescription, name, i32, st.lists(rbd, **small).map(tuple)),
        st.builds(nn.ForcePlateDescription, i32, name, f32, f32, vec3,
                  st.lists(f32, min_size=144, max_size=144).map(tuple),
                  st.lists(f32, min_size=12, max_size=12).map(tuple), i32, i32,
                  st.lists(name, **small).map(tuple)),
        st.builds(nn.DeviceDescription, i32, name, name, i32, i32,
                  st.lists(name, **small).map(tuple)),
        st.builds(nn.CameraDescription, name, vec3, quat),
        st.builds(nn.AssetDescription, name, i32, i32, st.lists(rbd, **small).map(tuple),
                  st.lists(st.builds(nn.MarkerDescription, name, i32, vec3, f32, u16),
                           **small).map(tuple)),
    ]
    if version >= (4, 1):  # only 4.1's byte counts let a decoder skip what it does not know
        kinds.append(st.builds(nn.UnknownDescription, st.integers(7, 1000), st.binary(max_size=20)))
    return st.lists(st.one_of(kinds), max_size=5).map(lambda ms: nn.ModelDefinitions(tuple(ms)))


SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.mark.parametrize("version", [(3, 0), (3, 1), (4, 0), (4, 1)])
def test_frame_round_trip(version):
    @SETTINGS
    @given(frames(version))
    def check(frame):
        raw = nn.encode_frame(frame, version)
        assert nn.decode_packet(raw, version) == frame
        assert nn.encode(nn.decode_packet(raw, version), version) == raw
    check()


@pytest.mark.parametrize("version", [(3, 0), (3, 1), (4, 0), (4, 1)])
def test_model_definitions_round_trip(version):
    @SETTINGS
    @given(model_defs(version))
    def check(md):
        raw = nn.encode_model_definitions(md, version)
        assert nn.decode_packet(raw, version) == md
    check()


@SETTINGS
@given(st.one_of(
    st.builds(nn.ServerInfo, name, st.tuples(*[st.integers(0, 255)] * 4),
              st.tuples(*[st.integers(0, 255)] * 4), u64, u16, st.booleans(),
              st.tuples(*[st.integers(0, 255)] * 4).map(lambda t: ".".join(map(str, t)))),
    st.builds(nn.Connect, name, st.tuples(*[st.integers(0, 255)] * 4),
              st.tuples(*[st.integers(0, 255)] * 4)),
    st.builds(nn.Connect, name, st.tuples(*[st.integers(0, 255)] * 4),
              st.tuples(*[st.integers(0, 255)] * 4), st.booleans(),
              st.tuples(*[st.integers(0, 255)] * 4)),
    st.builds(nn.Discovery, name, st.tuples(*[st.integers(0, 255)] * 4),
              st.tuples(*[st.integers(0, 255)] * 4)),
    st.builds(nn.Request, name), st.builds(nn.Response, st.binary(max_size=40)),
    st.builds(nn.MessageString, name), st.builds(nn.EchoRequest, u64),
    st.builds(nn.EchoResponse, u64, u64), st.builds(nn.UnrecognizedRequest, st.binary(max_size=40)),
    st.sampled_from([nn.RequestModelDef(), nn.RequestFrameOfData(), nn.KeepAlive(), nn.Disconnect(),
                     nn.DisconnectByTimeout()])))
def test_other_messages_round_trip(msg):
    assert nn.decode_packet(nn.encode(msg)) == msg


def test_4_1_layout_by_hand():
    """Walk a 4.1 frame field by field: every data-set count is followed by its byte count, assets
    sit between skeletons and labelled markers, and the precision timestamp precedes the params."""
    rb = nn.RigidBodyData(5, (1.0, 2.0, 3.0), (0.0, 0.0, 0.0, 1.0), 2.0 ** -10, 1)
    # float32-exact
    lm = nn.LabeledMarker((5 << 16) | 1, (1.5, 2.0, 3.0), 2.0 ** -6, 0x0A, 2.0 ** -12)
    asset = nn.AssetData(9, (rb,), (lm,))
    frame = nn.FrameOfData(
        frame_number=42, markersets=(nn.MarkerSetData("tb3_1", ((1.0, 2.0, 3.0),)),),
        rigid_bodies=(rb,), assets=(asset,), labeled_markers=(lm, lm),
        force_plates=(nn.AnalogData(1, ((1.0, 2.0),)),), timecode=7, timecode_subframe=8,
        timestamp=12.5, stamp_camera_mid_exposure=100, stamp_data_received=200, stamp_transmit=300,
        precision_timestamp_secs=1_700_000_000, precision_timestamp_frac_secs=123, params=2)
    raw = nn.encode_frame(frame, (4, 1))
    mid, size = struct.unpack_from("<HH", raw, 0)
    assert mid == nn.NAT_FRAMEOFDATA and size == len(raw) - 4
    o = 4

    def take(fmt):
        nonlocal o
        v = struct.unpack_from("<" + fmt, raw, o)
        o += struct.calcsize("<" + fmt)
        return v

    assert take("i") == (42,)
    assert take("ii") == (1, len(b"tb3_1\0") + 4 + 12)       # markersets: count, bytes
    o += len(b"tb3_1\0") + 4 + 12
    assert take("ii") == (0, 0)                              # other markers
    assert take("ii") == (1, 38)                             # rigid bodies
    o += 38
    assert take("ii") == (0, 0)                              # skeletons
    assert take("ii") == (1, 4 + 4 + 38 + 4 + 26)            # assets
    o += 4 + 4 + 38 + 4 + 26
    assert take("ii") == (2, 52)                             # labelled markers
    o += 52
    assert take("ii") == (1, 4 + 4 + 4 + 8)                  # force plates
    o += 20
    assert take("ii") == (0, 0)                              # devices
    assert take("IIdQQQ") == (7, 8, 12.5, 100, 200, 300)
    assert take("II") == (1_700_000_000, 123)
    assert take("H") == (2,)
    assert take("i") == (0,)                                 # end tag
    assert o == len(raw)
    back = nn.decode_packet(raw, (4, 1))
    assert back == frame and back.tracked_models_changed


def test_4_1_byte_count_mismatch_is_an_error():
    frame = nn.FrameOfData(1, rigid_bodies=(nn.RigidBodyData(1, (0, 0, 0), (0, 0, 0, 1)),))
    raw = bytearray(nn.encode_frame(frame, (4, 1)))
    # rigid-body byte count sits after frame number, 2 x (count, bytes) and the rb count
    off = 4 + 4 + 8 + 8 + 4
    assert struct.unpack_from("<i", raw, off) == (38,)
    for bad in (37, 39, 10 ** 6, -1):
        raw[off:off + 4] = struct.pack("<i", bad)
        with pytest.raises(nn.NatNetError) as ei:
            nn.decode_packet(bytes(raw), (4, 1))
        assert ei.value.kind in ("bytecount", "count", "truncated")


def test_4_0_precision_timestamp_is_optional():
    """The official samples disagree on whether 4.0 frames carry the precision timestamp; the
    decoder accepts both (by the bytes left), the encoder writes it only when given."""
    base = nn.FrameOfData(3, timestamp=1.0)
    with_prec = nn.FrameOfData(3, timestamp=1.0, precision_timestamp_secs=5,
                               precision_timestamp_frac_secs=6)
    assert len(nn.encode_frame(with_prec, (4, 0))) == len(nn.encode_frame(base, (4, 0))) + 8
    for f in (base, with_prec):
        assert nn.decode_packet(nn.encode_frame(f, (4, 0)), (4, 0)) == f
        assert nn.decode_packet(nn.encode_frame(f, (4, 0), end_tag=False), (4, 0)) == f
    # 4.1 always has it (0 when unknown); 3.x never
    assert nn.decode_packet(nn.encode_frame(base, (4, 1)), (4, 1)).precision_timestamp_secs == 0
    assert nn.decode_packet(nn.encode_frame(with_prec, (3, 0)), (3, 0)) == base


def test_4_1_modeldef_skips_unknown_descriptions():
    rb = nn.RigidBodyDescription("tb3_1", 1, -1, (0.0, 0.0, 0.0),
                                 (nn.RigidBodyMarkerDescription((0.125, 0.0, 0.0), 0, "m1"),))
    md = nn.ModelDefinitions((nn.UnknownDescription(42, b"\x01\x02\x03"), rb))
    back = nn.decode_packet(nn.encode_model_definitions(md, (4, 1)), (4, 1))
    assert (back.rigid_bodies == (rb,)
            and back.models[0] == nn.UnknownDescription(42, b"\x01\x02\x03"))
    with pytest.raises(ValueError):
        nn.encode_model_definitions(md, (3, 0))


def test_encoder_argument_errors():
    with pytest.raises(ValueError):
        nn.encode_frame(nn.FrameOfData(1, assets=(nn.AssetData(1),)), (4, 0))
    with pytest.raises(ValueError):
        nn.encode_request("a\0b")
    with pytest.raises(ValueError):  # more than a uint16 payload
        nn.encode_frame(nn.FrameOfData(1, other_markers=((0.0, 0.0, 0.0),) * 6000), (3, 0))
    with pytest.raises(nn.NatNetError):
        nn.encode_frame(nn.FrameOfData(1), (2, 9))
