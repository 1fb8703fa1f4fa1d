"""Seeded synthetic tracker data with known barycentres and spreads (ISO 9283 tests and example files)."""

from __future__ import annotations

import json
import math

import numpy as np

OFFSET_MM = np.array([0.05, -0.02, 0.03])  # barycentre - command
SIGMA_MM = 0.008  # per-axis spread
OFFSET_DEG = np.array([0.01, -0.005, 0.002])
SIGMA_DEG = 0.002
DRIFT_MM = np.array([0.02, 0.0, -0.01])  # over 8 h, linear


def make(plan: dict, seed: int = 7, cycles: int = 30, drift_hours: float = 8.0, drift_step_s: float = 10.0,
         decimal_comma: bool = False) -> str:
    rng = np.random.default_rng(seed)
    poses = {k: (np.array(v["xyz_mm"]), np.array(v["rpy_deg"])) for k, v in plan["poses"].items()}
    rows = []

    def add(test, pose, cycle, t, xyz, abc):
        rows.append([test, pose, cycle, f"{t:.3f}"] + [f"{v:.6f}" for v in xyz] + [f"{v:.6f}" for v in abc])

    for c in range(1, cycles + 1):
        for name in ("P5", "P4", "P3", "P2", "P1"):
            xyz, abc = poses[name]
            add("pose", name, c, 0.0, xyz + OFFSET_MM + rng.normal(0, SIGMA_MM, 3),
                abc + OFFSET_DEG + rng.normal(0, SIGMA_DEG, 3))
    for c in range(1, cycles + 1):
        for name in ("P2", "P4"):
            xyz, abc = poses[name]
            add("distance", name, c, 0.0, xyz + OFFSET_MM + rng.normal(0, SIGMA_MM, 3), abc + OFFSET_DEG)
    for c in range(1, 4):
        for name in ("P1", "P2", "P3", "P4", "P5"):
            xyz, abc = poses[name]
            for t in np.arange(0.0, 1.0, 0.01):
                # damped oscillation along x: 0.3 mm at the signal, 8 Hz, decay 6/s
                dev = 0.3 * math.exp(-6 * t) * math.cos(2 * math.pi * 8 * t)
                add("stabilization", name, c, t, xyz + OFFSET_MM + [dev, 0, 0] + rng.normal(0, 0.001, 3), abc)
    n = int(drift_hours * 3600 / drift_step_s) + 1
    xyz, abc = poses["P4"]
    for k in range(n):
        t = k * drift_step_s
        add("drift", "P4", k + 1, t, xyz + OFFSET_MM + DRIFT_MM * t / (drift_hours * 3600) + rng.normal(0, SIGMA_MM, 3),
            abc + OFFSET_DEG + rng.normal(0, SIGMA_DEG, 3))
    sep = ";" if decimal_comma else ","
    head = sep.join(["test", "pose", "cycle", "t_s", "x_mm", "y_mm", "z_mm", "a_deg", "b_deg", "c_deg"])
    body = [sep.join(str(c).replace(".", ",") if decimal_comma else str(c) for c in r) for r in rows]
    return "\n".join([head] + body) + "\n"


if __name__ == "__main__":  # regenerate the example data: python tests/iso_synth.py cells/iso9283
    import sys
    from pathlib import Path

    folder = Path(sys.argv[1])
    plan = json.loads((folder / "plan.json").read_text())
    (folder / "measurements.csv").write_text(make(plan))
