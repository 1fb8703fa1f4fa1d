"""Dynamics and control (method.md §5, §7, §13): closed forms of the two-segment arm, energy, the steady
state of PD control, critically damped computed torque, encoder grids, a perfect robot behind a noisy
instrument."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cellplan.kinematics.chain import chain_from_vectors
from cellplan.kinematics.dynamics import LinkInertia, chain_dynamics
from cellplan.iso import virtual as V

L, M1, M2, G = 0.8, 3.0, 2.0, 9.81


def two_segment():
    """method.md §5: vertical plane, equal lengths l, point masses at the midpoints, gravity along -y."""
    j1 = {"type": "R", "e": (0.0, 0.0, 1.0), "name": "j1"}
    j2 = {"type": "R", "e": (0.0, 0.0, 1.0), "b": (L, 0.0, 0.0), "name": "j2"}
    ch = chain_from_vectors([j1, j2], end=(L, 0.0, 0.0))
    z = np.zeros((3, 3))
    links = {1: LinkInertia(M1, np.array([L / 2, 0, 0]), z), 2: LinkInertia(M2, np.array([L / 2, 0, 0]), z)}
    return chain_dynamics(ch, links, gravity_base=(0.0, -G, 0.0))


def closed_forms(q, qd):
    c1, c2, s2, c12 = math.cos(q[0]), math.cos(q[1]), math.sin(q[1]), math.cos(q[0] + q[1])
    l2 = L * L
    B = np.array([[M1 * l2 / 4 + 5 * M2 * l2 / 4 + M2 * l2 * c2, M2 * l2 / 4 + M2 * l2 * c2 / 2],
                  [M2 * l2 / 4 + M2 * l2 * c2 / 2, M2 * l2 / 4]])
    C = np.array([[-M2 * l2 * s2 * qd[1], -M2 * l2 * s2 * qd[1] / 2], [M2 * l2 * s2 * qd[0] / 2, 0.0]])
    g = np.array([M1 * G * L * c1 / 2 + M2 * G * L * c1 + M2 * G * L * c12 / 2, M2 * G * L * c12 / 2])
    return B, C, g


@pytest.mark.parametrize("q, qd", [((0.3, -0.7), (1.2, -0.4)), ((-1.1, 2.0), (-0.5, 2.5)), ((0.0, 0.0), (0, 0))])
def test_two_segment_arm_equals_the_closed_forms(q, qd):
    dyn = two_segment()
    B, C, g = closed_forms(q, qd)
    assert dyn.mass_matrix(q) == pytest.approx(B, abs=1e-12)
    assert dyn.gravity(q) == pytest.approx(g, abs=1e-12)
    # C is not unique as a matrix; its product with q̇ (the Coriolis and centrifugal torques) is
    assert dyn.coriolis(q, qd) @ np.array(qd) == pytest.approx(C @ np.array(qd), abs=1e-12)
    qdd = np.array([0.7, -1.3])
    assert dyn.rnea(q, qd, qdd) == pytest.approx(B @ qdd + C @ np.array(qd) + g, abs=1e-12)
    assert dyn.aba(q, qd, B @ qdd + C @ np.array(qd) + g) == pytest.approx(qdd, abs=1e-9)


def test_free_swinging_arm_keeps_its_energy():
    # RK4 at 1 ms over 3 s of a swinging double pendulum: relative energy drift below 1e-6
    dyn = two_segment()
    Q, QD = V.free_motion(dyn, [0.4, 0.9], [0.0, 0.0], 3.0, 1e-3)
    E = np.array([dyn.energy(q, qd) for q, qd in zip(Q[::50], QD[::50])])
    scale = np.ptp([dyn.energy(q, np.zeros(2)) for q in Q[::50]])  # the potential energy it trades
    assert np.max(np.abs(E - E[0])) / scale < 1e-6
    assert np.ptp(Q[:, 0]) > 0.5  # it really swings


def test_pd_without_gravity_compensation_sags_by_kp_inverse_g():
    dyn = two_segment()
    kp, kd = np.array([400.0, 300.0]), np.array([60.0, 40.0])
    qr = np.array([0.5, -0.3])
    ref = lambda t: (qr, np.zeros(2), np.zeros(2))  # noqa: E731
    r = V.run_loop(dyn, V.Loop("pd", 1e-3, kp, kd), ref, 6.0, qr)
    q_end = r.q[-1]
    assert np.abs(r.qd[-1]).max() < 1e-6
    # at rest K_p (q_r - q) = g(q)
    assert qr - q_end == pytest.approx(dyn.gravity(q_end) / kp, abs=1e-7)
    assert np.abs(qr - q_end).max() > 1e-3  # the sag is real
    r = V.run_loop(dyn, V.Loop("pd_gravity", 1e-3, kp, kd), ref, 6.0, qr + 0.05)
    assert r.q[-1] == pytest.approx(qr, abs=1e-7)


def test_computed_torque_is_critically_damped():
    # K_d = 2 sqrt(K_p): e(t) = e0 (1 + ω t) e^{-ω t}, no overshoot; 2 % settling at ω t = 5.8335
    dyn = two_segment()
    w = 20.0
    kp, kd = np.full(2, w * w), np.full(2, 2 * w)
    qr = np.array([0.5, -0.3])
    e0 = np.array([0.1, -0.2])
    r = V.run_loop(dyn, V.Loop("computed_torque", 1e-4, kp, kd, substeps=1), lambda t: (qr, np.zeros(2), np.zeros(2)),
                   1.0, qr + e0)
    e = r.q - qr
    assert np.all(np.sign(e) == np.sign(e0)) or np.all(np.abs(e[np.sign(e) != np.sign(e0)]) < 1e-9)  # no overshoot
    ref = e0 * (1 + w * r.t[:, None]) * np.exp(-w * r.t[:, None])
    assert np.abs(e - ref).max() < 2e-3 * np.abs(e0).max()
    x = 5.8335
    assert (1 + x) * math.exp(-x) == pytest.approx(0.02, abs=1e-4)
    settle = r.t[np.argmax(np.all(np.abs(e) <= 0.02 * np.abs(e0), axis=1))]
    assert settle == pytest.approx(x / w, abs=2e-3)


def test_encoder_readings_lie_on_the_count_grid():
    dyn = two_segment()
    res = np.full(2, 2 * np.pi / 4096 / 50)  # 4096 counts per motor turn, 50:1 reducer
    qr = np.array([0.5, -0.3])
    r = V.run_loop(dyn, V.Loop("pd_gravity", 1e-3, np.full(2, 900.0), np.full(2, 60.0), res),
                   lambda t: (qr, np.zeros(2), np.zeros(2)), 1.0, qr + 0.02)
    k = r.readings / res
    assert np.abs(k - np.round(k)).max() < 1e-6
    assert np.abs(r.q[-1] - qr).max() <= res.max()  # settles within a count


def test_perfect_robot_behind_a_noisy_instrument_gives_rp_3_616_sigma():
    # method.md §13: RP = l̄ + 3 S_l → σ (2 sqrt(2/π) + 3 sqrt(3 - 8/π)) over many cycles
    from cellplan.iso.characteristics import position_repeatability

    sigma = 0.01e-3
    rng = np.random.default_rng(7)
    pts = np.array([0.5, 0.2, 0.4]) + rng.normal(0.0, sigma, (20000, 3))
    got = position_repeatability(pts)["RP"]
    assert got == pytest.approx(sigma * (2 * math.sqrt(2 / math.pi) + 3 * math.sqrt(3 - 8 / math.pi)), rel=0.02)
    assert (2 * math.sqrt(2 / math.pi) + 3 * math.sqrt(3 - 8 / math.pi)) == pytest.approx(3.616, abs=1e-3)


def test_urdf_inertials_give_pinocchios_own_urdf_model():
    # the UR5 URDF: our canonical model with its <inertial> elements against pinocchio's URDF parser
    import pinocchio as pin

    from cellplan.kinematics.links import urdf_inertials
    from cellplan.kinematics.urdf import chain_from_urdf

    from .conftest import ROBOTS, UR5_URDF

    if not UR5_URDF.exists():
        pytest.skip("../shared not present")
    ch = chain_from_urdf(str(UR5_URDF), "base_link", "tool0", (str(ROBOTS),))
    links = {k: LinkInertia(m, c, I) for k, (m, c, I) in
             urdf_inertials(UR5_URDF, "base_link", "tool0", (str(ROBOTS),), ch).items() if k >= 1}
    ours = chain_dynamics(ch, links)
    ref = pin.buildModelFromUrdf(str(UR5_URDF))
    data = ref.createData()
    rng = np.random.default_rng(2)
    for _ in range(5):
        q, qd, qdd = rng.uniform(-2, 2, (3, 6))
        assert ours.rnea(q, qd, qdd) == pytest.approx(np.array(pin.rnea(ref, data, q, qd, qdd)), abs=1e-9)
        B = np.array(pin.crba(ref, data, q))
        B = np.triu(B) + np.triu(B, 1).T
        assert ours.mass_matrix(q) == pytest.approx(B, abs=1e-9)
        assert ours.gravity(q) == pytest.approx(np.array(pin.computeGeneralizedGravity(ref, data, q)), abs=1e-9)
