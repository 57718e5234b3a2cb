"""NatNet client + emulator on loopback (ephemeral ports, no threads): handshake, model definitions,
frames unicast and multicast, re-requests, bad packets, silence, reconnection."""
import math
import socket
import struct
import time

import pytest

from etcc_mocap_bridge import natnet as nn
from etcc_mocap_bridge.client import NatNetClient
from etcc_mocap_bridge.emulator import EmulatedBody, NatNetEmulator

GROUP = "239.255.42.99"
BODIES = [EmulatedBody(1, "tb3_1", ((0.05, 0.0, 0.1), (-0.03, 0.04, 0.1))),
          EmulatedBody(2, "tb3_2")]


class Poses:
    """A settable pose source (ROS Z-up)."""

    def __init__(self):
        self.poses = {1: ((0.5, -0.25, 0.0), (0.0, 0.0, math.sin(0.4), math.cos(0.4))),
                      2: ((-1.0, 2.0, 0.1), (0.0, 0.0, 0.0, 1.0))}

    def __call__(self):
        return dict(self.poses)


def make(version=(3, 0), multicast=False, up_axis="y", rate=200.0, **client_kw):
    emu = NatNetEmulator(BODIES, Poses(), version=version, rate_hz=rate, multicast=multicast,
                         multicast_group=GROUP, command_port=0, up_axis=up_axis).open()
    kw = dict(local_address="127.0.0.1", multicast=multicast, multicast_group=GROUP,
              command_port=emu.command_address[1], data_port=0, silence_timeout=0.3,
              connect_interval=0.1, modeldef_interval=0.1, keepalive_interval=0.1)
    kw.update(client_kw)
    client = NatNetClient("127.0.0.1", up_axis=up_axis, **kw).open()
    if multicast:
        emu.data_port = client.data_address[1]
    return emu, client


class Frames(list):
    """The frames received while waiting; truthy even when empty (the condition was met)."""

    def __bool__(self):
        return True


def run_until(cond, emu, client, timeout=2.0):
    """Poll both sides until cond() holds: the frames received, or None on time-out."""
    end = time.monotonic() + timeout
    frames = Frames()
    while time.monotonic() < end:
        if emu is not None:
            emu.poll(0.002)
        frames += client.poll(0.002)
        if cond():
            return frames
    return None


def close(*things):
    for t in things:
        t.close()


def check_poses(client, emu):
    poses = client.poses()
    assert set(poses) == {1, 2}
    for bid, (pos, quat) in emu.pose_source().items():
        p = poses[bid]
        assert p.name == f"tb3_{bid}" and p.tracking_valid
        assert p.pos == pytest.approx(pos, abs=1e-6)
        assert p.quat == pytest.approx(quat, abs=1e-6)
        assert p.yaw == pytest.approx(nn.quat_to_yaw(quat), abs=1e-6)
        assert p.server_latency == pytest.approx(0.004, abs=1e-6)


@pytest.mark.parametrize("version", [(3, 0), (3, 1), (4, 0), (4, 1)])
@pytest.mark.parametrize("up_axis", ["y", "z"])
def test_unicast_handshake_models_and_frames(version, up_axis):
    emu, client = make(version, up_axis=up_axis)
    try:
        got = run_until(lambda: client.models is not None and client.counters["frames"] >= 5,
                        emu, client)
        assert got is not None, dict(client.counters)
        assert client.connected and client.version == version
        assert client.server_info.name == "Motive" and client.server_info.multicast is False
        assert client.rigid_body_names == {1: "tb3_1", 2: "tb3_2"}
        rb = client.models.rigid_bodies[0]
        assert len(rb.markers) == 2
        expected = nn.zup_to_yup_vector((0.05, 0.0, 0.1)) if up_axis == "y" else (0.05, 0.0, 0.1)
        assert rb.markers[0].offset == pytest.approx(expected, abs=1e-7)
        assert (rb.markers[0].name is None) == (version[0] < 4)
        check_poses(client, emu)
        assert client.counters["frames_on_command_socket"] == client.counters["frames"]
        assert client.counters["bad_packets"] == 0
        # unicast clients keep themselves registered
        assert emu.counters["cmd_KeepAlive"] >= 1 and len(emu.clients) == 1
        numbers = [f.frame_number for f in got]
        assert numbers == sorted(numbers)
        status = client.status()
        assert status["connected"] and status["natnet_version"] == version
        assert 0 < status["frame_rate_hz"] < 2000 and status["counters"]["frames"] >= 5
    finally:
        close(client, emu)


def _multicast_works() -> bool:
    """Can this machine deliver multicast on the loopback interface?"""
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        rx.bind((GROUP, 0))
        rx.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                      socket.inet_aton(GROUP) + socket.inet_aton("127.0.0.1"))
        tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
        tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
        tx.sendto(b"probe", (GROUP, rx.getsockname()[1]))
        rx.settimeout(0.5)
        return rx.recv(16) == b"probe"
    except OSError:
        return False
    finally:
        rx.close()
        tx.close()


@pytest.mark.parametrize("version", [(3, 0), (4, 1)])
def test_multicast_on_loopback(version):
    if not _multicast_works():
        pytest.skip("this machine does not deliver IPv4 multicast on the loopback interface "
                    "(no multicast route via lo, or group membership refused)")
    emu, client = make(version, multicast=True)
    try:
        got = run_until(lambda: client.models is not None and client.counters["frames"] >= 5,
                        emu, client)
        assert got is not None, dict(client.counters)
        assert client.counters["frames_on_data_socket"] == client.counters["frames"]
        assert client.server_info.multicast and client.server_info.multicast_group == GROUP
        check_poses(client, emu)
        assert client.counters["keepalive_sent"] == 0
    finally:
        close(client, emu)


def test_new_rigid_body_triggers_a_modeldef_request():
    emu, client = make((4, 1))
    try:
        assert run_until(lambda: client.models is not None and client.counters["frames"], emu,
                         client)
        requests = emu.counters["cmd_RequestModelDef"]
        emu.pose_source.poses[3] = ((1.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))
        emu.set_bodies(BODIES + [EmulatedBody(3, "tb3_3")])
        assert run_until(lambda: 3 in client.rigid_body_names, emu, client)
        assert emu.counters["cmd_RequestModelDef"] > requests
        assert client.counters["frames_with_unknown_bodies"] >= 1
        assert client.poses()[3].name == "tb3_3"
        # a MODELDEF the server sends by itself replaces the definitions
        emu.set_bodies(BODIES[:1] + [EmulatedBody(2, "payload")], announce=True)
        assert run_until(lambda: client.rigid_body_names.get(2) == "payload", emu, client)
    finally:
        close(client, emu)


def test_untracked_body_is_reported_as_such():
    emu, client = make((3, 0), up_axis="z")
    try:
        del emu.pose_source.poses[2]
        assert run_until(lambda: client.models is not None and client.counters["frames"] >= 2,
                         emu, client)
        poses = client.poses()
        assert poses[1].tracking_valid and not poses[2].tracking_valid
    finally:
        close(client, emu)


def test_bad_packets_are_counted_never_raised():
    emu, client = make((4, 1))
    try:
        assert run_until(lambda: client.models is not None and client.counters["frames"], emu,
                         client)
        good = nn.encode_frame(emu.build_frame(), (4, 1))
        huge = bytearray(good)
        struct.pack_into("<i", huge, 8, 0x7FFFFFFF)  # markerset count
        garbage = [b"", b"\x07", good[:40], good[:-3], bytes(huge), b"\x63\x00\x00\x00",
                   b"\x07\x00\x10\x00" + b"\xff" * 16, nn.encode_frame(emu.build_frame(), (3, 0)),
                   bytes(range(256)) * 4]
        for g in garbage:
            emu.send_raw(g)
        before = client.counters["frames"]
        assert run_until(lambda: client.counters["bad_packets"] >= len(garbage) - 1
                         and client.counters["frames"] > before + 3, emu, client)
        c = client.counters
        assert c["error_truncated"] >= 3 and c["error_count"] + c["error_bytecount"] >= 1
        assert c["error_message_id"] == 2 and c["decoder_exceptions"] == 0  # ids 99 and 256
        check_poses(client, emu)  # and the stream goes on
    finally:
        close(client, emu)


def test_silence_is_reported_and_recovers():
    events = []
    emu, client = make((3, 0), on_silence=events.append)
    try:
        assert run_until(lambda: client.counters["frames"] >= 3, emu, client)
        assert not client.silent
        assert run_until(lambda: client.silent, None, client, timeout=2.0)
        assert events == [True] and client.counters["silences"] == 1
        assert client.seconds_since_last_frame() >= 0.3
        connects = emu.counters["cmd_Connect"]
        assert run_until(lambda: not client.silent, emu, client)
        assert events == [True, False]
        # while silent the client re-sent CONNECT (a restarted Motive forgets unicast clients)
        assert emu.counters["cmd_Connect"] > connects
    finally:
        close(client, emu)


def test_server_restart_with_another_version():
    emu, client = make((3, 0))
    port = emu.command_address[1]
    try:
        assert run_until(lambda: client.models is not None and client.counters["frames"], emu,
                         client)
        emu.close()
        emu = NatNetEmulator(BODIES, Poses(), version=(4, 1), rate_hz=200, command_port=port,
                             up_axis="y").open()
        frames_before = client.counters["frames"]
        assert run_until(lambda: client.version == (4, 1) and client.models is not None
                         and client.counters["frames"] > frames_before + 3, emu, client,
                         timeout=3.0)
        assert client.last_frame.frame_number < 100  # the new server counts from 1
        assert client.server_info.app_version == (3, 1, 0, 0)
        check_poses(client, emu)
        assert client.counters["bad_packets"] == 0
    finally:
        close(client, emu)


def test_requests_and_echo():
    emu, client = make((3, 0))
    try:
        assert run_until(lambda: client.connected, emu, client)
        client.send_request("FrameRate")
        assert run_until(lambda: isinstance(client.last_response, nn.Response), emu, client)
        assert client.last_response.float32 == 200.0
        client.send_request("NoSuchCommand")
        assert run_until(lambda: isinstance(client.last_response, nn.UnrecognizedRequest),
                         emu, client)
    finally:
        close(client, emu)


def test_no_server_and_a_forced_version():
    """Nobody on the command port: the client keeps trying (ICMP errors are counted, not raised);
    with assume_version, frames that arrive anyway are decoded."""
    dead = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    dead.bind(("127.0.0.1", 0))
    dead_port = dead.getsockname()[1]
    dead.close()
    client = NatNetClient("127.0.0.1", up_axis="z", local_address="127.0.0.1", multicast=False,
                          command_port=dead_port, connect_interval=0.05, silence_timeout=0.2,
                          assume_version=(3, 0)).open()
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        assert run_until(lambda: client.counters["connect_sent"] >= 3 and client.silent, None,
                         client)
        assert not client.connected
        frame = nn.FrameOfData(7, rigid_bodies=(nn.RigidBodyData(4, (1.0, 2.0, 0.0),
                                                                 (0.0, 0.0, 0.0, 1.0)),))
        tx.sendto(nn.encode_frame(frame, (3, 0)), client.command_address)
        assert run_until(lambda: client.counters["frames"] == 1, None, client)
        assert client.poses()[4].pos == (1.0, 2.0, 0.0) and client.poses()[4].name is None
        # a server speaking an unsupported version is logged and counted; frames are then dropped
        info = nn.ServerInfo("Motive", (3, 2, 0, 0), (4, 2, 0, 0), 1000, 1511, False, GROUP)
        tx.sendto(nn.encode_server_info(info), client.command_address)
        assert run_until(lambda: client.counters["unsupported_version"] == 1, None, client)
        assert not client.connected
    finally:
        tx.close()
        client.close()


@pytest.mark.parametrize("up_axis", ["y", "z"])
def test_emulator_markers_agree_with_its_model(up_axis):
    """With stream_markers, each labelled marker is pose + rotation(offset) in the streamed axes,
    offsets as announced in MODELDEF (not mirrored in x as Motive 2.1's are)."""
    emu = NatNetEmulator(BODIES, Poses(), version=(4, 1), up_axis=up_axis, stream_markers=True)
    frame = emu.build_frame(now=0.0)
    desc = emu.model_definitions().rigid_bodies[0]
    rb = frame.rigid_body(1)
    markers = [m for m in frame.labeled_markers if m.model_id == 1]
    assert [m.marker_id for m in markers] == [1, 2]
    for m, d in zip(markers, desc.markers):
        x, y, z, w = rb.quat
        R = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
        want = [rb.pos[i] + sum(R[i][j] * d.offset[j] for j in range(3)) for i in range(3)]
        assert m.pos == pytest.approx(want, abs=1e-9)
    # and converted back to Z-up the rigid body is where the pose source put it
    pos, quat = emu.pose_source()[1]
    got = nn.yup_to_zup(rb.pos, rb.quat) if up_axis == "y" else (rb.pos, rb.quat)
    assert got[0] == pytest.approx(pos) and got[1] == pytest.approx(quat)


def test_streamed_but_undefined_body_is_not_requested_forever():
    emu, client = make((3, 0), modeldef_interval=0.02)
    try:
        assert run_until(lambda: client.models is not None and client.counters["frames"], emu,
                         client)
        # a body appears in the frames but never in MODELDEF (bodies list unchanged)
        emu.pose_source.poses[9] = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
        real_build = emu.build_frame

        def with_extra(now=None):
            f = real_build(now)
            extra = nn.RigidBodyData(9, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
            return nn.FrameOfData(f.frame_number, rigid_bodies=f.rigid_bodies + (extra,),
                                  stamp_transmit=f.stamp_transmit)
        emu.build_frame = with_extra
        requests = client.counters["modeldef_requests"]
        assert run_until(lambda: client.counters["modeldefs"] >= 2, emu, client)
        run_until(lambda: False, emu, client, timeout=0.3)
        assert client.counters["modeldef_requests"] == requests + 1
        assert client.poses()[9].name is None
    finally:
        close(client, emu)
