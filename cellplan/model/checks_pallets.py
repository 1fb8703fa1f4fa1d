"""Pallet patterns (#37): the slots of a layer must not overlap by the part's footprint, a layer must be at least
the part's height above the one below it (layers are filled bottom-up), and a pitch that reads as metres in a mm
file is named (CP129). Located findings with the fix in the hint."""

from __future__ import annotations

import math

from ..errors import Severity
from . import frames as F
from . import schema as S

E, W = Severity.ERROR, Severity.WARNING


def _extent(shape: S.Shape | None) -> tuple | None:
    """The shape's box edges (x, y, z) in its own frame (None: a mesh or no shape)."""
    if shape is None:
        return None
    if shape.kind == "box" and shape.size is not None:
        return tuple(float(x) for x in shape.size)
    if shape.kind == "sphere" and shape.radius:
        return (2 * shape.radius,) * 3
    if shape.kind == "cylinder" and shape.radius and shape.length:
        return (2 * shape.radius, 2 * shape.radius, shape.length)
    if shape.kind == "capsule" and shape.radius and shape.length:
        return (2 * shape.radius, 2 * shape.radius, shape.length + 2 * shape.radius)
    return None


def _rotation(rpy) -> list:
    """transforms.rpy_to_matrix of one (roll, pitch, yaw), rad, as rows (plain floats: `validate` loads no numpy
    for a grid pallet)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def _edges(a_rpy, b_rpy, size) -> list:
    """|R| @ size with R = rot(a) · rot(b): the part's box edges along the pallet's x, y, z."""
    A, B = _rotation(a_rpy), _rotation(b_rpy)
    R = [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return [sum(abs(R[i][j]) * size[j] for j in range(3)) for i in range(3)]


def _part(cell: S.Cell, name: str | None) -> S.Part | None:
    """The product part ``name`` (or the one part of product ``name``); None when there is none, or it is given by
    its name alone (it has no shape)."""
    for p in cell.products:
        for part in p.parts:
            if (part if isinstance(part, str) else part.name) == name or (p.name == name and len(p.parts) == 1):
                return None if isinstance(part, str) else part
    return None


def check_station_places(cell: S.Cell, rep) -> None:
    """CP137 for a station a robot puts into (a task's `to`, a program's `release` `at`) that holds more parts than it
    has places: its `capacity` above its pick poses (no arrays: every cell)."""
    into = {t.to.split(".")[0] for t in cell.tasks if t.to} | {x.at.split(".")[0] for r in cell.robots for x in r.program
                                                       if x.release and x.at}
    for i, f in enumerate(cell.feeders):
        if f.pallet is None and f.table is None and f.name in into and f.capacity and len(f.picks) < f.capacity:
            n = len(f.picks) or 1
            rep.add(W, "CP137", f"`{f.name}` holds {f.capacity} parts and has {n} pick pose{'s' if n > 1 else ''}: a "
                    "robot puts into it, and the parts beyond are put where one lies", ("feeders", i, "capacity"),
                    f"one pick pose per place (`picks:`, {f.capacity} of them), or `capacity: {n}`")


def check_pallets(cell: S.Cell, rep) -> None:
    """CP134 (overlapping slots or layers), CP129 (a pitch or layer height in metres) for every pallet feeder."""
    mm = cell.cell.units.length == "mm"
    for i, f in enumerate(cell.feeders):
        p = f.pallet
        if p is None:
            continue
        loc = ("feeders", i, "pallet")
        pitch = [abs(float(x)) for x in p.pitch]
        if mm and (p.rows > 1 or p.columns > 1) and 0 < max(pitch) < 0.005:
            rep.add(W, "CP129", f"pallet `{f.name}`: its slot pitch is {max(pitch) * 1e3:.3g} mm: were metres meant?",
                    loc + ("pitch",), f"write the pitch in mm (e.g. [{pitch[0] * 1e6:g}, {pitch[1] * 1e6:g}])")
        if len(p.places) > 1 and f.capacity is not None and f.capacity != p.count:  # each place one pallet
            rep.add(E, "CP134", f"pallet `{f.name}`: `capacity: {f.capacity}` with {len(p.places)} places of "
                    f"{p.count} slots each: each place is filled and exchanged as one pallet (another capacity "
                    "exchanges a pallet before it is full, or puts parts on one being exchanged)", ("feeders", i, "capacity"),
                    f"`capacity: {p.count}` (or leave it out)")
        if mm and p.layers > 1 and 0 < p.layer_height < 0.005:
            rep.add(W, "CP129", f"pallet `{f.name}`: its layers are {p.layer_height * 1e3:.3g} mm apart: were metres "
                    "meant?", loc + ("layer_height",), f"write `layer_height` in mm (e.g. {p.layer_height * 1e6:g})")
        part = _part(cell, f.part)
        shape = part.shape if part is not None else None
        size = _extent(shape)
        if part is None or shape is None or size is None:  # (no part or no shape: no size)
            if p.layers > 1 and p.layer_height <= 0:  # whatever its size: layers at one height, or filled top-down
                _layers(rep, f, p, part, (0.0, 0.0, 0.0), loc)
            continue
        _places_overlap(rep, f, p, part, size, loc)
        if p.slots:
            _pattern_overlaps(rep, f, p, part, size, loc)
            _layers(rep, f, p, part, _edges(p.slots[0].rpy, shape.pose.rpy, size), loc)
            continue
        ext = _edges(p.first.rpy, shape.pose.rpy, size)  # the part's box edges along the pallet's x, y, z
        rows = [("columns", p.columns, pitch[1], ext[0], "x", 1), ("rows", p.rows, pitch[0], ext[1], "y", 0)]
        for what, n, d, need, axis, k in rows:
            if n > 1 and d < need - 1e-6:
                rep.add(E, "CP134", f"pallet `{f.name}`: its {what} are {d * 1e3:.1f} mm apart along {axis}, but the "
                        f"part `{part.name}` is {need * 1e3:.1f} mm long there: the parts of a layer overlap",
                        loc + ("pitch", k), f"a pitch of at least {need * 1e3:.1f} mm")
        _layers(rep, f, p, part, ext, loc)


def _layers(rep, f, p, part, ext, loc) -> None:
    """CP134 for layers closer than the part's height (or filled top-down; at one height, for a part of no known
    height: ``ext`` zeros)."""
    if p.layers > 1 and (p.layer_height < ext[2] - 1e-6 or not ext[2] and p.layer_height <= 0):
        how = ("layers are filled bottom-up: a negative `layer_height` puts the lower parts through the upper ones"
               if p.layer_height < 0 else f"each layer is {p.layer_height * 1e3:.1f} mm above the one below it")
        of = f"a part {ext[2] * 1e3:.1f} mm high" if ext[2] else f"part `{part.name if part else f.part}` (no `shape`)"
        rep.add(E, "CP134", f"pallet `{f.name}`: {p.layers} layers of {of}, and {how}: the layers overlap",
                loc + ("layer_height",) if "layer_height" in p.model_fields_set else loc + ("layers",),
                f"`layer_height: {ext[2] * 1e3:.1f}` at least" if ext[2] else "`layer_height`: the part's height")


def _footprint(H, shape, size):
    """The (k, 2) corners (pallet frame, m) of the convex footprint of the part's box at slot pose ``H``."""
    import numpy as np

    B = H @ F.pose_matrix(shape.pose)
    signs = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    pts = (B[:3, :3] @ (signs * size).T).T + B[:3, 3]
    return pts[:, :2]


def _apart(a, b) -> bool:
    """Two point sets' convex hulls in the plane do not overlap (by more than 1 µm): a separating axis among the
    edge normals of both hulls (every pair of points' normal: the sets are small; (k, 2) arrays)."""
    import numpy as np

    for P in (a, b):
        for i in range(len(P)):
            for j in range(i + 1, len(P)):
                e = P[j] - P[i]
                n = np.array([-e[1], e[0]])
                if np.linalg.norm(n) < 1e-12:
                    continue
                n = n / np.linalg.norm(n)
                pa, pb = a @ n, b @ n
                if pa.max() <= pb.min() + 1e-6 or pb.max() <= pa.min() + 1e-6:
                    return True
    return False


def _pattern_overlaps(rep, f, p, part, size, loc) -> None:
    """CP134 for two slots of a `slots` pattern whose parts' footprints overlap."""
    feet = [_footprint(F.pose_matrix(x), part.shape, size) for x in p.slots]
    for i in range(len(feet)):
        for j in range(i + 1, len(feet)):
            if not _apart(feet[i], feet[j]):
                rep.add(E, "CP134", f"pallet `{f.name}`: slots {i + 1} and {j + 1} of its pattern overlap by the part "
                        f"`{part.name}`'s footprint", loc + ("slots", j), "move or turn the slot")
                return


def _places_overlap(rep, f, p, part, size, loc) -> None:
    """CP134 for two pallet `places` whose stacks overlap by the part's footprint, layer by layer (a layer turned by
    `rotate` included): two pallets in one place."""
    if len(p.places) < 2:
        return
    from .pallets import pallet_slots

    slots = pallet_slots(p)
    n = p.count
    per_layer = n // p.layers
    feet = [[(k // per_layer, _footprint(H, part.shape, size)) for k, (_, H) in enumerate(slots[i * n:(i + 1) * n])]
            for i in range(len(p.places))]
    turns = [math.degrees(float(r)) for r in (p.rotate or [])]  # per layer, repeated (schema: `rotate`, rad)
    turn = [turns[la % len(turns)] if turns else 0.0 for la in range(p.layers)]  # each layer's, deg
    for i in range(len(feet)):
        for j in range(i + 1, len(feet)):
            layers = sorted({la for la, a in feet[i] for lb, b in feet[j] if la == lb and not _apart(a, b)})
            if not layers:
                continue
            if all(abs(turn[la]) > 1e-9 for la in layers) and any(abs(t) <= 1e-9 for t in turn):  # turned only
                la = layers[0]
                right_angle = abs(turn[la] / 90 - round(turn[la] / 90)) < 1e-9
                rep.add(E, "CP134", f"pallet `{f.name}`: places {i + 1} and {j + 1} overlap by the part "
                        f"`{part.name}`'s footprint in layer {la + 1}, which `rotate` turns {turn[la]:g}° (its "
                        "unturned layers do not overlap)", loc + ("rotate",),
                        ("" if right_angle else "turn by 90° steps (a square pattern keeps its extent) or ")
                        + "move the places apart by the turned layer's extent")
            else:
                rep.add(E, "CP134", f"pallet `{f.name}`: places {i + 1} and {j + 1} overlap by the part "
                        f"`{part.name}`'s footprint: two pallets in one place", loc + ("places", j),
                        "move the place by at least the pallet's pattern")
            return
