"""The `cellplan` command line: a thin click layer over the library.

Exit codes are decided here only: 0 all good, 1 the command ran and found
problems, 2 the input could not be loaded or the arguments are wrong. Heavy
modules are imported inside the commands that need them.
"""

from __future__ import annotations

import functools
import json
import os
import sys

import click

from . import __version__
from .errors import EXIT_INPUT, EXIT_OK, EXIT_PROBLEMS, CellplanError, UsageError, exit_code_for


def _fail(exc: BaseException) -> None:
    findings = getattr(exc, "findings", None) or []
    click.echo(f"cellplan: {exc}", err=True)
    for f in findings[:50]:
        click.echo(f"  {f.text()}", err=True)
    if len(findings) > 50:
        click.echo(f"  ... and {len(findings) - 50} more", err=True)
    sys.exit(exit_code_for(exc))


def command(fn):
    """Map cellplan errors (and stray exceptions) to messages and exit codes."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            code = fn(*args, **kwargs)
        except CellplanError as exc:
            _fail(exc)
        except (click.exceptions.Exit, click.ClickException, SystemExit, KeyboardInterrupt):
            raise
        except Exception as exc:  # noqa: BLE001 - never show a traceback to a user
            if os.environ.get("CELLPLAN_DEBUG"):
                raise
            click.echo(f"cellplan: internal error: {type(exc).__name__}: {exc}\n"
                       "  (this is a bug in cellplan; set CELLPLAN_DEBUG=1 to see the traceback)", err=True)
            sys.exit(EXIT_INPUT)
        sys.exit(code or EXIT_OK)

    return wrapper


def emit_json(obj) -> None:
    click.echo(json.dumps(obj, indent=2, allow_nan=False))


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(__version__, prog_name="cellplan")
def cli():
    """Plan and test industrial robot cells described in YAML.

    \b
    Exit codes: 0 all good; 1 the command ran and found problems;
    2 the input could not be loaded or the arguments are wrong.
    """


# --------------------------------------------------------------------------- #


@cli.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--format", "fmt", type=click.Choice(["text", "json", "junit", "github"]), default="text",
              show_default=True, help="Output format.")
@click.option("--strict", is_flag=True, help="Warnings fail too.")
@command
def validate(files, fmt, strict):
    """Check cell files: syntax, schema, references, geometry files.

    Prints every problem of every file as FILE:LINE:COL: message.
    """
    from .errors import Finding, InputError, Severity
    from .model import load_cell
    from .render import findings as R
    from .render.text import use_colour

    results = []
    unreadable = False
    for path in files:
        try:
            res = load_cell(path)
            results.append((path, res.findings))
        except InputError as exc:
            unreadable = True
            found = exc.findings or [Finding(Severity.ERROR, "CP002", str(exc).split(": ", 1)[-1], path)]
            results.append((path, found))
    if fmt == "text":
        click.echo(R.as_text(results, strict, use_colour()))
    else:
        click.echo(R.FORMATS[fmt](results, strict))
    if unreadable:
        return EXIT_INPUT
    return EXIT_OK if all(R.file_ok(f, strict) for _, f in results) else EXIT_PROBLEMS


@cli.command()
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to a file instead of stdout.")
@command
def schema(output):
    """Print the JSON Schema (draft 2020-12) of cell files, for editors."""
    from .model.jsonschema import cell_schema
    from .io import write_atomic

    text = json.dumps(cell_schema(), indent=2)
    if output:
        write_atomic(output, text + "\n")
    else:
        click.echo(text)


# --------------------------------------------------------------------------- #


def _pick_robot(cell, name):
    names = [r.name for r in cell.robots]
    if name is None:
        if len(names) == 1:
            return cell.robots[0]
        raise UsageError("the cell has " + (f"robots {', '.join(names)}; choose one with --robot" if names
                                            else "no robots"))
    try:
        return cell.robot(name)
    except KeyError:
        raise UsageError(f"no robot `{name}` in the cell; robots: {', '.join(names) or 'none'}") from None


def _parse_numbers(text: str, what: str) -> list[float]:
    try:
        vals = [float(v) for v in text.replace(";", ",").split(",") if v.strip()]
    except ValueError:
        raise UsageError(f"{what} must be numbers separated by commas, got {text!r}") from None
    return vals


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--joints", required=True, help="Joint values q1,q2,... (deg or rad for R joints, cell length unit for T).")
@click.option("--units", type=click.Choice(["deg", "rad"]), default="deg", show_default=True,
              help="Unit of rotational joint values.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def fk(cell_file, robot, joints, units, as_json):
    """Forward kinematics: TCP and flange poses for the given joint values."""
    from .model import require_cell, robot_kinematics
    from .render import poses

    cell = require_cell(cell_file)
    r = _pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    values = _parse_numbers(joints, "--joints")
    if len(values) != kin.dof:
        raise UsageError(f"robot `{r.name}` has {kin.dof} joints, --joints gave {len(values)} values")
    result = poses.fk_result(kin, values, units, cell.cell.units.length)
    if as_json:
        emit_json(result)
    else:
        click.echo(poses.fk_text(result, cell.cell.units.length))
    return EXIT_OK if result["within_limits"] else EXIT_PROBLEMS


def _pose_from_text(text: str, cell_units: str):
    from .model.frames import pose_matrix
    from .model.schema import Pose

    vals = _parse_numbers(text, "--pose")
    if len(vals) != 6:
        raise UsageError(f"--pose takes x,y,z,roll,pitch,yaw (6 numbers), got {len(vals)}")
    return pose_matrix(Pose.model_validate({"xyz": vals[:3], "rpy": vals[3:]},
                                           context={"units": _units(cell_units)}))


def _units(length: str):
    from .units import defaults_for

    return defaults_for(length, "deg")


def read_poses_csv(path: str):
    """(names, (N, 4, 4) world poses) from a CSV with name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg."""
    import csv

    from .errors import InputError
    from .transforms import pose_to_matrix

    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            text = fh.read(8 * 1024 * 1024)
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from None
    dialect = csv.excel
    first = text.splitlines()[0] if text else ""
    if first.count(";") > first.count(","):
        dialect = csv.excel
        dialect.delimiter = ";"  # noqa
    rows = list(csv.reader(text.splitlines(), delimiter=";" if first.count(";") > first.count(",") else ","))
    if not rows:
        raise InputError(f"{path}:1:1: empty file; expected a header name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg")
    header = [h.strip().lower() for h in rows[0]]
    need = ["name", "x_mm", "y_mm", "z_mm", "roll_deg", "pitch_deg", "yaw_deg"]
    missing = [h for h in need if h not in header]
    if missing:
        raise InputError(f"{path}:1:1: missing column(s) {', '.join(missing)}; the header must name "
                         + ",".join(need))
    idx = [header.index(h) for h in need]
    names, poses, errors = [], [], []
    for n, row in enumerate(rows[1:], start=2):
        if not any(c.strip() for c in row):
            continue
        try:
            cells = [row[i].strip() for i in idx]
            vals = [float(c.replace(",", ".")) for c in cells[1:]]
            if not all(map(__import__("math").isfinite, vals)):
                raise ValueError("not finite")
        except (IndexError, ValueError):
            errors.append(f"{path}:{n}:1: row {n} needs a name and six numbers")
            continue
        names.append(cells[0] or f"row{n}")
        xyz = [v * 1e-3 for v in vals[:3]]
        rpy = [__import__("math").radians(v) for v in vals[3:]]
        poses.append(pose_to_matrix(xyz, rpy))
    if errors:
        raise InputError(f"{path}: {len(errors)} bad row(s):\n  " + "\n  ".join(errors[:20]))
    if not poses:
        raise InputError(f"{path}: no poses in the file")
    import numpy as np

    return names, np.array(poses)


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--pose", "pose_text", help="TCP pose x,y,z,roll,pitch,yaw in the world frame (cell units, deg).")
@click.option("--poses", "poses_file", type=click.Path(dir_okay=False),
              help="CSV of poses: name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg (world frame).")
@click.option("--all-turns", is_flag=True, help="List every in-limit 2π variant of each solution.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def ik(cell_file, robot, pose_text, poses_file, all_turns, as_json):
    """Inverse kinematics: every joint solution for TCP poses, or why there is none."""
    from .model import require_cell, robot_kinematics
    from .reach import RobotReach, Thresholds
    from .render import reach as R
    from .render.text import use_colour

    if bool(pose_text) == bool(poses_file):
        raise UsageError("give exactly one of --pose or --poses")
    cell = require_cell(cell_file)
    r = _pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    if pose_text:
        names, T = ["pose"], _pose_from_text(pose_text, cell.cell.units.length)[None]
    else:
        names, T = read_poses_csv(poses_file)
    rr = RobotReach(kin, Thresholds.from_cell(cell))
    checks = rr.check(T, names)
    if as_json:
        emit_json(R.ik_json(r.name, rr.chain, checks, all_turns))
    else:
        click.echo(R.ik_text(r.name, rr.chain, checks, use_colour()))
    return EXIT_OK if all(c.verdict not in ("unreachable", "orientation") for c in checks) else EXIT_PROBLEMS


def _progress(enabled: bool):
    """A progress callback drawing a bar on stderr when it is a terminal."""
    if not enabled or not sys.stderr.isatty():
        return None
    state = {"last": -1}

    def cb(fraction, text):
        pct = int(fraction * 100)
        if pct == state["last"]:
            return
        state["last"] = pct
        bar = "#" * (pct // 4)
        sys.stderr.write(f"\r{text:<22} [{bar:<25}] {pct:3d}%")
        if pct >= 100:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return cb


def _resolution(text: str) -> float:
    from .units import UnitError, parse_quantity

    try:
        value = parse_quantity(text, "length")
    except UnitError as exc:
        raise UsageError(f"--resolution: {exc}") from None
    if not 0.001 <= value <= 0.5:
        raise UsageError("--resolution must be between 1 mm and 500 mm")
    return value


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--resolution", default="10mm", show_default=True, help="Voxel size, e.g. 10mm or 0.02m.")
@click.option("--cone", type=float, default=None,
              help="Dexterity: tool z within this half-angle (deg) of -z; default 30° (≥ 5 joints).")
@click.option("--samples", type=int, default=1_500_000, show_default=True, help="Joint-space samples.")
@click.option("--plot", "plot_file", type=click.Path(dir_okay=False), help="Write the figure (.png or .svg).")
@click.option("--mesh", "mesh_file", type=click.Path(dir_okay=False), help="Write the boundary mesh (.stl, .ply, .obj).")
@click.option("--no-cache", is_flag=True, help="Rebuild even if a cached model exists.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def workspace(cell_file, robot, resolution, cone, samples, plot_file, mesh_file, no_cache, as_json):
    """Reachable and dexterous workspace of a robot (ISO 9946 style)."""
    import math

    from .io import write_atomic
    from .model import require_cell, robot_kinematics
    from .render import workspace as RW
    from .taskposes import task_poses
    from . import workspace as W

    cell = require_cell(cell_file)
    r = _pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    settings = W.Settings(resolution=_resolution(resolution), samples=samples,
                          cone_half_angle=None if cone is None else math.radians(cone))
    if samples < 1000:
        raise UsageError("--samples must be at least 1000")
    chain = kin.tcp_chain
    ws, cached = W.load_or_build(chain, settings, _progress(not as_json), use_cache=not no_cache)
    import numpy as np

    pts = [tf_apply(np.linalg.inv(kin.base), tp.pose[:3, 3]) for tp in task_poses(cell, r.name)]
    summary = RW.summary(r, chain, ws, settings, np.array(pts) if pts else None, cached)
    if plot_file:
        from .render.figures import save

        fig = RW.figure(r.name, ws, summary, np.array(pts) if pts else None)
        write_atomic(plot_file, save(fig, plot_file))
    if mesh_file:
        mesh = ws.boundary_mesh()
        write_atomic(mesh_file, mesh.export(file_type=mesh_file.rsplit(".", 1)[-1].lower()))
    if as_json:
        emit_json(summary)
    else:
        click.echo(RW.text(summary))
    return EXIT_OK


def tf_apply(H, p):
    from .transforms import apply

    return apply(H, p)


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Only this robot.")
@click.option("--workspace/--no-workspace", "use_ws", default=True, show_default=True,
              help="Report the distance to the workspace boundary (builds or loads the cached model).")
@click.option("--resolution", default="20mm", show_default=True, help="Workspace voxel size for the boundary distance.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def reach(cell_file, robot, use_ws, resolution, as_json):
    """Check every task pose of the cell: reachable, oriented, away from limits and singularities."""
    import numpy as np

    from .model import require_cell, robot_kinematics
    from .reach import RobotReach, Thresholds, configuration_changes
    from .render import reach as R
    from .render.text import use_colour
    from .taskposes import task_poses
    from . import workspace as W

    cell = require_cell(cell_file)
    if robot is not None:
        _pick_robot(cell, robot)
    th = Thresholds.from_cell(cell)
    out = []
    for r in cell.robots:
        if robot is not None and r.name != robot:
            continue
        poses = task_poses(cell, r.name)
        kin = robot_kinematics(r, cell)
        rr = RobotReach(kin, th)
        ws = None
        if use_ws and poses:
            ws, _ = W.load_or_build(rr.chain, W.Settings(resolution=_resolution(resolution)), _progress(not as_json))
            if ws.planar:
                ws = None
        checks = rr.check(np.array([p.pose for p in poses]), [p.name for p in poses],
                          [p.tolerance for p in poses], workspace=ws) if poses else []
        for c, p in zip(checks, poses):
            c.task = p.task
        configuration_changes(checks)
        out.append((r.name, rr.chain, checks))
    if as_json:
        emit_json(R.reach_json(out))
    else:
        click.echo(R.reach_text(out, use_colour()))
    bad = any(c.severity == "error" for _, _, cs in out for c in cs)
    return EXIT_PROBLEMS if bad else EXIT_OK


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--product", help="Product name (default: the only product).")
@click.option("--robots", type=int, default=None, help="Robots for the schedule (default: robots of the cell's tasks, at least 1).")
@click.option("--best", "best_k", type=int, default=3, show_default=True, help="How many best sequences.")
@click.option("--export", "export_fmt", type=click.Choice(["graphml", "dot", "json"]), help="Export a graph (with -o).")
@click.option("--plot", "plot_kind", type=click.Choice(["connections", "directed", "andor"]), help="Draw a graph (with -o).")
@click.option("--graph", "graph_kind", type=click.Choice(["connections", "directed", "andor"]), default="andor",
              show_default=True, help="Which graph --export writes.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="File for --export or --plot.")
@click.option("--stability", type=float, default=0.5, show_default=True, help="Penalty per residual DOF.")
@click.option("--gripper-change", type=float, default=0.0, show_default=True, help="Cost of a gripper change.")
@click.option("--robot-change", type=float, default=0.0, show_default=True, help="Cost of a robot change.")
@click.option("--seconds", type=float, default=10.0, show_default=True, help="Time cap of the search beyond the exact limit.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def assembly(cell_file, product, robots, best_k, export_fmt, plot_kind, graph_kind, output, stability,
             gripper_change, robot_change, seconds, as_json):
    """Assembly planning: graphs, counts, best sequences and trees, multi-robot schedule."""
    from . import assembly as A
    from .errors import AnalysisError
    from .io import write_atomic
    from .model import require_cell
    from .render import assembly as RA

    if (export_fmt or plot_kind) and not output:
        raise UsageError("--export and --plot need -o FILE")
    if export_fmt and plot_kind:
        raise UsageError("give --export or --plot, not both (they share -o)")
    if best_k < 1 or (robots is not None and robots < 1):
        raise UsageError("--best and --robots must be at least 1")
    cell = require_cell(cell_file)
    names = [p.name for p in cell.products]
    if product is None:
        if len(names) != 1:
            raise UsageError("the cell has " + (f"products {', '.join(names)}; choose one with --product" if names
                                                 else "no products"))
        prod = cell.products[0]
    else:
        if product not in names:
            raise UsageError(f"no product `{product}`; products: {', '.join(names) or 'none'}")
        prod = cell.products[names.index(product)]
    if robots is None:
        robots = max(1, len({t.robot for t in cell.tasks if t.product in (None, prod.name)}))
    prob = A.problem_from_product(prod, cell, stability, gripper_change, robot_change)
    try:
        pl = A.plan(prob, robots=robots, best=best_k, anytime_seconds=seconds)
    except A.Infeasible as exc:
        if as_json:
            emit_json({"product": prod.name, "feasible": False, "reason": str(exc), "explanation": exc.explanation})
        else:
            click.echo(f"{prod.name}: NOT FEASIBLE: {exc}")
            for sp in exc.explanation.get("splits", []):
                a, b = sp["parts"]
                why = "; ".join(sp["blocked_by"]) or "no common free direction"
                click.echo(f"  {{{', '.join(a)}}} | {{{', '.join(b)}}}: {why}")
        return EXIT_PROBLEMS
    if output:
        try:
            G = RA.graph(pl, plot_kind or graph_kind)
        except ValueError as exc:
            raise AnalysisError(str(exc)) from None
        if export_fmt:
            write_atomic(output, RA.export(G, export_fmt) + "\n")
        else:
            from .render.figures import save

            write_atomic(output, save(RA.figure(G, plot_kind), output))
    if as_json:
        emit_json(RA.plan_json(pl, robots))
    else:
        click.echo(RA.plan_text(pl))
    return EXIT_OK


def main():  # console-script entry point
    cli(prog_name="cellplan")


if __name__ == "__main__":  # pragma: no cover
    main()
