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

    @property
    def corners(self) -> np.ndarray:
        """C1..C8 (8, 3) m, base frame."""
        return cube_corners(self.centre, self.edge)

    def world(self, p) -> np.ndarray:
        """A base-frame point (3,) in the world frame."""
        return self.base[:3, :3] @ np.asarray(p, dtype=float) + self.base[:3, 3]


def plan_test(kin, rpy, centre_world=None, task_points_world=(), workspace_centroid=None,
              reach_bound: float | None = None) -> TestPlan:
    """The largest test cube (edges parallel to the base frame) for the robot ``kin`` with the tool at ``rpy``.

    The centre is ``centre_world`` when given (world frame, m); else the mean of the
    cell's task points; else ``workspace_centroid()`` (base frame). A centre out of
    reach (and not given by the user) moves outwards from the base axis to where the
    largest cube fits. :class:`cellplan.errors.AnalysisError` when no cube fits.
    """
    from .. import transforms as tf
    from ..errors import AnalysisError
    from ..kinematics import ik

    chain = kin.tcp_chain
    base_inv = np.linalg.inv(kin.base)
    R = tf.rpy_to_matrix(rpy)
    if centre_world is not None:
        c_base, source = tf.apply(base_inv, np.asarray(centre_world, dtype=float)), "--centre"
    elif len(task_points_world):
        c_base = np.mean([tf.apply(base_inv, p) for p in task_points_world], axis=0)
        source = "mean of the cell's task points"
    else:
        c_base, source = workspace_centroid(), "centroid of the dexterous workspace"

    def reachable(points, Rm):
        T = np.broadcast_to(np.eye(4), (len(points), 4, 4)).copy()
        T[:, :3, :3] = Rm
        T[:, :3, 3] = points
        return ik.solve_arrays(chain, T, retry=False, seeds=8, iterations=100).success

    edge = largest_cube(reachable, c_base, R, edge_max=2.0)
    if reach_bound is None or not math.isfinite(reach_bound):
        reach_bound = kin.tcp_chain.reach_bound()
    if edge <= 0 and centre_world is None and math.isfinite(reach_bound) and reach_bound > 0:
        moved, e = move_outwards(reachable, c_base, R, reach_bound)
        if e > 0:
            c_base, edge = moved, e
            source += " (out of reach there: moved outwards from the base axis at the same height)"
    if edge <= 0:
        raise AnalysisError(f"no test cube fits at {np.round(c_base * 1e3, 1).tolist()} mm (base frame) with the "
                            f"tool at rpy {[round(math.degrees(a), 3) for a in rpy]} deg: the centre itself is not "
                            "reachable; give --centre or --rpy")
    points = test_points(c_base, edge)
    return TestPlan(kin.name, c_base, source, edge, R, tuple(rpy), points, np.asarray(kin.base), plane_of(c_base, edge),
                    tuple(test_sequence(points)))
