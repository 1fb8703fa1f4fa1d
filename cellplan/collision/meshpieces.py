"""A mesh file as the convex pieces the certified check measures ([C3], docs/collision.md "Concave meshes"), and
what a piece is called in a contact (#41).

A closed mesh is first covered by the slab hulls of :mod:`cellplan.collision.convex` (cheap, proven to contain it).
When their hulls hold more air than ``collision.decomposition_tolerance`` allows (a fraction of their volume that
is not the mesh's solid; default :data:`TOLERANCE`), they fill a concavity a robot may work in (a machine's door
opening): the mesh is then cut into convex pieces by :func:`cellplan.collision.concave.decompose` (each piece's hull
within the tolerance of the solid it holds, up to 64 pieces), and those pieces are checked to contain the solid
within their boxes (:func:`cellplan.collision.concave.uncovered`) and grown until they do. A mesh that is not closed
has no solid: its hull, as before. Either way the pieces are kept in the disk cache under the mesh file's SHA-256,
the method and the tolerance, and a stored entry is trusted only when it still contains the mesh (the slabs:
every triangle, :func:`cellplan.collision.convex.covers_triangles`; the cut pieces: the solid in every box).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .convex import Pieces

SLAB_FACES = 20_000  # larger meshes are not tried as slabs (build)
TOLERANCE = 0.10  # the schema's default of collision.decomposition_tolerance (the UR slab hulls are 0-8 % air)


def cache_key(digest: str, tolerance: float) -> str:
    """The disk cache's key of a mesh file's pieces: the method, the file's SHA-256 and (when not the default) the
    tolerance."""
    from . import convex

    tail = "" if abs(tolerance - TOLERANCE) < 1e-12 else f":{tolerance:.9g}"
    return f"{convex.METHOD}:{digest}{tail}"


def _hull_volume(v) -> float:
    from scipy.spatial import ConvexHull, QhullError

    try:
        return float(ConvexHull(v).volume)
    except (QhullError, ValueError):
        return 0.0


def build(mesh, tolerance: float = TOLERANCE) -> Pieces:
    """The covering pieces of ``mesh`` (a trimesh.Trimesh, its own units): a convex.Pieces of kind "slabs" or "cut"
    (see the module's text). A mesh of more than :data:`SLAB_FACES` triangles is not tried as slabs (choosing
    them slices it 35 times): its one hull when that is within the tolerance, else the cut."""
    from . import concave, convex

    if len(mesh.faces) > SLAB_FACES and mesh.is_watertight:
        V = np.unique(np.asarray(mesh.vertices, float), axis=0)
        hull, solid = _hull_volume(V), abs(float(mesh.volume))
        if hull - solid <= tolerance * hull:
            from scipy.spatial import ConvexHull

            h = ConvexHull(V)
            keep = np.unique(h.simplices)
            index = np.full(len(V), -1)
            index[keep] = np.arange(len(keep))
            return convex.Pieces([(V[keep], index[h.simplices])], kind="exact" if hull <= solid * (1 + 1e-9)
                                 else "slabs")
        try:
            d = concave.decompose(mesh.vertices, mesh.faces, tolerance)
            return convex.Pieces(d.pieces, kind="cut", boxes=d.boxes)
        except (ValueError, RuntimeError, ImportError):  # no booleans, or a mesh they refuse: the slabs below
            pass
    slabs = convex.covering_pieces(mesh)
    if not mesh.is_watertight:
        slabs.kind = "open"
        return slabs
    solid = abs(float(mesh.volume))
    total = sum(_hull_volume(v) for v, _ in slabs)
    if total - solid <= tolerance * total:
        if total <= solid * (1 + 1e-9) and len(slabs) == 1:
            slabs.kind = "exact"  # a convex mesh: its own hull
        return slabs
    try:
        d = concave.decompose(mesh.vertices, mesh.faces, tolerance)
    except (ValueError, RuntimeError, ImportError):  # no booleans, or a mesh they refuse: the slabs contain it too
        return slabs
    return convex.Pieces(d.pieces, kind="cut", boxes=d.boxes)


def verify(pieces: Pieces, triangles) -> Pieces:
    """``pieces`` when they contain the mesh of ``triangles`` (M, 3, 3), else ValueError (the caller rebuilds)."""
    from . import concave, convex

    T = np.asarray(triangles, float)
    tol = 1e-6 * max(1.0, float(np.abs(T).max()))
    if getattr(pieces, "boxes", None) is not None:  # the tolerance the cut was grown to (concave.decompose)
        size = float(np.ptp(T.reshape(-1, 3), axis=0).max())
        if concave.uncovered(list(pieces), pieces.boxes, T, 1e-6 * size):
            raise ValueError("the stored pieces do not contain the mesh")
    elif not convex.covers_triangles(pieces, T, tol):
        raise ValueError("the stored pieces do not cover the mesh")
    return pieces


def labels(pieces) -> list[str]:
    """What each piece is called in a contact: "convex piece k of n" (the cut of a concave mesh), a slab hull or
    the mesh's hull (which fill the mesh's concavities: the contact may be with air), or "" (a convex mesh)."""
    n, kind = len(pieces), getattr(pieces, "kind", "slabs")
    if kind == "cut":
        return [f"convex piece {k} of {n}" for k in range(1, n + 1)]
    if kind == "exact":
        return [""] * n
    if kind == "open":
        return ["its convex hull: the mesh is not closed, the hull fills its openings"] * n
    if n == 1:
        return ["its convex hull, which fills the mesh's concavities"]
    return [f"slab hull {k} of {n}, which fills the mesh's concavities" for k in range(1, n + 1)]


def touching(A, B) -> str:
    """Which labelled pieces of the bodies ``A`` and ``B`` (collision.bodies.Body, placed where they touch) are the
    nearest pair: "" when neither is labelled, else e.g. "convex piece 3 of 12" (B's) or "ROBOT/LINK: …" (A's)."""
    from .bodies import nearest_pieces

    if not any(p.label for p in A.pieces) and not any(p.label for p in B.pieces):
        return ""
    _, pa, pb = nearest_pieces(A.pieces, B.pieces)
    if pa is None:
        return ""
    said = [pb.label] if pb.label else []
    if pa.label:
        said.append(f"{A.name}: {pa.label}")
    return "; ".join(said)
