"""ISO 13855 minimum distances of protective devices to the hazard zone (method.md §8)."""

from __future__ import annotations


def iso13855_distance(T: float, d: float, K: float | None = None) -> float:
    """[S1] Minimum distance S (m) of an electro-sensitive device to the hazard, ISO 13855.

    Parameters
    ----------
    T : float
        Overall stopping time in s: the device's response time plus the machine's stopping time.
    d : float
        Detection capability (resolution) in m.
    K : float, optional
        Approach speed in m/s; when given it replaces the standard's choice.

    Returns
    -------
    float
        S = K·T + C in m. For d ≤ 40 mm, C = 8·(d − 14 mm) (not below 0) and
        K = 2000 mm/s; when that S exceeds 500 mm it is recomputed with
        K = 1600 mm/s but not below 500 mm; S is never below 100 mm. For d > 40 mm
        (whole-body detection), K = 1600 mm/s and C = 850 mm.
    """
    d_mm = d * 1e3
    if K is not None:
        C = 8.0 * (d_mm - 14.0) if d_mm <= 40 else 850.0
        return (K * 1e3 * T + max(C, 0.0)) / 1e3
    if d_mm <= 40:
        C = max(8.0 * (d_mm - 14.0), 0.0)
        S = 2000.0 * T + C
        if S > 500.0:
            S = max(1600.0 * T + C, 500.0)
        return max(S, 100.0) / 1e3
    return (1600.0 * T + 850.0) / 1e3
