"""A cell's reach: every robot's task poses judged (:class:`cellplan.reach.verdicts.RobotReach`), the arm
configurations a task keeps, the poses a motion plan moves to, the reach circles of a top view and the poses a
starter cell surely reaches.

Pure analysis over the cell model; results are the verdicts' dataclasses.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .verdicts import PoseCheck, RobotReach, Thresholds, Verdict


def configuration_changes(checks: list[PoseCheck], reach: "RobotReach | None" = None
                          ) -> tuple[list[PoseCheck], list[str]]:
    """(checks, flagged): checks whose task needs a branch change get the verdict configuration_change.

    A task's poses need a branch change when no IK branch is common to all of them.
    Where a common branch exists, every pose of the task is given its best solution
    on that branch (margins and conditioning recomputed with ``reach``). Returns new
    checks (the inputs are not changed) and the names of the flagged ones.
    """
    by_task: dict[str, list[int]] = {}
    for i, c in enumerate(checks):
        if c.task and c.solutions:
            by_task.setdefault(c.task, []).append(i)
    out = list(checks)
    flagged = []
    for task, idx in by_task.items():
        items = [checks[i] for i in idx]
        branch_sets = [{s.branch for s in c.solutions if s.branch} for c in items]
        if any(not b for b in branch_sets) or len(items) < 2:
            continue
        common = set.intersection(*branch_sets)
        if common:
            for i, c in zip(idx, items):
                if c.branch in common:
                    continue
                s = [s for s in c.solutions if s.branch in common][0]
                new = dict(joints=s.joints, branch=s.branch, position_error=s.position_error,
                           orientation_error=s.orientation_error)
                if reach is not None:
                    m, j, _ = reach.margins(s.joints)
                    w, cond = reach.conditioning(s.joints)
                    new.update(joint_margin=m, joint_margin_joint=j, manipulability=float(w), condition=float(cond))
                out[i] = replace(c, **new)
            continue
        runs = _runs(branch_sets)
        for k, (i, c) in enumerate(zip(idx, items)):
            if c.verdict == Verdict.OK:
                out[i] = replace(c, verdict=Verdict.CONFIGURATION_CHANGE,
                                 reason=_change_reason(task, [x.name for x in items], runs, k))
            flagged.append(c.name)
    return out, flagged


def _runs(branch_sets: list) -> list:
    """The poses of a task (in order) cut into the fewest runs that each keep one arm configuration:
    [(first index, last index, the branches common to the run)], greedily (a run goes on while a branch is
    common to it, which no other cut can beat). Neighbouring runs have no branch in common."""
    runs, start, common = [], 0, set(branch_sets[0])
    for k in range(1, len(branch_sets)):
        if common & branch_sets[k]:
            common &= branch_sets[k]
        else:
            runs.append((start, k - 1, common))
            start, common = k, set(branch_sets[k])
    return runs + [(start, len(branch_sets) - 1, common)]


def _change_reason(task: str, names: list, runs: list, k: int) -> str:
    """The reason of pose ``k`` of a task that changes arm configuration: the change next to the pose's run
    (the one after it, else the one before), by its two branches and the poses either side, and how many
    changes the task has. Not every pose's branch set: with 150 poses that made each reason 14,000
    characters (`cellplan ik` lists a pose's solutions and their branches)."""
    n = next(r for r, (a, b, _) in enumerate(runs) if a <= k <= b)
    m = min(n, len(runs) - 2)

    def side(a, b, branches):
        poses = f"`{names[a]}`" if a == b else f"`{names[a]}` … `{names[b]}` ({b - a + 1} poses)"
        more = f" (or {len(branches) - 1} more)" if len(branches) > 1 else ""
        return f"{poses}: {'/'.join(sorted(branches)[:1])}{more}"

    text = f"task `{task}` needs different arm configurations: {side(*runs[m])}, {side(*runs[m + 1])}"
    if len(runs) > 2:
        text += f" (change {m + 1} of {len(runs) - 1} in its {len(names)} poses)"
    return text


def with_planned(checks: list, reach: RobotReach, planned: dict, key) -> list:
    """``checks`` with each pose the motion plan moves to judged at the plan's joints (``planned``: key(pose) ->
    joints; ``key``: sim.program.pose_key): the joints, margin and conditioning reported are those simulated."""
    out = []
    for c in checks:
        q = planned.get(key(c.target)) if c.solutions else None
        if q is None:
            out.append(c)
            continue
        m, j, _ = reach.margins(q)
        w, cond = reach.conditioning(q)
        same = next((s for s in c.solutions if np.max(np.abs(np.where(reach.chain.revolute,
                                                                    (s.joints - q + np.pi) % (2 * np.pi) - np.pi,
                                                                    s.joints - q))) < 1e-6), None)
        out.append(replace(c, joints=np.asarray(q, float).copy(), joint_margin=m, joint_margin_joint=j,
                           manipulability=float(w), condition=float(cond), planned=True,
                           branch=same.branch if same is not None else c.branch))
    return out


def cell_reach(cell, robot: str | None = None, workspace=None, branches: bool = True, progress=None,
               planned: dict | None = None, key=None, search: bool = True) -> list:
    """Every robot's task poses of ``cell`` checked: [(robot name, RobotReach, [PoseCheck], workspace or None)].

    ``robot`` limits it to one robot; ``workspace`` (chain -> model) gives the boundary distances (a planar
    model is returned but not used); ``branches`` applies :func:`configuration_changes`; ``progress``
    (fraction, text) is told before and after each robot's poses. ``planned`` (robot -> {key(pose): joints},
    sim.plan.MotionPlan.planned) and ``key`` judge the poses a program moves to at the joints it moves to.
    ``search`` False: no orientation search for a pose without a solution (RobotReach.check).
    """
    from ..kinematics.robot import robot_kinematics
    from .taskposes import task_poses

    th = Thresholds.from_cell(cell)
    out = []
    for r in cell.robots:
        if robot is not None and r.name != robot:
            continue
        poses = task_poses(cell, r.name)
        rr = RobotReach(robot_kinematics(r, cell), th)
        ws = workspace(rr.chain) if workspace is not None and poses else None
        said = f"reach {r.name}: {len(poses)} poses"
        if progress and poses:
            progress(0.0, said)
        tell = (lambda f, said=said: progress(f, said)) if progress else None
        checks = rr.check(np.array([p.pose for p in poses]), [p.name for p in poses], [p.tolerance for p in poses],
                          workspace=None if ws is None or ws.planar else ws,
                          tasks=[p.task for p in poses], progress=tell, search=search) if poses else []
        if branches:
            checks, _ = configuration_changes(checks, rr)
        if planned and r.name in planned and key is not None:
            checks = with_planned(checks, rr, planned[r.name], key)
        if progress and poses:
            progress(1.0, f"reach {r.name}: {len(poses)} poses")
        out.append((r.name, rr, checks, ws))
    return out


def plan_reach(cell) -> dict:
    """Per robot whose first joint turns about the world's vertical: (x, y, r) in m — the point of that axis
    and the largest distance from it the TCP reaches (the reach circle of a top view); other robots left out."""
    from ..kinematics.robot import robot_kinematics

    out = {}
    for r in cell.robots:
        rr = RobotReach(robot_kinematics(r, cell))
        S = rr._screws
        if rr.chain.dof < 1 or not S.revolute[0]:
            continue
        R, t = rr.kin.base[:3, :3], rr.kin.base[:3, 3]
        w = R @ S.omega[0]
        if abs(abs(w[2]) - 1.0) > 1e-6:
            continue
        c = R @ S.point[0] + t
        out[r.name] = (float(c[0]), float(c[1]), rr.axial_ranges[0][1])
    return out


def starter_poses(kin, fractions=(0.35, 0.65), samples: int = 2000) -> tuple[list, np.ndarray]:
    """Where a robot surely reaches, for a starter cell: the world TCP poses (4, 4) at ``fractions`` of every
    joint's range (rounded to whole degrees and millimetres, so a structure with fewer than six axes gets its
    orientation exactly), and the (2, 2) xy bounding box (m) of the TCP over ``samples`` seeded random joint values."""
    ch = kin.chain
    lo = np.where(np.isfinite(ch.lower), ch.lower, -np.pi)
    hi = np.where(np.isfinite(ch.upper), ch.upper, np.pi)
    poses = []
    for f in fractions:
        q = lo + f * (hi - lo)
        q = np.where(ch.revolute, np.radians(np.round(np.degrees(q))), np.round(q * 1e3) / 1e3)
        H = kin.tcp(q, "world")
        poses.append(H[0] if H.ndim == 3 else H)
    P = kin.tcp(np.random.default_rng(0).uniform(lo, hi, (samples, len(lo))), "world")[:, :3, 3]
    return poses, np.array([P[:, :2].min(axis=0), P[:, :2].max(axis=0)])
