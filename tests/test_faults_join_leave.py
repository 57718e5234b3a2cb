"""Robots leaving and joining while running (issue 7).

A rotation episode starts with 5 robots (simulator in lockstep, one agent process per robot,
scripted controller, N from the tracked robots: n_mode:=tracked) and the recorder. At about 5 s of
sim time the agents of tb3_4 and tb3_5 are killed (SIGKILL) and their robots removed
(/sim/remove_robot) and an agent process for a new robot tb3_6 is started (Launcher.add); at about
8 s, once that agent is up, the robot tb3_6 is added (/sim/add_robot). The simulator runs no faster
than real time (max_rate 1), as robots would. The payload must still reach the goal (within 10
deg), and from the recorded telemetry every remaining agent keeps a valid neighbour set throughout:

- its neighbours are robots it tracks, and its tracked robots are robots that exist in the
  simulator (a removed robot disappears within a short grace: stale_after plus two steps);
- its K nearest are exactly min(K, N - 1) of them, N = 1 + tracked (n_assumed), and they are the
  K nearest by the recorded mocap poses of that frame (or of the frame before: poses of other
  robots may arrive after the clock tick);
- the new robot is tracked by every remaining agent before the end, and its own agent drives.
"""
import collections
import io
import math
import os
import signal
import time

import numpy as np
import pytest

from etcc_agent.msgconv import stamp_s

pytestmark = [pytest.mark.ros, pytest.mark.slow]

K = 2
DT = 0.1
GRACE_STEPS = 5            # stale_after (0.3 s = 3 steps) + 2 steps


def test_robots_leave_and_join_while_running(tmp_path):
    import rclpy

    from etcc_agent import topics
    from etcc_agent.qos import profile
    from etcc_msgs.msg import AgentTelemetry
    from etcc_msgs.srv import AddRobot, RemoveRobot
    from etcc_tools.bag import read_bag
    from etcc_tools.episode import EpisodeConfig, EpisodeRun
    from etcc_tools.launcher import ProcessSpec

    bag = tmp_path / "bag"
    # lockstep at no more than real time: a process joining mid-run (tb3_6's agent: several wall
    # seconds to start and discover the graph on a loaded machine) meets the run at the pace of
    # robots. Uncapped, the simulator ran 2.5 x real time and a CI run (d32ab5e) left the new
    # agent 47 OK steps before the end; locally 2 runs of 4 left it none
    cfg = EpisodeConfig(task="rotation", n_agents=5, policy="scripted", seed=7, record=bag,
                        time_limit=500, agent_exit="ignore", agent_params={"n_mode": "tracked"},
                        sim_params={"max_rate": 1.0})
    log = io.StringIO()
    run = EpisodeRun(cfg, out=log, log_dir=tmp_path / "logs").start()
    rclpy.init()
    node = rclpy.create_node("join_leave_probe")
    last_step = {}
    for r in [*cfg.robot_names(), "tb3_6"]:
        node.create_subscription(AgentTelemetry, topics.telemetry(r),
                                 lambda m: last_step.__setitem__(m.robot, m.step),
                                 profile("telemetry"))

    def spin_until(pred, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not pred():
            rclpy.spin_once(node, timeout_sec=0.05)
        return pred()

    # the service clients are made and matched while the episode starts, not in the timed window
    # (the simulator in lockstep runs on during a call)
    clients = {topics.SIM_REMOVE_ROBOT: node.create_client(RemoveRobot, topics.SIM_REMOVE_ROBOT),
               topics.SIM_ADD_ROBOT: node.create_client(AddRobot, topics.SIM_ADD_ROBOT)}

    def call(srv_name, done_already, **kw):
        """One service call; a response lost on a freshly matched client (a known DDS race,
        e.g. ros2/rclcpp#2760) is retried, and a retry answered with ``done_already`` (the
        first request did land) counts as that request's success."""
        cli = clients[srv_name]
        for attempt in range(3):
            fut = cli.call_async(cli.srv_type.Request(**kw))
            if spin_until(fut.done, 5):
                res = fut.result()
                assert res.success or (attempt > 0 and done_already in res.message), res.message
                return res
        raise AssertionError(f"{srv_name} did not answer 3 requests in 15 s")

    removed, k_removed, k_added, k_pre_add = ["tb3_4", "tb3_5"], None, None, None
    try:
        for cli in clients.values():
            assert cli.wait_for_service(timeout_sec=60), f"no {cli.srv_name}"
        assert spin_until(lambda: len(last_step) >= 5 and min(last_step.values()) >= 50, 300), \
            f"the episode did not reach 5 s: {last_step}\n{log.getvalue()[-3000:]}"
        for r in removed:
            victim = next(p for p in run.launcher.procs if p.spec.name == f"agent_{r}")
            os.killpg(victim.popen.pid, signal.SIGKILL)
        for r in removed:
            call(topics.SIM_REMOVE_ROBOT, "no robot", name=r)
        k_removed = max(last_step.values())
        # the new robot's agent boots first (it waits, no pose of its own yet): its start-up
        # (several wall seconds on a loaded machine, while the lockstep simulator runs on faster
        # than real time) is not what this test measures; it once left the agent 46 steps or none
        # before the end
        params = dict(next(s for s in run.launcher.specs if s.name == "agent_tb3_1").params,
                      robot="tb3_6")
        run.launcher.add(ProcessSpec("agent_tb3_6", run=("etcc_agent", "agent_node"), params=params,
                                     on_exit="ignore"))
        # tb3_6's agent is up (it sends STATUS_WAITING telemetry) and the episode is at 8 s
        assert spin_until(lambda: "tb3_6" in last_step and max(last_step.values()) >= 80, 300), \
            last_step
        k_pre_add = max(last_step.values())       # no pose of tb3_6 can exist before this step
        call(topics.SIM_ADD_ROBOT, "exists already", name="tb3_6", x=3.0, y=1.0,
             yaw=math.pi / 2)
        k_added = max(last_step.values())
        rc, summaries = run.wait(400)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        run.launcher.request_stop("test done")
        run.wait(60)
    text = log.getvalue()
    assert rc == 0 and summaries, f"episode failed, logs in {tmp_path / 'logs'}\n{text[-3000:]}"
    s = summaries[-1]
    assert s["robots"] == ["tb3_1", "tb3_2", "tb3_3", "tb3_6"], s
    assert s["success"] and s["error_yaw_deg"] <= 10.0, f"the task did not finish: {s}"

    # ---- the recorded telemetry and poses
    tel = collections.defaultdict(dict)           # robot -> step -> telemetry
    poses = collections.defaultdict(dict)         # step -> robot -> xy (frame stamp k dT)
    for topic, _t, _ns, m in read_bag(bag):
        if topic.endswith("/etcc/telemetry"):
            tel[m.robot][m.step] = m
        elif topic.startswith("/mocap/") and topic.endswith("/pose"):
            body = topic.split("/")[2]
            if body != "payload":
                poses[int(round(stamp_s(m.header.stamp) / DT))][body] = np.array(
                    [m.pose.position.x, m.pose.position.y])
    remaining = ["tb3_1", "tb3_2", "tb3_3"]
    assert set(tel) >= {*remaining, "tb3_6"}, sorted(tel)
    first = min(min(v) for v in tel.values())
    last = max(max(v) for v in tel.values())
    k_rm = k_removed                              # steps are global (ROS time / dT) everywhere
    problems = []
    checked = unchecked_knn = 0
    for r in [*remaining, "tb3_6"]:
        for k, m in sorted(tel[r].items()):
            if m.status != AgentTelemetry.STATUS_OK:
                continue
            checked += 1
            nb, tr = list(m.neighbors), set(m.tracked)
            if not set(nb) <= tr:
                problems.append((r, k, "neighbour not tracked", nb, sorted(tr)))
            if m.n_assumed != 1 + len(tr):
                problems.append((r, k, "N != 1 + tracked", m.n_assumed, sorted(tr)))
            if m.n_nearest != min(K, len(tr)):
                problems.append((r, k, "|K nearest| != min(K, N-1)", m.n_nearest, len(tr)))
            # the recorder may miss a best-effort pose: a robot is there if it was seen near k;
            # the added robot is there from the add on (the recorder finds a new topic by its
            # rescan and DDS matching, which lagged the agents by more than 3 steps in a CI run:
            # tb3_1 tracked tb3_6 at step 86, its first recorded pose came later)
            present = set().union(*(poses.get(kk, {}).keys() for kk in range(k - 3, k + 4)))
            if k_pre_add is not None and k >= k_pre_add:
                present.add("tb3_6")
            if not tr <= present | ({*removed} if k <= k_rm + GRACE_STEPS else set()):
                problems.append((r, k, "tracks a robot that is not there", sorted(tr),
                                 sorted(present)))
            if k > k_rm + GRACE_STEPS and tr & set(removed):
                problems.append((r, k, "still tracks a removed robot", sorted(tr)))
            # the K nearest by the recorded poses of this frame (or the one before)
            ok, seen = False, False
            for kk in (k, k - 1):
                P = poses.get(kk, {})
                if r not in P or not tr <= set(P):
                    continue
                seen = True
                d = sorted((float(np.linalg.norm(P[j] - P[r])), j) for j in tr)
                if {j for _d, j in d[:m.n_nearest]} == set(nb[:m.n_nearest]):
                    ok = True
            if not seen:
                unchecked_knn += 1
            elif not ok:
                problems.append((r, k, "K nearest differ from the mocap poses", nb[:m.n_nearest]))
    assert checked > 400, f"only {checked} OK telemetry messages checked"
    assert unchecked_knn < 0.1 * checked, \
        f"{unchecked_knn} of {checked} without the poses to check K nearest"
    assert not problems, f"{len(problems)} problems, first: {problems[:10]}"

    # every remaining agent counted 5 robots before (once the first frames are in: a robot whose
    # pose has not arrived yet is not counted), 4 at the end, and tracks the new one at the end
    for r in remaining:
        ks = sorted(k for k, m in tel[r].items() if m.status == AgentTelemetry.STATUS_OK)
        before = [tel[r][k].n_assumed for k in ks if first + 3 <= k < k_rm]
        end = [tel[r][k] for k in ks[-20:]]
        assert before and set(before) == {5}, (r, set(before))
        assert all("tb3_6" in m.tracked and m.n_assumed == 4 for m in end), \
            (r, [(m.step, list(m.tracked)) for m in end])
    ok6 = [m for m in tel["tb3_6"].values() if m.status == AgentTelemetry.STATUS_OK]
    assert len(ok6) >= 50 and any(abs(m.u[0]) > 0 or abs(m.u[1]) > 0 for m in ok6), \
        (f"tb3_6's agent never drove: {len(ok6)} OK steps, first "
         f"{min((m.step for m in ok6), default=None)}; add asked at step {k_pre_add}, "
         f"answered at {k_added}")
    assert max(tel["tb3_4"]) <= k_removed + 1 and max(tel["tb3_5"]) <= k_removed + 1
    assert last - first >= 195
    print(f"join/leave: removed {removed} at step {k_removed}, added tb3_6 at step {k_added} "
          f"(asked at {k_pre_add}); "
          f"{checked} telemetry messages checked ({unchecked_knn} without poses for K nearest); "
          f"final yaw error {s['error_yaw_deg']:.2f} deg")
