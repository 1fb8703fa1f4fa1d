"""What a robot program holds: the part a `grip` takes where the program stands (a feeder's or a conveyor's
part), checked against the payloads as a task's part is (CP112), so that a `program:` robot is held to what
its `tasks:` twin is."""

from __future__ import annotations

from ..errors import Severity
from . import schema as S


def part_mass(cell: S.Cell, name: str) -> float | None:
    """The mass (kg) of the product part ``name``, None when it states none."""
    for p in cell.products:
        for part in p.parts:
            if isinstance(part, S.Part) and part.name == name:
                return part.mass
    return None


def held_parts(cell: S.Cell, robot: S.Robot) -> list[tuple[int, str]]:
    """(instruction index of the `grip`, part) for each part a program grips: the part of the feeder or the
    conveyor whose frame (FEEDER, FEEDER.PICK, CONVEYOR.STOP) the last move went to."""
    sources = {f.name: f.part for f in cell.feeders} | {c.name: c.part for c in cell.conveyors}
    here, out = None, []
    for k, ins in enumerate(robot.program):
        if ins.move is not None:
            here = sources.get(ins.move.to.split(".")[0]) if ins.move.to else None
        elif ins.grip and here is not None:
            out.append((k, here))
    return out


def check_program_payloads(cell: S.Cell, rep) -> None:
    """CP112 for a part a program grips that is heavier than its gripper's payload, or that with the gripper
    weighs more than the robot's payload (as for tasks)."""
    grippers = {g.name: g for g in cell.grippers}
    for i, r in enumerate(cell.robots):
        g = grippers.get(r.tool.gripper) if r.tool.gripper else None
        if g is None or not r.program:
            continue
        seen = set()
        for k, part in held_parts(cell, r):
            mass = part_mass(cell, part)
            if mass is None or part in seen:
                continue
            seen.add(part)
            loc = ("robots", i, "program", k, "grip")
            if g.payload is not None and mass > g.payload:
                rep.add(Severity.ERROR, "CP112", f"program line {k + 1} grips part `{part}` ({mass:.3g} kg), more "
                        f"than the payload of gripper `{g.name}` ({g.payload:.3g} kg)", loc)
            if r.payload is not None and mass + g.mass > r.payload:
                rep.add(Severity.ERROR, "CP112", f"program line {k + 1}: part `{part}` and gripper `{g.name}` weigh "
                        f"{mass + g.mass:.3g} kg, more than the {r.payload:.3g} kg payload of `{r.name}`", loc)
