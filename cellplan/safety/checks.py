"""Safety checks of a validated cell that need analyses: ISO 13855 distances of light curtains.

The distance to a protected robot is measured from the curtain to the robot's
reach envelope (its largest sampled TCP distance from the base axis); to a zone,
from the curtain to the zone's outline. Findings are located in the cell file.
"""

from __future__ import annotations

import math

from ..errors import CellplanError, Severity
from ..model import frames as F
from ..model import schema as S
from ..model.checks import Report
from .iso13855 import iso13855_device_distance

E, W = Severity.ERROR, Severity.WARNING


def segment_distance(p, a, b) -> float:
    """Distance (m) in the plane from point ``p`` to the segment ``a``-``b`` (2-tuples)."""
    ax, ay = a
    bx, by = b
    px, py = p
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / L2))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def check_light_curtains(cell: S.Cell, rep: Report) -> None:
    """CP119/CP120: every light curtain that protects a robot or zone stands at the ISO 13855 distance."""
    robots = [r.name for r in cell.robots]
    zones = {z.name: z for z in cell.safety.zones}
    for i, lc in enumerate(cell.safety.light_curtains):
        loc = ("safety", "light_curtains", i)
        if math.dist(*lc.posts) <= 0 or lc.protects is None:
            continue  # reported by the model's checks
        stopping = 0.0
        hazard_pts = None
        if lc.protects in robots:
            r = cell.robot(lc.protects)
            stopping = r.stopping.time or 0.0
            if r.stopping.time is None:
                rep.add(W, "CP119", f"robot `{r.name}` has no stopping time; the light curtain distance check "
                        "uses the curtain's response time alone", loc + ("protects",))
            from ..kinematics.robot import robot_kinematics  # numpy: only for curtains that protect a robot
            from ..reach.verdicts import horizontal_reach

            try:
                reach = horizontal_reach(robot_kinematics(r).tcp_chain)
            except CellplanError:
                continue  # a robot whose model cannot be built is reported elsewhere
            base = F.resolve(cell, r.name)[:2, 3]
            dist = min(segment_distance(base, *lc.posts), 1e9) - reach
        elif lc.protects in zones:
            z = zones[lc.protects]
            times = [r.stopping.time for r in cell.robots
                     if (not z.robots or r.name in z.robots) and r.stopping.time is not None]
            stopping = max(times, default=0.0)
            if z.box is not None:
                (x0, y0, _), (x1, y1, _) = z.box
                hazard_pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
            else:
                hazard_pts = list(z.polygon)
            if z.relative_to not in (None, "world"):
                try:
                    H = F.resolve(cell, z.relative_to)
                except F.FrameError:
                    continue  # reported by the frame checks
                hazard_pts = [tuple((H @ [x, y, 0, 1])[:2]) for x, y in hazard_pts]
            dist = min(segment_distance(p, *lc.posts) for p in hazard_pts)
        else:
            continue  # an unknown name: reported by the model's checks
        # the run's and the report's formula (safety.report: the device's kind, height, edition and Z), so that
        # `validate` and `check` judge one curtain alike (#38: a multi-beam curtain was 512 mm here, 1,362 mm there)
        S_min = iso13855_device_distance(lc.kind, lc.response_time + stopping, lc.resolution, lc.bottom,
                                         lc.approach_speed, cell.safety.iso13855_edition,
                                         cell.safety.supplementary_distance)
        if dist < S_min - 1e-9:
            where = (f"is {dist * 1e3:.0f} mm from the hazard `{lc.protects}`" if dist >= 0 else
                     f"lies {-dist * 1e3:.0f} mm inside the hazard `{lc.protects}`"
                     + (" (within the robot's reach circle)" if lc.protects in robots else ""))
            hint = "move the curtain out, or use a faster stop or finer resolution"
            if lc.protects in robots and zones:
                hint += "; `protects: <zone>` measures from the edge of the zone the robot works in, not its reach"
            elif lc.protects in robots:
                hint += ("; a curtain guarding only part of the reach: give the robot's working area as a zone and "
                         "`protects: <zone>`")
            rep.add(E, "CP120", f"light curtain `{lc.name}` {where}; ISO 13855 needs S = {S_min * 1e3:.0f} mm "
                    f"(T = {(lc.response_time + stopping) * 1e3:.0f} ms, d = {lc.resolution * 1e3:.0f} mm)",
                    loc + ("posts",), hint)


def protected_robots(cell: S.Cell, device) -> list:
    """The robots a light curtain or mat protects: the robot it names, or the robots of the zone it names (all
    robots when the zone lists none). The same in every mode of every command (ISO 13855's T needs their
    stopping times whether or not the motion was checked)."""
    robots = {r.name: r for r in cell.robots}
    if device.protects in robots:
        return [robots[device.protects]]
    zone = next((z for z in cell.safety.zones if z.name == device.protects), None)
    if zone is None:
        return []
    return [r for r in cell.robots if not zone.robots or r.name in zone.robots]
