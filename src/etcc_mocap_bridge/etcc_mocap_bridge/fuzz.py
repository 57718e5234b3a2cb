"""Fuzz the NatNet decoder: random and mutated packets must decode or raise NatNetError, nothing
else.

    python -m etcc_mocap_bridge.fuzz --count 100000 [--seed 0] [--testdata DIR] [--out FILE]

Seeds are the real Motive 2.1 packets (shared/testdata/natnet-v3, found inside or beside the
repository, or --testdata) and synthetic encodings of every message, for NatNet 3.0, 3.1, 4.0 and
4.1 (4.1 frames and model definitions carry every data-set kind). Each case picks a mutation (random
bytes, truncation, bit flips, byte overwrites, huge or negative counts over an int32, insertions and
deletions, splices of two packets), usually keeps the header's length field consistent so that the
mutation reaches the payload parser, and decodes with a random version (sometimes an unsupported
one). The outcome of every case is counted: ``ok``, ``NatNetError:<kind>`` or ``crash:<type>``;
the command fails if any case crashed. Results go to stdout and, as JSON, to --out
(default benchmarks/natnet_fuzz.json when run from the repository).
"""
from __future__ import annotations

import argparse
import collections
import json
import os
import platform
import random
import struct
import sys
import time
from pathlib import Path
from typing import List, Optional, Tuple

from . import natnet as nn

Case = Tuple[bytes, Optional[tuple]]

INTERESTING_I32 = (0, 1, -1, 2, 255, 256, 0x7FFF, 0x8000, 0xFFFF, 0x10000, 0x7FFFFFFF,
                   -0x80000000, 10 ** 6, 10 ** 9, 38, 26, 12)


def find_testdata(explicit: Optional[str] = None) -> Optional[Path]:
    here = Path(__file__).resolve()
    candidates = [Path(explicit)] if explicit else []
    env = os.environ.get("ETCC_NATNET_TESTDATA")
    if env:
        candidates.append(Path(env))
    for parent in here.parents:
        candidates += [parent / "shared" / "testdata" / "natnet-v3"]
    for c in candidates:
        if (c / "mocapframe_packet_v3.bin").is_file():
            return c
    return None


def real_corpus(testdata: Optional[Path]) -> List[Case]:
    if testdata is None:
        return []
    return [(p.read_bytes(), (3, 0)) for p in sorted(testdata.glob("*.bin"))]


def _rich_frame(sized: bool, four: bool) -> nn.FrameOfData:
    rb = [nn.RigidBodyData(i, (0.1 * i, 0.2, -0.3), (0.0, 0.0, 0.38268343, 0.9238795), 1e-4, 1)
          for i in range(1, 4)]
    lm = [nn.LabeledMarker((1 << 16) | i, (0.1, 0.2 * i, 0.3), 0.014, 0x0A, 2e-4) for i in range(4)]
    return nn.FrameOfData(
        frame_number=123456,
        markersets=(nn.MarkerSetData("tb3_1", ((0.1, 0.2, 0.3), (0.4, 0.5, 0.6))),
                    nn.MarkerSetData("all", ((0.1, 0.2, 0.3),))),
        other_markers=((1.0, 2.0, 3.0),),
        rigid_bodies=tuple(rb),
        skeletons=(nn.SkeletonData(7, tuple(rb[:2])),),
        assets=(nn.AssetData(9, tuple(rb[:1]), tuple(lm[:2])),) if sized else (),
        labeled_markers=tuple(lm),
        force_plates=(nn.AnalogData(1, ((1.0, 2.0, 3.0), (4.0,))),),
        devices=(nn.AnalogData(2, ((5.0, 6.0),)),),
        timecode=0x01020304, timecode_subframe=5, timestamp=1356.117,
        stamp_camera_mid_exposure=1416497730518, stamp_data_received=1416497745808,
        stamp_transmit=1416497748722,
        precision_timestamp_secs=1_700_000_000 if four else None,
        precision_timestamp_frac_secs=12345 if four else None, params=2)


def _rich_modeldef(version) -> nn.ModelDefinitions:
    four = version[0] >= 4

    def marker(i):
        return nn.RigidBodyMarkerDescription((0.01 * i, 0.02, 0.03), i, f"m{i}" if four else None)

    rbd = nn.RigidBodyDescription("tb3_1", 1, -1, (0.0, 0.0, 0.0),
                                  tuple(marker(i) for i in range(3)))
    models = [
        nn.MarkerSetDescription("tb3_1", ("m0", "m1", "m2")),
        rbd,
        nn.SkeletonDescription("skel", 7, (rbd, nn.RigidBodyDescription("bone", (7 << 16) | 2, 1))),
        nn.ForcePlateDescription(1, "FP-1", 0.4, 0.6, (0.0, 0.0, 0.0),
                                 tuple(float(i) for i in range(144)),
                                 tuple(float(i) for i in range(12)), 1, 2, ("Fx", "Fy", "Fz")),
        nn.DeviceDescription(2, "nidaq", "SN2", 1, 2, ("ai0", "ai1")),
        nn.CameraDescription("cam1", (1.0, 2.0, 3.0), (0.0, 0.0, 0.0, 1.0)),
        nn.AssetDescription("asset", 1, 9, (rbd,),
                            (nn.MarkerDescription("am", 3, (0.1, 0.2, 0.3), 0.01, 4),)),
    ]
    if version >= (4, 1):
        models.append(nn.UnknownDescription(99, b"future"))
    return nn.ModelDefinitions(tuple(models))


def synthetic_corpus() -> List[Case]:
    cases: List[Case] = []
    for v in nn.SUPPORTED_VERSIONS:
        sized, four = v >= (4, 1), v[0] == 4
        cases.append((nn.encode_frame(_rich_frame(sized, four), v), v))
        bodies_only = nn.FrameOfData(1, rigid_bodies=_rich_frame(False, False).rigid_bodies)
        cases.append((nn.encode_frame(bodies_only, v), v))
        cases.append((nn.encode_model_definitions(_rich_modeldef(v), v), v))
    info = nn.ServerInfo("Motive", (3, 1, 0, 0), (4, 1, 0, 0), 10_000_000, 1511, True,
                         "239.255.42.99")
    for raw in (nn.encode_server_info(info), nn.encode_connect(requested_version=(4, 1, 0, 0)),
                nn.encode_discovery(), nn.encode_request("FrameRate"), nn.encode_response(120.0),
                nn.encode_message_string("hello"), nn.encode_echo_request(1234),
                nn.encode_echo_response(1234, 5678), nn.encode_unrecognized(b"x" * 10),
                nn.encode_keep_alive(), nn.encode_request_modeldef()):
        cases.append((raw, (4, 1)))
    return cases


def _fix_header(b: bytearray) -> bytearray:
    if len(b) >= 4:
        struct.pack_into("<H", b, 2, min(len(b) - 4, 0xFFFF))
    return b


def mutate(rng: random.Random, corpus: List[Case]) -> Tuple[bytes, Optional[tuple], str]:
    """One fuzz case: (datagram, version to decode with, name of the mutation)."""
    raw, version = corpus[rng.randrange(len(corpus))]
    b = bytearray(raw)
    op = rng.choice(("random", "truncate", "bitflip", "overwrite", "count", "count", "insert",
                     "delete", "splice", "pristine"))
    if op == "random":
        n = rng.randrange(0, 600)
        body = bytes(rng.getrandbits(8) for _ in range(n))
        mid = rng.choice(list(nn._KNOWN_IDS) + [rng.randrange(0x10000)])
        b = bytearray(struct.pack("<HH", mid, n) + body)
    elif op == "truncate":
        b = b[:rng.randrange(0, len(b) + 1)]
    elif op == "bitflip":
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(len(b))
            b[i] ^= 1 << rng.randrange(8)
    elif op == "overwrite":
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] = rng.choice((0, 0xFF, 0x7F, 0x80, rng.getrandbits(8)))
    elif op == "count":
        if len(b) >= 8:
            i = rng.randrange(4, len(b) - 3)
            if rng.random() < 0.7:
                i -= (i - 4) % 4  # most NatNet counts sit on 4-byte steps from the payload start
            struct.pack_into("<i", b, i, rng.choice(INTERESTING_I32 + (rng.getrandbits(31),)))
    elif op == "insert":
        i = rng.randrange(len(b) + 1)
        b[i:i] = bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 16)))
    elif op == "delete":
        if b:
            i = rng.randrange(len(b))
            del b[i:i + rng.randint(1, 16)]
    elif op == "splice":
        other = corpus[rng.randrange(len(corpus))][0]
        i, j = rng.randrange(len(b) + 1), rng.randrange(len(other) + 1)
        b = b[:i] + bytearray(other[j:])
    if op not in ("random", "pristine") and rng.random() < 0.85:
        _fix_header(b)
    r = rng.random()
    if r < 0.70:
        v = version
    elif r < 0.95:
        v = rng.choice(nn.SUPPORTED_VERSIONS)
    else:
        v = rng.choice((None, (2, 9), (4, 2), (5, 0), (3,), "bogus"))
    return bytes(b), v, op


def run_fuzz(count: int, seed: int = 0, corpus: Optional[List[Case]] = None) -> dict:
    """Run ``count`` cases; returns the summary (outcomes, per mutation, throughput, crashes)."""
    rng = random.Random(seed)
    corpus = corpus if corpus is not None else synthetic_corpus()
    outcomes = collections.Counter()
    per_op = collections.defaultdict(collections.Counter)
    crashes = []
    times = []
    slowest = (0.0, b"", None)
    decode = nn.decode_packet
    t0 = time.perf_counter()
    for _ in range(count):
        data, version, op = mutate(rng, corpus)
        t = time.perf_counter()
        try:
            decode(data, version)
            key = "ok"
        except nn.NatNetError as exc:
            key = "NatNetError:" + exc.kind
        except Exception as exc:  # noqa: BLE001 - anything else is the bug this hunts for
            key = "crash:" + type(exc).__name__
            if len(crashes) < 10:
                crashes.append({"error": repr(exc), "version": repr(version), "mutation": op,
                                "packet_hex": data.hex()})
        dt = time.perf_counter() - t
        times.append(dt)
        if dt > slowest[0]:
            slowest = (dt, data, version)
        outcomes[key] += 1
        per_op[op][key] += 1
    elapsed = time.perf_counter() - t0
    times.sort()
    # the slowest case once more, best of 5: a scheduler hiccup or a GC pause, or the decoder?
    retimed = []
    for _ in range(5):
        t = time.perf_counter()
        try:
            decode(slowest[1], slowest[2])
        except Exception:  # noqa: BLE001 - counted above
            pass
        retimed.append(time.perf_counter() - t)
    n_crash = sum(v for k, v in outcomes.items() if k.startswith("crash:"))
    return {
        "count": count,
        "seed": seed,
        "corpus_size": len(corpus),
        "outcomes": dict(sorted(outcomes.items())),
        "crashes": n_crash,
        "crash_examples": crashes,
        "by_mutation": {op: dict(sorted(c.items())) for op, c in sorted(per_op.items())},
        "elapsed_s": round(elapsed, 3),
        "packets_per_s": round(count / elapsed, 1) if elapsed > 0 else None,  # mutation included
        "decode_packets_per_s": round(count / sum(times), 1) if times and sum(times) > 0 else None,
        "median_packet_us": round(times[len(times) // 2] * 1e6, 1) if times else None,
        "p999_packet_us": round(times[min(len(times) - 1, int(len(times) * 0.999))] * 1e6, 1)
        if times else None,
        "slowest_packet_ms": round(slowest[0] * 1e3, 3),
        "slowest_packet_retimed_ms": round(min(retimed) * 1e3, 3),
        "slowest_packet_bytes": len(slowest[1]),
    }


def _loadavg():
    try:
        return round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--testdata", help="folder with the real NatNet 3.0 packets (*.bin)")
    ap.add_argument("--out", help="JSON summary path (default: benchmarks/natnet_fuzz.json of the "
                                  "repository this module lives in, when there is one)")
    args = ap.parse_args(argv)

    testdata = find_testdata(args.testdata)
    real = real_corpus(testdata)
    corpus = real + synthetic_corpus()
    load_before = _loadavg()
    summary = run_fuzz(args.count, args.seed, corpus)
    # throughput is only comparable on an otherwise idle machine: say how busy this one was
    summary["load_average_1min"] = {"before": load_before, "after": _loadavg()}
    summary["real_packets"] = len(real)
    summary["testdata"] = str(testdata) if testdata else None
    summary["command"] = "python -m etcc_mocap_bridge.fuzz " + " ".join(
        argv if argv is not None else sys.argv[1:])
    summary["python"] = platform.python_version()
    summary["machine"] = f"{platform.machine()}, {os.cpu_count()} CPUs"

    print(f"NatNet decoder fuzz: {summary['count']} cases, seed {summary['seed']}, corpus "
          f"{summary['corpus_size']} packets ({len(real)} real)")
    for k, v in summary["outcomes"].items():
        print(f"  {k:28s} {v:8d}")
    print(f"  {summary['packets_per_s']:.0f} cases/s (mutation included), decoding alone "
          f"{summary['decode_packets_per_s']:.0f} packets/s")
    print(f"  decode median "
          f"{summary['median_packet_us']} us, p99.9 {summary['p999_packet_us']} us, slowest "
          f"{summary['slowest_packet_ms']} ms (retimed {summary['slowest_packet_retimed_ms']} ms)")
    print(f"  crashes: {summary['crashes']}   (load average {summary['load_average_1min']}, "
          f"{os.cpu_count()} CPUs)")

    out = args.out
    if out is None:
        repo = next((p for p in Path(__file__).resolve().parents if (p / ".git").exists()), None)
        out = str(repo / "benchmarks" / "natnet_fuzz.json") if repo else None
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        summary["testdata"] = summary["testdata"] and os.path.relpath(summary["testdata"],
                                                                      Path(out).resolve().parent)
        Path(out).write_text(json.dumps(summary, indent=2, sort_keys=False) + "\n")
        print(f"  written to {out}")
    return 1 if summary["crashes"] else 0


if __name__ == "__main__":
    sys.exit(main())
