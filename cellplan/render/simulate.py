"""Simulation results: JSON (keys fixed, units in the names), text, the Gantt chart, the trajectory CSV."""

from __future__ import annotations

import csv
import io
import math
from typing import Literal

from ..sim.motions import MOTIONS
from .text import table

KIND_COLOURS = {**{m.name: m.colour for m in MOTIONS.values()},  # every motion its row's colour (sim.motions)
                "grip": "#41ab5d", "release": "#a1d99b", "dwell": "#bdbdbd",
                "wait": "#fdae6b", "index": "#807dba", "reload": "#e7969c",
                "process": "#8c6d31", "machine": "#e7cb94"}


def _r(x, nd=6):
    """Rounded for JSON; None for None and for a value that is not finite (JSON has no NaN or Infinity)."""
    return None if x is None or not math.isfinite(x) else round(float(x), nd)


def cycle_time_reason(res) -> str | None:
    """Why the cycle has no cycle time or units per hour (None when it has them): SimResult.cycle_time_reason."""
    return res.cycle_time_reason


def sim_json(res, safety=None, findings=None) -> dict:
    """The JSON of a :class:`cellplan.sim.simulate.SimResult` (docs/json.md); ``safety``: a safety.report.SafetyReport
    (collisions, zones, distances, scenarios); ``findings``: the run's findings, located (model.locate.located;
    default the simulation's own)."""
    findings = res.findings if findings is None else findings
    crit = {e.id for e in res.critical_path}
    slack = res.slack()
    out = {
        "cycle_time_s": _r(res.cycle_time),
        "cycle_time_reason": cycle_time_reason(res),
        "units_simulated": res.units,
        "units_finished": res.units_done,
        "steady_state": res.steady,
        "first_unit_s": _r(res.first_unit),
        "units_per_hour": _r(res.units_per_hour, 3),
        "takt_s": _r(res.takt),
        "takt_met": res.takt_met,
        "units": [{"unit": u + 1, "start_s": _r(a), "end_s": _r(b)} for u, a, b in res.unit_times],
        "robots": {name: {"busy_s": _r(u.busy), "waiting_s": _r(u.waiting), "idle_s": _r(u.idle),
                          "utilisation": _r(u.utilisation, 4),
                          "waits": [{"reason": w, "total_s": _r(t)} for w, t in u.waits]}
                   for name, u in res.robots.items()},
        "bottleneck": res.bottleneck,
        "timeline": [{"robot": e.lane, "task": e.task or None, "step": e.step, "kind": e.kind, "unit": e.unit + 1,
                      "start_s": _r(e.start), "end_s": _r(e.end), "waits_for": e.waits_for,
                      "critical": e.id in crit, "slack_s": _r(slack.get(e.id, 0.0))} for e in res.entries],
        "critical_path": [{"robot": e.lane, "task": e.task or None, "step": e.step, "kind": e.kind, "unit": e.unit + 1,
                           "start_s": _r(e.start), "end_s": _r(e.end)} for e in res.critical_path],
        "latency": {name: _r(t) for name, t in res.latency.items()},
        "slowed": [{"robot": r, "task": t if t != "program" else None, "step": st, "unit": u + 1, "start_s": _r(a),
                    "end_s": _r(b), "rate": _r(k, 4)}
                   for r, t, st, u, a, b, k in (res.slowed() if hasattr(res, "slowed") else ())],
        "findings": [{"severity": f.severity.value, "code": f.code, "message": f.message, "hint": f.hint, "task": f.task,
                      "robot": f.robot, "step": f.step, "line": f.line, "column": f.column,
                      "related": f.related_json()} for f in findings],
    }
    if safety is not None:
        from .safety import safety_json

        out.update(safety_json(safety))
    return out


def sim_text(res, cell_name: str = "", safety=None, findings=None) -> str:
    findings = res.findings if findings is None else findings
    j = sim_json(res)
    lines = []
    ct = j["cycle_time_s"]
    head = f"cell {cell_name}: " if cell_name else ""
    uph = j["units_per_hour"]
    lines.append(head + (f"cycle time {ct:.3f} s ({'steady state' if res.steady else 'not yet steady: mean of the last half'}"
                         + (f", {uph:.1f} units/h)" if uph is not None else ": the cycle does no work)")
                         if ct is not None else "no cycle time: " + j["cycle_time_reason"]))
    if j["first_unit_s"] is not None:
        lines.append(f"first unit after {j['first_unit_s']:.3f} s; {res.units_done} of {res.units} units finished")
    if res.takt is not None:
        lines.append(f"takt {res.takt:.3f} s: " + ("MET" if res.takt_met else f"not judged ({j['cycle_time_reason']})" if res.takt_met is None
                                                   else f"MISSED by {ct - res.takt:.3f} s"))
    rows = [[n, f"{u['busy_s']:.2f}", f"{u['waiting_s']:.2f}", f"{u['idle_s']:.2f}", f"{u['utilisation'] * 100:.0f} %"]
            for n, u in j["robots"].items()]
    lines.append(table(["robot", "busy s", "waiting s", "idle s", "utilisation"], rows, "lrrrr"))
    waits = sorted(((t["total_s"], n, t["reason"]) for n, u in j["robots"].items() for t in u["waits"]), reverse=True)
    if waits:
        lines.append("waits that cost the most:")
        for t, n, why in waits[:5]:
            lines.append(f"  {n} waits for {why}: {t:.2f} s in all")
    if res.bottleneck:
        lines.append(f"bottleneck: {res.bottleneck}")
    if j["slowed"]:  # where reduced-speed zones re-timed moves (the full list: --json "slowed")
        by: dict = {}
        for x in j["slowed"]:
            by.setdefault((x["robot"], x["task"] or "program", x["step"]), []).append(x)
        lines.append(f"slowed for reduced-speed zones ({len(j['slowed'])} stretches, only where the zone is):")
        for (r, t, st), xs in sorted(by.items(), key=lambda kv: min(x["rate"] for x in kv[1]))[:5]:
            lines.append(f"  {r} {t} / {st}: to {min(x['rate'] for x in xs) * 100:.0f} % of its own speed, "
                         f"{max(x['end_s'] - x['start_s'] for x in xs):.2f} s at most, in {len(xs)} unit(s)")
    cp = res.critical_path[-12:]
    if cp:
        lines.append("critical path (the last steps before the last unit finished):")
        lines.append(table(["lane", "task", "step", "unit", "start s", "end s"],
                           [[e.lane, e.task, e.step, e.unit + 1, f"{e.start:.3f}", f"{e.end:.3f}"] for e in cp],
                           "llllrr"))
    if any(res.latency.values()):
        lines.append("sensor and PLC latency in the waits: " + ", ".join(
            f"{n} {t:.2f} s" for n, t in res.latency.items() if t))
    if safety is not None:
        from .safety import safety_text

        lines += safety_text(safety)
    for f in findings:
        if f.severity != "info":
            loc = f"{f.path}:{f.line}:{f.column}: " if f.path and f.line else ""
            rel = "".join(f" [{what} at {p}:{line}:{col}]" for p, line, col, what in f.related)
            lines.append(f"{loc}{f.severity.value}[{f.code}]: {f.message}{f.during()}{rel}" + (f"; {f.hint}" if f.hint
                                                                                                else ""))
    return "\n".join(lines)


def trajectory_csv(rows, chains: dict) -> str:
    """``t_s,robot,q1..qn (deg/mm),x_mm,y_mm,z_mm`` per sample (robots may differ in their joint count)."""
    n = max((len(q) for _, _, q, _ in rows), default=0)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["t_s", "robot"] + [f"q{j + 1}" for j in range(n)] + ["x_mm", "y_mm", "z_mm"])
    for t, robot, q, p in rows:
        kinds = chains[robot].kinds
        vals = [f"{math.degrees(v):.6f}" if k == "R" else f"{v * 1e3:.6f}" for v, k in zip(q, kinds)]
        w.writerow([f"{t:.6f}", robot] + vals + [""] * (n - len(vals)) + [f"{v * 1e3:.4f}" for v in p])
    return buf.getvalue()


def steady_window(res, units: int = 2) -> tuple[float, float] | None:
    """(start, end) s of ``units`` finished units two thirds into the run (the steady state a person reads the
    chart for: past the start-up, before the line drains and robots fall idle), or None when the run has too
    few units (the whole run is shown)."""
    ends = [e for _, _, e in res.unit_times]
    if len(ends) <= units + 1:
        return None
    k = min(max(units, (2 * len(ends)) // 3), len(ends) - 1)
    return float(ends[k - units]), float(ends[k])


GANTT_AXES_PT = 12 * 72 * 0.86  # the Gantt chart's axes width in points (12 in figure)


def fitted(text: str | None, frac: float, size: float = 6.0) -> str | None:
    """``text`` as it fits in a bar ``frac`` of the axes wide at ``size`` pt (cut with an ellipsis, at least three
    characters kept), or None when not even that fits."""
    if not text:
        return None
    n = int(frac * GANTT_AXES_PT / (0.6 * size))
    if n >= len(text):
        return text
    return text[:n - 1] + "…" if n >= 4 else None


def task_runs(entries, lo: float, hi: float) -> list:
    """(lane, task, unit, start, end) of each run of consecutive steps of one lane with the same task and unit,
    clipped to [lo, hi] (the label under a lane)."""
    out: list[tuple[str, str | None, int, float, float]] = []
    by_lane: dict = {}
    for e in sorted(entries, key=lambda e: (e.lane, e.start, e.id)):
        by_lane.setdefault(e.lane, []).append(e)
    for lane, es in by_lane.items():
        runs: list[tuple[tuple[str | None, int], float, float]] = []  # ((task, unit), start, end)
        for e in es:
            if e.kind == "wait":
                continue
            key = (e.task, e.unit)
            if runs and runs[-1][0] == key:
                runs[-1] = (key, runs[-1][1], e.end)
            else:
                runs.append((key, e.start, e.end))
        out += [(lane, task, unit, a, b) for (task, unit), a, b in runs]
    return [(ln, t, u, max(a, lo), min(b, hi)) for ln, t, u, a, b in out if min(b, hi) > max(a, lo)]


def gantt_figure(res, title: str = "", window: tuple[float, float] | None | Literal["steady"] = "steady"):
    """One lane per robot and piece of equipment, steps coloured by kind and labelled where they fit, waits hatched
    with their reason, the critical path outlined, time in s.

    ``window``: (start, end) s; "steady" (default) the last two finished units (:func:`steady_window`); None the
    whole run."""
    from .figures import mpl

    plt = mpl()
    shown_window = steady_window(res) if window == "steady" else window
    lo, hi = shown_window if shown_window is not None else (0.0, res.makespan if res.makespan > 1e-6 else 1.0)
    span = max(hi - lo, 1e-9)
    lanes = list(res.robots) + sorted({e.lane for e in res.entries if e.lane not in res.robots})
    crit = {e.id for e in res.critical_path}
    fig, ax = plt.subplots(figsize=(12, 1.8 + 0.7 * len(lanes)))
    for e in res.entries:
        a, b = max(e.start, lo), min(e.end, hi)
        if b - a <= 0:
            continue
        y = lanes.index(e.lane)
        w = b - a
        ax.barh(y, w, left=a, height=0.6, color=KIND_COLOURS.get(e.kind, "#cccccc"),
                hatch="//" if e.kind == "wait" else None, edgecolor="white", linewidth=0.3)
        if e.id in crit:  # an outline above the bar: it never hides the bar's colour
            ax.plot([a, b], [y - 0.36, y - 0.36], color="#d62728", lw=1.6, solid_capstyle="butt")
        label = fitted(e.waits_for if e.kind == "wait" else e.step.split(": ", 1)[-1], w / span)
        if label:
            ax.text(a + w / 2, y, label, ha="center", va="center", fontsize=6, clip_on=True)
    for lane, task, unit, a, b in task_runs(res.entries, lo, hi):  # under each lane: its task and unit
        text = fitted(f"{task} · u{unit + 1}" if task else f"u{unit + 1}", (b - a) / span, 5.5) or fitted(
            f"u{unit + 1}", (b - a) / span, 5.5)
        if text:
            y = lanes.index(lane)
            ax.plot([a, b], [y + 0.33, y + 0.33], color="#777777", lw=0.6, solid_capstyle="butt")
            ax.text((a + b) / 2, y + 0.35, text, ha="center", va="top", fontsize=5.5, color="#333333",
                    clip_on=True)
    for u, _, e in res.unit_times:  # unit marks: where each unit finishes
        if lo < e <= hi:
            ax.axvline(e, color="#555555", lw=0.5, ls=":", zorder=0)
            ax.text(e, 1.004, f"u{u + 1}", ha="center", va="bottom", fontsize=6, color="#555555",
                    transform=ax.get_xaxis_transform())
    w = steady_window(res)
    if res.cycle_time and w is not None and lo < w[1] and w[1] - res.cycle_time < hi:
        ax.axvspan(max(w[1] - res.cycle_time, lo), min(w[1], hi), color="#4292c6", alpha=0.08, zorder=0,
                   label=f"steady period {res.cycle_time:.2f} s")
    ax.set_xlim(lo, hi)
    ax.set_yticks(range(len(lanes)), lanes)
    ax.invert_yaxis()
    ax.set_xlabel("time (s)")
    from matplotlib.artist import Artist
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles: list[Artist] = [Patch(facecolor=c, label=k, hatch="//" if k == "wait" else None)
                             for k, c in KIND_COLOURS.items()]
    handles.append(Line2D([0], [0], color="#d62728", lw=1.6, label="critical path"))
    if res.cycle_time:
        handles.append(Patch(facecolor="#4292c6", alpha=0.25, label=f"{'steady' if res.steady else 'last'} period "
                             f"({res.cycle_time:.2f} s)"))
    handles.append(Line2D([0], [0], color="#555555", lw=0.8, ls=":", label="unit finished (uN)"))
    fig.legend(handles=handles, fontsize=7, ncol=min(len(handles), 8), loc="lower center", frameon=False)
    ct = (f"cycle time {res.cycle_time:.2f} s" + ("" if res.steady else " (not yet steady)") if res.cycle_time else
          f"no cycle time ({res.cycle_time_reason})" if res.cycle_time_reason else "")
    shown = ""
    if shown_window is not None:
        inside = [u for u, _, e in res.unit_times if lo + 1e-9 < e <= hi + 1e-9]  # units finished in the window
        which = f"units {inside[0] + 1}–{inside[-1] + 1}" if len(inside) > 1 else f"unit {inside[0] + 1}" if inside else ""
        shown = (f" — {which} of {len(res.unit_times)} finish here "
                 f"({lo:.1f}–{hi:.1f} s)" if inside else f" — {lo:.1f}–{hi:.1f} s")
    ax.set_title((title + ": " if title else "") + ct + shown, fontsize=10, pad=12)
    ax.grid(True, axis="x", lw=0.3)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    return fig


def period_rows(res, window: tuple[float, float] | None = None) -> list[list[str]]:
    """A row per step of one steady-state unit (the last one of the Gantt chart's window): lane, step, start s,
    duration s, and the wait before it with its reason — the table beside the Gantt chart."""
    if not res.unit_times:
        return []
    w = steady_window(res)
    u = next((u for u, _, e in res.unit_times if w is not None and abs(e - w[1]) < 1e-9), res.unit_times[-1][0])
    rows = []
    for e in sorted((e for e in res.entries if e.unit == u), key=lambda e: (e.lane, e.start, e.id)):
        if e.kind == "wait":
            continue
        wait = next((w for w in res.entries if w.kind == "wait" and w.lane == e.lane and abs(w.end - e.start) < 1e-9
                     and w.end - w.start > 1e-9), None)
        rows.append([e.lane, e.step, f"{e.start:.3f}", f"{e.end - e.start:.3f}",
                     f"{wait.end - wait.start:.3f} ({wait.waits_for})" if wait is not None else ""])
    return rows


def layout_figure(cell, res, safety, reach=None):
    """The top view of the cell with the safety results (render.safety.layout_figure)."""
    from .safety import layout_figure as fig

    return fig(cell, res, safety, reach)


def clearance_figure(safety, title: str = ""):
    """Clearance over time of the closest pairs (render.safety.clearance_figure)."""
    from .safety import clearance_figure as fig

    return fig(safety, title)
