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


DEVICE_KINDS = ("curtain", "multi_beam", "single_beam", "parallel", "mat")


def iso13855_device_distance(kind: str, T: float, d: float | None = None, height: float | None = None,
                             K: float | None = None, edition: str = "2010", Z: float = 0.0) -> float:
    """[S1] Minimum distance S (m) of a protective device to the hazard by its kind (method.md §12).

    Parameters
    ----------
    kind : {"curtain", "multi_beam", "single_beam", "parallel", "mat"}
        Approach normal to a curtain of resolution ``d``; a multi-beam or single-beam
        device (whole body); a horizontal field (parallel approach) at ``height``; a
        pressure-sensitive mat.
    T : float
        Overall stopping time (s): device response plus machine stopping time.
    d : float, optional
        Curtain resolution (m).
    height : float, optional
        Parallel approach: height H of the detection plane above the floor (m, at most 1 m).
    K : float, optional
        Approach speed (m/s) replacing the standard's.
    edition : {"2010", "2024"}
        ISO 13855:2010 writes S = K·T + C; the 2024 edition S = K·T + D_DS + Z, with the same
        intrusion distances as D_DS here and the supplementary distance ``Z`` (m) added.
    Z : float
        2024 edition: supplementary distance for device and mounting tolerances (m).

    Returns
    -------
    float
        S (m). Curtain: :func:`iso13855_distance`. Multi-beam: 1600·T + 850 mm; single beam
        and mat: 1600·T + 1200 mm; parallel: 1600·T + (1200 - 0.4·H) mm with C ≥ 850 mm.
    """
    if edition not in ("2010", "2024"):
        raise ValueError(f"ISO 13855 edition {edition!r}: use 2010 or 2024")
    extra = Z if edition == "2024" else 0.0
    if kind == "curtain":
        return iso13855_distance(T, d, K) + extra
    v = 1600.0 if K is None else K * 1e3
    if kind == "multi_beam":
        C = 850.0
    elif kind in ("single_beam", "mat"):
        C = 1200.0
    elif kind == "parallel":
        H = (height or 0.0) * 1e3
        C = max(1200.0 - 0.4 * H, 850.0)
    else:
        raise ValueError(f"device kind {kind!r}: use one of {', '.join(DEVICE_KINDS)}")
    return (v * T + C) / 1e3 + extra


def iso13855_terms(kind: str, T: float, d: float | None = None, height: float | None = None,
                   K: float | None = None) -> tuple[float, float, float | None]:
    """[S1] The terms of :func:`iso13855_device_distance` as the standard chooses them: (K m/s, C or D_DS m, the
    floor S was raised to in m or None), so that S = max(K·T + C, floor) (+ Z in the 2024 edition). A report
    states these beside S."""
    if kind == "curtain":
        d_mm = (d or 0.0) * 1e3
        if K is not None:
            return K, (max(8.0 * (d_mm - 14.0), 0.0) if d_mm <= 40 else 850.0) / 1e3, None
        if d_mm > 40:
            return 1.6, 0.85, None
        C = max(8.0 * (d_mm - 14.0), 0.0)
        if 2000.0 * T + C <= 500.0:
            return 2.0, C / 1e3, (0.1 if 2000.0 * T + C < 100.0 else None)
        return 1.6, C / 1e3, (0.5 if 1600.0 * T + C < 500.0 else None)
    v = 1.6 if K is None else K
    if kind == "multi_beam":
        return v, 0.85, None
    if kind in ("single_beam", "mat"):
        return v, 1.2, None
    if kind == "parallel":
        return v, max(1200.0 - 0.4 * (height or 0.0) * 1e3, 850.0) / 1e3, None
    raise ValueError(f"device kind {kind!r}: use one of {', '.join(DEVICE_KINDS)}")


def separation_distance(v_robot: float, T_r: float, T_s: float, S_s: float, C: float = 0.0, Z_d: float = 0.0,
                        Z_r: float = 0.0, v_human: float | None = None) -> float:
    """[S2] ISO/TS 15066 protective separation distance S_p (m) with constant speeds (method.md §12).

    S_p = v_h·(T_r + T_s) + v_r·T_r + S_s + C + Z_d + Z_r, with v_h = 1600 mm/s, or 2000 mm/s when
    that S_p stays below 500 mm (the ISO 13855 rule), unless ``v_human`` (m/s) is given.
    Speeds in m/s, times in s, distances in m.
    """
    def sp(vh):
        return vh * (T_r + T_s) + v_robot * T_r + S_s + C + Z_d + Z_r

    if v_human is not None:
        return sp(v_human)
    s = sp(2.0)
    return s if s < 0.5 else sp(1.6)
