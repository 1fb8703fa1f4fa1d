"""KRL (KUKA) of a :class:`export.plan.RobotPlan` (docs/export.md): a pure translation.

PTP moves are ``PTP {A1 … A6}`` (degrees, the template's axis convention, which for the KR templates is
KUKA's) under ``$VEL_AXIS`` and ``$ACC_AXIS`` percentages of the joint limits the simulation used, so that the
leading axis runs the simulated trapezoid; linear moves ``LIN {X, Y, Z, A, B, C, S, T}`` in the robot's base
frame (``$BASE = $NULLFRAME``: mm, Euler ZYX degrees, the Status and Turn of the simulated joints) under
``$VEL.CP`` (m/s) and ``$ACC.CP`` (m/s²); circular moves ``CIRC {aux}, {end}`` under the same (the auxiliary
point: the arc's point at the through frame, whose orientation KUKA's CIRC does not use). A fine point has no approximation; a blend is ``C_DIS`` with
``$APO.CDIS`` (mm) on a LIN, ``C_PTP`` with ``$APO.CPTP`` (% of ``$APO_DIS_PTP``, taken as 90°) on a PTP.
Grips, releases, waits and station signals are ``$OUT``/``$IN`` (KRL counts them from 1).
"""

from __future__ import annotations

import math
from functools import partial

from .. import transforms as tf
from .config import kuka_status_turn
from .lints import common
from ..sim.motions import MOTIONS
from .plan import RobotPlan, identifier, number

APO_DIS_PTP = math.radians(90.0)  # KUKA's machine datum the C_PTP percentage is of (the usual 90°: docs/export.md)


num = number
ident = partial(identifier, length=24)  # KRL names: at most 24 characters


def _axes(q, kinds) -> str:
    vals = [math.degrees(v) if k == "R" else v * 1e3 for v, k in zip(q, kinds)]
    return "{" + ", ".join(f"A{i + 1} {num(v)}" for i, v in enumerate(vals)) + "}"


def frame(H) -> list[float]:
    """X, Y, Z (mm), A, B, C (deg: Euler ZYX, R = Rz(A)·Ry(B)·Rx(C)) of a pose (4, 4) in m."""
    roll, pitch, yaw = tf.matrix_to_rpy(H[:3, :3])
    return [H[0, 3] * 1e3, H[1, 3] * 1e3, H[2, 3] * 1e3, math.degrees(yaw), math.degrees(pitch), math.degrees(roll)]


def _frame_text(H) -> str:
    return "{" + ", ".join(f"{k} {num(v)}" for k, v in zip("XYZABC", frame(H))) + "}"


def krl(p: RobotPlan, cell_name: str = "") -> tuple[str, list]:
    """(program text, lint findings) of robot plan ``p``."""
    name = f"cp_{ident(p.name)}"
    n = len(p.kinds)
    vmax, amax = p.vmax, p.amax
    assert vmax is not None and amax is not None  # a plan of export_plans has them ($VEL_AXIS in % of them)
    lines = [f"DEF {name}()",
             f"  ; cellplan export: robot {p.name} ({p.model or 'no model'}) of cell {cell_name or '-'}",
             f"  ; one loop = simulated unit(s) {', '.join(map(str, p.units))}, {p.loop_time:.3f} s simulated",
             "  ; axes in degrees; LIN targets in the robot's base frame, mm and Euler ZYX degrees",
             "  ; $VEL_AXIS / $ACC_AXIS in % of the joint limits the simulation used (" +
             ", ".join(f"A{i + 1} {num(math.degrees(v))}/{num(math.degrees(a))}"
                       for i, (v, a) in enumerate(zip(vmax, amax))) + " deg/s, deg/s^2)",
             "  ; inputs: " + (", ".join(f"$IN[{v + 1}] = {k}" for k, v in p.inputs.items()) or "none"),
             "  ; outputs: " + (", ".join(f"$OUT[{v + 1}] = {k}" for k, v in p.outputs.items()) or "none"),
             "  $BASE = $NULLFRAME",
             f"  $TOOL = {_frame_text(p.tool)}",
             f"  $LOAD.M = {num(p.payload)}",
             "  $LOAD.CF = {" + ", ".join(f"{k} {num(c * 1e3)}" for k, c in zip("XYZ", p.cog)) + "}",
             f"  PTP {_axes(p.start, p.kinds)}",
             "  LOOP"]
    for m in p.moves:
        if m.kind == "ptp":
            if m.trapezoid and m.speed and m.accel:
                vp = 100.0 * m.speed / vmax[m.lead]
                ap = 100.0 * m.accel / amax[m.lead]
                for i in range(n):
                    lines.append(f"    $VEL_AXIS[{i + 1}] = {num(vp if i == m.lead else 100.0)}")
                lines += [f"    $ACC_AXIS[{i + 1}] = {num(ap if i == m.lead else 100.0)}" for i in range(n)]
            else:
                lines.append(f"    ; {m.label}: re-timed or jerk-limited, {num(m.duration)} s simulated (no KRL time)")
            apo = ""
            if m.blend > 0:
                lines.append(f"    $APO.CPTP = {num(min(100.0, 100.0 * m.blend_axis / APO_DIS_PTP))}")
                apo = " C_PTP"
            lines.append(f"    PTP {_axes(m.q, p.kinds)}{apo} ; {m.label}")
        elif m.kind in ("linear", "circular"):
            assert p.chain is not None  # a plan of export_plans has its chain (Status and Turn)
            s, t = kuka_status_turn(p.chain, m.q)
            fr = frame(m.pose)
            lines += [f"    $VEL.CP = {num(m.speed if m.speed else 0.0)}", f"    $ACC.CP = {num(m.accel if m.accel else 0.0)}"]
            apo = ""
            if m.blend > 0:
                lines.append(f"    $APO.CDIS = {num(m.blend * 1e3)}")
                apo = " C_DIS"
            aux = "" if m.kind == "linear" else _frame_text(m.via) + ", "
            lines.append(f"    {'LIN' if m.kind == 'linear' else 'CIRC'} {aux}{{" +
                         ", ".join(f"{k} {num(v)}" for k, v in zip("XYZABC", fr)) + f", S {s}, T {t}}}{apo} ; {m.label}")
        elif m.kind in ("grip", "release"):
            lines.append(f"    $OUT[{m.port + 1}] = {'TRUE' if m.value else 'FALSE'} ; {m.label}")
            if m.load is not None:
                lines += [f"    $LOAD.M = {num(m.load[0])}",
                          "    $LOAD.CF = {" + ", ".join(f"{k} {num(c * 1e3)}" for k, c in zip("XYZ", m.load[1])) + "}"]
            if m.duration > 0:
                lines.append(f"    WAIT SEC {num(m.duration)}")
        elif m.kind == "dwell":
            lines.append(f"    WAIT SEC {num(m.duration)} ; {m.label}")
        elif m.kind == "wait":
            lines.append(f"    WAIT FOR $IN[{m.port + 1}] ; {m.signal}")
        elif m.kind == "set":
            lines.append(f"    $OUT[{m.port + 1}] = TRUE ; {m.signal}")
    lines += ["  ENDLOOP", "END", ""]
    return "\n".join(lines), common(p) + advance_stops(p)


def advance_stops(p: RobotPlan) -> list:
    """KUKA: an output right after an approximated move. KRL sets ``$OUT`` when the advance run reaches it (before
    the robot is at the point), so a station told "done" there may start while the robot is still on its way."""
    from .lints import finding

    out = []
    ms = p.moves
    for i, m in enumerate(ms[:-1]):
        if m.kind in MOTIONS and m.blend > 0 and ms[i + 1].kind == "set":
            out.append(finding(p, m, f"approximated ({m.blend * 1e3:g} mm) into an output ({ms[i + 1].signal}): KRL sets "
                                "$OUT in the advance run, before the robot reaches the point; give it a "
                                "TRIGGER WHEN DISTANCE=1 DELAY=0 DO $OUT[...]=TRUE on the robot"))
    return out
