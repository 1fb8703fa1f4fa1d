"""IK and reach results as JSON-ready dicts and aligned text."""

from __future__ import annotations

import math


from .. import transforms as tf
from .text import clip, fmt, paint, table

REASON_CHARS = 400  # a reason in the text table (docs/limits.md); --json has it whole


def joint_values(chain, q) -> list[float]:
    """Joint values for output: deg for revolute joints, mm for prismatic ones."""
    return [math.degrees(v) if r else v * 1e3 for v, r in zip(q, chain.revolute)]


def joint_units(chain) -> list[str]:
    return ["deg" if r else "mm" for r in chain.revolute]


def _r(x, nd=6):
    """Rounded for JSON; None for None and for a value that is not finite (JSON has no NaN or Infinity)."""
    return None if x is None or not math.isfinite(x) else round(float(x), nd)


def pose_xyz_rpy(T) -> tuple[list[float], list[float]]:
    xyz, rpy = tf.matrix_to_pose(T)
    return [float(v) * 1e3 for v in xyz], [math.degrees(float(v)) for v in rpy]


def joints_json(chain, q) -> list[dict]:
    """Joint values with their unit each: ``{"value": 12.5, "unit": "deg"}`` (mm for prismatic joints)."""
    return [{"value": _r(v), "unit": u} for v, u in zip(joint_values(chain, q), joint_units(chain))]


def ik_json(robot: str, chain, checks, variants=None) -> dict:
    """JSON of IK checks; ``variants[i][k]``: the 2π variants of solution k of check i (``--all-turns``).

    Joint values of all solutions are converted in one array operation (10,000 poses in well under a
    second); the numbers are those of :func:`joints_json` (Python's correctly rounded ``round``)."""
    import numpy as np

    units = joint_units(chain)
    rows = [(s, q) for i, c in enumerate(checks) for k, s in enumerate(c.solutions)
            for q in (variants[i][k] if variants is not None else [s.joints])]
    scale = np.array([math.degrees(1.0) if r else 1e3 for r in chain.revolute])
    values = (np.array([q for _, q in rows], dtype=float).reshape(len(rows), len(scale)) * scale).tolist()
    sols = [{"joints": [{"value": round(v, 6), "unit": u} for v, u in zip(vals, units)], "branch": s.branch,
             "position_error_mm": _r(s.position_error * 1e3, 9),
             "orientation_error_deg": _r(math.degrees(s.orientation_error), 9),
             "turn_variants": s.turn_variants} for (s, _), vals in zip(rows, values)]
    results, start = [], 0
    xyz, rpy = tf.matrix_to_pose(np.array([c.target for c in checks]).reshape(-1, 4, 4))
    xyz, rpy = (xyz * 1e3).tolist(), np.degrees(rpy).tolist()  # as pose_xyz_rpy, all targets at once
    for i, c in enumerate(checks):
        n = sum(len(variants[i][k]) for k in range(len(c.solutions))) if variants is not None else len(c.solutions)
        results.append({"name": c.name, "target": {"xyz_mm": [_r(v) for v in xyz[i]],
                                                   "rpy_deg": [_r(v) for v in rpy[i]]},
                        "reachable": bool(c.solutions), "verdict": str(c.verdict),  # never without a solution
                        "solutions": sols[start:start + n], "reason": c.reason or None})
        start += n
    return {"robot": robot, "frame": "world", "point": "tcp", "joint_units": units, "results": results}


def ik_text(robot: str, chain, checks, colour: bool = False, variants=None) -> str:
    lines = [f"robot {robot}: TCP poses in the world frame; joints in {', '.join(joint_units(chain))}"]
    for i, c in enumerate(checks):
        xyz, rpy = pose_xyz_rpy(c.target)
        head = (f"{c.name}: xyz [{', '.join(fmt(v, 1) for v in xyz)}] mm, rpy [{', '.join(fmt(v, 1) for v in rpy)}] deg")
        if c.solutions:
            lines.append(paint(head + f" — {len(c.solutions)} solution(s)", "green", colour))
            rows = []
            for k, s in enumerate(c.solutions, 1):
                for t, q in enumerate(variants[i][k - 1] if variants is not None else [s.joints]):
                    rows.append([k if t == 0 else f"{k}.{t}", s.branch] + [fmt(v, 2) for v in joint_values(chain, q)]
                                + [f"{s.position_error * 1e3:.1e}", f"{math.degrees(s.orientation_error):.1e}"])
            hdr = ["#", "branch"] + [f"q{j + 1}" for j in range(chain.dof)] + ["err mm", "err deg"]
            lines.append(_indent(table(hdr, rows, "ll" + "r" * (chain.dof + 2))))
        else:
            lines.append(paint(head + f" — {str(c.verdict).upper()}: {c.reason}", "red", colour))
    return "\n".join(lines)


def reach_json(robots) -> dict:
    out = []
    for name, chain, checks in robots:
        items = []
        for c in checks:
            xyz, rpy = pose_xyz_rpy(c.target)
            m = None
            if c.joint_margin is not None:
                m = math.degrees(c.joint_margin) if chain.revolute[c.joint_margin_joint] else c.joint_margin * 1e3
            items.append({
                "name": c.name, "task": c.task, "ok": c.verdict == "ok", "verdict": str(c.verdict), "severity": c.severity,
                "reason": c.reason or None,
                "xyz_mm": [_r(v) for v in xyz], "rpy_deg": [_r(v) for v in rpy],
                "joints": None if c.joints is None else joints_json(chain, c.joints),
                "branch": c.branch or None,
                "position_error_mm": None if c.position_error is None else _r(c.position_error * 1e3, 9),
                "orientation_error_deg": None if c.orientation_error is None else _r(math.degrees(c.orientation_error), 9),
                "joint_margin": None if m is None else {"value": _r(m), "unit": joint_units(chain)[c.joint_margin_joint]}, "joint_margin_joint": None if c.joint_margin_joint is None else c.joint_margin_joint + 1,
                "manipulability": _r(c.manipulability, 9), "condition": _r(c.condition, 3) if c.condition not in (None, math.inf) else None,
                "boundary_distance_mm": None if c.boundary_distance is None else _r(c.boundary_distance * 1e3, 1),
                "oriented_margin_mm": None if c.oriented_margin is None else _r(c.oriented_margin * 1e3, 1),
                "oriented_direction": None if c.oriented_direction is None else [_r(v, 3) for v in c.oriented_direction],
            })
        out.append({"name": name, "joint_units": joint_units(chain), "targets": items})
    return {"robots": out}


def reach_text(robots, colour: bool = False) -> str:
    colours = {"ok": "green", "warning": "yellow", "error": "red"}
    lines = []
    for name, chain, checks in robots:
        lines.append(paint(f"robot {name}", "bold", colour) + f" ({len(checks)} poses)")
        rows = []
        for c in checks:
            m = ""
            if c.joint_margin is not None:
                j = c.joint_margin_joint
                m = (f"{math.degrees(c.joint_margin):.1f}° j{j + 1}" if chain.revolute[j]
                     else f"{c.joint_margin * 1e3:.1f} mm j{j + 1}")
            w = "" if c.manipulability is None else f"{c.manipulability:.2e}"
            b = "" if c.boundary_distance is None else f"{c.boundary_distance * 1e3:.0f}"
            o = "" if c.oriented_margin is None else f"{c.oriented_margin * 1e3:.0f}"
            rows.append([clip(c.name, 120), paint(str(c.verdict), colours[c.severity], colour), m, w, b, o,
                         clip(c.reason, REASON_CHARS)])
        lines.append(_indent(table(["pose", "verdict", "joint margin", "manipulability", "to boundary mm",
                                    "oriented margin mm", "reason"], rows, "lllrrrl")))
    n = sum(len(c) for _, _, c in robots)
    bad = sum(c.severity == "error" for _, _, cs in robots for c in cs)
    warn = sum(c.severity == "warning" for _, _, cs in robots for c in cs)
    lines.append(f"{n} pose(s): {n - bad - warn} ok, {warn} warning(s), {bad} error(s)")
    return "\n".join(lines)


def _indent(text: str, n: int = 2) -> str:
    return "\n".join(" " * n + line for line in text.splitlines())
