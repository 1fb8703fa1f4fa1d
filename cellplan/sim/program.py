"""Robot programs from the cell's tasks: each pick-and-place task expands into its steps.

A task instance: PTP (or linear, by `motion`) to the pick approach, [wait for the part],
linear to the pick, grip (`close_time`), linear retreat, PTP to the place approach,
[wait for the place], linear to the place, release (`open_time`), linear retreat,
`dwell`. Without an approach offset the robot moves straight to the pose. The next
task starts where this one ends. Moves between the same joint values are built once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import transforms as tf
from ..errors import Finding
from ..kinematics.robot import robot_kinematics
from ..model import schema as S
from ..reach.taskposes import task_pose_sets
from .moves import branch_of, joint_move, linear_move, nearest_solution, robot_limits

@dataclass(frozen=True)
class Gate:
    """What a step waits for before it starts: a part at a source, the place being free, another task."""

    kind: str  # "source" | "place" | "after"
    name: str  # the feeder, conveyor.stop, or task
    unit: int


@dataclass(frozen=True)
class Step:
    """One step of a robot's program for one unit."""

    robot: str
    task: str
    unit: int
    index: int  # which repetition of the task within the unit
    step: str  # e.g. "pick approach", "grip"
    kind: str  # ptp | linear | grip | release | dwell
    duration: float
    move: object = None  # a sim.moves.Move for ptp/linear steps
    gate: Gate | None = None  # waited for before the step starts
    done: Gate | None = None  # the station's work this step completes (the part taken or placed)
    overlap: float = 0.0  # s: the next step may start this early when it need not wait (a fly-by, `blend`)
    note: str = ""


def pose_key(H) -> bytes:
    """A world pose (4, 4) as a key that survives the rounding of different ways to compute it (1e-9)."""
    return (np.round(np.asarray(H, dtype=float), 9) + 0.0).tobytes()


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
            self.findings.append(Finding("info", "CP130", f"robot `{robot.name}`: joints {', '.join(map(str, no_v))} "
                                         "state no speed limit; the simulation uses 90°/s (500 mm/s)", robot=robot.name))
        if no_a:
            self.findings.append(Finding("info", "CP130", f"robot `{robot.name}`: joints {', '.join(map(str, no_a))} "
                                         "state no acceleration limit; the simulation reaches their top speed in "
                                         "0.25 s (docs/simulate.md)", robot=robot.name))
        if profile == "jerk_limited" and self.lim.jerk is None:
            self.findings.append(Finding("info", "CP132", f"robot `{robot.name}` states no joint `jerk`: its moves "
                                         "use trapezoids (--profile jerk_limited needs a jerk for every joint)",
                                         robot=robot.name))
        self._static = list(self.findings)  # the robot's own findings: reported by every simulation
        self._cache: dict = {}
        self._ik: dict = {}  # target bytes -> IKResult (every solution; solved batched by presolve)
        self._branch: dict = {}  # joint bytes -> analytic IK branch label
        self.poses_solved = 0
        self.chosen: dict = {}  # pose_key(world TCP pose) -> the joints the program moves to there (first use)
        self.home = self._home()
        self.speed: dict = {}  # move key -> speed factor a reduced-speed zone asks for (sim.plan.SpeedPlan)
        self._reported: set = set()

    def begin(self, speed: dict | None = None):
        """Start a simulation with this builder: its findings anew, the moves of ``speed`` (move key → factor)
        slowed down. Solved poses and built moves are kept (a move with another factor is built anew)."""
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
        joints = (kin.vector.joints if kin.vector is not None else kin.dh.joints if kin.dh is not None else None)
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
            self._cache[key] = nearest_solution(self.chain, Hb, q_ref, self._solutions(Hb), self._branch_of(q_ref))
        q = self._cache[key]
        if q is not None:
            self.chosen.setdefault(pose_key(H_world), q)
        if q is None:
            program = task == "program"  # a program's step: located at its instruction
            self.findings.append(Finding("error", "CP301", (f"{what}: the pose is not reachable" if program else
                                                            f"task `{task}`: the {what} pose is not reachable")
                                         + " (see `cellplan reach`)", robot=self.robot.name,
                                         task=None if program else task,
                                         step=what.split(" (")[0] if program else None))
        return q

    def ptp(self, q0, q1, scale):
        key = ("ptp", q0.tobytes(), q1.tobytes(), scale)
        f = self.speed.get(key, 1.0)  # a reduced-speed zone's slow-down (sim.plan.SpeedPlan)
        if (key, f) not in self._cache:
            s = scale * self.robot.speed_override
            lim = self.lim
            if f != 1.0:  # f of the speed it reached: a move that never reaches its speed limits slows down too
                if (key, 1.0) not in self._cache:
                    base = joint_move(q0, q1, lim, s, self.profile)
                    base.key = key
                    self._cache[(key, 1.0)] = base
                reached = float(np.max(self._cache[(key, 1.0)].rate_bounds()[1] / (lim.velocity * s), initial=0.0))
                s *= min(reached, 1.0) if reached > 0 else 1.0
            mv = joint_move(q0, q1, lim, s * f, self.profile)
            mv.key, mv.slowed_for_zone = key, f
            self._cache[(key, f)] = mv
        return self._cache[(key, f)]

    def linear(self, q0, T0w, T1w, task: S.Task, what: str):
        key = ("lin", q0.tobytes(), T0w.tobytes(), T1w.tobytes(), task.speed, task.tcp_speed)
        f = self.speed.get(key, 1.0)
        if (key, f) not in self._cache:
            base = self._cache.get((key, 1.0))
            if base is not None and f != 1.0:  # the same path, re-timed: no IK again
                mv = base.retimed(self.lim, task.tcp_speed, task.speed * self.robot.speed_override * f)
            else:
                mv = linear_move(self.chain, q0, self.base_inv @ T0w, self.base_inv @ T1w, self.lim, task.tcp_speed,
                                 task.speed * self.robot.speed_override * f,
                                 self.cell.cell.checks.reach.min_manipulability)
            mv.key, mv.slowed_for_zone = key, f
            self._cache[(key, f)] = mv
        mv = self._cache[(key, f)]
        if (key, what) not in self._reported:  # once per simulation and step, as the move is first used
            self._reported.add((key, what))
            for frac, msg in mv.problems:
                self.findings.append(Finding("error" if "no joint solution" in msg else "warning", "CP302",
                                             f"task `{task.name}`, {what}: {msg} at {frac * 100:.0f} % of the way",
                                             robot=self.robot.name, task=task.name))
        return mv

    def sphere_time(self, move, radius: float, at_end: bool) -> float:
        """How long ``move`` keeps its TCP within ``radius`` (m) of its end (or start) point, in s."""
        T = move.duration
        if T <= 0 or radius <= 0:
            return 0.0
        t = np.linspace(0.0, T, 81)
        q, _ = move.at(t)
        p = self.kin.tcp(q)[:, :3, 3]
        ref = p[-1] if at_end else p[0]
        inside = np.linalg.norm(p - ref, axis=1) <= radius
        if at_end:
            k = len(t) - 1
            while k > 0 and inside[k - 1]:
                k -= 1
            return float(T - t[k])
        k = 0
        while k < len(t) - 1 and inside[k + 1]:
            k += 1
        return float(t[k])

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

    def steps(self, tasks: list[S.Task], units: int, q_start=None) -> tuple[list[Step], np.ndarray | None]:
        """Every step of ``tasks`` (in order) for units 0..units-1; the joints the program starts from."""
        q = self.home if q_start is None else q_start
        out: list[Step] = []
        poses = {t.name: task_pose_sets(self.cell, t) for t in tasks}
        wanted = []  # every pose of the tasks, solved in one batched call (the motion plan)
        for tp in poses.values():
            for _, H in list(tp.picks) + list(tp.places):
                wanted += [H] + [H @ off for off in (tp.approach, tp.retreat) if off is not None]
            wanted += [H for _, H in tp.vias]
        self.presolve(wanted)
        first = None
        for u in range(units):
            for task in tasks:
                tp = poses[task.name]
                if not tp.picks or not tp.places:
                    continue
                for r in range(task.repeat):
                    i = u * task.repeat + r
                    _, pick = tp.picks[i % len(tp.picks)]
                    _, place = tp.places[i % len(tp.places)]
                    res = self._task_steps(task, u, r, pick, place, tp.approach, tp.retreat, q, tp.vias)
                    if res is None:
                        return out, first
                    steps, q_end, q_first = res
                    if first is None:
                        first = q_first
                    key = ("blend", i % len(tp.picks), i % len(tp.places), task.name,
                           q.tobytes() if q is not None else b"")
                    if task.blend > 0:
                        if key not in self._cache:
                            self._cache[key] = [x.overlap for x in self.blended(steps, task.blend)]
                        from dataclasses import replace

                        steps = [replace(x, overlap=o) for x, o in zip(steps, self._cache[key])]
                    if out and task.blend > 0 and out[-1].move is not None and steps and steps[0].move is not None:
                        prev = self.blended([out[-1], steps[0]], task.blend)[0]
                        out[-1] = prev
                    out += steps
                    q = q_end
        return out, first

    def _task_steps(self, task, u, r, pick, place, approach, retreat, q, vias=()):
        cell = self.cell
        grip = cell.gripper(task.gripper or self.robot.tool.gripper) if (task.gripper or self.robot.tool.gripper) \
            else None
        pts = {"pick": pick, "place": place}
        out = []
        q_first = None
        for side in ("pick", "place"):
            if side == "place" and vias:  # the via points, in order, between the pick retreat and the place
                for k, (label, Hv) in enumerate(vias):
                    qv = self.solve(Hv, q, task.name, label)
                    if qv is None:
                        return None
                    kind = task.via[k].motion or task.motion
                    if kind == "linear":
                        mv = self.linear(q, self.tcp_at(q), Hv, task, f"move to {label}")
                    else:
                        mv = self.ptp(q, qv, task.speed)
                    out.append(Step(self.robot.name, task.name, u, r, label, kind, mv.duration, mv))
                    q = mv.q1
            H = pts[side]
            H_app = H @ approach if approach is not None else None
            H_ret = H @ retreat if retreat is not None else None
            ref = q if q is not None else np.zeros(self.chain.dof)
            target_first = H_app if H_app is not None else H
            q_a = self.solve(target_first, ref, task.name, f"{side} approach" if H_app is not None else side)
            if q_a is None:
                return None
            q_p = self.solve(H, q_a, task.name, side) if H_app is not None else q_a
            if q_p is None:
                return None
            if q is None:
                q = q_a  # no home: the program starts at the first pose
                q_first = q_a
            gate_name = (task.source if side == "pick" else task.to) or ""
            gate = Gate("source" if side == "pick" else "place", gate_name, u)
            long_kind = task.motion
            if long_kind == "linear":
                T_now = self.tcp_at(q)
                mv = self.linear(q, T_now, target_first, task, f"move to the {side}")
            else:
                mv = self.ptp(q, q_a, task.speed)
            first_gate = Gate("after", ",".join(task.after), u) if side == "pick" and task.after and r == 0 else None
            out.append(Step(self.robot.name, task.name, u, r, f"to {side}" + (" approach" if H_app is not None else ""),
                            long_kind, mv.duration, mv, gate=first_gate))
            q = mv.q1
            if H_app is not None:
                mv = self.linear(q, H_app, H, task, f"approach to the {side}")
                out.append(Step(self.robot.name, task.name, u, r, f"{side} approach", "linear", mv.duration, mv,
                                gate=gate))
                q = mv.q1
                gate = None
            t_act = (grip.close_time if side == "pick" else grip.open_time) if grip is not None else 0.0
            station = Gate("source" if side == "pick" else "place", gate_name, u)
            out.append(Step(self.robot.name, task.name, u, r, "grip" if side == "pick" else "release",
                            "grip" if side == "pick" else "release", float(t_act), gate=gate,
                            done=None if H_ret is not None else station))
            if H_ret is not None:
                mv = self.linear(q, H, H_ret, task, f"retreat from the {side}")
                out.append(Step(self.robot.name, task.name, u, r, f"{side} retreat", "linear", mv.duration, mv,
                                done=station))
                q = mv.q1
        if task.dwell > 0:
            out.append(Step(self.robot.name, task.name, u, r, "dwell", "dwell", float(task.dwell)))
        return out, q, q_first


def program_steps(b: ProgramBuilder, units: int) -> list[Step]:
    """The steps of the robot's explicit `program`, run once per unit.

    ``move`` goes to a frame (a FEEDER moves to its pick pose of that unit, cyclically) or to
    joint values, PTP or linear; ``grip``/``release`` take the gripper's times; ``wait`` waits
    for a signal another program ``set``s in the same unit, or for a station (a conveyor
    stop's part, a feeder's part, a rotating table in position); ``set`` raises a signal.
    """
    from .. import units as U
    from ..model import frames as F
    from ..reach.taskposes import feeder_poses

    cell, robot = b.cell, b.robot
    grip = cell.gripper(robot.tool.gripper) if robot.tool.gripper else None
    feeders = {f.name: f for f in cell.feeders}
    table = F.frame_table(cell)
    defaults = U.defaults_for(cell.cell.units.length, cell.cell.units.angle)
    name = "program"
    q = b.home
    out: list[Step] = []
    pending: Gate | None = None  # a wait's gate goes on the next step (the robot waits where it stands)
    picks = {f: feeder_poses(cell, feeders[f], table=table) for f in {i.move.to for i in robot.program
                                                                       if i.move is not None and i.move.to in feeders}}

    def target(mv_def, u):
        """The world pose a move to a frame goes to in unit ``u`` (a feeder's picks in turn), moved by its offset."""
        if mv_def.to in feeders:
            H = picks[mv_def.to][u % len(picks[mv_def.to])][1]
        else:
            H = F.resolve(cell, mv_def.to, table)
        if mv_def.offset:
            H = H @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -mv_def.offset], [0, 0, 0, 1.0]])
        return H

    cycle = max([len(p) for p in picks.values()] + [1])  # the targets repeat after this many units
    b.presolve([target(i.move, u) for u in range(min(units, cycle)) for i in robot.program
                if i.move is not None and i.move.joints is None])
    for u in range(units):
        for k, ins in enumerate(robot.program):
            label = f"step {k + 1}"  # the instruction's index; findings carry its file line
            if ins.move is not None:
                mv_def = ins.move
                if mv_def.joints is not None:
                    q1 = np.array([U.parse_quantity(v, "angle" if kind == "R" else "length", defaults)
                                   for v, kind in zip(mv_def.joints, b.chain.kinds)], dtype=float)
                    H = b.tcp_at(q1)
                else:
                    H = target(mv_def, u)
                    q1 = b.solve(H, q if q is not None else np.zeros(b.chain.dof), name, f"{label} ({mv_def.to})")
                    if q1 is None:
                        return out
                if q is None:
                    q = q1
                if mv_def.motion == "linear":
                    task = S.Task.model_construct(name=f"{name} {label}", robot=robot.name, speed=mv_def.speed,
                                                  tcp_speed=mv_def.tcp_speed)
                    mv = b.linear(q, b.tcp_at(q), H, task, "the move")
                else:
                    mv = b.ptp(q, q1, mv_def.speed)
                out.append(Step(robot.name, name, u, 0, f"{label}: move to {mv_def.to or 'joints'}", mv_def.motion,
                                mv.duration, mv, gate=pending))
                q = mv.q1
            elif ins.grip or ins.release:
                kind = "grip" if ins.grip else "release"
                t = (grip.close_time if ins.grip else grip.open_time) if grip is not None else 0.0
                out.append(Step(robot.name, name, u, 0, f"{label}: {kind}", kind, float(t), gate=pending))
            elif ins.dwell is not None:
                out.append(Step(robot.name, name, u, 0, f"{label}: dwell", "dwell", float(ins.dwell), gate=pending))
            elif ins.wait is not None:
                is_station = ins.wait in feeders or any(ins.wait == f"{c.name}.{s.name}" for c in cell.conveyors
                                                       for s in c.stops)
                gate = Gate("source" if is_station else "signal", ins.wait, u)
                out.append(Step(robot.name, name, u, 0, f"{label}: wait {ins.wait}", "dwell", 0.0, gate=gate,
                                done=gate if is_station else None))
                continue
            elif ins.set is not None:
                out.append(Step(robot.name, name, u, 0, f"{label}: set {ins.set}", "dwell", 0.0,
                                done=Gate("signal", ins.set, u), gate=pending))
            pending = None
    return out
