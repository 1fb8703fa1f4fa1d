"""Placed parts as bodies (#37): the certified check of a 3-layer palletizer with the stack's cartons as
collision bodies against the same check without them, CPU seconds in one process and their ratio (target: at most
1.2), of the check alone (`collision.cycle.certify_cycle` on one simulated cycle: the issue's figure; alternating,
best of 9, and the median of each round's ratio) and of the whole run (`run_cell`: simulation and zones, the same in
both, included; best of 3).

    python bench/placed.py [CELL]

CPU time on a shared 2-core VM drifts by 2x between runs, so the figure that holds still is the instructions of one
check under callgrind, with and without the placed parts (about 6 minutes each):

    valgrind --tool=callgrind --collect-atstart=no --toggle-collect=functools_reduce python SCRIPT

where SCRIPT loads the cell, simulates it, runs certify_cycle once (warm) and then once inside
``functools.reduce(lambda x, y: cycle.certify_cycle(cell, res), [0], None)`` (the collected call), with
``cycle.placed_parts = lambda *a, **k: []`` for the run without.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main():
    from cellplan.model import load_cell
    from cellplan.run import RunOptions, run_cell
    from cellplan.collision import cycle

    path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "cells" / "palletizer_interlocked.yaml"
    cell = load_cell(path).cell
    real = cycle.placed_parts
    out = {}
    for label, fn in (("with placed parts", real), ("without", lambda *a, **k: [])):
        cycle.placed_parts = fn
        try:
            run_cell(cell, RunOptions())  # warm: caches, convex pieces
            best, run = 9e9, None
            for _ in range(3):
                t = time.process_time()
                run = run_cell(cell, RunOptions())
                best = min(best, time.process_time() - t)
        finally:
            cycle.placed_parts = real
        out[label] = best
        col = run.safety.collision
        print(f"{path.name} {label}: {best:.2f} s CPU, {col.pairs} "
              f"pairs, {col.evaluations:,} distance evaluations")
    print(f"ratio of the whole runs {out['with placed parts'] / out['without']:.2f}")
    from cellplan.sim.simulate import simulate

    res = simulate(cell)
    alone: dict = {}
    pairs: list = []  # each round's ratio, with and without timed back to back
    variants = (("with placed parts", real), ("without", lambda *a, **k: []))
    for rnd in range(10):  # alternating, after a warm round: this machine's CPU time drifts between runs (2x seen)
        got = {}
        for label, fn in variants:
            cycle.placed_parts = fn
            try:
                t = time.process_time()
                cycle.certify_cycle(cell, res)
                got[label] = time.process_time() - t
            finally:
                cycle.placed_parts = real
        if rnd:
            for label, dt in got.items():
                alone[label] = min(alone.get(label, 9e9), dt)
            pairs.append(got["with placed parts"] / got["without"])
    for label, _ in variants:
        print(f"{path.name} certified check alone, {label}: {alone[label]:.2f} s CPU (best of 9)")
    print(f"ratio of the certified checks, round by round: median {statistics.median(pairs):.2f}, "
          f"{min(pairs):.2f} to {max(pairs):.2f}")
    print(f"ratio of the certified checks' best {alone['with placed parts'] / alone['without']:.2f} (target <= 1.2; "
          "the instructions of one check under callgrind are the steady figure: see this file's docstring)")


if __name__ == "__main__":
    main()
