"""Named frames of a cell and their resolution to the world frame.

Frames: ``world``; every robot (its base; also ``ROBOT.base``); feeders,
conveyors, obstacles and targets by name; conveyor stops as ``CONVEYOR.STOP``;
feeder pick poses as ``FEEDER.PICK`` when named. ``ROBOT.flange`` and
``ROBOT.tcp`` move with the joints and cannot anchor a fixed pose.
"""

from __future__ import annotations

import numpy as np

from .. import transforms as tf
from . import schema as S


class FrameError(ValueError):
    def __init__(self, message: str, kind: str):
        super().__init__(message)
        self.kind = kind  # "unknown" | "cycle" | "moving"


def pose_matrix(pose: S.Pose) -> np.ndarray:
    return tf.pose_to_matrix(pose.xyz, pose.rpy)


def polyline_point(points, distance: float) -> np.ndarray | None:
    """The point at ``distance`` along a polyline, or None past its end."""
    pts = np.asarray(points, dtype=float)
    seg = np.diff(pts, axis=0)
    lengths = np.linalg.norm(seg, axis=1)
    if distance < 0 or distance > lengths.sum() + 1e-9:
        return None
    acc = 0.0
    for a, d, L in zip(pts[:-1], seg, lengths):
        if distance <= acc + L or L == 0 and distance <= acc:
            t = 0.0 if L == 0 else (distance - acc) / L
            return a + t * d
        acc += L
    return pts[-1]


def stop_matrix(conveyor: S.Conveyor, stop: S.ConveyorStop) -> np.ndarray:
    """Pose of a conveyor stop in the conveyor frame."""
    H = np.eye(4)
    if stop.at is not None:
        p = polyline_point(conveyor.path, stop.at)
        if p is not None:
            H = tf.trans(p)
    if stop.pose is not None:
        H = H @ pose_matrix(stop.pose) if stop.at is not None else pose_matrix(stop.pose)
    return H


def frame_table(cell: S.Cell) -> dict[str, tuple[str | None, np.ndarray]]:
    """name -> (parent frame name or None for world, transform of the frame in its parent)."""
    table: dict[str, tuple[str | None, np.ndarray]] = {}
    for r in cell.robots:
        table[r.name] = (r.base.relative_to, pose_matrix(r.base))
        table[f"{r.name}.base"] = (r.name, np.eye(4))
    for f in cell.feeders:
        table[f.name] = (f.pose.relative_to, pose_matrix(f.pose))
        for p in f.picks:
            if p.name:
                table[f"{f.name}.{p.name}"] = (p.relative_to or f.name, pose_matrix(p))
    for c in cell.conveyors:
        table[c.name] = (c.pose.relative_to, pose_matrix(c.pose))
        for s in c.stops:
            table[f"{c.name}.{s.name}"] = (c.name, stop_matrix(c, s))
    for o in cell.obstacles:
        table[o.name] = (o.pose.relative_to, pose_matrix(o.pose))
    for t in cell.targets:
        table[t.name] = (t.relative_to, pose_matrix(t.pose))
    return table


def moving_frames(cell: S.Cell) -> set[str]:
    return {f"{r.name}.{suffix}" for r in cell.robots for suffix in ("flange", "tcp")}


def resolve(cell: S.Cell, name: str | None, table=None) -> np.ndarray:
    """World pose (4x4) of the named frame; None and "world" are the world frame."""
    table = table if table is not None else frame_table(cell)
    H = np.eye(4)
    seen: list[str] = []
    while name not in (None, "world"):
        if name in seen:
            raise FrameError("frames refer to each other in a cycle: " + " -> ".join(seen + [name]), "cycle")
        seen.append(name)
        if name not in table:
            if name in moving_frames(cell):
                raise FrameError(f"`{name}` moves with the robot's joints; a fixed pose cannot be given in it",
                                 "moving")
            raise FrameError(f"unknown frame `{name}`", "unknown")
        parent, local = table[name]
        H = local @ H
        name = parent
    return H


def world_pose(cell: S.Cell, pose: S.Pose, table=None) -> np.ndarray:
    return resolve(cell, pose.relative_to, table) @ pose_matrix(pose)
