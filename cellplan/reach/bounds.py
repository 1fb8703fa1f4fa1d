"""Proven reach bounds and the search for solutions clear of the joint limits (docs/reach-and-workspace.md).

A verdict that says "unreachable" or "near a limit" must rest on something that holds for every joint value,
not on what a sampled or numeric search happened to find.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..kinematics import chain as K
from ..kinematics import ik


def proven_reach(chain: K.Chain, shoulder: np.ndarray | None) -> float:
    """A proven upper bound (m) of the TCP's distance from ``shoulder`` (3,) at any joint values; inf without one.

    With H = F0 J1(q1) F1 J2(q2) ... Fn and the shoulder s = t0 + λ a1 on axis 1 (a revolute joint 1),
    |p - s| = |w1 - λ z| does not depend on q1 (J1 turns about z), where w1 is the translation of
    F1 J2 ... Fn; by the triangle inequality it is at most |t1 - λ z| plus the lengths of t2 .. tn and each
    later prismatic joint's largest travel: every link stretched out in a line.
    """
    if shoulder is None or chain.coupling is not None or not chain.types or chain.types[0] != K.REVOLUTE:
        return math.inf
    z = np.array([0.0, 0.0, 1.0])
    a1 = chain.fixed[0, :3, :3] @ z
    lam = float((np.asarray(shoulder) - chain.fixed[0, :3, 3]) @ a1)
    total = float(np.linalg.norm(chain.fixed[1, :3, 3] - lam * z))
    total += float(np.linalg.norm(chain.fixed[2:, :3, 3], axis=1).sum())
    for k, t in enumerate(chain.types):
        if t != K.REVOLUTE:
            total += max(abs(chain.lower[k] + chain.offsets[k]), abs(chain.upper[k] + chain.offsets[k]))
    return total if math.isfinite(total) else math.inf


def limited_reach(chain: K.Chain, shoulder: np.ndarray | None, tol: float = 5e-4, max_dims: int = 3,
                  max_evaluations: int = 200_000) -> float:
    """A proven upper bound (m) of the TCP's distance from ``shoulder`` within the joint limits, at most the
    stretched bound of :func:`proven_reach` (inf without a shoulder).

    Split at joint k: with o_k the point of joint k's axis (the origin of its frame), |p - s| ≤ |o_k - s| +
    |p - o_k|, and |p - o_k| is at most the lengths of the links after it (plus later prismatic travels).
    |o_k - s| depends on the joints before k only; its largest value within the limits is bounded by branch
    and bound over their box: moving joint j alone moves o_k by at most R_j |Δq_j| (R_j the link lengths
    from j to k; 1 for a prismatic joint), so over a box with centre c and half-widths h, |o_k - s| ≤
    |o_k(c) - s| + Σ R_j h_j. Joints 1 and 2 are left out when their axes meet at s (turning about an axis
    through s keeps every distance to s). Boxes are split until every bound is within ``tol`` of the best
    centre (or the evaluations run out: the largest bound so far, still proven). The smallest result over the
    splits with at most ``max_dims`` joints before them is the bound: joint limits make it tighter than the
    stretched arm (the Panda's elbow never straightens)."""
    stretched = proven_reach(chain, shoulder)
    if not math.isfinite(stretched):
        return stretched
    s = np.asarray(shoulder, dtype=float)
    n = chain.dof
    lo, hi = chain.sampling_limits()
    rev = np.array([t == K.REVOLUTE for t in chain.types])
    hi = np.where(rev & (hi - lo > 2 * math.pi), lo + 2 * math.pi, hi)
    lengths = np.linalg.norm(chain.fixed[:, :3, 3], axis=1)  # |t_0| .. |t_n|
    travel = np.where(rev, 0.0, np.maximum(np.abs(lo + chain.offsets), np.abs(hi + chain.offsets)))
    skip = {0}
    S = ik.screws(chain)
    if n > 1 and rev[1]:
        cr = np.cross(S.omega[0], S.omega[1])
        if np.linalg.norm(cr) > 1e-9 and abs(float(cr @ (S.point[1] - S.point[0]))) / np.linalg.norm(cr) < 1e-9:
            p, _ = ik.closest_point(S.point[0], S.omega[0], S.point[1], S.omega[1])
            if float(np.linalg.norm(p - s)) < 1e-9:
                skip.add(1)  # axes 1 and 2 meet at the shoulder
    base = np.clip(np.zeros(n), lo, hi)
    best_bound = stretched
    for k in range(1, n):
        dims = np.array([j for j in range(k) if j not in skip], dtype=int)
        if len(dims) > max_dims:
            break
        rest = float(lengths[k + 1:].sum() + travel[k:].sum())
        R = np.array([lengths[j + 1:k + 1].sum() + travel[j + 1:k].sum() if rev[j] else 1.0 for j in dims])
        got = _largest_distance(chain, s, k, dims, R, base, lo, hi, tol, max_evaluations)
        best_bound = min(best_bound, got + rest)
    return best_bound


_REACH: dict = {}  # chain and shoulder bytes -> limited_reach (a template's chain recurs across cells and variants)


def per_chain(store: dict, chain: K.Chain, shoulder, compute):
    """``compute()`` once per chain geometry and shoulder in a process, kept in ``store`` (at most 256 entries:
    a template's chain recurs across cells and a layout study's variants)."""
    key = (chain.geometry_key, np.asarray(shoulder, float).tobytes())
    if key not in store:
        if len(store) > 256:
            store.clear()
        store[key] = compute()
    return store[key]


def cached_reach(chain: K.Chain, shoulder: np.ndarray | None) -> float:
    """:func:`limited_reach`, computed once per chain and shoulder in a process."""
    if shoulder is None:
        return math.inf
    return per_chain(_REACH, chain, shoulder, lambda: limited_reach(chain, shoulder))


def _largest_distance(chain, s, k, dims, R, base, lo, hi, tol, budget) -> float:
    """A proven bound of max |o_k(q) - s| over the box of ``dims`` (the other joints do not move o_k, or not
    its distance to s): the branch and bound of :func:`limited_reach`."""
    def dist(c):
        Q = np.repeat(base[None], len(c), axis=0)
        if len(dims):
            Q[:, dims] = c
        _, fr = K.fk(chain, Q, frames=True)
        return np.linalg.norm(fr[:, k, 1, :] - s, axis=1)

    if not len(dims):
        return float(dist(np.zeros((1, 0)))[0])
    L, U = lo[dims][None].copy(), hi[dims][None].copy()
    best, settled, used = -math.inf, -math.inf, 0
    while True:
        f = dist((L + U) / 2)
        used += len(f)
        best = max(best, float(f.max()))
        ub = f + ((U - L) / 2 * R).sum(axis=1)
        keep = ub > best + tol
        if (~keep).any():
            settled = max(settled, float(ub[~keep].max()))
        if not keep.any():
            return max(settled, best)
        if used + 2 * int(keep.sum()) > budget:
            return max(settled, float(ub[keep].max()))
        L, U = L[keep], U[keep]
        j = np.argmax((U - L) * R, axis=1)
        rows = np.arange(len(L))
        mid = (L[rows, j] + U[rows, j]) / 2
        L2, U2 = L.copy(), U.copy()
        U[rows, j] = mid
        L2[rows, j] = mid
        L, U = np.concatenate([L, L2]), np.concatenate([U, U2])


def clear_solutions(chain: K.Chain, T, margins, position_tol: float, orientation_tol: float) -> list:
    """Per target (N, 4, 4) in the base frame, an ik.Solution at least ``margins`` (dof,) from every limit, or
    None: a numeric search within the limits shrunk by the margins, so that whatever it finds is clear of them
    (a redundant arm's self-motion, a wrist turned the other way). None for all when a joint's range is no wider
    than twice its margin (no clear solution exists)."""
    T = np.asarray(T, dtype=float)
    inset = np.asarray(margins, dtype=float) * (1 + 1e-6)  # a solution on the inner limit is clear, not at 4.99999°
    lower = np.where(np.isfinite(chain.lower), chain.lower + inset, chain.lower)
    upper = np.where(np.isfinite(chain.upper), chain.upper - inset, chain.upper)
    if np.any(lower >= upper):
        return [None] * len(T)
    inner = replace(chain, lower=lower, upper=upper)
    q, _ = ik.numeric_solve(inner, T, seeds=20, first_only=True,  # one clear solution is enough: the nearest
                            starts=ik.table_starts(inner, T, 4, ik.WEIGHTS))  # clear table poses first
    M = q.shape[1]
    dp, dR = ik.pose_errors(chain, q.reshape(-1, chain.dof), np.repeat(T, M, axis=0))
    ok = ((dp <= position_tol) & (dR <= orientation_tol)).reshape(-1, M) & inner.within_limits(q)
    dp, dR = dp.reshape(-1, M), dR.reshape(-1, M)
    out = []
    for n in range(len(T)):
        k = np.nonzero(ok[n])[0]
        out.append(ik.Solution(q[n, k[0]].copy(), float(dp[n, k[0]]), float(dR[n, k[0]]), "clear of the limits", True)
                   if len(k) else None)
    return out
