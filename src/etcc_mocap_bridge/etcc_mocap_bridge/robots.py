"""The robots YAML of a lab (``config/robots/<lab>.yaml``): which Motive rigid body is the payload
and which is which robot, each robot's namespace and cmd_vel type, and the NatNet connection
defaults of the bridge. ROS-free; ``load_robots(path) -> RobotsConfig`` validates the whole file and
raises :class:`RobotsError` (one line: file, key, what is wrong) on anything malformed.

    format: etcc-robots-1
    mocap:                         # defaults of bridge_node; its ROS parameters override them
      server_address: 192.168.0.106
      local_address: 192.168.0.100 # this PC's address on the Motive network
      multicast: true
      multicast_group: 239.255.42.99
      command_port: 1510
      data_port: 1511
      up_axis: z                   # what Motive streams as up: 'z' (recommended) or 'y' (default)
    payload:
      rigid_body: payload_bar      # Motive asset name (from MODELDEF) ...
      id: 100                      # ... and/or its streaming id
    robots:
      - name: tb3_1                # ROS name of the robot: /mocap/tb3_1/pose, /tb3_1/cmd_vel
        rigid_body: tb3_1
        id: 1
        namespace: /tb3_1          # where its turtlebot3_node runs (default /<name>)
        cmd_vel_type: TwistStamped # Jazzy turtlebot3_node: TwistStamped; fake node / Humble: Twist

A body needs ``rigid_body`` or ``id`` (or both: then the id is used and a MODELDEF naming it
differently is reported). Names, ids and rigid-body names must be unique.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Mapping, Optional, Tuple

import yaml

from etcc_agent import topics

FORMAT = "etcc-robots-1"
CMD_VEL_TYPES = ("Twist", "TwistStamped")
UP_AXES = ("y", "z")
_NS = re.compile(r"/|(/[A-Za-z][A-Za-z0-9_]*)+")

#: mocap keys, their types and defaults (ROS parameters of bridge_node with the same names)
MOCAP_DEFAULTS: Dict[str, Any] = {
    "server_address": "127.0.0.1",
    "local_address": "0.0.0.0",
    "multicast": True,
    "multicast_group": "239.255.42.99",
    "command_port": 1510,
    "data_port": 1511,
    "up_axis": None,                 # required: nothing in the protocol says which axis is up
}


class RobotsError(ValueError):
    """A robots file that cannot be used (the message names the file and the key)."""


@dataclass(frozen=True)
class BodyConfig:
    """A tracked body: its ROS name, and how to find it in the stream."""
    name: str                        # ROS body name (topics.PAYLOAD for the payload)
    rigid_body: Optional[str]        # Motive rigid-body (asset) name, matched against MODELDEF
    id: Optional[int]                # NatNet streaming id


@dataclass(frozen=True)
class RobotConfig(BodyConfig):
    namespace: str = ""
    cmd_vel_type: str = "TwistStamped"

    @property
    def cmd_vel_topic(self) -> str:
        """Where this robot's base listens (``<namespace>/cmd_vel``)."""
        return ("" if self.namespace == "/" else self.namespace) + "/cmd_vel"


@dataclass(frozen=True)
class RobotsConfig:
    path: str
    payload: BodyConfig
    robots: Tuple[RobotConfig, ...]
    mocap: Mapping[str, Any] = field(default_factory=dict)

    @property
    def bodies(self) -> Tuple[BodyConfig, ...]:
        """Payload first, then the robots in file order (the order of MocapStatus.bodies)."""
        return (self.payload,) + tuple(self.robots)

    @property
    def robot_names(self) -> Tuple[str, ...]:
        return tuple(r.name for r in self.robots)

    def robot(self, name: str) -> RobotConfig:
        for r in self.robots:
            if r.name == name:
                return r
        raise KeyError(name)


class _R:
    def __init__(self, path: str):
        self.path = path

    def fail(self, key: str, msg: str):
        raise RobotsError(f"{self.path}: {key}: {msg}" if key else f"{self.path}: {msg}")

    def keys(self, d: Any, key: str, allowed, required=()):
        if not isinstance(d, Mapping):
            self.fail(key, f"must be a mapping, got {type(d).__name__}")
        unknown = sorted(set(map(str, d)) - set(allowed))
        if unknown:
            self.fail(key, f"unknown keys {unknown} (allowed: {sorted(allowed)})")
        missing = [k for k in required if k not in d]
        if missing:
            self.fail(key, f"missing keys {missing}")

    def string(self, v: Any, key: str) -> str:
        if not isinstance(v, str) or not v.strip():
            self.fail(key, f"must be a non-empty string, got {v!r}")
        return v

    def integer(self, v: Any, key: str, lo: int, hi: int) -> int:
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            self.fail(key, f"must be an integer in [{lo}, {hi}], got {v!r}")
        return int(v)

    def boolean(self, v: Any, key: str) -> bool:
        if not isinstance(v, bool):
            self.fail(key, f"must be true or false, got {v!r}")
        return v


def _body(r: _R, d: Any, key: str, *, robot: bool):
    allowed = ("name", "rigid_body", "id") + (("namespace", "cmd_vel_type") if robot else ())
    r.keys(d, key, allowed, required=("name",) if robot else ())
    if robot:
        name = r.string(d["name"], f"{key}.name")
        try:
            topics.check_name(name)
        except ValueError as e:
            r.fail(f"{key}.name", str(e))
        if name == topics.PAYLOAD:
            r.fail(f"{key}.name", f"{topics.PAYLOAD!r} is the payload's name, not a robot's")
    else:
        if "name" in d and d["name"] != topics.PAYLOAD:
            r.fail(f"{key}.name", f"the payload's ROS name is always {topics.PAYLOAD!r}")
        name = topics.PAYLOAD
    rb = r.string(d["rigid_body"], f"{key}.rigid_body") if d.get("rigid_body") is not None else None
    bid = r.integer(d["id"], f"{key}.id", 0, 2**31 - 1) if d.get("id") is not None else None
    if rb is None and bid is None:
        r.fail(key, "give the Motive rigid_body name, its streaming id, or both")
    if not robot:
        return BodyConfig(name, rb, bid)
    ns = d.get("namespace", "/" + name)
    if not isinstance(ns, str) or not _NS.fullmatch(ns) or "__" in ns:
        r.fail(f"{key}.namespace", f"must be an absolute ROS namespace like /tb3_1, got {ns!r}")
    ct = d.get("cmd_vel_type", "TwistStamped")
    if ct not in CMD_VEL_TYPES:
        r.fail(f"{key}.cmd_vel_type", f"must be one of {list(CMD_VEL_TYPES)}, got {ct!r}")
    return RobotConfig(name, rb, bid, ns, ct)


def _mocap(r: _R, d: Any) -> Dict[str, Any]:
    if d is None:
        d = {}
    r.keys(d, "mocap", MOCAP_DEFAULTS)
    out = dict(MOCAP_DEFAULTS)
    for k, v in d.items():
        if k in ("command_port", "data_port"):
            out[k] = r.integer(v, f"mocap.{k}", 0, 65535)
        elif k == "multicast":
            out[k] = r.boolean(v, f"mocap.{k}")
        elif k == "up_axis":
            if v not in UP_AXES:
                r.fail("mocap.up_axis", f"must be 'y' or 'z', got {v!r}")
            out[k] = v
        else:
            out[k] = r.string(v, f"mocap.{k}")
    return out


def parse_robots(doc: Any, path: str = "<robots>") -> RobotsConfig:
    """Validate an already loaded document (see the module docstring)."""
    r = _R(str(path))
    r.keys(doc, "", ("format", "mocap", "payload", "robots"), required=("payload", "robots"))
    if doc.get("format", FORMAT) != FORMAT:
        r.fail("format", f"expected {FORMAT!r}, got {doc['format']!r}")
    mocap = _mocap(r, doc.get("mocap"))
    payload = _body(r, doc["payload"], "payload", robot=False)
    robots_raw = doc["robots"]
    if not isinstance(robots_raw, list) or not robots_raw:
        r.fail("robots", "must be a non-empty list")
    robots = tuple(_body(r, d, f"robots[{i}]", robot=True) for i, d in enumerate(robots_raw))
    bodies = (payload,) + robots
    for what, get in (("name", lambda b: b.name), ("id", lambda b: b.id),
                      ("rigid_body", lambda b: b.rigid_body),
                      ("namespace", lambda b: getattr(b, "namespace", None))):
        seen: Dict[Any, str] = {}
        for i, b in enumerate(bodies):
            v = get(b)
            if v is None:
                continue
            where = "payload" if i == 0 else f"robots[{i - 1}]"
            if v in seen:
                r.fail(f"{where}.{what}", f"{v!r} is already used by {seen[v]}")
            seen[v] = where
    return RobotsConfig(str(path), payload, robots, mocap)


def load_robots(path) -> RobotsConfig:
    """Read and validate a robots YAML; RobotsError on anything unusable."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise RobotsError(f"{p}: cannot read robots file: {e.strerror or e}") from None
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise RobotsError(f"{p}: not valid YAML: {str(e).splitlines()[0]}") from None
    return parse_robots(doc, str(p))


def config_dirs():
    """Where robots files are looked up by name: <repo or $ETCC_ROOT>/config/robots."""
    import os
    out = []
    if os.environ.get("ETCC_ROOT"):
        out.append(Path(os.environ["ETCC_ROOT"]) / "config" / "robots")
    out.append(Path(__file__).resolve().parents[3] / "config" / "robots")
    return out


def robots_path(spec: str) -> Path:
    """A path, or a name in config/robots (with or without .yaml)."""
    p = Path(spec)
    if p.is_file():
        return p
    for d in config_dirs():
        for cand in (d / spec, d / f"{spec}.yaml"):
            if cand.is_file():
                return cand
    raise RobotsError(f"robots file {spec!r} not found "
                      f"(looked in {[str(d) for d in config_dirs()]})")


def resolve_ids(cfg: RobotsConfig, defined: Mapping[int, str]) -> Tuple[Dict[str, int], list]:
    """Map each configured body to its streaming id, given MODELDEF's ``{id: name}``.

    Returns ``({body name: id}, problems)``; a body that cannot be resolved is left out, and each
    problem is one human-readable line (logged by the bridge)."""
    by_name: Dict[str, list] = {}
    for i, n in defined.items():
        by_name.setdefault(n, []).append(i)
    out, problems = {}, []
    for b in cfg.bodies:
        if b.id is not None:
            out[b.name] = b.id
            if b.rigid_body is not None and b.id in defined and defined[b.id] != b.rigid_body:
                problems.append(f"{b.name}: id {b.id} is {defined[b.id]!r} in Motive, the robots "
                                f"file says {b.rigid_body!r}; using the id")
            continue
        ids = by_name.get(b.rigid_body, [])
        if len(ids) == 1:
            out[b.name] = ids[0]
        elif not ids:
            problems.append(f"{b.name}: Motive defines no rigid body named {b.rigid_body!r}"
                            + (f" (it has {sorted(by_name)})" if defined else " (no MODELDEF yet)"))
        else:
            problems.append(f"{b.name}: several rigid bodies are named {b.rigid_body!r} "
                            f"(ids {sorted(ids)}): give the id in the robots file")
    return out, problems
