"""Keep-out geometry of a cell: which points lie inside (or within a margin of) an obstacle or a forbidden zone.

Point tests on the cell's primitives (boxes, cylinders, spheres, capsules; a mesh by its
bounding box, which contains it), in the world frame, m. Used to keep ISO 9283 test poses
and the tool out of the fixtures, and for the zones' point tests (safety.zones); the
certified collision check of the simulation is collision.cycle (docs/collision.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import transforms as tf
from ..model import frames as F
from ..model import schema as S


SEGMENT_STEP = 0.002  # m: points along a segment against a prism zone


@dataclass(frozen=True)
class KeepOut:
    """One body to stay out of: its name, kind ("obstacle" or "zone") and a point test."""

    name: str
    kind: str
    inv: np.ndarray  # world -> body frame (4, 4)
    shape: str  # box | cylinder | sphere | capsule | prism
    size: tuple  # per shape: half extents / (radius, half length) / (radius,) / polygon and z range

    def contains(self, points, margin: float = 0.0) -> np.ndarray:
        """(N,) bool: points (N, 3) in m, world frame, within ``margin`` of the body."""
        p = tf.apply(self.inv, np.atleast_2d(np.asarray(points, dtype=float)))
        if self.shape == "box":
            return np.all(np.abs(p) <= np.asarray(self.size) + margin, axis=1)
        if self.shape == "cylinder":
            r, h = self.size
            return (np.hypot(p[:, 0], p[:, 1]) <= r + margin) & (np.abs(p[:, 2]) <= h + margin)
        if self.shape == "sphere":
            return np.linalg.norm(p, axis=1) <= self.size[0] + margin
        if self.shape == "capsule":
            r, h = self.size
            z = np.clip(p[:, 2], -h, h)
            return np.linalg.norm(p - np.stack([0 * z, 0 * z, z], axis=1), axis=1) <= r + margin
        poly, (z0, z1) = self.size  # prism
        inside = _in_polygon(p[:, :2], np.asarray(poly))
        return inside & (p[:, 2] >= z0 - margin) & (p[:, 2] <= z1 + margin)


    def segment_distance(self, a, b) -> np.ndarray:
        """(N,) a lower bound (m) of the distance of segments a_i–b_i ((N, 3) each, world frame) to the body, 0 when a
        segment enters it. Convex shapes: the distance along a segment is convex in its parameter, so a ternary
        search brackets its minimum; the bound is the bracket's value less the segment's length times its width
        (1-Lipschitz), within 1e-9 m. A prism (maybe not convex): :meth:`_prism_segments`, within SEGMENT_STEP/2."""
        a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
        L = np.linalg.norm(b - a, axis=1)
        if self.shape == "prism":
            return self._prism_segments(a, b, L)
        lo, hi = np.zeros(len(a)), np.ones(len(a))
        for _ in range(60):
            m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
            f1 = self.distance(a + m1[:, None] * (b - a))
            f2 = self.distance(a + m2[:, None] * (b - a))
            lo, hi = np.where(f1 <= f2, lo, m1), np.where(f1 <= f2, m2, hi)
        t = 0.5 * (lo + hi)
        d = np.minimum.reduce([self.distance(a + t[:, None] * (b - a)), self.distance(a), self.distance(b)])
        return np.maximum(d - L * (hi - lo), 0.0)

    def _prism_segments(self, a, b, L) -> np.ndarray:
        """:meth:`segment_distance` for a prism (maybe not convex), branch and bound on the 1-Lipschitz distance along
        each segment: over a piece of length l with end distances f_a, f_b the distance is at least
        (f_a + f_b - l)/2. A piece is halved (all pieces of a level in one call) until that bound is within
        SEGMENT_STEP/2 of the smallest distance sampled on its segment, or it is SEGMENT_STEP long; the result is
        the smallest bound of its pieces: never above the true distance, at most SEGMENT_STEP/2 below it (as
        points every SEGMENT_STEP were), in as many points as the segment needs, not L/SEGMENT_STEP (a 1 km tool
        line: 500,000 points)."""
        n = len(a)
        fa, fb = self.distance(a), self.distance(b)
        best = np.minimum(fa, fb)  # the smallest sampled distance per segment
        low = np.full(n, np.inf)  # the smallest final piece bound per segment
        seg, ta, tb = np.arange(n), np.zeros(n), np.ones(n)
        while len(seg):
            ell = (tb - ta) * L[seg]
            lb = 0.5 * (fa + fb - ell)
            bad = ~np.isfinite(ell) | ~np.isfinite(lb)  # a non-finite end: bound 0 (inside), never split for ever
            lb = np.where(bad, 0.0, lb)
            final = bad | (ell <= SEGMENT_STEP) | (lb >= best[seg] - 0.5 * SEGMENT_STEP)
            np.minimum.at(low, seg[final], lb[final])
            k = ~final
            seg, ta, tb, fa, fb = seg[k], ta[k], tb[k], fa[k], fb[k]
            if not len(seg):
                break
            tm = 0.5 * (ta + tb)
            fm = self.distance(a[seg] + tm[:, None] * (b[seg] - a[seg]))
            np.minimum.at(best, seg, fm)
            seg, ta, tb, fa, fb = (np.concatenate([seg, seg]), np.concatenate([ta, tm]), np.concatenate([tm, tb]),
                                   np.concatenate([fa, fm]), np.concatenate([fm, fb]))
        return np.maximum(low, 0.0)

    def distance(self, points) -> np.ndarray:
        """(N,) the Euclidean distance (m) of points (N, 3), world frame, to the body: 0 inside (exact for every
        shape: a box's, a cylinder's or a prism's nearest point, a sphere's or a capsule's axis distance)."""
        p = tf.apply(self.inv, np.atleast_2d(np.asarray(points, dtype=float)))
        if self.shape == "box":
            return np.linalg.norm(np.maximum(np.abs(p) - np.asarray(self.size), 0.0), axis=1)
        if self.shape == "cylinder":
            r, h = self.size
            return np.hypot(np.maximum(np.hypot(p[:, 0], p[:, 1]) - r, 0.0), np.maximum(np.abs(p[:, 2]) - h, 0.0))
        if self.shape == "sphere":
            return np.maximum(np.linalg.norm(p, axis=1) - self.size[0], 0.0)
        if self.shape == "capsule":
            r, h = self.size
            z = np.clip(p[:, 2], -h, h)
            return np.maximum(np.linalg.norm(p - np.stack([0 * z, 0 * z, z], axis=1), axis=1) - r, 0.0)
        poly, (z0, z1) = self.size  # prism: the polygon's distance in plan, the z range's in height
        poly = np.asarray(poly, dtype=float)
        xy = p[:, :2]
        dxy = np.full(len(p), np.inf)
        for a, b in zip(poly, np.roll(poly, -1, axis=0)):
            ab = b - a
            u = np.clip(((xy - a) @ ab) / max(float(ab @ ab), 1e-300), 0.0, 1.0)
            dxy = np.minimum(dxy, np.linalg.norm(xy - (a + u[:, None] * ab), axis=1))
        dxy = np.where(_in_polygon(xy, poly), 0.0, dxy)
        dz = np.maximum(np.maximum(z0 - p[:, 2], p[:, 2] - z1), 0.0)
        return np.hypot(dxy, dz)


def _in_polygon(xy, poly) -> np.ndarray:
    """Even-odd rule, vectorised over points (N, 2)."""
    x, y = xy[:, 0], xy[:, 1]
    inside = np.zeros(len(xy), bool)
    for (x0, y0), (x1, y1) in zip(poly, np.roll(poly, -1, axis=0)):
        crosses = (y0 > y) != (y1 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
        inside ^= crosses & (x < xc)
    return inside


def keep_outs(cell: S.Cell, robot: str | None = None) -> list[KeepOut]:
    """The obstacles and the forbidden zones (that apply to ``robot``) of a cell."""
    table = F.frame_table(cell)
    out = []
    for o in cell.obstacles:
        H = F.world_pose(cell, o.pose, table)
        if o.kind == "box":
            out.append(KeepOut(o.name, "obstacle", tf.invert_transform(H), "box", tuple(np.asarray(o.size) / 2)))
        elif o.kind in ("cylinder", "capsule"):
            assert o.radius is not None and o.length is not None  # the schema's Shape asks them of these kinds
            out.append(KeepOut(o.name, "obstacle", tf.invert_transform(H), o.kind, (o.radius, o.length / 2)))
        elif o.kind == "sphere":
            out.append(KeepOut(o.name, "obstacle", tf.invert_transform(H), "sphere", (o.radius,)))
        elif o.kind == "mesh" and o.file:
            try:
                from ..model import meshes

                m = meshes.load(o.file)
                m.apply_scale(o.scale * (1e-3 if o.mesh_units == "mm" else 1.0))
                lo, hi = m.bounds
                c = (lo + hi) / 2
                out.append(KeepOut(o.name, "obstacle", tf.invert_transform(H @ tf.trans(c)), "box",
                                   tuple((hi - lo) / 2)))
            except (ValueError, OSError):
                continue
    names = [z.name for z in cell.safety.zones if z.rule == "forbidden" and (not z.robots or robot in z.robots)]
    return out + keep_outs_of_zones(cell, names, table)


def keep_outs_of_zones(cell: S.Cell, names, table=None) -> list[KeepOut]:
    """The zones named in ``names`` (any rule) as point tests, world frame."""
    table = table if table is not None else F.frame_table(cell)
    out = []
    for z in cell.safety.zones:
        if z.name not in names:
            continue
        H = F.resolve(cell, z.relative_to, table) if z.relative_to not in (None, "world") else np.eye(4)
        if z.box is not None:
            lo, hi = np.asarray(z.box[0]), np.asarray(z.box[1])
            out.append(KeepOut(z.name, "zone", tf.invert_transform(H @ tf.trans((lo + hi) / 2)), "box",
                               tuple((hi - lo) / 2)))
        else:
            assert z.polygon is not None  # a zone has exactly one of box or polygon (the schema's Zone)
            out.append(KeepOut(z.name, "zone", tf.invert_transform(H), "prism",
                               (tuple(map(tuple, z.polygon)), tuple(z.z) if z.z else (0.0, 2.5))))
    return out


def blocked_by(bodies: list[KeepOut], points, margin: float) -> list[str]:
    """Names of the bodies any of ``points`` (N, 3) lies in (within ``margin``)."""
    return [b.name for b in bodies if b.contains(points, margin).any()]
