"""Convex pieces of a concave mesh that keep its openings (#41; not yet used by the collision check, see below).

The slab hulls of :mod:`cellplan.safety.convex` contain a closed mesh but fill its concavities: a machine
enclosure's door opening becomes solid. Here the solid itself is cut: the closed mesh is intersected with boxes
(exactly, by manifold3d's booleans), and each part's convex hull contains that part, since the part's boundary,
cut faces included, is its own; the parts tile the solid, so the union of the hulls contains the solid, whatever
planes cut it (unlike the surface hulls of the slabs, whose proof needs parallel planes). A part whose hull exceeds
its volume by more than ``tolerance`` (a fraction of the hull, default :data:`TOLERANCE`) is split again, at the
plane of the candidates (its vertices' coordinate quantiles along each axis, and its middle) that leaves the
smallest summed hull volume, until every part passes or the pieces number :data:`MAX_PIECES`. Finally every
vertex of the mesh is checked to lie in some piece (within 10^-6 of the mesh's size: the booleans work in single
precision); a vertex outside is added to the piece nearest to it and that hull rebuilt, until all are inside.

To be wired in (safety/convex.py and safety/bodies.py, being edited by others when this was written): the mesh
obstacles', feeders' and links' pieces from :func:`decompose` when `collision.decomposition: cut` (tolerance a cell
setting), cached by the mesh's hash like the slab pieces, and a contact with a piece named "(convex piece k of n)".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TOLERANCE = 0.02  # a piece's hull may exceed the solid it holds by 2 % of its volume
MAX_PIECES = 64
CANDIDATES = 7  # quantile planes per axis tried at a split (with the middle)
LARGE = 5000  # a part of more vertices is tried at 3 planes per axis, its hulls scored on 2,000 of its vertices


def _sample(v, n: int = 2000):
    """At most ``n`` of the points ``v`` (their bounding box's extremes kept), to score a split, never to build."""
    if len(v) <= n:
        return v
    keep = np.unique(np.concatenate([v.argmin(axis=0), v.argmax(axis=0),
                                     np.random.default_rng(0).choice(len(v), n, replace=False)]))
    return v[keep]


@dataclass
class Decomposition:
    """The convex pieces of a mesh, how much growing they needed, and how much air their hulls hold."""

    pieces: list  # (vertices (N, 3), triangles (M, 3)) per convex piece
    grown: int  # vertices added to a piece so that every vertex of the mesh is inside
    excess: float  # summed hull volume / the solid's volume - 1


def _manifold(vertices, faces):
    import manifold3d as m3

    mesh = m3.Mesh(vert_properties=np.asarray(vertices, np.float32), tri_verts=np.asarray(faces, np.uint32))
    return m3.Manifold(mesh)


def _box(lo, hi):
    import manifold3d as m3

    return m3.Manifold.cube(tuple(float(x) for x in hi - lo)).translate(tuple(float(x) for x in lo))


def _part(solid, lo, hi):
    """(vertices, solid volume) of the solid within the box [lo, hi], or None when empty."""
    if np.any(hi - lo <= 0):
        return None
    p = solid ^ _box(lo, hi)
    if p.is_empty():
        return None
    v = np.asarray(p.to_mesh().vert_properties, float)[:, :3]
    return (v, float(p.volume()), p) if len(v) >= 4 and p.volume() > 0 else None


def _hull_volume(v) -> float:
    from scipy.spatial import ConvexHull, QhullError

    for options in (None, "Qt Qs"):
        try:
            return float(ConvexHull(v, qhull_options=options).volume)
        except (QhullError, ValueError):
            continue
    return 0.0


def _hull(v):
    from scipy.spatial import ConvexHull, QhullError

    try:
        h = ConvexHull(v)
    except QhullError:  # an unlucky initial simplex among many coplanar points: search them all, else joggle
        try:                # (by about 1e-11 of the size: far inside the enclosure check's 1e-6)
            h = ConvexHull(v, qhull_options="Qt Qs")
        except QhullError:
            h = ConvexHull(v, qhull_options="QJ")
    keep = np.unique(h.simplices)
    index = np.full(len(v), -1)
    index[keep] = np.arange(len(keep))
    return v[keep], index[h.simplices]


def _best_split(solid, lo, hi, v, tolerance: float = TOLERANCE):
    """The two halves (lo, hi, part) of the candidate split of the box [lo, hi] holding part vertices ``v`` whose
    halves' hulls are smallest in sum (to 0.1 % of the part's hull; among equals the one with more halves that
    need no further split: a hollow box peels its walls rather than slicing rings); None when no plane cuts it."""
    best = None
    whole = max(_hull_volume(v), 1e-300)
    for ax in range(3):
        u = np.unique(np.round(v[:, ax], 6))
        k = CANDIDATES if len(v) <= LARGE else 3
        qs = u if len(u) <= 4 * CANDIDATES else np.quantile(v[:, ax], np.linspace(0, 1, k + 2)[1:-1])
        cands = np.unique(np.round(np.append(qs, (v[:, ax].min() + v[:, ax].max()) / 2), 9))
        for c in cands:
            if not max(v[:, ax].min(), lo[ax]) + 1e-9 < c < min(v[:, ax].max(), hi[ax]) - 1e-9:
                continue
            h1, h2 = hi.copy(), lo.copy()
            h1[ax], h2[ax] = c, c
            a, b = _part(solid, lo, h1), _part(solid, h2, hi)
            hulls = [(_hull_volume(_sample(p[0])), p[1]) for p in (a, b) if p is not None]
            key = (round(sum(h for h, _ in hulls) / whole, 3), -sum(h - w <= tolerance * h for h, w in hulls))
            if best is None or key < best[0]:
                best = (key, (lo, h1, a), (h2, hi, b))
    return None if best is None else best[1:]


def decompose(vertices, faces, tolerance: float = TOLERANCE, max_pieces: int = MAX_PIECES) -> Decomposition:
    """Convex pieces whose union contains the closed mesh (``vertices`` (N, 3), ``faces`` (M, 3))."""
    V = np.asarray(vertices, float)
    solid = _manifold(V, faces)
    size = float(np.ptp(V, axis=0).max())
    pad = 1e-3 * size
    lo, hi = V.min(axis=0) - pad, V.max(axis=0) + pad
    first = _part(solid, lo, hi)
    todo = [(_hull_volume(first[0]) - first[1], lo, hi, first)] if first is not None else []
    done = []
    while todo:
        todo.sort(key=lambda c: -c[0])  # the part whose hull holds the most air first
        excess, lo, hi, (v, vol, part) = todo.pop(0)
        if excess <= tolerance * (excess + vol) or len(done) + len(todo) + 2 > max_pieces:
            done.append(v)
            continue
        split = _best_split(part, lo, hi, v, tolerance)
        if split is None:
            done.append(v)
            continue
        todo += [(_hull_volume(p[0]) - p[1], a, b, p) for a, b, p in split if p is not None]
    pieces = [_hull(v) for v in done]
    grown = _enclose(pieces, V, 1e-6 * size)
    total = sum(_hull_volume(p[0]) for p in pieces)
    return Decomposition(pieces, grown, total / max(float(solid.volume()), 1e-300) - 1)


def _planes(v, f):
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    n = np.cross(b - a, c - a)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    d = np.einsum("ij,ij->i", n, a)
    flip = n @ v.mean(axis=0) > d
    n[flip], d[flip] = -n[flip], -d[flip]
    return n, d


def outside(pieces, P, tol: float = 0.0) -> np.ndarray:
    """(len(P), len(pieces)): how far each point lies outside each piece (its largest plane excess; for a point
    more than ``tol`` outside the piece's bounding box, that distance, a lower bound of it)."""
    out = np.full((len(P), len(pieces)), np.inf)
    for k, (v, f) in enumerate(pieces):
        lo, hi = v.min(axis=0), v.max(axis=0)
        box = np.maximum(lo - P, P - hi).max(axis=1)  # outside the piece's box by this (a lower bound)
        near = box <= tol
        n, d = _planes(v, f)
        out[~near, k] = box[~near]
        if near.any():
            out[near, k] = (P[near] @ n.T - d).max(axis=1)
    return out


def _enclose(pieces, V, tol) -> int:
    """Grow the pieces until every vertex of ``V`` is inside one (within ``tol``); the vertices added."""
    P = np.unique(V, axis=0)
    grown = 0
    for _ in range(20):
        ex = outside(pieces, P, tol)
        bad = np.nonzero(ex.min(axis=1) > tol)[0]
        if not len(bad):
            return grown
        near = ex[bad].argmin(axis=1)
        for k in np.unique(near):
            v = np.concatenate([pieces[k][0], P[bad[near == k]]])
            pieces[k] = _hull(v)
        grown += len(bad)
    raise RuntimeError("the pieces could not be grown to contain the mesh")
