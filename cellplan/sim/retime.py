"""Re-timing a move along its own path (method.md §16, reduced speed): what a controller's safety function does
inside a reduced-speed zone (SafeMove, UR safety planes, DCS).

The path is the move's own: q(s) with s the move's original time. A re-timed move runs it at the rate
σ(τ) = ds/dτ ≤ 1, so outside the slowed stretch it keeps its own profile (σ = 1) and the joint path never changes.
Where the cell run found the watched point inside a reduced-speed zone, σ is capped at the limit over the point's
speed there (:class:`SpeedCap`); the rate is then the largest one under the caps whose coordinates keep their
acceleration limits (each joint for a PTP move, the path length for a linear one): with x = σ², u = s̈ on each
stretch between knots, ÿ = y'(s)·u + y''(s)·x must stay within ±A (y the coordinate, ' = d/ds). This is the
reachability form of time-optimal path parametrisation (TOPP-RA, Pham & Pham 2018) with the extra bound σ ≤ 1:
a backward pass gives the largest x from which the end is still reachable, a forward pass takes the largest u
under it. So the robot slows before it enters, crosses at the cap and speeds up after it leaves; for a straight
crossing of length L at v_z of a move cruising at v with acceleration a the extra time is
L/v_z − L/v + (v − v_z)²/(a·v) (tests/test_zone_retiming.py works it by hand).
"""

from __future__ import annotations

import bisect
import hashlib
import math
from dataclasses import dataclass

import numpy as np

from .moves import Move

GRID = 0.005  # s of the original move between the re-timing's knots
REACH = 1.0  # a cap point caps the knots within this many grid steps of it (it stands for the samples around it)
X_MIN = 1e-8  # σ² never falls below this (a cap is never zero)


@dataclass(frozen=True, eq=False)
class SpeedCap:
    """Caps of the rate σ = ds/dτ of one move: at original times ``s`` (k,) (s, sorted, unique to 1 µs) the caps
    ``cap`` (k,) in (0, 1]: the rate at which the watched point keeps the zone's limit there."""

    s: np.ndarray
    cap: np.ndarray

    @staticmethod
    def of(s, cap) -> SpeedCap:
        """The caps at times ``s`` (any order, repeats allowed: the smallest cap of a time, to 1 µs, is kept)."""
        s = np.round(np.asarray(s, dtype=float), 6) + 0.0
        cap = np.minimum(np.asarray(cap, dtype=float), 1.0)
        if not len(s):
            return SpeedCap(np.zeros(0), np.zeros(0))
        order = np.lexsort((cap, s))  # by time, the smallest cap first
        s, cap = s[order], cap[order]
        first = np.concatenate([[True], np.diff(s) > 0])
        return SpeedCap(s[first], cap[first])

    def merged(self, other: SpeedCap | None) -> SpeedCap:
        """Both caps' points, the smaller cap where they name the same time (to 1 µs)."""
        if other is None:
            return self
        return SpeedCap.of(np.concatenate([self.s, other.s]), np.concatenate([self.cap, other.cap]))

    @property
    def lowest(self) -> float:
        """The smallest cap (the deepest slow-down asked for)."""
        return float(self.cap.min()) if len(self.cap) else 1.0

    @property
    def digest(self) -> str:
        """A short key naming these caps (the move caches and the zone memo key re-timed moves by it)."""
        d = self.__dict__.get("_digest")
        if d is None:
            a = np.stack([self.s, np.round(self.cap, 9) + 0.0]) if len(self.s) else np.zeros((2, 0))
            d = hashlib.sha256(a.tobytes()).hexdigest()[:16]
            object.__setattr__(self, "_digest", d)
        return d


class RetimedMove(Move):
    """``base`` run along its own path at the rate σ(τ) ≤ 1: knots ``s`` (original times), σ at them, the constant
    s̈ = ``u`` on each stretch and the new times ``tau`` of the knots."""

    def __init__(self, base: Move, s, sigma, u, tau, cap: SpeedCap):
        self.base, self.cap = base, cap
        self.s, self.sigma, self.u, self.tau = (np.asarray(x, dtype=float) for x in (s, sigma, u, tau))
        self.q0, self.q1 = base.q0, base.q1
        self.duration = float(self.tau[-1])
        self.key = base.key
        self.slowed_for_zone = cap.digest
        self.problems = list(getattr(base, "problems", []))
        self.umax = float(np.max(np.abs(self.u), initial=0.0))

    def s_of(self, t):
        """(s, σ) at times ``t`` (m,) of the re-timed move: the original time and the rate there."""
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        i = np.clip(np.searchsorted(self.tau, t, side="right") - 1, 0, len(self.u) - 1)
        d = t - self.tau[i]
        s = np.clip(self.s[i] + self.sigma[i] * d + 0.5 * self.u[i] * d * d, self.s[i], self.s[i + 1])
        return s, np.clip(self.sigma[i] + self.u[i] * d, 0.0, 1.0)

    def at(self, t):
        s, sd = self.s_of(t)
        q, qd = self.base.at(s)
        return q, qd * sd[:, None]

    def _s1(self, t: float) -> float:
        """:meth:`s_of`'s s at one time, in plain floats (the certified check asks for one time at a time)."""
        lists = self.__dict__.get("_lists")
        if lists is None:
            lists = self.__dict__["_lists"] = (self.tau.tolist(), self.s.tolist(), self.sigma.tolist(), self.u.tolist())
        tau, s, sig, u = lists
        t = min(max(float(t), 0.0), self.duration)
        i = min(max(bisect.bisect_right(tau, t) - 1, 0), len(u) - 1)
        d = t - tau[i]
        return min(max(s[i] + sig[i] * d + 0.5 * u[i] * d * d, s[i]), s[i + 1])

    def position(self, t: float) -> np.ndarray:
        return self.base.position(self._s1(t))

    def variation(self, ta: float, tb: float) -> np.ndarray:
        """The same path: the base's bound between the original times of ``ta`` and ``tb``."""
        if min(tb, self.duration) <= max(ta, 0.0):
            return np.zeros(len(self.q0))
        return self.base.variation(self._s1(ta), self._s1(tb))

    def variations(self, ta, tb) -> np.ndarray:
        ta, tb = np.asarray(ta, float), np.asarray(tb, float)
        out = self.base.variations(self.s_of(ta)[0], self.s_of(tb)[0])
        return np.where((np.minimum(tb, self.duration) > np.maximum(ta, 0.0))[:, None], out, 0.0)

    def sample_variations(self, t, q) -> np.ndarray:
        return self.base.sample_variations(self.s_of(t)[0], q)

    def rate_bounds(self):
        """σ ≤ 1 and q̈ = q̈_base(s)·σ² + q̇_base(s)·u: the base's |dq/dt| and |q̇| bounds, its |q̈| plus Q̇·max|u|."""
        X, Qd, Qdd = self.base.rate_bounds()
        return X, Qd, Qdd + Qd * self.umax

    def _range(self, ta, tb):
        """The largest σ and |u| over the stretches that [ta, tb] (arrays (k,)) touches: two (k,)."""
        ta, tb = np.atleast_1d(np.asarray(ta, float)), np.atleast_1d(np.asarray(tb, float))
        n = len(self.u)
        ia = np.clip(np.searchsorted(self.tau, np.minimum(ta, tb), side="right") - 1, 0, n - 1)
        ib = np.clip(np.searchsorted(self.tau, np.maximum(ta, tb), side="right") - 1, 0, n - 1)
        st = self.__dict__.get("_table")
        if st is None:  # sparse tables of range maxima: level j holds the maxima of 2**j stretches
            sig = np.maximum(self.sigma[:-1], self.sigma[1:])
            levels = [(sig, np.abs(self.u))]
            while 2 ** len(levels) <= n:
                h = 2 ** (len(levels) - 1)
                a, b = levels[-1]
                levels.append((np.maximum(a[:-h], a[h:]), np.maximum(b[:-h], b[h:])))
            st = self.__dict__["_table"] = levels
        j = np.floor(np.log2(ib - ia + 1)).astype(int)
        smax, umax = np.empty(len(ia)), np.empty(len(ia))
        for lv in np.unique(j):
            m = j == lv
            a, b = st[lv]
            lo, hi = ia[m], ib[m] - 2 ** lv + 1
            smax[m], umax[m] = np.maximum(a[lo], a[hi]), np.maximum(b[lo], b[hi])
        return smax, umax

    def accel_bounds(self, ta, tb) -> np.ndarray:
        """q̈ = q̈_base(s)·σ² + q̇_base(s)·u over the stretches [ta, tb] touches (the base's bounds at their
        original times)."""
        ta, tb = np.atleast_1d(np.asarray(ta, float)), np.atleast_1d(np.asarray(tb, float))
        smax, umax = self._range(ta, tb)
        base = self.base.accel_bounds(self.s_of(ta)[0], self.s_of(tb)[0])
        return base * (smax ** 2)[:, None] + self.base.rate_bounds()[1][None, :] * umax[:, None]

    def speed_bounds(self, ta, tb):
        """|dq/dτ| = |dq/ds|·σ: the base's bounds times the largest σ over [ta, tb]."""
        smax, _ = self._range(ta, tb)
        X, Qd, _ = self.base.rate_bounds()
        return X[None, :] * smax[:, None], Qd[None, :] * smax[:, None]

    def slowed_spans(self, below: float = 0.999) -> list[tuple[float, float, float]]:
        """(start s, end s, lowest rate) of each stretch (times of the re-timed move) run slower than ``below``."""
        slow = self.sigma < below
        out, k = [], 0
        while k < len(slow):
            if not slow[k]:
                k += 1
                continue
            j = k
            while j + 1 < len(slow) and slow[j + 1]:
                j += 1
            out.append((float(self.tau[max(k - 1, 0)]), float(self.tau[min(j + 1, len(slow) - 1)]),
                        float(self.sigma[k:j + 1].min())))
            k = j + 1
        return out


def retime(move: Move, cap: SpeedCap, coordinates, limits) -> Move:
    """``move`` re-timed under ``cap`` (a :class:`RetimedMove`; ``move`` itself when nothing is capped).

    ``coordinates(s)`` → (y, ẏ), two (k, m) arrays: the coordinates whose acceleration is limited, at original
    times ``s`` (k,) (the joints of a PTP move, the path length of a linear one); ``limits`` (m,) their
    acceleration limits. The base's own accelerations are always allowed (σ = 1 is the base move)."""
    T = float(move.duration)
    if T <= 0 or not len(cap.s):
        return move
    n = max(2, int(math.ceil(T / GRID)))
    s = np.linspace(0.0, T, n + 1)
    ds = np.diff(s)
    xmax = np.ones(n + 1)
    h = T / n
    # every knot within REACH·h of a cap point takes its cap (the points stand for the samples around them)
    lo = np.searchsorted(cap.s, s - REACH * h, side="left")
    hi_ = np.searchsorted(cap.s, s + REACH * h, side="right")
    c2 = np.maximum(cap.cap, math.sqrt(X_MIN)) ** 2
    if len(c2):
        st = [c2]  # range minima by a sparse table over the sorted points
        while 2 ** len(st) <= len(c2):
            w = 2 ** (len(st) - 1)
            st.append(np.minimum(st[-1][:-w], st[-1][w:]))
        has = hi_ > lo
        j = np.floor(np.log2(np.maximum(hi_ - lo, 1))).astype(int)
        for lv in np.unique(j[has]):
            m = has & (j == lv)
            a_, b_ = lo[m], hi_[m] - 2 ** lv
            xmax[m] = np.minimum(xmax[m], np.minimum(st[lv][a_], st[lv][b_]))
    if np.all(xmax >= 1.0):
        return move
    # the coordinates' first derivative at the knots and their second from both sides
    e = min(1e-5, h / 4)
    _, y1 = coordinates(s)
    _, yl = coordinates(np.clip(s - e, 0.0, T))
    _, yr = coordinates(np.clip(s + e, 0.0, T))
    y1 = np.asarray(y1, float).reshape(n + 1, -1)
    left = (y1 - np.asarray(yl, float).reshape(n + 1, -1)) / e
    right = (np.asarray(yr, float).reshape(n + 1, -1) - y1) / e
    left[0], right[-1] = right[0], left[-1]
    a = np.concatenate([y1, y1], axis=1)  # (n+1, 2m): rows a·u + b·x within ±A
    b = np.concatenate([left, right], axis=1)
    A = np.concatenate([limits, limits]).astype(float)[None, :]
    A = np.maximum(A, np.abs(b) * (1 + 1e-9))  # the base itself (x = 1, u = 0) is always allowed
    moving = np.abs(a) > 1e-9
    with np.errstate(divide="ignore", invalid="ignore"):
        # rows that do not move: a bound on x alone
        fixed = np.where(~moving & (np.abs(b) > 0), A / np.abs(b), np.inf)
        xmax = np.minimum(xmax, fixed.min(axis=1))
        inv = np.where(moving, 1.0 / np.where(moving, a, 1.0), 0.0)
        L0 = np.where(moving, -A * np.abs(inv), -np.inf)  # u ≥ L0 + L1·x and u ≤ U0 + L1·x, row by row
        U0 = np.where(moving, A * np.abs(inv), np.inf)
        L1 = np.where(moving, -b * inv, 0.0)
        # α(x) ≤ β(x): for every pair (j, k), x·(L1_j − L1_k) ≤ U0_k − L0_j
        coef = L1[:, :, None] - L1[:, None, :]
        rhs = U0[:, None, :] - L0[:, :, None]
        pair = np.where((coef > 1e-12) & np.isfinite(rhs), rhs / np.where(coef > 1e-12, coef, 1.0), np.inf)
    xs = np.maximum(np.minimum(xmax, pair.reshape(n + 1, -1).min(axis=1)), X_MIN)
    capped = np.flatnonzero(xs < 1.0 - 1e-12)
    if not len(capped):
        return move
    first, last = int(capped[0]), int(capped[-1])
    fin = np.isfinite(L0)
    # backward: the largest x at knot i from which knot i+1's set is reached decelerating as hard as allowed
    # (x ≤ (hi[i+1] − 2Δ·L0_k)/(1 + 2Δ·L1_k) for every row k); σ = 1 wherever no cap is near (the base is feasible)
    C = 1.0 + 2.0 * ds[:, None] * L1[:-1]
    R = -2.0 * ds[:, None] * np.where(fin[:-1], L0[:-1], 0.0)
    use = fin[:-1] & (C > 1e-12)
    hi = np.minimum(xs, 1.0).tolist()
    Ru, Cu = np.where(use, R, np.inf)[:last].tolist(), np.where(use, C, 1.0)[:last].tolist()
    for i in range(last - 1, -1, -1):  # (plain floats: the rows are small; a row that does not bound: +inf)
        h1 = hi[i + 1]
        lim = min([(h1 + r) / c for r, c in zip(Ru[i], Cu[i])])
        h = max(min(hi[i], lim), X_MIN)
        if i < first and h >= hi[i]:
            break  # back to the base's own rate: nothing before it is touched
        hi[i] = h
    # forward: the largest acceleration that stays under the backward bound
    hi_a = np.asarray(hi)
    x = np.ones(n + 1)
    u = np.zeros(n)
    below = np.flatnonzero(hi_a < 1.0 - 1e-12)
    start = max((int(below[0]) if len(below) else first) - 1, 0)
    x[: start + 1] = hi_a[: start + 1]
    xi = float(x[start])
    L0s, U0s = np.where(fin, L0, -np.inf)[start:].tolist(), np.where(fin, U0, np.inf)[start:].tolist()
    L1s = np.where(fin, L1, 0.0)[start:].tolist()  # u within [L0 + L1·x, U0 + L1·x], row by row
    for i in range(start, n):
        l1s = L1s[i - start]
        lo_u = max([l0 + l1 * xi for l0, l1 in zip(L0s[i - start], l1s)])
        up_u = min([u0 + l1 * xi for u0, l1 in zip(U0s[i - start], l1s)])
        d2 = 2.0 * float(ds[i])
        ui = max(min(up_u, (hi[i + 1] - xi) / d2), lo_u)
        xn = min(max(xi + d2 * ui, X_MIN), hi[i + 1], 1.0)
        u[i] = (xn - xi) / d2
        x[i + 1] = xi = xn
        if i > last and xn >= 1.0:
            break  # back at the base's own rate: σ = 1 to the end
    sigma = np.sqrt(x)
    dtau = 2.0 * ds / (sigma[:-1] + sigma[1:])
    tau = np.concatenate([[0.0], np.cumsum(dtau)])
    return RetimedMove(move, s, sigma, u, tau, cap)


def joint_coordinates(move: Move):
    """The coordinates of a PTP move: its joints."""
    return move.at


def path_coordinates(move) -> object:
    """The coordinate of a linear move: its path length (move.path, a sim.motion.PathProfile)."""
    def coords(s):
        ell, v = move.path.at(s)
        return ell[:, None], v[:, None]
    return coords
