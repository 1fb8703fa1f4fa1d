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
        from .io import read_poses_csv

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
    if cone is not None and not 0 <= cone <= 180:
        raise UsageError("--cone is a half-angle between 0 and 180 degrees")
    chain = kin.tcp_chain
    ws, cached = W.load_or_build(chain, settings, _progress(not as_json), use_cache=not no_cache)
    import numpy as np

    from .transforms import apply

    pts = [apply(np.linalg.inv(kin.base), tp.pose[:3, 3]) for tp in task_poses(cell, r.name)]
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
        configuration_changes(checks, rr)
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
@click.option("--derive-free", is_flag=True,
              help="Derive the free directions of connections that state none from the parts' shapes (FCL sweeps).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def assembly(cell_file, product, robots, best_k, export_fmt, plot_kind, graph_kind, output, stability,
             gripper_change, robot_change, seconds, derive_free, as_json):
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
    derived = None
    if derive_free:
        from .geometry import derive_product_free_directions

        derived = derive_product_free_directions(prod)
    prob = A.problem_from_product(prod, cell, stability, gripper_change, robot_change, derived)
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
    if derived:
        pl.notes.append("free directions derived from the part shapes: " + "; ".join(
            f"{prob.conns[k].name}: {', '.join(A._dir_text(v) for v in d) or 'none'}" for k, d in sorted(derived.items())))
    if as_json:
        emit_json(RA.plan_json(pl, robots))
    else:
        click.echo(RA.plan_text(pl))
    return EXIT_OK


def _load_yaml_doc(path: str, what: str):
    """A YAML file holding one mapping, as a located :class:`cellplan.yamlio.Document`."""
    from .errors import InputError
    from .yamlio import load

    doc = load(path)
    if doc.findings:
        raise InputError(f"{path}: {what} has errors", doc.findings)
    if not isinstance(doc.data, dict):
        raise InputError(f"{path}:1:1: {what} must be a mapping of keys to values")
    return doc


def _load_yaml_mapping(path: str, what: str) -> dict:
    return _load_yaml_doc(path, what).data


def _template(path):
    from pathlib import Path

    if path is None:
        path = Path(__file__).resolve().parents[1] / "templates" / "reports" / "default.yaml"
        if not path.is_file():
            return {}
    data = _load_yaml_mapping(str(path), "report template")
    if data.get("logo"):  # relative to the template file
        import os

        data["logo"] = os.path.join(os.path.dirname(os.path.abspath(str(path))), str(data["logo"]))
    return data


@cli.group()
def iso9283():
    """ISO 9283 acceptance test: plan the test poses, evaluate tracker measurements."""


@iso9283.command("plan")
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--centre", help="Cube centre x,y,z in the world frame (cell units); default: the cell's task points.")
@click.option("--rpy", default="180,0,0", show_default=True, help="Tool orientation at the test poses (base frame, deg).")
@click.option("--csv", "csv_file", type=click.Path(dir_okay=False), help="Write the command sequence as CSV.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def iso9283_plan(cell_file, robot, centre, rpy, csv_file, as_json):
    """The largest test cube in the workspace, the measuring plane, P1-P5 and the test sequence."""
    import csv
    import io as _io
    import math

    import numpy as np

    from . import ik, iso9283 as I
    from . import transforms as tf
    from .errors import AnalysisError
    from .io import write_atomic
    from .model import require_cell, robot_kinematics
    from .taskposes import task_poses

    cell = require_cell(cell_file)
    r = _pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    chain = kin.tcp_chain
    base_inv = np.linalg.inv(kin.base)
    ang = [math.radians(v) for v in _parse_numbers(rpy, "--rpy")]
    if len(ang) != 3:
        raise UsageError("--rpy takes roll,pitch,yaw")
    R = tf.rpy_to_matrix(ang)
    if centre:
        c = _parse_numbers(centre, "--centre")
        if len(c) != 3:
            raise UsageError("--centre takes x,y,z")
        scale = {"mm": 1e-3, "m": 1.0, "cm": 1e-2, "in": 0.0254}[cell.cell.units.length]
        c_base = tf.apply(base_inv, np.array(c) * scale)
        source = "--centre"
    else:
        pts = [tf.apply(base_inv, p.pose[:3, 3]) for p in task_poses(cell, r.name)]
        if pts:
            c_base, source = np.mean(pts, axis=0), "mean of the cell's task points"
        else:
            from . import workspace as W

            ws, _ = W.load_or_build(chain, W.Settings(resolution=0.02))
            c_base, source = ws.centroid(dexterous=True), "centroid of the dexterous workspace"

    def reachable(points, Rm):
        T = np.broadcast_to(np.eye(4), (len(points), 4, 4)).copy()
        T[:, :3, :3] = Rm
        T[:, :3, 3] = points
        return ik.solve_arrays(chain, T, retry=False, seeds=8, iterations=100).success

    edge = I.largest_cube(reachable, c_base, R, edge_max=2.0)
    if edge <= 0 and not centre:
        from .reach import RobotReach

        moved, e = I.move_outwards(reachable, c_base, R, RobotReach(kin).reach_range[1])
        if e > 0:
            c_base, edge = moved, e
            source += " (out of reach there: moved outwards from the base axis at the same height)"
    if edge <= 0:
        raise AnalysisError(f"no test cube fits at {np.round(c_base * 1e3, 1).tolist()} mm (base frame) with the "
                            f"tool at rpy {rpy}: the centre itself is not reachable; give --centre or --rpy")
    points = I.test_points(c_base, edge)
    rpy_deg = [math.degrees(v) for v in ang]
    plane = I.plane_of(c_base, edge)
    plan = {
        "robot": r.name, "frame": "base", "centre_mm": [round(float(v) * 1e3, 3) for v in c_base],
        "centre_source": source, "edge_mm": round(edge * 1e3, 3),
        "plane": {"corners": plane["corners"],
                  "points_mm": [[round(float(v) * 1e3, 3) for v in q] for q in plane["points_m"]],
                  "normal": [round(float(v), 6) for v in plane["normal"]], "diagonal_mm": round(plane["diagonal_m"] * 1e3, 3)},
        "poses": {k: {"xyz_mm": [round(float(v) * 1e3, 3) for v in p], "rpy_deg": rpy_deg} for k, p in points.items()},
        "poses_world": {k: {"xyz_mm": [round(float(v) * 1e3, 3) for v in tf.apply(kin.base, p)]}
                        for k, p in points.items()},
    }
    seq = I.test_sequence(points)
    if csv_file:
        buf = _io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["test", "cycle", "step", "pose", "x_mm", "y_mm", "z_mm", "a_deg", "b_deg", "c_deg",
                    "load_pct", "velocity_pct", "note"])
        for row in seq:
            p = plan["poses"][row["pose"]]
            w.writerow([row["test"], row["cycle"], row["step"], row["pose"], *p["xyz_mm"], *p["rpy_deg"],
                        row["load_pct"], row["velocity_pct"], row.get("note", "")])
        write_atomic(csv_file, buf.getvalue())
    if as_json:
        plan["sequence_rows"] = len(seq)
        emit_json(plan)
    else:
        lines = [f"robot {r.name}: ISO 9283 test cube (base frame), centre {plan['centre_mm']} mm ({source}), "
                 f"edge {plan['edge_mm']:.1f} mm",
                 f"measuring plane C1-C2-C7-C8, diagonal {plan['plane']['diagonal_mm']:.1f} mm; P2-P5 at 10 % of it "
                 "from the corners; tool rpy " + rpy + " deg"]
        from .render.text import table

        lines.append(table(["pose", "x mm", "y mm", "z mm"],
                           [[k] + [f"{v:.1f}" for v in p["xyz_mm"]] for k, p in plan["poses"].items()], "lrrr"))
        lines.append(f"sequence: {len(seq)} command rows (pose, distance, stabilisation at 100/50/10 % velocity and "
                     "100/10 % load; drift 8 h)" + (f", written to {csv_file}" if csv_file else ""))
        click.echo("\n".join(lines))
    return EXIT_OK


@iso9283.command("evaluate")
@click.argument("measurements", type=click.Path(dir_okay=False))
@click.option("--commands", "commands_file", type=click.Path(dir_okay=False),
              help="Command poses: the JSON of `iso9283 plan` or a CSV pose,x_mm,y_mm,z_mm[,a_deg,b_deg,c_deg].")
@click.option("--spec", "spec_file", type=click.Path(dir_okay=False), help="Manufacturer's stated values (YAML).")
@click.option("--pdf", "pdf_file", type=click.Path(dir_okay=False), help="Write the signed-off report.")
@click.option("--template", type=click.Path(dir_okay=False), help="Report template (templates/reports).")
@click.option("--tester", help="Tester's name (title block).")
@click.option("--witness", help="Witness's name (title block).")
@click.option("--date", help="Test date (title block; none by default, for reproducible PDFs).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def iso9283_evaluate(measurements, commands_file, spec_file, pdf_file, template, tester, witness, date, as_json):
    """Pose accuracy and repeatability, distance, stabilisation, drift from tracker measurements."""
    import json as _json
    import math

    import numpy as np

    from . import iso9283 as I
    from .errors import Finding, InputError, Severity
    from .io import write_atomic
    from .yamlio import read_text

    commands, plan = None, None
    problems = []
    if commands_file:
        text = read_text(commands_file)
        if commands_file.lower().endswith(".json"):
            try:
                plan = _json.loads(text)
                commands = {k: (tuple(v * 1e-3 for v in p["xyz_mm"]), tuple(math.radians(x) for x in p["rpy_deg"]))
                            for k, p in plan["poses"].items()}
            except (ValueError, KeyError, TypeError) as exc:
                raise InputError(f"{commands_file}: not a plan from `cellplan iso9283 plan` ({exc})") from None
        else:
            commands, cp = I.parse_commands(text, commands_file)
            problems += [(sev, ln, msg, commands_file) for sev, ln, msg in cp]
    spec = {}
    if spec_file:
        doc = _load_yaml_doc(spec_file, "spec")
        spec = doc.data
        bad = I.check_spec(spec)
        if bad:
            found = []
            for key, msg in bad:
                line, col = doc.locate_key((key,))
                found.append(Finding(Severity.ERROR, "CP201", msg, spec_file, line, col, key))
            raise InputError(f"{spec_file}: {len(found)} problem(s) in the spec", found)
    m = I.parse_measurements(read_text(measurements), measurements, set(commands) if commands else None)
    problems += [(sev, ln, msg, measurements) for sev, ln, msg in m.problems]
    errors = [p for p in problems if p[0] == "error"]
    for sev, ln, msg, path in problems:
        click.echo(f"{path}:{ln}:1: {sev}: {msg}", err=True)
    if errors:
        raise InputError(f"{measurements}: {len(errors)} problem(s) in the data (listed above)")
    if not m.rows:
        raise InputError(f"{measurements}: no measurements")
    res = I.evaluate(m, commands, spec)
    if pdf_file:
        from .render.pdf import iso9283_pdf

        info = {"cell": spec.get("cell"), "robot": spec.get("robot") or (plan or {}).get("robot"),
                "serial": spec.get("serial_number"), "date": date or spec.get("date"),
                "tester": tester or spec.get("tester"), "witness": witness or spec.get("witness"),
                "measurements": measurements.replace("\\", "/").rsplit("/", 1)[-1],
                "instrument": spec.get("instrument"), "conditions": spec.get("conditions")}
        write_atomic(pdf_file, iso9283_pdf(res, info, commands, plan, _template(template)))
    from .render.iso9283 import iso_json, iso_text

    out = iso_json(res)
    if as_json:
        emit_json(out)
    else:
        click.echo(iso_text(out))
    v = res["verdict"]
    return EXIT_OK if v["pass"] else EXIT_PROBLEMS


@cli.group()
def report():
    """PDF reports."""


@report.command("iso9946")
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="PDF file to write.")
@click.option("--template", type=click.Path(dir_okay=False), help="Report template (templates/reports).")
@click.option("--date", help="Date for the title block (none by default).")
@click.option("--resolution", default="20mm", show_default=True, help="Workspace voxel size.")
@command
def report_iso9946(cell_file, robot, output, template, date, resolution):
    """ISO 9946 characteristics of a robot from the cell model, as PDF."""
    from .io import write_atomic
    from .iso9946 import characteristics
    from .model import require_cell
    from .render.pdf import iso9946_pdf

    cell = require_cell(cell_file)
    r = _pick_robot(cell, robot)
    info, figs = characteristics(cell, r, _resolution(resolution))
    info["date"] = date
    write_atomic(output, iso9946_pdf(info, _template(template), figs))
    click.echo(f"{output}: ISO 9946 characteristics of {r.name} ({len(info['items'])} items)")
    return EXIT_OK


def main():  # console-script entry point
    cli(prog_name="cellplan")


if __name__ == "__main__":  # pragma: no cover
    main()
