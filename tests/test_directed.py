"""[C9] the directed bound (collision/directed.py, docs/collision.md): hand-worked on a Cartesian gantry, and held
to the true distance along random UR5e motions (a bound above the distance somewhere in the interval is unsound)."""

from __future__ import annotations

import numpy as np
import pytest

from cellplan.collision.bodies import environment, nearest_pieces, robot_bodies
from cellplan.collision.directed import axes_of, nearest_directed, revolute, side_bound
from cellplan.kinematics.links import joint_variation_to_moving
from cellplan.model import parse_cell

GANTRY = """
robots:
  - name: g
    kinematics:
      vector:
        joints:
          - {name: x, type: T, e: x, limits: [-2000, 2000], velocity: 1000, acceleration: 5000}
          - {name: y, type: T, e: y, limits: [-2000, 2000], velocity: 1000, acceleration: 5000}
          - {name: z, type: T, e: z, limits: [-2000, 2000], velocity: 1000, acceleration: 5000}
          - {name: c, type: R, e: z, limits: [-180, 180], velocity: 180, acceleration: 900}
        end: [0, 0, 0]
    links: [{link: 4, shapes: [{kind: box, size: [100, 100, 100]}]}]
    home: [0, 0, 0, 0]
    program: [{move: {joints: [0, 0, 0, 0]}}]
obstacles:
  - {name: block, kind: box, size: [100, 100, 100], pose: {xyz: [%s]}}
cycle: {units: 1}
"""

UR5E = """
robots:
  - name: r
    model: ur5e
    home: [0, -90, 90, -90, -90, 0]
    program: [{move: {joints: [0, -90, 90, -90, -90, 0]}}]
obstacles:
  - {name: block, kind: box, size: [300, 200, 400], pose: {xyz: [450, 150, 200], rpy: [10, 0, 30]}}
cycle: {units: 1}
"""


def _scene(text):
    cell = parse_cell(text).cell
    rb = robot_bodies(cell, cell.robots[0])
    fixed = environment(cell)[0]
    for p in fixed.pieces:
        p.place(np.eye(4))
    return rb, fixed


def _at(rb, body, q):
    """Place ``body``'s pieces at joint values ``q`` (dof,); the world link frames."""
    frames = rb.frames(np.asarray(q, float)[None])[0]
    for p in body.pieces:
        p.place(frames[body.link])
    return frames


def _bound(rb, body, fixed, qa, qb):
    """[C9] from the end ``qa`` of a joint-space line qa -> qb (each joint monotone: its variation |qb - qa|)."""
    frames = _at(rb, body, qa)
    n = len(rb.kin.chain.types)
    rev = revolute(rb.kin.chain.types)
    got, cert = nearest_directed(body.pieces, fixed.pieces, axes_of(frames, n), rev)
    V = joint_variation_to_moving(rb.kin.chain, np.abs(np.asarray(qb, float) - qa))
    return got[0][0], cert, side_bound(cert, rb.coefficients(body), V, rev)


@pytest.mark.parametrize("block, qb, expect_mm", [
    ("0, 0, -121", [1.0, 0.6, 0.0, 1.5], 21.0),  # across the top of the block 21 mm below, turning about z: 21 mm
    ("121, 0, 0", [0.0, 0.0, -0.8, 0.0], 21.0),  # down beside a block 21 mm off to the side: 21 mm
    ("0, 0, -121", [0.0, 0.0, -0.010, 0.0], 11.0),  # 10 mm down towards it: 21 - 10
])
def test_a_gantry_moving_across_its_nearest_direction_keeps_its_distance(block, qb, expect_mm):
    """Hand-worked: the boxes' faces are parallel and 21 mm apart, the direction between them is a world axis. A
    prismatic joint across it moves no point along it (κ = |u·e| = 0), the turn about z neither (κ = |u × z| = 0
    for vertical u; 1 for horizontal u, where the 4th joint does not turn: V = 0); [C2] alone proves nothing over
    a move of 0.8 m or more."""
    rb, fixed = _scene(GANTRY % block)
    body = next(b for b in rb.bodies if b.link == 4)
    d, cert, low = _bound(rb, body, fixed, np.zeros(4), qb)
    assert d == pytest.approx(0.021, abs=1e-9)
    assert low == pytest.approx(expect_mm / 1e3, abs=1e-9)
    L = float(rb.coefficients(body) @ np.abs(qb))
    if L > 0.5:
        assert (2 * d - L) / 2 < 0  # [C2]'s bound of the same interval


def _true_min(rb, body, fixed, qa, qb, n=400):
    """The smallest distance sampled along qa -> qb (closest points' distance: at least the true distance)."""
    best = np.inf
    for s in np.linspace(0.0, 1.0, n):
        _at(rb, body, qa + s * (qb - qa))
        (low, p1, p2), _, _ = nearest_pieces(body.pieces, fixed.pieces)
        best = min(best, 0.0 if p1 is None or low <= 0 else float(np.linalg.norm(p2 - p1)))
    return best


def _ur5e_moves(seed: int, n: int):
    """``n`` random joint-space moves (qa, qb) of one or two UR5e joints by up to 0.6 rad about a pose near home."""
    rng = np.random.default_rng(seed)
    home = np.radians([0, -90, 90, -90, -90, 0])
    for _ in range(n):
        qa = home + rng.uniform(-0.6, 0.6, 6)
        qb = qa.copy()
        js = rng.choice(6, size=rng.integers(1, 3), replace=False)
        qb[js] += rng.uniform(-0.6, 0.6, len(js))
        yield qa, qb


def test_the_directed_bound_never_exceeds_the_distance_along_a_ur5e_motion():
    """Random joint-space moves of one or two of the UR5e's joints (UR's meshes) near a tilted box: from either
    end, the [C9] bound is never above the distance sampled densely in between, and over some of them it proves
    more than [C2]'s (d(a) + d(b) - L) / 2. (Swapping the prismatic and revolute κ breaks the first on 1 in 10.)"""
    rb, fixed = _scene(UR5E)
    tighter = checked = 0
    for qa, qb in _ur5e_moves(9, 40):
        for body in [b for b in rb.bodies if b.link and b.link >= 2]:
            da, ca, la = _bound(rb, body, fixed, qa, qb)
            db, cb, lb = _bound(rb, body, fixed, qb, qa)
            if ca is None or cb is None:
                continue
            true = _true_min(rb, body, fixed, qa, qb, 100)
            assert la <= true + 1e-9 and lb <= true + 1e-9, (body.name, la, lb, true)
            L = float(rb.coefficients(body) @ joint_variation_to_moving(rb.kin.chain, np.abs(qb - qa)))
            checked += 1
            tighter += max(la, lb) > (da + db - L) / 2
    assert checked >= 100 and tighter >= checked // 20, (checked, tighter)


def test_a_joint_turned_by_the_joints_before_it_counts_their_turn():
    """Hand-worked θ: a revolute joint (κ = 1, c = 2 m) turning 0.5 rad ahead of a prismatic one whose axis is
    across the direction (κ = 0) moving 1 m: L_u = 2 x 1 x 0.5 + 1 x min(1, 0 + 0.5) x 1 = 1.5 m; a pair 2 m apart
    along u keeps 0.5 m, and [C1]'s whole motion (2 m) bounds the pieces not looked at (3 m away: 1 m)."""
    cert = (np.array([2.0]), np.array([2.0]), np.array([[1.0, 0.0]]), 3.0)
    rev = np.array([True, False])
    assert side_bound(cert, np.array([2.0, 1.0]), np.array([0.5, 1.0]), rev) == pytest.approx(0.5)
    assert side_bound(cert[:3] + (2.2,), np.array([2.0, 1.0]), np.array([0.5, 1.0]), rev) == pytest.approx(0.2)


def test_a_pair_beyond_the_nearest_that_cannot_be_told_from_touching_stays_in_the_rest(monkeypatch):
    """Three spheres (r 50 mm) on a one-axis gantry against a fixed sphere (r 100 mm): 20 mm above it (the nearest),
    25 mm beside it along the gantry's axis, 50 mm off along y. When the pair beside it cannot be told from touching
    (piece_distance 0) it is bounded by its spheres, 25 mm, less the 10 mm the gantry moves towards it: 15 mm, the
    true minimum (the pair the loop stops at, 50 mm, must not replace it). Found by a review of [C9]."""
    import fcl

    from cellplan import transforms as tf
    from cellplan.collision import directed
    from cellplan.collision.bodies import Piece, piece_distance

    fixed = [Piece(fcl.Sphere(0.1), np.eye(4), 0.1)]
    r = 0.05
    above, beside, off = (Piece(fcl.Sphere(r), tf.trans(xyz), r)
                          for xyz in ([0, 0, 0.17], [0.175, 0, 0], [0, 0.2, 0]))
    for p in (above, beside, off):
        p.place(np.eye(4))
    monkeypatch.setattr(directed, "piece_distance",
                        lambda pa, pb, req: (0.0, None, None) if pa is beside else piece_distance(pa, pb, req))
    rev = np.array([False])
    got, cert = directed.nearest_directed([above, beside, off], fixed, np.array([[1.0, 0.0, 0.0]]), rev)
    assert got[0][0] == pytest.approx(0.020)
    assert side_bound(cert, np.array([1.0]), np.array([0.010]), rev) == pytest.approx(0.015)


def _gap_bound(rb, body, fixed, qa, qb):
    """[C9] from the boxes along the world axes at the end ``qa`` of qa -> qb (collision.directed.gap_certificate:
    the body's link-local box turned into the world, the fixed pieces' world boxes): the bound and the gaps' least."""
    from cellplan.collision.bounds import world_box
    from cellplan.collision.directed import gap_certificate
    from cellplan.collision.measure import body_box
    from cellplan.collision.placed import View

    frames = _at(rb, body, qa)
    n = len(rb.kin.chain.types)
    rev = revolute(rb.kin.chain.types)
    boxes = [world_box(p) for p in fixed.pieces]
    view = View(fixed, (), (), boxes=tuple(np.array([b[k] for b in boxes]) for k in (0, 1)))
    G = view.gaps(*body_box(body, frames[body.link]))
    low = np.sqrt((G * G).sum(axis=1))
    if not (low > 0).any():
        return None, None
    cert = gap_certificate(G, low, axes_of(frames, n), rev)
    V = joint_variation_to_moving(rb.kin.chain, np.abs(np.asarray(qb, float) - qa))
    return float(low.min()), side_bound(cert, rb.coefficients(body), V, rev)


_CORNER = float(np.sqrt(2 * 50.0 ** 2 + 21.0 ** 2))  # mm: the gap off a corner, 50 x 50 mm across and 21 mm down


@pytest.mark.parametrize("block, qb, gap_mm, expect_mm", [
    ("0, 0, -121", [1.0, 0.6, 0.0, 0.0], 21.0, 21.0),  # across the top of the block 21 mm below
    ("121, 0, 0", [0.0, 0.0, -0.8, 0.0], 21.0, 21.0),  # down beside it, 21 mm off to the side
    ("0, 0, -121", [0.0, 0.0, -0.010, 0.0], 21.0, 11.0),  # 10 mm down towards it
    ("150, 150, -121", [0.0, 0.0, -0.010, 0.0], _CORNER, _CORNER - 10.0 * 21.0 / _CORNER),  # off a corner, 10 down
])
def test_the_boxes_gap_bounds_the_distance_along_its_own_direction(block, qb, gap_mm, expect_mm):
    """Hand-worked on the gantry's 100 mm cube, from the boxes alone (no exact distance, a stack's far samples): the
    gap vector is across the faces (or from the corner), and only the motion along it counts: 21 mm across a face
    whatever the gantry does across it, 21 - 10 mm moving 10 mm towards it, and off a corner (gap (50, 50, 21) mm,
    73.8 mm) 73.8 - 10 x 21 / 73.8 = 70.9 mm, which [C1]'s whole motion (10 mm) would give as 63.8."""
    rb, fixed = _scene(GANTRY % block)
    body = next(b for b in rb.bodies if b.link == 4)
    gap, low = _gap_bound(rb, body, fixed, np.zeros(4), qb)
    assert gap == pytest.approx(gap_mm / 1e3, abs=1e-9)
    assert low == pytest.approx(expect_mm / 1e3, abs=1e-9)


def test_the_boxes_gap_bound_never_exceeds_the_distance_along_a_ur5e_motion():
    """Random joint-space moves of one or two UR5e joints near a tilted box (UR's meshes): from either end, the [C9]
    bound from the boxes along the world axes is never above the distance sampled densely in between."""
    rb, fixed = _scene(UR5E)
    checked = 0
    for qa, qb in _ur5e_moves(11, 30):
        for body in [b for b in rb.bodies if b.link and b.link >= 2]:
            _, la = _gap_bound(rb, body, fixed, qa, qb)
            _, lb = _gap_bound(rb, body, fixed, qb, qa)
            if la is None or lb is None or max(la, lb) <= 0:
                continue
            true = _true_min(rb, body, fixed, qa, qb, 100)
            assert la <= true + 1e-9 and lb <= true + 1e-9, (body.name, la, lb, true)
            checked += 1
    assert checked >= 40, checked


def test_no_gap_among_the_nearest_boxes_gives_no_certificate():
    """A body's ball 0.42 m from a part's box whose box along the world axes overlaps the body's (its corner sticks out
    past the ball): no direction to bound along, so no certificate (the check then keeps [C2]), never an empty one
    that [C9] would fail on (found by a review); beside a near box with a gap, the overlapping one is the rest."""
    from cellplan.collision.directed import gap_certificate

    axes, rev = np.array([[1.0, 0.0, 0.0]]), np.array([False])
    assert gap_certificate(np.zeros((1, 3)), np.array([0.422]), axes, rev) is None
    cert = gap_certificate(np.array([[0.0, 0.0, 0.0], [0.0, 0.3, 0.0]]), np.array([0.31, 0.30]), axes, rev)
    assert cert is not None
    seps, dists, kappa, rest = cert
    assert seps.tolist() == [0.3] and dists.tolist() == [0.30] and rest == 0.31
    assert side_bound(cert, np.array([1.0]), np.array([0.05]), rev) == pytest.approx(0.26)  # the rest less 0.05
