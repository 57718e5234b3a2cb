"""etcc_tools.episode and etcc_mocap_bridge.loop start estop_node like the launch files do, so that
`./etcc estop on` reaches the agents of a demo, a benchmark or a test episode at once."""
import time

import pytest


def test_episode_and_closed_loop_specs_start_the_estop_node(tmp_path):
    from etcc_mocap_bridge import loop
    from etcc_tools.episode import EpisodeConfig, specs_for

    for specs in (specs_for(EpisodeConfig(n_agents=3)),
                  loop.specs(tmp_path / "robots.yaml", ["tb3_1", "tb3_2"])):
        es = [s for s in specs if s.run == ("etcc_agent", "estop_node")]
        assert len(es) == 1 and es[0].name == "estop", [s.name for s in specs]
        # a second estop_node on the same ROS domain refuses to start: that must not end the run
        assert es[0].on_exit == "ignore" and not es[0].required
    assert not any(s.run == ("etcc_agent", "estop_node")
                   for s in specs_for(EpisodeConfig(n_agents=3, estop=False)))


@pytest.mark.ros
def test_estop_command_reaches_the_agents_of_an_episode(tmp_path):
    from etcc_agent import estop
    from etcc_msgs.msg import AgentTelemetry
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    from etcc_tools.safety import Probe
    from rostest_util import fresh_domain

    domain = fresh_domain()
    cfg = EpisodeConfig(n_agents=3, policy="idle", mode="realtime", time_limit=90, domain_id=domain)
    run = EpisodeRun(cfg, log_dir=tmp_path / "logs").start()
    sock = estop.socket_path(domain)
    robots = cfg.robot_names()
    try:
        answer, end = "", time.monotonic() + 60
        while time.monotonic() < end:       # until the node serves and every agent matched it
            try:
                answer = estop.request("status", sock)
            except OSError:
                answer = ""
            if answer.startswith("ok") and int(answer.rsplit("=", 1)[1]) >= 3:
                break
            time.sleep(0.3)
        assert answer.startswith("ok unset") and int(answer.rsplit("=", 1)[1]) >= 3, answer
        # the agents themselves say so: every one's telemetry turns to STATUS_ESTOP, and back
        # after "off" (how fast:
        # test_safety_stops.py::test_estop_command_reaches_every_agent_at_once;
        # here 5 s only proves that it arrived; the agents of this episode run at 10 Hz)
        probe = Probe(robots, domain)
        ESTOP = AgentTelemetry.STATUS_ESTOP

        def status_is_estop(want: bool) -> bool:
            return all(probe.tel[r] and (probe.tel[r][-1][2] == ESTOP) == want for r in robots)
        try:
            assert probe.spin_until(lambda: status_is_estop(False), 30), probe.tel
            assert estop.request("on", sock).startswith("ok engaged")
            last = lambda: {r: probe.tel[r][-3:] for r in robots}  # noqa: E731
            assert probe.spin_until(lambda: status_is_estop(True), 5), last()
            assert estop.request("off", sock).startswith("ok released")
            assert probe.spin_until(lambda: status_is_estop(False), 5), last()
        finally:
            probe.close()
    finally:
        run.launcher.request_stop("test done")
        run.wait(60)
