"""The virtual ISO 9283 test: the closed loop of a robot's dynamics, controller and encoders (method.md §5-§7, §13).

Pure: a :class:`cellplan.kinematics.dynamics.Dynamics`, a joint reference and the loop's
settings in; the true joint trajectory and the quantised readings out. The controller
runs every `period` on the quantised joint readings (velocity by their backward
difference): [D2] PD, PD with gravity compensation ĝ(q), or inverse dynamics
u = B̂(q)(q̈_r + K_p q̃ + K_d q̃̇) + n̂(q, q̇). Torques saturate at the joint efforts; viscous and
Coulomb friction act on the true joints. Between control instants the dynamics are
integrated by RK4 (ABA) with the torque held (zero-order hold), `substeps` per period.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

CONTROLLERS = ("pd", "pd_gravity", "computed_torque")


@dataclass(frozen=True)
class Loop:
    """Settings of the closed loop (SI units)."""

    controller: str = "computed_torque"
    period: float = 1e-3  # s
    kp: np.ndarray | None = None  # (n,) 1/s² for computed_torque, N m/rad for the PD laws
    kd: np.ndarray | None = None
    resolution: np.ndarray | None = None  # (n,) joint-side encoder step (rad / m); None: exact readings
    effort: np.ndarray | None = None  # (n,) torque limits
    viscous: np.ndarray | None = None  # (n,) N m s/rad
    coulomb: np.ndarray | None = None  # (n,) N m
    substeps: int = 2


def gains_from_bandwidth(bandwidth_hz: float, n: int, inertia=None) -> tuple[np.ndarray, np.ndarray]:
    """Critically damped gains for a natural frequency ω = 2π·bandwidth: K_p = ω², K_d = 2ω (computed torque),
    scaled by the joint inertias ``inertia`` (n,) for the PD laws."""
    w = 2 * np.pi * bandwidth_hz
    scale = np.ones(n) if inertia is None else np.asarray(inertia, float)
    return np.full(n, w * w) * scale, np.full(n, 2 * w) * scale


def quantise(q, resolution) -> np.ndarray:
    """[D3] Readings on the encoder grid: round(q / Δ)·Δ (Δ = 2π / counts, / k_r on the motor side)."""
    if resolution is None:
        return np.asarray(q, float)
    r = np.asarray(resolution, float)
    return np.round(np.asarray(q, float) / r) * r


@dataclass
class LoopResult:
    """The closed loop over time: control instants (s), true joints, readings, commanded torques."""

    t: np.ndarray  # (m,) s, the control instants
    q: np.ndarray  # (m, n) true joint values
    qd: np.ndarray
    readings: np.ndarray  # (m, n) quantised
    tau: np.ndarray  # (m, n) commanded torques
    saturated: int = 0  # control instants at a torque limit
    notes: list = field(default_factory=list)


def control(dyn, loop: Loop, q_hat, qd_hat, ref) -> np.ndarray:
    """The torque command from the readings and the reference (q_r, q̇_r, q̈_r)."""
    q_r, qd_r, qdd_r = ref
    e, ed = q_r - q_hat, qd_r - qd_hat
    if loop.controller == "pd":
        return loop.kp * e + loop.kd * ed
    if loop.controller == "pd_gravity":
        return loop.kp * e + loop.kd * ed + dyn.gravity(q_hat)
    if loop.controller == "computed_torque":  # B̂(q) y + n̂(q, q̇) is the RNEA at q̈ = y
        return dyn.rnea(q_hat, qd_hat, qdd_r + loop.kp * e + loop.kd * ed)
    raise ValueError(f"controller {loop.controller!r}: use one of {', '.join(CONTROLLERS)}")


def _accel(dyn, loop, q, qd, tau):
    if loop.viscous is not None and loop.viscous.any():
        tau = tau - loop.viscous * qd
    if loop.coulomb is not None and loop.coulomb.any():
        tau = tau - loop.coulomb * np.tanh(qd / 1e-3)  # smoothed sign (1 mrad/s)
    return dyn.aba(q, qd, tau)


def run_loop(dyn, loop: Loop, reference, T: float, q0, qd0=None) -> LoopResult:
    """Simulate the closed loop over [0, T] from (q0, q̇0).

    Parameters
    ----------
    dyn : Dynamics
    loop : Loop
    reference : callable(t) -> (q_r, q̇_r, q̈_r), (n,) each
    T : float
        Duration (s).
    q0, qd0 : array_like, shape (n,)
    """
    n = dyn.n
    dt = loop.period
    m = int(round(T / dt)) + 1
    q = np.asarray(q0, float).copy()
    qd = np.zeros(n) if qd0 is None else np.asarray(qd0, float).copy()
    out_q, out_qd, out_r, out_tau = (np.empty((m, n)) for _ in range(4))
    prev = quantise(q, loop.resolution)
    sat = 0
    h = dt / loop.substeps
    lim = None if loop.effort is None else np.where(np.isfinite(loop.effort), loop.effort, np.inf)
    if lim is not None and not np.isfinite(lim).any():
        lim = None
    friction = (loop.viscous is not None and loop.viscous.any()) or (loop.coulomb is not None and loop.coulomb.any())
    import pinocchio as pin

    model, data = dyn.model, dyn.data
    off = dyn.offsets if dyn.offsets is not None else np.zeros(n)

    def acc(q, qd, tau):
        if friction:
            return _accel(dyn, loop, q, qd, tau)
        return pin.aba(model, data, q + off, qd, tau)

    for k in range(m):
        t = k * dt
        q_hat = quantise(q, loop.resolution)
        qd_hat = (q_hat - prev) / dt if k else np.zeros(n)
        prev = q_hat
        tau = control(dyn, loop, q_hat, qd_hat, reference(t))
        if lim is not None:
            if np.any(np.abs(tau) > lim):
                sat += 1
            tau = np.clip(tau, -lim, lim)
        out_q[k], out_qd[k], out_r[k], out_tau[k] = q, qd, q_hat, tau
        for _ in range(loop.substeps):  # RK4 with the torque held
            k1a = acc(q, qd, tau).copy()
            k2v = qd + h / 2 * k1a
            k2a = acc(q + h / 2 * qd, k2v, tau).copy()
            k3v = qd + h / 2 * k2a
            k3a = acc(q + h / 2 * k2v, k3v, tau).copy()
            k4v = qd + h * k3a
            k4a = acc(q + h * k3v, k4v, tau)
            q = q + h / 6 * (qd + 2 * k2v + 2 * k3v + k4v)
            qd = qd + h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a)
    return LoopResult(np.arange(m) * dt, out_q, out_qd, out_r, out_tau, sat)


def free_motion(dyn, q0, qd0, T: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The same RK4 without torques or friction over [0, T] (a PD loop with zero gains): (q, q̇) at every step, for
    energy checks."""
    n = dyn.n
    z = np.zeros(n)
    r = run_loop(dyn, Loop("pd", dt, z, z, substeps=1), lambda t: (z, z, z), T, q0, qd0)
    return r.q, r.qd
