"""`cellplan check cells/` on every example cell (the ones cells/.cellplanignore keeps): cold (an empty
disk cache: workspace models and mesh pieces built) and warm (the same cache again), with one and two jobs.

    python bench/check.py

The ratio asked for is the speed-up of two jobs over one on the same warm cache, in the same process tree.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(jobs: int, cache: str) -> float:
    t = time.perf_counter()
    r = subprocess.run(["cellplan", "check", str(ROOT / "cells"), "--jobs", str(jobs)], capture_output=True,
                       env={**os.environ, "CELLPLAN_CACHE_DIR": cache})
    if r.returncode != 0:
        raise SystemExit(f"cellplan check cells/ exited {r.returncode}:\n{r.stdout.decode()[-2000:]}")
    return time.perf_counter() - t


def main():
    with tempfile.TemporaryDirectory() as d:
        cold = run(2, d)
        warm1 = min(run(1, d) for _ in range(2))
        warm2 = min(run(2, d) for _ in range(2))
    print(f"cellplan check cells/: cold {cold:.1f} s (--jobs 2, empty cache); warm {warm1:.1f} s with --jobs 1, "
          f"{warm2:.1f} s with --jobs 2 (speed-up {warm1 / warm2:.2f}x)")


if __name__ == "__main__":
    main()
