"""Inverse kinematics (method.md §3): analytic where the structure allows, numerical otherwise.

Every solver works on the canonical chain of :mod:`cellplan.kinematics` seen as
a product of exponentials: at q = 0 joint i has the unit axis ω_i through the
point r_i (base frame) and the flange is at M, so that
``fk(q) = e^{ξ1 q1} ··· e^{ξn qn} · M``. The analytic solvers reduce a target
to Paden-Kahan subproblems and are vectorised over N targets:

* ``planar2r`` — two parallel revolute axes ([K5], elbow up / down);
* ``scara`` — R R T (R) with all axes parallel (both elbow solutions);
* ``spherical_wrist`` — 6R, axes 2 ∥ 3, wrist axes 4-5-6 meeting in a point
  (shoulder and lateral offsets allowed): up to 8 solutions;
* ``ur_wrist`` — 6R, axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting (Universal Robots
  type): up to 8 solutions.

Any other chain uses damped least squares with joint limits from deterministic
multi-start seeds, returning every distinct solution found. All solutions are
checked by forward kinematics; joints whose limits span more than one turn get
every in-limit 2π variant on request.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from . import kinematics as K
from . import transforms as tf

PAR_TOL = 1e-9  # parallel / intersecting axes


# --------------------------------------------------------------------------- #
# the chain as a product of exponentials


@dataclass(frozen=True)
class Screws:
    omega: np.ndarray  # (n, 3) unit axes at q = 0
    point: np.ndarray  # (n, 3) a point on each axis (the joint origin)
    revolute: np.ndarray  # (n,) bool
    home: np.ndarray  # (4, 4) flange at q = 0


def screws(chain: K.Chain) -> Screws:
    H, frames = K.fk(chain, np.zeros(chain.dof), frames=True)
    return Screws(frames[:, 0, :].copy(), frames[:, 1, :].copy(), chain.revolute, H)


def _rot(w, theta):
    """Rotation matrices (N, 3, 3) about the fixed unit axis ``w`` by angles ``theta`` (N,)."""
    return tf.rot_axis(w, theta)[..., :3, :3]


def _apply_rot(R, v):
    return np.einsum("nij,nj->ni", R, v)


def _proj(w, v):
    """Component of vectors v (N, 3) perpendicular to the unit axis w."""
    return v - np.outer(v @ w, w)


def _sp1(w, u, v):
    """Angle of the rotation about w taking direction u to direction v (both (N, 3)), and whether it is defined."""
    up, vp = _proj(w, u), _proj(w, v)
    ok = (np.linalg.norm(up, axis=1) > 1e-12) & (np.linalg.norm(vp, axis=1) > 1e-12)
    return np.arctan2(np.cross(up, vp) @ w, np.einsum("ni,ni->n", up, vp)), ok


def _cos_sin_eq(A, B, C):
    """Both solutions θ of A cos θ + B sin θ = C; ``exact`` where |C| <= sqrt(A² + B²)."""
    rho = np.hypot(A, B)
    safe = np.where(rho < 1e-15, 1.0, rho)
    ratio = C / safe
    exact = (np.abs(ratio) <= 1.0 + 1e-9) & (rho >= 1e-15)
    base = np.arctan2(B, A)
    d = np.arccos(np.clip(ratio, -1.0, 1.0))
    return np.stack([base + d, base - d]), exact


def _rotate_about_line(w, r, theta, x):
    """Points x (N, 3) rotated about the line (w through r) by theta (N,)."""
    return r + _apply_rot(_rot(w, theta), x - r)


def _closest_point(p1, d1, p2, d2):
    """Midpoint of the closest points of two lines, and their distance."""
    n = np.cross(d1, d2)
    nn = n @ n
    if nn < 1e-18:
        return None, np.linalg.norm(np.cross(p2 - p1, d1))
    t1 = np.cross(p2 - p1, d2) @ n / nn
    t2 = np.cross(p2 - p1, d1) @ n / nn
    a, b = p1 + t1 * d1, p2 + t2 * d2
    return 0.5 * (a + b), float(np.linalg.norm(a - b))


def _parallel(a, b) -> bool:
    return np.linalg.norm(np.cross(a, b)) < 1e-7


# --------------------------------------------------------------------------- #
# analytic solvers (each returns q (N, K, n) and an "exact" mask (N, K))


def _planar(S: Screws, i: int, j: int, P, Q):
    """Joints i, j (parallel revolute axes) such that e^{ξi θi} e^{ξj θj} P = Q: 2 solutions."""
    wi, wj = S.omega[i], S.omega[j]
    ri, rj = S.point[i], S.point[j]
    a = _proj(wj, P - rj)
    b = np.broadcast_to(_proj(wj, (ri - rj)[None, :]), a.shape)
    dp = np.linalg.norm(_proj(wi, Q - ri), axis=1)
    A = np.einsum("ni,ni->n", a, b)
    B = np.einsum("ni,ni->n", np.cross(wj, a), b)
    C = 0.5 * (np.einsum("ni,ni->n", a, a) + np.einsum("ni,ni->n", b, b) - dp * dp)
    tj, exact = _cos_sin_eq(A, B, C)
    out_i, out_j, ok = [], [], []
    for k in range(2):
        Pj = _rotate_about_line(wj, rj, tj[k], P)
        ti, defined = _sp1(wi, Pj - ri, Q - ri)
        out_i.append(ti)
        out_j.append(tj[k])
        ok.append(exact)
    return np.stack(out_i, 1), np.stack(out_j, 1), np.stack(ok, 1)


def _first_joint(S: Screws, w_target, P_h, par: int):
    """θ1 such that the component along axis ``par`` of e^{-ξ1 θ1} w_target matches that of P_h: 2 solutions."""
    w1, r1 = S.omega[0], S.point[0]
    w2, r2 = S.omega[par], S.point[par]
    v = w_target - r1
    c12 = w1 @ w2
    A = v @ w2 - (v @ w1) * c12
    B = -(np.cross(w1, v) @ w2)
    C = (P_h - r2) @ w2 - (r1 - r2) @ w2 - c12 * (v @ w1)
    t, exact = _cos_sin_eq(A, B, C)
    singular = np.hypot(A, B) < 1e-9  # target on axis 1: θ1 free
    t = np.where(singular[None, :], 0.0, t)
    return t, exact | singular


def _rigid_inv_rot(S: Screws, i: int, theta, X):
    """e^{-ξi θ} applied to points X (N, 3)."""
    return _rotate_about_line(S.omega[i], S.point[i], -theta, X)


class AnalyticSolver:
    kind = "analytic"
    branches: tuple[str, ...] = ()

    def __init__(self, chain: K.Chain, S: Screws):
        self.chain, self.S = chain, S

    def solve(self, H):  # pragma: no cover - interface
        raise NotImplementedError


class Planar2R(AnalyticSolver):
    kind = "planar2r"
    branches = ("elbow A", "elbow B")

    @classmethod
    def detect(cls, chain, S):
        if chain.dof == 2 and S.revolute.all() and _parallel(*S.omega):
            return cls(chain, S)
        return None

    def solve(self, H):
        S = self.S
        G0 = H @ np.linalg.inv(S.home)
        P = np.broadcast_to(S.home[:3, 3], (H.shape[0], 3))
        Q = tf.apply(G0, S.home[:3, 3])
        t1, t2, ok = _planar(S, 0, 1, P, Q)
        return np.stack([t1, t2], axis=2), ok


class Scara(AnalyticSolver):
    kind = "scara"
    branches = ("elbow A", "elbow B")

    @classmethod
    def detect(cls, chain, S):
        if chain.dof not in (3, 4) or chain.kinds[:3] != ("R", "R", "T"):
            return None
        if chain.dof == 4 and chain.kinds[3] != "R":
            return None
        if not all(_parallel(S.omega[0], S.omega[k]) for k in range(1, chain.dof)):
            return None
        return cls(chain, S)

    def solve(self, H):
        S, n = self.S, self.chain.dof
        N = H.shape[0]
        G0 = H @ np.linalg.inv(S.home)
        P_h = S.point[3] if n == 4 else S.home[:3, 3]
        p_t = tf.apply(G0, P_h)
        w1, v3 = S.omega[0], S.omega[2]
        d3 = ((p_t - P_h) @ w1) / (v3 @ w1)
        P = P_h + d3[:, None] * v3
        t1, t2, ok = _planar(S, 0, 1, P, p_t)
        q = np.zeros((N, 2, n))
        q[:, :, 0], q[:, :, 1], q[:, :, 2] = t1, t2, d3[:, None]
        if n == 4:
            e = _any_perp(S.omega[3])
            for k in range(2):
                R12 = _rot(S.omega[0], t1[:, k]) @ _rot(S.omega[1], t2[:, k])
                target = np.einsum("nji,njk,k->ni", R12, G0[:, :3, :3], e)
                q[:, k, 3], _ = _sp1(S.omega[3], np.broadcast_to(e, (N, 3)), target)
        return q, ok


def _any_perp(w):
    a = np.array([1.0, 0.0, 0.0]) if abs(w[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    v = np.cross(w, a)
    return v / np.linalg.norm(v)


class SphericalWrist(AnalyticSolver):
    kind = "spherical_wrist"
    branches = tuple(f"{s} {e} {w}" for s in ("front", "back") for e in ("elbow A", "elbow B")
                     for w in ("wrist A", "wrist B"))

    @classmethod
    def detect(cls, chain, S):
        if chain.dof != 6 or not S.revolute.all():
            return None
        w, r = S.omega, S.point
        if not _parallel(w[1], w[2]) or _parallel(w[0], w[1]):
            return None
        c45, d45 = _closest_point(r[3], w[3], r[4], w[4])
        c56, d56 = _closest_point(r[4], w[4], r[5], w[5])
        if c45 is None or c56 is None or d45 > PAR_TOL or d56 > PAR_TOL:
            return None
        if np.linalg.norm(c45 - c56) > 1e-7 or _parallel(w[3], w[4]) or _parallel(w[4], w[5]):
            return None
        solver = cls(chain, S)
        solver.W = 0.5 * (c45 + c56)
        return solver

    def solve(self, H):
        S = self.S
        N = H.shape[0]
        G0 = H @ np.linalg.inv(S.home)
        w_t = tf.apply(G0, self.W)
        t1s, ok1 = _first_joint(S, w_t, self.W, 1)
        q = np.zeros((N, 8, 6))
        ok = np.zeros((N, 8), bool)
        w4, w5, w6 = S.omega[3], S.omega[4], S.omega[5]
        for a in range(2):
            t1 = t1s[a]
            Q = _rigid_inv_rot(S, 0, t1, w_t)
            P = np.broadcast_to(self.W, (N, 3))
            t2, t3, ok23 = _planar(S, 1, 2, P, Q)
            for b in range(2):
                R123 = _rot(S.omega[0], t1) @ _rot(S.omega[1], t2[:, b]) @ _rot(S.omega[2], t3[:, b])
                G = np.swapaxes(R123, 1, 2) @ G0[:, :3, :3]
                g6 = np.einsum("nij,j->ni", G, w6)
                A = w4 @ w6 - (w5 @ w6) * (w4 @ w5)
                B = w4 @ np.cross(w5, w6)
                C = g6 @ w4 - (w4 @ w5) * (w5 @ w6)
                t5s, ok5 = _cos_sin_eq(np.full(N, A), np.full(N, B), C)
                for c in range(2):
                    t5 = t5s[c]
                    R5 = _rot(w5, t5)
                    x = _apply_rot(R5, np.broadcast_to(w6, (N, 3)))
                    t4, defined = _sp1(w4, x, g6)
                    t4 = np.where(defined, t4, 0.0)
                    R6 = np.swapaxes(R5, 1, 2) @ np.swapaxes(_rot(w4, t4), 1, 2) @ G
                    e = _any_perp(w6)
                    t6, _ = _sp1(w6, np.broadcast_to(e, (N, 3)), np.einsum("nij,j->ni", R6, e))
                    k = 4 * a + 2 * b + c
                    q[:, k] = np.stack([t1, t2[:, b], t3[:, b], t4, t5, t6], axis=1)
                    ok[:, k] = ok1 & ok23[:, b] & ok5
        return q, ok


class URWrist(AnalyticSolver):
    kind = "ur_wrist"
    branches = tuple(f"{s} {w} {e}" for s in ("shoulder A", "shoulder B") for w in ("wrist A", "wrist B")
                     for e in ("elbow A", "elbow B"))

    @classmethod
    def detect(cls, chain, S):
        if chain.dof != 6 or not S.revolute.all():
            return None
        w, r = S.omega, S.point
        if not (_parallel(w[1], w[2]) and _parallel(w[1], w[3])) or _parallel(w[0], w[1]):
            return None
        if _parallel(w[4], w[1]) or _parallel(w[4], w[5]):
            return None
        c56, d56 = _closest_point(r[4], w[4], r[5], w[5])
        if c56 is None or d56 > PAR_TOL:
            return None
        solver = cls(chain, S)
        solver.P = c56
        return solver

    def solve(self, H):
        S = self.S
        N = H.shape[0]
        w1, w2, w5, w6 = S.omega[0], S.omega[1], S.omega[4], S.omega[5]
        G0 = H @ np.linalg.inv(S.home)
        p_t = tf.apply(G0, self.P)
        t1s, ok1 = _first_joint(S, p_t, self.P, 1)
        q = np.zeros((N, 8, 6))
        ok = np.zeros((N, 8), bool)
        s3, s4 = np.sign(S.omega[2] @ w2), np.sign(S.omega[3] @ w2)
        for a in range(2):
            t1 = t1s[a]
            R1 = _rot(w1, t1)
            G = np.swapaxes(R1, 1, 2) @ G0[:, :3, :3]
            v = np.einsum("nij,j->ni", G, w6)
            A = w2 @ w6 - (w5 @ w6) * (w2 @ w5)
            B = w2 @ np.cross(w5, w6)
            C = v @ w2 - (w2 @ w5) * (w5 @ w6)
            t5s, ok5 = _cos_sin_eq(np.full(N, A), np.full(N, B), C)
            for b in range(2):
                t5 = t5s[b]
                R5 = _rot(w5, t5)
                x = np.einsum("nji,j->ni", G, w2)  # Gᵀ ω2
                y = np.einsum("nji,j->ni", R5, w2)  # R5ᵀ ω2
                t6, defined = _sp1(w6, x, y)
                t6 = np.where(defined, t6, 0.0)
                R6 = _rot(w6, t6)
                R234 = G @ np.swapaxes(R6, 1, 2) @ np.swapaxes(R5, 1, 2)
                e = _any_perp(w2)
                phi, _ = _sp1(w2, np.broadcast_to(e, (N, 3)), np.einsum("nij,j->ni", R234, e))
                # e^{ξ2θ2} e^{ξ3θ3} r4 = e^{-ξ1θ1} G0 e^{-ξ6θ6} e^{-ξ5θ5} r4
                X = np.broadcast_to(S.point[3], (N, 3))
                X = _rigid_inv_rot(S, 4, t5, X)
                X = _rigid_inv_rot(S, 5, t6, X)
                X = tf.apply(G0, X)
                Q = _rigid_inv_rot(S, 0, t1, X)
                t2, t3, ok23 = _planar(S, 1, 2, np.broadcast_to(S.point[3], (N, 3)), Q)
                for c in range(2):
                    t4 = (phi - t2[:, c] - s3 * t3[:, c]) * s4
                    k = 4 * a + 2 * b + c
                    q[:, k] = np.stack([t1, t2[:, c], t3[:, c], t4, t5, t6], axis=1)
                    ok[:, k] = ok1 & ok5 & ok23[:, c]
        return q, ok


ANALYTIC = (Planar2R, Scara, SphericalWrist, URWrist)


def analytic_solver(chain: K.Chain) -> AnalyticSolver | None:
    """The analytic solver for this chain's structure, or None."""
    if chain.coupling is not None:
        return None  # mimic joints: numerical
    S = screws(chain)
    for cls in ANALYTIC:
        solver = cls.detect(chain, S)
        if solver is not None:
            return solver
    return None


# --------------------------------------------------------------------------- #
# numerical solver


def pose_error(H, T, position_only: bool = False):
    """Twist-like error (N, 6) from poses H to targets T: position difference and rotation vector."""
    dp = T[..., :3, 3] - H[..., :3, 3]
    Rerr = T[..., :3, :3] @ np.swapaxes(H[..., :3, :3], -1, -2)
    angle = np.arccos(np.clip((np.trace(Rerr, axis1=-2, axis2=-1) - 1) / 2, -1, 1))
    axis = np.stack([Rerr[..., 2, 1] - Rerr[..., 1, 2], Rerr[..., 0, 2] - Rerr[..., 2, 0],
                     Rerr[..., 1, 0] - Rerr[..., 0, 1]], axis=-1)
    s = np.sin(angle)
    scale = np.where(s > 1e-9, angle / np.where(s > 1e-9, 2 * s, 1.0), 0.5)
    rv = axis * scale[..., None]
    # near 180° the antisymmetric part vanishes; use the symmetric part
    near_pi = angle > np.pi - 1e-3
    if np.any(near_pi):
        B = (Rerr[near_pi] + np.eye(3)) / 2
        k = np.argmax(np.diagonal(B, axis1=-2, axis2=-1), axis=-1)
        col = B[np.arange(len(k)), :, k]
        col /= np.linalg.norm(col, axis=-1, keepdims=True)
        rv[near_pi] = col * angle[near_pi][:, None]
    if position_only:
        rv = rv * 0.0
    return np.concatenate([dp, rv], axis=-1)


def numeric_solve(chain: K.Chain, T, seeds: int = 24, iterations: int = 200, tol: float = 1e-10,
                  weights=(1.0, 1.0, 1.0, 0.3, 0.3, 0.3), rng_seed: int = 0, q_seed=None):
    """Damped least squares with joint limits from ``seeds`` deterministic starts per target.

    T: (N, 4, 4) flange targets in the base frame. Returns q (N, seeds, n) and the
    final weighted error norm (N, seeds).
    """
    T = np.asarray(T, dtype=float)
    N, n = T.shape[0], chain.dof
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    rng = np.random.default_rng(rng_seed)
    q0 = lo + (hi - lo) * rng.random((seeds, n))
    q0[0] = np.clip(0.0, lo, hi)
    if q_seed is not None:
        q0[1] = np.clip(q_seed, lo, hi)
    q = np.broadcast_to(q0, (N, seeds, n)).reshape(N * seeds, n).copy()
    TT = np.repeat(T, seeds, axis=0)
    Wt = np.asarray(weights, dtype=float)
    lam = np.full(N * seeds, 1e-2)
    H, frames = K.fk(chain, q, frames=True)
    J_all = K.jacobian_from_frames(chain, H, frames)
    e = pose_error(H, TT) * Wt
    err = np.linalg.norm(e, axis=1)
    for _ in range(iterations):
        active = err > tol
        if not active.any():
            break
        idx = np.nonzero(active)[0]
        J = J_all[idx] * Wt[None, :, None]
        JJt = J @ np.swapaxes(J, 1, 2) + (lam[idx] ** 2)[:, None, None] * np.eye(6)
        dq = np.einsum("nji,nj->ni", J, np.linalg.solve(JJt, e[idx][..., None])[..., 0])
        q_new = np.clip(q[idx] + dq, lo, hi)
        H_new, fr_new = K.fk(chain, q_new, frames=True)
        e_new = pose_error(H_new, TT[idx]) * Wt
        err_new = np.linalg.norm(e_new, axis=1)
        better = err_new < err[idx]
        sel = idx[better]
        q[sel], e[sel], err[sel] = q_new[better], e_new[better], err_new[better]
        J_all[sel] = K.jacobian_from_frames(chain, H_new[better], fr_new[better])
        lam[sel] = np.maximum(lam[sel] * 0.3, 1e-6)
        lam[idx[~better]] = np.minimum(lam[idx[~better]] * 4.0, 1e3)
    return q.reshape(N, seeds, n), err.reshape(N, seeds)


# --------------------------------------------------------------------------- #
# the public entry point


@dataclass
class Solution:
    joints: np.ndarray  # (n,) rad / m
    position_error: float  # m
    orientation_error: float  # rad
    branch: str = ""
    within_limits: bool = True
    turn_variants: int = 1


@dataclass
class IKResult:
    target: np.ndarray  # flange in base, 4x4
    solutions: list[Solution] = field(default_factory=list)  # within limits and exact, best first
    rejected: list[Solution] = field(default_factory=list)  # exact but outside limits
    closest: Solution | None = None  # the best attempt when nothing is exact
    method: str = ""

    @property
    def reachable(self) -> bool:
        return bool(self.solutions)


def _errors(chain, q, T):
    H = K.fk(chain, q)
    dp = np.linalg.norm(H[..., :3, 3] - T[..., :3, 3], axis=-1)
    dR = tf.rotation_between(H, T)
    return dp, dR


def _wrap_into_limits(chain, q):
    """Shift revolute values by multiples of 2π into [lower, upper] where possible (nearest to 0)."""
    q = q.copy()
    two_pi = 2 * np.pi
    for j in range(chain.dof):
        if chain.kinds[j] != "R":
            continue
        lo, hi = chain.lower[j], chain.upper[j]
        v = np.mod(q[..., j] + np.pi, two_pi) - np.pi  # in [-π, π)
        if np.isfinite(lo) and np.isfinite(hi):
            # the in-limit variant closest to the middle of the range... prefer the one nearest 0
            cands = v[..., None] + two_pi * np.arange(-3, 4)
            inside = (cands >= lo - 1e-9) & (cands <= hi + 1e-9)
            score = np.where(inside, np.abs(cands), np.inf)
            best = np.argmin(score, axis=-1)
            chosen = np.take_along_axis(cands, best[..., None], -1)[..., 0]
            q[..., j] = np.where(np.isfinite(np.min(score, axis=-1)), chosen, v)
        else:
            q[..., j] = v
    return q


def _joint_variants(chain: K.Chain, j: int, v: float) -> list[float]:
    """The 2π variants of joint j's value v within its limits (v itself for prismatic or unlimited joints)."""
    if chain.kinds[j] != "R":
        return [v]
    lo, hi = chain.lower[j], chain.upper[j]
    ks = range(-3, 4) if np.isfinite(lo) and np.isfinite(hi) else [0]
    vals = [v + 2 * np.pi * k for k in ks if lo - 1e-9 <= v + 2 * np.pi * k <= hi + 1e-9]
    return vals or [v]


def turn_variants(chain: K.Chain, q) -> list[np.ndarray]:
    """Every 2π variant of the solution ``q`` that lies within the joint limits."""
    return [np.array(c) for c in itertools.product(*(_joint_variants(chain, j, q[j]) for j in range(chain.dof)))]


def _count_variants(chain, q) -> int:
    """len(turn_variants(chain, q)) without listing them: the product of each joint's in-limit variants."""
    return math.prod(len(_joint_variants(chain, j, q[j])) for j in range(chain.dof))


@dataclass
class Batch:
    """Every candidate of N targets: q (N, K, n), with errors and masks (N, K)."""

    q: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    exact: np.ndarray  # within the tolerances
    inside: np.ndarray  # within the joint limits
    branches: list[str]
    method: str

    @property
    def valid(self) -> np.ndarray:
        return self.exact & self.inside

    @property
    def success(self) -> np.ndarray:
        return self.valid.any(axis=1)


def solve_arrays(chain: K.Chain, T, position_tol: float = 1e-5, orientation_tol: float = 1.7453292519943295e-4,
                 position_only: bool = False, seeds: int = 24, retry: bool = True, iterations: int = 200) -> Batch:
    """Vectorised core of :func:`solve`: all candidates of flange targets ``T`` ((N, 4, 4), base frame)."""
    T = np.asarray(T, dtype=float)
    if T.ndim == 2:
        T = T[None]
    N = T.shape[0]
    solver = None if position_only else analytic_solver(chain)
    if solver is not None:
        q, _ = solver.solve(T)
        branches = list(solver.branches)
        method = solver.kind
    else:
        weights = (1, 1, 1, 0, 0, 0) if position_only else (1, 1, 1, 0.3, 0.3, 0.3)
        q, _ = numeric_solve(chain, T, seeds=seeds, weights=weights, iterations=iterations)
        branches = [""] * q.shape[1]
        method = "numeric"
    q = _wrap_into_limits(chain, q)
    Kc = q.shape[1]
    dp, dR = _errors(chain, q.reshape(N * Kc, -1), np.repeat(T, Kc, axis=0))
    dp, dR = dp.reshape(N, Kc), dR.reshape(N, Kc)
    if position_only:
        dR = np.zeros_like(dR)
    exact = (dp <= position_tol) & (dR <= orientation_tol)
    batch = Batch(q, dp, dR, exact, chain.within_limits(q), branches, method)
    if retry and solver is not None and chain.dof >= 6 and not batch.success.all():
        _numeric_retry(chain, T, batch, position_tol, orientation_tol, seeds)
    return batch


def solve(chain: K.Chain, T, position_tol: float = 1e-5, orientation_tol: float = 1.7453292519943295e-4,
          position_only: bool = False, seeds: int = 24, reference=None) -> list[IKResult]:
    """Solve flange targets ``T`` (4x4 or (N, 4, 4), base frame) for every distinct solution.

    Solutions within limits are sorted by distance to ``reference`` (default: zero);
    exact solutions outside the limits are kept as ``rejected`` (to explain a "no").
    """
    T = np.asarray(T, dtype=float)
    if T.ndim == 2:
        T = T[None]
    b = solve_arrays(chain, T, position_tol, orientation_tol, position_only, seeds)
    ref = np.zeros(chain.dof) if reference is None else np.asarray(reference, dtype=float)
    results = []
    for i in range(T.shape[0]):
        res = IKResult(T[i], method=b.method)
        seen: list[np.ndarray] = []
        order = np.argsort(np.linalg.norm(b.q[i] - ref, axis=1))
        for k in order:
            if not b.exact[i, k]:
                continue
            if any(np.max(np.abs(_angle_diff(chain, b.q[i, k], s))) < 1e-6 for s in seen):
                continue
            seen.append(b.q[i, k])
            sol = Solution(b.q[i, k].copy(), float(b.position_error[i, k]), float(b.orientation_error[i, k]),
                           b.branches[k], bool(b.inside[i, k]))
            if sol.within_limits:
                sol.turn_variants = _count_variants(chain, sol.joints)
                res.solutions.append(sol)
            else:
                res.rejected.append(sol)
        if not res.solutions:
            score = b.position_error[i] + 0.1 * b.orientation_error[i] + np.where(b.inside[i], 0.0, 1.0)
            k = int(np.argmin(score))
            res.closest = Solution(b.q[i, k].copy(), float(b.position_error[i, k]),
                                   float(b.orientation_error[i, k]), b.branches[k], bool(b.inside[i, k]))
        results.append(res)
    return results


def _angle_diff(chain, a, b):
    d = a - b
    rev = chain.revolute
    d[rev] = np.mod(d[rev] + np.pi, 2 * np.pi) - np.pi
    return d


def _numeric_retry(chain, T, batch: Batch, position_tol, orientation_tol, seeds):
    """Targets the analytic solver placed only approximately or outside the limits: add numeric candidates."""
    idx = np.nonzero(~batch.success)[0]
    q, _ = numeric_solve(chain, T[idx], seeds=seeds)
    Kn = q.shape[1]
    dp, dR = _errors(chain, q.reshape(len(idx) * Kn, -1), np.repeat(T[idx], Kn, axis=0))
    dp, dR = dp.reshape(len(idx), Kn), dR.reshape(len(idx), Kn)
    exact = (dp <= position_tol) & (dR <= orientation_tol)
    inside = chain.within_limits(q)
    score = np.where(exact & inside, dp + dR, np.inf)
    best = np.argmin(score, axis=1)
    found = np.isfinite(score[np.arange(len(idx)), best])
    if not found.any():
        return
    # one extra candidate column holding the best numeric solution (NaN-free copy of column 0 elsewhere)
    N, Kc, n = batch.q.shape
    extra_q = batch.q[:, :1].copy()
    extra = np.zeros((N, 1), bool)
    extra_dp = batch.position_error[:, :1].copy()
    extra_dR = batch.orientation_error[:, :1].copy()
    rows = idx[found]
    pick = best[found]
    extra_q[rows, 0] = q[found, pick]
    extra_dp[rows, 0] = dp[found, pick]
    extra_dR[rows, 0] = dR[found, pick]
    extra[rows, 0] = True
    batch.q = np.concatenate([batch.q, extra_q], axis=1)
    batch.position_error = np.concatenate([batch.position_error, extra_dp], axis=1)
    batch.orientation_error = np.concatenate([batch.orientation_error, extra_dR], axis=1)
    batch.exact = np.concatenate([batch.exact, extra], axis=1)
    batch.inside = np.concatenate([batch.inside, extra | batch.inside[:, :1]], axis=1)
    batch.branches = batch.branches + ["numeric"]
    batch.method += "+numeric"
