"""ISO 9283 pose characteristics (method.md §10): test planning and evaluation, pure numpy.

Positions in m, angles in rad inside; measurement files use mm and degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

CYCLES = {"pose": 30, "distance": 30, "stabilization": 3, "multidirectional": 30, "path": 10}
DRIFT_HOURS = 8.0


# --------------------------------------------------------------------------- #
# the test cube and its poses


def cube_corners(centre, edge) -> np.ndarray:
    """C1..C8 of a cube with edges parallel to the base frame: C1-C4 bottom (counter-clockwise from
    (-,-)), C5-C8 top above them."""
    c = np.asarray(centre, dtype=float)
    h = edge / 2.0
    xy = [(-h, -h), (h, -h), (h, h), (-h, h)]
    return np.array([c + (x, y, -h) for x, y in xy] + [c + (x, y, h) for x, y in xy])


def test_points(centre, edge, fraction: float = 0.10) -> dict[str, np.ndarray]:
    """P1..P5 on the diagonal plane C1-C2-C7-C8: P1 at the centre, P2-P5 at ``fraction`` of the plane's
    diagonal from its corners C1, C2, C7, C8 (P2 and P4 diagonally opposite, as the distance test needs)."""
    C = cube_corners(centre, edge)
    c1, c2, c7, c8 = C[0], C[1], C[6], C[7]
    pts = {"P1": np.asarray(centre, dtype=float)}
    for name, corner, opposite in (("P2", c1, c7), ("P3", c2, c8), ("P4", c7, c1), ("P5", c8, c2)):
        pts[name] = corner + fraction * (opposite - corner)
    return pts


def plane_of(centre, edge) -> dict:
    C = cube_corners(centre, edge)
    n = np.cross(C[1] - C[0], C[7] - C[0])
    return {"corners": ["C1", "C2", "C7", "C8"], "points_m": [C[i] for i in (0, 1, 6, 7)],
            "normal": n / np.linalg.norm(n), "diagonal_m": float(np.linalg.norm(C[6] - C[0]))}


def largest_cube(reachable, centre, orientation, edge_max: float = 2.0, tol: float = 0.001,
                 samples_per_edge: int = 5) -> float:
    """The largest edge (m) of a cube centred at ``centre`` such that ``reachable(points, R)`` holds at
    its corners, a grid on its faces and P1..P5 (bisection)."""
    R = np.asarray(orientation, dtype=float)

    def ok(a):
        if a <= 0:
            return True
        C = cube_corners(centre, a)
        u = np.linspace(-a / 2, a / 2, samples_per_edge)
        g = np.array(np.meshgrid(u, u, u)).reshape(3, -1).T
        on_face = np.isclose(np.abs(g), a / 2).any(axis=1)
        pts = np.concatenate([C, np.asarray(centre) + g[on_face], np.array(list(test_points(centre, a).values()))])
        return bool(np.all(reachable(pts, R)))

    if not ok(tol):
        return 0.0
    lo, hi = tol, edge_max
    if ok(hi):
        return hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return lo


def move_outwards(reachable, centre, orientation, reach: float, tries: int = 16) -> tuple[np.ndarray, float]:
    """For a work centre out of reach (near the base axis, say): centres moved outwards from the base z
    axis at the same height, from 15 % to 90 % of ``reach``; the one with the largest cube and its edge."""
    c = np.asarray(centre, dtype=float)
    u = np.array([c[0], c[1], 0.0])
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 1e-9 else np.array([1.0, 0.0, 0.0])
    best = (c, 0.0)
    for frac in np.linspace(0.15, 0.9, tries):
        c_try = np.array([0.0, 0.0, c[2]]) + u * frac * reach
        e = largest_cube(reachable, c_try, orientation)
        if e > best[1]:
            best = (c_try, e)
    return best


def test_sequence(points: dict, velocities=(100, 50, 10), loads=(100, 10)) -> list[dict]:
    """Command poses in the order ISO 9283 runs them, for each load and velocity."""
    rows = []
    for load in loads:
        for vel in velocities:
            rows.append(dict(test="pose", cycle=0, step=0, pose="P1", load_pct=load, velocity_pct=vel))
            for cyc in range(1, CYCLES["pose"] + 1):
                for k, name in enumerate(("P5", "P4", "P3", "P2", "P1")):
                    rows.append(dict(test="pose", cycle=cyc, step=k + 1, pose=name, load_pct=load, velocity_pct=vel))
            for cyc in range(1, CYCLES["distance"] + 1):
                for k, name in enumerate(("P2", "P4")):
                    rows.append(dict(test="distance", cycle=cyc, step=k + 1, pose=name, load_pct=load,
                                     velocity_pct=vel))
            if vel == 100:
                for cyc in range(1, CYCLES["stabilization"] + 1):
                    for k, name in enumerate(("P1", "P2", "P3", "P4", "P5")):
                        rows.append(dict(test="stabilization", cycle=cyc, step=k + 1, pose=name, load_pct=load,
                                         velocity_pct=vel))
    rows.append(dict(test="drift", cycle=1, step=1, pose="P4", load_pct=100, velocity_pct=100,
                     note=f"cycle P4 -> P2 continuously for {DRIFT_HOURS:g} h, measuring at P4"))
    return rows


# --------------------------------------------------------------------------- #
# characteristics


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
    d = _wrap(a - c).mean(axis=0)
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
    a = a[0] + _wrap(a - a[0])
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
    outside = np.nonzero(d_after > band)[0]
    if len(outside) == 0:
        ts = 0.0
    elif outside[-1] + 1 < len(t_after):
        ts = float(t_after[outside[-1] + 1])
    else:
        ts = math.inf
    return {"time": ts, "overshoot": float(d_after.max()) if len(d_after) else 0.0, "reference": reference}


def drift(t, xyz, angles=None, window: int = 30) -> dict:
    """[I7] Drift over the test: AP and RP of the first ``window`` and the last ``window`` measurements
    at P4. Accuracy drift |AP(0) - AP(T)| is computed between the barycentres (command-free); repeatability
    drift RP(0) - RP(T)."""
    t = np.asarray(t, dtype=float)
    p = np.asarray(xyz, dtype=float)
    order = np.argsort(t)
    t, p = t[order], p[order]
    w = max(2, min(window, len(p) // 2))
    first, last = p[:w], p[-w:]
    g0, g1 = first.mean(axis=0), last.mean(axis=0)
    out = {"dAP": float(np.linalg.norm(g1 - g0)), "dRP": position_repeatability(first)["RP"]
           - position_repeatability(last)["RP"], "duration_s": float(t[-1] - t[0]), "window": w,
           "barycentre_start": g0, "barycentre_end": g1}
    if angles is not None:
        a = np.asarray(angles, dtype=float)[order]
        d = _wrap(a[-w:] - a[0]).mean(axis=0) - _wrap(a[:w] - a[0]).mean(axis=0)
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


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


# --------------------------------------------------------------------------- #
# reading measurements


@dataclass
class Measurements:
    path: str
    rows: list  # dicts: test, pose, cycle, t_s, xyz (m), abc (rad) or None, approach, line
    has_orientation: bool
    problems: list = field(default_factory=list)  # (severity, line, message)

    def select(self, test, pose=None):
        return [r for r in self.rows if r["test"] == test and (pose is None or r["pose"] == pose)]


TESTS = ("pose", "distance", "stabilization", "drift", "multidirectional", "path")
_AXES = {"x": "length", "y": "length", "z": "length", "a": "angle", "b": "angle", "c": "angle"}
_UNIT = {"mm": 1e-3, "m": 1.0, "um": 1e-6, "deg": math.pi / 180, "rad": 1.0}


def parse_measurements(text: str, path: str = "<measurements>", known_poses=None) -> Measurements:
    """Tracker CSV: test,pose,cycle,t_s,x_mm,y_mm,z_mm[,a_deg,b_deg,c_deg][,approach]; `;` separators and
    decimal commas accepted. Problems are collected with their line numbers."""
    import csv

    problems = []
    lines = text.splitlines()
    if not lines:
        return Measurements(path, [], False, [("error", 1, "empty file")])
    head = lines[0]
    delim = ";" if head.count(";") > head.count(",") else ("\t" if "\t" in head else ",")
    reader = csv.reader(lines, delimiter=delim)
    header = [h.strip().lower() for h in next(reader)]
    cols = {}
    units = {"length": set(), "angle": set()}
    for i, h in enumerate(header):
        if h in ("test", "pose", "cycle", "t_s", "t", "approach"):
            cols["t_s" if h == "t" else h] = i
            continue
        name, _, unit = h.partition("_")
        if name in _AXES and unit in _UNIT:
            cols[name] = (i, _UNIT[unit])
            units[_AXES[name]].add(unit)
        elif h:
            problems.append(("warning", 1, f"unknown column `{h}` ignored"))
    for dim, us in units.items():
        if len(us) > 1:
            problems.append(("error", 1, f"mixed units in the {dim} columns ({', '.join(sorted(us))}); "
                             "use one unit for x, y, z (and one for a, b, c)"))
    missing = [c for c in ("test", "pose", "cycle", "x", "y", "z") if c not in cols]
    if missing:
        problems.append(("error", 1, f"missing column(s): {', '.join(missing)}; the header must name "
                         "test,pose,cycle,t_s,x_mm,y_mm,z_mm[,a_deg,b_deg,c_deg]"))
        return Measurements(path, [], False, problems)
    has_ori = all(k in cols for k in ("a", "b", "c"))
    rows, seen = [], {}
    for n, raw in enumerate(reader, start=2):
        if not any(c.strip() for c in raw):
            continue

        def num(key):
            i, f = cols[key]
            v = float(raw[i].strip().replace(",", ".")) * f
            if not math.isfinite(v):
                raise ValueError(key)
            return v

        try:
            test = raw[cols["test"]].strip().lower()
            pose = raw[cols["pose"]].strip()
            cycle = int(float(raw[cols["cycle"]].strip().replace(",", ".")))
            t = float(raw[cols["t_s"]].strip().replace(",", ".")) if "t_s" in cols and raw[cols["t_s"]].strip() else 0.0
            xyz = (num("x"), num("y"), num("z"))
            abc = (num("a"), num("b"), num("c")) if has_ori else None
        except (IndexError, ValueError) as exc:
            what = str(exc) if str(exc) in _AXES else "a value"
            problems.append(("error", n, f"row {n}: {what} is missing or not a number (NaN?)"))
            continue
        if test not in TESTS:
            problems.append(("error", n, f"row {n}: unknown test `{test}`; tests: {', '.join(TESTS)}"))
            continue
        if known_poses is not None and test != "path" and pose not in known_poses:
            problems.append(("error", n, f"row {n}: unknown pose `{pose}`; poses: {', '.join(sorted(known_poses))}"))
            continue
        approach = raw[cols["approach"]].strip() if "approach" in cols and cols["approach"] < len(raw) else ""
        key = (test, pose, cycle, t, approach)
        if key in seen:
            problems.append(("error", n, f"row {n} repeats row {seen[key]} ({test}, {pose}, cycle {cycle}, t {t:g} s)"))
            continue
        seen[key] = n
        rows.append({"test": test, "pose": pose, "cycle": cycle, "t_s": t, "xyz": xyz, "abc": abc,
                     "approach": approach, "line": n})
    return Measurements(path, rows, has_ori, problems)


def parse_commands(text: str, path: str = "<commands>") -> tuple[dict, list]:
    """Commands CSV pose,x_mm,y_mm,z_mm[,a_deg,b_deg,c_deg] -> {pose: (xyz m, abc rad or None)}."""
    import csv

    lines = text.splitlines()
    problems = []
    if not lines:
        return {}, [("error", 1, "empty commands file")]
    delim = ";" if lines[0].count(";") > lines[0].count(",") else ","
    reader = csv.reader(lines, delimiter=delim)
    header = [h.strip().lower() for h in next(reader)]
    need = ["pose", "x_mm", "y_mm", "z_mm"]
    if any(h not in header for h in need):
        return {}, [("error", 1, "the commands header must name pose,x_mm,y_mm,z_mm[,a_deg,b_deg,c_deg]")]
    ori = all(h in header for h in ("a_deg", "b_deg", "c_deg"))
    out = {}
    for n, raw in enumerate(reader, start=2):
        if not any(c.strip() for c in raw):
            continue
        try:
            vals = {h: raw[header.index(h)].strip().replace(",", ".") for h in header}
            xyz = tuple(float(vals[h]) * 1e-3 for h in ("x_mm", "y_mm", "z_mm"))
            abc = tuple(math.radians(float(vals[h])) for h in ("a_deg", "b_deg", "c_deg")) if ori else None
        except (IndexError, ValueError):
            problems.append(("error", n, f"row {n}: needs a pose name and numbers"))
            continue
        out[vals["pose"]] = (xyz, abc)
    return out, problems


# --------------------------------------------------------------------------- #
# evaluation


def evaluate(m: Measurements, commands: dict | None, spec: dict | None = None) -> dict:
    """Every characteristic the data allows, with pass/fail against ``spec`` (values in mm / deg / s)."""
    spec = spec or {}
    band = spec.get("stabilization_band_mm", 0.1) * 1e-3
    out = {"poses": {}, "warnings": [], "accuracy_measured": bool(commands)}
    poses = sorted({r["pose"] for r in m.select("pose")})
    for name in poses:
        rows = m.select("pose", name)
        att = np.array([r["xyz"] for r in rows])
        res = {"cycles": len(rows)}
        if len(rows) < CYCLES["pose"]:
            out["warnings"].append(f"pose {name}: {len(rows)} cycles, ISO 9283 asks {CYCLES['pose']}")
        res.update(position_repeatability(att))
        if m.has_orientation:
            ang = np.array([r["abc"] for r in rows])
            res.update(orientation_repeatability(ang))
        if commands and name in commands:
            cmd_xyz, cmd_abc = commands[name]
            res.update(position_accuracy(att, cmd_xyz))
            if m.has_orientation and cmd_abc is not None:
                res.update(orientation_accuracy(np.array([r["abc"] for r in rows]), cmd_abc))
        else:
            res["barycentre"] = att.mean(axis=0)
        res["attained"] = att
        out["poses"][name] = res
    dist = m.select("distance")
    if dist:
        names = sorted({r["pose"] for r in dist})
        if len(names) == 2:
            a = {r["cycle"]: r["xyz"] for r in dist if r["pose"] == names[0]}
            b = {r["cycle"]: r["xyz"] for r in dist if r["pose"] == names[1]}
            cyc = sorted(set(a) & set(b))
            if len(cyc) < CYCLES["distance"]:
                out["warnings"].append(f"distance: {len(cyc)} pairs, ISO 9283 asks {CYCLES['distance']}")
            c1 = commands[names[0]][0] if commands and names[0] in commands else None
            c2 = commands[names[1]][0] if commands and names[1] in commands else None
            A1, A2 = np.array([a[c] for c in cyc]), np.array([b[c] for c in cyc])
            if c1 is not None and c2 is not None:
                out["distance"] = distance_characteristics(A1, A2, c1, c2) | {"poses": names}
            else:
                D = np.linalg.norm(A1 - A2, axis=1)
                out["distance"] = {"RD": 3 * float(D.std(ddof=1)) if len(D) > 1 else 0.0, "D_mean": float(D.mean()),
                                   "pairs": len(D), "poses": names}
        else:
            out["warnings"].append(f"distance: expected two poses, got {', '.join(names)}")
    stab = m.select("stabilization")
    if stab:
        res = {}
        for name in sorted({r["pose"] for r in stab}):
            cycles = sorted({r["cycle"] for r in stab if r["pose"] == name})
            if len(cycles) < CYCLES["stabilization"]:
                out["warnings"].append(f"stabilization {name}: {len(cycles)} cycles, ISO 9283 asks 3")
            per = []
            for c in cycles:
                rr = [r for r in stab if r["pose"] == name and r["cycle"] == c]
                # relative to the pose the robot settles at (its accuracy is the pose test's business)
                per.append(stabilization([r["t_s"] for r in rr], [r["xyz"] for r in rr], band))
            res[name] = {"time": float(np.mean([p["time"] for p in per])),
                         "overshoot": float(np.mean([p["overshoot"] for p in per])), "cycles": len(per),
                         "series": [([r["t_s"] for r in stab if r["pose"] == name and r["cycle"] == c],
                                     [r["xyz"] for r in stab if r["pose"] == name and r["cycle"] == c])
                                    for c in cycles], "band": band}
        out["stabilization"] = res
    dr = m.select("drift")
    if dr:
        t = [r["t_s"] for r in dr]
        out["drift"] = drift(t, [r["xyz"] for r in dr], [r["abc"] for r in dr] if m.has_orientation else None)
        out["drift"]["series"] = (np.array(t), np.array([r["xyz"] for r in dr]))
        if out["drift"]["duration_s"] < DRIFT_HOURS * 3600 * 0.99:
            out["warnings"].append(f"drift: {out['drift']['duration_s'] / 3600:.2f} h measured, ISO 9283 asks "
                                   f"{DRIFT_HOURS:g} h")
    md = m.select("multidirectional")
    if md:
        res = {}
        for name in sorted({r["pose"] for r in md}):
            groups = {}
            for r in md:
                if r["pose"] == name:
                    groups.setdefault(r["approach"] or "?", []).append(r["xyz"])
            res[name] = multidirectional(groups)
        out["multidirectional"] = res
    pth = m.select("path")
    if pth:
        pts = {}
        for r in pth:
            pts.setdefault(r["pose"], []).append(r["xyz"])
        cmd = {k: v[0] for k, v in (commands or {}).items()}
        out["path"] = path_characteristics(pts, cmd or None)
    out["verdict"] = verdict(out, spec)
    return out


SPEC_NUMBERS = ("RP_mm", "AP_mm", "RPa_deg", "RPb_deg", "RPc_deg", "RPori_deg", "APa_deg", "APb_deg", "APc_deg",
                "APori_deg", "AD_mm", "RD_mm", "stabilization_band_mm", "stabilization_time_s", "overshoot_mm",
                "dAP_mm", "dRP_mm", "vAP_mm", "AT_mm", "RT_mm")
SPEC_TEXT = ("cell", "robot", "serial_number", "date", "tester", "witness", "instrument", "conditions")


def check_spec(spec: dict) -> list[tuple[str, str]]:
    """(key, problem) for every key of a spec that is unknown or not a positive number."""
    import difflib

    out = []
    for k, v in spec.items():
        if k in SPEC_NUMBERS:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                out.append((k, f"`{k}` must be a positive number, got {v!r}"))
        elif k in SPEC_TEXT:
            if not isinstance(v, (str, int, float)):
                out.append((k, f"`{k}` must be text"))
        else:
            close = difflib.get_close_matches(str(k), SPEC_NUMBERS + SPEC_TEXT, n=1)
            out.append((k, f"unknown key `{k}`" + (f"; did you mean `{close[0]}`?" if close else "")))
    return out


def verdict(res: dict, spec: dict) -> dict:
    """Pass/fail of each characteristic that the spec states (mm, deg, s)."""
    checks = []

    def check(name, value, limit, unit, scale):
        if limit is None or value is None:
            return
        v = abs(value) * scale
        checks.append({"characteristic": name, "value": v, "limit": float(limit), "unit": unit,
                       "pass": bool(v <= float(limit) + 1e-12)})

    for pose, r in res["poses"].items():
        check(f"RP {pose}", r.get("RP"), spec.get("RP_mm"), "mm", 1e3)
        check(f"AP {pose}", r.get("AP"), spec.get("AP_mm"), "mm", 1e3)
        for ax in "abc":
            check(f"RP{ax} {pose}", r.get(f"RP{ax}"), spec.get(f"RP{ax}_deg", spec.get("RPori_deg")), "deg",
                  180 / math.pi)
            check(f"AP{ax} {pose}", r.get(f"AP{ax}"), spec.get(f"AP{ax}_deg", spec.get("APori_deg")), "deg",
                  180 / math.pi)
    if "distance" in res:
        check("AD", res["distance"].get("AD"), spec.get("AD_mm"), "mm", 1e3)
        check("RD", res["distance"].get("RD"), spec.get("RD_mm"), "mm", 1e3)
    for pose, r in res.get("stabilization", {}).items():
        check(f"stabilization time {pose}", r["time"], spec.get("stabilization_time_s"), "s", 1.0)
        check(f"overshoot {pose}", r["overshoot"], spec.get("overshoot_mm"), "mm", 1e3)
    if "drift" in res:
        check("drift of AP", res["drift"]["dAP"], spec.get("dAP_mm"), "mm", 1e3)
        check("drift of RP", res["drift"]["dRP"], spec.get("dRP_mm"), "mm", 1e3)
    for pose, r in res.get("multidirectional", {}).items():
        check(f"vAP {pose}", r["vAP"], spec.get("vAP_mm"), "mm", 1e3)
    if "path" in res:
        check("AT", res["path"].get("AT"), spec.get("AT_mm"), "mm", 1e3)
        check("RT", res["path"].get("RT"), spec.get("RT_mm"), "mm", 1e3)
    return {"checks": checks, "pass": all(c["pass"] for c in checks), "stated": len(checks)}
