"""Transport teacher (core/teacher.py): geometry by hand, the partner rule, and closed-loop success.

Success rates over 200 held-out seeds are measured by ``python -m etcc_sim.teacher_eval``
(benchmarks/teacher_transport.md); here 20 seeds outside both the development (1000..1099) and
the benchmark (0..199) ranges keep a floor that fails if the rule breaks.
"""
import math

import numpy as np
import pytest

from etcc_agent.core.observation import OBS_INDEX
from etcc_agent.core.task import load_task
from etcc_agent.core.teacher import TransportTeacher
from etcc_sim.env import BatchEnv


@pytest.fixture(scope="module")
def task():
    return load_task("transport")


def _obs(payload, agent, yaw_agent, goal, c=(0.0, 0.0, 0.0)):
    """World-layout observation with the payload at yaw 0 (the goal yaw reported = 0)."""
    o = np.zeros(12)
    o[OBS_INDEX["e_x"]], o[OBS_INDEX["e_y"]] = payload[0] - goal[0], payload[1] - goal[1]
    o[OBS_INDEX["x_i"]], o[OBS_INDEX["y_i"]] = agent
    o[OBS_INDEX["yaw_i"]] = yaw_agent
    o[OBS_INDEX["c_Fx"]], o[OBS_INDEX["c_Fy"]], o[OBS_INDEX["c_T"]] = c
    return o


def test_stops_at_the_goal(task):
    t = TransportTeacher(task)
    a = t.act_one(_obs((2.5, 2.5), (1.9, 2.5), 0.0, (2.5, 2.5)), (2.5, 2.5), 0.0)
    assert a == (0.0, 0.0, -1.0)


def test_pushes_the_base_towards_a_goal_ahead(task):
    # the triangle's base is the edge x = -0.3266 (body frame, apex at +x); an agent touching it
    # at y = 0.11 (one of the two slots, lateral 0.11 from the torque-free centre), facing +x,
    # with the goal 0.8 m straight ahead: full speed forward, no turn, no talk
    t = TransportTeacher(task)
    x_touch = 2.5 - 0.32659863 - task.agent.radius
    a = t.act(_obs((2.5, 2.5), (x_touch, 2.5 + 0.11), 0.0, (3.3, 2.5)), (3.3, 2.5), 0.0)
    v, w, alpha = a
    assert v == pytest.approx(task.agent.v_max, rel=1e-6)
    assert abs(w) < 1e-6
    assert alpha == -1.0


def test_brakes_before_the_goal(task):
    # same contact, goal 0.05 m ahead: speed sqrt(2 * 0.8 * (0.05 - 0.015)) = 0.2366 m/s
    t = TransportTeacher(task)
    x_touch = 2.5 - 0.32659863 - task.agent.radius
    v, w, _ = t.act(_obs((2.5, 2.5), (x_touch, 2.5 + 0.11), 0.0, (2.55, 2.5)), (2.55, 2.5), 0.0)
    assert v == pytest.approx(math.sqrt(2 * 0.8 * 0.035), rel=1e-3)


def test_keeps_pushing_its_edge_within_the_hysteresis(task):
    # an agent pushing the base (inward normal +x) with the goal at angle a from +x. The long
    # edges' inward normals are at +-(90 + asin(0.2 / 1.0)) = +-101.54 deg (sides 1, 1, 0.4), so
    # for a > 50.77 deg the lower long edge is the best; with edge_hyst_deg = 45 the agent keeps
    # the base while a < 101.54 - a + 45, i.e. a < 73.27 deg, and pushes on (v > 0); beyond, or
    # with no hysteresis, it leaves to travel round: turns on the spot (v = 0, |w| = w_max, with
    # the default reverse_deg = 0) or, with a back-up band, backs off (v < 0).
    x_touch = 2.5 - 0.32659863 - task.agent.radius

    def act_at(deg, hyst, **kw):
        g = (2.5 + 0.8 * math.cos(math.radians(deg)), 2.5 + 0.8 * math.sin(math.radians(deg)))
        t = TransportTeacher(task, edge_hyst_deg=hyst, **kw)
        return t.act(_obs((2.5, 2.5), (x_touch, 2.5 + 0.11), 0.0, g), g, 0.0)

    def v_at(deg, hyst):
        return act_at(deg, hyst)[0]

    def leaves(deg, hyst):
        v, w, _ = act_at(deg, hyst)
        return v <= 0.0 and abs(w) == pytest.approx(task.agent.w_max)

    assert v_at(45.0, 0.0) > 0.1                   # the base is the best edge: push
    assert leaves(60.0, 0.0)                       # lower edge best, no hysteresis: leave
    assert act_at(60.0, 0.0, reverse_deg=45.0)[0] < 0.0    # ... backing off with the band
    assert v_at(60.0, 45.0) > 0.1 and v_at(72.5, 45.0) > 0.1
    assert leaves(74.0, 45.0)


def test_partner_seen_in_the_estimate_frees_the_slot(task):
    # agent 0.5 m behind the base, not touching, on the centre line. If its estimate says the
    # partner pushes the base (force along +x) with a positive torque, the partner is at the
    # -y slot (a push +x at y has torque -y F), so the agent heads for y = +0.11 (turns left),
    # and for y = -0.11 (right) when the torque is negative
    t = TransportTeacher(task)
    agent = (2.5 - 0.32659863 - 0.5, 2.5)
    alone = t.act_one(_obs((2.5, 2.5), agent, 0.0, (3.3, 2.5)), (3.3, 2.5), 0.0)
    partner_plus = _obs((2.5, 2.5), agent, 0.0, (3.3, 2.5), c=(4.3, 0.0, +0.5))
    partner_minus = _obs((2.5, 2.5), agent, 0.0, (3.3, 2.5), c=(4.3, 0.0, -0.5))
    a_plus = t.act_one(partner_plus, (3.3, 2.5), 0.0)
    a_minus = t.act_one(partner_minus, (3.3, 2.5), 0.0)
    # heading at yaw 0: w > 0 turns left (+y), w < 0 right (-y)
    assert a_minus[1] < 0 < a_plus[1]
    assert alone[1] * a_plus[1] < 0 or alone[1] * a_minus[1] < 0
    # alpha: +1 only within talk_range (0.05 m) of the payload and not touching: here the gap is
    # 0.5 - 0.1 = 0.4 m (no talk); 0.04 m from the base it asks, 0.01 m (touching) it does not
    assert alone[2] == -1.0
    for gap, alpha in ((0.04, 1.0), (0.01, -1.0)):
        near = (2.5 - 0.32659863 - task.agent.radius - gap, 2.5 + 0.1)
        assert t.act_one(_obs((2.5, 2.5), near, 0.0, (3.3, 2.5)), (3.3, 2.5), 0.0)[2] == alpha


def test_limits_and_batch_shape(task):
    t = TransportTeacher(task)
    rng = np.random.default_rng(0)
    obs = np.zeros((3, 2, 12))
    obs[..., 0:2] = rng.uniform(-0.5, 0.5, (3, 2, 2))
    obs[..., 6:8] = rng.uniform(1.5, 3.5, (3, 2, 2))
    obs[..., 8] = rng.uniform(-np.pi, np.pi, (3, 2))
    goal = rng.uniform(2, 3, (3, 1, 2))
    a = t.act(obs, goal, np.zeros((3, 1)))
    assert a.shape == (3, 2, 3)
    assert np.all(np.abs(a[..., 0]) <= task.agent.v_max + 1e-12)
    assert np.all(np.abs(a[..., 1]) <= task.agent.w_max + 1e-12)
    assert np.allclose(a[1, 0], t.act_one(obs[1, 0], goal[1, 0], 0.0))


def test_solves_most_transport_episodes(task):
    seeds = list(range(7000, 7020))
    t = TransportTeacher(task)
    env = BatchEnv(task, n_envs=len(seeds), scheme="full")
    obs = env.reset(seeds)
    st = env.state
    for _ in range(task.control.steps):
        obs, _, _, st = env.step(t.act(obs, st["goal_pos"][:, None, :], st["goal_yaw"][:, None]))
    ok = np.linalg.norm(st["e"][:, :2], axis=-1) <= task.success.position_tol
    # benchmark: 75.5 % on seeds 0..199; a broken rule (e.g. pushing away) scores ~0
    assert ok.sum() >= 11, ok


def test_teacher_eval_conditions_scale_the_payload(task):
    from etcc_sim.teacher_eval import main, scaled
    heavy = scaled(task, "mass=1.3")
    assert heavy.payload.mass == pytest.approx(13.0)
    assert heavy.payload.moment == pytest.approx(0.078)
    assert heavy.payload.ground_friction == task.payload.ground_friction
    slippery = scaled(task, "friction=0.6")
    assert slippery.payload.ground_friction == pytest.approx(0.06)
    assert slippery.payload.mass == task.payload.mass
    with pytest.raises(ValueError, match="mass=F or friction=F"):
        scaled(task, "colour=2")
    assert main(["--conditions", "colour=2", "--seeds", "0:1"]) == 2


def test_teacher_eval_takes_teacher_parameters_into_its_rollouts_and_report(tmp_path, capsys):
    import json

    from etcc_sim.teacher_eval import main
    assert main(["--teacher-set", "no_such=1", "--seeds", "0:1"]) == 2
    assert "--teacher-set 'no_such=1'" in capsys.readouterr().err
    stem = tmp_path / "t"
    # talk_range 10 m: the teacher's alpha is +1 whenever it does not touch (default 0.05 m: off
    # at spawn, 2 cm clear of the payload at least), so the rollouts must have used it
    args = ["--schemes", "full", "--seeds", "0:2", "--steps", "3"]
    assert main([*args, "--out", str(tmp_path / "d")]) == 0
    assert main(["--teacher-set", "talk_range=10", "brake_acc=0.5", *args,
                 "--out", str(stem)]) == 0
    dflt = json.loads((tmp_path / "d.json").read_text())
    doc = json.loads(stem.with_suffix(".json").read_text())
    assert doc["params"]["talk_range"] == 10.0 and doc["params"]["brake_acc"] == 0.5
    assert "--teacher-set talk_range=10 brake_acc=0.5" in doc["command"]
    assert dflt["results"][0]["alpha_on_share"] < 0.5 < doc["results"][0]["alpha_on_share"]
    # C: full keeps both directed links on at every step, rounds_for(full) rounds each
    from etcc_agent.core.consensus import rounds_for
    task = load_task("transport")
    rounds = rounds_for("full", task.control.dT, task.control.dt)
    assert dflt["results"][0]["C"] == pytest.approx(3 * 2 * rounds)
    assert "| C |" in (tmp_path / "d.md").read_text()


def test_route_takes_the_preferred_way_round_unless_the_other_is_shorter_by_the_margin(task):
    # agent 1 m left of the payload's centroid, target 1 m right and 5 cm up (payload frame): the
    # shorter way is over the top (clockwise, first waypoint above the x axis), the
    # counter-clockwise way (underneath) is longer
    a, b = (-1.0, 0.0), (1.0, 0.05)
    short = TransportTeacher(task)._around(*a, *b)
    ccw = TransportTeacher(task, route=1)._around(*a, *b)          # margin inf: always ccw
    assert short[1][1] > 0 and ccw[1][1] < 0 and ccw[0] > short[0]
    gap = ccw[0] - short[0]
    # within the margin the preferred (longer) way is kept, beyond it the shorter one is taken
    assert TransportTeacher(task, route=1, route_margin=gap + 0.01)._around(*a, *b) == ccw
    assert TransportTeacher(task, route=1, route_margin=gap - 0.01)._around(*a, *b) == short
    assert TransportTeacher(task, route=-1)._around(*a, *b) == short   # cw is the shorter here


def test_teacher_settings_parse_by_field_type(task):
    from etcc_training.dagger import make_teacher, teacher_settings

    got = teacher_settings(task, ["route=-1", "route_margin=0.3", "slow_at_goal_only=false"])
    assert got == {"route": -1, "route_margin": 0.3, "slow_at_goal_only": False}
    assert make_teacher(task, got).p.route == -1
    for bad in (["route=0.5"], ["no_such=1"], ["route"], ["slow_at_goal_only=yes"]):
        with pytest.raises(ValueError, match="--teacher-set"):
            teacher_settings(task, bad)


@pytest.mark.parametrize("at", [0, 1])
def test_partner_is_located_on_its_slot_even_when_both_slots_turn_the_same_way(task, at):
    # goal 35 deg off the long edge 2's inward normal: the push leans 20 deg (cone_deg) and the
    # rest is steered out by shifting both slots 0.3 m along the edge, so both lie on one side
    # of the torque-free point and their torques have one sign. The partner pushes at slot `at`;
    # the agent (not touching, 1.3 m away) reads its share of that wrench in c_i and marks that
    # slot only (+10 path cost); the sign-of-c_T rule (partner_locate=False) marked both.
    t = TransportTeacher(task)
    A, T, n, L, foot = t.edges[2]
    ang = math.atan2(-n[1], -n[0]) - math.radians(35)
    payload, agent = (2.5, 2.5), (2.5, 1.2)
    goal = (payload[0] + 0.8 * math.cos(ang), payload[1] + 0.8 * math.sin(ang))
    sc0 = t._scene(_obs(payload, agent, 0.0, goal), goal, 0.0)
    best, delta = t._pushing_edge(sc0, False, 0)
    assert best == 2 and math.degrees(abs(delta)) == pytest.approx(35, abs=0.5)
    slots = t._push_slots(best, delta)
    assert slots[0][3] * slots[1][3] > 0                       # one torque sign for both
    k, ts, f, tau, hb = slots[at]
    F = (4.3 * hb[0], 4.3 * hb[1])
    q = (A[0] + ts * T[0], A[1] + ts * T[1])
    c = (0.5 * F[0], 0.5 * F[1], 0.5 * (q[0] * F[1] - q[1] * F[0]))   # two agents: c = f_j / 2
    sc = t._scene(_obs(payload, agent, 0.0, goal, c=c), goal, 0.0)
    free = t._slot_costs(sc, slots, False)
    marked = np.subtract(t._slot_costs(sc, slots, True), free)
    assert list(marked) == [10.0 if i == at else 0.0 for i in range(2)]
    old = TransportTeacher(task, partner_locate=False)
    assert list(np.subtract(old._slot_costs(sc, slots, True), free)) == [10.0, 10.0]


def test_follows_the_partners_edge_while_the_payload_is_stuck(task):
    # goal 60 deg off the base's inward normal (+x): a long edge (normal at -101.54 deg inward,
    # 41.5 deg from the goal) is the best, the base is within the 45 deg hysteresis of it. An
    # agent 0.5 m behind the base, not touching, whose estimate says the partner pushes the base
    # (c_F along +x): with follow_partner_edge it takes the base, the partner's edge, while the
    # payload is stuck (speed below stuck_speed); without it, or with the payload
    # moving, it picks the best edge for itself
    goal = (2.5 + 0.8 * math.cos(math.radians(60.0)), 2.5 + 0.8 * math.sin(math.radians(60.0)))
    agent = (2.5 - 0.32659863 - 0.5, 2.5)

    def edge(speed=0.0, **kw):
        t = TransportTeacher(task, **kw)
        o = _obs((2.5, 2.5), agent, 0.0, goal, c=(4.3, 0.0, 0.5))
        o[OBS_INDEX["v_x"]] = speed
        sc = t._scene(o, goal, 0.0)
        stuck = speed < t.p.stuck_speed
        k, _ = t._pushing_edge(sc, False, 0, partner=stuck)
        n = t.edges[k][2]
        return round(math.degrees(math.atan2(-n[1], -n[0])))   # its inward normal [deg]

    lone = edge()
    assert abs(lone) > 95                                   # a long edge, not the base
    assert edge(follow_partner_edge=True) == 0              # the partner's base
    assert edge(0.05, follow_partner_edge=True, stuck_speed=0.1) == 0
    assert edge(0.3, follow_partner_edge=True, stuck_speed=0.1) == lone
    # no partner force along any edge's inward normal: nothing to follow
    t = TransportTeacher(task, follow_partner_edge=True)
    sc = t._scene(_obs((2.5, 2.5), agent, 0.0, goal, c=(0.0, 4.3, 0.0)), goal, 0.0)
    assert t._partner_edge(sc) is None or t._partner_edge(sc) != 0


def _alpha(task, agent, goal, speed=0.0, **kw):
    """The teacher's alpha for an agent at ``agent`` beside the payload at (2.5, 2.5), yaw 0,
    moving at ``speed`` along x."""
    o = _obs((2.5, 2.5), agent, 0.0, goal)
    o[OBS_INDEX["v_x"]] = speed
    return TransportTeacher(task, **kw).act_one(o, goal, 0.0)[2]


def test_talks_while_stuck_within_its_range(task):
    # talk_stuck_range widens the trigger while the payload is stuck: an agent 0.25 m from the
    # payload, not touching, asks with a 0.3 m range and not with the default (0.05 m), and not
    # once the payload moves faster than stuck_speed
    agent = (2.5 - 0.32659863 - task.agent.radius - 0.25, 2.5)
    goal = (3.3, 2.5)

    def alpha(speed=0.0, **kw):
        return _alpha(task, agent, goal, speed, **kw)

    assert alpha() == -1.0
    assert alpha(talk_stuck_range=0.3) == 1.0
    assert alpha(0.3, talk_stuck_range=0.3, stuck_speed=0.1) == -1.0


def test_a_lone_push_on_a_stuck_payload_calls_the_partner_with_talk_push_stuck(task):
    # an agent touching the base: silent by default (alpha -1 while touching); with
    # talk_push_stuck it asks while the payload is stuck, and not once it moves
    agent = (2.5 - 0.32659863 - task.agent.radius, 2.5 + 0.11)
    goal = (3.3, 2.5)

    def alpha(speed=0.0, **kw):
        return _alpha(task, agent, goal, speed, **kw)

    assert alpha() == -1.0
    assert alpha(talk_push_stuck=True, stuck_speed=0.1) == 1.0
    assert alpha(0.3, talk_push_stuck=True, stuck_speed=0.1) == -1.0
    # talk_push_min_dist: the goal is 0.8 m away, so 0.5 keeps the call and 1.0 drops it
    assert alpha(talk_push_stuck=True, stuck_speed=0.1, talk_push_min_dist=0.5) == 1.0
    assert alpha(talk_push_stuck=True, stuck_speed=0.1, talk_push_min_dist=1.0) == -1.0
    # the push itself is the same either way
    o = _obs((2.5, 2.5), agent, 0.0, goal)
    assert (TransportTeacher(task).act_one(o, goal, 0.0)[:2]
            == TransportTeacher(task, talk_push_stuck=True, stuck_speed=0.1).act_one(
                o, goal, 0.0)[:2])


def test_drift_steering_shifts_the_push_slots_against_the_payloads_drift(task):
    # pushing the base towards a goal straight ahead (+x): no misalignment, so the two slots sit
    # symmetric about the torque-free point. A payload drifting sideways (+y or -y) shifts both
    # slots along the edge, opposite ways for opposite drifts, by steer_vel_gain; below
    # steer_vel_min, or with the gain 0 (the default), nothing moves
    x_touch = 2.5 - 0.32659863 - task.agent.radius
    goal = (3.3, 2.5)

    def centre(vy, **kw):
        t = TransportTeacher(task, **kw)
        o = _obs((2.5, 2.5), (x_touch, 2.5 + 0.11), 0.0, goal)
        o[OBS_INDEX["v_x"]], o[OBS_INDEX["v_y"]] = 0.2, vy
        sc = t._scene(o, goal, 0.0)
        best, delta = t._pushing_edge(sc, True, t._gap(sc.abx, sc.aby)[1])
        slots = t._push_slots(best, delta, sc)
        return 0.5 * (slots[0][1] + slots[1][1])

    still = centre(0.0)
    assert centre(0.1) == pytest.approx(still) == centre(-0.1)          # gain 0: no change
    up, down = (centre(v, steer_vel_gain=-0.5) for v in (0.1, -0.1))
    # (the base is 0.4 m long: its slots can move +-1 cm before they reach its ends)
    assert (up - still) * (down - still) < 0 and abs(up - still) > 0.005
    assert centre(0.01, steer_vel_gain=-0.5, steer_vel_min=0.5) == pytest.approx(still)
