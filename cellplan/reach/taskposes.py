"""Every TCP pose a cell asks of its robots: targets, picks, places, approach and retreat points.

* targets: for their robot, or for every robot when they name none;
* a task's pick: the named or numbered pick pose of its feeder, every pick pose
  when it names none (every slot of a pallet); a rotating table presents its
  ``work_position`` (or the index given as ``pick``); a conveyor stop its frame;
* a task's place: ``place`` (in the frame of ``to`` unless it says otherwise) or
  the frame of ``to`` (a target, a conveyor stop, a feeder's pick poses — every
  slot of a pallet);
* approach and retreat points: the pick and place poses moved by the task's
  offset along the TCP's own axes (a bare distance goes back along the tool
  axis, -z of the TCP);
* a program's moves to frames: every pose a `move: {to: ...}` goes to (every
  pick of a feeder it names), moved back by its `offset`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import transforms as tf
from ..model import frames as F
from ..model import schema as S


@dataclass(frozen=True)
class TaskPose:
    """One TCP pose a cell asks of a robot: (4, 4) world pose in m, its name, task and orientation tolerance (rad)."""
    robot: str
    name: str
    pose: np.ndarray  # 4x4, world frame
    task: str | None = None
    tolerance: float | None = None  # rad, accepted orientation error


def _pallet_slots(f: S.Feeder):
    p = f.pallet
    out = []
    for layer in range(p.layers):
        for r in range(p.rows):
            for c in range(p.columns):
                H = tf.trans([c * p.pitch[1], r * p.pitch[0], layer * p.layer_height]) @ F.pose_matrix(p.first)
                out.append((f"r{r + 1}c{c + 1}" + (f"l{layer + 1}" if p.layers > 1 else ""), H))
    return out


def _table_position(f: S.Feeder, k: int):
    t = f.table
    return tf.rot_z(2 * math.pi * (k - 1) / t.positions) @ tf.trans([t.radius, 0.0, 0.0]) @ F.pose_matrix(t.pick)


def feeder_poses(cell: S.Cell, f: S.Feeder, pick=None, table=None):
    """[(label, world pose)] of a feeder's pick poses (one when ``pick`` names or numbers one)."""
    table = table if table is not None else F.frame_table(cell)
    base = F.resolve(cell, f.name, table)
    if f.pallet is not None:
        slots = _pallet_slots(f)
        if isinstance(pick, int):
            slots = [slots[pick - 1]]
        return [(label, base @ H) for label, H in slots]
    if f.table is not None:
        k = pick if isinstance(pick, int) else f.table.work_position
        return [(f"position{k}", base @ _table_position(f, k))]
    picks = list(enumerate(f.picks, start=1))
    if isinstance(pick, int):
        picks = [picks[pick - 1]]
    elif isinstance(pick, str):
        picks = [(k, p) for k, p in picks if p.name == pick]
    if not picks:
        return [("frame", base)]
    out = []
    for k, p in picks:
        parent = F.resolve(cell, p.relative_to, table) if p.relative_to else base
        out.append((p.name or f"pick{k}", parent @ F.pose_matrix(p)))
    return out


def _frame_poses(cell, name, table):
    feeders = {f.name: f for f in cell.feeders}
    if name in feeders:
        return feeder_poses(cell, feeders[name], table=table)
    return [("", F.resolve(cell, name, table))]


def _offset_matrix(offset) -> np.ndarray | None:
    if offset is None:
        return None
    if isinstance(offset, (int, float)):
        return tf.trans([0.0, 0.0, -float(offset)])
    return tf.trans(np.asarray(offset.direction) * offset.distance)


def task_poses(cell: S.Cell, robot: str | None = None) -> list[TaskPose]:
    """Every TCP pose of the cell, for one robot or all."""
    table = F.frame_table(cell)
    robots = [r.name for r in cell.robots if robot is None or r.name == robot]
    out: list[TaskPose] = []
    for t in cell.targets:
        for r in robots:
            if t.robot in (None, r):
                out.append(TaskPose(r, t.name, F.world_pose(cell, t.pose, table), None, t.tolerance))
    for task in cell.tasks:
        if task.robot not in robots:
            continue
        tp = task_pose_sets(cell, task, table)
        for kind, poses in (("pick", tp.picks), ("place", tp.places)):
            for label, H in poses:
                base = f"{task.name}:{kind}" + (f"[{label}]" if label and len(poses) > 1 else "")
                out.append(TaskPose(task.robot, base, H, task.name))
                for word, M in (("approach", tp.approach), ("retreat", tp.retreat)):
                    if M is not None:
                        out.append(TaskPose(task.robot, f"{base}:{word}", H @ M, task.name))
        for label, H in tp.vias:
            out.append(TaskPose(task.robot, f"{task.name}:{label}", H, task.name))
    names = {(p.robot, p.name) for p in out}
    for r in cell.robots:  # a program's moves: every pose it moves to, as a task's are (offsets, every pick)
        if r.name not in robots:
            continue
        for k, ins in enumerate(r.program):
            mv = ins.move
            if mv is None or mv.to is None:
                continue
            off = _offset_matrix(mv.offset) if mv.offset else None
            if off is None and (r.name, mv.to) in names:
                continue  # a target already checked for this robot
            for label, H in _frame_poses(cell, mv.to, table):
                name = f"program step {k + 1}: {mv.to}" + (f"[{label}]" if label and "." not in mv.to else "") + (
                    f" offset {mv.offset * 1e3:g} mm" if off is not None else "")
                if (r.name, name) not in names:
                    names.add((r.name, name))
                    out.append(TaskPose(r.name, name, H if off is None else H @ off, None))
    return out


@dataclass(frozen=True)
class TaskPoses:
    """The poses of one task: picks and places as [(label, (4, 4) world pose, m)], approach and retreat offsets
    as (4, 4) transforms in the TCP frame (None when the task has none)."""

    picks: list
    places: list
    approach: np.ndarray | None
    retreat: np.ndarray | None
    vias: list = field(default_factory=list)  # [(label, (4, 4) world pose)] passed between pick and place


def task_pose_sets(cell: S.Cell, task: S.Task, table=None) -> TaskPoses:
    """Every pick and place pose of ``task`` (every slot of a pallet), with its approach and retreat offsets."""
    table = table if table is not None else F.frame_table(cell)
    feeders = {f.name: f for f in cell.feeders}
    picks = []
    if task.source in feeders:
        picks = feeder_poses(cell, feeders[task.source], task.pick, table)
    elif task.source is not None:
        picks = [("", F.resolve(cell, task.source, table))]
    places = []
    if task.place is not None:
        rel = task.place.relative_to or task.to
        places = [("", F.resolve(cell, rel, table) @ F.pose_matrix(task.place))]
    elif task.to is not None:
        places = _frame_poses(cell, task.to, table)
    vias = []
    for k, v in enumerate(task.via):
        frame = v.to or v.relative_to
        H = F.resolve(cell, frame, table) if frame not in (None, "world") else np.eye(4)
        vias.append((f"via {k + 1}" + (f" {v.to}" if v.to else ""), H @ F.pose_matrix(v)))
    return TaskPoses(picks, places, _offset_matrix(task.approach), _offset_matrix(task.retreat), vias)
