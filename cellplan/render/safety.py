"""Collision and safety results of a simulated cycle: JSON (keys fixed, units in the names), text, the layout."""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING, Any

from .text import shorten

if TYPE_CHECKING:
    from matplotlib.transforms import Bbox


def _r(x, nd=6):
    """Rounded for JSON; None for None and for a value that is not finite (JSON has no NaN or Infinity)."""
    return None if x is None or not math.isfinite(x) else round(float(x), nd)


def _mm(x, nd=3):
    return None if x is None or not math.isfinite(x) else round(float(x) * 1e3, nd)


NEVER_MEASURED = ("never measured: the two bodies are never in the cell at the same time (a held part is checked "
                  "only while it is in the gripper)")


def safety_json(rep) -> dict:
    """The safety keys of `cellplan simulate --json` (docs/json.md) from a safety.report.SafetyReport."""
    col = rep.collision
    return {
        "collision_mode": col.mode,
        "certified": col.certified,
        "certified_except": [str(b) for b in col.certified_except],
        "collisions": [{"time_s": _r(c.time), "a": str(c.a), "b": str(c.b),
                        "point_mm": None if c.point is None else [_mm(v) for v in c.point],
                        "distance_mm": _mm(c.distance), "decided": c.certified,
                        "piece": c.piece or None, "corner": getattr(c, "corner", "") or None}
                       for c in col.collisions],
        "clearance": [{"a": str(c.a), "b": str(c.b), "min_mm": _mm(c.min_distance), "time_s": _r(c.time),
                       "lower_bound_mm": _mm(c.lower_bound),
                       "min_reason": None if math.isfinite(c.min_distance) else NEVER_MEASURED}
                      for c in col.clearance],
        "allowed_contacts": [{"a": str(a), "b": str(b), "rule": why} for a, b, why in col.allowed],
        "zones": [{"zone": z.zone, "rule": z.rule, "entries": len(z.entries),
                   "entry_list": [{"robot": r, "body": str(b), "start_s": _r(s), "end_s": _r(e)}
                                  for r, b, s, e in z.entries],
                   "max_speed_mm_s": _mm(z.max_speed, 1), "limit_mm_s": _mm(z.limit, 1), "verdict": z.verdict}
                  for z in rep.zones],
        "safety_distances": [{"device": d.device, "kind": d.kind, "robot": d.robot,
                              "body": None if d.body is None else str(d.body),
                              "required_mm": _mm(d.required, 1), "actual_mm": _mm(d.actual, 1),
                              "stopping_time_s": _r(d.T), "verdict": d.verdict} for d in rep.distances],
        "scenarios": [{"name": sc.name, "cycle_time_s": _r(sc.cycle_time), "lost_per_stop_s": _r(sc.lost)}
                      for sc in rep.scenarios],
        "separation": [{"zone": s.zone, "robot": s.robot, "max_mm": _mm(s.max_distance, 1), "time_s": _r(s.time)}
                       for s in rep.separation],
        "pairs_checked": col.pairs,
        "distance_evaluations": col.evaluations,
        "geometry": [{"body": str(b), "source": src} for b, src in col.geometry],
        "geometry_skipped": [{"element": str(e), "reason": why} for e, why in col.skipped],
    }


def geometry_rows(geometry) -> list[list[str]]:
    """[bodies, geometry] rows: consecutive bodies of one robot (or station) with the same geometry on one row
    (``geometry``: (collision.ids.BodyId, source) pairs)."""
    rows: list = []
    for body, src in geometry:
        owner, name = (body.owner, body.part) if body.owned else ("", str(body))
        if rows and rows[-1][0] == owner and rows[-1][2] == src:
            rows[-1][1].append(name)
        else:
            rows.append([owner, [name], src])
    return [[f"{o}/{', '.join(_runs(n))}" if o else ", ".join(_runs(n)), src] for o, n, src in rows]


def _runs(names: list[str]) -> list[str]:
    """``names`` with each run of three or more numbered alike ("placed carton 1", "placed carton 2", ...) as one
    ("placed carton 1–50")."""
    out: list = []  # [prefix, first, last] or a name
    for name in names:
        m = re.fullmatch(r"(.*\D)(\d+)", name)
        if m and out and isinstance(out[-1], list) and out[-1][0] == m[1] and out[-1][2] + 1 == int(m[2]):
            out[-1][2] = int(m[2])
        else:
            out.append([m[1], int(m[2]), int(m[2])] if m else name)
    text = []
    for x in out:
        if isinstance(x, str):
            text.append(x)
        elif x[2] - x[1] >= 2:
            text.append(f"{x[0]}{x[1]}–{x[2]}")
        else:
            text += [f"{x[0]}{n}" for n in range(x[1], x[2] + 1)]
    return text


def safety_text(rep) -> list[str]:
    from .text import table

    col = rep.collision
    lines = []
    if col.mode == "off":
        lines.append("collisions: not checked (--collision off)")
    elif col.certified:
        lines.append(f"collisions: none; every motion certified ({col.pairs} pairs, {col.evaluations} distance "
                     f"evaluations, ε = {col.tolerance * 1e3:.2f} mm)")
    elif col.free:
        lines.append(f"collisions: none found ({col.pairs} pairs, {col.evaluations} distance evaluations, ε = "
                     f"{col.tolerance * 1e3:.2f} mm); certified except for {', '.join(map(str, col.certified_except))} "
                     "(geometry that does not enclose the real body, or none: CP316)")
    else:
        what = "certified check" if col.mode == "certified" else "sampled check (not a proof)"
        lines.append(f"collisions ({what}): {len(col.collisions)} pair(s) touch")
        if col.collisions:
            lines.append(table(["time s", "body", "touches", "at x, y, z mm"],
                               [[f"{c.time:.3f}", str(c.a), str(c.b) + (f" ({c.piece})" if c.piece else "")
                                 + (f" on a corner path in {c.corner}" if getattr(c, "corner", "") else ""),
                                 "" if c.point is None else
                                 ", ".join(f"{v * 1e3:.0f}" for v in c.point)] for c in col.collisions], "rlll"))
    if col.clearance:
        lines.append("closest pairs:")
        lines.append(table(["body", "and", "min mm", "at s", "proven ≥ mm"],
                           [[str(c.a), str(c.b), f"{c.min_distance * 1e3:.1f}", "" if c.time is None else
                             f"{c.time:.3f}", f"{c.lower_bound * 1e3:.1f}"] if math.isfinite(c.min_distance) else
                            [str(c.a), str(c.b), "never measured", "", ""] for c in col.clearance[:8]], "llrrr"))
    if col.geometry:
        lines.append("collision geometry:")
        lines.append(table(["bodies", "geometry"], geometry_rows(col.geometry), "ll"))
    if col.allowed:
        lines.append(f"allowed contacts: {len(col.allowed)} pair(s) (" + "; ".join(
            sorted({why for _, _, why in col.allowed})) + ")")
    rows = []
    for z in rep.zones:
        lim = f"{z.limit * 1e3:.0f}" if z.limit else ""
        rows.append([z.zone, z.rule, len(z.entries), f"{z.max_speed * 1e3:.0f}", lim, z.verdict])
    if rows:
        lines.append(table(["zone", "rule", "entries", "max mm/s", "limit mm/s", "verdict"], rows, "llrrrl"))
    if rep.distances:
        lines.append(table(["device", "ISO 13855", "required mm", "actual mm", "verdict"],
                           [[d.device, d.kind, f"{d.required * 1e3:.0f}",
                             "" if d.actual is None else f"{d.actual * 1e3:.0f}", d.verdict] for d in rep.distances],
                           "llrrl"))
    for sc in rep.scenarios:
        lines.append(f"scenario {sc.name}: cycle time {sc.cycle_time:.3f} s ({sc.lost:.2f} s lost per stop)"
                     if sc.cycle_time is not None else f"scenario {sc.name}: no cycle time (too few units)")
    for s in rep.separation:
        lines.append(f"separation (ISO/TS 15066) in {s.zone}: a person keeps at least {s.max_distance * 1e3:.0f} mm "
                     f"from {s.robot} (largest at {s.time:.2f} s)")
    return lines


def _device(ax, dev, req, Polygon) -> list:
    """One safety device on the layout figure, mm: a plane as a line with its ISO 13855 distance S on both sides
    (dashed), an outline as a hatched polygon (a scanner's warning field dashed, its further field sets dotted),
    each figure named with its S and verdict where it was computed. The labels it placed."""
    c, out = dev.colour, []
    for n, (figure, pts) in enumerate(dev.outlines()):
        d = req.get(figure)
        said = f": S = {d.required * 1e3:.0f} mm ({d.verdict})" if d else ""
        if dev.measured_from == "plane":
            (x0, y0), (x1, y1) = pts
            ax.plot([x0 * 1e3, x1 * 1e3], [y0 * 1e3, y1 * 1e3], color=c, lw=3)
            if d is not None:
                L = math.hypot(x1 - x0, y1 - y0)
                nx, ny = -(y1 - y0) / L, (x1 - x0) / L
                for sgn in (1, -1):
                    S = d.required * sgn
                    ax.plot([(x0 + nx * S) * 1e3, (x1 + nx * S) * 1e3], [(y0 + ny * S) * 1e3, (y1 + ny * S) * 1e3],
                            color=c, ls="--", lw=0.8)
                out.append(_label(ax, f"{dev.tag}{figure}{said}", ((x0 + x1) * 500, (y0 + y1) * 500), c, 7))
            continue
        ax.add_patch(Polygon([(x * 1e3, y * 1e3) for x, y in pts], fill=False, hatch=dev.hatch if n == 0 else None,
                             ls="-" if n == 0 else ":", color=c))
        cx, cy = (sum(p[k] for p in pts) / len(pts) * 1e3 for k in (0, 1))
        out.append(_label(ax, f"{dev.tag}{figure}{said}", (cx, cy), c, 7))
    for pts in dev.warnings():
        ax.add_patch(Polygon([(x * 1e3, y * 1e3) for x, y in pts], fill=False, ls="--", lw=0.8, color=c))
    return out


def layout_figure(cell, res, rep, reach=None):
    """Top view: obstacles, fences, zones, every safety device with its ISO 13855 distance, robot
    bases with their reach circles (``reach``: robot -> (x, y, r) m, reach.cells.plan_reach) and the TCP
    paths swept over the cycle; mm."""
    from matplotlib.patches import Circle, Polygon, Rectangle

    from .figures import mpl

    plt = mpl()
    fig, ax = plt.subplots(figsize=(8, 8))
    labels: list = []
    for o in cell.obstacles:
        x, y = o.pose.xyz[0] * 1e3, o.pose.xyz[1] * 1e3
        if o.kind == "box":
            sx, sy = o.size[0] * 1e3, o.size[1] * 1e3
            ax.add_patch(Rectangle((x - sx / 2, y - sy / 2), sx, sy, color="#7f7f7f", alpha=0.5))
        elif o.radius:
            ax.add_patch(Circle((x, y), o.radius * 1e3, color="#7f7f7f", alpha=0.5))
        labels.append(_label(ax, o.name, (x, y)))
    for c in cell.conveyors:
        x0, y0 = c.pose.xyz[0], c.pose.xyz[1]  # the path in the conveyor frame (its yaw ignored in this sketch)
        ax.plot([(x0 + p[0]) * 1e3 for p in c.path], [(y0 + p[1]) * 1e3 for p in c.path], color="#bcbd22",
                lw=max((c.width or 0.3) * 40, 2), alpha=0.5, solid_capstyle="butt")
        labels.append(_label(ax, c.name, ((x0 + c.path[0][0]) * 1e3, (y0 + c.path[0][1]) * 1e3), "#8c8c00"))
    zc = {"forbidden": "#d62728", "reduced_speed": "#ff7f0e", "monitored": "#1f77b4", "interference": "#9467bd"}
    for z in cell.safety.zones:  # above the obstacles and equipment, with their edges: none hidden by another fill
        hatch = "xx" if z.rule == "forbidden" else None
        kw: dict[str, Any] = {"alpha": 0.18, "fc": zc[z.rule], "ec": zc[z.rule], "lw": 1.2, "hatch": hatch,
                              "zorder": 3, "label": f"zone {z.name} ({z.rule})"}
        if z.box is not None:
            (x0, y0, _), (x1, y1, _) = z.box
            ax.add_patch(Rectangle((x0 * 1e3, y0 * 1e3), (x1 - x0) * 1e3, (y1 - y0) * 1e3, **kw))
        else:
            ax.add_patch(Polygon([(x * 1e3, y * 1e3) for x, y in z.polygon], **kw))
        labels.append(_label(ax, z.name, _zone_xy(z), zc[z.rule]))
    labels += _feeders(ax, cell)
    for fe in cell.safety.fences:
        ax.plot([p[0] * 1e3 for p in fe.path], [p[1] * 1e3 for p in fe.path], color="k", lw=2)
        for g in fe.gates:
            a, b = _along(fe.path, g.at), _along(fe.path, g.at + g.width)
            ax.plot([a[0] * 1e3, b[0] * 1e3], [a[1] * 1e3, b[1] * 1e3], color="#e6550d", lw=4, solid_capstyle="butt",
                    zorder=4)
            labels.append(_label(ax, f"gate {g.name}" + (" (interlocked)" if g.interlocked else ""),
                                 ((a[0] + b[0]) * 500, (a[1] + b[1]) * 500), "#e6550d"))
    req = {d.device: d for d in rep.distances}
    for dev in cell.safety.devices:  # every kind alike (schema.Device): its plane or outline, named with its S
        labels += _device(ax, dev, req, Polygon)
    colours = ["#2ca02c", "#e377c2", "#17becf", "#bcbd22"]
    colour_of = {r.name: colours[i % 4] for i, r in enumerate(cell.robots)}  # a robot's path in its base's colour
    for name, pts in sorted(rep.swept.items()):
        ax.plot(pts[:, 0] * 1e3, pts[:, 1] * 1e3, ".", ms=1.5, color=colour_of.get(name, "#7f7f7f"),
                label=f"{name}: TCP path")
    for i, r in enumerate(cell.robots):
        x, y = r.base.xyz[0] * 1e3, r.base.xyz[1] * 1e3
        ax.plot([x], [y], "s", color=colours[i % 4], ms=8)
        labels.append(_label(ax, r.name, (x, y), colours[i % 4], 8, bold=True))
        if reach and r.name in reach:
            cx, cy, rad = reach[r.name]
            ax.add_patch(Circle((cx * 1e3, cy * 1e3), rad * 1e3, fill=False, ls=":", lw=1, color=colours[i % 4],
                                label=f"{r.name}: reach {rad * 1e3:.0f} mm"))
    for c in rep.collision.collisions:
        if c.point is not None:
            ax.plot([c.point[0] * 1e3], [c.point[1] * 1e3], "x", color="#d62728", ms=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper right")
    marks = "+: pick and place poses" + ("; red ×: contacts" if any(c.point is not None for c in rep.collision.collisions)
                                          else "")
    ax.set_title(shorten(cell.cell.name or "", 60) + f": layout (top view); {marks}", fontsize=10)
    fig.tight_layout()
    declutter(fig, labels)
    return fig


def _label(ax, text, xy, colour="#333333", size=6, bold=False):
    """A label just above ``xy`` (mm) on a white box (declutter moves it where it overlaps another)."""
    return ax.annotate(text, xy, fontsize=size, ha="center", va="bottom", xytext=(0, 5), textcoords="offset points",
                       color=colour, fontweight="bold" if bold else "normal", zorder=6,
                       bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.75})


OFFSETS = [(0, 5), (0, -14), (0, 16), (0, -25), (0, 27), (0, -36), (0, 38), (0, -47), (0, 49), (0, -58), (0, 60)]


def declutter(fig, labels) -> None:
    """Move each label (in order) to the first offset of :data:`OFFSETS`, and then sideways, at which its box
    overlaps no label placed before it."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    placed: list[Bbox] = []
    for t in labels:
        for dx in (0, 40, -40, 80, -80):
            for ox, oy in OFFSETS:
                t.xyann = (ox + dx, oy)
                bb = t.get_window_extent(r).expanded(1.02, 1.05)
                if not any(bb.overlaps(p) for p in placed):
                    break
            else:
                continue
            break
        placed.append(t.get_window_extent(r))


def label_boxes(fig) -> list:
    """The window boxes of every label of the figure's axes (for tests: none may overlap)."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    return [(t.get_text(), t.get_window_extent(r)) for ax in fig.axes for t in ax.texts]


def _zone_xy(z) -> tuple[float, float]:
    if z.box is not None:
        (x0, y0, _), (x1, y1, _) = z.box
        return (x0 + x1) * 500, max(y0, y1) * 1e3
    xs, ys = [p[0] for p in z.polygon], [p[1] for p in z.polygon]
    return (min(xs) + max(xs)) * 500, max(ys) * 1e3


def _along(path, s: float):
    """The point (m) at distance ``s`` along the polyline ``path`` (clamped to its ends)."""
    for a, b in zip(path, path[1:]):
        L = math.hypot(b[0] - a[0], b[1] - a[1])
        if s <= L or (a, b) == (path[-2], path[-1]):
            u = min(max(s / L, 0.0), 1.0) if L > 0 else 0.0
            return a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])
        s -= L
    return path[-1]


def _feeders(ax, cell) -> list:
    """Every feeder (machines, pallets, tables, bowls, magazines): its pick poses (x), the rectangle round them
    and its shapes' boxes, and a label with its kind."""
    import numpy as np
    from matplotlib.patches import Rectangle

    from ..model import frames as F
    from ..reach.taskposes import feeder_poses

    table = F.frame_table(cell)
    out = []
    for f in cell.feeders:
        H = F.resolve(cell, f.name, table)
        pts = [T[:2, 3] for _, T in feeder_poses(cell, f, None, table)]  # every pick (a pallet's slots)
        for sh in f.shapes:
            if sh.kind == "box":
                c = (H @ F.pose_matrix(sh.pose))[:2, 3]
                ax.add_patch(Rectangle(((c[0] - sh.size[0] / 2) * 1e3, (c[1] - sh.size[1] / 2) * 1e3), sh.size[0] * 1e3,
                                       sh.size[1] * 1e3, fc="#c6dbef", ec="#3182bd", alpha=0.6, zorder=2))
        P = np.array(pts) * 1e3
        ax.plot(P[:, 0], P[:, 1], "+", color="#3182bd", ms=5, zorder=4)
        lo, hi = P.min(axis=0) - 40, P.max(axis=0) + 40
        ax.add_patch(Rectangle(lo, *(hi - lo), fill=False, ec="#3182bd", lw=1, ls="-" if f.kind == "machine" else "--",
                               zorder=4))
        out.append(_label(ax, f"{f.name} ({f.kind.replace('_', ' ')})", ((lo[0] + hi[0]) / 2, hi[1]), "#3182bd"))
    return out


def clearance_figure(rep, title: str = ""):
    """Distance over time of the closest pairs (mm), with the clearance requirement and the tolerance."""
    from .figures import mpl

    plt = mpl()
    col = rep.collision
    fig, ax = plt.subplots(figsize=(11, 4.5))
    for (a, b), (t, d) in col.series.items():
        ax.plot(t, d * 1e3, lw=1, label=f"{a} – {b}")
    if col.clearance_required > 0:
        ax.axhline(col.clearance_required * 1e3, color="#d62728", ls="--", lw=0.8, label="required clearance")
    for c in col.collisions:
        ax.axvline(c.time, color="#d62728", lw=0.5, alpha=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance (mm)")
    ax.set_ylim(bottom=0)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title((title + ": " if title else "") + "clearance of the closest pairs (20 ms samples; red: contacts)",
                 fontsize=10)
    fig.tight_layout()
    return fig
