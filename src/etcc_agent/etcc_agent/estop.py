"""The e-stop a person can send at once: `estop_node` (long-lived, started by every launch file) and
`./etcc estop on|off|status` (talks to it over a local socket).

Why a node: a publisher made when the e-stop is needed is matched by the agents only after DDS
discovery (0.75-0.94 s measured on a 2-core machine); `estop_node` creates its /etcc/estop
publisher at start-up, so by the time a person needs it every agent has long matched it, and the
latched message goes out on a known connection (tens of ms). It publishes nothing until told, so
starting (or restarting) it never releases an e-stop that is engaged.

The command channel is a unix stream socket, `socket_path()`: `$ETCC_ESTOP_SOCKET`, else
`/tmp/etcc-<uid>/estop-d<ROS_DOMAIN_ID>.sock` (the folder is private to the user, mode 0700; one
per ROS domain, so parallel test runs on other domains do not meet). Requests are one line,
`on`, `off` or `status`; the answer is one line, `ok engaged|released|unset subscribers=N`. The
node publishes from the socket thread at once (rclpy publishers may be used from any thread).

Without a running estop_node, `./etcc estop` falls back to a fresh publisher of its own: it waits
(up to `--wait` s) for the subscribers to match, publishes, waits for them to acknowledge, and
says how long that took. Exit status: 0 delivered, 1 nothing reached, 2 bad usage.

    ros2 run etcc_agent estop_node            # or the `estop` process of a launch YAML
    ./etcc estop on                           # every agent and cmd_watchdog: zero cmd_vel, held
    ./etcc estop off                          # released
"""
from __future__ import annotations

import argparse
import os
import socket
import sys
import threading
import time
from pathlib import Path

REQUESTS = ("on", "off", "status")


def socket_path(domain: str | int | None = None) -> Path:
    env = os.environ.get("ETCC_ESTOP_SOCKET")
    if env:
        return Path(env)
    d = os.environ.get("ROS_DOMAIN_ID", "0") if domain is None else domain
    return Path("/tmp") / f"etcc-{os.getuid()}" / f"estop-d{str(d).strip() or '0'}.sock"


def request(what: str, path: Path | None = None, timeout: float = 2.0) -> str:
    """Send one request to a running estop_node; its one-line answer. OSError when none listens."""
    path = Path(path or socket_path())
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
        s.settimeout(timeout)
        s.connect(str(path))
        s.sendall(what.encode() + b"\n")
        buf = b""
        while not buf.endswith(b"\n"):
            chunk = s.recv(256)
            if not chunk:
                break
            buf += chunk
    return buf.decode(errors="replace").strip()


# ---------------------------------------------------------------------------------------- node
def _node_main(argv=None) -> int:
    from rclpy.node import Node
    from std_msgs.msg import Bool

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_agent.rosnode import check_parameters, run_node

    class EstopNode(Node):
        def __init__(self, **kw):
            super().__init__("etcc_estop", **kw)
            p = self.declare_parameter("socket", "").value
            self.path = Path(p) if p else socket_path()
            self.pub = self.create_publisher(Bool, topics.ESTOP, profile("latched"))
            self.state: bool | None = None
            self.lock = threading.Lock()
            self.sock = self._listen()
            self.stopping = False
            self.thread = threading.Thread(target=self._serve, daemon=True)
            self.thread.start()
            check_parameters(self, "estop_node")
            self.get_logger().info(f"e-stop ready: `./etcc estop on|off` (socket {self.path}); "
                                   "publishes /etcc/estop only when told")

        def _listen(self) -> socket.socket:
            d = self.path.parent
            d.mkdir(mode=0o700, parents=True, exist_ok=True)
            if d.stat().st_uid != os.getuid():
                raise ValueError(f"{d} belongs to another user: refusing to put the e-stop "
                                 "socket there")
            if self.path.exists():
                try:
                    request("status", self.path, timeout=0.5)
                except OSError:
                    self.path.unlink()          # left behind by a killed node
                else:
                    raise ValueError(f"another estop_node already serves {self.path} "
                                     "(this ROS domain); "
                                     "set -p socket:=PATH or ETCC_ESTOP_SOCKET for a second one")
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            s.bind(str(self.path))
            os.chmod(self.path, 0o600)
            s.listen(8)
            s.settimeout(0.2)
            return s

        def set(self, on: bool) -> None:
            with self.lock:
                self.pub.publish(Bool(data=on))
                if on != self.state:
                    self.get_logger().warning(f"e-stop {'ENGAGED' if on else 'released'} "
                                              f"({self.pub.get_subscription_count()} subscribers)")
                self.state = on

        def answer(self, line: str) -> str:
            what = line.strip().lower()
            if what not in REQUESTS:
                return f"error unknown request {what[:40]!r} (on, off, status)"
            if what != "status":
                self.set(what == "on")
            st = {None: "unset", True: "engaged", False: "released"}[self.state]
            return f"ok {st} subscribers={self.pub.get_subscription_count()}"

        def _serve(self) -> None:
            while not self.stopping:
                try:
                    conn, _ = self.sock.accept()
                except socket.timeout:
                    continue
                except OSError:
                    return
                with conn:
                    try:
                        conn.settimeout(1.0)
                        buf = b""
                        while b"\n" not in buf and len(buf) < 256:
                            chunk = conn.recv(256)
                            if not chunk:
                                break
                            buf += chunk
                        conn.sendall((self.answer(buf.decode(errors="replace")) + "\n").encode())
                    except Exception as e:  # noqa: BLE001 - one bad client must not end the server
                        self.get_logger().warning(f"e-stop request failed: {e}")

        def close(self) -> None:
            self.stopping = True
            try:
                self.sock.close()
                self.path.unlink()
            except OSError:
                pass

    return run_node("estop_node", EstopNode, (ValueError, OSError), cleanup=lambda n: n.close(),
                    argv=argv)


def node_main(argv=None) -> int:
    return _node_main(argv)


# ---------------------------------------------------------------------------------------- CLI
def _fallback(on: bool, wait: float) -> int:
    """No estop_node: publish from a fresh publisher (slow: DDS discovery first)."""
    import rclpy
    from std_msgs.msg import Bool

    from etcc_agent import topics
    from etcc_agent.qos import profile

    t0 = time.monotonic()
    rclpy.init(args=[])
    try:
        node = rclpy.create_node("etcc_estop_cli")
        pub = node.create_publisher(Bool, topics.ESTOP, profile("latched"))
        # discovery has no bound (one agent was seen matched only after 2.5 s): publish as soon as
        # a subscriber matches and again whenever a new one does, for the whole `wait`; the
        # sample is latched, so it also reaches a subscriber that matches in between
        n, first = 0, None
        while time.monotonic() - t0 < wait:
            c = pub.get_subscription_count()
            if c > n:
                n = c
                pub.publish(Bool(data=on))
                first = first or time.monotonic() - t0
            rclpy.spin_once(node, timeout_sec=0.02)
        acked = n > 0 and pub.wait_for_all_acked(rclpy.duration.Duration(seconds=2.0))
        took = f"first after {first:.2f} s (DDS discovery)" if first else "to no one"
        print(f"etcc estop: no estop_node on {socket_path()}: published {'on' if on else 'off'} "
              f"from a fresh publisher, {took}; {n} subscriber(s) within {wait:.1f} s"
              + ("" if acked else ", not all acknowledged"), file=sys.stderr)
        node.destroy_node()
        return 0 if n else 1
    finally:
        rclpy.try_shutdown()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc estop", description="engage (on) or release (off) "
                                 "the e-stop of every agent on this ROS domain; status: the "
                                 "current state")
    ap.add_argument("what", nargs="?", default="status", help="on | off | status (default)")
    ap.add_argument("--socket", help=f"the estop_node's socket (default {socket_path()})")
    ap.add_argument("--wait", type=float, default=3.0,
                    help="without an estop_node: seconds to wait for subscribers (default 3)")
    a = ap.parse_args(argv)
    what = a.what.lower()
    if what not in REQUESTS:
        print(f"etcc estop: {a.what!r}: say on, off or status", file=sys.stderr)
        return 2
    t0 = time.monotonic()
    try:
        ans = request(what, Path(a.socket) if a.socket else None)
    except OSError as e:
        if what == "status":
            print(f"etcc estop: no estop_node on {a.socket or socket_path()} "
                  f"({e.strerror or e})", file=sys.stderr)
            return 1
        return _fallback(what == "on", a.wait)
    print(f"etcc estop: {ans} ({(time.monotonic() - t0) * 1000:.0f} ms)")
    return 0 if ans.startswith("ok") else 1


if __name__ == "__main__":
    sys.exit(main())
