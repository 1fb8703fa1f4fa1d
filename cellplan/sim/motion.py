"""Joint and Cartesian motion profiles (method.md §6): [P1] trapezoids, [P2] via points, linear moves.

Pure numpy, SI units. A profile is analytic: timing and sampling evaluate the
closed forms, so no sampling error accumulates. Jerk-limited PTP profiles come
from ruckig (imported only when asked for).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def trapezoid_time(dq, v, a) -> np.ndarray:
    """[P1] Shortest duration (s) of a rest-to-rest move of ``|dq|`` under speed ``v`` and acceleration ``a``.

    ``|dq| ≥ v²/a``: trapezoid, |dq|/v + v/a; else triangular, 2·sqrt(|dq|/a). Arrays broadcast.
    """
    d = np.abs(np.asarray(dq, dtype=float))
    v = np.asarray(v, dtype=float)
    a = np.asarray(a, dtype=float)
    return np.where(d >= v * v / a, d / v + v / a, 2.0 * np.sqrt(d / a))


def blend_time(dq, tf, a) -> np.ndarray:
    """[P1] Acceleration time t_c of a move of ``dq`` in ``tf`` with acceleration magnitude ``a``.

    t_c = t_f/2 − ½·sqrt((t_f²·a − 4|Δq|)/a); needs a ≥ 4|Δq|/t_f² (0 for a joint that does not move).
    """
    d = np.abs(np.asarray(dq, dtype=float))
    a = np.asarray(a, dtype=float)
    disc = np.maximum(tf * tf * a - 4.0 * d, 0.0) / a
    tc = tf / 2.0 - 0.5 * np.sqrt(disc)
    return np.where(d > 0, tc, 0.0)


@dataclass(frozen=True)
class PTP:
    """A synchronised point-to-point move: every joint a [P1] trapezoid of the same duration."""

    q0: np.ndarray  # (n,) rad / m
    q1: np.ndarray
    duration: float  # s
    accel: np.ndarray  # (n,) the acceleration magnitude each joint uses
    tc: np.ndarray  # (n,) its acceleration time

    def at(self, t) -> tuple[np.ndarray, np.ndarray]:
        """(q, q̇) at times ``t`` (m,) in s: two (m, n) arrays ([P1] closed forms)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if t.shape == (1,):  # one time (the collision check's case): the same closed forms without broadcasting
            return self._at1(min(max(float(t[0]), 0.0), self.duration))
        t = np.clip(t, 0.0, self.duration)[:, None]
        T = self.duration
        sgn = np.sign(self.q1 - self.q0)
        a = self.accel * sgn
        tc = self.tc
        q = np.where(t <= tc, self.q0 + a * t * t / 2,
                     np.where(t <= T - tc, self.q0 + a * tc * (t - tc / 2), self.q1 - a * (t - T) ** 2 / 2))
        qd = np.where(t <= tc, a * t, np.where(t <= T - tc, a * tc, -a * (t - T)))
        moving = self.q1 != self.q0
        return np.where(moving, q, self.q0), np.where(moving, qd, 0.0)

    def position(self, t: float) -> np.ndarray:
        """q (n,) at one time ``t`` (s, clipped to the move): the [P1] closed forms joint by joint in plain floats
        (the collision check's bounds and placements ask this tens of thousands of times)."""
        c = self.__dict__.get("_pc")
        if c is None:
            a = self.accel * np.sign(self.q1 - self.q0)
            c = [(float(x0), float(aj), float(tj), float(x1), bool(x1 != x0))
                 for x0, aj, tj, x1 in zip(self.q0, a, self.tc, self.q1)]
            self.__dict__["_pc"] = c
        T = self.duration
        t = min(max(float(t), 0.0), T)
        return np.array([x0 if not mv else x0 + aj * t * t / 2 if t <= tj else
                         x0 + aj * tj * (t - tj / 2) if t <= T - tj else x1 - aj * (t - T) * (t - T) / 2
                         for x0, aj, tj, x1, mv in c])

    def _at1(self, t: float):
        c = self.__dict__.get("_c")
        if c is None:  # per joint: signed acceleration, and which joints move
            c = (self.accel * np.sign(self.q1 - self.q0), self.q1 != self.q0)
            self.__dict__["_c"] = c
        a, moving = c
        T, tc, q0, q1 = self.duration, self.tc, self.q0, self.q1
        first, mid = t <= tc, t <= T - tc
        q = np.where(first, q0 + a * (t * t / 2), np.where(mid, q0 + a * tc * (t - tc / 2), q1 - a * ((t - T) ** 2 / 2)))
        qd = np.where(first, a * t, np.where(mid, a * tc, -a * (t - T)))
        return np.where(moving, q, q0)[None], np.where(moving, qd, 0.0)[None]

    @property
    def peak_velocity(self) -> np.ndarray:
        """(n,) the largest |q̇| of each joint: a·t_c."""
        return self.accel * self.tc


def ptp(q0, q1, vmax, amax, scale: float = 1.0) -> PTP:
    """[P1] A synchronised PTP move from ``q0`` to ``q1`` ((n,), rad / m) under per-joint limits (n,).

    The duration is the largest single-joint minimum time at ``scale``·vmax (the speed
    override); each joint then runs a trapezoid with its own acceleration over it.
    """
    q0 = np.asarray(q0, dtype=float)
    q1 = np.asarray(q1, dtype=float)
    v = np.asarray(vmax, dtype=float) * scale
    a = np.asarray(amax, dtype=float)
    dq = q1 - q0
    T = float(np.max(trapezoid_time(dq, v, a), initial=0.0))
    if T <= 0:
        return PTP(q0, q1, 0.0, a, np.zeros_like(a))
    return PTP(q0, q1, T, a, blend_time(dq, T, a))


def ptp_jerk_limited(q0, q1, vmax, amax, jmax, scale: float = 1.0):
    """A time-optimal jerk-limited PTP move by ruckig, phase-synchronised (the joint path stays the straight line).

    Returns (duration s, sampler(t) -> (q, q̇)).
    """
    from ruckig import InputParameter, Ruckig, Synchronization, Trajectory

    n = len(q0)
    inp = InputParameter(n)
    inp.current_position = list(map(float, q0))
    inp.target_position = list(map(float, q1))
    inp.current_velocity = inp.current_acceleration = [0.0] * n
    inp.target_velocity = inp.target_acceleration = [0.0] * n
    inp.max_velocity = list(np.asarray(vmax, dtype=float) * scale)
    inp.max_acceleration = list(map(float, amax))
    inp.max_jerk = list(map(float, jmax))
    inp.synchronization = Synchronization.Phase
    traj = Trajectory(n)
    Ruckig(n).calculate(inp, traj)
    T = float(traj.duration)

    def at(t):
        ts = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, T)
        q = np.empty((len(ts), n))
        qd = np.empty((len(ts), n))
        for k, tk in enumerate(ts):
            p, v, _ = traj.at_time(float(tk))
            q[k], qd[k] = p, v
        return q, qd

    return T, at


# --------------------------------------------------------------------------- #
# [P2] via points: linear segments with parabolic blends


@dataclass(frozen=True)
class ViaPath:
    """[P2] A trajectory through via points q_1..q_n at times t_1..t_n, one joint: linear segments with
    parabolic blends (duration dt_k) at each point; at rest at both ends."""

    t: np.ndarray  # (n,) via times
    q: np.ndarray  # (n,) via values
    v: np.ndarray  # (n - 1,) segment velocities
    acc: np.ndarray  # (n,) blend accelerations (signed)
    dt: np.ndarray  # (n,) blend durations

    def _line(self, k: int, tau):
        """The linear part of segment k: through its right via point, the last one through its left."""
        n = len(self.t)
        j = k if k == n - 2 and n > 2 else k + 1
        if n == 2:  # one segment: through (t_1 + dt_1/2, q_1)
            return self.q[0] + self.v[0] * (tau - (self.t[0] + self.dt[0] / 2))
        return self.q[j] + self.v[k] * (tau - self.t[j])

    def pieces(self) -> list[tuple[float, float, float, float, float]]:
        """(start, end, q at start, q̇ at start, q̈): blends and linear parts in time order."""
        n = len(self.t)
        out = []
        for k in range(n):
            lo = self.t[0] if k == 0 else (self.t[-1] - self.dt[-1] if k == n - 1 else self.t[k] - self.dt[k] / 2)
            hi = self.t[0] + self.dt[0] if k == 0 else (self.t[-1] if k == n - 1 else self.t[k] + self.dt[k] / 2)
            q_lo = self.q[0] if k == 0 else float(self._line(k - 1, lo))
            v_lo = 0.0 if k == 0 else float(self.v[k - 1])
            out.append((lo, hi, q_lo, v_lo, float(self.acc[k])))
            if k < n - 1:
                nxt = self.t[-1] - self.dt[-1] if k + 1 == n - 1 else self.t[k + 1] - self.dt[k + 1] / 2
                out.append((hi, nxt, float(self._line(k, hi)), float(self.v[k]), 0.0))
        return out

    def at(self, times) -> tuple[np.ndarray, np.ndarray]:
        """(q, q̇) at ``times`` (m,)."""
        pcs = self.pieces()
        starts = np.array([p[0] for p in pcs])
        tau = np.clip(np.atleast_1d(np.asarray(times, dtype=float)), self.t[0], self.t[-1])
        idx = np.clip(np.searchsorted(starts, tau, side="right") - 1, 0, len(pcs) - 1)
        q = np.empty_like(tau)
        qd = np.empty_like(tau)
        for i, (k, x) in enumerate(zip(idx, tau)):
            lo, _, q0, v0, a = pcs[k]
            d = x - lo
            q[i] = q0 + v0 * d + a * d * d / 2
            qd[i] = v0 + a * d
        return q, qd

    def via_error(self, k: int) -> float:
        """[P2] e_k = −(v_{k,k+1} − v_{k−1,k})·Δt_k/8: how far the path passes from interior via point k."""
        return -(self.v[k] - self.v[k - 1]) * self.dt[k] / 8.0


def via_points(t, q, acc) -> ViaPath:
    """[P2] Linear segments with parabolic blends through ``q`` at times ``t`` with blend accelerations ``|acc|``.

    First and last segments: Δt_1 = (t_2 − t_1) − sqrt((t_2 − t_1)² − 2(q_2 − q_1)/q̈_1) with
    q̈_1 = sign(q_2 − q_1)|q̈_1|, v_12 = (q_2 − q_1)/(t_2 − t_1 − Δt_1/2); the mirror at the end with
    q̈_n = sign(q_{n−1} − q_n)|q̈_n| and Δt_n = (t_n − t_{n−1}) − sqrt((t_n − t_{n−1})² + 2(q_n − q_{n−1})/q̈_n),
    v_{n−1,n} = (q_n − q_{n−1})/(t_n − t_{n−1} − Δt_n/2). Interior blends:
    q̈_k = sign(v_{k,k+1} − v_{k−1,k})|q̈_k|, Δt_k = (v_{k,k+1} − v_{k−1,k})/q̈_k.
    ValueError when an acceleration is too small for its segment.
    """
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float)
    A = np.abs(np.broadcast_to(np.asarray(acc, dtype=float), q.shape)).copy()
    n = len(t)
    if n < 2:
        raise ValueError("at least two via points")
    acc_s = np.zeros(n)
    dt = np.zeros(n)
    v = np.zeros(n - 1)
    T1 = t[1] - t[0]
    a1 = math.copysign(A[0], q[1] - q[0]) if q[1] != q[0] else 0.0
    if a1 != 0.0:
        disc = T1 * T1 - 2 * (q[1] - q[0]) / a1
        if disc < 0:
            raise ValueError("the first blend acceleration is too small for the first segment")
        dt[0] = T1 - math.sqrt(disc)
    acc_s[0] = a1
    v[0] = (q[1] - q[0]) / (T1 - dt[0] / 2)
    Tn = t[-1] - t[-2]
    an = math.copysign(A[-1], q[-2] - q[-1]) if q[-1] != q[-2] else 0.0
    if an != 0.0:
        disc = Tn * Tn + 2 * (q[-1] - q[-2]) / an
        if disc < 0:
            raise ValueError("the last blend acceleration is too small for the last segment")
        dt[-1] = Tn - math.sqrt(disc)
    acc_s[-1] = an
    if n > 2:
        v[-1] = (q[-1] - q[-2]) / (Tn - dt[-1] / 2)
        for k in range(1, n - 2):
            v[k] = (q[k + 1] - q[k]) / (t[k + 1] - t[k])
        for k in range(1, n - 1):
            dv = v[k] - v[k - 1]
            acc_s[k] = math.copysign(A[k], dv) if dv != 0 else 0.0
            dt[k] = dv / acc_s[k] if dv != 0 else 0.0
    else:
        dt[-1] = dt[0]
        acc_s[-1] = -a1
    return ViaPath(t, q, v, acc_s, dt)


# --------------------------------------------------------------------------- #
# linear moves: a trapezoid in path length


@dataclass(frozen=True)
class PathProfile:
    """A rest-to-rest trapezoid in path length s ∈ [0, L] under speed ``v`` and acceleration ``a`` ([P1] in s)."""

    length: float  # m (or rad for a pure reorientation)
    v: float
    a: float

    @property
    def duration(self) -> float:
        return self._times()[0]

    def _times(self) -> tuple[float, float]:
        """(duration, acceleration time), computed once."""
        c = self.__dict__.get("_times_c")
        if c is None:
            T = float(trapezoid_time(self.length, self.v, self.a)) if self.length > 0 else 0.0
            c = (T, float(blend_time(self.length, T, self.a)) if T > 0 else 0.0)
            object.__setattr__(self, "_times_c", c)
        return c

    def at(self, t):
        """(s, ṡ) at times ``t`` (m,)."""
        T, tc = self._times()
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, T)
        if T == 0:
            return np.zeros_like(t), np.zeros_like(t)
        a = self.a
        s = np.where(t <= tc, a * t * t / 2, np.where(t <= T - tc, a * tc * (t - tc / 2), self.length - a * (t - T) ** 2 / 2))
        sd = np.where(t <= tc, a * t, np.where(t <= T - tc, a * tc, -a * (t - T)))
        return s, sd
