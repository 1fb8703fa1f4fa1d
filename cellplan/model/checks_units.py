"""Unit slips a file can make and still validate: angles written in radians in a degree file, a single target
written in metres among targets in mm (CP133, CP129). Warnings, located, with the fix in the hint."""

from __future__ import annotations

import math

from .. import yamlio
from ..errors import Severity
from . import schema as S

W = Severity.WARNING
RIGHT_ANGLES = [k * math.pi / 2 for k in range(-4, 5) if k]  # ±π/2, ±π, ±3π/2, ±2π


def _radian_like(values) -> bool:
    """Bare numbers all within ±2π, one of them a multiple of π/2 written in radians (1.5708, 3.1416 ...)."""
    nums = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if len(nums) != len(values) or not nums or any(abs(v) > 2 * math.pi + 0.01 for v in nums):
        return False
    return any(abs(v - a) < 0.002 and abs(v - round(v)) > 1e-6 for v in nums for a in RIGHT_ANGLES)


def _rpy_locations(cell: S.Cell):
    for i, t in enumerate(cell.targets):
        yield ("targets", i, "rpy"), f"target `{t.name}`"
    for i, f in enumerate(cell.feeders):
        for k, p in enumerate(f.picks):
            yield ("feeders", i, "picks", k, "rpy"), f"pick `{p.name or k + 1}` of `{f.name}`"
    for i, r in enumerate(cell.robots):
        yield ("robots", i, "base", "rpy"), f"the base of `{r.name}`"
        yield ("robots", i, "tool", "tcp", "rpy"), f"the TCP of `{r.name}`"
    for i, g in enumerate(cell.grippers):
        yield ("grippers", i, "tcp", "rpy"), f"the TCP of gripper `{g.name}`"


def check_unit_slips(cell: S.Cell, rep) -> None:
    """CP133 for an `rpy` that reads as radians in a degree file; CP129 for a target within 5 mm of its frame's
    origin while the file's other targets lie at least 50 mm out (one target written in metres)."""
    data = rep.doc.data
    if cell.cell.units.angle == "deg":
        for loc, what in _rpy_locations(cell):
            raw = yamlio.value_at(data, loc)
            if isinstance(raw, list) and len(raw) == 3 and _radian_like(raw):
                rep.add(W, "CP133", f"{what}: rpy {raw} reads as degrees here, but looks like radians "
                        f"({', '.join(f'{v:g} rad = {math.degrees(v):.1f}°' for v in raw if v)})", loc,
                        "write degrees (180 for π), give the unit (\"3.1416 rad\") or set cell.units.angle: rad")
    if cell.cell.units.length == "mm":
        far = sorted(max(abs(v) for v in t.xyz) for t in cell.targets if any(t.xyz))
        median = far[len(far) // 2] if far else 0.0
        for i, t in enumerate(cell.targets):
            m = max((abs(v) for v in t.xyz), default=0.0)
            if 0.0 < m < 0.005 and median >= 0.05:
                rep.add(W, "CP129", f"target `{t.name}` lies {m * 1e3:.3g} mm from its frame's origin while the "
                        f"other targets lie {median * 1e3:.0f} mm out: were metres meant?", ("targets", i, "xyz"),
                        "lengths are in mm in this file: write 800 (or \"0.8 m\") for 0.8 m")
