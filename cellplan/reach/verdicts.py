"""Reachability of TCP poses by a robot, with verdicts and reasons a person understands.

Pure analysis: poses in (N, 4, 4) world-frame arrays, SI units; results are
plain dataclasses that the renderers turn into text and JSON.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import Enum
from functools import cached_property

import numpy as np

from .. import transforms as tf
from .bounds import cached_reach, clear_solutions
from ..kinematics import chain as K
from ..kinematics import ik



class Verdict(str, Enum):
    """The verdict of one pose; the value is the stable word in text and JSON."""

    OK = "ok"
    UNREACHABLE = "unreachable"
    ORIENTATION = "orientation"
    JOINT_MARGIN = "joint_margin"
    SINGULAR = "singular"
    CONFIGURATION_CHANGE = "configuration_change"
    SEARCH_FAILED = "search_failed"  # within reach, no solution found by the numeric search: no evidence either way

    def __str__(self) -> str:
        return self.value


ERROR_VERDICTS = (Verdict.UNREACHABLE, Verdict.ORIENTATION)
WARNING_VERDICTS = (Verdict.JOINT_MARGIN, Verdict.SINGULAR, Verdict.CONFIGURATION_CHANGE, Verdict.SEARCH_FAILED)


@dataclass(frozen=True)
class Thresholds:
    """Reach thresholds: joint margins (rad, m), minimum manipulability, largest condition number, IK tolerances (m, rad)."""
    joint_margin: float = math.radians(5.0)  # rad, revolute joints
    joint_margin_length: float = 0.005  # m, prismatic joints
    min_manipulability: float = 1e-3
    max_condition: float = 100.0
    position_tolerance: float = ik.POSITION_TOL
    orientation_tolerance: float = ik.ORIENTATION_TOL

    @classmethod
    def from_cell(cls, cell) -> "Thresholds":
        """The thresholds of a cell's `cell.checks.reach` section."""
        r = cell.cell.checks.reach
        return cls(r.joint_margin, r.joint_margin_length, r.min_manipulability, r.max_condition,
                   r.position_tolerance, r.orientation_tolerance)


@dataclass(frozen=True)
class PoseCheck:
    """The verdict for one TCP pose (immutable: :func:`dataclasses.replace` makes changed copies)."""

    name: str
    target: np.ndarray  # 4x4 world
    verdict: Verdict
    reason: str
    joints: np.ndarray | None = None  # the chosen solution (rad / m)
    solutions: tuple = ()  # every in-limit solution (ik.Solution)
    position_error: float | None = None  # m
    orientation_error: float | None = None  # rad
    joint_margin: float | None = None  # smallest distance to a limit: rad (R) or m (T), of the chosen solution
    joint_margin_joint: int | None = None
    manipulability: float | None = None
    condition: float | None = None
    branch: str = ""
    boundary_distance: float | None = None  # m, to the reachable workspace boundary (if a model is given)
    oriented_margin: float | None = None  # m the position moves, orientation held, before it is unreachable (orient)
    oriented_direction: tuple | None = None  # the base-frame direction of that smallest move
    task: str | None = None
    planned: bool = False  # ``joints`` are the motion plan's: the solution the simulation moves to

    @property
    def ok(self) -> bool:
        """The verdict is ok."""
        return self.verdict == "ok"

    @property
    def severity(self) -> str:
        """ok, warning or error, by the verdict."""
        if self.verdict in ERROR_VERDICTS:
            return "error"
        if self.verdict in WARNING_VERDICTS:
            return "warning"
        return "ok"


PHASES = (0.3, 0.45, 0.55, 0.75, 0.9)  # progress after the solver's stages, the search without limits, clear


class RobotReach:
    """IK and explanations for one robot (its TCP chain, placed in the world)."""

    def __init__(self, kin: K.RobotKinematics, thresholds: Thresholds | None = None):
        self.kin = kin
        self.chain = kin.tcp_chain
        self.th = thresholds or Thresholds()
        self.base_inv = tf.invert_transform(kin.base)
        # analytic solvers give every solution: a "no" from them is evidence; the numeric search's is not
        self.exhaustive = ik.analytic_solver(self.chain) is not None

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
        p, _ = ik.closest_point(S.point[0], S.omega[0], S.point[1], S.omega[1])
        return p

    @cached_property
    def reach_range(self) -> tuple[float, float]:
        """(min, max) TCP distance from the shoulder over sampled joint values (m), once per chain and shoulder in
        a process (a layout study's variants move the base, not the chain: 40,000 FK samples each before)."""
        if self.shoulder is None:
            return (0.0, np.inf)
        from .bounds import per_chain

        return per_chain(_RANGES, self.chain, self.shoulder, self._sampled_range)

    def _sampled_range(self) -> tuple[float, float]:
        ch = self.chain
        lo, hi = ch.sampling_limits()
        q = sample_joints(ch, 40000)
        # extremes of the arm joints are where reach peaks: add the corners of joints 2-3
        corners = np.array(np.meshgrid(*[np.linspace(lo[j], hi[j], 25) for j in (1, 2)])).reshape(2, -1).T
        qc = np.zeros((corners.shape[0], ch.dof))
        qc[:, 1:3] = corners
        H = K.fk(ch, np.concatenate([q, qc]))
        d = np.linalg.norm(H[:, :3, 3] - self.shoulder, axis=1)
        return float(d.min()), float(d.max())

    @cached_property
    def proven_reach(self) -> float:
        """A proven upper bound (m) of the TCP's distance from the shoulder within the joint limits (inf without
        one): reach.bounds.limited_reach, once per chain in a process."""
        return cached_reach(self.chain, self.shoulder)

    # -- solving ------------------------------------------------------------ #

    def to_base(self, T_world) -> np.ndarray:
        """World poses (N, 4, 4) in the robot's base frame."""
        return self.base_inv @ np.asarray(T_world, dtype=float)

    def solve(self, T_world, reference=None, progress=None) -> list[ik.IKResult]:
        """IK of TCP targets (N, 4, 4) in the world frame: every solution, sorted by distance to ``reference``
        (``progress(k)``: told as the numeric solver's stage k ends)."""
        return ik.solve(self.chain, self.to_base(T_world), self.th.position_tolerance,
                        self.th.orientation_tolerance, reference=reference, progress=progress)

    def check(self, T_world, names=None, tolerances=None, reference=None, workspace=None, tasks=None,
              progress=None, search: bool = True) -> list[PoseCheck]:
        """Verdicts for TCP targets (N, 4, 4) in the world frame (every step batched over the targets).

        ``tolerances``: per target an orientation tolerance (rad) or None; ``tasks``: per
        target the task it belongs to (for :func:`configuration_changes`); ``workspace``:
        a model whose boundary distance is reported; ``progress(fraction)``: told as the stages
        end (the numeric solver's three, the searches without limits and clear of them, the verdicts),
        at fractions of the whole that the stages' usual shares give (:data:`PHASES`). ``search`` False: a pose
        without a solution gets no orientation search (reach.orient), only the position-first solve (a caller
        that counts the poses reached, a layout study, reads none of their reasons).
        """
        T_world = np.asarray(T_world, dtype=float).reshape(-1, 4, 4)
        N = T_world.shape[0]
        names = names or [f"pose{i + 1}" for i in range(N)]
        tolerances = tolerances or [None] * N
        tasks = tasks or [None] * N
        tell = progress or (lambda fraction: None)
        far = self._beyond_reach(T_world)
        near = np.nonzero(~far)[0]
        results: list = [None] * N
        for i, r in zip(near.tolist(), self.solve(T_world[near], reference, lambda k: tell(PHASES[min(k, 2)]))
                        if len(near) else []):
            results[i] = r
        for i in np.nonzero(far)[0].tolist():
            results[i] = ik.IKResult(self.to_base(T_world[i]), method="reach bound")
        relax = [i for i, r in enumerate(results) if not r.solutions and tolerances[i]]
        if relax:
            self._relaxed([results[i] for i in relax], [tolerances[i] for i in relax])
        missing = [i for i, r in enumerate(results) if not r.solutions and r.method != "reach bound"
                   and not (self.exhaustive and r.rejected)]
        if missing:  # a second search without the limits: a solution it finds inside them is a solution
            for i, sols in zip(missing, self._unlimited(T_world[missing])):
                inside = [x for x in sols if bool(self.chain.within_limits(x.joints[None])[0])]
                if inside:
                    results[i].solutions.extend(ik.Solution(x.joints, x.position_error, x.orientation_error,
                                                            "numeric", True) for x in inside[:1])
                else:
                    results[i].unlimited = sols
        tell(PHASES[3])
        self._clear_search(results)
        tell(PHASES[4])
        verdict: dict[int, PoseCheck] = {}
        good = [i for i, r in enumerate(results) if r.solutions]
        for i, c in zip(good, self._verdicts([names[i] for i in good], T_world[good], [results[i] for i in good])):
            verdict[i] = c
        bad = [i for i, r in enumerate(results) if not r.solutions]
        for i, c in zip(bad, self._explain_all([names[i] for i in bad], T_world[bad], [results[i] for i in bad],
                                                          search)):
            verdict[i] = c
        out = [verdict[i] for i in range(N)]  # every target is good or bad
        d = (workspace.boundary_distance(self.to_base(T_world)[:, :3, 3]) if workspace is not None
             else [None] * N)
        om = self._oriented(T_world, out) if workspace is not None else [None] * N
        tell(1.0)
        return [replace(c, task=t, boundary_distance=None if di is None else float(di),
                        oriented_margin=None if m is None else m[0], oriented_direction=None if m is None else m[1])
                for c, t, di, m in zip(out, tasks, d, om)]

    def _oriented(self, T_world, checks) -> list:
        """Per check: the oriented reach margin of reach.orient (None for a pose without a solution)."""
        from .orient import oriented_margins

        have = [i for i, c in enumerate(checks) if c.solutions and c.joints is not None]
        out = [None] * len(checks)
        if have:
            T = self.to_base(T_world[have])
            for i, m in zip(have, oriented_margins(self.chain, T, [checks[i].joints for i in have],
                                                   self.th.position_tolerance, self.th.orientation_tolerance)):
                out[i] = m
        return out

    def _beyond_reach(self, T_world) -> np.ndarray:
        """Targets farther from the shoulder than the arm can reach (plus a margin): no IK needed."""
        p = self.to_base(T_world)[:, :3, 3]
        far = np.linalg.norm(p, axis=1) > self.chain.reach_bound() + 1e-6  # from the base origin, any robot
        if self.shoulder is None:
            return far
        return far | self._beyond_proven(np.linalg.norm(p - self.shoulder, axis=1))

    def _beyond_proven(self, d, slack: float = 1e-6) -> np.ndarray:
        """Which distances ``d`` (m) from the shoulder lie beyond the proven reach (plus ``slack``): no joint
        values reach so far. The bound (a branch and bound) is computed only when some ``d`` lies beyond the
        sampled reach: below it a sampled configuration reaches farther, so no bound can rule it out."""
        d = np.asarray(d, dtype=float)
        maybe = d > self.reach_range[1]
        if not maybe.any():
            return maybe
        return maybe & (d > self.proven_reach + slack)

    def _relaxed(self, results: list[ik.IKResult], tols: list[float]):
        """Targets with an orientation tolerance: accept the best in-limit pose within it."""
        T = np.array([r.target for r in results])
        q, _ = ik.numeric_solve(self.chain, T, weights=(1, 1, 1, 0.05, 0.05, 0.05))
        M = q.shape[1]
        dp, dR = ik.pose_errors(self.chain, q.reshape(-1, self.chain.dof), np.repeat(T, M, axis=0))
        dp, dR = dp.reshape(-1, M), dR.reshape(-1, M)
        inside = self.chain.within_limits(q)
        for i, (res, tol) in enumerate(zip(results, tols)):
            ok = (dp[i] <= self.th.position_tolerance) & (dR[i] <= tol) & inside[i]
            if ok.any():
                k = int(np.argmin(np.where(ok, dR[i], np.inf)))
                res.solutions.append(ik.Solution(q[i, k].copy(), float(dp[i, k]), float(dR[i, k]),
                                                 "within tolerance", True))

    # -- verdicts ------------------------------------------------------------ #

    def _margin_limits(self) -> np.ndarray:
        return np.where(self.chain.revolute, self.th.joint_margin, self.th.joint_margin_length)

    def margins(self, q) -> tuple[float, int, np.ndarray]:
        """Smallest normalised joint margin: (margin in the joint's unit, joint index, all margins)."""
        ch = self.chain
        m = np.minimum(q - ch.lower, ch.upper - q)
        j = int(np.argmin(m / self._margin_limits()))
        return float(m[j]), j, m

    def conditioning(self, q):
        """Manipulability and condition number (batched over q of shape (..., n))."""
        J = K.jacobian(self.chain, q)
        w = K.manipulability(J)
        s = np.linalg.svd(J, compute_uv=False)
        cond = np.where(s[..., -1] > 1e-12, s[..., 0] / np.maximum(s[..., -1], 1e-300), np.inf)
        return w, cond

    def _clear_search(self, results) -> None:
        """For each target whose every solution found lies within the joint margin of a limit, a solution clear
        of every limit when a search finds one (reach.bounds.clear_solutions); an analytic solver's set is
        complete already."""
        ch, lim = self.chain, self._margin_limits()
        need = [i for i, r in enumerate(results) if r.solutions and not self.exhaustive
                and all(np.min(np.minimum(s.joints - ch.lower, ch.upper - s.joints) / lim) < 1.0 for s in r.solutions)]
        if need:
            found = clear_solutions(ch, np.array([results[i].target for i in need]), lim,
                                    self.th.position_tolerance, self.th.orientation_tolerance)
            for i, sol in zip(need, found):
                if sol is not None:
                    results[i].solutions.append(sol)

    def _verdicts(self, names, T, results) -> list[PoseCheck]:
        if not results:
            return []
        ch = self.chain
        Q = np.array([s.joints for r in results for s in r.solutions])
        M = np.minimum(Q - ch.lower, ch.upper - Q)
        lim = self._margin_limits()
        rel = M / lim
        jmin = np.argmin(rel, axis=1)
        mmin = M[np.arange(len(Q)), jmin]
        W_, C_ = self.conditioning(Q)
        score = np.minimum(rel[np.arange(len(Q)), jmin], 1.0) + np.minimum(W_ / max(self.th.min_manipulability, 1e-12), 1.0)
        score = score + 10.0 * (rel[np.arange(len(Q)), jmin] >= 1.0)  # a solution clear of every limit first
        out = []
        start = 0
        for i, res in enumerate(results):
            n = len(res.solutions)
            k = start + int(np.argmax(score[start:start + n]))
            sol = res.solutions[k - start]
            m, j, w, cond = float(mmin[k]), int(jmin[k]), float(W_[k]), float(C_[k])
            verdict, reason = Verdict.OK, ""
            if m < lim[j]:
                verdict = Verdict.JOINT_MARGIN
                reason = (f"joint {j + 1} is {_q_text(ch, j, m)} from its limit "
                          f"(threshold {_q_text(ch, j, lim[j])})")
            elif w < self.th.min_manipulability or cond > self.th.max_condition:
                verdict = Verdict.SINGULAR
                reason = (f"near a singularity: manipulability {w:.2e} (threshold {self.th.min_manipulability:.1e}), "
                          f"condition number {cond:.3g} (threshold {self.th.max_condition:.3g})")
            out.append(PoseCheck(names[i], T[i], verdict, reason, sol.joints, tuple(res.solutions),
                                 sol.position_error, sol.orientation_error, m, j, w, cond, sol.branch))
            start += n
        return out

    def _explain_all(self, names, T, results, search: bool = True) -> list[PoseCheck]:
        """Why each target has no solution: a joint limit, the orientation, or the distance."""
        fields = []
        for name, Ti, res in zip(names, T, results):
            cl = res.closest
            fields.append(dict(name=name, target=Ti, verdict=Verdict.UNREACHABLE, reason="",
                               position_error=cl.position_error if cl else None,
                               orientation_error=cl.orientation_error if cl else None))
        for i, r in enumerate(results):
            if r.method == "reach bound":
                fields[i]["reason"] = self._distance_reason(self.to_base(T[i]))
            elif r.rejected:
                fields[i]["reason"] = self._limit_reason(r.rejected)
        todo = [i for i, r in enumerate(results) if not r.rejected and r.method != "reach bound"]
        if todo:
            unlimited = [results[i].unlimited for i in todo]
            rest = []
            for i, sols in zip(todo, unlimited):
                if sols:
                    reason = self._limit_reason(sols)
                    distinct: list[np.ndarray] = []
                    for x in sols:
                        if not any(np.max(np.abs(x.joints - d)) < 1e-4 for d in distinct):
                            distinct.append(x.joints)
                    # every start of the search converged to one solution (a gantry's, say): it is the only one
                    unique = len(distinct) == 1 and len(sols) >= 8
                    if self.exhaustive or unique:
                        fields[i]["reason"] = reason
                    else:  # the numeric search found only solutions past a limit: that proves nothing
                        fields[i].update(verdict=Verdict.SEARCH_FAILED, reason=(
                            f"no solution within the joint limits found by the numeric search "
                            f"({self._starts()} starts); without the limits the pose is reached with {reason[8:]}"))
                else:
                    rest.append(i)
            searched = _budget(search)
            for n, (i, pos) in enumerate(zip(rest, self._position_only(T[rest], searched) if rest else [])):
                unsearched = "" if n < searched else f"; {_unsearched(searched)}"
                if pos is not None:
                    q, ori, how = pos
                    if self.exhaustive or ori > 10 * self.th.orientation_tolerance + math.radians(1.0):
                        fields[i].update(verdict=Verdict.ORIENTATION, joints=q, orientation_error=ori,
                                         position_error=0.0,
                                         reason=f"position reachable within the joint limits, but not with this "
                                         f"orientation: the smallest orientation error found with the position held "
                                         f"is {math.degrees(ori):.1f}°{how}")
                    else:
                        fields[i].update(verdict=Verdict.SEARCH_FAILED, joints=q, orientation_error=ori,
                                         reason=f"the position is reached with the orientation {math.degrees(ori):.3f}° "
                                         f"off; no exact solution found by the numeric search ({self._starts()} "
                                         "starts): the search, not the pose, failed")
                elif self.exhaustive:  # the analytic solver misses nothing: the pose is unreachable, but past
                    why = self._distance_reason(self.to_base(T[i]))  # the search nothing says whether its position is
                    if unsearched and why.startswith("position outside the workspace"):
                        why = "no solution within the joint limits with this orientation (the analytic solver is " \
                            "complete); whether another orientation reaches the position was not searched" + unsearched
                    fields[i]["reason"] = why
                else:
                    why = self._distance_reason(self.to_base(T[i]))
                    generic = why.startswith("position outside the workspace")
                    fields[i].update(verdict=Verdict.SEARCH_FAILED, reason=(
                        f"no solution found by the numeric search ({self._starts()} starts) for a pose no bound "
                        "rules out" + (": the search, not necessarily the pose, failed" if generic else f" ({why})")
                        + unsearched))
        return [PoseCheck(**f) for f in fields]

    def _unlimited(self, T_world) -> list[list[ik.Solution]]:
        """Exact solutions ignoring joint limits (numerically), to name the limit in the way."""
        from dataclasses import replace

        T = self.to_base(T_world)
        free = replace(self.chain, lower=np.full(self.chain.dof, -np.inf), upper=np.full(self.chain.dof, np.inf))
        q, _ = ik.numeric_solve(free, T, seeds=16)
        M = q.shape[1]
        dp, dR = ik.pose_errors(free, q.reshape(-1, free.dof), np.repeat(T, M, axis=0))
        ok = ((dp <= self.th.position_tolerance) & (dR <= self.th.orientation_tolerance)).reshape(-1, M)
        qw = ik.wrap_into_limits(self.chain, q)
        dp, dR = dp.reshape(-1, M), dR.reshape(-1, M)
        return [[ik.Solution(qw[i, k], float(dp[i, k]), float(dR[i, k]), "", False) for k in np.nonzero(ok[i])[0]]
                for i in range(len(T))]

    def _starts(self) -> int:
        return sum(k for k, _ in ik.STAGES)

    def _limit_reason(self, rejected) -> str:
        ch = self.chain
        overs = [(sol, np.maximum(ch.lower - sol.joints, 0) + np.maximum(sol.joints - ch.upper, 0)) for sol in rejected]
        # the first with the fewest joints over, then the least over in all
        sol, over = min(overs, key=lambda so: (int((so[1] > 1e-9).sum()), float(so[1].sum())))
        bad = [j for j in range(ch.dof) if over[j] > 1e-9]
        parts = []
        for j in bad:
            parts.append(f"joint {j + 1} needs {_q_text(ch, j, sol.joints[j])}, limits "
                         f"{_q_text(ch, j, ch.lower[j], unit=False)}..{_q_text(ch, j, ch.upper[j])}")
        joints = ", ".join(str(j + 1) for j in bad)
        return f"outside joint {joints} limits ({'; '.join(parts)})"

    def _position_only(self, T_world, budget: int) -> list:
        """Per target: (joints, smallest orientation error, how it was found) when the position alone is reachable,
        else None: the search of reach.orient first (for the first ``budget`` targets: a search costs up to a
        second a pose), a position-first numeric solve where it finds nothing or did not run (and the reason says
        so)."""
        from .orient import smallest_orientation_error

        T = self.to_base(T_world)
        found = smallest_orientation_error(self.chain, T[:budget], self.th.position_tolerance,
                                           self.th.orientation_tolerance) if budget else []
        out = [None if f is None else (f[0], f[1], f" (the tool turned about [{', '.join(f'{x:.2f}' for x in f[2])}]"
                                       " of its own frame)") for f in found]
        rest = [i for i, f in enumerate(out) if f is None] + list(range(len(out), len(T)))
        out += [None] * (len(T) - len(out))
        skipped = f" (by a position-first solve: {_unsearched(budget)})"
        if rest:
            for i, f in zip(rest, self._position_first(T[rest])):
                out[i] = f if f is None or i < budget else (f[0], f[1], skipped)
        return out

    def _position_first(self, T) -> list:
        """Per base-frame target: (joints, orientation error, "") of a position-first numeric solve, else None."""
        q, _ = ik.numeric_solve(self.chain, T, seeds=16, weights=(1, 1, 1, 0.02, 0.02, 0.02))
        M = q.shape[1]
        dp, dR = ik.pose_errors(self.chain, q.reshape(-1, self.chain.dof), np.repeat(T, M, axis=0))
        dp, dR = dp.reshape(-1, M), dR.reshape(-1, M)
        inside = self.chain.within_limits(q)
        out: list[tuple[np.ndarray, float, str] | None] = []
        for i in range(len(T)):
            ok = (dp[i] <= max(self.th.position_tolerance, 1e-6)) & inside[i]
            if not ok.any():
                out.append(None)
                continue
            k = int(np.argmin(np.where(ok, dR[i], np.inf)))
            out.append((q[i, k].copy(), float(dR[i, k]), ""))
        return out

    @cached_property
    def axial_ranges(self):
        """For robots whose first two axes are parallel: (radial min, max) from axis 1 and (min, max) along it."""
        S = self._screws
        w, r = S.omega[0], S.point[0]
        ch = self.chain
        q = sample_joints(ch, 40000)  # and the grid of each joint range's ends, quarters and middle
        p = K.fk(ch, np.concatenate([q, range_grid(ch, 5)]))[:, :3, 3] - r
        axial = p @ w
        radial = np.linalg.norm(p - np.outer(axial, w), axis=1)
        return (float(radial.min()), float(radial.max())), (float(axial.min()), float(axial.max()))

    def _distance_reason(self, T) -> str:
        p = T[:3, 3]
        bound = self.chain.reach_bound()
        beyond_shoulder = self.shoulder is not None and bool(self._beyond_proven(np.linalg.norm(p - self.shoulder),
                                                                                 0.0))
        if float(np.linalg.norm(p)) > bound + 1e-6 and not beyond_shoulder:
            return (f"{np.linalg.norm(p) * 1e3:.0f} mm from the base, beyond the robot's proven reach of "
                    f"{bound * 1e3:.0f} mm (every link and stroke at its longest)")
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
            if self._beyond_proven(d):
                return (f"{d * 1e3:.0f} mm from the shoulder, beyond the arm's proven reach of "
                        f"{self.proven_reach * 1e3:.0f} mm within its joint limits")
            if d > hi:
                nd = next((k for k in range(4) if f"{d * 1e3:.{k}f}" != f"{hi * 1e3:.{k}f}"), 3)  # never "858 > 858"
                return (f"{d * 1e3:.{nd}f} mm from the shoulder; the sampled arm configurations reach at most "
                        f"{hi * 1e3:.{nd}f} mm (proven bound within the joint limits: {self.proven_reach * 1e3:.0f} mm)")
            if d < lo:
                return f"{d * 1e3:.0f} mm from the shoulder, the arm reaches no closer than {lo * 1e3:.0f} mm"
        return "position outside the workspace within the joint limits"


_RANGES: dict = {}  # (chain geometry, shoulder) -> RobotReach.reach_range (bounds.per_chain)


def _budget(search: bool) -> int:
    """How many poses without a solution a robot's check searches for the orientation (reach.orient.SEARCHED)."""
    from .orient import SEARCHED

    return SEARCHED if search else 0


def _unsearched(budget: int) -> str:
    """What a reason says of a pose the orientation search did not run for (past ``budget`` poses)."""
    return ("no orientation search" if not budget else
            f"the orientation search runs for the first {budget} such poses of a robot in a run")


def sample_joints(chain: K.Chain, n: int, seed: int = 0) -> np.ndarray:
    """(n, dof) joint values drawn uniformly within the limits (unlimited joints over ±π), seeded."""
    lo, hi = chain.sampling_limits()
    return lo + (hi - lo) * np.random.default_rng(seed).random((n, chain.dof))


MAX_GRID = 5 ** 8  # joint-range grid points one evaluation takes (bounded memory: 11 joints made 5^11, 4.3 GB)


def range_grid(chain: K.Chain, levels: int) -> np.ndarray:
    """(m, dof) joint values on the grid of ``levels`` evenly spaced values per joint range (unlimited joints over
    ±π): every grid point while there are at most :data:`MAX_GRID`, else :data:`MAX_GRID` of them drawn at random
    (seeded), so memory stays bounded whatever the joint count."""
    lo, hi = chain.sampling_limits()
    values = np.linspace(lo, hi, levels)  # (levels, dof)
    n = chain.dof
    if levels ** n <= MAX_GRID:
        idx = np.stack(np.unravel_index(np.arange(levels ** n), (levels,) * n), axis=1)
    else:
        idx = np.random.default_rng(5).integers(0, levels, (MAX_GRID, n))
    return values[idx, np.arange(n)]


def horizontal_reach(chain: K.Chain, samples: int = 4000) -> float:
    """Largest TCP distance (m) from the base z axis over sampled joint values: a lower bound of the reach."""
    p = K.fk(chain, sample_joints(chain, samples))[:, :3, 3]
    return float(np.hypot(p[:, 0], p[:, 1]).max())


def _q_text(chain, j, value, unit: bool = True) -> str:
    if chain.revolute[j]:
        return f"{math.degrees(value):.1f}°" if unit else f"{math.degrees(value):.1f}"
    return f"{value * 1e3:.1f} mm" if unit else f"{value * 1e3:.1f}"
