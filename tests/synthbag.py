"""Synthetic etcc bags with answers known by hand (for test_analyze / test_bag), ROS-free.

Messages are built as rosbags objects from the definitions etcc_tools.bag finds (the .msg files
of the workspace or src/etcc_msgs), serialised to CDR and written with BagWriter.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from etcc_tools.bag import BagWriter, MessageDefinitions

S = 1_000_000_000  # ns per second
POSE = "geometry_msgs/msg/PoseStamped"
WRENCH = "geometry_msgs/msg/WrenchStamped"
TELEMETRY = "etcc_msgs/msg/AgentTelemetry"
ESTIMATE = "etcc_msgs/msg/Estimate"
TWIST = "geometry_msgs/msg/Twist"


_NP = {"bool": np.bool_, "byte": np.uint8, "char": np.uint8, "octet": np.uint8,
       "float32": np.float32, "float64": np.float64, "int8": np.int8, "uint8": np.uint8,
       "int16": np.int16, "uint16": np.uint16, "int32": np.int32, "uint32": np.uint32,
       "int64": np.int64, "uint64": np.uint64}


def default_message(store, typename: str, **values):
    """A rosbags message of ``typename`` with every field at its default, then ``values`` (names
    the definition does not have are ignored, so builders survive added or removed fields)."""
    from rosbags.interfaces import Nodetype

    def base_default(name):
        return "" if name in ("string", "wstring") else (False if name == "bool" else
                                                         _NP[name](0).item())

    def value(desc):
        kind, args = desc
        if kind == Nodetype.BASE:
            return base_default(args[0])
        if kind == Nodetype.NAME:
            return default_message(store, args)
        (sub_kind, sub), n = args
        if kind == Nodetype.SEQUENCE:
            n = 0
        if sub_kind == Nodetype.BASE and sub[0] in _NP:
            return np.zeros(n, dtype=_NP[sub[0]])
        if sub_kind == Nodetype.BASE:
            return [base_default(sub[0])] * n
        return [default_message(store, sub) for _ in range(n)]

    fields = dict(store.fielddefs[typename][1])
    kw = {f: value(d) for f, d in fields.items()}
    kw.update({k: v for k, v in values.items() if k in fields})
    return store.types[typename](**kw)


class Factory:
    """Builds and serialises messages; ``writer.put(topic, type, t_ns, msg)`` writes one."""

    def __init__(self, defs: MessageDefinitions | None = None):
        self.d = defs or MessageDefinitions()
        self.Time = self.d.new("builtin_interfaces/msg/Time")
        self.Header = self.d.new("std_msgs/msg/Header")

    def header(self, t_ns: int, frame="world"):
        return self.Header(stamp=self.Time(sec=t_ns // S, nanosec=t_ns % S), frame_id=frame)

    def pose(self, t_ns, x, y, yaw):
        P = self.d.new(POSE)
        Pose, Point, Q = (self.d.new(f"geometry_msgs/msg/{n}")
                          for n in ("Pose", "Point", "Quaternion"))
        return P(header=self.header(t_ns), pose=Pose(position=Point(x=float(x), y=float(y), z=0.0),
                 orientation=Q(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))))

    def wrench(self, t_ns, fx, fy, tz):
        W, Wr, V = (self.d.new(f"geometry_msgs/msg/{n}")
                    for n in ("WrenchStamped", "Wrench", "Vector3"))
        return W(header=self.header(t_ns), wrench=Wr(force=V(x=float(fx), y=float(fy), z=0.0),
                                                     torque=V(x=0.0, y=0.0, z=float(tz))))

    def telemetry(self, t_ns, robot, step, scheme, neighbors, gamma, c, c_reset, n, sent=0,
                  received=0, controller="scripted", error=(0.0, 0.0, 0.0), task="", dT=0.0,
                  dt=0.0):
        self.d.new(TELEMETRY)
        k = len(neighbors)
        return default_message(
            self.d.store, TELEMETRY, header=self.header(t_ns), robot=robot, step=step, status=0,
            controller=controller, scheme=scheme, n_assumed=n, alpha=0.5,
            neighbors=list(neighbors), requested=np.array(gamma, dtype=bool),
            gamma=np.array(gamma, dtype=bool), rounds_exchanged=np.zeros(k, dtype=np.uint16),
            messages_sent=sent, messages_received=received, c_reset=np.array(c_reset, float),
            c=np.array(c, float), error=np.array(error, float), compute_time=0.001,
            # fields of newer AgentTelemetry definitions (ignored by older ones)
            task=task, control_period=float(dT), consensus_period=float(dt), k_nearest=k,
            n_nearest=k, gain=0.2, tracked=list(neighbors))

    def estimate(self, t_ns, sender, receiver, step, rnd, c, n):
        self.d.new(ESTIMATE)
        return default_message(   # fields added later (key_epoch, mac) at their defaults
            self.d.store, ESTIMATE, header=self.header(t_ns), sender=sender, receiver=receiver,
            step=step, round=rnd, c=np.array(c, float), n_assumed=n)

    def ser(self, msg, typ) -> bytes:
        return self.d.serialize(msg, typ)


class SynthWriter:
    def __init__(self, path, custom=None, factory=None):
        self.f = factory or Factory()
        self.w = BagWriter(path, custom_data=custom, definitions=self.f.d)
        self.w.open()

    def put(self, topic, typ, t_ns, msg):
        self.w.add_topic(topic, typ)
        self.w.write(topic, int(t_ns), self.f.ser(msg, typ))

    def close(self):
        self.w.close()


def pair(a, b):
    a, b = sorted((a, b))
    return f"/etcc/pair/{a}__{b}/estimate"


# ------------------------------------------------------------------------------------------------
# the rotation run (known answers in ROTATION_EXPECTED)
# ------------------------------------------------------------------------------------------------
ROBOTS3 = ["tb3_1", "tb3_2", "tb3_3"]
#: undirected live links per step (steps 0..9)
ROT_LINKS = ([{("tb3_1", "tb3_2"), ("tb3_2", "tb3_3")}] * 3 + [{("tb3_1", "tb3_2")}] * 2
             + [set()] * 5)
#: payload yaw at pose j (poses at 10.02 s + j * 0.1 s); the state after step k is pose j = k + 1
ROT_YAW = [1.0, 0.8, 0.6, 0.4, 0.1, 0.3, 0.1, 0.05, 0.12, 0.05, 0.02, 0.5, 0.5]

ROTATION_EXPECTED = dict(
    E=0.02,                       # yaw error after the last step (poses after the end ignored)
    P=0.6,                        # inside 10 deg from sample k = 5 on: dT + 5 dT
    C_messages=80,                # 16 directed live links x 5 rounds
    C_paper=80.0,                 # Eq. (com): 16 x dT/dt = 16 x 5
    R_c=(3 / 5 + 3 / 5 + 3 / 3) / 3,  # beta = 1 at steps 0..2; b = 5, 5, 3
    success=True,
    steps=10,
)


def _force(i: int, k: int) -> np.ndarray:
    return np.array([(i + 1) * (1 + 0.1 * k), -0.5 * (i + 1), 0.1 * (i + 1) + 0.01 * k])


def write_rotation(path, custom=None, extra=True) -> Path:
    """3 agents, scheme ours, dT = 0.1, dt = 0.02 (5 rounds), 10 steps; see ROTATION_EXPECTED."""
    w = SynthWriter(path, custom if custom is not None else {"etcc.task": "rotation"})
    f = w.f
    t0 = 10 * S
    dT = S // 10
    w.put("/etcc/goal", POSE, t0 - S // 2, f.pose(t0 - S // 2, 2.0, 2.0, 0.0))
    for j, yaw in enumerate(ROT_YAW):
        t = t0 + j * dT + 20_000_000
        w.put("/mocap/payload/pose", POSE, t, f.pose(t, 2.0, 2.0, yaw))
        for i, r in enumerate(ROBOTS3):
            w.put(f"/mocap/{r}/pose", POSE, t + 1000, f.pose(t, 1.3 + 0.1 * i, 1.0 + 0.9 * i, 0.0))
    for k, links in enumerate(ROT_LINKS):
        tk = t0 + k * dT + 50_000_000
        true = sum(_force(i, k) for i in range(3))
        for i, r in enumerate(ROBOTS3):
            tw = tk - 20_000_000
            fi = _force(i, k)
            w.put(f"/{r}/contact_wrench", WRENCH, tw, f.wrench(tw, *fi))
        # estimates: every directed live link, 5 rounds, sent before the step's telemetry
        for (a, b) in sorted(links):
            for rnd in range(5):
                for s_, r_ in ((a, b), (b, a)):
                    te = tk - 40_000_000 + rnd * 1_000_000
                    w.put(pair(a, b), ESTIMATE, te, f.estimate(te, s_, r_, k, rnd, [1, 2, 3], 3))
        for i, r in enumerate(ROBOTS3):
            others = [x for x in ROBOTS3 if x != r]
            gam = [tuple(sorted((r, o))) in links for o in others]
            c = true / 3 if r == "tb3_1" else _force(i, k)  # tb3_1 exact, others no consensus
            w.put(f"/{r}/etcc/telemetry", TELEMETRY, tk + i * 1000,
                  f.telemetry(tk, r, k, "ours", others, gam, c, _force(i, k), 3,
                              sent=5 * sum(gam), received=5 * sum(gam),
                              controller="policies/ours_n5"))
        if extra:
            w.put("/tb3_1/cmd_vel", TWIST, tk + 5000, f.d.new(TWIST)(
                linear=f.d.new("geometry_msgs/msg/Vector3")(x=0.1, y=0.0, z=0.0),
                angular=f.d.new("geometry_msgs/msg/Vector3")(x=0.0, y=0.0, z=0.2)))
    w.close()
    return Path(path)


# ------------------------------------------------------------------------------------------------
# the transport run
# ------------------------------------------------------------------------------------------------
ROBOTS2 = ["tb3_1", "tb3_2"]
TR_LINKS = [True, True, True, False, False, False]
#: payload position after step k (pose j = k + 1); goal (3.0, 2.5)
TR_POS = [(2.0, 2.0), (2.3, 2.1), (2.6, 2.3), (2.85, 2.45), (2.95, 2.5), (2.8, 2.4), (2.95, 2.5),
          (2.95, 2.5)]
TRANSPORT_EXPECTED = dict(
    E=0.05,                  # |(2.95, 2.5) - (3.0, 2.5)|
    success=True,            # within 0.1 m
    C_messages=6,            # scheme etc: one round per live directed link: 3 steps x 2
    C_paper=12.0,            # Eq. (com) counts dT/dt = 2 rounds
    C_expected=6,
    R_c=1.0,                 # connected whenever any agent communicates
    # inside 0.1 m at k = 3, out at k = 4 (0.22 m), inside from k = 5: dT + 5 dT
    P_position=0.6,
)


def write_transport(path, controller="policies/transport_etc_n2", extra_steps=0, **tel) -> Path:
    """2 agents, scheme etc; ``tel``: extra telemetry fields (task, dT, dt). ``extra_steps``
    linked steps follow with telemetry and estimates: the first has the last pose after it, the
    next ones have none (the agents' reaction to the final frame, never applied)."""
    w = SynthWriter(path, {})
    f = w.f
    t0 = 20 * S
    dT = S // 10
    w.put("/etcc/goal", POSE, t0 - S, f.pose(t0 - S, 3.0, 2.5, 1.234))
    for j, (x, y) in enumerate(TR_POS):
        t = t0 + j * dT + 20_000_000
        w.put("/mocap/payload/pose", POSE, t, f.pose(t, x, y, 0.3 * j))
    for k, on in enumerate(TR_LINKS + [True] * extra_steps):
        tk = t0 + k * dT + 50_000_000
        if on:
            for s_, r_ in (("tb3_1", "tb3_2"), ("tb3_2", "tb3_1")):
                w.put(pair("tb3_1", "tb3_2"), ESTIMATE, tk - 30_000_000,
                      f.estimate(tk - 30_000_000, s_, r_, k, 0, [0, 0, 0], 2))
        for i, r in enumerate(ROBOTS2):
            other = ROBOTS2[1 - i]
            w.put(f"/{r}/etcc/telemetry", TELEMETRY, tk + i,
                  f.telemetry(tk, r, k, "etc", [other], [on], [1, 1, 0], [1, 1, 0], 2,
                              sent=int(on), controller=controller, **tel))
    w.close()
    return Path(path)
