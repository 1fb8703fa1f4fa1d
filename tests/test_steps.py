"""One representation of what robots do (#21): a task expands into the steps docs/simulate.md describes, the same
kind of instructions a `program:` is made of; every check reads them. References: the macro expansion written out
by hand from docs/simulate.md, and the explicit program twin of tests/test_twins.py (its poses worked by hand)."""

from __future__ import annotations

import numpy as np

from cellplan.model import load_cell
from cellplan.model.steps import program_instructions, robot_instructions, task_instructions
from cellplan.reach.taskposes import target_poses

from .test_twins import twins


def _cells(tmp_path):
    t, p = twins(tmp_path)
    return load_cell(t).cell, load_cell(p).cell


def test_a_task_expands_as_the_docs_say(tmp_path):
    cell, _ = _cells(tmp_path)
    steps = task_instructions(cell, cell.tasks[0])
    # docs/simulate.md: PTP to the pick approach, [wait for the part] linear to the pick, grip, linear retreat,
    # PTP to the place approach, [wait for the place] linear to the place, release, linear retreat
    assert [(x.kind, x.motion if x.kind == "move" else "", x.label) for x in steps] == [
        ("move", "ptp", "to pick approach"), ("move", "linear", "pick approach"), ("grip", "", "grip"),
        ("move", "linear", "pick retreat"), ("move", "ptp", "to place approach"),
        ("move", "linear", "place approach"), ("release", "", "release"), ("move", "linear", "place retreat")]
    gates = [x.gate for x in steps]
    assert gates[1] == ("source", "nest") and gates[5] == ("place", "drop")
    assert sum(g is not None for g in gates) == 2
    assert steps[3].done == ("source", "nest") and steps[7].done == ("place", "drop")
    assert steps[2].part == "housing" and steps[2].duration == cell.grippers[0].close_time
    # the tool may touch the station from the move onto it to the move off it, not on the long moves
    assert [bool(x.touches) for x in steps] == [False, True, True, True, False, True, True, True]
    assert "nest" in steps[1].touches and "drop" in steps[6].touches


def test_the_task_and_its_program_twin_move_to_the_same_poses(tmp_path):
    tcell, pcell = _cells(tmp_path)
    tasks = robot_instructions(tcell, tcell.robots[0])
    prog = robot_instructions(pcell, pcell.robots[0])
    assert [x.kind for x in tasks] == [x.kind for x in prog]
    assert [x.motion for x in tasks if x.kind == "move"] == [x.motion for x in prog if x.kind == "move"]
    tp = [target_poses(tcell, x.target)[0][1] for x in tasks if x.kind == "move"]
    pp = [target_poses(pcell, x.target)[0][1] for x in prog if x.kind == "move"]
    # by hand: the nest pick at (450, -250, 200) mm pointing down (rpy 180, 0, 0), the drop at (450, 250, 200);
    # an 80 mm approach or retreat is 80 mm back along the tool axis (-z of the TCP): up, 280 mm
    hand = [(450, -250, 280), (450, -250, 200), (450, -250, 280), (450, 250, 280), (450, 250, 200), (450, 250, 280)]
    for a, b, h in zip(tp, pp, hand):
        assert np.allclose(a[:3, 3] * 1e3, h, atol=1e-9) and np.allclose(b[:3, 3] * 1e3, h, atol=1e-9)
        assert np.allclose(a[:3, 2], [0, 0, -1], atol=1e-12)  # the tool points down
    # the program's grip holds what the nest presents, as the task's grip holds its part
    assert [x.part for x in tasks if x.kind == "grip"] == [x.part for x in prog if x.kind == "grip"] == ["housing"]
    assert [bool(x.touches) for x in tasks] == [bool(x.touches) for x in prog]


def test_the_simulated_steps_carry_part_and_contact_for_both(tmp_path):
    from cellplan.sim.simulate import simulate

    t, p = twins(tmp_path)
    got = []
    for path in (t, p):
        cell = load_cell(path).cell
        res = simulate(cell, units=2)
        steps = res.programs["arm"]
        got.append([(s.kind, round(s.duration, 9), s.part, bool(s.touches)) for s in steps])
        assert res.cycle_time is not None
    assert got[0] == got[1]  # the same steps, the same durations, the same held part and tool contacts
    assert ("grip", got[0][2][1], "housing", True) == got[0][2]


def test_program_lines_are_located_at_their_line(tmp_path):
    _, pcell = _cells(tmp_path)
    prog = program_instructions(pcell, pcell.robots[0])
    assert [x.at for x in prog] == [("robots", 0, "program", k) for k in range(8)]
    assert prog[2].label == "step 3: grip" and prog[2].owner == "program step 3"
