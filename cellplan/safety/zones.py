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

    @property
    def verdict(self) -> str:
        """reduced_speed: pass or fail; forbidden: fail on any entry; monitored: info."""
        if self.rule == "reduced_speed":
            return "fail" if self.max_speed > self.limit * (1 + 1e-6) else "pass"
        if self.rule == "forbidden":
            return "fail" if self.entries else "pass"
        return "info"


def _inside_runs(t, inside):
    """(start, end) of the runs of True in ``inside`` over sample times ``t``."""
    out = []
    k = 0
    n = len(t)
    while k < n:
        if inside[k]:
            j = k
            while j + 1 < n and inside[j + 1]:
                j += 1
            out.append((float(t[k]), float(t[j])))
            k = j + 1
        else:
            k += 1
    return out


def zone_report(cell: S.Cell, res, tracks: dict, memo: dict | None = None) -> list[ZoneResult]:
    """Reduced-speed and monitored zones of ``cell`` over the simulated cycle ``res`` (tracks: sim.track).

    ``memo``: a dict kept across calls of one cell run: a move met before (the same move in another unit, or
    in another slow-down round at the same speed) is not sampled again."""
    zones = [z for z in cell.safety.zones if z.rule in ("reduced_speed", "monitored")]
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


def _move_in_zone(z, ko: KeepOut, rb, move, duration: float):
    """(sample times from the move's start, inside?, speed m/s, which body) of one move against zone ``z``,
    every :data:`PERIOD`."""
    rel = np.arange(0.0, duration + 1e-12, PERIOD)
    if len(rel) == 0:
        return rel, np.zeros(0, bool), np.zeros(0), np.zeros(0, dtype=object)
    kin = rb.kin
    q, qd = move.at(rel)
    if z.applies_to == "tcp":
        p = kin.tcp(q)[:, :3, 3]
        inside = ko.contains(p)
        v = np.linalg.norm(np.einsum("nij,nj->ni", kin.jacobian(q)[:, :3, :], qd), axis=1)
        who = np.where(inside, "TCP", "").astype(object)
        return rel, inside, v, who
    P = rb.frames(q)
    qdm = np.abs(np.stack([joint_variation_to_moving(kin.chain, x) for x in np.abs(qd)]))
    inside = np.zeros(len(rel), bool)
    v = np.zeros(len(rel))
    who = np.full(len(rel), "", dtype=object)
    for b in rb.bodies:
        c = P[:, b.link, :3, 3]
        hit = ko.contains(c, margin=b.radius)
        if hit.any():
            vb = qdm @ rb.coefficients(b)
            v = np.where(hit & (vb > v), vb, v)
            who = np.where(hit & (who == ""), b.name, who)
            inside |= hit
    return rel, inside, v, who
