"""Simulation edge cases a fuzzer reached (issue: early stops, short `home`, zero-length cycles, tiny speeds,
leaked bytes): each a regression test of what used to crash or pass wrongly."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

from .conftest import CELLS

ISO = CELLS / "iso9283"

CELL = """cell: {name: edge}
robots:
  - name: a
    model: ur5e
    home: HOME
    tool: {gripper: jaw}
    program:
PROGRAM
grippers:
  - {name: jaw, kind: two_finger_parallel, stroke: 20, close_time: 0.3 s, open_time: 0.2 s}
targets:
  - {name: t1, xyz: [400, 200, 300], rpy: [180, 0, 0]}
  - {name: far, xyz: [4000, 200, 300], rpy: [180, 0, 0]}
obstacles:
  - {name: post, kind: box, size: [100, 100, 100], pose: {xyz: [-600, -600, 0]}}
SAFETY"""
HOME = "[0, -90, 90, -90, -90, 0]"
SAFETY = """safety:
  floor_mats:
    - {name: mat, polygon: [[800, -2300], [2200, -2300], [2200, -200], [800, -200]], response_time: 0.05 s,
       protects: a}
  light_curtains:
    - {name: lc, posts: [[-1500, -1500], [-1500, 1500]], height: 1800, resolution: 30, response_time: 0.02 s,
       protects: a}
"""


def cell(tmp_path, program, home=HOME, safety=SAFETY, extra="", name="c.yaml"):
    text = CELL.replace("HOME", home).replace("PROGRAM", "\n".join(f"      - {s}" for s in program))
    p = tmp_path / name
    p.write_text(text.replace("SAFETY", safety) + extra)
    return p


def strict(text):
    def bad(c):
        raise ValueError(f"non-finite {c} in JSON")

    return json.loads(text, parse_constant=bad)


def line_of(path, needle):
    return next(i for i, l in enumerate(path.read_text().splitlines(), 1) if needle in l)


# --------------------------------------------------------------------------- #
# early stops


@pytest.mark.parametrize("mode", ["certified", "off"])
@pytest.mark.parametrize("stop", ["deadlock", "unreachable"])
def test_an_early_stop_gives_a_complete_report(run, tmp_path, stop, mode):
    """A deadlock or an unreachable pose beside an obstacle, a mat and a curtain: exit 1 in text and JSON (the
    JSON strict, no infinities), the stop located at the robot, the reason for the missing cycle time said."""
    prog = (["move: {to: t1}", "set: a", "wait: a", "wait: b", "set: b"] if stop == "deadlock"
            else ["move: {to: t1}", "move: {to: far}"])
    p = cell(tmp_path, prog)
    code = "CP303" if stop == "deadlock" else "CP301"
    r = run("simulate", p, "--json", "--collision", mode, "--units", "3")
    assert r.exit_code == 1, r.output
    d = strict(r.stdout)
    f = next(f for f in d["findings"] if f["code"] == code)
    # a deadlock at the instruction that waits forever; an unreachable pose at the move to it
    assert f["line"] == line_of(p, "wait: b" if stop == "deadlock" else "move: {to: far}") and f["robot"] == "a"
    if stop == "deadlock":
        assert d["cycle_time_s"] is None and d["units_per_hour"] is None
        assert "the cell stops at unit 1" in d["cycle_time_reason"] and "signal `b`" in d["cycle_time_reason"]
        assert d["units_finished"] < d["units_simulated"]
    assert {s["device"] for s in d["safety_distances"]} == {"mat", "lc"}
    r = run("simulate", p, "--collision", mode, "--units", "3")
    assert r.exit_code == 1 and "internal error" not in r.output, r.output
    assert f"error[{code}]" in r.output
    if stop == "deadlock":
        assert "no cycle time: the cell stops at unit 1 (a, program / step 4: wait b" in r.output
    r = run("check", p, "--format", "json", "--skip", "reach")
    assert r.exit_code == 1 and code in r.output


# --------------------------------------------------------------------------- #
# per-joint lists


@pytest.mark.parametrize("home,n", [("[90, -90]", 2), ("[]", 0), ("[0, -90, 90, -90, -90, 0, 5]", 7)])
def test_home_needs_one_value_per_joint(run, tmp_path, home, n):
    p = cell(tmp_path, ["move: {to: t1}"], home=home)
    r = run("validate", p)
    assert r.exit_code == 1
    assert f"{p}:{line_of(p, 'home:')}:" in r.output and "error[CP010]" in r.output
    assert f"has 6 joints; `home` gives {n} value" in r.output
    assert run("simulate", p).exit_code == 2  # refused as bad input, never an internal error


def test_program_joints_need_one_value_per_joint(run, tmp_path):
    p = cell(tmp_path, ["move: {joints: [0, -90, 90]}"])
    r = run("validate", p)
    assert r.exit_code == 1 and "program line 1's `joints` gives 3 values" in r.output


def test_radians_in_a_degree_home_is_a_located_warning(run, tmp_path):
    p = cell(tmp_path, ["move: {to: t1}"], home="[0, -1.571, 1.571, -1.571, -1.571, 0]")
    r = run("validate", p)
    assert r.exit_code == 0 and "warning[CP133]" in r.output and "radians in a degree file" in r.output
    assert f"{p}:{line_of(p, 'home:')}:" in r.output
    assert "CP133" not in run("validate", cell(tmp_path, ["move: {to: t1}"], name="d.yaml")).output


# --------------------------------------------------------------------------- #
# a cycle that does no work


def test_a_cycle_of_zero_seconds_is_not_a_pass(run, tmp_path):
    """Moving to the joints the robot already holds: 0 s per unit. A located warning, no units per hour, the takt
    not judged (exit 1 with a takt), and `check` with `requirements.takt` fails (not measured is not a pass)."""
    p = cell(tmp_path, [f"move: {{joints: {HOME}}}"], safety="")
    r = run("simulate", p, "--json", "--units", "4")
    assert r.exit_code == 0, r.output
    d = strict(r.stdout)
    assert d["cycle_time_s"] == 0.0 and d["units_per_hour"] is None and d["takt_met"] is None
    assert "does no work" in d["cycle_time_reason"]
    f = next(f for f in d["findings"] if f["code"] == "CP305")
    assert f["severity"] == "warning" and f["line"] == line_of(p, "name: a")
    assert "the cycle does no work" in run("simulate", p, "--units", "4").output
    p2 = cell(tmp_path, [f"move: {{joints: {HOME}}}"], safety="", extra="cycle: {takt: 5 s}\n", name="t.yaml")
    r = run("simulate", p2, "--json", "--units", "4")
    assert r.exit_code == 1 and strict(r.stdout)["takt_met"] is None and "CP304" in r.stdout
    p3 = cell(tmp_path, [f"move: {{joints: {HOME}}}"], safety="", extra="requirements: {takt: 5 s}\n", name="r.yaml")
    r = run("check", p3, "--format", "json")
    assert r.exit_code == 1 and "CP403" in r.output and "not judged" in r.output


def test_a_cycle_that_moves_has_units_per_hour(run, tmp_path):
    d = strict(run("simulate", cell(tmp_path, ["move: {to: t1}", f"move: {{joints: {HOME}}}"], safety=""),
                   "--json", "--units", "3", "--collision", "off").stdout)
    assert d["cycle_time_s"] > 0 and d["units_per_hour"] == pytest.approx(3600 / d["cycle_time_s"], rel=1e-3)
    assert d["cycle_time_reason"] is None and not any(f["code"] == "CP305" for f in d["findings"])


# --------------------------------------------------------------------------- #
# tiny speeds


@pytest.mark.parametrize("move,what", [("tcp_speed: 1e-12", "0.1 mm/s"), ("tcp_speed: 1e-6", "0.1 mm/s"),
                                       ("speed: 1e-9 %", "0.1 %")])
def test_speeds_below_a_physical_minimum_are_located_errors(run, tmp_path, move, what):
    p = cell(tmp_path, ["move: {to: t1}", f"move: {{to: t1, motion: linear, {move}, offset: 50}}"])
    r = run("validate", p)
    assert r.exit_code == 1 and "error[CP010]" in r.output and f"physical minimum of {what}" in r.output
    assert f"{p}:{line_of(p, 'offset: 50')}:" in r.output
    r = run("simulate", p)
    assert r.exit_code == 2 and "out of memory" not in r.output


def test_joint_speeds_below_a_physical_minimum(run, tmp_path):
    p = tmp_path / "j.yaml"
    p.write_text("robots:\n  - name: a\n    kinematics:\n      vector:\n        joints:\n"
                 "          - {type: T, e: x, limits: [0, 1000], velocity: 1e-9, acceleration: 1000}\n"
                 "          - {type: R, e: z, limits: [-90, 90], velocity: 90, acceleration: 1e-9}\n")
    r = run("validate", p)
    assert r.exit_code == 1 and r.output.count("error[CP010]") == 2
    assert "0.1 mm/s" in r.output and "0.01 deg/s^2" in r.output


def test_out_of_memory_names_only_options_the_command_has(run, tmp_path, monkeypatch):
    import cellplan.run as run_pkg

    def boom(*a, **k):
        raise MemoryError

    monkeypatch.setattr(run_pkg, "run_cell", boom)
    r = run("simulate", cell(tmp_path, ["move: {to: t1}"], safety=""))
    assert r.exit_code == 2 and "out of memory" in r.output
    assert "--resolution" not in r.output and "--units" in r.output


# --------------------------------------------------------------------------- #
# ISO reports with any number of rows


HEAD = "test,pose,cycle,t_s,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n"


def _rows(test, n):
    rows = [l for l in (ISO / "measurements.csv").read_text().splitlines() if l.startswith(test + ",")]
    return "\n".join(rows[:n]) + "\n"


@pytest.mark.parametrize("test,n", [("drift", 1), ("drift", 3), ("stabilization", 1), ("stabilization", 2),
                                    ("distance", 1), ("pose", 1)])
def test_iso_reports_render_with_any_number_of_rows(run, tmp_path, test, n):
    m = tmp_path / "m.csv"
    m.write_text(HEAD + _rows(test, n))
    pdf = tmp_path / "r.pdf"
    r = run("iso9283", "evaluate", m, "--commands", ISO / "plan.json", "--spec", ISO / "spec.yaml", "--pdf", pdf)
    assert r.exit_code == 1, r.output  # stated characteristics not measured: never a pass
    assert pdf.read_bytes().startswith(b"%PDF")
    r = run("iso9283", "evaluate", m, "--pdf", pdf)
    assert r.exit_code == 0 and "internal error" not in r.output


def test_nothing_judged_is_never_all_conditions_pass(run, tmp_path):
    m = tmp_path / "m.csv"
    m.write_text(HEAD + _rows("drift", 1))
    r = run("iso9283", "evaluate", m, "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 0  # values only: nothing was asked
    assert d["all_conditions_pass"] is False and d["verdict"]["pass"] is False and d["judged"] == 0
    r = run("iso9283", "evaluate", ISO / "measurements.csv", "--commands", ISO / "plan.json", "--spec",
            ISO / "spec.yaml", "--json")
    assert json.loads(r.stdout)["judged"] > 0


# --------------------------------------------------------------------------- #
# files


def _secret(tmp_path):
    """A file that is not a mesh, whose bytes 80-83 read as a large binary STL triangle count."""
    s = tmp_path / "outside" / "credentials"
    s.parent.mkdir()
    s.write_bytes(b"k" * 80 + struct.pack("<I", 708_473_721) + b"SECRET-TOKEN " * 10)
    return s


def _mesh_cell(folder, extra=""):
    folder.mkdir(exist_ok=True)
    p = folder / "c.yaml"
    p.write_text(f"cell: {{name: links{extra}}}\nrobots:\n  - {{name: a, model: ur5e}}\n"
                 "obstacles:\n  - {name: wall, kind: mesh, file: wall.stl, mesh_units: mm}\n")
    return p


def test_a_mesh_link_out_of_the_cell_folder_is_not_followed(run, tmp_path):
    secret = _secret(tmp_path)
    p = _mesh_cell(tmp_path / "cell")
    (tmp_path / "cell" / "wall.stl").symlink_to(secret)
    for args in (("validate", p), ("check", p), ("simulate", p)):
        r = run(*args)
        assert r.exit_code in (1, 2) and "symbolic link that leads out of the cell file's folder" in r.output, args
        assert "708" not in r.output and "SECRET" not in r.output


def test_a_size_error_never_quotes_the_files_bytes(run, tmp_path):
    secret = _secret(tmp_path)
    p = _mesh_cell(tmp_path / "cell", ", follow_links: true")
    (tmp_path / "cell" / "wall.stl").symlink_to(secret)
    r = run("validate", p)
    assert r.exit_code == 1 and "CP107" in r.output and "more triangles than the 2,000,000 limit" in r.output
    assert "708" not in r.output.replace(",", "") and "SECRET" not in r.output
    (tmp_path / "cell" / "wall.stl").unlink()
    (tmp_path / "cell" / "wall.stl").write_text("solid x\nfacet normal SECRET-TOKEN 0 0\nendsolid\n")
    r = run("validate", p)
    assert r.exit_code == 1 and "CP107" in r.output and "SECRET" not in r.output


def test_a_link_inside_the_cell_folder_is_followed(run, tmp_path):
    p = _mesh_cell(tmp_path / "cell")
    real = tmp_path / "cell" / "meshes" / "w.stl"
    real.parent.mkdir()
    real.write_text("solid w\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 100 0 0\nvertex 0 100 0\n"
                    "endloop\nendfacet\nendsolid w\n")
    (tmp_path / "cell" / "wall.stl").symlink_to(real)
    r = run("validate", p)
    assert "symbolic link" not in r.output and "CP107" not in r.output, r.output


# --------------------------------------------------------------------------- #
# safety figures do not depend on unrelated flags


def test_iso13855_distances_are_the_same_with_collision_off(run):
    """The two-arm cell's curtain protects a zone: its required distance (T = the curtain's response time plus
    the zone robots' stopping time) is the same whether the motion is certified or not checked at all."""
    got = {}
    for mode in ("off", "certified"):
        d = strict(run("simulate", CELLS / "dual_arm_conveyor.yaml", "--json", "--units", "2", "--collision",
                       mode).stdout)
        got[mode] = {(s["device"], s["required_mm"], s["stopping_time_s"]) for s in d["safety_distances"]}
    assert got["off"] == got["certified"] and got["off"]
    # T = 20 ms response + 300 ms stop (the slower of the zone's robots, cells/dual_arm_conveyor.yaml); d = 14 mm:
    # C = 8 (d - 14) = 0; S = 2000 T = 640 mm > 500 mm, so ISO 13855 takes K = 1600 mm/s: S = 1600 T = 512 mm
    (_, required, T), = got["off"]
    assert T == pytest.approx(0.32) and required == pytest.approx(512.0)


# --------------------------------------------------------------------------- #
# no PASS over something unchecked


def test_a_shapeless_gripper_qualifies_the_verdict(run, tmp_path):
    """The two-arm example with its right gripper's shapes taken away: no contact is found, but `certified` is
    false, `certified_except` names the gripper (the UR arms are enclosed by their templates' capsules), the
    gripper gets a located CP316, and the cell report says "PASS, except: ..." instead of an unqualified PASS."""
    import pypdf

    text = (CELLS / "dual_arm_conveyor.yaml").read_text()
    start = text.index("    shapes:  # the body and the open fingers")
    end = text.index("\n\n", start)
    cell = tmp_path / "dual_arm_conveyor.yaml"
    cell.write_text(text[:start] + text[end + 1:])
    d = strict(run("simulate", cell, "--json", "--units", "2").stdout)
    assert d["collisions"] == [] and d["certified"] is False
    housings = ["left/part housing", "right/part housing"]  # the example's own: its housing has no `shape`
    assert d["certified_except"] == ["left/part housing", "right/jaw", "right/part housing"]
    cp316 = {f["line"] for f in d["findings"] if f["code"] == "CP316" and not any(h in f["message"] for h in housings)}
    assert cp316 == {line_of(cell, "name: jaw")}
    pdf = tmp_path / "r.pdf"
    assert run("check", cell, "--report", pdf).exit_code == 0  # warnings: the check still passes
    text = " ".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages).replace("\n", " ")
    assert "PASS, except: " in text and "right/jaw" in text
    assert "certification does not cover" in text or "not covered by the certified" in text


def test_skeleton_arms_qualify_the_verdict(run, tmp_path):
    """A robot whose geometry is not known (the IRB 120 template says so) is checked as skeleton capsules: each
    link is named in `certified_except`, one CP316 at the robot, never an unqualified pass."""
    cell = tmp_path / "irb.yaml"
    cell.write_text("robots:\n  - name: irb\n    model: irb120\n    home: [0, 0, 0, 0, 30, 0]\n    program:\n"
                    "      - move: {joints: [30, 0, 0, 0, 30, 0]}\n      - move: {joints: [0, 0, 0, 0, 30, 0]}\n"
                    "obstacles:\n  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 0, -3000]}}\n"
                    "cycle: {units: 2}\n")
    d = strict(run("simulate", cell, "--json").stdout)
    assert d["collisions"] == [] and d["certified"] is False
    assert "irb/link2" in d["certified_except"]
    assert {f["line"] for f in d["findings"] if f["code"] == "CP316"} == {line_of(cell, "name: irb")}


def test_a_missed_takt_is_located_at_the_takt(run):
    cell = CELLS / "invalid" / "takt_missed.yaml"
    d = strict(run("simulate", cell, "--json", "--units", "4", "--collision", "off").stdout)
    (f,) = [f for f in d["findings"] if f["code"] == "CP304"]
    assert f["line"] == line_of(cell, "takt: 3 s")


def test_iso9283_report_says_when_conditions_are_not_stated(run, tmp_path):
    import pypdf

    spec = tmp_path / "spec.yaml"
    spec.write_text("RP_mm: 0.1\n")  # no temperature, no warm-up
    pdf = tmp_path / "r.pdf"
    run("iso9283", "evaluate", ISO / "measurements.csv", "--spec", spec, "--pdf", pdf)
    text = pypdf.PdfReader(pdf).pages[0].extract_text()
    assert "Temperature" in text and "Warm-up" in text and text.count("not stated") >= 2


# --------------------------------------------------------------------------- #
# a program robot is checked as its tasks twin is

TWIN = """robots:
  - name: arm
    model: ur10e
    payload: 12.5 kg
    home: [0, -90, 90, -90, -90, 0]
    tool: {gripper: g}
ROBOT
grippers:
  - {name: g, kind: two_finger_parallel, stroke: 50, mass: 5 kg, payload: 10 kg}
feeders:
  - {name: infeed, kind: fixture_table, part: blank, picks: [{name: pick, xyz: [PICK_X, 0, 200], rpy: [180, 0, 0]}]}
targets:
  - {name: drop, xyz: [0, 700, 200], rpy: [180, 0, 0]}
products:
  - name: p
    parts:
      - {name: blank, mass: MASS}
TASKS"""
PROGRAM = """    program:
      - move: {to: infeed.pick, offset: 100}
      - move: {to: infeed.pick}
      - grip: true
      - move: {to: infeed.pick, offset: 100}
      - move: {to: drop}
      - release: true"""
TASK = "tasks:\n  - {name: load, robot: arm, part: blank, from: infeed, pick: pick, to: drop, approach: 100}\n"


def _twins(tmp_path, mass, pick_x=700):
    prog = tmp_path / "program.yaml"
    prog.write_text(TWIN.replace("ROBOT", PROGRAM).replace("TASKS", "").replace("MASS", mass)
                    .replace("PICK_X", str(pick_x)))
    task = tmp_path / "tasks.yaml"
    task.write_text(TWIN.replace("ROBOT\n", "").replace("TASKS", TASK).replace("MASS", mass)
                    .replace("PICK_X", str(pick_x)))
    return prog, task


def test_a_program_and_its_tasks_twin_get_the_same_payload_findings(run, tmp_path):
    """A 24 kg part in a 10 kg gripper (5 kg) on a 12.5 kg arm: both versions give the two CP112 (gripper payload;
    part and gripper over the arm's), the program's at its `grip` line."""
    prog, task = _twins(tmp_path, "24 kg")
    got = {}
    for p in (prog, task):
        d = json.loads(run("validate", p, "--format", "json").stdout)
        got[p] = sorted((f["code"], f["message"].split("kg")[0].split()[-1]) for f in d["files"][0]["findings"]
                        if f["severity"] == "error")
    assert [c for c, _ in got[prog]] == [c for c, _ in got[task]] == ["CP112", "CP112"]
    d = json.loads(run("validate", prog, "--format", "json").stdout)
    assert {f["line"] for f in d["files"][0]["findings"] if f["code"] == "CP112"} == {line_of(prog, "grip: true")}
    assert run("validate", _twins(tmp_path, "2 kg")[0]).exit_code == 0


def test_reach_checks_every_pose_a_program_moves_to(run, tmp_path):
    """The pick 3 m away: the program's approach and pick are each an unreachable pose at their instruction's
    line, as the task's pick and approach are at the task's line."""
    prog, task = _twins(tmp_path, "2 kg", pick_x=3000)
    moves = {i for i, l in enumerate(prog.read_text().splitlines(), 1) if "to: infeed.pick" in l}
    assert len(moves) == 3  # approach, pick, retreat
    for p, where in ((prog, moves), (task, {line_of(task, "name: load")})):
        d = json.loads(run("check", p, "--format", "json", "--skip", "simulate").stdout)
        bad = [f for f in d["files"][0]["findings"] if f["code"] == "CP410"]
        assert len(bad) >= 2 and all("unreachable" in f["message"] for f in bad)
        assert {f["line"] for f in bad} == where, bad
    r = run("reach", prog, "--no-workspace", "--json")
    names = {t["name"] for t in json.loads(r.stdout)["robots"][0]["targets"]}
    assert {"program step 1: infeed.pick offset 100 mm", "program step 2: infeed.pick", "drop"} <= names


def test_unit_slips_in_poses_are_located_warnings(run, tmp_path):
    """rpy [3.1416, 0, 0] in a degree file (the tool would point up: 3.14°) and one target written in metres among
    targets in mm: located warnings with the fix; the same file with degrees and mm has neither."""
    p = tmp_path / "slip.yaml"
    body = ("robots:\n  - {name: a, model: ur5e}\ntargets:\n  - {name: t1, robot: a, xyz: [400, 200, 300], rpy: RPY}\n"
            "  - {name: t2, robot: a, xyz: XYZ, rpy: [180, 0, 0]}\n"
            "  - {name: t3, robot: a, xyz: [400, -200, 300], rpy: [180, 0, 0]}\n")
    p.write_text(body.replace("RPY", "[3.1416, 0, 0]").replace("XYZ", "[0.4, 0.2, 0.3]"))
    r = run("validate", p)
    assert r.exit_code == 0
    assert f"{p}:4:" in r.output and "warning[CP133]" in r.output and "3.1416 rad = 180.0°" in r.output
    assert f"{p}:5:" in r.output and "warning[CP129]" in r.output and "were metres meant" in r.output
    p.write_text(body.replace("RPY", "[180, 0, 0]").replace("XYZ", "[400, 0, 300]"))
    r = run("validate", p)
    assert "CP133" not in r.output and "CP129" not in r.output


def test_the_assembly_schedule_names_the_cells_robots(run):
    """The two-arm cell's tasks name `left` and `right`: the schedule's robots carry those names (text and JSON);
    more robots than the cell names are R2, R3 ..."""
    r = run("assembly", CELLS / "dual_arm_conveyor.yaml", "--json")
    tasks = json.loads(r.stdout)["schedule"]["tasks"]
    assert {t["robot_name"] for t in tasks} <= {"left", "right"} and all(isinstance(t["robot"], int) for t in tasks)
    text = run("assembly", CELLS / "scara_flashlight.yaml", "--robots", "2").output
    rows = [l.split() for l in text.splitlines() if l[:1].isdigit() and "{" in l]
    assert {r[1] for r in rows} == {"scara", "R2"} and "R1" not in text


def test_a_cached_workspace_model_gives_the_numbers_a_fresh_one_does(tmp_path, monkeypatch):
    """boundary_distance differed by up to half a tenth of a voxel (2 mm at 40 mm) between a freshly built model and
    the same model read back from the cache: same inputs, same numbers."""
    from cellplan import cache
    from cellplan.kinematics import robot_chain
    from cellplan.model import parse_cell
    from cellplan.reach import workspace as W

    monkeypatch.setenv("CELLPLAN_CACHE_DIR", str(tmp_path / "c"))
    chain = robot_chain(parse_cell("robots:\n  - {name: r, model: ur5e}\n").cell.robots[0])
    s = W.Settings(resolution=0.04, samples=50_000)
    fresh, hit = cache.cached_workspace(chain, s)
    again, hit2 = cache.cached_workspace(chain, s)
    assert not hit and hit2
    pts = np.random.default_rng(3).uniform(-0.8, 0.8, (3000, 3))
    assert np.array_equal(fresh.boundary_distance(pts), again.boundary_distance(pts))


def test_gantt_shows_a_steady_window_and_a_period_table(run, tmp_path):
    """#24 readable timelines: 20 units of the two-arm cell are drawn as two steady-state units (two cycle times
    wide, two thirds into the run) unless --window asks otherwise; the cell report has the per-step table."""
    from cellplan.model import load_cell
    from cellplan.render.simulate import gantt_figure, period_rows
    from cellplan.run import RunOptions, run_cell

    res = run_cell(load_cell(CELLS / "dual_arm_conveyor.yaml").cell, RunOptions(collision="off")).sim
    lo, hi = gantt_figure(res).axes[0].get_xlim()
    assert hi - lo == pytest.approx(2 * res.cycle_time, rel=1e-6) and 0 < lo and hi < res.makespan
    lo, hi = gantt_figure(res, window=None).axes[0].get_xlim()
    assert lo == 0 and hi == pytest.approx(res.makespan)
    rows = period_rows(res)
    assert rows and {r[0] for r in rows} == {"left", "right", "table"} and any("table" in r[4] for r in rows)
    g = tmp_path / "g.png"
    assert run("simulate", CELLS / "dual_arm_conveyor.yaml", "--collision", "off", "--gantt", g,
               "--window", "10:20").exit_code == 0 and g.stat().st_size > 0
    assert run("simulate", CELLS / "dual_arm_conveyor.yaml", "--collision", "off", "--gantt", g,
               "--window", "20:10").exit_code == 2
