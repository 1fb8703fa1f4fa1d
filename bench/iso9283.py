"""`cellplan iso9283 evaluate` with the PDF on 5 poses x 30 cycles, distance, stabilisation and an 8 h
drift sampled every 10 s (the example data in cells/iso9283). Target (issue 5): <= 5 s.

    python bench/iso9283.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ISO = ROOT / "cells" / "iso9283"


def main():
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "cellplan.cli", "iso9283", "evaluate", str(ISO / "measurements.csv"),
               "--commands", str(ISO / "plan.json"), "--spec", str(ISO / "spec.yaml"), "--pdf", f"{tmp}/r.pdf"]
        best = float("inf")
        for _ in range(3):
            t = time.perf_counter()
            subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
            best = min(best, time.perf_counter() - t)
        rows = sum(1 for _ in open(ISO / "measurements.csv")) - 1
        size = Path(f"{tmp}/r.pdf").stat().st_size
    print(f"evaluate + PDF, {rows} measurement rows: {best:.2f} s (best of 3, whole process), PDF {size / 1e3:.0f} kB")
    return 0 if best <= 5.0 else 1


if __name__ == "__main__":
    sys.exit(main())
