"""The multi-robot timeline: a deterministic discrete-event schedule of the robots' programs and the equipment.

Stations decide when a step may start:
* a conveyor stop presents part u at ``travel + u·interval`` (travel = the stop's distance
  along the path / speed; interval = spacing / speed, or `interval`; without either a part
  is always waiting);
* a feeder with a `rate` presents part k at k / rate; one with a `capacity` and a
  `reload_time` is refilled (as a source) or exchanged (as a place: a full pallet) after
  every `capacity` parts, the reload starting when the last part is done;
* a rotating table indexes once every robot working on it has finished the current
  position (`index_time`); a part placed on it at one position is picked where the table
  brings it, so many indexes later;
* a machine (a feeder of kind `machine`) processes each part put into it: its door closes,
  it loads, runs its process, unloads and opens its door (each that it has), the process also
  waiting for its `start_on` signal; a pick from it waits for that end, a put into it for a
  free place (the part `capacity` units before taken out); it sets its `done` signal at the
  end of the process (method.md §15); a conveyor stop with a `signal` sets it as each part arrives;
* `after`: a task waits until the named tasks of the same unit are done.
A robot waits at the approach point for its station. The schedule is computed by a
fixed-point iteration: every step starts as early as its robot and its gate allow.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from .. import transforms as tf
from ..model import frames as F
from ..model import schema as S
from ..model.steps import program_instructions
from .program import Step, StepKind

EntryKind = Literal[StepKind, "wait", "index", "reload", "process", "machine"]  # a robot's step or wait, equipment's


EQUIPMENT_KINDS = ("index", "reload", "process", "machine")  # entries on an equipment lane


@dataclass(frozen=True)
class Entry:
    """One bar of the timeline: a robot step, a wait (with its reason) or an equipment action."""

    id: int
    lane: str  # robot or equipment name
    task: str
    step: str
    kind: EntryKind
    unit: int
    start: float
    end: float
    waits_for: str | None = None
    pred: int | None = None  # the entry whose end fixed this one's start (critical path)
    of: Step | None = field(default=None, compare=False, repr=False)  # a robot's step (its move), or the one waited for


@dataclass
class Stations:
    """Arrival times and station rules of a cell's equipment."""

    cell: S.Cell
    interval: dict = field(default_factory=dict)  # conveyor.stop -> (travel s, interval s)
    feeders: dict = field(default_factory=dict)  # feeder -> (rate 1/s or None, capacity or None, reload s or None)
    places: dict = field(default_factory=dict)  # feeder -> pallet places filled in turn (each exchanged on its own)
    tables: dict = field(default_factory=dict)  # table -> (index_time, place offset in indexes)
    table_of: dict = field(default_factory=dict)  # a `to` / `from` name -> the table it is on
    latency: dict = field(default_factory=dict)  # station name -> sensor + scan latency (s)
    machines: dict = field(default_factory=dict)  # machine -> its schema Process
    done_signals: dict = field(default_factory=dict)  # a machine's `done` signal -> the machine
    stop_signals: dict = field(default_factory=dict)  # a conveyor stop's part-present signal -> the stop


def stations(cell: S.Cell) -> Stations:
    """The station rules of ``cell``."""
    st = Stations(cell)
    for c in cell.conveyors:
        period = c.spacing / c.speed if c.spacing else (c.interval or 0.0)
        for s in c.stops:
            travel = (s.at or 0.0) / c.speed if period > 0 else 0.0
            st.interval[f"{c.name}.{s.name}"] = (travel, period)
            st.latency[f"{c.name}.{s.name}"] = c.latency.total
            if s.signal:
                st.stop_signals[s.signal] = f"{c.name}.{s.name}"
    table = F.frame_table(cell)
    for f in cell.feeders:
        st.latency[f.name] = f.latency.total
        if f.kind == "machine" and f.process is not None:
            st.machines[f.name] = f.process
            if f.process.done:
                st.done_signals[f.process.done] = f.name
        elif f.table is not None:
            st.tables[f.name] = [f.table.index_time, None]
            st.table_of[f.name] = f.name
        else:
            st.feeders[f.name] = (f.rate, f.capacity, f.reload_time)
            st.places[f.name] = f.pallet.n_places if f.pallet is not None else 1
    for t in cell.targets:
        if t.relative_to in st.tables:
            st.table_of[t.name] = t.relative_to
    # how many indexes bring a part from where it is placed on a table to where it is picked
    for name in st.tables:
        f = next(x for x in cell.feeders if x.name == name)
        tab = f.table
        assert tab is not None  # st.tables holds the rotating tables only
        H_inv = tf.invert_transform(F.resolve(cell, name, table))
        step = 2 * math.pi / tab.positions
        place = [t.to for t in cell.tasks if st.table_of.get(t.to) == name] + [  # and a program's puts there
            g[1] for r in cell.robots if r.program for x in program_instructions(cell, r)
            for g in (x.gate, x.done) if g and g[0] == "place" and st.table_of.get(g[1]) == name]
        if not place:
            continue
        if place[0] == name:
            p_place = None
        else:
            tgt = next(x for x in cell.targets if x.name == place[0])
            p_place = tf.apply(H_inv, F.world_pose(cell, tgt.pose, table)[:3, 3])
        wp = tab.work_position
        a_pick = 2 * math.pi * (wp - 1) / tab.positions
        a_place = a_pick if p_place is None else math.atan2(p_place[1], p_place[0])
        st.tables[name][1] = int(round(((a_pick - a_place) % (2 * math.pi)) / step)) % tab.positions
    return st


@dataclass
class Timeline:
    """The schedule: entries, per-unit finish times, and what could not be scheduled."""

    entries: list[Entry]
    unit_end: dict  # unit -> end time (s)
    unit_start: dict
    stuck: list[Stuck]
    latency: dict  # robot -> seconds of its waits that were signal latency
    executed: dict = field(default_factory=dict)  # robot -> how many of its steps ran (all of them unless stuck)


@dataclass(frozen=True)
class Stuck:
    """A robot whose next step never starts: the step, its unit (0-based) and what it waits for."""

    robot: str
    task: str
    step: str
    unit: int
    waits_for: str


def schedule(programs: dict[str, list[Step]], st: Stations, units: int, holds: dict | None = None,
             held: dict | None = None) -> Timeline:
    """Schedule every robot's steps (``programs``: robot → steps in order) against the stations; ``holds``:
    robot → {step index: (interference zones requested before it, zones released after it)} (sim.simulate.holds);
    ``held``: zone → the robot that holds it from the start (it stands in it before it moves).

    An interference zone is granted first come, first served (ties by robot order): a request is granted at the
    time the zone is free once no other robot of the zone can still ask earlier (its schedule has reached that
    time, or it is done); when no robot can move on otherwise, the earliest pending request is granted."""
    holds = holds or {}
    zone_robots: dict = {}
    for r, by_step in holds.items():
        for acq, _rel in by_step.values():
            for z in acq:
                zone_robots.setdefault(z, set()).add(r)
    holder: dict = dict(held or {})  # zone -> robot holding it now (from the start: the robot standing in it)
    released: dict = {}  # zone -> (time, entry id) it was last released
    released_by: dict = {}  # zone -> the robot that released it last
    pending: dict = {}  # robot -> time it asks for the zones of its current step
    order = {r: i for i, r in enumerate(programs)}
    entries: list[Entry] = []
    free = {r: 0.0 for r in programs}
    blend_from = {r: 0.0 for r in programs}  # the previous move may be left this early (fly-by)
    lat_total = {r: 0.0 for r in programs}
    last: dict[str, int | None] = {r: None for r in programs}  # the robot's last entry id
    ptr = {r: 0 for r in programs}
    done_time: dict = {}  # (task, unit) -> (end, entry id) of the task's last step
    task_last = {}
    for r, steps in programs.items():
        for k, s in enumerate(steps):
            task_last[(s.task, s.unit)] = (r, k)
    # stations: table ops per cycle; feeder counters
    table_ops: dict = {}  # (table, cycle) -> set of (robot, step index) that complete there
    op_cycle: dict = {}  # (robot, step index) -> (table, cycle)
    for r, steps in programs.items():
        for k, s in enumerate(steps):
            for g in (s.gate, s.done):
                if g is not None and g.kind in ("source", "place") and st.table_of.get(g.name) in st.tables:
                    tname = st.table_of[g.name]
                    offset = st.tables[tname][1] or 0
                    cycle = g.unit + (offset if g.kind == "source" else 0)
                    if g is s.done:
                        table_ops.setdefault((tname, cycle), set()).add((r, k))
                    op_cycle[(r, k, g.kind)] = (tname, cycle)
    op_done: dict = {}  # (robot, step index) -> (end, entry id)
    index_end: dict = {}  # (table, cycle) -> (end, entry id)
    feeder_count: dict = {}  # (feeder, kind) -> instances seen, for rate and capacity
    feeder_done: dict = {}  # (feeder, kind, k) -> (end, entry id) of instance k's completion
    counts: dict = {}  # (robot, step index) -> k for feeder instances
    signal_done: dict = {}  # (signal, unit) -> (time, entry id) a program (or a machine) set it
    machine_in: dict = {}  # (machine, unit) -> (time, entry id) the part was put in
    machine_out: dict = {}  # (machine, unit) -> (time, entry id) the part was taken out
    machine_ready: dict = {}  # (machine, unit) -> (time, entry id) the part may be taken out
    handover = handovers(programs, st)  # stations robots put into and pick from -> places they have

    def process_end(name, u):
        """(time, entry id) machine ``name`` has part ``u`` ready to take out, its entries made once; None while
        not yet known (the part not yet put in, its `start_on` signal not yet set)."""
        if (name, u) in machine_ready:
            return machine_ready[(name, u)]
        pr = st.machines[name]
        if (name, u) not in machine_in or (pr.start_on and (pr.start_on, u) not in signal_done):
            return None  # (decided before any entry is made: a later call must not make them twice)
        door = pr.door

        def phases(t, pid, *steps):  # the machine's own steps, one after the other on its lane
            for label, dur in steps:
                if dur > 0:
                    e = Entry(len(entries), name, "", label, "machine", u, t, t + dur, None, pid)
                    entries.append(e)
                    t, pid = e.end, e.id
            return t, pid

        t, pid = phases(*machine_in[(name, u)], ("close door", door.close_time if door else 0.0),
                        ("load", pr.load_time))
        if pr.start_on:
            ts, spid = signal_done[(pr.start_on, u)]
            if ts > t:
                t, pid = ts, spid
        e = Entry(len(entries), name, "", "process", "process", u, t, t + pr.time, None, pid)
        entries.append(e)
        t, pid = e.end, e.id
        if pr.done:
            signal_done[(pr.done, u)] = (t, pid)
        machine_ready[(name, u)] = phases(t, pid, ("unload", pr.unload_time),
                                          ("open door", door.open_time if door else 0.0))
        return machine_ready[(name, u)]

    def count(r, k, g):
        """Which instance of station ``g``'s kind of work (its n-th pick, its n-th put) step k of robot r is."""
        if (r, k) not in counts:
            key = (g.name, g.kind)
            counts[(r, k)] = feeder_count.get(key, 0)
            feeder_count[key] = counts[(r, k)] + 1
        return counts[(r, k)]

    def table_ready(tname, cycle):
        """(time, entry id) when the table stands at ``cycle`` (None: not yet known)."""
        if cycle <= 0:
            return (0.0, None)
        if (tname, cycle - 1) in index_end:
            return index_end[(tname, cycle - 1)]
        ops = table_ops.get((tname, cycle - 1), set())
        if not all(o in op_done for o in ops):
            return None
        t_ops = max((op_done[o] for o in ops), default=(0.0, None))
        prev = table_ready(tname, cycle - 1)
        if prev is None:
            return None
        t0, pred = max(t_ops, prev, key=lambda x: x[0])
        e = Entry(len(entries), tname, "", "index", "index", cycle - 1, t0, t0 + st.tables[tname][0], None, pred)
        entries.append(e)
        index_end[(tname, cycle - 1)] = (e.end, e.id)
        return index_end[(tname, cycle - 1)]

    def gate_time(r, k, s: Step):
        """(time, pred entry id, reason) the step's gate opens, or None when it is not known yet."""
        g = s.gate
        if g is None:
            return (0.0, None, None)
        if g.kind == "signal":
            if (g.name, g.unit) not in signal_done and g.name in st.done_signals:
                process_end(st.done_signals[g.name], g.unit)
            if (g.name, g.unit) not in signal_done and g.name in st.stop_signals:  # part u arrives there
                travel, period = st.interval[st.stop_signals[g.name]]
                signal_done[(g.name, g.unit)] = (travel + g.unit * period, None)
            if (g.name, g.unit) not in signal_done:
                return None
            t, pid = signal_done[(g.name, g.unit)]
            return (t, pid, f"signal {g.name}")
        if g.kind == "after":
            t, pred = 0.0, None
            for name in g.name.split(","):
                if (name, g.unit) in task_last:
                    if (name, g.unit) not in done_time:
                        return None
                    tt, pid = done_time[(name, g.unit)]
                    if tt > t:
                        t, pred = tt, pid
            return (t, pred, f"task {g.name} (unit {g.unit + 1})")
        if (r, k, g.kind) in op_cycle:
            tname, cycle = op_cycle[(r, k, g.kind)]
            tr = table_ready(tname, cycle)
            if tr is None:
                return None
            return (tr[0], tr[1], f"{tname} indexing")
        if g.kind == "source" and g.name in st.interval:
            travel, period = st.interval[g.name]
            return (travel + g.unit * period, None, f"part at {g.name}")
        if g.name in st.machines:  # by part: the n-th put and the n-th pick of the machine (#36 W1)
            n = count(r, k, g)
            if g.kind == "source":  # a part out: its process has ended
                pe = process_end(g.name, n)
                return None if pe is None else (pe[0], pe[1], f"{g.name} process")
            cap = st.machines[g.name].capacity  # a part in: a free place
            if n < cap:
                return (0.0, None, None)
            if (g.name, n - cap) not in machine_out:
                return None
            t, pid = machine_out[(g.name, n - cap)]
            return (t, pid, f"{g.name} full")
        if g.name in st.feeders:
            rate, cap, reload = st.feeders[g.name]
            n = count(r, k, g)
            t, pred, why = 0.0, None, None
            if g.name in handover:  # a station robots put into holds only what was put there (method.md §16)
                if g.kind == "source":
                    put = feeder_done.get((g.name, "place", n))
                    if put is None:
                        return None
                    t, pred, why = put[0], put[1], f"a part at {g.name} (put by {entries[put[1]].lane} at {put[0]:.3f} s)"
                elif n >= handover[g.name]:
                    took = feeder_done.get((g.name, "source", n - handover[g.name]))
                    if took is None:
                        return None
                    t, pred, why = took[0], took[1], f"a free place at {g.name} (taken by {entries[took[1]].lane})"
            if rate and g.kind == "source" and g.name not in handover and n / rate > t:
                t, pred, why = n / rate, None, f"{g.name} (rate)"
            if cap and reload and n > 0 and n % cap == 0 and g.name not in handover:
                # fill j of the station (its parts j·cap .. (j+1)·cap - 1) is exchanged from its last part's end; with
                # P pallet places the fill n // cap goes to the place the fill P before it left: it waits for that one
                P = st.places.get(g.name, 1)
                for j in sorted({n // cap - 1, n // cap - P}):
                    if j < 0:
                        continue
                    prev = feeder_done.get((g.name, g.kind, (j + 1) * cap - 1))
                    if prev is None:
                        if j == n // cap - P:
                            return None
                        continue
                    t0, pid = prev
                    e = next((x for x in entries if x.lane == g.name and x.unit == j and x.kind == "reload"), None)
                    if e is None:
                        e = Entry(len(entries), g.name, "", "refill" if g.kind == "source" else "exchange", "reload",
                                  j, t0, t0 + reload, None, pid)
                        entries.append(e)
                    if j == n // cap - P and e.end > t:
                        t, pred, why = e.end, e.id, f"{g.name} " + ("refill" if g.kind == "source" else "exchange")
            return (t, pred, why)
        return (0.0, None, None)

    def zone_gate(r, zones, t_req, force):
        """(time, entry id, reason) the zones may be entered from ``t_req`` on, or None while not decided."""
        t, pid, why = t_req, None, None
        if all(holder.get(z) == r for z in zones):
            return (t, pid, why)  # it holds them already (it stood in them from the start)
        for z in zones:
            if holder.get(z) not in (None, r):
                return None  # held: wait for its release
            if z in released and released[z][0] > t:
                t, pid = released[z]
                why = f"interference zone {z} (held by {released_by.get(z, 'another robot')})"
        if not force:
            for z in zones:
                for o in zone_robots.get(z, ()):
                    if o == r or ptr[o] >= len(programs[o]):
                        continue
                    asks = pending.get(o, free[o])  # when o asked, or the earliest it could still ask
                    if asks < t_req - 1e-12 or (abs(asks - t_req) <= 1e-12 and order[o] < order[r]):
                        return None  # o asked (or may ask) first
        return (t, pid, why)

    progress = True
    forced: set = set()
    looking: set = set()  # robots waiting, before a zone, for stations inside it not yet known
    while True:
        if not progress:
            if not pending:
                break
            r_first = min(pending, key=lambda x: (x in looking, pending[x], order[x]))  # a request before a look
            if r_first in forced:
                break  # even granted first it cannot go on (the zone is held): a deadlock, left as stuck
            forced.add(r_first)  # nobody can move on otherwise: the earliest request goes first
        progress = False
        for r, steps in programs.items():
            while ptr[r] < len(steps):
                k = ptr[r]
                s = steps[k]
                g = gate_time(r, k, s)
                if g is None:
                    break
                t_gate, gpred, why = g
                lat = st.latency.get(s.gate.name, 0.0) if s.gate is not None and s.gate.kind != "after" else 0.0
                if lat and why:
                    t_gate += lat
                    why += f" (+{lat * 1e3:.0f} ms signal)"
                acq = holds.get(r, {}).get(k, ((), ()))[0]
                if acq:
                    # the stations the robot will wait for inside the zone: it waits for them before it enters
                    # (a PLC lets a robot into a shared area only when its part is there), else it would hold
                    # the zone while it waits
                    inner = _inside_gates(holds.get(r, {}), steps, k, acq)
                    later = [gate_time(r, j, steps[j]) for j in inner]
                    if any(x is None for x in later) and r not in forced:
                        pending[r] = max(t_gate, free[r])  # (forced when no robot can move on otherwise: it enters
                        looking.add(r)  # without waiting for the stations not yet known)
                        break
                    looking.discard(r)
                    for x in later:
                        if x is None:
                            continue
                        if x[0] > t_gate + 1e-12:
                            t_gate, gpred, why = x[0], x[1], f"{x[2]} (before entering {', '.join(acq)})"
                    zg = zone_gate(r, acq, max(t_gate, free[r]), r in forced)
                    if zg is None:
                        pending[r] = max(t_gate, free[r])
                        break
                    pending.pop(r, None)
                    forced.discard(r)
                    if zg[0] > max(t_gate, free[r]) + 1e-12:
                        t_gate, gpred, why = zg
                    for z in acq:
                        holder[z] = r
                start, pred = free[r], last[r]
                if t_gate <= blend_from[r] + 1e-12:
                    start = blend_from[r]  # fly-by: the robot never stops at the point
                elif t_gate > start + 1e-12 and lat:
                    lat_total[r] += min(lat, t_gate - start)
                if t_gate > start + 1e-12:
                    w = Entry(len(entries), r, s.task, s.step, "wait", s.unit, start, t_gate, why, last[r], s)
                    entries.append(w)
                    start, pred = t_gate, gpred if gpred is not None else w.id
                e = Entry(len(entries), r, s.task, s.step, s.kind, s.unit, start, start + s.duration, None, pred, s)
                entries.append(e)
                free[r], last[r] = e.end, e.id
                blend_from[r] = e.end - s.overlap
                if s.done is not None and s.done.kind == "signal":
                    signal_done[(s.done.name, s.done.unit)] = (e.end, e.id)
                elif s.done is not None and s.done.name in st.machines:
                    n = counts.get(_gate_step(steps, k, r, counts))
                    n = s.done.unit if n is None else n
                    (machine_in if s.done.kind == "place" else machine_out)[(s.done.name, n)] = (e.end, e.id)
                elif s.done is not None:
                    op_done[(r, k)] = (e.end, e.id)
                    if s.done.name in st.feeders:
                        n = counts.get(_gate_step(steps, k, r, counts))
                        if n is not None:
                            feeder_done[(s.done.name, s.done.kind, n)] = (e.end, e.id)
                if task_last.get((s.task, s.unit)) == (r, k):
                    done_time[(s.task, s.unit)] = (e.end, e.id)
                for z in holds.get(r, {}).get(k, ((), ()))[1]:
                    if holder.get(z) == r:
                        holder[z] = None
                        released[z] = (e.end, e.id)
                        released_by[z] = r
                ptr[r] += 1
                progress = True
    stuck = []
    for r in programs:
        if ptr[r] >= len(programs[r]):
            continue
        s = programs[r][ptr[r]]
        acq = holds.get(r, {}).get(ptr[r], ((), ()))[0]
        if r in pending and acq and r not in looking:
            taken = [(z, holder.get(z)) for z in acq if holder.get(z) not in (None, r)]
            why = ("; ".join(f"interference zone `{z}`, held by {h}" for z, h in taken) if taken else
                   "interference zone " + ", ".join(f"`{z}`" for z in acq) + " (another robot asked first)")
        else:
            why = _gate_text(s, st, acq)
        stuck.append(Stuck(r, s.task, s.step, s.unit, why))
    unit_end: dict = {}
    unit_start: dict = {}
    for e in entries:
        if e.kind in EQUIPMENT_KINDS:
            continue
        unit_end[e.unit] = max(unit_end.get(e.unit, 0.0), e.end)
        unit_start[e.unit] = min(unit_start.get(e.unit, math.inf), e.start)
    return Timeline(sorted(entries, key=lambda x: (x.start, x.lane, x.id)), unit_end, unit_start, stuck, lat_total,
                    dict(ptr))


def _gate_text(s: Step, st: Stations, zones) -> str:
    """What step ``s`` waits for at its gate, in words (a stuck step's reason)."""
    g = s.gate
    where = f" (before entering {', '.join(zones)})" if zones else ""
    if g is None:
        return "the stations it meets inside " + ", ".join(zones) if zones else "nothing it can be given"
    unit = f" of unit {g.unit + 1}"
    if g.kind == "signal":
        return f"signal `{g.name}`{unit}, which is never set{where}"
    if g.kind == "after":
        return f"task `{g.name}`{unit} to finish{where}"
    if g.name in st.machines:
        return (f"`{g.name}` to finish part {g.unit + 1}" if g.kind == "source" else f"a free place in `{g.name}`") + where
    return (f"a part at `{g.name}`" if g.kind == "source" else f"a free place at `{g.name}`") + unit + where


def put_and_picked(programs: dict) -> tuple[set, set]:
    """The stations the robots' ``programs`` put into, and those they pick from."""
    puts = {s.done.name for p in programs.values() for s in p if s.done is not None and s.done.kind == "place"}
    picks = {s.gate.name for p in programs.values() for s in p if s.gate is not None and s.gate.kind == "source"}
    return puts, picks


def handovers(programs: dict, st: Stations) -> dict[str, int]:
    """Stations (feeders that are neither machines nor tables) that a robot puts into and a robot picks from →
    how many parts they hold (`capacity`, else the pallet's slots, else its pick poses, at least 1). A station no
    robot puts into is filled by the operator (a source as before); one a robot puts into holds only what was put
    there, so a pick from it waits for a put (method.md §16)."""
    puts, picks = put_and_picked(programs)
    out = {}
    for f in st.cell.feeders:
        if f.name in puts and f.name in picks and f.name in st.feeders:
            slots = f.pallet.count * f.pallet.n_places if f.pallet else 0
            out[f.name] = int(f.capacity or slots or max(1, len(f.picks)))
    return out


def _inside_gates(by_step: dict, steps, k: int, zones) -> list[int]:
    """Indices of the gated steps after step ``k`` up to the release of ``zones`` (the hold that starts at k)."""
    out: list[int] = []
    zones = [z for z in zones if z not in by_step.get(k, ((), ()))[1]]  # a move that enters and leaves: released
    if not zones:  # after k itself (the next hold's stations are its own)
        return out
    for j in range(k + 1, len(steps)):
        if steps[j].gate is not None:  # a part, a free place, a task before it, a signal
            out.append(j)
        if any(z in by_step.get(j, ((), ()))[1] for z in zones):
            break
    return out


def _gate_step(steps, k, r, counts):
    """The (robot, index) of the gated step of the station visit that step ``k`` completes: the nearest step at or
    before it gated by the same station and kind of work (a program's move may carry one visit's end and the next
    visit's gate)."""
    done = steps[k].done
    j = k
    while j >= 0:
        g = steps[j].gate
        if g is not None and g.kind in ("source", "place") and (r, j) in counts and (
                done is None or (g.kind, g.name) == (done.kind, done.name)):
            return (r, j)
        j -= 1
    return None
