"""ISO 9283 test planning (method.md §10): the test cube, P1-P5, the measuring plane, the command sequence.

Positions in m, base frame. :func:`plan_test` chooses the cube for a robot;
the geometry functions are pure and batched where it matters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

CYCLES = {"pose": 30, "distance": 30, "stabilization": 3, "multidirectional": 30, "path": 10}
DRIFT_HOURS = 8.0


def cube_corners(centre, edge) -> np.ndarray:
    """C1..C8 of a cube with edges parallel to the base frame: C1-C4 bottom (counter-clockwise from
    (-,-)), C5-C8 top above them."""
    c = np.asarray(centre, dtype=float)
    h = edge / 2.0
    xy = [(-h, -h), (h, -h), (h, h), (-h, h)]
    return np.array([c + (x, y, -h) for x, y in xy] + [c + (x, y, h) for x, y in xy])


def test_points(centre, edge, fraction: float = 0.10) -> dict[str, np.ndarray]:
    """P1..P5 on the diagonal plane C1-C2-C7-C8: P1 at the centre, P2-P5 at ``fraction`` of the plane's
    diagonal from its corners C1, C2, C7, C8 (P2 and P4 diagonally opposite, as the distance test needs)."""
    C = cube_corners(centre, edge)
    c1, c2, c7, c8 = C[0], C[1], C[6], C[7]
    pts = {"P1": np.asarray(centre, dtype=float)}
    for name, corner, opposite in (("P2", c1, c7), ("P3", c2, c8), ("P4", c7, c1), ("P5", c8, c2)):
        pts[name] = corner + fraction * (opposite - corner)
    return pts


def plane_of(centre, edge) -> dict:
    """The measuring plane C1-C2-C7-C8 of a cube (centre (3,) m, edge m): corners, points (m), unit normal, diagonal (m)."""
    C = cube_corners(centre, edge)
    n = np.cross(C[1] - C[0], C[7] - C[0])
    return {"corners": ["C1", "C2", "C7", "C8"], "points_m": [C[i] for i in (0, 1, 6, 7)],
            "normal": n / np.linalg.norm(n), "diagonal_m": float(np.linalg.norm(C[6] - C[0]))}


def largest_cube(reachable, centre, orientation, edge_max: float = 2.0, tol: float = 0.001,
                 samples_per_edge: int = 5) -> float:
    """The largest edge (m) of a cube centred at ``centre`` such that ``reachable(points, R)`` holds at
    its corners, a grid on its faces and P1..P5 (bisection)."""
    R = np.asarray(orientation, dtype=float)

    def ok(a):
        if a <= 0:
            return True
        C = cube_corners(centre, a)
        u = np.linspace(-a / 2, a / 2, samples_per_edge)
        g = np.array(np.meshgrid(u, u, u)).reshape(3, -1).T
        on_face = np.isclose(np.abs(g), a / 2).any(axis=1)
        pts = np.concatenate([C, np.asarray(centre) + g[on_face], np.array(list(test_points(centre, a).values()))])
        return bool(np.all(reachable(pts, R)))

    if not ok(tol):
        return 0.0
    lo, hi = tol, edge_max
    if ok(hi):
        return hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return lo


def move_outwards(reachable, centre, orientation, reach: float, tries: int = 16) -> tuple[np.ndarray, float]:
    """For a work centre out of reach (near the base axis, say): centres moved outwards from the base z
    axis at the same height, from 15 % to 90 % of ``reach``; the one with the largest cube and its edge."""
    c = np.asarray(centre, dtype=float)
    u = np.array([c[0], c[1], 0.0])
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 1e-9 else np.array([1.0, 0.0, 0.0])
    best = (c, 0.0)
    for frac in np.linspace(0.15, 0.9, tries):
        c_try = np.array([0.0, 0.0, c[2]]) + u * frac * reach
        e = largest_cube(reachable, c_try, orientation)
        if e > best[1]:
            best = (c_try, e)
    return best


def test_sequence(points: dict, velocities=(100, 50, 10), loads=(100, 10)) -> list[dict]:
    """Command poses in the order ISO 9283 runs them, for each load and velocity."""
    rows = []
    for load in loads:
        for vel in velocities:
            rows.append(dict(test="pose", cycle=0, step=0, pose="P1", load_pct=load, velocity_pct=vel))
            for cyc in range(1, CYCLES["pose"] + 1):
                for k, name in enumerate(("P5", "P4", "P3", "P2", "P1")):
                    rows.append(dict(test="pose", cycle=cyc, step=k + 1, pose=name, load_pct=load, velocity_pct=vel))
            for cyc in range(1, CYCLES["distance"] + 1):
                for k, name in enumerate(("P2", "P4")):
                    rows.append(dict(test="distance", cycle=cyc, step=k + 1, pose=name, load_pct=load,
                                     velocity_pct=vel))
            if vel == 100:
                for cyc in range(1, CYCLES["stabilization"] + 1):
                    for k, name in enumerate(("P1", "P2", "P3", "P4", "P5")):
                        rows.append(dict(test="stabilization", cycle=cyc, step=k + 1, pose=name, load_pct=load,
                                         velocity_pct=vel))
    rows.append(dict(test="drift", cycle=1, step=1, pose="P4", load_pct=100, velocity_pct=100,
                     note=f"cycle P4 -> P2 continuously for {DRIFT_HOURS:g} h, measuring at P4"))
    return rows


@dataclass(frozen=True)
class TestPlan:
    """An ISO 9283 test plan for one robot: the cube, the measuring plane and P1-P5 (base frame, m, rad)."""

    robot: str
    centre: np.ndarray  # (3,) m, base frame
    centre_source: str
    edge: float  # m
    rotation: np.ndarray  # (3, 3) tool orientation at the test poses, base frame
    rpy: tuple[float, float, float]  # rad, the same orientation as roll, pitch, yaw
    points: dict  # P1..P5 -> (3,) m, base frame
    base: np.ndarray  # (4, 4) base in the world
    plane: dict  # corners, points_m, normal, diagonal_m
    sequence: tuple  # command rows (dicts), see test_sequence
    notes: tuple = ()  # what limited or moved the cube, and warnings (a small cube)
    reach_edge: float | None = None  # m: the edge the robot's reach alone would allow at this centre

    @property
    def corners(self) -> np.ndarray:
        """C1..C8 (8, 3) m, base frame."""
        return cube_corners(self.centre, self.edge)

    def world(self, p) -> np.ndarray:
        """A base-frame point (3,) in the world frame."""
        return self.base[:3, :3] @ np.asarray(p, dtype=float) + self.base[:3, 3]


SMALL_CUBE = 0.2  # a test cube with an edge under this fraction of the robot's reach is small: warn


def plan_test(kin, rpy, centre_world=None, task_points_world=(), workspace_centroid=None,
              reach_bound: float | None = None, keep_out=(), margin: float = 0.02) -> TestPlan:
    """The largest test cube (edges parallel to the base frame) for the robot ``kin`` with the tool at ``rpy``.

    The centre is ``centre_world`` when given (world frame, m); else the one, near the mean of the
    cell's task points, that gives the largest cube (the mean, or moved to the middle of the height
    the robot reaches there, as for a SCARA's stroke); else ``workspace_centroid()`` (base frame).
    Every corner, face point and P1-P5, with the tool from the flange to the TCP, must be reachable
    and clear (``margin``) of the ``keep_out`` bodies (:mod:`cellplan.safety.keepout`): the cube
    shrinks or moves, and the plan says so. A centre out of reach (not given by the user) moves
    outwards from the base axis. :class:`cellplan.errors.AnalysisError` when no cube fits.
    """
    from .. import transforms as tf
    from ..errors import AnalysisError
    from ..kinematics import ik

    chain = kin.tcp_chain
    base_inv = np.linalg.inv(kin.base)
    R = tf.rpy_to_matrix(rpy)
    notes = []
    extent = None  # m: the height the robot reaches above and below the centre (a SCARA's stroke)
    tool = np.asarray(kin.tool)
    tool_pts = [tf.invert_transform(tool)[:3, 3] * f for f in (0.0, 0.25, 0.5, 0.75, 1.0)]  # TCP→flange, TCP frame

    def solvable(points, Rm):
        T = np.broadcast_to(np.eye(4), (len(points), 4, 4)).copy()
        T[:, :3, :3] = Rm
        T[:, :3, 3] = points
        return ik.solve_arrays(chain, T, retry=False, first_only=True, stages=((8, 60),)).success

    def clear(points, Rm):
        if not keep_out:
            return np.ones(len(points), bool)
        ok = np.ones(len(points), bool)
        for t in tool_pts:
            world = tf.apply(kin.base, np.asarray(points) + np.asarray(Rm) @ t)
            for b in keep_out:
                ok &= ~b.contains(world, margin)
        return ok

    def reachable(points, Rm):
        return solvable(points, Rm) & clear(points, Rm)

    if reach_bound is None or not math.isfinite(reach_bound):
        reach_bound = kin.tcp_chain.reach_bound()
    if centre_world is not None:
        c_base, source = tf.apply(base_inv, np.asarray(centre_world, dtype=float)), "--centre"
        edge = largest_cube(reachable, c_base, R, edge_max=2.0)
    elif len(task_points_world):
        mean = np.mean([tf.apply(base_inv, p) for p in task_points_world], axis=0)
        cands = [(mean, "mean of the cell's task points")]
        zs = mean[2] + np.linspace(-1.0, 1.0, 81) * max(reach_bound or 1.0, 0.1)
        col = np.array([[mean[0], mean[1], z] for z in zs])
        ok = reachable(col, R)
        if ok.any():
            z_mid = 0.5 * (zs[ok].min() + zs[ok].max())
            extent = float(zs[ok].max() - zs[ok].min())
            cands.append((np.array([mean[0], mean[1], z_mid]), "above the cell's task points, at the middle of the "
                          "height the robot reaches there"))
        # the used region around the task points: a little higher, a little farther out or in
        rho = math.hypot(mean[0], mean[1])
        u = np.array([mean[0], mean[1], 0.0]) / rho if rho > 1e-9 else np.array([1.0, 0.0, 0.0])
        for dz in (0.1, 0.2, 0.3):
            for dr in (-0.1, 0.0, 0.1):
                c = mean + np.array([0.0, 0.0, dz * reach_bound]) + u * dr * reach_bound
                cands.append((c, f"near the cell's task points ({dz * reach_bound * 1e3:+.0f} mm in z, "
                              f"{dr * reach_bound * 1e3:+.0f} mm radially: the largest cube there)"))
        best = max(((largest_cube(reachable, c, R, edge_max=2.0), c, why) for c, why in cands), key=lambda x: x[0])
        edge, c_base, source = best
    else:
        c_base, source = workspace_centroid(), "centroid of the dexterous workspace"
        edge = largest_cube(reachable, c_base, R, edge_max=2.0)
    if edge <= 0 and centre_world is None and math.isfinite(reach_bound) and reach_bound > 0:
        moved, e = move_outwards(reachable, c_base, R, reach_bound)
        if e > 0:
            c_base, edge = moved, e
            source += " (out of reach or blocked there: moved outwards from the base axis at the same height)"
    if edge <= 0:
        raise AnalysisError(f"no test cube fits at {np.round(c_base * 1e3, 1).tolist()} mm (base frame) with the "
                            f"tool at rpy {[round(math.degrees(a), 3) for a in rpy]} deg: the centre itself is not "
                            "reachable, or the tool hits a fixture there; give --centre or --rpy")
    reach_edge = largest_cube(solvable, c_base, R, edge_max=2.0) if keep_out else edge
    if keep_out and reach_edge > edge + 0.002:
        from ..safety.keepout import blocked_by

        big = cube_corners(c_base, min(reach_edge, edge + 0.01))
        pts = np.concatenate([big, np.array(list(test_points(c_base, min(reach_edge, edge + 0.01)).values()))])
        hit = sorted({n for t in tool_pts for n in blocked_by(keep_out, tf.apply(kin.base, pts + R @ t), margin)})
        notes.append(f"cube shrunk from {reach_edge * 1e3:.0f} mm to {edge * 1e3:.0f} mm to keep the tool "
                     f"{margin * 1e3:.0f} mm clear of " + (", ".join(hit) if hit else "the cell's fixtures"))
    scale = min(reach_bound, extent) if extent else reach_bound
    if math.isfinite(scale) and edge < SMALL_CUBE * scale:
        what = "reach" if scale == reach_bound else "reachable height there"
        notes.append(f"small test cube: {edge * 1e3:.0f} mm is under {SMALL_CUBE:.0%} of the robot's {what} "
                     f"({scale * 1e3:.0f} mm); ISO 9283 asks for the largest cube in the most used part of "
                     "the workspace: check the tool orientation (--rpy) and the centre (--centre)")
    points = test_points(c_base, edge)
    return TestPlan(kin.name, c_base, source, edge, R, tuple(rpy), points, np.asarray(kin.base), plane_of(c_base, edge),
                    tuple(test_sequence(points)), tuple(notes), reach_edge)
