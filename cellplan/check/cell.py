"""`cellplan check` of one cell: validate → reach → assembly → simulate (certified collisions and safety) →
requirements, every result a located finding (docs/ci.md).

Pure apart from reading the cell file: returns the findings; the CLI renders them.
"""

from __future__ import annotations

import math

from dataclasses import dataclass, field

from ..errors import CellplanError, Finding, Severity
from ..model import LoadResult
from ..run import CellRun
from ..collision.cycle import clearance_asked, clearance_class

STAGES = ("validate", "reach", "assembly", "simulate", "requirements")
E, W = Severity.ERROR, Severity.WARNING


@dataclass(frozen=True)
class StageRun:
    """A stage of `check` and why it did not run (None: it ran)."""

    stage: str
    skipped: str | None = None


@dataclass(frozen=True)
class RobotPoses:
    """The reach verdicts of one robot's poses (reach.verdicts.PoseCheck)."""

    robot: str
    checks: list


@dataclass(frozen=True)
class ProductPlan:
    """A product's assembly verdict: feasible, and the best sequence (or why not)."""

    product: str
    feasible: bool
    text: str


@dataclass(frozen=True)
class RequirementRow:
    """One judged requirement of the cell report: what it asks, what the run gave, and whether that passes."""

    requirement: str
    asked: str
    got: str
    passed: bool
    value: float | None = None  # what the run gave, SI (``unit``); None when not computed (``reason``)
    limit: float | None = None  # what the requirement asks, SI
    unit: str = ""  # s, m or count
    bound: float | None = None  # clearance: the proven lower bound the verdict rests on, m
    reason: str | None = None  # why ``value`` is None

    @property
    def verdict(self) -> str:
        """pass, fail, or not judged (nothing computed to judge: not a pass either)."""
        return "not judged" if self.value is None else "pass" if self.passed else "fail"


@dataclass
class CellCheck:
    """What `check` found and computed for one cell file: its findings, the stages run, and each stage's result
    (the cell report reads these)."""

    path: str
    findings: list[Finding] = field(default_factory=list)
    stages: list[StageRun] = field(default_factory=list)
    cell: object = None  # model.schema.Cell, None when the file does not load
    reach: list[RobotPoses] = field(default_factory=list)
    assembly: list[ProductPlan] = field(default_factory=list)
    run: CellRun | None = None  # the cell run: motion plan, cycle, safety
    plan_reach: dict | None = None  # robot -> (x, y, radius) m for the layout figure
    requirements: list[RequirementRow] = field(default_factory=list)
    finding_stages: list[str] = field(default_factory=list)  # the stage running when each finding was found
    payload: list = field(default_factory=list)  # model.payload.PayloadUse per robot (also of a cell with errors)

    @property
    def sim(self):
        """The simulated cycle (sim.simulate.SimResult), or None."""
        return self.run.sim if self.run is not None else None

    @property
    def safety(self):
        """The safety report (safety.report.SafetyReport), or None."""
        return self.run.safety if self.run is not None else None


def check_cell(loaded: LoadResult, only=None, skip=(), workspace=None, progress=None,
               series: int = 0) -> CellCheck:
    """Every finding of the cell ``loaded`` (cellplan.load.load_checked of its file: the validate stage's findings):
    the stages of :data:`STAGES` in ``only`` (default all) less ``skip``.

    ``workspace``: chain -> workspace model (the CLI's cached builder), for `requirements.boundary_margin`.
    ``progress``: (fraction, text) callback told which stage runs. ``series``: closest pairs to sample over the
    cycle (the cell report's clearance figure). The stages that ran and those that did not (and why) are in the
    result's ``stages``.
    """
    path = str(loaded.path)
    got = CellCheck(path)
    out, stages = got.findings, got.stages
    want = [s for s in STAGES if (only is None or s in only) and s not in skip]
    stages += [StageRun(s, "left out by --only/--skip") for s in STAGES if s not in want and s != "validate"]
    res = loaded
    out += list(res.findings)
    if res.cell is not None:
        from ..model.payload import payload_use

        got.payload = payload_use(res.cell)
    now = ["validate"]  # the stage running: every finding is tagged with it (JUnit: a test case per stage)
    got.finding_stages += [now[0]] * len(out)
    stages.append(StageRun("validate"))
    if res.cell is None or any(f.severity is E for f in out):
        errors = sorted({f.code for f in out if f.severity is E})
        for stage in want:  # a stage that did not run is never a silent pass (waived errors or not)
            if stage != "validate":
                stages.append(StageRun(stage, "the file has errors"))
                out.append(Finding(E, "CP409", f"stage `{stage}` did not run: the file has errors "
                                   f"({', '.join(errors)}); nothing it checks is a pass", path))
                got.finding_stages.append(stage)
        return got
    cell, doc = res.cell, res.document
    got.cell = cell

    from ..model.locate import locator

    locate = locator(cell, doc, path)

    def at(section: str, name: str | None):
        return locate(section, name)[1:]

    def add(sev, code, msg, loc=(None, None), key="", hint="", related=(), **about):
        out.append(Finding(sev, code, msg, path, loc[0], loc[1], key, hint, related, **about))
        got.finding_stages.append(now[0])

    req = cell.requirements

    def rsev(name):
        return W if req.severity.get(name) == "warning" else E

    def req_loc(*names):
        if not doc:
            return (None, None)
        loc = doc.locate_key(("requirements", *names))
        return loc if loc != (None, None) or len(names) == 1 else doc.locate_key(("requirements", names[0]))

    moves = bool(cell.tasks or any(r.program for r in cell.robots))
    for stage, why in (("reach", None), ("assembly", None if cell.products else "no products"),
                       ("simulate", None if moves else "no tasks or robot programs"), ("requirements", None)):
        if stage in want:
            stages.append(StageRun(stage, why))
    try:
        run = None
        if "simulate" in want and moves:  # first: reach judges the poses at the joints the run moves to
            from ..run import RunOptions, run_cell

            now[0] = "simulate"
            run = run_cell(cell, RunOptions(series=series), progress)
        if "reach" in want:
            now[0] = "reach"
            got.reach = _reach(cell, add, at, req, rsev, req_loc, workspace, run)
        if "assembly" in want and cell.products:
            now[0] = "assembly"
            got.assembly = _assembly(cell, add, at, req, rsev, req_loc)
        if run is not None:
            now[0] = "simulate"
            got.run = _simulate(cell, add, at, req, rsev, req_loc, locate, run)
            if series:
                from ..reach.cells import plan_reach

                got.plan_reach = plan_reach(cell)
            got.requirements += _requirement_rows(cell, got.run)
        if "requirements" in want and req.iso9283:
            now[0] = "requirements"
            got.requirements += _iso9283(cell, add, req, rsev, req_loc, workspace)
    except CellplanError as exc:
        add(E, "CP400", f"the check could not finish: {exc}")
    return got


def _reach(cell, add, at, req, rsev, req_loc, workspace=None, run=None):
    from ..reach.cells import cell_reach
    from ..sim.program import pose_key

    kept = []
    wanted = workspace if req.boundary_margin is not None else None
    planned = run.plan.planned() if run is not None else None
    from ..reach.taskposes import task_poses

    written = {(p.robot, p.name): p.at for p in task_poses(cell)}  # where the step moving there is written
    for name, _, checks, ws in cell_reach(cell, workspace=wanted, planned=planned, key=pose_key):
        if not checks:
            continue
        if ws is not None and ws.planar:
            ws = None
            add(W, "CP407", f"{name}: a planar robot's workspace has no volume; `requirements.boundary_margin` "
                "is not checked", at("robots", name))
        kept.append(RobotPoses(name, checks))
        for c in checks:
            w = written.get((name, c.name))
            loc = at("tasks", c.task) if c.task else at("path", w) if w else at("targets", c.name)
            if loc == (None, None):
                loc = at("robots", name)
            if c.severity == "error":
                add(E, "CP410", f"{name}: pose `{c.name}` {c.verdict}: {c.reason}", loc)
            elif c.severity == "warning":
                add(W, "CP411", f"{name}: pose `{c.name}` {c.verdict}: {c.reason}", loc)
            if c.ok or c.severity == "warning":
                if req.joint_margin is not None and c.joint_margin is not None and c.joint_margin < req.joint_margin:
                    add(rsev("joint_margin"), "CP401", f"{name}: pose `{c.name}` is {math.degrees(c.joint_margin):.1f}° "
                        f"from a joint limit; `requirements.joint_margin` asks {math.degrees(req.joint_margin):.1f}°",
                        loc)
                if req.manipulability is not None and c.manipulability is not None \
                        and c.manipulability < req.manipulability:
                    add(rsev("manipulability"), "CP402", f"{name}: pose `{c.name}` has manipulability "
                        f"{c.manipulability:.4g} < {req.manipulability:g} (`requirements.manipulability`)", loc)
            if ws is not None and c.oriented_margin is not None and c.oriented_margin < req.boundary_margin:
                d = ", ".join(f"{v:.2f}" for v in c.oriented_direction)
                add(rsev("boundary_margin"), "CP407", f"{name}: pose `{c.name}` becomes unreachable with its "
                    f"orientation {c.oriented_margin * 1e3:.0f} mm away (moving along [{d}], base frame); "
                    f"`requirements.boundary_margin` asks {req.boundary_margin * 1e3:.0f} mm", loc)
            elif ws is not None and c.oriented_margin is None and c.boundary_distance is not None \
                    and c.boundary_distance < req.boundary_margin:
                add(rsev("boundary_margin"), "CP407", f"{name}: pose `{c.name}` is {c.boundary_distance * 1e3:.0f} mm "
                    f"inside the workspace boundary; `requirements.boundary_margin` asks "
                    f"{req.boundary_margin * 1e3:.0f} mm", loc)
    return kept


def _assembly(cell, add, at, req, rsev, req_loc):
    from ..assembly.plan import plan
    from ..assembly.problem import problem_from_product
    from ..errors import Infeasible

    kept = []
    for p in cell.products:
        try:
            pl = plan(problem_from_product(p, cell), 1, 1)
            kept.append(ProductPlan(p.name, True, _best_sequence(pl)))
        except Infeasible as exc:
            sev = rsev("assembly") if req.assembly == "feasible" else W
            add(sev, "CP406", f"product `{p.name}`: {exc}", at("products", p.name))
            kept.append(ProductPlan(p.name, False, str(exc)))
    return kept


def _best_sequence(pl) -> str:
    if not pl.sequences:
        return f"feasible ({pl.method})"
    cost, steps = pl.sequences[0]
    if not steps:
        return f"feasible: nothing to join ({pl.method})"
    return (f"feasible: best sequence of {len(steps)} task{'s' if len(steps) > 1 else ''}, cost {cost:g} ({pl.method}; "
            "`cellplan assembly` details it)")


def _simulate(cell, add, at, req, rsev, req_loc, locate, run):
    from ..model.locate import located

    res, rep = run.sim, run.safety
    for f in run.findings:
        if f.severity == "info":
            continue
        f = located(f, locate)
        add(f.severity, f.code, f.message + f.during(), (f.line, f.column), related=f.related, robot=f.robot,
            task=f.task, step=f.step, element=f.element)
    if req.takt is not None and (res.cycle_time is None or not res.does_work):
        add(rsev("takt"), "CP403", "`requirements.takt` is not judged: "
            + ("the cycle does no work (CP305)" if res.cycle_time is not None else "the simulation gives no cycle time "
               "(fewer than two units finished)") + "; what was not measured is not a pass", req_loc("takt"))
    elif req.takt is not None and res.cycle_time > req.takt + 1e-9:
        add(rsev("takt"), "CP403", f"cycle time {res.cycle_time:.3f} s is over `requirements.takt` {req.takt:.3f} s "
            f"(bottleneck: {res.bottleneck})", req_loc("takt"))
    for c in rep.collision.clearance:
        cls = clearance_class(cell, c.a, c.b)
        asked = clearance_asked(req, cls)
        if asked is None or c.lower_bound >= asked:
            continue  # proven
        what = "`requirements.clearance`" + ("" if isinstance(req.clearance, float) else f" ({cls})")
        if c.min_distance < asked:
            msg = (f"{c.a} and {c.b} come within {c.min_distance * 1e3:.1f} mm (at {c.time:.3f} s); {what} asks "
                   f"{asked * 1e3:.0f} mm")
        else:  # the tolerance of the minimum straddles the requirement: not shown, so not a pass
            msg = (f"{c.a} and {c.b}: proven only ≥ {c.lower_bound * 1e3:.2f} mm apart (closest sample "
                   f"{c.min_distance * 1e3:.2f} mm); {what} asks {asked * 1e3:.0f} mm")
        loc = at("obstacles", str(c.b))
        add(rsev("clearance"), "CP404", msg, loc if loc != (None, None) else
            req_loc("clearance", *([] if isinstance(req.clearance, float) else [cls])))
    if req.safety_margin is not None:
        for d in rep.distances:
            if d.actual is not None and d.actual < d.required + req.safety_margin:
                dev = cell.safety.device(d.device)  # a figure's device (SCANNER@SET: the scanner)
                add(rsev("safety_margin"), "CP405", f"`{d.device}` is {d.actual * 1e3:.0f} mm from the hazard: "
                    f"{(d.actual - d.required) * 1e3:.0f} mm beyond ISO 13855's {d.required * 1e3:.0f} mm, "
                    f"`requirements.safety_margin` asks {req.safety_margin * 1e3:.0f} mm",
                    at(f"safety.{dev.section}", dev.name))
    return run


def _requirement_rows(cell, run) -> list[RequirementRow]:
    """The judged requirements of the cell run, for the cell report."""
    req, res, rep = cell.requirements, run.sim, run.safety
    rows = []
    if req.takt is not None and res.cycle_time is not None and res.does_work:
        rows.append(RequirementRow("takt", f"≤ {req.takt:.3f} s", f"{res.cycle_time:.3f} s",
                                   res.cycle_time <= req.takt + 1e-9, res.cycle_time, req.takt, "s"))
    elif req.takt is not None:  # CP403: what was not measured is not a pass
        why = res.cycle_time_reason or "no cycle time"
        rows.append(RequirementRow("takt", f"≤ {req.takt:.3f} s", f"not judged: {why}", False, None, req.takt, "s",
                                   reason=why))
    for cls in ("environment", "robot", "self"):
        asked = clearance_asked(req, cls)
        got = [c for c in rep.collision.clearance if clearance_class(cell, c.a, c.b) == cls
               and math.isfinite(c.min_distance)]  # a pair never measured (never both in the cell) has no figure
        if asked is None or not got:
            continue
        m, lb = min(c.min_distance for c in got), min(c.lower_bound for c in got)
        rows.append(RequirementRow(f"clearance ({cls})", f"≥ {asked * 1e3:.0f} mm",
                                   f"{m * 1e3:.1f} mm (proven ≥ {lb * 1e3:.1f})", lb >= asked, m, asked, "m", lb))
    if req.safety_margin is not None:
        for d in rep.distances:
            if d.actual is not None:
                need = d.required + req.safety_margin
                rows.append(RequirementRow(f"safety margin ({d.device})", f"≥ {need * 1e3:.0f} mm",
                                           f"{d.actual * 1e3:.0f} mm", d.actual >= need, d.actual, need, "m"))
    return rows


def _iso9283(cell, add, req, rsev, req_loc, workspace) -> list[RequirementRow]:
    """The virtual ISO 9283 test of the requirement's robot against its spec (docs/iso9283.md)."""
    import numpy as np

    from ..iso.evaluate import Status, check_spec, evaluate
    from ..iso.measurements import parse_measurements
    from ..iso.plan import plan_test
    from ..iso.virtual_test import measurements_csv, virtual_test
    from ..kinematics.robot import robot_kinematics
    from ..reach.taskposes import task_poses
    from ..reach.verdicts import RobotReach
    from ..safety.keepout import keep_outs
    from ..yamlio import load as load_yaml

    loc = req_loc("iso9283")
    names = [r.name for r in cell.robots]
    name = req.iso9283_robot or (names[0] if len(names) == 1 else None)
    if name not in names:
        add(E, "CP408", "`requirements.iso9283`: name the robot in `requirements.iso9283_robot` (robots: "
            f"{', '.join(names)})", loc)
        return []
    doc = load_yaml(req.iso9283)
    spec = doc.data if isinstance(doc.data, dict) and not doc.findings else None
    if spec is None or check_spec(spec):
        add(E, "CP408", f"`requirements.iso9283`: {req.iso9283} is not a valid spec (see `iso9283 evaluate --spec`)",
            loc)
        return []
    r = cell.robot(name)
    kin = robot_kinematics(r, cell)
    centroid = (lambda: workspace(kin.tcp_chain).centroid(dexterous=True)) if workspace is not None else None
    plan = plan_test(kin, [np.pi, 0.0, 0.0], None, [p.pose[:3, 3] for p in task_poses(cell, name)], centroid,
                     RobotReach(kin).reach_range[1], keep_outs(cell, name))
    vt = virtual_test(cell, r, plan.points, plan.rotation)
    m = parse_measurements(measurements_csv(vt), "<virtual test>")
    commands = {k: (tuple(v), tuple(plan.rpy)) for k, v in plan.points.items()}
    v = evaluate(m, commands, spec)["verdict"]
    row = RequirementRow(f"ISO 9283 virtual test ({name})", f"{v.stated} stated characteristics",
                         f"{v.count(Status.PASS)} pass", v.passed, v.count(Status.PASS), v.stated, "count")
    for c in v.checks:
        if c.status is Status.FAIL:
            add(rsev("iso9283"), "CP408", f"virtual ISO 9283 test of {name}: {c.characteristic} = {c.value:.4f} "
                f"{c.unit} exceeds the spec's {c.limit:.4f} {c.unit}", loc)
        elif not c.passed:
            add(W, "CP408", f"virtual ISO 9283 test of {name}: {c.characteristic} {c.status.value} (the virtual test "
                "does not give it: not a pass)", loc)
    return [row]
