"""Interference zones (#24; method.md §15): one robot inside at a time, first come first served.

Two one-joint arms (the swinging arm of test_collision, radius 1 m) each swing their tip into a shared box, dwell
there 1 s and swing back. Alone each unit takes 2·T + 1 s (T the [P1] time of the 60° swing, by hand); sharing the
zone the second waits until the first has swung out, so one unit of both takes 2·(2·T + 1) s."""

from __future__ import annotations

import math

import pytest

from cellplan.model import parse_cell
from cellplan.run import RunOptions, run_cell
from cellplan.sim.motion import trapezoid_time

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
      - move: {{joints: [{q1}]}}
      - dwell: 1 s
      - move: {{joints: [{q0}]}}
"""


def cell(rule="interference", units=1):
    robots = ARM.format(name="a", x=0, z=0, q0=-60, q1=0, v=V_DEG, a=A_DEG) + ARM.format(
        name="b", x=2000, z=300, q0=240, q1=180, v=V_DEG, a=A_DEG)
    zone = (f"safety:\n  zones:\n    - {{name: shared, rule: {rule}, box: [[900, -100, -100], [1100, 100, 400]]"
            + (", robots: [a, b], applies_to: tcp" if rule == "interference" else "") + "}\n")
    text = f"robots:\n{robots}obstacles:\n  - {{name: far, kind: box, size: [10, 10, 10], pose: {{xyz: [0, 0, -3000]}}}}\n" \
           f"{zone}cycle: {{units: {units}}}\n"
    res = parse_cell(text)
    assert not res.errors, res.errors
    return res.cell


def swing() -> float:
    return float(trapezoid_time(math.radians(60), math.radians(V_DEG), math.radians(A_DEG)))


def test_the_second_robot_waits_until_the_first_has_left():
    T = swing()
    free = run_cell(cell("monitored"), RunOptions(collision="off"))
    assert free.sim.makespan == pytest.approx(2 * T + 1, abs=1e-6)  # both at once without the rule
    run = run_cell(cell(), RunOptions(collision="off"))
    assert run.sim.makespan == pytest.approx(2 * (2 * T + 1), abs=1e-6)
    waits = [e for e in run.sim.entries if e.kind == "wait" and e.lane == "b"]
    assert waits and waits[0].end == pytest.approx(2 * T + 1, abs=1e-6) and "interference zone shared" in waits[0].waits_for
    (z,) = [z for z in run.zones if z.zone == "shared"]
    assert z.verdict == "pass" and {e[0] for e in z.entries} == {"a", "b"} and not z.overlaps
    a = [e for e in z.entries if e[0] == "a"]
    b = [e for e in z.entries if e[0] == "b"]
    assert max(e[3] for e in a) <= min(e[2] for e in b)  # the entries never overlap
    assert not [f for f in run.safety.findings if f.code == "CP317"]


def test_the_robots_bodies_by_default_are_watched_by_their_pieces():
    # without `applies_to: tcp` every body counts, by a sphere round each of its pieces: the arms' 10 mm tip spheres
    # enter with the same moves as their TCPs, so the schedule is the TCP one (a sphere round the link frame, 1.01 m
    # about the axis, would have let a hold the zone through all its units)
    bodies = run_cell(_with(cell(units=2), applies_to=None), RunOptions(collision="off"))
    tcp = run_cell(cell(units=2), RunOptions(collision="off"))
    (z,) = [z for z in bodies.zones if z.zone == "shared"]
    (zt,) = [z2 for z2 in tcp.zones if z2.zone == "shared"]
    assert not z.overlaps
    assert [e[0] for e in sorted(z.entries, key=lambda e: e[2])] == [e[0] for e in sorted(zt.entries,
                                                                                        key=lambda e: e[2])]
    assert [e[0] for e in sorted(zt.entries, key=lambda e: e[2])] == ["a", "b", "a", "b"]
    assert bodies.sim.makespan == pytest.approx(tcp.sim.makespan, abs=1e-6)


def _with(c, **kw):
    zones = tuple(z.model_copy(update=kw) if z.rule == "interference" else z for z in c.safety.zones)
    return c.model_copy(update={"safety": c.safety.model_copy(update={"zones": zones})})


def test_several_units_alternate_and_the_cycle_is_the_serialised_one():
    T = swing()
    run = run_cell(cell(units=4), RunOptions(collision="off"))
    (z,) = [z for z in run.zones if z.zone == "shared"]
    assert not z.overlaps and len(z.entries) == 8
    assert run.sim.cycle_time == pytest.approx(2 * (2 * T + 1), abs=1e-6)


def test_an_interference_zone_needs_two_robots():
    text = "robots:\n  - {name: a, model: ur5e}\nsafety:\n  zones:\n    - {name: z, rule: interference, " \
           "box: [[0, 0, 0], [1, 1, 1]], robots: [a]}\n"
    res = parse_cell(text)
    assert [e.code for e in res.errors] == ["CP104"] and "at least two" in res.errors[0].message


def test_a_signal_awaited_inside_the_zone_is_awaited_before_entering():
    # a would wait inside the zone for a signal b sets only after its own turn in the zone: a deadlock when a holds
    # the zone while it waits. A controller's interlock (method.md §16) lets a in only when what it waits for inside
    # is ready, so a waits outside, b runs its turn and sets the signal, then a goes in
    c = cell()
    robots = []
    for r in c.robots:
        prog = list(r.program)
        if r.name == "a":
            prog[1] = prog[1].model_copy(update={"dwell": None, "wait": "go"})
        else:
            prog.append(prog[1].model_copy(update={"dwell": None, "set": "go"}))
        robots.append(r.model_copy(update={"program": tuple(prog)}))
    c = c.model_copy(update={"robots": tuple(robots)})
    run = run_cell(c, RunOptions(collision="off"))
    assert not [f for f in run.sim.findings if f.code == "CP303"]
    T = swing()
    assert run.sim.makespan == pytest.approx(2 * (2 * T) + 1, abs=1e-6)  # b's turn (2T + 1 s), then a's (2T)
    waits = [e for e in run.sim.entries if e.lane == "a" and e.kind == "wait"]
    assert waits and "signal go" in waits[0].waits_for and "before entering shared" in waits[0].waits_for
    (z,) = [z for z in run.zones if z.zone == "shared"]
    assert not z.overlaps


def test_a_robot_waits_for_its_station_before_it_enters_the_zone():
    # the two-arm example with its table zone watching the arms' bodies: the right arm's gripper is in the zone at its
    # approach point above the table, where it waits for the table to index; it waits for that before it enters
    # (holding the zone while waiting for the part the other arm brings would be a deadlock)
    from cellplan.model import load_cell

    from .conftest import CELLS

    c = _with(load_cell(CELLS / "dual_arm_conveyor.yaml").cell, applies_to=None)
    run = run_cell(c, RunOptions(collision="off", units=6))
    assert not [f for f in run.sim.findings if f.code == "CP303"]
    assert any("before entering table_share" in (e.waits_for or "") for e in run.sim.entries if e.kind == "wait")
    (z,) = [z for z in run.zones if z.zone == "table_share"]
    assert not z.overlaps and {e[0] for e in z.entries} == {"left", "right"}
