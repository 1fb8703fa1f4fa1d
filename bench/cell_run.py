"""Cell-run figures (#21, #25): CPU seconds of whole processes on the bench machine-tending cell (one UR10e, a
20-step program, belt, pallet, curtain, three zones, 50 units) and of `check` on the examples, plus how many poses
the motion plan solved against how many IK calls the steps would make one by one. The package is
byte-compiled first, as an installed wheel has it.

    python bench/cell_run.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from processes import cli_cpu, compiled

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
CELL = ROOT / "bench" / "cells" / "machine_tending.yaml"


def main():
    compiled()
    for label, args in [
        ("simulate machine_tending --collision off", ["simulate", CELL, "--collision", "off"]),
        ("simulate machine_tending (certified)", ["simulate", CELL]),
        ("check cells/dual_arm_conveyor.yaml", ["check", ROOT / "cells" / "dual_arm_conveyor.yaml"]),
        ("check cells/ --jobs 1", ["check", ROOT / "cells", "--jobs", "1"]),
    ]:
        cli_cpu(args)  # warm the disk cache (workspace models, convex pieces)
        print(f"{label}: {min(cli_cpu(args)[0] for _ in range(2)):.2f} s CPU (best of 2)")

    from cellplan.model import load_cell
    from cellplan.run import RunOptions, run_cell

    run = run_cell(load_cell(CELL).cell, RunOptions(collision="off"))
    steps = sum(1 for p in run.sim.programs.values() for s in p if s.move is not None)
    print(f"motion plan: {run.plan.solved} poses solved (batched) for {steps} move steps in "
          f"{run.simulations} simulations ({run.slow_rounds} slow-down rounds)")


if __name__ == "__main__":
    main()
