"""[C9] The directed bound of a robot body against a fixed one (docs/collision.md): over an interval the distance
along the direction the two are nearest in falls only by the motion along that direction, not by the whole motion.

[C1] bounds how far any point of a robot body moves: L = Σ_j c_j V_j (c_j: joint j's distance to the body's
geometry, 1 for a prismatic joint; V_j its total variation). A robot that moves across the direction its body is
nearest a fixed one in (a gantry carrying a carton over the stack, down beside a carton of the layer) changes that
distance by much less, and [C2]'s bound (d(a) + d(b) - L) / 2 then splits the interval again and again for
nothing. For pieces P (of the robot body) and Q (fixed), convex, and any unit vector u from P towards Q, their
distance is at least their separation along u, s_u = min_Q u·y - max_P u·x (collision.bounds.separation); over
[a, t] no point of P moves along u by more than

    L_u = Σ_j c_j min(1, κ_j(u) + θ_j) V_j,

with κ_j = |u·e_j| for a prismatic joint and |u × e_j| for a revolute one (e_j its world axis at a), and
θ_j = Σ_{revolute i < j} V_i the angle its axis can turn by over the interval: a prismatic joint moves a point
along e_j(t), a revolute one across e_j(t) at most c_j fast, and |κ_j(e_j(t)) - κ_j(e_j(a))| <= |e_j(t) - e_j(a)|
<= θ_j. So s_u(t) >= s_u(a) - L_u, for every t of the interval and likewise from its other end; the pairs of
pieces not looked at are bounded by [C1] itself (their distance at a, less L). The check's lower bound of an
interval is the larger of [C2]'s and these (collision.advance ``side``).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .bodies import distance_request, piece_distance
from .bounds import separation, sphere_order

MARGIN_REL, MARGIN_ABS = 0.5, 0.01  # m: pairs of pieces within best + max(0.5 x best, 10 mm) get their own direction
MAX_PAIRS = 2  # and past those nearest_pieces looks at, only while fewer pairs than this were looked at in all
ENABLED = True  # off: [C2]'s bound alone (bench/certified.py compares the two)


@functools.lru_cache(maxsize=64)
def revolute(types: tuple) -> np.ndarray:
    """Which of a chain's moving joints (its ``types``, "R" or "T") are revolute: (n,) bool."""
    out = np.array([t == "R" for t in types], bool)
    out.setflags(write=False)
    return out


def axes_of(frames: np.ndarray, n: int) -> np.ndarray:
    """World axes (n, 3) of a chain's n moving joints from its world link frames (n + 1, 4, 4) (kinematics.links:
    joint j moves about (along) the z axis of link frame j + 1)."""
    return frames[1:n + 1, :3, 2]


def nearest_directed(pieces_a, pieces_b, axes: np.ndarray, revolute: np.ndarray, low_b=None) -> tuple:
    """The nearest pair of a robot body's placed pieces and a fixed body's (as collision.bodies.nearest_pieces:
    ((lower bound, point on A, point on B), piece of A, piece of B)) and its [C9] certificate: (separations (P,),
    their pieces' distances (P,), factors κ (P, n), the rest's distance), or None (in contact; no pieces)."""
    nb = len(pieces_b)
    if not len(pieces_a) or not nb:
        return ((math.inf, None, None), None, None), None
    order, lows = sphere_order(pieces_a, pieces_b, low_b)
    best, which = (math.inf, None, None), (None, None)
    seen: list[tuple] = []
    rest = math.inf
    for k, low in zip(order, lows):
        if low >= best[0] and (len(seen) >= MAX_PAIRS or low >= best[0] + max(MARGIN_ABS, MARGIN_REL * best[0])):
            rest = min(rest, low)  # this pair and every one after it: at least this far apart
            break
        pa, pb = pieces_a[k // nb], pieces_b[k % nb]
        got = piece_distance(pa, pb, distance_request())
        if low >= best[0]:  # beyond where nearest_pieces stops: for its direction only, the nearest stays its
            if got[0] > 0:
                seen.append((got, pa, pb))
            else:
                rest = min(rest, low)
            continue
        if got[0] <= 0:
            return (got, pa, pb), None
        seen.append((got, pa, pb))
        if got[0] < best[0]:
            best, which = got, (pa, pb)
    near = best[0] + max(MARGIN_ABS, MARGIN_REL * best[0])
    seps, dists, dirs = [], [], []
    for (d, p1, p2), pa, pb in seen:
        if d >= near:  # far enough that [C1] alone will do: with the rest
            rest = min(rest, d)
            continue
        z = p2 - p1
        g = math.sqrt(float(z @ z))
        if g <= 0:
            rest = min(rest, d)
            continue
        u = z / g
        seps.append(separation(pa, pb, u))
        dists.append(d)
        dirs.append(u)
    if not dirs:
        return (best, *which), None
    return (best, *which), (np.array(seps), np.array(dists), factors(np.asarray(dirs) @ axes.T, revolute), rest)


def nearest_of(A, B, frames: dict, rb, low_b=None) -> tuple:
    """:func:`nearest_directed` of robot item ``A`` and fixed item ``B`` (collision.cycle's items, their pieces
    placed), with ``A``'s joint axes from its robot's world link frames ``frames[A.robot]`` and ``rb`` its
    collision.bodies.RobotBodies."""
    return nearest_directed(A.body.pieces, B.body.pieces, *joint_axes(frames[A.robot], rb), low_b)


def joint_axes(frames: np.ndarray, rb) -> tuple[np.ndarray, np.ndarray]:
    """A robot's moving joints' world axes (n, 3) from its world link frames (n + 1, 4, 4) (:func:`axes_of`), and
    which are revolute (n,) (``rb``: its collision.bodies.RobotBodies)."""
    types = rb.kin.chain.types
    return axes_of(frames, len(types)), revolute(types)


def gap_certificate(G: np.ndarray, low: np.ndarray, axes: np.ndarray, revolute: np.ndarray) -> tuple | None:
    """[C9] certificate of a robot body and a fixed one's pieces from boxes along the world axes about them: ``G``
    (N, 3) the vectors across the gap from the body's box to each piece's (collision.placed.View.gaps), ``low`` (N,)
    > 0 lower bounds of the distances (at least the gaps' lengths): (separations, distances, κ, the rest's
    distance) as :func:`nearest_directed`'s, or None where none of the nearest has a gap. Along u = G / |G| two
    such boxes are |G| apart (their nearest points differ by G), and so at least are the pieces inside them; the
    pieces past best + max(0.5 x best, 10 mm), and those whose boxes overlap the body's, count as the rest (by
    ``low``)."""
    g = np.sqrt(np.einsum("ij,ij->i", G, G))
    best = float(low.min())
    near = (low < best + max(MARGIN_ABS, MARGIN_REL * best)) & (g > 0)
    if not near.any():  # the nearest boxes overlap the body's (its ball's distance was the larger): no direction
        return None
    u = G[near] / g[near][:, None]
    return g[near], low[near], factors(u @ axes.T, revolute), float(low[~near].min(initial=math.inf))


def factors(dots: np.ndarray, revolute: np.ndarray) -> np.ndarray:
    """[C9]'s κ (..., n) of unit directions u from their dot products ``dots`` (..., n) with the joints' world axes:
    |u·e_j| for a prismatic joint, |u × e_j| for a revolute one (``revolute`` (n,))."""
    return np.where(revolute, np.sqrt(np.maximum(0.0, 1.0 - dots * dots)), np.abs(dots))


def c_terms(c: np.ndarray, V: np.ndarray) -> np.ndarray:
    """[C1]'s terms c_j V_j (..., n) of coefficients ``c`` (n,) and variations ``V`` (..., n): a joint that does not
    move adds nothing (c may be inf)."""
    return np.multiply(c, V, out=np.zeros(np.shape(V)), where=V > 0)


def turned(V: np.ndarray, revolute: np.ndarray) -> np.ndarray:
    """θ_j (..., n): what the revolute joints before joint j turn by, of variations ``V`` (..., n)."""
    rv = np.where(revolute, V, 0.0)
    return np.concatenate((np.zeros(rv.shape[:-1] + (1,)), np.cumsum(rv, axis=-1)[..., :-1]), axis=-1)


def side_bound(cert, c: np.ndarray, V: np.ndarray, revolute: np.ndarray) -> float:
    """[C9] A proven lower bound (m) of the pair's distance over an interval from its certificate at one of the
    interval's ends (:func:`nearest_directed`), its [C1] coefficients ``c`` (n,) and the moving joints' variations
    ``V`` (n,) over the interval."""
    seps, dists, kappa, rest = cert
    cv = c_terms(c, V)
    full = float(cv.sum())
    theta = turned(V, revolute)
    along = np.minimum(1.0, kappa + theta[None]) @ cv  # (P,) L_u of each pair's own direction
    each = np.maximum(seps - along, dists - full)
    return float(min(each.min(), rest - full))
