"""Convex pieces of a concave mesh that keep its openings ([C3], #41; used by the collision check through
:mod:`cellplan.collision.meshpieces` when a mesh's slab hulls hold more air than `collision.decomposition_tolerance`).

The slab hulls of :mod:`cellplan.collision.convex` contain a closed mesh but fill its concavities: a machine
enclosure's door opening becomes solid. Here the solid itself is cut: the closed mesh is intersected with boxes
(exactly, by manifold3d's booleans), and each part's convex hull contains that part, since the part's boundary,
cut faces included, is its own; the parts tile the solid, so the union of the hulls contains the solid, whatever
planes cut it (unlike the surface hulls of the slabs, whose proof needs parallel planes). A part whose hull exceeds
its volume by more than ``tolerance`` (a fraction of the hull, default :data:`TOLERANCE`) is split again, at the
plane of the candidates (its vertices' coordinate quantiles along each axis, and its middle) that leaves the
smallest summed hull volume (scored from the part's mesh, :func:`_halves`; only the chosen plane is cut by
booleans), until every part passes or the pieces number :data:`MAX_PIECES`. Finally each piece is proven to hold
the solid within its box on the mesh's own double-precision triangles (:func:`uncovered`: the booleans work in
single precision) and grown by what it misses until it holds it (:func:`grow`), within 10^-6 of the mesh's size.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TOLERANCE = 0.02  # a piece's hull may exceed the solid it holds by 2 % of its volume
MAX_PIECES = 64
CANDIDATES = 7  # quantile planes per axis tried at a split (with the middle)
SCORE = 2000  # points (of a side's vertices, and of the cut's) whose hull scores a candidate plane (never builds)
BUILDS = 0  # decompositions made in this process (what the cache saves: tests count it)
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
    grown: int  # points added to a piece so that the solid within its box is inside (:func:`grow`)
    excess: float  # summed hull volume / the solid's volume - 1
    boxes: np.ndarray | None = None  # (K, 2, 3): piece k holds the solid within boxes[k] (they tile one box)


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


def _halves(mv, mf, total: float, ax: int, c: float) -> list:
    """[(hull volume, solid volume)] of the part (its closed mesh: vertices ``mv``, triangles ``mf``, volume
    ``total``) below and above the plane x[ax] = c, without a boolean: each half's hull is that of the vertices on
    its side and the surface edges' crossings of the plane (the cut face's vertices); the lower half's volume is
    the divergence theorem's sum over its clipped surface about a point on the plane (the cut face adds nothing)."""
    T = mv[mf] - np.eye(3)[ax] * c  # the plane at coordinate 0
    inn = T[:, :, ax] <= 0
    k = inn.sum(axis=1)

    def vol(a, b, d):
        return float(np.einsum("ij,ij->i", a, np.cross(b, d)).sum()) / 6

    def rolled(mask, first):  # those triangles, rolled so that the vertex on side `first` comes first
        t, f = T[mask], inn[mask]
        idx = (np.argmax(f == first, axis=1)[:, None] + np.arange(3)) % 3
        return np.take_along_axis(t, idx[:, :, None], axis=1)

    def cut(a, b):
        return a + (a[:, ax] / (a[:, ax] - b[:, ax]))[:, None] * (b - a)

    sign = 1.0 if vol(T[:, 0], T[:, 1], T[:, 2]) >= 0 else -1.0
    low = vol(T[k == 3, 0], T[k == 3, 1], T[k == 3, 2])
    t = rolled(k == 1, True)
    a1, a2 = cut(t[:, 0], t[:, 1]), cut(t[:, 0], t[:, 2])
    low += vol(t[:, 0], a1, a2)
    t = rolled(k == 2, False)
    b1, b2 = cut(t[:, 0], t[:, 1]), cut(t[:, 0], t[:, 2])
    low += vol(b1, t[:, 1], t[:, 2]) + vol(b1, t[:, 2], b2)
    low *= sign
    # the hulls' points: vertices strictly on a side, on-plane vertices of triangles reaching that side (or lying
    # in the plane with the solid on that side), and the crossings of edges from one side to the other
    x = mv[:, ax] - c
    eps = 1e-6 * max(1.0, float(np.abs(mv).max()))
    sv = np.where(x < -eps, -1, np.where(x > eps, 1, 0))
    S = sv[mf]
    ea, eb = mf.ravel(), np.roll(mf, -1, axis=1).ravel()
    cr = sv[ea] * sv[eb] < 0
    A, B = mv[ea[cr]], mv[eb[cr]]
    X = _sample(A + ((c - A[:, ax]) / (B[:, ax] - A[:, ax]))[:, None] * (B - A), SCORE)
    flat = np.all(S == 0, axis=1)
    up_normal = sign * np.cross(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0])[:, ax] > 0
    out = []
    for side, w, solid_side in ((-1, low, up_normal), (1, total - low, ~up_normal)):
        near = np.zeros(len(mv), bool)
        tri = np.any(S == side, axis=1) | (flat & solid_side)
        near[mf[tri].ravel()] = True
        P = np.vstack([_sample(mv[(sv == side) | (near & (sv == 0))], SCORE), X])
        out.append((_hull_volume(P) if len(P) >= 4 else 0.0, w))
    return out


def _best_split(solid, lo, hi, v, tolerance: float = TOLERANCE, whole: float | None = None):
    """The two halves (lo, hi, part) of the candidate split of the box [lo, hi] holding part vertices ``v`` whose
    halves' hulls are smallest in sum (to 0.1 % of the part's hull; among equals the one with more halves that
    need no further split: a hollow box peels its walls rather than slicing rings); None when no plane cuts it.
    The candidates are scored from the part's mesh (:func:`_halves`); only the best is cut by booleans."""
    best = None
    whole = max(_hull_volume(v) if whole is None else whole, 1e-300)  # the part's hull volume
    m = solid.to_mesh()
    mv, mf, total = np.asarray(m.vert_properties, float)[:, :3], np.asarray(m.tri_verts, int), float(solid.volume())
    for ax in range(3):
        u = np.unique(np.round(v[:, ax], 6))
        k = CANDIDATES if len(v) <= LARGE else 3
        qs = u if len(u) <= 4 * CANDIDATES else np.quantile(v[:, ax], np.linspace(0, 1, k + 2)[1:-1])
        cands = np.unique(np.round(np.append(qs, (v[:, ax].min() + v[:, ax].max()) / 2), 9))
        for c in cands:
            if not max(v[:, ax].min(), lo[ax]) + 1e-9 < c < min(v[:, ax].max(), hi[ax]) - 1e-9:
                continue
            hulls = _halves(mv, mf, total, ax, float(c))
            key = (round(sum(h for h, _ in hulls) / whole, 3), -sum(h - w <= tolerance * h for h, w in hulls))
            if best is None or key < best[0]:
                best = (key, ax, float(c))
    if best is None:
        return None
    _, ax, c = best
    h1, h2 = hi.copy(), lo.copy()
    h1[ax], h2[ax] = c, c
    return (lo, h1, _part(solid, lo, h1)), (h2, hi, _part(solid, h2, hi))


def decompose(vertices, faces, tolerance: float = TOLERANCE, max_pieces: int = MAX_PIECES) -> Decomposition:
    """Convex pieces whose union contains the closed mesh (``vertices`` (N, 3), ``faces`` (M, 3)), each with the box
    it holds the solid of (the boxes tile the mesh's bounding box grown by 10^-3 of its size)."""
    global BUILDS
    BUILDS += 1
    V = np.asarray(vertices, float)
    solid = _manifold(V, faces)
    size = float(np.ptp(V, axis=0).max())
    pad = 1e-3 * size
    lo, hi = V.min(axis=0) - pad, V.max(axis=0) + pad
    first = _part(solid, lo, hi)
    todo = [(_hull_volume(first[0]) - first[1], lo, hi, first)] if first is not None else []
    done: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (part vertices, box lo, box hi)
    while todo:
        todo.sort(key=lambda c: -c[0])  # the part whose hull holds the most air first
        excess, lo, hi, (v, vol, part) = todo.pop(0)
        if excess <= tolerance * (excess + vol) or len(done) + len(todo) + 2 > max_pieces:
            done.append((v, lo, hi))
            continue
        split = _best_split(part, lo, hi, v, tolerance, excess + vol)
        if split is None or any(p is None for _, _, p in split):  # a half without volume: the part is one piece
            done.append((v, lo, hi))
            continue
        todo += [(_hull_volume(p[0]) - p[1], a, b, p) for a, b, p in split]
    pieces = [_hull(v) for v, _, _ in done]
    boxes = np.array([(a, b) for _, a, b in done], float).reshape(-1, 2, 3)
    T = V[np.asarray(faces, int)]
    grown = grow(pieces, boxes, T, 1e-6 * size)
    total = sum(_hull_volume(p[0]) for p in pieces)
    return Decomposition(pieces, grown, total / max(float(solid.volume()), 1e-300) - 1, boxes)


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


def _winding(P, T) -> np.ndarray:
    """The winding number of the closed triangle mesh ``T`` (M, 3, 3) about each point of ``P`` (K, 3): 1 inside,
    0 outside (the solid angles of the triangles, van Oosterom and Strackee's formula, summed / 4π)."""
    out = np.zeros(len(P))
    for i in range(0, len(P), 8):
        a, b, c = (T[None, :, j, :] - P[i:i + 8, None, :] for j in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
        num = np.einsum("kmi,kmi->km", a, np.cross(b, c))
        den = la * lb * lc + np.einsum("kmi,kmi->km", a, b) * lc + np.einsum("kmi,kmi->km", a, c) * lb \
            + np.einsum("kmi,kmi->km", b, c) * la
        out[i:i + 8] = np.abs(2 * np.arctan2(num, den).sum(axis=1) / (4 * np.pi))
    return out


def box_points(T, lo, hi, tol: float, bounds=None) -> np.ndarray:
    """The points whose convex hull holds the surface of the triangles ``T`` (M, 3, 3) within the box [lo, hi]: the
    vertices of each triangle's part in the box (a convex polygon: the triangle's vertices in the box, its edges'
    crossings of the box's faces, the box's edges' crossings of the triangle), within ``tol``. ``bounds``: the
    triangles' (min, max) corners, (M, 3) each, when known."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    tmin, tmax = (T.min(axis=1), T.max(axis=1)) if bounds is None else bounds
    T = T[np.all((tmax >= lo - tol) & (tmin <= hi + tol), axis=1)]
    if not len(T):
        return np.empty((0, 3))

    def inside(X, skip=None):
        k = [a for a in range(3) if a != skip]
        return np.all((X[:, k] >= lo[k] - tol) & (X[:, k] <= hi[k] + tol), axis=1)

    out = [T.reshape(-1, 3)[inside(T.reshape(-1, 3))]]
    A, B = T.reshape(-1, 3), np.roll(T, -1, axis=1).reshape(-1, 3)  # every edge of every triangle
    for ax in range(3):
        for c in (lo[ax], hi[ax]):
            da, db = A[:, ax] - c, B[:, ax] - c
            x = da * db < 0
            X = A[x] + (da[x] / (da[x] - db[x]))[:, None] * (B[x] - A[x])
            X[:, ax] = c
            out.append(X[inside(X, ax)])
        o1, o2 = [a for a in range(3) if a != ax]  # the 4 box edges along ax, against every triangle
        p, q, r = T[:, 0], T[:, 1], T[:, 2]
        det = (q[:, o1] - p[:, o1]) * (r[:, o2] - p[:, o2]) - (r[:, o1] - p[:, o1]) * (q[:, o2] - p[:, o2])
        ok = np.abs(det) > 1e-12 * max(1.0, float(np.abs(T).max())) ** 2  # edge-on: its points are the faces'
        for c1 in (lo[o1], hi[o1]):
            for c2 in (lo[o2], hi[o2]):
                with np.errstate(divide="ignore", invalid="ignore"):
                    u = ((c1 - p[:, o1]) * (r[:, o2] - p[:, o2]) - (r[:, o1] - p[:, o1]) * (c2 - p[:, o2])) / det
                    w = ((q[:, o1] - p[:, o1]) * (c2 - p[:, o2]) - (c1 - p[:, o1]) * (q[:, o2] - p[:, o2])) / det
                    hit = ok & (u >= -1e-12) & (w >= -1e-12) & (u + w <= 1 + 1e-12)
                X = p[hit] + u[hit, None] * (q[hit] - p[hit]) + w[hit, None] * (r[hit] - p[hit])
                X[:, o1], X[:, o2] = c1, c2
                out.append(X[(X[:, ax] >= lo[ax] - tol) & (X[:, ax] <= hi[ax] + tol)])
    return np.concatenate(out)


def uncovered(pieces, boxes, T, tol: float) -> list:
    """[(k, points)]: what of the solid of the closed mesh ``T`` (M, 3, 3) within box k of ``boxes`` (K, 2, 3) lies
    outside piece k (more than ``tol``); empty: the pieces contain the solid, when the boxes tile a box that holds
    the mesh (checked here too: else [(-1, the mesh's vertices)]).

    Proof: the solid within a box is compact, so it lies in the hull of its boundary: the surface within the box
    and the solid's cross-sections on the box's faces. A triangle's part in the box is the hull of the points of
    :func:`box_points`; a cross-section on a face is bounded by the surface (those points) and by the face's edges
    within the solid, segments between crossings of the surface (those points again) and the box's corners inside
    the solid (winding number). So the solid within box k lies in piece k iff all these points do (a convex
    piece holds a set iff it holds the vertices of its hull). Each box is taken shrunk by 2 ``tol`` (what of the
    solid lies on a face two boxes share may be either's): a sliver thinner than 4 ``tol`` along a face is not
    proven; ``tol`` is 10^-6 of the mesh's size."""
    boxes = np.asarray(boxes, float).reshape(-1, 2, 3)
    lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
    V = T.reshape(-1, 3)
    vol = np.prod(boxes[:, 1] - boxes[:, 0], axis=1)
    over = [(i, j) for i in range(len(boxes)) for j in range(i + 1, len(boxes))
            if np.all(np.minimum(boxes[i, 1], boxes[j, 1]) - np.maximum(boxes[i, 0], boxes[j, 0]) > tol)]
    if (len(boxes) != len(pieces) or over or np.any(V < lo - tol) or np.any(V > hi + tol)
            or abs(vol.sum() - np.prod(hi - lo)) > 1e-9 * np.prod(hi - lo)):
        return [(-1, V)]
    out = []
    bounds = (T.min(axis=1), T.max(axis=1))
    for k, (v, f) in enumerate(pieces):
        b = boxes[k]
        a, z = b[0] + 2 * tol, b[1] - 2 * tol  # shrunk: what lies on a face it shares is its neighbour's as well
        a, z = np.where(a < z, a, (b[0] + b[1]) / 2), np.where(a < z, z, (b[0] + b[1]) / 2)
        c = np.array([(a[0] if i else z[0], a[1] if j else z[1], a[2] if m else z[2])
                      for i in (0, 1) for j in (0, 1) for m in (0, 1)])
        c = c[np.all((c >= V.min(axis=0)) & (c <= V.max(axis=0)), axis=1)]  # beyond the mesh's box: outside
        if len(c):
            c = c[_winding(c, T) > 0.25]
        P = np.unique(np.vstack([box_points(T, a, z, tol, bounds), c]), axis=0)
        if len(P):
            bad = _beyond(v, f, P, tol)
            if len(bad):
                out.append((k, bad))
    return out


def _beyond(v, f, P, tol: float) -> np.ndarray:
    """The points of ``P`` that decide whether conv(``v``) (triangles ``f``) holds them all within ``tol``: those
    of the vertices of conv(v ∪ P) that are more than ``tol`` outside (none: it holds them; the tol-neighbourhood
    of a convex set is convex, so a point that is no such vertex lies within tol of conv(v ∪ the rest))."""
    from scipy.spatial import ConvexHull, QhullError

    from scipy.spatial import cKDTree

    try:
        h = ConvexHull(np.vstack([v, P]))
        cand = P[h.vertices[h.vertices >= len(v)] - len(v)]
    except (QhullError, ValueError):
        cand = P
    if len(cand):  # within tol of one of the piece's own vertices: inside without its planes
        cand = cand[~np.isfinite(cKDTree(v).query(cand, distance_upper_bound=tol)[0])]
    return cand[outside([(v, f)], cand, tol)[:, 0] > tol] if len(cand) else cand


def grow(pieces, boxes, T, tol: float) -> int:
    """Grow each piece by what of the solid within its box it misses (:func:`uncovered`) until it misses nothing;
    the points added."""
    grown = 0
    for _ in range(4):
        miss = uncovered(pieces, boxes, T, tol)
        if not miss:
            return grown
        for k, P in miss:
            if k < 0:
                raise RuntimeError("the boxes of the pieces do not tile the mesh's bounding box")
            pieces[k] = _hull(np.concatenate([pieces[k][0], P]))
            grown += len(P)
    raise RuntimeError("the pieces could not be grown to contain the mesh")
