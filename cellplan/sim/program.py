"""The steps robots run, built from what they do (model.steps: a program's lines and its tasks' macro
expansion, one representation): each move's pose solved on the IK branch of the pose before, the moves
built once and reused, the waits for stations and signals, the fly-by blends of tasks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from .. import transforms as tf
from ..errors import AnalysisError, Finding, Severity
from ..kinematics.robot import robot_kinematics
from ..model import schema as S
from .circular import circular_move
from .motions import MOTIONS, Leg
from .moves import Move, branch_of, joint_move, linear_move, nearest_solution, robot_limits, sphere_samples
from .retime import joint_coordinates, path_coordinates, retime

@dataclass(frozen=True)
class Gate:
    """What a step waits for before it starts: a part at a source, the place being free, another task."""

    kind: str  # "source" | "place" | "after"
    name: str  # the feeder, conveyor.stop, or task
    unit: int


StepKind = Literal[S.Motion, "grip", "release", "dwell"]  # a robot step's kind: a motion (sim.motions.MOTIONS) or not


@dataclass(frozen=True)
class Step:
    """One step of a robot's program for one unit."""

    robot: str
    task: str
    unit: int
    index: int  # which repetition of the task within the unit
    step: str  # e.g. "pick approach", "grip"
    kind: StepKind
    duration: float
    move: Move | None = None  # the motions' steps
    gate: Gate | None = None  # waited for before the step starts
    done: Gate | None = None  # the station's work this step completes (the part taken or placed)
    overlap: float = 0.0  # s: the next step may start this early when it need not wait (a fly-by, `blend`)
    note: str = ""
    part: str | None = None  # a grip's part (held until the next release): a collision body
    touches: frozenset = frozenset()  # the stations the tool may touch during the step


def pose_key(H) -> bytes:
    """A world pose (4, 4) as a key that survives the rounding of different ways to compute it (1e-9)."""
    return (np.round(np.asarray(H, dtype=float), 9) + 0.0).tobytes()


WIND_MARGIN = np.radians(30.0)  # CP307: a multi-turn joint this close to its limit after winding toward it


class ProgramBuilder:
    """Builds the steps of one robot's tasks for every unit, reusing identical moves."""

    def __init__(self, cell: S.Cell, robot: S.Robot, profile: str = "trapezoid"):
        self.cell, self.robot, self.profile = cell, robot, profile
        self.kin = robot_kinematics(robot, cell)
        self.chain = self.kin.tcp_chain
        self.base_inv = tf.invert_transform(self.kin.base)
        self.lim = robot_limits(self.chain, robot.max_tcp_speed, robot.max_tcp_acceleration, self._jerk())
        self.findings: list[Finding] = []
        no_v = [j + 1 for j in range(self.chain.dof) if not np.isfinite(self.chain.velocity[j])]
        no_a = [j + 1 for j in range(self.chain.dof) if not np.isfinite(self.chain.acceleration[j])]
        if no_v:
            self.findings.append(Finding(Severity.INFO, "CP130", f"robot `{robot.name}`: joints {', '.join(map(str, no_v))} "
                                         "state no speed limit; the simulation uses 90°/s (500 mm/s)", robot=robot.name))
        if no_a:
            self.findings.append(Finding(Severity.INFO, "CP130", f"robot `{robot.name}`: joints {', '.join(map(str, no_a))} "
                                         "state no acceleration limit; the simulation reaches their top speed in "
                                         "0.25 s (docs/simulate.md)", robot=robot.name))
        if profile == "jerk_limited" and self.lim.jerk is None:
            self.findings.append(Finding(Severity.INFO, "CP132", f"robot `{robot.name}` states no joint `jerk`: its moves "
                                         "use trapezoids (--profile jerk_limited needs a jerk for every joint)",
                                         robot=robot.name))
        self._static = list(self.findings)  # the robot's own findings: reported by every simulation
        self._cache: dict = {}
        self._ik: dict = {}  # target bytes -> IKResult (every solution; solved batched by presolve)
        self._branch: dict = {}  # joint bytes -> analytic IK branch label
        self.poses_solved = 0
        self.chosen: dict = {}  # pose_key(world TCP pose) -> the joints the robot's move there ends at (first use)
        self.home = self._home()
        self.speed: dict = {}  # move key -> the caps a reduced-speed zone asks for (sim.plan.SpeedPlan)
        self._reported: set = set()

    def begin(self, speed: dict | None = None):
        """Start a simulation with this builder: its findings anew, the moves of ``speed`` (move key →
        sim.retime.SpeedCap) re-timed along their paths. Solved poses and built moves are kept (a move with other
        caps is re-timed anew, never re-solved)."""
        self.findings = list(self._static)
        self.speed = dict(speed or {})
        self._reported = set()

    def presolve(self, targets_world) -> None:
        """Solve every pose of ``targets_world`` ((4, 4) each, world frame) not solved yet in one batched IK call."""
        todo, seen = [], set()
        for H in targets_world:
            Hb = self.base_inv @ np.asarray(H, dtype=float)
            k = Hb.tobytes()
            if k not in self._ik and k not in seen:
                seen.add(k)
                todo.append(Hb)
        if todo:
            from ..kinematics import ik

            for Hb, res in zip(todo, ik.solve(self.chain, np.asarray(todo))):
                self._ik[Hb.tobytes()] = res
            self.poses_solved += len(todo)

    def _solutions(self, H_base):
        k = H_base.tobytes()
        if k not in self._ik:
            self.presolve([self.kin.base @ H_base])
        return self._ik[k]

    def tcp_at(self, q) -> np.ndarray:
        """The world TCP pose (4, 4) at joints ``q`` (n,), computed once per joint values."""
        k = ("tcp", np.asarray(q, dtype=float).tobytes())
        if k not in self._cache:
            self._cache[k] = self.kin.tcp(q)
        return self._cache[k]

    def _branch_of(self, q) -> str:
        k = np.asarray(q, dtype=float).tobytes()
        if k not in self._branch:
            self._branch[k] = branch_of(self.chain, q)
        return self._branch[k]

    def _jerk(self):
        kin = self.robot.kinematics
        joints = (None if kin is None else kin.vector.joints if kin.vector is not None else
                  kin.dh.joints if kin.dh is not None else None)
        if not joints:
            return None
        return np.array([j.jerk if j.jerk is not None else np.nan for j in joints], dtype=float)

    def _home(self) -> np.ndarray | None:
        h = self.robot.home
        if h is None:
            return None
        from .. import units as U

        u = self.cell.cell.units
        return np.array(U.joint_values(h, self.chain.kinds, u.length, u.angle), dtype=float)

    def solve(self, H_world, q_ref, task: str, what: str) -> np.ndarray | None:
        key = ("ik", np.asarray(H_world).tobytes(), np.asarray(q_ref).tobytes())
        if key not in self._cache:
            Hb = self.base_inv @ np.asarray(H_world, dtype=float)
            self._cache[key] = nearest_solution(self.chain, Hb, q_ref, self._solutions(Hb), self._branch_of(q_ref),
                                                self._branch)
        q = self._cache[key]
        if q is None:
            program = task == "program"  # a program's step: located at its instruction
            self.findings.append(Finding(Severity.ERROR, "CP301", (f"{what}: the pose is not reachable" if program else
                                                            f"task `{task}`: the {what} pose is not reachable")
                                         + " (see `cellplan reach`)", robot=self.robot.name,
                                         task=None if program else task,
                                         step=what.split(" (")[0] if program else None))
        return q

    def ptp(self, q0, q1, scale):
        key = ("ptp", q0.tobytes(), q1.tobytes(), scale)
        if (key, None) not in self._cache:
            base = joint_move(q0, q1, self.lim, scale * self.robot.speed_override, self.profile)
            base.key = key
            self._cache[(key, None)] = base
        return self._capped(key, joint_coordinates, self.lim.acceleration)

    def _capped(self, key, coordinates, limits):
        """The move of ``key`` re-timed under its reduced-speed caps (sim.plan.SpeedPlan), built once per caps."""
        cap = self.speed.get(key)
        if cap is None:
            return self._cache[(key, None)]
        ck = (key, cap.digest)
        if ck not in self._cache:
            base = self._cache[(key, None)]
            mv = retime(base, cap, coordinates(base), limits)
            mv.key = key
            self._cache[ck] = mv
        return self._cache[ck]

    def linear(self, q0, T0w, T1w, x):
        """The linear move of instruction ``x`` (a model.steps.Instruction) from ``T0w`` to ``T1w``, starting at
        joints ``q0``."""
        key = ("lin", q0.tobytes(), T0w.tobytes(), T1w.tobytes(), x.speed, x.tcp_speed)
        if (key, None) not in self._cache:
            base = linear_move(self.chain, q0, self.base_inv @ T0w, self.base_inv @ T1w, self.lim, x.tcp_speed,
                               x.speed * self.robot.speed_override, self.cell.cell.checks.reach.min_manipulability)
            base.key = key
            self._cache[(key, None)] = base
        return self._path_move(key, x)

    def circular(self, q0, T0w, Tvw, T1w, x):
        """The circular move of instruction ``x`` from ``T0w`` through the position of ``Tvw`` to ``T1w`` (sim.circular),
        starting at joints ``q0``; None (a CP302 error at the step) when the three points span no arc."""
        key = ("circ", q0.tobytes(), T0w.tobytes(), Tvw.tobytes(), T1w.tobytes(), x.speed, x.tcp_speed)
        if (key, None) not in self._cache:
            base = circular_move(self.chain, q0, self.base_inv @ T0w, self.base_inv @ Tvw, self.base_inv @ T1w,
                                 self.lim, x.tcp_speed, x.speed * self.robot.speed_override,
                                 self.cell.cell.checks.reach.min_manipulability)
            if not isinstance(base, str):
                base.key = key
            self._cache[(key, None)] = base
        if isinstance(self._cache[(key, None)], str):
            self.findings.append(Finding(Severity.ERROR, "CP302", f"{x.owner}, {x.move_what}: {self._cache[(key, None)]}; "
                                         "give `through` a point off the line from where the move starts to its "
                                         "target, or write `motion: linear`", robot=self.robot.name, task=x.task,
                                         step=x.label))
            return None
        return self._path_move(key, x)

    def _path_move(self, key, x):
        """The Cartesian move of ``key`` (built) under its caps; its problems (CP302) once per simulation and step."""
        mv = self._capped(key, path_coordinates, np.array([self.lim.tcp_acceleration]))
        if (key, x.label) not in self._reported:  # once per simulation and step, as the move is first used
            self._reported.add((key, x.label))
            for frac, msg in mv.problems:
                self.findings.append(Finding(Severity.ERROR if "no joint solution" in msg else Severity.WARNING, "CP302",
                                             f"{x.owner}, {x.move_what}: {msg} at {frac * 100:.0f} % of the way",
                                             robot=self.robot.name, task=x.task, step=x.label))
        return mv

    def _winding(self, mv, x) -> None:
        """CP306 (once per simulation and step): a revolute joint turning more than half a turn in one move (the
        arm winds up; the way back turns as far, through what is beside the robot). CP307: a multi-turn joint
        wound toward its limit, ending within WIND_MARGIN of it (the next move that way cannot follow)."""
        got = mv.__dict__.get("_wind")  # once per move (the moves are shared by every unit and round)
        if got is None:
            c = self.chain
            turn = mv.variation(0.0, mv.duration) if mv.duration > 0 else np.zeros(len(mv.q0))
            q0, q1 = np.asarray(mv.q0, float), np.asarray(mv.q1, float)
            winds = [(int(j), float(turn[j])) for j in np.flatnonzero(c.revolute & (turn > np.pi + 1e-9))]
            near = [(int(j), float(q1[j]), float(lim)) for j in np.flatnonzero(c.revolute & (c.upper - c.lower > 2 * np.pi))
                    for lim, toward in ((c.upper[j], q1[j] > q0[j]), (c.lower[j], q1[j] < q0[j]))
                    if toward and abs(lim - q1[j]) < WIND_MARGIN]
            got = mv.__dict__["_wind"] = (winds, near)
        winds, near = got
        if not winds and not near:
            return
        for j, turn in winds:
            if (x.task, x.label, "wind", j) in self._reported:
                continue  # once per step and joint (the first unit that winds it)
            self._reported.add((x.task, x.label, "wind", j))
            self.findings.append(Finding(Severity.INFO, "CP306", f"{x.owner}, {x.move_what}: joint {j + 1} turns "
                                         f"{np.degrees(turn):.0f}° (more than half a turn: the arm winds up, and "
                                         "the way back turns as far); add a via point or another home", robot=self.robot.name,
                                         task=x.task, step=x.label))
        for j, q, lim in near:
            if (x.task, x.label, "limit", j) not in self._reported:
                self._reported.add((x.task, x.label, "limit", j))
                self.findings.append(Finding(
                    Severity.INFO, "CP307", f"{x.owner}, {x.move_what}: joint {j + 1} ends at {np.degrees(q):.0f}°, "
                    f"{np.degrees(abs(lim - q)):.0f}° from its limit {np.degrees(lim):.0f}° (wound toward it: a "
                    "next move that way cannot follow); unwind it with a via point, or start from another home",
                    robot=self.robot.name, task=x.task, step=x.label))

    def sphere_time(self, move, radius: float, at_end: bool) -> float:
        """How long ``move`` keeps its TCP within ``radius`` (m) of its end (or start) point, in s."""
        T = move.duration
        if T <= 0 or radius <= 0:
            return 0.0
        t, k, _ = sphere_samples(self.kin, move, radius, at_end, 80)
        return float(T - t[k]) if at_end else float(t[k])

    def blended(self, steps: list[Step], radius: float) -> list[Step]:
        """Fly-by at approach and retreat points: consecutive moves overlap by the time both spend within
        ``radius`` of the point (at most half of either); a move into a gated step only overlaps when
        the gate is open by then (the timeline decides)."""
        if radius <= 0:
            return steps
        from dataclasses import replace

        out = list(steps)
        for i in range(len(out) - 1):
            a, b = out[i], out[i + 1]
            if a.move is None or b.move is None or a.duration <= 0 or b.duration <= 0:
                continue
            ov = min(self.sphere_time(a.move, radius, True), self.sphere_time(b.move, radius, False),
                     a.duration / 2, b.duration / 2)
            if ov > 0:
                out[i] = replace(a, overlap=ov)
        return out

    def run(self, instructions, units: int) -> list[Step]:
        """Every step of ``instructions`` (model.steps, one unit's) for units 0..units-1, from `home` (without
        one, from the first pose). A move to a feeder takes its picks in turn (a task repeated N times per unit
        takes pick u·N + k); a pose no solution reaches ends the steps there (CP301)."""
        from .. import units as U
        from ..model import frames as F
        from ..reach.taskposes import target_poses

        table = F.frame_table(self.cell)
        poses = {k: target_poses(self.cell, x.target, table) for k, x in enumerate(instructions)
                 if x.kind == "move" and x.target is not None}
        through = {k: target_poses(self.cell, x.through, table) for k, x in enumerate(instructions)
                   if x.kind == "move" and x.through is not None}
        self.presolve([H for lst in poses.values() for _, H in lst])  # the motion plan: one batched IK call
        defaults = U.defaults_for(self.cell.cell.units.length, self.cell.cell.units.angle)
        q = self.home
        here = None  # the commanded world TCP pose where the robot stands
        out: list[Step] = []
        group: list[Step] = []  # the steps of one task instance (blended together)
        blend = 0.0
        for u in range(units):
            for k, x in enumerate(instructions):
                if x.opens:
                    out += self._blend(out, group, blend)
                    group, blend = [], x.blend
                gate = Gate(x.gate[0], x.gate[1], u) if x.gate else None
                done = Gate(x.done[0], x.done[1], u) if x.done else None
                task = x.task if x.task is not None else "program"
                r = x.repeat[1]
                if x.kind == "move":
                    if x.joints is not None:
                        q1 = np.array([U.parse_quantity(v, "angle" if kind == "R" else "length", defaults)
                                       for v, kind in zip(x.joints, self.chain.kinds)], dtype=float)
                        H = self.tcp_at(q1)
                    else:
                        lst = poses[k]
                        H = lst[(u * x.repeat[0] + r) % len(lst)][1]
                        solved = self.solve(H, q if q is not None else np.zeros(self.chain.dof), task, x.solve_what)
                        if solved is None:
                            return out + self._blend(out, group, blend)
                        q1 = solved
                    if q is None:  # no home: the robot starts at its first pose
                        q = q1
                    row = MOTIONS.get(x.motion)
                    if row is None:  # never simulated as another kind (#38: "else ptp")
                        raise AnalysisError(f"{x.owner}: motion `{x.motion}` has no builder (known: "
                                            f"{', '.join(MOTIONS)})")
                    via = through.get(k)
                    leg = Leg(q, here if here is not None else self.tcp_at(q), H, q1, x,
                              None if via is None else via[(u * x.repeat[0] + r) % len(via)][1])
                    mv = row.build(self, leg)
                    if mv is None:  # it cannot be made (the builder's finding says why): the steps end here
                        return out + self._blend(out, group, blend)
                    self._winding(mv, x)
                    if x.joints is None:
                        self.chosen.setdefault(pose_key(H), mv.q1)
                    group.append(Step(self.robot.name, task, u, r, x.label, x.motion, mv.duration, mv, gate, done,
                                      touches=x.touches))
                    q, here = mv.q1, H
                else:
                    kind: StepKind = "grip" if x.kind == "grip" else "release" if x.kind == "release" else "dwell"
                    group.append(Step(self.robot.name, task, u, r, x.label, kind, float(x.duration), gate=gate,
                                      done=done, part=x.part, touches=x.touches))
        return out + self._blend(out, group, blend)

    def _blend(self, out: list[Step], steps: list[Step], radius: float) -> list[Step]:
        """A task instance's ``steps`` with their fly-by overlaps (``radius`` > 0), the last step of ``out`` blended
        into the first of them; cached by the moves and their durations."""
        if radius <= 0 or not steps:
            return steps
        from dataclasses import replace

        key = ("blend", radius, tuple((x.move.key, x.duration) if x.move is not None else (x.kind, x.duration)
                                      for x in steps))
        if key not in self._cache:
            self._cache[key] = [x.overlap for x in self.blended(steps, radius)]
        steps = [replace(x, overlap=o) for x, o in zip(steps, self._cache[key])]
        if out and out[-1].move is not None and steps[0].move is not None:
            out[-1] = self.blended([out[-1], steps[0]], radius)[0]
        return steps


def robot_steps(b: ProgramBuilder, units: int) -> list[Step]:
    """The steps of what ``b``'s robot does (its program, else its tasks: model.steps.robot_instructions) for
    ``units`` units."""
    from ..model.steps import robot_instructions

    return b.run(robot_instructions(b.cell, b.robot), units)
