"""The numeric IK path (issue 15): redundant and general arms, solved within the limits, verdicts with evidence."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cellplan import kinematics as K
from cellplan.kinematics import ik

from .conftest import ROBOTS, needs_shared

PANDA = ROBOTS / "example-robot-data/robots/panda_description/urdf/panda.urdf"
UR5 = ROBOTS / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"


def _chain(path, tip):
    from cellplan.kinematics.urdf import chain_from_urdf
    from cellplan.model.urdf import root_link

    return chain_from_urdf(str(path), root_link(str(path)), tip)


@pytest.fixture
def numeric_only(monkeypatch):
    monkeypatch.setattr(ik, "analytic_solver", lambda chain: None)


def _fk_made(chain, n, seed=42):
    rng = np.random.default_rng(seed)
    q = chain.lower + (chain.upper - chain.lower) * rng.random((n, chain.dof))
    return q, K.fk(chain, q)


@needs_shared
@pytest.mark.parametrize("path,tip", [(PANDA, "panda_link8"), (UR5, "tool0")], ids=["panda", "ur5-numeric"])
def test_fk_of_ik_on_1000_fk_made_poses(numeric_only, path, tip):
    chain = _chain(path, tip)
    _, T = _fk_made(chain, 1000)
    b = ik.solve_arrays(chain, T, first_only=True)
    assert b.method == "numeric" and b.success.mean() >= 0.999
    for i in np.nonzero(b.success)[0][:200]:  # every solution checked by FK, within the limits
        k = int(np.argmax(b.valid[i]))
        H = K.fk(chain, b.q[i, k])
        assert np.linalg.norm(H[:3, 3] - T[i, :3, 3]) <= 1e-5
        assert chain.within_limits(b.q[i, k][None])[0]


@needs_shared
def test_redundant_arm_gets_several_solutions_and_they_are_deterministic(numeric_only):
    chain = _chain(PANDA, "panda_link8")
    _, T = _fk_made(chain, 50, seed=3)
    a = ik.solve(chain, T)
    b = ik.solve(chain, T)
    assert all(len(x.solutions) == len(y.solutions) and all(np.array_equal(s.joints, t.joints) for s, t in
                                                             zip(x.solutions, y.solutions)) for x, y in zip(a, b))
    assert np.mean([len(r.solutions) for r in a]) >= 1.5  # different starts, different arm configurations


@needs_shared
def test_solutions_near_the_limits_and_the_boundary(numeric_only):
    """The kinds that failed: the only solutions with a joint within a few degrees of its limit; a stretched arm."""
    chain = _chain(PANDA, "panda_link8")
    rng = np.random.default_rng(7)
    q = chain.lower + (chain.upper - chain.lower) * rng.random((40, chain.dof))
    q[:20, 3] = chain.lower[3] + np.radians(rng.uniform(0.1, 3.0, 20))  # joint 4 just inside its lower limit
    q[20:, 5] = chain.lower[5] + math.radians(0.5)  # joint 6 at -0.5° of its -1° limit
    q[30:, 1:4] = [0.0, 0.0, chain.upper[3]]  # stretched: near the workspace boundary
    b = ik.solve_arrays(chain, K.fk(chain, q), first_only=True)
    assert b.success.all()


@needs_shared
def test_a_failed_search_is_not_called_unreachable(numeric_only, monkeypatch):
    from cellplan.kinematics import RobotKinematics
    from cellplan.reach.verdicts import RobotReach, Verdict

    chain = _chain(PANDA, "panda_link8")
    q, T = _fk_made(chain, 6, seed=11)
    crippled = ik.numeric_solve

    def one_step(*a, **k):  # a search crippled on purpose: one iteration cannot converge
        k["iterations"] = 1
        return crippled(*a, **k)

    monkeypatch.setattr(ik, "STAGES", ((1, 1),))
    monkeypatch.setattr(ik, "numeric_solve", one_step)
    rr = RobotReach(RobotKinematics("panda", chain))
    checks = rr.check(T)
    failed = [c for c in checks if not c.solutions]
    assert failed
    for c in failed:
        assert c.verdict == Verdict.SEARCH_FAILED and c.severity == "warning", (c.verdict, c.reason)
        assert "numeric search (1 starts)" in c.reason and "off by 0.0°" not in c.reason
        assert "joint  limits ()" not in c.reason
    T_far = T[:1].copy()
    T_far[0, 0, 3] += 5.0
    far = rr.check(T_far)
    assert far[0].verdict == Verdict.UNREACHABLE and "reach" in far[0].reason  # beyond the reach bound: evidence


@needs_shared
def test_the_panda_reach_bound_uses_its_joint_limits():
    """The Panda's elbow (joint 4: -176° to -4°) never straightens, so the stretched arm (986 mm from the shoulder)
    is no bound to judge by: the proven bound within the limits lies between what 200,000 seeded FK samples reach
    and the stretched length, and a pose between it and the stretched length is unreachable (evidence), not a
    failed search."""
    from cellplan.kinematics.robot import RobotKinematics
    from cellplan.reach.bounds import proven_reach
    from cellplan.reach.verdicts import RobotReach, Verdict

    chain = _chain(PANDA, "panda_link8")
    rr = RobotReach(RobotKinematics("panda", chain))
    q = np.random.default_rng(0).uniform(chain.lower, chain.upper, (200_000, chain.dof))
    sampled = float(np.linalg.norm(K.fk(chain, q)[:, :3, 3] - rr.shoulder, axis=1).max())
    stretched = proven_reach(chain, rr.shoulder)
    assert sampled <= rr.proven_reach < stretched - 0.05
    T = np.eye(4)
    T[:3, 3] = rr.shoulder + np.array([1.0, 0.0, 0.0]) * (rr.proven_reach + stretched) / 2
    c = rr.check(T[None])[0]
    assert c.verdict == Verdict.UNREACHABLE and "beyond the arm's proven reach" in c.reason


# --------------------------------------------------------------------------- #
# the structure-of-arrays damped least squares (cellplan.kinematics.dls) and the seed table


def test_batched_cholesky_solves_like_lapack():
    from cellplan.kinematics import dls

    rng = np.random.default_rng(7)
    J = rng.normal(size=(500, 6, 7))
    A = J @ np.swapaxes(J, 1, 2) + 1e-6 * np.eye(6)  # symmetric positive definite, some badly conditioned
    b = rng.normal(size=(500, 6))
    x = np.array(dls.spd_solve([[A[:, i, j] for j in range(6)] for i in range(6)], list(b.T))).T
    ref = np.linalg.solve(A, b[..., None])[..., 0]  # numpy's LAPACK, the outside reference
    assert np.allclose(x, ref, rtol=1e-8, atol=1e-10)


@needs_shared
def test_soa_error_and_jacobian_match_finite_differences_of_fk():
    from cellplan.kinematics import dls

    chain = _chain(PANDA, "panda_link8")
    rng = np.random.default_rng(11)
    q = chain.lower + (chain.upper - chain.lower) * rng.random((20, chain.dof))
    T = K.fk(chain, chain.lower + (chain.upper - chain.lower) * rng.random((20, chain.dof)))
    TR, Tp = np.ascontiguousarray(T[:, :3, :3].transpose(1, 2, 0)), np.ascontiguousarray(T[:, :3, 3].T)
    e, norm, J = dls.evaluate(chain, q.T.copy(), TR, Tp, np.ones(6))
    H = K.fk(chain, q)
    assert np.allclose(e[:3].T, T[:, :3, 3] - H[:, :3, 3], atol=1e-12)  # position part by hand
    for i in range(20):  # the rotation part: the rotation vector of T·Hᵀ (scipy's, an outside reference)
        from scipy.spatial.transform import Rotation

        rv = Rotation.from_matrix(T[i, :3, :3] @ H[i, :3, :3].T).as_rotvec()
        assert np.allclose(e[3:, i], rv, atol=1e-9)
    assert np.allclose(norm, np.linalg.norm(e, axis=0))
    h = 1e-6  # the Jacobian: position columns are d(flange position)/dq, rotation columns the joint axes
    for j in range(chain.dof):
        dq = np.zeros(chain.dof)
        dq[j] = h
        Hp, Hm = K.fk(chain, q + dq), K.fk(chain, q - dq)
        assert np.allclose(J[:3, j].T, (Hp[:, :3, 3] - Hm[:, :3, 3]) / (2 * h), atol=1e-7)
        dR = np.einsum("nij,nkj->nik", Hp[:, :3, :3], Hm[:, :3, :3])  # R(q+h) R(q-h)ᵀ ≈ exp(2h [ω]×)
        w = np.stack([dR[:, 2, 1] - dR[:, 1, 2], dR[:, 0, 2] - dR[:, 2, 0], dR[:, 1, 0] - dR[:, 0, 1]], 1) / (4 * h)
        assert np.allclose(J[3:, j].T, w, atol=1e-7)


def test_rotation_error_near_a_half_turn_is_the_rotation_vector():
    from scipy.spatial.transform import Rotation

    from cellplan.kinematics import dls

    rv = np.array([[0.0, 0.0, np.pi - 1e-5], [np.pi - 1e-4, 0, 0], [0.3, -0.2, 0.1], [1e-10, 0, 0]])
    R = Rotation.from_rotvec(rv).as_matrix()
    got = np.array(dls.rotation_error([[R[:, i, j] for j in range(3)] for i in range(3)])).T
    assert np.allclose(got, rv, atol=1e-9)


@needs_shared
def test_seed_table_starts_at_the_table_pose_nearest_the_target():
    chain = _chain(PANDA, "panda_link8")
    w = (1, 1, 1, 0.3, 0.3, 0.3)
    probe = ik.table_starts(chain, K.fk(chain, np.zeros((1, chain.dof)) + chain.lower / 2), 1, w)  # builds it
    Q, _ = next(v for k, v in ik._TABLES.items() if k == (chain.geometry_key, w[3] / math.sqrt(2)))
    assert probe.shape == (1, 1, chain.dof)
    pick = Q[[5, 900, 4000]]
    T = K.fk(chain, pick)  # a table entry's own pose: that entry is the nearest, at distance zero
    assert np.array_equal(ik.table_starts(chain, T, 1, w)[:, 0], pick)
    S = ik.table_starts(chain, T, 4, w)  # the k nearest, nearest first: poses no farther than any other entry
    d = [np.linalg.norm(K.fk(chain, S[:, k])[:, :3, 3] - T[:, :3, 3], axis=1) for k in range(4)]
    assert np.all(d[0] == 0) and np.all(np.array(d[1:]) > 0)


@needs_shared
def test_numeric_solve_finished_starts_keep_their_values(numeric_only):
    """The working set drops finished starts: what they return is what they converged to (FK-checked), and a
    start given a solution already is returned unchanged."""
    chain = _chain(PANDA, "panda_link8")
    q, T = _fk_made(chain, 40, seed=5)
    starts = q[:, None, :].copy()
    out, err = ik.numeric_solve(chain, T, seeds=6, starts=starts, iterations=60)
    assert out.shape == (40, 7, chain.dof) and np.array_equal(out[:, 0], q)  # converged at the start
    H = K.fk(chain, out.reshape(-1, chain.dof)).reshape(40, 7, 4, 4)
    ok = err <= 1e-10
    assert ok.mean() > 0.3
    assert np.all(np.linalg.norm(H[..., :3, 3] - T[:, None, :3, 3], axis=-1)[ok] < 1e-9)


@needs_shared
def test_progress_is_told_as_the_stages_end_and_changes_no_verdict(numeric_only):
    """check() tells its fraction as the numeric solver's stages and the later searches end (ik --poses shows it
    on stderr), rising to 1, and every verdict, joint vector and reason is that of a run without progress."""
    from cellplan.kinematics import RobotKinematics
    from cellplan.reach import verdicts as V

    chain = _chain(PANDA, "panda_link8")
    _, T = _fk_made(chain, 300, seed=8)
    T[::7, 0, 3] += 2.0  # some beyond reach
    T[1::9, :3, :3] = T[1::9, :3, :3] @ np.diag([1.0, -1.0, -1.0])  # some turned half a turn
    rr = V.RobotReach(RobotKinematics("panda", chain))
    seen = []
    told = rr.check(T, progress=seen.append)
    plain = rr.check(T)
    assert seen == sorted(seen) and seen[-1] == 1.0 and len(seen) >= 4 and set(seen) <= set(V.PHASES) | {1.0}
    assert [(c.name, c.verdict, c.reason) for c in told] == [(c.name, c.verdict, c.reason) for c in plain]
    assert all(np.array_equal(a.joints, b.joints) for a, b in zip(told, plain) if a.joints is not None)
