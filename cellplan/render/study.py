"""Study results: a text summary and the figures (a metric over one varied value, a heat map, the Pareto front)."""

from __future__ import annotations

from ..model.study import UNITS
from .text import table


def _label(metric: str) -> str:
    return f"{metric} ({UNITS[metric]})" if metric in UNITS else metric


def study_text(study, rows, best) -> str:
    metrics = list(study.metrics)
    paths = list(study.vary)
    n_ok = sum(r["feasible"] for r in rows)
    lines = [f"{len(rows)} variants, {n_ok} feasible"]
    show = [rows[i] for i in best[:10]]
    if show:
        lines.append("best" + (" (the Pareto front)" if len(study.objectives) > 1 else "") + ":")
        lines.append(table(paths + [_label(m) for m in metrics], [[_fmt(r[p]) for p in paths] + [_fmt(r[m]) for m in metrics]
                                              for r in show], "l" * len(paths) + "r" * len(metrics)))
    bad = [r for r in rows if not r["feasible"]]
    if bad:
        reasons: dict = {}
        for r in bad:
            reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
        lines.append("infeasible: " + "; ".join(f"{n} × {why}" for why, n in sorted(reasons.items(),
                                                                                     key=lambda kv: -kv[1])[:5]))
    return "\n".join(lines)


def _fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return "—" if v is None else str(v)


def _hashable(v):
    """A varied value as a dictionary key (a list of coordinates, a mapping)."""
    if isinstance(v, (list, tuple)):
        return tuple(_hashable(x) for x in v)
    if isinstance(v, dict):
        return tuple(sorted(((str(k), _hashable(x)) for k, x in v.items()), key=lambda kv: kv[0]))
    return v


def study_figure(study, rows, best, takt: float | None = None):
    """One varied value: each metric over it; two: a heat map of the first metric; with two objectives: the
    Pareto front. Infeasible variants are shown with their values (hollow markers, hatched cells); ``takt`` (s,
    the base cell's cycle.takt) is a line where cycle times are drawn."""
    import numpy as np

    from .figures import mpl

    plt = mpl()
    paths = list(study.vary)
    metric = (study.objectives[0].minimize or study.objectives[0].maximize) if study.objectives else study.metrics[0]
    if len(study.objectives) >= 2:
        a = study.objectives[0].minimize or study.objectives[0].maximize
        b = study.objectives[1].minimize or study.objectives[1].maximize
        fig, ax = plt.subplots(figsize=(6, 4.5))
        pts = [(r[a], r[b]) for r in rows if r["feasible"] and r[a] is not None and r[b] is not None]
        if pts:
            ax.plot(*zip(*pts), "o", color="#9ecae1", label="feasible variants")
        front = sorted((rows[i][a], rows[i][b]) for i in best)
        if front:
            ax.plot(*zip(*front), "o-", color="#d62728", label="Pareto front")
        ax.set_xlabel(_label(a))
        ax.set_ylabel(_label(b))
        ax.legend(fontsize=8)
    elif len(paths) >= 2:
        def order(vals):
            """(the distinct values in order, their index by _hashable key): lists and mappings are values too."""
            uniq: dict = {}
            for v in vals:
                uniq.setdefault(_hashable(v), v)
            numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in uniq.values())
            keys = sorted(uniq) if numeric else sorted(uniq, key=lambda k: str(uniq[k]))
            return [uniq[k] for k in keys], {k: i for i, k in enumerate(keys)}

        xs, xi = order(r[paths[0]] for r in rows)
        ys, yi = order(r[paths[1]] for r in rows)
        grid = np.full((len(ys), len(xs)), np.nan)
        infeasible = []
        for r in rows:
            i, j = yi[_hashable(r[paths[1]])], xi[_hashable(r[paths[0]])]
            if isinstance(r[metric], (int, float)) and not isinstance(r[metric], bool):
                grid[i, j] = r[metric]
            if not r["feasible"]:
                infeasible.append((i, j))
        fig, ax = plt.subplots(figsize=(7, 4.5))
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        from matplotlib.patches import Rectangle

        for i, j in infeasible:  # hatched over its value (the CSV has it too)
            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="xx", ec="#d62728", lw=0.8,
                                   label="infeasible" if (i, j) == infeasible[0] else None))
        if grid.size <= 300:  # the value in each cell
            for i in range(grid.shape[0]):
                for j in range(grid.shape[1]):
                    if np.isfinite(grid[i, j]):
                        ax.text(j, i, f"{grid[i, j]:.4g}", ha="center", va="center", fontsize=6, color="white",
                                bbox={"boxstyle": "round,pad=0.1", "fc": "black", "ec": "none", "alpha": 0.35})
        ax.set_xticks(range(len(xs)), [str(x) for x in xs], rotation=45, fontsize=7)
        ax.set_yticks(range(len(ys)), [str(y) for y in ys], fontsize=7)
        ax.set_xlabel(paths[0])
        ax.set_ylabel(paths[1])
        bar = fig.colorbar(im, ax=ax, label=f"{_label(metric)} (hatched: infeasible)")
        if takt is not None and metric == "cycle_time":
            bar.ax.axhline(takt, color="#d62728", lw=1.5)
            bar.ax.text(1.05, takt, "takt", color="#d62728", fontsize=7, va="center", transform=bar.ax.get_yaxis_transform())
        if infeasible:
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0, -0.18))
    else:
        fig, ax = plt.subplots(figsize=(7, 4.2))
        xs = [r[paths[0]] for r in rows]
        X = range(len(xs)) if not study.vary or not all(isinstance(x, (int, float)) for x in xs) else xs
        for m in study.metrics:
            line, = ax.plot(X, [r[m] if r[m] is not None else np.nan for r in rows], "o-", label=_label(m))
            bad = [(x, r[m]) for x, r in zip(X, rows) if not r["feasible"] and isinstance(r[m], (int, float))]
            if bad:  # infeasible variants keep their values: hollow, red-edged markers
                ax.plot(*zip(*bad), "o", mfc="white", mec="#d62728", mew=1.5, ls="none",
                        label=f"{_label(m)}: infeasible")
        if takt is not None and "cycle_time" in study.metrics:
            ax.axhline(takt, color="#d62728", ls="--", lw=1, label=f"takt {takt:.4g} s")
        ax.set_xlabel(paths[0])
        if len(study.metrics) == 1:
            ax.set_ylabel(_label(study.metrics[0]))
        ax.legend(fontsize=8)
    ax.set_title(f"cellplan sweep: {len(rows)} variants")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    return fig
