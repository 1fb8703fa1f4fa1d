"""RAPID (ABB) of a :class:`export.plan.RobotPlan` (docs/export.md): a pure translation.

PTP moves are ``MoveAbsJ`` to jointtargets (degrees, the template's axis convention, which for the IRB templates
is ABB's), linear moves ``MoveL`` to robtargets in the base frame (wobj0: mm, a quaternion, the confdata of the
simulated joints), circular moves ``MoveC`` through a robtarget (the arc's point at the through frame) to one;
all with ``\\T`` the simulated time (RAPID's own speeddata rule has no acceleration to set);
a fine point is ``fine``, a blend the predefined ``zNN`` of its radius or a declared zonedata; grips, releases,
waits and station signals digital I/O (``cp_doN`` / ``cp_diN``, declared in the controller's I/O
configuration); a grip's part is ``GripLoad`` (its loaddata in the tool frame), a release ``GripLoad load0``.
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from .config import abb_confdata
from .lints import abb_zones, common
from .plan import RobotPlan, identifier, number

ZONES = (0, 1, 5, 10, 15, 20, 30, 40, 50, 60, 80, 100, 150, 200)  # mm: RAPID's predefined zonedata zNN
EXT = "[9E9,9E9,9E9,9E9,9E9,9E9]"


num = number  # every digit of the double (the controller stores a num in 32 bits: docs/export.md)
ident = partial(identifier, length=32)  # RAPID names: at most 32 characters


def quaternion(R) -> list[float]:
    """[q1, q2, q3, q4] = [w, x, y, z] of a rotation matrix, w ≥ 0 (RAPID's orient)."""
    R = np.asarray(R, dtype=float)
    t = np.trace(R)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k]) * 2
        v = [0.0, 0.0, 0.0]
        v[i] = 0.25 * s
        v[j] = (R[j, i] + R[i, j]) / s
        v[k] = (R[k, i] + R[i, k]) / s
        q = [(R[k, j] - R[j, k]) / s] + v
    u = np.array(q)
    u = u / np.linalg.norm(u)
    return list(-u if u[0] < 0 else u)


def zone(r: float, declared: dict) -> str:
    """``fine``, a predefined ``zNN`` or a declared zonedata (the predefined pattern scaled to the radius)."""
    mm = r * 1e3
    if mm <= 0:
        return "fine"
    for z in ZONES:
        if abs(mm - z) < 1e-6:
            return f"z{z}"
    name = "zcp_" + format(mm, ".3f").rstrip("0").rstrip(".").replace(".", "_")
    declared[name] = (f"CONST zonedata {name} := [FALSE,{num(mm)},{num(1.5 * mm)},{num(1.5 * mm)},"
                      f"{num(0.15 * mm)},{num(1.5 * mm)},{num(0.15 * mm)}];")
    return name


def _joints(q, kinds) -> str:
    vals = [math.degrees(v) if k == "R" else v * 1e3 for v, k in zip(q, kinds)]
    vals = (vals + [9e9] * 6)[:6]
    return "[[" + ",".join("9E9" if v == 9e9 else num(v) for v in vals) + "]," + EXT + "]"


def _robtarget(p: RobotPlan, H, q) -> str:
    """A robtarget: the pose ``H`` (4, 4, base frame) in mm and a quaternion, the confdata of joints ``q``."""
    assert p.chain is not None  # a plan of export_plans has its chain (the confdata's arm)
    cf = abb_confdata(p.chain, q)
    xyz = ",".join(num(v * 1e3) for v in H[:3, 3])
    return f"[[{xyz}],[{','.join(num(v) for v in quaternion(H[:3, :3]))}],[{','.join(map(str, cf))}],{EXT}]"


def rapid(p: RobotPlan, cell_name: str = "") -> tuple[str, list]:
    """(module text, lint findings) of robot plan ``p``."""
    mod = f"cellplan_{ident(p.name)}"[:32]
    tool = p.tool
    tq = quaternion(tool[:3, :3])
    decl = [f"  PERS tooldata tcp_cp := [TRUE,[[{','.join(num(v * 1e3) for v in tool[:3, 3])}],"
            f"[{','.join(num(v) for v in tq)}]],[{num(max(p.payload, 0.001))},"
            f"[{','.join(num(c * 1e3) for c in p.cog)}],[1,0,0,0],0,0,0]];",
            f"  CONST jointtarget jstart := {_joints(p.start, p.kinds)};"]
    zones: dict = {}
    body = []
    for k, m in enumerate(p.moves, 1):
        if m.kind == "ptp":
            decl.append(f"  CONST jointtarget j{k} := {_joints(m.q, p.kinds)};")
            body.append(f"      MoveAbsJ j{k}, v1000\\T:={num(m.duration)}, {zone(m.blend, zones)}, tcp_cp;  ! {m.label}")
        elif m.kind == "linear":
            decl.append(f"  CONST robtarget p{k} := {_robtarget(p, m.pose, m.q)};")
            body.append(f"      MoveL p{k}, v1000\\T:={num(m.duration)}, {zone(m.blend, zones)}, tcp_cp;  ! {m.label}")
        elif m.kind == "circular":  # the circle point's confdata: the end's (the controller does not use it)
            decl.append(f"  CONST robtarget c{k} := {_robtarget(p, m.via, m.q)};")
            decl.append(f"  CONST robtarget p{k} := {_robtarget(p, m.pose, m.q)};")
            body.append(f"      MoveC c{k}, p{k}, v1000\\T:={num(m.duration)}, {zone(m.blend, zones)}, tcp_cp;  "
                        f"! {m.label}")
        elif m.kind in ("grip", "release"):
            body.append(f"      SetDO cp_do{m.port}, {1 if m.value else 0};  ! {m.label}")
            if m.load is not None:  # the part's load on top of the tool's (GripLoad: the part alone)
                held = m.load[0] - p.payload
                if held > 1e-9:
                    c = (np.asarray(m.load[1]) * m.load[0] - np.asarray(p.cog) * p.payload) / held  # flange frame
                    c = (np.linalg.inv(p.tool) @ np.append(c, 1.0))[:3]  # a payload's cog is in the tool frame
                    name = f"ld_{k}"
                    decl.append(f"  PERS loaddata {name} := [{num(held)},[{','.join(num(v * 1e3) for v in c)}],"
                                "[1,0,0,0],0,0,0];")
                    body.append(f"      GripLoad {name};")
                else:
                    body.append("      GripLoad load0;")
            if m.duration > 0:
                body.append(f"      WaitTime {num(m.duration)};")
        elif m.kind == "dwell":
            body.append(f"      WaitTime {num(m.duration)};  ! {m.label}")
        elif m.kind == "wait":
            body.append(f"      WaitDI cp_di{m.port}, 1;  ! {m.signal}")
        elif m.kind == "set":
            body.append(f"      SetDO cp_do{m.port}, 1;  ! {m.signal}")
    head = [f"MODULE {mod}",
            f"  ! cellplan export: robot {p.name} ({p.model or 'no model'}) of cell {cell_name or '-'}",
            f"  ! one loop = simulated unit(s) {', '.join(map(str, p.units))}, {p.loop_time:.3f} s simulated",
            "  ! targets in the robot's base frame (wobj0), mm, degrees, quaternions [w, x, y, z]",
            "  ! inputs: " + (", ".join(f"cp_di{v} = {k}" for k, v in p.inputs.items()) or "none"),
            "  ! outputs: " + (", ".join(f"cp_do{v} = {k}" for k, v in p.outputs.items()) or "none")]
    text = "\n".join(head + decl + ["  " + z for z in zones.values()] +
                     ["  PROC main()", "    ConfJ\\On;", "    ConfL\\On;", "    MoveAbsJ jstart, v500, fine, tcp_cp;",
                      "    WHILE TRUE DO"] + body + ["    ENDWHILE", "  ENDPROC", "ENDMODULE", ""])
    return text, common(p) + abb_zones(p)
