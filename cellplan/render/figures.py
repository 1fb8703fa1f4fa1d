"""Figures (matplotlib, headless): ISO 9946-style workspace views."""

from __future__ import annotations

import io
import math

import numpy as np


def _mpl():
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "cellplan"  # reproducible SVG ids
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: str) -> bytes:
    """Render to PNG or SVG bytes (deterministic: no dates in the metadata)."""
    fmt = "svg" if str(path).lower().endswith(".svg") else "png"
    buf = io.BytesIO()
    meta = {"Date": None} if fmt == "svg" else {"Software": "cellplan"}
    fig.savefig(buf, format=fmt, dpi=130, metadata=meta, bbox_inches="tight")
    return buf.getvalue()


def workspace_figure(ws, title: str, c_w=None, points=None, point_labels=None):
    """Top view and side view through the base axis: reachable and dexterous boundaries,
    maximum reach, the workspace centre c_w and the cell's task points (base frame, mm)."""
    plt = _mpl()
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6))
    mm = 1e3
    res = ws.resolution
    reach = ws.reachable
    dex = ws.dexterity >= 1.0 - 1e-9
    x = (ws.origin[0] + np.arange(reach.shape[0]) * res) * mm
    y = (ws.origin[1] + np.arange(reach.shape[1]) * res) * mm
    z = (ws.origin[2] + np.arange(reach.shape[2]) * res) * mm
    # top view: projection along z
    top_r, top_d = reach.any(axis=2), dex.any(axis=2)
    ax = axes[0]
    _fill(ax, x, y, top_r.T, "#9ecae1", "reachable")
    _fill(ax, x, y, top_d.T, "#3182bd", "dexterous")
    t = np.linspace(0, 2 * math.pi, 361)
    ax.plot(ws.max_reach * mm * np.cos(t), ws.max_reach * mm * np.sin(t), "k--", lw=0.8,
            label=f"max reach {ws.max_reach * mm:.0f} mm")
    ax.set_xlabel("x (mm, base frame)")
    ax.set_ylabel("y (mm, base frame)")
    ax.set_title("top view (projection)")
    # side view: section through the base z axis, in the plane of c_w (x-z when c_w is on the axis)
    ang = 0.0 if c_w is None or math.hypot(c_w[0], c_w[1]) < 1e-9 else math.atan2(c_w[1], c_w[0])
    s = np.arange(-reach.shape[0], reach.shape[0]) * res
    px, py = s * math.cos(ang), s * math.sin(ang)
    ix = np.clip(np.rint((px - ws.origin[0]) / res).astype(int), 0, reach.shape[0] - 1)
    iy = np.clip(np.rint((py - ws.origin[1]) / res).astype(int), 0, reach.shape[1] - 1)
    valid = (np.abs(px - (ws.origin[0] + ix * res)) <= res) & (np.abs(py - (ws.origin[1] + iy * res)) <= res)
    side_r = reach[ix, iy, :] & valid[:, None]
    side_d = dex[ix, iy, :] & valid[:, None]
    ax2 = axes[1]
    _fill(ax2, s * mm, z, side_r.T, "#9ecae1", "reachable")
    _fill(ax2, s * mm, z, side_d.T, "#3182bd", "dexterous")
    ax2.set_xlabel(f"distance from the base axis along {math.degrees(ang):.0f}° (mm)")
    ax2.set_ylabel("z (mm, base frame)")
    ax2.set_title("side view (section through the base axis)")
    for a in axes:
        a.plot([0], [0], marker="+", color="k", ms=12, mew=1.5, label="base axis")
    if c_w is not None:
        axes[0].plot(c_w[0] * mm, c_w[1] * mm, "r*", ms=12, label="c_w")
        axes[1].plot(math.hypot(c_w[0], c_w[1]) * mm * (1 if abs(ang) < 7 else 1), c_w[2] * mm, "r*", ms=12, label="c_w")
    if points is not None and len(points):
        P = np.asarray(points) * mm
        axes[0].plot(P[:, 0], P[:, 1], "o", color="#e6550d", ms=4, label="task points")
        d = P[:, 0] * math.cos(ang) + P[:, 1] * math.sin(ang)
        axes[1].plot(d, P[:, 2], "o", color="#e6550d", ms=4, label="task points (projected)")
    for a in axes:
        a.set_aspect("equal")
        a.grid(True, lw=0.3)
        a.legend(loc="upper right", fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def _fill(ax, u, v, mask, colour, label):
    if not mask.any():
        return
    ax.contourf(u, v, mask.astype(float), levels=[0.5, 1.5], colors=[colour], alpha=0.85)
    ax.contour(u, v, mask.astype(float), levels=[0.5], colors=["#08306b"], linewidths=0.7)
    ax.plot([], [], color=colour, lw=6, label=label)


def area_figure(ws, title: str):
    """The working area of a planar chain."""
    plt = _mpl()
    fig, ax = plt.subplots(figsize=(6, 6))
    g = ws.area_grid
    u = (ws.area_origin[0] + np.arange(g.shape[0]) * ws.resolution) * 1e3
    v = (ws.area_origin[1] + np.arange(g.shape[1]) * ws.resolution) * 1e3
    _fill(ax, u, v, g.T, "#9ecae1", f"working area {ws.working_area:.4f} m²")
    ax.set_xlabel("u (mm, in the plane of motion)")
    ax.set_ylabel("v (mm)")
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title)
    return fig
