"""The neutral motion plan of a cell run (docs/export.md, docs/json.md "export --format plan"): per robot its
start joints, tool, base and one loop of its cycle as moves, waits and signals, each with the simulated
times. Every vendor program is a pure translation of it; nothing here re-plans a move.

SI inside: joints in rad / m, poses (4, 4) in m in the robot's base frame, times in s.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import Finding, Severity
from ..kinematics import chain as K
from ..sim.motions import MOTIONS

GRIPPER_OUTPUT = 0  # the digital output a grip sets and a release clears (the default io table, docs/export.md)
FIRST_OUTPUT = 1  # the first output of the other signals the program sets
FIRST_INPUT = 0  # the first input the program waits on


@dataclass(frozen=True)
class PlanMove:
    """One instruction of the exported loop: a move (a motion of sim.motions.MOTIONS: ptp | linear | circular), a
    grip or release (a digital output), a dwell, a wait (a digital input) or a set (a digital output)."""

    kind: str  # ptp | linear | circular | grip | release | dwell | wait | set
    label: str  # the simulation's step label
    task: str | None  # its task (None: the robot's program)
    unit: int  # the simulated unit it comes from
    at: tuple = ()  # the key path of the cell line that made it (model.steps.Instruction.at)
    q0: np.ndarray | None = None  # joints at the start of a move (rad / m)
    q: np.ndarray | None = None  # joints at its end (the PTP target; the linear move's end configuration)
    pose: np.ndarray | None = None  # (4, 4) TCP at the end, in the robot's base frame (m)
    via: np.ndarray | None = None  # circular: (4, 4) TCP where the arc passes its through point (base frame, m)
    duration: float = 0.0  # s, as simulated (a move's own time, without the wait before it)
    start: float = 0.0  # s: when the simulation started it (the first loop)
    end: float = 0.0
    lead: int | None = None  # PTP: the joint with the largest change (UR's leading axis)
    accel: float | None = None  # PTP: the leading joint's acceleration (rad/s², m/s²); linear, circular: the TCP's
    speed: float | None = None  # PTP: the leading joint's peak speed; linear, circular: the TCP's cruise speed
    trapezoid: bool = True  # the move is one trapezoid (a, v give its time); False: a jerk-limited move
    blend: float = 0.0  # m: the fly-by radius the simulation blended this move's end with (0: a fine point)
    signal: str | None = None  # wait / set / grip / release: the signal's name
    port: int | None = None  # its digital input or output number
    value: bool = True  # the output's value (a release clears the gripper output)
    branch: str = ""  # the analytic IK branch of ``q`` ("" for numeric IK)
    blend_axis: float = 0.0  # PTP with a blend: the leading joint's change left when the TCP enters the blend sphere
    load: tuple | None = None  # grip / release: (kg, (3,) m centre of gravity in the flange frame) carried after it
    simulated: float | None = None  # s: the simulated duration when the export's differs (a zone's re-timing)


@dataclass(frozen=True)
class RobotPlan:
    """What one robot runs: its start joints, then ``moves`` in a loop (one or more units of its cycle)."""

    name: str
    model: str
    kinds: tuple  # joint kinds, "R" | "T"
    base_world: np.ndarray  # (4, 4) the robot's base in the world (m)
    tool: np.ndarray  # (4, 4) the TCP in the flange frame (m)
    payload: float  # kg: the gripper's own mass (the held part is added by the grip: docs/export.md)
    cog: tuple  # (3,) m: the tool's centre of gravity in the flange frame
    start: np.ndarray  # joints the loop starts from (home, or the first target)
    moves: tuple  # PlanMove ...
    units: tuple  # the simulated units the loop holds
    inputs: dict = field(default_factory=dict)  # signal -> input number
    outputs: dict = field(default_factory=dict)  # signal -> output number
    loop_time: float = 0.0  # s: the simulated span of the loop's units (first start to last end)
    # export_plans gives the three below; a plan made by hand (the lints' tests) may go without
    chain: K.Chain | None = None  # the flange chain: the controllers' configuration data
    vmax: np.ndarray | None = None  # (n,) the joint speed limits the simulation used (rad/s, m/s)
    amax: np.ndarray | None = None  # (n,) its joint acceleration limits


def _units_of(steps) -> dict[int, list]:
    out: dict[int, list] = {}
    for s in steps:
        out.setdefault(s.unit, []).append(s)
    return out


def _signature(steps) -> tuple:
    """What the program of a unit does, to find where the units repeat (joint targets to 1e-9 rad)."""
    return tuple((s.kind, s.step, None if s.move is None else tuple(np.round(s.move.q1, 9))) for s in steps)


def repeats(steps, loop) -> bool:
    """Whether the simulated units are seen to repeat: the loop :func:`loop_units` gave (``loop``) is shorter than
    the units after the first."""
    later = len(_units_of(steps)) - 1
    return later > 1 and len(loop) < later


def loop_units(steps) -> list[int]:
    """The units one loop of the program holds: from unit 1 (the first that starts where the one before ended, as
    every later loop does; unit 0 starts from home), p of them with p the smallest period of the units' moves
    (unit u + p does what unit u does); unit 0 alone when only it was simulated, every later unit when they never
    repeat."""
    by = _units_of(steps)
    units = sorted(by)[1:] or sorted(by)
    sig = [_signature(by[u]) for u in units]
    n = len(units)
    for p in range(1, n):
        if all(sig[i] == sig[i + p] for i in range(n - p)):
            return units[:p]
    return units


def _signal_port(table: dict, name: str, first: int, given: dict | None = None) -> int:
    """The number of signal ``name``: the cell's `io:` one, else the next number from ``first`` that neither the
    table nor `io:` uses."""
    given = given or {}
    if name not in table:
        if name in given:
            table[name] = int(given[name])
        else:
            used = set(table.values()) | set(given.values())
            n = first
            while n in used:
                n += 1
            table[name] = n
    return table[name]


def rotvec(R) -> np.ndarray:
    """The rotation vector (3,) of a rotation matrix (axis times angle, rad; UR's pose orientation). The angle is
    atan2(|w|/2, (tr R - 1)/2), exact to rounding at every angle (acos of the trace loses half the digits near a half
    turn: 1.5e-8 rad); near a half turn the axis comes from the symmetric part, its sign from w."""
    R = np.asarray(R, dtype=float)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = 0.5 * float(np.linalg.norm(w)), (float(np.trace(R)) - 1.0) / 2.0
    ang = math.atan2(s, c)
    if ang < 1e-12:
        return np.zeros(3)
    if c < -0.5:  # past 120°: the axis from the symmetric part (w is small near a half turn)
        B = (R + R.T) / 2.0 - c * np.eye(3)  # (1 - c) a aᵀ
        k = int(np.argmax(np.diag(B)))
        axis = B[:, k] / math.sqrt(max(B[k, k], 1e-300))
        if float(np.dot(w, axis)) < 0:
            axis = -axis
        return axis / np.linalg.norm(axis) * ang
    return w / (2.0 * s) * ang


def _ptp_parameters(mv):
    """(lead, a, v, trapezoid) of a PTP move: the leading joint (largest change) and the acceleration and peak
    speed its trapezoid has in the simulation. UR's rule (the leading axis on a trapezoid of a and v, the others
    scaled to its time) then gives the simulated duration: dq = a·tc·(T − tc) and v = a·tc, so
    dq/v + v/a = T."""
    dq = np.abs(np.asarray(mv.q1, float) - np.asarray(mv.q0, float))
    lead = int(np.argmax(dq)) if len(dq) else 0
    p = getattr(mv, "profile", None)
    if p is None or not hasattr(p, "tc") or mv.duration <= 0:
        return lead, None, None, False
    a = float(p.accel[lead])
    return lead, a, a * float(p.tc[lead]), True


def _linear_parameters(mv):
    path = getattr(mv, "path", None)
    if path is None or mv.duration <= 0:
        return None, None, False
    T, tc = path._times() if hasattr(path, "_times") else (mv.duration, 0.0)
    return float(path.a), float(path.a * tc), abs(T - mv.duration) < 1e-9


def robot_plan(run, robot: str) -> RobotPlan:
    """The :class:`RobotPlan` of ``robot`` in the cell run ``run`` (run.cell.CellRun): the steps it simulated,
    unit 0 onwards until they repeat."""
    from ..model.steps import robot_instructions

    cell, res = run.cell, run.sim
    b = res.builders[robot]
    r = next(x for x in cell.robots if x.name == robot)
    steps = res.programs.get(robot, [])
    instr = robot_instructions(cell, r)
    units = loop_units(steps)
    entry_of = {id(e.of): e for e in res.entries if e.lane == robot and e.kind != "wait" and e.of is not None}
    base_inv = np.linalg.inv(b.kin.base)
    inputs: dict = {}
    outputs: dict = {}
    io = next((t for t in cell.io if t.robot == robot), None)
    given_in, given_out = (dict(io.inputs), dict(io.outputs)) if io is not None else ({}, {})
    gname = r.tool.gripper
    if gname:
        outputs[gname] = int(given_out.get(gname, GRIPPER_OUTPUT))
    from ..kinematics.robot import tool_matrix
    from ..model.checks_programs import part_mass

    tool = tool_matrix(r, cell)
    g = next((g for g in cell.grippers if g.name == gname), None) if gname else None
    mass = float(g.mass) if g is not None else 0.0
    cog = tuple(float(c) / 2.0 for c in tool[:3, 3])  # stated by no cell key: half way to the TCP (docs/export.md)
    moves = []
    by = _units_of(steps)
    for u in units:
        for i, s in enumerate(by[u]):
            x = instr[i] if i < len(instr) else None
            e = entry_of.get(id(s))  # the timeline entry of this very step
            t0, t1 = (e.start, e.end) if e is not None else (0.0, s.duration)
            at = x.at if x is not None else ()
            gate = s.gate
            if gate is not None:  # a wait for a part, a free place or a signal: a digital input before the step
                name = gate.name if gate.kind == "signal" else f"{gate.kind}:{gate.name}"
                moves.append(PlanMove("wait", s.step, s.task, u, at, signal=name,
                                      port=_signal_port(inputs, name, FIRST_INPUT, given_in), start=t0, end=t0))
            common = dict(label=s.step, task=s.task, unit=u, at=at, duration=float(s.duration), start=t0, end=t1)
            if s.move is not None:
                mv = s.move
                q1 = np.asarray(mv.q1, float)
                pose = base_inv @ b.tcp_at(q1)
                blend = float(x.blend) if (x is not None and s.overlap > 0) else 0.0
                # a move re-timed for a reduced-speed zone (sim.retime.RetimedMove): no controller slows only the
                # stretch inside the zone, so the whole move runs at the lowest rate its caps ask for (its speeds
                # at most the certified ones everywhere; longer than simulated: docs/export.md)
                cap, base_mv = getattr(mv, "cap", None), getattr(mv, "base", None)
                rate = min(1.0, max(float(cap.lowest), 1e-6)) if cap is not None and base_mv is not None else 1.0
                src = base_mv if rate < 1.0 and base_mv is not None else mv  # (rate < 1: a base move)
                if rate < 1.0:
                    common["duration"] = float(src.duration) / rate
                    common["simulated"] = float(s.duration)
                if MOTIONS[s.kind].cartesian:  # linear, circular: the TCP's trapezoid along its path
                    a, v, trap = _linear_parameters(src)
                    if rate < 1.0 and trap:
                        a, v = a * rate * rate, v * rate
                    via = getattr(base_mv if base_mv is not None else mv, "via_pose", None)
                    moves.append(PlanMove(s.kind, q0=np.asarray(mv.q0, float), q=q1, pose=pose, accel=a, speed=v,
                                          trapezoid=trap, blend=blend, branch=b._branch_of(q1), via=via, **common))
                else:
                    lead, a, v, trap = _ptp_parameters(src)
                    if rate < 1.0 and trap:
                        a, v = a * rate * rate, v * rate
                    left = 0.0
                    if blend > 0:  # the leading joint's way left when the TCP enters the blend sphere (KRL's C_PTP)
                        ts = b.sphere_time(mv, blend, True)
                        left = abs(float(q1[lead] - mv.position(mv.duration - ts)[lead]))
                    moves.append(PlanMove("ptp", q0=np.asarray(mv.q0, float), q=q1, pose=pose, lead=lead, accel=a,
                                          speed=v, trapezoid=trap, blend=blend, branch=b._branch_of(q1),
                                          blend_axis=left, **common))
            elif s.kind in ("grip", "release"):
                held = (part_mass(cell, s.part) or 0.0) if s.kind == "grip" and s.part else 0.0
                moves.append(PlanMove(s.kind, signal=gname, port=outputs.get(gname, GRIPPER_OUTPUT),
                                      value=s.kind == "grip",
                                      load=_load(mass, cog, held, tool), **common))
            elif s.duration > 0:
                moves.append(PlanMove("dwell", **common))
            done = s.done
            if done is not None and (done.kind == "signal" or s.kind not in ("grip", "release")):
                name = done.name if done.kind == "signal" else f"{done.kind}_done:{done.name}"
                moves.append(PlanMove("set", s.step, s.task, u, at, signal=name,
                                      port=_signal_port(outputs, name, FIRST_OUTPUT, given_out), start=t1,
                                      end=t1))
    start = next((m.q0 for m in moves if m.q0 is not None), b.home if b.home is not None else np.zeros(b.chain.dof))
    unit_span = [(a, z) for (uu, a, z) in res.unit_times if uu in units]
    span = [m for m in moves if m.kind not in ("wait", "set")]
    loop_time = (span[-1].end - span[0].start) if span else 0.0
    del unit_span
    return RobotPlan(robot, str(r.model or ""), tuple(b.chain.kinds), b.kin.base, tool, mass, cog,
                     np.asarray(start, float), tuple(moves), tuple(units), inputs, outputs, float(loop_time),
                     b.kin.chain, np.asarray(b.lim.velocity, float), np.asarray(b.lim.acceleration, float))


def _load(mass: float, cog, held: float, tool) -> tuple:
    """(kg, centre of gravity (3,) m in the flange frame) of the tool with a held part of ``held`` kg at the TCP."""
    total = mass + held
    if total <= 0:
        return 0.0, tuple(float(c) for c in cog)
    c = (mass * np.asarray(cog, float) + held * np.asarray(tool[:3, 3], float)) / total
    return float(total), tuple(float(x) for x in c)


def export_plans(run, robot: str | None = None) -> tuple[list[RobotPlan], list[Finding]]:
    """Every moving robot's :class:`RobotPlan` (or only ``robot``'s)."""
    names = [n for n in run.sim.programs if robot is None or n == robot]
    plans = [robot_plan(run, n) for n in names]
    findings = [Finding(Severity.WARNING, "CP502", f"robot `{p.name}`: its {len(p.units) + 1} simulated units never "
                        f"repeat, so the exported loop replays units {p.units[0]}-{p.units[-1]} and starts over, "
                        "which the cell does not do (a pallet pattern longer than the units simulated, or joints "
                        "that wind a little each unit)",
                        hint="simulate units enough for one whole period (`--units`), or see docs/export.md on "
                        "where the loop starts over", robot=p.name)
                for p in plans if p.units and not repeats(run.sim.programs.get(p.name, []), p.units)]
    return plans, findings


def number(x: float, noise: float = 1e-9) -> str:
    """A number as a controller file writes it: every digit of the double (a round trip gives it back exactly),
    noise below ``noise`` written as 0."""
    x = float(x)
    return "0" if abs(x) < noise else repr(x)


def identifier(name: str, length: int | None = None) -> str:
    """A controller identifier from a robot name: letters, digits and `_`, a letter first, at most ``length``."""
    s = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return (s if s[:1].isalpha() else f"r_{s}")[:length]


def _num(x, nd=9):
    return None if x is None else round(float(x), nd)


def plan_json(plans: list[RobotPlan], cell_name: str = "") -> dict:
    """The neutral plan as JSON (docs/json.md, "export --format plan"): mm, degrees, s."""

    def joints(q, kinds):
        return None if q is None else [_num(math.degrees(v) if k == "R" else v * 1e3) for v, k in zip(q, kinds)]

    def cart(H):
        if H is None:
            return None
        return {"xyz_mm": [_num(v * 1e3) for v in H[:3, 3]], "rotvec_deg": [_num(math.degrees(v)) for v in rotvec(H[:3, :3])]}

    from .config import arm_flags

    def arm(chain, q):
        f = arm_flags(chain, q) if chain is not None else None
        return None if f is None else {"wrist_behind_axis_1": bool(f[0]), "wrist_behind_lower_arm": bool(f[1]),
                                       "axis_5_negative": bool(f[2])}

    out = []
    for p in plans:
        rows = []
        for m in p.moves:
            row = {"kind": m.kind, "label": m.label, "task": m.task, "unit": m.unit,
                   "start_s": _num(m.start), "end_s": _num(m.end), "duration_s": _num(m.duration)}
            if m.kind in MOTIONS:
                lin = MOTIONS[m.kind].cartesian
                row.update({"joints": joints(m.q, p.kinds), "start_joints": joints(m.q0, p.kinds),
                            "tcp_base": cart(m.pose), "configuration": m.branch or None,
                            "arm_configuration": arm(p.chain, m.q),
                            "leading_joint": None if lin else m.lead + 1,
                            "speed": _num(None if m.speed is None else m.speed * (1e3 if lin or p.kinds[m.lead] == "T"
                                                                                  else 180 / math.pi)),
                            "acceleration": _num(None if m.accel is None else m.accel * (1e3 if lin or p.kinds[m.lead] == "T"
                                                                                         else 180 / math.pi)),
                            "speed_unit": "mm/s" if lin or p.kinds[m.lead] == "T" else "deg/s",
                            "one_trapezoid": m.trapezoid, "blend_mm": _num(m.blend * 1e3),
                            "simulated_s": _num(m.simulated)})
                if m.via is not None:
                    row["through_tcp_base"] = cart(m.via)
            if m.signal is not None:
                row.update({"signal": m.signal, "port": m.port, "value": m.value})
            if m.load is not None:
                row.update({"load_kg": _num(m.load[0]), "load_cog_mm": [_num(c * 1e3) for c in m.load[1]]})
            rows.append(row)
        out.append({"robot": p.name, "model": p.model, "joint_kinds": list(p.kinds),
                    "start_joints": joints(p.start, p.kinds), "loop_units": list(p.units), "loop_time_s": _num(p.loop_time),
                    "base_world": cart(p.base_world), "tool_flange": cart(p.tool), "payload_kg": _num(p.payload),
                    "cog_mm": [_num(c * 1e3) for c in p.cog], "inputs": dict(p.inputs), "outputs": dict(p.outputs),
                    "moves": rows})
    return {"cell": cell_name, "units": {"length": "mm", "angle": "deg", "time": "s"}, "robots": out}
