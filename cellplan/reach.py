"""Reachability of TCP poses by a robot, with verdicts and reasons a person understands.

Pure analysis: poses in (N, 4, 4) world-frame arrays, SI units; results are
plain dataclasses that the renderers turn into text and JSON.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import ik
from . import kinematics as K
from . import transforms as tf

ERROR_VERDICTS = ("unreachable", "orientation")
WARNING_VERDICTS = ("joint_margin", "singular", "configuration_change")


@dataclass(frozen=True)
class Thresholds:
    joint_margin: float = math.radians(5.0)  # rad, revolute joints
    joint_margin_length: float = 0.005  # m, prismatic joints
    min_manipulability: float = 1e-3
    max_condition: float = 100.0
    position_tolerance: float = 1e-5
    orientation_tolerance: float = math.radians(0.01)

    @classmethod
    def from_cell(cls, cell) -> "Thresholds":
        r = cell.cell.checks.reach
        return cls(r.joint_margin, r.joint_margin_length, r.min_manipulability, r.max_condition,
                   r.position_tolerance, r.orientation_tolerance)


@dataclass
class PoseCheck:
    """The verdict for one TCP pose."""

    name: str
    target: np.ndarray  # 4x4 world
    verdict: str
    reason: str
    joints: np.ndarray | None = None  # the chosen solution (rad / m)
    solutions: list = field(default_factory=list)  # every in-limit solution (ik.Solution)
    position_error: float | None = None  # m
    orientation_error: float | None = None  # rad
    joint_margin: float | None = None  # smallest distance to a limit: rad (R) or m (T), of the chosen solution
    joint_margin_joint: int | None = None
    manipulability: float | None = None
    condition: float | None = None
    branch: str = ""
    boundary_distance: float | None = None  # m, to the reachable workspace boundary (if a model is given)
    task: str | None = None

    @property
    def ok(self) -> bool:
        return self.verdict == "ok"

    @property
    def severity(self) -> str:
        if self.verdict in ERROR_VERDICTS:
            return "error"
        if self.verdict in WARNING_VERDICTS:
            return "warning"
        return "ok"


class RobotReach:
    """IK and explanations for one robot (its TCP chain, placed in the world)."""

    def __init__(self, kin: K.RobotKinematics, thresholds: Thresholds | None = None):
        self.kin = kin
        self.chain = kin.tcp_chain
        self.th = thresholds or Thresholds()
        self.base_inv = tf.invert_transform(kin.base)

    # -- geometry used in explanations ------------------------------------- #

    @cached_property
    def _screws(self):
        return ik.screws(self.chain)

    @cached_property
    def shoulder(self) -> np.ndarray | None:
        """Base-frame point the reach is measured from: where axes 1 and 2 come closest (None if parallel)."""
        S = self._screws
        if self.chain.dof < 2 or not (S.revolute[0] and S.revolute[1]):
            return None
        p, _ = ik._closest_point(S.point[0], S.omega[0], S.point[1], S.omega[1])
        return p

    @cached_property
    def reach_range(self) -> tuple[float, float]:
        """(min, max) TCP distance from the shoulder over sampled joint values (m)."""
        if self.shoulder is None:
            return (0.0, np.inf)
        ch = self.chain
        lo = np.where(np.isfinite(ch.lower), ch.lower, -np.pi)
        hi = np.where(np.isfinite(ch.upper), ch.upper, np.pi)
        rng = np.random.default_rng(0)
        q = lo + (hi - lo) * rng.random((40000, ch.dof))
        # extremes of the arm joints are where reach peaks: add the corners of joints 2-3
        corners = np.array(np.meshgrid(*[np.linspace(lo[j], hi[j], 25) for j in (1, 2)])).reshape(2, -1).T
        qc = np.zeros((corners.shape[0], ch.dof))
        qc[:, 1:3] = corners
        H = K.fk(ch, np.concatenate([q, qc]))
        d = np.linalg.norm(H[:, :3, 3] - self.shoulder, axis=1)
        return float(d.min()), float(d.max())

    # -- solving ------------------------------------------------------------ #

    def to_base(self, T_world) -> np.ndarray:
        return self.base_inv @ np.asarray(T_world, dtype=float)

    def solve(self, T_world, reference=None) -> list[ik.IKResult]:
        return ik.solve(self.chain, self.to_base(T_world), self.th.position_tolerance,
                        self.th.orientation_tolerance, reference=reference)

    def check(self, T_world, names=None, tolerances=None, reference=None, workspace=None) -> list[PoseCheck]:
        """Verdicts for TCP targets (N, 4, 4) in the world frame."""
        T_world = np.asarray(T_world, dtype=float).reshape(-1, 4, 4)
        N = T_world.shape[0]
        names = names or [f"pose{i + 1}" for i in range(N)]
        tolerances = tolerances or [None] * N
        results = self.solve(T_world, reference)
        out = []
        for i, res in enumerate(results):
            tol = tolerances[i]
            if not res.solutions and tol:
                self._relaxed(res, tol)
            out.append(self._verdict(names[i], T_world[i], res))
        if workspace is not None:
            d = workspace.boundary_distance(self.to_base(T_world)[:, :3, 3])
            for c, di in zip(out, d):
                c.boundary_distance = float(di)
        return out

    def _relaxed(self, res: ik.IKResult, tol: float):
        """A target with an orientation tolerance: accept the best in-limit pose within it."""
        q, _ = ik.numeric_solve(self.chain, res.target[None], weights=(1, 1, 1, 0.05, 0.05, 0.05))
        dp, dR = ik._errors(self.chain, q[0], np.repeat(res.target[None], q.shape[1], axis=0))
        inside = self.chain.within_limits(q[0])
        ok = (dp <= self.th.position_tolerance) & (dR <= tol) & inside
        if ok.any():
            k = int(np.argmin(np.where(ok, dR, np.inf)))
            res.solutions.append(ik.Solution(q[0, k].copy(), float(dp[k]), float(dR[k]), "within tolerance", True))

    # -- verdicts ------------------------------------------------------------ #

    def margins(self, q) -> tuple[float, int, np.ndarray]:
        """Smallest normalised joint margin: (margin in the joint's unit, joint index, all margins)."""
        ch = self.chain
        m = np.minimum(q - ch.lower, ch.upper - q)
        limit = np.where(ch.revolute, self.th.joint_margin, self.th.joint_margin_length)
        rel = m / limit
        j = int(np.argmin(rel))
        return float(m[j]), j, m

    def conditioning(self, q) -> tuple[float, float]:
        J = K.jacobian(self.chain, q)
        w = float(K.manipulability(J))
        s = np.linalg.svd(J, compute_uv=False)
        cond = float(s[0] / s[-1]) if s[-1] > 1e-12 else math.inf
        return w, cond

    def _verdict(self, name, T, res: ik.IKResult) -> PoseCheck:
        if res.solutions:
            # prefer solutions away from limits and singularities
            scored = []
            for sol in res.solutions:
                m, j, _ = self.margins(sol.joints)
                limit = self.th.joint_margin if self.chain.revolute[j] else self.th.joint_margin_length
                w, cond = self.conditioning(sol.joints)
                scored.append((min(m / limit, 1.0) + min(w / max(self.th.min_manipulability, 1e-12), 1.0), sol, m, j, w, cond))
            scored.sort(key=lambda s: -s[0])
            _, sol, m, j, w, cond = scored[0]
            c = PoseCheck(name, T, "ok", "", sol.joints, res.solutions, sol.position_error, sol.orientation_error,
                          m, j, w, cond, sol.branch)
            limit = self.th.joint_margin if self.chain.revolute[j] else self.th.joint_margin_length
            if m < limit:
                c.verdict = "joint_margin"
                c.reason = (f"joint {j + 1} is {_q_text(self.chain, j, m)} from its limit "
                            f"(threshold {_q_text(self.chain, j, limit)})")
            elif w < self.th.min_manipulability or cond > self.th.max_condition:
                c.verdict = "singular"
                c.reason = (f"near a singularity: manipulability {w:.2e} (threshold {self.th.min_manipulability:.1e}), "
                            f"condition number {cond:.3g} (threshold {self.th.max_condition:.3g})")
            return c
        return self._explain(name, T, res)

    def _explain(self, name, T, res: ik.IKResult) -> PoseCheck:
        closest = res.closest
        c = PoseCheck(name, T, "unreachable", "", None, [],
                      closest.position_error if closest else None, closest.orientation_error if closest else None)
        # exact solutions exist, but every one breaks a limit
        rejected = res.rejected or self._unlimited(res.target)
        if rejected:
            c.reason = self._limit_reason(rejected)
            return c
        # position alone?
        pos = self._position_only(res.target)
        if pos is not None:
            q, ori = pos
            c.verdict = "orientation"
            c.joints = q
            c.orientation_error = ori
            c.position_error = 0.0
            c.reason = f"position reachable, orientation off by {math.degrees(ori):.1f}°"
            return c
        c.reason = self._distance_reason(res.target)
        return c

    def _unlimited(self, T) -> list[ik.Solution]:
        """Exact solutions ignoring joint limits (numerically), to name the limit in the way."""
        from dataclasses import replace

        free = replace(self.chain, lower=np.full(self.chain.dof, -np.inf), upper=np.full(self.chain.dof, np.inf))
        q, _ = ik.numeric_solve(free, T[None], seeds=16)
        dp, dR = ik._errors(free, q[0], np.repeat(T[None], q.shape[1], axis=0))
        ok = (dp <= self.th.position_tolerance) & (dR <= self.th.orientation_tolerance)
        return [ik.Solution(ik._wrap_into_limits(self.chain, q[0, k][None])[0], float(dp[k]), float(dR[k]), "", False)
                for k in np.nonzero(ok)[0]]

    def _limit_reason(self, rejected) -> str:
        ch = self.chain
        best = None
        for sol in rejected:
            over = np.maximum(ch.lower - sol.joints, 0) + np.maximum(sol.joints - ch.upper, 0)
            key = (int((over > 1e-9).sum()), float(over.sum()))
            if best is None or key < best[0]:
                best = (key, sol, over)
        _, sol, over = best
        bad = [j for j in range(ch.dof) if over[j] > 1e-9]
        parts = []
        for j in bad:
            parts.append(f"joint {j + 1} needs {_q_text(ch, j, sol.joints[j])}, limits "
                         f"{_q_text(ch, j, ch.lower[j], unit=False)}..{_q_text(ch, j, ch.upper[j])}")
        joints = ", ".join(str(j + 1) for j in bad)
        return f"outside joint {joints} limits ({'; '.join(parts)})"

    def _position_only(self, T):
        q, _ = ik.numeric_solve(self.chain, T[None], seeds=16, weights=(1, 1, 1, 0.02, 0.02, 0.02))
        dp, dR = ik._errors(self.chain, q[0], np.repeat(T[None], q.shape[1], axis=0))
        inside = self.chain.within_limits(q[0])
        ok = (dp <= max(self.th.position_tolerance, 1e-6)) & inside
        if not ok.any():
            return None
        k = int(np.argmin(np.where(ok, dR, np.inf)))
        return q[0, k].copy(), float(dR[k])

    @cached_property
    def axial_ranges(self):
        """For robots whose first two axes are parallel: (radial min, max) from axis 1 and (min, max) along it."""
        S = self._screws
        w, r = S.omega[0], S.point[0]
        ch = self.chain
        lo = np.where(np.isfinite(ch.lower), ch.lower, -np.pi)
        hi = np.where(np.isfinite(ch.upper), ch.upper, np.pi)
        q = lo + (hi - lo) * np.random.default_rng(0).random((40000, ch.dof))
        corners = np.array(np.meshgrid(*[np.linspace(lo[j], hi[j], 5) for j in range(ch.dof)])).reshape(ch.dof, -1).T
        p = K.fk(ch, np.concatenate([q, corners]))[:, :3, 3] - r
        axial = p @ w
        radial = np.linalg.norm(p - np.outer(axial, w), axis=1)
        return (float(radial.min()), float(radial.max())), (float(axial.min()), float(axial.max()))

    def _distance_reason(self, T) -> str:
        p = T[:3, 3]
        S = self._screws
        if self.shoulder is None and self.chain.dof >= 2 and S.revolute[0]:
            w, r = S.omega[0], S.point[0]
            (rlo, rhi), (alo, ahi) = self.axial_ranges
            a = float((p - r) @ w)
            rad = float(np.linalg.norm((p - r) - a * w))
            if rad > rhi + 1e-6:
                return f"{rad * 1e3:.0f} mm from axis 1, reach is {rhi * 1e3:.0f} mm"
            if rad < rlo - 1e-6:
                return f"{rad * 1e3:.0f} mm from axis 1, the arm reaches no closer than {rlo * 1e3:.0f} mm"
            if not alo - 1e-6 <= a <= ahi + 1e-6:
                return (f"{a * 1e3:.0f} mm along axis 1, outside the stroke {alo * 1e3:.0f}..{ahi * 1e3:.0f} mm "
                        "(base frame)")
        if self.shoulder is not None:
            d = float(np.linalg.norm(p - self.shoulder))
            lo, hi = self.reach_range
            if d > hi:
                return f"{d * 1e3:.0f} mm from the shoulder, reach (to the TCP) is {hi * 1e3:.0f} mm"
            if d < lo:
                return f"{d * 1e3:.0f} mm from the shoulder, the arm reaches no closer than {lo * 1e3:.0f} mm"
        return "position outside the workspace within the joint limits"


def _q_text(chain, j, value, unit: bool = True) -> str:
    if chain.revolute[j]:
        return f"{math.degrees(value):.1f}°" if unit else f"{math.degrees(value):.1f}"
    return f"{value * 1e3:.1f} mm" if unit else f"{value * 1e3:.1f}"


def configuration_changes(checks: list[PoseCheck]) -> list[str]:
    """Names of checks whose task needs a branch change: no common IK branch over the task's poses."""
    by_task: dict[str, list[PoseCheck]] = {}
    for c in checks:
        if c.task and c.solutions:
            by_task.setdefault(c.task, []).append(c)
    flagged = []
    for task, items in by_task.items():
        branch_sets = [{s.branch for s in c.solutions if s.branch} for c in items]
        if any(not b for b in branch_sets) or len(items) < 2:
            continue
        common = set.intersection(*branch_sets)
        if common:
            # choose, for every pose, the best solution on a common branch
            for c in items:
                if c.branch not in common:
                    sols = [s for s in c.solutions if s.branch in common]
                    c.joints, c.branch = sols[0].joints, sols[0].branch
            continue
        for c in items:
            if c.verdict == "ok":
                c.verdict = "configuration_change"
                c.reason = (f"task `{task}` needs different arm configurations: "
                            + ", ".join(f"{x.name}: {'/'.join(sorted({s.branch for s in x.solutions}))}" for x in items))
            flagged.append(c.name)
    return flagged
