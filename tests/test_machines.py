"""Machines that process parts (#24; method.md §15): cycles worked by hand from the event semantics.

The robot's own loop T_robot is taken from the same cell with the machine replaced by a fixture table at the same
place (the same poses, so the same moves); method.md §15 then gives the cycle in closed form:
T = T_robot + max(0, P − T_overlap), with the door's open and close times and the machine's load and unload
times added to P where the robot waits for them."""

from __future__ import annotations

import pytest

from cellplan.model import parse_cell
from cellplan.sim.simulate import simulate


def cell_text(process: str | None, order=("load", "unload"), second: str | None = None) -> str:
    """A UR10e loading a machine from a fixture and unloading it to a drop (``process``: the machine's process block,
    or None for a fixture table in its place); ``second``: a second machine's process block (tended in between)."""
    mill = (f"  - {{name: mill, kind: machine, pose: {{xyz: [600, 300, 0]}}, picks: [{{xyz: [0, 0, 100], "
            f"rpy: [180, 0, 0]}}], process: {process}}}" if process else
            "  - {name: mill, kind: fixture_table, pose: {xyz: [600, 300, 0]}, picks: [{xyz: [0, 0, 100], "
            "rpy: [180, 0, 0]}]}")
    lathe = ""
    tasks = {"load": "  - {name: load, robot: arm, from: fix, to: mill, approach: 80, retreat: 80}",
             "unload": "  - {name: unload, robot: arm, from: mill, to: drop, approach: 80, retreat: 80}"}
    if second is not None:
        kind = f"kind: machine, process: {second}" if second else "kind: fixture_table"
        lathe = (f"  - {{name: lathe, {kind}, pose: {{xyz: [-600, 300, 0]}}, picks: [{{xyz: [0, 0, 100], "
                 f"rpy: [180, 0, 0]}}]}}")
        tasks["load2"] = "  - {name: load2, robot: arm, from: fix, to: lathe, approach: 80, retreat: 80}"
        tasks["unload2"] = "  - {name: unload2, robot: arm, from: lathe, to: drop, approach: 80, retreat: 80}"
    task_lines = "\n".join(tasks[k] for k in order)
    return f"""
robots:
  - name: arm
    model: ur10e
    tool: {{gripper: jaw}}
    home: [0, -90, 90, -90, -90, 0]
grippers:
  - {{name: jaw, kind: two_finger_parallel, payload: 5 kg, mass: 1 kg, stroke: 40, close_time: 0.2 s, open_time: 0.2 s,
     tcp: {{xyz: [0, 0, 150]}}}}
feeders:
  - {{name: fix, kind: fixture_table, pose: {{xyz: [600, -300, 0]}}, picks: [{{xyz: [0, 0, 100], rpy: [180, 0, 0]}}]}}
{mill}
{lathe}
targets:
  - {{name: drop, robot: arm, xyz: [0, 700, 200], rpy: [180, 0, 0]}}
tasks:
{task_lines}
cycle: {{units: 5}}
"""


def sim(text):
    res = parse_cell(text)
    assert not res.errors, res.errors
    return simulate(res.cell)


def test_a_machine_slower_than_the_robot_adds_its_process_time():
    # load(u) then unload(u): the robot waits above the machine for the whole process, T = T_robot + P
    robot = sim(cell_text(None)).cycle_time
    for P in (4.0, 10.0):
        res = sim(cell_text(f"{{time: {P} s}}"))
        assert res.cycle_time == pytest.approx(robot + P, abs=1e-6)
        procs = [e for e in res.entries if e.lane == "mill" and e.kind == "process"]
        assert len(procs) == 5 and all(e.end - e.start == pytest.approx(P) for e in procs)
        for e in procs:  # each pick of a part starts after its process ended
            pick = next(x for x in res.entries if x.task == "unload" and x.unit == e.unit and x.step == "grip")
            assert pick.start >= e.end - 1e-9


def test_door_and_the_machines_own_load_and_unload_times_add_where_the_robot_waits():
    robot = sim(cell_text(None)).cycle_time
    res = sim(cell_text("{time: 6 s, load_time: 0.5 s, unload_time: 0.7 s, door: {open_time: 1.5 s, close_time: 2 s}}"))
    assert res.cycle_time == pytest.approx(robot + 6 + 0.5 + 0.7 + 1.5 + 2, abs=1e-6)
    steps = [e.step for e in res.entries if e.lane == "mill" and e.unit == 0]
    assert steps == ["close door", "load", "process", "unload", "open door"]


def test_two_machines_tended_by_one_robot_overlap_their_processes():
    # load mill, load lathe, unload mill, unload lathe: while one machine runs, the robot tends the other. A short
    # process is hidden (robot-bound: the fixture twin's cycle); a long one is not: the robot waits P - T_overlap,
    # T_overlap being the robot's work between putting the part into the mill and its pick approach there
    order = ("load", "load2", "unload", "unload2")
    robot = sim(cell_text(None, order, second="")).cycle_time
    short = sim(cell_text("{time: 0.5 s}", order, second="{time: 0.5 s}"))
    assert short.cycle_time == pytest.approx(robot, abs=1e-6)
    twin = sim(cell_text(None, order, second="")).entries
    u = 3  # a steady unit: in the twin, the robot's work between the mill's put and its pick approach there
    put = next(e for e in twin if e.task == "load" and e.unit == u and e.step == "place retreat")
    reach = next(e for e in twin if e.task == "unload" and e.unit == u and e.step == "pick approach")
    overlap = reach.start - put.end
    assert 0.5 < overlap < 20
    long_ = sim(cell_text("{time: 20 s}", order, second="{time: 0.5 s}"))
    assert long_.cycle_time == pytest.approx(robot + 20 - overlap, abs=1e-6)


def test_capacity_one_a_put_waits_for_the_part_taken_out():
    # the next part goes in only after the previous one came out (one part at a time)
    res = sim(cell_text("{time: 3 s}"))
    tl = res.entries
    for u in range(1, 5):
        out = next(e for e in tl if e.task == "unload" and e.unit == u - 1 and e.step == "pick retreat")
        put = next(e for e in tl if e.task == "load" and e.unit == u and e.step == "release")
        assert put.start >= out.end - 1e-9


def test_a_machine_without_process_and_a_start_signal_nothing_sets_are_located_errors():
    text = cell_text("{time: 3 s}").replace("process: {time: 3 s}", "process: {time: 3 s, start_on: go}")
    res = parse_cell(text)
    assert [e.code for e in res.errors] == ["CP102"] and "go" in res.errors[0].message
    text = cell_text("{time: 3 s}").replace(", process: {time: 3 s}", "")
    res = parse_cell(text)
    assert [e.code for e in res.errors] == ["CP116"] and "process" in res.errors[0].message


def test_a_machine_waits_for_its_start_signal_and_sets_its_done_signal():
    # a PLC stand-in (a second robot's program) gives `go` 5 s into each of its units and waits for `cut`, which the
    # mill sets at the end of each process: the process starts at max(part in + load, go), and the program's wait
    # ends at the process end
    text = cell_text("{time: 3 s, load_time: 0.5 s, start_on: go, done: cut}").replace("robots:\n", """robots:
  - name: plc
    base: {xyz: [0, -3000, 0]}
    kinematics: {vector: {joints: [{name: j1, type: R, e: z, limits: [-180, 180]}], end: [100, 0, 0]}}
    home: [0]
    program:
      - dwell: 5 s
      - set: go
      - wait: cut
      - dwell: 0.1 s
""", 1)
    res = sim(text)
    tl = res.entries
    for u in range(3):
        proc = next(e for e in tl if e.lane == "mill" and e.kind == "process" and e.unit == u)
        put = next(e for e in tl if e.task == "load" and e.unit == u and e.step == "place retreat")
        go = next(e for e in tl if e.lane == "plc" and e.unit == u and "set go" in e.step)
        assert proc.start == pytest.approx(max(put.end + 0.5, go.end), abs=1e-9)
        mill = [e.step for e in tl if e.lane == "mill" and e.unit == u]
        assert sorted(mill) == ["load", "process"]  # each once, however often the schedule asked
        wait = next(e for e in tl if e.lane == "plc" and e.unit == u and e.kind == "wait" and "cut" in (e.waits_for or ""))
        assert wait.end == pytest.approx(proc.end, abs=1e-9)


def test_a_conveyor_stops_part_present_signal():
    # a belt at 250 mm/s with a part every 1000 mm, its stop 500 mm along: part u arrives at 2 + 4u s (hand-worked);
    # a program waiting for the stop's signal starts when it arrives
    text = """
robots:
  - name: plc
    kinematics: {vector: {joints: [{name: j1, type: R, e: z, limits: [-180, 180]}], end: [100, 0, 0]}}
    home: [0]
    program:
      - wait: present
      - dwell: 0.5 s
conveyors:
  - {name: belt, kind: belt, path: [[0, 0, 0], [2000, 0, 0]], speed: 250 mm/s, spacing: 1000,
     stops: [{name: s, at: 500, signal: present}]}
cycle: {units: 3}
"""
    res = sim(text)
    waits = sorted((e.unit, e.end) for e in res.entries if e.kind == "wait" and e.lane == "plc")
    assert [w for _, w in waits] == pytest.approx([2.0, 6.0, 10.0], abs=1e-9)
