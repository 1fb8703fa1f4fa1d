"""Scoring one variant of a cell: the metrics of a study, or the reason the variant could not be scored."""

from __future__ import annotations

import hashlib
import math


VERSION = 1  # of the scoring: part of every cached result's key


def variant_key(cell_text: str, metrics) -> str:
    """The cache key of a variant: what its score depends on."""
    from .. import __version__

    h = hashlib.sha256(f"{VERSION}|{__version__}|{','.join(metrics)}|".encode() + cell_text.encode())
    return h.hexdigest()


def score(job: tuple) -> dict:
    """``job`` = (cell text, path it stands for, metrics): the metric values, or ``reason`` when not scorable.

    Never raises for a broken variant: it becomes a row with its reason.
    """
    text, path, metrics = job
    from ..errors import CellplanError

    try:
        from ..model import parse_cell

        res = parse_cell(text, path)
        if res.cell is None or res.errors:
            first = res.errors[0] if res.errors else None
            return {"reason": "invalid: " + (first.text().split(": ", 1)[-1] if first else "no cell")}
        return _metrics(res.cell, metrics)
    except CellplanError as exc:
        return {"reason": f"{type(exc).__name__}: {exc}"}
    except Exception as exc:  # noqa: BLE001 - a study must survive any variant
        return {"reason": f"internal error ({type(exc).__name__}: {exc})"}


def _metrics(cell, metrics) -> dict:
    from ..reach.verdicts import cell_reach

    out: dict = {}
    reach_metrics = {"reachable", "unreachable", "worst_joint_margin", "worst_manipulability", "boundary_margin"}
    if reach_metrics & set(metrics):
        n = bad = 0
        margins, manips, bounds = [], [], []

        def model(chain):
            from ..cache import cached_workspace
            from ..reach import workspace as W

            return cached_workspace(chain, W.Settings(resolution=0.02))[0]

        for _, rr, checks, _ in cell_reach(cell, workspace=model if "boundary_margin" in metrics else None,
                                          branches=False):
            n += len(checks)
            for c in checks:
                if c.severity == "error" or not c.solutions:  # unreachable, or no solution found: not reached
                    bad += 1
                    continue
                if c.joint_margin is not None:
                    j = c.joint_margin_joint
                    margins.append(math.degrees(c.joint_margin) if rr.chain.revolute[j] else c.joint_margin * 1e3)
                if c.manipulability is not None:
                    manips.append(c.manipulability)
                if c.boundary_distance is not None:
                    bounds.append(c.boundary_distance * 1e3)
        out["reachable"] = (n - bad) / n if n else None
        out["unreachable"] = bad
        out["worst_joint_margin"] = min(margins) if margins else None
        out["worst_manipulability"] = min(manips) if manips else None
        out["boundary_margin"] = min(bounds) if bounds else None
    if "cycle_time" in metrics or "takt_met" in metrics:
        from ..sim.simulate import simulate

        res = simulate(cell, units=10)
        out["cycle_time"] = res.cycle_time
        out["takt_met"] = res.takt_met
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in out.items()
            if k in metrics or k in ("unreachable", "takt_met")}


def feasible(row: dict, constraints) -> tuple[bool, str]:
    """(feasible, why not) of a scored row."""
    if "reason" in row:
        return False, row["reason"]
    for c in constraints:
        if c == "all_reachable" and row.get("unreachable", 0):
            return False, f"{row['unreachable']} task pose(s) unreachable"
        if c == "takt_met" and row.get("takt_met") is False:
            return False, "the cycle misses its takt"
    return True, ""


def pareto(rows: list[dict], objectives) -> list[int]:
    """Indices of the feasible rows on the Pareto front of the objectives ((metric, sense) with sense ±1)."""
    pts = [(i, [r[m] * s for m, s in objectives]) for i, r in enumerate(rows)
           if r.get("feasible") and all(r.get(m) is not None for m, _ in objectives)]
    front = []
    for i, p in pts:
        if not any(all(a <= b for a, b in zip(q, p)) and any(a < b for a, b in zip(q, p)) for _, q in pts):
            front.append(i)
    return front
