"""The safety section's checks (model.checks): zones, light curtains, floor mats, fences and their gates, and the
presence scenarios' names."""

from __future__ import annotations

import math

from . import schema as S
from ..errors import Severity

E, W = Severity.ERROR, Severity.WARNING

def check_safety(cell: S.Cell, rep) -> None:
    """The safety section's own rules and every name it points to (CP102 with did-you-mean: a typo in `protects`
    would silently drop a robot's stopping time from ISO 13855, a scenario naming no device would stop every robot)."""
    robots = [r.name for r in cell.robots]
    zones = {z.name: z for z in cell.safety.zones}
    for i, z in enumerate(cell.safety.zones):
        loc = ("safety", "zones", i)
        if z.box is not None and any(lo >= hi for lo, hi in zip(*z.box)):
            rep.add(E, "CP104", f"zone `{z.name}` box corners are not [min, max]", loc + ("box",),
                    "give [[xmin, ymin, zmin], [xmax, ymax, zmax]]")
        if z.z is not None and z.z[0] >= z.z[1]:
            rep.add(E, "CP104", f"zone `{z.name}` has z range [min, max] reversed", loc + ("z",))
        for k, r in enumerate(z.robots):
            if r not in robots:
                rep.unknown("robot", r, robots, loc + ("robots", k))
        if z.rule == "interference" and len(set(z.robots)) < 2:
            rep.add(E, "CP104", f"interference zone `{z.name}` needs the robots that share it (`robots: [a, b]`, at "
                    "least two)", loc + ("robots",) if z.robots else loc + ("rule",))
        if z.rule == "reduced_speed" and z.speed > 0.25 + 1e-12:
            rep.add(W, "CP119", f"zone `{z.name}` allows {z.speed * 1e3:.0f} mm/s; ISO 10218-1 reduced speed is "
                    "at most 250 mm/s", loc + ("speed",))
    for i, lc in enumerate(cell.safety.light_curtains):
        loc = ("safety", "light_curtains", i)
        if math.dist(*lc.posts) <= 0:
            rep.add(E, "CP119", f"light curtain `{lc.name}` has both posts at the same point", loc + ("posts",))
            continue
        if lc.protects is not None and lc.protects not in robots and lc.protects not in zones:
            rep.unknown("robot or zone", lc.protects, robots + list(zones), loc + ("protects",))
    for i, m in enumerate(cell.safety.floor_mats):
        if m.protects is not None and m.protects not in robots and m.protects not in zones:
            rep.unknown("robot or zone", m.protects, robots + list(zones), ("safety", "floor_mats", i, "protects"))
    gates = []
    for i, f in enumerate(cell.safety.fences):
        length = sum(math.dist(a, b) for a, b in zip(f.path[:-1], f.path[1:]))
        for k, g in enumerate(f.gates):
            gates.append(g.name)
            if g.at > length + 1e-9:
                rep.add(E, "CP119", f"gate `{g.name}` is {g.at * 1e3:.0f} mm along fence `{f.name}`, whose path is "
                        f"{length * 1e3:.0f} mm long", ("safety", "fences", i, "gates", k, "at"),
                        "a gate must lie on its fence: `at` is the distance along the path from its first point")
    devices = [d.name for d in cell.safety.light_curtains] + [d.name for d in cell.safety.floor_mats] + gates
    for i, sc in enumerate(cell.scenarios):
        if sc.device not in devices:
            rep.unknown("light curtain, floor mat or gate", sc.device, devices, ("scenarios", i, "device"))
        for k, r in enumerate(sc.robots):
            if r not in robots:
                rep.unknown("robot", r, robots, ("scenarios", i, "robots", k))
