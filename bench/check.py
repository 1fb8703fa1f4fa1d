"""`cellplan check cells/` on every example cell (the ones cells/.cellplanignore keeps), with one and two jobs.

    python bench/check.py

There is no cache shared between runs yet, so the cold and the warm run take the same time.
"""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(jobs: int) -> float:
    t = time.perf_counter()
    subprocess.run(["cellplan", "check", str(ROOT / "cells"), "--jobs", str(jobs)], capture_output=True)
    return time.perf_counter() - t


def main():
    one = min(run(1) for _ in range(2))
    two = min(run(2) for _ in range(2))
    print(f"cellplan check cells/: {one:.1f} s with --jobs 1, {two:.1f} s with --jobs 2 (speed-up {one / two:.2f}x)")


if __name__ == "__main__":
    main()
