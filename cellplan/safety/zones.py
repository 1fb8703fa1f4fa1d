"""Reduced-speed and monitored zones over the simulated cycle (ISO 10218-1/-2; docs/collision.md).

Every move is sampled every :data:`PERIOD`: the TCP's exact speed |J_v(q) q̇| when the
zone applies to the TCP; with `applies_to: robot`, every body whose bounding sphere
reaches into the zone, with the speed bound Σ_j c_{k,j}|q̇_j| of [C1] (any point of the
body). Forbidden zones are certified with the collisions (safety.cycle).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..kinematics.links import joint_variation_to_moving
from ..model import schema as S
from .bodies import robot_bodies
from .keepout import KeepOut, keep_outs_of_zones

PERIOD = 0.002  # s


@dataclass
class ZoneResult:
    """One zone over the cycle: its entries (robot, body, start s, end s) and the largest speed inside (m/s)."""

    zone: str
    rule: str  # reduced_speed | monitored | forbidden
    limit: float | None  # m/s (reduced_speed)
    entries: list = field(default_factory=list)  # (robot, body, start s, end s)
    max_speed: float = 0.0  # m/s while inside
    max_at: tuple | None = None  # (robot, t s)
    fast_moves: dict = field(default_factory=dict)  # robot -> {move key: worst speed m/s}
    shapes_checked: bool = True  # forbidden: the bodies' shapes were checked too (the collision check ran)

    @property
    def verdict(self) -> str:
        """reduced_speed: pass or fail; forbidden: fail on any entry, "not measured" when only the TCP was
        checked (no collision check); monitored: info."""
        if self.rule == "reduced_speed":
            return "fail" if self.max_speed > self.limit * (1 + 1e-6) else "pass"
        if self.rule == "forbidden":
            return "fail" if self.entries else "pass" if self.shapes_checked else "not measured"
        return "info"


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
    rbs = {n: robot_bodies(cell, cell.robot(n)) for n in tracks}
    for z in zones:
        zr = ZoneResult(z.name, z.rule, z.speed if z.rule == "reduced_speed" else None)
        ko: KeepOut = shapes[z.name]
        for name, tr in tracks.items():
            if z.robots and name not in z.robots:
                continue
            times, inside_any, bodies_in = [], [], []
            for seg in tr.segments:
                key = getattr(seg.move, "key", None)
                ident = ((key, getattr(seg.move, "slowed_for_zone", 1.0)) if key is not None else id(seg.move))
                mk = (z.name, name, ident, round(seg.end - seg.start, 9))
                if mk not in memo:
                    memo[mk] = _move_in_zone(z, ko, rbs[name], seg.move, seg.end - seg.start)
                rel, inside, v, who = memo[mk]
                if len(rel) == 0:
                    continue
                ts = seg.start + rel
                if inside.any():
                    vin = np.where(inside, v, 0.0)
                    k = int(np.argmax(vin))
                    if vin[k] > zr.max_speed:
                        zr.max_speed, zr.max_at = float(vin[k]), (name, float(ts[k]))
                    if z.rule == "reduced_speed" and vin[k] > z.speed * (1 + 1e-6) and key is not None:
                        worst = zr.fast_moves.setdefault(name, {})
                        worst[key] = max(worst.get(key, 0.0), float(vin[k]))
                times.append(ts)
                inside_any.append(inside)
                bodies_in.append(who)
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


REFINE_MIN = 1e-6  # s: a gap between samples no bound decides below this is counted as an entry


def _groups(z, rb):
    """(name, link or None for the TCP, margin m, [C1] coefficients (n,)) of what zone ``z`` watches."""
    if z.applies_to == "tcp" or z.rule == "forbidden":
        return [("TCP", None, 0.0, rb.tcp_coefficients())]
    return [(b.name, b.link, b.radius, rb.coefficients(b)) for b in rb.bodies]


def _watch(z, ko, rb, q, qd):
    """At joints ``q`` (m, n) moving at ``qd``: per watched group its distance to the zone (m, less its margin),
    and (inside?, speed m/s, who) of the zone over all groups."""
    kin = rb.kin
    groups = _groups(z, rb)
    m = len(q)
    if groups[0][1] is None:
        p = kin.tcp(q)[:, :3, 3]
        d = ko.distance(p)
        inside = d <= 0.0
        v = np.linalg.norm(np.einsum("nij,nj->ni", kin.jacobian(q)[:, :3, :], qd), axis=1)
        return [d], inside, v, np.where(inside, "TCP", "").astype(object)
    P = rb.frames(q)
    qdm = np.abs(np.stack([joint_variation_to_moving(kin.chain, x) for x in np.abs(qd)]))
    inside, v, who, ds = np.zeros(m, bool), np.zeros(m), np.full(m, "", dtype=object), []
    for name, link, margin, c in groups:
        d = np.maximum(ko.distance(P[:, link, :3, 3]) - margin, 0.0)
        ds.append(d)
        hit = d <= 0.0
        if hit.any():
            vb = qdm @ c
            v = np.where(hit & (vb > v), vb, v)
            who = np.where(hit & (who == ""), name, who)
            inside |= hit
    return ds, inside, v, who


def _move_in_zone(z, ko: KeepOut, rb, move, duration: float):
    """(sample times from the move's start, inside?, speed m/s, which body) of one move against zone ``z``:
    every :data:`PERIOD` and at its end, and wherever the samples do not prove the gap between them free.

    [C1]/[C2] for zones: over [t_i, t_{i+1}] a watched point moves at most L = Σ_j c_j V_j (its coefficients
    over the joints' variation bound), so with distances d_i, d_{i+1} to the zone it cannot have entered
    in between when d_i + d_{i+1} > L. A gap that fails this is bisected (exact distances at the midpoints)
    until the bound decides it, a midpoint is inside (an entry found) or it is shorter than
    :data:`REFINE_MIN` (counted as an entry: undecided is never free). docs/collision.md states the proof."""
    from ..kinematics.links import joint_variation_to_moving as moving

    rel = np.arange(0.0, duration + 1e-12, PERIOD)
    if len(rel) == 0:
        return rel, np.zeros(0, bool), np.zeros(0), np.zeros(0, dtype=object)
    if duration - rel[-1] > 1e-9:
        rel = np.append(rel, duration)
    q, qd = move.at(rel)
    ds, inside, v, who = _watch(z, ko, rb, q, qd)
    chain = rb.kin.chain
    V = move.sample_variations(rel, q)
    Vm = V @ np.abs(chain.coupling).T if chain.coupling is not None else V
    extra: dict = {}  # time -> forced (an undecided gap counted as an entry)
    for g, ((name, _, _, c), d) in enumerate(zip(_groups(z, rb), ds)):
        L = Vm @ c
        open_ = (d[:-1] > 0) & (d[1:] > 0) & (d[:-1] + d[1:] <= L)
        stack = [(rel[i], rel[i + 1], d[i], d[i + 1]) for i in np.flatnonzero(open_)]
        while stack:
            a, b, da, db = stack.pop()
            if da + db > float(c @ moving(chain, move.variation(a, b))):
                continue  # proven: no entry in (a, b)
            t = 0.5 * (a + b)
            if b - a < REFINE_MIN:
                extra[t] = name
                continue
            qm, qdm = move.at(np.array([t]))
            dm = _watch(z, ko, rb, qm, qdm)[0][g][0]
            if dm <= 0.0:
                extra.setdefault(t, None)  # an entry between the samples: found
                continue
            stack += [(a, t, da, dm), (t, b, dm, db)]
    if extra:
        te = np.array(sorted(extra))
        qe, qde = move.at(te)
        _, ie, ve, we = _watch(z, ko, rb, qe, qde)
        for k, t in enumerate(te):
            if extra[t] is not None and not ie[k]:  # undecided: counted as inside
                ie[k], we[k] = True, f"{extra[t]} (undecided)"
        rel = np.concatenate([rel, te])
        inside, v, who = np.concatenate([inside, ie]), np.concatenate([v, ve]), np.concatenate([who, we])
        order = np.argsort(rel, kind="stable")
        rel, inside, v, who = rel[order], inside[order], v[order], who[order]
    return rel, inside, v, who
