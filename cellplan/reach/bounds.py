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


def clear_solutions(chain: K.Chain, T, margins, position_tol: float, orientation_tol: float) -> list:
    """Per target (N, 4, 4) in the base frame, an ik.Solution at least ``margins`` (dof,) from every limit, or
    None: a numeric search within the limits shrunk by the margins, so that whatever it finds is clear of them
    (a redundant arm's self-motion, a wrist turned the other way). None for all when a joint's range is no wider
    than twice its margin (no clear solution exists)."""
    T = np.asarray(T, dtype=float)
    lower = np.where(np.isfinite(chain.lower), chain.lower + margins, chain.lower)
    upper = np.where(np.isfinite(chain.upper), chain.upper - margins, chain.upper)
    if np.any(lower >= upper):
        return [None] * len(T)
    inner = replace(chain, lower=lower, upper=upper)
    q, _ = ik.numeric_solve(inner, T, seeds=24, first_only=True)  # one clear solution is enough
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
