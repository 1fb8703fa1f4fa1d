"""Reduced-speed and monitored zones over the simulated cycle (ISO 10218-1/-2; docs/collision.md).

Every move is sampled every :data:`PERIOD`: the TCP's exact speed |J_v(q) q̇| when the
zone applies to the TCP; with `applies_to: robot`, every body one of whose pieces' spheres
reaches into the zone, with the speed bound Σ_j c_{k,j}|q̇_j| of [C1] (any point of the
body). Entries and, for reduced-speed zones, the speed between the samples are decided over
intervals (method.md §14). Forbidden zones are certified with the collisions (collision.cycle)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..kinematics import chain as K
from ..kinematics.links import joint_variation_to_moving as moving
from ..model import schema as S
from ..collision.bodies import robot_bodies
from .keepout import KeepOut, keep_outs_of_zones

PERIOD = 0.002  # s


@dataclass
class ZoneResult:
    """One zone over the cycle: its entries (robot, body, start s, end s) and the largest speed inside (m/s)."""

    zone: str
    rule: str  # reduced_speed | monitored | forbidden
    limit: float | None  # m/s (reduced_speed)
    entries: list = field(default_factory=list)  # (robot, body, start s, end s)
    max_speed: float = 0.0  # m/s while inside (over a reduced-speed limit: a proven upper bound)
    max_at: tuple | None = None  # (robot, t s)
    fast_moves: dict = field(default_factory=dict)  # robot -> {move key: worst speed m/s}
    caps: dict = field(default_factory=dict)  # robot -> {move key: [(original times s, rate caps)]} (method.md §16)
    shapes_checked: bool = True  # forbidden: the bodies' shapes were checked too (the collision check ran)
    limited: dict = field(default_factory=dict)  # robot -> [(move start s, gaps the limit counted as entries)]

    @property
    def verdict(self) -> str:
        """reduced_speed: pass or fail; forbidden: fail on any entry, "not measured" when only the TCP was
        checked (no collision check); monitored: info."""
        if self.rule == "reduced_speed":
            assert self.limit is not None  # a reduced-speed zone's result holds its limit (zone_report)
            return "fail" if self.max_speed > self.limit * (1 + 1e-6) else "pass"
        if self.rule == "forbidden":
            return "fail" if self.entries else "pass" if self.shapes_checked else "not measured"
        if self.rule == "interference":
            return "fail" if self.overlaps else "pass"
        return "info"

    @property
    def overlaps(self) -> list[tuple]:
        """Interference zones: pairs of entries of two robots at once ((robot, start, end) each)."""
        out = []
        es = sorted(self.entries, key=lambda e: e[2])
        for i, a in enumerate(es):
            for b in es[i + 1:]:
                if b[2] >= a[3] - 1e-9:
                    break
                if b[0] != a[0]:
                    out.append(((a[0], a[2], a[3]), (b[0], b[2], b[3])))
        return out


def _inside_runs(t, inside):
    """(start, end) of the runs of True in ``inside`` over sample times ``t``."""
    x = np.concatenate([[False], np.asarray(inside, bool), [False]]).astype(np.int8)
    d = np.diff(x)
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
    return [(float(t[i]), float(t[j])) for i, j in zip(starts, ends)]


def zone_report(cell: S.Cell, res, tracks: dict, memo: dict | None = None) -> list[ZoneResult]:
    """Reduced-speed and monitored zones of ``cell`` over the simulated cycle ``res`` (tracks: sim.track).

    ``memo``: a dict kept across calls of one cell run: a move met before (the same move in another unit, or
    in another slow-down round at the same speed) is not sampled again."""
    zones = list(cell.safety.zones)  # forbidden ones for the TCP point (their shapes: the collision check)
    if not zones:
        return []
    memo = {} if memo is None else memo
    shapes = {k.name: k for k in keep_outs_of_zones(cell, [z.name for z in zones])}
    out = []
    rbs = {n: _bodies(cell, memo, n) for n in tracks}
    for z in zones:
        zr = ZoneResult(z.name, z.rule, z.speed if z.rule == "reduced_speed" else None)
        ko: KeepOut = shapes[z.name]
        for name, tr in tracks.items():
            if z.robots and name not in z.robots:
                continue
            times, inside_any, bodies_in = [], [], []
            for seg in tr.segments:
                key = getattr(seg.move, "key", None)
                rel, inside, v, who, peaks, limited = _move_in_zone_memo(memo, z, ko, rbs[name], name, seg)
                if len(rel) == 0:
                    continue
                if limited:  # stopped by MAX_ENTRY_EVALUATIONS: its open gaps are entries (CP318)
                    zr.limited.setdefault(name, []).append((float(seg.start), limited))
                ts = seg.start + rel
                if inside.any() or peaks:
                    vin = np.where(inside, v, 0.0)
                    k = int(np.argmax(vin))
                    top, at = float(vin[k]), float(ts[k])
                    for t, vp, _ in peaks:  # the speed bound between samples (reduced-speed zones)
                        if vp > top:
                            top, at = vp, seg.start + t
                    if top > zr.max_speed:
                        zr.max_speed, zr.max_at = top, (name, at)
                    if z.rule == "reduced_speed" and top > z.speed * (1 + 1e-6) and key is not None:
                        worst = zr.fast_moves.setdefault(name, {})
                        worst[key] = max(worst.get(key, 0.0), top)
                        _cap_points(zr.caps.setdefault(name, {}).setdefault(key, []), seg.move, rel, inside, v,
                                    peaks, float(z.speed))
                times.append(ts)
                inside_any.append(inside)
                bodies_in.append(who)
            still = _standstills(tr, float(getattr(res, "makespan", 0.0)))  # where it stands still
            if still:  # every pose it stands at, once, in one evaluation
                qs, back = np.unique(np.array([q for _, _, q in still]), axis=0, return_inverse=True)
                _, ins, _, who = _watch(z, ko, rbs[name], qs, np.zeros_like(qs))
                back = np.asarray(back).reshape(-1)
                times.append(np.array([t for a, b, _ in still for t in (a, b)]))
                inside_any.append(np.repeat(ins[back], 2))
                bodies_in.append(np.repeat(who[back], 2))
            if times:
                t_all = np.concatenate(times)
                ins = np.concatenate(inside_any)
                who_all = np.concatenate(bodies_in)
                order = np.argsort(t_all, kind="stable")
                t_all, ins, who_all = t_all[order], ins[order], who_all[order]
                for a, b in _inside_runs(t_all, ins):
                    k = int(np.searchsorted(t_all, a))
                    zr.entries.append((name, str(who_all[k]), a, b))
        zr.entries.sort(key=lambda e: (e[2], e[0]))
        out.append(zr)
    return out


CAP_MARGIN = 0.995  # a re-timed move crosses at this share of the zone's limit


def _cap_points(out: list, move, rel, inside, v, peaks, limit: float) -> None:
    """Onto ``out`` (a list of (original times s, rate caps) arrays): the rate at which the watched point keeps
    ``limit`` at each sample inside the zone and each speed peak between samples (method.md §16). A re-timed move's
    samples are mapped back to its base's time and speed (the caps are of the base move: the same in every round)."""
    near = np.asarray(inside, bool).copy()  # with the samples either side of each run inside: the point enters and
    near[:-1] |= near[1:].copy()  # leaves between them, at a speed between theirs
    near[1:] |= np.asarray(inside, bool)[:-1]
    ts = np.concatenate([np.asarray(rel, float)[near], np.array([p[0] for p in peaks], dtype=float)])
    vs = np.concatenate([np.asarray(v, float)[near], np.array([p[1] for p in peaks], dtype=float)])
    if not len(ts):
        return
    if hasattr(move, "s_of"):
        s, sig = move.s_of(ts)
    else:
        s, sig = ts, np.ones(len(ts))
    w = vs / np.maximum(sig, 1e-9)  # the speed the base move has there
    out.append((s, np.minimum(1.0, CAP_MARGIN * limit / np.maximum(w, 1e-12))))


def _standstills(tr, end: float) -> list[tuple[float, float, np.ndarray]]:
    """(start s, end s, q) of the spans a track stands still: before its first move and between moves (a robot
    that never moves: all run long, to ``end``): a robot standing in a zone is in it (#36 W3), not only while it
    moves. After its last move the run is over for it (the next unit, not simulated, would move it on)."""
    out, t, q = [], 0.0, np.asarray(tr.q_start, dtype=float)
    for seg in tr.segments:
        if seg.start > t + 1e-9:
            out.append((t, seg.start, q))
        t, q = max(t, seg.end), np.asarray(seg.move.q1, dtype=float)
    if not tr.segments:
        out.append((0.0, max(end, 0.0), q))
    return out


def _bodies(cell: S.Cell, memo: dict, robot: str):
    """The robot's collision bodies, built once per cell run (``memo``), not once per slow-down round."""
    got = memo.setdefault("robot bodies", {})
    if robot not in got:
        got[robot] = robot_bodies(cell, cell.robot(robot))
    return got[robot]


REFINE_MIN = 1e-6  # s: a gap between samples no bound decides below this is counted as an entry


# what a zone watches: (name, link (None: the TCP, "line": the tool line) or (link, centre (3,)) of a body's piece
# sphere, margin m, [C1] coefficients (n,)); the kinds are never mixed: a list of TCP and tool line, or of spheres
Group = tuple[str, Any, float, np.ndarray]


def _groups(z, rb) -> list[Group]:
    """(name, link (None: the TCP, "line": the tool line), margin m, [C1] coefficients (n,)) of what zone ``z`` watches: a
    forbidden zone the TCP point and, for a gripper without shapes, the tool's line from the flange to the TCP
    (RobotBodies.line_coefficients bound every point of it)."""
    if z.watches == "tcp" or z.rule == "forbidden":
        out: list[Group] = [("TCP", None, 0.0, rb.tcp_coefficients())]
        if (z.rule == "forbidden" and not any(b.kind == "gripper" for b in rb.bodies)
                and float(np.linalg.norm(rb.tool_local[:3, 3])) > 0):
            out.append(("tool line", "line", 0.0, rb.line_coefficients()))
        return out
    out = []
    for b in rb.bodies:  # every body by the spheres round its pieces (tighter than one round its link frame)
        c = rb.coefficients(b)
        out += [(b.name, (b.link, centre), r, c) for centre, r in (_piece_sphere(p) for p in b.pieces)]
    return out


def _piece_sphere(p) -> tuple[np.ndarray, float]:
    """(centre (3,) in the body frame, radius m) of a sphere holding the piece: about its hull's box centre for a
    convex piece, about its own origin (its bound) for a primitive; computed once per piece."""
    got = p.__dict__.get("_sphere")
    if got is None:
        if p.hull is not None and len(p.hull):
            v = p.hull @ p.local[:3, :3].T + p.local[:3, 3]
            centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
            got = (centre, float(np.linalg.norm(v - centre, axis=1).max()))
        else:
            got = (p.local[:3, 3].copy(), float(p.gr))
        p.__dict__["_sphere"] = got
    return got


def _watch(z, ko, rb, q, qd):
    """At joints ``q`` (m, n) moving at ``qd``: per watched group its distance to the zone (m, less its margin),
    and (inside?, speed m/s, who) of the zone over all groups."""
    kin = rb.kin
    groups = _groups(z, rb)
    m = len(q)
    if groups[0][1] is None:
        H, frames = K.fk(kin.chain, q, frames=True)  # one evaluation for the TCP and its Jacobian
        T = kin.base @ H @ kin.tool
        d = ko.distance(T[:, :3, 3])
        inside = d <= 0.0
        J = K.jacobian_from_frames(kin.chain, H @ kin.tool, frames)  # [K4] base frame: the speed's norm is the same
        v = np.linalg.norm(np.einsum("nij,nj->ni", J[:, :3, :], qd), axis=1)
        who = np.where(inside, "TCP", "").astype(object)
        if len(groups) == 1:
            return [d], inside, v, who
        flange = (T @ np.linalg.inv(rb.tool_local) @ rb.flange_local)[:, :3, 3]
        dl = ko.segment_distance(flange, T[:, :3, 3])
        line = dl <= 0.0
        who = np.where(line & ~inside, "tool line", who)
        return [d, dl], inside | line, v, who
    P = rb.frames(q)
    qdm = moving(kin.chain, np.abs(qd))
    inside, v, who, ds = np.zeros(m, bool), np.zeros(m), np.full(m, "", dtype=object), []
    # every group's sphere centres in one distance call (a prism's costs a pass over its edges per call)
    dist = (ko.distance(np.concatenate([P[:, link, :3, :3] @ centre + P[:, link, :3, 3]
                                        for _, (link, centre), _, _ in groups])).reshape(len(groups), m)
            if groups and m else np.zeros((len(groups), m)))
    for (name, _, margin, c), dg in zip(groups, dist):
        d = np.maximum(dg - margin, 0.0)
        ds.append(d)
        hit = d <= 0.0
        if hit.any():
            vb = qdm @ c
            v = np.where(hit & (vb > v), vb, v)
            who = np.where(hit & (who == ""), name, who)
            inside |= hit
    return ds, inside, v, who


def _move_in_zone_memo(memo: dict, z, ko: KeepOut, rb, robot: str, seg):
    """:func:`_move_in_zone` of a track segment, once per move of a cell run (``memo``: the same move in another
    unit, slow-down round or scheduling pass is not sampled again)."""
    key = getattr(seg.move, "key", None)
    ident = ((key, getattr(seg.move, "slowed_for_zone", 1.0)) if key is not None else id(seg.move))
    mk = (z.name, robot, ident, round(seg.end - seg.start, 9))
    if mk not in memo:
        memo[mk] = _move_in_zone(z, ko, rb, seg.move, seg.end - seg.start)
    return memo[mk]


def _move_in_zone(z, ko: KeepOut, rb, move, duration: float):
    """(sample times from the move's start, inside?, speed m/s, which body, speed peaks between samples, gaps left
    undecided by the limit) of one move against zone ``z``: every :data:`PERIOD` and at its end, and wherever the
    samples do not prove the gap between them free.

    [C1]/[C2] for zones: over [t_i, t_{i+1}] a watched point moves at most L = Σ_j c_j V_j (its coefficients
    over the joints' variation bound), so with distances d_i, d_{i+1} to the zone it cannot have entered
    in between when d_i + d_{i+1} > L. A gap that fails this is bisected (exact distances at the midpoints,
    every open gap of a level in one evaluation) until the bound decides it, a midpoint is inside (an entry
    found) or it is shorter than :data:`REFINE_MIN` (counted as an entry: undecided is never free); at most
    :data:`MAX_ENTRY_EVALUATIONS` midpoints per move: the gaps still open then are counted as entries too, and
    their count is the last item (#36 H2: a path a hair's breadth from a zone face is never entered and never
    proven free). docs/collision.md states the proof."""
    rel = np.arange(0.0, duration + 1e-12, PERIOD)
    if len(rel) == 0:
        return rel, np.zeros(0, bool), np.zeros(0), np.zeros(0, dtype=object), [], 0
    if duration - rel[-1] > 1e-9:
        rel = np.append(rel, duration)
    q, qd = move.at(rel)
    ds, inside, v, who = _watch(z, ko, rb, q, qd)
    chain = rb.kin.chain
    Vm = moving(chain, move.sample_variations(rel, q))
    pre: tuple | None = (q, qd, ds, v, Vm)  # the samples' state, for the speed bound below while no sample is added
    extra: dict = {}  # time -> forced (an undecided gap counted as an entry)
    budget, limited = MAX_ENTRY_EVALUATIONS, 0
    for g, ((name, _, _, c), d) in enumerate(zip(_groups(z, rb), ds)):
        L = Vm @ c
        i = np.flatnonzero((d[:-1] > 0) & (d[1:] > 0) & (d[:-1] + d[1:] <= L))
        a, b, da, db = rel[:-1][i], rel[1:][i], d[:-1][i], d[1:][i]  # the open gaps of this level
        while len(a):
            keep = da + db <= moving(chain, move.variations(a, b)) @ c  # else proven: no entry in (a, b)
            a, b, da, db = a[keep], b[keep], da[keep], db[keep]
            t = 0.5 * (a + b)
            short = b - a < REFINE_MIN
            for x in t[short]:
                extra[float(x)] = name
            a, b, da, db, t = a[~short], b[~short], da[~short], db[~short], t[~short]
            if len(t) > budget:  # the limit: what is still open counts as an entry (never free)
                limited += len(t)
                for x in t:
                    extra[float(x)] = name
                break
            budget -= len(t)
            if not len(t):
                break
            qm, qdm = move.at(t)
            dm = _watch(z, ko, rb, qm, qdm)[0][g]
            hit = dm <= 0.0
            for x in t[hit]:
                extra.setdefault(float(x), None)  # an entry between the samples: found
            a, b, da, db, t, dm = a[~hit], b[~hit], da[~hit], db[~hit], t[~hit], dm[~hit]
            a, b, da, db = np.concatenate([a, t]), np.concatenate([t, b]), np.concatenate([da, dm]), \
                np.concatenate([dm, db])
    if extra:
        te = np.array(sorted(extra))
        qe, qde = move.at(te)
        _, ie, ve, we = _watch(z, ko, rb, qe, qde)
        for k, t in enumerate(te):
            if extra[t] is not None and not ie[k]:  # undecided: counted as inside
                ie[k], we[k] = True, f"{extra[t]} (undecided)"
        pre = None
        rel = np.concatenate([rel, te])
        inside, v, who = np.concatenate([inside, ie]), np.concatenate([v, ve]), np.concatenate([who, we])
        order = np.argsort(rel, kind="stable")
        rel, inside, v, who = rel[order], inside[order], v[order], who[order]
    peaks = []
    if z.rule == "reduced_speed" and inside.any() and not np.any(v[inside] > z.speed * (1 + 1e-6)):
        # (too fast at a sample already: the move is slowed down, or fails, on the samples' speed)
        peaks = _speed_between_samples(z, ko, rb, move, rel, float(z.speed), pre)
    return rel, inside, v, who, peaks, limited


MAX_ENTRY_EVALUATIONS = 20000  # exact midpoints per move and zone; the gaps still open then count as entries
MAX_SPEED_EVALUATIONS = 20000  # midpoints per move; what is still undecided then counts as too fast
SPEED_TOL = 1e-3  # of the limit: a proven speed bound above the limit this close to its ends' speeds is the speed


def _speed_between_samples(z, ko, rb, move, rel, limit: float, pre=None) -> list:
    """(time s, speed m/s, who) that the samples ``rel`` of a move entering reduced-speed zone ``z`` miss: exact
    speeds at bisection points inside the zone, and proven bounds where the speed may exceed ``limit``.

    method.md §14 (speed inside): over [a, b] the TCP's velocity changes at most A·(b − a) with
    A = Σ_j r_j Q̈_j + W_X·Σ_j r_j Q̇_j + 2·U_X·Σ_j Q̇_j (W_X = Σ_j X_j, U_X = Σ_j r_j X_j; X, Q̇, Q̈ the move's
    bounds of |dq/dt|, |q̇|, |q̈|, Move.rate_bounds), so |v(t)| ≤ (|v(a)| + |v(b)| + A·(b − a))/2; a body's
    [C1] speed Σ_j c_j|q̇_j| is bounded joint by joint the same way with Q̈_j. Only intervals in which a
    watched point may be inside count (the entry bound). An interval whose bound exceeds the limit is bisected
    until the bound is under it, or within :data:`SPEED_TOL` of the limit of its ends' speeds (the bound is then
    taken as the speed: over the limit, the move is slowed down or fails), or shorter than
    :data:`REFINE_MIN`. docs/collision.md states the proof."""
    chain = rb.kin.chain
    groups = _groups(z, rb)
    C = np.array([g[3] for g in groups])  # (G, n)
    tcp = groups[0][1] is None

    def state(ts):
        """At the times ``ts``: distances (k, G), TCP speeds (or None), joint speeds (k, n), inside?, speed, who."""
        q, qd = move.at(ts)
        ds, ins, v, who = _watch(z, ko, rb, q, qd)
        return np.stack(ds, axis=1), (v if tcp else None), moving(chain, np.abs(qd)), ins, v, who

    def bounds(ta, tb, Da, Db, Sa, Sb, Qa, Qb, L):
        """(bound, bound at h = 0, group) per interval: arrays (k,)."""
        h = tb - ta
        Qdd = moving(chain, move.accel_bounds(ta, tb))  # (k, n)
        X, Qd = (moving(chain, np.asarray(x, dtype=float)) for x in move.speed_bounds(ta, tb))  # (k, n) each
        cap = Qd @ C.T  # (k, G): no point of a group moves faster than this over the interval
        may = (Da <= 0) | (Db <= 0) | (Da + Db <= L)  # (k, G): the group may be inside
        if tcp:
            A0 = X.sum(axis=1) * (Qd @ C[0]) + 2.0 * (X @ C[0]) * Qd.sum(axis=1)  # the terms of A without Q̈
            b0 = 0.5 * (Sa + Sb)
            b = np.minimum(b0 + 0.5 * (Qdd @ C[0] + A0) * h, cap[:, 0])
            return np.where(may[:, 0], b, -1.0), np.where(may[:, 0], b0, -1.0), np.zeros(len(h), int)
        q0 = np.minimum(Qd, 0.5 * (Qa + Qb))
        qb = np.minimum(Qd, q0 + 0.5 * Qdd * h[:, None])
        B = np.where(may, qb @ C.T, -1.0)  # (k, G)
        B0 = np.where(may, q0 @ C.T, -1.0)
        g = np.argmax(B, axis=1)
        k = np.arange(len(h))
        return B[k, g], B0[k, g], g

    if pre is None:
        q_s, qd_s = move.at(rel)
        ds, _, v_s, _ = _watch(z, ko, rb, q_s, qd_s)
        pre = (q_s, qd_s, ds, v_s, moving(chain, move.sample_variations(rel, q_s)))
    q_s, qd_s, ds, v_s, Vm = pre
    D, S, Q = np.stack(ds, axis=1), (v_s if tcp else None), moving(chain, np.abs(qd_s))
    L = Vm @ C.T
    # only the intervals in which a watched point may be inside are bounded (the rest cannot be over the limit)
    may = ((D[:-1] <= 0) | (D[1:] <= 0) | (D[:-1] + D[1:] <= L))[:, :1 if tcp else None].any(axis=1)
    i = np.flatnonzero(may)
    a, b = rel[:-1][i], rel[1:][i]
    Sa, Sb = (S[:-1][i], S[1:][i]) if S is not None else (None, None)  # (S: the TCP's speeds)
    B, B0, g = bounds(a, b, D[:-1][i], D[1:][i], Sa, Sb, Q[:-1][i], Q[1:][i], L[i])
    over = limit * (1 + 1e-6)
    sel = np.flatnonzero(B > over)
    # the intervals still open, as arrays: ends, distances (k, G), speeds (k,), joint speeds (k, n), bound, group
    todo = (a[sel], b[sel], D[:-1][i][sel], D[1:][i][sel],
            (Sa[sel], Sb[sel]) if Sa is not None and Sb is not None else (None, None),
            Q[:-1][i][sel], Q[1:][i][sel], B[sel], g[sel])
    out = []
    budget = MAX_SPEED_EVALUATIONS
    while len(todo[0]):
        ta, tb, Da, Db, (sa, sb), qa, qb, Bt, gt = todo
        if len(ta) > budget:  # undecided within the budget: each interval's bound is its speed (never a pass)
            out += [(0.5 * (x + y), float(bb), f"{groups[int(gg)][0]} (speed bound)")
                    for x, y, bb, gg in zip(ta, tb, Bt, gt)]
            break
        budget -= len(ta)
        tm = 0.5 * (ta + tb)
        Dm, Sm, Qm, ins, v, who = state(tm)
        out += [(float(t), float(x), str(w)) for t, x, w in zip(tm[ins], v[ins], who[ins])]  # exact, inside
        # both halves of every interval at once
        ca, cb = np.concatenate([ta, tm]), np.concatenate([tm, tb])
        cDa, cDb = np.concatenate([Da, Dm]), np.concatenate([Dm, Db])
        cQa, cQb = np.concatenate([qa, Qm]), np.concatenate([Qm, qb])
        cSa, cSb = (np.concatenate([sa, Sm]), np.concatenate([Sm, sb])) if tcp else (None, None)
        Lc = moving(chain, move.variations(ca, cb)) @ C.T
        bc, b0, gc = bounds(ca, cb, cDa, cDb, cSa, cSb, cQa, cQb, Lc)
        open_ = bc > over  # else proven under the limit (or never inside) on that half
        done = open_ & (~(bc - b0 > SPEED_TOL * limit) | (cb - ca < REFINE_MIN))  # (a NaN bound: taken as is)
        out += [(0.5 * (x + y), float(bb), f"{groups[int(gg)][0]} (speed bound)")
                for x, y, bb, gg in zip(ca[done], cb[done], bc[done], gc[done])]
        k = open_ & ~done
        todo = (ca[k], cb[k], cDa[k], cDb[k],
                (cSa[k], cSb[k]) if cSa is not None and cSb is not None else (None, None),
                cQa[k], cQb[k], bc[k], gc[k])
    return out


def interference_plan(cell: S.Cell, tracks: dict, memo: dict | None = None):
    """The moves of a simulated cycle (its ``tracks``, sim.track.robot_tracks) that may enter each interference zone (decided over intervals like every
    zone: an undecided gap counts as inside), as a sim.plan.InterferencePlan; None without interference zones."""
    from ..sim.plan import InterferencePlan

    zones = [z for z in cell.safety.zones if z.rule == "interference"]
    if not zones:
        return None
    memo = {} if memo is None else memo
    shapes = {k.name: k for k in keep_outs_of_zones(cell, [z.name for z in zones])}
    robots, inside, ends, start = {}, {}, {}, set()
    for z in zones:
        robots[z.name] = tuple(dict.fromkeys(r for r in z.robots if r in tracks))
        for name in robots[z.name]:
            rb = _bodies(cell, memo, name)
            q0 = np.asarray(tracks[name].q_start, dtype=float)[None]
            if _watch(z, shapes[z.name], rb, q0, np.zeros_like(q0))[1][0]:
                start.add((z.name, name))  # it stands in the zone from the start: it holds it before it moves
            ins, end = set(), set()
            for seg in tracks[name].segments:
                inside_s = _move_in_zone_memo(memo, z, shapes[z.name], rb, name, seg)[1]
                if inside_s.any():
                    ins.add(id(seg.move))
                    if inside_s[-1]:
                        end.add(id(seg.move))
            inside[(z.name, name)], ends[(z.name, name)] = frozenset(ins), frozenset(end)
    return InterferencePlan(robots, inside, ends, frozenset(start))
