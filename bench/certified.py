"""The certified collision check against a sampled one, same process, same simulated cycle (#25):

* CPU seconds of `collision.cycle.certify_cycle` certified and with 10 ms samples (`mode="discrete"`, what
  sampled checkers do; it misses thin obstacles; each pair at all its samples at once, closed forms for
  spheres, capsules and boxes: collision/sampled.py) on the example cells, and their ratio (target: ≤ 2);
* distance queries per second: the certified check's (its distance evaluations over its CPU time, the
  sphere-decided ones included) against fcl's own loop (fcl.distance over the same cell's piece pairs,
  placed, in a plain Python loop);
* the certified check without the [C9] directed bound (collision.directed.ENABLED off: [C2] alone) beside it.

    python bench/certified.py [CELL ...]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
CELLS = [ROOT / "cells" / "dual_arm_conveyor.yaml", ROOT / "cells" / "machine_tending.yaml",
         ROOT / "bench" / "cells" / "machine_tending.yaml"]


def cpu(f):
    t = time.process_time()
    out = f()
    return time.process_time() - t, out


def fcl_loop(cell, res, n: int = 20000) -> float:
    """fcl.distance calls per second over the robot-versus-environment piece pairs of ``cell``, placed at the
    cycle's start (a plain loop: fcl's own speed, no bounds, no culling)."""
    import fcl
    import numpy as np

    from cellplan.collision.bodies import environment, robot_bodies
    from cellplan.sim.track import robot_tracks

    tracks = robot_tracks(res)
    pieces = []
    for name, tr in tracks.items():
        rb = robot_bodies(cell, cell.robot(name))
        frames = rb.frames(tr.q(0.0))[0]
        for b in rb.bodies:
            for p in b.pieces:
                p.place(frames[b.link])
                pieces.append(p.obj)
    env = []
    for b in environment(cell, []):
        for p in b.pieces:
            p.place(np.eye(4))
            env.append(p.obj)
    pairs = [(a, b) for a in pieces for b in env]
    req = fcl.DistanceRequest(enable_nearest_points=True)
    t = time.process_time()
    for k in range(n):
        a, b = pairs[k % len(pairs)]
        fcl.distance(a, b, req, fcl.DistanceResult())
    return n / (time.process_time() - t)


def main():
    from cellplan.model import load_cell
    from cellplan.collision.cycle import certify_cycle
    from cellplan.sim.simulate import simulate

    for path in [Path(p) for p in sys.argv[1:]] or CELLS:
        cell = load_cell(path).cell
        res = simulate(cell)
        certify_cycle(cell, res, "certified")  # warm: convex pieces, imports
        tc, rep = cpu(lambda: certify_cycle(cell, res, "certified"))
        td, _ = cpu(lambda: certify_cycle(cell, res, "discrete", 0.01))
        qps = rep.evaluations / tc
        from cellplan.collision import directed

        directed.ENABLED = False  # the check with [C2]'s bound alone, as before [C9] (collision/directed.py)
        try:
            t2, rep2 = cpu(lambda: certify_cycle(cell, res, "certified"))
        finally:
            directed.ENABLED = True
        print(f"{path.relative_to(ROOT)}: certified {tc:.2f} s CPU, sampled every 10 ms {td:.2f} s, ratio "
              f"{tc / td:.2f} (target ≤ 2); {rep.pairs} pairs, {rep.evaluations:,} distance evaluations, "
              f"{qps:,.0f} queries/s against fcl's own loop {fcl_loop(cell, res):,.0f}/s; without [C9] "
              f"{t2:.2f} s, {rep2.evaluations:,} evaluations")


if __name__ == "__main__":
    main()
