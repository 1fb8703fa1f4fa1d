"""The certified check's intervals (method.md §11, [C2]): what decides a robot's pairs over an interval (its key),
each distinct interval advanced once and repeated ones reused shifted in time, and the second pass's pruning by
what the first proved."""

from __future__ import annotations

import numpy as np

from .advance import PairOutcome, advance


def interval_key(tr, a, b, holds, tool):
    """What decides a robot's solo pairs over [a, b]: the moves active (and where in them), else its pose,
    and what it holds and where it works. Equal keys give equal outcomes (shifted in time)."""
    m = (a + b) / 2
    act = []  # the moves on over [a, b]
    for s in tr.segments[tr.first_on(a):]:
        if s.start >= b:
            break
        if s.end > a:
            act.append((id(s.move), round(a - s.start, 9), round(b - s.start, 9)))
    pose = tuple(np.round(tr.q(m), 12)) if not act else ()
    held = tuple(p for s, e, p in holds[tr.robot] if s <= m <= e)
    at = tuple(sorted(n for s, e, names in tool[tr.robot] if s <= m <= e for n in names))
    return (tuple(act), pose, held, at, round(b - a, 9))


def advance_dedup(n, place, distance, bound, breaks, eps, active, key_fn, ev, tick=None, tight=None,
                   clearance_tol=None, need=None, group=None, same=None, lows=None, floor=None, side=None,
                   active_first=False):
    """[C2] over consecutive intervals, each distinct one once: repeated intervals reuse its outcome, shifted; an
    interval after one just certified takes that one's samples at their common end (``same(a, b, c)``: whether
    the pairs' bodies at ``b`` are those of [a, b] and of [b, c]; default yes). ``lows`` gets each interval's
    proven lower bound per pair ((a, b) -> (n,) m; -inf: a contact in it, inf: the pair was not there); ``floor``
    (n,) m: distances of the pairs sampled already (exact ones: their true minima are at most those); ``side``:
    collision.advance's [C9] bound; ``active_first``: ask which pairs are there before the key (intervals that seldom
    repeat and often hold no pair: a stack's)."""
    total = [PairOutcome() for _ in range(n)]
    cache: dict = {}
    prev: dict = {}
    for k, (a, b) in enumerate(zip(breaks[:-1], breaks[1:])):
        if tick is not None:
            tick(k, len(breaks) - 1)
        on = np.asarray(active(a, b), bool) if active_first and active is not None else None
        key = key_fn(a, b) if on is None or on.any() else None
        if key is not None and on is not None:  # and which pairs are there: an outcome holds only for those
            key = (key, on.tobytes())
        if key is not None and key in cache:
            a_ref, outs = cache[key]
            shift = a - a_ref
            outs = [shifted(o, shift) for o in outs]
            prev = {}
        elif active is not None and not (on := np.asarray(active(a, b), bool) if on is None else on).any():
            prev = {}  # no pair there: nothing to sample (as advance would find)
            if lows is not None:
                lows[(a, b)] = np.full(n, np.inf)
            continue
        else:
            first = prev if prev.get("t") == a and (same is None or same(prev["a"], a, b)) else None
            prev = {}
            sampled = np.array([t.min_distance for t in total])
            outs = advance(n, place, distance, bound, [a, b], eps, clearance_tol, evaluations=ev,
                           active=active if on is None else (lambda a_, b_, on=on: on),
                           tight=tight, need=need, floor=sampled if floor is None else np.minimum(floor, sampled),
                           group=group, first=first, last=prev, side=side)
            prev["a"] = a
            if key is not None:
                cache[key] = (a, outs)
        if lows is not None:
            lows[(a, b)] = np.array([-np.inf if o.contact_time is not None else o.lower_bound
                                     if o.min_time is not None else np.inf for o in outs])
        for t, o in zip(total, outs):
            if o.contact_time is not None and t.contact_time is None:
                t.contact_time, t.contact_distance, t.contact_points, t.certified = (
                    o.contact_time, o.contact_distance, o.contact_points, o.certified)
            if o.min_distance < t.min_distance:
                t.min_distance, t.min_time, t.min_points = o.min_distance, o.min_time, o.min_points
            if o.contact_time is None and o.min_time is not None:
                t.lower_bound = min(t.lower_bound, o.lower_bound)
    return total


def exact_min(o: PairOutcome) -> float:
    """A pair's smallest sampled distance where it is a true one (closest points known), else inf (a bounding
    spheres' distance is a lower bound, not a distance)."""
    return float(o.min_distance) if o.min_points is not None and o.min_points[0] is not None else np.inf


def pruned(active, lows: dict, at: list, got: list):
    """``active`` less, in each interval, the pairs the first pass proved no nearer there than the distance it
    sampled (``lows``: its lower bounds per interval, pairs ``at`` of them; ``got``: their smallest sampled
    distances): the pair's true minimum is at most that sample, so such an interval holds neither it nor a lower
    bound below it, and the second pass does not look again (a contact's interval is always looked at)."""
    at_, got_ = np.asarray(at, int), np.asarray(got, float)

    def on(a, b):
        lo = lows.get((a, b))
        if lo is None:
            return np.asarray(active(a, b), bool)
        near = lo[at_] <= got_
        return np.asarray(active(a, b), bool) & near if near.any() else near

    return on


def shifted(o: PairOutcome, shift: float) -> PairOutcome:
    """A copy of a repeated interval's outcome with its times moved by ``shift`` s (a plain copy: this runs for
    every pair of every repeated interval)."""
    c = PairOutcome.__new__(PairOutcome)
    c.__dict__.update(o.__dict__)
    if o.contact_time is not None:
        c.contact_time = o.contact_time + shift
    if o.min_time is not None:
        c.min_time = o.min_time + shift
    return c


def floored(o: PairOutcome, floor: float | None) -> PairOutcome:
    """``o`` with its lower bound no higher than ``floor`` (m; None: as it is): the proven bound of the intervals the
    check left out (placed.far_intervals); a pair in contact, or never there, keeps its own."""
    if floor is not None and o.contact_time is None and o.min_time is not None:
        o.lower_bound = min(o.lower_bound, floor)
    return o
