"""Pose results (forward kinematics) as JSON-ready dicts and text."""

from __future__ import annotations

import math

import numpy as np

from .. import transforms as tf
from .. import units as U
from .text import fmt, table


def pose_dict(H) -> dict:
    xyz, rpy = tf.matrix_to_pose(H)
    return {
        "matrix_m": [[float(v) for v in row] for row in np.asarray(H)],
        "xyz_mm": [float(v) * 1e3 for v in xyz],
        "rpy_deg": [math.degrees(float(v)) for v in rpy],
    }


def fk_result(r) -> dict:
    """JSON of a :class:`cellplan.kinematics.robot.FKResult`: joints with their unit, poses in every frame."""
    joints = []
    for i, (name, t) in enumerate(zip(r.names, r.kinds)):
        entry = {"name": name, "type": t}
        if t == "R":
            entry["value_deg"] = round(math.degrees(r.q[i]), 9)
        else:
            entry["value_mm"] = round(r.q[i] * 1e3, 9)
        entry["within_limits"] = bool(r.within[i])
        if not r.within[i]:
            lo, hi = (math.degrees(r.lower[i]), math.degrees(r.upper[i])) if t == "R" else (r.lower[i] * 1e3, r.upper[i] * 1e3)
            entry["limits_" + ("deg" if t == "R" else "mm")] = [round(lo, 6), round(hi, 6)]
        joints.append(entry)
    return {
        "robot": r.robot,
        "joints": joints,
        "within_limits": r.within_limits,
        "tcp_world": pose_dict(r.tcp_world),
        "tcp_base": pose_dict(r.tcp_base),
        "flange_world": pose_dict(r.flange_world),
        "flange_base": pose_dict(r.flange_base),
    }


def fk_text(result: dict, length_unit: str = "mm") -> str:
    scale = 1e-3 / U.UNITS[length_unit][1]
    lines = [f"robot {result['robot']}"]
    jrows = []
    for j in result["joints"]:
        val = f"{fmt(j['value_deg'])} deg" if j["type"] == "R" else f"{fmt(j['value_mm'] * 1e-3 / U.UNITS[length_unit][1])} {length_unit}"
        lim = j.get("limits_deg") or j.get("limits_mm")
        unit = "deg" if "limits_deg" in j else length_unit
        sc = 1.0 if "limits_deg" in j else 1e-3 / U.UNITS[length_unit][1]
        jrows.append([j["name"], j["type"], val, "ok" if j["within_limits"] else
                      f"OUTSIDE LIMITS {fmt(lim[0] * sc)}..{fmt(lim[1] * sc)} {unit}"])
    lines.append(table(["joint", "type", "value", "limits"], jrows, "llrl"))
    lines.append("")
    rows = []
    for key, label in (("tcp_world", "TCP in world"), ("tcp_base", "TCP in base"),
                       ("flange_world", "flange in world"), ("flange_base", "flange in base")):
        p = result[key]
        rows.append([label] + [fmt(v * scale) for v in p["xyz_mm"]] + [fmt(v) for v in p["rpy_deg"]])
    u = length_unit
    lines.append(table(["frame", f"x {u}", f"y {u}", f"z {u}", "roll deg", "pitch deg", "yaw deg"], rows, "lrrrrrr"))
    if not result["within_limits"]:
        lines.append("")
        lines.append("warning: joint values outside the robot's limits")
    return "\n".join(lines)
