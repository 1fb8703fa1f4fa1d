"""Placed parts as bodies (#37, method.md §16): a part a robot puts down lies where it was released until a robot
picks it up again (or to the end of the run: a pallet's stack), and the certified check meets it there.

Each put of a part with a `shape` becomes a fixed body at the pose the part had in the gripper at the end of its
release, named "STATION/placed PART N" and owned by the station ("STATION (placed)"), active from that time until
the grip of the pick that takes it (the n-th pick of a station takes its n-th put, the part flow's rule). The
placing robot's gripper is not a contact with the part it has just put down, during the steps that touch the
station after the release; nor is the picking robot's gripper with the part it comes for, during the steps that
touch the station before its grip. A part put on another (a stack) rests on it: a placed body is shrunk by
:data:`RESTING` so that resting contact is none, while a part put through another is a contact.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

RESTING = 0.001  # m: each face of a placed part's shape moves in by this much (a part resting on another)


@dataclass
class Placed:
    """A placed part: its body (pieces placed in the world), when it lies there, and the grippers that may touch it
    then ((robot, start s, end s): the one that put it down, the one that picks it up)."""

    body: object
    start: float
    end: float
    exempt: list = field(default_factory=list)


def _resting(shape):
    """``shape`` shrunk by :data:`RESTING` on every face (a box, cylinder, sphere or capsule; a mesh as it is)."""
    if shape.kind == "box" and shape.size is not None:
        return shape.model_copy(update={"size": tuple(max(s - 2 * RESTING, 1e-6) for s in shape.size)})
    if shape.kind in ("cylinder", "capsule", "sphere") and shape.radius:
        upd = {"radius": max(shape.radius - RESTING, 1e-6)}
        if shape.length:
            upd["length"] = max(shape.length - (2 * RESTING if shape.kind == "cylinder" else 0.0), 1e-6)
        return shape.model_copy(update=upd)
    return shape


def placed_parts(cell, tracks: dict, rbs: dict, part_shape) -> list[Placed]:
    """Every put of a part with a shape in the simulated cycle (``tracks``: sim.track.robot_tracks; ``rbs``: robot
    bodies), as :class:`Placed` bodies. ``part_shape(part, product)`` gives a part's `shape` (or None)."""
    from .bodies import Body, shape_pieces

    puts: dict = {}  # station -> [(time, robot, part, steps touching it after)]
    picks: dict = {}  # station -> [(grip time, robot, approach start)]
    for name, tr in tracks.items():
        ev = tr.events
        held = None
        for k, (a, b, st) in enumerate(ev):
            station = _station(st)
            if st.kind == "grip":
                held = (st.part, getattr(st, "product", None))
                if station is not None:
                    j = k
                    while j > 0 and station <= (ev[j - 1][2].touches or frozenset()):
                        j -= 1
                    picks.setdefault(station, []).append((a, name, ev[j][0]))
            elif st.kind == "release":
                if station is not None and held is not None and held[0]:
                    j = k
                    while j + 1 < len(ev) and station <= (ev[j + 1][2].touches or frozenset()):
                        j += 1
                    puts.setdefault(station, []).append((b, name, held[0], ev[j][1]))
                held = None
    out = []
    for station, ps in puts.items():
        taken = sorted(picks.get(station, []))
        for n, (t, robot, part, left) in enumerate(sorted(ps)):
            shape = part_shape(part, None)
            if shape is None:
                continue
            rb = rbs[robot]
            q = tracks[robot].q(t)
            H = rb.frames(np.asarray(q, float)[None])[0][len(rb.kin.chain.types)]  # the last link frame
            pieces = shape_pieces(_resting(shape), rb.tool_local)
            if not pieces:
                continue
            for p in pieces:
                p.place(H)
            label = _label(station)
            body = Body(f"{label}/placed {part} {n + 1}", "placed", pieces, None, f"{label} (placed)",
                        source="a placed part's `shape`, less 1 mm on every face (resting contact)")
            end, exempt = np.inf, [(robot, t, left)]
            if n < len(taken):
                grip, who, came = taken[n]
                end = grip
                exempt.append((who, came, grip))
            if end > t:
                out.append(Placed(body, t, end, exempt))
    return out


def _station(st) -> frozenset | None:
    """The station a grip or release works at, as the names its step touches (the station and the frames it hangs
    from: the same for a put into it and a pick from it), else None."""
    return frozenset(st.touches) if st.touches else None


def _label(station: frozenset) -> str:
    """The station's name among the frames it touches (the longest: FEEDER.PICK before FEEDER, never `world`)."""
    names = sorted((x for x in station if x != "world"), key=lambda x: (-len(x), x))
    return names[0] if names else "world"


