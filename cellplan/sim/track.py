"""A robot's joint trajectory over the whole simulated cycle, with bounds of its joint variation (method.md §11).

The timeline's steps of one robot, in time order: a move's joints follow its profile over
its entry; between moves the robot stands still. Two moves that overlap (a fly-by
`blend`) superpose: q(t) = q_a(t) + q_b(t) - q_b(0), continuous at both ends of the overlap.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np

from .moves import Move
from .program import Step



@dataclass
class Segment:
    start: float
    end: float
    move: Move
    step: Step


class Track:
    """One robot's joints over the cycle: ``q(t)`` and ``variation(a, b)``."""

    def __init__(self, robot: str, q_start, segments: list[Segment], vlim=None, events=()):
        self.robot = robot
        self.q_start = np.asarray(q_start, dtype=float)
        self.segments = sorted(segments, key=lambda s: s.start)
        self.starts = [s.start for s in self.segments]
        self.vlim = vlim
        self.events = list(events)  # (start, end, step) of every entry, moves or not
        # jumps between consecutive moves (none in a consistent program): counted in the bound
        self.jumps = []
        prev = self.q_start
        for s in self.segments:
            gap = np.abs(s.move.q0 - prev)
            if np.any(gap > 1e-9):
                self.jumps.append((s.start, gap))
            prev = s.move.q1

    def first_on(self, t: float) -> int:
        """The index of the first segment that may still be on at ``t`` or after: 3 before the last to start by ``t``
        (a fly-by overlaps only the next move: sim.program's blends take at most half of either)."""
        return max(bisect.bisect_right(self.starts, t) - 3, 0)

    def _active(self, t: float) -> list[Segment]:
        k = bisect.bisect_right(self.starts, t)
        out = []
        for s in self.segments[max(k - 3, 0):k]:
            if s.start <= t <= s.end:
                out.append(s)
        return out

    def q(self, t: float) -> np.ndarray:
        """Joint values (dof,) at time ``t`` (s)."""
        act = self._active(t)
        if not act:
            k = bisect.bisect_right(self.starts, t)
            return self.segments[k - 1].move.q1 if k > 0 else self.q_start
        q = act[0].move.position(t - act[0].start)
        for s in act[1:]:
            q = q + s.move.position(t - s.start) - s.move.q0
        return q

    def qs(self, times) -> np.ndarray:
        """:meth:`q` at each of ``times`` (k,): (k, dof), each move's times at once (taken in increasing order, so
        that each move's are a slice of them, found by bisection: the same values as :meth:`q`'s)."""
        t0 = np.asarray(times, float)
        order = np.argsort(t0, kind="stable")
        t = t0[order]
        k = np.searchsorted(self.starts, t, side="right")  # bisect_right of every time
        Q = np.vstack([self.q_start[None]] + [s.move.q1[None] for s in self.segments])[k]  # where no move is on
        if not len(t):
            return Q
        seen = np.zeros(len(t), bool)
        for i in range(self.first_on(float(t[0])), len(self.segments)):
            s = self.segments[i]
            if s.start > t[-1]:
                break
            j0, j1 = int(np.searchsorted(t, s.start, "left")), int(np.searchsorted(t, s.end, "right"))
            ok = k[j0:j1] - 3 <= i  # the times within [start, end], in q's own window of the moves that may be on
            if not ok.any():
                continue
            on: slice | np.ndarray = slice(j0, j1) if ok.all() else np.flatnonzero(ok) + j0
            p = s.move.at(t[on] - s.start)[0]
            fresh = ~seen[on]  # the first move on at a time gives q, the others add what they moved (a blend)
            Q[on] = np.where(fresh[:, None], p, Q[on] + p - s.move.q0)
            seen[on] = True
        out = np.empty_like(Q)
        out[order] = Q
        return out

    def qd(self, t: float) -> np.ndarray:
        """Joint velocities (dof,) at time ``t``: the sum over the moves active then."""
        out = np.zeros(len(self.q_start))
        for s in self._active(t):
            out = out + s.move.at(np.array([t - s.start]))[1][0]
        return out

    def variation(self, a: float, b: float) -> np.ndarray:
        """[C1] Bound (dof,) of each joint's total variation over [a, b]."""
        V = np.zeros(len(self.q_start))
        for s in self.segments[self.first_on(a):]:
            if s.start > b:
                break
            if s.end < a:
                continue
            V = V + s.move.variation(a - s.start, b - s.start)  # [C1]: each move's own bound
        for t, gap in self.jumps:
            if a <= t <= b:
                V = V + gap
        return V

    def variations(self, a, b) -> np.ndarray:
        """[C1] :meth:`variation` over each interval [a_i, b_i] (arrays (k,)): (k, dof), a move's intervals at once
        (its own ``variations``, clipped to it; intervals in increasing order of both ends, as a partition's pieces
        are: each move's a slice of them, found by bisection)."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        V = np.zeros((len(a), len(self.q_start)))
        if not len(a):
            return V
        ordered = bool(np.all(a[1:] >= a[:-1]) and np.all(b[1:] >= b[:-1]))
        lo, hi = float(a.min()), float(b.max())
        for s in self.segments[self.first_on(lo):]:
            if s.start > hi:
                break
            if s.end < lo:
                continue
            d = s.move.duration
            if ordered:  # the intervals with b >= start and a <= end: one slice
                j0, j1 = int(np.searchsorted(b, s.start, "left")), int(np.searchsorted(a, s.end, "right"))
                if j1 > j0:
                    V[j0:j1] += s.move.variations(np.clip(a[j0:j1] - s.start, 0.0, d),
                                                  np.clip(b[j0:j1] - s.start, 0.0, d))  # [C1]
                continue
            on = (s.start <= b) & (s.end >= a)
            if not on.any():
                continue
            V[on] += s.move.variations(np.clip(a[on] - s.start, 0.0, d), np.clip(b[on] - s.start, 0.0, d))  # [C1]
        for t, gap in self.jumps:
            V[(a <= t) & (t <= b)] += gap
        return V

    def breaks(self) -> list[float]:
        """The times at which a step starts or ends."""
        out = set()
        for a, b, _ in self.events:
            out.add(a)
            out.add(b)
        return sorted(out)


def robot_tracks(res) -> dict:
    """Robot name -> :class:`Track` of a simulation result (sim.simulate.SimResult)."""
    out = {}
    for name in res.programs:
        b = res.builders[name]
        segs, events = [], []
        q0 = None
        for e in res.entries:  # each entry carries its step (sim.timeline.Entry.of)
            if e.lane != name or e.kind == "wait" or e.of is None:
                continue
            s = e.of
            events.append((e.start, e.end, s))
            if s.move is not None and s.duration > 0:
                segs.append(Segment(e.start, e.end, s.move, s))
                if q0 is None:
                    q0 = s.move.q0
        if q0 is None:
            q0 = b.home if b.home is not None else np.zeros(b.chain.dof)
        out[name] = Track(name, q0, segs, b.lim.velocity, events)
    return out
