"""Link-topic reliability (ETCC_LINK_QOS, etcc_agent.topics.link_reliability): reliable by default
(robots on a network), best effort where one host runs the team (etcc_tools.episode, the simulation
launch files; benchmarks/graph_bench.md has the cost of each). Both must give the same protocol:
links live at both ends, every estimate delivered and recorded."""
import collections
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from etcc_agent import topics

sys.path.insert(0, str(Path(__file__).parent))
import safety_rig as R  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def test_link_reliability_default_choices_and_bad_values():
    assert topics.link_reliability({}) == "reliable"
    assert topics.link_reliability({"ETCC_LINK_QOS": " "}) == "reliable"
    assert topics.link_reliability({"ETCC_LINK_QOS": "best_effort"}) == "best_effort"
    for bad in ("Reliable", "besteffort", "0"):
        with pytest.raises(ValueError, match="ETCC_LINK_QOS"):
            topics.link_reliability({"ETCC_LINK_QOS": bad})
    env = {"ETCC_LINK_QOS": "best_effort"}
    assert topics.qos_settings("link", env)["reliability"] == "best_effort"
    assert topics.qos_settings("link", env)["depth"] == topics.QOS["link"]["depth"]
    assert topics.qos_settings("cmd_vel", env) == topics.QOS["cmd_vel"]   # links only
    assert topics.QOS["link"]["reliability"] == "reliable"                  # not mutated


@pytest.mark.ros
def test_profile_and_recorder_contract_follow_the_environment(monkeypatch):
    from rclpy.qos import ReliabilityPolicy

    from etcc_agent.qos import profile
    from etcc_tools.recorder import requested_qos
    est = topics.pair_estimate("tb3_1", "tb3_2")
    monkeypatch.delenv("ETCC_LINK_QOS", raising=False)
    assert profile("link").reliability == ReliabilityPolicy.RELIABLE
    assert requested_qos(est)["reliability"] == "reliable"
    monkeypatch.setenv("ETCC_LINK_QOS", "best_effort")
    assert profile("link").reliability == ReliabilityPolicy.BEST_EFFORT
    assert profile("cmd_vel").reliability == ReliabilityPolicy.RELIABLE
    assert requested_qos(est)["reliability"] == "best_effort"


def test_episode_runs_go_best_effort_unless_the_caller_chose(monkeypatch):
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    monkeypatch.delenv("ETCC_LINK_QOS", raising=False)
    assert EpisodeRun(EpisodeConfig(n_agents=2)).launcher.env["ETCC_LINK_QOS"] == "best_effort"
    monkeypatch.setenv("ETCC_LINK_QOS", "reliable")
    assert EpisodeRun(EpisodeConfig(n_agents=2)).launcher.env["ETCC_LINK_QOS"] == "reliable"
    cfg = EpisodeConfig(n_agents=2, link_qos="best_effort")      # the config over the caller
    assert EpisodeRun(cfg).launcher.env["ETCC_LINK_QOS"] == "best_effort"


def test_simulation_launch_files_are_best_effort_and_the_hardware_one_reliable():
    for name, want in (("sim_rotation5", "best_effort"), ("sim_natnet_rotation", "best_effort"),
                       ("hardware_rotation", None)):
        doc = yaml.safe_load((ROOT / "launch" / f"{name}.yaml").read_text())
        assert (doc.get("env") or {}).get("ETCC_LINK_QOS") == want, name


@pytest.mark.ros
def test_agent_with_a_bad_link_qos_exits_2_with_one_line():
    import os
    env = dict(os.environ, ETCC_LINK_QOS="sometimes")
    try:
        p = subprocess.run(R.agent_args("tb3_1", False), capture_output=True, text=True,
                           timeout=60, env=env)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"the agent ran on with ETCC_LINK_QOS=sometimes: {(e.stderr or b'')[-1500:]!r}")
    assert p.returncode == 2, (p.returncode, p.stderr[-1500:])
    err = [ln for ln in p.stderr.splitlines() if ln.startswith("agent_node:")]
    assert len(err) == 1 and "ETCC_LINK_QOS='sometimes'" in err[0], p.stderr[-1500:]
    assert "Traceback" not in p.stderr


@pytest.mark.ros
@pytest.mark.slow
@pytest.mark.parametrize("reliability", ["reliable", "best_effort"])
def test_a_team_links_and_records_alike_under_either_reliability(tmp_path, monkeypatch,
                                                                 reliability):
    from etcc_tools.bag import read_bag
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    monkeypatch.setenv("ETCC_LINK_QOS", reliability)
    bag = tmp_path / "bag"
    cfg = EpisodeConfig(task="rotation", n_agents=3, policy="scripted", scheme="full", seed=5,
                        record=bag, time_limit=300)
    rc, summaries = EpisodeRun(cfg, log_dir=tmp_path / "logs").run()
    assert rc == 0 and summaries, f"episode failed, logs in {tmp_path / 'logs'}"
    tel = collections.defaultdict(dict)
    est = collections.Counter()
    for topic, _t, _ns, m in read_bag(bag):
        if topic.endswith("/etcc/telemetry"):
            tel[m.step][m.robot] = m
        elif topic.endswith("/estimate"):
            est[(m.step, m.round, m.sender, m.receiver)] += 1
    live = {(k, m.robot, j) for k, v in tel.items() for m in v.values()
            for j, g in zip(m.neighbors, m.gamma) if g}
    assert len(live) > 100, f"only {len(live)} live directed links in the episode"
    assert all((k, j, i) in live for k, i, j in live), "a link live at one end only"
    sent = sum(m.messages_sent for v in tel.values() for m in v.values())
    assert sum(est.values()) == sent > 0, "estimates sent and estimates recorded differ"
    assert max(est.values()) == 1
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())
    infos = meta["rosbag2_bagfile_information"]["topics_with_message_count"]
    offered = [t["topic_metadata"]["offered_qos_profiles"] for t in infos
               if t["topic_metadata"]["name"].endswith("/estimate")]
    assert offered, "no estimate topic in the bag"
    text = yaml.safe_dump(offered)
    assert ("best_effort" in text) == (reliability == "best_effort"), text[:500]
