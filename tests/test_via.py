"""Via points in tasks (#24): the task passes them in order between its pick retreat and its place approach; each
is a pose reach checks; the move times add up to the segments' closed forms ([P1], by hand)."""

from __future__ import annotations

import math

import pytest

from cellplan.model import parse_cell
from cellplan.sim.motion import trapezoid_time
from cellplan.sim.simulate import simulate

from .test_collision import A_DEG, V_DEG

# a one-joint arm about z (radius 1 m): its pick at 0°, its place at 90°, a via point at 150° (a detour over the
# back): PTP 0° → 150° → 90°, each a [P1] trapezoid of that joint
CELL = f"""
robots:
  - name: arm
    kinematics:
      vector:
        joints: [{{name: j1, type: R, e: z, limits: [-180, 180], velocity: {V_DEG}, acceleration: {A_DEG}}}]
        end: [1000, 0, 0]
    home: [0]
feeders:
  - {{name: a, kind: fixture_table, pose: {{xyz: [1000, 0, 0]}}, picks: [{{xyz: [0, 0, 0]}}]}}
targets:
  - {{name: b, xyz: [0, 1000, 0], rpy: [0, 0, 90]}}
  - {{name: back, xyz: [{1000 * math.cos(math.radians(150)):.6f}, {1000 * math.sin(math.radians(150)):.6f}, 0],
     rpy: [0, 0, 150]}}
tasks:
  - {{name: move_it, robot: arm, from: a, to: b, via: [back]}}
cycle: {{units: 1}}
"""


def t_of(deg: float) -> float:
    return float(trapezoid_time(math.radians(deg), math.radians(V_DEG), math.radians(A_DEG)))


def test_via_point_times_are_the_segments_closed_forms():
    res = parse_cell(CELL)
    assert not res.errors, res.errors
    sim = simulate(res.cell)
    steps = [(e.step, e.end - e.start) for e in sim.entries if e.lane == "arm" and e.kind in ("ptp", "linear")]
    names = [s for s, _ in steps]
    assert names.index("via 1 back") < names.index("to place")
    via = dict(steps)["via 1 back"]
    place = dict(steps)["to place"]
    assert via == pytest.approx(t_of(150), abs=1e-9) and place == pytest.approx(t_of(60), abs=1e-9)
    assert sim.makespan == pytest.approx(t_of(150) + t_of(60), abs=1e-9)  # the pick is where the arm starts


def test_via_poses_are_reach_checked_and_unknown_frames_located():
    from cellplan.reach.taskposes import task_poses

    cell = parse_cell(CELL).cell
    assert "move_it:via 1 back" in [p.name for p in task_poses(cell)]
    res = parse_cell(CELL.replace("via: [back]", "via: [bakc]"))
    assert [e.code for e in res.errors] == ["CP102"] and "did you mean `back`" in (res.errors[0].hint or "")
