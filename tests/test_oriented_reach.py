"""Reach with the tool's orientation (#41): a pose whose position is reachable with another orientation says so, with
the smallest orientation error a search finds with the position held (was "position outside the workspace within the
joint limits" for a position with 8 solutions at another orientation, and "orientation off by 90.0°" where a smaller
tilt reaches). References: a planar arm worked by hand; for the UR10e, the returned joints themselves (FK) and a
60,000-orientation random sample the search must not do worse than."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan import transforms as tf
from cellplan.kinematics.robot import robot_kinematics
from cellplan.model import parse_cell
from cellplan.reach.verdicts import RobotReach, Verdict

PLANAR = """robots:
  - name: p
    kinematics:
      vector:
        joints:
          - {type: R, e: z, b: [0, 0, 0], limits: [-180, 180], velocity: 90}
          - {type: R, e: z, b: [500, 0, 0], limits: [-180, 180], velocity: 90}
          - {type: R, e: z, b: [500, 0, 0], limits: [-180, 180], velocity: 90}
        end: [200, 0, 0]
"""

UR10E = """robots:
  - name: pal
    model: ur10e
    base: {xyz: [0, 0, 300]}
    tool: {gripper: vac}
grippers:
  - {name: vac, kind: vacuum, mass: 3.2 kg, tcp: {xyz: [0, 0, 250]}}
"""


def reach(text):
    cell = parse_cell(text).cell
    return RobotReach(robot_kinematics(cell.robots[0], cell))


def pose(xyz_mm, rpy_deg):
    return tf.pose_to_matrix(np.asarray(xyz_mm, float) / 1e3, np.radians(rpy_deg))


def angle(Ra, Rb) -> float:
    return math.acos(max(-1.0, min(1.0, (np.trace(Ra.T @ Rb) - 1) / 2)))


def test_planar_arm_by_hand():
    """Links 500, 500 and a 200 mm tool, the TCP at (1100, 0) pointing back at the base (yaw 180°): the wrist would be
    1300 mm out, beyond 1000. With the tool at yaw φ the wrist is at |p - 200 u(φ)|, within 1000 mm when
    1100² + 200² - 2·1100·200·cos φ <= 1000², cos φ >= 0.25/0.44: |φ| <= 55.377°, so the smallest change is
    180° - 55.377° = 124.623°."""
    r = reach(PLANAR)
    c = r.check(pose((1100, 0, 0), (0, 0, 180))[None])[0]
    assert c.verdict is Verdict.ORIENTATION
    want = 180 - math.degrees(math.acos(0.25 / 0.44))
    assert math.degrees(c.orientation_error) == pytest.approx(want, abs=0.05)
    assert f"{want:.1f}°" in c.reason and "not with this orientation" in c.reason


@pytest.mark.parametrize("xyz,ref_deg", [((0, -850, 1500), 61.36), ((0, -950, 1350), 47.81)])
def test_the_reporters_poses_name_the_orientation_and_the_smallest_error_found(xyz, ref_deg):
    r = reach(UR10E)
    T = pose(xyz, (180, 0, 0))
    c = r.check(T[None])[0]
    assert c.verdict is Verdict.ORIENTATION, c.reason
    assert "position reachable within the joint limits, but not with this orientation" in c.reason
    assert "90.0°" not in c.reason
    # the joints it names hold the position and turn the tool by the error it states
    H = r.kin.base @ K.fk(r.chain, c.joints)
    assert np.linalg.norm(H[:3, 3] - T[:3, 3]) <= r.th.position_tolerance
    assert angle(H[:3, :3], T[:3, :3]) == pytest.approx(c.orientation_error, abs=2 * r.th.orientation_tolerance)
    assert r.chain.within_limits(c.joints)
    # no worse than the best of 60,000 random orientations (seed 0) with the position held: 61.36°, 47.81°
    assert math.degrees(c.orientation_error) <= ref_deg


def test_a_position_no_orientation_reaches_keeps_its_distance_reason():
    c = reach(UR10E).check(pose((0, -2000, 1350), (180, 0, 0))[None])[0]
    assert c.verdict is Verdict.UNREACHABLE and "from the shoulder" in c.reason


def test_oriented_margin_of_a_planar_arm_by_hand():
    """The TCP at (880, 0) with yaw 0: the wrist at (680, 0). With the orientation held the wrist moves as the TCP:
    along +x it leaves the 1000 mm circle after 320 mm; along ±y after sqrt(1000² - 680²) = 733 mm; along -x it
    folds through the base and reaches 1680 mm; out of the plane (z, the tool's z) the arm cannot move at all and
    those directions do not count. The margin: 320 mm along +x (the bisection brackets it from below)."""
    from cellplan.reach.orient import margin_directions, oriented_margins

    r = reach(PLANAR)
    T = pose((880, 0, 0), (0, 0, 0))
    c = r.check(T[None])[0]
    assert c.ok
    D = margin_directions(r.chain, r.to_base(T), c.joints)
    assert sorted(map(tuple, np.round(D, 9) + 0.0)) == [(-1, 0, 0), (0, -1, 0), (0, 1, 0), (1, 0, 0)]
    m, d = oriented_margins(r.chain, r.to_base(T)[None], [c.joints], r.th.position_tolerance,
                            r.th.orientation_tolerance)[0]
    assert 0.319 <= m <= 0.320 and np.allclose(d, (1, 0, 0))


def test_boundary_margin_requirement_reads_the_oriented_margin(run, tmp_path):
    """A UR10e pick retreat 900 mm up with the tool down: 644 mm inside the position-only workspace boundary, but
    160 mm below where it stops being reachable with the tool down (straight up): boundary_margin 200 mm is CP407
    (it passed on the position-only distance)."""
    import json

    text = UR10E + "targets:\n  - {name: retreat, robot: pal, xyz: [0, -850, 900], rpy: [180, 0, 0]}\n"
    f = tmp_path / "pal.yaml"
    f.write_text(text + "requirements: {boundary_margin: 200}\n")
    r = run("check", f, "--only", "validate,reach", "--format", "json")
    found = [x for x in json.loads(r.output)["files"][0]["findings"] if x["code"] == "CP407"]
    assert len(found) == 1, r.output
    msg = found[0]["message"]
    assert "becomes unreachable with its orientation 160 mm away (moving along [0.00, 0.00, 1.00]" in msg
    r = run("reach", f, "--json")
    t = json.loads(r.output)["robots"][0]["targets"][0]
    assert t["oriented_margin_mm"] == pytest.approx(160.2, abs=1.0) and t["oriented_direction"] == [0, 0, 1]
    assert t["boundary_distance_mm"] > 600


def test_the_search_runs_for_the_first_poses_of_a_run_and_says_so_for_the_rest(monkeypatch):
    """The orientation search costs up to a second a pose on a numeric arm; a run searches the first
    orient.SEARCHED failing poses and finds the rest's error by a position-first solve, saying so. The planar arm
    of the hand-worked case, the same pose twice with the budget at one: the first by the search (124.6°, the tool's
    axis named); the second by the position-first solve, which misses this position (what the search is for), so
    it is a search failure that says the orientation search did not run for it."""
    import cellplan.reach.orient as orient

    monkeypatch.setattr(orient, "SEARCHED", 1)
    r = reach(PLANAR)
    T = pose((1100, 0, 0), (0, 0, 180))
    first, second = r.check(np.stack([T, T]))
    want = 180 - math.degrees(math.acos(0.25 / 0.44))
    assert first.verdict is Verdict.ORIENTATION and "the tool turned about" in first.reason
    assert math.degrees(first.orientation_error) == pytest.approx(want, abs=0.05)
    assert second.verdict is Verdict.SEARCH_FAILED, second.reason
    assert second.reason.endswith("; the orientation search runs for the first 1 such poses of a robot in a run")


def test_the_margins_of_many_targets_at_once_are_each_targets_own():
    """oriented_margins batches every target's ladder and each bisection round (one IK per round, not per target):
    30 UR10e targets at once give each the margin and direction it has alone."""
    from cellplan.reach.orient import oriented_margins

    r = reach(UR10E)
    rng = np.random.default_rng(7)
    T = r.kin.tcp(rng.uniform(-np.pi, np.pi, (40, 6)))
    checks = r.check(T)
    have = [i for i, c in enumerate(checks) if c.solutions and c.joints is not None][:30]
    Tb, Q = r.to_base(T[have]), [checks[i].joints for i in have]
    tol = (r.th.position_tolerance, r.th.orientation_tolerance)
    together = oriented_margins(r.chain, Tb, Q, *tol)
    assert len(have) >= 20 and any(m is not None and m[0] < 0.5 for m in together)
    assert together == [oriented_margins(r.chain, Tb[k:k + 1], Q[k:k + 1], *tol)[0] for k in range(len(have))]


def test_a_study_reads_no_reasons_so_its_poses_get_no_search_and_count_the_same():
    """A layout study counts the poses reached (study.score: an error verdict or no solution is not reached), so its
    reach runs without the orientation search (cell_reach(search=False)): on the reach-verdicts example the same
    poses are reached and not reached as with the search, and a pose the search would explain says none ran."""
    from cellplan.model import load_cell
    from cellplan.reach.cells import cell_reach

    from .conftest import CELLS

    cell = load_cell(CELLS / "reach_verdicts.yaml").cell

    def reached(search):
        got = [(name, c) for name, _, checks, _ in cell_reach(cell, branches=False, search=search) for c in checks]
        return {(name, c.name): not (c.severity == "error" or not c.solutions) for name, c in got}, [c for _, c in got]

    with_search, checks_s = reached(True)
    without, checks_n = reached(False)
    assert with_search == without and not all(with_search.values())
    explained = [(a, b) for a, b in zip(checks_s, checks_n) if "the tool turned about" in (a.reason or "")]
    assert explained and all("the tool turned about" not in (b.reason or "") for b in checks_n)
    assert all("no orientation search" in (b.reason or "") for _, b in explained)


def test_an_analytic_arm_past_the_budget_is_unreachable_without_claiming_its_position_is(monkeypatch):
    """An arm with an analytic solver misses no solution, so a pose without one is unreachable; past the search
    budget nothing says whether its position is reachable with another orientation, and the reason must not claim
    the position lies outside the workspace. The reporter's UR10e pose twice, the budget at one: the first names the
    orientation, the second is unreachable and says the search did not run."""
    import cellplan.reach.orient as orient

    monkeypatch.setattr(orient, "SEARCHED", 1)
    T = pose((0, -850, 1500), (180, 0, 0))
    first, second = reach(UR10E).check(np.stack([T, T]))
    assert first.verdict is Verdict.ORIENTATION and "the tool turned about" in first.reason, first.reason
    assert second.verdict is Verdict.UNREACHABLE and "outside the workspace" not in second.reason, second.reason
    assert second.reason.endswith("was not searched; the orientation search runs for the first 1 such poses of a "
                                  "robot in a run")
