"""Robot templates: every one loads; real arms reproduce their makers' published geometry."""

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan.model import parse_cell, template_names; from cellplan.kinematics import robot_chain

D = np.pi / 180


def template_robot(name):
    res = parse_cell(f"robots:\n  - {{name: r, model: {name}}}\n")
    assert res.ok, [f.text() for f in res.findings]
    return res.cell.robots[0]


def test_every_iso9946_structure_and_three_real_arms():
    names = set(template_names())
    assert {"cartesian", "cylindrical", "polar", "scara", "anthropomorphic"} <= names
    assert len(names & {"ur5e", "ur10e", "irb120", "ur5", "ur10"}) >= 3


@pytest.mark.parametrize("name", template_names())
def test_template_loads_with_limits(name):
    r = template_robot(name)
    ch = robot_chain(r)
    assert ch.dof >= 3
    assert np.all(np.isfinite(ch.lower)) and np.all(ch.lower < ch.upper)
    assert np.all(np.isfinite(ch.velocity)) and np.all(ch.velocity > 0)
    assert r.payload is not None and r.payload > 0


def test_irb120_calibration_pose():
    # ABB product specification: at the all-zero pose the flange centre is 302 + 72 mm in front of
    # axis 1 and 290 + 270 + 70 mm above the base; tool0 z points along base x
    ch = robot_chain(template_robot("irb120"))
    H = K.fk(ch, np.zeros(6))
    np.testing.assert_allclose(H[:3, 3], [0.374, 0.0, 0.630], atol=1e-12)
    np.testing.assert_allclose(H[:3, 2], [1, 0, 0], atol=1e-12)
    # axis 2 forward by 90° (about base y): the upper arm (270 up) turns to +x, the forearm and
    # flange (302 + 72 forward) turn to point down, the 70 mm axis-3 offset (up) turns to +x
    H = K.fk(ch, [0, 90 * D, 0, 0, 0, 0])
    np.testing.assert_allclose(H[:3, 3], [0.270 + 0.070, 0.0, 0.290 - 0.302 - 0.072], atol=1e-12)


@pytest.mark.parametrize("name,d1,a2,a3,d4,d5,d6", [
    ("ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996),
    ("ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655),
    ("ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823),
    ("ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922),
])
def test_ur_zero_pose(name, d1, a2, a3, d4, d5, d6):
    # Universal Robots' DH tables: at q = 0 the flange is at (a2 + a3, -(d4 + d6), d1 - d5)
    H = K.fk(robot_chain(template_robot(name)), np.zeros(6))
    np.testing.assert_allclose(H[:3, 3], [a2 + a3, -(d4 + d6), d1 - d5], atol=1e-12)


def test_scara_template_matches_method_md_form():
    ch = robot_chain(template_robot("scara"))
    q = np.array([0.3, -0.7, 0.05, 0.2])
    H = K.fk(ch, q)
    t1, t12 = q[0], q[0] + q[1]
    np.testing.assert_allclose(H[:3, 3], [-0.275 * np.sin(t12) - 0.325 * np.sin(t1),
                                          0.275 * np.cos(t12) + 0.325 * np.cos(t1), 0.4 - 0.05 - 0.04], atol=1e-12)
    # the mechanical interface z points down, toward the tool (ISO 9787)
    np.testing.assert_allclose(H[:3, 2], [0, 0, -1], atol=1e-12)
