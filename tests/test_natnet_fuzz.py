"""Quick fuzz of the NatNet decoder: whatever arrives, only NatNetError may come out.
(The long run is `python -m etcc_mocap_bridge.fuzz --count 100000`, see
benchmarks/natnet_fuzz.json.)"""
import struct

from hypothesis import given, settings, strategies as st

from etcc_mocap_bridge import fuzz, natnet as nn
from natnet_testdata import natnet_dir, packet

VERSIONS = nn.SUPPORTED_VERSIONS


def _decode_or_natnet_error(data, version):
    try:
        nn.decode_packet(data, version)
    except nn.NatNetError as exc:
        assert exc.kind in nn.ERROR_KINDS
        return exc.kind
    return "ok"


def test_mutation_fuzz_only_raises_natnet_error():
    corpus = fuzz.real_corpus(natnet_dir()) + fuzz.synthetic_corpus()
    summary = fuzz.run_fuzz(3000, seed=12345, corpus=corpus)
    assert summary["crashes"] == 0, summary["crash_examples"]
    kinds = {k.split(":", 1)[1] for k in summary["outcomes"] if k.startswith("NatNetError:")}
    assert kinds <= set(nn.ERROR_KINDS)
    assert summary["outcomes"].get("ok", 0) > 0 and len(kinds) >= 4


def test_every_truncation_and_bit_flip_of_the_real_frame_and_modeldef():
    for name in ("mocapframe_packet_v3.bin", "modeldef_packet_v3.bin", "serverinfo_packet_v3.bin"):
        raw = packet(name)
        for n in range(len(raw)):
            cut = bytearray(raw[:n])
            assert _decode_or_natnet_error(bytes(cut), (3, 0)) == "truncated"
            if n >= 4:  # with the header's length made consistent, the payload parser is reached
                struct.pack_into("<H", cut, 2, n - 4)
                _decode_or_natnet_error(bytes(cut), (3, 0))
        for i in range(len(raw) * 8):
            b = bytearray(raw)
            b[i // 8] ^= 1 << (i % 8)
            for v in ((3, 0), (4, 1)):
                _decode_or_natnet_error(bytes(b), v)


def test_every_truncation_of_rich_4_1_packets():
    for raw, v in fuzz.synthetic_corpus():
        for n in range(4, len(raw)):
            cut = bytearray(raw[:n])
            struct.pack_into("<H", cut, 2, n - 4)
            _decode_or_natnet_error(bytes(cut), v)


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(sorted(nn._KNOWN_IDS)), st.binary(max_size=400), st.sampled_from(VERSIONS))
def test_random_payloads(message_id, body, version):
    raw = struct.pack("<HH", message_id, len(body)) + body
    _decode_or_natnet_error(raw, version)


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=64), st.one_of(st.none(), st.sampled_from(VERSIONS), st.just((9, 9))))
def test_random_datagrams(data, version):
    _decode_or_natnet_error(data, version)
