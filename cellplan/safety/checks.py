"""Safety checks of a validated cell that need analyses: ISO 13855 distances of the devices measured from a plane
(light curtains, interlocked guards) and the rules of every device's approach row.

The distance to a protected robot is measured from the device's plane to the robot's
reach envelope (its largest sampled TCP distance from the base axis); to a zone,
from the plane to the zone's outline. Findings are located in the cell file.
"""

from __future__ import annotations

import math

from ..errors import CellplanError, Severity
from ..model import frames as F
from ..model import schema as S
from ..model.checks import Report
from .iso13855 import APPROACHES, required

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


def check_devices(cell: S.Cell, rep: Report) -> None:
    """CP136: every device's ISO 13855 approach keeps its row's rules (a parallel field's height H); CP120: every
    device measured from a plane (a light curtain, an interlocked guard: schema.Device.measured_from) that protects
    a robot or zone stands at the ISO 13855 distance of its approach row (safety.iso13855.APPROACHES: the run and
    the report read the same row). A device measured from its outline (a mat, a scanner field) is judged by the run,
    against what the robots reach."""
    for loc, d in cell.safety.located_devices():
        a = d.approach()
        for problem in APPROACHES[a.row].rules(a):
            rep.add(E, "CP136", f"{d.label} `{d.name}`: {problem} (ISO 13855)", loc,
                    "raise the field, or use a device of finer resolution")
        if d.measured_from == "plane" and d.protects is not None and math.dist(*d.outlines()[0][1]) > 0:
            _plane_distance(cell, d, loc, rep)


check_light_curtains = check_devices  # its name before every device kind was one table (#38)


def _plane_distance(cell: S.Cell, dev, loc, rep: Report) -> None:
    robots = [r.name for r in cell.robots]
    zones = {z.name: z for z in cell.safety.zones}
    posts = dev.outlines()[0][1]
    stopping = 0.0
    if dev.protects in robots:
        r = cell.robot(dev.protects)
        stopping = r.stopping.time or 0.0
        if r.stopping.time is None:
            rep.add(W, "CP119", f"robot `{r.name}` has no stopping time; the {dev.label} distance check "
                    f"uses the {dev.label}'s response time alone", loc + ("protects",))
        from ..kinematics.robot import robot_kinematics  # numpy: only for devices that protect a robot
        from ..reach.verdicts import horizontal_reach

        try:
            reach = horizontal_reach(robot_kinematics(r).tcp_chain)
        except CellplanError:
            return  # a robot whose model cannot be built is reported elsewhere
        base = F.resolve(cell, r.name)[:2, 3]
        dist = min(segment_distance(base, *posts), 1e9) - reach
    elif dev.protects in zones:
        z = zones[dev.protects]
        times = [r.stopping.time for r in cell.robots
                 if (not z.robots or r.name in z.robots) and r.stopping.time is not None]
        stopping = max(times, default=0.0)
        if z.box is not None:
            (x0, y0, _), (x1, y1, _) = z.box
            hazard_pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        else:
            assert z.polygon is not None  # a zone has exactly one of box or polygon (the schema's Zone)
            hazard_pts = list(z.polygon)
        if z.relative_to not in (None, "world"):
            try:
                H = F.resolve(cell, z.relative_to)
            except F.FrameError:
                return  # reported by the frame checks
            hazard_pts = [tuple((H @ [x, y, 0, 1])[:2]) for x, y in hazard_pts]
        dist = min(segment_distance(p, *posts) for p in hazard_pts)
    else:
        return  # an unknown name: reported by the model's checks
    # the run's and the report's row (safety.iso13855.required: the device's approach, the edition and Z), so that
    # `validate` and `check` judge one device alike (#38: a multi-beam curtain was 512 mm here, 1,362 mm there)
    a = dev.approach()
    T = dev.response_time + stopping
    S_min = required(a, T, cell.safety.iso13855_edition, cell.safety.supplementary_distance).S
    if dist < S_min - 1e-9 and not dev.locking:
        where = (f"is {dist * 1e3:.0f} mm from the hazard `{dev.protects}`" if dist >= 0 else
                 f"lies {-dist * 1e3:.0f} mm inside the hazard `{dev.protects}`"
                 + (" (within the robot's reach circle)" if dev.protects in robots else ""))
        hint = APPROACHES[a.row].hint
        if dev.protects in robots and zones:
            hint += "; `protects: <zone>` measures from the edge of the zone the robot works in, not its reach"
        elif dev.protects in robots:
            hint += ("; a device guarding only part of the reach: give the robot's working area as a zone and "
                     "`protects: <zone>`")
        terms = f"T = {T * 1e3:.0f} ms" + (f", d = {a.d * 1e3:.0f} mm" if a.d is not None else "")
        rep.add(E, "CP120", f"{dev.label} `{dev.name}` {where}; ISO 13855 needs S = {S_min * 1e3:.0f} mm "
                f"({terms})", loc + (dev.geometry,), hint)


