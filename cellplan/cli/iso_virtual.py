"""`cellplan iso9283 simulate`: the virtual ISO 9283 test of a robot (docs/iso9283.md)."""

from __future__ import annotations

import math

import click

from ..errors import EXIT_OK, UsageError
from .common import Numbers, command, load, pick_robot
from .iso import iso9283, make_plan


def _percent(text: str, what: str) -> float:
    try:
        v = float(str(text).strip().rstrip("%").strip())
    except ValueError:
        raise UsageError(f"--{what}: {text!r} is not a percentage (100%)") from None
    if not 0 < v <= 100:
        raise UsageError(f"--{what} must be between 0 and 100 %")
    return v / 100


def _mm(text: str, what: str) -> float:
    from ..units import UnitError, parse_quantity

    try:
        v = parse_quantity(text, "length", {"length": "mm"})
    except UnitError as exc:
        raise UsageError(f"--{what}: {exc}") from None
    if not 0 <= v <= 0.01:
        raise UsageError(f"--{what} must be between 0 and 10 mm")
    return v


@iso9283.command("simulate")
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--robot", help="Robot name (default: the only robot).")
@click.option("--plan", "plan_file", type=click.Path(dir_okay=False),
              help="The JSON of `iso9283 plan` (default: plan it here, as `iso9283 plan` would).")
@click.option("--centre", type=Numbers(3, "x,y,z"), help="Cube centre without --plan (world frame, cell units).")
@click.option("--rpy", default="180,0,0", show_default=True, type=Numbers(3, "roll,pitch,yaw"),
              help="Tool orientation without --plan (base frame, deg).")
@click.option("--controller", type=click.Choice(["pd", "pd_gravity", "computed_torque"]),
              help="Joint controller (default: the robot's `control.law`).")
@click.option("--velocity", default="100%", show_default=True, help="Velocity, percent of the joint limits.")
@click.option("--load", "load_", default="100%", show_default=True, help="Load, percent of the rated payload.")
@click.option("--noise", default="0.005mm", show_default=True, help="Instrument noise σ per axis.")
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0, 2**31 - 1), help="Random seed.")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False),
              help="The measurement CSV `iso9283 evaluate` reads (- for stdout).")
@command
def iso9283_simulate(cell_file, robot, plan_file, centre, rpy, controller, velocity, load_, noise, seed, output):
    """Run the ISO 9283 test on the robot's dynamic model, controller and encoders: a virtual measurement file."""
    import json

    import numpy as np

    from .. import transforms as tf
    from ..errors import InputError
    from ..io import read_text_table, write_atomic
    from ..iso.virtual_test import measurements_csv, virtual_test
    from .common import progress

    cell = load(cell_file)
    r = pick_robot(cell, robot)
    if plan_file:
        try:
            plan = json.loads(read_text_table(plan_file, "plan"))
            points = {k: np.asarray(p["xyz_mm"], float) * 1e-3 for k, p in plan["poses"].items()}
            rot = tf.rpy_to_matrix([math.radians(float(v)) for v in plan["poses"]["P1"]["rpy_deg"]])
            if sorted(points) != ["P1", "P2", "P3", "P4", "P5"]:
                raise KeyError("poses P1..P5")
        except (ValueError, KeyError, TypeError) as exc:
            raise InputError(f"{plan_file}: not a plan from `cellplan iso9283 plan` ({exc})") from None
    else:
        p = make_plan(cell, r, centre, rpy)
        points, rot = p.points, p.rotation
    tick = progress(True)
    tick(0.0, "virtual ISO 9283 test")
    vt = virtual_test(cell, r, points, rot, controller, _percent(velocity, "velocity"), _percent(load_, "load"),
                      seed, _mm(noise, "noise"))
    tick(1.0, f"{vt.steps} control steps")
    write_atomic(output, measurements_csv(vt))
    return EXIT_OK
