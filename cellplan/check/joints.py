"""Per-joint lists of a cell (``home``, program moves to ``joints``, ``control.kp``/``kd``) against the robot's
joint count, and joint values that look like radians in a degree file.

Runs from :func:`cellplan.check.load_checked` on a cell without errors: a URDF robot's joint count needs its
chain built (the kinematics); templates and vector/DH robots give it from the model alone.
"""

from __future__ import annotations

import math

from ..errors import Severity
from ..model import schema as S

E, W = Severity.ERROR, Severity.WARNING


def joint_kinds(cell: S.Cell, robot: S.Robot) -> tuple[str, ...] | None:
    """'R'/'T' per joint of ``robot`` (None when its kinematics cannot be built: reported elsewhere)."""
    kin = robot.kinematics
    if kin is None:
        return None
    if kin.vector is not None:
        return tuple(j.type for j in kin.vector.joints)
    if kin.dh is not None:
        return tuple(j.type for j in kin.dh.joints)
    from ..errors import CellplanError
    from ..kinematics.robot import robot_kinematics

    try:
        return tuple(robot_kinematics(robot, cell).chain.kinds)
    except (CellplanError, ValueError, OSError):
        return None


def check_joint_lists(cell: S.Cell, rep) -> None:
    """CP010 for a per-joint list whose length is not the robot's joint count; CP133 for joint values that are
    all within ±2π in a degree file (radians written where degrees are read)."""
    from .. import units as U

    d = U.defaults_for(cell.cell.units.length, cell.cell.units.angle)
    for i, r in enumerate(cell.robots):
        lists = []
        if r.home is not None:
            lists.append((("robots", i, "home"), "`home`", r.home))
        for k, ins in enumerate(r.program):
            if ins.move is not None and ins.move.joints is not None:
                lists.append((("robots", i, "program", k, "move", "joints"), f"program line {k + 1}'s `joints`",
                              ins.move.joints))
        gains = [(("robots", i, "control", g), f"`control.{g}`", getattr(r.control, g)) for g in ("kp", "kd")
                 if getattr(r.control, g) is not None]
        if not lists and not gains:
            continue
        kinds = joint_kinds(cell, r)
        if kinds is None:
            continue
        n = len(kinds)
        for loc, what, vals in lists + gains:
            if len(vals) != n:
                rep.add(E, "CP010", f"robot `{r.name}` has {n} joints; {what} gives {len(vals)} value"
                        f"{'' if len(vals) == 1 else 's'}", loc,
                        f"give one value per joint, {n} in all (deg for R joints, mm for T joints)")
        if cell.cell.units.angle != "deg":
            continue
        for loc, what, vals in lists:
            if len(vals) != n:
                continue
            rev = [v for v, k in zip(vals, kinds) if k == "R" and isinstance(v, (int, float))]
            if len(rev) >= 2 and all(abs(v) <= 2 * math.pi + 1e-6 for v in rev) \
                    and any(abs(v) > 0.5 and abs(v - round(v)) > 1e-6 for v in rev):
                rep.add(W, "CP133", f"robot `{r.name}`: {what} {list(rev)} are all within ±2π and not whole: "
                        "radians in a degree file?", loc,
                        "write degrees (e.g. 90 for 1.571), or give units ('1.571 rad') or set cell.units.angle: rad")

