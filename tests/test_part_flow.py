"""Parts flow through the cell (#37, method.md §16): a station a robot puts into holds only what was put there, so
a pick from it waits for a put and a put waits for room; programs pick and put at stations as tasks do.

Two one-joint arms (radius 1 m; test_collision's limits) meet at a buffer table where the tips of both arms
are (x = 1 m): a loader takes a part from a bin (an operator-filled source) at its home, swings in (T), puts it in
the buffer and swings back (T); an unloader swings in (T), takes it and swings back (T), then dwells. Every
figure below is worked by hand from T, the [P1] time of the 60° swing."""

from __future__ import annotations

import math

import pytest

from cellplan.model import parse_cell
from cellplan.run import RunOptions, run_cell
from cellplan.sim.motion import trapezoid_time
from cellplan.sim.simulate import simulate

from .test_collision import A_DEG, V_DEG
from .test_hostile_zones import ARM  # a one-joint arm of radius 1 m with a program



def T() -> float:
    return float(trapezoid_time(math.radians(60), math.radians(V_DEG), math.radians(A_DEG)))


def cell_text(loader_first="", unloader_dwell=0.0, capacity=1, zone=False, units=12):
    a = ARM.format(name="loader", x=0, z=0, q0=-60, v=V_DEG, a=A_DEG, program=(
        loader_first +
        "      - grip: true\n        at: bin\n"
        "      - move: {joints: [0]}\n"
        "      - release: true\n        at: buffer\n"
        "      - move: {joints: [-60]}\n"))
    b = ARM.format(name="unloader", x=2000, z=300, q0=240, v=V_DEG, a=A_DEG, program=(
        "      - move: {joints: [180]}\n"
        "      - grip: true\n        at: buffer\n"
        "      - move: {joints: [240]}\n"
        + (f"      - dwell: {unloader_dwell} s\n" if unloader_dwell else "")))
    z = ("safety:\n  zones:\n    - {name: handover, rule: interference, box: [[900, -100, -100], [1100, 100, 400]], "
         "robots: [loader, unloader], applies_to: tcp}\n") if zone else ""
    return (f"robots:\n{a}{b}"
            "feeders:\n"
            "  - {name: bin, kind: fixture_table, pose: {xyz: [0, -800, 0]}, picks: [{xyz: [0, 0, 0]}]}\n"
            f"  - {{name: buffer, kind: fixture_table, capacity: {capacity}, pose: {{xyz: [1000, 0, 0]}}, "
            "picks: [{xyz: [0, 0, 0]}]}\n"
            "obstacles:\n  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 0, -3000]}}\n"
            f"{z}cycle: {{units: {units}}}\n")


def run_of(text):
    res = parse_cell(text)
    assert not res.errors, [f.text() for f in res.errors]
    return run_cell(res.cell, RunOptions(collision="off"))


def step_times(run, robot, step):
    return [e for e in run.sim.entries if e.lane == robot and e.kind != "wait" and e.step.endswith(step)]


def test_no_part_is_picked_before_one_was_put():
    # the loader dwells 2 s before its first swing: its first put is done when it has swung back, at 2 + 2T. The
    # unloader waits for it before it swings in (a fixture table was an endless source: it gripped a phantom part
    # at T) and grips at 2 + 3T
    run = run_of(cell_text(loader_first="      - dwell: 2 s\n", units=3))
    t = T()
    puts = step_times(run, "loader", "release")
    grips = step_times(run, "unloader", "grip")
    assert puts[0].end == pytest.approx(2 + t, abs=1e-6)
    assert grips[0].start == pytest.approx(2 + 3 * t, abs=1e-6)
    for p, g in zip(puts, grips):
        assert g.start >= p.end + 2 * t - 1e-9  # never a pick before its put (and the loader has left)
    w = [e for e in run.sim.entries if e.lane == "unloader" and e.kind == "wait"][0]
    assert "a part at buffer (put by loader" in w.waits_for


@pytest.mark.parametrize("capacity", [1, 2])
def test_a_slow_unloader_sets_the_cycle_and_the_buffer_holds_its_capacity(capacity):
    # A put is done when the loader has swung back, a pick when the unloader has (as a task's retreat); each robot
    # waits for its part or its free place before it swings in. The unloader's loop is 2T + D with D = 1 s > 2T, the
    # loader's 2T: the unloader waits once, for the first part (done at 2T), so its grip u is at 3T + u·(2T + D) and
    # the cycle is 2T + D. The loader runs ahead until the buffer is full: its swing in for put u waits for the pick
    # u − capacity to be done (at that grip + T), so its release u starts at grip(u − capacity) + 2T
    D = 1.0
    run = run_of(cell_text(unloader_dwell=D, capacity=capacity))
    t = T()
    assert run.sim.cycle_time == pytest.approx(2 * t + D, abs=1e-6)
    grips = step_times(run, "unloader", "grip")
    puts = step_times(run, "loader", "release")
    for u, g in enumerate(grips):
        assert g.start == pytest.approx(3 * t + u * (2 * t + D), abs=1e-6)
    for u in range(capacity + 1, len(puts)):
        assert puts[u].start == pytest.approx(grips[u - capacity].end + 2 * t, abs=1e-6)
    waits = [e for e in run.sim.entries if e.lane == "loader" and e.kind == "wait"]
    assert waits and all("a free place at buffer" in e.waits_for for e in waits)


def test_a_slow_loader_sets_the_cycle():
    # the loader dwells 1.5 s each unit: its release u is at 1.5 + T + u·(2T + 1.5), the put done a swing later; the
    # unloader swings in then and grips 2T after the release
    run = run_of(cell_text(loader_first="      - dwell: 1.5 s\n"))
    t = T()
    assert run.sim.cycle_time == pytest.approx(2 * t + 1.5, abs=1e-6)
    puts = step_times(run, "loader", "release")
    grips = step_times(run, "unloader", "grip")
    for u, (p, g) in enumerate(zip(puts, grips)):
        assert p.end == pytest.approx(1.5 + t + u * (2 * t + 1.5), abs=1e-6)
        assert g.start == pytest.approx(p.end + 2 * t, abs=1e-6)


@pytest.mark.parametrize("dwell", [0.2, 0.5])
def test_a_handover_under_an_interference_zone_runs_without_deadlock(dwell):
    # the zone holds both tips at the buffer: one robot inside at a time, each for its whole swing in and out (2T).
    # The loader may enter only when the place is free (the unloader took the part before), the unloader only when
    # the part is there: after the unloader's turn the loader takes its turn (2T) while the unloader dwells, and the
    # unloader goes again when both are over: cycle 2T + max(2T, D), 4T for D = 0.2 s, 2T + 0.5 s for D = 0.5 s
    run = run_of(cell_text(unloader_dwell=dwell, zone=True))
    assert not [f for f in run.sim.findings if f.code == "CP303"]
    t = T()
    assert run.sim.cycle_time == pytest.approx(2 * t + max(2 * t, dwell), abs=1e-6)
    (z,) = [z for z in run.zones if z.zone == "handover"]
    assert not z.overlaps and z.verdict == "pass"


TASKS = """
robots:
  - {{name: r, model: ur5e}}
grippers:
  - {{name: g, kind: two_finger_parallel, payload: 1 kg, mass: 0.5 kg, stroke: 10}}
feeders:
  - {{name: bin, kind: fixture_table, part: p, pose: {{xyz: [400, 0, 0]}}, picks: [{{xyz: [0, 0, 100], rpy: [180, 0, 0]}}]}}
targets:
  - {{name: drop, robot: r, xyz: [0, 400, 100], rpy: [180, 0, 0]}}
products:
  - {{name: p, parts: [{{name: p, mass: 0.1 kg}}]}}
tasks:
  - {{name: load, robot: r, from: bin, to: drop, part: p}}
  - {{name: again, robot: r, from: bin, to: drop, part: p, {after}}}
"""


def test_a_typo_in_after_is_a_located_error():
    text = """
robots:
  - {name: r, model: ur5e}
grippers:
  - {name: g, kind: two_finger_parallel, payload: 1 kg, mass: 0.5 kg, stroke: 10}
feeders:
  - {name: bin, kind: fixture_table, part: p, pose: {xyz: [400, 0, 0]}, picks: [{xyz: [0, 0, 100], rpy: [180, 0, 0]}]}
targets:
  - {name: drop, robot: r, xyz: [0, 400, 100], rpy: [180, 0, 0]}
products:
  - {name: p, parts: [{name: p, mass: 0.1 kg}]}
tasks:
  - {name: unload, robot: r, from: bin, to: drop, part: p}
  - {name: again, robot: r, from: bin, to: drop, part: p, after: [unlod]}
"""
    res = parse_cell(text)
    bad = [f for f in res.errors if f.code == "CP102"]
    assert bad and "unknown task `unlod`" in bad[0].message and "did you mean `unload`" in bad[0].hint


PROGRAM = """    program:
      - move: {to: belt.infeed, offset: 150}
      - move: {to: belt.infeed, motion: linear}
      - grip: true
      - move: {to: belt.infeed, offset: 150, motion: linear}
      - move: {to: mill, offset: 150}
      - move: {to: mill, motion: linear}
      - release: true
      - move: {to: mill, offset: 150, motion: linear}
      - move: {to: mill, motion: linear}
      - grip: true
      - move: {to: mill, offset: 150, motion: linear}
      - move: {to: outfeed, offset: 150}
      - move: {to: outfeed, motion: linear}
      - release: true
      - move: {to: outfeed, offset: 150, motion: linear}
"""


def test_a_program_loads_a_machine_as_its_task_twin_does():
    # the machine-tending example's two tasks written as one program: the release into the mill is a put (the mill
    # runs its 18 s process once the robot has left), the grip from it a pick that waits for the process. Before,
    # the program's release registered no put: the mill never ran and the loader took the part straight back out.
    # The reference is the twin: the tasks' cycle, the same moves (the program skips the zero-length move to the
    # mill's approach point the unload task starts with)
    from .conftest import CELLS

    text = (CELLS / "machine_tending.yaml").read_text()
    tasks = run_of(text)
    prog = text.replace("    stopping: {time: 0.3 s, distance: 250}\n",
                        "    stopping: {time: 0.3 s, distance: 250}\n" + PROGRAM)
    prog = prog[:prog.index("tasks:\n")] + prog[prog.index("cycle:\n"):]
    program = run_of(prog)
    process = [e for e in program.sim.entries if e.lane == "mill" and e.kind == "process"]
    assert len(process) >= program.sim.units_done and process[0].end - process[0].start == pytest.approx(18.0)
    assert program.sim.cycle_time == pytest.approx(tasks.sim.cycle_time, abs=1e-3)
    assert program.sim.cycle_time > 18.0  # the process is in the cycle


def test_a_joint_winding_more_than_half_a_turn_is_named():
    # one joint from -60° to 240°: 300° in one move (the arm winds up); a 60° swing is no finding
    text = ARM.format(name="r", x=0, z=0, q0=-60, v=V_DEG, a=A_DEG, program="      - move: {joints: [240]}\n")
    res = parse_cell("robots:\n" + text + "cycle: {units: 1}\n")
    assert not res.errors
    run = run_cell(res.cell, RunOptions(collision="off"))
    (f,) = [f for f in run.sim.findings if f.code == "CP306"]
    assert "joint 1 turns 300°" in f.message and f.robot == "r"
    short = parse_cell("robots:\n" + text.replace("[240]", "[0]") + "cycle: {units: 1}\n").cell
    assert not [f for f in run_cell(short, RunOptions(collision="off")).sim.findings if f.code == "CP306"]


@pytest.mark.parametrize("home, to, found", [
    (0, 340, True),  # wound to 20° from +360°
    (0, -345, True),  # to 15° from -360°
    (0, 300, False),  # 60° from its limit
    (359, 340, False),  # away from the limit it stood near
])
def test_a_joint_wound_toward_its_limit_is_named(home, to, found):
    # a ±360° joint that ends within 30° of its limit after turning toward it: the next move that way cannot follow
    text = ARM.format(name="r", x=0, z=0, q0=home, v=V_DEG, a=A_DEG, program=f"      - move: {{joints: [{to}]}}\n")
    res = parse_cell("robots:\n" + text + "cycle: {units: 1}\n")
    assert not res.errors
    got = [f for f in run_cell(res.cell, RunOptions(collision="off")).sim.findings if f.code == "CP307"]
    assert bool(got) == found
    if found:
        assert got[0].severity == "info" and got[0].robot == "r"
        assert f"joint 1 ends at {to}°, {360 - abs(to)}° from its limit" in got[0].message


PALLET = """
robots:
  - {{name: r, model: ur10e}}
feeders:
  - name: pal
    kind: pallet
    part: carton
    pose: {{xyz: [600, 0, 0]}}
    pallet: {{rows: 2, columns: 4, layers: {layers}, pitch: {pitch}, {height}first: {{xyz: [0, 0, 150], rpy: [180, 0, {yaw}]}}}}
products:
  - {{name: carton, parts: [{{name: carton, mass: 1 kg, shape: {{kind: box, size: [200, 150, 100], pose: {{xyz: [0, 0, 50]}}}}}}]}}
"""


@pytest.mark.parametrize("pitch, layers, height, yaw, codes", [
    ("[160, 210]", 2, "layer_height: 100, ", 0, set()),  # 150 along y, 200 along x: fits (by hand)
    ("[0.16, 0.21]", 1, "", 0, {"CP129", "CP134"}),  # metres in a mm file: all 8 cartons in one place
    ("[160, 210]", 3, "", 0, {"CP134"}),  # three layers at one height
    ("[160, 210]", 2, "layer_height: -100, ", 0, {"CP134"}),  # filled top-down
    ("[160, 210]", 1, "", 90, {"CP134"}),  # turned 90°: 200 along y over a 160 mm pitch
    ("[210, 160]", 1, "", 90, set()),  # turned and its pitch swapped: fits
    ("[160, 210]", 2, "layer_height: 0.12, ", 0, {"CP129", "CP134"}),  # metres: layers 0.12 mm apart
])
def test_pallet_patterns_are_checked(pitch, layers, height, yaw, codes):
    res = parse_cell(PALLET.format(pitch=pitch, layers=layers, height=height, yaw=yaw))
    got = {f.code for f in res.findings if f.code in ("CP129", "CP134")}
    assert got == codes, [f.text() for f in res.findings]


@pytest.mark.parametrize("height, codes", [("", {"CP134"}), ("layer_height: -100, ", {"CP134"}),
                                           ("layer_height: 100, ", set())])
def test_layers_of_a_part_without_a_shape_are_checked_for_their_height(height, codes):
    # new-user try: `layers: 2` without `layer_height` for a part without a shape put every layer at one height
    text = PALLET.format(pitch="[160, 210]", layers=2, height=height, yaw=0).replace(
        ", shape: {kind: box, size: [200, 150, 100], pose: {xyz: [0, 0, 50]}}", "")
    res = parse_cell(text)
    got = [f for f in res.findings if f.code == "CP134"]
    assert {f.code for f in got} == codes, [f.text() for f in res.findings]
    assert all("(no `shape`)" in f.message for f in got)


def test_a_station_put_into_with_fewer_pick_poses_than_its_capacity_is_named():
    # new-user try: a two-part buffer with one pick pose put the second part where the first lay, with no word
    warned = [f for f in parse_cell(cell_text(capacity=2)).findings if f.code == "CP137"]
    assert len(warned) == 1 and "`buffer` holds 2 parts and has 1 pick pose" in warned[0].message
    assert warned[0].line == 32 and "capacity: 1" in warned[0].hint
    assert not [f for f in parse_cell(cell_text(capacity=1)).findings if f.code == "CP137"]


def test_after_takes_one_name():
    res = parse_cell(TASKS.format(after="after: load"))
    assert res.ok, [f.text() for f in res.errors]
    assert next(t for t in res.cell.tasks if t.name == "again").after == ("load",)
    bad = parse_cell(TASKS.format(after="after: lod"))
    assert [f.code for f in bad.errors] == ["CP102"] and "did you mean `load`" in bad.errors[0].hint


def test_a_machine_counts_parts_not_units():
    # two loads per unit into the capacity-1 mill and one unload: the second load waits for a free place that the
    # unload after it would make: the cell stops (before: 8 parts in, 4 processed, exit 0)
    from .conftest import CELLS

    load = "".join(PROGRAM.splitlines(keepends=True)[1:9])
    twice = PROGRAM.replace(load, load + load, 1)
    text = (CELLS / "machine_tending.yaml").read_text()
    prog = text.replace("    stopping: {time: 0.3 s, distance: 250}\n",
                        "    stopping: {time: 0.3 s, distance: 250}\n" + twice)
    prog = prog[:prog.index("tasks:\n")] + prog[prog.index("cycle:\n"):]
    run = run_of(prog)
    stuck = [f for f in run.sim.findings if f.code == "CP303"]
    assert stuck and "free place in `mill`" in stuck[0].message
    assert run.sim.cycle_time is None


def test_an_interlocked_pallet_by_hand():
    # a 2 x 2 grid (rows 300 mm apart along y, columns 400 mm along x, the first slot at z = 100 mm), two layers
    # 200 mm apart, the second turned 90° about the layer's centre (200, 150): by hand the slots of layer 2 are
    # (350, -50), (350, 350), (50, -50), (50, 350) at z = 300 mm, each turned 90° about z
    from cellplan.reach.taskposes import feeder_poses
    import numpy as np

    text = """
robots:
  - {name: r, model: ur10e}
feeders:
  - name: pal
    kind: pallet
    pose: {xyz: [0, 0, 0]}
    pallet: {rows: 2, columns: 2, layers: 2, pitch: [300, 400], layer_height: 200, rotate: [0, 90],
             first: {xyz: [0, 0, 100], rpy: [180, 0, 0]}}
"""
    res = parse_cell(text)
    assert not res.errors, [f.text() for f in res.errors]
    poses = feeder_poses(res.cell, res.cell.feeders[0])
    assert [name for name, _ in poses] == ["r1c1l1", "r1c2l1", "r2c1l1", "r2c2l1", "r1c1l2", "r1c2l2", "r2c1l2",
                                           "r2c2l2"]
    xyz = np.array([H[:3, 3] for _, H in poses]) * 1e3
    assert np.allclose(xyz[:4], [[0, 0, 100], [400, 0, 100], [0, 300, 100], [400, 300, 100]], atol=1e-9)
    assert np.allclose(xyz[4:], [[350, -50, 300], [350, 350, 300], [50, -50, 300], [50, 350, 300]], atol=1e-9)
    R1, R2 = poses[0][1][:3, :3], poses[4][1][:3, :3]
    assert np.allclose(R2, np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]) @ R1, atol=1e-12)  # turned 90° about z


def test_a_slot_pattern_is_checked_for_overlaps():
    base = PALLET.replace("pallet: {{rows: 2, columns: 4, layers: {layers}, pitch: {pitch}, {height}first: "
                          "{{xyz: [0, 0, 150], rpy: [180, 0, {yaw}]}}}}", "pallet: {{slots: {slots}}}")
    ok = "[{xyz: [0, 0, 150], rpy: [180, 0, 0]}, {xyz: [210, 0, 150], rpy: [180, 0, 0]}, {xyz: [0, 180, 150], rpy: [180, 0, 90]}]"
    bad = ok.replace("[0, 180, 150], rpy: [180, 0, 90]", "[0, 120, 150], rpy: [180, 0, 90]")  # 200 along y from 120
    for slots, codes in ((ok, set()), (bad, {"CP134"})):
        res = parse_cell(base.format(slots=slots))
        assert {f.code for f in res.findings if f.code == "CP134"} == codes, [f.text() for f in res.findings]


def test_separate_approaches_and_a_via_back_are_expanded():
    from cellplan.model.steps import task_instructions

    text = """
robots:
  - {name: r, model: ur5e, tool: {gripper: g}}
grippers:
  - {name: g, kind: two_finger_parallel, payload: 1 kg, mass: 0.5 kg, stroke: 10}
feeders:
  - {name: bin, kind: fixture_table, part: p, pose: {xyz: [400, 0, 0]}, picks: [{xyz: [0, 0, 100], rpy: [180, 0, 0]}]}
targets:
  - {name: drop, robot: r, xyz: [0, 400, 100], rpy: [180, 0, 0]}
  - {name: over, robot: r, xyz: [300, 300, 400], rpy: [180, 0, 0]}
products:
  - {name: p, parts: [{name: p, mass: 0.1 kg}]}
tasks:
  - {name: t, robot: r, from: bin, to: drop, part: p, approach: 80, retreat: 80,
     place_approach: {distance: 200, direction: "-x"}, pick_retreat: 120, via_back: [over]}
"""
    res = parse_cell(text)
    assert not res.errors, [f.text() for f in res.errors]
    xs = task_instructions(res.cell, res.cell.tasks[0], 0)
    moves = {x.label: x.target for x in xs if x.kind == "move"}
    assert moves["to pick approach"].offset == pytest.approx(0.08)  # the task's approach
    assert moves["pick retreat"].offset == pytest.approx(0.12)  # its own retreat
    assert moves["to place approach"].offset.distance == pytest.approx(0.2)  # its own approach, sideways
    assert tuple(moves["to place approach"].offset.direction) == pytest.approx((-1.0, 0.0, 0.0))
    assert moves["place retreat"].offset == pytest.approx(0.08)
    assert [x.label for x in xs][-1] == "via back 1 over" and moves["via back 1 over"].frame == "over"


def test_a_carton_put_through_the_one_below_is_a_contact():
    # the interlocked palletizer with its layers 100 mm apart for cartons 120 mm high (CP134 says so at validate;
    # the run is made anyway): each carton of layer 2 is put 20 mm into the one below it, a placed part that is now a
    # collision body. Layer 2 begins at unit 10 (9 slots a layer), so 12 units give 3 contacts, each between the
    # carton in the gripper and a placed carton of layer 1 below it (the stack is one body of the check, and each of
    # its parts has its first contact reported: the pair is run again without the parts it met); the example as it
    # is (250 mm) gives none, though every carton of a layer rests beside the others and every carton but the first
    # layer's rests on one
    from .conftest import CELLS

    text = (CELLS / "palletizer_interlocked.yaml").read_text()
    bad = parse_cell(text.replace("layer_height: 250", "layer_height: 100"))
    assert [f.code for f in bad.errors] == ["CP134"]
    run = run_cell(bad.cell, RunOptions(units=12))
    hits = run.safety.collision.collisions
    assert len(hits) == 3 and all(c.a == "gantry/part carton" and str(c.b).startswith("pallet/placed carton ") for c in hits)
    assert len({c.b for c in hits}) == 3 and all(int(c.b.part.split()[-1]) <= 9 for c in hits)  # three of layer 1
    put = [e for e in run.sim.entries if e.lane == "gantry" and e.kind == "release"]
    for n, c in enumerate(sorted(hits, key=lambda c: c.time)):  # on the way down to the 10th, 11th and 12th put
        assert put[8 + n].end < c.time <= put[9 + n].end
    good = run_cell(parse_cell(text).cell, RunOptions(units=12))
    assert not good.safety.collision.collisions
    placed = [name for name, _ in good.safety.collision.geometry if "/placed carton" in str(name)]
    assert len(placed) == 12  # every carton put down is a body, none skipped


def test_a_program_that_puts_on_a_rotating_table_is_timed_as_its_task_twin():
    # reviewer's finding: a program's release at a target on a rotating table was no put there (the unloader took
    # phantom parts from the table from t = 0), and how many indexes bring a part from where it is put to where it
    # is picked was found from the tasks only. The reference: the same work written as a task (its twin), on
    # test_simulate's table cell; the unloader's first grip waits for the first index after the first put
    from .test_simulate import TABLE

    task = "  - {name: load_table, robot: a, from: fixture, to: load, approach: 100, retreat: 100}\n"
    twin_text = TABLE.replace("  - {name: load_table, robot: a, from: fixture, to: load}\n", task)
    program = ("    program:\n      - move: {to: fixture, offset: 100}\n      - move: {to: fixture, motion: linear}\n"
               "      - grip: true\n      - move: {to: fixture, offset: 100, motion: linear}\n"
               "      - move: {to: load, offset: 100}\n      - move: {to: load, motion: linear}\n"
               "      - release: true\n      - move: {to: load, offset: 100, motion: linear}\n")
    text = TABLE.replace("    home: [0, 0, 0]\n    tool: {gripper: jaw}\n",
                         "    home: [0, 0, 0]\n    tool: {gripper: jaw}\n" + program, 1)
    text = text.replace("  - {name: load_table, robot: a, from: fixture, to: load}\n", "")
    twin, prog = (simulate(parse_cell(t).cell, units=8) for t in (twin_text, text))
    assert prog.cycle_time == pytest.approx(twin.cycle_time, abs=1e-6)
    for r in (twin, prog):
        put = min(e.end for e in r.entries if e.lane == "a" and e.kind == "release")
        index = min(e.end for e in r.entries if e.kind == "index" and e.start >= put - 1e-9)
        grip = min(e.start for e in r.entries if e.lane == "b" and e.kind == "grip")
        assert grip >= index - 1e-9  # no phantom part: the first part reaches b with the first index


def test_a_motion_without_a_builder_is_never_simulated_as_another():
    # #38: an unknown motion fell through to PTP; the schema admits only its motions, the simulator checks too
    from dataclasses import replace

    import cellplan.model.steps as ST
    from cellplan.errors import AnalysisError
    from cellplan.sim.program import MOTIONS

    from .test_simulate import TABLE

    assert "spline" not in MOTIONS
    cell = parse_cell(TABLE).cell
    orig = ST.robot_instructions
    ST.robot_instructions = lambda c, r: [replace(x, motion="spline") if x.kind == "move" else x
                                          for x in orig(c, r)]
    try:
        with pytest.raises(AnalysisError, match="motion `spline` has no builder"):
            simulate(cell, units=1)
    finally:
        ST.robot_instructions = orig


def _pallet_cell(places: int, reload: float) -> str:
    # the loader of cell_text puts into a pallet of 2 slots (capacity 2) that nobody picks from: a full pallet is
    # exchanged in `reload` s; with 2 places the next pallet fills while the full one is exchanged
    a = ARM.format(name="loader", x=0, z=0, q0=-60, v=V_DEG, a=A_DEG, program=(
        "      - grip: true\n        at: bin\n"
        "      - move: {joints: [0]}\n"
        "      - release: true\n        at: pal\n"
        "      - move: {joints: [-60]}\n"))
    where = ", places: [{xyz: [0, 0, 0]}, {xyz: [0, 500, 0]}]" if places == 2 else ""
    return (f"robots:\n{a}"
            "feeders:\n"
            "  - {name: bin, kind: fixture_table, pose: {xyz: [0, -800, 0]}, picks: [{xyz: [0, 0, 0]}]}\n"
            f"  - {{name: pal, kind: pallet, capacity: 2, reload_time: {reload} s, pose: {{xyz: [1000, 0, 0]}}, "
            f"pallet: {{rows: 1, columns: 2, pitch: [0, 300]{where}}}}}\n"
            "obstacles:\n  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 0, -3000]}}\n"
            "cycle: {units: 6}\n")


@pytest.mark.parametrize("places", [1, 2])
def test_alternate_pallets_fill_one_while_the_other_is_exchanged(places):
    # by hand: the loop is L = 2T (grip and release take no time here); a put's work at the pallet is done when the
    # move after it ends (d_k = end of put k + T), and the move to the pallet waits for its exchange; R = 3.5 L. One
    # place: the 3rd and the 5th put wait for the exchange (start d1 + R + T, d3 + R + T). Two places: the 3rd and
    # 4th go to the second pallet unhindered (start s1 + L, s1 + 2L), the 5th waits for the first pallet's exchange
    # (d1 + R + T); each full pallet's exchange is on the feeder's lane from its last put's d
    L = 2 * T()
    R = 3.5 * L
    run = run_of(_pallet_cell(places, R))
    puts = [e for e in run.sim.entries if e.lane == "loader" and e.kind == "release"]
    assert len(puts) == 6
    d1, d3 = puts[1].end + T(), puts[3].end + T()
    if places == 1:
        assert puts[2].start == pytest.approx(d1 + R + T(), abs=1e-6)
        assert puts[4].start == pytest.approx(d3 + R + T(), abs=1e-6)
    else:
        assert puts[2].start == pytest.approx(puts[1].start + L, abs=1e-6)
        assert puts[3].start == pytest.approx(puts[1].start + 2 * L, abs=1e-6)
        assert puts[4].start == pytest.approx(d1 + R + T(), abs=1e-6)
        assert puts[5].start == pytest.approx(puts[4].start + L, abs=1e-6)
    ex = sorted((e.start, e.end) for e in run.sim.entries if e.lane == "pal" and e.kind == "reload")
    assert ex[0] == pytest.approx((d1, d1 + R), abs=1e-6)
    assert ex[1][0] == pytest.approx(d3, abs=1e-6)


def test_pallet_places_each_hold_the_pattern():
    # two places, the second 500 mm along y: its slots are the first's moved by it, labelled by place
    from cellplan.reach.taskposes import feeder_poses
    import numpy as np

    res = parse_cell(_pallet_cell(2, 1.0))
    assert not res.errors, [f.text() for f in res.errors]
    poses = feeder_poses(res.cell, res.cell.feeder("pal") if hasattr(res.cell, "feeder") else res.cell.feeders[1])
    assert [n for n, _ in poses] == ["p1r1c1", "p1r1c2", "p2r1c1", "p2r1c2"]
    xyz = np.array([H[:3, 3] for _, H in poses]) * 1e3
    assert np.allclose(xyz, [[1000, 0, 0], [1300, 0, 0], [1000, 500, 0], [1300, 500, 0]], atol=1e-9)


def test_pallet_places_that_overlap_are_an_error():
    # the cartons of PALLET (200 x 150 mm) at two places 100 mm apart along x: their first layers overlap
    text = PALLET.format(pitch="[160, 210]", layers=1, height="", yaw=0)
    bad = text.replace("first: {xyz: [0, 0, 150]", "places: [{xyz: [0, 0, 0]}, {xyz: [100, 0, 0]}], first: {xyz: [0, 0, 150]")
    good = text.replace("first: {xyz: [0, 0, 150]", "places: [{xyz: [0, 0, 0]}, {xyz: [1000, 0, 0]}], first: {xyz: [0, 0, 150]")
    assert "places:" in bad
    got = [f for f in parse_cell(bad).findings if f.code == "CP134"]
    assert len(got) == 1 and "places 1 and 2 overlap" in got[0].message
    assert not [f for f in parse_cell(good).findings if f.code == "CP134"]


def test_pallet_places_are_checked_on_every_layer_and_by_capacity():
    # (the reviewer's case) 1 x 4 cartons, every other layer turned 90°, two places 300 mm apart along y: the first
    # layers are apart, but layer 2 of each reaches 100 mm either side of the row (200 mm cartons turned) and they
    # overlap; and a capacity below one pallet's slots
    base = PALLET.format(pitch="[160, 210]", layers=2, height="layer_height: 100, ", yaw=0).replace(
        "rows: 2, columns: 4", "rows: 1, columns: 4")
    flat = base.replace("first: {xyz: [0, 0, 150]", "places: [{xyz: [0, 0, 0]}, {xyz: [0, 300, 0]}], first: {xyz: [0, 0, 150]")
    turned = flat.replace("places:", "rotate: [0, 90], places:")
    assert not [f for f in parse_cell(flat).findings if f.code == "CP134"]
    got = [f for f in parse_cell(turned).findings if f.code == "CP134"]
    assert len(got) == 1 and "places 1 and 2 overlap" in got[0].message
    # only the turned layers overlap: the finding names the layer and points at `rotate`, not at `places`
    assert "in layer 2, which `rotate` turns 90°" in got[0].message and got[0].key == "feeders[0].pallet.rotate"
    assert got[0].hint == "move the places apart by the turned layer's extent"
    half = [f for f in parse_cell(flat.replace("places:", "rotate: [0, 80], places:")).findings if f.code == "CP134"]
    assert len(half) == 1 and "turns 80°" in half[0].message and half[0].hint.startswith("turn by 90° steps")
    cap = parse_cell(flat.replace("part: carton\n", "part: carton\n    capacity: 3\n", 1))
    got = [f for f in cap.findings if f.code == "CP134"]
    assert len(got) == 1 and "`capacity: 3` with 2 places of 8 slots" in got[0].message and got[0].line is not None


def test_a_pallet_of_a_product_whose_parts_are_named_only_is_validated():
    """A product listing its part by name alone (no shape) on a pallet feeder: the pattern checks skip it as they
    skip a shapeless part (it was an internal error, AttributeError, exit 3)."""
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "cells" / "palletizer_interlocked.yaml"
    text = path.read_text()
    shaped = "      - {name: carton, mass: 12 kg, shape: {kind: box, size: [280, 220, 120], pose: {xyz: [0, 0, 60]}}}"
    assert shaped in text
    res = parse_cell(text.replace(shaped, "      - carton"), str(path))
    assert res.cell is not None and not [e for e in res.errors if e.code == "CP000"], res.errors


def test_a_station_nobody_takes_from_is_said_to_be_emptied_by_the_operator():
    # new-user try: a buffer robots put into and none takes from took a part every unit past its capacity, without a
    # word; the run takes the operator to empty it (a sink), and says so at the station
    sink = cell_text(units=3).replace("      - grip: true\n        at: buffer\n", "      - dwell: 0.1 s\n")
    said = [f for f in simulate(parse_cell(sink).cell).findings if f.code == "CP320"]
    assert len(said) == 1 and said[0].message.startswith("`buffer`: robots put into it and none takes from it")
    assert not [f for f in simulate(parse_cell(cell_text(units=3)).cell).findings if f.code == "CP320"]


def test_a_robot_that_waits_for_itself_is_told_how_to_order_its_tasks():
    # new-user try: unload listed before load stops the cell at once ("waits for `mill` to finish part 1, which never
    # happens") with no cause: the part is put there by this robot itself, later
    from .conftest import CELLS

    text = (CELLS / "machine_tending.yaml").read_text()
    load = next(line for line in text.splitlines() if line.startswith("  - {name: load,"))
    unload = next(line for line in text.splitlines() if line.startswith("  - {name: unload,"))
    swapped = text.replace(load, "@@").replace(unload, load).replace("@@", unload)
    stop = [f for f in simulate(parse_cell(swapped).cell, units=2).findings if f.code == "CP303"]
    assert len(stop) == 1 and "put at `mill` by this robot itself, later (task `load`)" in stop[0].message
    assert stop[0].hint == "order the robot's tasks (or program) so that `load` comes before `unload`"


def test_a_program_grip_off_a_station_is_named():
    # new-user try: a program gripping 80 mm above the buffer (its move stops at an offset) took its part from nowhere:
    # no pick from the buffer, so the handover "worked" with nobody taking from it
    off = cell_text().replace("      - move: {joints: [180]}\n      - grip: true\n        at: buffer\n",
                              "      - move: {to: buffer, offset: 80}\n      - grip: true\n")
    said = [f for f in parse_cell(off).findings if f.code == "CP138"]
    assert len(said) == 1 and "a grip 80 mm off `buffer`" in said[0].message and "`at: buffer`" in said[0].hint
    assert not [f for f in parse_cell(cell_text()).findings if f.code == "CP138"]


def test_a_handover_station_s_rate_is_said_to_be_unused():
    # new-user try: `rate` and `reload_time` on the handover buffer were ignored without a word
    text = cell_text(units=3).replace("{name: buffer, kind: fixture_table, capacity: 1,",
                                      "{name: buffer, kind: fixture_table, capacity: 1, rate: 10, reload_time: 5 s,")
    said = [f for f in simulate(parse_cell(text).cell).findings if f.code == "CP321"]
    assert len(said) == 1 and "its `rate` and `reload_time` are not used" in said[0].message
    assert not [f for f in simulate(parse_cell(cell_text(units=3)).cell).findings if f.code == "CP321"]
