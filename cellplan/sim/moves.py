"""A robot's moves between task poses: PTP in joint space, linear in Cartesian space, IK on one branch.

Joint values in rad / m, poses (4, 4) in m, times in s. Every move knows its
duration and gives (q, q̇) at any time from its analytic profile.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .. import transforms as tf
from ..kinematics import chain as K
from ..kinematics import ik
from .motion import PTP, PathProfile, ptp, ptp_jerk_limited

DEFAULT_ACCEL_TIME = 0.25  # s: a joint without a stated acceleration reaches its top speed in this time
DEFAULT_VELOCITY = {"R": math.radians(90.0), "T": 0.5}  # rad/s, m/s: joints without a stated speed
DEFAULT_TCP_SPEED = 1.0  # m/s: robots without max_tcp_speed
LINEAR_STEP = 0.005  # m: IK samples along a linear move (the TCP stays on the line between them to < 0.01 mm)


@dataclass(frozen=True)
class Limits:
    """Per-joint limits (dof,) and what was defaulted (joint indices), plus the TCP limits of linear moves."""

    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray | None
    tcp_speed: float
    tcp_acceleration: float
    defaulted: tuple[int, ...] = ()


def robot_limits(chain: K.Chain, max_tcp_speed=None, max_tcp_acceleration=None, jerk=None) -> Limits:
    """Joint speed and acceleration limits with the documented defaults where the model states none."""
    v = np.array(chain.velocity, dtype=float)
    a = np.array(chain.acceleration, dtype=float)
    defaulted = []
    for j, kind in enumerate(chain.kinds):
        if not np.isfinite(v[j]):
            v[j] = DEFAULT_VELOCITY[kind]
            defaulted.append(j)
        if not np.isfinite(a[j]):
            a[j] = v[j] / DEFAULT_ACCEL_TIME
            if j not in defaulted:
                defaulted.append(j)
    vt = max_tcp_speed or DEFAULT_TCP_SPEED
    at = max_tcp_acceleration or vt / DEFAULT_ACCEL_TIME
    jk = None if jerk is None or not np.all(np.isfinite(jerk)) else np.asarray(jerk, dtype=float)
    return Limits(v, a, jk, float(vt), float(at), tuple(sorted(defaulted)))


def nearest_variant(chain: K.Chain, q, q_ref) -> np.ndarray:
    """``q`` (..., n) with each revolute joint shifted by whole turns to lie nearest ``q_ref``, within the limits."""
    q = np.array(q, dtype=float)
    ref = np.asarray(q_ref, dtype=float)
    for j, kind in enumerate(chain.kinds):
        if kind != "R":
            continue
        v = q[..., j] + 2 * np.pi * np.round((ref[j] - q[..., j]) / (2 * np.pi))
        ok = (v >= chain.lower[j] - 1e-9) & (v <= chain.upper[j] + 1e-9)
        q[..., j] = np.where(ok, v, q[..., j])
    return q


def branch_of(chain: K.Chain, q) -> str:
    """The label of the analytic IK branch that joint values ``q`` (n,) lie on; "" when the chain has no
    labelled branches (numeric IK) or none of them reproduces ``q``."""
    q = np.asarray(q, dtype=float)
    if ik.analytic_solver(chain) is None:  # numeric IK labels no branches: no solve needed to say so
        return ""
    res = ik.solve(chain, K.fk(chain, q)[None], reference=q)[0]
    for s in res.solutions:
        d = np.where(chain.revolute, tf.wrap_angle(s.joints - q), s.joints - q)
        if s.branch and float(np.max(np.abs(d))) < 1e-6:
            return s.branch
    return ""


def nearest_solution(chain: K.Chain, T_base, q_ref, result=None, here: str | None = None,
                     branches: dict | None = None) -> np.ndarray | None:
    """The in-limit IK solution of the flange-chain target ``T_base`` (4, 4) closest to ``q_ref`` (largest
    joint change, i.e. the PTP time at equal speeds), on the arm configuration (analytic IK branch) ``q_ref``
    is on when that branch reaches the target: the robot keeps its configuration — shoulder, elbow, wrist —
    from pose to pose, as a controller's configuration data does, instead of swinging over its back
    for a few degrees less. Another branch only when the target is out of reach on this one.

    ``result``: the target's ik.IKResult when already solved (a motion plan solves its poses batched);
    ``here``: the branch of ``q_ref`` when already known; ``branches`` (joint bytes -> branch label) is told the
    branch of the solution returned (its whole turns are on the branch of the solution they turn)."""
    res = result if result is not None else ik.solve(chain, np.asarray(T_base)[None], reference=q_ref)[0]
    if not res.solutions:
        return None
    here = branch_of(chain, q_ref) if here is None else here
    same = [s for s in res.solutions if here and s.branch == here]
    best: tuple[tuple[float, float], np.ndarray, str] | None = None
    for s in same or res.solutions:
        for q in ik.turn_variants(chain, s.joints) if s.turn_variants <= 64 else [s.joints]:
            d = (float(np.max(np.abs(q - q_ref))), float(np.linalg.norm(q - q_ref)))  # ties: the nearer overall
            if best is None or d[0] < best[0][0] - 1e-12 or (abs(d[0] - best[0][0]) <= 1e-12 and d[1] < best[0][1]):
                best = (d, q, s.branch)
    assert best is not None  # each solution has at least itself as a turn variant (ik.turn_variants)
    if branches is not None and best[2]:
        branches[np.asarray(best[1], dtype=float).tobytes()] = best[2]
    return best[1]


class Move(ABC):
    """What every motion step is (the protocol the timeline, the zones and the certified collision check read):
    its ``duration`` (s), end joints ``q0``/``q1``, ``at(t)`` → (q, q̇), and a [C1] bound of each joint's
    total variation over any interval (``variation``) and between consecutive samples (``sample_variations``).
    A new motion type is one subclass; without its own bound it cannot be made (the certification never
    falls back to a looser one unnoticed). ``key`` is the builder's cache key (moves with one key are one
    move; ``slowed_for_zone`` names its re-timing for a reduced-speed zone, sim.retime: the zones' memo keys on it)."""

    duration: float
    q0: np.ndarray
    q1: np.ndarray
    key: object = None
    slowed_for_zone: float | str = 1.0  # a re-timed move: its SpeedCap's digest (sim.retime)

    @abstractmethod
    def at(self, t):
        """(q, q̇) at times ``t`` (m,) from the move's start: two (m, n) arrays."""

    @abstractmethod
    def variation(self, ta: float, tb: float) -> np.ndarray:
        """[C1] V_j: a bound (n,) of each joint's total variation over [ta, tb] (times from the start, clipped)."""

    @abstractmethod
    def sample_variations(self, t, q) -> np.ndarray:
        """[C1] bounds (m - 1, n) of each joint's variation between consecutive samples at times ``t`` (m,) with
        joints ``q`` (m, n) there."""

    @abstractmethod
    def rate_bounds(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(X, Q̇, Q̈): bounds (n,) over the whole move of |dq/dt| (the joints' true rate of change), of the
        |q̇| that ``at`` reports, and of |q̈| (the Lipschitz constant of that q̇): what the zones' speed bound
        between samples needs (method.md §14)."""

    def position(self, t: float) -> np.ndarray:
        """q (n,) at one time ``t`` from the move's start (moves may do it faster than :meth:`at`)."""
        return self.at(np.array([float(t)]))[0][0]

    def variations(self, ta, tb) -> np.ndarray:
        """[C1] (k, n): :meth:`variation` over each interval [ta_i, tb_i] (arrays (k,)); moves may do it at once."""
        return np.array([self.variation(float(x), float(y)) for x, y in zip(ta, tb)]).reshape(len(ta), len(self.q0))

    def accel_bounds(self, ta, tb) -> np.ndarray:
        """Bounds (k, n) of |q̈| over each interval [ta, tb] (arrays (k,)); by default the whole move's."""
        return np.broadcast_to(self.rate_bounds()[2], (len(np.atleast_1d(ta)), len(self.q0)))

    def speed_bounds(self, ta, tb) -> tuple[np.ndarray, np.ndarray]:
        """(X, Q̇) of :meth:`rate_bounds` over each interval [ta, tb] (arrays (k,)): two (k, n); by default the
        whole move's."""
        X, Qd, _ = self.rate_bounds()
        k = (len(np.atleast_1d(ta)), len(self.q0))
        return np.broadcast_to(X, k), np.broadcast_to(Qd, k)


@dataclass
class JointMove(Move):
    """A PTP move ([P1] trapezoids, or ruckig's jerk-limited profile)."""

    q0: np.ndarray
    q1: np.ndarray
    duration: float
    profile: PTP | None = None
    sampler: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None  # ruckig's (motion.ptp_jerk_limited)
    vmax: np.ndarray | None = None  # the joint speeds it keeps under (ruckig's profile): its variation bound
    amax: np.ndarray | None = None  # the joint accelerations it keeps under (ruckig's profile)

    def at(self, t):
        if self.profile is not None:
            return self.profile.at(t)
        return self._sampled(t)

    def variation(self, ta: float, tb: float) -> np.ndarray:
        """Trapezoids: each joint is monotone, so |q(tb) - q(ta)| exactly; ruckig's profile: vmax·Δt."""
        ta, tb = max(ta, 0.0), min(tb, self.duration)
        if tb <= ta:
            return np.zeros(len(self.q0))
        if self.profile is not None:
            return np.abs(self.profile.position(tb) - self.profile.position(ta))
        return self._vmax() * (tb - ta)

    def position(self, t: float) -> np.ndarray:
        if self.profile is not None:
            return self.profile.position(t)
        return self._sampled(np.array([float(t)]))[0][0]

    def _sampled(self, t) -> tuple[np.ndarray, np.ndarray]:
        """(q, q̇) of ruckig's profile: a move without a PTP profile has its sampler (:func:`joint_move`)."""
        assert self.sampler is not None
        return self.sampler(t)

    def sample_variations(self, t, q) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        if len(t) < 2:
            return np.zeros((0, len(self.q0)))
        if self.profile is not None:
            return np.abs(np.diff(q, axis=0))
        return self._vmax()[None, :] * np.diff(t)[:, None]

    def variations(self, ta, tb) -> np.ndarray:
        """Trapezoids: each joint is monotone, so |q(tb) - q(ta)| for all intervals in one evaluation."""
        if self.profile is None:
            return super().variations(ta, tb)
        ta, tb = np.asarray(ta, float), np.asarray(tb, float)
        q, _ = self.at(np.concatenate([ta, tb]))
        return np.where((tb > ta)[:, None], np.abs(q[len(ta):] - q[:len(ta)]), 0.0)

    def rate_bounds(self):
        """Trapezoids: each joint's peak speed a·t_c and its acceleration; ruckig's profile: the speed and
        acceleration limits it was given."""
        if self.profile is not None:
            moving = self.profile.q1 != self.profile.q0
            qd = np.where(moving, self.profile.peak_velocity, 0.0)
            return qd, qd, np.where(moving, self.profile.accel, 0.0)
        qd = self._vmax()
        amax = np.full(len(self.q0), np.inf) if self.amax is None else np.asarray(self.amax, dtype=float)
        return qd, qd, amax

    def accel_bounds(self, ta, tb) -> np.ndarray:
        """Trapezoids: a joint accelerates only in its first and last t_c; elsewhere q̈ = 0."""
        if self.profile is None:
            return super().accel_bounds(ta, tb)
        p = self.profile
        ta, tb = np.atleast_1d(np.asarray(ta, float))[:, None], np.atleast_1d(np.asarray(tb, float))[:, None]
        ramps = (ta < p.tc[None, :]) | (tb > p.duration - p.tc[None, :])
        return np.where(ramps & (p.q1 != p.q0)[None, :], p.accel[None, :], 0.0)

    def _vmax(self) -> np.ndarray:
        v = np.full(len(self.q0), np.inf) if self.vmax is None else np.asarray(self.vmax, dtype=float)
        return np.where(np.isfinite(v), v, np.inf)


def joint_move(q0, q1, lim: Limits, scale: float = 1.0, profile: str = "trapezoid") -> JointMove:
    """A synchronised PTP move at ``scale`` of the speed limits."""
    if profile == "jerk_limited" and lim.jerk is not None and np.any(np.abs(np.asarray(q1) - q0) > 0):
        T, sampler = ptp_jerk_limited(q0, q1, lim.velocity, lim.acceleration, lim.jerk, scale)
        return JointMove(np.asarray(q0, float), np.asarray(q1, float), T, None, sampler,
                         np.asarray(lim.velocity, float) * scale, np.asarray(lim.acceleration, float))
    p = ptp(q0, q1, lim.velocity, lim.acceleration, scale)
    return JointMove(p.q0, p.q1, p.duration, p)


def _segment(x, xp):
    """For points ``x`` (m,) on increasing knots ``xp`` (k,): the segment index i (m,) and weight w (m,) with
    x = xp[i] + w (xp[i+1] - xp[i]), clamped to the ends (np.interp's convention), for all columns at once."""
    x = np.asarray(x, dtype=float)
    if len(xp) < 2:
        return np.zeros(len(x), int), np.zeros(len(x))
    i = np.clip(np.searchsorted(xp, x, side="right") - 1, 0, len(xp) - 2)
    dx = xp[i + 1] - xp[i]
    w = np.clip(np.where(dx > 0, (x - xp[i]) / np.where(dx > 0, dx, 1.0), 1.0), 0.0, 1.0)
    return i, w


def _lerp(x, xp, fp) -> np.ndarray:
    """np.interp of every column of ``fp`` (k, n) at ``x`` (m,): (m, n)."""
    if len(xp) < 2:
        return np.repeat(fp[:1], len(np.atleast_1d(x)), axis=0)
    i, w = _segment(x, xp)
    return fp[i] + w[:, None] * (fp[i + 1] - fp[i])


@dataclass
class LinearMove(Move):
    """A straight TCP line (orientation by slerp), a trapezoid in path length, IK samples on one branch."""

    q0: np.ndarray
    q1: np.ndarray
    duration: float
    path: PathProfile
    s: np.ndarray  # (m,) path length of the IK samples
    q: np.ndarray  # (m, n) joint values at them
    slowed: float = 1.0  # the TCP speed factor the joint speed limits forced (1: none)
    problems: list = field(default_factory=list)

    def at(self, t):
        s, sd = self.path.at(t)
        dqds = self.__dict__.get("_dqds")
        if dqds is None:
            dqds = np.gradient(self.q, self.s, axis=0) if len(self.s) > 1 else np.zeros_like(self.q)
            self.__dict__["_dqds"] = dqds
        i, w = _segment(s, self.s)
        q = self.q[i] + w[:, None] * (self.q[i + 1] - self.q[i]) if len(self.s) > 1 else np.repeat(self.q, len(s), 0)
        g = dqds[i] + w[:, None] * (dqds[i + 1] - dqds[i]) if len(self.s) > 1 else np.zeros_like(q)
        return q, g * sd[:, None]

    def variation(self, ta: float, tb: float) -> np.ndarray:
        """Piecewise linear in the path length between the IK samples: the exact total variation over the samples
        passed."""
        ta, tb = max(ta, 0.0), min(tb, self.duration)
        if tb <= ta:
            return np.zeros(len(self.q0))
        s, _ = self.path.at(np.array([ta, tb]))
        qa, _ = self.at(np.array([ta, tb]))
        inner = (self.s > s[0]) & (self.s < s[1])
        pts = np.vstack([qa[:1], self.q[inner], qa[1:]])
        return np.abs(np.diff(pts, axis=0)).sum(axis=0)

    def variations(self, ta, tb) -> np.ndarray:
        """The exact total variation along the IK samples between the path lengths of ta and tb (the cumulative
        variation is monotone in the path length), all intervals at once."""
        cum = self._cum()
        ta = np.clip(np.asarray(ta, float), 0.0, self.duration)
        tb = np.clip(np.asarray(tb, float), 0.0, self.duration)
        s, _ = self.path.at(np.concatenate([ta, tb]))  # both ends in one evaluation
        c = _lerp(s, self.s, cum)
        return np.where((tb > ta)[:, None], np.abs(c[len(ta):] - c[:len(ta)]), 0.0)

    def _cum(self) -> np.ndarray:
        c = self.__dict__.get("_cumvar")
        if c is None:
            c = np.vstack([np.zeros((1, self.q.shape[1])), np.cumsum(np.abs(np.diff(self.q, axis=0)), axis=0)])
            self.__dict__["_cumvar"] = c
        return c

    def sample_variations(self, t, q) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        if len(t) < 2:
            return np.zeros((0, self.q.shape[1]))
        cum = self._cum()
        s, _ = self.path.at(np.clip(t, 0.0, self.duration))
        return np.abs(np.diff(_lerp(s, self.s, cum), axis=0))

    def rate_bounds(self):
        """q(t) = q(s(t)) is piecewise linear in s between the IK samples (slopes: the chords) and ``at`` reports
        q̇ = g(s)·ṡ with g the interpolated gradient, so |dq/dt| ≤ max|chord|·ṡ_max, |q̇| ≤ max|g|·ṡ_max and
        |q̈| ≤ max|g'|·ṡ_max² + max|g|·s̈_max (g' the slopes of g's interpolation)."""
        got = self.__dict__.get("_rate_bounds")  # the move never changes: computed once
        if got is None:
            got = tuple(np.asarray(x, dtype=float) for x in self._rate_bounds())
            for x in got:
                x.flags.writeable = False
            self.__dict__["_rate_bounds"] = got
        return got

    def _rate_bounds(self):
        n = self.q.shape[1]
        if len(self.s) < 2 or self.duration <= 0:
            return np.zeros(n), np.zeros(n), np.zeros(n)
        ds = np.diff(self.s)
        ok = ds > 0
        chord = np.max(np.abs(np.diff(self.q, axis=0)[ok] / ds[ok, None]), axis=0, initial=0.0)
        g = np.gradient(self.q, self.s, axis=0)
        gmax = np.max(np.abs(g), axis=0)
        gslope = np.max(np.abs(np.diff(g, axis=0)[ok] / ds[ok, None]), axis=0, initial=0.0)
        T, tc = self.path._times()
        sd = self.path.a * tc  # the cruise (peak) path speed
        return chord * sd, gmax * sd, gslope * sd * sd + gmax * self.path.a


def _slerp(R0, R1, u):
    """Rotations from R0 to R1 at fractions u (m,): (m, 3, 3)."""
    Rrel = R0.T @ R1
    angle = float(tf.rotation_between(R0, R1))
    if angle < 1e-12:
        return np.broadcast_to(R0, (len(u), 3, 3)).copy()
    w = np.array([Rrel[2, 1] - Rrel[1, 2], Rrel[0, 2] - Rrel[2, 0], Rrel[1, 0] - Rrel[0, 1]])
    if np.linalg.norm(w) < 1e-9:  # 180°: the axis from the symmetric part
        B = (Rrel + np.eye(3)) / 2
        w = B[:, int(np.argmax(np.diag(B)))]
    w = w / np.linalg.norm(w)
    return np.array([R0 @ tf.rot_axis(w, angle * x)[:3, :3] for x in u])


ROT_RADIUS = 0.1  # m: a pure reorientation counts as this radius times the angle of path length


def linear_move(chain: K.Chain, q0, T0, T1, lim: Limits, tcp_speed: float | None = None, scale: float = 1.0,
                min_manipulability: float = 1e-4) -> LinearMove:
    """A linear TCP move from ``T0`` to ``T1`` ((4, 4), the chain's base frame) starting at joints ``q0``.

    Every IK sample stays on the branch of ``q0`` (the nearest solution, checked for jumps); the path
    speed is the trapezoid under the TCP limits, slowed uniformly where a joint would exceed its speed
    limit. Problems (no solution, a branch change, a singularity) are listed with the fraction of the way.
    """
    p0, p1 = T0[:3, 3], T1[:3, 3]
    L_pos = float(np.linalg.norm(p1 - p0))
    ang = float(tf.rotation_between(T0[:3, :3], T1[:3, :3]))
    L = max(L_pos, ang * ROT_RADIUS)
    m = max(2, int(math.ceil(L / LINEAR_STEP)) + 1)
    u = np.linspace(0.0, 1.0, m)
    qs, problems = follow_path(chain, q0, path_poses(T0, T1, p0 + np.outer(u, p1 - p0), u), u, min_manipulability)
    return timed_path(u * L, qs, lim, tcp_speed, scale, problems)


def path_poses(T0, T1, points, u) -> np.ndarray:
    """(m, 4, 4): the TCP at ``points`` (m, 3), its orientation slerped from ``T0``'s to ``T1``'s at fractions ``u``
    (m,) of the way (every Cartesian move's orientation)."""
    T = np.broadcast_to(np.eye(4), (len(u), 4, 4)).copy()
    T[:, :3, :3] = _slerp(T0[:3, :3], T1[:3, :3], u)
    T[:, :3, 3] = points
    return T


def follow_path(chain: K.Chain, q0, T, u, min_manipulability: float = 1e-4, where: str = "on the line"):
    """(qs (m, n), problems): IK samples of the TCP poses ``T`` (m, 4, 4) at fractions ``u`` (m,) of the way, each
    the solution nearest the sample before (from ``q0``, on its branch); the problems (no solution, a branch
    change, a singularity) with the fraction where they start."""
    m = len(u)
    qs = np.empty((m, chain.dof))
    qs[0] = q0
    problems = []
    q_prev = np.asarray(q0, dtype=float)
    # the batch's candidates, nearest to the previous sample each time (one IK call for the whole line)
    batch = ik.solve_arrays(chain, T)
    for k in range(1, m):
        ok = batch.valid[k]
        if not ok.any():
            problems.append((float(u[k]), f"no joint solution {where} (out of reach or past a joint limit)"))
            qs[k:] = q_prev
            break
        cands = nearest_variant(chain, batch.q[k][ok], q_prev)
        d = np.max(np.abs(cands - q_prev), axis=1)
        j = int(np.argmin(d))
        step_limit = max(0.35, 20 * LINEAR_STEP)  # rad: a larger jump between 5 mm samples is a branch change
        if d[j] > step_limit and not problems:
            problems.append((float(u[k]), f"the arm changes configuration on the way (a joint jumps "
                                          f"{math.degrees(d[j]):.0f}°)"))
        q_prev = cands[j]
        qs[k] = q_prev
    if chain.dof >= 6:
        w = K.manipulability(K.jacobian(chain, qs[:: max(1, m // 50)]))
        if np.min(w) < min_manipulability:
            k = int(np.argmin(w)) * max(1, m // 50)
            problems.append((float(u[min(k, m - 1)]), f"near a singularity (manipulability {np.min(w):.1e})"))
    return qs, problems


def timed_path(s, qs, lim: Limits, tcp_speed, scale, problems, cls=None, **extra) -> LinearMove:
    """The linear move (or ``cls``, a LinearMove with the fields ``extra``) over IK samples ``qs`` at path lengths
    ``s``: the trapezoid in path length under the TCP limits, slowed uniformly where a joint would exceed its speed
    limit."""
    L, m = float(s[-1]), len(s)
    v = min(tcp_speed or lim.tcp_speed, lim.tcp_speed) * scale
    a = lim.tcp_acceleration
    slowed = 1.0
    if L > 0 and m > 1:
        dqds = np.abs(np.gradient(qs, s, axis=0))
        need = np.max(dqds * v / lim.velocity[None, :])
        if need > 1.0:
            slowed = 1.0 / need
            v = v * slowed
    path = PathProfile(L, v, a)
    return (cls or LinearMove)(qs[0], qs[-1], path.duration, path, s, qs, slowed, problems, **extra)


def sphere_samples(kin, move, radius: float, at_end: bool, n: int) -> tuple:
    """``move`` sampled at n + 1 times over its duration against the sphere of ``radius`` (m) about its TCP's end
    (``at_end``) or start point: (times (n + 1,), the index k where the run of samples inside the sphere that holds
    that point begins (at_end) or ends, the point (3,)). A blend's corner (sim.program, collision.blends)."""
    t = np.linspace(0.0, move.duration, n + 1)
    p = kin.tcp(move.at(t)[0])[:, :3, 3]
    ref = p[-1] if at_end else p[0]
    inside = np.linalg.norm(p - ref, axis=1) <= radius
    if at_end:
        k = n
        while k > 0 and inside[k - 1]:
            k -= 1
    else:
        k = 0
        while k < n and inside[k + 1]:
            k += 1
    return t, k, ref
