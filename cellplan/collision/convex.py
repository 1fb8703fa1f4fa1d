"""Convex pieces that cover a mesh ([C3]): parallel slabs, each by its convex hull.

One convex hull of a long, bent link (an upper arm with a joint housing at each end)
bridges the bend and touches what the real link clears. V-HACD and CoACD approximate a
mesh by convex pieces but do not promise to *contain* it, and a piece that leaves part of
the link out makes a distance that is no longer a lower bound. So the pieces are made here,
the one way that provably covers the solid:

cut a closed (watertight) mesh by parallel planes u·x = c_i across its longest axis u and
take the convex hull of the surface within each slab (the cut vertices included). The
solid within the slab is bounded by that surface and by its cross-sections on the two
planes; each cross-section is bounded by the cut curve, which belongs to the slab's
surface, so it lies in the hull of that surface — and with it the whole solid within the
slab. The union of the slab hulls therefore contains the solid. (With planes that meet,
as in a recursive split, the corner where three planes meet inside the solid belongs to no
surface piece, and the proof fails: parallel planes only.)

The number of slabs is the smallest n ≤ ``MAX_SLABS`` whose hulls' summed volume is within
5 % of the best of them (a mesh that is nearly convex keeps its single hull). A mesh that is
not closed has no inside to cover: its single hull, as before.
"""

from __future__ import annotations

from typing import Any

import numpy as np

MAX_SLABS = 8
TOLERANCE = 1.05  # accept n slabs when their hull volume is within this factor of the best n
METHOD = "pieces-3"  # bump when the decomposition changes (cache keys): slabs, or a concave mesh's cut pieces (#41)
KINDS = ("slabs", "exact", "open", "cut")  # collision.meshpieces: what the pieces are (a contact says so)


class Pieces(list[tuple[np.ndarray, np.ndarray]]):
    """A list of convex pieces (vertices (N, 3), triangles (M, 3)) and the axis ``axis`` (3,) of the planes that cut
    the slabs (None: one piece): what :func:`covers` splits a mesh's triangles by. ``kind`` "cut": the pieces of
    collision.concave, each holding the solid within its box of ``boxes`` (K, 2, 3) (the boxes tile one box)."""

    axis: np.ndarray | None
    kind: str  # one of KINDS
    boxes: np.ndarray | None

    def __init__(self, pieces=(), axis=None, kind: str = "slabs", boxes=None):
        super().__init__(pieces)
        self.axis = None if axis is None else np.asarray(axis, float)
        self.kind = kind
        self.boxes = None if boxes is None else np.asarray(boxes, float).reshape(-1, 2, 3)


def _slabs(mesh, u: np.ndarray, n: int) -> list | None:
    """Hull of the surface within each of ``n`` equal slabs along ``u``; None when a slab has no volume."""
    proj = np.asarray(mesh.vertices) @ u
    lo, hi = float(proj.min()), float(proj.max())
    cuts = np.linspace(lo, hi, n + 1)
    out = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        piece = mesh
        if a > lo:
            piece = piece.slice_plane(u * a, u, cap=False)
        if piece is not None and len(piece.faces) and b < hi:
            piece = piece.slice_plane(u * b, -u, cap=False)
        if piece is None or len(piece.faces) == 0:
            continue  # a gap between parts of the mesh: nothing of the solid lies there
        try:
            hull = piece.convex_hull
        except Exception:  # noqa: BLE001 - Qhull on a flat piece
            return None
        if hull.volume <= 0:
            return None
        out.append(hull)
    return out or None


def covering_pieces(mesh) -> Pieces:
    """[C3] Convex pieces whose union contains the solid of ``mesh`` (a trimesh.Trimesh), as
    (vertices (N, 3), triangles (M, 3)) pairs in the mesh's frame and units.

    Parameters
    ----------
    mesh : trimesh.Trimesh

    Returns
    -------
    Pieces: a list of (ndarray (N, 3) float, ndarray (M, 3) int)
        One hull when the mesh is not closed or is nearly convex, else 2..MAX_SLABS.
    """
    import trimesh

    try:
        hull = mesh.convex_hull
    except Exception as exc:  # noqa: BLE001 - Qhull on degenerate points: the caller says what is not checked
        raise ValueError(f"its convex hull cannot be built ({type(exc).__name__})") from None
    if len(hull.faces) < 4:
        raise ValueError("its convex hull is degenerate")
    single = Pieces([(np.asarray(hull.vertices, float), np.asarray(hull.faces, int))])
    if not mesh.is_watertight or len(mesh.faces) < 8 or hull.volume <= 0:
        return single
    if hull.volume <= abs(float(mesh.volume)) * (1 + 1e-9):
        return single  # the mesh is convex: its own hull
    T, extents = trimesh.bounds.oriented_bounds(mesh)
    u = np.linalg.inv(T)[:3, int(np.argmax(extents))]
    u = u * (1.0 if u[np.argmax(np.abs(u))] > 0 else -1.0)  # one sign: the same pieces every run
    options = {1: [hull]}
    for n in range(2, MAX_SLABS + 1):
        hs = _slabs(mesh, u, n)
        if hs is not None:
            options[n] = hs
    volume = {n: sum(h.volume for h in hs) for n, hs in options.items()}
    best = min(volume.values())
    n = min(k for k, v in volume.items() if v <= TOLERANCE * best)
    return Pieces([(np.asarray(h.vertices, float), np.asarray(h.faces, int)) for h in options[n]],
                  u if n > 1 else None)


def to_bytes(pieces) -> bytes:
    """The pieces as one .npz payload (for the disk cache)."""
    import io

    buf = io.BytesIO()
    arrays: dict[str, Any] = {}  # arrays; Any, else mypy checks them against savez's allow_pickle: bool (no key is)
    for i, (v, f) in enumerate(pieces):
        arrays[f"v{i}"], arrays[f"f{i}"] = np.asarray(v, np.float64), np.asarray(f, np.int64)
    if getattr(pieces, "axis", None) is not None:
        arrays["axis"] = np.asarray(pieces.axis, np.float64)
    if getattr(pieces, "boxes", None) is not None:
        arrays["boxes"] = np.asarray(pieces.boxes, np.float64)
    arrays["kind"] = np.array(KINDS.index(getattr(pieces, "kind", "slabs")))
    np.savez(buf, n=np.array(len(pieces)), **arrays)
    return buf.getvalue()


MAX_CUT = 64  # pieces of a cut entry (collision.concave.MAX_PIECES)
MAX_PAYLOAD = 256 * 1024 * 1024  # bytes the arrays of a stored entry may expand to (a planted archive may declare GBs)


def covers(pieces, vertices: np.ndarray, tol: float) -> bool:
    """Whether every point of ``vertices`` (N, 3) lies in at least one of the convex ``pieces`` (within ``tol``,
    the mesh's units) and the pieces' bounding box is the points' own: what :func:`covering_pieces` promises of a
    mesh's vertices; necessary, not sufficient (pieces at a box's corners pass it): a stored entry is checked
    by :func:`covers_triangles`."""
    V = np.unique(np.asarray(vertices, float).reshape(-1, 3), axis=0)  # an STL repeats each vertex ~6 times
    inside = np.zeros(len(V), bool)
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for v, f in pieces:
        v = np.asarray(v, float)
        lo, hi = np.minimum(lo, v.min(axis=0)), np.maximum(hi, v.max(axis=0))
        a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n, axis=1)
        keep = norm > 1e-12 * max(1.0, float(np.abs(v).max()) ** 2)
        n, a = n[keep] / norm[keep, None], a[keep]
        d = np.einsum("ij,ij->i", n, a)
        centre = v.mean(axis=0)
        flip = n @ centre > d  # outward normals whatever the triangles' winding
        n[flip], d[flip] = -n[flip], -d[flip]
        rest = ~inside
        if rest.any():
            inside[rest] = np.all(V[rest] @ n.T <= d + tol, axis=1)
    box_ok = np.allclose(lo, V.min(axis=0), atol=tol) and np.allclose(hi, V.max(axis=0), atol=tol)
    return bool(inside.all() and box_ok)


def _hull(points: np.ndarray, options: str | None = None):
    """scipy's ConvexHull of ``points`` (N, 3), or None when they span no volume."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return ConvexHull(points, qhull_options=options)
    except (QhullError, ValueError):
        return None


def _planes(v: np.ndarray, tol: float) -> np.ndarray | None:
    """The planes (K, 4) of conv(``v``), n·x + e <= 0 inside, or None when ``v`` spans no volume. Joggled input
    ('QJ': each facet simplicial, no merging of nearly coplanar facets; many times faster on finely tessellated
    round parts) unless a plane misses its facet's own vertices by more than a thousandth of ``tol``, then exact.
    The joggled hull lies within the joggle J of conv(v), and a plane's miss at its own vertices is its points'
    joggle along it: over thousands of facets about J, so what passes lies within about 1.002 ``tol``."""
    h = _hull(v, "QJ")
    if h is not None:
        own = np.einsum("kij,kj->ki", v[h.simplices], h.equations[:, :3]) + h.equations[:, 3:]
        if float(np.abs(own).max()) <= 1e-3 * tol:  # each plane through its facet's own (unjoggled) vertices
            return h.equations
    h = _hull(v)
    return None if h is None else h.equations


def _all_inside(v: np.ndarray, eq: np.ndarray, S: np.ndarray, tol: float) -> bool:
    """Whether every point of ``S`` lies in conv(``v``) (its hull's planes ``eq``: n·x + e <= 0) within ``tol``:
    conv(v ∪ S) lies in that convex set iff its vertices do, and those are few (the hull of the union, qhull).
    A point that is one of ``v`` or within ``tol`` of one is inside without its planes."""
    from scipy.spatial import cKDTree

    def rows(a):
        return np.ascontiguousarray(a, np.float64).view(np.dtype((np.void, 24))).ravel()

    S = S[~np.isin(rows(S), rows(v))]  # a mesh vertex that is a hull vertex
    if not len(S):
        return True
    both = _hull(np.vstack([v, S]))
    if both is None:
        return False
    extreme = both.points[both.vertices[both.vertices >= len(v)]]
    if len(extreme):
        extreme = extreme[~np.isfinite(cKDTree(v).query(extreme, distance_upper_bound=tol)[0])]
    return bool(_in_planes(extreme, eq, tol).all())


def _in_planes(P: np.ndarray, eq: np.ndarray, tol: float) -> np.ndarray:
    """Whether each point of ``P`` (N, 3) is within ``tol`` inside every plane of ``eq`` (K, 4), in chunks."""
    out = np.zeros(len(P), bool)
    step = 1 + 4_000_000 // len(eq)
    for i in range(0, len(P), step):
        out[i:i + step] = np.all(P[i:i + step] @ eq[:, :3].T + eq[:, 3] <= tol, axis=1)
    return out


def covers_triangles(pieces, triangles: np.ndarray, tol: float) -> bool:
    """Whether the convex ``pieces`` contain every triangle of a mesh (``triangles`` (M, 3, 3), within ``tol``, the
    mesh's units) and their bounding box is the mesh's: what :func:`covering_pieces` promises, checked on a stored
    entry before it is trusted (not even a signed entry can shrink a body). A piece is the convex hull of its
    vertices (what fcl measures), whatever triangles the entry lists.

    The planes u·x = c through each piece's extent along the entry's axis u (``pieces.axis``; one piece needs
    none) cut every triangle into parts, convex polygons whose vertices are the triangle's own and its edges'
    crossings of the planes. Each part between two planes must lie in a piece whose extent spans them, so
    all its vertices in that piece: a convex piece contains a polygon iff it contains its vertices. Whatever
    the axis, the parts make up the triangle, so a forged axis cannot pass a triangle that is not covered;
    with the axis of the decomposition each part lies in its slab's hull. Each piece is tested once, on all
    the points assigned to it (:func:`_all_inside`)."""
    T = np.asarray(triangles, float).reshape(-1, 3, 3)
    axis = getattr(pieces, "axis", None)
    if not len(pieces) or not len(T) or (len(pieces) > 1 and axis is None):
        return False
    axis = np.array([1.0, 0.0, 0.0]) if axis is None else np.asarray(axis, float)
    V, inv = np.unique(T.reshape(-1, 3), axis=0, return_inverse=True)  # an STL repeats each vertex ~6 times
    inv = inv.reshape(-1, 3)
    verts = [np.asarray(v, float) for v, _ in pieces]
    lo_box = np.min([v.min(axis=0) for v in verts], axis=0)
    hi_box = np.max([v.max(axis=0) for v in verts], axis=0)
    if not (np.allclose(lo_box, V.min(axis=0), atol=tol) and np.allclose(hi_box, V.max(axis=0), atol=tol)):
        return False
    hulls = [_planes(v, tol) for v in verts]
    ext = np.array([[(v @ axis).min(), (v @ axis).max()] for v in verts])  # each piece's extent along the axis
    cuts: list[float] = []
    for c in np.sort(ext.ravel()):  # planes closer than tol are one
        if not cuts or c > cuts[-1] + tol:
            cuts.append(float(c))
    sv = V @ axis
    if sv.min() < cuts[0] - tol or sv.max() > cuts[-1] + tol:
        return False  # beyond every piece along the axis
    near = np.abs(np.asarray(cuts)[:, None] - sv).argmin(axis=0)
    on = np.abs(sv - np.asarray(cuts)[near]) <= tol
    sv[on] = np.asarray(cuts)[near[on]]  # within tol of a plane: on it (the parts split by an affine s all the same)
    s = sv[inv]  # (M, 3)
    if len(cuts) == 1:
        cuts.append(cuts[0])
    smin, smax = s.min(axis=1), s.max(axis=1)
    flat = smin == smax  # in one plane across the axis: in the one interval (lo, hi] that holds it
    in_cut = flat & np.isin(smin, cuts)
    if in_cut.any():  # in a cutting plane itself: wholly in either piece beside it
        idx, back = np.unique(inv[in_cut], return_inverse=True)
        ok = np.zeros(int(in_cut.sum()), bool)
        for eq in hulls:
            if eq is not None:
                inside = _in_planes(V[idx], eq, tol)
                ok |= inside[back.reshape(-1, 3)].all(axis=1)
        if not ok.all():
            return False
    points: list[list[np.ndarray]] = [[] for _ in pieces]  # per piece: the points it must hold
    last = len(cuts) - 2
    for k in range(last + 1):  # the first interval reaches down to -inf, the last up to +inf
        lo, hi = cuts[k], cuts[k + 1]
        part = np.where(flat, ((smin > lo) | (k == 0)) & ((smin <= hi) | (k == last)),
                        ((smax > lo) | (k == 0)) & ((smin < hi) | (k == last))) & ~in_cut
        if not part.any():
            continue
        owner = [j for j, (a, b) in enumerate(ext) if a <= lo + tol and hi <= b + tol]
        if not owner or hulls[owner[0]] is None:
            return False  # a part of a triangle where no piece is
        idx = np.unique(inv[part])
        keep = np.ones(len(idx), bool)
        if k > 0:
            keep &= sv[idx] >= lo
        if k < last:
            keep &= sv[idx] <= hi
        got = [V[idx[keep]]]
        t, st = T[part], s[part]
        for c, inner in ((lo, k > 0), (hi, k < last)):
            if not inner:
                continue
            for i, j in ((0, 1), (1, 2), (2, 0)):
                a, b = st[:, i] - c, st[:, j] - c
                cross = a * b < 0
                w = (a[cross] / (a[cross] - b[cross]))[:, None]
                got.append(t[cross, i] + w * (t[cross, j] - t[cross, i]))
        points[owner[0]].extend(got)
    for v, eq, held in zip(verts, hulls, points):  # a piece given points has its planes (eq is None: never)
        if held and (eq is None or not _all_inside(v, eq, np.vstack(held), tol)):
            return False
    return True


def from_bytes(data: bytes, bound: float = 1e6) -> Pieces:
    """Pieces back from :func:`to_bytes`; ValueError unless the arrays expand to at most :data:`MAX_PAYLOAD`,
    every array has its shape, finite vertices within ``bound`` and triangles that index them."""
    import io
    import zipfile

    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            if sum(i.file_size for i in zf.infolist()) > MAX_PAYLOAD:
                raise ValueError("entry larger than its limit")
    except zipfile.BadZipFile:
        raise ValueError("not an archive") from None
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        n = int(z["n"])
        boxes = z["boxes"] if "boxes" in z.files else None
        if not 1 <= n <= (MAX_SLABS if boxes is None else MAX_CUT):
            raise ValueError("piece count")
        if boxes is not None and (boxes.shape != (n, 2, 3) or not np.isfinite(boxes).all()
                                  or np.abs(boxes).max() > bound or not np.all(boxes[:, 1] > boxes[:, 0])):
            raise ValueError("piece boxes")
        out = []
        for i in range(n):
            v, f = z[f"v{i}"], z[f"f{i}"]
            if (v.ndim != 2 or v.shape[1] != 3 or len(v) < 4 or not np.isfinite(v).all() or np.abs(v).max() > bound
                    or f.ndim != 2 or f.shape[1] != 3 or len(f) < 4 or f.min() < 0 or f.max() >= len(v)):
                raise ValueError("piece shape")
            out.append((v.astype(float), f.astype(int)))
        axis = z["axis"] if "axis" in z.files else None
        if axis is not None and (axis.shape != (3,) or not np.isfinite(axis).all()
                                 or not abs(float(np.linalg.norm(axis)) - 1) < 1e-6):
            raise ValueError("slab axis")
        kind = int(z["kind"]) if "kind" in z.files else 0
        if not 0 <= kind < len(KINDS) or (KINDS[kind] == "cut") != (boxes is not None):
            raise ValueError("piece kind")
    return Pieces(out, axis, KINDS[kind], boxes)
