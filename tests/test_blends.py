"""Blends as certified ([C7], docs/collision.md): every corner path a controller may take inside a blend region,
on a hand-worked corner of a three-axis gantry (#39)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cellplan.model import parse_cell
from cellplan.collision.blends import blend_corners
from cellplan.collision.cycle import certify_cycle
from cellplan.collision.placed import Placed, Stack
from cellplan.sim.simulate import simulate
from cellplan.sim.track import robot_tracks

# x, y, z joints are the TCP's coordinates (no offsets); 2 m/s² for the joints and the TCP alike. The task picks at
# (0, 0, 0), retreats 80 mm along -z to R = (0, 0, -80) and flies by R (blend 30 mm) into the PTP move along +x to
# the place approach (1000, 0, -80). The gripper is a 10 mm sphere at the TCP.
CELL = """
cell: {{name: corner}}
robots:
  - name: g
    kinematics:
      vector:
        joints:
          - {{name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
          - {{name: y, type: T, e: y, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
          - {{name: z, type: T, e: z, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
    max_tcp_speed: 1000 mm/s
    max_tcp_acceleration: 2000 mm/s^2
    home: [0, 0, 80]
    tool: {{gripper: jaw}}
grippers:
  - {{name: jaw, kind: two_finger_parallel, close_time: 0.3 s, open_time: 0.2 s, shapes: [{{kind: sphere, radius: 10}}]}}
feeders:
  - {{name: fixture, kind: fixture_table, picks: [{{xyz: [0, 0, 0]}}]}}
obstacles:
{obstacles}
targets:
  - {{name: drop, xyz: [1000, 0, 0]}}
tasks:
  - {{name: move, robot: g, from: fixture, to: drop, approach: 80, retreat: 80, blend: 30}}
cycle: {{units: 2}}
"""
RHO, R = 0.010, 0.030  # m: the gripper sphere, the blend radius


def _cell(corner: float):
    """The cell with a 100 mm box inside the turn at R: x >= c and z >= -80 mm + c (c = ``corner``, m)."""
    c = corner * 1e3
    box = f"  - {{name: box, kind: box, size: [100, 100, 100], pose: {{xyz: [{c + 50}, 0, {-80 + c + 50}]}}}}"
    res = parse_cell(CELL.format(obstacles=box))
    assert res.ok, [f.text() for f in res.errors]
    return res.cell


def _cut_corner_gap(ov: float, c: float) -> float:
    """Hand-worked: the simulated fly-by superposes the retreat's last ``ov`` s (decelerating at 2 m/s² into R) and
    the PTP's first ``ov`` s (accelerating at 2 m/s² along x): at τ into the overlap the TCP is τ² past R along x and
    (ov − τ)² short of it along z (m). Its smallest distance to the quadrant x ≥ c, z − z_R ≥ c, less the sphere."""
    tau = np.linspace(0.0, ov, 200001)
    X, Z = tau ** 2, (ov - tau) ** 2
    return float(np.min(np.hypot(np.maximum(c - X, 0.0), np.maximum(c - Z, 0.0)))) - RHO


def test_the_blend_region_is_the_box_of_the_legs_inside_the_blend_sphere():
    """Hand-worked: the retreat enters the 30 mm sphere about R at z = -50 mm, the PTP leaves it at x = 30 mm: the
    legs' box is x in [0, 30] mm, y = 0, z in [-80, -50] mm. The retreat is linear, so the region also holds the
    sampled Cartesian corner paths (Bézier curves inside the legs' hull: within that box) widened by their
    samples' second differences, at most 0.2 mm here."""
    cell = _cell(0.5)
    sim = simulate(cell)
    corner = next(c for c in blend_corners(cell, sim, robot_tracks(sim)) if c.steps[0][2].step == "pick retreat")
    legs_lo, legs_hi = np.array([0.0, 0.0, -0.080]), np.array([R, 0.0, -0.080 + R])
    assert np.all(corner.lo <= legs_lo + 1e-6) and np.all(corner.lo >= legs_lo - 2e-4)
    assert np.all(corner.hi >= legs_hi - 1e-6) and np.all(corner.hi <= legs_hi + 2e-4)


def test_a_box_1mm_from_the_cut_corner_is_a_contact_1mm_outside_the_blend_region_is_not():
    """The simulated cut corner passes 1 mm from the box (hand-worked, above): the timeline's check alone passes it,
    but a controller's corner path may go anywhere in the region, which reaches into the box: a contact, at the
    time the retreat enters the blend sphere. The box moved to 1 mm outside the region (its corner 11 mm from
    the region's far corner (30, -50) mm, along the diagonal) is clear; 1 mm into it is a contact again."""
    sim0 = simulate(_cell(0.5))
    ov = next(s.overlap for s in sim0.programs["g"] if s.step == "pick retreat")
    assert ov > 0.1  # the simulation blends R
    lo, hi = 0.0, R  # the box corner c at which the cut corner passes 1 mm from the box
    for _ in range(60):
        m = (lo + hi) / 2
        lo, hi = (m, hi) if _cut_corner_gap(ov, m) < 1e-3 else (lo, m)
    c_near = lo
    assert _cut_corner_gap(ov, c_near) == pytest.approx(1e-3, abs=1e-7) and c_near < R  # inside the region
    cell = _cell(c_near)
    sim = simulate(cell)
    rep = certify_cycle(cell, sim)
    hit = [c for c in rep.collisions if c.b == "box"]
    assert hit and hit[0].a == "g/jaw" and hit[0].certified
    # the contact says it came from a corner path: the corner's two steps and its blend radius
    assert hit[0].corner == "the corner `pick retreat` → `to place approach` of task `move`, blend 30 mm"
    retreat = next(e for e in sim.entries if e.lane == "g" and e.step == "pick retreat")
    assert retreat.start < hit[0].time < retreat.end  # the retreat's way into the blend sphere, unit 0
    outside = R + (RHO + 1e-3) / math.sqrt(2)
    rep = certify_cycle(_cell(outside), simulate(_cell(outside)))
    assert rep.collisions == [] and rep.free
    # the box's own corner is 1 mm from the gripper at the region's far corner: the nearest the robot really comes
    # on its simulated path is farther (the legs, the cut corner), so the clearance reported is more than 1 mm
    assert min(c.min_distance for c in rep.clearance if c.b == "box") > 1e-3
    inside = R + (RHO - 1e-3) / math.sqrt(2)
    rep = certify_cycle(_cell(inside), simulate(_cell(inside)))
    assert [c.b for c in rep.collisions] and rep.collisions[0].b == "box"


def test_another_robot_standing_in_the_blend_region_is_a_contact_beside_it_is_not():
    """A second gantry stands (a program of one dwell) with a 2 mm sphere at its TCP, beyond the region's far corner
    F = (30, 0, -50) mm along the diagonal (+x, +z), away from the region: 11 mm from F (the two spheres 1 mm into
    each other when the gripper is at F) it may be touched by a corner path; 13 mm from F it is 1 mm clear of the
    whole region. The simulated path passes 27 mm from it (the incoming leg at x = 0) or more."""
    def cell(gap):
        g = np.array([R, 0.0, -0.080 + R]) + (RHO + 0.002 + gap) * np.array([1.0, 0.0, 1.0]) / math.sqrt(2)
        other = ("  - name: h\n    kinematics:\n      vector:\n        joints:\n"
                 "          - {name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}\n"
                 f"    base: {{xyz: [{g[0] * 1e3}, {g[1] * 1e3}, {g[2] * 1e3}]}}\n    home: [0]\n"
                 "    tool: {gripper: pin}\n    program:\n      - dwell: 1 s\n")
        text = CELL.format(obstacles="  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 3000, 0]}}")
        text = text.replace("grippers:\n", other + "grippers:\n  - {name: pin, kind: two_finger_parallel, "
                            "shapes: [{kind: sphere, radius: 2}]}\n")
        res = parse_cell(text)
        assert res.ok, [f.text() for f in res.errors]
        return res.cell

    near = cell(-1e-3)
    rep = certify_cycle(near, simulate(near))
    assert [(c.a, c.b) for c in rep.collisions][:1] == [("g/jaw", "h/pin")] and rep.collisions[0].certified
    clear = cell(1e-3)
    rep = certify_cycle(clear, simulate(clear))
    assert rep.collisions == [] and rep.free
    gap = min(c.min_distance for c in rep.clearance if {c.a, c.b} == {"g/jaw", "h/pin"})
    true = R + 13e-3 / math.sqrt(2) - RHO - 0.002  # at x = 0, the incoming leg
    assert true - 1e-9 <= gap <= true + 5e-4 + 0.05 * true  # a reported row: within its figure tolerance above


def test_the_two_arm_examples_cartesian_corner_paths_lie_in_their_regions():
    """Every distinct corner of the two-arm example (each has a linear leg): the quadratic Bézier corner from the
    entry to the exit TCP point through the corner's, orientation slerped end to end (scipy), 61 poses solved by the
    simulation's own IK rule (sim.moves.nearest_solution, from the entry joints): every joint within the region
    (without the Cartesian paths, joint 6 left the legs' box by 0.01°)."""
    import os

    from scipy.spatial.transform import Rotation, Slerp

    from cellplan.load import require_located
    from cellplan.run import RunOptions, run_cell
    from cellplan.sim.moves import nearest_solution

    cell, _ = require_located(os.path.join(os.path.dirname(__file__), "..", "cells", "dual_arm_conveyor.yaml"))
    run = run_cell(cell, RunOptions(collision="off"))
    seen, checked = set(), 0
    for c in blend_corners(cell, run.sim, robot_tracks(run.sim)):
        if c.key in seen:
            continue
        seen.add(c.key)
        b = run.sim.builders[c.robot]
        (a0, _, sa), (b0, _, sb) = c.steps[0], c.steps[-1]
        q = sa.move.position(c.start - a0)
        H = b.kin.tcp(np.array([q, sa.move.q1, sb.move.position(c.end - b0)]))
        turn = Slerp([0.0, 1.0], Rotation.from_matrix(H[[0, 2], :3, :3]))
        for u in np.linspace(0.0, 1.0, 61):
            T = np.eye(4)
            T[:3, :3] = turn(u).as_matrix()
            T[:3, 3] = (1 - u) ** 2 * H[0, :3, 3] + 2 * u * (1 - u) * H[1, :3, 3] + u * u * H[2, :3, 3]
            q = nearest_solution(b.chain, np.linalg.inv(b.kin.base) @ T, q)
            assert np.all(q >= c.lo - 1e-12) and np.all(q <= c.hi + 1e-12), (c.robot, sa.step, u)
        checked += 1
    assert checked >= 4


def test_a_contact_on_a_corner_path_names_the_corner_in_its_finding_and_json_row():
    """The box 1 mm inside the region (the contact above) through the whole run: CP310 says the contact is on a
    corner path of `pick retreat` → `to place approach` (blend 30 mm) and the JSON row names that corner; a box
    the simulated path itself touches (at the pick station's approach: on the retreat's way up, below the
    sphere) is a plain contact, with no corner."""
    from cellplan.render.safety import safety_json
    from cellplan.run import RunOptions, run_cell

    cell = _cell(R + (RHO - 1e-3) / math.sqrt(2))
    run = run_cell(cell, RunOptions())
    (f,) = [f for f in run.findings if f.code == "CP310"]
    assert "on a corner path" in f.message and "`pick retreat` → `to place approach`" in f.message
    assert "blend 30 mm" in f.message and f.step == "pick retreat"
    (row,) = safety_json(run.safety)["collisions"]
    assert row["corner"] == "the corner `pick retreat` → `to place approach` of task `move`, blend 30 mm"
    plain = parse_cell(CELL.format(obstacles="  - {name: box, kind: box, size: [20, 20, 20], "
                                   "pose: {xyz: [0, 15, -40]}}"))
    run = run_cell(plain.cell, RunOptions())
    rows = safety_json(run.safety)["collisions"]
    assert rows and rows[0]["b"] == "box" and rows[0]["corner"] is None


def test_every_pose_of_a_cartesian_corner_region_has_its_joints_in_the_box():
    """The proof's claim ([C8]) against an outside reference: on the two-arm example, 300 poses per distinct corner
    drawn in its Cartesian corner region, built by hand from the legs (a point: a random convex combination of
    three TCP points of the legs inside the blend sphere, 61 samples each; an orientation: the corner's turned
    about a random axis by a random angle up to the farthest the sampled legs' orientations turn from it, scipy),
    solved by the simulation's own IK rule (sim.moves.nearest_solution, from the corner's joints): every joint in
    the region's box. The sampled Bézier paths' box (before) left them by up to several degrees."""
    import os

    from scipy.spatial.transform import Rotation

    from cellplan.load import require_located
    from cellplan.run import RunOptions, run_cell
    from cellplan.sim.moves import nearest_solution

    cell, _ = require_located(os.path.join(os.path.dirname(__file__), "..", "cells", "dual_arm_conveyor.yaml"))
    run = run_cell(cell, RunOptions(collision="off"))
    rng = np.random.default_rng(39)
    seen, solved = set(), 0
    for c in blend_corners(cell, run.sim, robot_tracks(run.sim)):
        if c.key in seen:
            continue
        seen.add(c.key)
        b = run.sim.builders[c.robot]
        (a0, _, sa), (b0, _, sb) = c.steps[0], c.steps[-1]
        legs = np.concatenate([sa.move.at(np.linspace(c.start - a0, sa.duration, 61))[0],
                               sb.move.at(np.linspace(0.0, c.end - b0, 61))[0]])
        H = b.kin.tcp(legs)
        Hc = b.kin.tcp(sa.move.q1[None])[0]
        turns = Rotation.from_matrix(H[:, :3, :3]) * Rotation.from_matrix(Hc[:3, :3]).inv()
        theta = float(np.max(turns.magnitude()))
        for _ in range(300):
            w = rng.dirichlet(np.ones(3))
            p = w @ H[rng.choice(len(H), 3, replace=False), :3, 3]
            axis = rng.normal(size=3)
            turn = Rotation.from_rotvec(axis / np.linalg.norm(axis) * theta * rng.uniform() ** (1 / 3))
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = (turn * Rotation.from_matrix(Hc[:3, :3])).as_matrix(), p
            q = nearest_solution(b.chain, np.linalg.inv(b.kin.base) @ T, sa.move.q1)
            if q is None:
                continue
            solved += 1
            assert np.all(q >= c.lo - 1e-9) and np.all(q <= c.hi + 1e-9), (c.robot, sa.step, np.degrees(q - c.lo),
                                                                           np.degrees(c.hi - q))
    assert len(seen) >= 4 and solved >= 1000


def test_a_light_curtains_figure_reads_the_blend_region():
    """Hand-worked: the gantry retreats to R = (0, 0, 920) mm and flies by (blend 30 mm) into a PTP along the
    diagonal x = y; the region's legs' box is x, y in [0, 30/√2] mm (the PTP leaves the sphere at (21.2, 21.2)), and
    a controller that blends each joint on its own may take its corner (21.2, 0), 15 mm nearer to a curtain whose
    plane x − y = 300·√2 mm faces it than the simulated path (x = y: 300 mm, less the 10 mm sphere). The curtain's
    figure is the corner's 275 mm, within its tolerance (0.05 mm + 1 % of the actual distance, the box's 0.1 mm
    faces); the simulated path's 288 mm before."""
    from cellplan.run import RunOptions, run_cell

    c = 300.0 / math.sqrt(2)
    text = CELL.format(obstacles="  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 3000, 0]}}")
    text = (text.replace("home: [0, 0, 80]", "home: [0, 0, 1080]\n    stopping: {time: 0.1 s, distance: 50}")
            .replace("xyz: [0, 0, 0]}]}", "xyz: [0, 0, 1000]}]}").replace("[1000, 0, 0]", "[1000, 1000, 1000]")
            .replace("tasks:", "safety:\n  light_curtains:\n    - {name: lc, response_time: 0.05 s, protects: g, "
                     f"posts: [[{c - 1000}, {-c - 1000}], [{c + 1000}, {-c + 1000}]], bottom: 0, height: 2900, "
                     "resolution: 14}\ntasks:"))
    res = parse_cell(text)
    assert res.ok, [f.text() for f in res.errors]
    run = run_cell(res.cell, RunOptions())
    d = run.safety.collision.device_distance["lc"][0]
    corner = 0.300 - 0.030 / math.sqrt(2) / math.sqrt(2) - RHO  # 275 mm
    assert corner - 2e-4 - 5e-5 - 0.01 * (corner - 0.050) <= d <= corner + 1e-9


def test_a_batch_of_boxes_is_judged_as_each_box_alone():
    """The [C8] pruning asked of many boxes at once (CornerSet.empty_many, Corner.prime: both halves of a split in
    one evaluation) answers as the one-box question does, on random sub-boxes of the two-arm example's corners
    (some inside the legs' box, some in the region's outskirts)."""
    import os
    from dataclasses import replace

    from cellplan.load import require_located
    from cellplan.run import RunOptions, run_cell

    cell, _ = require_located(os.path.join(os.path.dirname(__file__), "..", "cells", "dual_arm_conveyor.yaml"))
    run = run_cell(cell, RunOptions(collision="off"))
    rng = np.random.default_rng(5)
    asked = empties = 0
    for c in blend_corners(cell, run.sim, robot_tracks(run.sim)):
        if not c.sets or any(s is None for s in c.sets):
            continue
        w = c.hi - c.lo
        a = c.lo + rng.uniform(0, 1, (40, len(w))) * w
        b = np.minimum(a + rng.uniform(0.01, 0.45, (40, len(w))) * w, c.hi)
        for s in c.sets:
            assert s.empty_many(a, b).tolist() == [s.empty(x, y) for x, y in zip(a, b)]
        fresh = replace(c, seen={})
        fresh.prime(list(zip(a, b)))
        # each box alone, by each corner's one-box question (every box here is under half the region's width)
        alone = [all(s.empty(x, y) for s in c.sets) for x, y in zip(a, b)]
        assert [fresh.empty(x, y) for x, y in zip(a, b)] == alone
        asked += len(alone)
        empties += sum(alone)
    assert asked >= 160 and 0 < empties < asked  # both answers occur


def _nest_cell(capacity=2):
    """The gantry putting a 100 mm pin at a nest of ``capacity`` places under the place approach (one pick pose: each
    pin is put onto the one before), nobody taking them."""
    text = CELL.format(obstacles="  []").replace(
        "  - {name: fixture, kind: fixture_table, picks: [{xyz: [0, 0, 0]}]}",
        "  - {name: fixture, kind: fixture_table, picks: [{xyz: [0, 0, 0]}]}\n"
        f"  - {{name: nest, kind: fixture_table, capacity: {capacity}, picks: [{{xyz: [1000, 0, 0]}}]}}").replace(
        "to: drop", "to: nest").replace("{name: move, robot: g,", "{name: move, robot: g, part: pin,").replace(
        "grippers:", "products:\n  - {name: p, parts: [{name: pin, shape: {kind: box, size: [20, 20, 100], "
        "pose: {xyz: [0, 0, -50]}}}]}\ngrippers:")
    res = parse_cell(text)
    assert res.cell is not None, [f.text() for f in res.errors]
    return res.cell


def test_a_corner_path_meets_the_part_put_before():
    # unit 2 flies by the place approach (80 mm above the nest) with its pin reaching 100 mm below the TCP: inside
    # the blend region it is in the pin unit 1 left there (z from -100 mm to 0), so the first contact is the corner's,
    # at the time the move enters the blend sphere, for the jaw and for the pin it holds
    from cellplan.run import RunOptions, run_cell

    run = run_cell(_nest_cell(), RunOptions(units=2))
    hits = run.safety.collision.collisions
    assert {(str(c.a), str(c.b)) for c in hits} == {("g/jaw", "nest/placed pin 1"), ("g/part pin", "nest/placed pin 1")}
    assert all(c.corner.startswith("the corner `to place approach` → `place approach`") for c in hits)
    put = [e for e in run.sim.entries if e.lane == "g" and e.kind == "release"]
    assert put[0].end < hits[0].time < put[1].start


def test_a_stack_s_further_contacts_on_corner_paths_are_each_named():
    # three pins: unit 2's corner meets pin 1, unit 3's the same corner (one unit later) meets pins 1 and 2. The pair
    # run again without pin 1 (each part's first contact) looks at the corner paths too, so pin 2's contact is the
    # corner's, one unit after pin 1's, named so; the straight path meets pin 2 only 35 ms later
    from cellplan.run import RunOptions, run_cell

    run = run_cell(_nest_cell(3), RunOptions(units=3))
    hits = {(str(c.a), str(c.b)): c for c in run.safety.collision.collisions}
    put = [e for e in run.sim.entries if e.lane == "g" and e.kind == "release"]
    for a in ("g/jaw", "g/part pin"):
        one, two = hits[(a, "nest/placed pin 1")], hits[(a, "nest/placed pin 2")]
        assert two.time == pytest.approx(one.time + put[2].start - put[1].start, abs=1e-6)
        assert one.corner == two.corner and two.corner.startswith("the corner `to place approach`")
    assert len(hits) == 4


def test_a_repeated_corner_is_not_reused_over_other_parts():
    """blends._by_stack: a corner's outcome for a stack's pairs is reused only where the same parts lie about over
    it (the moves repeat, the stack grows); the other pairs are keyed by the moves alone."""
    from types import SimpleNamespace as NS

    from cellplan.collision.blends import _by_stack
    from cellplan.collision.bodies import Body
    from cellplan.collision.ids import BodyId

    def member(start, end):
        return Placed(Body(BodyId.placed("nest", f"placed pin {start}"), "placed", [], None, "nest (placed)"), start,
                      end, [])

    st = Stack(Body(BodyId.placed("nest", "placed"), "placed", [], None, "nest (placed)"),
               [member(1.0, 9.0), member(4.0, 9.0)])
    items = [NS(robot="g", body=NS(kind="link")), NS(robot=None, placed=None), NS(robot=None, placed=st)]
    pairs = [(0, 1), (0, 2)]

    def corner(t):
        return NS(start=t, end=t + 0.5)

    two, three, late = (_by_stack(corner(t), [0, 1], items, pairs) for t in (2.0, 5.0, 6.0))
    assert [g for g, _ in two] == [[0], [1]]  # the fixed body's pair, the stack's pair
    assert two[0] == three[0] == ([0], ())  # nothing but the moves
    assert two[1][1] != three[1][1] and three[1] == late[1]  # part 2 lies there since 4 s


def test_a_corner_and_its_reverse_are_proven_once_for_a_region_holding_both():
    """On the two-arm example each robot goes pick → place → pick, so a corner into a linear leg is the reverse of
    the corner out of it (the joint move back is the one there, reversed): 9 distinct Cartesian corners, 4 pairs of
    reverses, 5 proofs. A pair shares its box and its set of corner paths, whose region holds both corners' regions
    (their own hull points, built from each corner's legs, lie inside its facets; its radius is the larger), and
    every pose of either corner lies in the box (the test above draws them)."""
    import os

    import cellplan.collision.corners as corners_mod
    from cellplan.collision.bodies import robot_bodies
    from cellplan.load import require_located
    from cellplan.run import RunOptions, run_cell

    cell, _ = require_located(os.path.join(os.path.dirname(__file__), "..", "cells", "dual_arm_conveyor.yaml"))
    run = run_cell(cell, RunOptions(collision="off"))
    proofs = []
    real = corners_mod.proven_box

    def counted(*a):
        proofs.append(a[1])
        return real(*a)

    corners_mod.proven_box = counted
    try:
        got = blend_corners(cell, run.sim, robot_tracks(run.sim))
    finally:
        corners_mod.proven_box = real
    distinct = {c.key: c for c in got}
    assert len(distinct) == 9 and len(proofs) == 5
    by_set: dict = {}
    for c in distinct.values():
        by_set.setdefault(id(c.sets[0]), []).append(c)
    pairs = [cs for cs in by_set.values() if len(cs) == 2]
    assert len(pairs) == 4 and sum(len(cs) for cs in by_set.values()) == 9
    rbs = {name: robot_bodies(cell, cell.robot(name)) for name in {c.robot for c in got}}
    proven = list(proofs)
    for a, b in pairs:
        assert np.array_equal(a.lo, b.lo) and np.array_equal(a.hi, b.hi) and a.robot == b.robot
        (_, _, sa), (_, _, sb) = a.steps[0], a.steps[-1]
        (_, _, ra), (_, _, rb_) = b.steps[0], b.steps[-1]
        assert np.allclose(sa.move.q0, rb_.move.q1) and np.allclose(sb.move.q1, ra.move.q0)  # reverses
        assert any(r is a.sets[0].region for r in proven)
        # the two corners' legs again, proven together: one proof, and its region holds each corner's own
        legs = []
        for c in (a, b):
            (a0, _, s0), (b0, _, s1) = c.steps[0], c.steps[-1]
            legs.append(([(s0.move, c.start - a0, s0.duration), (s1.move, 0.0, c.end - b0)], s0.move.q1))
        proofs.clear()
        corners_mod.proven_box = counted
        try:
            one, two = corners_mod.cartesian_boxes(run.sim.builders[a.robot], rbs[a.robot],
                                                   [(lg, qc, a.lo, a.hi) for lg, qc in legs])
        finally:
            corners_mod.proven_box = real
        assert len(proofs) == 1 and one is two and not one[2]
        region = one[3].region
        for lg, qc in legs:
            own = corners_mod.cartesian_region(rbs[a.robot], lg, qc)
            assert np.max(own.points @ region.facets[:, :3].T + region.facets[:, 3]) <= 0
            assert own.theta <= region.theta and np.array_equal(own.Rc, region.Rc)
