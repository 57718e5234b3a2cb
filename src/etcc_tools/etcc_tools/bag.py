"""rosbag2 bags with MCAP storage, written and read without rosbag2 (ROS-free: rosbags + mcap).

There is no rosbag2 on PyPI, so etcc writes its bags itself on top of ``rosbags`` (pinned 0.11.9):

- ``BagWriter``: a rosbag2 bag directory ``<bag>/`` holding ``<bag>.mcap`` and, once closed,
  ``metadata.yaml`` (rosbag2 format version 9, as written by Jazzy). Each topic's MCAP schema is
  ``ros2msg`` and carries the *full* message definition the way rosbag2 builds it: the original
  ``.msg`` text from the package's share directory (comments included), followed by every
  dependent type, each after a line of 80 ``=`` and ``MSG: pkg/Type``. The type hash (RIHS01) is
  the one ROS computes, so ``ros2 bag info``/``play`` on a full ROS install and Foxglove open the
  bag. Messages are written as the serialised CDR bytes received; nothing is re-serialised.
- ``read_bag(path)``: iterator of ``(topic, msgtype, t_ns, message)``, deserialised by rosbags
  from the definitions stored *in the bag* (no rclpy and no etcc_msgs build needed).
- ``repair_bag(src, dst)``: rewrites a bag whose writer died (``etcc bag-repair``).

Crash behaviour (what survives what):

- Exceptions in the writing program: ``BagWriter`` used as a context manager *closes* the bag
  (full MCAP index and summary, ``metadata.yaml``) also when the block raises, and an ``atexit``
  hook closes writers still open at interpreter exit. Nothing written is lost.
- SIGINT / SIGTERM: the library installs no signal handlers; programs (the ``recorder``) turn them
  into a normal close.
- ``kill -9``, power loss, a full disk: rosbags keeps the current MCAP chunk in memory, so the
  writer closes the chunk and flushes it to the operating system every ``flush_period`` seconds
  (default 1 s, also on ``flush()``). After a ``kill -9`` the ``.mcap`` file holds every chunk
  flushed until then (at most ``flush_period`` of data is lost) but has no summary section,
  footer or ``metadata.yaml``. ``read_bag`` then refuses it with a message naming
  ``etcc bag-repair BAG``, which streams the complete chunks into a new, fully indexed bag.
  (``mcap recover`` from the mcap CLI works as well.) After a power loss, data the OS had not yet
  written to disk is lost as well; ``fsync=True`` syncs at every flush.
"""
from __future__ import annotations

import atexit
import os
import re
import struct
import sys
import threading
import time
import weakref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Iterator, Sequence

__all__ = [
    "BagError", "BagWriter", "MessageDefinitions", "read_bag", "open_bag", "bag_info",
    "repair_bag", "RepairReport", "find_mcap", "SEPARATOR",
]

#: rosbag2 format version written (Jazzy writes 9).
VERSION = 9
#: The line between the definitions of a type and of its dependencies (rosbag2, MCAP ros2msg).
SEPARATOR = "=" * 80 + "\n"
_MCAP_MAGIC = b"\x89MCAP0\r\n"


class BagError(Exception):
    """A bag that cannot be written or read; the message says what is wrong and what to do."""


# ------------------------------------------------------------------------------------------------
# message definitions
# ------------------------------------------------------------------------------------------------
def _split_type(msgtype: str) -> tuple[str, str]:
    """'pkg/msg/Name' or 'pkg/Name' -> ('pkg', 'Name'); ValueError otherwise."""
    parts = msgtype.strip().split("/")
    if len(parts) == 2:
        parts = [parts[0], "msg", parts[1]]
    if len(parts) != 3 or parts[1] != "msg" or not all(re.fullmatch(r"\w+", p) for p in parts):
        raise ValueError(f"message type {msgtype!r}: expected 'package/msg/Name'")
    return parts[0], parts[2]


def _normal(msgtype: str) -> str:
    pkg, name = _split_type(msgtype)
    return f"{pkg}/msg/{name}"


def _short(msgtype: str) -> str:
    pkg, name = _split_type(msgtype)
    return f"{pkg}/{name}"


def msg_search_dirs() -> list[Path]:
    """Where ``<pkg>/msg/<Name>.msg`` files are looked for, in order: the share directory of every
    prefix in ``$AMENT_PREFIX_PATH`` (the built workspace, then the venv's ROS wheels), the
    interpreter's prefix, and, for a source checkout, the repository's ``src/``."""
    dirs: list[Path] = []
    for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        if p:
            dirs.append(Path(p) / "share")
    dirs.append(Path(sys.prefix) / "share")
    if os.environ.get("ETCC_ROOT"):
        dirs.append(Path(os.environ["ETCC_ROOT"]) / "src")
    here = Path(__file__).resolve()
    if len(here.parents) > 2:
        dirs.append(here.parents[2])  # <repo>/src when imported from the source tree
    out, seen = [], set()
    for d in dirs:
        if d not in seen and d.is_dir():
            seen.add(d)
            out.append(d)
    return out


def _field_types(fields) -> list[str]:
    """Message types (normalised names) that a rosbags field list refers to."""
    from rosbags.interfaces import Nodetype

    out = []
    for _name, desc in fields:
        kind, args = desc[0], desc[1]
        if kind == Nodetype.NAME:
            out.append(args)
        elif kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            (sub_kind, sub_name), _n = args
            if sub_kind == Nodetype.NAME:
                out.append(sub_name)
    return out


class MessageDefinitions:
    """Message definitions (full text) and RIHS01 hashes of ROS 2 message types.

    The text of each type is the original ``.msg`` file, found like rosbag2 does in
    ``<prefix>/share/<pkg>/msg/<Name>.msg`` (see ``msg_search_dirs``); a type without a file falls
    back to the definition in rosbags' Jazzy type store (same fields, no comments). The hash is
    computed by rosbags from the parsed fields, which equals rosidl's (tests check it).
    """

    def __init__(self, search_dirs: Sequence[Path] | None = None):
        from rosbags.typesys import Stores, get_typestore

        self.search_dirs = list(search_dirs) if search_dirs is not None else msg_search_dirs()
        self.store = get_typestore(Stores.ROS2_JAZZY)
        self._text: dict[str, str] = {}       # normalised name -> own .msg text
        self._deps: dict[str, list[str]] = {}  # normalised name -> direct dependencies
        self._lock = threading.Lock()

    def _find_file(self, msgtype: str) -> Path | None:
        pkg, name = _split_type(msgtype)
        for d in self.search_dirs:
            f = d / pkg / "msg" / f"{name}.msg"
            if f.is_file():
                return f
        return None

    def _load(self, msgtype: str, depth: int = 0) -> None:
        from rosbags.typesys import TypesysError, get_types_from_msg

        msgtype = _normal(msgtype)
        if msgtype in self._text:
            return
        if depth > 32:
            raise BagError(f"message type {msgtype}: dependencies nest too deep (a cycle?)")
        f = self._find_file(msgtype)
        if f is not None:
            text = f.read_text(encoding="utf-8")
            try:
                typs = get_types_from_msg(text, msgtype)
            except Exception as e:  # the rosbags parser raises several kinds
                raise BagError(f"cannot parse {f}: {e}") from None
            own = typs[msgtype]
            if msgtype not in self.store.fielddefs:
                try:
                    self.store.register({msgtype: own})
                except TypesysError as e:
                    raise BagError(f"message type {msgtype}: {e}") from None
        elif msgtype in self.store.fielddefs:
            text, _ = self.store.gendefhash(msgtype, {}, ros_version=2)
            own = self.store.fielddefs[msgtype]
        else:
            raise BagError(f"no definition for message type {msgtype}: no {_short(msgtype)}.msg "
                           f"under {[str(d) for d in self.search_dirs]} and not a standard type "
                           "(is the workspace built and sourced?)")
        deps = sorted(set(_field_types(own[1])), key=_short)
        self._text[msgtype] = text
        self._deps[msgtype] = deps
        for d in deps:
            self._load(d, depth + 1)

    def definition(self, msgtype: str) -> tuple[str, str]:
        """``(full ros2msg definition text, RIHS01 hash)`` of ``msgtype``; BagError if unknown."""
        try:
            root = _normal(msgtype)
        except ValueError as e:
            raise BagError(str(e)) from None
        with self._lock:
            self._load(root)
            seen = {root}

            def text_of(t: str) -> str:
                out = self._text[t]
                for d in self._deps[t]:
                    if d not in seen:
                        seen.add(d)
                        out += "\n" + SEPARATOR + f"MSG: {_short(d)}\n" + text_of(d)
                return out

            text = text_of(root)
            digest = self.store.hash_rihs01(root)
        return text, digest

    def serialize(self, msg, msgtype: str) -> bytes:
        """CDR bytes of a rosbags message object (for tests and synthetic bags)."""
        self.definition(msgtype)
        return bytes(self.store.serialize_cdr(msg, _normal(msgtype)))

    def new(self, msgtype: str):
        """The rosbags message class of ``msgtype`` (for building synthetic messages)."""
        self.definition(msgtype)
        return self.store.types[_normal(msgtype)]


# ------------------------------------------------------------------------------------------------
# writer
# ------------------------------------------------------------------------------------------------
_OPEN_WRITERS: "weakref.WeakSet[BagWriter]" = weakref.WeakSet()


@atexit.register
def _close_open_writers() -> None:  # pragma: no cover - exercised through subprocess tests
    for w in list(_OPEN_WRITERS):
        try:
            w.close()
        except Exception:
            pass


@dataclass
class _Topic:
    name: str
    msgtype: str
    connection: object
    count: int = 0


class BagWriter:
    """Write a rosbag2 bag (MCAP storage) of serialised CDR messages.

        with BagWriter("runs/rotation_1") as bag:
            bag.add_topic("/etcc/goal", "geometry_msgs/msg/PoseStamped")
            bag.write("/etcc/goal", t_ns, cdr_bytes)

    ``path`` is the bag directory; it must not exist yet (rosbag2 never overwrites). The writer is
    thread-safe. See the module docstring for what survives a crash.

    Args:
        path: bag directory to create.
        flush_period: seconds between forced chunk flushes (bounds the loss on ``kill -9``);
            0 flushes after every message (slow, for tests).
        fsync: also ``os.fsync`` at every flush (survives power loss, costs disk latency).
        custom_data: string key/values stored in ``metadata.yaml`` (``custom_data``), next to
            ``etcc.writer``.
        definitions: a shared ``MessageDefinitions``.
    """

    def __init__(self, path: str | Path, *, flush_period: float = 1.0, fsync: bool = False,
                 custom_data: dict | None = None, definitions: MessageDefinitions | None = None):
        self.path = Path(path)
        if not flush_period >= 0:
            raise ValueError(f"flush_period must be >= 0 seconds, got {flush_period!r}")
        self.flush_period = float(flush_period)
        self.fsync = bool(fsync)
        # never empty: rosbags writes `custom_data: null` for none, which rosbag2's yaml-cpp
        # reader would have to convert to a map
        self.custom_data = {"etcc.writer": "etcc_tools.bag (rosbags)"}
        self.custom_data.update({str(k): str(v) for k, v in (custom_data or {}).items()})
        self.definitions = definitions or MessageDefinitions()
        self.topics: dict[str, _Topic] = {}
        self._w = None
        self._lock = threading.RLock()
        self._last_flush = time.monotonic()
        self._opened_ns = time.time_ns()
        self.closed = False

    # ---- life cycle ------------------------------------------------------------------------
    def open(self) -> "BagWriter":
        from rosbags.rosbag2 import StoragePlugin, Writer, WriterError

        if self._w is not None or self.closed:
            raise BagError(f"bag {self.path} was already opened")
        if self.path.exists():
            raise BagError(f"{self.path} exists already; a bag is never overwritten - "
                           "choose another output directory")
        if not self.path.parent.exists():
            self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            w = Writer(self.path, version=VERSION, storage_plugin=StoragePlugin.MCAP)
            w.open()
        except (WriterError, OSError) as e:
            raise BagError(f"cannot create bag {self.path}: {e}") from None
        st = w.storage
        if not (hasattr(st, "close_chunk") and hasattr(st, "chunk") and hasattr(st, "bio")):
            raise BagError("this rosbags version has no McapWriter.close_chunk/bio: the periodic "
                           "flush needs rosbags 0.11.x (requirements.lock pins 0.11.9)")
        for k, v in self.custom_data.items():
            w.set_custom_data(k, v)
        self._w = w
        _OPEN_WRITERS.add(self)
        return self

    def __enter__(self) -> "BagWriter":
        return self.open() if self._w is None else self

    def __exit__(self, exc_type, exc, tb) -> bool:
        # close (not abort) on exceptions too: what was written stays readable
        self.close()
        return False

    def close(self) -> None:
        """Write the MCAP summary, footer and ``metadata.yaml``. Idempotent."""
        with self._lock:
            if self._w is None:
                return
            w, self._w = self._w, None
            self.closed = True
            _OPEN_WRITERS.discard(self)
            if sum(t.count for t in self.topics.values()) == 0:
                # rosbags would report the start as 2**63-1 for an empty bag
                w.min_timestamp = w.max_timestamp = self._opened_ns
            try:
                w.close()
            except Exception as e:
                try:
                    w.abort()
                except Exception:
                    pass
                raise BagError(f"closing bag {self.path} failed: {e}; the chunks flushed before "
                               f"are intact, recover them with: etcc bag-repair {self.path}") from e

    @property
    def is_open(self) -> bool:
        return self._w is not None

    # ---- topics and messages ---------------------------------------------------------------
    def add_topic(self, topic: str, msgtype: str, qos_profiles: Sequence = (),
                  msgdef: str | None = None, rihs01: str | None = None) -> None:
        """Register a topic (idempotent for the same type). ``qos_profiles``: rosbags ``Qos``
        tuples the publishers offered (stored for ``ros2 bag play``). ``msgdef``/``rihs01``
        override the looked-up definition (used by ``repair_bag``)."""
        with self._lock:
            self._check_open()
            if not isinstance(topic, str) or not topic.startswith("/"):
                raise ValueError(f"topic must be an absolute name, got {topic!r}")
            try:
                msgtype = _normal(msgtype)
            except ValueError as e:
                raise BagError(str(e)) from None
            have = self.topics.get(topic)
            if have is not None:
                if have.msgtype != msgtype:
                    raise BagError(f"topic {topic} is already recorded as {have.msgtype}, "
                                   f"not {msgtype}")
                return
            if msgdef is None or rihs01 is None:
                msgdef, rihs01 = self.definitions.definition(msgtype)
            conn = self._w.add_connection(topic, msgtype, msgdef=msgdef, rihs01=rihs01,
                                          serialization_format="cdr",
                                          offered_qos_profiles=list(qos_profiles))
            self.topics[topic] = _Topic(topic, msgtype, conn)

    def write(self, topic: str, t_ns: int, data) -> None:
        """Append one serialised (CDR) message received at ``t_ns`` (nanoseconds).

        Raises ValueError for an unknown topic, a negative/non-integer time or data that is not
        a CDR buffer; the bag is unchanged then."""
        with self._lock:
            self._check_open()
            t = self.topics.get(topic)
            if t is None:
                raise ValueError(f"topic {topic!r} was not added (add_topic first)")
            if isinstance(t_ns, bool) or not isinstance(t_ns, int) or not 0 <= t_ns < 2**63:
                raise ValueError(f"timestamp must be a non-negative int of nanoseconds, "
                                 f"got {t_ns!r}")
            if not isinstance(data, (bytes, bytearray, memoryview)):
                raise ValueError(f"data must be bytes (serialised CDR), got {type(data).__name__}")
            data = bytes(data)
            if len(data) < 4 or data[0] != 0 or data[1] not in (0, 1):
                raise ValueError(f"data for {topic} is not a CDR buffer "
                                 f"(encapsulation header {data[:4]!r})")
            self._w.write(t.connection, t_ns, data)
            t.count += 1
            if time.monotonic() - self._last_flush >= self.flush_period:
                self.flush()

    def flush(self) -> None:
        """Close the pending MCAP chunk and hand it to the OS (``fsync`` if asked)."""
        with self._lock:
            if self._w is None:
                return
            st = self._w.storage
            if st.chunk.bio.tell():
                st.close_chunk()
            st.bio.flush()
            if self.fsync:
                os.fsync(st.bio.fileno())
            self._last_flush = time.monotonic()

    def counts(self) -> dict[str, int]:
        """Messages written per topic."""
        with self._lock:
            return {k: t.count for k, t in self.topics.items()}

    def _check_open(self) -> None:
        if self._w is None:
            raise BagError(f"bag {self.path} is not open"
                           + (" (already closed)" if self.closed else ""))


# ------------------------------------------------------------------------------------------------
# reader
# ------------------------------------------------------------------------------------------------
def find_mcap(path: str | Path) -> list[Path]:
    """The ``.mcap`` files of a bag directory (or the file itself)."""
    p = Path(path)
    if p.is_file():
        return [p]
    return sorted(p.glob("*.mcap")) if p.is_dir() else []


def _bag_dir(path: str | Path) -> Path:
    p = Path(path)
    if not p.exists():
        raise BagError(f"no bag at {p}: no such file or directory")
    if p.is_file():
        if p.name == "metadata.yaml" or p.suffix == ".mcap":
            p = p.parent
        else:
            raise BagError(f"{p} is not a rosbag2 bag (give the bag directory)")
    if not (p / "metadata.yaml").is_file():
        if find_mcap(p):
            raise BagError(f"bag {p} has no metadata.yaml: the recording was not closed (the "
                           f"recorder was killed or crashed). Recover it with: etcc bag-repair {p}")
        raise BagError(f"{p} is not a rosbag2 bag: no metadata.yaml and no .mcap file")
    return p


class Bag:
    """An open bag (``open_bag``): ``topics``, ``start_ns``, ``end_ns``, ``custom_data``,
    ``messages(topics=None)``."""

    def __init__(self, path: str | Path):
        from rosbags.highlevel import AnyReader
        from rosbags.typesys import Stores, get_typestore

        self.path = _bag_dir(path)
        self._reader = AnyReader([self.path], default_typestore=get_typestore(Stores.ROS2_JAZZY))
        try:
            self._reader.open()
        except Exception as e:  # rosbags raises ReaderError, AnyReaderError, YAML and OS errors
            raise BagError(f"cannot read bag {self.path}: {str(e).rstrip('.')}. "
                           "If the recording was cut short, "
                           f"try: etcc bag-repair {self.path}") from None
        r = self._reader
        self.topics = {name: (info.msgtype, info.msgcount) for name, info in r.topics.items()}
        self.message_count = r.message_count
        self.start_ns = r.start_time if self.message_count else None
        self.end_ns = r.end_time if self.message_count else None
        meta = getattr(getattr(r.readers[0], "storage", None), "metadata", None)
        self.custom_data = dict(getattr(meta, "custom", None) or {})

    def messages(self, topics: Iterable[str] | None = None, deserialize: bool = True
                 ) -> Iterator[tuple[str, str, int, object]]:
        """``(topic, msgtype, t_ns, message)`` in time order; ``message`` is the rosbags object,
        or the raw CDR bytes when ``deserialize`` is False."""
        r = self._reader
        conns = [c for c in r.connections if topics is None or c.topic in set(topics)]
        if not conns:
            return
        it = r.messages(connections=conns)
        while True:
            try:
                conn, t, raw = next(it)
            except StopIteration:
                return
            except Exception as e:
                raise BagError(f"bag {self.path} is damaged: {e}. Recover what is readable "
                               f"with: etcc bag-repair {self.path}") from None
            if not deserialize:
                yield conn.topic, conn.msgtype, t, bytes(raw)
                continue
            try:
                msg = r.deserialize(raw, conn.msgtype)
            except Exception as e:
                raise BagError(f"bag {self.path}: a {conn.msgtype} message on {conn.topic} at "
                               f"t={t} ns does not deserialise: {e}") from None
            yield conn.topic, conn.msgtype, t, msg

    def close(self) -> None:
        try:
            self._reader.close()
        except Exception:
            pass

    def __enter__(self) -> "Bag":
        return self

    def __exit__(self, *exc) -> bool:
        self.close()
        return False


def open_bag(path: str | Path) -> Bag:
    """Open a bag for reading; BagError (with the reason and the remedy) if it cannot be read."""
    return Bag(path)


def read_bag(path: str | Path, topics: Iterable[str] | None = None
             ) -> Iterator[tuple[str, str, int, object]]:
    """Iterate ``(topic, msgtype, t_ns, deserialised message)`` over a bag, in time order.

    Types are taken from the definitions stored in the bag, so neither rclpy nor a built
    etcc_msgs is needed. Raises BagError for a missing, unclosed, truncated or corrupt bag."""
    with open_bag(path) as bag:
        yield from bag.messages(topics)


def bag_info(path: str | Path) -> dict:
    """``{"path", "start_ns", "end_ns", "message_count", "topics": {topic: {"type", "count"}},
    "custom_data"}`` from the bag's index (no message is read)."""
    with open_bag(path) as bag:
        return {"path": str(bag.path), "start_ns": bag.start_ns, "end_ns": bag.end_ns,
                "message_count": bag.message_count, "custom_data": bag.custom_data,
                "topics": {k: {"type": t, "count": n} for k, (t, n) in sorted(bag.topics.items())}}


# ------------------------------------------------------------------------------------------------
# repair
# ------------------------------------------------------------------------------------------------
@dataclass
class RepairReport:
    src: Path
    dst: Path
    messages: int = 0
    chunks: int = 0
    counts: dict = field(default_factory=dict)
    stopped: str = ""        # why reading stopped before a proper end ("" = the file was complete)


def _rihs01_from_text(name: str, text: str) -> str:
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    ts = get_typestore(Stores.EMPTY)
    ts.register(get_types_from_msg(text, name))
    return ts.hash_rihs01(name)


def repair_bag(src: str | Path, dst: str | Path | None = None) -> RepairReport:
    """Stream every complete chunk of a bag's ``.mcap`` into a new, closed bag at ``dst``
    (default ``<src>-repaired``). For bags whose writer was killed: the records up to the first
    damaged or missing byte are kept. The original is left untouched."""
    from mcap.records import Channel, Chunk, Footer, Message, Schema
    from mcap.stream_reader import StreamReader, breakup_chunk
    from rosbags.rosbag2.metadata import parse_qos

    src = Path(src)
    files = find_mcap(src)
    if not files:
        raise BagError(f"nothing to repair at {src}: no .mcap file")
    if len(files) > 1:
        raise BagError(f"{src} holds {len(files)} .mcap files; repair them one at a time")
    with open(files[0], "rb") as f:
        if f.read(len(_MCAP_MAGIC)) != _MCAP_MAGIC:
            raise BagError(f"{files[0]} is not an MCAP file (no MCAP magic at its start): "
                           "nothing can be recovered")
    bag_dir = src if src.is_dir() else src.parent
    dst = Path(dst) if dst is not None else bag_dir.with_name(bag_dir.name + "-repaired")
    report = RepairReport(src=files[0], dst=dst)
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    custom = {}
    old_meta = bag_dir / "metadata.yaml"
    if old_meta.is_file():
        try:
            import yaml

            info = yaml.safe_load(old_meta.read_text())["rosbag2_bagfile_information"]
            custom = dict(info.get("custom_data") or {})
        except Exception:
            pass
    custom["etcc.repaired_from"] = str(files[0])
    with open(files[0], "rb") as f, BagWriter(dst, custom_data=custom, flush_period=5.0) as out:
        reader = StreamReader(f, emit_chunks=True, record_size_limit=2**31)
        records = reader.records
        while True:
            try:
                rec = next(records)
            except StopIteration:
                break
            except (Exception, struct.error) as e:  # EndOfFile, short reads, bad magic, ...
                report.stopped = (f"{type(e).__name__} at byte {f.tell()} of "
                                  f"{files[0].stat().st_size}: {e}".rstrip(": "))
                break
            if isinstance(rec, Chunk):
                try:
                    inner = breakup_chunk(rec, validate_crc=True)
                except Exception as e:
                    report.stopped = f"damaged chunk: {e}"
                    break
                report.chunks += 1
            else:
                inner = [rec]
            for r in inner:
                if isinstance(r, Schema):
                    schemas[r.id] = r
                elif isinstance(r, Channel):
                    channels[r.id] = r
                elif isinstance(r, Message):
                    ch = channels.get(r.channel_id)
                    if ch is None:
                        continue
                    if ch.topic not in out.topics:
                        sc = schemas.get(ch.schema_id)
                        if sc is None or sc.encoding != "ros2msg":
                            raise BagError(f"{files[0]}: channel {ch.topic} has no ros2msg schema")
                        text = sc.data.decode("utf-8")
                        qos = []
                        try:
                            qos = parse_qos(ch.metadata.get("offered_qos_profiles", ""))
                        except Exception:
                            pass
                        out.add_topic(ch.topic, sc.name, qos, msgdef=text,
                                      rihs01=_rihs01_from_text(sc.name, text))
                    out.write(ch.topic, r.log_time, r.data)
                    report.messages += 1
                elif isinstance(r, Footer):
                    break
        report.counts = out.counts()
    return report


# ------------------------------------------------------------------------------------------------
# command line: etcc bag-repair
# ------------------------------------------------------------------------------------------------
def repair_main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(
        prog="etcc bag-repair",
        description="Recover a bag whose recorder was killed (no metadata.yaml, no MCAP index): "
                    "copies every complete chunk into a new, closed bag. The original stays.")
    ap.add_argument("bag", help="bag directory (or its .mcap file)")
    ap.add_argument("--out", help="new bag directory (default: <bag>-repaired); one that exists "
                                  "needs --force")
    ap.add_argument("--force", action="store_true", help="replace (delete) the bag at --out")
    a = ap.parse_args(argv)
    src = Path(a.bag)
    if not src.exists():
        print(f"etcc bag-repair: error: {src}: no such file or directory", file=sys.stderr)
        return 1
    bag_dir = src if src.is_dir() else src.parent
    dst = Path(a.out) if a.out else bag_dir.with_name(bag_dir.name + "-repaired")
    if dst.resolve() == bag_dir.resolve():
        print(f"etcc bag-repair: error: --out {dst} is the bag being repaired; the original is "
              "never written", file=sys.stderr)
        return 2
    if dst.exists():
        if not a.force:
            print(f"etcc bag-repair: error: {dst} exists: add --force to replace it, or give "
                  "another --out", file=sys.stderr)
            return 2
        import shutil
        shutil.rmtree(dst) if dst.is_dir() else dst.unlink()
    try:
        rep = repair_bag(a.bag, dst)
    except BagError as e:
        print(f"etcc bag-repair: error: {e}", file=sys.stderr)
        return 1
    print(f"etcc bag-repair: {rep.messages} messages in {rep.chunks} chunks -> {rep.dst}")
    if rep.stopped:
        print(f"  reading stopped at the damaged end: {rep.stopped}")
    for topic, n in sorted(rep.counts.items()):
        print(f"  {topic}: {n}")
    return 0
