"""Check the PyPI NatNet clients against the real Motive packets and our 4.x encodings.

Run in a throw-away venv that has them (they are not project dependencies):

    python3 -m venv /tmp/nnlibs && /tmp/nnlibs/bin/pip install natnet==0.3.0 natnetsdk==4.1.1
    /tmp/nnlibs/bin/python benchmarks/natnet_libraries_eval.py [testdata dir]

Prints, per library: the decoded values of the 3.0 packets, whether a 4.1 frame / 4.1 model
definition built by etcc_mocap_bridge.natnet decodes to the right values, and which exception types
escape on a few thousand mutated packets. docs/natnet.md records the results.
"""
import collections
import contextlib
import dataclasses
import io
import random
import resource
import signal
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src" / "etcc_mocap_bridge"))

from etcc_mocap_bridge import fuzz, natnet  # noqa: E402

nn = natnet

TESTDATA = Path(sys.argv[1]) if len(sys.argv) > 1 else fuzz.find_testdata()


def quiet(fn, *a):
    with contextlib.redirect_stdout(io.StringIO()):
        return fn(*a)


def rich_41():
    f = fuzz._rich_frame(True, True)
    defs = nn.encode_model_definitions(fuzz._rich_modeldef((4, 1)), (4, 1))
    return f, nn.encode_frame(f, (4, 1)), defs


def frames_40(frame):
    """4.0 frames without assets: without the precision timestamp (as the C++ sample reads 4.0)
    and with it (as the Python sample reads 4.0)."""
    f = dataclasses.replace(frame, assets=())
    plain = dataclasses.replace(f, precision_timestamp_secs=None,
                                precision_timestamp_frac_secs=None)
    return [("4.0 w/o precision", (4, 0), nn.encode_frame(plain, (4, 0))),
            ("4.0 with precision", (4, 0), nn.encode_frame(f, (4, 0)))]


# ------------------------------------------------------------------ natnet 0.3.0 (Tim Schneider)

def eval_natnet():
    from natnet.data_descriptions import DataDescriptions
    from natnet.data_frame import DataFrame
    from natnet.packet_buffer import PacketBuffer
    from natnet.server_info import ServerInfo
    from natnet.version import Version

    def body(raw):
        b = PacketBuffer(raw)
        b.read_uint16(), b.read_uint16()
        return b

    print("== natnet 0.3.0")
    raw_si = (TESTDATA / "serverinfo_packet_v3.bin").read_bytes()
    si = ServerInfo.read_from_buffer(body(raw_si), None)
    print("server info:", si, "(no clock frequency / data port / multicast fields)")
    md = DataDescriptions.read_from_buffer(body((TESTDATA / "modeldef_packet_v3.bin").read_bytes()),
                                           Version(3, 0, 0, 0))
    rb = md.rigid_bodies[0]
    print("modeldef 3.0:", rb.name, rb.id_num, "parent", rb.parent_id, rb.markers[0].pos)
    fr = DataFrame.read_from_buffer(body((TESTDATA / "mocapframe_packet_v3.bin").read_bytes()),
                                    Version(3, 0, 0, 0))
    r = fr.rigid_bodies[0]
    print("frame 3.0:", fr.prefix.frame_number, r.id_num, r.pos, r.rot, r.marker_error,
          r.tracking_valid, fr.suffix.timestamp, fr.suffix.stamp_transmit)

    frame, raw41, md41 = rich_41()
    for label, v, raw in [("4.1", (4, 1), raw41)] + frames_40(frame):
        try:
            b = body(raw)
            got = DataFrame.read_from_buffer(b, Version(*v, 0, 0))
            print(f"frame {label}: params {got.suffix.param} (want {frame.params}), consumed "
                  f"{b.pointer} of {len(raw)}, rb {got.rigid_bodies[0].pos} assets "
                  f"{len(got.assets or ())}")
        except Exception as exc:  # noqa: BLE001
            print(f"frame {label}: {type(exc).__name__}: {exc}")
    def one_desc(raw, v):
        b = body(raw)
        DataDescriptions.read_from_buffer(b, Version(*v, 0, 0))
        return b.pointer
    per_description("natnet 0.3.0", one_desc)

    def decode(raw, v):
        b = body(raw)
        mid = int.from_bytes(raw[:2], "little")
        if mid == 7:
            DataFrame.read_from_buffer(b, Version(*v, 0, 0))
        elif mid == 5:
            DataDescriptions.read_from_buffer(b, Version(*v, 0, 0))
    fuzz_lib("natnet 0.3.0", decode)


# ---------------------------------------------------------- natnetsdk 4.1.1 (OptiTrack sample)

def eval_natnetsdk():
    from natnetsdk.NatNetClient import NatNetClient
    c = NatNetClient()  # no socket until run()
    frame_fn = c._NatNetClient__unpack_mocap_data
    md_fn = c._NatNetClient__unpack_data_descriptions
    print("== natnetsdk 4.1.1")
    raw = (TESTDATA / "mocapframe_packet_v3.bin").read_bytes()
    off, m = quiet(frame_fn, raw[4:], len(raw) - 4, 3, 0)
    r = m.rigid_body_data.rigid_body_list[0]
    lm = m.labeled_marker_data.labeled_marker_list[0]
    print("frame 3.0:", m.prefix_data.frame_number, r.id_num, r.pos, r.rot, r.error,
          r.tracking_valid,
          "residual", lm.residual, "(x1000)", m.suffix_data.timestamp, m.suffix_data.stamp_transmit)
    frame, raw41, md41 = rich_41()
    for label, v, raw in [("4.1", (4, 1), raw41)] + frames_40(frame):
        try:
            off, m = quiet(frame_fn, raw[4:], len(raw) - 4, *v)
            s = m.suffix_data
            print(f"frame {label}: consumed {off} of {len(raw) - 4}, params {s.param} (want "
                  f"{frame.params}), prec {getattr(s, 'prec_timestamp_secs', None)}, assets "
                  f"{m.asset_data.get_asset_count() if getattr(m, 'asset_data', None) else None}"
                  ", rb "
                  f"{m.rigid_body_data.rigid_body_list[0].pos}")
        except Exception as exc:  # noqa: BLE001
            print(f"frame {label}: {type(exc).__name__}: {exc}")
    def one_desc(raw, v):
        out = quiet(md_fn, raw[4:], len(raw) - 4, *v)
        return out[0] + 4 if isinstance(out, tuple) else f"gave up at {out + 4}"
    per_description("natnetsdk 4.1.1", one_desc)

    def decode(raw, v):
        mid = int.from_bytes(raw[:2], "little")
        if mid == 7:
            quiet(frame_fn, raw[4:], len(raw) - 4, *v)
        elif mid == 5:
            quiet(md_fn, raw[4:], len(raw) - 4, *v)
    fuzz_lib("natnetsdk 4.1.1", decode)


def per_description(name, one_desc):
    """Each description kind alone, as etcc encodes it, for 3.0, 4.0 and 4.1: bytes consumed."""
    signal.signal(signal.SIGALRM, _alarm)
    for v in ((3, 0), (4, 0), (4, 1)):
        res = []
        for d in fuzz._rich_modeldef(v).models:
            raw = nn.encode_model_definitions([d], v)
            signal.setitimer(signal.ITIMER_REAL, 1.0)
            try:
                got = one_desc(raw, v)
                res.append(f"{type(d).__name__[:-11]} " + ("ok" if got == len(raw) else
                                                          f"consumed {got} of {len(raw)}"))
            except Hang:
                res.append(f"{type(d).__name__[:-11]} HANG")
            except Exception as exc:  # noqa: BLE001
                res.append(f"{type(d).__name__[:-11]} {type(exc).__name__}")
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
        print(f"modeldef {v[0]}.{v[1]} per description ({name}): " + "; ".join(res))


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang()


def fuzz_lib(name, decode, count=3000):
    """Mutated frames and model definitions; a case running over 0.5 s counts as a hang."""
    signal.signal(signal.SIGALRM, _alarm)
    rng = random.Random(0)
    corpus = [c for c in fuzz.real_corpus(TESTDATA) + fuzz.synthetic_corpus()
              if int.from_bytes(c[0][:2], "little") in (5, 7)]
    out = collections.Counter()
    for _ in range(count):
        data, v, _ = fuzz.mutate(rng, corpus)
        if len(data) < 4 or not isinstance(v, tuple) or tuple(v[:2]) not in nn.SUPPORTED_VERSIONS:
            continue
        key = None
        try:
            signal.setitimer(signal.ITIMER_REAL, 0.5)
            try:
                decode(data, tuple(v[:2]))
                key = "returned"
            except Hang:
                key = "hang (> 0.5 s)"
            except Exception as exc:  # noqa: BLE001
                key = type(exc).__name__
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
        except Hang:  # the alarm went off while an exception was being handled
            key = key or "hang (> 0.5 s)"
        out[key] += 1
    print(f"fuzz {name}: {dict(out)}")


if __name__ == "__main__":
    # a decoder that allocates by an unchecked count gets a MemoryError at 2 GiB, not the machine
    resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
    for fn in (eval_natnet, eval_natnetsdk):
        try:
            fn()
        except ImportError as exc:
            print(f"skipped: {exc}")
