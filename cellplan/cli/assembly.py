"""`cellplan assembly`."""

from __future__ import annotations

import click

from ..errors import EXIT_OK, EXIT_PROBLEMS, UsageError
from . import cli
from .common import Finite, command, emit_json, load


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
@click.option("--stability", type=Finite(0, 1e6), default=0.5, show_default=True, help="Penalty per residual DOF.")
@click.option("--gripper-change", type=Finite(0, 1e9), default=0.0, show_default=True, help="Cost of a gripper change.")
@click.option("--robot-change", type=Finite(0, 1e9), default=0.0, show_default=True, help="Cost of a robot change.")
@click.option("--seconds", type=Finite(0.01, 86400), default=10.0, show_default=True, help="Time cap of the search beyond the exact limit.")
@click.option("--derive-free", is_flag=True,
              help="Derive the free directions of connections that state none from the parts' shapes (FCL sweeps).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
@command
def assembly(cell_file, product, robots, best_k, export_fmt, plot_kind, graph_kind, output, stability,
             gripper_change, robot_change, seconds, derive_free, as_json):
    """Assembly planning: graphs, counts, best sequences and trees, multi-robot schedule."""
    from .. import assembly as A
    from ..errors import AnalysisError
    from ..io import write_atomic
    from ..render import assembly as RA

    if (export_fmt or plot_kind) and not output:
        raise UsageError("--export and --plot need -o FILE")
    if export_fmt and plot_kind:
        raise UsageError("give --export or --plot, not both (they share -o)")
    if best_k < 1 or (robots is not None and robots < 1):
        raise UsageError("--best and --robots must be at least 1")
    cell = load(cell_file)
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
    # the cell's robots that do its tasks, in the order the tasks name them: the schedule's robots by name
    task_robots = list(dict.fromkeys(t.robot for t in cell.tasks if t.product in (None, prod.name)))
    if robots is None:
        robots = max(1, len(task_robots))
    derived = None
    if derive_free:
        from ..assembly.shapes import derive_product_free_directions

        derived = derive_product_free_directions(prod)
    prob = A.problem_from_product(prod, cell, stability, gripper_change, robot_change, derived)
    try:
        pl = A.plan(prob, robots=robots, best=best_k, anytime_seconds=seconds)
    except A.Infeasible as exc:
        if as_json:
            emit_json({"product": prod.name, "feasible": False, "proven": bool(exc.explanation), "reason": str(exc),
                       "explanation": exc.explanation})
        else:
            click.echo(f"{prod.name}: {'NOT FEASIBLE' if exc.explanation else 'NO PLAN FOUND'}: {exc}")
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
            from ..render.figures import save

            write_atomic(output, save(RA.figure(G, plot_kind), output))
    if derived:
        pl.notes.append("free directions derived from the part shapes: " + "; ".join(
            f"{prob.conns[k].name}: {', '.join(A.direction_text(v) for v in d) or 'none'}" for k, d in sorted(derived.items())))
    if output == "-":
        return EXIT_OK  # the export or figure went to stdout: nothing else may
    if as_json:
        emit_json(RA.plan_json(pl, robots, task_robots))
    else:
        click.echo(RA.plan_text(pl, task_robots))
    return EXIT_OK
