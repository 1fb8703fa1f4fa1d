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


def fk_result(kin, values, angle_unit: str, length_unit: str) -> dict:
    ch = kin.chain
    q = np.array(values, dtype=float)
    for i, t in enumerate(ch.kinds):
        q[i] = U.parse_quantity(values[i], "angle" if t == "R" else "length",
                                U.defaults_for(length_unit, angle_unit))
    joints = []
    outside = []
    for i, (name, t) in enumerate(zip(ch.names, ch.kinds)):
        entry = {"name": name, "type": t}
        if t == "R":
            entry["value_deg"] = round(math.degrees(q[i]), 9)
        else:
            entry["value_mm"] = round(q[i] * 1e3, 9)
        lo, hi = ch.lower[i], ch.upper[i]
        entry["within_limits"] = bool(lo - 1e-12 <= q[i] <= hi + 1e-12)
        if not entry["within_limits"]:
            outside.append(i)
        joints.append(entry)
    return {
        "robot": kin.name,
        "joints": joints,
        "within_limits": not outside,
        "tcp_world": pose_dict(kin.tcp(q, "world")),
        "tcp_base": pose_dict(kin.tcp(q, "base")),
        "flange_world": pose_dict(kin.flange(q, "world")),
        "flange_base": pose_dict(kin.flange(q, "base")),
    }


def fk_text(result: dict, length_unit: str = "mm") -> str:
    scale = 1e-3 / U.UNITS[length_unit][1]
    lines = [f"robot {result['robot']}"]
    jrows = []
    for j in result["joints"]:
        val = f"{fmt(j['value_deg'])} deg" if j["type"] == "R" else f"{fmt(j['value_mm'] * 1e-3 / U.UNITS[length_unit][1])} {length_unit}"
        jrows.append([j["name"], j["type"], val, "ok" if j["within_limits"] else "OUTSIDE LIMITS"])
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
