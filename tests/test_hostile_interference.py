"""#36 H2: hostile interference zones. `simulate` took 70-150 s on small fuzz cells with interference zones; what
reproduces it: a zone face a hair's breadth (1e-9 mm) from a path the TCP or a body moves along, so every 2 ms gap
of that stretch is within the entry bound and never entered, and was bisected to REFINE_MIN (about 4,000 exact
evaluations per gap, one at a time). Also found on the way: a move that enters and leaves a zone in one go made
the robot wait, before it, for the stations of its next stay in the zone (a deadlock, CP303).

The handover cell of tests/test_part_flow.py: two one-joint arms of radius 1 m; the loader swings from the bin
(-60°) to the buffer (0°) and back, the unloader from 240° to 180° (its tip at the buffer) and back."""

from __future__ import annotations

import json

import pytest

from cellplan.model import parse_cell
from cellplan.run import RunOptions, run_cell

from .test_part_flow import T, cell_text


def _run(text):
    res = parse_cell(text)
    assert not res.errors, [f.text() for f in res.errors]
    return run_cell(res.cell, RunOptions(collision="off"))


def test_a_move_through_a_zone_does_not_wait_for_the_next_stay_in_it():
    # the zone is round the loader's tip at -30° (866, -500 mm): each of its swings enters and leaves it, and the
    # unloader never enters it. The loader's hold of its swing back ends with that swing; it waited, before it, for
    # the free place at the buffer of the next unit (the next swing's station), which needs the unloader's pick,
    # which needs this put, done when the swing back is: the cell stopped (CP303). Nobody else uses the zone, so the
    # cycle is the zone-free one, 2T + max(2T, D) with D = 0 (hand-worked in tests/test_part_flow.py: the loader's
    # swing in for put u waits for pick u - 1 to be done, its grip + T)
    text = cell_text(zone=True, units=3).replace("box: [[900, -100, -100], [1100, 100, 400]]",
                                                 "box: [[800, -600, -100], [950, -400, 400]]")
    run = _run(text)
    assert not [f for f in run.findings if f.code == "CP303"], [f.message for f in run.findings]
    assert run.sim.cycle_time == pytest.approx(4 * T(), abs=1e-6)
    (z,) = [z for z in run.zones if z.zone == "handover"]
    assert {e[0] for e in z.entries} == {"loader"} and z.verdict == "pass"


GRAZE = "box: [[900, -100, 1e-9], [1100, 100, 400]]"  # the zone's floor 1e-12 m above the plane the loader's tip swings in


@pytest.mark.parametrize("applies", ["tcp", "robot"])
def test_a_path_that_grazes_a_zone_is_stopped_by_the_checks_own_limit(applies):
    # the loader's tip (and with `applies_to: robot` the top of its 10 mm sphere, the floor then at 10.000001 mm)
    # swings under the zone's floor, a hair's breadth from it, over the zone's 200 mm footprint: every 2 ms gap there
    # is within the entry bound and never entered. Bisected to 1 µs that was about 4,000 exact evaluations per gap,
    # one at a time (13-20 s for this cell, minutes for a slower arm); now at most MAX_ENTRY_EVALUATIONS per move,
    # every gap still open then counted as inside (never free), and a located CP318 says the limit stopped it
    floor = "1e-9" if applies == "tcp" else "10.000001"
    text = cell_text(zone=True, units=3).replace("box: [[900, -100, -100], [1100, 100, 400]]",
                                                 GRAZE.replace("1e-9", floor)).replace("applies_to: tcp",
                                                                                       f"applies_to: {applies}")
    run = _run(text)
    (z,) = [z for z in run.zones if z.zone == "handover"]
    assert set(z.limited) == {"loader"}  # stopped by its own limit (a counter), on the loader's swings only
    assert all(n > 0 for _, n in z.limited["loader"])
    (f,) = [f for f in run.findings if f.code == "CP318"]
    assert f.severity == "warning" and f.robot == "loader" and f.step and f.element == ("zone", "handover")
    assert "stopped by its own limit" in f.message and "count as inside" in f.message
    # what the limit left open counts as inside: the loader requests the zone for those swings, so the two arms are
    # never inside at once, and the cycle keeps the handover's 2T + max(2T, D) (tests/test_part_flow.py)
    assert any("undecided" in e[1] for e in z.entries if e[0] == "loader")
    assert z.verdict == "pass" and not [f for f in run.findings if f.code in ("CP303", "CP317")]
    assert run.sim.cycle_time == pytest.approx(4 * T(), abs=1e-6)


def test_a_zone_polygon_of_more_vertices_than_the_limit_is_refused_where_it_is_written():
    # every distance to a prism zone is a pass over its edges: a 60,000-vertex polygon (inside the file limits) made
    # each zone evaluation 60,000 numpy passes (a 10,000-vertex one on the bodies of the two-arm example: 90 s). The
    # limit is a count, checked before any work, located at the polygon
    from cellplan.model.schema_safety import MAX_ZONE_VERTICES

    assert MAX_ZONE_VERTICES == 256  # docs/limits.md states this number
    square = "[[900, -100], [1100, -100], [1100, 100], [900, 100]]"

    def zone_polygon(n):
        pts = [[900 + 200 * k / (n - 3), -100] for k in range(n - 2)] + [[1100, 100], [900, 100]]
        return "[" + ", ".join(f"[{x:.6f}, {y}]" for x, y in pts) + "]"

    for n, ok in ((4, True), (MAX_ZONE_VERTICES, True), (MAX_ZONE_VERTICES + 1, False)):
        poly = square if n == 4 else zone_polygon(n)
        text = cell_text(zone=True, units=1).replace("box: [[900, -100, -100], [1100, 100, 400]]",
                                                     f"polygon: {poly}, z: [-100, 400]")
        res = parse_cell(text, "c.yaml")
        if ok:
            assert not res.errors, [f.text() for f in res.errors]
            continue
        (e,) = res.errors
        assert e.code == "CP010" and f"at most {MAX_ZONE_VERTICES} vertices, got {n}" in e.message
        line = text.splitlines()[e.line - 1]
        assert "polygon:" in line and e.line is not None


def test_the_limit_is_a_located_warning_at_the_command_line(run, tmp_path):
    # what a user sees: simulate ends (exit 0: a warning), the finding at the loader's program step in the cell file
    # and the zone named where it is written; --json carries it too
    text = cell_text(zone=True, units=2).replace("box: [[900, -100, -100], [1100, 100, 400]]", GRAZE)
    p = tmp_path / "graze.yaml"
    p.write_text(text)
    r = run("simulate", p, "--collision", "off")
    assert r.exit_code == 0, r.output
    (line,) = [x for x in r.output.splitlines() if "warning[CP318]" in x]
    where = int(line.split(":")[1])
    assert line.startswith(f"{p}:") and text.splitlines()[where - 1].strip().startswith("- move:")
    assert f"zone `handover` at {p}:{1 + text.splitlines().index(next(x for x in text.splitlines() if GRAZE in x))}" in line
    d = json.loads(run("simulate", p, "--collision", "off", "--json").stdout)
    assert [f for f in d["findings"] if f["code"] == "CP318" and f["line"] == where]


def test_more_zones_than_the_limit_are_refused_before_any_is_read():
    # each zone is checked over every move and its samples are kept for the run: 1,000 interference zones on the
    # two-arm example took 21 s CPU and 361 MB, and about 13,000 fit the file limits. The count is checked first
    from cellplan.model.schema_safety import MAX_ZONES

    assert MAX_ZONES == 100  # docs/limits.md states this number

    def with_zones(n):
        zs = "".join(f"    - {{name: z{k}, rule: interference, box: [[900, -100, -100], [1100, 100, {400 + k}]], "
                     "robots: [loader, unloader], applies_to: tcp}\n" for k in range(n))
        return cell_text(zone=True, units=1).replace(
            "    - {name: handover, rule: interference, box: [[900, -100, -100], [1100, 100, 400]], "
            "robots: [loader, unloader], applies_to: tcp}\n", zs)

    assert not parse_cell(with_zones(MAX_ZONES), "c.yaml").errors
    text = with_zones(MAX_ZONES + 1)
    (e,) = parse_cell(text, "c.yaml").errors
    assert e.code == "CP010" and f"at most {MAX_ZONES} zones, got {MAX_ZONES + 1}" in e.message
    assert text.splitlines()[e.line - 1].strip().startswith("- {name: z0")  # at the list, where it starts




@pytest.mark.parametrize("first", ["", "      - move: {joints: [-60]}\n"])
def test_a_robot_that_stays_in_a_zone_nobody_else_enters_does_not_stop_the_cell(first):
    # the zone covers the loader's whole sweep (-60° to 0°, its tip in the plane z = 0) and not the unloader's tip
    # (z = 300 mm): the loader stands in it from the start (first == ""), or enters it with its first move from
    # -90° and stays (the zone is never released). Its look-ahead for the stations it meets inside then ran to the
    # end of the run, to the free place at the buffer of unit 2, which needs the unloader's pick, which needs this
    # unit's put: the cell stopped (CP303) though nobody else enters the zone. The zone-free cycle, 2T + max(2T, D)
    text = cell_text(zone=True, units=3, loader_first=first).replace(
        "box: [[900, -100, -100], [1100, 100, 400]]", "box: [[400, -950, -100], [1050, 50, 100]]")
    if first:
        text = text.replace("home: [-60]", "home: [-90]", 1)
    run = _run(text)
    assert not [f for f in run.findings if f.code == "CP303"], [f.message for f in run.findings]
    assert run.sim.cycle_time == pytest.approx(4 * T(), abs=1e-6)
