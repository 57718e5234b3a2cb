"""etcc_sim.physics: impulse bookkeeping, friction, drive limits, determinism, spawn.

Momentum-balance tolerance. Per control period the payload's momentum changes only through the
impulses the solver applies to it: contacts (read from pymunk's arbiters), ground friction and the
pin (read from the ground probe, which receives the opposite impulse). The balance is therefore an
identity up to floating-point rounding; we allow ``1e-9 * (1 + sum |impulses|)`` [N s], some six
orders of magnitude above the rounding of the ~10^4 summed terms (measured residuals ~1e-13) and
far below any physical effect: a missed contact, a wrong sign, a stale arbiter or a torque about
the wrong point each show up as >= 1e-3 N s.
"""
import math

import numpy as np
import pytest

from etcc_agent.core.task import load_task
from etcc_sim.physics import World, point_polygon_distance

TOL = 1e-9


def pusher(state, target_offset=0.0):
    """Drive every agent at a point on the payload's axis and keep going (a crude pusher)."""
    axis = np.array([math.cos(state.payload_yaw), math.sin(state.payload_yaw)])
    aim = state.payload_pos + target_offset * axis
    d = aim - state.agent_pos
    ang = np.arctan2(d[:, 1], d[:, 0])
    err = (ang - state.agent_yaw + np.pi) % (2 * np.pi) - np.pi
    v = np.where(np.abs(err) < 0.6, 1.0, 0.0)
    return np.stack([v, 4.0 * err], 1)


def _balance(world, steps, offset):
    s = world.state
    p0 = world.payload_momentum()
    total = np.zeros(3)
    scale = 0.0
    contact_abs = 0.0
    worst = 0.0
    for k in range(steps):
        before = world.payload_momentum()
        s = world.step(pusher(s, offset if k % 40 < 30 else -offset))
        J = (s.contact_impulse.sum(0) + s.other_contact_impulse + s.friction_impulse
             + np.r_[s.pivot_impulse, 0.0])
        mag = (np.abs(s.contact_impulse).sum() + np.abs(s.friction_impulse).sum()
               + np.abs(s.pivot_impulse).sum())
        worst = max(worst, np.abs(world.payload_momentum() - before - J).max() / (1 + mag))
        total += J
        scale += mag
        contact_abs += np.abs(s.contact_impulse).sum()
        assert np.allclose(s.f, s.contact_impulse[:, :2] / world.dT)
        assert np.allclose(s.tau, s.contact_impulse[:, 2] / world.dT)
    resid = world.payload_momentum() - p0 - total
    return resid, scale, contact_abs, worst


@pytest.mark.parametrize("task,n,offset", [("transport", 2, 0.0), ("rotation", 5, 0.8),
                                           ("rotation", 8, -0.6)])
def test_momentum_balance_over_episode(task, n, offset):
    w = World(task, n_agents=n, seed=11)
    resid, scale, contact_abs, worst = _balance(w, 150, offset)
    assert contact_abs > 1.0, "the scripted pusher must actually push (non-vacuous test)"
    assert np.all(np.abs(resid) <= TOL * (1 + scale)), (resid, scale)
    assert worst <= TOL


def test_dropping_one_agent_breaks_the_balance():
    """Negative control: the tolerance detects a single agent's missing contribution."""
    w = World("rotation", n_agents=5, seed=11)
    s = w.state
    total, p0 = np.zeros(3), w.payload_momentum()
    per_agent = np.zeros((5, 3))
    for _ in range(150):
        s = w.step(pusher(s, 0.8))
        per_agent += s.contact_impulse
        total += s.friction_impulse + np.r_[s.pivot_impulse, 0]
    k = np.abs(per_agent).sum(1).argmax()
    assert np.abs(w.payload_momentum() - p0 - total - per_agent.sum(0)).max() < 1e-6
    without_k = total + per_agent.sum(0) - per_agent[k]
    assert np.abs(w.payload_momentum() - p0 - without_k).max() > 1e-3


def _isolate_agents(w):
    """Move the agents far from the payload and from each other (test set-up only)."""
    for i, b in enumerate(w.agents):
        b.position = (50.0 + 5 * i, 50.0)
        b.velocity = (0.0, 0.0)
        w.space.reindex_shapes_for_body(b)


def test_kinetic_friction_and_stiction():
    w = World("transport", seed=1)
    _isolate_agents(w)
    mu, m, g = w.ground_mu, w.mass, w.task.physics.gravity
    w.payload.velocity = (0.5, 0.0)
    zero = np.zeros((2, 2))
    s = w.step(zero)
    # sliding: friction impulse = mu m g dT against the motion
    assert s.friction_impulse[0] == pytest.approx(-mu * m * g * w.dT, rel=1e-9)
    for _ in range(10):       # 0.5 / (mu g) = 0.51 s to stop
        s = w.step(zero)
    assert np.linalg.norm(s.payload_vel) < 1e-12
    p = s.payload_pos.copy()
    for _ in range(5):
        s = w.step(zero)
    assert np.allclose(s.payload_pos, p, atol=1e-12)
    # spinning: torque impulse = mu m g r_eff dT
    w.payload.angular_velocity = 10.0      # I w = 0.6 N m s > 0.21 N m s lost per period
    s = w.step(zero)
    r_eff = w.task.payload.friction_radius
    assert s.friction_impulse[2] == pytest.approx(-mu * m * g * r_eff * w.dT, rel=1e-9)


def test_one_agent_cannot_slide_the_transport_payload():
    """drive_force 8.6 N < mu m g = 9.8 N: pushing alone only rotates the payload at most."""
    w = World("transport", seed=2)
    t = w.task
    _isolate_agents(w)
    w.payload.angle = 0.0
    w.payload.position = (2.5, 2.5)
    w.space.reindex_shapes_for_body(w.payload)
    a = w.agents[0]
    a.position = (2.5 - 0.3266 - t.agent.radius - 0.05, 2.5)   # behind the base, facing +x
    a.angle = 0.0
    w.space.reindex_shapes_for_body(a)
    u = np.array([[0.4, 0.0], [0.0, 0.0]])
    for _ in range(10):        # the impact (1.1 kg at 0.4 m/s) may nudge it a few mm
        s = w.step(u)
    p = s.payload_pos.copy()
    for _ in range(20):
        s = w.step(u)
        assert np.linalg.norm(s.f[0]) > 0.9 * t.agent.drive_force   # it pushes with all it has
    assert np.linalg.norm(s.payload_pos - p) < 1e-4           # but cannot slide it alone


def test_commands_are_clipped_and_tracked():
    w = World("transport", seed=3)
    _isolate_agents(w)
    s = w.step(np.array([[5.0, 10.0], [-5.0, -10.0]]))
    assert np.array_equal(s.u, [[0.4, 2.0], [-0.4, -2.0]])
    for _ in range(3):
        s = w.step(np.array([[5.0, 10.0], [-5.0, -10.0]]))
    assert np.allclose(np.linalg.norm(s.agent_vel, axis=1), 0.4, rtol=1e-6)
    assert np.allclose(s.agent_omega, [2.0, -2.0], rtol=1e-6)
    with pytest.raises(ValueError, match="non-finite"):
        w.step(np.array([[np.nan, 0.0], [0.0, 0.0]]))
    with pytest.raises(ValueError, match="shape"):
        w.step(np.zeros((3, 2)))


def test_unicycle_without_lateral_slip():
    """A free agent at constant (v, w) runs on the circle of radius v/w, no side slip."""
    w = World("rotation", n_agents=3, seed=4)
    _isolate_agents(w)
    v, om = 0.2, 1.0
    u = np.array([[v, om], [0.0, 0.0], [0.0, 0.0]])
    s = w.step(u)
    start = s.agent_pos[0].copy()
    lat = []
    pts = []

    def hook(world, k):
        b = world.agents[0]
        th = b.angle
        vx, vy = b.velocity
        lat.append(abs(-math.sin(th) * vx + math.cos(th) * vy))
        pts.append(tuple(b.position))

    for _ in range(63):      # one full turn: 2 pi / 1.0 s
        s = w.step(u, substep_hook=hook)
    assert max(lat) < 1e-6
    pts = np.array(pts)
    centre = pts.mean(0)
    radius = np.linalg.norm(pts - centre, axis=1)
    assert np.allclose(radius, v / om, rtol=5e-3)
    assert np.linalg.norm(pts[-1] - start) < 0.01


def test_agents_never_teleport():
    """Free agents move at most v_max h per sub-step; in pushing contact within 1.5 v_max h."""
    for task, n in (("transport", 2), ("rotation", 8)):
        w = World(task, n_agents=n, seed=5)
        vmax, h = w.task.agent.v_max, w.h
        prev = {}
        worst = [0.0]

        def hook(world, k):
            for i, b in enumerate(world.agents):
                p = np.array(b.position)
                if i in prev:
                    worst[0] = max(worst[0], np.linalg.norm(p - prev[i]) / (vmax * h))
                prev[i] = p

        s = w.state
        for k in range(120):
            s = w.step(pusher(s, 0.7 if k % 30 < 20 else -0.7), substep_hook=hook)
        assert worst[0] <= 1.5, (task, worst[0])

    w = World("transport", seed=6)
    _isolate_agents(w)
    prev.clear()
    worst[0] = 0.0
    vmax, h = w.task.agent.v_max, w.h
    rng = np.random.default_rng(0)
    for k in range(60):
        w.step(rng.uniform(-1, 1, (2, 2)) * [1.0, 3.0], substep_hook=hook)
    assert worst[0] <= 1.0 + 1e-9


@pytest.mark.parametrize("task,n", [("transport", 2), ("rotation", 3), ("rotation", 8)])
def test_deterministic_for_a_seed(task, n):
    def run(seed):
        w = World(task, n_agents=n, seed=seed)
        rng = np.random.default_rng(99)
        s = w.state
        out = [s.agent_pos.copy()]
        for _ in range(40):
            s = w.step(pusher(s, 0.5) + rng.normal(0, 0.1, (n, 2)))
            out.append(np.concatenate([s.agent_pos.ravel(), s.payload_pos, [s.payload_yaw],
                                       s.f.ravel(), s.tau, s.friction_impulse]))
        return np.concatenate([np.ravel(o) for o in out])
    a, b, c = run(7), run(7), run(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a[:50], c[:50])
    w = World(task, n_agents=n, seed=7)
    s1 = w.reset(123)
    s2 = w.reset(123)
    assert np.array_equal(s1.agent_pos, s2.agent_pos) and s1.payload_yaw == s2.payload_yaw


def test_no_nan_under_random_commands():
    for task, n in (("transport", 2), ("rotation", 8)):
        w = World(task, n_agents=n, seed=9)
        rng = np.random.default_rng(1)
        for _ in range(100):
            s = w.step(rng.uniform(-1, 1, (n, 2)) * [0.5, 3.0])
            for name in ("payload_pos", "payload_vel", "agent_pos", "agent_vel", "f", "tau",
                         "friction_impulse", "pivot_impulse"):
                assert np.all(np.isfinite(getattr(s, name))), name


def test_pin_holds_the_bar():
    w = World("rotation", n_agents=8, seed=10)
    s = w.state
    dev = 0.0
    for _ in range(150):
        s = w.step(pusher(s, 0.9))
        dev = max(dev, np.linalg.norm(s.payload_pos - [2.0, 2.0]))
    assert dev < 2e-3
    assert np.abs(s.pivot_impulse).sum() > 0 and s.friction_impulse[:2].tolist() == [0, 0]


@pytest.mark.parametrize("task,n", [("transport", 2), ("rotation", 8), ("rotation", 3)])
def test_spawn_without_overlap(task, n):
    t = load_task(task)
    w = World(t, n_agents=n, seed=0)
    r, gap = t.agent.radius, t.spawn.clearance
    for seed in range(60):
        s = w.reset(seed)
        verts = w.payload_vertices()
        for i in range(n):
            assert point_polygon_distance(s.agent_pos[i], verts) >= r + gap - 1e-12
            for j in range(i):
                assert np.linalg.norm(s.agent_pos[i] - s.agent_pos[j]) >= 2 * r + gap - 1e-12
        if task == "transport":
            assert np.all((s.agent_pos >= 2.0) & (s.agent_pos <= 3.0))
            assert np.all((s.goal_pos >= 2.0) & (s.goal_pos <= 3.0))
            assert s.goal_yaw == s.payload_yaw                 # track_yaw: false
        else:
            assert 0.4 * math.pi <= s.payload_yaw <= 0.6 * math.pi
            assert s.goal_yaw in (0.0, math.pi)
            spots = np.array(t.spawn.agent_pos.spots)
            d = np.linalg.norm(s.agent_pos[:, None] - spots[None], axis=2).min(1)
            assert np.all(d <= t.spawn.agent_pos.jitter + 1e-12)


def test_randomization_is_seeded_and_bounded():
    t = load_task("rotation").with_randomization(True)
    w = World(t, n_agents=5, seed=0)
    vals = []
    for seed in range(20):
        w.reset(seed)
        vals.append((w.mass, w.moment, w.ground_mu, w.contact_mu))
        lo, hi = t.randomization.mass_scale
        assert lo * 20 <= w.mass <= hi * 20            # the task file's range of the bar's 20 kg
        assert w.payload.mass == pytest.approx(w.mass)
    w.reset(3)
    assert (w.mass, w.moment, w.ground_mu, w.contact_mu) == vals[3]
    assert len({v[0] for v in vals}) == 20
    masses = [v[0] for v in vals]           # 20 uniform draws reach into both outer tenths
    assert min(masses) < (lo + 0.1 * (hi - lo)) * 20 and max(masses) > (hi - 0.1 * (hi - lo)) * 20
    w0 = World("rotation", n_agents=5, seed=0)                  # off by default
    assert (w0.mass, w0.moment) == (20.0, 7.3)


def test_reset_empties_the_previous_space_before_dropping_it():
    """A reset builds a new pymunk space; the old one is emptied first so that its finaliser has
    no constraint to iterate (a constraint finalised inside that iteration aborted a CI run)."""
    from etcc_sim.physics import World
    w = World("rotation", n_agents=3, seed=0)
    old = w.space
    assert old.constraints and old.bodies and old.shapes
    w.reset(1)
    assert w.space is not old
    assert not old.constraints and not old.bodies and not old.shapes
    w.step(np.zeros((3, 2)))          # the new space works


def test_advance_then_finish_batch_is_step():
    """The public split of a step (``advance`` + ``finish_batch``, what BatchEnv does) gives
    exactly ``step``'s state."""
    from etcc_sim.physics import finish_batch
    a, b = World("rotation", 4, seed=3), World("rotation", 4, seed=3)
    for k in range(30):
        u = pusher(a.state, 0.5)
        sa = a.step(u)
        b.advance(b.clip(u))
        finish_batch([b], b.clip(u)[None])
        sb = b.state
        for f in ("agent_pos", "payload_pos", "payload_yaw", "f", "tau", "friction_impulse", "t"):
            assert np.array_equal(getattr(sa, f), getattr(sb, f)), (k, f)


@pytest.mark.parametrize("task,n", [("transport", 2), ("rotation", 3)])
def test_rebuild_replaces_the_agents_and_keeps_the_payload(task, n):
    """``rebuild`` (a robot joins or leaves): the agents given, the payload's pose and twist, the
    goal and t kept, no period quantity carried over; the impulse balance holds afterwards."""
    w = World(task, n_agents=n, seed=4)
    for _ in range(25):
        w.step(pusher(w.state, 0.3))
    s0 = w.state
    mom0 = w.payload_momentum()
    apos = np.vstack([s0.agent_pos, [[s0.payload_pos[0] + 1.5, s0.payload_pos[1] + 1.5]]])
    ayaw = np.append(s0.agent_yaw, 0.3)
    avel = np.vstack([s0.agent_vel, [[0.05, -0.02]]])
    s = w.rebuild(apos, ayaw, avel)
    assert w.n == n + 1 and s is w.state and s.n_agents == n + 1
    assert np.allclose(s.agent_pos, apos, atol=1e-12) and np.allclose(s.agent_yaw, ayaw)
    assert np.allclose(s.agent_vel, avel)
    assert np.array_equal(s.payload_pos, s0.payload_pos) and s.payload_yaw == s0.payload_yaw
    assert np.allclose(w.payload_momentum(), mom0)
    assert np.array_equal(s.goal_pos, s0.goal_pos) and s.goal_yaw == s0.goal_yaw and s.t == s0.t
    assert not s.f.any() and not s.u.any()
    resid, scale, contact, worst = _balance(w, 40, 0.3)
    assert worst <= TOL and contact > 0
    s = w.rebuild(s.agent_pos[1:], s.agent_yaw[1:])           # one leaves; the rest at rest
    assert w.n == n and not s.agent_vel.any()
    assert w.step(pusher(s)).agent_pos.shape == (n, 2)
