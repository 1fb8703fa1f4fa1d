"""The Move protocol (#21): every motion type states its own [C1] variation bound, and the bound holds.

References: the total variation of each joint measured on a fine sampling of the move (a lower estimate of the
true variation, so a bound below it is wrong), for trapezoid PTP, ruckig's jerk-limited PTP and linear moves."""

from __future__ import annotations

import numpy as np
import pytest

from cellplan.sim.moves import Limits, Move, joint_move


def measured_variation(move, ta, tb, n=4001):
    q, _ = move.at(np.linspace(ta, tb, n))
    return np.abs(np.diff(q, axis=0)).sum(axis=0)


LIM = Limits(np.full(3, 2.0), np.full(3, 8.0), np.full(3, 80.0), 1.0, 4.0)


@pytest.mark.parametrize("profile", ["trapezoid", "jerk_limited"])
def test_ptp_variation_bounds_the_motion(profile):
    mv = joint_move(np.array([0.0, 1.0, -0.5]), np.array([1.5, -0.2, 0.5]), LIM, 0.8, profile)
    rng = np.random.default_rng(5)
    for _ in range(20):
        ta, tb = np.sort(rng.uniform(-0.1, mv.duration + 0.1, 2))
        V = mv.variation(ta, tb)
        assert np.all(V >= measured_variation(mv, max(ta, 0), min(tb, mv.duration)) - 1e-9)
    t = np.linspace(0, mv.duration, 57)
    q, _ = mv.at(t)
    W = mv.sample_variations(t, q)
    assert W.shape == (56, 3)
    for k in range(56):
        assert np.all(W[k] >= measured_variation(mv, t[k], t[k + 1], 201) - 1e-9)


def test_linear_variation_bounds_the_motion():
    from cellplan.model import parse_cell
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.sim.moves import linear_move, robot_limits

    cell = parse_cell("robots:\n  - name: r\n    model: ur5e\n").cell
    kin = robot_kinematics(cell.robots[0], cell)
    ch = kin.tcp_chain
    q0 = np.radians([10, -100, 80, -70, -90, 20])
    from cellplan.kinematics import chain as K

    T0 = K.fk(ch, q0)
    T1 = T0.copy()
    T1[:3, 3] += [0.15, -0.1, 0.05]
    mv = linear_move(ch, q0, T0, T1, robot_limits(ch, 0.5))
    t = np.linspace(0, mv.duration, 40)
    q, _ = mv.at(t)
    W = mv.sample_variations(t, q)
    for k in range(39):
        assert np.all(W[k] >= measured_variation(mv, t[k], t[k + 1], 301) - 1e-9)
        assert np.allclose(W[k], mv.variation(t[k], t[k + 1]), atol=1e-12)
    rng = np.random.default_rng(5)  # the batched variations over random intervals: the single ones
    ta = rng.uniform(-0.05, mv.duration, 40)
    tb = ta + rng.uniform(0, 0.2, 40)
    assert np.allclose(mv.variations(ta, tb), [mv.variation(a, b) for a, b in zip(ta, tb)], atol=1e-12)


def test_a_move_type_without_its_bound_cannot_be_made():
    class Sloppy(Move):
        duration, q0, q1 = 1.0, np.zeros(1), np.ones(1)

        def at(self, t):
            return np.zeros((len(t), 1)), np.zeros((len(t), 1))

    with pytest.raises(TypeError):
        Sloppy()


def test_batched_variations_equal_the_single_ones():
    # Move.variations (all intervals at once) against Move.variation one by one, for a PTP and a linear move
    import numpy as np

    from cellplan.sim.moves import Limits, joint_move

    lim = Limits(np.array([1.0, 2.0]), np.array([3.0, 5.0]), None, 1.0, 2.0)
    mv = joint_move(np.zeros(2), np.array([1.0, -0.5]), lim)
    rng = np.random.default_rng(3)
    ta = rng.uniform(-0.1, mv.duration, 50)
    tb = ta + rng.uniform(0, 0.3, 50)
    batch = mv.variations(ta, tb)
    single = np.array([mv.variation(a, b) for a, b in zip(ta, tb)])
    assert np.allclose(batch, single, atol=1e-12)


def _built(name):
    """A move of motion ``name`` built by its row of sim.motions.MOTIONS on a UR5e: from q0 to a target 180 mm
    away (a circular move through a point 60 mm off the chord)."""
    from cellplan.model import parse_cell
    from cellplan.model.steps import Instruction
    from cellplan.sim.motions import MOTIONS, Leg
    from cellplan.sim.program import ProgramBuilder

    cell = parse_cell("robots:\n  - name: r\n    model: ur5e\n").cell
    b = ProgramBuilder(cell, cell.robots[0])
    q0 = np.radians([10, -100, 80, -70, -90, 20])
    T0 = b.tcp_at(q0)
    T1, Tv = T0.copy(), T0.copy()
    T1[:3, 3] += [0.15, -0.1, 0.0]
    Tv[:3, 3] += [0.075 + 0.05 * 0.55, -0.05 + 0.05 * 0.83, 0.0]  # the chord's middle, 50 mm across it
    x = Instruction("r", "move", "step 1", motion=name, speed=0.8, move_what="the move")
    q1 = b.solve(T1, q0, "program", "step 1")
    mv = MOTIONS[name].build(b, Leg(q0, T0, T1, q1, x, Tv))
    assert isinstance(mv, MOTIONS[name].move) and not getattr(mv, "problems", [])
    return mv


def _motion_names():
    from cellplan.sim.motions import MOTIONS

    return list(MOTIONS)


@pytest.mark.parametrize("name", _motion_names())
def test_every_motion_s_bounds_hold(name):
    """Every row of the motion table (#38): its [C1] variation bound over random intervals and between consecutive
    samples at least the variation measured on a fine sampling, the batched variations the single ones, and its
    rate bound at least the measured |dq/dt|."""
    mv = _built(name)
    assert mv.duration > 0
    rng = np.random.default_rng(7)
    ta = rng.uniform(-0.05, mv.duration, 30)
    tb = ta + rng.uniform(0, mv.duration / 3, 30)
    for a, b in zip(ta, tb):
        assert np.all(mv.variation(a, b) >= measured_variation(mv, max(a, 0), min(b, mv.duration), 801) - 1e-9)
    assert np.allclose(mv.variations(ta, tb), [mv.variation(a, b) for a, b in zip(ta, tb)], atol=1e-12)
    t = np.linspace(0, mv.duration, 41)
    q, _ = mv.at(t)
    W = mv.sample_variations(t, q)
    for k in range(40):
        assert np.all(W[k] >= measured_variation(mv, t[k], t[k + 1], 201) - 1e-9)
    tt = np.linspace(0, mv.duration, 4001)
    qq, _ = mv.at(tt)
    X = mv.rate_bounds()[0]
    assert np.all(np.abs(np.diff(qq, axis=0)) / np.diff(tt)[:, None] <= X[None, :] + 1e-9)


def test_a_track_s_batched_joints_and_variations_are_the_single_ones_and_bound_the_motion():
    """Track.qs and Track.variations (all times, all intervals at once: the stack check's far intervals) against
    Track.q and Track.variation one by one, on a track with a fly-by overlap of two moves, a stand-still between
    moves and a jump: the same, and at least the variation measured on a fine sampling of q."""
    from cellplan.sim.track import Segment, Track

    lim = Limits(np.full(3, 2.0), np.full(3, 8.0), None, 1.0, 4.0)
    a = joint_move(np.zeros(3), np.array([1.0, -0.5, 0.2]), lim)
    b = joint_move(a.q1, np.array([0.2, 0.4, 0.2]), lim)
    c = joint_move(b.q1 + 0.05, np.array([0.0, 0.0, 1.0]), lim)  # starts 0.05 rad off where b ended: a jump
    sb = a.duration - 0.1  # b starts 0.1 s before a ends (the overlap superposes)
    sc = sb + b.duration + 0.3
    tr = Track("r", np.zeros(3), [Segment(0.0, a.duration, a, None), Segment(sb, sb + b.duration, b, None),
                                  Segment(sc, sc + c.duration, c, None)])
    end = sc + c.duration
    t = np.concatenate([np.linspace(-0.2, end + 0.2, 301), [sb, sb + b.duration, sc]])
    assert np.allclose(tr.qs(t), [tr.q(float(x)) for x in t], atol=1e-12)
    x = sb + 0.05  # inside the overlap, by hand: q_a(x) + q_b(x - sb) - q_b(0)
    assert np.allclose(tr.qs(np.array([x]))[0], a.position(x) + b.position(x - sb) - b.q0, atol=1e-12)
    rng = np.random.default_rng(11)
    lo = rng.uniform(-0.1, end, 60)
    hi = lo + rng.uniform(0, end / 3, 60)
    V = tr.variations(lo, hi)
    assert np.allclose(V, [tr.variation(float(p), float(q)) for p, q in zip(lo, hi)], atol=1e-12)
    for p, q, v in zip(lo, hi, V):
        qq = tr.qs(np.linspace(p, q, 2001))
        assert np.all(v >= np.abs(np.diff(qq, axis=0)).sum(axis=0) - 1e-9)
    assert tr.variations(np.zeros(0), np.zeros(0)).shape == (0, 3)
    # times and a partition's pieces in increasing order (the far intervals' grid): each move's a slice of them
    ts = np.sort(t)
    assert np.allclose(tr.qs(ts), [tr.q(float(x)) for x in ts], atol=1e-12)
    grid = np.concatenate([np.linspace(-0.2, sb, 7), np.linspace(sb, sc + 0.1, 40)[1:], [end, end + 0.5]])
    assert np.allclose(tr.variations(grid[:-1], grid[1:]),
                       [tr.variation(float(p), float(q)) for p, q in zip(grid[:-1], grid[1:])], atol=1e-12)
