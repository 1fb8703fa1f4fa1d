"""`cellplan fk` and `cellplan ik`."""

from __future__ import annotations

import math

import click

from ..errors import EXIT_OK, EXIT_PROBLEMS, UsageError
from . import cli
from .common import Numbers, command, emit_json, load, pick_robot, progress


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--joints", required=True, type=Numbers(what="--joints"),
              help="Joint values q1,q2,... (deg or rad for R joints, cell length unit for T).")
@click.option("--units", type=click.Choice(["deg", "rad"]), default="deg", show_default=True,
              help="Unit of rotational joint values.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def fk(cell_file, robot, joints, units, as_json):
    """Forward kinematics: TCP and flange poses for the given joint values."""
    from .. import units as U
    from ..kinematics.robot import forward, robot_kinematics
    from ..render import poses

    cell = load(cell_file)
    r = pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    if len(joints) != kin.dof:
        raise UsageError(f"robot `{r.name}` has {kin.dof} joints, --joints gave {len(joints)} values")
    length = cell.cell.units.length
    rev = [v for v, t in zip(joints, kin.chain.kinds) if t == "R"]
    if units == "deg" and rev and all(abs(v) <= 2 * math.pi for v in rev) and any(
            abs(v) > 0.3 and abs(v - round(v)) > 1e-9 for v in rev):
        click.echo("cellplan: warning: the joint values look like radians (all within ±2π, not whole degrees); "
                   "they are read as degrees: add --units rad if radians were meant", err=True)
    q = [U.parse_quantity(v, "angle" if t == "R" else "length", U.defaults_for(length, units))
         for v, t in zip(joints, kin.chain.kinds)]
    result = poses.fk_result(forward(kin, q))
    if as_json:
        emit_json(result)
    else:
        click.echo(poses.fk_text(result, length))
    return EXIT_OK if result["within_limits"] else EXIT_PROBLEMS


def _pose_matrix(vals, cell_units: str):
    from ..model.frames import pose_matrix
    from ..model.schema import Pose
    from ..units import defaults_for

    return pose_matrix(Pose.model_validate({"xyz": vals[:3], "rpy": vals[3:]},
                                           context={"units": defaults_for(cell_units, "deg")}))


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--pose", "pose_vals", type=Numbers(6, "x,y,z,roll,pitch,yaw"),
              help="TCP pose x,y,z,roll,pitch,yaw in the world frame (cell units, deg).")
@click.option("--poses", "poses_file", type=click.Path(dir_okay=False),
              help="CSV of poses: name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg (world frame).")
@click.option("--all-turns", is_flag=True, help="List every in-limit 2π variant of each solution.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def ik(cell_file, robot, pose_vals, poses_file, all_turns, as_json):
    """Inverse kinematics: every joint solution for TCP poses, or why there is none."""
    from ..kinematics.ik import turn_variants
    from ..kinematics.robot import robot_kinematics
    from ..reach.verdicts import ERROR_VERDICTS, RobotReach, Thresholds
    from ..render import reach as R
    from ..render.text import use_colour

    if bool(pose_vals) == bool(poses_file):
        raise UsageError("give exactly one of --pose or --poses")
    cell = load(cell_file)
    r = pick_robot(cell, robot)
    kin = robot_kinematics(r, cell)
    if pose_vals:
        names, T = ["pose"], _pose_matrix(pose_vals, cell.cell.units.length)[None]
    else:
        from ..io import read_poses_csv

        names, T = read_poses_csv(poses_file)
    rr = RobotReach(kin, Thresholds.from_cell(cell))
    bar = progress(True) if len(T) > 1000 else None  # stderr, also with --json (one batch: told as stages end)
    checks = rr.check(T, names, progress=(lambda f: bar(f, f"ik {r.name}: {len(T):,} poses")) if bar else None)
    variants = ([[turn_variants(rr.chain, s.joints) for s in c.solutions] for c in checks] if all_turns else None)
    if as_json:
        emit_json(R.ik_json(r.name, rr.chain, checks, variants))
    else:
        click.echo(R.ik_text(r.name, rr.chain, checks, use_colour(), variants))
    # docs/reach-and-workspace.md: exit 0 when every pose has a solution (a search that found none is not one)
    return EXIT_OK if all(c.solutions and c.verdict not in ERROR_VERDICTS for c in checks) else EXIT_PROBLEMS
