"""Workspace build time and memory, and `reach` throughput on a cached model.

    python bench/workspace.py [--resolution 0.01] [--poses 1000]

1. Builds the workspace model (reachable + dexterous, no cache) of the UR5
   (URDF, ../shared) and the UR10e template at the given resolution, each in a
   child process pinned to one thread, and reports wall time and peak memory.
   Target (issue 3): <= 30 s on one core and <= 2 GB at 10 mm.
2. Checks N task poses (`cellplan reach`'s library path: IK, verdicts, margins,
   boundary distance) against a cached model. Target: 1 000 poses <= 2 s.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
UR5 = ROOT.parent / "shared/data/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"

CHILD = r"""
import json, resource, sys, time
sys.path.insert(0, {root!r})
from cellplan.reach import workspace as W
from cellplan.reach import workspace_build as WB
from cellplan.cache import cached_workspace
from cellplan.model import parse_cell; from cellplan.kinematics import robot_chain
from cellplan.kinematics.urdf import chain_from_urdf; from cellplan.model.urdf import root_link
which = {which!r}
if which == "ur5":
    chain = chain_from_urdf({ur5!r}, root_link({ur5!r}), "tool0")
else:
    chain = robot_chain(parse_cell("robots:\n  - {{name: r, model: ur10e}}\n").cell.robots[0])
t = time.perf_counter()
ws = WB.build(chain, W.Settings(resolution={res}))
dt = time.perf_counter() - t
print(json.dumps({{"seconds": dt, "peak_gb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6,
                  "volume_m3": ws.volume, "dexterous_m3": ws.dexterous_volume(), "voxels": int(ws.reachable.size)}}))
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolution", type=float, default=0.01)
    ap.add_argument("--poses", type=int, default=1000)
    args = ap.parse_args(argv)
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    print(f"workspace at {args.resolution * 1e3:g} mm (one thread, no cache)")
    print(f"{'robot':<7} {'seconds':>8} {'peak GB':>8} {'reachable m3':>13} {'dexterous m3':>13} {'voxels':>10}")
    ok = True
    for which in ("ur5", "ur10e"):
        code = CHILD.format(root=str(ROOT), which=which, ur5=str(UR5), res=args.resolution)
        cmd = ["taskset", "-c", "0", sys.executable, "-c", code] if _has_taskset() else [sys.executable, "-c", code]
        out = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        ok &= r["seconds"] <= 30 and r["peak_gb"] <= 2
        print(f"{which:<7} {r['seconds']:>8.1f} {r['peak_gb']:>8.2f} {r['volume_m3']:>13.3f} {r['dexterous_m3']:>13.3f} "
              f"{r['voxels']:>10,}")

    import numpy as np

    from cellplan import kinematics as K
    from cellplan.cache import cached_workspace
    from cellplan.kinematics import robot_kinematics
    from cellplan.model import parse_cell
    from cellplan.reach import workspace as W
    from cellplan.reach.verdicts import RobotReach

    with tempfile.TemporaryDirectory() as cache:
        os.environ["CELLPLAN_CACHE_DIR"] = cache
        cell = parse_cell("robots:\n  - {name: r, model: ur10e}\n").cell
        kin = robot_kinematics(cell.robots[0], cell)
        rr = RobotReach(kin)
        cached_workspace(rr.chain, W.Settings(resolution=0.02))  # fill the cache
        rng = np.random.default_rng(1)
        q = rng.uniform(-np.pi, np.pi, (args.poses, 6))
        T = kin.tcp(q)
        T[: args.poses // 10, 0, 3] += 2.0  # a tenth unreachable: the explanations cost too
        t = time.perf_counter()
        ws, cached = cached_workspace(rr.chain, W.Settings(resolution=0.02))
        checks = rr.check(T, workspace=ws)
        dt = time.perf_counter() - t
    verdicts = {}
    for c in checks:
        verdicts[c.verdict] = verdicts.get(c.verdict, 0) + 1
    ok &= dt <= 2.0
    print(f"\nreach: {args.poses} poses of a UR10e with a cached 20 mm model: {dt:.2f} s "
          f"({args.poses / dt:,.0f} poses/s); verdicts {verdicts}")
    return 0 if ok else 1


def _has_taskset() -> bool:
    from shutil import which

    return which("taskset") is not None


if __name__ == "__main__":
    sys.exit(main())
