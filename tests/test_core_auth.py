"""etcc_agent.core.auth without ROS: key files, MACs, the replay window (docs/security.md)."""
import os
import stat
import subprocess
import sys

import pytest

from etcc_agent.core import auth

ROBOTS = ["tb3_1", "tb3_2", "tb3_3"]


@pytest.fixture
def team(tmp_path):
    doc = auth.team_document("lab", ROBOTS)
    path = auth.write_key_file(tmp_path / "team.key", doc)
    return doc, path


def _est(v, sender="tb3_2", receiver="tb3_1", step=10, rnd=0, c=(1.0, 2.0, 3.0), n=3, epoch=1,
         mac=None):
    if mac is None:
        mac = (v.signer.keys.key_for(sender, receiver)
               and auth.Signer(v.signer.keys, sender).estimate(receiver, step, rnd, c, n))
    return v.check_estimate(sender, receiver, step, rnd, c, n, epoch, mac)


def test_key_file_is_created_0600_and_loads(team):
    doc, path = team
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    ring = auth.load_key_file(path)
    assert (ring.team, ring.epoch, ring.scope, ring.robots) == ("lab", 1, "team", tuple(ROBOTS))
    assert ring.master.hex() == doc["key"]


@pytest.mark.parametrize("mode", [0o644, 0o640, 0o604])
def test_key_file_readable_by_others_is_refused_with_one_line(team, mode):
    _, path = team
    os.chmod(path, mode)
    with pytest.raises(auth.KeyFileError) as e:
        auth.load_key_file(path)
    msg = str(e.value)
    assert "\n" not in msg and f"mode {mode:04o}" in msg and "chmod 600" in msg


@pytest.mark.parametrize("text, needle", [
    ("format: etcc-key/1\nteam: lab\n", "missing field"),
    ("format: other\n", "not an etcc key file"),
    ("[unclosed", "cannot read it"),
    ("format: etcc-key/1\nteam: lab\nepoch: 1\nscope: team\nkey: zz\n", "malformed"),
    ("format: etcc-key/1\nteam: lab\nepoch: 0\nscope: team\nkey: " + "ab" * 32 + "\n", "epoch 0"),
])
def test_malformed_key_file_gives_one_line(tmp_path, text, needle):
    p = tmp_path / "k.key"
    p.write_text(text)
    os.chmod(p, 0o600)
    with pytest.raises(auth.KeyFileError) as e:
        auth.load_key_file(p)
    assert needle in str(e.value) and "\n" not in str(e.value)


def test_missing_key_file(tmp_path):
    with pytest.raises(auth.KeyFileError, match="No such file"):
        auth.load_key_file(tmp_path / "none.key")


def test_existing_key_file_is_not_overwritten(team):
    doc, path = team
    with pytest.raises(auth.KeyFileError, match="exists already"):
        auth.write_key_file(path, doc)


def test_valid_messages_verify_and_every_field_is_covered(team):
    _, path = team
    ring = auth.load_key_file(path)
    s2 = auth.Signer(ring, "tb3_2")
    good = dict(sender="tb3_2", receiver="tb3_1", step=10, rnd=1, c=(1.0, 2.0, 3.0), n_assumed=3,
                epoch=1)
    mac = s2.estimate("tb3_1", 10, 1, (1.0, 2.0, 3.0), 3)
    assert auth.Verifier(ring, "tb3_1").check_estimate(**good, mac=mac) is None
    changes = {"sender": "tb3_3", "step": 11, "rnd": 2, "c": (1.0, 2.0, 3.0000001), "n_assumed": 4}
    for k, v in changes.items():
        assert auth.Verifier(ring, "tb3_1").check_estimate(**{**good, k: v}, mac=mac) == "mac", k
    assert auth.Verifier(ring, "tb3_1").check_estimate(**{**good, "epoch": 2}, mac=mac) == "epoch"
    # the message is bound to its receiver: tb3_3 (holding the team key too) refuses it
    assert auth.Verifier(ring, "tb3_3").check_estimate(**{**good, "receiver": "tb3_3"},
                                                       mac=mac) == "mac"
    req = dict(sender="tb3_2", receiver="tb3_1", step=10, seq=5, on=True, ack=True, epoch=1)
    rmac = s2.request("tb3_1", 10, 5, True, True)
    assert auth.Verifier(ring, "tb3_1").check_request(**req, mac=rmac) is None
    for k, v in {"on": False, "ack": False, "seq": 6, "step": 9}.items():
        assert auth.Verifier(ring, "tb3_1").check_request(**{**req, k: v}, mac=rmac) == "mac", k


def test_unsigned_and_foreign_key_messages_are_forged(team, tmp_path):
    _, path = team
    ring = auth.load_key_file(path)
    v = auth.Verifier(ring, "tb3_1")
    assert v.check_estimate("tb3_2", "tb3_1", 1, 0, (0, 0, 0), 3, 0, bytes(32)) == "unsigned"
    # same names, other key
    other = auth.KeyRing("lab", 1, "team", tuple(ROBOTS), master=b"x" * 32)
    mac = auth.Signer(other, "tb3_2").estimate("tb3_1", 1, 0, (0, 0, 0), 3)
    assert v.check_estimate("tb3_2", "tb3_1", 1, 0, (0, 0, 0), 3, 1, mac) == "mac"
    assert v.check_estimate("tb3_2", "tb3_1", 1, 0, (0, 0, 0), 3, 1, b"short") == "unsigned"
    assert v.forged() == 3 and v.replayed() == 0


def test_robot_outside_the_team_has_no_key(team):
    _, path = team
    ring = auth.load_key_file(path)
    assert ring.key_for("tb3_1", "tb3_9") is None
    with pytest.raises(auth.KeyFileError, match="not in team"):
        auth.Signer(ring, "tb3_9")


def test_replays_and_old_messages_are_refused(team):
    _, path = team
    ring = auth.load_key_file(path)
    s2, v = auth.Signer(ring, "tb3_2"), auth.Verifier(ring, "tb3_1", width=4)

    def est(step, rnd):
        return v.check_estimate("tb3_2", "tb3_1", step, rnd, (1, 2, 3), 3, 1,
                                s2.estimate("tb3_1", step, rnd, (1, 2, 3), 3))

    assert est(10, 0) is None and est(10, 1) is None
    assert est(10, 1) == "replay" and est(10, 0) == "replay"     # a copy, an earlier round
    assert est(12, 0) is None and est(11, 0) is None              # a slightly older step is fine
    assert est(20, 0) is None
    assert est(15, 3) == "old"                                    # 20 - 4 > 15
    assert est(16, 0) is None
    # requests: the sender's counter only grows; an earlier request of the same step is a replay
    seq = [s2.next_seq("tb3_1") for _ in range(3)]

    def req(step, q, on, ack):
        return v.check_request("tb3_2", "tb3_1", step, q, on, ack, 1,
                               s2.request("tb3_1", step, q, on, ack))

    assert req(20, seq[0], True, False) is None and req(20, seq[1], True, True) is None
    assert req(20, seq[0], True, False) == "replay"
    assert req(19, seq[2], False, True) is None                  # a "closed, off" for an older step
    assert v.counts["replay"] == 3 and v.counts["old"] == 1


def test_forged_messages_do_not_move_the_window(team):
    """A forged message for a far step must not make the real, current ones 'old'."""
    _, path = team
    ring = auth.load_key_file(path)
    s2, v = auth.Signer(ring, "tb3_2"), auth.Verifier(ring, "tb3_1", width=4)
    assert v.check_estimate("tb3_2", "tb3_1", 1000, 0, (0, 0, 0), 3, 1, b"\1" * 32) == "mac"
    # not "replay"
    assert v.check_estimate("tb3_2", "tb3_1", 1000, 0, (0, 0, 0), 3, 1, b"\1" * 32) == "mac"
    assert v.check_estimate("tb3_2", "tb3_1", 10, 0, (0, 0, 0), 3, 1,
                            s2.estimate("tb3_1", 10, 0, (0, 0, 0), 3)) is None


def test_per_pair_files_interoperate_with_the_team_key_and_hold_only_own_links(team, tmp_path):
    doc, path = team
    p1 = auth.write_key_file(tmp_path / "tb3_1.key", auth.pair_document(doc, "tb3_1"))
    r1, rt = auth.load_key_file(p1), auth.load_key_file(path)
    assert r1.scope == "pair" and sorted(r1.pair_keys) == ["tb3_1__tb3_2", "tb3_1__tb3_3"]
    assert r1.key_for("tb3_2", "tb3_3") is None                   # not its link
    mac = auth.Signer(rt, "tb3_2").estimate("tb3_1", 3, 0, (1, 1, 1), 3)
    assert auth.Verifier(r1, "tb3_1").check_estimate("tb3_2", "tb3_1", 3, 0, (1, 1, 1), 3, 1,
                                                     mac) is None
    with pytest.raises(auth.KeyFileError, match="no pair key"):
        auth.Signer(r1, "tb3_2")


def test_rotation_changes_the_key_and_the_epoch(team, tmp_path):
    doc, path = team
    ring1 = auth.load_key_file(path)
    doc2 = auth.team_document("lab", ROBOTS, epoch=2)
    ring2 = auth.load_key_file(auth.write_key_file(tmp_path / "t2.key", doc2))
    mac = auth.Signer(ring1, "tb3_2").estimate("tb3_1", 1, 0, (0, 0, 0), 3)
    assert auth.Verifier(ring2, "tb3_1").check_estimate("tb3_2", "tb3_1", 1, 0, (0, 0, 0), 3, 1,
                                                        mac) == "epoch"
    assert auth.fingerprint(ring1) != auth.fingerprint(ring2)


def test_per_run_key_accepts_any_robot_name(tmp_path):
    ring = auth.load_key_file(auth.per_run_key(tmp_path))
    assert ring.robots == () and ring.key_for("a1", "zz_9") is not None


def test_flood_meter_reports_once_per_second():
    f = auth.FloodMeter(limit=3)
    hits = [f.hit("p", 0.001 * i) for i in range(10)]
    assert [h for h in hits if h is not None] == [4]
    assert f.hit("p", 1.5) is None


def test_keys_command(tmp_path):
    """`etcc keys generate/show/rotate` through the module's main (no ROS needed)."""
    from etcc_tools import keys
    d = tmp_path / "lab"
    assert keys.main(["generate", "--team", "lab", "--robots", "tb3_1,tb3_2", "--out", str(d),
                      "--per-pair"]) == 0
    assert stat.S_IMODE(d.stat().st_mode) == 0o700
    for f in ("team.key", "tb3_1.key", "tb3_2.key"):
        assert stat.S_IMODE((d / f).stat().st_mode) == 0o600
    key_hex = auth.load_key_file(d / "team.key").master.hex()
    # exists
    assert keys.main(["generate", "--team", "lab", "--robots", "tb3_1", "--out", str(d)]) == 2
    assert keys.main(["rotate", "--dir", str(d)]) == 0
    r = auth.load_key_file(d / "team.key")
    assert (r.epoch == 2 and r.master.hex() != key_hex
            and auth.load_key_file(d / "tb3_2.key").epoch == 2)
    os.chmod(d / "team.key", 0o644)
    p = subprocess.run([sys.executable, "-c",
                        "import sys; from etcc_tools import keys; "
                        "sys.exit(keys.main(sys.argv[1:]))",
                        "show", str(d / "team.key")], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and "chmod 600" in p.stderr
    assert key_hex not in p.stdout + p.stderr
