"""`cellplan sweep`."""

from __future__ import annotations

import click

from ..errors import EXIT_OK, EXIT_PROBLEMS, UsageError
from . import cli
from .common import command, emit_json, progress


@cli.command()
@click.argument("study_file", metavar="STUDY", type=click.Path(dir_okay=False))
@click.option("--jobs", type=click.IntRange(1, 256), default=None, help="Local worker processes (default: the cores).")
@click.option("--scheduler", help="A Dask scheduler (tcp://HOST:8786; or $DASK_SCHEDULER): run the variants there.")
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="The results table (.csv or .parquet; - for CSV on stdout).")
@click.option("--best", "best_file", type=click.Path(dir_okay=False), help="Write the best variant as a cell file.")
@click.option("--plot", "plot_file", type=click.Path(dir_okay=False),
              help="A figure (.png, .svg, .pdf): a metric over one varied value, a heat map over two, the Pareto front.")
@click.option("--no-cache", is_flag=True, help="Score every variant again.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def sweep(study_file, jobs, scheduler, output, best_file, plot_file, no_cache, as_json):
    """A layout study: score every variant of a cell (reach, and the cycle time), locally or on a Dask cluster."""
    import os

    from ..io import write_atomic
    from ..model.study import load_study
    from ..render.figures import check_suffix, save
    from ..render.study import study_figure, study_text
    from ..study.run import best_cell_text, best_rows, resolve_scheduler, run, table_csv, table_parquet

    if plot_file:
        check_suffix(plot_file)
    if output and output != "-" and not output.lower().endswith((".csv", ".parquet")):
        raise UsageError(f"-o {output}: the results table is written as .csv or .parquet")
    study, cell_path = load_study(study_file)
    rows = run(study, cell_path, jobs or os.cpu_count() or 1, resolve_scheduler(scheduler), not no_cache,
               progress(True))
    best = best_rows(study, rows)
    if output:
        write_atomic(output, table_parquet(rows) if output.lower().endswith(".parquet") else table_csv(rows))
    if best_file and best:
        write_atomic(best_file, best_cell_text(study, cell_path, rows[best[0]]))
    if plot_file:
        write_atomic(plot_file, save(study_figure(study, rows, best, _base_takt(cell_path, study)), plot_file))
    if as_json:
        emit_json({"variants": len(rows), "feasible": sum(r["feasible"] for r in rows), "best": best, "rows": rows})
    elif output != "-":
        click.echo(study_text(study, rows, best))
    return EXIT_OK if best else EXIT_PROBLEMS


def _base_takt(cell_path, study) -> float | None:
    """The base cell's cycle.takt in s (the takt line of the figure), None when it states none or the study varies
    it."""
    from ..model.study import load_base
    from ..units import UnitError, parse_quantity

    if any(str(p).startswith("cycle.takt") for p in study.vary):
        return None
    takt = (load_base(cell_path).get("cycle") or {}).get("takt")
    if takt is None:
        return None
    try:
        return parse_quantity(takt, "time", {"time": "s"})
    except (UnitError, TypeError, ValueError):
        return None
