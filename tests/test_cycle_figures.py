"""Cycle figures that hold (#35, method.md §16): a run that stops has no cycle time and no takt verdict; the
steady state is measured only while every robot still has units to do. References: cycles worked by hand."""

from __future__ import annotations

import math

import pytest

from cellplan.model import load_cell, parse_cell
from cellplan.run import RunOptions, run_cell
from cellplan.sim.motion import trapezoid_time

from .conftest import CELLS
from .test_collision import A_DEG, V_DEG
from .test_hostile_zones import ARM  # a one-joint arm of radius 1 m with a program



def swing() -> float:
    return float(trapezoid_time(math.radians(60), math.radians(V_DEG), math.radians(A_DEG)))


def two_arms(D: float, units: int = 20) -> str:
    def prog(q0, q1, inside, after=""):  # swing in, dwell inside, swing back (then `after`)
        return (f"      - move: {{joints: [{q1}]}}\n      - dwell: {inside} s\n      - move: {{joints: [{q0}]}}\n"
                + after)

    a = ARM.format(name="a", x=0, z=0, q0=-60, v=V_DEG, a=A_DEG, program=prog(-60, 0, 0.5))
    b = ARM.format(name="b", x=2000, z=300, q0=240, v=V_DEG, a=A_DEG, program=prog(240, 180, 1.0,
                                                                                  f"      - dwell: {D} s\n"))
    zone = ("safety:\n  zones:\n    - {name: shared, rule: interference, box: [[900, -100, -100], [1100, 100, 400]], "
            "robots: [a, b], applies_to: tcp}\n")
    return (f"robots:\n{a}{b}obstacles:\n  - {{name: far, kind: box, size: [10, 10, 10], pose: {{xyz: [0, 0, -3000]}}}}\n"
            f"{zone}cycle: {{units: {units}}}\n")


def test_one_robot_gets_the_zone_twice_per_entry_of_the_other():
    # By hand (method.md §15, first come first served): a holds the shared zone for its whole loop
    # L_a = 2T + 0.5 s, b for L_b = 2T + 1 s and then dwells D = 1.5·L_a outside. Each time b leaves, a runs
    # twice (D lies between L_a and 2·L_a) and b waits for a's second release: b's period is L_b + 2·L_a, a makes two
    # units in it. So a runs ahead and ends its 20 units at about half-time, and from then on b alone would finish a
    # unit every L_b + D. The cell's cycle is b's period while both work: P = L_b + 2·L_a.
    T = swing()
    La, Lb = 2 * T + 0.5, 2 * T + 1.0
    D = 1.5 * La
    res = parse_cell(two_arms(D))
    assert not res.errors, res.errors
    run = run_cell(res.cell, RunOptions(collision="off"))
    P = Lb + 2 * La
    assert run.sim.cycle_time == pytest.approx(P, abs=1e-6)
    assert run.sim.units_per_hour == pytest.approx(3600 / P, rel=1e-6)
    assert run.sim.cycle_time > Lb + D + 0.1  # (b alone: what the second half of the run would have said)
    assert run.sim.steady
    # b's waits name what they wait for: the zone
    waits = [e for e in run.sim.entries if e.lane == "b" and e.kind == "wait"]
    assert waits and all("interference zone shared" in (e.waits_for or "") for e in waits)


def tending(text: str):
    res = parse_cell(text)
    assert not res.errors, res.errors
    return res.cell


def stalled_tending() -> str:
    # the mill holds 2 parts and nothing takes them out: the load of unit 3 waits for a free place forever
    text = (CELLS / "machine_tending.yaml").read_text()
    text = text.replace("      time: 18 s ", "      capacity: 2\n      time: 18 s ")
    return text.replace("  - {name: unload, robot: arm, from: mill, to: outfeed, part: blank, approach: 150, retreat: 150}\n",
                        "")


def test_a_cell_that_stops_has_no_cycle_time_and_no_takt_verdict():
    cell = tending(stalled_tending())
    run = run_cell(cell, RunOptions(collision="off"))
    sim = run.sim
    assert sim.cycle_time is None and sim.units_per_hour is None and sim.takt_met is None
    assert sim.stopped is not None and "stops at unit 3" in sim.stopped and "free place in `mill`" in sim.stopped
    assert [u for u, _, _ in sim.unit_times] == [0, 1]  # the stalled unit is not counted as finished
    codes = {f.code for f in sim.findings}
    assert "CP303" in codes and "CP304" in codes and "CP305" not in codes
    cp303 = next(f for f in sim.findings if f.code == "CP303")
    assert "free place in `mill`" in cp303.message


def test_check_judges_no_requirement_of_a_cell_that_stops(run, tmp_path):
    import json

    p = tmp_path / "stalled.yaml"
    p.write_text(stalled_tending())
    r = run("simulate", p, "--collision", "off", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 1
    assert d["cycle_time_s"] is None and d["takt_met"] is None and "stops at unit 3" in d["cycle_time_reason"]
    r = run("simulate", p, "--collision", "off")
    assert "no cycle time: the cell stops at unit 3" in r.output and "MET" not in r.output
    assert "takt 48.000 s: not judged" in r.output
    r = run("check", p, "--format", "json", "--skip", "reach")
    assert r.exit_code == 1
    out = json.loads(r.stdout)
    text = json.dumps(out)
    assert "CP403" in text  # requirements.takt: not judged, an error, never a pass


def test_the_report_of_a_cell_that_stops_says_so(run, tmp_path):
    # new-user try: the PDF said "takt 48.000 s: MISSED" and "Every motion of the cycle is certified" of a cell that
    # stops at unit 3; the Gantt chart's axis ran to 1e-9 s
    import pypdf

    p = tmp_path / "stalled.yaml"
    p.write_text(stalled_tending())
    pdf = tmp_path / "r.pdf"
    assert run("check", p, "--report", pdf, "--skip", "reach").exit_code == 1
    text = " ".join(pg.extract_text() for pg in pypdf.PdfReader(pdf).pages).replace("\n", " ")
    assert "takt 48.000 s: not judged" in text and "MISSED" not in text
    assert "Every motion of the cycle" not in text and "The cell stops at unit 3" in text
    assert "Measured over the motions made before the cell stopped" in text
    assert "pass (the motions before the cell stopped only)" in text  # the key figure of the curtain's distance


def test_the_examples_keep_their_cycles():
    # no zone, deadlock or drain involved: the two-arm example's cycle as before this change (3.754 s)
    run = run_cell(load_cell(CELLS / "dual_arm_conveyor.yaml").cell, RunOptions(collision="off"))
    assert run.sim.cycle_time == pytest.approx(3.754047, abs=1e-6)
