"""`cellplan simulate`."""

from __future__ import annotations

import click

from ..errors import EXIT_OK, EXIT_PROBLEMS, UsageError
from . import cli
from .common import command, emit_json, keep_mesh_pieces, progress


def _period(text: str) -> float:
    from ..units import UnitError, parse_quantity

    try:
        v = parse_quantity(text, "time", {"time": "ms"})
    except UnitError as exc:
        raise UsageError(f"--sample: {exc}") from None
    if not 1e-4 <= v <= 10:
        raise UsageError("--sample must be between 0.1 ms and 10 s")
    return v


def _window(text: str):
    """--window: "steady", "all" (None) or START:END in s."""
    if text in ("steady", "all"):
        return "steady" if text == "steady" else None
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError:
        raise UsageError(f"--window {text}: give START:END in s (e.g. 40:60), steady or all") from None
    if not (0 <= a < b) or b > 1e7:
        raise UsageError(f"--window {text}: START must be ≥ 0 and below END")
    return a, b


@cli.command()
@click.argument("cell_file", metavar="CELL", type=click.Path(dir_okay=False))
@click.option("--units", type=click.IntRange(1, 50), default=None, help="Units to simulate (default: cycle.units, else 20, and 50 when 20 do not reach a steady state).")
@click.option("--profile", type=click.Choice(["trapezoid", "jerk_limited"]), default="trapezoid", show_default=True,
              help="PTP profiles: trapezoids, or ruckig's jerk-limited time-optimal profiles (needs joint `jerk`).")
@click.option("--gantt", "gantt_file", type=click.Path(dir_okay=False), help="Write the Gantt chart (.png, .svg, .pdf).")
@click.option("--window", "window", default="steady", show_default=True, metavar="START:END|steady|all",
              help="Time window of the Gantt chart in s: steady = the last two finished units, all = the whole run.")
@click.option("--trajectory", "traj_file", type=click.Path(dir_okay=False),
              help="Write the sampled joint trajectories (CSV; - for stdout).")
@click.option("--sample", default="4ms", show_default=True, help="Sample period of --trajectory and of "
              "--collision discrete.")
@click.option("--collision", type=click.Choice(["certified", "discrete", "off"]), default="certified",
              show_default=True, help="certified: every motion proven collision-free or its first contact named "
              "(docs/collision.md); discrete: distances at samples only (misses what passes between them).")
@click.option("--layout", "layout_file", type=click.Path(dir_okay=False),
              help="Write the top view: fences, zones, curtains with their ISO 13855 distances, swept TCP paths.")
@click.option("--clearance-plot", "clear_file", type=click.Path(dir_okay=False),
              help="Write the distance over time of the five closest pairs.")
@click.option("--html", "html_file", type=click.Path(dir_okay=False),
              help="Write the cycle viewer: one offline HTML page with the cell in 3D playing the simulated run "
              "(page.html#t=SECONDS opens at that time).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def simulate(cell_file, units, profile, gantt_file, window, traj_file, sample, collision, layout_file, clear_file,
             html_file, as_json):
    """Simulate the cycle: every robot's moves, waits for parts and equipment, cycle time and takt; collisions,
    zones, safety distances and presence scenarios."""
    from ..io import write_atomic
    from ..render import simulate as R
    from ..render.figures import check_suffix, save
    from ..sim.simulate import sample_trajectories

    for f in (gantt_file, layout_file, clear_file):
        if f:
            check_suffix(f)
    if html_file and not html_file.lower().endswith((".html", ".htm")):
        raise UsageError(f"--html {html_file}: give a file ending in .html")
    from ..load import require_located
    from ..model.locate import located

    period = _period(sample)
    span = _window(window)
    cell, locate = require_located(cell_file)
    if not cell.tasks and not any(r.program for r in cell.robots):
        raise UsageError(f"{cell_file}: the cell has no tasks or robot programs to simulate")
    from ..run import RunOptions, run_cell

    keep_mesh_pieces()
    run = run_cell(cell, RunOptions(units, profile, collision, period, 5 if clear_file or html_file else 0), progress(True))
    res, safety = run.sim, run.safety
    findings = [located(f, locate) for f in run.findings]  # the cycle's, then the safety checks'
    if gantt_file:
        write_atomic(gantt_file, save(R.gantt_figure(res, cell.cell.name or "", span), gantt_file))
    if layout_file:
        from ..reach.cells import plan_reach

        write_atomic(layout_file, save(R.layout_figure(cell, res, safety, plan_reach(cell)), layout_file))
    if clear_file:
        write_atomic(clear_file, save(R.clearance_figure(safety, cell.cell.name or ""), clear_file))
    if html_file:
        from ..render.html import cycle_html

        write_atomic(html_file, cycle_html(run))
    if traj_file:
        rows = sample_trajectories(res, period)
        write_atomic(traj_file, R.trajectory_csv(rows, {n: b.chain for n, b in res.builders.items()}))
    if as_json:
        emit_json(R.sim_json(res, safety, findings))
    else:
        click.echo(R.sim_text(res, cell.cell.name or "", safety, findings))
    bad = any(f.severity == "error" for f in findings)
    return EXIT_PROBLEMS if bad else EXIT_OK

