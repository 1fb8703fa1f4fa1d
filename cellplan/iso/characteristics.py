"""ISO 9283 characteristics (method.md §10, [I1]-[I7]): pure numpy on attained and command poses.

Positions in m, angles in rad. Each function states the fewest samples it
needs (:data:`MIN_SAMPLES`); below that the caller reports "not computable".
"""

from __future__ import annotations

import math

import numpy as np

from ..transforms import wrap_angle

MIN_SAMPLES = {"AP": 1, "RP": 2, "AD": 1, "RD": 2, "stabilization": 2, "drift": 4, "vAP": 2, "RT": 2}


def position_accuracy(att, cmd) -> dict:
    """[I1] AP = |barycentre - command|, and per axis."""
    att = np.asarray(att, dtype=float)
    g = att.mean(axis=0)
    d = g - np.asarray(cmd, dtype=float)
    return {"AP": float(np.linalg.norm(d)), "APx": float(d[0]), "APy": float(d[1]), "APz": float(d[2]),
            "barycentre": g}


def orientation_accuracy(angles, cmd) -> dict:
    """[I2] AP_a = mean(a) - a_c, likewise b and c (angle differences wrapped to ±π)."""
    a = np.asarray(angles, dtype=float)
    c = np.asarray(cmd, dtype=float)
    d = wrap_angle(a - c).mean(axis=0)
    return {"APa": float(d[0]), "APb": float(d[1]), "APc": float(d[2])}


def position_repeatability(att) -> dict:
    """[I3] RP = l̄ + 3 S_l, l_j the distances of the attained positions from their barycentre."""
    att = np.asarray(att, dtype=float)
    g = att.mean(axis=0)
    l = np.linalg.norm(att - g, axis=1)
    s = float(l.std(ddof=1)) if len(l) > 1 else 0.0
    return {"RP": float(l.mean() + 3 * s), "l_mean": float(l.mean()), "S_l": s}


def orientation_repeatability(angles) -> dict:
    """[I4] RP_a = ±3 S_a (sample standard deviation), likewise b and c."""
    a = np.asarray(angles, dtype=float)
    a = a[0] + wrap_angle(a - a[0])
    s = a.std(axis=0, ddof=1) if len(a) > 1 else np.zeros(3)
    return {"RPa": float(3 * s[0]), "RPb": float(3 * s[1]), "RPc": float(3 * s[2])}


def distance_characteristics(att1, att2, cmd1, cmd2) -> dict:
    """[I5] AD = D_c - D̄ and RD = ±3 S_D over the pairs of attained positions."""
    D = np.linalg.norm(np.asarray(att1, float) - np.asarray(att2, float), axis=1)
    Dc = float(np.linalg.norm(np.asarray(cmd1, float) - np.asarray(cmd2, float)))
    s = float(D.std(ddof=1)) if len(D) > 1 else 0.0
    return {"AD": Dc - float(D.mean()), "RD": 3 * s, "D_c": Dc, "D_mean": float(D.mean()), "pairs": int(len(D))}


def stabilization(t, xyz, band: float, reference=None) -> dict:
    """[I6] From the "attained pose" signal (t = 0): the time after which the position stays within
    ``band`` of the reference (by default the settled pose: the mean of the last tenth of the samples),
    and the overshoot: the largest deviation from the reference after the signal."""
    t = np.asarray(t, dtype=float)
    p = np.asarray(xyz, dtype=float)
    order = np.argsort(t)
    t, p = t[order], p[order]
    if reference is None:
        tail = max(1, len(p) // 10)
        reference = p[-tail:].mean(axis=0)
    d = np.linalg.norm(p - reference, axis=1)
    after = t >= 0
    d_after, t_after = d[after], t[after]
    if len(d_after) < MIN_SAMPLES["stabilization"]:
        return {"time": None, "overshoot": None, "reference": reference}
    outside = np.nonzero(d_after > band)[0]
    if len(outside) == 0:
        ts = 0.0
    elif outside[-1] + 1 < len(t_after):
        ts = float(t_after[outside[-1] + 1])
    else:
        ts = math.inf
    return {"time": ts, "overshoot": float(d_after.max()), "reference": reference}


def drift(t, xyz, angles=None, window: int = 30) -> dict:
    """[I7] Drift over the test: AP and RP of the first ``window`` and the last ``window`` measurements
    at P4. One convention for both: a drift is a magnitude, |AP(0) − AP(T)| (between the barycentres,
    command-free) and |RP(0) − RP(T)|, which the verdict compares with the spec; ``RP_change`` keeps the
    sign (RP(T) − RP(0): positive when the repeatability got worse)."""
    t = np.asarray(t, dtype=float)
    p = np.asarray(xyz, dtype=float)
    order = np.argsort(t)
    t, p = t[order], p[order]
    w = max(2, min(window, len(p) // 2))
    first, last = p[:w], p[-w:]
    g0, g1 = first.mean(axis=0), last.mean(axis=0)
    rp0, rp1 = position_repeatability(first)["RP"], position_repeatability(last)["RP"]
    out = {"dAP": float(np.linalg.norm(g1 - g0)), "dRP": abs(rp1 - rp0), "RP_change": rp1 - rp0,
           "duration_s": float(t[-1] - t[0]), "window": w, "barycentre_start": g0, "barycentre_end": g1}
    if angles is not None:
        a = np.asarray(angles, dtype=float)[order]
        d = wrap_angle(a[-w:] - a[0]).mean(axis=0) - wrap_angle(a[:w] - a[0]).mean(axis=0)
        out.update(dAPa=float(abs(d[0])), dAPb=float(abs(d[1])), dAPc=float(abs(d[2])))
    return out


def multidirectional(groups: dict) -> dict:
    """vAP: the largest distance between the barycentres reached from different approach directions."""
    g = {k: np.asarray(v, float).mean(axis=0) for k, v in groups.items()}
    keys = sorted(g)
    vap = max((float(np.linalg.norm(g[a] - g[b])) for i, a in enumerate(keys) for b in keys[i + 1:]), default=0.0)
    return {"vAP": vap, "directions": len(keys)}


def path_characteristics(points: dict, commands: dict | None) -> dict:
    """Path accuracy AT_p (largest distance of a barycentre from its command point) and repeatability
    RT_p (largest l̄ + 3 S_l) over the measured points of the path."""
    rt = max(position_repeatability(v)["RP"] for v in points.values())
    out = {"RT": rt, "points": len(points)}
    if commands:
        out["AT"] = max(position_accuracy(v, commands[k])["AP"] for k, v in points.items() if k in commands)
    return out
