"""`cellplan iso9283 plan|evaluate` and `cellplan report iso9946`."""

from __future__ import annotations

import math
import os

import click

from .. import __version__
from ..errors import EXIT_OK, EXIT_PROBLEMS, InputError, UsageError
from . import cli
from .common import Length, Numbers, command, emit_json, load, pick_robot, read_yaml_mapping, workspace_model

def _template(path):
    """The report template (YAML): the given file, else the shipped default; the logo is relative to it."""
    if path is None:
        from ..model.loader import templates_root

        path = templates_root() / "reports" / "default.yaml"
        if not path.is_file():
            return {}
    data = dict(read_yaml_mapping(str(path), "report template").data)
    if data.get("logo"):
        data["logo"] = os.path.join(os.path.dirname(os.path.abspath(str(path))), str(data["logo"]))
    return data


@cli.group()
def iso9283():
    """ISO 9283 acceptance test: plan the test poses, evaluate tracker measurements."""


@iso9283.command("plan")
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--centre", type=Numbers(3, "x,y,z"),
              help="Cube centre x,y,z in the world frame (cell units); default: the cell's task points.")
@click.option("--rpy", default="180,0,0", show_default=True, type=Numbers(3, "roll,pitch,yaw"),
              help="Tool orientation at the test poses (base frame, deg).")
@click.option("--csv", "csv_file", type=click.Path(dir_okay=False), help="Write the command sequence as CSV (- for stdout).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def iso9283_plan(cell_file, robot, centre, rpy, csv_file, as_json):
    """The largest test cube in the workspace, the measuring plane, P1-P5 and the test sequence."""
    from ..io import write_atomic
    from ..render import iso9283 as RI

    cell = load(cell_file)
    r = pick_robot(cell, robot)
    plan = make_plan(cell, r, centre, rpy)
    for n in plan.notes:
        click.echo(f"cellplan: note: {n}", err=True)
    if csv_file:
        write_atomic(csv_file, RI.sequence_csv(plan))
    if as_json:
        emit_json(RI.plan_json(plan))
    else:
        click.echo(RI.plan_text(plan, csv_file))
    return EXIT_OK


def make_plan(cell, r, centre, rpy):
    """The ISO 9283 test plan of robot ``r`` (the cube where `iso9283 plan` puts it)."""
    from .. import units as U
    from ..iso.plan import plan_test
    from ..kinematics.robot import robot_kinematics
    from ..reach import workspace as W
    from ..reach.taskposes import task_poses
    from ..reach.verdicts import RobotReach
    from ..safety.keepout import keep_outs

    kin = robot_kinematics(r, cell)
    scale = U.UNITS[cell.cell.units.length][1]
    centre_world = [v * scale for v in centre] if centre else None

    def centroid():
        ws, _ = workspace_model(kin.tcp_chain, W.Settings(resolution=0.02))
        return W.in_cell(ws, cell, kin.base, kin.tcp_chain)[0].centroid(dexterous=True)  # not under the floor or the pedestal

    return plan_test(kin, [math.radians(v) for v in rpy], centre_world,
                     [p.pose[:3, 3] for p in task_poses(cell, r.name)], centroid,
                     RobotReach(kin).reach_range[1], keep_outs(cell, r.name))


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
@click.option("--tracker-frame", "tracker_frame", type=click.Path(dir_okay=False),
              help="YAML: the tracker frame in the robot base frame (matrix_m, or xyz_mm and rpy_deg).")
@click.option("--registration", type=click.Path(dir_okay=False),
              help="CSV of a separate registration set: x_mm,y_mm,z_mm (base) and tx_mm,ty_mm,tz_mm (tracker).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def iso9283_evaluate(measurements, commands_file, spec_file, pdf_file, template, tester, witness, date, tracker_frame,
                     registration, as_json):
    """Pose accuracy and repeatability, distance, stabilisation, drift from tracker measurements."""
    import json as _json

    from ..errors import Finding, Severity
    from ..io import read_text_table, write_atomic
    from ..iso.evaluate import check_spec, evaluate
    from ..iso.measurements import parse_commands, parse_measurements
    from ..iso.plan import cube_corners
    from ..render.iso9283 import iso_json, iso_text

    commands, plan = None, None
    problems: list[Finding] = []
    if commands_file:
        text = read_text_table(commands_file, "commands file")
        if commands_file.lower().endswith(".json"):
            try:
                plan = _json.loads(text)
                commands = {k: (tuple(float(v) * 1e-3 for v in p["xyz_mm"]),
                                tuple(math.radians(float(x)) for x in p["rpy_deg"]))
                            for k, p in plan["poses"].items()}
                if not all(math.isfinite(v) for c in commands.values() for part in c for v in part):
                    raise ValueError("a pose is not finite")
            except (ValueError, KeyError, TypeError, AttributeError) as exc:
                raise InputError(f"{commands_file}: not a plan from `cellplan iso9283 plan` ({exc})") from None
        else:
            commands, cp = parse_commands(text, commands_file)
            problems += cp
    spec = {}
    if spec_file:
        doc = read_yaml_mapping(spec_file, "spec")
        spec = doc.data
        bad = check_spec(spec)
        if bad:
            found = []
            for key, msg in bad:
                line, col = doc.locate_key((key,))
                found.append(Finding(Severity.ERROR, "CP201", msg, spec_file, line, col, key))
            raise InputError(f"{spec_file}: {len(found)} problem(s) in the spec", found)
    cmd_errors = [p for p in problems if p.severity is Severity.ERROR]
    if cmd_errors:
        raise InputError(f"{commands_file}: {len(cmd_errors)} problem(s) in the commands", cmd_errors)
    m = parse_measurements(read_text_table(measurements, "measurement file"), measurements,
                           set(commands) if commands else None)
    from dataclasses import replace as _replace

    # a pose the commands lack is the commands' problem: blame that file (first line), with the rows that use it
    problems += [_replace(p, path=commands_file, line=1, column=1) if p.code == "CP213" else p for p in m.problems]
    errors = [p for p in problems if p.severity is Severity.ERROR]
    for p in problems:
        if p.severity is not Severity.ERROR:
            click.echo(p.text(), err=True)
    if errors:
        raise InputError(f"{measurements}: {len(errors)} problem(s) in the data", errors)
    if not m.rows:
        raise InputError(f"{measurements}: no measurements")
    from ..iso import registration as REG

    H, how = None, None
    if tracker_frame and registration:
        raise UsageError("give --tracker-frame or --registration, not both")
    if tracker_frame:
        try:
            H = REG.read_transform(read_yaml_mapping(tracker_frame, "tracker frame").data)
        except (ValueError, TypeError) as exc:
            raise InputError(f"{tracker_frame}: not a transform ({exc})") from None
        how = f"tracker frame from {os.path.basename(tracker_frame)}"
    if registration:
        H, rms = _registration(registration)
        how = f"tracker frame fitted to {os.path.basename(registration)} (RMS residual {rms * 1e3:.3f} mm)"
        click.echo(f"cellplan: registration: {how}", err=True)
    if H is not None:
        m = REG.transformed(m, H)
    slips = REG.sanity(m, commands, measurements, commands_file)
    for f in slips:
        if f.severity is not Severity.ERROR:
            click.echo(f.text(), err=True)
    if any(f.severity is Severity.ERROR for f in slips):
        raise InputError(f"{measurements}: the data and the commands do not fit (listed below)",
                         [f for f in slips if f.severity is Severity.ERROR])
    results = []
    for cond in m.conditions:
        label = f"load {cond[0]:g} %, velocity {cond[1]:g} %"
        results.append((label, cond, evaluate(m.only(cond), commands, spec)))
    if pdf_file:
        from ..io import file_sha256
        from ..render.pdf_iso9283 import iso9283_pdf

        inputs = [(os.path.basename(p), file_sha256(p)) for p in (measurements, commands_file, spec_file, tracker_frame,
                                                                registration) if p]
        info = {"cell": spec.get("cell"), "robot": spec.get("robot") or (plan or {}).get("robot"),
                "serial": spec.get("serial_number"), "date": date or spec.get("date"),
                "tester": tester or spec.get("tester"), "witness": witness or spec.get("witness"),
                "instrument": spec.get("instrument"), "conditions": spec.get("conditions"),
                "temperature": spec.get("temperature"), "warm_up": spec.get("warm_up"), "version": __version__,
                "inputs": inputs, "frame": how, "virtual": m.virtual}
        corners = None
        if plan is not None:
            try:
                corners = cube_corners([float(v) for v in plan["centre_mm"]], float(plan["edge_mm"]))
            except (KeyError, TypeError, ValueError):
                corners = None
        write_atomic(pdf_file, iso9283_pdf([(label, res) for label, _, res in results], info, commands, plan,
                                           _template(template), corners))
    out = iso_json(results[0][2])
    out["conditions"] = [dict(iso_json(res), load_pct=c[0], velocity_pct=c[1]) for _, c, res in results]
    out["all_conditions_pass"] = all(res["verdict"].passed for _, _, res in results)  # False when nothing judged
    out["judged"] = sum(res["verdict"].stated for _, _, res in results)
    out["virtual"] = bool(m.virtual)
    out["assumptions"] = list(m.virtual)
    if as_json:
        emit_json(out)
    else:
        if m.virtual:
            click.echo("VIRTUAL TEST: simulated, not measured. Model assumptions:\n" +
                       "\n".join(f"  - {a}" for a in m.virtual))
        for label, _, res in results:
            if len(results) > 1:
                click.echo(f"== {label}")
            click.echo(iso_text(iso_json(res)))
    # without a spec nothing is judged: the values are the result (exit 0), but nothing "passes"
    return EXIT_OK if out["all_conditions_pass"] or not out["judged"] else EXIT_PROBLEMS


def _registration(path: str):
    """(H, RMS residual m) fitted to a registration CSV of base-frame and tracker-frame positions."""
    import numpy as np

    from ..io import csv_rows, read_text_table
    from ..iso.registration import fit_rigid

    header, rows, error = csv_rows(read_text_table(path, "registration file"))
    need = ["x_mm", "y_mm", "z_mm", "tx_mm", "ty_mm", "tz_mm"]
    if error or any(h not in header for h in need):
        raise InputError(f"{path}:1:1: a registration file has the columns " + ",".join(need))
    pts = []
    for n, raw in rows:
        try:
            pts.append([float(raw[header.index(h)].replace(",", ".")) * 1e-3 for h in need])
        except (IndexError, ValueError):
            raise InputError(f"{path}:{n}:1: row {n} needs six numbers (mm)") from None
    P = np.array(pts)
    if not np.all(np.isfinite(P)):
        raise InputError(f"{path}: registration values must be finite")
    try:
        H, rms = fit_rigid(P[:, 3:], P[:, :3])
    except ValueError as exc:
        raise InputError(f"{path}: {exc}") from None
    if rms > 0.5e-3:
        raise InputError(f"{path}: the registration fits with an RMS residual of {rms * 1e3:.3f} mm (over 0.5 mm): "
                         "check the point pairs")
    return H, rms


@cli.group()
def report():
    """PDF reports."""


@report.command("iso9946")
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="PDF file to write (- for stdout).")
@click.option("--template", type=click.Path(dir_okay=False), help="Report template (templates/reports).")
@click.option("--date", help="Date for the title block (none by default).")
@click.option("--resolution", default="20mm", show_default=True, type=Length(0.001, 0.5), help="Workspace voxel size.")
@command
def report_iso9946(cell_file, robot, output, template, date, resolution):
    """ISO 9946 characteristics of a robot from the cell model, as PDF."""
    from ..io import write_atomic
    from ..iso.iso9946 import characteristics
    from ..kinematics.robot import robot_kinematics
    from ..reach import workspace as W
    from ..render.pdf import iso9946_pdf

    cell = load(cell_file)
    r = pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    ws, _ = workspace_model(kin.tcp_chain, W.Settings(resolution=resolution))
    ws, removed = W.in_cell(ws, cell, kin.base, kin.tcp_chain)
    ch = characteristics(cell, r, ws)
    why = W.outside_cell(ws, removed)
    if why:  # the report says 0 m³; stderr says why (CP412, as `cellplan workspace` does)
        click.echo(f"cellplan: warning[CP412]: robot `{r.name}`: {why}", err=True)
    from .. import __version__
    from .common import input_hashes

    write_atomic(output, iso9946_pdf(ch, date, _template(template), input_hashes(cell, cell_file), __version__))
    if output != "-":
        click.echo(f"{output}: ISO 9946 characteristics of {r.name} ({len(ch.info['items'])} items)")
    return EXIT_OK
