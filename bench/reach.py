"""Reach and IK at batch speed (#25): CPU seconds of whole `cellplan` processes on a 7-axis arm (Franka Panda,
its URDF from ../shared/data/robots): `reach --no-workspace` of 262 poses, `ik --poses` of 10,000 poses
(both with --json), and how many of the reach verdicts are each word. The package is byte-compiled first,
as an installed wheel has it.

    python bench/reach.py [--keep DIR]

Poses: seeded; FK of joint values inside the limits (reachable by construction), and points uniformly
in a box 2.4 m wide (many beyond the arm's 1.19 m reach bound). `ik` runs on a half-random set and on an
all-reachable one (the random poses that no bound rules out cost the full numeric search each).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from collections import Counter
from pathlib import Path

import numpy as np
from processes import cli_cpu, compiled

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
URDF = ROOT.parent / "shared" / "data" / "robots" / "example-robot-data" / "robots" / "panda_description" / "urdf" / "panda.urdf"

CELL = """cell: {{name: panda-reach}}
robots:
  - name: panda
    kinematics:
      urdf: {{file: {urdf}, base_link: panda_link0, tip_link: panda_link8, package_dirs: [{pkg}]}}
targets:
{targets}
"""


def poses(n: int, seed: int, reachable: float = 0.5) -> np.ndarray:
    """(n, 6): x, y, z (mm), roll, pitch, yaw (deg): a fraction ``reachable`` FK of in-limit joints, the rest
    random points and orientations."""
    from cellplan import transforms as tf
    from cellplan.kinematics import chain as K
    from cellplan.kinematics.urdf import chain_from_urdf

    ch = chain_from_urdf(URDF, "panda_link0", "panda_link8")
    rng = np.random.default_rng(seed)
    k = int(n * reachable)
    q = rng.uniform(ch.lower, ch.upper, (k, ch.dof))
    H = K.fk(ch, q)
    out = [np.r_[h[:3, 3] * 1e3, np.degrees(tf.matrix_to_rpy(h[:3, :3]))] for h in H]
    for _ in range(n - k):
        out.append(np.r_[rng.uniform([-1200, -1200, -300], [1200, 1200, 1500]), rng.uniform(-180, 180, 3)])
    return np.array(out)


def main():
    compiled()
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", help="write the cell and poses here")
    a = ap.parse_args()
    d = Path(a.keep or tempfile.mkdtemp())
    d.mkdir(parents=True, exist_ok=True)
    P = poses(262, 1)
    targets = "\n".join(f"  - {{name: t{i + 1}, xyz: [{p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}], "
                        f"rpy: [{p[3]:.4f}, {p[4]:.4f}, {p[5]:.4f}]}}" for i, p in enumerate(P))
    cell = d / "panda.yaml"
    cell.write_text(CELL.format(urdf=URDF, pkg=URDF.parents[4], targets=targets))
    Q = poses(10000, 2)
    csv = d / "poses.csv"
    csv.write_text("name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n" + "".join(
        f"p{i + 1}," + ",".join(f"{v:.4f}" for v in p) + "\n" for i, p in enumerate(Q)))
    t, p = cli_cpu(["reach", cell, "--no-workspace", "--json"])
    words = Counter(c["verdict"] for r in json.loads(p.stdout)["robots"] for c in r["targets"]) if p.stdout else {}
    print(f"reach --no-workspace, 262 poses: {t:.2f} s CPU (exit {p.returncode}); verdicts {dict(words)}")
    t, p = cli_cpu(["ik", cell, "--poses", csv, "--json"])
    print(f"ik --poses, 10,000 poses (half random): {t:.2f} s CPU (exit {p.returncode}, "
          f"{len(p.stdout) / 1e6:.1f} MB of JSON)")
    R = poses(10000, 3, reachable=1.0)
    csv = d / "reachable.csv"
    csv.write_text("name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n" + "".join(
        f"p{i + 1}," + ",".join(f"{v:.4f}" for v in p) + "\n" for i, p in enumerate(R)))
    t, p = cli_cpu(["ik", cell, "--poses", csv, "--json"])
    n_ok = sum(r["reachable"] for r in json.loads(p.stdout)["results"]) if p.stdout else 0
    print(f"ik --poses, 10,000 reachable poses: {t:.2f} s CPU (exit {p.returncode}, {n_ok:,} reached)")


if __name__ == "__main__":
    main()
