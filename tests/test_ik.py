"""Inverse kinematics: [K5] closed form, FK∘IK = identity on every structure, limits, reasons."""

import math
from dataclasses import replace

import numpy as np
import pytest

from cellplan.kinematics import ik
from cellplan import kinematics as K
from cellplan.model import parse_cell; from cellplan.kinematics import robot_chain
from cellplan.reach.verdicts import RobotReach

from .conftest import ROBOTS, needs_shared

rng = np.random.default_rng(11)


def template(name):
    return robot_chain(parse_cell(f"robots:\n  - {{name: r, model: {name}}}\n").cell.robots[0])


def random_q(ch, n):
    lo = np.maximum(ch.lower, -np.pi)
    hi = np.minimum(ch.upper, np.pi)
    return lo + (hi - lo) * rng.random((n, ch.dof))


def two_segment(l1, l2, limits=None):
    return K.chain_from_vectors([{"type": "R", "e": (0, 0, 1), "limits": limits},
                                 {"type": "R", "e": (0, 0, 1), "b": (l1, 0, 0), "limits": limits}], end=(l2, 0, 0))


def test_K5_two_segment_both_elbows():
    l1, l2 = 0.5, 0.3
    ch = two_segment(l1, l2)
    assert ik.analytic_solver(ch).kind == "planar2r"
    for x, y in rng.uniform(-0.75, 0.75, (200, 2)):
        r = math.hypot(x, y)
        T = np.eye(4)
        T[:2, 3] = (x, y)
        # orientation of the end is decided by the position; compare positions only
        res = ik.solve(ch, T, orientation_tol=np.pi + 1)[0]
        if not abs(l1 - l2) <= r <= l1 + l2:
            assert not res.solutions
            continue
        c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
        expected = []
        for t2 in (math.acos(c2), -math.acos(c2)):
            t1 = math.atan2(y, x) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
            expected.append((math.remainder(t1, 2 * math.pi), t2))
        got = sorted((math.remainder(s.joints[0], 2 * math.pi), s.joints[1]) for s in res.solutions)
        if abs(c2) < 1 - 1e-9:
            assert len(got) == 2
        for e in expected:
            assert min(math.dist(e, g) for g in got) < 1e-9


def test_W1_unreachable_outside_the_annulus():
    ch = two_segment(0.5, 0.3)
    for r in (0.1, 0.19, 0.81, 1.0):
        T = np.eye(4)
        T[0, 3] = r
        assert not ik.solve(ch, T, orientation_tol=4)[0].solutions


@pytest.mark.parametrize("name,kind,max_solutions", [
    ("ur5e", "ur_wrist", 8), ("ur10e", "ur_wrist", 8), ("irb120", "spherical_wrist", 8),
    ("anthropomorphic", "spherical_wrist", 8), ("scara", "scara", 2),
])
def test_fk_of_ik_is_identity_and_the_original_is_found(name, kind, max_solutions):
    ch = template(name)
    assert ik.analytic_solver(ch).kind == kind
    q = random_q(ch, 300)
    T = K.fk(ch, q)
    results = ik.solve(ch, T)
    for qi, Ti, res in zip(q, T, results):
        assert res.solutions, "a pose made by FK within the limits must be reachable"
        assert len(res.solutions) <= max_solutions
        for s in res.solutions:
            np.testing.assert_allclose(K.fk(ch, s.joints), Ti, atol=1e-9)
            assert ch.within_limits(s.joints)
        d = [np.max(np.abs(ik._angle_diff(ch, s.joints, qi))) for s in res.solutions]
        assert min(d) < 1e-6, "the joint values that made the pose are one of the solutions"


def test_eight_solutions_for_a_generic_6r_pose():
    ch = template("ur5e")
    T = K.fk(ch, np.radians([20, -80, 70, -60, 45, 30]))
    res = ik.solve(ch, T)[0]
    assert len(res.solutions) == 8
    assert len({s.branch for s in res.solutions}) == 8


@pytest.mark.parametrize("name", ["cartesian", "cylindrical", "polar"])
def test_numerical_solver_on_other_structures(name):
    ch = template(name)
    assert ik.analytic_solver(ch) is None
    q = random_q(ch, 40)
    T = K.fk(ch, q)
    for Ti, res in zip(T, ik.solve(ch, T)):
        assert res.solutions and res.method == "numeric"
        for s in res.solutions:
            np.testing.assert_allclose(K.fk(ch, s.joints), Ti, atol=1e-8)


def test_numeric_solver_is_deterministic():
    ch = template("irb120")
    T = K.fk(ch, random_q(ch, 5))
    a, _ = ik.numeric_solve(ch, T)
    b, _ = ik.numeric_solve(ch, T)
    np.testing.assert_array_equal(a, b)


def test_limits_beyond_180_degrees_give_turn_variants():
    ch = template("irb120")  # axis 6: ±400°
    T = K.fk(ch, np.radians([10, 20, -30, 40, 50, 60]))
    res = ik.solve(ch, T)[0]
    s = res.solutions[0]
    variants = ik.turn_variants(ch, s.joints)
    assert s.turn_variants == len(variants) >= 2
    for v in variants:
        assert ch.within_limits(v)
        np.testing.assert_allclose(K.fk(ch, v), T, atol=1e-9)
    # 60° and 60° - 360° = -300° are both within ±400°
    assert any(abs(math.degrees(v[5]) - 60) < 1e-6 for v in variants)
    assert any(abs(math.degrees(v[5]) + 300) < 1e-6 for v in variants)


def test_solutions_outside_limits_are_rejected_and_explained():
    ch = two_segment(0.5, 0.3, limits=(-math.pi / 2, math.pi / 2))
    # reachable only with the elbow beyond 90°: stays exact but outside the limits
    T = K.fk(two_segment(0.5, 0.3), [0.0, math.radians(150)])
    res = ik.solve(ch, T, orientation_tol=4)[0]
    assert not res.solutions and res.rejected
    kin = K.RobotKinematics("arm", ch)
    c = RobotReach(kin).check(T)[0]
    assert c.verdict == "unreachable"
    assert c.reason.startswith("outside joint 2 limits") and "150.0°" in c.reason


def test_reasons_distance_and_orientation():
    ch = template("ur5e")
    kin = K.RobotKinematics("ur5e", ch)
    rr = RobotReach(kin)
    far = np.eye(4)
    far[:3, 3] = (2.0, 0.0, 0.1)
    c = rr.check(far)[0]
    assert c.verdict == "unreachable" and "2001 mm from the shoulder, beyond the arm's proven reach of 1029 mm" \
        in c.reason
    lo, hi = rr.reach_range
    assert 0.85 < hi < 1.0  # 850 mm to the wrist plus the wrist offsets
    # the proven bound by hand (UR's DH): the shoulder is joint 2's origin, then a2 + a3 + d4 + d5 + d6, every link
    # stretched out in a line; a bound, so never below what the arm reaches
    from cellplan.reach.bounds import proven_reach

    assert proven_reach(ch, rr.shoulder) == pytest.approx(0.425 + 0.3922 + 0.1333 + 0.0997 + 0.0996, abs=1e-9)
    # tighter, by hand: joint 5's axis point is at most sqrt((a2 + a3)^2 + d4^2) from the shoulder (a2, a3 in one
    # plane, d4 across it), then d5 + d6; the branch and bound proves no more than 2 mm above that
    hand = math.hypot(0.425 + 0.3922, 0.1333) + 0.0997 + 0.0996
    assert hand - 1e-9 <= rr.proven_reach <= hand + 2e-3
    assert rr.proven_reach >= hi
    scara = template("scara")
    tilted = K.fk(scara, [0.3, 0.4, 0.1, 0.0])
    from cellplan import transforms as tf

    tilted = tilted @ tf.rot_x(math.radians(23))
    c = RobotReach(K.RobotKinematics("scara", scara)).check(tilted)[0]
    assert c.verdict == "orientation"
    assert c.reason.startswith("position reachable within the joint limits, but not with this orientation: the "
                               "smallest orientation error found with the position held is 23.0°")


def test_mimic_joint_follows_its_master():
    from cellplan import transforms as tf

    elements = [("joint", {"type": "R", "axis": (0, 0, 1), "name": "a"}), ("fixed", tf.trans([0.4, 0, 0])),
                ("joint", {"type": "R", "axis": (0, 0, 1), "name": "b"})]
    ch = K.chain_from_axes(elements, mimic={"b": ("a", 2.0, 0.1)})
    assert ch.dof == 1 and ch.names == ("a",)
    plain = K.chain_from_axes(elements)
    for qa in rng.uniform(-2, 2, 10):
        np.testing.assert_allclose(K.fk(ch, [qa]), K.fk(plain, [qa, 2 * qa + 0.1]), atol=1e-14)
        J = K.jacobian(ch, [qa])
        Jp = K.jacobian(plain, [qa, 2 * qa + 0.1])
        np.testing.assert_allclose(J[:, 0], Jp[:, 0] + 2 * Jp[:, 1], atol=1e-14)


@needs_shared
@pytest.mark.parametrize("urdf,kind", [
    ("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf", "ur_wrist"),
    ("example-robot-data/robots/ur_description/urdf/ur10_robot.urdf", "ur_wrist"),
    ("abb_irb2400_support/urdf/irb2400.urdf", "spherical_wrist"),
    ("kuka_kr16_support/urdf/kr16_2.urdf", "spherical_wrist"),
])
def test_analytic_ik_on_real_urdf_robots(urdf, kind):
    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    path = str(ROBOTS / urdf)
    ch = chain_from_urdf(path, root_link(path), "tool0")
    assert ik.analytic_solver(ch).kind == kind
    q = random_q(ch, 500)
    T = K.fk(ch, q)
    b = ik.solve_arrays(ch, T)
    assert b.success.mean() == 1.0
    qv = b.q[b.valid]
    Tv = np.repeat(T, b.q.shape[1], axis=0)[b.valid.ravel()]
    np.testing.assert_allclose(K.fk(ch, qv), Tv, atol=1e-8)


@needs_shared
def test_panda_seven_axes_numerically():
    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    path = str(ROBOTS / "example-robot-data/robots/panda_description/urdf/panda.urdf")
    ch = chain_from_urdf(path, root_link(path), "panda_link8")
    assert ch.dof == 7 and ik.analytic_solver(ch) is None
    T = K.fk(ch, random_q(ch, 20))
    res = ik.solve(ch, T)
    assert sum(bool(r.solutions) for r in res) >= 19


@needs_shared
def test_joint_margin_only_when_no_clear_solution_exists():
    """A pose of the 7-axis Panda that a configuration 10° clear of every limit reaches, handed to the verdict with
    only a solution 1° from a limit (as a search may return): the clear-solution search finds one clear of every
    limit (checked by FK and by its margins), the verdict is ok; a joint whose whole range is within the margin
    has no clear solution, and the verdict stays joint_margin."""
    from cellplan.kinematics.urdf import chain_from_urdf
    from cellplan.model.urdf import root_link

    path = str(ROBOTS / "example-robot-data/robots/panda_description/urdf/panda.urdf")
    ch = chain_from_urdf(path, root_link(path), "panda_link8")
    rr = RobotReach(K.RobotKinematics("panda", ch))
    assert not rr.exhaustive
    q_clear = (ch.lower + ch.upper) / 2 + np.radians([20, 10, -15, 0, 25, 0, 10])
    q_clear = np.clip(q_clear, ch.lower + np.radians(10), ch.upper - np.radians(10))
    T = K.fk(ch, q_clear)
    near = q_clear.copy()
    near[6] = ch.upper[6] - np.radians(1)  # not a solution of T: only what the verdict is handed
    res = [ik.IKResult(T, solutions=[ik.Solution(near, 0.0, 0.0, "numeric", True)])]
    rr._clear_search(res)
    assert len(res[0].solutions) == 2
    found = res[0].solutions[1].joints
    np.testing.assert_allclose(K.fk(ch, found), T, atol=1e-6)
    assert np.min(np.minimum(found - ch.lower, ch.upper - found)) >= math.radians(5) - 1e-9
    (c,) = rr._verdicts(["p"], T[None], res)
    assert c.verdict == "ok" and c.joint_margin >= math.radians(5) - 1e-9
    # a joint with 8° of range cannot be 5° from both limits: no clear solution, joint_margin stands
    tight = replace(ch, lower=ch.lower.copy(), upper=ch.upper.copy())
    lo, hi = tight.lower.copy(), tight.upper.copy()
    lo[6], hi[6] = q_clear[6] - math.radians(4), q_clear[6] + math.radians(4)
    tight = replace(ch, lower=lo, upper=hi)
    rt = RobotReach(K.RobotKinematics("panda", tight))
    res = [ik.IKResult(T, solutions=[ik.Solution(q_clear, 0.0, 0.0, "numeric", True)])]
    rt._clear_search(res)
    assert len(res[0].solutions) == 1 and rt._verdicts(["p"], T[None], res)[0].verdict == "joint_margin"


def test_a_pose_beyond_every_stroke_is_unreachable_and_ik_never_says_reachable_without_a_solution(run, tmp_path):
    """A gantry (numeric IK, no shoulder) asked for a point 15.6 m from its base, whose strokes and links add up
    to 8.75 m: unreachable by that bound, not a failed search; `ik` says reachable only with a solution."""
    cell = tmp_path / "g.yaml"
    cell.write_text("robots:\n  - {name: g, model: cartesian}\n")
    import json

    r = run("ik", cell, "--pose", "9000,9000,9000,180,0,0", "--json")
    res = json.loads(r.stdout)["results"][0]
    assert r.exit_code == 1 and res["verdict"] == "unreachable" and res["reachable"] is False
    assert "beyond the robot's proven reach of 8750 mm" in res["reason"]
    ch = template("cartesian")  # templates/robots/cartesian.yaml: 2000 mm column, strokes 3000 + 2000 + 1500 mm,
    assert ch.reach_bound() == pytest.approx(2.0 + 3.0 + 2.0 + 1.5 + 0.15 + 0.1)  # 150 mm to the c axis, 100 to the end
    # a search_failed pose (numeric search that found nothing, no bound deciding): never "reachable"
    from cellplan.render.reach import ik_json
    from cellplan.reach.verdicts import PoseCheck, Verdict

    c = PoseCheck("p", np.eye(4), Verdict.SEARCH_FAILED, "no solution found")
    assert ik_json("g", ch, [c])["results"][0]["reachable"] is False
