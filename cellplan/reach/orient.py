"""The smallest orientation error with the position held (docs/reach-and-workspace.md, "Orientation").

When a pose has no solution, is its position reachable with another orientation of the tool, and how far from
the one asked? A weighted position-first IK answers with whatever orientation its start converges to (every such
answer seen was 90°), and misses positions it could reach. This is a search: the target's orientation is turned
about :data:`AXES` tilt axes (a Fibonacci sphere, in the tool frame) by the angles of :data:`LEVELS`, all at once
(one batched IK); the first level with a solution within the joint limits brackets the smallest error found, which
is then bisected on every axis that reached (:data:`BISECTIONS` halvings), and once more on axes scattered about
the best one. The answer is an upper bound of the
true smallest error (the error of a solution found), to about (level step) / 2^BISECTIONS, or None when no turned
orientation reaches the position."""

from __future__ import annotations

import math

import numpy as np

from .. import transforms as tf
from ..kinematics import ik

AXES = 64
SEARCHED = 32  # poses searched per robot and run (reach.verdicts: the rest by a position-first solve, as their
# reason says)
NUMERIC_AXES = 24  # tilt axes of an arm solved numerically (each turned pose a damped least squares solve)
LEVELS = np.radians([1, 2, 5, 10, 15, 20, 30, 45, 60, 90, 120, 150, 180])
BISECTIONS = 10
NUMERIC_STAGES = ((4, 60),)  # one short numeric stage per turned pose (a search over many poses)
CONTINUE = 20  # iterations of a bisection's solve from the last turn that reached (a near start converges in fewer)


def fibonacci_axes(n: int = AXES) -> np.ndarray:
    """(n, 3) unit vectors spread evenly over the sphere."""
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z * z)
    phi = k * math.pi * (3 - math.sqrt(5))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _turned(T: np.ndarray, axes: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """(len(axes), 4, 4): ``T`` with its orientation turned about each tool-frame axis by its angle."""
    out = np.repeat(T[None], len(axes), axis=0)
    out[:, :3, :3] = T[:3, :3] @ tf.rot_axis(axes, angles)[:, :3, :3]
    return out


def _solve(chain, T, position_tol, orientation_tol):
    """Per pose of ``T``: (valid?, joints of its first valid solution)."""
    b = ik.solve_arrays(chain, T, position_tol, orientation_tol, first_only=True, stages=NUMERIC_STAGES,
                        retry=False)
    valid = b.valid
    ok = valid.any(axis=1)
    k = np.argmax(valid, axis=1)
    return ok, b.q[np.arange(len(T)), k]


def _solve_from(chain, T, q_start, position_tol, orientation_tol):
    """:func:`_solve` of a numeric arm from one start per pose (``q_start`` (N, n): the solution of a nearby turn
    of the same axis): damped least squares continues from there, stopping once it converges or stalls, where the
    seed table's starts cost the full iterations of every pose (most of a bisection's time)."""
    q = ik.numeric_solve(chain, T, seeds=0, iterations=CONTINUE, tol=1e-9, first_only=True,
                         starts=np.asarray(q_start, float)[:, None, :])[0][:, 0]
    q = ik.wrap_into_limits(chain, q[:, None, :])[:, 0]
    dp, dR = ik.pose_errors(chain, q, T)
    return (dp <= position_tol) & (dR <= orientation_tol) & chain.within_limits(q), q


def _solve_near(chain, T, q_start, position_tol, orientation_tol):
    """Per pose of ``T``, near the joints ``q_start`` (N, n) of a turn that reached: a numeric arm continues from
    them (:func:`_solve_from`), an analytic one solves as ever (:func:`_solve`)."""
    if ik.analytic_solver(chain) is None:
        return _solve_from(chain, T, q_start, position_tol, orientation_tol)
    return _solve(chain, T, position_tol, orientation_tol)


def _bisect(chain, Ti, axes, lo, hi, position_tol, orientation_tol, q0):
    """Per axis: the smallest turn in (lo, hi] found reaching (hi reaches), with its joints, by bisection (each
    turn solved near the axis's last turn that reached: :func:`_solve_near`)."""
    best_q = list(q0)
    for _ in range(BISECTIONS):
        mid = (lo + hi) / 2
        good, qm = _solve_near(chain, _turned(Ti, axes, mid), np.array(best_q), position_tol, orientation_tol)
        for j in np.nonzero(good)[0]:
            best_q[j] = qm[j]
        hi, lo = np.where(good, mid, hi), np.where(good, lo, mid)
    return hi, best_q


def _around(axis: np.ndarray, spread: float, n: int, seed: int = 0) -> np.ndarray:
    """``n`` unit vectors scattered about ``axis`` by about ``spread`` rad (seeded)."""
    v = axis + np.random.default_rng(seed).normal(scale=spread, size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def smallest_orientation_error(chain, T, position_tol: float, orientation_tol: float, axes: int | None = None):
    """For each TCP target of ``T`` ((N, 4, 4), base frame): (joints, error rad, tilt axis in the tool frame) of
    the smallest orientation error the search finds with the position held, or None (no turned orientation
    reaches the position within the joint limits). ``axes``: default 4 x :data:`AXES` for an analytic solver,
    :data:`NUMERIC_AXES` else."""
    T = np.asarray(T, float).reshape(-1, 4, 4)
    if axes is None:  # a numeric arm's turned poses cost damped least squares each: fewer axes (the second round
        axes = AXES * 4 if ik.analytic_solver(chain) is not None else NUMERIC_AXES  # scatters about the best)
    F = fibonacci_axes(axes)
    out = []
    for Ti in T:
        out.append(_search(chain, Ti, np.concatenate([_principal(Ti), F]), position_tol, orientation_tol))
    return out


def _principal(Ti: np.ndarray) -> np.ndarray:
    """The tool's own axes and the base frame's, both signs, in the tool frame: the one turn a planar arm or a
    SCARA can make (about its joints' common axis) is among them, which scattered axes never hit exactly."""
    E = np.eye(3)
    return np.concatenate([E, -E, (Ti[:3, :3].T @ E).T, -(Ti[:3, :3].T @ E).T])


def _search(chain, Ti, A, position_tol, orientation_tol):
    """(joints, error rad, axis) of the smallest turn of ``Ti``'s orientation about the tool-frame axes ``A`` (and
    about axes scattered near the best of them) that reaches, or None."""
    nA, nL = len(A), len(LEVELS)
    ok, q = _solve(chain, _turned(Ti, np.tile(A, (nL, 1)), np.repeat(LEVELS, nA)), position_tol, orientation_tol)
    ok, q = ok.reshape(nL, nA), q.reshape(nL, nA, -1)
    levels = np.nonzero(ok.any(axis=1))[0]
    if not len(levels):
        return None
    L = int(levels[0])
    lo = LEVELS[L - 1] if L > 0 else 0.0
    reach = np.nonzero(ok[L])[0]
    hi, qs = _bisect(chain, Ti, A[reach], np.full(len(reach), lo), np.full(len(reach), LEVELS[L]),
                     position_tol, orientation_tol, q[L, reach])
    j = int(np.argmin(hi))
    best = (qs[j], float(hi[j]), A[reach[j]])
    # a second round about the best axis: turns it reaches by, below the best so far
    near = _around(best[2], 0.25, max((nA - 12) // 4, 16))
    good, qn = _solve_near(chain, _turned(Ti, near, np.full(len(near), best[1])),
                           np.repeat(np.asarray(best[0], float)[None], len(near), axis=0), position_tol,
                           orientation_tol)  # near the best turn's joints
    if good.any():
        sel = np.nonzero(good)[0]
        hi2, qs2 = _bisect(chain, Ti, near[sel], np.full(len(sel), lo), np.full(len(sel), best[1]),
                           position_tol, orientation_tol, qn[sel])
        k = int(np.argmin(hi2))
        if hi2[k] < best[1]:
            best = (qs2[k], float(hi2[k]), near[sel[k]])
    return best[0], best[1], tuple(float(x) for x in best[2])


# --------------------------------------------------------------------------- #
# the oriented reach margin

MARGIN_LADDER = np.array([0.002, 0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5])  # m
MARGIN_CAP = float(MARGIN_LADDER[-1])  # a margin this large or more is reported as this
MARGIN_BISECTIONS = 7


def margin_directions(chain, T, q) -> np.ndarray:
    """The directions (base frame, unit) the oriented margin is measured in: the base's ±x, ±y, ±z and the tool's
    ±z (its approach and retreat), those the TCP can move in with its orientation held at the solution ``q``
    (the 6-D Jacobian reaches [d; 0] within 10 %: a planar arm's out-of-plane directions do not count)."""
    return margin_directions_many(chain, np.asarray(T, float)[None], np.asarray(q, float)[None])[0]


def margin_directions_many(chain, T, Q) -> list:
    """:func:`margin_directions` of targets ``T`` (N, 4, 4) at their solutions ``Q`` (N, n): one batched Jacobian
    and pseudo-inverse (the least-squares step to each [d; 0], as ``lstsq`` gives it), the directions per target."""
    from ..kinematics import chain as K

    T, Q = np.asarray(T, float).reshape(-1, 4, 4), np.asarray(Q, float).reshape(len(T), -1)
    E = np.eye(3)
    D = np.concatenate([np.broadcast_to(E, (len(T), 3, 3)), np.broadcast_to(-E, (len(T), 3, 3)),
                        T[:, None, :3, 2], -T[:, None, :3, 2]], axis=1)  # (N, 8, 3)
    J = K.jacobian(chain, Q).reshape(len(T), 6, -1)
    want = np.concatenate([D, np.zeros_like(D)], axis=2).transpose(0, 2, 1)  # (N, 6, 8)
    dq = np.linalg.pinv(J) @ want
    ok = np.linalg.norm(J @ dq - want, axis=1) < 0.1  # (N, 8)
    out = []
    for Di, oki in zip(D, ok):
        keep: list[np.ndarray] = []
        for d in Di[oki]:  # np.allclose(d, k, atol=1e-9) of each kept k, without its per-call cost
            if not any(bool(np.all(np.abs(d - k) <= 1e-9 + 1e-5 * np.abs(k))) for k in keep):
                keep.append(d)
        out.append(np.array(keep).reshape(-1, 3))
    return out


def oriented_margins(chain, T, Q, position_tol: float, orientation_tol: float) -> list:
    """Per reachable TCP target of ``T`` ((N, 4, 4), base frame) with its solution ``Q`` ((N, n)): (margin m,
    direction) — how far the position can move, the orientation held, before it is unreachable within the joint
    limits, the smallest over :func:`margin_directions` (at most :data:`MARGIN_CAP`); None without a direction.
    Every target's ladder is one batched IK, and so is each round of the bisections (a solve per target and
    round cost a thousand UR10e poses 35 s)."""
    T = np.asarray(T, float).reshape(-1, 4, 4)
    Ds = margin_directions_many(chain, T, np.asarray(Q, float).reshape(len(T), -1)) if len(T) else []
    nL = len(MARGIN_LADDER)
    out: list[tuple[float, tuple[float, ...]] | None] = [None] * len(T)
    have = [i for i, D in enumerate(Ds) if len(D)]
    if not have:
        return out
    # up the ladder, each level asked of the directions that passed every level below (where each first fails)
    who0 = np.concatenate([np.full(len(Ds[i]), i) for i in have])
    dir0 = np.concatenate([np.arange(len(Ds[i])) for i in have])
    vec0 = np.concatenate([Ds[i] for i in have])
    first = np.full(len(who0), nL)
    on = np.arange(len(who0))
    for k in range(nL):
        if not len(on):
            break
        P = T[who0[on]].copy()
        P[:, :3, 3] += MARGIN_LADDER[k] * vec0[on]
        good, _ = _solve(chain, P, position_tol, orientation_tol)
        first[on[~good]] = k
        on = on[good]
    items = []  # (target, direction, lo, hi) of every direction that fails on the ladder
    for i in have:
        rows = np.nonzero(who0 == i)[0]
        if np.all(first[rows] == nL):
            out[i] = (MARGIN_CAP, tuple(float(x) for x in Ds[i][0]))
            continue
        for r in rows[first[rows] < nL]:
            k = int(first[r])
            items.append((i, int(dir0[r]), MARGIN_LADDER[k - 1] if k > 0 else 0.0, float(MARGIN_LADDER[k])))
    if not items:
        return out
    who = np.array([i for i, _, _, _ in items])
    dirs = np.array([Ds[i][d] for i, d, _, _ in items])
    lo = np.array([x for _, _, x, _ in items], float)
    hi = np.array([x for _, _, _, x in items], float)
    for _ in range(MARGIN_BISECTIONS):
        mid = (lo + hi) / 2
        P = T[who].copy()
        P[:, :3, 3] += mid[:, None] * dirs
        good, _ = _solve(chain, P, position_tol, orientation_tol)
        lo, hi = np.where(good, mid, lo), np.where(good, hi, mid)
    for i in sorted(set(who.tolist())):
        rows = np.nonzero(who == i)[0]
        j = int(rows[np.argmin(lo[rows])])
        out[i] = (float(lo[j]), tuple(float(x) for x in dirs[j]))
    return out
