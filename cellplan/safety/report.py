"""Safety of a simulated cycle: collisions and forbidden zones (certified), reduced-speed zones (with the
slow-down they force), monitored zones, ISO 13855 distances against the swept volume, ISO/TS 15066
separation distances and the cycle time of each presence scenario (docs/collision.md)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..model import schema as S
from ..sim.plan import Pause
from ..errors import Finding, Severity
from ..sim.track import robot_tracks
from ..collision.devices import protected_robots
from ..collision.cycle import CollisionReport, certify_cycle
from ..collision.ids import BodyId
from .iso13855 import APPROACHES, required, separation_distance
from .iso13857 import fence_findings
from .zones import MAX_ENTRY_EVALUATIONS, PERIOD, ZoneResult


@dataclass(frozen=True)
class DeviceDistance:
    """ISO 13855 for one device's figure (its plane or outline; an area scanner's field set is SCANNER@SET): the
    distance it needs (m) and the one the cycle leaves it (m)."""

    device: str
    kind: str  # its approach row: a key of safety.iso13855.APPROACHES
    robot: str | None
    body: BodyId | None  # the robot's body nearest the figure
    required: float  # m: ISO 13855 S
    actual: float | None  # m: nearest approach over the cycle (proven), less the stopping distance
    T: float  # s: response + stopping time
    response_time: float = 0.0  # s: the device's
    stopping_time: float = 0.0  # s: the protected robots' (the largest)
    stopping_distance: float = 0.0  # m: the protected robots' (taken off the nearest approach)
    K: float = 0.0  # m/s: approach speed the standard chose
    C: float = 0.0  # m: intrusion distance C (2010) or D_DS (2024)
    floor: float | None = None  # m: the minimum S was raised to, if any
    edition: str = "2010"
    Z: float = 0.0  # m: supplementary distance (2024 edition)
    resolution: float | None = None  # m: curtain detection capability d
    locking: bool = False  # an interlocked guard with guard locking: a shorter distance is allowed

    @property
    def verdict(self) -> str:
        """pass, fail, or not measured (no collision check); a locked guard closer than S passes (it stays locked
        until the hazard has stopped: ISO 13855's distance applies to a guard without locking)."""
        if self.actual is None:
            return "not measured"
        return "pass" if self.actual >= self.required - 1e-9 or self.locking else "fail"


@dataclass(frozen=True)
class ScenarioTime:
    """A presence scenario's cycle time (s; None when too few units finished) and the seconds it costs the
    protected robots per occurrence."""

    name: str
    cycle_time: float | None
    lost: float


@dataclass(frozen=True)
class Separation:
    """ISO/TS 15066 [S2] separation distance S_p of one robot in one collaborative zone: its largest value (m),
    when (s), and the samples (t s, S_p m) along the cycle."""

    zone: str
    robot: str
    max_distance: float
    time: float
    samples: tuple[tuple[float, float], ...]


@dataclass
class SafetyReport:
    """Everything the safety checks found about a simulated cycle (cellplan.run assembles it)."""

    collision: CollisionReport
    zones: list[ZoneResult] = field(default_factory=list)
    distances: list[DeviceDistance] = field(default_factory=list)
    scenarios: list[ScenarioTime] = field(default_factory=list)
    separation: list[Separation] = field(default_factory=list)
    slowed: dict[str, dict[tuple, float]] = field(default_factory=dict)  # robot -> {move key: factor}
    findings: list[Finding] = field(default_factory=list)
    swept: dict[str, np.ndarray] = field(default_factory=dict)  # robot -> (N, 3) TCP every 20 ms, m (layout figure)


def slow_downs(zones: list[ZoneResult]) -> dict:
    """The re-timing each move too fast inside a reduced-speed zone needs (method.md §16): robot → {move key:
    sim.retime.SpeedCap}, the rate at which the watched point keeps the limit (less 0.5 %) wherever it was inside;
    empty when every zone is kept. The move keeps its path and its speed outside the zone."""
    from ..sim.retime import SpeedCap

    out: dict = {}
    for z in zones:
        for robot, moves in z.caps.items():
            for key, pts in moves.items():
                cap = SpeedCap.of(np.concatenate([a for a, _ in pts]), np.concatenate([b for _, b in pts]))
                mine = out.setdefault(robot, {})
                mine[key] = cap.merged(mine.get(key))
    return out


def assess(cell: S.Cell, res, zones: list[ZoneResult], mode: str = "certified", sample: float = 0.01,
           series: int = 0, slowed: dict | None = None,
           scenarios: list[ScenarioTime] | None = None, progress=None) -> SafetyReport:
    """The safety of the simulated cycle ``res`` whose reduced-speed and monitored ``zones`` are known: the
    certified collision and forbidden-zone check (``mode``), ISO 13855 distances, ISO/TS 15066 separation,
    the findings, and the swept TCP paths.

    ``series``: sample the distance of that many closest pairs over the cycle (the clearance figure).
    ``slowed``: the slow-downs the zones forced (robot → {move key: factor}); ``scenarios``: the presence
    scenarios' cycle times (both computed by the cell run, cellplan.run). ``progress``: callable(fraction) told
    how far the collision check is.
    """
    col = certify_cycle(cell, res, mode, sample, series, progress)
    zones = [replace(z, entries=list(z.entries)) for z in zones]
    for z in zones:  # a forbidden zone: the TCP's entries (zones) and the bodies' (the collision check) in one
        if z.rule == "forbidden":
            z.shapes_checked = mode != "off"
            z.entries += [(c.a.owner, c.a, c.time, c.time) for c in col.zone_entries if c.b.owner == z.zone]
            z.entries.sort(key=lambda e: (e[2], e[0]))
    rep = SafetyReport(col, zones, slowed=dict(slowed or {}), scenarios=list(scenarios or []))
    rep.distances = _distances(cell, col)
    rep.separation = _separation(cell, res)
    rep.swept = swept_paths(res)
    rep.findings = _findings(cell, rep, res) + fence_findings(cell, rep.swept)  # ISO 13857: the fences' height
    return rep


def swept_paths(res, period: float = 0.02) -> dict[str, np.ndarray]:
    """Robot → (N, 3) TCP positions (m) every ``period`` s along each distinct move of the cycle and at its end
    (the swept path of the layout figure; a move repeated in every unit is sampled once)."""
    out = {}
    for name, steps in res.programs.items():
        kin = res.builders[name].kin
        seen, pts = set(), []
        for st in steps:
            mv = st.move
            if mv is None or id(mv) in seen:
                continue
            seen.add(id(mv))
            t = np.append(np.arange(0.0, mv.duration, period), mv.duration) if mv.duration > 0 else np.zeros(1)
            q, _ = mv.at(t)
            pts.append(kin.tcp(q)[:, :3, 3])
        if pts:
            out[name] = np.concatenate(pts)
    return out


def scenario_pauses(cell: S.Cell, sc, units: int | None) -> tuple[int, dict[str, dict[int, Pause]], float]:
    """(units to run, robot → {unit: Pause}, seconds lost per occurrence) of presence scenario ``sc``: the
    protected robots stop (or slow down) once every `every` units for the interruption, their stopping time and
    the restart delay."""
    dev = cell.safety.device(sc.device)  # a gate's scenario: none (every robot, unless it names them)
    names = list(sc.robots) or ([dev.protects] if dev is not None and dev.protects in {r.name for r in cell.robots}
                                else [r.name for r in cell.robots])
    n = min(max(units or cell.cycle.units or 20, 3 * sc.every + 1), 50)
    pauses, lost = {}, {}
    for name in names:
        r = cell.robot(name)
        if sc.response == "protective_stop":
            secs = sc.duration + (r.stopping.time or 0.0) + sc.restart_delay
        else:
            secs = sc.duration * (1.0 - sc.speed) + sc.restart_delay
        lost[name] = secs
        why = f"{sc.name}: {sc.response.replace('_', ' ')}"
        pauses[name] = {u: Pause(secs, why) for u in range(0, n, sc.every)}
    return n, pauses, max(lost.values(), default=0.0)


def scenario_time(sc, res, lost: float) -> ScenarioTime:
    """The scenario's cycle time from its simulation ``res``: the mean interval over whole periods of `every`."""
    ends = [e for _, _, e in res.unit_times]
    m = (len(ends) - 1) // sc.every * sc.every
    ct = (ends[-1] - ends[-1 - m]) / m if m > 0 else None
    return ScenarioTime(sc.name, ct, lost)


def _distances(cell: S.Cell, col: CollisionReport) -> list[DeviceDistance]:
    """ISO 13855 per figure of every device that protects something (schema.Device: a device's figures are its
    plane or outline, an area scanner's one per field set), S by its approach row (safety.iso13855.required)."""
    out = []
    ed, Z = cell.safety.iso13855_edition, cell.safety.supplementary_distance
    for dev in cell.safety.devices:
        if dev.protects is None:
            continue
        guarded = protected_robots(cell, dev)  # found the same way in every mode: T does not depend on --collision
        stop_t = max((r.stopping.time or 0.0 for r in guarded), default=0.0)
        stop_d = max((r.stopping.distance or 0.0 for r in guarded), default=0.0)
        T = dev.response_time + stop_t
        a = dev.approach()
        req = required(a, T, ed, Z)
        for figure, _ in dev.outlines():
            if col.mode == "off":
                got = None
            elif dev.measured_from == "outline":  # the outer edge: the edge farthest from what the robot reaches
                edges = [v for k, v in col.device_distance.items() if k.figure == figure]
                got = max(edges, key=lambda e: e[0]) if edges else None
            else:
                got = col.distance_to(figure)
            actual = None if got is None else max(got[0] - stop_d, 0.0)
            robot = got[2] if got else (guarded[0].name if len(guarded) == 1 else None)
            out.append(DeviceDistance(figure, a.row, robot, got[1] if got else None, req.S, actual, T,
                                      dev.response_time, stop_t, stop_d, req.K, req.C, req.floor, ed,
                                      Z if ed == "2024" else 0.0, a.d, dev.locking))
    return out


def _separation(cell: S.Cell, res) -> list[Separation]:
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
            out.append(Separation(z.name, name, s_max, t_max, tuple(samples)))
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
        robot = c.a.owner  # the moving body's robot
        part = f" ({c.piece})" if getattr(c, "piece", "") else ""  # a mesh's piece or hull (collision.meshpieces)
        where = f" on a corner path a controller may take in {c.corner} ([C7])" if getattr(c, "corner", "") else ""
        out.append(Finding(Severity.ERROR, "CP310", f"{c.a} touches {c.b}{part} at {c.time:.3f} s{where}{how}",
                           robot=robot, element=("obstacle", str(c.b)), **_at_step(res, robot, c.time)))
    for what, why in col.skipped:
        robot = what.robot
        out.append(Finding(Severity.WARNING, "CP316", f"{what}: collision geometry skipped: {why}", robot=robot,
                           element=None if robot else ("obstacle", str(what))))
    skipped = {w for w, _ in col.skipped}
    grouped: dict = {}  # one finding per robot and reason: never a certified PASS over a body the proof skips
    for what, why in col.unenclosed:
        if what not in skipped:
            grouped.setdefault((what.owner, why), []).append(what)  # a robot's bodies and corners
    for (robot, why), bodies in grouped.items():
        body = bodies[0].part
        names = ", ".join(map(str, bodies))
        task, on = getattr(col, "unfollowed", {}).get((bodies[0], why), (None, None))
        at = {"task": task, "step": "release"} if task not in (None, "program") else {}  # the put, not the robot
        element = ("gripper", body) if len(bodies) == 1 and _is_gripper(cell, body) else \
            ("obstacle", on) if on else None
        out.append(Finding(Severity.WARNING, "CP316", f"{names}: {why}; the certification does not cover "
                           f"{'it' if len(bodies) == 1 else 'them'}", robot=robot, element=element, **at))
    for what, why in getattr(col, "figures_except", []):  # a device's figure that misses a corner's paths
        robot, corner = what.owner, what.part
        out.append(Finding(Severity.INFO, "CP319", f"{corner} of {robot}: {why}", robot=robot))
    for c in col.zone_entries:
        robot = c.a.owner
        out.append(Finding(Severity.ERROR, "CP311", f"{c.a} enters the forbidden zone `{c.b}` at {c.time:.3f} s",
                           robot=robot, element=("zone", c.b.owner), **_at_step(res, robot, c.time)))
    bodies_in = {(c.a.owner, c.b.owner) for c in col.zone_entries}
    for z in rep.zones:  # the TCP point (beyond the gripper's shapes), when no body of that robot entered
        if z.rule != "forbidden":
            continue
        first: dict = {}
        for robot, body, t0, _ in z.entries:  # the TCP's entries (safety.zones) are text, a body's a BodyId
            if isinstance(body, str) and body.startswith(("TCP", "tool line")) and (robot, z.zone) not in bodies_in and robot not in first:
                first[robot] = (t0, body)
        for robot, (t0, body) in first.items():
            how = " (could not be decided: counted as an entry)" if "undecided" in body else ""
            what = "the TCP" if body.startswith("TCP") else "the tool line (flange to TCP, a gripper without shapes)"
            out.append(Finding(Severity.ERROR, "CP311", f"{what} of {robot} enters the forbidden zone `{z.zone}` at "
                               f"{t0:.3f} s{how}", robot=robot, element=("zone", z.zone), **_at_step(res, robot, t0)))
    for c in col.below_clearance:
        out.append(Finding(Severity.WARNING, "CP312", f"{c.a} and {c.b} come within {c.min_distance * 1e3:.1f} mm "
                           f"(at {c.time:.3f} s); `collision.clearance` asks for "
                           f"{col.clearance_required * 1e3:.0f} mm", robot=c.a.owner,
                           element=("obstacle", str(c.b)), **_at_step(res, c.a.owner, c.time)))
    for z in rep.zones:
        if z.rule == "reduced_speed" and z.verdict == "fail":
            assert z.limit is not None  # a reduced-speed zone's result holds its limit (zones.zone_report)
            out.append(Finding(Severity.ERROR, "CP313", f"zone `{z.zone}`: {z.max_speed * 1e3:.0f} mm/s inside, the limit "
                               f"is {z.limit * 1e3:.0f} mm/s (after slowing down)", element=("zone", z.zone)))
        if z.rule == "interference" and z.overlaps:
            (ra, a0, a1), (rb, b0, b1) = z.overlaps[0]
            out.append(Finding(Severity.ERROR, "CP317", f"interference zone `{z.zone}`: {ra} ({a0:.3f}-{a1:.3f} s) and {rb} "
                               f"({b0:.3f}-{b1:.3f} s) are inside at once", robot=rb, element=("zone", z.zone),
                               **_at_step(res, rb, b0)))
    for z in rep.zones:  # the entry check's own limit (safety.zones.MAX_ENTRY_EVALUATIONS; #36 H2)
        for robot, moves in getattr(z, "limited", {}).items():
            t0 = moves[0][0]
            out.append(Finding(Severity.WARNING, "CP318", f"zone `{z.zone}`: the entry check stopped by its own limit "
                               f"({MAX_ENTRY_EVALUATIONS:,} exact evaluations between the samples of a move) on "
                               f"{len(moves)} move(s) of {robot}, the first at {t0:.3f} s: "
                               f"{sum(n for _, n in moves):,} gaps it did not decide count as inside (a path that "
                               "grazes the zone: move the zone or the path off it)", robot=robot,
                               element=("zone", z.zone), **_at_step(res, robot, t0)))
    for robot, moves in rep.slowed.items():
        worst = min(moves.values())
        out.append(Finding(Severity.INFO, "CP314", f"{len(moves)} move(s) of {robot} slowed down for reduced-speed zones "
                           f"(to {worst * 100:.0f} % at most)", robot=robot))
    for d in rep.distances:
        if d.verdict == "fail":
            assert d.actual is not None  # measured: an unmeasured distance is "not measured" (DeviceDistance.verdict)
            lock = APPROACHES[d.kind].remedy
            out.append(Finding(Severity.ERROR, "CP315", f"`{d.device}` is {d.actual * 1e3:.0f} mm from the nearest point "
                               f"{d.body} reaches (less its stopping distance); ISO 13855 ({d.kind}) needs "
                               f"{d.required * 1e3:.0f} mm (T = {d.T * 1e3:.0f} ms){lock}", robot=d.robot,
                               element=("device", d.device.split("@")[0])))
    return out


def _is_gripper(cell: S.Cell, name: str) -> bool:
    return any(g.name == name for g in cell.grippers)
