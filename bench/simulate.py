"""Simulation figures: `simulate` of the two-arm example for 20 units (whole process), and PTP profile
throughput of cellplan's batched [P1] trapezoids against ruckig on the same moves, in the same process.

    python bench/simulate.py
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main():
    cell = ROOT / "cells" / "dual_arm_conveyor.yaml"
    cmd = [sys.executable, "-m", "cellplan.cli", "simulate", str(cell), "--units", "20", "--json"]
    best = min(_timed(cmd) for _ in range(5))
    print(f"cellplan simulate dual_arm_conveyor.yaml --units 20 (whole process, best of 5): {best:.3f} s")
    # the same run with the blend corners' certification ([C7], [C8]: #39's corner paths) left out, alternating
    # with the whole one: what the rest of the pipeline costs (the figure the refactorings of #38 are held to)
    bare = [sys.executable, "-c", "import cellplan.collision.blends as b; "
            "b.certify_blends = lambda *a, **k: b.BlendResult(); from cellplan.cli import main; main()",
            "simulate", str(cell), "--units", "20", "--json"]
    full, without = 9e9, 9e9
    for _ in range(5):
        full = min(full, _timed(cmd))
        without = min(without, _timed(bare))
    print(f"  the same without certifying the blend corners: {without:.3f} s; the corners add {full - without:.3f} s "
          f"(alternating, best of 5)")

    from cellplan.sim.motion import ptp_jerk_limited, trapezoid_time

    rng = np.random.default_rng(0)
    n, N = 6, 20000
    q0, q1 = rng.uniform(-3, 3, (N, n)), rng.uniform(-3, 3, (N, n))
    v, a = np.full(n, 2.0), np.full(n, 8.0)
    t = time.perf_counter()
    T = trapezoid_time(q1 - q0, v, a).max(axis=1)  # batched: every move's synchronised duration
    ours = time.perf_counter() - t
    M = 2000
    t = time.perf_counter()
    Tr = [ptp_jerk_limited(q0[i], q1[i], v, a, np.full(n, 1e9))[0] for i in range(M)]
    theirs = (time.perf_counter() - t) / M * N
    err = np.max(np.abs(np.array(Tr) - T[:M]))
    print(f"PTP durations, 6 joints: cellplan {N / ours:,.0f} moves/s, ruckig {N / theirs:,.0f} moves/s "
          f"(ratio {theirs / ours:.0f}x); max |ΔT| vs ruckig with jerk 1e9: {err * 1e3:.3f} ms")


def _timed(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
