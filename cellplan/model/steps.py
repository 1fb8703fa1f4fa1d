"""What robots do, in one representation: a robot's `program:` lines and its tasks' macro expansion, as
:class:`Instruction`\\ s.

Every check that is about what a robot does reads these: the payloads (a grip's part and gripper,
model/checks_programs.py), the poses reach judges (reach/taskposes.py), the steps the simulation builds
(sim/program.py), the parts the collision check carries and the stations a tool may touch (collision/cycle.py).
So nothing a `tasks:` robot gets checked is lost for a `program:` robot, and the reverse.

A task expands (docs/simulate.md) into: a move (its `motion`) to the pick approach point, [wait for the
part] a linear move to the pick, `grip` (the gripper's `close_time`), a linear retreat, the via points, a
move to the place approach, [wait for the place] a linear move to the place, `release` (`open_time`), a
linear retreat, `dwell`. Without an approach offset the first move goes to the pose itself and the wait is
at the grip (or release); without a retreat the station's work is done at the grip (or release). A task
with `repeat: N` expands N times per unit; its k-th repetition of unit u takes the feeder's pick
(u·N + k) mod (number of picks), in turn — as a program's move to a feeder takes the pick u mod (picks).

Targets stay symbolic here (a frame, a feeder's pick, a pose relative to a frame, an offset): the file
format does not compute poses; reach.taskposes.target_poses resolves them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

from . import frames as F
from . import schema as S


@dataclass(frozen=True)
class Target:
    """Where a move goes: a frame (every pick of a feeder, in turn), or ``pose`` relative to ``frame``; moved by
    ``offset`` (an :class:`S.Offset` along the TCP's axes, or a length in m back along the tool axis, -z)."""

    frame: str | None  # target, feeder, FEEDER.PICK, CONVEYOR.STOP, any frame; None or "world" with a pose
    pick: int | str | None = None  # a feeder's pick (its 1-based index or name); None: every pick in turn
    pose: object = None  # an S.Pose relative to ``frame`` (a task's `place`, a via point's pose)
    offset: object = None  # S.Offset or a length (m); None: the pose itself
    name: str = ""  # the pose's name in reach ("TASK:pick", "program step 3: infeed")
    suffix: str = ""  # after a pick's label in that name (":approach", " offset 100 mm")


InstructionKind = Literal["move", "grip", "release", "dwell", "wait", "set"]


@dataclass(frozen=True)
class Instruction:
    """One step of what a robot does, once per unit: a program line, or one step of a task's expansion."""

    robot: str
    kind: InstructionKind
    label: str  # the step's label in the timeline ("to pick approach", "step 3: move to infeed")
    task: str | None = None  # the task it comes from; None: the robot's program
    at: tuple = ()  # where it is written: the key path of its task or program line
    repeat: tuple = (1, 0)  # (repetitions per unit, which one): a move's pick index is unit * first + second
    target: Target | None = None  # a move to a pose
    joints: tuple | None = None  # a move to joint values (the file's quantities)
    motion: str = "ptp"  # a name of S.Motion (sim.motions.MOTIONS: its builder)
    through: Target | None = None  # a circular move's point on the arc (its position)
    speed: float = 1.0  # fraction of the robot's limits
    tcp_speed: float | None = None  # m/s, a linear move's
    solve_what: str = ""  # how an unreachable pose is named ("pick approach", "step 3 (infeed)")
    move_what: str = ""  # how a linear move's problem is named ("approach to the pick", "the move")
    duration: float = 0.0  # s: a dwell; a grip's or release's gripper time
    gripper: str | None = None  # the gripper that grips or releases
    part: str | None = None  # the part a grip takes (held until the next release)
    product: str | None = None  # the product of that part (None: any)
    gate: tuple | None = None  # (kind, name) waited for before the step starts: source, place, after, signal
    done: tuple | None = None  # (kind, name) the station's work or the signal the step completes
    touches: frozenset = frozenset()  # the stations the tool may touch during the step (frame names)
    blend: float = 0.0  # m: fly-by radius of the task's moves
    opens: bool = False  # the first step of a task instance (it may blend with the step before)

    @property
    def owner(self) -> str:
        """How a message names what the step belongs to: "task `T`" or "program step K"."""
        return f"task `{self.task}`" if self.task is not None else f"program {self.label.split(':')[0]}"


def station_names(cell: S.Cell, name: str | None) -> frozenset:
    """The station a frame belongs to and the frames it hangs from (a tool there may touch them)."""
    if not name:
        return frozenset()
    out = {name.split(".")[0]}
    try:
        out |= set(F.ancestry(cell, name))
    except Exception:  # noqa: BLE001 - an unknown frame is reported by the static checks
        pass
    return frozenset(out)


def _gripper_name(robot: S.Robot | None, task: S.Task | None = None) -> str | None:
    if task is not None and task.gripper:
        return task.gripper
    return robot.tool.gripper if robot is not None else None


def _times(cell: S.Cell, gname: str | None) -> tuple[float, float]:
    g = next((g for g in cell.grippers if g.name == gname), None) if gname else None
    return (float(g.close_time), float(g.open_time)) if g is not None else (0.0, 0.0)


def task_instructions(cell: S.Cell, task: S.Task, index: int | None = None) -> list[Instruction]:
    """The expansion of ``task`` (every repetition of one unit); ``index``: its position in `tasks`."""
    i = index if index is not None else next((k for k, t in enumerate(cell.tasks) if t is task), 0)
    robot = next((r for r in cell.robots if r.name == task.robot), None)
    gname = _gripper_name(robot, task)
    close, open_ = _times(cell, gname)
    at = ("tasks", i)
    n = task.name
    common: dict[str, Any] = dict(robot=task.robot, task=n, at=at, speed=task.speed, tcp_speed=task.tcp_speed,
                                  blend=task.blend)
    sides = {"pick": (Target(task.source, task.pick, name=f"{n}:pick") if task.source is not None else None,
                      task.source),
             "place": (Target(task.place.relative_to or task.to, None, task.place, name=f"{n}:place")
                       if task.place is not None else
                       Target(task.to, None, name=f"{n}:place") if task.to is not None else None, task.to)}
    out: list[Instruction] = []
    for r in range(task.repeat):
        c: dict[str, Any] = dict(common, repeat=(task.repeat, r))
        first = True
        for side in ("pick", "place"):
            target, station = sides[side]
            grip = side == "pick"

            def hand(**where):  # the grip at the pick, the release at the place
                return Instruction(kind="grip" if grip else "release", label="grip" if grip else "release",
                                   duration=close if grip else open_, gripper=gname, part=task.part if grip else None,
                                   product=task.product if grip else None, **where, **c)

            if target is None:  # a task without a source or a place: its grip or release alone (for the payload
                out.append(hand())  # checks); the robot does not run it (robot_instructions)
                continue
            if side == "place":
                for k, v in enumerate(task.via):
                    label = f"via {k + 1}" + (f" {v.to}" if v.to else "")
                    frame = v.to or v.relative_to
                    out.append(Instruction(kind="move", label=label, motion=v.motion or task.motion,
                                           target=Target(frame, None, v, name=f"{n}:{label}"),
                                           solve_what=label, move_what=f"move to {label}", **c))
            gate_kind = "source" if side == "pick" else "place"
            gate: tuple[str, str] | None = (gate_kind, station or "")
            touch = station_names(cell, station)
            a_off = getattr(task, f"{side}_approach") if getattr(task, f"{side}_approach") is not None else task.approach
            r_off = getattr(task, f"{side}_retreat") if getattr(task, f"{side}_retreat") is not None else task.retreat
            app = Target(target.frame, target.pick, target.pose, a_off, target.name, ":approach") \
                if a_off is not None else None
            ret = Target(target.frame, target.pick, target.pose, r_off, target.name, ":retreat") \
                if r_off is not None else None
            after = ("after", ",".join(task.after)) if side == "pick" and task.after and r == 0 else None
            out.append(Instruction(kind="move", label=f"to {side}" + (" approach" if app else ""),
                                   motion=task.motion, target=app or target, gate=after, opens=first,
                                   solve_what=f"{side} approach" if app else side,
                                   move_what=f"move to the {side}", **c))
            first = False
            legs = task.leg_speed  # a leg's own TCP speed, else the task's
            if app is not None:
                v = getattr(legs, f"{side}_approach")
                out.append(Instruction(kind="move", label=f"{side} approach", motion="linear", target=target,
                                       gate=gate, touches=touch, solve_what=side,
                                       move_what=f"approach to the {side}",
                                       **(c if v is None else dict(c, tcp_speed=float(v)))))
                gate = None
            out.append(hand(gate=gate, done=None if ret else (gate_kind, station or ""), touches=touch))
            if ret is not None:
                v = getattr(legs, f"{side}_retreat")
                out.append(Instruction(kind="move", label=f"{side} retreat", motion="linear", target=ret,
                                       done=(gate_kind, station or ""), touches=touch,
                                       solve_what=f"{side} retreat", move_what=f"retreat from the {side}",
                                       **(c if v is None else dict(c, tcp_speed=float(v)))))
        for k, v in enumerate(task.via_back):  # on the way back to the next pick
            label = f"via back {k + 1}" + (f" {v.to}" if v.to else "")
            out.append(Instruction(kind="move", label=label, motion=v.motion or task.motion,
                                   target=Target(v.to or v.relative_to, None, v, name=f"{n}:{label}"),
                                   solve_what=label, move_what=f"move to {label}", **c))
        if task.dwell > 0:
            out.append(Instruction(kind="dwell", label="dwell", duration=float(task.dwell), **c))
    return out


def runs(task: S.Task) -> bool:
    """The task has a source and a place: the robot does it (a task without either has nothing to move)."""
    return task.source is not None and (task.to is not None or task.place is not None)


def program_instructions(cell: S.Cell, robot: S.Robot) -> list[Instruction]:
    """The robot's `program:` lines as instructions (one unit)."""
    ri = next((k for k, r in enumerate(cell.robots) if r is robot), 0)
    gname = _gripper_name(robot)
    close, open_ = _times(cell, gname)
    feeders = {f.name for f in cell.feeders}
    stops = {f"{c.name}.{s.name}" for c in cell.conveyors for s in c.stops}
    sources = {f.name: f.part for f in cell.feeders} | {c.name: c.part for c in cell.conveyors}
    on_table = {t.name for t in cell.targets if t.relative_to in {f.name for f in cell.feeders if f.table}}
    out: list[Instruction] = []
    here: str | None = None  # the part where the program stands
    station: frozenset[str] = frozenset()  # the station the tool is at
    at = None  # the feeder or conveyor stop the last move went to (its pick or place), None elsewhere
    waited: set = set()  # stations a `wait:` already took a part from (its grip is that pick)
    for k, ins in enumerate(robot.program):
        label = f"step {k + 1}"
        c: dict[str, Any] = dict(robot=robot.name, at=("robots", ri, "program", k))
        if ins.move is not None:
            mv = ins.move
            here = sources.get(mv.to.split(".")[0]) if mv.to else None
            arrive = station_names(cell, mv.to) if mv.to and not mv.offset else frozenset()
            touches = station | arrive  # leaving a station, arriving at one
            station = arrive
            at = ((mv.to if mv.to in on_table else station_of(mv.to, feeders, stops)) if mv.to and not mv.offset
                  else None)  # (a target on a rotating table is a station there, as a task's `to:` is)
            target = None
            if mv.to is not None:
                off = f" offset {mv.offset * 1e3:g} mm" if mv.offset else ""
                target = Target(mv.to, None, None, mv.offset or None, f"program step {k + 1}: {mv.to}", off)
            through = (Target(mv.through, None, None, None, f"program step {k + 1}: through {mv.through}")
                       if mv.through is not None else None)
            out.append(Instruction(kind="move", label=f"{label}: move to {mv.to or 'joints'}", target=target,
                                   joints=mv.joints, motion=mv.motion, through=through, speed=mv.speed,
                                   tcp_speed=mv.tcp_speed,
                                   solve_what=f"{label} ({mv.to})", move_what="the move", touches=touches, **c))
        elif ins.grip or ins.release:
            kind: InstructionKind = "grip" if ins.grip else "release"
            # a grip at a station is a pick of it, a release a put into it (docs/simulate.md, part flow): a program
            # loads a machine, feeds a buffer and takes from it as a task does (a pick a `wait:` took already: none)
            where = station_of(ins.at, feeders, stops) if ins.at else at
            if ins.at:  # the station named: its part, and the tool there may touch it
                here = sources.get(ins.at.split(".")[0], here) if ins.grip else here
                station = station | station_names(cell, ins.at)
            side = None if where is None else "source" if ins.grip else "place"
            gate = done = (side, where) if side else None
            if side == "source" and where in waited:  # the `wait:` waited for the part: this grip takes it
                waited.discard(where)
                gate = None
            out.append(Instruction(kind=kind, label=f"{label}: {kind}", duration=close if ins.grip else open_,
                                   gripper=gname, part=here if ins.grip else None, touches=station, gate=gate,
                                   done=done, **c))
        elif ins.dwell is not None:
            out.append(Instruction(kind="dwell", label=f"{label}: dwell", duration=float(ins.dwell), **c))
        elif ins.wait is not None:
            is_station = ins.wait in feeders or ins.wait in stops
            gate = ("source" if is_station else "signal", ins.wait)
            if is_station:
                waited.add(ins.wait)
            out.append(Instruction(kind="wait", label=f"{label}: wait {ins.wait}", gate=gate,
                                   done=gate if is_station else None, **c))  # (its done moves to the grip's)
        elif ins.set is not None:
            out.append(Instruction(kind="set", label=f"{label}: set {ins.set}", done=("signal", ins.set), **c))
    return _as_tasks_do(out)


def _as_tasks_do(out: list[Instruction]) -> list[Instruction]:
    """A program's picks and puts timed as a task's: the robot waits for the part (or the free place) before the
    move that brings it to the station, and the station's work is done when the move after the grip (or release)
    has taken it away (a machine's process starts once the robot has left, method.md §15)."""
    from dataclasses import replace

    out = list(out)
    for j, x in enumerate(out):  # a wait at a station whose grip follows: the pick is done with the grip's
        if x.kind == "wait" and x.done is not None and x.done[0] == "source":
            k = next((k for k in range(j + 1, len(out)) if out[k].kind == "grip" and out[k].done == x.done), None)
            if k is not None:
                out[j] = replace(x, done=None)
    for j, x in enumerate(out):
        if x.kind not in ("grip", "release") or (x.gate is None and x.done is None):
            continue
        i = j - 1
        while i >= 0 and out[i].kind not in ("move",) and out[i].gate is None:
            i -= 1
        if x.gate is not None and i >= 0 and out[i].kind == "move" and out[i].gate is None:
            out[i], x = replace(out[i], gate=x.gate), replace(x, gate=None)
        k = j + 1
        while k < len(out) and out[k].kind != "move":
            k += 1
        if k < len(out) and out[k].done is None:
            out[k], x = replace(out[k], done=x.done), replace(x, done=None)
        out[j] = x
    return out


def station_of(to: str, feeders: set, stops: set) -> str | None:
    """The feeder or conveyor stop a move's `to` names (FEEDER, FEEDER.PICK or CONVEYOR.STOP), else None."""
    if to in stops:
        return to
    head = to.split(".")[0]
    return head if head in feeders else None


def robot_instructions(cell: S.Cell, robot: S.Robot) -> list[Instruction]:
    """What ``robot`` does each unit: its program, else its tasks' expansions in the order of `tasks`."""
    if robot.program:
        return program_instructions(cell, robot)
    return [x for i, t in enumerate(cell.tasks) if t.robot == robot.name and runs(t)
            for x in task_instructions(cell, t, i)]


def grips(cell: S.Cell) -> list[Instruction]:
    """Every grip of a part in the cell, from programs and tasks alike (a task's first repetition)."""
    out = [x for r in cell.robots for x in program_instructions(cell, r) if x.kind == "grip" and x.part]
    out += [x for i, t in enumerate(cell.tasks) for x in task_instructions(cell, t, i)
            if x.kind == "grip" and x.part and x.repeat[1] == 0]
    return out
