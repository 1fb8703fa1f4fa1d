"""Per-joint template overrides (#41): `kinematics: {dh: {joints: [{acceleration: 200}, {}, ...]}}` on a robot with
`model:` merges into the template's joints (was CP012 "missing required key `type`": the whole DH table had to be
copied). References: the template's own values (the robot without the override) and the hand-converted SI value of
the one field that changes."""

from __future__ import annotations

import math

import pytest

from cellplan.model import parse_cell

CELL = """{units}robots:
  - name: arm
    model: {model}
    home: [0, -90, 90, -90, -90, 0]
{kin}"""


def load(model="ur5e", kin="", units=""):
    return parse_cell(CELL.format(model=model, kin=kin, units=units))


def joints(res):
    kin = res.cell.robots[0].kinematics
    return getattr(kin, kin.kind).joints


def test_one_joints_acceleration_changes_and_nothing_else():
    plain = load()
    res = load(kin="    kinematics: {dh: {joints: [{acceleration: 200}, {}, {}, {}, {}, {}]}}\n")
    assert not res.errors, res.errors
    assert not [f for f in res.findings if f.code == "CP316"]  # the same frames: UR's meshes stay
    got, ref = joints(res), joints(plain)
    assert got[0].acceleration == pytest.approx(math.radians(200), rel=1e-12)
    assert ref[0].acceleration is None
    for i, (g, r) in enumerate(zip(got, ref)):
        gd, rd = g.model_dump(), r.model_dump()
        if i == 0:
            gd.pop("acceleration"), rd.pop("acceleration")
        assert gd == rd
    kin, tkin = res.cell.robots[0].kinematics.dh, plain.cell.robots[0].kinematics.dh
    assert kin.flange == tkin.flange and kin.convention == tkin.convention
    assert [lk.shapes for lk in res.cell.robots[0].links] == [lk.shapes for lk in plain.cell.robots[0].links]
    assert any(lk.shapes for lk in res.cell.robots[0].links)


def test_override_in_a_cell_written_in_metres_and_radians():
    """The template's bare numbers keep the template's units (mm, deg); the cell's value its own (rad/s^2)."""
    plain = load()
    res = load(units="cell: {units: {length: m, angle: rad}}\n",
               kin="    kinematics: {dh: {joints: [{}, {}, {velocity: 1.5, limits: [-3, 3]}, {}, {}, {}]}}\n")
    # home is then in rad: the file's own unit; only the kinematics are compared here
    got, ref = joints(res), joints(plain)
    assert got[2].velocity == pytest.approx(1.5) and got[2].limits == (pytest.approx(-3), pytest.approx(3))
    assert got[1].model_dump() == ref[1].model_dump()
    assert got[2].d == ref[2].d and got[2].a == ref[2].a and got[2].alpha == ref[2].alpha
    assert not [f for f in res.findings if f.code == "CP316"]


def test_a_vector_template_takes_its_overrides_the_same_way():
    plain = load(model="anthropomorphic")
    n = len(joints(plain))
    entries = ", ".join(["{jerk: 5000}"] + ["{}"] * (n - 1))
    res = load(model="anthropomorphic", kin=f"    kinematics: {{vector: {{joints: [{entries}]}}}}\n")
    got, ref = joints(res), joints(plain)
    assert got[0].jerk == pytest.approx(math.radians(5000))
    assert got[0].e == ref[0].e and got[0].b == ref[0].b and got[1:] == ref[1:]


def test_wrong_count_is_located_with_the_template_joint_count():
    text = CELL.format(model="ur5e", units="", kin="    kinematics: {dh: {joints: [{acceleration: 200}]}}\n")
    res = parse_cell(text)
    f = [f for f in res.errors if f.code == "CP010"]
    assert len(f) == 1 and "1 joint entries override the template `ur5e`'s 6 joints" in f[0].message
    assert f[0].line == 5 and text.splitlines()[4][f[0].column - 1:].startswith("[{acceleration")
    assert "one entry per joint" in f[0].hint


def test_unknown_key_and_wrong_table_kind():
    res = load(kin="    kinematics: {dh: {joints: [{accelaration: 200}, {}, {}, {}, {}, {}]}}\n")
    f = [f for f in res.errors if f.code == "CP011"]
    assert f and "accelaration" in f[0].message and "acceleration" in f[0].hint and f[0].line == 5
    res = load(model="anthropomorphic", kin="    kinematics: {dh: {joints: [{}, {}, {}, {}, {}, {}]}}\n")
    f = [f for f in res.errors if f.code == "CP010"]
    assert f and "as `vector`, not `dh`" in f[0].message


def test_a_full_table_still_replaces_the_templates():
    """Entries that state `type` are a table of the cell's own (no merge; CP316 when its frames differ)."""
    res = load(kin="    kinematics: {dh: {joints: [{type: R, d: 100}]}}\n")
    assert res.cell is not None and len(joints(res)) == 1


@pytest.mark.parametrize("model,kind", [("kr16", "vector"), ("ur5e", "dh")])
def test_cp130_hints_the_override_of_the_templates_own_table(model, kind):
    res = load(model=model)
    hint = next(f.hint for f in res.findings if f.code == "CP130")
    assert f"`kinematics: {{{kind}: {{joints: [{{acceleration: 200}}, {{}}, ...]}}}}`" in hint
    entries = ", ".join(["{acceleration: 200}"] + ["{}"] * 5)
    done = load(model=model, kin=f"    kinematics: {{{kind}: {{joints: [{entries}]}}}}\n")
    assert not done.errors and "joints 2, 3, 4, 5, 6 state no acceleration" in next(
        f.message for f in done.findings if f.code == "CP130")
