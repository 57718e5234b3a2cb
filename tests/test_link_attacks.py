"""Attacks on the link traffic, each on real processes (simulator + 5 agents in lockstep, a trained
policy that uses the consensus estimates), each against an unattacked run of the same seed
(issue 13, docs/security.md).

The attacker is a foreign rclpy node in its own context and thread, on the episode's ROS domain,
without the team's key. It writes on the pair topics:

- impersonation: for every request it sees, estimates with the partner's name in ``sender`` and
  c = 900 for the next steps, every round, ahead of the real ones;
- forged handshake: "closed, off" in the partner's name for the next steps;
- replay: every valid request it saw again, right after the sender's next message (an older
  request of the same step arrives after a newer one), and every estimate again;
- flood: 1 kHz of estimates on one pair topic, correct names and current step, garbage MAC.

Result unchanged means: the same success, and the final yaw error E within 0.5 deg of the
unattacked run. Why a tolerance at all: lockstep makes the run deterministic only as long as no
agent deadline (1 s in lockstep) binds; on a loaded 2-core machine one late estimate changes a c
and so a command. Measured: unattacked reruns of this seed agree to 0.0 deg (docs/security.md);
an attack that gets through moves E by tens of degrees (69.5 deg for impersonation before the
check, shared/notes), so 0.5 deg separates the two. Each test also checks that the agents counted
the attacker's messages as forged/replayed (they reached the agents) and took the real ones.
"""
from __future__ import annotations

import collections
import os
import random
import threading
import time

import pytest

from rostest_util import fresh_domain

pytestmark = [pytest.mark.ros, pytest.mark.slow]

ROBOTS = [f"tb3_{i}" for i in range(1, 4)]
SEED = 3
POLICY = "rotation_full"
E_TOL_DEG = 0.5


class Attacker:
    """A foreign node: publishes and listens on every pair topic of the team; `kind` picks the
    attack."""

    def __init__(self, kind: str, domain: int, flood_pair=("tb3_1", "tb3_2"), rate_hz=1000.0):
        import rclpy

        from etcc_agent import topics
        from etcc_agent.qos import profile
        from etcc_msgs.msg import AgentTelemetry, Estimate, LinkRequest
        self.kind, self.flood_pair, self.rate_hz = kind, flood_pair, rate_hz
        self.Estimate, self.LinkRequest = Estimate, LinkRequest
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain)
        self.node = rclpy.create_node("intruder", context=self.ctx)
        self.req_pub, self.est_pub = {}, {}
        self.sent = 0
        # (sender, receiver, step) -> valid requests
        self.seen_req = collections.defaultdict(list)
        self.tel = collections.defaultdict(dict)          # robot -> step -> telemetry
        self.newest_step = 0
        self.flood_times: list[float] = []
        # whatever ETCC_LINK_QOS the team runs: a reliable writer reaches reliable and
        # best-effort readers alike, a best-effort reader hears reliable and best-effort writers
        from rclpy.qos import ReliabilityPolicy
        send, listen = profile("link"), profile("link")
        send.reliability, listen.reliability = (ReliabilityPolicy.RELIABLE,
                                                ReliabilityPolicy.BEST_EFFORT)
        for i, a in enumerate(ROBOTS):
            for b in ROBOTS[i + 1:]:
                key = topics.pair_key(a, b)
                self.req_pub[key] = self.node.create_publisher(
                    LinkRequest, topics.pair_request(a, b), send)
                self.est_pub[key] = self.node.create_publisher(
                    Estimate, topics.pair_estimate(a, b), send)
                self.node.create_subscription(LinkRequest, topics.pair_request(a, b),
                                              self._on_request, listen)
                if kind == "replay":     # (the flood must not flood this node itself)
                    self.node.create_subscription(Estimate, topics.pair_estimate(a, b),
                                                  self._on_estimate, listen)
        for r in ROBOTS:
            self.node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                          lambda m: self.tel[m.robot].__setitem__(m.step, m),
                                          profile("telemetry"))
        self.ex = rclpy.executors.SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.own = set()           # ids of messages this node sent (not to react to its own)
        self.rng = random.Random(0)

    def start(self):
        self.thread.start()
        if self.kind == "flood":
            threading.Thread(target=self._flood, daemon=True).start()
        return self

    def close(self):
        self.stop.set()
        self.thread.join(timeout=10)
        self.node.destroy_node()
        import rclpy
        rclpy.shutdown(context=self.ctx)

    def _spin(self):
        while not self.stop.is_set():
            self.ex.spin_once(timeout_sec=0.01)

    def _pub(self, pub, m):
        m.header.frame_id = "intruder"      # (lets the handlers skip this node's own messages)
        pub.publish(m)
        self.sent += 1

    @staticmethod
    def _key(a, b):
        return "__".join(sorted((a, b)))

    def _on_request(self, m):
        if m.header.frame_id == "intruder":
            return
        self.newest_step = max(self.newest_step, m.step)
        key = self._key(m.sender, m.receiver)
        if self.kind == "impersonate":
            # the receiver of this request hears "its partner" say c = 900 for the next steps
            for step in (m.step + 1, m.step + 2):
                for rnd in range(5):
                    self._pub(self.est_pub[key],
                              self.Estimate(sender=m.sender, receiver=m.receiver, step=step,
                                            round=rnd, c=[900.0, 900.0, 900.0], n_assumed=5))
        elif self.kind == "handshake":
            for step in (m.step + 1, m.step + 2):
                self._pub(self.req_pub[key],
                          self.LinkRequest(sender=m.sender, receiver=m.receiver, step=step,
                                           on=False, ack=True))
        elif self.kind == "replay":
            seen = self.seen_req[(m.sender, m.receiver, m.step)]
            for old in seen[-2:]:      # older requests of the same step, after the newer one
                self._pub(self.req_pub[key], old)
            seen.append(m)
            for s in [s for s in self.seen_req if s[2] < m.step - 3]:
                del self.seen_req[s]

    def _on_estimate(self, m):
        if m.header.frame_id == "intruder":
            return
        if self.kind == "replay":
            self._pub(self.est_pub[self._key(m.sender, m.receiver)], m)

    def _flood(self):
        """1 kHz of estimates 'from' tb3_2 to tb3_1 (and back) for the current step: they pass the
        name and step checks, so every one costs the agents a MAC verification."""
        a, b = self.flood_pair
        pub = self.est_pub[self._key(a, b)]
        period = 1.0 / self.rate_hz
        nxt = time.monotonic()
        i = 0
        while not self.stop.is_set():
            i += 1
            snd, rcv = (b, a) if i % 2 else (a, b)
            m = self.Estimate(sender=snd, receiver=rcv, step=self.newest_step, round=i % 5,
                              c=[self.rng.uniform(-5, 5) for _ in range(3)], n_assumed=5,
                              key_epoch=1, mac=[self.rng.randrange(256) for _ in range(32)])
            self._pub(pub, m)
            self.flood_times.append(time.monotonic())
            nxt += period
            dt = nxt - time.monotonic()
            if dt > 0:
                time.sleep(dt)
            elif dt < -0.05:
                # fell behind (loaded machine): keep the rate, not the backlog
                nxt = time.monotonic()



def _episode(tmp_path, name, attack=None, agent_params=None):
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    domain = fresh_domain()
    cfg = EpisodeConfig(task="rotation", n_agents=len(ROBOTS), policy=POLICY, seed=SEED,
                        time_limit=500, domain_id=domain, agent_params=dict(agent_params or {}),
                        # the team as on robots (reliable link topics), where an intruder would
                        # be: a one-host best-effort team lets DDS drop part of a 1 kHz flood
                        # before the agents see it
                        link_qos="reliable",
                        # at most 2 x real time: the attacker must be matched with the team for
                        # most of the episode. Uncapped, a fast machine ran the 200 steps in 4 s
                        # and the attacker, discovering the team meanwhile, saw 36 of them (CI at
                        # 00f52dc: 650 forged estimates sent, 1000 wanted)
                        sim_params={"max_rate": 2.0})
    logs = tmp_path / name
    atk = Attacker(attack, domain).start() if attack else None
    t0 = time.monotonic()
    try:
        rc, summaries = EpisodeRun(cfg, log_dir=logs, out=open(os.devnull, "w")).run()
    finally:
        if atk:
            atk.close()
    wall = time.monotonic() - t0
    assert rc == 0 and summaries, f"episode {name} failed, logs in {logs}"
    return summaries[-1], atk, wall, logs


@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    s, atk, wall, logs = _episode(tmp_path_factory.mktemp("base"), "baseline", "listen")
    s["totals"] = _totals(atk)
    print(f"baseline: E {s['error_yaw_deg']:.3f} deg, success {s['success']}, "
          f"agents: {dict(s['totals'])}, {wall:.0f} s wall")
    return s


def _same_result(base, s, what):
    assert s["steps"] == base["steps"] == 200
    assert s["success"] == base["success"], \
        f"{what}: success {s['success']} vs {base['success']} unattacked"
    assert abs(s["error_yaw_deg"] - base["error_yaw_deg"]) <= E_TOL_DEG, (
        f"{what}: E {s['error_yaw_deg']:.2f} deg vs {base['error_yaw_deg']:.2f} deg unattacked")
    assert not s.get("agents_dropped"), \
        f"{what}: the simulator went on without {s.get('agents_dropped')}"


def _totals(atk):
    t = collections.Counter()
    for per in atk.tel.values():
        for m in per.values():
            t["forged"] += m.forged_dropped
            t["replays"] += m.replays_dropped
            t["received"] += m.messages_received
            t["sent"] += m.messages_sent
            t["steps"] += 1
    return t


def test_baseline_uses_the_links(baseline):
    """The unattacked run succeeds, with estimates exchanged and nothing refused."""
    t = baseline["totals"]
    assert baseline["success"] and baseline["steps"] == 200
    assert t["received"] > 1000 and t["forged"] == t["replays"] == 0, dict(t)


def test_impersonation_changes_nothing(tmp_path, baseline):
    s, atk, wall, logs = _episode(tmp_path, "impersonate", "impersonate")
    t = _totals(atk)
    print(f"impersonation: E {s['error_yaw_deg']:.3f} deg; attacker sent {atk.sent}; "
          f"agents: {dict(t)}; {wall:.0f} s")
    assert atk.sent > 1000 and t["forged"] > 0.5 * atk.sent, \
        "the forged estimates did not reach the agents"
    _same_result(baseline, s, "impersonation")


def test_forged_closed_off_handshake_changes_nothing(tmp_path, baseline):
    s, atk, wall, logs = _episode(tmp_path, "handshake", "handshake")
    t = _totals(atk)
    print(f"forged handshake: E {s['error_yaw_deg']:.3f} deg; attacker sent {atk.sent}; "
          f"agents: {dict(t)}; {wall:.0f} s")
    assert atk.sent > 500 and t["forged"] > 0.5 * atk.sent
    _same_result(baseline, s, "forged handshake")


def _per_step(t) -> float:
    """Real estimates used per recorded control step: the episodes' telemetry covers 198-203
    steps depending on when the recording stops (seen: 198 vs 201), so totals alone would call
    three missing end steps 'lost'."""
    return t["received"] / max(1, t["steps"])


def test_replay_of_valid_messages_changes_nothing(tmp_path, baseline):
    s, atk, wall, logs = _episode(tmp_path, "replay", "replay")
    t = _totals(atk)
    print(f"replay: E {s['error_yaw_deg']:.3f} deg; attacker sent {atk.sent}; agents: {dict(t)}; "
          f"{wall:.0f} s")
    assert atk.sent > 1000 and t["replays"] > 0.5 * atk.sent and t["forged"] == 0
    # without the window, replayed requests reset handshakes: links one-sided, estimates unused
    # (mutation check: 1882 of 2910 used, 383 s wall), even where E happens to stay close
    assert _per_step(t) >= 0.99 * _per_step(baseline["totals"]), (dict(t), dict(baseline["totals"]))
    _same_result(baseline, s, "replay")


def test_flood_at_1khz_changes_nothing_and_real_estimates_arrive(tmp_path, baseline):
    s, atk, wall, logs = _episode(tmp_path, "flood", "flood")
    t = _totals(atk)
    ft = atk.flood_times
    rate = (len(ft) - 1) / (ft[-1] - ft[0]) if len(ft) > 1 else 0.0
    print(f"flood: E {s['error_yaw_deg']:.3f} deg; {len(ft)} flood messages at {rate:.0f}/s; "
          f"agents: {dict(t)}; {wall:.0f} s wall")
    # ~1 kHz asked; a loaded 2-core machine delivered 889-976 msg/s (the attacker is one python)
    assert rate >= 800, f"the flood ran at {rate:.0f} msg/s only"
    # half of it to each end
    assert t["forged"] > 0.5 * len(ft) / 2, "the flood did not reach the agents"
    # the real estimates: used in their rounds as often as without the flood (1 % margin: a
    # deadline that binds on a loaded machine)
    b = baseline["totals"]
    assert _per_step(t) >= 0.99 * _per_step(b), \
        f"real estimates lost under the flood: {dict(t)} vs {dict(b)}"
    _same_result(baseline, s, "flood")
