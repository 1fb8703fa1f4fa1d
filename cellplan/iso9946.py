"""ISO 9946 presentation of robot characteristics (method.md §10), from the cell model.

Missing data is reported as missing ("not given"), never invented.
"""

from __future__ import annotations

import math

import numpy as np


def resolution(robot, chain) -> list[str]:
    """Resolution per axis from encoder data: Δϑ = 2π / n_c, divided by the reducer ratio for a motor-side
    encoder; a translational axis with a screw `lead` resolves lead / (n_c · k_r) (method.md §7)."""
    out = ["not given"] * chain.dof
    for e in robot.encoders:
        j = e.joint - 1
        if j >= chain.dof:
            continue
        k = e.gear_ratio if e.side == "motor" else 1.0
        if chain.revolute[j]:
            d = 2 * math.pi / (e.counts_per_turn * k)
            bits = math.ceil(math.log2((chain.upper[j] - chain.lower[j]) / d)) if e.absolute and np.isfinite(chain.upper[j]) else None
            out[j] = f"{math.degrees(d):.6f}° ({e.counts_per_turn} counts/turn, ratio {e.gear_ratio:g})" + (
                f", absolute: {bits} bits" if bits else "")
        elif e.lead is not None:
            out[j] = f"{e.lead / (e.counts_per_turn * k) * 1e3:.6f} mm (lead {e.lead * 1e3:g} mm, {e.counts_per_turn} counts/turn)"
        else:
            out[j] = "not given (translational axis without `lead`)"
    return out


def characteristics(cell, robot, voxel: float = 0.02):
    from . import workspace as W
    from .model import robot_kinematics
    from .render import figures as F
    from .taskposes import task_poses
    from .transforms import apply

    kin = robot_kinematics(robot, cell)
    chain = kin.tcp_chain
    ws, _ = W.load_or_build(chain, W.Settings(resolution=voxel))
    base_inv = np.linalg.inv(kin.base)
    pts = [apply(base_inv, p.pose[:3, 3]) for p in task_poses(cell, robot.name)]
    if pts:
        c_w, src = np.mean(pts, axis=0), "mean of the cell's task points"
    else:
        c_w, src = ws.centroid(True), "centroid of the dexterous workspace"
    res = resolution(robot, chain)
    structure = W.structure(chain)

    def q(v, unit, fmt="{:g}"):
        return None if v is None else fmt.format(v) + f" {unit}"

    load = ", ".join(x for x in (q(robot.payload, "kg"), q(robot.max_torque, "Nm", "{:g}") and f"torque {robot.max_torque:g} Nm",
                                 robot.max_inertia and f"moment of inertia {robot.max_inertia:g} kg m²",
                                 robot.max_thrust and f"thrust {robot.max_thrust:g} N") if x)
    items = [
        ("Application", ", ".join(a.replace("_", " ") for a in robot.applications)),
        ("Power source", robot.power_source),
        ("Maximum power", q(robot.power, "W")),
        ("Mechanical structure", f"{structure}, {chain.dof} axes ({''.join(chain.kinds)})"),
        ("Maximum reach", f"{ws.max_reach * 1e3:.0f} mm from the base axis"),
        ("Workspace centre c_w", f"[{', '.join(f'{v * 1e3:.0f}' for v in c_w)}] mm, base frame ({src})"),
        ("Reachable volume", f"{ws.volume:.3f} m³" if not ws.planar else f"working area {ws.working_area:.4f} m²"),
        ("Load characteristics", load),
        ("Maximum TCP speed", q(robot.max_tcp_speed * 1e3 if robot.max_tcp_speed else None, "mm/s")),
        ("Control system", robot.controller),
        ("Programming methods", ", ".join(robot.programming)),
        ("Manufacturer", robot.manufacturer),
    ]
    axes = [["axis", "type", "range", "max velocity (rated load)", "resolution"]]
    for j in range(chain.dof):
        r = chain.revolute[j]
        lo, hi = chain.lower[j], chain.upper[j]
        rng = (f"{math.degrees(lo):.1f}° .. {math.degrees(hi):.1f}°" if r else f"{lo * 1e3:.1f} .. {hi * 1e3:.1f} mm") \
            if np.isfinite(lo) else "unlimited"
        v = chain.velocity[j]
        vel = "not given" if not np.isfinite(v) else (f"{math.degrees(v):g} °/s" if r else f"{v * 1e3:g} mm/s")
        axes.append([f"{j + 1} ({chain.names[j]})", "R" if r else "T", rng, vel, res[j]])
    info = {"cell": cell.cell.name, "robot": robot.name, "manufacturer": robot.manufacturer,
            "serial": robot.serial_number, "structure": structure, "dof": chain.dof, "items": items, "axes": axes,
            "workspace_text": (f"Reachable (light) and dexterous (dark) workspace of the TCP, voxels {voxel * 1e3:g} mm, "
                               f"top view and side view through the base axis; maximum reach {ws.max_reach * 1e3:.0f} mm; "
                               f"c_w marked; task points of the cell in orange.")}
    figs = {"structure": F.structure_figure(kin.chain, robot.name),
            "workspace": F.area_figure(ws, robot.name) if ws.planar else
            F.workspace_figure(ws, f"{robot.name}: workspace", c_w, np.array(pts) if pts else None)}
    return info, figs
