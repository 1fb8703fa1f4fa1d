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

import numpy as np

MAX_SLABS = 8
TOLERANCE = 1.05  # accept n slabs when their hull volume is within this factor of the best n
METHOD = "slabs-2"  # bump when the decomposition changes (cache keys)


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


def covering_pieces(mesh) -> list[tuple[np.ndarray, np.ndarray]]:
    """[C3] Convex pieces whose union contains the solid of ``mesh`` (a trimesh.Trimesh), as
    (vertices (N, 3), triangles (M, 3)) pairs in the mesh's frame and units.

    Parameters
    ----------
    mesh : trimesh.Trimesh

    Returns
    -------
    list of (ndarray (N, 3) float, ndarray (M, 3) int)
        One hull when the mesh is not closed or is nearly convex, else 2..MAX_SLABS.
    """
    import trimesh

    try:
        hull = mesh.convex_hull
    except Exception as exc:  # noqa: BLE001 - Qhull on degenerate points: the caller says what is not checked
        raise ValueError(f"its convex hull cannot be built ({type(exc).__name__})") from None
    if len(hull.faces) < 4:
        raise ValueError("its convex hull is degenerate")
    single = [(np.asarray(hull.vertices, float), np.asarray(hull.faces, int))]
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
    return [(np.asarray(h.vertices, float), np.asarray(h.faces, int)) for h in options[n]]


def to_bytes(pieces) -> bytes:
    """The pieces as one .npz payload (for the disk cache)."""
    import io

    buf = io.BytesIO()
    arrays = {}
    for i, (v, f) in enumerate(pieces):
        arrays[f"v{i}"], arrays[f"f{i}"] = np.asarray(v, np.float64), np.asarray(f, np.int64)
    np.savez(buf, n=np.array(len(pieces)), **arrays)
    return buf.getvalue()


MAX_PAYLOAD = 256 * 1024 * 1024  # bytes the arrays of a stored entry may expand to (a planted archive may declare GBs)


def covers(pieces, vertices: np.ndarray, tol: float) -> bool:
    """Whether every point of ``vertices`` (N, 3) lies in at least one of the convex ``pieces`` (within ``tol``,
    the mesh's units) and the pieces' bounding box is the points' own: what :func:`covering_pieces` promises of a
    mesh's vertices, checked on a stored entry before it is trusted (a planted entry cannot shrink a body)."""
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


def from_bytes(data: bytes, bound: float = 1e6) -> list[tuple[np.ndarray, np.ndarray]]:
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
        if not 1 <= n <= MAX_SLABS:
            raise ValueError("piece count")
        out = []
        for i in range(n):
            v, f = z[f"v{i}"], z[f"f{i}"]
            if (v.ndim != 2 or v.shape[1] != 3 or len(v) < 4 or not np.isfinite(v).all() or np.abs(v).max() > bound
                    or f.ndim != 2 or f.shape[1] != 3 or len(f) < 4 or f.min() < 0 or f.max() >= len(v)):
                raise ValueError("piece shape")
            out.append((v.astype(float), f.astype(int)))
    return out
