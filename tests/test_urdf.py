"""URDF robots of ../shared/data/robots: FK against pinocchio, meshes, validation, reach limits."""

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan.model import parse_cell; from cellplan.kinematics import robot_chain

from .conftest import ROBOTS, needs_shared

pin = pytest.importorskip("pinocchio")
pytestmark = needs_shared

URDFS = {
    "ur5": ("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf", "tool0"),
    "ur10": ("example-robot-data/robots/ur_description/urdf/ur10_robot.urdf", "tool0"),
    "panda": ("example-robot-data/robots/panda_description/urdf/panda.urdf", "panda_link8"),
    "irb2400": ("abb_irb2400_support/urdf/irb2400.urdf", "tool0"),
    "kr16": ("kuka_kr16_support/urdf/kr16_2.urdf", "tool0"),
}


@pytest.mark.parametrize("name", sorted(URDFS))
def test_fk_equals_pinocchio(name):
    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    rel, tip = URDFS[name]
    path = str(ROBOTS / rel)
    ch = chain_from_urdf(path, root_link(path), tip)
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    fid = model.getFrameId(tip)
    rng = np.random.default_rng(5)
    q = np.maximum(ch.lower, -np.pi) + (np.minimum(ch.upper, np.pi) - np.maximum(ch.lower, -np.pi)) * rng.random((200, ch.dof))
    H = K.fk(ch, q)
    for qi, Hi in zip(q, H):
        qp = np.zeros(model.nq)
        qp[: ch.dof] = qi  # the arm joints come first in pinocchio's order
        pin.framesForwardKinematics(model, data, qp)
        np.testing.assert_allclose(Hi, data.oMf[fid].homogeneous, atol=1e-9)


def _cell(rel, base, tip):
    return (f"robots:\n  - name: r\n    kinematics:\n      urdf: {{file: {ROBOTS / rel}, base_link: {base}, "
            f"tip_link: {tip}, package_dirs: [{ROBOTS}]}}\n")


def test_limits_velocity_and_effort_come_from_the_urdf():
    from cellplan.kinematics.urdf import chain_from_urdf

    path = str(ROBOTS / URDFS["ur5"][0])
    ch = chain_from_urdf(path, "base_link", "tool0")
    assert ch.names[0] == "shoulder_pan_joint"
    np.testing.assert_allclose(ch.lower[2], -np.pi, atol=1e-9)  # elbow ±180°
    np.testing.assert_allclose(ch.velocity[:3], 3.15)
    np.testing.assert_allclose(ch.effort[:3], [150.0, 150.0, 150.0])


def test_urdf_cell_validates_and_warns_about_missing_visual_meshes():
    # the UR10 package ships collision meshes only, on purpose
    res = parse_cell(_cell(URDFS["ur10"][0], "base_link", "tool0"))
    assert res.ok, [f.text() for f in res.findings]
    warn = [f for f in res.warnings if f.code == "CP106"]
    assert warn and all("visual mesh" in f.message for f in warn)


def test_missing_collision_mesh_is_an_error(tmp_path):
    src = (ROBOTS / URDFS["ur5"][0]).read_text()
    broken = src.replace("collision/shoulder.stl", "collision/no_such_file.stl")
    (tmp_path / "ur5_broken.urdf").write_text(broken)
    text = (f"robots:\n  - name: r\n    kinematics:\n      urdf: {{file: {tmp_path / 'ur5_broken.urdf'}, "
            f"base_link: base_link, tip_link: tool0, package_dirs: [{ROBOTS}]}}\n")
    res = parse_cell(text)
    errs = [f for f in res.errors if f.code == "CP106"]
    assert errs and "collision mesh of link `shoulder_link`" in errs[0].message


def test_unknown_link_is_reported():
    res = parse_cell(_cell(URDFS["ur5"][0], "base_link", "tool9"))
    assert [f.code for f in res.errors] == ["CP127"] and "tool9" in res.errors[0].message


def test_irb2400_reach_honours_joint_3_limits():
    # shared/data/robots/README.md: the IRB 2400 reaches about 1.55 m only within joint 3's limits
    from dataclasses import replace

    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    path = str(ROBOTS / URDFS["irb2400"][0])
    ch = chain_from_urdf(path, root_link(path), "tool0")

    def wrist_reach(c):
        g = np.array(np.meshgrid(np.linspace(c.lower[1], c.upper[1], 300),
                                 np.linspace(c.lower[2], c.upper[2], 300))).reshape(2, -1).T
        q = np.zeros((len(g), 6))
        q[:, 1:3] = g
        _, frames = K.fk(c, q, frames=True)
        wc = frames[:, 4, 1, :]  # the wrist centre lies on axis 5
        return np.hypot(wc[:, 0], wc[:, 1]).max()

    assert wrist_reach(ch) == pytest.approx(1.55, abs=0.005)
    free = replace(ch, lower=np.where(np.arange(6) == 2, -np.pi, ch.lower),
                   upper=np.where(np.arange(6) == 2, np.pi, ch.upper))
    assert wrist_reach(free) > 1.565
    # and a pose only the unlimited arm reaches is refused, naming joint 3
    from cellplan.reach.verdicts import RobotReach

    q = np.array([0.0, np.radians(60), np.radians(-80), 0.0, np.radians(20), 0.0])  # joint 3 below -60°
    T = K.fk(ch, q)
    c = RobotReach(K.RobotKinematics("irb2400", ch)).check(T)[0]
    assert c.verdict == "unreachable" and "joint 3" in c.reason, c.reason
