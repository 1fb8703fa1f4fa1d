"""Parts put where no station holds them (#37, docs/simulate.md "Part flow"): a part with a `shape` put on a
conveyor, on a rotating table or at a bare target is no collision body after its release (where it goes is not
followed), so the check says so (CP316, the PASS qualified), never a silent pass over it; a part put into a station
is a body and qualifies nothing."""

from __future__ import annotations

import pytest

from cellplan.collision.cycle import certify_cycle
from cellplan.model import parse_cell
from cellplan.sim.simulate import simulate

from .test_collision import GANTRY_TASK
from .test_simulate import TABLE

DISC = "products:\n  - {name: p, parts: [{name: disc, shape: {kind: cylinder, radius: 50, length: 20}}]}\ngrippers:"


def _said(text, units=2):
    res = parse_cell(text)
    assert res.cell is not None, [f.text() for f in res.errors]
    rep = certify_cycle(res.cell, simulate(res.cell, units=units))
    return {str(w): why for w, why in rep.unenclosed if "collision body after its release" in why}, rep


def test_a_part_put_at_a_bare_target_qualifies_the_pass():
    said, rep = _said(GANTRY_TASK.format(part="rod"), 1)
    assert said == {"g/part rod": "the part it puts at bare target `drop` is no collision body after its release "
                                  "(no station holds what is put there)"}
    assert not rep.certified


def test_a_part_put_on_a_rotating_table_qualifies_the_pass():
    # the loader puts at `load`, a target on the turntable; the unloader puts at the bare target `out`
    text = TABLE.replace("grippers:", DISC).replace("{name: load_table, robot: a,", "{name: load_table, robot: a, "
                                                     "part: disc,").replace("{name: unload_table, robot: b,",
                                                                            "{name: unload_table, robot: b, part: disc,")
    said, _ = _said(text, 3)
    assert said["a/part disc"].startswith("the part it puts on rotating table `turntable` is no collision body")
    assert said["b/part disc"].startswith("the part it puts at bare target `out` is no")


@pytest.mark.parametrize("to, qualified", [("drop", True), ("nest", False)])
def test_a_part_put_into_a_station_is_a_body_and_qualifies_nothing(to, qualified):
    text = GANTRY_TASK.format(part="rod").replace("to: drop", f"to: {to}").replace(
        "targets:", "  - {name: nest, kind: fixture_table, capacity: 2, pose: {xyz: [2000, 0, 500]}, "
        "picks: [{rpy: [180, 0, 0]}]}\ntargets:")
    said, rep = _said(text, 1)
    assert bool(said) == qualified
    assert any("placed rod" in str(n) for n, _ in rep.geometry) == (not qualified)


def test_a_part_put_on_a_conveyor_qualifies_the_pass():
    from .conftest import CELLS

    text = (CELLS / "handover_buffer.yaml").read_text().replace(
        "{name: housing, mass: 1.2 kg}", "{name: housing, mass: 1.2 kg, shape: {kind: box, size: [120, 80, 60]}}")
    said, _ = _said(text, 2)
    assert said == {"right/part housing": "the part it puts on conveyor `belt` is no collision body after its "
                                          "release (the conveyor carries it where the check does not follow)"}


def test_the_finding_points_at_the_task_that_puts_the_part_there(run, tmp_path):
    """The CP316 of a part put on a conveyor is located at the task whose release puts it there (its line in the
    file), with the conveyor as its related location, not at the robot."""
    import json

    from .conftest import CELLS

    p = tmp_path / "cell.yaml"
    p.write_text((CELLS / "handover_buffer.yaml").read_text().replace(
        "{name: housing, mass: 1.2 kg}", "{name: housing, mass: 1.2 kg, shape: {kind: box, size: [120, 80, 60]}}"))
    r = run("simulate", p, "--json", "--units", "2")
    d = json.loads(r.stdout)
    (f,) = [f for f in d["findings"] if f["code"] == "CP316" and "after its release" in f["message"]]
    lines = p.read_text().splitlines()
    assert f["line"] == next(i for i, t in enumerate(lines, 1) if "name: buffer_to_belt" in t)
    assert f["task"] == "buffer_to_belt" and f["robot"] == "right"
    belt = next(i for i, t in enumerate(lines, 1) if t.strip() == "- name: belt")
    assert [rel["line"] for rel in f["related"]] == [belt], f


def test_two_tasks_that_put_the_part_at_one_bare_target_give_one_finding():
    """The same part put at the same bare target by two tasks is one qualification (the finding names the first
    task met), not the part twice."""
    text = GANTRY_TASK.format(part="rod").replace(
        "  - {name: move_rod, robot: g, part: rod, from: f, to: drop, approach: 500, retreat: 500}",
        "  - {name: move_rod, robot: g, part: rod, from: f, to: drop, approach: 500, retreat: 500}\n"
        "  - {name: move_rod2, robot: g, part: rod, from: f, to: drop, approach: 500, retreat: 500}")
    assert "move_rod2" in text
    said, rep = _said(text, 1)
    assert list(said) == ["g/part rod"]
    assert [str(w) for w, why in rep.unenclosed if "after its release" in why] == ["g/part rod"]
    assert [t for t, _ in rep.unfollowed.values()] == ["move_rod"]
