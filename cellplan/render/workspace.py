"""Workspace results: summary dict (JSON), text and figure."""

from __future__ import annotations

import math

import numpy as np

from .text import table


def summary_json(s) -> dict:
    """JSON of a :class:`cellplan.reach.workspace.WorkspaceSummary` (mm, deg, m², m³; keys fixed)."""
    chain = s.chain
    axes = []
    for j, (name, kind) in enumerate(zip(chain.names, chain.kinds)):
        u, f = ("deg", math.degrees) if kind == "R" else ("mm", lambda v: v * 1e3)
        a = {"joint": j + 1, "name": name, "type": kind, f"min_{u}": _num(f(chain.lower[j])),
             f"max_{u}": _num(f(chain.upper[j]))}
        if np.isfinite(chain.velocity[j]):
            a[f"max_velocity_{u}_per_s"] = _num(f(chain.velocity[j]))
        axes.append(a)
    out = {
        "robot": s.robot,
        "structure": s.structure,
        "frame": "base",
        "resolution_mm": s.resolution * 1e3,
        "max_reach_mm": round(s.max_reach * 1e3, 1),
        "max_distance_mm": round(s.max_distance * 1e3, 1),
        "workspace_centre_mm": [round(float(v) * 1e3, 1) for v in s.centre],
        "workspace_centre_source": s.centre_source,
        "axes": axes,
        "orientation_set": ({"kind": "cone", "axis": list(s.cone_axis),
                             "half_angle_deg": round(math.degrees(s.cone_half_angle), 3),
                             "directions": s.directions} if s.cone_half_angle is not None else
                            {"kind": "structure", "note": "fewer than five joints: the tool keeps the direction "
                             "its structure gives it; dexterous = reachable"}),
        "cached": s.cached,
    }
    if s.planar:
        out["working_area_m2"] = round(s.working_area, 6)
    else:
        out["reachable_volume_m3"] = round(s.volume, 6)
        out["dexterous_volume_m3"] = round(s.dexterous_volume, 6)
        if s.task_points is not None:
            out["task_points"] = s.task_points
            out["task_points_reachable"] = s.task_points_reachable
    return out


def _num(v):
    return None if not np.isfinite(v) else round(float(v), 3)


def text(s: dict) -> str:
    lines = [f"robot {s['robot']}: {s['structure']} structure; base frame; voxels {s['resolution_mm']:g} mm"
             + (" (cached model)" if s["cached"] else "")]
    rows = [["max reach", f"{s['max_reach_mm']:.0f} mm from the base axis ({s['max_distance_mm']:.0f} mm from the base origin)"]]
    if "working_area_m2" in s:
        rows.append(["working area", f"{s['working_area_m2']:.4f} m²"])
    else:
        rows.append(["reachable volume", f"{s['reachable_volume_m3']:.4f} m³"])
        rows.append(["dexterous volume", f"{s['dexterous_volume_m3']:.4f} m³"])
    c = s["workspace_centre_mm"]
    rows.append(["workspace centre c_w", f"[{c[0]:.0f}, {c[1]:.0f}, {c[2]:.0f}] mm ({s['workspace_centre_source']})"])
    o = s["orientation_set"]
    rows.append(["orientation set", f"tool z within {o['half_angle_deg']:g}° of {o['axis']} ({o['directions']} directions)"
                 if o["kind"] == "cone" else o["note"]])
    if "task_points" in s:
        rows.append(["task points inside", f"{s['task_points_reachable']} of {s['task_points']}"])
    lines.append(table(["quantity", "value"], rows, "ll"))
    lines.append("")
    arows = []
    for a in s["axes"]:
        u = "deg" if a["type"] == "R" else "mm"
        v = a.get(f"max_velocity_{u}_per_s")
        arows.append([a["joint"], a["name"], a["type"], a[f"min_{u}"], a[f"max_{u}"], u,
                      "" if v is None else f"{v:g} {u}/s"])
    lines.append(table(["axis", "name", "type", "min", "max", "unit", "max speed"], arows, "rllrrll"))
    return "\n".join(lines)


def figure(s, ws, task_points_base):
    from .figures import area_figure, workspace_figure

    if ws.planar:
        return area_figure(ws, f"{s.robot}: working area")
    return workspace_figure(ws, f"{s.robot}: workspace ({s.structure}), voxels {s.resolution * 1e3:g} mm",
                            s.centre, task_points_base)
