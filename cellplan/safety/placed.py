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


def part_shape(cell, part: str, product: str | None = None):
    """The `shape` of product part ``part`` (of ``product``, or of any), or None."""
    for p in cell.products:
        if product not in (None, p.name):
            continue
        for item in p.parts:
            if not isinstance(item, str) and item.name == part and item.shape is not None:
                return item.shape
    return None


def placed_parts(cell, tracks: dict, rbs: dict) -> list[Placed]:
    """Every put of a part with a shape in the simulated cycle (``tracks``: sim.track.robot_tracks; ``rbs``: robot
    bodies), as :class:`Placed` bodies: parts put into a feeder (a pallet, a nest, a buffer, a machine). A part
    put at a bare target, on a conveyor or a rotating table is no body (where it goes is not modelled)."""
    from .bodies import Body, shape_pieces

    # only stations keep what is put there (a bare target's part goes where the cell does not say); a conveyor or a
    # rotating table carries it away. A station holds as many as its places: the put that reuses a place finds it
    # empty (its part was taken, or the full pallet exchanged)
    places = {f.name: (f.pallet.count if f.pallet else f.capacity or max(1, len(f.picks)))
              for f in cell.feeders if f.table is None}
    exchanged = {f.name: f.capacity for f in cell.feeders if f.capacity and f.reload_time is not None}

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
                    while j > 0 and _at(station, ev[j - 1][2]):
                        j -= 1
                    picks.setdefault(station, []).append((a, name, ev[j][0]))
            elif st.kind == "release":
                if station is not None and held is not None and held[0]:
                    j = i = k
                    while j + 1 < len(ev) and _at(station, ev[j + 1][2]):
                        j += 1
                    while i > 0 and _at(station, ev[i - 1][2]):
                        i -= 1
                    puts.setdefault(station, []).append((b, name, held[0], ev[j][1], ev[i][0]))
                held = None
    out = []
    for station, ps in puts.items():
        taken = sorted(picks.get(station, []))
        ps = sorted(ps)
        for n, (t, robot, part, left, _) in enumerate(ps):
            shape = part_shape(cell, part, None)
            if shape is None or station not in places:
                continue
            rb = rbs[robot]
            q = tracks[robot].q(t)
            H = rb.frames(np.asarray(q, float)[None])[0][len(rb.kin.chain.types)]  # the last link frame
            pieces = shape_pieces(_resting(shape), rb.tool_local)
            if not pieces:
                continue
            for p in pieces:
                p.place(H)
            body = Body(f"{station}/placed {part} {n + 1}", "placed", pieces, None, f"{station} (placed)",
                        source="a placed part's `shape`, less 1 mm on every face (resting contact)")
            end, exempt = np.inf, [(robot, t, left)]
            C = exchanged.get(station)
            if C and (n // C + 1) * C < len(ps):  # a full pallet is exchanged once its last part is down: all go
                end = ps[(n // C + 1) * C - 1][3]
            elif n + places[station] < len(ps):  # until the put that reuses its place comes (the poses cycle)
                end = ps[n + places[station]][4]
            if n < len(taken):
                grip, who, came = taken[n]
                end = min(end, grip)
                exempt.append((who, came, grip))
            if end > t:
                out.append(Placed(body, t, end, exempt))
    return out


def _station(st) -> str | None:
    """The station a grip or release works at: the shortest name among the frames its step touches, up to its
    first dot (a put into FEEDER and a pick from FEEDER.PICK pair), never `world`; None where it touches none."""
    names = sorted((x.split(".")[0] for x in (st.touches or ()) if x != "world"), key=lambda x: (len(x), x))
    return names[0] if names else None


def _at(station: str, st) -> bool:
    """Step ``st`` touches ``station``."""
    return any(x.split(".")[0] == station for x in (st.touches or ()))


def placed_key(items, a: float, b: float, robots) -> tuple:
    """What the placed parts add to the key of an interval [a, b] (safety.cycle: equal keys give equal outcomes):
    which are there and whether ``robots``' grippers may touch them (no two intervals with other parts lying about
    share an outcome)."""
    m = 0.5 * (a + b)
    return tuple((it.body.name, any(r in robots and x <= m <= y for r, x, y in it.placed.exempt))
                 for it in items if getattr(it, "placed", None) is not None and it.placed.start <= m <= it.placed.end)
