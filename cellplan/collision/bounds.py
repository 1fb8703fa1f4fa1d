"""[C6] Distances of convex pieces that are bounds: a proven lower bound and an upper bound at every sample.

python-fcl's GJK (libccd) on a convex hull against a box, a hull or a cylinder stops above the true distance:
measured against the exact point-box distances of the meshes' own vertices, up to 0.05 % on UR10e and UR5e
links and 1.5 % on a UR10 upper-arm slab. A certified check whose samples exceed the truth proves nothing, so a
sample is not fcl's number. With u the unit direction from fcl's closest point on A to the one on B, the
separation of the two pieces along u,

    s(u) = min_{b ∈ B} u·b − max_{a ∈ A} u·a,

is at most their distance for every unit u (the distance is the largest separation over all directions), and
each support max_{a ∈ A} u·a is exact: the largest of u·v over a hull's or box's vertices, an end of a capsule's
or sphere's segment plus its radius, a cylinder's end plus radius × sin(u, axis). fcl's closest points lie on
the pieces, so their distance is an upper bound. When the two are further apart than :func:`gap`, GJK is run
here from fcl's answer on the same exact supports until they are within it (its lower bound is the separation
along its direction, its upper bound the distance of the two points it holds), or for :data:`MAX_ITER` steps;
the bracket is returned as it is, never narrowed by assumption. Used by collision.bodies.piece_distance.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

GAP_ABS = 1e-6  # m: a sample's lower and upper bound may be this far apart (plus GAP_REL of the distance)
GAP_REL = 1e-3
MAX_ITER = 64
_MAX = np.maximum.reduce


def gap(x):
    """How far (m) a sample's proven lower bound may lie below its upper bound ``x`` (a float or an array) before
    GJK refines it."""
    return GAP_ABS + GAP_REL * np.maximum(x, 0.0)


def support_data(kind: str, dims: Sequence[float] | np.ndarray
                 ) -> tuple[str, np.ndarray, float, float, tuple[float, float, float]]:
    """(kind, points (k, 4) homogeneous in the piece's frame, ball radius, disc radius about its z axis, half
    extents (3,)) whose support is the piece's: a hull's vertices; a box's corners and half sides; a segment's
    ends (half-length along z) and radius, a sphere its centre; a cylinder's axis ends and radius. ``kind``: hull
    (dims: vertices (N, 3)), box (side lengths), capsule (radius, length), sphere (radius), cylinder (radius,
    length)."""
    half = (0.0, 0.0, 0.0)
    r = disc = 0.0
    if kind == "hull":
        p = np.asarray(dims, float).reshape(-1, 3)
    elif kind == "box":
        hx, hy, hz = (float(x) / 2 for x in dims)
        half = (hx, hy, hz)
        p = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    elif kind == "sphere":
        p, r, kind = np.zeros((1, 3)), float(dims[0]), "segment"
    elif kind in ("capsule", "cylinder"):
        rad, hz = float(dims[0]), float(dims[1]) / 2
        p, half = np.array([[0.0, 0.0, -hz], [0.0, 0.0, hz]]), (0.0, 0.0, hz)
        r, disc = (rad, 0.0) if kind == "capsule" else (0.0, rad)
        kind = "segment" if kind == "capsule" else kind
    else:
        raise ValueError(f"no support function for {kind!r}")
    return kind, np.hstack([p, np.ones((len(p), 1))]), r, disc, half


def extent(piece, ux: float, uy: float, uz: float) -> float:
    """[C6] The placed piece's support along the unit vector (ux, uy, uz) (world): max u·x over the piece, m. A hull
    by its vertices (numpy); a box, segment or cylinder in closed form on its frame's rows (plain floats: a handful
    of products cost less than a numpy call)."""
    kind = piece.skind
    if kind == "hull":
        return float(_MAX(piece.pts @ np.dot((ux, uy, uz), piece.M3)))
    M = piece.Ml
    if M is None:
        M = piece.Ml = piece.M3.tolist()
    (a0, a1, a2, a3), (b0, b1, b2, b3), (c0, c1, c2, c3) = M
    w = ux * a3 + uy * b3 + uz * c3
    v2 = ux * a2 + uy * b2 + uz * c2
    h = piece.half
    if kind == "box":
        return w + h[0] * abs(ux * a0 + uy * b0 + uz * c0) + h[1] * abs(ux * a1 + uy * b1 + uz * c1) + h[2] * abs(v2)
    s = w + h[2] * abs(v2) + piece.ball
    if piece.disc:
        s += piece.disc * math.sqrt(max(0.0, 1.0 - v2 * v2))
    return s


def separation(pa, pb, u) -> float:
    """[C6] A proven lower bound (m) of the distance of two placed pieces: their separation along the unit vector
    ``u`` (world, from A towards B); at most 0 when it proves nothing."""
    ux, uy, uz = (float(x) for x in u)
    return -extent(pb, -ux, -uy, -uz) - extent(pa, ux, uy, uz)


def closed_distance(pa, pb) -> tuple:
    """[C5] The distance (m) of a placed capsule or sphere and a placed box by collision.primitives' closed form, and
    the closest point on each (world)."""
    from .primitives import placed_distances

    W = [np.vstack([p.M3, (0.0, 0.0, 0.0, 1.0)])[None] for p in (pa, pb)]
    d, xa, xb = placed_distances(pa, pb, *W)
    return float(d[0]), xa[0], xb[0]


def face_separation(pa, pb) -> float:
    """[C6] The largest separation (m) of two placed boxes along their six face normals, each turned from A towards
    B: a proven lower bound of their distance (the separation along any direction is), exact when a face of one
    faces the other (the separating axis theorem's face axes)."""
    d = pb.M3[:, 3] - pa.M3[:, 3]
    best = 0.0
    for M in (pa.M3, pb.M3):
        for k in range(3):
            n = M[:, k] if float(M[:, k] @ d) >= 0 else -M[:, k]
            best = max(best, separation(pa, pb, n))
    return best


def world_box(piece, M=None) -> tuple:
    """[C6] The placed piece's box along the world axes: its lowest and highest corner (3,) twice, m (its support
    points placed, grown by its ball, and by its disc across its axis); placed at ``M`` (3, 4) instead, if given."""
    M = piece.M3 if M is None else M
    w = piece.pts @ M.T
    grow = piece.ball + (piece.disc * np.sqrt(np.maximum(0.0, 1.0 - M[:, 2] ** 2)) if piece.disc else 0.0)
    return w.min(axis=0) - grow, w.max(axis=0) + grow


def local_box(body) -> tuple | None:
    """[C6] The centre (3,) and half extents (3,) of a box along the axes of a robot body's link frame holding its
    pieces (their :func:`world_box` at their frames in the link's), kept on the body; None without pieces."""
    got = getattr(body, "local_box", None)
    if got is None and body.pieces:
        boxes = [world_box(p, p.local[:3]) for p in body.pieces]
        lo, hi = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
        got = body.local_box = ((lo + hi) / 2, (hi - lo) / 2)
    return got


def turned_box(c: np.ndarray, h: np.ndarray, H: np.ndarray) -> tuple:
    """A box of centre ``c`` (3,) and half extents ``h`` (3,) along a frame's axes, at that frame ``H`` (..., 4, 4):
    the centre (..., 3) and half extents (..., 3) of the box along the world axes that holds it."""
    return H[..., :3, :3] @ c + H[..., :3, 3], np.abs(H[..., :3, :3]) @ h


def box_gaps(lo: np.ndarray, hi: np.ndarray, c: np.ndarray, h: np.ndarray) -> np.ndarray:
    """The vectors (..., 3) across the gap from a box along the world axes (centre ``c``, half extents ``h``) to
    boxes of lowest and highest corners ``lo``, ``hi`` (all broadcast, (..., 3)): per axis the gap, signed towards
    the other box, 0 where they overlap along it. Their lengths are the boxes' distances; along u = G / |G| the
    boxes, and whatever lies in them, are |G| apart."""
    return np.maximum(lo - (c + h), 0.0) - np.maximum((c - h) - hi, 0.0)


def top(piece, n) -> float:
    """The piece's highest point along unit ``n`` (world): its support, m."""
    return extent(piece, *(float(x) for x in n))


STAND = 0.005  # m: what a robot stands on reaches at most this far above its base plane (a foot sunk into it)


def under_base(pieces, base) -> bool:
    """Whether placed ``pieces`` (a fixed body's) lie under a robot's base plane: their highest point along the
    base frame's z ((4, 4) world ``base``) at most :data:`STAND` above its origin. What the robot stands on,
    not a box in a link's side."""
    B = np.asarray(base, float)
    up = B[:3, 2]
    return all(top(p, up) - float(up @ B[:3, 3]) <= STAND for p in pieces)


def upper(got) -> float:
    """The upper bound of a distance sample (d, point on A, point on B): the two points' distance (m)."""
    d, pa, pb = got
    return float(d) if pa is None or pb is None else max(float(np.linalg.norm(np.asarray(pb) - pa)), float(d))


def support_point(piece, n) -> np.ndarray:
    """A point (3,) of the placed piece farthest along unit ``n`` (world)."""
    v = n @ piece.M3
    x = piece.M3 @ piece.pts[int(np.argmax(piece.pts @ v))] + piece.ball * n
    if piece.disc:
        s = n - float(v[2]) * piece.M3[:, 2]
        ns = float(np.linalg.norm(s))
        if ns > 1e-12:
            x = x + piece.disc * s / ns
    return x


def _closest(W: np.ndarray, newest: bool = True):
    """The point of conv(W) (k ≤ 4 points, (k, 3)) nearest the origin: (squared norm, subset, weights), by the
    affinely independent subsets (the nearest point lies inside one of them). With ``newest`` only those holding
    the last point: GJK's new support point improves on the old simplex's nearest point, so the new one lies on a
    face through it (all subsets when none qualifies, as rounding may have it)."""
    best = None
    k = len(W)
    for mask in range(1, 1 << k):
        if newest and not mask >> (k - 1) & 1:
            continue
        idx = [i for i in range(k) if mask >> i & 1]
        S = W[idx]
        if len(idx) == 1:
            lam = np.ones(1)
        else:
            D = S[1:] - S[0]
            G = D @ D.T
            if abs(np.linalg.det(G)) <= 1e-30 * max(1.0, float(np.abs(G).max())) ** len(D):
                continue  # affinely dependent: a smaller subset holds its points
            mu = np.linalg.solve(G, -D @ S[0])
            lam = np.concatenate([[1.0 - mu.sum()], mu])
        if (lam < -1e-12).any():
            continue
        lam = np.clip(lam, 0.0, None)
        lam /= lam.sum()
        p = lam @ S
        nn = float(p @ p)
        if best is None or nn < best[0]:
            best = (nn, idx, lam)
    return best if best is not None or not newest else _closest(W, False)


def refine(pa, pb, a0, b0, lower: float = -np.inf):
    """[C6] GJK on the exact supports of two placed pieces from points ``a0`` ∈ A, ``b0`` ∈ B (fcl's): (lower
    bound, upper bound, point on A, point on B), m; the bounds within :func:`gap` unless :data:`MAX_ITER` steps
    did not get there. An upper bound 0: they touch (the points are then the contact)."""
    a0, b0 = np.asarray(a0, float), np.asarray(b0, float)
    up, pa_best, pb_best = float(np.linalg.norm(b0 - a0)), a0, b0
    v = b0 - a0
    simplex: list = []  # (w = b − a, a, b) of B − A
    for _ in range(MAX_ITER):
        nv = float(np.linalg.norm(v))
        if nv <= 1e-15:
            return 0.0, 0.0, pa_best, pb_best
        n = v / nv
        a, b = support_point(pa, n), support_point(pb, -n)
        w = b - a
        lower = max(lower, float(n @ w))
        if up - lower <= gap(up) or any(float(np.abs(w - s[0]).max()) <= 1e-15 for s in simplex):
            break
        simplex.append((w, a, b))
        _, idx, lam = _closest(np.array([s[0] for s in simplex]))
        simplex = [simplex[i] for i, x in zip(idx, lam) if x > 0]
        lam = lam[lam > 0]
        v = lam @ np.array([s[0] for s in simplex])
        av, bv = lam @ np.array([s[1] for s in simplex]), lam @ np.array([s[2] for s in simplex])
        d = float(np.linalg.norm(bv - av))
        if d < up:
            up, pa_best, pb_best = d, av, bv
    return min(lower, up), up, pa_best, pb_best


def sphere_order(pieces_a, pieces_b, low_b=None) -> tuple[list, list]:
    """The pairs of two bodies' placed pieces nearest spheres first: their indices k (piece k // len(pieces_b) of A,
    k % len(pieces_b) of B) and their spheres' distances (m, lower bounds of theirs; with ``low_b``
    (len(pieces_b),), lower bounds of all of A to each piece of B, the larger), ascending. One pair: (0, 0.0)."""
    n = len(pieces_a) * len(pieces_b)
    if n <= 1:
        return list(range(n)), [0.0] * n
    ca = np.array([p.M3[:, 3] for p in pieces_a])
    cb = np.array([p.M3[:, 3] for p in pieces_b])
    lb = (np.linalg.norm(ca[:, None] - cb[None], axis=2) - np.array([p.gr for p in pieces_a])[:, None]
          - np.array([p.gr for p in pieces_b])[None])
    if low_b is not None:
        lb = np.maximum(lb, np.asarray(low_b, float)[None])
    lb = lb.ravel()
    order = np.argsort(lb, kind="stable")
    return order.tolist(), lb[order].tolist()


def many_bounds(Cs: dict, alts: dict, Vs: dict) -> np.ndarray:
    """[C1] L (k, p) of p pairs over k intervals: the sum over robots of V (k, n) @ Cᵀ (``Cs``: robot -> (p, n)
    coefficients; ``Vs``: robot -> its moving joints' variations (k, n)), a pair with other rows (``alts``: robot ->
    (pairs (r,), rows (r, n)), collision.cycle's relative coefficients) at the least of them."""
    L = np.zeros(0)
    for k, (n, V) in enumerate(Vs.items()):
        L = V @ Cs[n].T if k == 0 else L + V @ Cs[n].T
    for n, V in Vs.items():
        idx, rows = alts[n]
        if len(idx):
            np.minimum.at(L.T, idx, (V @ rows.T).T)  # L's columns idx (a view: in place), repeats each counted
    return L
