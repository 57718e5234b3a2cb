"""An emulated multi-host network on one Linux machine: network namespaces, veth pairs, a switch.

    net = Net(["sim", "tb3_1", "tb3_2"], impaired=["tb3_1", "tb3_2"], loss=0.1, delay=0.02)
    try:
        argv = net.wrap("tb3_1", ["/path/to/agent_node", "--ros-args", ...])
        env = net.ros_env()
    finally:
        net.close()

Each host gets its own network namespace ``etcc-<pid>-<i>`` with ``lo`` and one interface ``eth0``
(address ``10.213.0.<i+1>/24`` and a route for multicast, nothing else); the other end of its
veth pair sits in a switch namespace ``etcc-<pid>-sw``. Processes started with ``wrap`` live in a
host's namespace, so ROS 2 traffic between hosts crosses a real network stack (UDP over the veth
links; ``ros_env`` turns Fast DDS's shared-memory transport off and discovery to SUBNET).
Nothing is added to the machine's own namespace, and no address outside 10.213.0.0/24 is used.

Impairment, the same for both switches: every frame an *impaired* host sends is dropped with
probability ``loss`` and delivered ``delay`` seconds late, as ``tc qdisc add dev eth0 root netem
loss <p> delay <d>`` on that host's interface (egress) would do. Two switches:

* ``bridge``: a kernel bridge in the switch namespace and ``tc netem`` on the hosts' interfaces;
* ``hub``: a learning switch in user space (``python -m etcc_tools.netns hub``, raw AF_PACKET
  sockets on the switch ends) that applies loss and delay itself, for kernels built without
  ``sch_netem``. It also counts frames (``Net.stats()``).

``backend="auto"`` takes ``bridge`` when a netem qdisc can be created, else ``hub``.
``available()`` says whether namespaces can be made at all (root, ``ip`` present) and why not.
Namespaces are removed by ``close()`` (also at exit, and those of dead processes by
``cleanup_stale()``); a Net has at most ``MAX_HOSTS`` hosts and every ``ip``/``tc`` call a timeout.
"""
from __future__ import annotations

import atexit
import heapq
import json
import os
import random
import re
import select
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

SUBNET = "10.213.0"
MAX_HOSTS = 16
CMD_TIMEOUT = 10.0
_LIVE: set = set()


class NetError(RuntimeError):
    """The emulated network cannot be built here (the message says why)."""


def _run(args: list[str], check: bool = True) -> subprocess.CompletedProcess:
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=CMD_TIMEOUT)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise NetError(f"{' '.join(args)}: {e}") from None
    if check and p.returncode != 0:
        raise NetError(f"{' '.join(args)}: {(p.stderr or p.stdout).strip()}")
    return p


def available() -> tuple[bool, str]:
    """(True, "") when network namespaces can be made here, else (False, why)."""
    if not sys.platform.startswith("linux"):
        return False, "network namespaces need Linux"
    for tool in ("ip",):
        if shutil.which(tool) is None:
            return False, f"'{tool}' not found (apt-get install iproute2)"
    if os.geteuid() != 0:
        return False, "creating network namespaces needs root"
    name = f"etcc-{os.getpid()}-probe"
    try:
        _run(["ip", "netns", "add", name])
    except NetError as e:
        return False, f"cannot create a network namespace: {e}"
    finally:
        _run(["ip", "netns", "del", name], check=False)
    return True, ""


def netem_available() -> bool:
    """Whether this kernel has the netem qdisc (tested on a scratch namespace)."""
    if shutil.which("tc") is None:
        return False
    name = f"etcc-{os.getpid()}-tcprobe"
    try:
        _run(["ip", "netns", "add", name])
        _run(["ip", "-n", name, "link", "add", "a", "type", "veth", "peer", "name", "b"])
        return _run(["ip", "netns", "exec", name, "tc", "qdisc", "add", "dev", "a", "root",
                     "netem", "delay", "1ms"], check=False).returncode == 0
    except NetError:
        return False
    finally:
        _run(["ip", "netns", "del", name], check=False)


def cleanup_stale() -> list[str]:
    """Delete etcc namespaces whose creating process is gone; returns their names."""
    out = _run(["ip", "netns", "list"], check=False).stdout
    gone = []
    for line in out.splitlines():
        m = re.match(r"^(etcc-(\d+)-\S+)", line.strip())
        if not m:
            continue
        try:
            os.kill(int(m.group(2)), 0)
            continue              # its owner still runs
        except ProcessLookupError:
            pass
        except PermissionError:
            continue
        _run(["ip", "netns", "del", m.group(1)], check=False)
        gone.append(m.group(1))
    return gone


class Net:
    def __init__(self, hosts: list[str], impaired: list[str] = (), loss: float = 0.0,
                 delay: float = 0.0, backend: str = "auto", seed: int = 0,
                 workdir: str | Path | None = None):
        if not 1 <= len(hosts) <= MAX_HOSTS or len(set(hosts)) != len(hosts):
            raise NetError(f"need 1..{MAX_HOSTS} distinct hosts, got {hosts}")
        if not (0.0 <= loss <= 1.0 and 0.0 <= delay <= 5.0):
            raise NetError(f"loss must be in [0, 1] and delay in [0, 5] s, got {loss}, {delay}")
        if set(impaired) - set(hosts):
            raise NetError(f"impaired hosts {sorted(set(impaired) - set(hosts))} are not hosts")
        if backend == "auto":
            backend = "bridge" if netem_available() else "hub"
        if backend not in ("bridge", "hub"):
            raise NetError(f"backend must be auto, bridge or hub, got {backend!r}")
        self.hosts, self.impaired = list(hosts), set(impaired)
        self.loss, self.delay, self.backend, self.seed = float(loss), float(delay), backend, seed
        self.prefix = f"etcc-{os.getpid()}-{next(_counter)}"
        self.sw = f"{self.prefix}-sw"
        self.ns = {h: f"{self.prefix}-{i}" for i, h in enumerate(hosts)}
        self.addr = {h: f"{SUBNET}.{i + 1}" for i, h in enumerate(hosts)}
        self.workdir = Path(workdir) if workdir else None
        self.hub: subprocess.Popen | None = None
        self.stats_file: Path | None = None
        self._made: list[str] = []
        _LIVE.add(self)
        try:
            self._build()
        except BaseException:
            self.close()
            raise

    # ---- build -------------------------------------------------------------------------------
    def _add_ns(self, name: str) -> None:
        _run(["ip", "netns", "add", name])
        self._made.append(name)
        _run(["ip", "-n", name, "link", "set", "lo", "up"])

    def _build(self) -> None:
        self._add_ns(self.sw)
        if self.backend == "bridge":
            _run(["ip", "-n", self.sw, "link", "add", "br0", "type", "bridge"])
            _run(["ip", "-n", self.sw, "link", "set", "br0", "type", "bridge",
                  "mcast_snooping", "0"], check=False)
            _run(["ip", "-n", self.sw, "link", "set", "br0", "up"])
        for i, h in enumerate(self.hosts):
            ns = self.ns[h]
            self._add_ns(ns)
            # both ends created straight in their namespaces: nothing appears in the root one
            _run(["ip", "link", "add", "eth0", "netns", ns, "type", "veth", "peer", "name", f"p{i}",
                  "netns", self.sw])
            _run(["ip", "-n", ns, "addr", "add", f"{self.addr[h]}/24", "dev", "eth0"])
            _run(["ip", "-n", ns, "link", "set", "eth0", "up"])
            _run(["ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", "eth0"])
            if self.backend == "bridge":
                _run(["ip", "-n", self.sw, "link", "set", f"p{i}", "master", "br0"])
            _run(["ip", "-n", self.sw, "link", "set", f"p{i}", "up"])
            if (self.backend == "bridge" and h in self.impaired
                    and (self.loss > 0 or self.delay > 0)):
                _run(["ip", "netns", "exec", ns, "tc", "qdisc", "add", "dev", "eth0", "root",
                      "netem", "loss", f"{self.loss * 100:g}%", "delay", f"{self.delay * 1000:g}ms",
                      "limit", "100000"])
        if self.backend == "hub":
            self._start_hub()

    def _start_hub(self) -> None:
        d = self.workdir or Path(os.environ.get("TMPDIR", "/tmp"))
        d.mkdir(parents=True, exist_ok=True)
        self.stats_file = d / f"{self.prefix}-hub.json"
        ports = [f"p{i}{'*' if h in self.impaired else ''}" for i, h in enumerate(self.hosts)]
        argv = ["ip", "netns", "exec", self.sw, sys.executable, "-m", "etcc_tools.netns", "hub",
                "--loss", str(self.loss), "--delay", str(self.delay), "--seed", str(self.seed),
                "--stats", str(self.stats_file), *ports]
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join([str(Path(__file__).resolve().parents[1]),
                                             env.get("PYTHONPATH", "")])
        self.hub = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                    stderr=open(d / f"{self.prefix}-hub.log", "w"), env=env,
                                    start_new_session=True)
        end = time.monotonic() + 20
        while time.monotonic() < end and not self.stats_file.exists():
            if self.hub.poll() is not None:
                raise NetError(f"the hub exited ({self.hub.returncode}); "
                               f"see {d / (self.prefix + '-hub.log')}")
            time.sleep(0.05)
        if not self.stats_file.exists():
            raise NetError("the hub did not come up within 20 s")

    # ---- use -----------------------------------------------------------------------------------
    def wrap(self, host: str, argv: list[str]) -> list[str]:
        """argv run inside `host`'s namespace."""
        return ["ip", "netns", "exec", self.ns[host], *argv]

    @staticmethod
    def ros_env() -> dict:
        """ROS 2 settings for processes inside the namespaces: UDP only (Fast DDS would otherwise
        talk over shared memory, past the network), discovery over the subnet."""
        return {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET", "FASTDDS_BUILTIN_TRANSPORTS": "UDPv4"}

    def stats(self) -> dict:
        """Frames per switch port: {port: {rx, dropped, tx}} (hub), or the interfaces' counters
        (bridge: rx/tx packets of every host's eth0, and netem's drops)."""
        if self.backend == "hub":
            try:
                return json.loads(self.stats_file.read_text())
            except (OSError, ValueError):
                return {}
        out = {}
        for h, ns in self.ns.items():
            p = _run(["ip", "-n", ns, "-s", "-j", "link", "show", "eth0"], check=False)
            try:
                st = json.loads(p.stdout)[0]["stats64"]
                out[h] = {"rx": st["rx"]["packets"], "tx": st["tx"]["packets"]}
            except (ValueError, KeyError, IndexError):
                continue
            q = _run(["ip", "netns", "exec", ns, "tc", "-s", "-j", "qdisc", "show", "dev", "eth0"],
                     check=False)
            try:
                out[h]["dropped"] = sum(int(x.get("drops", 0)) for x in json.loads(q.stdout))
            except ValueError:
                pass
        return out

    def close(self) -> None:
        if self.hub is not None and self.hub.poll() is None:
            try:
                os.killpg(self.hub.pid, signal.SIGTERM)
                self.hub.wait(5)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                try:
                    os.killpg(self.hub.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
        for name in reversed(self._made):
            _run(["ip", "netns", "del", name], check=False)   # takes its veth ends with it
        self._made = []
        _LIVE.discard(self)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _counter_gen():
    i = 0
    while True:
        yield i
        i += 1


_counter = _counter_gen()


@atexit.register
def _close_all() -> None:
    for net in list(_LIVE):
        net.close()


# ------------------------------------------------------------------------------------------------
# the user-space hub
# ------------------------------------------------------------------------------------------------
def _zero_udp_checksum(frame: bytes) -> bytes:
    """A frame read from a veth may carry a UDP checksum left for the NIC to fill in (checksum
    offload); forwarded as raw bytes the receiver would reject it. IPv4 allows 0 = no checksum."""
    if len(frame) > 42 and frame[12:14] == b"\x08\x00" and frame[23] == 17 \
            and (frame[20] & 0x1F) == 0 and frame[21] == 0:
        off = 14 + (frame[14] & 0x0F) * 4 + 6
        return frame[:off] + b"\0\0" + frame[off + 2:]
    return frame


def hub_main(argv: list[str]) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="etcc_tools.netns hub")
    ap.add_argument("ports", nargs="+",
                    help="switch-end interfaces; a trailing * marks an impaired host")
    ap.add_argument("--loss", type=float, default=0.0)
    ap.add_argument("--delay", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--stats", required=True)
    ap.add_argument("--max-seconds", type=float, default=3600.0,
                    help="exit after this long (a bound)")
    a = ap.parse_args(argv)
    parent, t_start = os.getppid(), time.monotonic()
    rng = random.Random(a.seed)
    ports = []
    for spec in a.ports:
        name, imp = spec.rstrip("*"), spec.endswith("*")
        s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(0x0003))
        s.bind((name, 0))
        s.setblocking(False)
        ports.append({"name": name, "impaired": imp, "sock": s, "rx": 0, "dropped": 0, "tx": 0})
    by_fd = {p["sock"].fileno(): p for p in ports}
    macs: dict[bytes, dict] = {}
    queue: list = []          # (due, seq, frame, source port)
    seq = 0
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))

    def write_stats():
        tmp = a.stats + ".tmp"
        with open(tmp, "w") as fh:
            json.dump({p["name"]: {k: p[k] for k in ("impaired", "rx", "dropped", "tx")}
                       for p in ports}, fh)
        os.replace(tmp, a.stats)

    def forward(frame, src):
        dst = macs.get(frame[0:6]) if not frame[0] & 1 else None   # unicast to a known port
        for p in ([dst] if dst is not None else ports):
            if p is src:
                continue
            try:
                p["sock"].send(frame)
                p["tx"] += 1
            except OSError:
                pass

    write_stats()
    last_stats = time.monotonic()
    while not stop:
        now = time.monotonic()
        timeout = 0.2 if not queue else max(0.0, queue[0][0] - now)
        try:
            ready, _, _ = select.select(list(by_fd), [], [], min(timeout, 0.2))
        except InterruptedError:
            continue
        for fd in ready:
            p = by_fd[fd]
            for _ in range(64):
                try:
                    frame, addr = p["sock"].recvfrom(65535)
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    break
                if addr[2] == socket.PACKET_OUTGOING:
                    continue
                p["rx"] += 1
                macs[frame[6:12]] = p
                if p["impaired"] and a.loss > 0 and rng.random() < a.loss:
                    p["dropped"] += 1
                    continue
                frame = _zero_udp_checksum(frame)
                if p["impaired"] and a.delay > 0:
                    seq += 1
                    heapq.heappush(queue, (time.monotonic() + a.delay, seq, frame, p))
                else:
                    forward(frame, p)
        now = time.monotonic()
        while queue and queue[0][0] <= now:
            _due, _s, frame, src = heapq.heappop(queue)
            forward(frame, src)
        if now - last_stats > 1.0:
            write_stats()
            last_stats = now
            if os.getppid() != parent or now - t_start > a.max_seconds:
                break       # the process that made the network is gone, or the time bound passed
    write_stats()
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "hub":
        sys.exit(hub_main(sys.argv[2:]))
    print("usage: python -m etcc_tools.netns hub [--loss P] [--delay S] --stats FILE PORT...",
          file=sys.stderr)
    sys.exit(2)
