"""A task's legs (#37): each linear approach and retreat at its own TCP speed (`leg_speed`), the rest at the
task's `tcp_speed`. Hand-worked on a gantry whose axes move 1 m/s, 2 m/s² (its TCP: 1 m/s, `max_tcp_acceleration` 2 m/s²): a straight
line of L at v with acceleration a takes L/v + v/a (a trapezoid, L ≥ v²/a)."""

import pytest

from cellplan.model import parse_cell
from cellplan.sim.simulate import simulate

CELL = """
cell: {name: legs}
robots:
  - name: g
    kinematics:
      vector:
        joints:
          - {name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: y, type: T, e: y, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: z, type: T, e: z, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
    max_tcp_speed: 1000 mm/s
    max_tcp_acceleration: 2 m/s^2
    home: [0, 0, 100]
    tool: {gripper: jaw}
grippers:
  - {name: jaw, kind: two_finger_parallel, close_time: 0.3 s, open_time: 0.2 s}
feeders:
  - {name: fixture, kind: fixture_table, picks: [{xyz: [0, 0, 0]}]}
targets:
  - {name: drop, xyz: [1000, 0, 0]}
tasks:
  - {name: move, robot: g, from: fixture, to: drop, approach: 100, retreat: 100, tcp_speed: 250 mm/s%s}
"""


def _durations(extra=""):
    res = parse_cell(CELL % extra)
    assert res.ok, [f.text() for f in res.errors]
    r = simulate(res.cell, units=2)
    return {e.step: e.end - e.start for e in r.entries if e.lane == "g" and e.unit == 1 and e.kind == "linear"}


def line(L, v, a=2.0):
    assert L >= v * v / a
    return L / v + v / a


def test_each_leg_at_its_own_speed():
    d = _durations(", leg_speed: {pick_approach: 50 mm/s, place_retreat: 0.2 m/s}")
    assert d["pick approach"] == pytest.approx(line(0.1, 0.05), rel=1e-6)
    assert d["place retreat"] == pytest.approx(line(0.1, 0.2), rel=1e-6)
    assert d["pick retreat"] == pytest.approx(line(0.1, 0.25), rel=1e-6)  # the task's tcp_speed
    assert d["place approach"] == pytest.approx(line(0.1, 0.25), rel=1e-6)


def test_without_leg_speeds_every_leg_at_the_task_speed():
    d = _durations()
    assert set(d) == {"pick approach", "pick retreat", "place approach", "place retreat"}
    assert all(x == pytest.approx(line(0.1, 0.25), rel=1e-6) for x in d.values())


def test_a_leg_speed_is_validated_like_a_speed():
    res = parse_cell(CELL % ", leg_speed: {pick_aproach: 50 mm/s}")
    assert not res.ok and any("pick_aproach" in f.text() for f in res.errors)
    res = parse_cell(CELL % ", leg_speed: {pick_approach: -5}")
    assert not res.ok
