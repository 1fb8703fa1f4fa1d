"""method.md §2-§3: vector parameters, SCARA closed form, two-segment arm, Jacobian, statics;
and agreement of the vector, DH (standard and modified) and URDF forms of one robot."""

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan import transforms as tf

from .conftest import UR5_URDF, UR10_URDF, needs_shared

D = np.pi / 180
rng = np.random.default_rng(7)


def scara(l1=0.4, l2=0.25, l3=0.2):
    return K.chain_from_vectors([
        {"type": "R", "e": (0, 0, 1), "b": (0, 0, l1)},
        {"type": "R", "e": (0, 0, 1), "b": (0, l2, 0)},
        {"type": "T", "e": (0, 0, -1), "b": (0, l3, 0)},
    ])


def test_K1_single_joint_matrices():
    # [K1] for e along z, x and y: rotation plus b (and d along e for T)
    th, b = 0.4, (0.1, 0.2, 0.3)
    c, s = np.cos(th), np.sin(th)
    Hz = K.fk(K.chain_from_vectors([{"type": "R", "e": (0, 0, 1), "b": b}]), [th])
    np.testing.assert_allclose(Hz, [[c, -s, 0, 0.1], [s, c, 0, 0.2], [0, 0, 1, 0.3], [0, 0, 0, 1]], atol=1e-15)
    Hx = K.fk(K.chain_from_vectors([{"type": "R", "e": (1, 0, 0), "b": b}]), [th])
    np.testing.assert_allclose(Hx, [[1, 0, 0, 0.1], [0, c, -s, 0.2], [0, s, c, 0.3], [0, 0, 0, 1]], atol=1e-15)
    Hy = K.fk(K.chain_from_vectors([{"type": "R", "e": (0, 1, 0), "b": b}]), [th])
    np.testing.assert_allclose(Hy, [[c, 0, s, 0.1], [0, 1, 0, 0.2], [-s, 0, c, 0.3], [0, 0, 0, 1]], atol=1e-15)
    d = 0.05
    Ht = K.fk(K.chain_from_vectors([{"type": "T", "e": (0, 1, 0), "b": b}]), [d])
    np.testing.assert_allclose(Ht[:3, 3], [0.1, 0.2 + d, 0.3])


def test_K2_scara_closed_form():
    l1, l2, l3 = 0.4, 0.25, 0.2
    q = rng.uniform([-2.5, -2.5, 0.0], [2.5, 2.5, 0.2], (500, 3))
    H = K.fk(scara(l1, l2, l3), q)
    t1, t2, d3 = q.T
    c12, s12 = np.cos(t1 + t2), np.sin(t1 + t2)
    ref = np.zeros((500, 4, 4))
    ref[:, 0, 0], ref[:, 0, 1], ref[:, 0, 3] = c12, -s12, -l3 * s12 - l2 * np.sin(t1)
    ref[:, 1, 0], ref[:, 1, 1], ref[:, 1, 3] = s12, c12, l3 * c12 + l2 * np.cos(t1)
    ref[:, 2, 2], ref[:, 2, 3], ref[:, 3, 3] = 1, l1 - d3, 1
    np.testing.assert_allclose(H, ref, atol=1e-14)


def two_segment(l1, l2):
    return K.chain_from_vectors([{"type": "R", "e": (0, 0, 1)}, {"type": "R", "e": (0, 0, 1), "b": (l1, 0, 0)}],
                                end=(l2, 0, 0))


def test_K3_K4_two_segment_position_and_jacobian():
    l1, l2 = 0.5, 0.3
    ch = two_segment(l1, l2)
    for t1, t2 in rng.uniform(-np.pi, np.pi, (50, 2)):
        H = K.fk(ch, [t1, t2])
        np.testing.assert_allclose(H[:2, 3], [l1 * np.cos(t1) + l2 * np.cos(t1 + t2),
                                              l1 * np.sin(t1) + l2 * np.sin(t1 + t2)], atol=1e-14)
        J = K.jacobian(ch, [t1, t2])[:2]
        Jref = [[-l1 * np.sin(t1) - l2 * np.sin(t1 + t2), -l2 * np.sin(t1 + t2)],
                [l1 * np.cos(t1) + l2 * np.cos(t1 + t2), l2 * np.cos(t1 + t2)]]
        np.testing.assert_allclose(J, Jref, atol=1e-14)
        assert np.linalg.det(J) == pytest.approx(l1 * l2 * np.sin(t2), abs=1e-14)


def test_K4_singular_when_stretched_or_folded():
    ch = two_segment(0.5, 0.3)
    for t2 in (0.0, np.pi):
        J = K.jacobian(ch, [0.3, t2])[:2]
        assert abs(np.linalg.det(J)) < 1e-15
        assert K.manipulability(J) < 1e-7


def test_K6_statics_hand_example():
    # l1 = l2 = 1, ϑ1 = 0, ϑ2 = 90°: J = [[-1, -1], [1, 0]]; f = (0, 10) N -> τ = Jᵀ f = (10, 0) N m
    J = K.jacobian(two_segment(1.0, 1.0), [0.0, np.pi / 2])[:2]
    np.testing.assert_allclose(J, [[-1, -1], [1, 0]], atol=1e-15)
    np.testing.assert_allclose(K.joint_torques(J, [0.0, 10.0]), [10.0, 0.0], atol=1e-13)
    # f = (10, 0): τ = (-10, -10)
    np.testing.assert_allclose(K.joint_torques(J, [10.0, 0.0]), [-10.0, -10.0], atol=1e-13)


UR5E_DH = [  # standard DH, Universal Robots' published table (m, rad)
    dict(type="R", d=0.1625, a=0.0, alpha=np.pi / 2),
    dict(type="R", d=0.0, a=-0.425, alpha=0.0),
    dict(type="R", d=0.0, a=-0.3922, alpha=0.0),
    dict(type="R", d=0.1333, a=0.0, alpha=np.pi / 2),
    dict(type="R", d=0.0997, a=0.0, alpha=-np.pi / 2),
    dict(type="R", d=0.0996, a=0.0, alpha=0.0),
]


def test_ur5e_zero_pose_by_hand():
    # at q = 0 a UR arm is stretched along base x: flange at (a2 + a3, -(d4 + d6), d1 - d5);
    # the rotations are the alphas only: Rx(90°) Rx(90°) Rx(-90°) = Rx(90°)
    H = K.fk(K.chain_from_dh(UR5E_DH), np.zeros(6))
    np.testing.assert_allclose(H[:3, 3], [-0.8172, -0.2329, 0.0628], atol=1e-12)
    np.testing.assert_allclose(H[:3, :3], [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-12)


def test_modified_dh_equals_standard_dh():
    # the same UR5e in Craig's convention: row i holds (alpha_{i-1}, a_{i-1}, d_i)
    std = K.chain_from_dh(UR5E_DH, "standard")
    alphas = [0.0] + [j["alpha"] for j in UR5E_DH[:-1]]
    avals = [0.0] + [j["a"] for j in UR5E_DH[:-1]]
    mod = K.chain_from_dh([dict(type="R", d=j["d"], a=a, alpha=al) for j, a, al in zip(UR5E_DH, avals, alphas)],
                          "modified")
    q = rng.uniform(-np.pi, np.pi, (200, 6))
    np.testing.assert_allclose(K.fk(mod, q), K.fk(std, q), atol=1e-12)


def test_vector_form_equals_dh_form_scara():
    # a SCARA as DH: arm along x at zero; the vector form has it along y: the two differ by
    # constant base and tool frames only, found at q = 0 and then checked everywhere
    l1, l2, l3 = 0.4, 0.25, 0.2
    dh = K.chain_from_dh([dict(type="R", d=l1, a=l2), dict(type="R", a=l3, alpha=np.pi),
                          dict(type="T", d=0.0)])
    vec = scara(l1, l2, l3)
    base = tf.rot_z(np.pi / 2)
    q0 = np.zeros(3)
    tool = tf.invert_transform(base @ K.fk(dh, q0)) @ K.fk(vec, q0)
    q = rng.uniform([-2, -2, 0], [2, 2, 0.2], (300, 3))
    np.testing.assert_allclose(base @ K.fk(dh, q) @ tool, K.fk(vec, q), atol=1e-13)


def test_batched_equals_single_and_shapes():
    ch = K.chain_from_dh(UR5E_DH)
    q = rng.uniform(-np.pi, np.pi, (20, 6))
    H = K.fk(ch, q)
    assert H.shape == (20, 4, 4)
    for i in range(20):
        np.testing.assert_allclose(K.fk(ch, q[i]), H[i], atol=1e-15)
    tf.check_transform(H)
    with pytest.raises(ValueError, match="expected 6 joint values"):
        K.fk(ch, [0.0, 1.0])


def _numeric_jacobian(ch, q, eps=1e-7):
    H0 = K.fk(ch, q)
    J = np.zeros((6, ch.dof))
    for i in range(ch.dof):
        dq = np.zeros(ch.dof)
        dq[i] = eps
        Hp, Hm = K.fk(ch, q + dq), K.fk(ch, q - dq)
        J[:3, i] = (Hp[:3, 3] - Hm[:3, 3]) / (2 * eps)
        dR = (Hp[:3, :3] - Hm[:3, :3]) / (2 * eps) @ H0[:3, :3].T
        J[3:, i] = [dR[2, 1], dR[0, 2], dR[1, 0]]
    return J


@pytest.mark.parametrize("chain", [
    K.chain_from_dh(UR5E_DH),
    K.chain_from_vectors([{"type": "R", "e": (0, 0, 1)}, {"type": "T", "e": (0.6, 0, 0.8), "b": (0.1, 0, 0.3)},
                          {"type": "R", "e": (0, 1, 0), "b": (0.2, 0.1, 0)}, {"type": "R", "e": (0, -0.6, 0.8)}],
                         end=(0.05, 0, 0.1)),
], ids=["ur5e-dh", "mixed-axes"])
def test_jacobian_matches_finite_differences(chain):
    for q in rng.uniform(-2, 2, (10, chain.dof)):
        np.testing.assert_allclose(K.jacobian(chain, q), _numeric_jacobian(chain, q), atol=1e-6)


def test_tcp_jacobian_and_robot_frames():
    ch = K.chain_from_dh(UR5E_DH)
    tool = tf.trans([0, 0, 0.15])
    base = tf.pose_to_matrix([1.0, 0.5, 0.8], [0, 0, np.pi / 2])
    kin = K.RobotKinematics("ur5e", ch, base, tool)
    q = rng.uniform(-2, 2, 6)
    np.testing.assert_allclose(kin.tcp(q), base @ K.fk(ch, q) @ tool)
    # the linear part of the TCP Jacobian is the derivative of the TCP position
    eps = 1e-7
    J = kin.jacobian(q)
    for i in range(6):
        dq = np.zeros(6)
        dq[i] = eps
        num = (kin.tcp(q + dq)[:3, 3] - kin.tcp(q - dq)[:3, 3]) / (2 * eps)
        np.testing.assert_allclose(J[:3, i], num, atol=1e-6)


def _ur_dh(d1, a2, a3, d4, d5, d6):
    return K.chain_from_dh([dict(type="R", d=d1, alpha=np.pi / 2), dict(type="R", a=a2), dict(type="R", a=a3),
                            dict(type="R", d=d4, alpha=np.pi / 2), dict(type="R", d=d5, alpha=-np.pi / 2),
                            dict(type="R", d=d6)])


@needs_shared
@pytest.mark.parametrize("urdf,dh", [
    (UR5_URDF, (0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823)),
    (UR10_URDF, (0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922)),
], ids=["ur5", "ur10"])
def test_urdf_form_equals_dh_form(urdf, dh):
    # shared/data/robots/README.md: tool0 relative to `base` equals the DH end frame
    from cellplan.kinematics.urdf import chain_from_urdf

    u = chain_from_urdf(str(urdf), "base", "tool0")
    d = _ur_dh(*dh)
    q = rng.uniform(-np.pi, np.pi, (300, 6))
    np.testing.assert_allclose(K.fk(u, q), K.fk(d, q), atol=1e-9)


def test_sincos_half_angle_matches_numpy():
    q = np.concatenate([rng.uniform(-50, 50, 100000), [0.0, np.pi, -np.pi, np.pi / 2, 1e-300, 2 * np.pi]])
    from cellplan.kinematics.chain import _sincos

    c, s = _sincos(q)
    np.testing.assert_allclose(c, np.cos(q), rtol=0, atol=5e-15)
    np.testing.assert_allclose(s, np.sin(q), rtol=0, atol=5e-15)
