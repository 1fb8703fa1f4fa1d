"""The makers' KUKA and ABB arms (#41): templates `kr16` (KUKA KR 16-2) and `irb2400` (ABB IRB 2400/16).

Independent reference: pinocchio's forward kinematics on the ROS-Industrial URDFs in ../shared/data/robots (read
by pinocchio's own URDF parser, not cellplan's), with the same joint values: the templates' joint conventions are
those URDFs' (KUKA's controller axes; ABB's, see the template). Limits and speeds against the URDFs' (the makers'
data sheets in degrees). Every starter (`init --robot`) checks with no error; the analytic IK solves them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan.kinematics import ik, robot_chain
from cellplan.model import parse_cell

ROBOTS = Path(__file__).resolve().parents[2] / "shared" / "data" / "robots"
URDF = {"kr16": ("kuka_kr16_support/urdf/kr16_2.urdf", "tool0"),
        "irb2400": ("abb_irb2400_support/urdf/irb2400.urdf", "tool0")}


def chain(name):
    res = parse_cell(f"robots:\n  - {{name: r, model: {name}}}\n")
    assert res.ok, [f.text() for f in res.findings]
    return robot_chain(res.cell.robots[0])


def pin_model(name):
    pin = pytest.importorskip("pinocchio")
    path = ROBOTS / URDF[name][0]
    if not path.is_file():
        pytest.skip(f"{path} not here")
    model = pin.buildModelFromUrdf(str(path))
    return pin, model, model.createData(), model.getFrameId(URDF[name][1])


@pytest.mark.parametrize("name", sorted(URDF))
def test_fk_equals_pinocchio_on_the_makers_urdf(name):
    pin, model, data, tool = pin_model(name)
    ch = chain(name)
    assert model.nq == ch.dof == 6
    rng = np.random.default_rng(41)
    q = rng.uniform(ch.lower, ch.upper, size=(200, 6))
    H = K.fk(ch, q)
    for qi, Hi in zip(q, H):
        pin.framesForwardKinematics(model, data, qi)
        M = data.oMf[tool]
        np.testing.assert_allclose(Hi[:3, 3], M.translation, atol=1e-9)
        np.testing.assert_allclose(Hi[:3, :3], M.rotation, atol=1e-9)


@pytest.mark.parametrize("name", sorted(URDF))
def test_limits_and_speeds_are_the_urdfs(name):
    _, model, _, _ = pin_model(name)
    ch = chain(name)
    # the URDFs give the data sheets' degrees in radians to 3-11 digits (ABB's axis 4: 200 deg as 3.49)
    np.testing.assert_allclose(ch.lower, model.lowerPositionLimit, atol=7e-4)
    np.testing.assert_allclose(ch.upper, model.upperPositionLimit, atol=7e-4)
    np.testing.assert_allclose(ch.velocity, model.velocityLimit, atol=2e-4)


@pytest.mark.parametrize("name,flange", [("kr16", (0.260 + 0.680 + 0.670 + 0.158, 0, 0.675 - 0.035)),
                                         ("irb2400", (0.100 + 0.258 + 0.497 + 0.085, 0, 0.615 + 0.705 + 0.135))])
def test_all_zero_pose_by_the_data_sheet_dimensions(name, flange):
    H = K.fk(chain(name), np.zeros(6))
    np.testing.assert_allclose(H[:3, 3], flange, atol=1e-12)
    np.testing.assert_allclose(H[:3, 2], [1, 0, 0], atol=1e-12)  # tool z along base x


@pytest.mark.parametrize("name", sorted(URDF))
def test_analytic_ik_finds_the_original(name):
    ch = chain(name)
    assert ik.analytic_solver(ch).kind == "spherical_wrist"
    rng = np.random.default_rng(7)
    q = rng.uniform(ch.lower, ch.upper, size=(100, 6))
    for qi, res in zip(q, ik.solve(ch, K.fk(ch, q))):
        assert res.solutions
        for s in res.solutions:
            np.testing.assert_allclose(K.fk(ch, s.joints), K.fk(ch, qi), atol=1e-9)
        best = min(np.abs(ik._angle_diff(ch, s.joints, qi)).max() for s in res.solutions)
        assert best < 1e-6


@pytest.mark.parametrize("name", sorted(URDF))
def test_the_starter_checks_with_no_error(name, tmp_path):
    from click.testing import CliRunner

    from cellplan.cli import cli

    out = tmp_path / f"{name}.yaml"
    r = CliRunner().invoke(cli, ["init", "--robot", name, "-o", str(out)])
    assert r.exit_code == 0, r.output
    r = CliRunner().invoke(cli, ["check", str(out)])
    assert r.exit_code == 0, r.output
    assert " 0 error(s)" in r.output
