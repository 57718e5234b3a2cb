"""Topic names, frames and QoS of the etcc graph (ROS-free: names and plain settings only).

The simulator node and the mocap bridge publish *exactly* the same mocap topics, types, frames and
QoS, so the agents cannot tell which one is running. Every node, the recorder and the analysis take
their names from here. See docs/topics.md for the table.
"""
from __future__ import annotations

import os
import re

WORLD_FRAME = "world"
PAYLOAD = "payload"               # the payload's rigid-body name (mocap) / body name (sim)

CLOCK = "/clock"
GOAL = "/etcc/goal"               # geometry_msgs/PoseStamped, reliable + transient local
ESTOP = "/etcc/estop"             # std_msgs/Bool, reliable + transient local (latched)
MOCAP_STATUS = "/mocap/status"    # etcc_msgs/MocapStatus
# etcc_msgs/MocapFrame: every tracked body of one mocap frame in one message (QoS "mocap"),
# beside the per-body pose/twist topics; what agents read by default (pose_input:=frame)
MOCAP_FRAME = "/mocap/frame"
POSE_ROW, TWIST_ROW = 7, 6        # MocapFrame.poses: x y z qx qy qz qw; .twists: vx vy vz wx wy wz

RECORDER_MATCHED = "/recorder/matched"  # std_msgs/String, JSON {topic: matched publishers}, ~4 Hz

SIM_RESET = "/sim/reset"          # etcc_msgs/srv/ResetEpisode
SIM_ADD_ROBOT = "/sim/add_robot"  # etcc_msgs/srv/AddRobot
SIM_REMOVE_ROBOT = "/sim/remove_robot"

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")


def check_name(name: str) -> str:
    """A robot/body name usable as a ROS name token; ValueError otherwise."""
    if not isinstance(name, str) or not _NAME.fullmatch(name) or "__" in name:
        raise ValueError(f"invalid robot/body name {name!r}: letters, digits and single '_' only, "
                         "starting with a letter")
    return name


def mocap_pose(body: str) -> str:
    """geometry_msgs/PoseStamped in WORLD_FRAME, best-effort keep-last 1, stamped with the frame
    time."""
    return f"/mocap/{check_name(body)}/pose"


def mocap_twist(body: str) -> str:
    """geometry_msgs/TwistStamped: world-frame linear and angular velocity of the body."""
    return f"/mocap/{check_name(body)}/twist"


def cmd_vel(robot: str) -> str:
    """Twist or TwistStamped (a parameter; TurtleBot3 on Jazzy expects TwistStamped), reliable
    depth 10."""
    return f"/{check_name(robot)}/cmd_vel"


def contact_wrench(robot: str) -> str:
    """geometry_msgs/WrenchStamped in WORLD_FRAME: the force the robot applies to the payload and
    the torque about the payload's centre of mass (torque.z), averaged over the last control
    period. Published by the simulator (true contact) or the hardware estimator."""
    return f"/{check_name(robot)}/contact_wrench"


def telemetry(robot: str) -> str:
    """etcc_msgs/AgentTelemetry, one per control period."""
    return f"/{check_name(robot)}/etcc/telemetry"


def pair_key(a: str, b: str) -> str:
    a, b = sorted((check_name(a), check_name(b)))
    if a == b:
        raise ValueError(f"a link needs two different robots, got {a!r} twice")
    return f"{a}__{b}"


def pair_request(a: str, b: str) -> str:
    """etcc_msgs/LinkRequest for the undirected link {a, b}; both directions share the topic."""
    return f"/etcc/pair/{pair_key(a, b)}/request"


def pair_estimate(a: str, b: str) -> str:
    """etcc_msgs/Estimate for the undirected link {a, b}; both directions share the topic."""
    return f"/etcc/pair/{pair_key(a, b)}/estimate"


# QoS as plain settings, turned into rclpy QoSProfiles by etcc_agent.qos (ROS side).
QOS = {
    "mocap": dict(reliability="best_effort", durability="volatile", depth=1),
    "wrench": dict(reliability="best_effort", durability="volatile", depth=1),
    "cmd_vel": dict(reliability="reliable", durability="volatile", depth=10),
    "latched": dict(reliability="reliable", durability="transient_local", depth=1),
    "link": dict(reliability="reliable", durability="volatile", depth=100),
    "telemetry": dict(reliability="reliable", durability="volatile", depth=50),
    "status": dict(reliability="best_effort", durability="volatile", depth=5),
}

#: Reliability of the link topics (pair requests and estimates), team-wide: ``reliable`` (the
#: default; robots on a network, where a lost request is repaired, config/dds/fastdds_lossy.xml)
#: or ``best_effort`` (one host: shared memory loses nothing, and reliable delivery's heartbeats
#: and acknowledgements cost 11-19 % of an agent's CPU at N = 8, benchmarks/graph_bench.md). The
#: simulation launch files and ``etcc_tools.episode`` set best_effort. Every process of a team
#: must use the same: DDS does not match a best-effort writer with a reliable reader.
LINK_QOS_ENV = "ETCC_LINK_QOS"
LINK_RELIABILITIES = ("reliable", "best_effort")


def link_reliability(env=None) -> str:
    """The link topics' reliability from ``ETCC_LINK_QOS`` (unset or empty: reliable);
    ValueError for anything else."""
    v = (os.environ if env is None else env).get(LINK_QOS_ENV, "").strip() or "reliable"
    if v not in LINK_RELIABILITIES:
        raise ValueError(f"{LINK_QOS_ENV}={v!r}: use one of {', '.join(LINK_RELIABILITIES)} "
                         "(the same for every process of the team)")
    return v


def qos_settings(kind: str, env=None) -> dict:
    """``QOS[kind]`` with the link reliability of ``link_reliability`` for ``link``."""
    s = dict(QOS[kind])
    if kind == "link":
        s["reliability"] = link_reliability(env)
    return s
