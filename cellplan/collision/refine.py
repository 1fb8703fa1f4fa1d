"""Which pairs the certified check's second pass refines (collision.cycle): the report's closest rows and the
pairs an ISO 13855 figure rests on. The first pass decides every verdict; its minima are to coarse_tolerance.
Only the pairs whose minimum can still be one of those figures are advanced again at their own tolerance.
And which bodies an allowed contact names (:func:`matches`)."""

from __future__ import annotations

import numpy as np

from .advance import figure_tolerance
from .ids import ROBOT, BodyId

REPORTED = 10  # the closest pairs a report lists (their minimum refined to figure_tolerance)


def closest_candidates(kinds, outs) -> list[int]:
    """The pairs (indices) whose true minimum may be among the REPORTED smallest (their lower bound is below the
    REPORTED-th smallest sampled minimum) and is not yet known to figure_tolerance; zones, devices, one robot's
    own pairs ("self": certified, their minimum a fact of the robot's design) and pairs in contact left out."""
    cand = [k for k, (kind, o) in enumerate(zip(kinds, outs)) if kind not in ("zone", "device", "self")
            and o.contact_time is None and np.isfinite(o.min_distance)]
    if not cand:
        return []
    mins = sorted(outs[k].min_distance for k in cand)
    cut = mins[min(REPORTED, len(mins)) - 1]
    return [k for k in cand if outs[k].lower_bound < cut and
            outs[k].lower_bound < outs[k].min_distance - figure_tolerance(outs[k].min_distance)]


def device_candidates(names: list, outs, less, mats: set) -> list[int]:
    """The device pairs (indices; ``names[k]`` the device body of pair k, None for other pairs) whose minimum an
    ISO 13855 actual distance may rest on (safety.report: a plane's, a curtain's or a guard's, is the nearest
    approach of any body; an outline's, a mat's or a scanner field's (``mats``: the figures measured from their
    outline, schema.Device.measured_from), the nearest approach to its farthest edge, edges named ``FIGURE#k``),
    less the stopping distance ``less[k]``.

    A body's figure is the smallest lower bound of its pairs: a pair whose lower bound is at least the smallest
    sampled distance of the body's pairs cannot be it. A mat's edge whose smallest sampled distance is below
    another edge's proven lower bound is never the farthest. An approach sampled within the stopping distance
    has the figure 0 whatever its minimum (max(approach - stopping, 0)). The rest is refined."""
    body: dict = {}
    for k, n in enumerate(names):
        if n is not None:
            body.setdefault(n, []).append(k)

    def bounds(k):  # a pair in contact: 0 (the report takes a touched body's figure as 0)
        o = outs[k]
        return (0.0, 0.0) if o.contact_time is not None else (o.lower_bound, o.min_distance)

    upper = {n: min(bounds(k)[1] for k in ks) for n, ks in body.items()}
    lower = {n: min(bounds(k)[0] for k in ks) for n, ks in body.items()}
    far: dict[str, float] = {}  # mat -> the largest proven lower bound over its edges
    for n in body:
        dev = n.figure
        if dev in mats:
            far[dev] = max(far.get(dev, -np.inf), lower[n])
    out = []
    for n, ks in body.items():
        dev = n.figure
        if dev in mats and upper[n] < far[dev]:
            continue  # never the farthest edge
        out += [k for k in ks if outs[k].contact_time is None and outs[k].lower_bound < upper[n] and upper[n] > less[k]]
    return out


def matches(body: BodyId, pattern: str, kind: str = "") -> bool:
    """Whether ``body`` (of ``kind``) is what an allowed contact names: the body, an element or robot (all of its
    bodies), a station (the parts placed there), ROBOT/part (any part it holds: "ROBOT/part NAME"), ROBOT/gripper
    (its gripper). ``pattern`` is the cell file's text, OWNER or OWNER/WHAT, read against the body's owner (a name
    may hold "/" itself); ``body`` is read by its fields."""
    if pattern == body.owner:
        return True
    if not body.owned or not pattern.startswith(body.owner + "/"):
        return False  # an element is one body
    what = pattern[len(body.owner) + 1:]
    return body.part == what or (what == "part" and body.role == ROBOT and body.part.startswith("part ")
                                 or what == "gripper" and kind == "gripper")


def device_offsets(cell, items, pairs) -> np.ndarray:
    """Per pair, NaN, or for a pair with a safety device (of any kind) the stopping distance of the robots it protects
    (docs/collision.md: ISO 13855's actual distance is the nearest approach less that, and its 1 % is of that);
    ``items``, ``pairs``: the certified check's (collision.cycle)."""
    from .devices import protected_robots

    out = np.full(len(pairs), np.nan)
    for k, (_, j) in enumerate(pairs):
        B = items[j].body
        if B.kind == "device":
            dev = cell.safety.device(B.owner)
            guarded = protected_robots(cell, dev) if dev is not None else []
            out[k] = max((r.stopping.distance or 0.0 for r in guarded), default=0.0)
    return out


def clearance_class(cell, a: BodyId, b: BodyId) -> str:
    """The class of a checked pair for `requirements.clearance`: self (one robot's bodies), robot (two robots'),
    environment (a robot's body against a fixed one). (``cell``: kept for the callers; the bodies say whose.)"""
    if a.robot and b.robot:
        return "self" if a.robot == b.robot else "robot"
    return "environment"


def clearance_asked(req, cls: str) -> float | None:
    """The clearance (m) ``requirements.clearance`` asks of pairs of class ``cls``; None: not gated."""
    c = req.clearance
    if c is None or isinstance(c, float):
        return c
    return getattr(c, cls)


def judged_clearances(cell, items, pairs) -> np.ndarray:
    """Per pair, the largest clearance (m) a verdict compares its minimum with: `collision.clearance` (CP312) and
    `requirements.clearance` of its class (:func:`clearance_class`; CP404); 0 for zones and devices (``items``,
    ``pairs``: the certified check's, collision.cycle)."""
    out = np.zeros(len(pairs))
    for k, (i, j) in enumerate(pairs):
        A, B = items[i], items[j]
        if B.body.kind not in ("zone", "device"):
            asked = clearance_asked(cell.requirements, clearance_class(cell, A.body.name, B.body.name))
            out[k] = max(cell.collision.clearance, asked or 0.0)
    return out
