"""The distributed side of the trigger and of consensus: what ONE agent does over the network.

The vectorised core (trigger.links, consensus.step_matrix) computes a whole team at once, as the
trainer does. A robot only has its own view, so this module holds the per-agent state machines the
agent node drives, free of ROS so they can be tested with simulated message loss and delay:

* ``Handshake``: for control step k, agent i makes gamma_ij symmetric with every peer j by
  exchanging ``LinkRequest(step, on, ack)`` messages (paper Eq. 7, ``gamma_ij <- 1 if
  gamma_ji = 1``). Agent i sends to each of its K nearest, and answers anyone who wrote to it:

      on  = (i wants j: alpha_i >= 0 and j in N_i)  or  (j's request said on)
      ack = i has heard from j for this step

  i takes the link as *live* once its own ``on`` is true and it has received ``on=True, ack=True``
  from j. Both ends therefore know the link is live only after each has seen the other's request:
  a link is never live at one end alone unless the closing message is lost or too late, which the
  estimate rule below absorbs. An agent that has closed its handshake (in its rounds or done)
  answers a late request that has not heard from it (``ack=False``, "on" or "off") with
  ``on=False, ack=True``: "closed, off", which ends the asker's wait (ControlStep.on_request).
  A peer not heard from before the handshake deadline is off for the step; a peer that stayed
  silent for several steps (its agent died, its robot is still tracked) is `quiet`: the handshake
  no longer waits for it, but answers it as soon as it speaks again. Random scheme: both ends draw
  the same coin from ``(seed, step, pair)``. The agent (core.control_step) sends "on, ack" as
  round 0's estimate where the scheme has rounds: ``receive`` is then fed ``(on=True, ack=True)``
  for it, and ignores a later "not heard you" from a peer whose ack it took (an older message,
  overtaken on the other topic).

* ``RoundBuffer``: estimates for consensus round r of step k. A live peer's estimate is used in
  round r only if it arrives before that round's deadline; a late or missing estimate means *that
  link sits this round out* (no term, as for an off link: docs/method.md "missing c_j"). Estimates
  for an old step or round, from a robot that is not live this step, or with non-finite values are
  dropped and counted, never used.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field

import numpy as np

from etcc_agent.core import consensus
from etcc_agent.core.trigger import check_scheme


def random_coin(seed: int, step: int, a: str, b: str) -> bool:
    """The same fair coin at both ends of link {a, b} for a step (scheme 'random': keep link?)."""
    lo, hi = sorted((a, b))
    h = hashlib.blake2b(f"{seed}/{step}/{lo}/{hi}".encode(), digest_size=8).digest()
    return int.from_bytes(h, "little") & 1 == 1


def wants_link(scheme: str, alpha_prev: float | None) -> bool:
    """Agent i's own link decision for its K nearest, before symmetrisation (paper Eq. 6).

    ours/etc: alpha from the previous control period >= 0 (no alpha yet: on, so that the first
    period estimates); full/random: always; nocom: never.
    """
    check_scheme(scheme)
    if scheme == "nocom":
        return False
    if scheme in ("full", "random"):
        return True
    return alpha_prev is None or (math.isfinite(alpha_prev) and alpha_prev >= 0.0)


def k_nearest(me_pos, others: dict, K: int) -> list[str]:
    """The K robots of ``others`` (name -> position [2]) nearest to ``me_pos``; ties by name."""
    names = sorted(others)
    if not names or K <= 0:
        return []
    d = np.array([math.hypot(others[j][0] - me_pos[0], others[j][1] - me_pos[1]) for j in names])
    order = np.lexsort((np.arange(len(names)), d))[: min(K, len(names))]
    return [names[i] for i in order]


@dataclass
class PeerState:
    in_my_group: bool = False      # peer is among my K nearest
    want: bool = False             # my own decision for this peer
    heard: bool = False            # I received a request from the peer for this step
    peer_on: bool = False
    peer_ack: bool = False
    last_sent: tuple | None = None  # (on, ack) last sent, to send again only on change
    quiet: bool = False            # silent in recent steps: do not wait for it (still answer it)

    @property
    def on(self) -> bool:
        return self.want or self.peer_on

    @property
    def live(self) -> bool:
        return self.on and self.peer_on and self.peer_ack

    @property
    def resolved(self) -> bool:
        """Nothing more to wait for from this peer."""
        if not self.heard:
            return self.quiet
        if not self.on:
            return True            # both said off
        if self.peer_ack and not self.peer_on:
            return True            # it heard my "on" and still says off: it closed the step
        return self.live


class Handshake:
    """Link handshake of one agent for one control step."""

    def __init__(self, me: str, step: int, group: list[str], scheme: str,
                 alpha_prev: float | None, seed: int = 0, quiet: frozenset | set = frozenset()):
        self.me, self.step, self.scheme, self.seed = me, step, scheme, seed
        want = wants_link(scheme, alpha_prev)
        self.peers: dict[str, PeerState] = {}
        for j in group:
            if j == me:
                continue
            keep = want and (scheme != "random" or random_coin(seed, step, me, j))
            self.peers[j] = PeerState(in_my_group=True, want=keep, quiet=j in quiet)
        self.dropped = 0

    def outgoing(self) -> list[tuple[str, bool, bool]]:
        """Requests to send now: (peer, on, ack) for each peer whose state changed."""
        out = []
        for j, p in self.peers.items():
            msg = (p.on, p.heard)
            if p.last_sent != msg:
                p.last_sent = msg
                out.append((j, msg[0], msg[1]))
        return out

    def receive(self, sender: str, receiver: str, step: int, on: bool, ack: bool) -> bool:
        """Take a request; False (and counted) when it is not for this agent and step."""
        if receiver != self.me or sender == self.me or step != self.step:
            self.dropped += 1
            return False
        p = self.peers.get(sender)
        if p is None:  # a robot that has me among its K nearest but not vice versa
            p = self.peers[sender] = PeerState(in_my_group=False, want=False)
        if p.peer_ack and not ack:
            # older than an answer already taken: a peer sends "not heard you" only before it
            # heard me, and its answer can overtake it (an estimate that acks, another topic)
            return True
        p.heard = True
        # the random scheme keeps only links whose coin both ends drew as heads
        p.peer_on = bool(on) and (self.scheme != "random"
                                  or random_coin(self.seed, step, self.me, sender))
        p.peer_ack = bool(ack)
        return True

    @property
    def done(self) -> bool:
        return all(p.resolved for p in self.peers.values())

    def live(self) -> list[str]:
        return sorted(j for j, p in self.peers.items() if p.live)

    def group(self) -> list[str]:
        return [j for j, p in self.peers.items() if p.in_my_group]


@dataclass
class RoundBuffer:
    """Estimates received for one control step, keyed by round; see the module docstring."""

    me: str
    step: int
    live: list[str]
    rounds: int
    received: dict[int, dict[str, np.ndarray]] = field(default_factory=dict)
    dropped: dict[str, int] = field(default_factory=lambda: {"stale": 0, "not_live": 0,
                                                             "invalid": 0, "duplicate": 0})
    current_round: int = 0

    def receive(self, sender: str, receiver: str, step: int, rnd: int, c) -> bool:
        if receiver != self.me:
            return False
        if step != self.step or rnd < self.current_round or rnd >= self.rounds:
            self.dropped["stale"] += 1
            return False
        if sender not in self.live:
            self.dropped["not_live"] += 1
            return False
        try:                       # plain floats: numpy's checks cost more on 3 values
            vals = [float(x) for x in c]
        except (TypeError, ValueError):
            vals = []
        if len(vals) != 3 or not all(math.isfinite(v) for v in vals):
            self.dropped["invalid"] += 1
            return False
        c = np.array(vals)
        slot = self.received.setdefault(int(rnd), {})
        if sender in slot:
            self.dropped["duplicate"] += 1
            return False
        slot[sender] = c
        return True

    def complete(self, rnd: int) -> bool:
        return len(self.received.get(rnd, {})) == len(self.live)

    def drop_link(self, peer: str) -> bool:
        """The peer closed its handshake without this link (its "closed, off" came after mine
        went live): off here too for the rest of the step, its estimates of the rounds not yet
        closed unused, so that gamma_ij = gamma_ji. False when it was not live."""
        if peer not in self.live:
            return False
        self.live = [j for j in self.live if j != peer]
        for r, slot in self.received.items():
            if r >= self.current_round:
                slot.pop(peer, None)
        return True

    def close_round(self, c_i, gain: float, missing: str = "skip", n_group: int = 0):
        """Apply round ``current_round`` with what arrived (``consensus.step_agent`` with the
        consensus gain ``gain``, the task's ``control.k``); returns (new c_i, senders used)."""
        got = self.received.get(self.current_round, {})
        senders = sorted(got)
        n_missing = 0
        if missing == "zero":
            n_missing = max(0, n_group - len(senders))
        c_new = consensus.step_agent(c_i, [got[s] for s in senders], gain, n_missing=n_missing)
        self.current_round += 1
        return c_new, senders
