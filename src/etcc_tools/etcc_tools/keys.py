"""`etcc keys`: make, rotate and inspect the link keys of a team (docs/security.md).

    ./etcc keys generate --team lab --robots tb3_1,tb3_2,tb3_3 --out keys/lab [--per-pair]
    ./etcc keys rotate --dir keys/lab
    ./etcc keys show keys/lab/team.key
    ./etcc keys dds-security

``generate`` writes DIR/team.key (the team's master key: give it to every agent with
``-p key_file:=DIR/team.key``) and, with ``--per-pair``, DIR/<robot>.key per robot holding only the
pair keys of that robot's links (copy each robot's file to the host that runs its agent; a stolen
robot file then cannot forge traffic between two other robots). Files are created with mode 0600
in a directory made 0700; agents refuse a key file that group or others may read. ``rotate``
replaces the key with a new one of the next epoch (restart every agent with the new files: agents
of different epochs drop each other's messages). ``show`` prints team, epoch, scope, robots and a
fingerprint, never the key. ``dds-security`` says whether this install's Fast DDS has the
DDS-Security plugins SROS2 needs (the PyPI wheels do not; a full ROS install does).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from etcc_agent.core import auth


def _dir(path: str) -> Path:
    d = Path(path)
    d.mkdir(parents=True, exist_ok=True, mode=0o700)
    os.chmod(d, 0o700)
    return d


def _write_set(d: Path, doc: dict, per_pair: bool, force: bool) -> list[Path]:
    out = [auth.write_key_file(d / "team.key", doc, overwrite=force)]
    if per_pair:
        if not doc["robots"]:
            raise auth.KeyFileError("--per-pair needs the robot list (--robots)")
        out += [auth.write_key_file(d / f"{r}.key", auth.pair_document(doc, r), overwrite=force)
                for r in doc["robots"]]
    return out


def cmd_generate(a) -> int:
    robots = [r.strip() for r in (a.robots or "").split(",") if r.strip()]
    doc = auth.team_document(a.team, robots, epoch=a.epoch)
    files = _write_set(_dir(a.out), doc, a.per_pair, a.force)
    ring = auth.load_key_file(files[0])
    print(f"team {a.team!r}, epoch {a.epoch}, robots {', '.join(robots) or '(any name)'}, "
          f"fingerprint {auth.fingerprint(ring)}")
    for f in files:
        print(f"  wrote {f} (mode 0600)")
    print(f"agents: -p key_file:={files[0]}"
          + ("   (or each robot's own <robot>.key)" if a.per_pair else ""))
    return 0


def cmd_rotate(a) -> int:
    d = Path(a.dir)
    old = auth.load_key_file(d / "team.key")
    if old.scope != "team":
        raise auth.KeyFileError(f"{d / 'team.key'} is not a team key")
    doc = auth.team_document(old.team, list(old.robots), epoch=old.epoch + 1)
    per_pair = any((d / f"{r}.key").exists() for r in old.robots)
    files = _write_set(d, doc, per_pair, force=True)
    print(f"team {old.team!r}: epoch {old.epoch} -> {old.epoch + 1}, "
          f"fingerprint {auth.fingerprint(auth.load_key_file(files[0]))}")
    for f in files:
        print(f"  wrote {f}")
    print("restart every agent with the new files: agents of different epochs drop each other's "
          "messages")
    return 0


def cmd_show(a) -> int:
    ring = auth.load_key_file(a.file)
    print(f"{a.file}: team {ring.team!r}, epoch {ring.epoch}, scope {ring.scope}, "
          f"robots {', '.join(ring.robots) or '(any name)'}"
          + (f", pairs {', '.join(sorted(ring.pair_keys))}" if ring.scope == "pair" else "")
          + f", fingerprint {auth.fingerprint(ring)}")
    return 0


def fastdds_libraries() -> list[Path]:
    """The libfastrtps/libfastdds shared objects this environment would load."""
    roots = {Path(p) for p in sys.path if p}
    for var in ("AMENT_PREFIX_PATH", "LD_LIBRARY_PATH"):
        roots |= {Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p}
    found = []
    for r in roots:
        for sub in ("", "lib"):
            d = r / sub
            if d.is_dir():
                found += [f for f in d.glob("libfast*.so*")
                          if f.name.startswith(("libfastrtps", "libfastdds"))]
        for f in r.glob("*/lib/libfast*.so*") if r.is_dir() else []:
            found.append(f)
    return sorted({f.resolve() for f in found
                   if f.is_file() and f.name.startswith(("libfastrtps", "libfastdds"))})


def dds_security_available(libs=None) -> tuple[bool | None, list[Path]]:
    """(True/False, libraries): whether a Fast DDS library carries the built-in PKI-DH plugin
    (the string its plugin factory registers); None when no library was found."""
    libs = fastdds_libraries() if libs is None else libs
    if not libs:
        return None, []
    has = []
    for f in libs:
        try:
            data = f.read_bytes()
        except OSError:
            continue
        if b"DDS:Auth:PKI-DH" in data:
            has.append(f)
    return bool(has), libs


def cmd_dds_security(_a) -> int:
    ok, libs = dds_security_available()
    if ok is None:
        print("no Fast DDS library found: cannot tell whether SROS2 can be used")
        return 1
    for f in libs:
        print(f"  {f}")
    if ok:
        print("DDS-Security plugins present: SROS2 can be used (docs/security.md, 'SROS2'); the "
              "agents' own HMAC check stays on")
        return 0
    print("no DDS-Security plugins (no DDS:Auth:PKI-DH) in this Fast DDS: SROS2 cannot be used on "
          "this install; the agents' HMAC check (key_file) is the protection (docs/security.md)")
    return 3


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc keys", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="a new team key (and per-robot pair-key files)")
    g.add_argument("--team", required=True, help="team name (letters, digits, '_')")
    g.add_argument("--robots", default="",
                   help="comma-separated robot names; empty: any name may use the key")
    g.add_argument("--out", required=True, help="directory to write to (made 0700)")
    g.add_argument("--per-pair", action="store_true",
                   help="also one file per robot with only its pair keys")
    g.add_argument("--epoch", type=int, default=1, help="key epoch (default 1)")
    g.add_argument("--force", action="store_true", help="replace existing key files")
    r = sub.add_parser("rotate",
                       help="a new key of the next epoch in DIR (team.key and robot files)")
    r.add_argument("--dir", required=True)
    s = sub.add_parser("show",
                       help="team, epoch, robots, fingerprint of a key file (never the key)")
    s.add_argument("file")
    sub.add_parser("dds-security",
                   help="does this install's Fast DDS have the plugins SROS2 needs?")
    a = ap.parse_args(argv)
    try:
        return {"generate": cmd_generate, "rotate": cmd_rotate, "show": cmd_show,
                "dds-security": cmd_dds_security}[a.cmd](a)
    except (auth.KeyFileError, OSError) as e:
        print(f"etcc keys: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
