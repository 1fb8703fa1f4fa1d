"""Safety of a simulated cycle: collisions and forbidden zones (certified), reduced-speed zones (with the
slow-down they force), monitored zones, ISO 13855 distances against the swept volume, ISO/TS 15066
separation distances and the cycle time of each presence scenario (docs/collision.md)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model import schema as S
from ..sim.program import Finding
from ..sim.simulate import simulate
from ..sim.track import robot_tracks
from .checks import protected_robots
from .cycle import CollisionReport, certify_cycle
from .iso13855 import iso13855_device_distance, separation_distance
from .zones import PERIOD, zone_report

SLOW_ROUNDS = 4


@dataclass(frozen=True)
class DeviceDistance:
    """ISO 13855 for one light curtain or mat: the distance it needs (m) and the one the cycle leaves it (m)."""

    device: str
    kind: str  # curtain | multi_beam | single_beam | parallel | mat
    robot: str | None
    body: str | None
    required: float  # m: ISO 13855 S
    actual: float | None  # m: nearest approach over the cycle (proven), less the stopping distance
    T: float  # s: response + stopping time

    @property
    def verdict(self) -> str:
        """pass, fail, or not measured (no collision check)."""
        if self.actual is None:
            return "not measured"
        return "pass" if self.actual >= self.required - 1e-9 else "fail"


@dataclass
class SafetyReport:
    """Everything :func:`analyse` found about the safety of a simulated cycle."""

    collision: CollisionReport
    zones: list = field(default_factory=list)  # safety.zones.ZoneResult
    distances: list = field(default_factory=list)  # DeviceDistance
    scenarios: list = field(default_factory=list)  # (name, cycle time s or None, lost s per occurrence)
    separation: list = field(default_factory=list)  # (zone, robot, max S_p m, time s, samples [(t, S_p)])
    slowed: dict = field(default_factory=dict)  # robot -> {move key: factor}
    findings: list = field(default_factory=list)  # sim.program.Finding
    swept: dict = field(default_factory=dict)  # robot -> (N, 3) TCP positions every 20 ms, m (the layout figure)


def analyse(cell: S.Cell, units=None, profile: str = "trapezoid", mode: str = "certified", sample: float = 0.01,
            progress=None, series: int = 0):
    """Simulate ``cell`` and check its safety. Returns (SimResult, SafetyReport).

    ``series``: sample the distance of that many closest pairs over the cycle (the clearance figure).
    Reduced-speed zones slow the moves that were too fast inside them (by the ratio of the
    limit to the speed reached, up to four rounds), so the cycle time includes the slow-down.
    """
    progress = progress or (lambda f, t: None)
    slow: dict = {}
    res = simulate(cell, units, profile, None, slow)
    zones = []
    for _ in range(SLOW_ROUNDS):
        zones = zone_report(cell, res, robot_tracks(res))
        changed = False
        for z in zones:
            for robot, moves in z.fast_moves.items():
                for key, v in moves.items():
                    f = slow.setdefault(robot, {}).get(key, 1.0) * min(z.limit / v * 0.995, 1.0)
                    slow[robot][key] = f
                    changed = True
        if not changed:
            break
        res = simulate(cell, units, profile, None, slow)
    progress(0.3, "collision check")
    col = certify_cycle(cell, res, mode, sample, series)
    rep = SafetyReport(col, zones, slowed=slow)
    rep.distances = _distances(cell, col)
    progress(0.8, "presence scenarios")
    rep.scenarios = [_scenario(cell, sc, res, units, profile, slow) for sc in cell.scenarios]
    rep.separation = _separation(cell, res)
    rep.findings = _findings(cell, rep, res)
    from ..sim.simulate import sample_trajectories

    for t, robot, q, p in sample_trajectories(res, 0.02):
        rep.swept.setdefault(robot, []).append(p)
    rep.swept = {k: np.asarray(v) for k, v in rep.swept.items()}
    progress(1.0, "done")
    return res, rep


def _distances(cell: S.Cell, col: CollisionReport) -> list:
    out = []
    ed, Z = cell.safety.iso13855_edition, cell.safety.supplementary_distance
    for dev in list(cell.safety.light_curtains) + list(cell.safety.floor_mats):
        if dev.protects is None:
            continue
        if col.mode == "off":
            got = None
        elif isinstance(dev, S.FloorMat):  # the outer edge: the edge farthest from what the robot reaches
            edges = [v for k, v in col.device_distance.items() if k.split("#")[0] == dev.name]
            got = max(edges, key=lambda e: e[0]) if edges else None
        else:
            got = col.distance_to(dev.name)
        guarded = protected_robots(cell, dev)  # found the same way in every mode: T does not depend on --collision
        stop_t = max((r.stopping.time or 0.0 for r in guarded), default=0.0)
        stop_d = max((r.stopping.distance or 0.0 for r in guarded), default=0.0)
        T = dev.response_time + stop_t
        if isinstance(dev, S.FloorMat):
            kind, req = "mat", iso13855_device_distance("mat", T, edition=ed, Z=Z)
        else:
            kind = dev.kind
            req = iso13855_device_distance(kind, T, dev.resolution, dev.bottom, dev.approach_speed, ed, Z)
        actual = None if got is None else max(got[0] - stop_d, 0.0)
        robot = got[2] if got else (guarded[0].name if len(guarded) == 1 else None)
        out.append(DeviceDistance(dev.name, kind, robot, got[1] if got else None, req, actual, T))
    return out


def _scenario(cell: S.Cell, sc, res, units, profile, slow):
    """(name, cycle time, seconds lost per occurrence): the protected robots stop (or slow down) once every
    `every` units for the interruption, their stopping time and the restart delay."""
    dev = next((d for d in list(cell.safety.light_curtains) + list(cell.safety.floor_mats) if d.name == sc.device),
               None)
    names = list(sc.robots) or ([dev.protects] if dev is not None and dev.protects in {r.name for r in cell.robots}
                                else [r.name for r in cell.robots])
    n = min(max(units or cell.cycle.units or 20, 3 * sc.every + 1), 50)
    pauses = {}
    lost = {}
    for name in names:
        r = cell.robot(name)
        if sc.response == "protective_stop":
            secs = sc.duration + (r.stopping.time or 0.0) + sc.restart_delay
        else:
            secs = sc.duration * (1.0 - sc.speed) + sc.restart_delay
        lost[name] = secs
        pauses[name] = {u: (secs, f"{sc.name}: {sc.response.replace('_', ' ')}") for u in range(0, n, sc.every)}
    r2 = simulate(cell, n, profile, None, slow, pauses)
    ends = [e for _, _, e in r2.unit_times]
    m = (len(ends) - 1) // sc.every * sc.every
    ct = (ends[-1] - ends[-1 - m]) / m if m > 0 else None
    return sc.name, ct, max(lost.values(), default=0.0)


def _separation(cell: S.Cell, res) -> list:
    """ISO/TS 15066 [S2] per collaborative zone and robot: S_p along the cycle from the TCP speed."""
    out = []
    tracks = None
    for z in cell.safety.zones:
        if not z.collaborative:
            continue
        if tracks is None:
            tracks = robot_tracks(res)
        for name, tr in tracks.items():
            if z.robots and name not in z.robots:
                continue
            r = cell.robot(name)
            from ..kinematics.robot import robot_kinematics

            kin = robot_kinematics(r, cell)
            T_s = r.stopping.time or 0.0
            S_s = r.stopping.distance or 0.0
            samples = []
            for seg in tr.segments:
                ts = np.arange(seg.start, seg.end + 1e-12, PERIOD * 5)
                if not len(ts):
                    continue
                q, qd = seg.move.at(ts - seg.start)
                v = np.linalg.norm(np.einsum("nij,nj->ni", kin.jacobian(q)[:, :3, :], qd), axis=1)
                samples += [(float(t), separation_distance(float(x), r.stopping.reaction, T_s, S_s, 0.0,
                                                           cell.safety.sensor_uncertainty,
                                                           cell.safety.robot_uncertainty)) for t, x in zip(ts, v)]
            if not samples:
                samples = [(0.0, separation_distance(0.0, r.stopping.reaction, T_s, S_s, 0.0,
                                                     cell.safety.sensor_uncertainty, cell.safety.robot_uncertainty))]
            t_max, s_max = max(samples, key=lambda x: x[1])
            out.append((z.name, name, s_max, t_max, samples))
    return out


def _at_step(res, robot: str, t: float | None) -> dict:
    """task and step of the robot's timeline entry that runs at ``t`` (the move that made a contact), as the
    keyword arguments of a Finding; the moving body's robot is the lane."""
    if res is None or t is None:
        return {}
    best = None
    for e in res.entries:
        if e.lane == robot and e.kind != "wait" and e.start - 1e-9 <= t <= e.end + 1e-9:
            if best is None or (e.end - e.start) > 0 and (best.end - best.start) == 0:
                best = e
    if best is None:
        return {}
    return {"task": best.task if best.task != "program" else None, "step": best.step}


def _findings(cell: S.Cell, rep: SafetyReport, res=None) -> list:
    out = []
    col = rep.collision
    for c in col.collisions:
        how = "" if c.certified else " (could not be decided: counted as a contact)"
        robot = c.a.split("/")[0]
        out.append(Finding("error", "CP310", f"{c.a} touches {c.b} at {c.time:.3f} s{how}", robot=robot,
                           element=("obstacle", c.b), **_at_step(res, robot, c.time)))
    for what, why in col.skipped:
        robot = what.split("/")[0] if "/" in what else None
        out.append(Finding("warning", "CP316", f"{what}: collision geometry skipped: {why}", None, robot,
                           None if robot else ("obstacle", what)))
    skipped = {w for w, _ in col.skipped}
    grouped: dict = {}  # one finding per robot and reason: never a certified PASS over a body the proof skips
    for what, why in col.unenclosed:
        if what not in skipped:
            grouped.setdefault((what.split("/")[0], why), []).append(what)
    for (robot, why), bodies in grouped.items():
        body = bodies[0].partition("/")[2]
        out.append(Finding("warning", "CP316", f"{', '.join(bodies)}: {why}; the certification does not cover "
                           f"{'it' if len(bodies) == 1 else 'them'}", None, robot,
                           ("gripper", body) if len(bodies) == 1 and _is_gripper(cell, body) else None))
    for c in col.zone_entries:
        robot = c.a.split("/")[0]
        out.append(Finding("error", "CP311", f"{c.a} enters the forbidden zone `{c.b}` at {c.time:.3f} s",
                           robot=robot, element=("zone", c.b), **_at_step(res, robot, c.time)))
    for c in col.below_clearance:
        out.append(Finding("warning", "CP312", f"{c.a} and {c.b} come within {c.min_distance * 1e3:.1f} mm "
                           f"(at {c.time:.3f} s); `collision.clearance` asks for "
                           f"{col.clearance_required * 1e3:.0f} mm", robot=c.a.split("/")[0],
                           element=("obstacle", c.b), **_at_step(res, c.a.split("/")[0], c.time)))
    for z in rep.zones:
        if z.rule == "reduced_speed" and z.verdict == "fail":
            out.append(Finding("error", "CP313", f"zone `{z.zone}`: {z.max_speed * 1e3:.0f} mm/s inside, the limit "
                               f"is {z.limit * 1e3:.0f} mm/s (after slowing down)", None, None, ("zone", z.zone)))
    for robot, moves in rep.slowed.items():
        worst = min(moves.values())
        out.append(Finding("info", "CP314", f"{len(moves)} move(s) of {robot} slowed down for reduced-speed zones "
                           f"(to {worst * 100:.0f} % at most)", None, robot))
    for d in rep.distances:
        if d.verdict == "fail":
            out.append(Finding("error", "CP315", f"`{d.device}` is {d.actual * 1e3:.0f} mm from the nearest point "
                               f"{d.body} reaches (less its stopping distance); ISO 13855 ({d.kind}) needs "
                               f"{d.required * 1e3:.0f} mm (T = {d.T * 1e3:.0f} ms)", None, d.robot,
                               ("device", d.device)))
    return out


def _is_gripper(cell: S.Cell, name: str) -> bool:
    return any(g.name == name for g in cell.grippers)
