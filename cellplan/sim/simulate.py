"""`cellplan simulate`: the cycle of a cell from its tasks — programs, timeline, cycle time, critical path.

Pure: takes a validated cell, returns a :class:`SimResult`. What is simulated and what
is not is stated in docs/simulate.md.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from ..model import schema as S
from .plan import InterferencePlan, MotionPlan, Pause, SpeedPlan
from ..errors import Finding, Severity
from .program import ProgramBuilder, Step, robot_steps
from .timeline import EQUIPMENT_KINDS, Entry, put_and_picked, schedule, stations

DEFAULT_UNITS = 20
_AT_TIME = re.compile(r" at [0-9.]+ s\)")  # "(put by loader at 85.600 s)": the time of one wait, not its reason


@dataclass(frozen=True)
class RobotUse:
    busy: float  # s: moving, gripping, dwelling
    waiting: float  # s: waiting for a station or another task
    idle: float  # s: before its first and after its last step
    waits: tuple[tuple[str, float], ...]  # (reason, seconds), largest first

    @property
    def utilisation(self) -> float:
        total = self.busy + self.waiting + self.idle
        return self.busy / total if total > 0 else 0.0


@dataclass
class SimResult:
    """The simulated cycle (SI units)."""

    units: int
    unit_times: list[tuple[int, float, float]]  # unit, start s, end s
    cycle_time: float | None  # s, steady state
    steady: bool  # the intervals between finished units repeat
    first_unit: float | None
    takt: float | None
    entries: list[Entry]
    robots: dict[str, RobotUse]  # by robot name
    critical_path: list[Entry]
    bottleneck: str | None
    findings: list[Finding]
    builders: dict[str, ProgramBuilder] = field(default_factory=dict)  # by robot (for trajectories)
    programs: dict[str, list[Step]] = field(default_factory=dict)  # every robot's steps
    makespan: float = 0.0
    latency: dict[str, float] = field(default_factory=dict)  # s of each robot's waits that were signal latency
    stopped: str | None = None  # why the run stopped before its last unit (then there is no cycle time)

    @property
    def cycle_time_reason(self) -> str | None:
        """Why there is no cycle time (None when there is one and the cycle does work)."""
        if self.stopped is not None:
            return self.stopped
        if self.cycle_time is None:
            return ("no unit finished" if not self.unit_times else
                    "fewer than two units finished while every robot still had units to do")
        if not self.does_work:
            return "the cycle does no work (CP305)"
        return None

    def slack(self) -> dict:
        """Entry id -> free slack (s): how much a step could be late without delaying its robot's next step
        (the wait that follows it in its lane; 0 on the critical path and before back-to-back steps)."""
        crit = {e.id for e in self.critical_path}
        out = {}
        by_lane: dict = {}
        for e in self.entries:
            by_lane.setdefault(e.lane, []).append(e)
        for es in by_lane.values():
            es.sort(key=lambda e: (e.start, e.id))
            for a, b in zip(es, es[1:] + [None]):
                if a.kind == "wait":
                    continue
                out[a.id] = 0.0 if a.id in crit or b is None or b.kind != "wait" else b.end - b.start
        return out

    def slowed(self) -> list[tuple[str, str, str, int, float, float, float]]:
        """(robot, task, step, unit, start s, end s, lowest rate) of each stretch a reduced-speed zone re-timed
        (sim.retime: the step's move runs slower than its own profile there; method.md §16)."""
        out = []
        for name in self.programs:
            for e in self.entries:
                if e.lane != name or e.kind == "wait" or e.of is None:
                    continue
                s = e.of
                spans = getattr(s.move, "slowed_spans", None)
                for a, b, rate in (spans() if spans is not None else ()):
                    out.append((name, s.task, s.step, s.unit, e.start + a, e.start + b, rate))
        return sorted(out, key=lambda x: (x[4], x[0]))

    @property
    def units_done(self) -> int:
        return len(self.unit_times)

    @property
    def does_work(self) -> bool:
        """Some robot moves, and the steady state takes time: a cycle of zero seconds makes no units."""
        return self.cycle_time is not None and self.cycle_time > 1e-9 and any(
            s.move is not None and s.duration > 0 for steps in self.programs.values() for s in steps)

    @property
    def units_per_hour(self) -> float | None:
        return 3600.0 / self.cycle_time if self.cycle_time is not None and self.does_work else None

    @property
    def takt_met(self) -> bool | None:
        """None: not judged (no takt, no unit finished, or a cycle that does no work)."""
        if self.takt is None or self.cycle_time is None or not self.does_work:
            return None
        return self.cycle_time <= self.takt + 1e-9


def finished_units(programs: dict, tl, n_units: int, builders: dict) -> tuple[list[int], str | None]:
    """(the units whose every step ran, in order; why the run stopped or None). A unit is finished when the last
    of its steps has run on every robot (method.md §16); a run stops when a robot is stuck (CP303) or its steps end
    before its last unit (a pose it cannot reach, CP301)."""
    last: dict = {}  # robot -> {unit: index of its last step of that unit}
    for r, steps in programs.items():
        for k, st in enumerate(steps):
            last.setdefault(r, {})[st.unit] = k
    units = sorted({u for m in last.values() for u in m})
    done = [u for u in units if all(u in m and m[u] < tl.executed.get(r, 0) for r, m in last.items())
            and u in tl.unit_end]
    if tl.stuck:
        s = tl.stuck[0]
        return done, (f"the cell stops at unit {s.unit + 1} ({s.robot}, {s.task} / {s.step}: waits for "
                      f"{s.waits_for})")
    for r, steps in programs.items():
        have = max((st.unit for st in steps), default=-1)
        full = steps and have == n_units - 1 and not any(f.code == "CP301" for f in builders[r].findings)
        if not full:
            per = sum(1 for st in steps if st.unit == 0)
            whole = have > 0 and sum(1 for st in steps if st.unit == have) == per  # it stopped at a unit's start
            return done, f"the cell stops at unit {have + 2 if whole else max(have, 0) + 1} ({r}: a pose it cannot reach, CP301)"
    return done, None


def cell_cycle(programs: dict, tl, units_done: list[int]) -> tuple[float | None, bool]:
    """(cycle time s, steady?) of the whole cell (method.md §16): each robot's period over
    its own finished units that end while every robot still has units to do (the first robot to end its last step
    closes the window), and the cell's the longest of them. A robot that ran ahead and finished early so never
    leaves the rest of the run to the other robot alone; robots in step (a pipeline) have one period. When a
    robot has fewer than two units in the window (a short run) the cell's unit ends over the whole run give it,
    not steady."""
    done = set(units_done)
    finish: dict = {}
    ends: dict = {}  # robot -> {unit: end of its last step of that unit}
    for e in tl.entries:
        if e.lane in programs and e.kind != "wait":
            finish[e.lane] = max(finish.get(e.lane, 0.0), e.end)
            if e.unit in done:
                m = ends.setdefault(e.lane, {})
                m[e.unit] = max(m.get(e.unit, 0.0), e.end)
    busy = [r for r, p in programs.items() if p and r in finish]
    close = min(finish[r] for r in busy) if len(busy) > 1 else math.inf
    periods, steady = [], True
    for r in busy:
        mine = [t for u, t in sorted(ends.get(r, {}).items()) if t <= close + 1e-9]
        c, st = steady_cycle(mine)
        if c is None:
            break
        periods.append(c)
        steady &= st
    else:
        if periods:
            return max(periods), steady
    c, _ = steady_cycle([tl.unit_end[u] for u in units_done])
    return c, False


def steady_cycle(ends: list[float], max_period: int = 12, max_drain: int = 3) -> tuple[float | None, bool]:
    """(cycle time, steady?) from the finish times of consecutive units.

    The intervals between finished units become periodic once the cell runs in steady
    state: the smallest period p such that every interval of the second half of the run
    equals the one p units later (at least two full periods seen) gives the cycle time as
    the mean interval over the last period; without one, the mean of the second half.
    The last units may finish sooner than the steady rhythm (nothing follows them to wait
    for: the line drains), so up to ``max_drain`` final intervals may be left out, the
    fewest that make the rest periodic.
    """
    d = np.diff(np.asarray(ends, dtype=float))
    if len(d) == 0:
        return None, False
    half = len(d) // 2
    for drain in range(0, max_drain + 1):
        dd = d[:len(d) - drain]
        for p in range(1, max_period + 1):
            if len(dd) - half < 2 * p:
                break
            if np.allclose(dd[half:len(dd) - p], dd[half + p:], atol=1e-6):
                return float(np.mean(dd[-p:])), True
    return float(np.mean(d[half:])), False


def simulate(cell: S.Cell, units: int | None = None, profile: str = "trapezoid", progress=None,
             speed: SpeedPlan | None = None, pauses: dict[str, dict[int, Pause]] | None = None,
             plan: MotionPlan | None = None, interference: InterferencePlan | None = None) -> SimResult:
    """Simulate the cycle of a cell.

    Parameters
    ----------
    cell : Cell
        A validated cell with tasks or robot programs.
    units : int, optional
        Units to run (default `cycle.units`, else until the timeline repeats: 20, then 50 when 20 did not
        reach a steady state).
    profile : {"trapezoid", "jerk_limited"}
        PTP profiles: [P1] trapezoids, or ruckig's jerk-limited ones.
    progress : callable(fraction, text), optional
    speed : SpeedPlan, optional
        Moves slowed down for reduced-speed zones (the cell run's slow-down rounds, cellplan.run).
    pauses : dict, optional
        Robot -> {unit (0-based): Pause}: a stop before the robot's first step of that unit (presence
        scenarios, cellplan.run).
    plan : MotionPlan, optional
        The cell run's motion plan (poses solved once, moves built once); default a new one for ``cell``.
    interference : InterferencePlan, optional
        Interference zones and the moves of ``plan`` that may enter them (the cell run decides them): one robot
        inside at a time. Without it interference zones are not enforced (only cellplan.run knows the geometry).

    Returns
    -------
    SimResult
        Timeline entries (s), per-unit times, the steady-state cycle time (s), per-robot use, the
        critical path, the bottleneck and findings.
    """
    plan = plan if plan is not None else MotionPlan(cell, profile)
    if plan.profile != profile:
        raise ValueError(f"the motion plan was built for {plan.profile} profiles, not {profile}")
    speed = speed if speed is not None else SpeedPlan()
    n_units = units or cell.cycle.units  # each at least 1 when given (the schema's and the CLI's range)
    if n_units is None:
        res = _simulate(cell, DEFAULT_UNITS, plan, progress, speed, pauses, interference)
        return (res if res.steady or res.stopped is not None else
                _simulate(cell, MAX_UNITS, plan, progress, speed, pauses, interference))
    return _simulate(cell, n_units, plan, progress, speed, pauses, interference)


MAX_UNITS = 50


def _simulate(cell: S.Cell, n_units: int, plan: MotionPlan, progress, speed: SpeedPlan, pauses=None,
              interference: InterferencePlan | None = None) -> SimResult:
    progress = progress or (lambda f, t: None)
    findings: list[Finding] = []
    programs, builders = {}, {}
    robots = plan.robots
    for i, r in enumerate(robots):
        progress(i / max(len(robots), 1) * 0.8, f"programs: {r.name}")
        b = plan.builder(r.name)
        b.begin(speed.caps.get(r.name))
        steps = robot_steps(b, n_units)
        findings += b.findings
        if pauses and pauses.get(r.name):
            steps = _with_pauses(steps, pauses[r.name])
        programs[r.name], builders[r.name] = steps, b
    progress(0.85, "timeline")
    first: dict = {}  # zone -> the robot that stands in it from the start (the first of them): it holds it
    order = [x.name for x in robots]
    for z, r in sorted(interference.start_inside if interference is not None else (),
                       key=lambda zr: (zr[0], order.index(zr[1]) if zr[1] in order else len(order))):
        first.setdefault(z, r)
    tl = schedule(programs, stations(cell), n_units, holds(programs, interference), first)
    tasks = {t.name for t in cell.tasks}
    for s in tl.stuck:
        own = _own_later(programs[s.robot], tl.executed.get(s.robot, 0))
        findings.append(Finding(Severity.ERROR, "CP303", f"the cell stops: {s.robot}: {s.task} / {s.step} (unit {s.unit + 1}) "
                                f"waits for {s.waits_for}, which never happens" + (f": {own[0]}" if own else ""),
                                robot=s.robot, task=s.task if s.task in tasks else None, step=s.step or None,
                                hint=own[1] if own else ""))
    units_done, stopped = finished_units(programs, tl, n_units, builders)
    ends = [tl.unit_end[u] for u in units_done]
    cycle, steady = cell_cycle(programs, tl, units_done) if stopped is None else (None, False)
    makespan = max((e.end for e in tl.entries), default=0.0)
    use = {}
    for name in programs:
        mine = [e for e in tl.entries if e.lane == name]
        busy = _covered([(e.start, e.end) for e in mine if e.kind != "wait"])  # a fly-by's overlap once
        waits: dict = {}
        for e in mine:
            if e.kind == "wait":
                why = _AT_TIME.sub(")", e.waits_for) if e.waits_for else e.waits_for  # one reason, whatever the time
                waits[why] = waits.get(why, 0.0) + e.end - e.start
        waiting = sum(waits.values())
        use[name] = RobotUse(busy, waiting, max(makespan - busy - waiting, 0.0),
                             tuple(sorted(waits.items(), key=lambda kv: -kv[1])))
    crit = _critical_path(tl.entries, ends)
    lanes: dict = {}
    for e in crit:
        if e.kind != "wait":
            lanes[e.lane] = lanes.get(e.lane, 0.0) + e.end - e.start
    bottleneck = max(lanes, key=lambda k: lanes[k]) if lanes else None
    takt = cell.cycle.takt
    res = SimResult(n_units, [(u, tl.unit_start[u], tl.unit_end[u]) for u in units_done], cycle, steady,
                    ends[0] if ends else None, takt, tl.entries, use, crit, bottleneck, findings, builders, programs,
                    makespan, tl.latency, stopped)
    puts, picks = put_and_picked(programs)
    for i, f in enumerate(cell.feeders):  # a sink: what the run takes for granted is said (method.md §16)
        unused = [k for k in ("rate", "reload_time") if getattr(f, k) is not None]
        if f.name in puts & picks and f.table is None and f.process is None and unused:
            findings.append(Finding(Severity.WARNING, "CP321", f"`{f.name}`: robots put into it and take from it, so it "
                                    "holds only what was put there: its " + " and ".join(f"`{k}`" for k in unused)
                                    + f" {'is' if len(unused) == 1 else 'are'} not used",
                                    element=("key", ("feeders", i, unused[0])),
                                    hint="leave it out (a handover station), or let the operator fill it: no robot "
                                    "puts into a source"))
        if f.name in puts - picks and f.table is None and f.process is None and f.reload_time is None:
            findings.append(Finding(Severity.INFO, "CP320", f"`{f.name}`: robots put into it and none takes from it, so "
                                    "the operator is taken to empty it: no put waits for a free place there (its "
                                    "`capacity` is not kept), and a part put down is gone when the next part is put "
                                    "in its place", element=("key", ("feeders", i, "name")),
                                    hint="a task or program that picks from it, or `reload_time` for an exchange"))
    if res.cycle_time is not None and not res.does_work:
        moving = any(s.move is not None and s.duration > 0 for p in programs.values() for s in p)
        why = ("its steady state takes 0 s: after the first unit every step is a move to where the robot already is"
               if moving else "no robot moves")
        findings.append(Finding(Severity.WARNING, "CP305", f"the cycle does no work: {why}; no cycle time or takt is judged",
                                robot=next((n for n, p in programs.items() if p), None)))
        if takt is not None:
            findings.append(Finding(Severity.ERROR, "CP304", f"the takt of {takt:.2f} s cannot be judged: the cycle does no "
                                    "work (CP305)", element=("key", ("cycle", "takt"))))
    if takt is not None and res.cycle_time is None:
        findings.append(Finding(Severity.ERROR, "CP304", f"the takt of {takt:.2f} s is not judged: no cycle time "
                                f"({res.cycle_time_reason}); what was not measured is not a pass",
                                element=("key", ("cycle", "takt"))))
    if res.takt_met is False:
        findings.append(Finding(Severity.ERROR, "CP304", f"cycle time {cycle:.2f} s misses the takt of {takt:.2f} s "
                                f"(bottleneck: {bottleneck})", element=("key", ("cycle", "takt"))))
    progress(1.0, "done")
    return res


def _own_later(steps: list, k: int) -> tuple[str, str] | None:
    """Why a robot stuck at its step ``k`` waits for itself, and the fix: what the step waits for (a part put at a
    station, a task to finish) is done by a later step of the same robot."""
    g = steps[k].gate if k < len(steps) else None
    if g is None or g.kind not in ("source", "after"):
        return None
    for s in steps[k + 1:]:
        if s.unit == g.unit and (g.kind == "source" and s.done is not None and s.done.kind == "place"
                                 and s.done.name == g.name or g.kind == "after" and s.task in g.name.split(",")):
            what = f"the part is put at `{g.name}`" if g.kind == "source" else "that task runs"
            return (f"{what} by this robot itself, later (task `{s.task}`)",
                    f"order the robot's tasks (or program) so that `{s.task}` comes before `{steps[k].task}`"
                    + (", or drop the `after:`" if g.kind == "after" else ""))
    return None


def _covered(spans: list) -> float:
    """The time (s) the (start, end) ``spans`` cover together: overlapping ones (moves blended into each other)
    counted once."""
    total, end = 0.0, -math.inf
    for a, b in sorted(spans):
        if b > end:
            total += b - max(a, end)
            end = b
    return total


def holds(programs: dict, interference: InterferencePlan | None) -> dict:
    """Robot → {step index: (zones acquired before it, zones released after it)}: a robot requests an interference
    zone before the first step that may be inside and releases it after the last one of that run of steps, or after
    a move that may be inside but ends outside (a step without a move is inside when the move before it ends
    inside)."""
    out: dict = {}
    if interference is None:
        return out
    for zone, robots in interference.robots.items():
        for r in robots:
            steps = programs.get(r, [])
            inside = interference.inside.get((zone, r), frozenset())
            ends = interference.end_inside.get((zone, r), frozenset())
            flags, end_in = [], []
            last_end = (zone, r) in interference.start_inside  # it stands in the zone before it moves
            for st in steps:
                if st.move is not None and st.duration > 0:
                    flags.append(id(st.move) in inside)
                    last_end = id(st.move) in ends
                else:
                    flags.append(last_end)
                end_in.append(last_end)
            for k, f in enumerate(flags):  # a run ends with a step that leaves the zone (it ends outside)
                if f and (k == 0 or not flags[k - 1] or not end_in[k - 1]):
                    out.setdefault(r, {}).setdefault(k, ([], []))[0].append(zone)
                if f and (k == len(flags) - 1 or not flags[k + 1] or not end_in[k]):
                    out.setdefault(r, {}).setdefault(k, ([], []))[1].append(zone)
    return out


def _with_pauses(steps: list, pauses: dict) -> list:
    """``steps`` with a stop (a dwell) before the first step of each unit named in ``pauses``."""
    from .program import Step

    out, seen = [], set()
    for st in steps:
        if st.unit in pauses and st.unit not in seen:
            seen.add(st.unit)
            p = pauses[st.unit]
            out.append(Step(st.robot, p.reason, st.unit, 0, p.reason, "dwell", float(p.seconds)))
        out.append(st)
    return out


def _critical_path(entries: list[Entry], ends: list[float]) -> list[Entry]:
    """The chain of entries that fixed the finish of the last unit, walked back through each start's cause."""
    if not ends:
        return []
    by_id = {e.id: e for e in entries}
    last = max((e for e in entries if e.kind not in EQUIPMENT_KINDS), key=lambda e: (e.end, e.id))
    path = [last]
    seen = {last.id}
    while path[-1].pred is not None and path[-1].pred not in seen:
        e = by_id[path[-1].pred]
        seen.add(e.id)
        path.append(e)
    return list(reversed(path))


def sample_trajectories(res: SimResult, period: float):
    """Rows (t_s, robot, q (n,) rad / m, tcp (3,) m) every ``period`` s over every robot's motion."""
    rows = []
    for name in res.programs:
        b = res.builders[name]
        q_last = None
        for e in res.entries:
            if e.lane != name or e.kind == "wait" or e.of is None:
                continue
            s = e.of
            if s.move is not None and s.duration > 0:
                t0 = math.ceil(e.start / period) * period
                ts = np.arange(t0, e.end + 1e-12, period)
                if len(ts):
                    q, _ = s.move.at(ts - e.start)
                    tcp = b.kin.tcp(q)[:, :3, 3]
                    rows += [(float(t), name, q[i], tcp[i]) for i, t in enumerate(ts)]
                q_last = s.move.q1
            elif q_last is not None:
                ts = np.arange(math.ceil(e.start / period) * period, e.end + 1e-12, period)
                tcp = b.kin.tcp(q_last)[:3, 3]
                rows += [(float(t), name, q_last, tcp) for t in ts]
    rows.sort(key=lambda r: (r[0], r[1]))
    return rows
