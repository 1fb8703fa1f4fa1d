"""Export lints (docs/export.md): what a controller would run differently from the certified plan, as located
findings at the step (CP501). Pure: reads a :class:`export.plan.RobotPlan`."""

from __future__ import annotations

import numpy as np

from ..errors import Finding, Severity
from ..sim.motions import MOTIONS

CODE = "CP501"


def finding(p, m, msg: str) -> Finding:
    return Finding(Severity.WARNING, CODE, f"robot `{p.name}`, {m.label}: {msg}", robot=p.name, task=m.task, step=m.label)


def blended_stops(p) -> list[Finding]:
    """A wait, grip, release or dwell right after a blended move: every controller stops at that point (the
    simulation blended it when the wait was already over). An output set there does not stop the move (docs/export.md)."""
    out, seen = [], set()
    ms = p.moves
    for i, m in enumerate(ms[:-1]):
        if m.kind in MOTIONS and m.blend > 0 and ms[i + 1].kind not in (*MOTIONS, "set"):
            key = (m.label, m.task)
            if key not in seen:
                seen.add(key)
                out.append(finding(p, m, f"blended ({m.blend * 1e3:g} mm) into a {ms[i + 1].kind} "
                                    f"({ms[i + 1].label}): the controller stops at the point (the simulation blends "
                                    "only when the wait is over); expect up to the blend's saving more cycle time"))
    return out


def segments(p) -> list[tuple]:
    """(move, TCP length of the move in m, its blend, the blend of the move before) of each move, in order."""
    out: list[tuple] = []
    prev_r = 0.0
    prev_pose: np.ndarray | None = None
    for m in p.moves:
        if m.kind not in MOTIONS:
            prev_r = prev_r if m.kind == "set" else 0.0  # a stop between: the next segment starts unblended
            continue
        start = prev_pose
        L = float(np.linalg.norm(m.pose[:3, 3] - start[:3, 3])) if start is not None else float("inf")
        out.append((m, L, m.blend, prev_r))
        prev_r, prev_pose = m.blend, m.pose
    return out


def ur_blends(p) -> list[Finding]:
    """UR: a blend radius longer than half a segment either side, or two blends of one segment that overlap
    (r_i + r_i+1 longer than it): the controller refuses or shrinks them at run time."""
    out = []
    seg = segments(p)
    for k, (m, L, r, r_prev) in enumerate(seg):
        nxt = seg[k + 1][1] if k + 1 < len(seg) else float("inf")
        if r > 0 and (r > L / 2 + 1e-9 or r > nxt / 2 + 1e-9):
            out.append(finding(p, m, f"the blend radius {r * 1e3:g} mm is more than half a segment "
                                f"({min(L, nxt) * 1e3:.1f} mm): UR shrinks or refuses it; make the blend at most "
                                f"{min(L, nxt) * 500:.1f} mm"))
        if r_prev + r > L + 1e-9:
            out.append(finding(p, m, f"the blends at both ends ({r_prev * 1e3:g} + {r * 1e3:g} mm) overlap on this "
                                f"{L * 1e3:.1f} mm segment: UR stops with 'blend overlap'"))
    return out


def abb_zones(p) -> list[Finding]:
    """ABB: a zone larger than half the distance to a neighbouring point: the controller shrinks it silently."""
    out = []
    seg = segments(p)
    for k, (m, L, r, _) in enumerate(seg):
        nxt = seg[k + 1][1] if k + 1 < len(seg) else float("inf")
        if r > 0 and r > min(L, nxt) / 2 + 1e-9:
            out.append(finding(p, m, f"the zone {r * 1e3:g} mm is more than half the distance to a neighbouring point "
                                f"({min(L, nxt) * 1e3:.1f} mm): the controller shrinks it silently, the corner is cut "
                                "less and the time differs"))
    return out


def zone_slowed(p) -> list[Finding]:
    """A move the simulation re-timed for a reduced-speed zone (slow only inside it): no controller can, so the
    export runs the whole move at the lowest rate its caps ask for, longer than simulated."""
    slow: dict = {}  # (task, step) -> [first move, how many, exported s, simulated s]: one finding per step
    for m in p.moves:
        if m.simulated is not None and m.duration > m.simulated + 1e-9:
            e = slow.setdefault((m.task, m.label), [m, 0, 0.0, 0.0])
            e[1], e[2], e[3] = e[1] + 1, e[2] + m.duration, e[3] + m.simulated
    return [finding(p, m, f"re-timed for a reduced-speed zone: a controller cannot slow only inside it, so the "
                          f"program runs the whole move at the zone's rate ({t:.3f} s instead of the simulated "
                          f"{t0:.3f} s" + (f" over its {n} moves in the loop" if n > 1 else "") +
                          "); split the move at the zone's border to keep the certified time")
            for m, n, t, t0 in slow.values()]


def common(p) -> list[Finding]:
    """The lints of every controller."""
    return blended_stops(p) + zone_slowed(p)
