"""Certified collision checking (method.md §11): analytic contact times and clearances worked by hand,
the sampled check as the foil, real URDF meshes."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cellplan.collision.advance import figure_tolerance

from cellplan.model import parse_cell
from cellplan.model.urdf import chain_links
from cellplan.collision.cycle import certify_cycle
from cellplan.sim.motion import blend_time, trapezoid_time
from cellplan.sim.simulate import simulate

from .conftest import ROBOTS, needs_shared

V_DEG, A_DEG = 573.0, 6000.0  # joint limits of the swinging arm, deg/s and deg/s²


def arm_cell(obstacles: str, q0: float, q1: float, extra_robot: str = "", extra: str = "", tip: float = 10) -> str:
    """A one-joint arm about z: a sphere of radius ``tip`` mm at 1000 mm from the axis swings from q0 to q1 (deg)."""
    return f"""
robots:
  - name: arm
    kinematics:
      vector:
        joints: [{{name: j1, type: R, e: z, limits: [-180, 180], velocity: {V_DEG}, acceleration: {A_DEG}}}]
        end: [1000, 0, 0]
    links: [{{link: 1, shapes: [{{kind: sphere, radius: {tip}, pose: {{xyz: [1000, 0, 0]}}}}]}}]
    home: [{q0}]
    program:
      - move: {{joints: [{q1}]}}
{extra_robot}
obstacles:
{obstacles}
{extra}
cycle: {{units: 1}}
"""


def run(text: str, mode: str = "certified", sample: float = 0.01):
    res = parse_cell(text)
    assert not res.errors, res.errors
    cell = res.cell
    sim = simulate(cell)
    return certify_cycle(cell, sim, mode, sample), sim


def ptp_time_of(angle_deg: float, q0: float, q1: float) -> float:
    """Hand-worked [P1]: the time a single-joint trapezoid from q0 to q1 passes ``angle`` (deg)."""
    v, a = math.radians(V_DEG), math.radians(A_DEG)
    dq = math.radians(abs(q1 - q0))
    T = float(trapezoid_time(dq, v, a))
    tc = float(blend_time(dq, T, a))
    x = math.radians(abs(angle_deg - q0))
    if x <= a * tc * tc / 2:
        return math.sqrt(2 * x / a)
    if x <= dq - a * tc * tc / 2:
        return x / (a * tc) + tc / 2
    return T - math.sqrt(2 * (dq - x) / a)


def test_thin_sheet_between_samples_is_found_discrete_misses_it():
    # a 2 mm sheet on the 45° ray; the 10 mm tip sphere touches its face when its centre is r + h from the plane
    sheet = "  - {name: sheet, kind: box, size: [400, 2, 200], pose: {xyz: [707.1, 707.1, 0], rpy: [0, 0, 45]}}"
    rep, _ = run(arm_cell(sheet, 0, 90))
    theta = 45.0 - math.degrees(math.asin((0.010 + 0.001) / 1.0))
    t_star = ptp_time_of(theta, 0, 90)
    assert [(c.a, c.b) for c in rep.collisions] == [("arm/link1", "sheet")]
    assert rep.collisions[0].time == pytest.approx(t_star, abs=1e-3)
    assert not rep.certified
    # the tip is within the sheet (± r) for a window far shorter than 10 ms and no 10 ms sample falls in it
    t_out = ptp_time_of(45.0 + math.degrees(math.asin(0.011)), 0, 90)
    assert t_out - t_star < 0.01 and not any(t_star <= k * 0.01 <= t_out for k in range(200))
    rep_d, _ = run(arm_cell(sheet, 0, 90), "discrete", 0.01)
    assert rep_d.collisions == []


def test_chord_problem_arc_hits_a_post_the_straight_line_misses():
    # tip from -30° to +30° on a 1 m arc; a post (r = 20 mm) on the arc at 10°: the chord between the two poses
    # runs at x = cos 30° = 0.866 m, 0.12 m from the post, while the arc goes through it
    px, py = math.cos(math.radians(10)), math.sin(math.radians(10))
    post = f"  - {{name: post, kind: cylinder, radius: 20, length: 500, pose: {{xyz: [{px * 1000}, {py * 1000}, 0]}}}}"
    assert px - math.cos(math.radians(30)) > 0.03 + 0.05  # the straight line stays well clear
    rep, _ = run(arm_cell(post, -30, 30))
    assert [(c.a, c.b) for c in rep.collisions] == [("arm/link1", "post")]
    # contact when the chord between tip and post centres is 30 mm: 2 sin(Δ/2) = 0.03
    theta = 10 - math.degrees(2 * math.asin(0.015))
    assert rep.collisions[0].time == pytest.approx(ptp_time_of(theta, -30, 30), abs=1e-3)


def test_tangent_pass_minimum_clearance_is_the_closed_form():
    # post at x = 1.035 m, radius 20 mm; tip sphere radius 10 mm on a 1 m arc: clearance 1.035 - 1 - 0.03 = 5 mm at θ = 0
    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1035, 0, 0]}}"
    rep, _ = run(arm_cell(post, -30, 30))
    assert rep.collisions == [] and rep.certified
    c = next(c for c in rep.clearance if c.b == "post")
    assert c.min_distance == pytest.approx(0.005, abs=1e-4)
    assert c.lower_bound <= 0.005 + 1e-9  # proven: never closer than the lower bound
    assert c.lower_bound > 0.005 - figure_tolerance(0.005)  # a report row: within its stated tolerance
    assert c.time == pytest.approx(ptp_time_of(0.0, -30, 30), abs=2e-3)


def test_a_far_interval_is_refined_to_the_pairs_minimum_not_its_own(monkeypatch):
    """The tangent pass (5 mm by the closed form), then two moves that swing the tip far from the post: the
    tolerance is of the pair's minimum over the cycle, so the far intervals stop once their lower bound is
    within it of the 5 mm already sampled (fewer evaluations than refining each to its own minimum), and the
    figure still brackets the closed form within its tolerance."""
    import cellplan.collision.intervals as cyc

    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1035, 0, 0]}}"
    text = arm_cell(post, -30, 30).replace("      - move: {joints: [30]}",
                                           "      - move: {joints: [30]}\n      - move: {joints: [150]}\n"
                                           "      - move: {joints: [100]}")
    rep, _ = run(text)
    c = next(c for c in rep.clearance if c.b == "post")
    assert c.lower_bound <= 0.005 + 1e-9 <= c.min_distance + 2e-9
    assert c.min_distance - c.lower_bound <= figure_tolerance(c.min_distance)
    real = cyc.advance

    def own_minimum(*a, **k):  # each interval refined to its own minimum, as before the floor
        k["floor"] = None
        return real(*a, **k)

    monkeypatch.setattr(cyc, "advance", own_minimum)
    rep_own, _ = run(text)
    c_own = next(c for c in rep_own.clearance if c.b == "post")
    assert c_own.min_distance == pytest.approx(0.005, abs=1e-4)
    assert rep.evaluations < rep_own.evaluations, (rep.evaluations, rep_own.evaluations)


def test_the_second_pass_looks_only_where_the_first_left_room(monkeypatch):
    """The tangent pass (5 mm by the closed form) among far swings: the second pass skips the intervals the first
    proved no nearer than a distance it sampled exactly, and its figure still brackets the closed form within
    the figure's tolerance, with fewer evaluations than looking at every interval again."""
    import cellplan.collision.cycle as cyc

    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1035, 0, 0]}}"
    text = arm_cell(post, -30, 30).replace("      - move: {joints: [30]}",
                                           "      - move: {joints: [30]}\n      - move: {joints: [150]}\n"
                                           "      - move: {joints: [100]}\n      - move: {joints: [-30]}")
    rep, _ = run(text)
    monkeypatch.setattr(cyc, "pruned", lambda active, *a: active)
    rep_all, _ = run(text)
    for r in (rep, rep_all):
        c = next(c for c in r.clearance if c.b == "post")
        assert c.lower_bound <= 0.005 + 1e-9 <= c.min_distance + 2e-9
        assert c.min_distance - c.lower_bound <= figure_tolerance(c.min_distance)
    assert rep.evaluations < rep_all.evaluations, (rep.evaluations, rep_all.evaluations)


@pytest.mark.parametrize("asked_mm", [4.95, 5.05])
def test_a_judged_clearance_is_decided_at_the_clearance(asked_mm):
    """The same tangent pass (5 mm by the closed form) judged against `collision.clearance` just under and just
    over it: proven at least the clearance (no CP312), or a sample below it (CP312), whatever the tolerance of
    the figure (0.5 mm + 5 % would allow either)."""
    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1035, 0, 0]}}"
    rep, _ = run(arm_cell(post, -30, 30, extra=f"collision: {{clearance: {asked_mm}}}"))
    c = next(c for c in rep.clearance if c.b == "post")
    if asked_mm < 5:
        assert c.lower_bound >= asked_mm * 1e-3 and not [x for x in rep.below_clearance if x.b == "post"]
    else:
        assert c.min_distance < asked_mm * 1e-3 and [x for x in rep.below_clearance if x.b == "post"]


def test_clearance_requirement_is_a_warning_below_it():
    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1035, 0, 0]}}"
    rep, _ = run(arm_cell(post, -30, 30, extra="collision: {clearance: 10}"))
    assert [(c.a, c.b) for c in rep.below_clearance] == [("arm/link1", "post")]
    rep, _ = run(arm_cell(post, -30, 30, extra="collision: {clearance: 4}"))
    assert rep.below_clearance == []


OTHER = """  - name: other
    base: {{xyz: [2000, 0, 0], rpy: [0, 0, 180]}}
    kinematics:
      vector:
        joints: [{{name: j1, type: R, e: z, limits: [-180, 180], velocity: {v}, acceleration: {a}}}]
        end: [1000, 0, 0]
    links: [{{link: 1, shapes: [{{kind: sphere, radius: 10, pose: {{xyz: [1000, 0, 0]}}}}]}}]
    home: [{q0}]
    program:
{program}
"""


def test_two_robots_whose_paths_cross():
    # both tips sweep through (1 m, 0) at the same time (mirror-image moves): they meet there
    prog = "      - move: {joints: [30]}"
    other = OTHER.format(v=V_DEG, a=A_DEG, q0=-30, program=prog)
    far = "  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 0, -3000]}}"
    rep, _ = run(arm_cell(far, -30, 30, extra_robot=other))
    assert [(c.a, c.b) for c in rep.collisions] == [("arm/link1", "other/link1")]
    # tips at (cos q, sin q) and (2 - cos q, -sin q): 4 |sin(q/2)| apart; the 10 mm spheres touch at 20 mm
    theta = -math.degrees(2 * math.asin(0.005))
    assert rep.collisions[0].time == pytest.approx(ptp_time_of(theta, -30, 30), abs=1e-3)
    # the other robot waits 1 s first: the first arm is long gone, the cycle is certified
    prog_late = "      - dwell: 1 s\n" + prog
    rep, _ = run(arm_cell(far, -30, 30, extra_robot=OTHER.format(v=V_DEG, a=A_DEG, q0=-30, program=prog_late)))
    assert rep.collisions == [] and rep.certified
    pair = next(c for c in rep.clearance if {c.a, c.b} == {"arm/link1", "other/link1"})
    # arm rests at +30°: (0.866, 0.5); the other passes (1, 0) from its side; closest when it sweeps by
    assert pair.min_distance > 0.05


GANTRY_TASK = """
robots:
  - name: g
    kinematics:
      vector:
        joints:
          - {{name: x, type: T, e: x, limits: [-3000, 3000], velocity: 1000, acceleration: 2000}}
          - {{name: z, type: T, e: z, limits: [-3000, 3000], velocity: 1000, acceleration: 2000}}
        flange: {{rpy: [180, 0, 0]}}
    links: [{{link: 2, shapes: [{{kind: sphere, radius: 5}}]}}]
    home: [0, 1040]
    tool: {{gripper: jaw}}
grippers:
  - {{name: jaw, kind: two_finger_parallel, shapes: [{{kind: box, size: [40, 40, 40], pose: {{xyz: [0, 0, 20]}}}}],
     tcp: {{xyz: [0, 0, 40]}}}}
products:
  - name: p
    parts:
      - {{name: rod, mass: 0.1, shape: {{kind: box, size: [30, 30, 400], pose: {{xyz: [0, 0, 200]}}}}}}
      - {{name: other, mass: 0.1}}
    connections: [{{parts: [rod, other], kind: snap}}]
feeders:
  - {{name: f, kind: fixture_table, pose: {{xyz: [0, 0, 500]}}, part: {part}, picks: [{{name: p1, rpy: [180, 0, 0]}}]}}
targets:
  - {{name: drop, xyz: [2000, 0, 500], rpy: [180, 0, 0]}}
safety:
  fences:
    - {{name: low_fence, path: [[1000, -500], [1000, 500]], height: 850}}
tasks:
  - {{name: move_rod, robot: g, part: {part}, from: f, to: drop, approach: 500, retreat: 500}}
cycle: {{units: 1}}
"""


def test_held_part_hits_the_fence_while_the_gripper_clears_it():
    # the TCP travels at 1000 mm: the gripper (TCP to 40 mm above it) clears the 850 mm fence by 150 mm; the
    # 400 mm rod hanging under the TCP reaches down to 600 mm and hits it
    rep, sim = run(GANTRY_TASK.format(part="rod"))
    hits = [(c.a, c.b) for c in rep.collisions]
    assert hits == [("g/part rod", "low_fence")]
    # the rod's leading face (TCP x + 15 mm) meets the fence's face (x = 1000 - 25 mm)
    c = rep.collisions[0]
    assert c.point is not None and 0.970 <= c.point[0] <= 0.980
    rep, _ = run(GANTRY_TASK.format(part="other"))  # a part without a shape: only the gripper, which clears;
    assert rep.collisions == [] and not rep.certified  # the part is not checked, and the PASS says so (CP316)
    assert [(str(w), "no `shape`" in why) for w, why in rep.unenclosed] == [("g/part other", True)]
    grip = next(c for c in rep.clearance if c.a == "g/jaw" and c.b == "low_fence")
    assert grip.min_distance == pytest.approx(0.150, abs=1e-3)


def test_off_and_sampled_modes():
    post = "  - {name: post, kind: cylinder, radius: 20, length: 500, pose: {xyz: [1000, 0, 0]}}"
    rep, _ = run(arm_cell(post, -30, 30), "off")
    assert rep.collisions == [] and not rep.certified and rep.pairs == 0
    rep, _ = run(arm_cell(post, -30, 30), "discrete", 0.001)
    assert [(c.a, c.b) for c in rep.collisions] == [("arm/link1", "post")]


URDF_CELL = """
robots:
  - name: r
    kinematics:
      urdf: {{file: {file}, base_link: base_link, tip_link: {tip}, package_dirs: [{dirs}]}}
    home: [{q0}]
    program:
      - move: {{joints: [{q1}]}}
obstacles:
  - {{name: box, kind: box, size: [400, 400, 400], pose: {{xyz: [{x}, 0, 200]}}}}
cycle: {{units: 1}}
"""


@needs_shared
@pytest.mark.parametrize("robot, tip, q0, q1, x", [
    # UR5: from the upright pose the shoulder swings the arm down onto a box 700 mm in front of it
    ("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf", "tool0", "0, -90, 0, -90, 0, 0",
     "0, 0, 0, -90, 0, 0", 700),
    # KR 16: from upright (tool0 at z = 2.18 m) to 30° forward (tool0 at x = 1.55 m, z = -0.11 m): a box at 1.3 m
    ("kuka_kr16_support/urdf/kr16_2.urdf", "tool0", "0, -90, 0, 0, 0, 0", "0, 30, 0, 0, 0, 0", 1300),
])
def test_real_meshes_moving_into_a_box(robot, tip, q0, q1, x):
    path = ROBOTS / robot
    # the arm swings its shoulder down toward a box on the floor in front of it: the URDF collision meshes hit it
    text = URDF_CELL.format(file=path, tip=tip, dirs=ROBOTS, q0=q0, q1=q1, x=x)
    rep, _ = run(text)
    assert rep.collisions, "the arm should hit the box"
    c = rep.collisions[0]
    names = {f"r/{n}" for n in chain_links(str(path), "base_link", tip, (str(ROBOTS),))}
    assert c.b == "box" and c.a in names  # a URDF link (its collision mesh's hull), not a capsule
    assert not re.fullmatch(r"r/link\d+", str(c.a))
    # far away, the same move is certified free
    rep, _ = run(URDF_CELL.format(file=path, tip=tip, dirs=ROBOTS, q0=q0, q1=q1, x=5000))
    assert rep.certified and rep.collisions == []


def test_allowed_contacts_of_the_cell_are_skipped_and_listed():
    px, py = math.cos(math.radians(10)) * 1000, math.sin(math.radians(10)) * 1000
    post = f"  - {{name: post, kind: cylinder, radius: 20, length: 500, pose: {{xyz: [{px}, {py}, 0]}}}}"
    extra = "collision: {allowed_contacts: [{bodies: [arm, post], reason: the arm pushes the post}]}"
    rep, _ = run(arm_cell(post, -30, 30, extra=extra))
    assert rep.collisions == [] and rep.certified
    assert ("arm/link1", "post", "the arm pushes the post") in rep.allowed


def test_motion_bounds_of_a_link_seen_from_another_hold():
    """[C1] on the UR5e: over 300 random joint changes, points within ρ of link m's origin, watched from link f,
    move at most Σ_j r_j |Δq_j| — forward (f < m: r_{j,m} of axis_radii) and backwards (f > m:
    reverse_axis_radii), the two halves of a self pair's bound."""
    import numpy as np

    from cellplan.kinematics import links as KL
    from cellplan.kinematics.robot import robot_kinematics

    cell = parse_cell("robots:\n  - {name: a, model: ur5e}\n").cell
    ch = robot_kinematics(cell.robots[0], cell).chain
    n, rho = len(ch.types), 0.12
    fwd = KL.axis_radii(ch, np.full(n + 1, rho))
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(300):
        m, f = rng.choice(n + 1, 2, replace=False)
        qa = rng.uniform(-np.pi, np.pi, n)
        qb = qa + rng.uniform(-0.5, 0.5, n)
        Pa, Pb = KL.link_frames(ch, np.vstack([qa, qb]))
        d = rng.normal(size=(20, 3))
        pts = np.c_[d / np.linalg.norm(d, axis=1, keepdims=True) * rho * rng.random((20, 1)), np.ones(20)]
        seen_a = (np.linalg.inv(Pa[f]) @ Pa[m] @ pts.T)[:3]
        seen_b = (np.linalg.inv(Pb[f]) @ Pb[m] @ pts.T)[:3]
        moved = np.linalg.norm(seen_b - seen_a, axis=0).max()
        dq = np.abs(qb - qa)
        if f < m:
            bound = fwd[m, f:] @ dq[f:]  # joints f+1..m (0-based f..m-1); fwd is 0 beyond m
        else:
            r = KL.reverse_axis_radii(ch, m, rho)
            bound = r[m:f] @ dq[m:f]  # joints m+1..f
        assert moved <= bound + 1e-12
        worst = max(worst, moved / bound if bound else 0.0)
    assert worst > 0.3  # the bounds are not vacuous


TWO_LINK_URDF = """<robot name="two">
  <link name="base"/>
  <link name="arm">
    <collision><origin xyz="0.5 0 0"/><geometry><mesh filename="bar.stl" scale="{scale}"/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="1 0 0"/></joint>
</robot>"""


@pytest.mark.parametrize("scale, skipped", [("1 1 1", False), ("1 2 1", True)])
def test_which_geometry_each_body_is_checked_with_and_nothing_skipped_silently(run, tmp_path, scale, skipped):
    """A URDF link whose mesh can be used is listed as that mesh; one whose mesh has a non-uniform scale (not
    supported) is a located CP316 warning saying what is checked instead (skeleton capsules), never silence."""
    import json

    import trimesh

    trimesh.creation.box((0.8, 0.1, 0.1)).export(tmp_path / "bar.stl")
    (tmp_path / "two.urdf").write_text(TWO_LINK_URDF.format(scale=scale))
    cell = tmp_path / "cell.yaml"
    cell.write_text("""robots:
  - name: r
    kinematics:
      urdf: {file: two.urdf, base_link: base, tip_link: tip}
    max_tcp_speed: 1000 mm/s
    home: [0]
    program:
      - move: {joints: [30]}
obstacles:
  - {name: box, kind: box, size: [100, 100, 100], pose: {xyz: [0, 2000, 0]}}
cycle: {units: 1}
""")
    r = run("simulate", cell, "--json")
    d = json.loads(r.stdout)
    (geo,) = [g for g in d["geometry"] if g["body"] == "r/arm"]
    found = [f for f in d["findings"] if f["code"] == "CP316"]
    if skipped:
        assert "skeleton" in geo["source"] and d["geometry_skipped"][0]["element"] == "r/arm"
        assert "non-uniform scale" in found[0]["message"] and "skeleton capsules instead" in found[0]["message"]
        assert found[0]["severity"] == "warning" and found[0]["line"] == 2
    else:
        assert geo["source"] == "URDF collision mesh bar.stl (1 convex piece)"
        assert d["geometry_skipped"] == [] and found == []
    assert r.exit_code == 0  # a warning, the cycle is still certified with what is there
    text = run("simulate", cell).output
    assert "collision geometry:" in text and "r/arm" in text


def _capsule_box_cases(n, seed):
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    h = rng.uniform(0.05, 0.5, (n, 3))
    c = rng.uniform(-1, 1, (n, 3))
    R = Rotation.random(n, random_state=seed).as_matrix()
    L, r = rng.uniform(0, 0.8, n), rng.uniform(0.005, 0.1, n)
    return h, c, R, L, r


def test_closed_forms_agree_with_fcl_where_fcl_is_exact_and_with_brute_force():
    """The closed forms (collision.primitives): segment-segment equals fcl's capsule-capsule (a closed form
    in fcl too); segment-box is never above a dense sampling of the segment (an upper bound of the minimum) and
    within its resolution of it."""
    import fcl

    from cellplan.collision.primitives import segment_box, segment_segment

    h, c, R, L, r = _capsule_box_cases(400, 3)
    p, q = c - R[:, :, 2] * (L / 2)[:, None], c + R[:, :, 2] * (L / 2)[:, None]
    d, pa, pb = segment_box(p, q, np.zeros(len(p)), h)
    t = np.linspace(0, 1, 4001)
    pts = p[:, None, :] + t[None, :, None] * (q - p)[:, None, :]
    brute = np.sqrt((np.maximum(np.abs(pts) - h[:, None, :], 0) ** 2).sum(2)).min(1)
    assert np.all(d <= brute + 1e-12) and np.all(brute - d < 1e-6)
    sep = d > 1e-9
    assert np.allclose(np.linalg.norm(pb - pa, axis=1)[sep], d[sep])  # the closest points are that far apart
    c2 = np.roll(c, 1, axis=0) * 0.8
    R2 = np.roll(R, 7, axis=0)
    p2, q2 = c2 - R2[:, :, 2] * 0.1, c2 + R2[:, :, 2] * 0.1
    r2 = np.roll(r, 3)
    d2, _, _ = segment_segment(p, q, r, p2, q2, r2)
    req = fcl.DistanceRequest(enable_nearest_points=True)
    for i in range(400):
        a = fcl.CollisionObject(fcl.Capsule(r[i], L[i]), fcl.Transform(R[i], c[i]))
        b = fcl.CollisionObject(fcl.Capsule(r2[i], 0.2), fcl.Transform(R2[i], c2[i]))
        got = fcl.distance(a, b, req, fcl.DistanceResult())
        assert got == pytest.approx(d2[i], abs=1e-9) if d2[i] > 1e-9 else got <= 1e-9


def test_a_capsule_is_checked_on_its_core_exactly_where_fcl_alone_is_long():
    """python-fcl's capsule-box distance (GJK on the round capsule) runs up to ~0.1 mm above the true one, which
    would make a certified lower bound too high; the pieces give fcl the capsule's core segment and grow it by
    the radius: the body distance is never above the closed form (collision.primitives) and within the bracket of
    collision.bounds.gap below it, the two points it returns are at least that far apart."""
    from cellplan.collision.bounds import gap
    import fcl

    from cellplan.collision import cycle as C
    from cellplan.collision.measure import exact_distance
    from cellplan.collision.bodies import Body, Piece

    from cellplan.collision.primitives import segment_box

    h, c, R, L, r = _capsule_box_cases(600, 11)
    p, q = c - R[:, :, 2] * (L / 2)[:, None], c + R[:, :, 2] * (L / 2)[:, None]
    exact, _, _ = segment_box(p, q, r, h)
    req = fcl.DistanceRequest(enable_nearest_points=True)
    raw, ours = [], []
    for i in range(600):
        Hc = np.eye(4)
        Hc[:3, :3], Hc[:3, 3] = R[i], c[i]
        cap = C._Item(Body("cap", "link", [Piece(fcl.Capsule(r[i], L[i]), Hc, r[i] + L[i] / 2)]), None)
        box = C._Item(Body("box", "obstacle", [Piece(fcl.Box(*(2 * h[i])), np.eye(4), float(np.linalg.norm(h[i])))]),
                      None)
        d, pa, pb = exact_distance(cap, box)
        ours.append(d)
        a = fcl.CollisionObject(fcl.Capsule(r[i], L[i]), fcl.Transform(R[i], c[i]))
        b = fcl.CollisionObject(fcl.Box(*(2 * h[i])), fcl.Transform(np.eye(3), np.zeros(3)))
        raw.append(fcl.distance(a, b, req, fcl.DistanceResult()))
        if exact[i] > 1e-9:  # the surface points: an upper bound, within the bracket of the lower one
            assert exact[i] - 1e-12 <= np.linalg.norm(pb - pa) <= d + gap(exact[i]) + 1e-12
    ours, raw = np.array(ours), np.array(raw)
    sep = exact > 1e-9
    assert np.all(ours[sep] <= exact[sep] + 1e-12)
    assert np.all(exact[sep] - ours[sep] <= gap(exact[sep]))
    assert np.all(ours[~sep] == 0.0)
    assert (raw[sep] - exact[sep]).max() > 1e-5  # fcl alone: long (the case the core segment is for)


def test_sampled_check_closed_forms_equal_fcl_at_every_sample(monkeypatch):
    """The sampled check evaluates sphere-box pairs by their closed form over all sample times at once: the same
    minima and times as fcl time by time (fcl's sphere-box is exact), and the by-hand minimum of the swing past a
    box face: 1035 mm - 1000 mm - 10 mm = 25 mm at 0° (a sample falls within a few mm of it)."""
    from cellplan.collision import sampled as SP

    box = "  - {name: slab, kind: box, size: [20, 500, 500], pose: {xyz: [1045, 0, 0]}}"
    rep, _ = run(arm_cell(box, -30, 30), "discrete", 0.01)
    c = next(c for c in rep.clearance if c.b == "slab")
    assert 0.025 - 1e-9 <= c.min_distance < 0.028
    monkeypatch.setattr(SP, "closed_form", lambda a, b: False)  # fcl at every time
    rep_f, _ = run(arm_cell(box, -30, 30), "discrete", 0.01)
    c_f = next(c for c in rep_f.clearance if c.b == "slab")
    assert c.min_distance == pytest.approx(c_f.min_distance, abs=1e-9) and c.time == c_f.time


SLIDE = """
robots:
  - name: slide
    kinematics:
      vector:
        joints: [{name: x, type: T, e: x, limits: [-500, 500], velocity: 1000, acceleration: 4000}]
        end: [0, 0, 0]
    links: [{link: 1, shapes: [{kind: capsule, radius: 10, length: 1000}]}]
    home: [-400]
    program:
      - move: {joints: [400]}
obstacles:
  - {name: block, kind: box, size: [20, 20, 20], pose: {xyz: [0, 800, 0]}}
cycle: {units: 1}
"""


def test_a_reported_figure_is_refined_on_exact_distances_not_sphere_bounds():
    """A 1 m capsule slides along x past a 20 mm block 800 mm to its side: the clearance is 800 - 10 - 10 = 780 mm
    all along (by hand). Their bounding spheres stay over 200 mm apart, so the first pass samples the sphere
    distance (~270 mm, a lower bound); the report's row is refined on exact distances, so its proven lower bound
    is within the row's tolerance of 780 mm (it was ~260 mm)."""
    rep, _ = run(SLIDE)
    c = next(c for c in rep.clearance if c.b == "block")
    assert c.min_distance == pytest.approx(0.780, abs=1e-9)
    assert 0.780 - figure_tolerance(0.780) <= c.lower_bound <= 0.780 + 1e-9


def test_a_held_parts_clearance_series_is_blank_while_it_is_not_held():
    """The clearance figure's series: a held part's distances only while it is in the gripper (NaN before the
    grip, after the release); while held, the series never reads below the certified minimum."""
    res = parse_cell(GANTRY_TASK.format(part="rod").replace("height: 850", "height: 300"))  # the rod clears it
    assert not res.errors, res.errors
    cell = res.cell
    sim = simulate(cell)
    rep = certify_cycle(cell, sim, "certified", series=40)
    key = next(k for k in rep.series if str(k[0]).endswith("part rod") or str(k[1]).endswith("part rod"))
    t, d = rep.series[key]
    grips = [e for e in sim.entries if e.kind == "grip"]
    releases = [e for e in sim.entries if e.kind == "release"]
    assert grips and releases
    before = t < grips[0].start - 1e-9
    assert before.any() and np.isnan(d[before]).all()
    held = (t > grips[0].end + 1e-9) & (t < releases[0].start - 1e-9)
    assert held.any() and np.isfinite(d[held]).all()
    c = next(c for c in rep.clearance if (c.a, c.b) == key)
    assert np.nanmin(d) >= c.lower_bound - 1e-9  # no sample below what the certified check proved
