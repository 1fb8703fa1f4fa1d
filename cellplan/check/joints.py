"""Per-joint lists of a cell (``home``, program moves to ``joints``, ``control.kp``/``kd``) against the robot's
joints: one value per joint, each a finite value of its joint's dimension within the joint's limits; joint values
that look like radians in a degree file; the number of joints a robot may have (:data:`MAX_JOINTS`).

Runs from :func:`cellplan.check.checked` (cellplan.load.load_checked) on a cell without errors: a URDF robot's joints need its chain
built (the kinematics); templates and vector/DH robots give them from the model alone (no numpy at validate).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import Severity
from ..model import schema as S

E, W = Severity.ERROR, Severity.WARNING

MAX_JOINTS = 16  # independent joints of one robot (docs/limits.md): arms, tracks and gantries have fewer
MAX_TURNS = 10  # a revolute joint value beyond ±10 turns (3600°) is a unit slip or a broken value
MAX_TRAVEL = 1000.0  # m: a translational joint value beyond this, like any length in a cell file (types.MAX_LENGTH)


@dataclass(frozen=True)
class Joints:
    """The independent joints of a robot: 'R'/'T', limits (rad / m, ±inf when unlimited), names."""

    kinds: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    names: tuple[str, ...]


def robot_joints(cell: S.Cell, robot: S.Robot) -> Joints | None:
    """The joints of ``robot`` (None when its kinematics cannot be built: reported elsewhere)."""
    kin = robot.kinematics
    if kin is None:
        return None
    rows = kin.vector.joints if kin.vector is not None else kin.dh.joints if kin.dh is not None else None
    if rows is not None:
        # `limits` are SI floats once validated (JointBase._limits_si), though typed as written (a raw quantity)
        lim = [j.limits or (-math.inf, math.inf) for j in rows]
        return Joints(tuple(j.type for j in rows), tuple(float(a) for a, _ in lim), tuple(float(b) for _, b in lim),
                      tuple(j.name or f"j{k + 1}" for k, j in enumerate(rows)))
    from ..errors import CellplanError
    from ..kinematics.robot import robot_kinematics

    try:
        ch = robot_kinematics(robot, cell).chain
    except (CellplanError, ValueError, OSError):
        return None
    return Joints(tuple(ch.kinds), tuple(float(v) for v in ch.lower), tuple(float(v) for v in ch.upper),
                  tuple(ch.names))  # the independent joints' (a mimic joint follows its master)


def joint_kinds(cell: S.Cell, robot: S.Robot) -> tuple[str, ...] | None:
    """'R'/'T' per joint of ``robot`` (None when its kinematics cannot be built: reported elsewhere)."""
    js = robot_joints(cell, robot)
    return None if js is None else js.kinds


def _joints_loc(robot: S.Robot, i: int) -> tuple:
    kin = robot.kinematics
    if kin is None:  # (no joints are checked then)
        return ("robots", i, "kinematics")
    which = "vector" if kin.vector is not None else "dh" if kin.dh is not None else "urdf"
    return ("robots", i, "kinematics", which) + (("joints",) if which != "urdf" else ("tip_link",))


def check_joint_lists(cell: S.Cell, rep) -> None:
    """CP010 for a robot of more than :data:`MAX_JOINTS` joints, a per-joint list whose length is not the robot's
    joint count, and a `home` or program `joints` value that is not a finite value of its joint's dimension, is
    absurd (beyond ±10 turns, beyond 1 km) or lies outside the joint's limits; CP133 for joint values that are all
    within ±2π in a degree file (radians written where degrees are read)."""
    from .. import units as U

    u = cell.cell.units
    d = U.defaults_for(u.length, u.angle)
    for i, r in enumerate(cell.robots):
        lists: list[tuple[tuple, str, tuple]] = []  # (data path, what it is, the values)
        if r.home is not None:
            lists.append((("robots", i, "home"), "`home`", r.home))
        for k, ins in enumerate(r.program):
            if ins.move is not None and ins.move.joints is not None:
                lists.append((("robots", i, "program", k, "move", "joints"), f"program line {k + 1}'s `joints`",
                              ins.move.joints))
        gains = [(("robots", i, "control", g), f"`control.{g}`", getattr(r.control, g)) for g in ("kp", "kd")
                 if getattr(r.control, g) is not None]
        js = robot_joints(cell, r)
        if js is None:
            continue
        n = len(js.kinds)
        if n > MAX_JOINTS:
            rep.add(E, "CP010", f"robot `{r.name}` has {n} independent joints; cellplan takes at most {MAX_JOINTS} "
                    "(docs/limits.md)", _joints_loc(r, i),
                    f"model at most {MAX_JOINTS} joints (fix the others, or give the robot's chain only)")
            continue
        for loc, what, vals in lists + gains:
            if len(vals) != n:
                rep.add(E, "CP010", f"robot `{r.name}` has {n} joints; {what} gives {len(vals)} value"
                        f"{'' if len(vals) == 1 else 's'}", loc,
                        f"give one value per joint, {n} in all (deg for R joints, mm for T joints)")
        sound = [(loc, what, vals) for loc, what, vals in lists if len(vals) == n and _values(r, js, loc, what, vals,
                                                                                                d, rep)]
        if u.angle != "deg":
            continue
        for loc, what, vals in sound:
            rev = [v for v, k in zip(vals, js.kinds) if k == "R" and isinstance(v, (int, float))]
            if len(rev) >= 2 and all(abs(v) <= 2 * math.pi + 1e-6 for v in rev) \
                    and any(abs(v) > 0.5 and abs(v - round(v)) > 1e-6 for v in rev):
                rep.add(W, "CP133", f"robot `{r.name}`: {what} {list(rev)} are all within ±2π and not whole: "
                        "radians in a degree file?", loc,
                        "write degrees (e.g. 90 for 1.571), or give units ('1.571 rad') or set cell.units.angle: rad")


def _values(r: S.Robot, js: Joints, loc: tuple, what: str, vals, d: dict, rep) -> bool:
    """CP010 for each value of one joint list that is not a finite value of its joint's dimension, is absurd or is
    outside the joint's limits; True when every value is sound."""
    from .. import units as U

    ok = True
    for j, (v, kind) in enumerate(zip(vals, js.kinds)):
        rot = kind == "R"
        unit = d["angle"] if rot else d["length"]
        k = U.UNITS[unit][1]
        who = f"robot `{r.name}`: {what}, joint {j + 1} (`{js.names[j]}`)"
        try:
            q = U.parse_quantity(v, "angle" if rot else "length", d)
        except U.UnitError as exc:
            ok = False
            rep.add(E, "CP010", f"{who}: {exc}", loc + (j,),
                    f"write a finite {'angle' if rot else 'length'}: a number in {unit} or one with its unit, e.g. "
                    + ("'90 deg' or '1.571 rad'" if rot else "'250 mm' or '0.25 m'"))
            continue
        bound = MAX_TURNS * 2 * math.pi if rot else MAX_TRAVEL
        lo, hi = js.lower[j], js.upper[j]
        if abs(q) > bound * (1 + 1e-12):  # ten turns written in degrees is ten turns
            ok = False
            rep.add(E, "CP010", f"{who} is {_shown(q, k)} {unit}: beyond "
                    + (f"±{MAX_TURNS} turns" if rot else f"±{MAX_TRAVEL:g} m") + ", no joint moves that far",
                    loc + (j,), "check the value and its unit" + (f" ({unit} by default)" if rot else ""))
        elif not lo - 1e-9 <= q <= hi + 1e-9:
            ok = False
            rep.add(E, "CP010", f"{who} is {_shown(q, k)} {unit}, outside the joint's limits "
                    f"[{_shown(lo, k)}, {_shown(hi, k)}] {unit}", loc + (j,),
                    "give a value within the limits, or correct the joint's `limits` if the robot allows more")
    return ok


def _shown(v: float, k: float) -> str:
    """``v`` (SI) in the file's unit (``k``: SI per unit), as briefly as it reads."""
    x = v / k
    return f"{x:.6g}" if abs(x) < 1e7 else f"{x:.3g}"
