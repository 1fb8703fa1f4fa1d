"""Collision and forbidden-zone certification of a simulated cycle (method.md §11, docs/collision.md).

Pairs: each robot body (links, gripper, the part it holds) against the environment and
the forbidden zones; robot against robot; each robot against itself (links that are not
neighbours along the chain and do not touch at its first pose). Every pair is certified
over the whole cycle by conservative advancement ([C2]) with the motion bounds [C1] of
both bodies, or its first contact is named. ``mode="discrete"`` samples instead (for
comparison: it misses what passes between samples).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..kinematics.links import joint_variation_to_moving
from ..model import schema as S
from ..model.steps import robot_instructions
from ..sim.track import robot_tracks
from .advance import PairOutcome, coarse_tolerance, figure_tolerance
from .bodies import Body, environment, robot_bodies, zone_bodies
from .devices import device_bodies
from .ids import BodyId
from . import directed
from .directed import revolute, side_bound
from .intervals import advance_dedup, exact_min, floored, interval_key, pruned
from .measure import FAR, exact_distance, link_frames, pair_distance, place_all, place_pieces
from .meshpieces import touching
from .placed import Stack, far_intervals, met, part_shape, placed_key, placed_parts, stacks, unfollowed
from .refine import (clearance_asked, clearance_class, closest_candidates, device_candidates,  # noqa: F401
                     device_offsets, judged_clearances, matches as _matches)  # (clearance_*: read from here too)
from .bounds import many_bounds, under_base, upper
from .sampled import clearance_series, robot_frames, sampled

ADAPT = 2.0  # a stack's pair is sampled exactly where its parts' boxes are within this many times its nearest
# exact sample so far (beyond: the boxes' distance, a lower bound, as a pair beyond FAR is measured by its spheres)


@dataclass(frozen=True)
class Contact:
    """The first contact of a pair: time (s), the two bodies, the point (m, world) and the distance (≤ ε, m)."""

    time: float  # s
    a: BodyId
    b: BodyId
    point: tuple | None  # (3,) m, world: midway between the closest points
    distance: float  # m
    certified: bool = True  # False: an interval that could not be decided (counted as a contact)
    kind: str = "collision"  # collision | zone
    piece: str = ""  # which piece of a mesh ("convex piece 3 of 12", a slab hull: collision.meshpieces.touching)
    corner: str = ""  # found on a controller's corner path in a blend region ([C7]): that corner (collision.blends)


@dataclass(frozen=True)
class Clearance:
    """A pair's smallest distance over the cycle (m), when, and the proven lower bound over the whole cycle."""

    a: BodyId
    b: BodyId
    min_distance: float  # m (a lower bound when ``bound``)
    time: float | None
    lower_bound: float  # m: proven over the whole cycle


@dataclass
class CollisionReport:
    """What the collision check of a cycle found: contacts, zone entries, clearances, allowed contacts."""

    mode: str  # certified | discrete | off
    collisions: list = field(default_factory=list)  # Contact, time order
    zone_entries: list = field(default_factory=list)  # Contact with forbidden zones
    clearance: list = field(default_factory=list)  # Clearance, closest first
    allowed: list = field(default_factory=list)  # (a, b, rule): BodyId, BodyId, str
    device_distance: dict = field(default_factory=dict)  # device figure BodyId -> (proven min distance m, body, robot)
    pairs: int = 0
    evaluations: int = 0
    tolerance: float = 1e-4
    clearance_required: float = 0.0
    series: dict = field(default_factory=dict)  # (a, b) BodyIds -> (times s, distances m) of the closest pairs
    geometry: list = field(default_factory=list)  # (body, which geometry) of every moving body, or why it has none
    skipped: list = field(default_factory=list)  # (body or element, why): geometry that could not be used
    unenclosed: list = field(default_factory=list)  # (body, why): moving bodies the proof does not cover
    unfollowed: dict = field(default_factory=dict)  # (part, why) of those -> (the task putting it, the conveyor or
    # table it is put on, or None): a part no station holds after its release
    figures_except: list = field(default_factory=list)  # (corner, why): blend corners a device's figure misses
    # every body above is a collision.ids.BodyId (a corner: its robot's, the corner's label as its part)

    @property
    def certified(self) -> bool:
        """Every motion certified free of contacts and forbidden-zone entries, on geometry that encloses every
        moving body (a skeleton approximation, a gripper without shapes, geometry skipped: not certified)."""
        return self.free and not self.certified_except

    @property
    def free(self) -> bool:
        """No contact and no forbidden-zone entry found by the certified check (on the geometry it had)."""
        return self.mode == "certified" and not self.collisions and not self.zone_entries

    @property
    def certified_except(self) -> list[BodyId]:
        """The bodies and elements the certification does not cover (empty: the proof covers the whole cell)."""
        return sorted({b for b, _ in self.unenclosed} | {e for e, _ in self.skipped})

    def distance_to(self, figure: str):
        """(proven nearest distance m, body, robot) of the robots' bodies to a device's figure measured from its
        plane (a light curtain, a guard), or None."""
        return next((v for k, v in self.device_distance.items() if k.figure == figure and not k.edge), None)

    @property
    def below_clearance(self) -> list:
        """Pairs closer than `collision.clearance` (none when it is 0)."""
        return [c for c in self.clearance if c.min_distance < self.clearance_required]


@dataclass
class _Item:
    """A body in the scene and how it is placed."""

    body: Body
    robot: str | None  # None: fixed
    part_of: tuple | None = None  # (task or "program", part) for a held part
    centre: list | None = None  # fixed bodies: piece sphere centres (world), (3,) each
    spheres: tuple | None = None  # fixed bodies: (centres (N, 3), radii (N,)) as arrays (pair_distance)
    pending: np.ndarray | None = None  # the link frame (4, 4) its pieces are to be placed at (place_all)
    placed: Stack | None = None  # a station's placed parts: each there only over its window


def certify_cycle(cell: S.Cell, res, mode: str = "certified", sample: float = 0.01, series: int = 0,
                  progress=None) -> CollisionReport:
    """Check every pair of bodies over the simulated cycle ``res`` (a sim.simulate.SimResult).

    Parameters
    ----------
    cell : Cell
    res : SimResult
    mode : {"certified", "discrete", "off"}
    sample : float
        Sample period (s) of ``mode="discrete"``.
    series : int
        Also sample the distance of the ``series`` closest pairs every 20 ms (for the clearance figure).
    progress : callable(fraction), optional
        Told the fraction of the check done, after every interval between steps.

    Returns
    -------
    CollisionReport
    """
    eps = cell.collision.tolerance
    rep = CollisionReport(mode, tolerance=eps, clearance_required=cell.collision.clearance)
    if mode == "off":
        return rep
    tracks = robot_tracks(res)
    rbs = {name: robot_bodies(cell, cell.robot(name)) for name in tracks}
    items: list[_Item] = []
    for name, rb in rbs.items():
        items += [_Item(b, name) for b in rb.bodies]
        for x in robot_instructions(cell, cell.robot(name)):  # what its grips hold: tasks and programs alike
            if x.kind == "grip" and x.part:
                shape = part_shape(cell, x.part, x.product)
                pb = rb.part_body(shape, x.part)
                if pb is not None and not any(i.body.name == pb.name for i in items):
                    items.append(_Item(pb, name, (x.task or "program", x.part)))
                bid = BodyId.of_robot(name, f"part {x.part}")
                if shape is None and not any(w == bid for w, _ in rep.unenclosed):  # never a silent pass
                    rep.unenclosed.append((bid, "the part it holds has no `shape` (the product's part: give it one), "
                                                "so it is not in the collision check"))
    n_moving = len(items)
    for rb in rbs.values():
        rep.skipped += [s for s in rb.skipped if s not in rep.skipped]  # a part held by several tasks: once
        rep.geometry += [(b.name, b.source) for b in rb.bodies] + rb.unmodelled
        # what the proof does not cover: a body checked as an approximation or not at all
        rep.unenclosed += [(b.name, "checked as capsules on the kinematic skeleton, an approximation that need not "
                            "enclose the real arm") for b in rb.bodies if b.skeleton]
        grippers = {g.name for g in cell.grippers}  # a URDF link without geometry is a frame (tool0), not a body
        rep.unenclosed += [(what, why) for what, why in rb.unmodelled if what.part in grippers]
    rep.geometry += [(it.body.name, it.body.source) for it in items if it.body.kind == "part"]
    for b in environment(cell, rep.skipped) + zone_bodies(cell, "forbidden") + device_bodies(cell):
        it = _Item(b, None)
        it.centre = [p.local[:3, 3].copy() for p in b.pieces]
        for p in b.pieces:
            p.place(np.eye(4))
        items.append(it)
    gone: list = []  # parts put where no station holds them: never a silent pass
    for st in stacks(placed_parts(cell, tracks, rbs, gone)):  # parts where they were put down, until picked (§16)
        items.append(_Item(st.body, None, centre=[p.M3[:, 3].copy() for p in st.body.pieces], placed=st))
        rep.geometry += [(pl.body.name, pl.body.source) for pl in st.members]
    for putter, touched, part, task in gone:  # in the order met; two tasks that put it there: one finding
        what, reason, on = unfollowed(cell, putter, touched, part)
        if (what, reason) not in rep.unfollowed:
            rep.unenclosed.append((what, reason))
            rep.unfollowed[(what, reason)] = (task, on)  # where the finding points: the first task that puts it there
    zones = {z.name: z for z in cell.safety.zones if z.rule == "forbidden"}
    devices = {d.name: d.protects for d in cell.safety.devices}  # every kind (schema.DEVICES)
    robot_names = {r.name for r in cell.robots}
    allowed_cfg = [(a.bodies, a.reason or "allowed_contacts") for a in cell.collision.allowed_contacts]

    # holding intervals and the tool steps of every robot
    holds: dict = {n: [] for n in tracks}  # robot -> [(start, end, part label)]
    tool: dict = {n: [] for n in tracks}  # robot -> [(start, end, exempt names)]
    for name, tr in tracks.items():
        grip_at = None
        for a, b, st in tr.events:  # the steps say what they hold and touch (model.steps)
            if st.kind == "grip":
                grip_at = (a, st.part)
            elif st.kind == "release" and grip_at is not None:
                holds[name].append((grip_at[0], b, grip_at[1]))
                grip_at = None
            if st.touches:
                tool[name].append((a, b, set(st.touches)))
    pairs = []
    for i in range(n_moving):
        for j in range(i + 1, len(items)):
            A, B = items[i], items[j]
            if B.robot is not None:
                if A.robot == B.robot:
                    rb = rbs[A.robot]
                    if A.part_of or B.part_of or A.body.kind == "gripper" and B.body.kind == "gripper":
                        continue
                    ia, ib = rb.bodies.index(A.body), rb.bodies.index(B.body)
                    if (min(ia, ib), max(ia, ib)) in rb.adjacent:
                        continue
                    if A.body.skeleton or B.body.skeleton:
                        continue  # capsules on the kinematic skeleton: real arms fold past where they would
            elif B.body.kind == "zone":
                z = zones[B.body.name.owner]
                if z.robots and A.robot not in z.robots:
                    continue
            elif B.body.kind == "device":
                prot = devices.get(B.body.owner or "")
                if prot not in (None, A.robot) and prot in robot_names:
                    continue  # a device that protects another robot
            na, ka, nb, kb = A.body.name, A.body.kind, B.body.name, B.body.kind
            why = None if kb in ("device", "zone") else next(  # a device's distance, a zone's entries: never exempt
                (r for (pa, pb), r in allowed_cfg if (_matches(na, pa, ka) and _matches(nb, pb, kb))
                 or (_matches(na, pb, ka) and _matches(nb, pa, kb))), None)
            if why is not None:
                rep.allowed.append((A.body.name, B.body.name, why))
                continue
            pairs.append((i, j))
    # self pairs touching at the first pose are neighbours by geometry
    t0 = 0.0
    place_all(items, rbs, tracks, t0, {})
    keep = []
    stands_on = {(items[i].robot, items[j].body.name) for i, j in pairs
                 if items[j].robot is None and items[j].body.kind != "device" and _on_base(items[i])
                 and under_base(items[j].body.pieces, rbs[items[i].robot].kin.base)
                 and exact_distance(items[i], items[j])[0] <= eps}
    for (i, j) in pairs:
        A, B = items[i], items[j]
        if A.robot is not None and A.robot == B.robot and exact_distance(A, B)[0] <= eps:
            rep.allowed.append((A.body.name, B.body.name, "touch at the first pose (neighbours)"))
            continue
        if B.robot is None and _on_base(A) and (A.robot, B.body.name) in stands_on:
            rep.allowed.append((A.body.name, B.body.name, "the robot stands on it"))
            continue
        keep.append((i, j))
    pairs = keep
    rep.pairs = len(pairs)
    if not pairs:
        return rep

    held_now: dict = {}
    exempt_pairs: set = set()

    at_m: dict = {}  # a time -> (what each robot holds, the stations its tool touches): groups ask the same times

    def active(a, b, ks=None):
        """Which pairs exist over [a, b] (of ``ks`` only, the others False: a group asks of its own)."""
        m = (a + b) / 2
        got = at_m.get(m)
        if got is None:  # once per robot and time, not per pair
            got = at_m[m] = ({n: {p for s, e, p in hs if s <= m <= e} for n, hs in holds.items()},
                             {n: set().union(*(names for s, e, names in ts if s <= m <= e)) for n, ts in tool.items()})
        held, touching = got
        on = np.ones(len(pairs), bool) if ks is None else np.zeros(len(pairs), bool)
        for k in range(len(pairs)) if ks is None else ks:
            i, j = pairs[k]
            on[k] = True
            for it in (items[i], items[j]):
                if it.part_of is not None and it.part_of[1] not in held[it.robot]:
                    on[k] = False
            A, B = items[i], items[j]
            if B.placed is not None:  # none put down yet, or taken; or only the gripper's own put or pick
                B.placed.now = m  # what lies there over this interval (pair_distance)
                on[k] &= bool(B.placed.present_at(m, A.robot if A.body.kind == "gripper" else None))
            if B.robot is None and A.body.kind in ("gripper", "part") and on[k] and B.body.owner in touching[A.robot]:
                on[k] = False
                exempt_pairs.add((A.body.name, B.body.name))
        return on

    # [C1] per robot a matrix: L (n_pairs,) = Σ_robots C_r @ V_r; a self pair: both bodies' motions relative to a
    # link between them, the smallest over those links (rows of `alt`)
    C = {n: np.zeros((len(pairs), len(rb.kin.chain.types))) for n, rb in rbs.items()}
    alt: dict = {n: ([], []) for n in rbs}  # robot -> (pair indices, coefficient rows)
    for k, (i, j) in enumerate(pairs):
        A, B = items[i], items[j]
        if A.robot is not None and A.robot == B.robot:
            lo, hi = (A, B) if (A.body.link or 0) <= (B.body.link or 0) else (B, A)  # robot bodies: links
            rows = rbs[A.robot].relative_coefficients(lo.body, hi.body)
            C[A.robot][k] += rows[0] if len(rows) else 0.0
            alt[A.robot][0].extend([k] * (len(rows) - 1))
            alt[A.robot][1].extend(rows[1:])
            continue
        for it in (A, B):
            if it.robot is not None:
                C[it.robot][k] += rbs[it.robot].coefficients(it.body)

    fk_memo: dict = {}  # (robot, t) -> its link frames; (robot, a, b) -> its moving bodies' [C1] variation: the
    # groups of one robot (its pairs with the environment, with a stack, the second pass) sample the same times

    def _variation(n, a, b):
        got = fk_memo.get((n, a, b))
        if got is None:
            got = fk_memo[(n, a, b)] = _moving_V(rbs[n], tracks[n].variation(a, b))
        return got

    def runner(sel, robots, far=FAR):
        """place, distance, bound and active for the pairs ``sel`` (global indices) moved by ``robots`` (``far``:
        beyond it a pair is measured by its bounding spheres)."""
        sel = np.asarray(sel, int)
        Cs = {n: C[n][sel] for n in robots}
        sub = {n: tracks[n] for n in robots}
        where = {int(g): s for s, g in enumerate(sel)}
        alts = {n: (np.array([where[k] for k in alt[n][0] if k in where], int),
                    np.array([r for k, r in zip(*alt[n]) if k in where]).reshape(-1, len(rbs[n].kin.chain.types)))
                for n in robots}

        certs: dict = {}  # (pair, time) -> its [C9] certificate (collision.directed), robot bodies against fixed ones
        now = [0.0]
        fixed_b = [directed.ENABLED and items[pairs[k][1]].robot is None and items[pairs[k][1]].body.kind != "device"
                   for k in sel]

        def place_s(t):
            now[0] = t
            place_all(items, rbs, sub, t, held_now, fk_memo)

        near = np.full(len(sel), np.inf)  # far None: each pair's smallest exact sample so far

        def distance_s(k):
            i, j = pairs[sel[k]]
            f = far if far is not None else ADAPT * near[k]
            if not fixed_b[k]:
                got = pair_distance(items[i], items[j], rbs, held_now, f)
            else:
                got = pair_distance(items[i], items[j], rbs, held_now, f, cert := [None])
                certs[(k, now[0])] = cert[0]
            if far is None and got[1] is not None:
                near[k] = min(near[k], max(float(np.linalg.norm(got[2] - got[1])), 0.0) if got[0] > 0 else 0.0)
            return got

        def side_s(a, b, idx, t):
            out = np.full(len(idx), -np.inf)
            for m, k in enumerate(idx):
                c = certs.get((k, t))
                if c is not None:
                    r = items[pairs[sel[k]][0]].robot
                    out[m] = side_bound(c, Cs[r][k], _variation(r, a, b), revolute(rbs[r].kin.chain.types))
            return out

        def bound_s(a, b):  # (len(sel),) over [a, b]; a, b arrays (k,): (k, len(sel)) over each [a_i, b_i]
            if isinstance(a, np.ndarray):
                return many_bounds(Cs, alts, {n: _moving_V(rbs[n], tracks[n].variations(a, b)) for n in robots})
            Vs = {n: _variation(n, a, b) for n in robots}
            L = np.zeros(len(sel))
            for n in robots:
                L = L + Cs[n] @ Vs[n]
            for n in robots:
                idx, rows = alts[n]
                if len(idx):
                    np.minimum.at(L, idx, rows @ Vs[n])
            return L

        def active_s(a, b):
            return active(a, b, sel)[sel]

        return place_s, distance_s, bound_s, active_s, side_s

    def _nearer(run, sel, breaks, n, tol=None, floors=None):
        """``run``'s active (runner's functions) less the intervals where stack pairs ``sel`` (of robot ``n``) are too
        far to matter (placed.far_intervals; its distance evaluations counted); with ``tol`` (the pairs' tolerance)
        also those proven within it of the pair's minimum, their least bound per pair into ``floors`` (pair ->
        m: their outcomes' lower bounds, intervals.floored)."""
        place_s, distance_s, bound_s, active_s, _ = run

        def frames_at(t):  # (n + 1, 4, 4) at t, or (k, n + 1, 4, 4) at each of times t (k,)
            if isinstance(t, np.ndarray):
                return rbs[n].frames(tracks[n].qs(t))
            return link_frames(rbs[n], tracks[n], t, fk_memo)

        def sample(t, k):  # pair k's distance at t as the check samples it
            place_s(t)
            return distance_s(k)[0]

        def variations(a, b):  # [C1]'s moving variations over each [a_i, b_i]
            return _moving_V(rbs[n], tracks[n].variations(a, b))

        ev: list = []  # robot bodies and fixed ones: one robot's coefficients, no other rows
        skip, low = far_intervals([(items[pairs[k][0]], items[pairs[k][1]].placed) for k in sel], breaks, frames_at,
                                  variations, C[n][np.asarray(sel, int)], revolute(rbs[n].kin.chain.types), active_s,
                                  eps, sample, ev, tol, need[sel] if tol is not None else None)
        rep.evaluations += sum(ev)
        for k, x in zip(sel, low) if floors is not None else ():  # the proven bound of the intervals left out
            floors[k] = min(floors.get(k, np.inf), float(x))
        return lambda a, b: active_s(a, b) & ~skip[(a, b)] if (a, b) in skip else active_s(a, b)

    pk_memo: dict = {}

    def _pkey(a, b, rs):  # placed_key, once per interval, robots and parts left out
        k = (a, b, rs, tuple(it.placed.excluded for it in items if it.placed is not None))
        got = pk_memo.get(k)
        if got is None:
            got = pk_memo[k] = placed_key(items, a, b, rs)
        return got

    outcomes = [PairOutcome() for _ in pairs]
    floors: dict = {}  # a stack pair -> the least proven bound of the intervals far_intervals left out (_nearer)
    need = judged_clearances(cell, items, pairs)
    groups = [([k for k, (i, j) in enumerate(pairs) if items[j].robot in (None, items[i].robot)
                and items[i].robot == n and (items[j].placed is not None) == st], [n]) for st in (False, True)
              for n in tracks]  # a robot's pairs with placed parts apart: only their intervals are cut at puts
    cross = [k for k, (i, j) in enumerate(pairs) if items[j].robot not in (None, items[i].robot)]
    if cross:
        groups.append((cross, sorted({items[i].robot for k in cross for i in pairs[k]})))
    groups = [g for g in groups if g[0]]
    tight = device_offsets(cell, items, pairs)  # ISO 13855 figures: within 0.05 mm + 1 % of the actual distance
    mats = {f for d in cell.safety.devices if d.measured_from == "outline" for f, _ in d.outlines()}  # a plane's pairs
    # are refined at once, as one figure; an outline's (a mat's, a scanner field's)
    dev_names = [items[j].body.name if items[j].body.kind == "device" else None for _, j in pairs]  # edges later
    curtain = np.where([n is not None and n.figure not in mats for n in dev_names], tight, np.nan)
    names = sorted({n for n, c in zip(dev_names, curtain) if n is not None and not np.isnan(c)})
    groups_of = np.array([names.index(n) if n in names else -1 for n in dev_names], dtype=int)
    refine = []  # (pairs, robots, breaks, key function) per group, for the second pass
    for g, (sel, robots) in enumerate(groups):
        tick = (lambda k, n, g=g: progress((g + k / max(n, 1)) / len(groups))) if progress else None
        stacked = any(items[pairs[k][1]].placed is not None for k in sel)
        place_s, distance_s, bound_s, active_s, side_s = runner(sel, robots, None if stacked else FAR)
        if mode == "discrete":
            end = max(max(tracks[n].breaks(), default=0.0) for n in robots)
            times = np.arange(0.0, end + sample / 2, sample)
            outs = sampled(items, pairs, sel, robot_frames(rbs, tracks, robots, times), times, eps, active_s, FAR)
        else:
            breaks = sorted({t for n in robots for t in tracks[n].breaks()} | {0.0} | {  # and where a part is put
                t for it in items if it.placed and stacked for t in it.placed.times()})
            if len(breaks) < 2:  # nothing moves (a cycle that does no work): the placement at 0 s is the cycle
                breaks = [0.0, 0.0]
            if stacked:  # where a stack's pairs cannot hold their minimum, nor a contact (placed.far_intervals)
                active_s = _nearer((place_s, distance_s, bound_s, active_s, side_s), sel, breaks, robots[0],
                                   figure_tolerance, floors)
            key_fn = (lambda a, b, rs=tuple(robots), st=stacked: tuple(interval_key(tracks[r], a, b, holds, tool)
                                                                        for r in rs) + (st and _pkey(a, b, rs),))
            ev: list = []
            lows: dict = {}
            # first pass: every pair certified with its verdicts decided (contact, the clearances it is judged
            # against) and its minimum to coarse_tolerance
            same = (lambda a, b, c, rs=tuple(robots): _pkey(a, b, rs) == _pkey(b, c, rs)) \
                if stacked else None  # a stack's parts change where one is put or taken, a gripper's exemptions
            outs = advance_dedup(len(sel), place_s, distance_s, bound_s, breaks, eps, active_s, key_fn, ev, tick,
                                  curtain[sel], figure_tolerance if stacked else coarse_tolerance, need[sel],
                                  groups_of[sel], same, lows, side=side_s,
                                  active_first=stacked)
            rep.evaluations += sum(ev)
            refine.append((sel, robots, breaks, key_fn, same, lows))
        for k, o in zip(sel, outs):
            outcomes[k] = floored(o, floors.get(k))
    # one robot's own links ("self"): their minima are its design (a verdict on them: need)
    kinds = ["self" if items[i].robot == items[j].robot else items[j].body.kind for i, j in pairs]
    close = set(closest_candidates(kinds, outcomes)) if refine else set()
    if refine:  # the mat edges its ISO 13855 figure may rest on, to 0.05 mm + 1 % of it (the first pass: coarse)
        close |= set(device_candidates([n if n is not None and n.figure in mats else None
                                        for n in dev_names], outcomes, tight, mats))
    for sel, robots, breaks, key_fn, same, lows in refine:  # second pass: the pairs that may be among the report's
        sub = [k for k in sel if k in close]  # rows (outcomes: still their first pass's)
        if sub:
            place_r, distance_r, bound_r, active_r, side_r = runner(sub, robots, np.inf)  # exact samples: a figure's own
            ev = []
            # an exact sample of the first pass bounds the minimum from above: the second looks only where a
            # smaller one may lie, and keeps that sample where none of its own is smaller
            first = [outcomes[k] for k in sub]
            upto = [exact_min(o) for o in first]
            fine = advance_dedup(len(sub), place_r, distance_r, bound_r, breaks, eps,
                                  pruned(active_r, lows, [sel.index(k) for k in sub], upto),
                                  key_fn, ev, None, tight[sub], figure_tolerance, need[sub], None, same,
                                  floor=np.array(upto), side=side_r, active_first=same is not None)
            rep.evaluations += sum(ev)
            for k, o, o1, u in zip(sub, fine, first, upto):
                if u < o.min_distance:
                    o.min_distance, o.min_time, o.min_points = o1.min_distance, o1.min_time, o1.min_points
                outcomes[k] = floored(o, floors.get(k))
    blends = None
    if mode == "certified":  # [C7] every corner path a controller may take inside a blend region
        from .blends import certify_blends
        blends = certify_blends(cell, res, items, pairs, rbs, tracks, active, outcomes, eps, tight)
        rep.evaluations += blends.evaluations
        rep.unenclosed += blends.unproven  # a Cartesian corner not proven ([C8]): the PASS is qualified
        rep.figures_except += blends.figures  # a corner a device's ISO 13855 figure does not cover: a warning
        corner_of = blends.corner_of
    else:
        corner_of = {}
    for (a, b) in sorted(exempt_pairs):
        rep.allowed.append((a, b, "gripper or part at its pick or place station"))
    more = []  # a stack's further contacts: each part's first, the pair run again without the parts it met (#37)
    for sel, robots, breaks, key_fn, same, _ in refine:
        for k in sel:
            (i, j), o = pairs[k], outcomes[k]
            st = items[j].placed
            if st is None or o.contact_time is None:
                continue
            seen: list[BodyId] = []
            label = corner_of.get(k, "")
            place_m, distance_m, bound_m, active_m0, side_m = runner([k], robots)
            while o.contact_time is not None and len(seen) < len(st.members) - 1:
                place_all(items, rbs, tracks, o.contact_time, held_now)
                place_pieces(items[i])
                seen.append(met(items[i], items[j], o.contact_time, _at_corner(o, bool(label)))[1])
                st.exclude(seen)
                counted: list = []
                active_m = _nearer((place_m, distance_m, bound_m, active_m0, side_m), [k], breaks, robots[0])
                o = advance_dedup(1, place_m, distance_m, bound_m, breaks, eps, active_m, key_fn, counted, None,
                                   tight[[k]], coarse_tolerance, need[[k]], None, same, side=side_m,
                                   active_first=True)[0]
                rep.evaluations += sum(counted)
                label = ""
                if blends is not None:  # and its corner paths, without the parts it met
                    again = certify_blends(cell, res, items, [pairs[k]], rbs, tracks, lambda a, b, k=k: active(
                        a, b, [k])[[k]], [o], eps, tight[[k]], blends.corners)
                    rep.evaluations += again.evaluations
                    label = again.corner_of.get(0, "")
                if o.contact_time is not None:
                    more.append((k, o, tuple(seen), label))
            st.exclude(())
    for k, o, ex, label in [(k, o, None, corner_of.get(k, "")) for k, o in enumerate(outcomes)] + more:
        (i, j) = pairs[k]
        A, B = items[i], items[j]
        if ex is not None and B.placed is not None:  # named among the parts it had not met before
            B.placed.exclude(ex)
        if B.body.kind == "device":
            d = 0.0 if o.contact_time is not None else float(o.lower_bound)
            prev = rep.device_distance.get(B.body.name)
            if prev is None or d < prev[0]:
                rep.device_distance[B.body.name] = (d, A.body.name, A.robot)
            continue
        if o.contact_time is not None:
            pt = tuple(((np.asarray(o.contact_points[0]) + o.contact_points[1]) / 2).tolist()) \
                if o.contact_points and o.contact_points[0] is not None else None
            place_all(items, rbs, tracks, o.contact_time, held_now)  # which mesh piece: meshpieces.touching
            place_pieces(A)
            place_pieces(B)
            Bm, b_name = met(A, B, o.contact_time, _at_corner(o, bool(label)))  # a stack: the part it met
            c = Contact(round(o.contact_time, 6), A.body.name, b_name, pt, float(o.contact_distance),
                        o.certified, "zone" if B.body.kind == "zone" else "collision", touching(A.body, Bm.body),
                        label)
            (rep.zone_entries if c.kind == "zone" else rep.collisions).append(c)
            if ex is not None and B.placed is not None:
                B.placed.exclude(())
        elif ex is None and B.body.kind != "zone":
            d, Bm, b_name = float(o.min_distance), B, B.body.name
            if o.min_time is not None and (B.placed is not None or o.min_points is not None
                                           and o.min_points[0] is None):
                place_all(items, rbs, tracks, o.min_time, held_now)
                place_pieces(A)
                Bm, b_name = met(A, B, o.min_time)  # a stack: the part nearest then
            if o.min_time is not None and o.min_points is not None and o.min_points[0] is None:
                d = max(upper(exact_distance(A, Bm)), d)  # a sphere bound: the exact distance then
            rep.clearance.append(Clearance(A.body.name, b_name, d, o.min_time, float(o.lower_bound)))
    if series and rep.clearance:
        rep.series = clearance_series(rep.clearance, items, pairs, rbs, tracks, holds, series)
    rep.collisions.sort(key=lambda c: (c.time, c.a, c.b))
    rep.zone_entries.sort(key=lambda c: (c.time, c.a, c.b))
    rep.clearance.sort(key=lambda c: (c.min_distance, c.a, c.b))
    return rep


def _at_corner(o, corner: bool):
    """Where on the met body a contact found on a corner path lies (its part of a stack is the one there: the
    simulated path at its time need not be near it), else None."""
    return o.contact_points[1] if corner and o.contact_points and o.contact_points[1] is not None else None


def _on_base(it: _Item) -> bool:
    """A robot's base or its first link (what may stand on a fixed body)."""
    return it.body.link is not None and it.body.link <= 1


def _moving_V(rb, V):
    return joint_variation_to_moving(rb.kin.chain, V)
