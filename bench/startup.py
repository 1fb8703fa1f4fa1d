"""Start-up cost of the CLI: `cellplan --help` and `cellplan validate` on each example cell.

    python bench/startup.py [--runs 10]

Best of N whole-process wall times, next to the bare interpreter (`python -c pass`)
run the same way. Target (issue 2): validating one example cell <= 0.3 s.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def best(cmd, runs):
    b = float("inf")
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run(cmd, capture_output=True, cwd=ROOT)
        b = min(b, time.perf_counter() - t)
    return b


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10)
    args = ap.parse_args(argv)
    py = [sys.executable]
    base = best(py + ["-c", "pass"], args.runs)
    rows = [("python -c pass", base)]
    rows.append(("cellplan --help", best(py + ["-m", "cellplan.cli", "--help"], args.runs)))
    for cell in sorted((ROOT / "cells").glob("*.yaml")):
        rows.append((f"cellplan validate {cell.name}",
                     best(py + ["-m", "cellplan.cli", "validate", str(cell)], args.runs)))
    width = max(len(r[0]) for r in rows)
    print(f"{'command':<{width}}  {'best s':>7}  {'x python':>8}")
    for name, t in rows:
        print(f"{name:<{width}}  {t:>7.3f}  {t / base:>8.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
