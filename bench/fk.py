"""Batched forward kinematics throughput against pinocchio, same arm, same process.

    python bench/fk.py [--sizes 1e3,1e4,1e5,1e6] [--urdf PATH]

Loads the UR5 URDF of ../shared/data/robots into both cellplan (URDF -> canonical
chain) and pinocchio, draws N random joint vectors within limits, and times
cellplan's batched FK against calling pinocchio once per pose from Python
(framesForwardKinematics + reading the tool0 placement). Checks agreement to
1e-9 m. Target (issue 2): cellplan >= 5x pinocchio's per-pose loop for N >= 1e4.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DEFAULT_URDF = ROOT.parent / "shared/data/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"


def best_of(fn, repeat, budget_s=1.0):
    """Best time over at least ``repeat`` runs, more while the runs take under ``budget_s`` in all."""
    best = np.inf
    out = None
    spent = 0.0
    k = 0
    while k < repeat or (spent < budget_s and k < 50):
        t = time.perf_counter()
        out = fn()
        dt = time.perf_counter() - t
        best = min(best, dt)
        spent += dt
        k += 1
    return best, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
    ap.add_argument("--urdf", default=str(DEFAULT_URDF))
    ap.add_argument("--tip", default="tool0")
    args = ap.parse_args(argv)

    import pinocchio as pin

    from cellplan import kinematics as K
    from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link

    model = pin.buildModelFromUrdf(args.urdf)
    data = model.createData()
    fid = model.getFrameId(args.tip)
    # pinocchio's universe is the URDF root link; build cellplan's chain from the same link
    root = root_link(args.urdf)
    chain = chain_from_urdf(args.urdf, root, args.tip)
    assert chain.dof == model.nq, (chain.dof, model.nq)

    rng = np.random.default_rng(0)
    lo = np.maximum(chain.lower, -np.pi)
    hi = np.minimum(chain.upper, np.pi)
    print(f"arm: {Path(args.urdf).name} ({chain.dof} joints), tip {args.tip}; numpy {np.__version__}, "
          f"pinocchio {pin.__version__}")
    print(f"{'N':>9}  {'cellplan poses/s':>17}  {'pinocchio poses/s':>18}  {'ratio':>7}  {'max |dp| m':>11}  "
          f"{'max |dR|':>9}")
    for n in [int(float(s)) for s in args.sizes.split(",")]:
        q = lo + (hi - lo) * rng.random((n, chain.dof))
        t_cp, H = best_of(lambda: K.fk(chain, q), 3)
        n_pin = min(n, 200_000)  # the per-pose loop is timed on at most 2e5 poses

        def pin_loop():
            out = np.empty((n_pin, 4, 4))
            for i in range(n_pin):
                pin.framesForwardKinematics(model, data, q[i])
                out[i] = data.oMf[fid].homogeneous
            return out

        t_pin, Hp = best_of(pin_loop, 1, budget_s=0.5)
        rate_cp, rate_pin = n / t_cp, n_pin / t_pin
        dp = np.abs(H[:n_pin, :3, 3] - Hp[:, :3, 3]).max()
        dR = np.abs(H[:n_pin, :3, :3] - Hp[:, :3, :3]).max()
        print(f"{n:>9}  {rate_cp:>17,.0f}  {rate_pin:>18,.0f}  {rate_cp / rate_pin:>6.1f}x  {dp:>11.1e}  {dR:>9.1e}")
        if dp > 1e-9:
            print("  MISMATCH: cellplan and pinocchio disagree by more than 1e-9 m", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
