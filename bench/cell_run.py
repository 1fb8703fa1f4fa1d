"""Cell-run figures (#21, #25): CPU seconds of whole processes on the bench machine-tending cell (one UR10e, a
20-step program, belt, pallet, curtain, three zones, 50 units) and of `check` on the examples, plus how many poses
the motion plan solved against how many IK calls the steps would make one by one. The package is
byte-compiled first, as an installed wheel has it.

    python bench/cell_run.py
"""

from __future__ import annotations

import resource
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
CELL = ROOT / "bench" / "cells" / "machine_tending.yaml"


def cpu(args) -> float:
    """CPU seconds (user + system) of one whole `cellplan` process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-m", "cellplan.cli", *map(str, args)], capture_output=True, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def compiled() -> None:
    """Byte-compile the package first, as an installed wheel has it (pip compiles on install): with
    PYTHONDONTWRITEBYTECODE set, as on this machine, every process would otherwise compile cellplan's
    modules again (about 0.4 s of CPU per process, which no user pays)."""
    import compileall

    compileall.compile_dir(str(ROOT / "cellplan"), quiet=1)


def main():
    compiled()
    for label, args in [
        ("simulate machine_tending --collision off", ["simulate", CELL, "--collision", "off"]),
        ("simulate machine_tending (certified)", ["simulate", CELL]),
        ("check cells/dual_arm_conveyor.yaml", ["check", ROOT / "cells" / "dual_arm_conveyor.yaml"]),
        ("check cells/ --jobs 1", ["check", ROOT / "cells", "--jobs", "1"]),
    ]:
        cpu(args)  # warm the disk cache (workspace models, convex pieces)
        print(f"{label}: {min(cpu(args) for _ in range(2)):.2f} s CPU (best of 2)")

    from cellplan.model import load_cell
    from cellplan.run import RunOptions, run_cell

    run = run_cell(load_cell(CELL).cell, RunOptions(collision="off"))
    steps = sum(1 for p in run.sim.programs.values() for s in p if s.move is not None)
    print(f"motion plan: {run.plan.solved} poses solved (batched) for {steps} move steps in "
          f"{run.simulations} simulations ({run.slow_rounds} slow-down rounds)")


if __name__ == "__main__":
    main()
