"""Cartesian corners, proven ([C8], docs/collision.md): a box of joint values that holds every controller corner
path of a blend with a linear leg.

A controller blends a corner with a linear leg in Cartesian space: its TCP follows a path that mixes the two legs'
paths inside the blend sphere, and its joints are the inverse kinematics of that path, which can leave the legs'
box of joint values. *The Cartesian corner region* C is the set of TCP poses whose point lies in the convex hull of
the two legs' TCP points inside the blend sphere and whose orientation lies within θ of the corner's (θ: the
farthest the legs' orientations inside the sphere turn from it), both with a proven margin for what the legs do
between their samples. A controller's corner path keeps its poses in C (a point mixes the legs' points; an
orientation interpolates between theirs, and a geodesic ball of radius θ < 90° holds every geodesic between two
of its rotations).

*The proof.* A box Q of joint values holds every corner path when no configuration on Q's boundary has its pose in
C (faces at a joint limit excepted): the joints move continuously from the incoming leg (inside Q), so a path that
left Q would cross its boundary at a configuration whose pose is in C. A face is a box of joint values (one joint
fixed); it holds no pose of C when, over it, the TCP point is outside a facet plane of the hull or the orientation
is farther than θ. Both are bounded over a box about its centre q* by Taylor's theorem with proven second
derivatives: the point's n·p and the orientation's tr(R_cᵀ R) vary by at most |∇|·h + ½ hᵀ B h, with the
gradient computed at q* and B bounding the second derivatives everywhere (for the point, |∂²p/∂q_i∂q_j| ≤ r_max(i,j),
the [C1] radius of the later joint, and 1 between a revolute joint and a later prismatic one; for the trace,
|tr(R_cᵀ [ω_i]×[ω_j]× R)| ≤ 2 between revolute joints). A face whose bounds fail is halved; a face where a
centre's pose lies in C moves outwards (the box grows) and every face is checked again, until all pass or the
budget is spent (then the corner is not proven: its PASS is qualified, never silent).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import transforms as tf
from ..kinematics.links import joint_variation_to_moving

SAMPLES = 64  # samples of each leg's stretch inside the blend sphere
BUDGET = 40000  # face boxes evaluated per corner before it is left unproven
ROUNDS = 12  # times the box may grow
FIRST = 1e-4  # m: a prismatic joint's faces' first margin beyond the box, tried with FIRST_BUDGET boxes per face
FIRST_BUDGET = 200
START = 0.1  # a revolute joint's faces a tenth of the box's width out (and 1 mrad); a face that fails moves 3x
NEAR = 6  # facets tried per box
FACE_BUDGET = 4000  # boxes per face and round before the face moves out instead
FLOOR = 1e-6  # m: the hull's least thickness (two straight legs span a triangle, of no volume)


@dataclass
class Region:
    """A Cartesian corner region: the hull's facets (F, 4: unit normal, offset; inside where n·p + b ≤ 0), the
    corner's rotation R_c (world) and the orientation radius θ (rad)."""

    facets: np.ndarray
    Rc: np.ndarray
    theta: float
    points: np.ndarray  # (m, 3) the hull's points
    oriented: bool = True  # False: a robot that cannot choose its orientation (the points only)


def _angle(Ra, Rb) -> np.ndarray:
    """The rotation angles (rad) between ``Ra`` (N, 3, 3) and ``Rb`` (3, 3)."""
    c = (np.einsum("nij,ij->n", Ra, Rb) - 1.0) / 2.0
    return np.arccos(np.clip(c, -1.0, 1.0))


def cartesian_region(rb, legs, q_corner) -> Region | None:
    """The region C of a corner ``q_corner`` (the incoming move's end) whose ``legs`` are (move, ta, tb) stretches
    inside the blend sphere, for the robot's bodies ``rb`` ([C1] coefficients): None when θ reaches 90°."""
    from scipy.spatial import ConvexHull

    chain = rb.kin.chain
    c_p = rb.tcp_coefficients()
    rev = np.array([t == "R" for t in chain.types], float)
    Hc = _tcp(rb, np.asarray(q_corner, float)[None])[0]
    pts, delta, theta = [Hc[:3, 3]], 0.0, 0.0
    for move, ta, tb in legs:
        t = np.linspace(ta, tb, SAMPLES + 1)
        q = move.at(t)[0]
        H = _tcp(rb, q)
        p = H[:, :3, 3]
        pts.extend(p)
        ang = _angle(H[:, :3, :3], Hc[:3, :3])
        theta = max(theta, float(ang.max()))
        if tb > ta:
            Vm = joint_variation_to_moving(chain, move.sample_variations(t, q))
            L, A = Vm @ c_p, Vm @ rev  # how far the point and the orientation may go between two samples
            chord = np.linalg.norm(np.diff(p, axis=0), axis=1)
            # a point whose path from a to b is at most L long lies in the ellipsoid with foci a, b: within
            # sqrt(L² − |ab|²)/2 of the chord; an angle at most (ang_a + ang_b + A)/2
            delta = max(delta, float(np.max(np.sqrt(np.maximum(L * L - chord * chord, 0.0)) / 2)))
            theta = max(theta, float(np.max((ang[:-1] + ang[1:] + A) / 2)))
    theta += 1e-9
    # three joints or fewer with a revolute one: the orientation follows the point, a controller cannot hold it
    oriented = chain.dof > 3 or not any(t == "R" for t in chain.types)
    if oriented and theta >= math.pi / 2:
        return None
    a = math.sqrt(3.0) * max(delta, FLOOR)  # an octahedron of radius a holds the ball of radius a/√3
    P = np.array(pts)
    P = (P[:, None, :] + a * np.concatenate([np.eye(3), -np.eye(3)])[None]).reshape(-1, 3)
    eq = ConvexHull(P).equations
    eq = eq / np.linalg.norm(eq[:, :3], axis=1, keepdims=True)
    eq[:, 3] -= 1e-9  # Qhull's rounding: the hull a little larger, never smaller
    return Region(eq, Hc[:3, :3].copy(), theta if oriented else math.pi / 2, P, oriented)


def _vee(A) -> np.ndarray:
    """vee of the skew part of each matrix ``A`` (..., 3, 3): (..., 3)."""
    return 0.5 * np.stack([A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0], A[..., 1, 0] - A[..., 0, 1]], -1)


def _tcp(rb, q) -> np.ndarray:
    return rb.frames(q)[:, -1] @ rb.tool_local


def _bounds(rb) -> tuple[np.ndarray, np.ndarray]:
    """(B_p, B_o): bounds (n, n) of the second derivatives of the TCP point (m per rad²) and of tr(R_cᵀ R) over
    the moving joints, at every configuration."""
    types = rb.kin.chain.types
    n = len(types)
    r = rb.tcp_coefficients()
    Bp, Bo = np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            lo_, hi_ = min(i, j), max(i, j)
            if types[lo_] == "R" and types[hi_] == "R":
                # ω_i × (ω_j × (p − o_j)) for i ≤ j: at most |p − o_j| ≤ r_j; vee(skew([ω_i]×[ω_j]× M)) at most 1
                Bp[i, j], Bo[i, j] = r[hi_], 1.0
            elif types[lo_] == "R":  # a prismatic axis turned by an earlier revolute joint: ω_i × e_j
                Bp[i, j] = 1.0
    return Bp, Bo


def _evaluate(rb, region, Bp, Bo, lo, hi):
    """Per box (N, dof): (excluded, inside, split): no pose of the box in the region; the centre's pose in it;
    the independent joint to halve."""
    chain = rb.kin.chain
    q, h = (lo + hi) / 2, (hi - lo) / 2
    hm = joint_variation_to_moving(chain, h)  # (N, n)
    F = rb.frames(q)  # (N, n + 1, 4, 4)
    T = F[:, -1] @ rb.tool_local
    p, R = T[:, :3, 3], T[:, :3, :3]
    w, o = F[:, 1:, :3, 2], F[:, 1:, :3, 3]  # joint axes and points on them (N, n, 3)
    rev = np.array([t == "R" for t in chain.types])
    Jp = np.where(rev[None, :, None], tf.cross(w, p[:, None, :] - o), w)  # (N, n, 3)
    n_, b_ = region.facets[:, :3], region.facets[:, 3]
    val = p @ n_.T + b_  # (N, F)
    top = np.argpartition(-val, min(NEAR, val.shape[1]) - 1, axis=1)[:, :NEAR]  # the facets the point is farthest out of: the bound tries those
    ar = np.arange(len(q))
    grad = np.abs(np.einsum("nkc,nfc->nfk", Jp, n_[top]))  # (N, NEAR, n)
    rem_p = 0.5 * np.einsum("nk,kl,nl->n", hm, Bp, hm)
    low = val[ar[:, None], top] - np.einsum("nfk,nk->nf", grad, hm) - rem_p[:, None]
    best = np.argmax(low, axis=1)
    excluded_p = low[ar, best] > 0
    # the orientation against the supporting functional ℓ(R) = u·vee(skew(R R_cᵀ)) of the ball's boundary nearest
    # the centre's (u the axis of R* R_cᵀ): ℓ ≤ sin(angle) ≤ sin θ on the ball, and ∂ℓ/∂q_k = u·vee(skew([ω_k]× M))
    M = R @ region.Rc.T
    v = _vee(M)
    s_ = np.linalg.norm(v, axis=1)
    u = v / np.maximum(s_, 1e-300)[:, None]
    WM = tf.cross(w[:, :, None, :], np.swapaxes(M, 1, 2)[:, None, :, :])  # column c of [ω_k]×M: ω_k × M[:, c]
    WM = np.swapaxes(WM, 2, 3)  # (N, n, 3, 3) as matrices
    dl = np.where(rev[None], np.abs(np.einsum("nkc,nc->nk", _vee(WM), u)), 0.0)
    rem_o = 0.5 * np.einsum("nk,kl,nl->n", hm, Bo, hm)
    thr = math.sin(region.theta)
    ell = np.where(np.einsum("nii->n", M) >= 1.0, s_, np.inf)  # an angle over 90° is outside the ball (θ < 90°)
    low_o = ell - np.einsum("nk,nk->n", dl, hm) - rem_o
    excluded_o = (low_o > thr) & region.oriented
    angle = np.where(region.oriented, _angle(R, region.Rc), 0.0)
    inside = (val.max(axis=1) <= 0) & (angle <= region.theta)
    # which joint to halve: the larger share of the test nearer to deciding, per moving joint, to the independent
    cp = grad[ar, best] * hm + 0.5 * (hm @ Bp) * hm
    co = dl * hm + 0.5 * (hm @ Bo) * hm
    need_p = np.maximum(-low[ar, best], 1e-300) / np.maximum(cp.sum(axis=1), 1e-300)
    need_o = np.where(np.isfinite(low_o), np.maximum(thr - low_o, 1e-300), 1e300) / np.maximum(co.sum(axis=1), 1e-300)
    share = np.where((need_p <= need_o)[:, None], cp, co)
    share = share / np.maximum(hm, 1e-300)
    if chain.coupling is not None:
        share = share @ np.abs(chain.coupling)
    share = share * h
    return excluded_p | excluded_o, inside, np.argmax(share, axis=1)


def _faces_clear(rb, region, Bp, Bo, lo, hi, ids, budgets: dict) -> tuple[set, int]:
    """The faces (``ids``, one per box: parts of faces, one joint's width 0 each) some configuration of which may
    have its pose in ``region`` (a centre inside, a box that cannot be halved, or more boxes than the face's
    ``budgets``), all faces halved together; and the number of boxes evaluated."""
    L, H, I = np.atleast_2d(lo).copy(), np.atleast_2d(hi).copy(), np.asarray(ids)
    failed: set = set()
    count: dict = {}
    n = 0
    while len(L):
        for f in np.unique(I):
            count[f] = count.get(f, 0) + int(np.sum(I == f))
            if count[f] > budgets[f]:
                failed.add(f)
        if failed:
            keep = ~np.isin(I, list(failed))
            L, H, I = L[keep], H[keep], I[keep]
            if not len(L):
                break
        n += len(L)
        excluded, inside, j = _evaluate(rb, region, Bp, Bo, L, H)
        failed |= set(np.unique(I[inside]).tolist())
        ar = np.arange(len(L))
        stuck = ~excluded & ((H - L)[ar, j] < 1e-12)  # nothing left to halve: undecided
        failed |= set(np.unique(I[stuck]).tolist())
        keep = ~excluded & ~np.isin(I, list(failed))
        L, H, I, j = L[keep], H[keep], I[keep], j[keep]
        mid = (L + H) / 2
        ar = np.arange(len(L))
        a_hi, b_lo = H.copy(), L.copy()
        a_hi[ar, j], b_lo[ar, j] = mid[ar, j], mid[ar, j]
        L, H, I = np.concatenate([L, b_lo]), np.concatenate([a_hi, H]), np.concatenate([I, I])
    return failed, n


def extremes(builder, rb, region: Region, q_c) -> np.ndarray:
    """Joint values (k, dof) of the poses of ``region`` that a linearisation at the corner ``q_c`` puts farthest
    along each joint, either way (a hull point and the orientation θ from the corner's), solved on ``q_c``'s arm
    configuration: where the box is to be proven (a guess; the proof is :func:`proven_box`'s)."""
    from scipy.spatial.transform import Rotation

    from ..kinematics import ik
    from ..sim.moves import branch_of, nearest_solution

    chain = rb.kin.chain
    q_c = np.asarray(q_c, float)
    F = rb.frames(q_c[None])[0]
    p = (F[-1] @ rb.tool_local)[:3, 3]
    rev = np.array([t == "R" for t in chain.types])
    w, o = F[1:, :3, 2], F[1:, :3, 3]
    J = np.concatenate([np.where(rev[:, None], tf.cross(w, p - o), w), np.where(rev[:, None], w, 0.0)], axis=1).T
    if chain.coupling is not None:
        J = J @ chain.coupling
    G = np.linalg.pinv(J)  # (dof, 6)
    base_inv = np.linalg.inv(builder.kin.base)
    targets = []
    for j in range(len(q_c)):
        for s in (1.0, -1.0):
            g = s * G[j]
            x = region.points[int(np.argmax(region.points @ g[:3]))]
            phi = g[3:] * (region.theta / max(float(np.linalg.norm(g[3:])), 1e-300)) if region.oriented else 0 * g[3:]
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = Rotation.from_rotvec(phi).as_matrix() @ region.Rc, x
            targets.append(base_inv @ T)
    # every target solved in one batch, on the corner's branch found once (as nearest_solution would, one by one)
    here = branch_of(builder.chain, q_c)
    solved = ik.solve(builder.chain, np.array(targets), reference=q_c)
    out = [q for T, res in zip(targets, solved)
           if (q := nearest_solution(builder.chain, T, q_c, result=res, here=here)) is not None]
    return np.array(out).reshape(-1, len(q_c))


def proven_box(rb, region: Region, lo, hi) -> tuple[np.ndarray, np.ndarray, bool, int]:
    """A box ⊇ [lo, hi] that holds every corner path in ``region`` (grown face by face until no face holds a pose
    of it), whether that was proven within the budget, and the boxes evaluated."""
    chain = rb.kin.chain
    lim_lo, lim_hi = np.asarray(chain.lower, float), np.asarray(chain.upper, float)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    dof = len(lo)
    rev = np.asarray(chain.revolute, bool)
    second = np.tile(START * (hi - lo) + np.where(rev, 1e-3, 1e-4), (2, 1))
    # (side, joint): how far each face lies beyond [lo, hi]; a prismatic joint's first FIRST (a gantry's faces are
    # decided at once: its bounds are exact), a revolute joint's a tenth of the width at once
    margin = np.where(rev, second, FIRST)
    Bp, Bo = _bounds(rb)
    used = 0
    done: dict = {}  # face (side · dof + joint) -> its box proven clear, while that face has not moved
    for _ in range(ROUNDS):
        Qlo, Qhi = np.maximum(lo - margin[0], lim_lo), np.minimum(hi + margin[1], lim_hi)
        los, his, ids, budgets, faces = [], [], [], {}, {}
        for side in (0, 1):
            for j in range(dof):
                at = Qlo[j] if side == 0 else Qhi[j]
                if at == (lim_lo[j] if side == 0 else lim_hi[j]):
                    continue  # a joint limit: no path crosses it
                flo, fhi = Qlo.copy(), Qhi.copy()
                flo[j] = fhi[j] = at
                f = side * dof + j
                faces[f] = (flo, fhi)
                parts = _minus(flo, fhi, *done[f]) if f in done else [(flo, fhi)]
                los += [a for a, _ in parts]
                his += [b for _, b in parts]
                ids += [f] * len(parts)
                budgets[f] = FIRST_BUDGET if margin[side, j] == FIRST else FACE_BUDGET
        failed, n = _faces_clear(rb, region, Bp, Bo, np.array(los), np.array(his), ids, budgets) if ids \
            else (set(), 0)
        used += n
        for f, box in faces.items():
            if f in failed:
                done.pop(f, None)
            else:
                done[f] = box
        if not failed:
            return Qlo, Qhi, True, used
        if used >= BUDGET:
            return Qlo, Qhi, False, used
        grow = np.zeros(2 * dof, bool)
        grow[list(failed)] = True
        margin = np.where(grow.reshape(2, dof), np.maximum(3 * margin, second), margin)
    return Qlo, Qhi, False, used


def _minus(lo, hi, olo, ohi) -> list:
    """Boxes that cover [lo, hi] less the box [olo, ohi] inside it (the strips a grown face adds)."""
    out, lo, hi = [], lo.copy(), hi.copy()
    for i in range(len(lo)):
        if olo[i] > lo[i]:
            a, b = lo.copy(), hi.copy()
            b[i] = olo[i]
            out.append((a, b))
            lo[i] = olo[i]
        if ohi[i] < hi[i]:
            a, b = lo.copy(), hi.copy()
            a[i] = ohi[i]
            out.append((a, b))
            hi[i] = ohi[i]
    return out


@dataclass
class CornerSet:
    """Where a Cartesian corner's paths may be: the legs' box of joint values, or a configuration whose pose lies
    in the region (the proven box holds both)."""

    rb: object
    region: Region
    legs_lo: np.ndarray
    legs_hi: np.ndarray
    Bp: np.ndarray
    Bo: np.ndarray

    def empty(self, lo, hi) -> bool:
        """True when the box [lo, hi] holds no configuration of a corner path: it misses the legs' box and no
        configuration in it has its pose in the region (the [C8] bounds)."""
        if np.all(lo <= self.legs_hi) and np.all(hi >= self.legs_lo):
            return False
        return bool(_evaluate(self.rb, self.region, self.Bp, self.Bo, np.asarray(lo, float)[None],
                              np.asarray(hi, float)[None])[0][0])

    def empty_many(self, lo, hi) -> np.ndarray:
        """:meth:`empty` of boxes (N, dof) at once: one batched evaluation of those that miss the legs' box."""
        lo, hi = np.atleast_2d(np.asarray(lo, float)), np.atleast_2d(np.asarray(hi, float))
        out = np.zeros(len(lo), bool)
        miss = ~(np.all(lo <= self.legs_hi, axis=1) & np.all(hi >= self.legs_lo, axis=1))
        if miss.any():
            out[miss] = _evaluate(self.rb, self.region, self.Bp, self.Bo, lo[miss], hi[miss])[0]
        return out

    def admits(self, q) -> bool:
        """True when a corner path may take the configuration ``q``: in the legs' box, or its pose in the region."""
        q = np.asarray(q, float)
        if np.all(q >= self.legs_lo) and np.all(q <= self.legs_hi):
            return True
        return bool(_evaluate(self.rb, self.region, self.Bp, self.Bo, q[None], q[None])[1][0])


SAME = 1e-6  # m and rad: regions this near to holding each other are proven as one (a corner and its reverse)


def _holds(a: Region, b: Region, tol: float) -> bool:
    """Whether region ``a`` holds region ``b`` to within ``tol`` (its hull's points, its orientation radius)."""
    return bool(a.oriented == b.oriented and np.array_equal(a.Rc, b.Rc) and b.theta <= a.theta + tol
                and np.max(b.points @ a.facets[:, :3].T + a.facets[:, 3]) <= tol)


def merged_region(regions) -> Region:
    """One region that holds every region of ``regions`` (the same corner rotation R_c): the hull of all their
    points, the largest orientation radius."""
    from scipy.spatial import ConvexHull

    if len(regions) == 1:
        return regions[0]
    P = np.concatenate([r.points for r in regions])
    eq = ConvexHull(P).equations
    eq = eq / np.linalg.norm(eq[:, :3], axis=1, keepdims=True)
    eq[:, 3] -= 1e-9  # Qhull's rounding, as in cartesian_region
    return Region(eq, regions[0].Rc, max(r.theta for r in regions), P, regions[0].oriented)


def cartesian_boxes(builder, rb, corners) -> list:
    """:func:`cartesian_box` of each corner of one robot, ``corners`` [(legs, q_corner, lo, hi)]: corners whose
    regions hold each other to within SAME (a corner and the same corner taken backwards: its legs the other's,
    reversed, sampled at other times) are proven once, for the region that holds all of them, about the box of
    all their legs; they share the box and its :class:`CornerSet` (sound for each: its region and legs are
    inside). Deterministic: groups in the order of ``corners``."""
    regions = [cartesian_region(rb, legs, qc) for legs, qc, _, _ in corners]
    groups: list[list[int]] = []
    for i, r in enumerate(regions):
        if r is None:
            groups.append([i])
            continue
        for g in groups:
            first = regions[g[0]]
            if first is not None and _holds(first, r, SAME) and _holds(r, first, SAME):
                g.append(i)
                break
        else:
            groups.append([i])
    out: list = [None] * len(corners)
    for g in groups:
        lo = np.min([corners[i][2] for i in g], axis=0)
        hi = np.max([corners[i][3] for i in g], axis=0)
        res = _proven(builder, rb, None if regions[g[0]] is None else merged_region([regions[i] for i in g]),
                      corners[g[0]][1], lo, hi)
        for i in g:
            out[i] = res
    return out


def cartesian_box(builder, rb, legs, q_corner, lo, hi):
    """The proven box of a Cartesian corner (:func:`proven_box` about the legs' box [lo, hi] and the region's
    linearised extremes): (lo, hi, why, set) with ``why`` empty when proven, else what the proof could not do,
    and ``set`` the :class:`CornerSet` inside the box (None when not proven)."""
    return _proven(builder, rb, cartesian_region(rb, legs, q_corner), q_corner, lo, hi)


def _proven(builder, rb, region, q_corner, lo, hi):
    if region is None:
        return lo, hi, "the legs' orientations inside the blend sphere turn 90° or more from the corner's", None
    X = extremes(builder, rb, region, q_corner)
    glo, ghi = lo, hi
    if len(X):
        glo, ghi = np.minimum(lo, X.min(axis=0)), np.maximum(hi, X.max(axis=0))
    qlo, qhi, ok, _ = proven_box(rb, region, glo, ghi)
    if ok:
        return qlo, qhi, "", CornerSet(rb, region, np.asarray(lo, float), np.asarray(hi, float), *_bounds(rb))
    return qlo, qhi, (f"no box of joint values was proven to hold every corner path within {BUDGET:,} face boxes "
                      f"({ROUNDS} growths)"), None
