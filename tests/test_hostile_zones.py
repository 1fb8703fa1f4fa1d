"""#36 W3: a robot that stands in an interference zone from the start holds it (it was never requested: both TCPs
inside for the whole cycle, verdict pass). Two one-joint arms of radius 1 m whose tips meet in a shared box."""

from __future__ import annotations

import pytest

from cellplan.model import parse_cell
from cellplan.run import RunOptions, run_cell

from .test_collision import A_DEG, V_DEG

ARM = """  - name: {name}
    base: {{xyz: [{x}, 0, {z}]}}
    kinematics:
      vector:
        joints: [{{name: j1, type: R, e: z, limits: [-360, 360], velocity: {v}, acceleration: {a}}}]
        end: [1000, 0, 0]
    links: [{{link: 1, shapes: [{{kind: sphere, radius: 10, pose: {{xyz: [1000, 0, 0]}}}}]}}]
    home: [{q0}]
    program:
{program}"""


def cell(a_home, a_prog, b_home, b_prog, applies="tcp"):
    robots = ARM.format(name="a", x=0, z=0, q0=a_home, v=V_DEG, a=A_DEG, program=a_prog) + ARM.format(
        name="b", x=2000, z=300, q0=b_home, v=V_DEG, a=A_DEG, program=b_prog)
    zone = ("safety:\n  zones:\n    - {name: shared, rule: interference, box: [[900, -100, -100], [1100, 100, 400]], "
            f"robots: [a, b], applies_to: {applies}}}\n")
    text = (f"robots:\n{robots}obstacles:\n  - {{name: far, kind: box, size: [10, 10, 10], pose: {{xyz: [0, 0, -3000]}}}}\n"
            f"{zone}cycle: {{units: 1}}\n")
    res = parse_cell(text)
    assert not res.errors, res.errors
    return res.cell


IN_THEN_OUT = "      - dwell: 2 s\n      - move: {joints: [-60]}\n"
MOVE_IN = "      - move: {joints: [180]}\n      - dwell: 1 s\n      - move: {joints: [240]}\n"


@pytest.mark.parametrize("applies", ["tcp", "robot"])
def test_a_robot_standing_in_the_zone_holds_it_until_it_leaves(applies):
    # a stands in the zone (tip at x = 1 m) and dwells 2 s before it swings out; b swings in at once. b must wait
    # until a has left: its first entry after a's last
    run = run_cell(cell(0, IN_THEN_OUT, 240, MOVE_IN, applies), RunOptions(collision="off"))
    (z,) = [z for z in run.zones if z.zone == "shared"]
    a = [e for e in z.entries if e[0] == "a"]
    b = [e for e in z.entries if e[0] == "b"]
    assert a and a[0][2] == pytest.approx(0.0)  # a is in the zone from t = 0
    assert b and min(e[2] for e in b) >= max(e[3] for e in a) - 1e-9
    assert z.verdict == "pass" and not [f for f in run.safety.findings if f.code == "CP317"]
    waits = [e for e in run.sim.entries if e.lane == "b" and e.kind == "wait"]
    assert waits and waits[0].end >= 2.0


def test_two_robots_standing_in_the_zone_are_reported():
    # both stand in it from the start: inside at once (CP317), never a pass
    run = run_cell(cell(0, "      - dwell: 1 s\n", 180, "      - dwell: 1 s\n"), RunOptions(collision="off"))
    (z,) = [z for z in run.zones if z.zone == "shared"]
    assert z.verdict == "fail" and z.overlaps
    assert [f for f in run.safety.findings if f.code == "CP317"]


def test_a_robot_that_never_leaves_is_in_the_zone_when_the_other_enters():
    # a stands in the zone all run long (its program ends there): when b enters they are inside at once (CP317)
    run = run_cell(cell(0, "      - dwell: 1 s\n", 240, MOVE_IN), RunOptions(collision="off"))
    (z,) = [z for z in run.zones if z.zone == "shared"]
    assert z.verdict == "fail" and [f for f in run.safety.findings if f.code == "CP317"]
    waits = [e for e in run.sim.entries if e.lane == "b" and e.kind == "wait"]
    assert waits and waits[0].end == pytest.approx(1.0)  # b waited while a's program held the zone
