"""ISO 9946 presentation of robot characteristics (method.md §10), from the cell model.

Missing data is reported as missing ("not given"), never invented.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import transforms as tf
from ..kinematics import chain as K
from ..kinematics.robot import robot_kinematics
from ..reach.taskposes import task_poses
from ..reach.workspace import structure as arm_structure, workspace_centre

apply = tf.apply


def resolution(robot, chain) -> list[str]:
    """[E1] Resolution per axis from encoder data: Δϑ = 2π / n_c, divided by the reducer ratio for a motor-side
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


@dataclass(frozen=True)
class Schematic:
    """What the ISO 9946 structure drawing shows: joint axes and origins at the drawing pose (base frame, m)."""

    frames: np.ndarray  # (n, 2, 3): per moving joint its unit axis and a point on it
    flange: np.ndarray  # (4, 4)
    types: tuple[str, ...]
    pose: str  # which pose is drawn


def schematic(chain, home=None) -> Schematic:
    """The chain at its drawing pose: ``home`` (joint values, rad / m) when the robot has one, else rotational joints
    at 0 and translational ones at mid-stroke; ``pose`` says which, with the joint values."""
    if home is not None and len(home) == chain.dof:
        q = np.asarray(home, dtype=float)
        what = "home pose"
    else:
        q = np.where(chain.revolute, 0.0, np.where(np.isfinite(chain.lower + chain.upper),
                                                   0.5 * (chain.lower + chain.upper), 0.0))
        what = "joints at 0" if not (~chain.revolute).any() else "R joints at 0, T joints mid-stroke"
    H, frames = K.fk(chain, q, frames=True)
    values = ", ".join(f"{np.degrees(x):.0f}°" if r else f"{x * 1e3:.0f} mm" for x, r in zip(q, chain.revolute))
    return Schematic(frames, H, tuple(chain.types), f"{what}: {values}")


@dataclass(frozen=True)
class Characteristics:
    """The ISO 9946 items of one robot, ready to render (text values with units)."""

    info: dict  # cell, robot, manufacturer, serial, structure, dof, items [(label, text)], axes (table rows)
    workspace: object  # the reach.workspace.Workspace model shown
    centre: np.ndarray  # c_w, base frame, m
    task_points: np.ndarray | None  # base frame, m
    schematic: Schematic


def characteristics(cell, robot, ws) -> Characteristics:
    """ISO 9946 characteristics of ``robot`` (method.md §10) with its workspace model ``ws`` (built by the caller)."""
    kin = robot_kinematics(robot, cell)
    chain = kin.tcp_chain
    base_inv = np.linalg.inv(kin.base)
    pts = [apply(base_inv, p.pose[:3, 3]) for p in task_poses(cell, robot.name)]
    c_w, src = workspace_centre(ws, pts)
    voxel = ws.settings.resolution
    from ..reach.verdicts import horizontal_reach

    flange_reach = horizontal_reach(kin.chain, 20000)
    res = resolution(robot, chain)
    structure = arm_structure(chain)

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
        ("Maximum reach", f"{ws.max_reach * 1e3:.0f} mm to the TCP" + (f" ({robot.tool.gripper})" if robot.tool.gripper
                                                                      else "") +
         f", {flange_reach * 1e3:.0f} mm to the mechanical interface (flange); horizontal, from the base axis"),
        ("Workspace centre c_w", f"[{', '.join(f'{v * 1e3:.0f}' for v in c_w)}] mm, base frame ({src})"),
        ("Reachable volume", f"{ws.volume:.3f} m³" if not ws.planar else f"working area {ws.working_area:.4f} m²"),
        ("Load characteristics", "; ".join(x for x in (load, "in use here: " + payload_in_use(cell, robot)) if x)),
        ("Maximum TCP speed", q(robot.max_tcp_speed * 1e3 if robot.max_tcp_speed else None, "mm/s")),
        ("Control system", robot.controller),
        ("Programming methods", ", ".join(robot.programming)),
        ("Manufacturer", robot.manufacturer),
    ]
    # ISO 9946 asks for each axis's speed at rated load; models state their speed limits (no load), so both columns
    axes = [["axis", "type", "range", "max velocity (speed limit, no load)", "max velocity at rated load",
             "resolution"]]
    for j in range(chain.dof):
        r = chain.revolute[j]
        lo, hi = chain.lower[j], chain.upper[j]
        rng = (f"{math.degrees(lo):.1f}° .. {math.degrees(hi):.1f}°" if r else f"{lo * 1e3:.1f} .. {hi * 1e3:.1f} mm") \
            if np.isfinite(lo) else "unlimited"
        v = chain.velocity[j]
        vel = "not given" if not np.isfinite(v) else (f"{math.degrees(v):g} °/s" if r else f"{v * 1e3:g} mm/s")
        axes.append([f"{j + 1} ({chain.names[j]})", "R" if r else "T", rng, vel, "not stated", res[j]])
    info = {"cell": cell.cell.name, "robot": robot.name, "model": robot.model or "given in the cell file",
            "manufacturer": robot.manufacturer,
            "serial": robot.serial_number, "structure": structure, "dof": chain.dof, "items": items, "axes": axes,
            "workspace_text": (f"Reachable (light) and dexterous (dark) workspace of the TCP, voxels {voxel * 1e3:g} mm, "
                               f"top view and side view through the base axis; maximum reach {ws.max_reach * 1e3:.0f} mm; "
                               f"c_w marked; task points of the cell in orange.")}
    home = None
    if robot.home is not None and len(robot.home) == kin.chain.dof:
        from ..units import joint_values

        home = joint_values(robot.home, kin.chain.kinds, cell.cell.units.length, cell.cell.units.angle)
    return Characteristics(info, ws, c_w, np.array(pts) if pts else None, schematic(kin.chain, home))


def payload_in_use(cell, robot) -> str:
    """What the robot carries in this cell against its rated payload (model.payload)."""
    from ..model.payload import describe_use, payload_use

    use = next((u for u in payload_use(cell) if u.robot == robot.name), None)
    return describe_use(use, short=True) if use is not None else "—"
