"""Named frames of a cell and their resolution to the world frame.

Frames: ``world``; every robot (its base; also ``ROBOT.base``); feeders,
conveyors, obstacles and targets by name; conveyor stops as ``CONVEYOR.STOP``;
feeder pick poses as ``FEEDER.PICK`` when named. ``ROBOT.flange`` and
``ROBOT.tcp`` move with the joints and cannot anchor a fixed pose.

The frame graph (who is relative to whom) needs no arrays; numpy is imported
only when a transform is asked for, so validating a cell stays light.
"""

from __future__ import annotations

import math
from typing import Callable

from ..errors import FrameError  # noqa: F401 - raised here, one home in cellplan.errors
from . import schema as S


def pose_matrix(pose: S.Pose):
    from .. import transforms as tf

    return tf.pose_to_matrix(pose.xyz, pose.rpy)


def path_length(points) -> float:
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def polyline_point(points, distance: float):
    """The point at ``distance`` along a polyline (a tuple), or None past its end."""
    if distance < 0 or distance > path_length(points) + 1e-9:
        return None
    acc = 0.0
    for a, b in zip(points, points[1:]):
        L = math.dist(a, b)
        if distance <= acc + L:
            t = 0.0 if L == 0 else (distance - acc) / L
            return tuple(x + t * (y - x) for x, y in zip(a, b))
        acc += L
    return tuple(points[-1])


def stop_matrix(conveyor: S.Conveyor, stop: S.ConveyorStop):
    """Pose of a conveyor stop in the conveyor frame."""
    import numpy as np

    from .. import transforms as tf

    H = np.eye(4)
    if stop.at is not None:
        p = polyline_point(conveyor.path, stop.at)
        if p is not None:
            H = tf.trans(p)
    if stop.pose is not None:
        H = H @ pose_matrix(stop.pose) if stop.at is not None else pose_matrix(stop.pose)
    return H


def _eye():
    import numpy as np

    return np.eye(4)


Table = dict[str, tuple[str | None, Callable]]


def frame_table(cell: S.Cell) -> Table:
    """name -> (parent frame name or None for world, a function giving the frame in its parent)."""
    table: Table = {}
    for r in cell.robots:
        table[r.name] = (r.base.relative_to, lambda r=r: pose_matrix(r.base))
        table[f"{r.name}.base"] = (r.name, _eye)
    for f in cell.feeders:
        table[f.name] = (f.pose.relative_to, lambda f=f: pose_matrix(f.pose))
        for p in f.picks:
            if p.name:
                table[f"{f.name}.{p.name}"] = (p.relative_to or f.name, lambda p=p: pose_matrix(p))
    for c in cell.conveyors:
        table[c.name] = (c.pose.relative_to, lambda c=c: pose_matrix(c.pose))
        for s in c.stops:
            table[f"{c.name}.{s.name}"] = (c.name, lambda c=c, s=s: stop_matrix(c, s))
    for o in cell.obstacles:
        table[o.name] = (o.pose.relative_to, lambda o=o: pose_matrix(o.pose))
    for t in cell.targets:
        table[t.name] = (t.relative_to, lambda t=t: pose_matrix(t.pose))
    return table


def moving_frames(cell: S.Cell) -> set[str]:
    return {f"{r.name}.{suffix}" for r in cell.robots for suffix in ("flange", "tcp")}


def ancestry(cell: S.Cell, name: str | None, table: Table | None = None) -> list[str]:
    """The frames from ``name`` up to the world; raises FrameError for unknown, moving or cyclic frames."""
    table = table if table is not None else frame_table(cell)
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
        name = table[name][0]
    return seen


def resolve(cell: S.Cell, name: str | None, table: Table | None = None):
    """[T3] World pose (4x4) of the named frame (poses relative to a frame post-multiply it); None and "world" are the world frame."""
    table = table if table is not None else frame_table(cell)
    H = _eye()
    for frame in ancestry(cell, name, table):
        H = table[frame][1]() @ H
    return H


def world_pose(cell: S.Cell, pose: S.Pose, table: Table | None = None):
    return resolve(cell, pose.relative_to, table) @ pose_matrix(pose)
