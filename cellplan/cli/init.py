"""`cellplan init`: a new, valid, commented cell file to start from."""

from __future__ import annotations

import click

from ..errors import EXIT_OK, UsageError
from . import cli
from .common import command

CELL = """# A cell to start from, written by `cellplan init --robot {robot}`. Lengths in mm, angles in degrees
# (any value may carry its unit: "0.8 m"). Every key: docs/cell-format.md; check it: cellplan validate FILE
cell:
  name: my-cell
  units: {{length: mm, angle: deg}}

robots:
  - name: arm
    model: {robot}                     # a template of templates/robots (`cellplan init --list`)
    base: {{xyz: [0, 0, 800], rpy: [0, 0, 0]}}   # on an 800 mm pedestal
    tool: {{gripper: jaw}}{home}
    stopping: {{time: 0.3 s, distance: 250}}     # for the ISO 13855 distances of safety devices

grippers:
  - name: jaw
    kind: two_finger_parallel
    payload: 2 kg
    mass: 0.9 kg
    stroke: 40
    close_time: 0.1 s
    open_time: 0.1 s
    tcp: {{xyz: [0, 0, 160]}}          # the TCP in the flange frame

feeders:
  - name: fixture                      # where the part is picked
    kind: fixture_table
    pose: {{xyz: [450, -150, 800]}}
    picks: [{{xyz: [0, 0, 50], rpy: [180, 0, 0]}}]

targets:
  - {{name: drop, robot: arm, xyz: [450, 200, 850], rpy: [180, 0, 0]}}   # where it is placed

obstacles:
  - {{name: pedestal, kind: box, size: [300, 300, 800], pose: {{xyz: [0, 0, 400]}}}}

safety:
  fences:
    - name: perimeter
      path: [[-1200, -1200], [1200, -1200], [1200, 1200], [-1200, 1200], [-1200, -1200]]
      height: 2000

tasks:
  - {{name: pick_place, robot: arm, from: fixture, to: drop, approach: 80, retreat: 80}}

cycle:
  takt: 6 s                            # `cellplan simulate` exits 1 when the cycle misses it
"""


# where the cycle starts: it picks the arm configuration (IK branch) the robot keeps from pose to pose
HOMES = {name: "[0, -90, 90, -90, -90, 0]" for name in ("ur5", "ur5e", "ur10", "ur10e")}


@cli.command()
@click.option("--robot", default="ur5e", show_default=True, help="A robot template (see --list).")
@click.option("--list", "list_", is_flag=True, help="List the robot templates.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the cell here (default: stdout).")
@command
def init(robot, list_, output):
    """Write a new, valid, commented cell file to start from (one robot, a fixture, a target, a task, a fence)."""
    import difflib

    from ..io import write_atomic
    from ..model import template_names

    names = template_names()
    if list_:
        click.echo("\n".join(names))
        return EXIT_OK
    if robot not in names:
        close = difflib.get_close_matches(robot, names, n=1)
        raise UsageError(f"no robot template `{robot}`" + (f"; did you mean `{close[0]}`?" if close else "")
                         + f" (templates: {', '.join(names)})")
    home = HOMES.get(robot, "")
    text = CELL.format(robot=robot, home=f"\n    home: {home}   # elbow up, wrist down: the arm configuration it keeps"
                       if home else "")
    if output and output != "-":
        import os

        if os.path.exists(output):
            raise UsageError(f"{output} exists: cellplan init never replaces a file")
        write_atomic(output, text)
        click.echo(f"{output}: a {robot} cell to start from; next: cellplan validate {output}")
    else:
        click.echo(text, nl=False)
    return EXIT_OK
