"""The cell run: motion plan → simulate → zones (slow-down rounds) → presence scenarios → safety → :class:`CellRun`.

The motion plan is built once and shared by every simulation of the run: a slow-down round re-times the moves a
reduced-speed zone found too fast (sim.plan.SpeedPlan), a presence scenario adds pauses; neither solves a pose
again. What each stage reads and gives is a typed field of :class:`CellRun`.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model import schema as S
from ..safety.report import SafetyReport, ScenarioTime, assess, scenario_pauses, scenario_time, slow_downs
from ..safety.zones import ZoneResult, interference_plan, zone_report
from ..sim.plan import MotionPlan, SpeedPlan
from ..errors import Finding
from ..sim.simulate import SimResult, simulate
from ..sim.track import robot_tracks

SLOW_ROUNDS = 4  # re-timings for reduced-speed zones at most (each slows only the moves still too fast)


@dataclass(frozen=True)
class RunOptions:
    """How to run a cell: units (None: `cycle.units`, else until steady), PTP profile, collision mode
    (certified | discrete | off), the discrete mode's sample period (s), and how many closest pairs to sample
    over the cycle for the clearance figure."""

    units: int | None = None
    profile: str = "trapezoid"
    collision: str = "certified"
    sample: float = 0.01
    series: int = 0


@dataclass
class CellRun:
    """Everything one run of a cell computed, stage by stage."""

    cell: S.Cell
    options: RunOptions
    plan: MotionPlan  # every robot's solved poses and built moves
    speed: SpeedPlan  # the moves slowed down for reduced-speed zones
    sim: SimResult  # the cycle at those speeds
    zones: list[ZoneResult]  # reduced-speed and monitored zones over that cycle
    scenarios: list[ScenarioTime]
    safety: SafetyReport
    slow_rounds: int = 0  # how many re-timings the zones asked for
    simulations: int = 1  # simulations run (the cycle, its re-timings, one per scenario)

    @property
    def findings(self) -> list[Finding]:
        """The simulation's findings, then the safety checks'."""
        return list(self.sim.findings) + list(self.safety.findings)


def run_cell(cell: S.Cell, options: RunOptions | None = None, progress=None) -> CellRun:
    """Run ``cell`` (a validated cell with tasks or robot programs) through every stage. ``progress``:
    callable(fraction, text)."""
    opt = options or RunOptions()
    progress = progress or (lambda f, t: None)
    plan = MotionPlan(cell, opt.profile)
    speed = SpeedPlan()
    progress(0.0, "motion plan and cycle")
    res = simulate(cell, opt.units, opt.profile, None, speed, None, plan)
    memo: dict = {}  # zone samples of moves met before (the same move in another unit or round)
    tracks = robot_tracks(res)
    zones = zone_report(cell, res, tracks, memo)
    rounds, sims = 0, 1
    while rounds < SLOW_ROUNDS:
        changes = slow_downs(zones)
        if not changes:
            break
        rounds += 1
        progress(0.1 + 0.05 * rounds, f"slowing down for reduced-speed zones (round {rounds})")
        speed = speed.slowed(changes)
        res = simulate(cell, opt.units, opt.profile, None, speed, None, plan)
        tracks = robot_tracks(res)
        zones = zone_report(cell, res, tracks, memo)
        sims += 1
    inter = interference_plan(cell, tracks, memo)
    if inter is not None:  # one robot at a time in each interference zone: the same moves, scheduled again
        progress(0.25, "interference zones")
        res = simulate(cell, opt.units, opt.profile, None, speed, None, plan, inter)
        zones = zone_report(cell, res, robot_tracks(res), memo)
        sims += 1
    scenarios = []
    for sc in cell.scenarios:
        progress(0.3, f"presence scenario {sc.name}")
        n, pauses, lost = scenario_pauses(cell, sc, opt.units)
        scenarios.append(scenario_time(sc, simulate(cell, n, opt.profile, None, speed, pauses, plan, inter), lost))
        sims += 1
    progress(0.4, "collision check" if opt.collision != "off" else "safety distances")
    safety = assess(cell, res, zones, opt.collision, opt.sample, opt.series, speed.factors, scenarios,
                    lambda f: progress(0.4 + 0.55 * f, "collision check"))
    progress(1.0, "done")
    return CellRun(cell, opt, plan, speed, res, zones, scenarios, safety, rounds, sims)
