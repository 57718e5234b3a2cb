"""Proof of origin for link traffic: HMAC-SHA256 over every Estimate and LinkRequest, key files,
and the replay window (pure Python: hmac, hashlib, struct; no ROS).

Threat: any node on the ROS domain can publish on a pair topic. Without a check it can write the
partner's name into ``sender`` (impersonation), send "closed, off" handshakes, replay old valid
messages or flood the topic (docs/security.md). With a team key only holders of the key can make a
message the receiver takes.

Keys
    A key file (YAML, mode 0600, made by ``./etcc keys generate``) holds either the team's master
    key (``scope: team``: every robot of the team holds it) or one robot's pair keys
    (``scope: pair``: only the keys of the links that robot is an end of, so a stolen robot file
    cannot forge traffic between two other robots). Either way, the link {a, b} is signed with the
    pair key ``K_ab = HMAC(master, "etcc/pair/1" | team | a | b | epoch)`` (a < b), so the two
    scopes interoperate and the wire format is one. ``epoch`` numbers the key generation
    (``keys rotate``); a message carries it and is taken only under the receiver's own epoch.

Message MAC
    ``mac = HMAC(K_ab, kind | sender | receiver | step | sub | values | epoch)`` with an
    unambiguous encoding (``encode_estimate``/``encode_request``): ``sub`` is the consensus round
    of an estimate, the sender's message counter of a request; values are the three float64 of
    ``c`` and ``n_assumed`` of an estimate, ``on`` and ``ack`` of a request. The header stamp is
    not covered (nothing reads it). Verification uses ``hmac.compare_digest``.

Replay window (``ReplayWindow``)
    Per (sender, kind): an authentic message is taken only if its step is not older than the
    newest authentic step seen from that sender minus ``width``, and its ``sub`` is larger than
    every ``sub`` already taken for that step (rounds of a step and a sender's request counter
    only grow, and DDS reliable delivery keeps one writer's order). A byte-exact copy of a valid
    message, or an older valid message of the same step, is therefore refused.

Cheap first (``Verifier.check``): names, epoch and step range are compared before the HMAC is
computed, and the window is updated only by messages whose MAC holds, so forged messages can
neither move it nor cost more than one HMAC each.
"""
from __future__ import annotations

import functools
import hashlib
import hmac
import os
import re
import secrets
import stat
import struct
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

MAC_LEN = 32
FORMAT = "etcc-key/1"
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")

# drop reasons (also the keys of Verifier.counts)
FORGED = ("unsigned", "epoch", "mac")   # the proof of origin failed
REPLAYED = ("old", "replay")            # authentic, but taken before or too old


class KeyFileError(ValueError):
    """A key file that cannot be used (missing, unreadable, readable by others, malformed)."""


def _check_name(n: str, what: str) -> str:
    if not isinstance(n, str) or not _NAME.match(n) or "__" in n:
        raise KeyFileError(f"invalid {what} name {n!r}: letters, digits and single '_' only")
    return n


def pair_id(a: str, b: str) -> str:
    lo, hi = sorted((a, b))
    if lo == hi:
        raise ValueError(f"a link needs two different robots, got {a!r} twice")
    return f"{lo}__{hi}"


def derive_pair_key(master: bytes, team: str, a: str, b: str, epoch: int) -> bytes:
    lo, hi = sorted((a, b))
    info = b"\0".join([b"etcc/pair/1", team.encode(), lo.encode(), hi.encode(),
                       str(int(epoch)).encode()])
    return hmac.new(master, info, hashlib.sha256).digest()


def _lp(s: str) -> bytes:
    b = s.encode("utf-8")
    return struct.pack("<H", len(b)) + b


@functools.lru_cache(maxsize=512)
def _head(kind: bytes, sender: str, receiver: str) -> bytes:
    """``kind + _lp(sender) + _lp(receiver)``: the same few pairs in every message of a run."""
    return kind + _lp(sender) + _lp(receiver)


_EST = struct.Struct("<IHdddHI")
_REQ = struct.Struct("<II??I")


def encode_estimate(sender: str, receiver: str, step: int, rnd: int, c, n_assumed: int,
                    epoch: int) -> bytes:
    c = [float(x) for x in c]
    if len(c) != 3:
        raise ValueError("c must have 3 values")
    return _head(b"E", sender, receiver) + _EST.pack(
        int(step) & 0xFFFFFFFF, int(rnd) & 0xFFFF, *c, int(n_assumed) & 0xFFFF,
        int(epoch) & 0xFFFFFFFF)


def encode_request(sender: str, receiver: str, step: int, seq: int, on: bool, ack: bool,
                   epoch: int) -> bytes:
    return _head(b"R", sender, receiver) + _REQ.pack(
        int(step) & 0xFFFFFFFF, int(seq) & 0xFFFFFFFF, bool(on), bool(ack),
        int(epoch) & 0xFFFFFFFF)


def _keyed(cache: dict, key: bytes):
    """An HMAC-SHA256 object keyed with ``key``, to ``copy()`` per message: keying hashes the
    padded key twice, which a copy skips (``cache``: key -> object)."""
    h = cache.get(key)
    if h is None:
        h = cache[key] = hmac.new(key, digestmod=hashlib.sha256)
    return h


# ------------------------------------------------------------------------------------------------
# key files
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class KeyRing:
    """What one key file holds. ``pair_keys`` maps pair ids ("a__b") to K_ab; with a team master
    key the pair keys are derived on demand (any pair of any robot names)."""
    team: str
    epoch: int
    scope: str                          # "team" | "pair"
    robots: tuple = ()                  # () = any robot name (a per-run key)
    master: bytes | None = None
    pair_keys: dict = field(default_factory=dict)
    path: str = ""
    owner: str = ""                     # scope "pair": the robot whose links these are

    def key_for(self, a: str, b: str) -> bytes | None:
        pid = pair_id(a, b)
        k = self.pair_keys.get(pid)
        if k is None and self.master is not None:
            if self.robots and (a not in self.robots or b not in self.robots):
                return None
            k = derive_pair_key(self.master, self.team, a, b, self.epoch)
        return k

    def check_robot(self, robot: str) -> None:
        if self.robots and robot not in self.robots:
            raise KeyFileError(f"key file {self.path}: robot {robot!r} is not in team "
                               f"{self.team!r} ({', '.join(self.robots)})")
        if self.scope == "pair" and self.owner != robot:
            raise KeyFileError(f"key file {self.path} holds the pair keys of {self.owner!r}: "
                               f"no pair key of robot {robot!r}")


def team_document(team: str, robots, epoch: int = 1, master: bytes | None = None) -> dict:
    _check_name(team, "team")
    robots = [_check_name(r, "robot") for r in robots]
    if len(set(robots)) != len(robots):
        raise KeyFileError(f"robot names must be unique: {robots}")
    master = master if master is not None else secrets.token_bytes(32)
    return {"format": FORMAT, "team": team, "epoch": int(epoch), "scope": "team",
            "robots": robots, "key": master.hex()}


def per_run_key(directory, team: str = "") -> Path:
    """A fresh team key for one launch (any robot name, epoch 1) at ``directory/team.key``; the
    directory should be private (a ``tempfile`` directory is, mode 0700)."""
    team = team or f"run_{secrets.token_hex(4)}"
    return write_key_file(Path(directory) / "team.key", team_document(team, []))


def fingerprint(keys: KeyRing) -> str:
    """A short public name of the key material (never the key): first 8 bytes of its SHA-256."""
    h = hashlib.sha256()
    if keys.master is not None:
        h.update(keys.master)
    else:
        for pid in sorted(keys.pair_keys):
            h.update(pid.encode() + keys.pair_keys[pid])
    return h.hexdigest()[:16]


def pair_document(team_doc: dict, robot: str) -> dict:
    """One robot's file: only the pair keys of its own links (needs the team's robot list)."""
    robots = list(team_doc["robots"])
    if robot not in robots:
        raise KeyFileError(f"robot {robot!r} is not in team {team_doc['team']!r}")
    master = bytes.fromhex(team_doc["key"])
    pairs = {pair_id(robot, j): derive_pair_key(master, team_doc["team"], robot, j,
                                                team_doc["epoch"]).hex()
             for j in robots if j != robot}
    return {"format": FORMAT, "team": team_doc["team"], "epoch": int(team_doc["epoch"]),
            "scope": "pair", "robot": robot, "robots": robots, "pairs": pairs}


def write_key_file(path, doc: dict, overwrite: bool = False) -> Path:
    """Write ``doc`` to ``path`` created with mode 0600 (never readable by others, not even
    briefly: the file is opened with that mode; an existing file is refused unless
    ``overwrite``, then replaced atomically)."""
    import yaml
    path = Path(path)
    text = ("# etcc link key: keep secret (mode 0600); docs/security.md\n"
            + yaml.safe_dump(doc, sort_keys=False))
    if path.exists() and not overwrite:
        raise KeyFileError(f"{path} exists already (use --force to replace it)")
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o600)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def load_key_file(path) -> KeyRing:
    """Read a key file; KeyFileError (one line) when it is missing, readable by group or others,
    or malformed."""
    import yaml
    path = Path(path)
    try:
        st = path.stat()
    except OSError as e:
        raise KeyFileError(f"key file {path}: {e.strerror or e}") from None
    if not stat.S_ISREG(st.st_mode):
        raise KeyFileError(f"key file {path} is not a regular file")
    if st.st_mode & 0o077:
        raise KeyFileError(f"key file {path} is accessible by group/others "
                           f"(mode {stat.S_IMODE(st.st_mode):04o}); refusing it: chmod 600 {path}")
    try:
        doc = yaml.safe_load(path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise KeyFileError(f"key file {path}: cannot read it: {str(e).splitlines()[0]}") from None
    try:
        if not isinstance(doc, dict) or doc.get("format") != FORMAT:
            raise ValueError(f"not an etcc key file (format {FORMAT!r} expected)")
        team = _check_name(doc["team"], "team")
        epoch = int(doc["epoch"])
        if not 1 <= epoch < 2**32:
            raise ValueError(f"epoch {epoch} out of range")
        robots = tuple(_check_name(r, "robot") for r in (doc.get("robots") or []))
        scope = doc.get("scope")
        if scope == "team":
            master = bytes.fromhex(doc["key"])
            if len(master) < 16:
                raise ValueError("the key is shorter than 128 bits")
            return KeyRing(team, epoch, "team", robots, master=master, path=str(path))
        if scope == "pair":
            pairs = {}
            for pid, hexkey in dict(doc["pairs"]).items():
                a, b = str(pid).split("__")
                k = bytes.fromhex(hexkey)
                if len(k) != 32:
                    raise ValueError(f"pair key {pid} is not 32 bytes")
                pairs[pair_id(_check_name(a, "robot"), _check_name(b, "robot"))] = k
            owner = _check_name(doc["robot"], "robot")
            if any(owner not in pid.split("__") for pid in pairs):
                raise ValueError(f"a pair key of another robot than {owner!r}")
            return KeyRing(team, epoch, "pair", robots, pair_keys=pairs, path=str(path),
                           owner=owner)
        raise ValueError(f"scope must be 'team' or 'pair', got {scope!r}")
    except KeyFileError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError) as e:
        what = f"missing field {e}" if isinstance(e, KeyError) else str(e)
        raise KeyFileError(f"key file {path} is malformed: {what}") from None


# ------------------------------------------------------------------------------------------------
# signing, verification, replay window
# ------------------------------------------------------------------------------------------------
class ReplayWindow:
    """Per (sender, kind): the newest authentic step and, per recent step, the largest ``sub``."""

    def __init__(self, width: int = 8):
        self.width = int(width)
        self.newest: dict[tuple, int] = {}
        self.last: dict[tuple, dict[int, int]] = defaultdict(dict)

    def verdict(self, sender: str, kind: str, step: int, sub: int) -> str | None:
        """None if (step, sub) would be new, else "old" or "replay" (nothing is recorded)."""
        key = (sender, kind)
        newest = self.newest.get(key)
        if newest is not None and step < newest - self.width:
            return "old"
        prev = self.last[key].get(step)
        if prev is not None and sub <= prev:
            return "replay"
        return None

    def record(self, sender: str, kind: str, step: int, sub: int) -> None:
        key = (sender, kind)
        newest = max(self.newest.get(key, step), step)
        self.newest[key] = newest
        seen = self.last[key]
        seen[step] = max(sub, seen.get(step, -1))
        if len(seen) > 2 * self.width + 4:
            for s in [s for s in seen if s < newest - self.width]:
                del seen[s]


class Signer:
    """The sending side of one agent: MACs for its messages, its request counter per peer."""

    def __init__(self, keys: KeyRing, me: str):
        keys.check_robot(me)
        self.keys, self.me, self.epoch = keys, me, keys.epoch
        self._key: dict[str, bytes | None] = {}
        self._hmacs: dict[bytes, object] = {}
        self._seq: dict[str, int] = defaultdict(int)

    def key(self, peer: str) -> bytes | None:
        if peer not in self._key:
            self._key[peer] = self.keys.key_for(self.me, peer)
        return self._key[peer]

    def next_seq(self, peer: str) -> int:
        self._seq[peer] = (self._seq[peer] + 1) & 0xFFFFFFFF
        return self._seq[peer]

    def mac(self, peer: str, data: bytes) -> bytes | None:
        """HMAC-SHA256 of ``data`` with the pair key of {me, peer}; None without a key."""
        k = self.key(peer)
        if k is None:
            return None
        h = _keyed(self._hmacs, k).copy()
        h.update(data)
        return h.digest()

    def estimate(self, peer: str, step: int, rnd: int, c, n_assumed: int) -> bytes:
        mac = self.mac(peer, encode_estimate(self.me, peer, step, rnd, c, n_assumed, self.epoch))
        return bytes(MAC_LEN) if mac is None else mac

    def request(self, peer: str, step: int, seq: int, on: bool, ack: bool) -> bytes:
        mac = self.mac(peer, encode_request(self.me, peer, step, seq, on, ack, self.epoch))
        return bytes(MAC_LEN) if mac is None else mac


class Verifier:
    """The receiving side of one agent. ``check_*`` return None (take it) or a drop reason from
    FORGED/REPLAYED; ``counts`` counts every reason. The sender/receiver names and the step range
    are the caller's cheaper checks (agent_node does them first)."""

    def __init__(self, keys: KeyRing, me: str, width: int = 8):
        self.signer = Signer(keys, me)
        self.epoch = keys.epoch
        self.window = ReplayWindow(width)
        self.counts: dict[str, int] = defaultdict(int)

    def _check(self, kind: str, sender: str, step: int, sub: int, epoch: int, mac,
               encode) -> str | None:
        why = None
        mac = bytes(mac)
        if int(epoch) != self.epoch:
            why = "unsigned" if int(epoch) == 0 else "epoch"
        elif len(mac) != MAC_LEN:
            why = "unsigned"
        else:
            why = self.window.verdict(sender, kind, step, sub)    # cheap, before the HMAC
            if why is None:
                if self._authentic(sender, mac, encode):
                    self.window.record(sender, kind, step, sub)
                    return None
                why = "mac"
            elif why == "replay" and not self._authentic(sender, mac, encode):
                # a forgery that happens to reuse a taken (step, sub): count as forged
                why = "mac"
        self.counts[why] += 1
        return why

    def _authentic(self, sender, mac, encode) -> bool:
        want = self.signer.mac(sender, encode())
        return want is not None and hmac.compare_digest(want, mac)

    def check_estimate(self, sender: str, receiver: str, step: int, rnd: int, c, n_assumed: int,
                       epoch: int, mac) -> str | None:
        return self._check("estimate", sender, step, rnd, epoch, mac,
                           lambda: encode_estimate(sender, receiver, step, rnd, c, n_assumed,
                                                   epoch))

    def check_request(self, sender: str, receiver: str, step: int, seq: int, on: bool, ack: bool,
                      epoch: int, mac) -> str | None:
        return self._check("request", sender, step, seq, epoch, mac,
                           lambda: encode_request(sender, receiver, step, seq, on, ack, epoch))

    def forged(self) -> int:
        return sum(self.counts[k] for k in FORGED)

    def replayed(self) -> int:
        return sum(self.counts[k] for k in REPLAYED)


class FloodMeter:
    """Per topic: rejected messages in the last second; ``hit`` returns the rate when it first
    crosses ``limit`` in a second (for one log line per flooded second), else None. It drops
    nothing itself: a limit that dropped messages would let a flood starve the real ones."""

    def __init__(self, limit: float = 100.0):
        self.limit = limit
        self.window: dict[str, tuple[float, int, bool]] = {}

    def hit(self, topic: str, now: float) -> int | None:
        t0, n, told = self.window.get(topic, (now, 0, False))
        if now - t0 >= 1.0:
            t0, n, told = now, 0, False
        n += 1
        out = None
        if n > self.limit and not told:
            told, out = True, n
        self.window[topic] = (t0, n, told)
        return out
