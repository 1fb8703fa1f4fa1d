"""Layout-study figures: 1,000 base placements of the two-arm example scored by reach, on 1 and 2 local
workers and on a Dask LocalCluster of 1 and 2 workers (same process, same variants, no cache).

    python bench/sweep.py [--n 1000]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    args = ap.parse_args(argv)
    from cellplan.model.study import load_study
    from cellplan.study.run import run

    side = int(round(args.n ** 0.5))
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "study.yaml"
        step_x, step_y = 600 / max(side - 1, 1), 600 / max(args.n // side - 1, 1)
        p.write_text(f"""study:
  cell: {ROOT / 'cells' / 'dual_arm_conveyor.yaml'}
  vary:
    robots.left.base.xyz[0]: {{from: -900, to: -300, step: {step_x}}}
    robots.left.base.xyz[1]: {{from: 200, to: 800, step: {step_y}}}
  metrics: [reachable, worst_joint_margin, worst_manipulability]
""")
        study, cell = load_study(str(p))
        times = {}
        for label, kw in (("local, 1 worker", dict(n_jobs=1)), ("local, 2 workers", dict(n_jobs=2))):
            t = time.perf_counter()
            rows = run(study, cell, use_cache=False, **kw)
            times[label] = time.perf_counter() - t
            print(f"{label:<22} {len(rows)} variants in {times[label]:6.1f} s ({times[label] / len(rows) * 1e3:.1f} ms each)")
        try:
            from distributed import LocalCluster
        except ImportError:
            print("dask.distributed does not import: pip install 'dask[distributed]'")
            return 0
        for workers in (1, 2):
            with LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None, host="127.0.0.1") as c:
                t = time.perf_counter()
                rows = run(study, cell, scheduler=c.scheduler_address, use_cache=False)
                dt = time.perf_counter() - t
            times[f"dask {workers}"] = dt
            print(f"{'dask, ' + str(workers) + ' worker(s)':<22} {len(rows)} variants in {dt:6.1f} s "
                  f"({dt / len(rows) * 1e3:.1f} ms each)")
        print(f"speed-up 1 -> 2 workers: local {times['local, 1 worker'] / times['local, 2 workers']:.2f}x, "
              f"dask {times['dask 1'] / times['dask 2']:.2f}x; dask overhead per variant against the local pool "
              f"(2 workers): {(times['dask 2'] - times['local, 2 workers']) / len(rows) * 1e3:+.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
