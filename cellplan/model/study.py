"""The study file format (`cellplan sweep`): a base cell, what varies, what is measured, what is best."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

METRICS = {
    "reachable": "fraction of the task poses every robot reaches (1 = all)",
    "unreachable": "number of task poses with an error verdict",
    "worst_joint_margin": "smallest joint margin over every reached pose (deg for revolute joints)",
    "worst_manipulability": "smallest manipulability over every reached pose",
    "boundary_margin": "smallest distance of a task point inside the workspace boundary (mm)",
    "cycle_time": "steady-state cycle time of the simulated cycle (s)",
    "min_clearance": "smallest proven distance between two checked bodies over the simulated cycle, certified "
                     "(mm; 0 when two touch)",
    "safety_margin": "smallest distance of a light curtain or mat beyond its ISO 13855 minimum over the cycle (mm)",
}
UNITS = {"worst_joint_margin": "deg", "boundary_margin": "mm", "cycle_time": "s", "min_clearance": "mm",
         "safety_margin": "mm"}  # of the metrics, for people (text and figures; JSON keeps the bare names)
CONSTRAINTS = {"all_reachable": "every task pose reachable", "takt_met": "the cycle holds cycle.takt",
               "collision_free": "no two bodies touch over the simulated cycle (certified check)",
               "safety_distances": "every light curtain and mat at least its ISO 13855 distance over the cycle"}
# the metric a constraint is decided on: scored with the variant even when the study does not list it
CONSTRAINT_METRIC = {"all_reachable": "unreachable", "takt_met": "cycle_time", "collision_free": "min_clearance",
                     "safety_distances": "safety_margin"}


class _M(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Search(_M):
    method: Literal["grid", "random", "lhs", "optimize"] = Field(
        "grid", description="full grid, seeded random, Latin hypercube, or scipy's differential evolution on the "
        "first objective (numeric ranges, values kept on their steps)")
    samples: int = Field(0, ge=0, le=100_000, description="variants drawn (random, lhs), or the evaluation "
                         "budget (optimize); at most 100,000")
    seed: int = Field(0, description="seed of random and lhs")


class Objective(_M):
    minimize: str | None = Field(None, description="a metric to minimise")
    maximize: str | None = Field(None, description="a metric to maximise")


class Study(_M):
    cell: str = Field(..., description="the base cell file, relative to the study file")
    vary: dict[str, list | dict] = Field(..., min_length=1, description="path -> values or {from, to, step}")
    linked: dict[str, str] = Field({}, description="path -> the varied path it moves with (by the same change)")
    metrics: tuple[str, ...] = Field(("reachable", "worst_joint_margin", "worst_manipulability"),
                                     description="what each variant is scored by")
    constraints: tuple[str, ...] = Field((), description="what a feasible variant must satisfy")
    objectives: tuple[Objective, ...] = Field((), description="best = the Pareto front of these")
    search: Search = Field(Search(), description="how the variants are chosen")

    @field_validator("metrics", "constraints")
    @classmethod
    def _known(cls, v, info):
        known = METRICS if info.field_name == "metrics" else CONSTRAINTS
        bad = [m for m in v if m not in known]
        if bad:
            raise ValueError(f"unknown {info.field_name[:-1]}(s) {', '.join(bad)}; {info.field_name}: "
                             f"{', '.join(known)}")
        return v


def load_study(path: str) -> tuple[Study, str]:
    """(study, the base cell's path): located errors (InputError) for a bad study file."""
    import os

    from pydantic import ValidationError

    from .. import yamlio
    from ..errors import Finding, InputError, Severity

    doc = yamlio.load(path)
    if doc.findings:
        raise InputError(f"{path}: the study file has errors", doc.findings)
    data = doc.data.get("study") if isinstance(doc.data, dict) and "study" in doc.data else doc.data
    loc0 = ("study",) if isinstance(doc.data, dict) and "study" in doc.data else ()
    if not isinstance(data, dict) or "vary" not in data:
        raise InputError(f"{path}:1:1: not a study file: a study names `cell:` and `vary:` (at the top, or in a "
                         "`study:` section); see docs/sweep.md")
    try:
        study = Study.model_validate(data)
    except ValidationError as exc:
        found = []
        for e in exc.errors(include_url=False):
            line, col = doc.locate(loc0 + tuple(e["loc"]))
            found.append(Finding(Severity.ERROR, "CP420", f"{'.'.join(map(str, e['loc'])) or 'study'}: {e['msg']}",
                                 path, line, col, yamlio.dotted(loc0 + tuple(e["loc"]))))
        raise InputError(f"{path}: {len(found)} problem(s) in the study", found) from None
    found = _vary_problems(study, doc, loc0, path)
    if found:
        raise InputError(f"{path}: {len(found)} problem(s) in the study", found)
    for o in study.objectives:
        name = o.minimize or o.maximize
        if (o.minimize is None) == (o.maximize is None) or name not in METRICS:
            line, col = doc.locate(loc0 + ("objectives",))
            raise InputError(f"{path}:{line}:{col}: an objective is `minimize: METRIC` or `maximize: METRIC` "
                             f"(metrics: {', '.join(METRICS)})")
        if name not in study.metrics:
            study = study.model_copy(update={"metrics": study.metrics + (name,)})
    for c in study.constraints:
        if CONSTRAINT_METRIC[c] not in study.metrics:
            study = study.model_copy(update={"metrics": study.metrics + (CONSTRAINT_METRIC[c],)})
    cell = os.path.join(os.path.dirname(os.path.abspath(path)), study.cell)
    return study, cell


MAX_VARIANTS = 100_000  # a study's variants, checked before any is generated (docs/limits.md)


def _vary_problems(study: Study, doc, loc0: tuple, path: str) -> list:
    """Located CP420 findings for `vary` entries that give no values, and for a grid whose variants (the product
    of the value counts, computed before any is generated) exceed :data:`MAX_VARIANTS`."""
    import math

    from .. import yamlio
    from ..errors import Finding, Severity

    found, counts = [], []
    for p, spec in study.vary.items():
        loc = loc0 + ("vary", p)
        try:
            counts.append(len(axis_values(spec)))
        except (ValueError, TypeError) as exc:
            line, col = doc.locate(loc)
            found.append(Finding(Severity.ERROR, "CP420", f"vary.{p}: {exc}", path, line, col, yamlio.dotted(loc),
                                 "a list of values, or {from, to, step} with finite from <= to and step > 0"))
    total = math.prod(counts) if counts and not found else 0
    if study.search.method == "grid" and total > MAX_VARIANTS:
        line, col = doc.locate(loc0 + ("vary",))
        found.append(Finding(Severity.ERROR, "CP420", f"the grid has {total:,} variants: more than "
                             f"{MAX_VARIANTS:,}", path, line, col, yamlio.dotted(loc0 + ("vary",)),
                             "use `search: {method: random, samples: N}` or `lhs`, or coarser steps"))
    return found


def axis_values(spec) -> tuple:
    """The values of a ``vary`` entry: a list as given, or ``{from, to, step}`` (both ends included)."""
    if isinstance(spec, list):
        if not spec:
            raise ValueError("a list of values is empty")
        if len(spec) > 100_000:
            raise ValueError(f"the list has {len(spec):,} values: more than 100,000")
        def finite(v):
            if isinstance(v, float):
                return math.isfinite(v)
            if isinstance(v, (list, tuple)):
                return all(finite(x) for x in v)
            if isinstance(v, dict):
                return all(finite(x) for x in v.values())
            return True

        bad = [v for v in spec if not finite(v)]
        if bad:
            raise ValueError(f"{bad[0]!r} is not finite: a varied value must be a finite number, a name or a list "
                             "of them")
        return tuple(spec)
    if isinstance(spec, dict) and {"from", "to", "step"} <= set(spec):
        try:
            a, b, s = (float(spec[k]) for k in ("from", "to", "step"))
        except (TypeError, ValueError):
            raise ValueError("from, to and step must be numbers") from None
        if not all(math.isfinite(v) for v in (a, b, s)) or s <= 0 or b < a:
            raise ValueError("a range needs finite from <= to and a positive step")
        n = int(math.floor((b - a) / s + 1e-9)) + 1
        if n > 100_000:
            raise ValueError(f"the range has {n} values: more than 100,000")
        return tuple(round(a + k * s, 9) for k in range(n))
    raise ValueError("a varied path takes a list of values or {from, to, step}")
