"""Payload in use (#41): what each robot carries, its centre of gravity and inertia at the flange, against the rated
payload and the maker's payload diagram (CP112 outside it). Reference: a palletizer worked by hand below."""

from __future__ import annotations

import math

import pytest

from cellplan.model import parse_cell
from cellplan.model.payload import allowed_mass, payload_use

# UR10e (12.5 kg), a 3.2 kg vacuum gripper whose centre of gravity is 100 mm out on the flange axis and whose TCP
# is 200 mm out, an 8 kg carton held at the TCP with its centre of gravity 125 mm further out and 100 mm to the side
# (in the part frame = the TCP frame, here turned 90 deg about z: the side offset lands on the flange's +y).
#   carton's cog in the flange frame: Rz(90)·(100, 0, 125) + (0, 0, 200) = (0, 100, 325) mm
#   combined: (3.2·(0, 0, 100) + 8·(0, 100, 325)) / 11.2 = (0, 71.4286, 260.714) mm
#   lz 260.714, lxy 71.4286, offset sqrt(260.714² + 71.4286²) = 270.322 mm
#   inertia about the flange z: gripper 0.01 (on the axis) + carton Rz(90)·I·Rz(90)^T zz = 0.08 + 8·0.1² = 0.17 kg m²
CELL = """robots:
  - name: pal
    model: ur10e
    tool: {{gripper: vac}}
    home: [0, -90, 90, -90, -90, 0]
{extra}grippers:
  - {{name: vac, kind: vacuum, mass: 3.2 kg, com: [0, 0, 100], inertia: [0.02, 0.02, 0.01, 0, 0, 0],
     tcp: {{xyz: [0, 0, 200], rpy: [0, 0, 90]}}}}
products:
  - name: box
    parts:
      - {{name: carton, mass: 8 kg, com: [100, 0, 125], inertia: [0.05, 0.06, 0.08, 0, 0, 0]}}
feeders:
  - {{name: infeed, kind: fixture_table, pose: {{xyz: [600, -300, 200]}}, picks: [{{xyz: [0, 0, 0], rpy: [180, 0, 0]}}]}}
targets:
  - {{name: drop, robot: pal, xyz: [600, 300, 300], rpy: [180, 0, 0]}}
tasks:
  - {{name: stack, robot: pal, part: carton, product: box, from: infeed, to: drop, approach: 80, retreat: 80}}
"""


def load(extra=""):
    res = parse_cell(CELL.format(extra=extra))
    assert res.cell is not None, [f.text() for f in res.findings]
    return res


def test_the_worked_palletizer():
    use = payload_use(load().cell)[0]
    assert use.robot == "pal" and use.rated == pytest.approx(12.5)
    x = use.load
    assert (x.gripper, x.part) == ("vac", "carton") and x.mass == pytest.approx(11.2)
    assert use.fraction == pytest.approx(11.2 / 12.5)
    assert x.cog == pytest.approx((0, 0.0714286, 0.260714), abs=1e-6)
    assert (x.lz, x.lxy, x.offset) == (pytest.approx(0.260714, abs=1e-6), pytest.approx(0.0714286, abs=1e-6),
                                       pytest.approx(0.270322, abs=1e-6))
    assert x.inertia_z == pytest.approx(0.17)
    assert use.diagram == "no diagram"
    assert [(y.gripper, y.part, y.mass) for y in use.loads] == [("vac", None, pytest.approx(3.2)),
                                                                ("vac", "carton", pytest.approx(11.2))]


DIAGRAM = "    payload_diagram: [{mass: 12.5 kg, offset: 200}, {mass: %s kg, offset: 300}]\n"


def test_outside_the_diagram_is_a_located_cp112_and_inside_is_not():
    text = CELL.format(extra=DIAGRAM % "10")
    res = parse_cell(text)
    f = [f for f in res.findings if f.code == "CP112"]
    assert len(f) == 1, [g.text() for g in res.findings]
    assert "part `carton` with gripper `vac` (11.2 kg, centre of gravity 270 mm from the flange" in f[0].message
    assert "allows 10 kg" in f[0].message
    line = text.splitlines()[f[0].line - 1]
    assert line.lstrip().startswith("- {name: stack") and line[f[0].column - 1:].startswith("carton")
    assert payload_use(res.cell)[0].diagram == "outside"
    res = load(DIAGRAM % "11.5")
    assert not [f for f in res.findings if f.code == "CP112"]
    assert payload_use(res.cell)[0].diagram == "within"


def test_inertia_above_max_inertia_is_cp112():
    res = load("    max_inertia: 0.15 kg*m^2\n")
    f = [f for f in res.findings if f.code == "CP112"]
    assert len(f) == 1 and "0.17 kg m²" in f[0].message and "0.15" in f[0].message
    assert not [f for f in load("    max_inertia: 0.17 kg*m^2\n").findings if f.code == "CP112"]


@pytest.mark.parametrize("cog,mass", [((0, 0, 0.2), 12.5), ((0, 0, 0.2001), 10.0), ((0.3, 0, 0), 10.0),
                                      ((0.25, 0.2, 0), 0.0)])
def test_allowed_mass_steps_down_the_diagram(cog, mass):
    from cellplan.model.schema import PayloadPoint

    d = (PayloadPoint(mass=12.5, offset="0.2 m"), PayloadPoint(mass=10, offset="0.3 m"))
    assert allowed_mass(d, cog) == pytest.approx(mass)
    assert allowed_mass((), cog) is None
    kuka = (PayloadPoint(mass=16, lz="150 mm", lxy="120 mm"),)  # KUKA's form: both offsets at once
    assert allowed_mass(kuka, (0.12, 0, 0.15)) == 16 and allowed_mass(kuka, (0.121, 0, 0.1)) == 0


def test_a_diagram_point_without_an_offset_is_a_located_error():
    res = parse_cell(CELL.format(extra="    payload_diagram: [{mass: 12.5 kg}]\n"))
    assert res.cell is None and any("give `offset`" in f.message for f in res.errors)


def test_check_json_states_the_payload(tmp_path):
    import json

    from click.testing import CliRunner

    from cellplan.cli import cli

    p = tmp_path / "pal.yaml"
    p.write_text(CELL.format(extra=DIAGRAM % "11.5"))
    r = CliRunner().invoke(cli, ["check", str(p), "--json", "--only", "validate"])
    assert r.exit_code in (0, 1), r.output
    fig = json.loads(r.output)["files"][0]["figures"]
    row = fig["payload"][0]
    assert row["robot"] == "pal" and row["rated_kg"] == 12.5 and row["mass_kg"] == pytest.approx(11.2)
    assert row["percent_of_rated"] == pytest.approx(89.6) and row["part"] == "carton" and row["gripper"] == "vac"
    assert row["cog_offset_mm"] == pytest.approx(270.322, abs=1e-3) and row["lz_mm"] == pytest.approx(260.714, abs=1e-3)
    assert row["diagram"] == "within" and row["allowed_kg"] == 11.5
    assert row["inertia_z_kgm2"] == pytest.approx(0.17)
    assert math.isclose(row["lxy_mm"], 71.429, abs_tol=1e-3)


def test_the_virtual_iso9283_test_loads_the_rated_payload_gripper_included():
    """ISO 9283's test load is 100 % of the rated payload: 12.5 kg in all, the 3.2 kg gripper (cog 100 mm out) and
    9.3 kg at the TCP (200 mm out): one mass of 12.5 kg at (3.2·100 + 9.3·200) / 12.5 = 174.4 mm on the flange axis
    (it was 12.5 kg at the TCP plus the gripper: 15.7 kg)."""
    import numpy as np

    from cellplan.iso.virtual_test import iso_load, load_note
    from cellplan.kinematics.robot import robot_kinematics

    cell = load().cell
    robot = cell.robots[0]
    kin = robot_kinematics(robot, cell)
    flange = kin.chain.fixed[len(kin.chain.types)]
    x = iso_load(robot, cell, flange, kin.tool, 1.0)
    assert x.mass == pytest.approx(12.5)
    np.testing.assert_allclose(x.com, (flange @ [0, 0, 0.1744, 1.0])[:3], atol=1e-12)
    assert iso_load(robot, cell, flange, kin.tool, 0.1).mass == pytest.approx(3.2)  # the gripper is carried whole
    assert "gripper 3.2 kg at its centre of gravity" in load_note(robot, cell, 1.0)
    assert "9.3 kg at the TCP" in load_note(robot, cell, 1.0)


def test_the_cell_report_and_the_iso9946_sheet_state_the_payload(tmp_path):
    from click.testing import CliRunner
    from pypdf import PdfReader

    from cellplan.cli import cli

    p = tmp_path / "pal.yaml"
    p.write_text(CELL.format(extra=DIAGRAM % "10"))
    want = "11.2 kg of the rated 12.5 kg (90 %): gripper `vac` and part `carton`; centre of gravity 270 mm"
    pdf = tmp_path / "r.pdf"
    r = CliRunner().invoke(cli, ["check", str(p), "--report", str(pdf), "--only", "validate"])
    assert r.exit_code == 1 and pdf.is_file(), r.output  # CP112: outside the diagram
    text = " ".join(" ".join(pg.extract_text() for pg in PdfReader(str(pdf)).pages).split())
    assert "Payload" in text and want in text and "OUTSIDE the payload diagram (CP112)" in text
    from cellplan.iso.iso9946 import payload_in_use  # the sheet's item, without a workspace build

    res = load()
    assert payload_in_use(res.cell, res.cell.robots[0]) == ("11.2 kg (90 %), centre of gravity 270 mm from the "
                                                            "flange, no payload diagram")
