"""[C2] Conservative advancement: certify that pairs of moving bodies do not touch over time intervals.

Pure algorithm over callbacks, after Schwarzer, Saha and Latombe (IEEE T-RO 21(3), 2005;
method.md §11). Over [a, b] the points of the two bodies of pair i together move at most
L_i(a, b) (:func:`bound`); their distance d_i(t) is at least (d_i(a) + d_i(b) - L_i) / 2
everywhere in between, so the pair cannot touch when L_i < d_i(a) + d_i(b). Otherwise the
interval is split. A distance at most ε at a sample is a contact; the intervals are
visited in time order, so the first contact found is the earliest. The same lower bound
gives each pair's minimum clearance to within its tolerance. The proof is in
docs/collision.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MIN_DT = 1e-6  # s: an interval this short that still cannot be certified counts as a contact


def default_tolerance(best):
    """How far (m) a reported minimum clearance may lie above the true one: 0.05 mm + 1 % up to 100 mm, 5 % beyond
    (``best``: a float or an array)."""
    return 5e-5 + 1e-2 * np.minimum(best, 0.1) + 5e-2 * np.maximum(best - 0.1, 0.0)


def tight_tolerance(best, less=0.0):
    """The tolerance of a figure a verdict compares with a requirement (an ISO 13855 distance): 0.05 mm + 1 % of
    the figure, which is the distance ``best`` less ``less`` (the robot's stopping distance, taken off the nearest
    approach; never below 0)."""
    return 5e-5 + 1e-2 * np.maximum(best - less, 0.0)


@dataclass
class PairOutcome:
    """What conservative advancement found for one pair over the intervals it was given."""

    contact_time: float | None = None  # s: the earliest sample with d <= ε (None: certified free)
    contact_distance: float = np.inf  # m
    contact_points: tuple | None = None  # ((3,), (3,)) m, world
    certified: bool = True  # False when an interval could not be decided (counted as a contact)
    min_distance: float = np.inf  # m: the smallest sampled upper bound: the true minimum is at most this
    min_time: float | None = None
    min_points: tuple | None = None
    lower_bound: float = np.inf  # m: a proven lower bound of the distance over every certified interval


def figure_tolerance(best: float) -> float:
    """The tolerance of a minimum clearance a report lists: 0.5 mm + 5 % (a pair a verdict compares with a
    clearance is decided at that clearance, whatever its tolerance: advance's ``need``)."""
    return 5e-4 + 0.05 * best


def coarse_tolerance(best: float) -> float:
    """The tolerance of a pair's minimum that no verdict and no report row rests on: 1 mm + 25 % (its interval,
    lower bound to closest sample, is still stated; the closest pairs are refined to :func:`figure_tolerance`)."""
    return 1e-3 + 0.25 * best


def _done(lower, best, tols, need) -> np.ndarray:
    """Which pairs an interval's lower bounds decide: proven free, within the tolerance of the pair's best sample, and
    above the clearance it is judged against unless a sample is below that already."""
    done = (lower > 0) & (lower >= best - tols)
    if need is not None:
        done &= (lower >= need) | (best < need)
    return done


def advance(n_pairs: int, place, distance, bound, breaks, eps: float, clearance_tol=None, evaluations=None,
            active=None, tight=None, need=None, floor=None, group=None, first=None, last=None, side=None):
    """Certify ``n_pairs`` pairs over the intervals between consecutive ``breaks``.

    Parameters
    ----------
    n_pairs : int
    place : callable(t)
        Puts every body where it is at time ``t`` (s).
    distance : callable(i) -> (d, pa, pb)
        Distance (m) of pair i at the current placement, a lower bound of the true one
        (0 or less when they overlap), and a point (3,) on each body: their distance is an upper bound of the
        true one (points None: no upper bound is known, ``d`` stands for both, as a bounding-sphere distance).
    bound : callable(a, b) -> ndarray, shape (n_pairs,)
        [C1] L_A + L_B over [a, b] for every pair (m).
    breaks : array_like, shape (m,)
        Increasing times (s): the intervals to certify.
    eps : float
        Contact tolerance ε (m).
    clearance_tol : callable(best) -> tolerance (m), optional
        How close the reported minimum must be to the true one (default :func:`default_tolerance`).
    evaluations : list, optional
        Gets the number of distance evaluations appended.
    active : callable(a, b) -> ndarray of bool, shape (n_pairs,), optional
        Which pairs exist over the interval [a, b] between two breaks (a held part only
        between its grip and release; default all).
    tight : array_like of float, shape (n_pairs,), optional
        Pairs whose minimum is refined to :func:`tight_tolerance` (a safety distance a verdict rests on): the
        distance taken off the minimum before its 1 % (NaN or False: not such a pair; True: 0).
    need : array_like, shape (n_pairs,), optional
        A clearance (m) each pair is judged against (0: none): an interval is not done until its lower bound
        is at least that, or a sample is below it (the verdict is then decided whatever the tolerance).
    floor : array_like, shape (n_pairs,), optional
        The smallest distance (m) of each pair sampled already over other intervals (default: none). The
        tolerance is of the pair's minimum over all its intervals, so an interval whose lower bound is within
        the tolerance of that smallest sample is done, however far above it its own minimum lies (its lower
        bound x - tol(x) grows with x: what holds for the floor then holds for the final minimum).

    group : array_like of int, shape (n_pairs,), optional
        Pairs whose figure is one: the smallest lower bound over the group (an ISO 13855 device's nearest
        approach over every body of the robots). A pair of group g is done once its lower bound is within the
        tolerance of the smallest distance sampled over the whole group (the group's figure is then within it
        too: the pair holding the true minimum is refined to its own); -1: a pair of its own.
    first : dict, optional
        The samples at ``breaks[0]`` already made (``last`` of the interval before, with the same bodies there):
        {"t": time, "d": distances (n_pairs,), NaN where not sampled, "pts": {pair: closest points} of those
        within ε}. They are not made again (each interval's own outcome then covers its right end and inside).
    last : dict, optional
        Gets the samples at ``breaks[-1]`` in that form.
    side : callable(a, b, idx, t) -> ndarray, shape (len(idx),), optional
        Proven lower bounds (m) of pairs ``idx``' distances over [a, b] from their samples at ``t`` (a or b), -inf
        where there is none ([C9] collision.directed): the interval's lower bound is the larger of that and [C2]'s.

    Returns
    -------
    list of PairOutcome
    """
    tol = clearance_tol or default_tolerance
    out = [PairOutcome() for _ in range(n_pairs)]
    count = 0
    alive = np.ones(n_pairs, bool)
    seen: dict = {}  # (pair, t) -> closest points of the samples within ε
    upper = np.full(n_pairs, np.inf)  # the smallest sampled upper bound of each pair (its true minimum is below)
    if floor is not None:
        upper = np.minimum(upper, np.asarray(floor, dtype=float))
    grp = None if group is None else np.asarray(group, dtype=int)
    if grp is not None:  # the smallest sampled upper bound of each group
        gup = np.full(int(grp.max(initial=-1)) + 1, np.inf)
        np.minimum.at(gup, grp[grp >= 0], upper[grp >= 0])
    lowest = np.full(n_pairs, np.inf)  # the smallest sampled lower bound of each pair
    if tight is None:
        less = np.full(n_pairs, np.nan)
    else:
        t_ = np.asarray(tight)
        less = np.where(t_, 0.0, np.nan) if t_.dtype == bool else np.asarray(t_, dtype=float)
    is_tight = ~np.isnan(less)
    less = np.where(is_tight, less, 0.0)

    def sample(t, idx):
        nonlocal count
        place(t)
        d = np.empty(len(idx))
        for n, i in enumerate(idx):
            di, pa, pb = distance(i)
            count += 1
            d[n] = max(di, 0.0)
            if d[n] <= eps:
                seen[(i, t)] = (pa, pb)
            if pa is None or pb is None:
                up = d[n]
            else:
                z = pb - pa
                up = max(math.sqrt(float(z @ z)), d[n])
            if d[n] < lowest[i]:
                lowest[i] = d[n]
            o = out[i]
            if up < o.min_distance:
                o.min_distance, o.min_time, o.min_points = up, t, (pa, pb)
                upper[i] = min(upper[i], up)
                if grp is not None and grp[i] >= 0 and up < gup[grp[i]]:
                    gup[grp[i]] = up
        return d

    breaks = np.asarray(breaks, dtype=float)
    idx_all = np.arange(n_pairs)
    d_left = np.full(n_pairs, np.nan)
    for a0, b0 in zip(breaks[:-1], breaks[1:]):
        on = alive & (np.ones(n_pairs, bool) if active is None else np.asarray(active(a0, b0), bool))
        idx0 = idx_all[on]
        d_right_all = np.full(n_pairs, np.nan)
        if not len(idx0):
            d_left = d_right_all
            continue
        if first is not None and a0 == breaks[0] and first.get("t") == a0:  # the interval before sampled it
            d_left = np.where(on, np.asarray(first["d"], dtype=float), np.nan)
            seen.update({(i, a0): p for i, p in first["pts"].items()})
        fresh = idx0[np.isnan(d_left[idx0])]
        if len(fresh):
            d_left[fresh] = sample(a0, fresh)
        d_right_all[idx0] = sample(b0, idx0)
        stack = [(a0, b0, idx0, d_left[idx0], d_right_all[idx0])]
        while stack:
            a, b, idx, da, db = stack.pop()
            keep = alive[idx]
            idx, da, db = idx[keep], da[keep], db[keep]
            if not len(idx):
                continue
            hit = da <= eps
            for i, d in zip(idx[hit], da[hit]):
                o = out[i]
                o.contact_time, o.contact_distance = a, d
                o.contact_points = seen.get((i, a))
                alive[i] = False
            idx, da, db = idx[~hit], da[~hit], db[~hit]
            if not len(idx):
                continue
            L = np.asarray(bound(a, b), dtype=float)[idx]
            lower = (da + db - L) / 2
            best = upper[idx]
            if grp is not None:
                g = grp[idx]
                best = np.where(g >= 0, np.minimum(best, gup[np.maximum(g, 0)] if len(gup) else best), best)
            tols = tol(best)
            ti = is_tight[idx]
            if ti.any():  # an approach already proven within the stopping distance has the actual distance 0
                # whatever its minimum (ISO 13855's figure is max(approach - stopping distance, 0)): not refined
                tols = np.where(ti & (best > less[idx]), tight_tolerance(best, less[idx]), tols)
            h = None if need is None else np.asarray(need, dtype=float)[idx]
            done = _done(lower, best, tols, h)
            if side is not None and not done.all():  # [C9] for the pairs [C2] left: the motion along their direction
                k = ~done
                sk = idx[k]
                lower[k] = np.maximum(lower[k], np.maximum(side(a, b, sk, a), side(a, b, sk, b)))
                done = _done(lower, best, tols, h)
            free = lower > 0
            for i, lo in zip(idx[done], lower[done]):
                out[i].lower_bound = min(out[i].lower_bound, lo)
            rest = ~done
            if not rest.any():
                continue
            if b - a < MIN_DT:
                for i, f, d, lo in zip(idx[rest], free[rest], da[rest], lower[rest]):
                    if f:
                        out[i].lower_bound = min(out[i].lower_bound, lo)
                    else:  # cannot be decided: a contact, never a pass
                        o = out[i]
                        o.contact_time, o.contact_distance, o.certified = a, d, False
                        alive[i] = False
                continue
            idx, da, db = idx[rest], da[rest], db[rest]
            m = (a + b) / 2
            dm = sample(m, idx)
            stack.append((m, b, idx, dm, db))
            stack.append((a, m, idx, da, dm))
        for i in idx0[alive[idx0] & (d_right_all[idx0] <= eps)]:  # a contact at the interval's right end
            o = out[i]
            o.contact_time, o.contact_distance = b0, d_right_all[i]
            o.contact_points = seen.get((i, b0))
            alive[i] = False
        d_left = d_right_all  # the right end's distances are the next interval's left ones
    if evaluations is not None:
        evaluations.append(count)
    if last is not None and len(breaks):
        t = float(breaks[-1])
        last.update(t=t, d=d_left.copy(), pts={i: seen[(i, t)] for i in range(n_pairs) if (i, t) in seen})
    for o, x in zip(out, lowest):
        if o.contact_time is None:
            o.lower_bound = min(o.lower_bound, float(x))
    return out
