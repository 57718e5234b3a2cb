"""The robots YAML (config/robots): the lab example loads, malformed files fail with one clear line
naming the file and key, rigid-body names resolve to streaming ids, and the launch files agree with
their robots files."""
from pathlib import Path

import pytest

from etcc_mocap_bridge.robots import RobotsError, load_robots, parse_robots, resolve_ids

ROOT = Path(__file__).resolve().parents[1]
GOOD = {"format": "etcc-robots-1", "mocap": {"up_axis": "z"},
        "payload": {"rigid_body": "bar", "id": 9},
        "robots": [{"name": "tb3_1", "rigid_body": "r1", "id": 1},
                   {"name": "tb3_2", "rigid_body": "r2", "cmd_vel_type": "Twist"}]}


def test_lab_example_loads():
    c = load_robots(ROOT / "config/robots/lab_example.yaml")
    assert c.robot_names == ("tb3_1", "tb3_2", "tb3_3", "tb3_4", "tb3_5")
    assert c.payload.name == "payload" and c.payload.rigid_body == "payload_bar"
    assert [r.cmd_vel_type for r in c.robots][-1] == "Twist"
    assert c.robot("tb3_1").cmd_vel_topic == "/tb3_1/cmd_vel"
    assert c.mocap["up_axis"] == "z" and c.mocap["multicast"] is True
    assert [b.name for b in c.bodies][0] == "payload"
    assert load_robots(ROOT / "config/robots/sim_tb3x5.yaml").mocap["up_axis"] == "y"


def test_defaults():
    c = parse_robots(GOOD)
    r2 = c.robot("tb3_2")
    assert r2.namespace == "/tb3_2" and r2.id is None and r2.cmd_vel_type == "Twist"
    assert c.robot("tb3_1").cmd_vel_type == "TwistStamped"
    assert c.mocap["command_port"] == 1510 and c.mocap["data_port"] == 1511


def _with(path, value):
    import copy
    d = copy.deepcopy(GOOD)
    cur = d
    for k in path[:-1]:
        cur = cur[k]
    if value is KeyError:
        del cur[path[-1]]
    else:
        cur[path[-1]] = value
    return d


BAD = [
    ([], "must be a mapping"),
    (_with(["extra"], 1), "unknown keys ['extra']"),
    (_with(["robots"], KeyError), "missing keys ['robots']"),
    (_with(["robots"], []), "robots: must be a non-empty list"),
    (_with(["format"], "v2"), "format: expected"),
    (_with(["robots", 0, "name"], "tb3-1"), "robots[0].name"),
    (_with(["robots", 0, "name"], "payload"), "is the payload's name"),
    (_with(["robots", 1, "name"], "tb3_1"), "robots[1].name: 'tb3_1' is already used by robots[0]"),
    (_with(["robots", 0, "id"], 9), "robots[0].id: 9 is already used by payload"),
    (_with(["robots", 1, "rigid_body"], "r1"), "robots[1].rigid_body: 'r1' is already used"),
    (_with(["robots", 1, "rigid_body"], KeyError), "robots[1]: give the Motive rigid_body name"),
    (_with(["robots", 0, "id"], -1), "robots[0].id: must be an integer"),
    (_with(["robots", 0, "id"], "one"), "robots[0].id: must be an integer"),
    (_with(["robots", 0, "id"], True), "robots[0].id: must be an integer"),
    (_with(["robots", 0, "namespace"], "tb3_1"), "robots[0].namespace: must be an absolute"),
    (_with(["robots", 0, "cmd_vel_type"], "twist"), "robots[0].cmd_vel_type: must be one of"),
    (_with(["robots", 0, "colour"], "red"), "robots[0]: unknown keys ['colour']"),
    (_with(["robots", 0], "tb3_1"), "robots[0]: must be a mapping"),
    (_with(["payload", "name"], "bar"), "payload.name: the payload's ROS name is always"),
    (_with(["mocap", "up_axis"], "x"), "mocap.up_axis: must be 'y' or 'z'"),
    (_with(["mocap", "data_port"], 70000), "mocap.data_port: must be an integer in [0, 65535]"),
    (_with(["mocap", "multicast"], "yes"), "mocap.multicast: must be true or false"),
    (_with(["mocap", "server"], "1.2.3.4"), "mocap: unknown keys ['server']"),
]


@pytest.mark.parametrize("doc, msg", BAD, ids=[m[:30] for _d, m in BAD])
def test_malformed_documents(doc, msg):
    with pytest.raises(RobotsError) as e:
        parse_robots(doc, "lab.yaml")
    assert str(e.value).startswith("lab.yaml: ") and msg in str(e.value), str(e.value)
    assert "\n" not in str(e.value)


def test_unreadable_files(tmp_path):
    with pytest.raises(RobotsError, match="cannot read robots file"):
        load_robots(tmp_path / "missing.yaml")
    p = tmp_path / "bad.yaml"
    p.write_text("robots: [a, b\n")
    with pytest.raises(RobotsError, match="not valid YAML"):
        load_robots(p)


def test_resolve_ids():
    c = parse_robots(GOOD)
    ids, problems = resolve_ids(c, {9: "bar", 1: "r1", 5: "r2"})
    assert ids == {"payload": 9, "tb3_1": 1, "tb3_2": 5} and problems == []
    ids, problems = resolve_ids(c, {9: "other", 1: "r1"})
    assert ids == {"payload": 9, "tb3_1": 1}                  # ids win; r2 is not defined
    assert any("id 9 is 'other' in Motive" in p for p in problems)
    assert any("tb3_2: Motive defines no rigid body named 'r2'" in p for p in problems)
    ids, problems = resolve_ids(c, {9: "bar", 1: "r1", 5: "r2", 6: "r2"})
    assert "tb3_2" not in ids and any("several rigid bodies are named 'r2'" in p for p in problems)
    ids, problems = resolve_ids(c, {})
    assert ids == {"payload": 9, "tb3_1": 1} and "no MODELDEF yet" in problems[0]


@pytest.mark.parametrize("launch, robots_file", [("hardware_rotation.yaml", "lab_example.yaml"),
                                                 ("sim_natnet_rotation.yaml", "sim_tb3x5.yaml")])
def test_launch_files_match_their_robots_file(launch, robots_file):
    from etcc_tools.launcher import load_launch_file
    specs, _limit, _env = load_launch_file(ROOT / "launch" / launch)
    cfg = load_robots(ROOT / "config/robots" / robots_file)
    agents = [s for s in specs if s.run == ("etcc_agent", "agent_node")]
    assert [a.params["robot"] for a in agents] == list(cfg.robot_names)
    for a in agents:
        assert (a.params.get("cmd_vel_type", "TwistStamped")
                == cfg.robot(a.params["robot"]).cmd_vel_type)
        assert a.params["n_agents"] == len(cfg.robots)
    for s in specs:
        if s.run and s.run[0] == "etcc_mocap_bridge" and "robots" in s.params:
            assert Path(s.params["robots"]).name == robots_file
    runs = {s.run for s in specs}
    assert (("etcc_mocap_bridge", "bridge_node") in runs
            and ("etcc_mocap_bridge", "wrench_estimator") in runs)
