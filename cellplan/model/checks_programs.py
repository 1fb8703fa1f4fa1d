"""What a robot holds, checked against the payloads (CP112) on the one representation of what robots do
(model.steps): a part a task's grip or a program's `grip` takes (the part of the feeder or the conveyor
whose frame the program's last move went to), so a `program:` robot is held to what its `tasks:` twin is."""

from __future__ import annotations

from ..errors import Severity
from . import schema as S
from .steps import grips, station_of


def part_mass(cell: S.Cell, name: str | None) -> float | None:
    """The mass (kg) of the product part ``name``, None when it states none (or there is no such part)."""
    for p in cell.products:
        for part in p.parts:
            if isinstance(part, S.Part) and part.name == name:
                return part.mass
    return None


def check_payloads(cell: S.Cell, rep) -> None:
    """CP112 for a part a grip takes that is heavier than its gripper's payload, or that with the gripper weighs
    more than the robot's payload: once per task or program line and part, at the task's `part` or the `grip`."""
    grippers = {g.name: g for g in cell.grippers}
    robots = {r.name: r for r in cell.robots}
    seen = set()
    for x in grips(cell):
        g = grippers.get(x.gripper) if x.gripper else None
        mass = part_mass(cell, x.part)
        if g is None or mass is None or (x.at, x.part) in seen:
            continue
        seen.add((x.at, x.part))
        loc = x.at + (("part",) if x.task is not None else ("grip",))
        who = x.owner if x.task is not None else f"program line {x.at[-1] + 1}"
        if g.payload is not None and mass > g.payload:
            rep.add(Severity.ERROR, "CP112", f"{who} grips part `{x.part}` ({mass:.3g} kg), more than the payload "
                    f"of gripper `{g.name}` ({g.payload:.3g} kg)", loc)
        r = robots.get(x.robot)
        if r is not None and r.payload is not None and mass + g.mass > r.payload:
            rep.add(Severity.ERROR, "CP112", f"{who}: part `{x.part}` and gripper `{g.name}` weigh "
                    f"{mass + g.mass:.3g} kg, more than the {r.payload:.3g} kg payload of `{r.name}`", loc)


def check_program_lines(cell: S.Cell, rep) -> None:
    """CP010 for a program line `grip: false` or `release: false` (it neither closes nor opens the gripper: no
    instruction, where a reader expects one), and for a program left with no instruction at all by them (the robot
    would never move: `simulate` stopped with no finding to say why); a circular move's `through` (check_arcs)."""
    check_arcs(cell, rep)
    for i, r in enumerate(cell.robots):
        empty = [k for k, ins in enumerate(r.program) if ins.grip is False or ins.release is False]
        for k in empty:
            key = "grip" if r.program[k].grip is False else "release"
            rep.add(Severity.ERROR, "CP010", f"robot `{r.name}`, program line {k + 1}: `{key}: false` is no "
                    "instruction (it neither closes nor opens the gripper)", ("robots", i, "program", k, key),
                    "write `grip: true` to close the gripper, `release: true` to open it, or remove the line")
        _grips_off_station(cell, i, r, rep)
        if r.program and len(empty) == len(r.program):
            rep.add(Severity.ERROR, "CP010", f"robot `{r.name}`: the program has no move and no other instruction: "
                    "the robot would never leave its home", ("robots", i, "program"),
                    "give the program its moves (`move: {to: TARGET}` or `move: {joints: [...]}`) and grips",
                    key_loc=True)


def _grips_off_station(cell: S.Cell, i: int, r, rep) -> None:
    """CP138 for a program's grip or release, without `at:`, after a move that stops off a station (an `offset`
    from it): no pick from it or put into it, so its part flow does not see the part (a part taken from nowhere)."""
    feeders = {f.name for f in cell.feeders}
    stops = {f"{c.name}.{s.name}" for c in cell.conveyors for s in c.stops}
    last = None
    for k, ins in enumerate(r.program):
        if ins.move is not None:
            last = ins.move
        elif (ins.grip or ins.release) and not ins.at and last is not None and last.to and last.offset:
            name = station_of(last.to, feeders, stops)
            if name is not None:
                what = "grip" if ins.grip else "release"
                rep.add(Severity.WARNING, "CP138", f"robot `{r.name}`, program line {k + 1}: a {what} {last.offset * 1e3:g} "
                        f"mm off `{name}` (the move before stops at an offset) is no {'pick from' if ins.grip else 'put into'} "
                        "it: the part flow does not see that part", ("robots", i, "program", k, what),
                        f"move to `{last.to}` without the offset before the {what}, or write `at: {name}` on it")


def check_arcs(cell: S.Cell, rep) -> None:
    """A circular move's `through`: CP102 when it names no frame (with the nearest name); CP010 when the move's
    three points span no arc (two coincide or all lie on one line: sim.circular.degenerate), where the start is
    known without the simulation (the line before moves to a frame that is no feeder: a feeder's picks change
    from unit to unit, and a start from joints or home is judged by `simulate`, CP302)."""
    from . import frames as F

    if not any(ins.move is not None and ins.move.through is not None for r in cell.robots for ins in r.program):
        return  # no circular move: nothing to judge (and numpy, model.arcs' need, is not loaded for `validate`)
    from .arcs import degenerate

    table = F.frame_table(cell)
    feeders = {f.name for f in cell.feeders}
    for i, r in enumerate(cell.robots):
        start = None  # the world TCP position the line before moved to (None: not known here)
        for k, ins in enumerate(r.program):
            mv = ins.move
            if mv is None:
                continue
            loc = ("robots", i, "program", k, "move")
            if mv.through is not None and mv.through not in table:
                rep.unknown("frame", mv.through, list(table), loc + ("through",))
            elif mv.through is not None and start is not None and mv.to in table and mv.to not in feeders \
                    and mv.through not in feeders:
                why = degenerate(start, _position(cell, mv.through, 0.0, table), _position(cell, mv.to, mv.offset, table))
                if why is not None:
                    rep.add(Severity.ERROR, "CP010", f"robot `{r.name}`, program line {k + 1}: a circular move: {why}",
                            loc + ("through",), "give `through` a point off the line from where the move starts to "
                            "its target, or write `motion: linear`")
            start = (_position(cell, mv.to, mv.offset, table) if mv.to in table and mv.to not in feeders else None)


def _position(cell: S.Cell, name: str, offset: float, table):
    """The world position (3,) of frame ``name`` moved ``offset`` back along its tool axis (-z)."""
    from . import frames as F

    H = F.resolve(cell, name, table)
    return H[:3, 3] - offset * H[:3, 2]
