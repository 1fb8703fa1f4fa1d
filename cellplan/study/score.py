"""Scoring one variant of a cell: the metrics of a study, or the reason the variant could not be scored."""

from __future__ import annotations

import hashlib
import math


VERSION = 3  # of the scoring: part of every cached result's key (2: IK branch kept, clearance and safety metrics;
#              3: boundary_margin is the oriented reach margin, #41)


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


def variant_key(cell_text: str, metrics, files: str = "") -> str:
    """The cache key of a variant: what its score depends on (``files``: the digest of the files its cell names,
    :class:`VariantKeys`)."""
    from .. import __version__

    h = hashlib.sha256(f"{VERSION}|{__version__}|{','.join(metrics)}|{files}|".encode() + cell_text.encode())
    return h.hexdigest()


class VariantKeys:
    """The cache keys of one study run's variants: the variant's cell text, the metrics and the contents of every
    file its cell names (:func:`cellplan.model.inputs.cell_inputs`: robot templates, URDFs and their meshes, meshes,
    each path resolved from the cell's folder), so a changed mesh or template scores the variant again.

    The files are found by loading the variant's cell; variants that differ from the base cell only by numbers
    where it has numbers name the same files, so that is done once per combination of their other values, and each
    file is hashed once per run. A variant whose cell does not load has no key (None): it is not cached.
    """

    def __init__(self, base: dict, cell_path: str, metrics):
        self.base, self.path, self.metrics = base, cell_path, tuple(metrics)
        self._digests: dict = {}
        self._sha: dict = {}

    def key(self, text: str, variant: dict) -> str | None:
        sig = self._signature(variant)
        digest = self._digests.get(sig)
        if digest is None:
            digest = self._files(text)
            if digest is None:
                return None
            self._digests[sig] = digest
        return variant_key(text, self.metrics, digest)

    def _signature(self, variant: dict) -> str:
        from ..model.study import get_path

        def number(v):
            return isinstance(v, (int, float)) and not isinstance(v, bool)

        keep = []
        for p, v in variant.items():
            try:
                old = get_path(self.base, p)
            except (KeyError, ValueError):
                old = None
            if not (number(v) and number(old)):
                keep.append((p, repr(v)))
        return repr(keep)

    def _files(self, text: str) -> str | None:
        from ..io import file_sha256
        from ..model import parse_cell
        from ..model.inputs import cell_inputs

        try:
            res = parse_cell(text, self.path)
            if res.cell is None or res.errors:
                return None
            files = [f for what, f in cell_inputs(res.cell, self.path) if what != "cell file"]
        except Exception:  # noqa: BLE001 - a variant that does not load is scored (to its reason), not cached
            return None
        parts = []
        for f in files:
            if f not in self._sha:
                try:
                    self._sha[f] = file_sha256(f)
                except OSError:
                    self._sha[f] = "not readable"
            parts.append(f"{f}\0{self._sha[f]}")
        return hashlib.sha256("\n".join(parts).encode()).hexdigest()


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
                                          branches=False, search=False):  # a pose not reached: its reason unread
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
                # the margin `requirements.boundary_margin` reads (check/cell.py): how far the pose moves with its
                # orientation before it is unreachable (reach.orient), else the position-only boundary distance
                margin = c.oriented_margin if c.oriented_margin is not None else c.boundary_distance
                if margin is not None:
                    bounds.append(margin * 1e3)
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
        got = [(d.actual, d.required) for d in rep.distances if d.actual is not None]  # (m, m) of those measured
        out["safety_ok"] = len(got) == len(rep.distances) and all(actual >= need for actual, need in got)
        out["safety_margin"] = min((actual - need) * 1e3 for actual, need in got) if got else None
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
    """Indices of the feasible rows on the Pareto front of the objectives ((metric, sense) with sense ±1), in row
    order. A row is on the front when no other is at least as good in every objective and better in one.

    O(n log n) for up to three objectives (docs/limits.md): rows with equal values share one point (none dominates
    another), the points are sorted lexicographically (whatever dominates a point comes before it) and swept: one
    running minimum for two objectives, a Fenwick tree of prefix minima for three. With four or more each point is
    compared with the front found so far (dominance is transitive): n times the front's size.
    """
    groups: dict[tuple, list[int]] = {}
    for i, r in enumerate(rows):
        if r.get("feasible") and all(r.get(m) is not None for m, _ in objectives):
            groups.setdefault(tuple(r[m] * s for m, s in objectives), []).append(i)
    # a NaN compares false both ways: never dominated and dominating none (as a pairwise comparison has it)
    nan = [p for p in groups if any(v != v for v in p)]
    points = sorted(p for p in groups if not any(v != v for v in p))
    front = [p for p, ok in zip(points, _undominated(points)) if ok] + nan
    return sorted(i for p in front for i in groups[p])


def _undominated(points: list[tuple]) -> list[bool]:
    """For distinct points in lexicographic order: whether no earlier point is <= it in every coordinate (an
    earlier distinct point <= in every coordinate dominates it; a later one never can)."""
    if not points:
        return []
    d = len(points[0])
    if d <= 1:
        return [k == 0 for k in range(len(points))]
    out = []
    if d == 2:  # an earlier point dominates (x, y) iff its y <= y: the running minimum of y decides
        low = None
        for _, y in points:
            out.append(low is None or y < low)
            low = y if low is None or y < low else low
        return out
    if d == 3:  # an earlier point dominates (x, y, z) iff one with y' <= y has z' <= z: a prefix minimum over y
        rank = {y: k + 1 for k, y in enumerate(sorted({p[1] for p in points}))}
        tree: list = [None] * (len(rank) + 1)  # Fenwick tree: the smallest z so far over ranges of y ranks
        for _, y, z in points:
            k, low = rank[y], None
            while k > 0:
                if tree[k] is not None and (low is None or tree[k] < low):
                    low = tree[k]
                k -= k & -k
            out.append(low is None or z < low)
            k = rank[y]
            while k < len(tree):
                if tree[k] is None or z < tree[k]:
                    tree[k] = z
                k += k & -k
        return out
    front: list[tuple] = []
    for p in points:
        ok = not any(all(a <= b for a, b in zip(q, p)) for q in front)
        out.append(ok)
        if ok:
            front.append(p)
    return out
