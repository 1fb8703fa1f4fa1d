"""Workspace results: summary dict (JSON), text and figure."""

from __future__ import annotations

import math

import numpy as np

from .text import table


def summary(robot, chain, ws, settings, task_points_base, cached: bool) -> dict:
    from ..workspace import structure

    if task_points_base is not None and len(task_points_base):
        c_w, source = np.asarray(task_points_base).mean(axis=0), "mean of the cell's task points"
    else:
        c_w, source = ws.centroid(dexterous=True), "centroid of the dexterous workspace"
    cone = settings.effective_cone(chain)
    axes = []
    for j, (name, kind) in enumerate(zip(chain.names, chain.kinds)):
        u, f = ("deg", math.degrees) if kind == "R" else ("mm", lambda v: v * 1e3)
        a = {"joint": j + 1, "name": name, "type": kind, f"min_{u}": _num(f(chain.lower[j])),
             f"max_{u}": _num(f(chain.upper[j]))}
        if np.isfinite(chain.velocity[j]):
            a[f"max_velocity_{u}_per_s"] = _num(f(chain.velocity[j]))
        axes.append(a)
    out = {
        "robot": robot.name,
        "structure": structure(chain),
        "frame": "base",
        "resolution_mm": settings.resolution * 1e3,
        "max_reach_mm": round(ws.max_reach * 1e3, 1),
        "max_distance_mm": round(ws.max_distance * 1e3, 1),
        "workspace_centre_mm": [round(v * 1e3, 1) for v in c_w],
        "workspace_centre_source": source,
        "axes": axes,
        "orientation_set": ({"kind": "cone", "axis": list(settings.cone_axis),
                             "half_angle_deg": round(math.degrees(cone), 3),
                             "directions": int(len(settings.directions(cone)))} if cone is not None else
                            {"kind": "structure", "note": "fewer than five joints: the tool keeps the direction "
                             "its structure gives it; dexterous = reachable"}),
        "cached": cached,
    }
    if ws.planar:
        out["working_area_m2"] = round(ws.working_area, 6)
    else:
        out["reachable_volume_m3"] = round(ws.volume, 6)
        out["dexterous_volume_m3"] = round(ws.dexterous_volume(), 6)
        if task_points_base is not None and len(task_points_base):
            d = ws.boundary_distance(task_points_base)
            out["task_points"] = int(len(task_points_base))
            out["task_points_reachable"] = int((d >= 0).sum())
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


def figure(name, ws, s, task_points_base):
    from .figures import area_figure, workspace_figure

    if ws.planar:
        return area_figure(ws, f"{name}: working area")
    c = np.array(s["workspace_centre_mm"]) / 1e3
    return workspace_figure(ws, f"{name}: workspace ({s['structure']}), voxels {s['resolution_mm']:g} mm",
                            c, task_points_base)
