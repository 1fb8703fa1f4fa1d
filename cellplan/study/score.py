"""Scoring one variant of a cell: the metrics of a study, or the reason the variant could not be scored."""

from __future__ import annotations

import hashlib
import math


VERSION = 2  # of the scoring: part of every cached result's key (2: IK branch kept, clearance and safety metrics)


# constraint: (the row value it is decided on, failed when, why when not measured, why when failed)
DECIDES = {
    "all_reachable": ("unreachable", lambda v: v > 0, "reach not measured", "{} task pose(s) unreachable"),
    "takt_met": ("takt_met", lambda v: not v, "no takt to meet (the cell states no cycle.takt) or no cycle time",
                 "the cycle misses its takt"),
    "collision_free": ("collision_free", lambda v: not v,
                       "collisions not certified (not checked, or bodies without enclosing geometry: CP316)",
                       "bodies touch over the cycle"),
    "safety_distances": ("safety_ok", lambda v: not v, "safety distances not checked",
                         "a light curtain or mat is closer than its ISO 13855 distance"),
}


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
    from ..reach.cells import cell_reach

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
    safety = bool({"min_clearance", "safety_margin"} & set(metrics))
    res = None
    if safety or "cycle_time" in metrics or "takt_met" in metrics:
        from ..run import RunOptions, run_cell

        # the cell run `check` makes: the same cycle time (slow-downs included), collisions only when scored
        run = run_cell(cell, RunOptions(units=10, collision="certified" if safety else "off"))
        res = run.sim
    if safety:
        rep = run.safety
        col = rep.collision
        # proven only on geometry that encloses every moving body: with bodies it does not cover, not measured
        out["collision_free"] = col.free if not col.certified_except else None
        out["min_clearance"] = 0.0 if col.collisions else (min(c.lower_bound for c in col.clearance) * 1e3
                                                            if col.clearance else None)
        got = [d for d in rep.distances if d.actual is not None]
        out["safety_ok"] = len(got) == len(rep.distances) and all(d.actual >= d.required for d in got)
        out["safety_margin"] = min((d.actual - d.required) * 1e3 for d in got) if got else None
    if res is not None:
        out["cycle_time"] = res.cycle_time
        out["takt_met"] = res.takt_met
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in out.items()
            if k in metrics or k in {key for key, *_ in DECIDES.values()}}


def feasible(row: dict, constraints) -> tuple[bool, str]:
    """(feasible, why not) of a scored row."""
    if "reason" in row:
        return False, row["reason"]
    for c in constraints:  # what was not measured is never feasible
        key, fails, unmeasured, failed = DECIDES[c]
        value = row.get(key)
        if value is None:
            return False, unmeasured
        if fails(value):
            return False, failed.format(value)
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
