"""Body distances at many times at once: the sampled check (``--collision discrete``, for comparison) and the
clearance series of the closest pairs (docs/collision.md).

Each pair is evaluated at all its sample times together: the robots' link frames from one batched forward
kinematics over the times, the bounding-sphere bound over them in one expression, sphere, capsule and box
pieces by their closed forms (:mod:`cellplan.collision.primitives`) over every time that needs an exact
distance, and fcl (:func:`cellplan.collision.bodies.piece_distance`) for the other pieces, one time after the
other. The distances are those of the certified check's samples (collision.cycle): a lower bound by the
spheres beyond ``far``, the exact distance nearer.
"""

from __future__ import annotations

import numpy as np

from .advance import PairOutcome
from .bodies import piece_distance
from .primitives import closed_form, placed_distances


def robot_frames(rbs: dict, tracks: dict, robots, times) -> dict:
    """Robot -> world link frames (T, n + 1, 4, 4) at ``times`` (one batched evaluation per robot)."""
    return {n: rbs[n].frames(np.array([tracks[n].q(float(t)) for t in times])) for n in robots}


def body_distances(A, B, frames: dict, idx, far: float | None):
    """Distances (m) of items A, B (collision.cycle._Item) at the sample times ``idx`` (indices into ``frames``),
    and their closest points ((M, 3) arrays twice; rows of NaN where the sphere bound stood in): the sphere
    bound where it is beyond ``far`` (None: exact everywhere; a safety device: always exact), else exact."""
    M = len(idx)
    HA = frames[A.robot][idx, A.body.link]
    HB = frames[B.robot][idx, B.body.link] if B.robot is not None else None
    d = np.full(M, np.inf)
    pa, pb = np.full((M, 3), np.nan), np.full((M, 3), np.nan)
    need = np.ones(M, bool)
    if far is not None and B.body.kind != "device":
        ca = HA[:, :3, 3]
        if HB is not None:
            lb = np.linalg.norm(ca - HB[:, :3, 3], axis=1) - A.body.radius - B.body.radius
        else:
            lb = np.min([np.linalg.norm(ca - c, axis=1) - p.gr for c, p in zip(B.centre, B.body.pieces)],
                        axis=0) - A.body.radius
        need = lb <= far
        d[~need] = lb[~need]
    rows = np.flatnonzero(need)
    if not len(rows):
        return d, pa, pb
    best = np.full(len(rows), np.inf)
    qa, qb = np.full((len(rows), 3), np.nan), np.full((len(rows), 3), np.nan)
    req = None
    for p in A.body.pieces:
        WA = HA[rows] @ p.local
        for q in B.body.pieces:
            WB = HB[rows] @ q.local if HB is not None else np.broadcast_to(q.local, (len(rows), 4, 4))
            if closed_form(p, q):
                dk, xa, xb = placed_distances(p, q, WA, WB)
                dk = np.maximum(dk, 0.0)
            else:
                import fcl

                req = req or fcl.DistanceRequest(enable_nearest_points=True)
                dk, xa, xb = np.empty(len(rows)), np.full((len(rows), 3), np.nan), np.full((len(rows), 3), np.nan)
                for m in range(len(rows)):
                    p.place_world(WA[m])
                    if HB is not None:
                        q.place_world(WB[m])
                    got = piece_distance(p, q, req)
                    dk[m] = got[0]
                    if got[1] is not None:
                        xa[m], xb[m] = got[1], got[2]
            better = dk < best
            best = np.where(better, dk, best)
            qa[better], qb[better] = xa[better], xb[better]
    d[rows], pa[rows], pb[rows] = best, qa, qb
    return d, pa, pb


def sampled(items, pairs, sel, frames: dict, times, eps: float, active, far: float) -> list:
    """[C2]'s foil: pairs ``sel`` (indices into ``pairs`` of ``items``) sampled at ``times`` (s; ``frames``
    from :func:`robot_frames` at them): per pair its smallest sampled distance and its first sample within
    ``eps`` (a contact; the pair is not followed after it). What passes between samples is missed."""
    times = np.asarray(times, dtype=float)
    nxt = np.append(times[1:], times[-1])
    on = np.array([active(a, b) if b > a else np.ones(len(sel), bool) for a, b in zip(times, nxt)])
    out = [PairOutcome() for _ in sel]
    for s, k in enumerate(sel):
        idx = np.flatnonzero(on[:, s])
        if not len(idx):
            continue
        A, B = items[pairs[k][0]], items[pairs[k][1]]
        if B.placed is not None:  # a stack (collision.placed): the parts lying there at each sample
            d, pa, pb = np.full(len(idx), np.inf), np.full((len(idx), 3), np.nan), np.full((len(idx), 3), np.nan)
            who = A.robot if A.body.kind == "gripper" else None
            at = [B.placed.present(t, who) for t in times[idx]]
            for key in set(at):
                rows = np.array([x == key for x in at])
                if key:
                    d[rows], pa[rows], pb[rows] = body_distances(A, B.placed.view(A, key), frames, idx[rows], far)
        else:
            d, pa, pb = body_distances(A, B, frames, idx, far)
        d = np.maximum(d, 0.0)
        hit = np.flatnonzero(d <= eps)
        stop = hit[0] + 1 if len(hit) else len(idx)  # up to the first contact
        m = int(np.argmin(d[:stop]))
        o = out[s]
        o.min_distance, o.min_time, o.min_points = float(d[m]), float(times[idx[m]]), _points(pa[m], pb[m])
        if len(hit):
            h = hit[0]
            o.contact_time, o.contact_distance = float(times[idx[h]]), float(d[h])
            o.contact_points = _points(pa[h], pb[h])
        o.lower_bound = o.min_distance
    return out


def _points(a, b):
    return (None, None) if np.isnan(a).any() else (a, b)


def clearance_series(clearance: list, items: list, pairs: list, rbs: dict, tracks: dict, holds: dict,
                     series: int) -> dict:
    """The distance every 20 ms of the ``series`` closest pairs of ``clearance`` (collision.cycle's rows; ``items``
    and ``pairs`` its bodies, ``holds``: robot -> (start, end, part) of what it holds): (a, b) -> (times (T,) s,
    distances (T,) m, NaN where either body is not there)."""
    by_name: dict = {(items[i].body.name, items[j].body.name): (items[i], items[j]) for i, j in pairs}
    for i, j in pairs:  # a stack's parts one by one
        st = items[j].placed
        if st is not None:
            by_name.update({(items[i].body.name, m.body.name): (items[i], st.view(items[i], (n,)))
                            for n, m in enumerate(st.members)})
    want = [(c.a, c.b) for c in sorted(clearance, key=lambda c: c.min_distance)[:series]]
    end = max((max(tr.breaks(), default=0.0) for tr in tracks.values()), default=0.0)
    ts = np.arange(0.0, end + 1e-9, 0.02)
    frames = robot_frames(rbs, tracks, list(tracks), ts)

    def held(it):  # the times a held part is in the gripper (else it is nowhere to plot: NaN)
        if it.part_of is None:  # a stack's part: while it lies there
            w = getattr(it, "window", (-np.inf, np.inf))
            return (ts >= w[0]) & (ts <= w[1])
        return np.any([(ts >= a) & (ts <= b) for a, b, p in holds[it.robot] if p == it.part_of[1]]
                      + [np.zeros(len(ts), bool)], axis=0)

    def series_of(k):
        A, B = by_name[k]
        d = body_distances(A, B, frames, np.arange(len(ts)), None)[0]
        return ts, np.where(held(A) & held(B), np.maximum(d, 0.0), np.nan)

    return {k: series_of(k) for k in want}
