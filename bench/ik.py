"""Inverse kinematics: success rate and throughput against a peer, same arm, same process.

    python bench/ik.py [--n 10000] [--peer-n 2000]

For the UR5 and the IRB 2400 of ../shared/data/robots (URDF): N random joint
vectors within the limits, their FK poses as targets (every one reachable).
cellplan solves all targets in one batch (every analytic solution per pose) and
counts a success when a solution within the limits reaches position <= 0.01 mm
and orientation <= 0.01°. The peer is roboticstoolbox-python's `ik_LM` (C++
Levenberg-Marquardt) on an ETS built from the same chain (checked equal by FK),
one call per pose, timed on `--peer-n` poses; if it does not import, a
pinocchio CLIK loop is used instead. Targets (issue 3): success >= 99.9 %
(TRAC-IK's published rate) and throughput >= the peer's.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
ROBOTS = ROOT.parent / "shared" / "data" / "robots"
ARMS = {
    "UR5": ROBOTS / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf",
    "IRB 2400": ROBOTS / "abb_irb2400_support/urdf/irb2400.urdf",
}
POS_TOL, ORI_TOL = 1e-5, math.radians(0.01)


def rtb_peer(chain):
    import roboticstoolbox as rtb
    from spatialmath import SE3

    ets = rtb.ETS()
    for i, jt in enumerate(chain.types):
        ets *= rtb.ET.SE3(SE3(chain.fixed[i], check=False))
        ets *= rtb.ET.Rz(qlim=[chain.lower[i], chain.upper[i]]) if jt == "R" else rtb.ET.tz()
    ets *= rtb.ET.SE3(SE3(chain.fixed[-1], check=False))

    def fk(q):
        return ets.eval(q)

    def solve(T, q0):
        sol = ets.ik_LM(T, q0=q0, tol=1e-12, ilimit=60, slimit=100, joint_limits=True)
        return sol.q, bool(sol.success)

    return "roboticstoolbox ik_LM", fk, solve


def pin_peer(path, chain):
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    fid = model.getFrameId("tool0")

    def fk(q):
        pin.framesForwardKinematics(model, data, q)
        return data.oMf[fid].homogeneous.copy()

    def solve(T, q0):
        target = pin.SE3(T[:3, :3], T[:3, 3])
        q = q0.copy()
        for _ in range(200):
            pin.framesForwardKinematics(model, data, q)
            err = pin.log(data.oMf[fid].actInv(target)).vector
            if np.linalg.norm(err) < 1e-10:
                return q, True
            J = pin.computeFrameJacobian(model, data, q, fid)
            q = pin.integrate(model, q, J.T @ np.linalg.solve(J @ J.T + 1e-8 * np.eye(6), err))
            q = np.clip(q, model.lowerPositionLimit, model.upperPositionLimit)
        return q, False

    return "pinocchio CLIK", fk, solve


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--peer-n", type=int, default=2_000)
    args = ap.parse_args(argv)

    from cellplan.kinematics import ik
    from cellplan import kinematics as K
    from cellplan.transforms import rotation_between
    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    print(f"{'arm':<9} {'solver':<26} {'poses':>6} {'success':>9} {'poses/s':>10} {'sol/pose':>9}")
    worst = 1.0
    for arm, path in ARMS.items():
        chain = chain_from_urdf(str(path), root_link(str(path)), "tool0")
        rng = np.random.default_rng(42)
        q = chain.lower + (chain.upper - chain.lower) * rng.random((args.n, chain.dof))
        T = K.fk(chain, q)
        ik.solve_arrays(chain, T[:10])  # warm up
        t = time.perf_counter()
        b = ik.solve_arrays(chain, T, POS_TOL, ORI_TOL)
        dt = time.perf_counter() - t
        ok = b.success
        worst = min(worst, ok.mean())
        print(f"{arm:<9} {'cellplan ' + b.method:<26} {args.n:>6} {100 * ok.mean():>8.2f}% {args.n / dt:>10,.0f} "
              f"{b.valid.sum(axis=1).mean():>9.2f}")
        try:
            name, fk, solve = rtb_peer(chain)
            np.testing.assert_allclose(fk(q[0]), T[0], atol=1e-9)
        except ImportError:
            name, fk, solve = pin_peer(path, chain)
        m = min(args.peer_n, args.n)
        q0 = np.zeros(chain.dof)
        t = time.perf_counter()
        succ = 0
        for i in range(m):
            qs, flag = solve(T[i], q0)
            H = fk(qs)
            if (flag and np.linalg.norm(H[:3, 3] - T[i, :3, 3]) <= POS_TOL
                    and rotation_between(H, T[i]) <= ORI_TOL):
                succ += 1
        dt = time.perf_counter() - t
        print(f"{arm:<9} {name:<26} {m:>6} {100 * succ / m:>8.2f}% {m / dt:>10,.0f} {1.0:>9.2f}")
    worst = min(worst, numeric_section(args.n, args.peer_n))
    return 0 if worst >= 0.999 else 1


NUMERIC = {
    "Panda": (ROBOTS / "example-robot-data/robots/panda_description/urdf/panda.urdf", "panda_link8"),
    "UR5 (numeric)": (ROBOTS / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf", "tool0"),
}


def tracik_peer(path, base, tip, chain):
    """pytracik (TRAC-IK's bindings) on the same URDF: Speed mode, 5 ms timeout, 1e-5 epsilon, the limits set."""
    import pytracik
    from scipy.spatial.transform import Rotation

    t = pytracik.TRAC_IK(base, tip, Path(path).read_text(), 0.005, 1e-5, pytracik.SolveType.Speed)
    pytracik.set_joint_limits(t, list(chain.lower), list(chain.upper))

    def solve(T, q0):
        x, y, z = T[:3, 3]
        qx, qy, qz, qw = Rotation.from_matrix(T[:3, :3]).as_quat()
        sol = pytracik.ik(t, q0, x, y, z, qx, qy, qz, qw)
        return np.asarray(sol[1:]), bool(sol[0] >= 0)

    return "pytracik (TRAC-IK)", solve


def numeric_section(n, peer_n) -> float:
    """Issue 15: the numeric path (the Panda, and the UR5 with its analytic solver off) against TRAC-IK."""
    from cellplan import kinematics as K
    from cellplan.kinematics import ik
    from cellplan.kinematics.urdf import chain_from_urdf
    from cellplan.model.urdf import root_link
    from cellplan.transforms import rotation_between

    print(f"\n{'arm':<14} {'solver':<26} {'poses':>6} {'success':>9} {'mean ms':>8} {'p99 ms':>8} {'batch ms/pose':>14}")
    worst = 1.0
    for arm, (path, tip) in NUMERIC.items():
        base = root_link(str(path))
        chain = chain_from_urdf(str(path), base, tip)
        rng = np.random.default_rng(42)
        q = chain.lower + (chain.upper - chain.lower) * rng.random((n, chain.dof))
        T = K.fk(chain, q)
        saved = ik.analytic_solver
        ik.analytic_solver = lambda c: None  # the numeric path for every arm
        try:
            t = time.perf_counter()
            b = ik.solve_arrays(chain, T, POS_TOL, ORI_TOL, first_only=True)
            batch = (time.perf_counter() - t) / n * 1e3
            m = min(peer_n, n)
            one = []
            for i in range(m):  # the latency of one pose at a time
                t = time.perf_counter()
                ik.solve_arrays(chain, T[i:i + 1], POS_TOL, ORI_TOL, first_only=True)
                one.append((time.perf_counter() - t) * 1e3)
        finally:
            ik.analytic_solver = saved
        worst = min(worst, b.success.mean())
        print(f"{arm:<14} {'cellplan staged DLS':<26} {n:>6} {100 * b.success.mean():>8.2f}% {np.mean(one):>8.3f} "
              f"{np.percentile(one, 99):>8.3f} {batch:>14.3f}")
        try:
            name, solve = tracik_peer(path, base, tip, chain)
        except ImportError:
            print(f"{arm:<14} (pytracik does not import: pip install pytracik)")
            continue
        times, succ = [], 0
        for i in range(m):
            t = time.perf_counter()
            qs, flag = solve(T[i], np.clip(np.zeros(chain.dof), chain.lower, chain.upper))
            times.append((time.perf_counter() - t) * 1e3)
            if flag:
                H = K.fk(chain, qs)
                succ += bool(np.linalg.norm(H[:3, 3] - T[i, :3, 3]) <= POS_TOL and rotation_between(H, T[i]) <= ORI_TOL)
        print(f"{arm:<14} {name:<26} {m:>6} {100 * succ / m:>8.2f}% {np.mean(times):>8.3f} "
              f"{np.percentile(times, 99):>8.3f} {'':>14}")
    return worst


if __name__ == "__main__":
    sys.exit(main())
