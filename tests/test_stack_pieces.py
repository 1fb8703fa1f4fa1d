"""A station's placed parts as one body (collision.placed.Stack, #37): the nearest-pieces query that skips pairs by
lower bounds gives the brute-force minimum over every piece pair, and the box bounds it skips by are bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest

fcl = pytest.importorskip("fcl")

from cellplan.collision.bodies import Piece, capsule_between, convex_piece, nearest_pieces, piece_distance  # noqa: E402
from cellplan.collision.placed import Placed, Stack, View  # noqa: E402


def _box(rng, centre):
    side = rng.uniform(0.05, 0.3, 3)
    a = rng.uniform(-math.pi, math.pi)
    H = np.eye(4)
    H[:2, :2] = [[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]
    H[:3, 3] = centre
    p = Piece(fcl.Box(*side), H, float(np.linalg.norm(side) / 2))
    p.place(np.eye(4))
    return p


def test_nearest_pieces_is_the_brute_force_minimum():
    rng = np.random.default_rng(7)
    req = fcl.DistanceRequest(enable_nearest_points=True)
    for _ in range(60):
        stack = [_box(rng, rng.uniform(-0.6, 0.6, 3)) for _ in range(rng.integers(2, 12))]
        a = rng.uniform(-1, 1, 3)
        cap = capsule_between(a, a + rng.uniform(-0.3, 0.3, 3), float(rng.uniform(0.01, 0.08)))
        cap.place(np.eye(4))
        mine = [cap, _box(rng, a + 0.1)]
        brute = min(piece_distance(x, y, req)[0] for x in mine for y in stack)
        got = nearest_pieces(mine, stack)[0][0]
        assert got == pytest.approx(brute, abs=1e-9)
        # with the stack's box bounds of a ball holding all of `mine` (what collision.cycle gives it)
        c = np.mean([p.M3[:, 3] for p in mine], axis=0)
        r = max(float(np.linalg.norm(p.M3[:, 3] - c)) + p.gr for p in mine)
        st = Stack(None, [Placed(type("B", (), {"pieces": stack, "name": "x"})(), 0.0, 1.0)])
        st.body = type("B", (), {"name": "s", "owner": "s (placed)", "source": ""})()
        view = st.view(type("I", (), {"robot": "r", "body": type("b", (), {"kind": "link"})()})(), (0,))
        assert isinstance(view, View)
        low = view.lows(c, r)
        exact = [min(piece_distance(x, y, req)[0] for x in mine) for y in stack]
        assert np.all(low <= np.array(exact) + 1e-12)  # bounds, never more than the distance
        assert nearest_pieces(mine, stack, low)[0][0] == pytest.approx(brute, abs=1e-9)


def test_a_stack_counts_only_the_parts_lying_there():
    # two parts: one put at 1 s and taken at 3 s, one put at 2 s (to the end); the gripper of robot r may touch the
    # first from 1 to 1.5 s (its own put)
    a = Placed(None, 1.0, 3.0, [("r", 1.0, 1.5)])
    b = Placed(None, 2.0, math.inf)
    st = Stack(None, [a, b])
    assert st.present(0.5) == ()
    assert st.present(1.2) == (0,) and st.present(1.2, "r") == () and st.present(1.2, "q") == (0,)
    assert st.present(2.5) == (0, 1) and st.present(4.0) == (1,)
    assert st.present_over(1.2, 1.4, "r") == () and st.present_over(1.2, 2.1, "r") == (0, 1)
    assert sorted(st.times()) == [1.0, 2.0, 3.0]


def test_a_pieces_world_box_holds_its_surface_tightly():
    # safety.bounds.world_box against trimesh's own meshes of the same box, capsule and cylinder and the hull's own
    # vertices, placed at random poses: every surface point inside the box, and the box no larger than the points'
    # box by more than the meshes' chord error (64 sections: r (1 - cos(pi / 64)))
    trimesh = pytest.importorskip("trimesh")
    from scipy.spatial import ConvexHull
    from scipy.spatial.transform import Rotation

    from cellplan.collision.bounds import world_box

    rng = np.random.default_rng(3)
    for k in range(40):
        H = np.eye(4)
        H[:3, :3] = Rotation.random(random_state=k).as_matrix()
        H[:3, 3] = rng.uniform(-1, 1, 3)
        kind, slack = k % 4, 1e-9
        if kind == 0:
            side = rng.uniform(0.05, 0.4, 3)
            p, pts = Piece(fcl.Box(*side), np.eye(4), 0.4), trimesh.creation.box(extents=side).vertices
        elif kind == 1:
            r, length = float(rng.uniform(0.01, 0.1)), float(rng.uniform(0.05, 0.5))
            p = Piece(fcl.Capsule(r, length), np.eye(4), 0.4)
            pts, slack = trimesh.creation.capsule(height=length, radius=r, count=[64, 64]).vertices, r * (1 - math.cos(math.pi / 32))
        elif kind == 2:
            r, length = float(rng.uniform(0.01, 0.1)), float(rng.uniform(0.05, 0.5))
            p = Piece(fcl.Cylinder(r, length), np.eye(4), 0.4)
            pts, slack = trimesh.creation.cylinder(radius=r, height=length, sections=64).vertices, r * (1 - math.cos(math.pi / 64))
        else:
            v = rng.uniform(-0.2, 0.2, (12, 3))
            h = ConvexHull(v)
            p, pts = convex_piece(v[h.vertices], np.searchsorted(h.vertices, h.simplices), np.eye(4)), v[h.vertices]
        p.place(H)
        lo, hi = world_box(p)
        w = pts @ H[:3, :3].T + H[:3, 3]
        assert np.all(w >= lo - 1e-12) and np.all(w <= hi + 1e-12)
        assert np.all(lo >= w.min(axis=0) - slack - 1e-12) and np.all(hi <= w.max(axis=0) + slack + 1e-12)


def test_an_interval_does_not_take_samples_whose_bodies_changed_at_its_start():
    # a part put at 1 s that the robot body touches then (distance |t - 1| / 2 while it lies there, 1 m before):
    # the interval [1, 2] must sample its own start (the bodies there changed) and find the contact at 1 s; taking
    # the right-end sample of [0, 1] (1 m, without the part) would pass it
    from cellplan.collision import intervals
    from cellplan.collision.advance import coarse_tolerance

    state = {}

    def active(a, b):
        state["now"] = (a + b) / 2
        return np.ones(1, bool)

    def place(t):
        state["t"] = t

    def distance(k):
        return (abs(state["t"] - 1.0) * 0.5, None, None) if state["now"] > 1.0 else (1.0, None, None)

    def bound(a, b):
        return np.array([0.5 * (b - a)])

    same = lambda a, b, c: (a + b) / 2 > 1.0 or (b + c) / 2 <= 1.0  # noqa: E731 - the part is put at 1 s
    out = intervals.advance_dedup(1, place, distance, bound, [0.0, 1.0, 2.0], 1e-5, active, lambda a, b: None, [],
                               None, None, coarse_tolerance, None, None, same)
    assert out[0].contact_time == pytest.approx(1.0)


def test_skipping_far_intervals_changes_no_finding_and_no_bound_below_the_truth(monkeypatch):
    """placed.far_intervals leaves out the intervals of a stack pair proven farther than its minimum less 90 % of the
    figure's tolerance: the palletizer's contacts are those of the check that looks at every interval; each row's
    proven lower bound is never above the other check's sampled minimum (an exact distance: the truth is at most
    that), its own minimum never below the other's lower bound, and a stack's row still within its tolerance (the
    intervals left out give their bound); fewer distances are taken."""
    from cellplan.collision.advance import figure_tolerance
    from cellplan.collision import cycle
    from cellplan.model import load_cell
    from cellplan.sim.simulate import simulate

    from .conftest import CELLS

    cell = load_cell(CELLS / "palletizer_interlocked.yaml").cell
    cell = cell.model_copy(update={"cycle": cell.cycle.model_copy(update={"units": 12})})
    res = simulate(cell)
    real, floors = cycle.far_intervals, {}

    def far(pairs, *a, **k):  # what it proved of the intervals it left out: each row's lower bound is at most that
        skip, low = real(pairs, *a, **k)
        floors.update({str(A.body.name): x for (A, _), x in zip(pairs, low)})
        return skip, low

    monkeypatch.setattr(cycle, "far_intervals", far)
    fast = cycle.certify_cycle(cell, res)
    assert any(np.isfinite(x) for x in floors.values())
    for c in fast.clearance:
        assert "placed" not in str(c.b) or c.lower_bound <= floors[str(c.a)], str(c.a)
    monkeypatch.setattr(cycle, "far_intervals", lambda pairs, *a, **k: ({}, np.full(len(pairs), np.inf)))
    full = cycle.certify_cycle(cell, res)
    assert [(c.time, c.a, c.b) for c in fast.collisions] == [(c.time, c.a, c.b) for c in full.collisions]
    rows = {(str(c.a), str(c.b)): c for c in full.clearance}
    assert any("placed" in b for _, b in rows)
    by_pair = {(str(c.a), c.b.owner): c for c in full.clearance}  # a stack's row names its nearest part
    for c in fast.clearance:
        f = rows.get((str(c.a), str(c.b))) or by_pair[(str(c.a), c.b.owner)]
        assert "placed" in str(c.b) or (c.min_distance, c.time, c.lower_bound) == (f.min_distance, f.time,
                                                                                 f.lower_bound)
        assert c.lower_bound <= f.min_distance + 1e-12 and f.lower_bound <= c.min_distance + 1e-12
        assert c.lower_bound <= c.min_distance + 1e-12
        if "placed" in str(c.b):
            assert c.lower_bound >= c.min_distance - figure_tolerance(c.min_distance) - 1e-12
    assert fast.evaluations < full.evaluations


def test_a_stacks_rows_are_figures_to_their_tolerance():
    """A stack's pairs are certified in one pass to the report's figure tolerance with exact samples (their
    intervals never repeat: a coarse first pass saves nothing): on the machine-tending example every row with a
    placed part has its proven lower bound within 0.5 mm + 5 % of its minimum (rows with none: the held blank
    and the mill's own blank never exist together). Before, a row such as arm/link3 to the blank in the mill was
    coarse: 269.2 mm, proven only above 239.1 mm."""
    from cellplan.collision import cycle
    from cellplan.collision.advance import figure_tolerance
    from cellplan.model import load_cell
    from cellplan.sim.simulate import simulate

    from .conftest import CELLS

    cell = load_cell(CELLS / "machine_tending.yaml").cell
    cell = cell.model_copy(update={"cycle": cell.cycle.model_copy(update={"units": 3})})
    rep = cycle.certify_cycle(cell, simulate(cell))
    rows = [c for c in rep.clearance if "placed" in str(c.b) and math.isfinite(c.min_distance)]
    assert rows
    for c in rows:
        assert c.lower_bound >= c.min_distance - figure_tolerance(c.min_distance) - 1e-12, (str(c.a), str(c.b))


def test_a_far_span_is_bounded_by_the_motion_along_the_boxes_gap():
    """placed._gaps and _lows, hand-worked: a 10 cm cube on a prismatic axis along world x passes 15 cm over a part's
    box (top at z = 0.2 m) from x = -0.05 to 0.05 m. At both ends the gap is (0, 0, -0.15): [C9] along it moves
    nothing (κ = |u·e_x| = 0), so the span is at least 0.15 m from the part, the true minimum; [C2] alone gives only
    (0.15 + 0.15 - 0.1) / 2 = 0.1 m. The same axis as a revolute joint (κ = |u × e_x| = 1) with c = 0.2 m turning
    by 0.5 rad moves 0.1 m along u: 0.15 - 0.1 = 0.05 m, below [C2]'s 0.2 x 0.5 = 0.1 m -> (0.3 - 0.1) / 2 = 0.1 m."""
    from cellplan.collision.directed import c_terms, turned
    from cellplan.collision.placed import _gaps, _lows

    R = np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]])  # link 1's z axis (the joint's) along world x

    def frames(x):
        F = np.tile(np.eye(4), (2, 1, 1))
        F[1, :3, :3], F[1, :3, 3] = R, (x, 0.0, 0.4)
        return F

    box = (np.array([[-0.1, -0.1, 0.0]]), np.array([[0.1, 0.1, 0.2]]), np.zeros(3), np.full(3, 0.05), 1)
    F = np.array([frames(-0.05), frames(0.05)])
    for rev, c, V, want in ((False, 1.0, 0.1, 0.15), (True, 0.2, 0.5, 0.1)):
        g, kappa = _gaps(box, F, np.array([rev]))
        assert g[:, 0] == pytest.approx([0.15, 0.15])
        assert kappa[:, 0, 0] == pytest.approx([1.0 if rev else 0.0] * 2, abs=1e-12)
        cv = c_terms(np.array([c]), np.array([V]))
        low = _lows(g[0], g[1], kappa[0], kappa[1], cv, turned(np.array([V]), np.array([rev])))
        assert low[0] == pytest.approx(want)
    far = np.array([frames(-0.5), frames(0.5)])  # across the part: the gap (0.35, 0, -0.15), |u·e_x| = 0.919
    g, kappa = _gaps(box, far, np.array([False]))
    assert g[:, 0] == pytest.approx([math.hypot(0.35, 0.15)] * 2)
    assert kappa[0, 0, 0] == pytest.approx(0.35 / math.hypot(0.35, 0.15))
    assert _lows(g[0], g[1], kappa[0], kappa[1], c_terms(np.array([1.0]), np.array([1.0])), np.zeros(1))[0] < 0.15


def test_a_far_span_with_an_unbounded_coefficient_is_never_proven():
    """A joint whose [C1] coefficient has no bound (c = inf) and whose axis is along the gap (κ = 0) makes [C9]'s
    term 0 x inf: not a proof. A cube 0.1 m over a part's box, a revolute joint about z (c = inf) then a prismatic
    one along z lowering it 1 m through the part: the interval is not left out (review of #37: it was, its NaN bound
    taken as far)."""
    from cellplan.collision.directed import c_terms, turned
    from cellplan.collision.placed import _gaps, _lows, _proven

    def frames(z):
        F = np.tile(np.eye(4), (3, 1, 1))
        F[2, :3, 3] = (0.0, 0.0, z)
        return F

    rev = np.array([True, False])
    box = (np.array([[-0.1, -0.1, 0.0]]), np.array([[0.1, 0.1, 0.2]]), np.zeros(3), np.full(3, 0.05), 2)
    D, K = _gaps(box, np.array([frames(0.35), frames(0.35)]), rev)
    assert D[:, 0] == pytest.approx([0.1, 0.1])
    c, V = np.array([np.inf, 1.0]), np.array([0.1, 1.0])
    low = _lows(D[0], D[1], K[0], K[1], c_terms(c, V), turned(V, rev))
    assert not low[0] > 0.01

    def variations(a, b):
        return np.tile(V / 16, (len(a), 1))

    todo = [(0, 0, 0.0, 1.0, float(D[0, 0]), float(D[1, 0]), np.array([True]))]
    assert _proven(todo, {0: (box, 0.01, D, K)}, lambda t: np.array([frames(0.35)] * len(t)), variations,
                   c[None], rev) == []
