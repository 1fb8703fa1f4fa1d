"""Placed parts as bodies (#37, method.md §16): a part a robot puts down lies where it was released until a robot
picks it up again (or to the end of the run: a pallet's stack), and the certified check meets it there.

Each put of a part with a `shape` becomes a fixed body at the pose the part had in the gripper at the end of its
release, named "STATION/placed PART N" and owned by the station ("STATION (placed)"), active from that time until
the grip of the pick that takes it (the n-th pick of a station takes its n-th put, the part flow's rule). The
placing robot's gripper is not a contact with the part it has just put down, during the steps that touch the
station after the release; nor is the picking robot's gripper with the part it comes for, during the steps that
touch the station before its grip. A part put on another (a stack) rests on it: a placed body is shrunk by
:data:`RESTING` so that resting contact is none, while a part put through another is a contact.

The certified check meets a station's parts as one body, its :class:`Stack`: a robot body and the stack are one
pair whose distance is the nearest of the parts lying there then (its bound is a fixed body's: the parts do not
move), so a pallet of 27 cartons costs about what its nearest carton costs, not 27 pairs' steps. What lies there
changes only where a part is put or taken (a break of every interval) and the grippers' exemptions only between
steps, so over one interval the stack is one fixed body.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .bodies import Body, nearest_pieces, shape_pieces
from .bounds import box_gaps, local_box, turned_box, world_box
from .directed import c_terms, factors, turned
from .ids import BodyId

RESTING = 0.001  # m: each face of a placed part's shape moves in by this much (a part resting on another)
TRIES = 200  # far_intervals: at most this many intervals are asked whether the pair exists there, nearest first
SPLITS = 4  # far_intervals: an interval is halved at most this many times (16 pieces) before it is left to the check
SLACK = 0.9  # far_intervals: intervals proven farther than U less this share of the pair's tolerance are left out


@dataclass
class Placed:
    """A placed part: its body (pieces placed in the world), when it lies there, and the grippers that may touch it
    then ((robot, start s, end s): the one that put it down, the one that picks it up)."""

    body: Body
    start: float
    end: float
    exempt: list = field(default_factory=list)


@dataclass
class View:
    """The parts of a :class:`Stack` that count for one robot body at one time, as the check's items read a fixed
    body (``body``: a collision.bodies.Body of those parts' pieces; ``spheres``: their centres (N, 3) and radii)."""

    body: Body
    spheres: tuple
    members: tuple  # indices into Stack.members
    window: tuple = (-math.inf, math.inf)  # s: when all of them lie there
    robot: None = None
    part_of: None = None
    placed: None = None
    pending: None = None
    boxes: tuple = ()  # the pieces' boxes along the world axes: lowest and highest corners (N, 3) twice

    @property
    def centre(self):
        """The pieces' sphere centres (a fixed item's `centre`, collision.sampled)."""
        return list(self.spheres[0])

    def lows(self, c, r: float) -> np.ndarray:
        """Lower bounds (m) of the distance of a ball (centre ``c`` (3,), radius ``r``) to each piece: to its box."""
        lo, hi = self.boxes
        return np.linalg.norm(np.maximum(np.maximum(lo - c, c - hi), 0.0), axis=1) - r

    def gaps(self, c, h) -> np.ndarray:
        """The vectors (N, 3) across the gap from a box along the world axes (centre ``c`` (3,), half extents ``h``
        (3,)) to each piece's box: per axis the gap (signed: towards the piece), 0 where they overlap along it (their
        lengths: lower bounds of the distances)."""
        lo, hi = self.boxes
        return box_gaps(lo, hi, c, h)

    def box_lows(self, pieces) -> np.ndarray:
        """Lower bounds (m) of the distance of placed ``pieces`` (a robot body's) to each piece: their boxes along the
        world axes apart (collision.bounds.world_box)."""
        boxes = [world_box(p) for p in pieces]
        lo, hi = (np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)) if len(boxes) > 1 \
            else boxes[0]
        blo, bhi = self.boxes
        return np.linalg.norm(np.maximum(np.maximum(blo - hi, lo - bhi), 0.0), axis=1)


@dataclass
class Stack:
    """Every part put down at one station (:class:`Placed` members) as one body of the certified check: at each
    time only the parts lying there count, less the one a robot's gripper has just put down or comes for."""

    body: Body  # every member's pieces (named "STATION/placed")
    members: list
    now: float = math.nan  # the time of the interval being checked (collision.cycle sets it: its midpoint)
    excluded: frozenset = frozenset()  # members left out (the parts a pair met already: its further contacts)
    _views: dict = field(default_factory=dict)  # members present -> View
    still: dict = field(default_factory=dict)  # (a robot's base, members, ...) -> its distance (collision.measure)
    _present: dict = field(default_factory=dict)  # (time, gripper's robot, excluded) -> members present
    _boxes: tuple | None = None

    def boxes(self) -> tuple:
        """Every member's pieces' boxes along the world axes: their lowest and highest corners (P, 3) and the member
        each piece is of (P,), in the order of the members and their pieces (once: the parts do not move)."""
        if self._boxes is None:
            wb = [world_box(p) for m in self.members for p in m.body.pieces]
            of = np.asarray([n for n, m in enumerate(self.members) for _ in m.body.pieces], int)
            self._boxes = (*(np.array([b[k] for b in wb], float).reshape(-1, 3) for k in (0, 1)), of)
        return self._boxes

    def times(self) -> list:
        """Where what lies there changes (s): every member's put and take."""
        return [t for m in self.members for t in (m.start, m.end) if math.isfinite(t)]

    def present(self, t: float, robot: str | None = None, edges: bool = True) -> tuple:
        """The members lying there at ``t``, less those ``robot``'s gripper may touch then (None: no gripper; with
        ``edges`` False only inside its windows: at a window's edge the parts of the intervals on both sides)."""
        return tuple(n for n, m in enumerate(self.members) if m.start <= t <= m.end and n not in self.excluded and not (
            robot is not None and any(r == robot and (a <= t <= b if edges else a < t < b) for r, a, b in m.exempt)))

    def present_at(self, t: float, robot: str | None) -> tuple:
        """:meth:`present`, kept by (time, robot, excluded): each interval asks it once per gripper, not per pair."""
        key = (t, robot, self.excluded)
        got = self._present.get(key)
        if got is None:
            got = self._present[key] = self.present(t, robot)
        return got

    def present_over(self, a: float, b: float, robot: str | None = None) -> tuple:
        """The members lying there at any time of [a, b], less those ``robot``'s gripper may touch all that time."""
        return tuple(n for n, m in enumerate(self.members) if m.start <= b and m.end >= a and n not in self.excluded
                     and not (robot is not None and any(r == robot and x <= a and b <= y for r, x, y in m.exempt)))

    def view(self, item, at: tuple | None = None) -> View:
        """What robot item ``item`` (a gripper may touch its own parts) meets: the members present at :attr:`now`,
        or the members ``at``."""
        if at is None:
            at = self.present_at(self.now, item.robot if item.body.kind == "gripper" else None)
        got = self._views.get(at)
        if got is None:
            pieces = [p for n in at for p in self.members[n].body.pieces]
            body = Body(self.body.name, "placed", pieces, None, self.body.owner, source=self.body.source)
            spheres = (np.array([p.M3[:, 3] for p in pieces], float).reshape(-1, 3), np.array([p.gr for p in pieces]))
            window = (max((self.members[n].start for n in at), default=0.0),
                      min((self.members[n].end for n in at), default=0.0))
            lo, hi, of = self.boxes()
            rows = np.concatenate([np.flatnonzero(of == n) for n in at] + [np.zeros(0, int)])  # in the pieces' order
            boxes = (lo[rows], hi[rows])
            got = self._views[at] = View(body, spheres, at, window, boxes=boxes)
        return got

    def exclude(self, names) -> None:
        """Leave the members named ``names`` out (none: every member counts again)."""
        self.excluded = frozenset(n for n, m in enumerate(self.members) if m.body.name in set(names))

    def member(self, piece) -> BodyId:
        """The name of the member whose piece ``piece`` is (the stack's name when it is none of theirs)."""
        return next((m.body.name for m in self.members if any(p is piece for p in m.body.pieces)), self.body.name)


def met(A, B, t: float | None, point=None):
    """What robot item ``A`` met at ``t`` when it met item ``B`` (both placed then), and its name: ``B`` itself, or
    for a stack the parts lying there at ``t`` (a :class:`View`; at the edge of a gripper's exemption, the parts of
    the intervals on both sides: never fewer than the sample was taken with) and the name of the one nearest ``A``
    (with ``point`` (3,), m, where the contact lies on ``B``: the one whose box is nearest it)."""
    st = getattr(B, "placed", None)
    if st is None or t is None:
        return B, B.body.name
    v = st.view(A, st.present(t, A.robot if A.body.kind == "gripper" else None, edges=False))
    if point is not None and v.members:
        return v, st.member(v.body.pieces[int(np.argmin(v.lows(np.asarray(point, float), 0.0)))])
    pb = nearest_pieces(A.body.pieces, v.body.pieces)[2] if v.members else None
    return v, (st.member(pb) if pb is not None else st.body.name)


def stacks(placed: list) -> list:
    """``placed`` (:func:`placed_parts`) as one :class:`Stack` per station, in the order of their first put."""
    by: dict = {}
    for pl in placed:
        by.setdefault(pl.body.owner, []).append(pl)
    out = []
    for owner, members in by.items():
        pieces = [p for m in members for p in m.body.pieces]
        name = BodyId.placed(members[0].body.name.owner, "placed")
        out.append(Stack(Body(name, "placed", pieces, None, owner, source=members[0].body.source), members))
    return out


def _resting(shape):
    """``shape`` shrunk by :data:`RESTING` on every face (a box, cylinder, sphere or capsule; a mesh as it is)."""
    if shape.kind == "box" and shape.size is not None:
        return shape.model_copy(update={"size": tuple(max(s - 2 * RESTING, 1e-6) for s in shape.size)})
    if shape.kind in ("cylinder", "capsule", "sphere") and shape.radius:
        upd = {"radius": max(shape.radius - RESTING, 1e-6)}
        if shape.length:
            upd["length"] = max(shape.length - (2 * RESTING if shape.kind == "cylinder" else 0.0), 1e-6)
        return shape.model_copy(update=upd)
    return shape


def part_shape(cell, part: str, product: str | None = None):
    """The `shape` of product part ``part`` (of ``product``, or of any), or None."""
    for p in cell.products:
        if product not in (None, p.name):
            continue
        for item in p.parts:
            if not isinstance(item, str) and item.name == part and item.shape is not None:
                return item.shape
    return None


def placed_parts(cell, tracks: dict, rbs: dict, gone: list | None = None) -> list[Placed]:
    """Every put of a part with a shape in the simulated cycle (``tracks``: sim.track.robot_tracks; ``rbs``: robot
    bodies), as :class:`Placed` bodies: parts put into a feeder (a pallet, a nest, a buffer, a machine). A part
    put at a bare target, on a conveyor or a rotating table is no body (where it goes is not modelled): ``gone``
    gets (robot, the frames its release touches, part, task) of each such put of a part with a shape."""
    # only stations keep what is put there (a bare target's part goes where the cell does not say); a conveyor or a
    # rotating table carries it away. A station holds as many as its places: the put that reuses a place finds it
    # empty (its part was taken, or the full pallet exchanged)
    places = {f.name: (f.pallet.count * f.pallet.n_places if f.pallet else f.capacity or max(1, len(f.picks)))
              for f in cell.feeders if f.table is None}
    exchanged = {f.name: f.capacity for f in cell.feeders if f.capacity and f.reload_time is not None}

    puts: dict = {}  # station -> [(time, robot, part, steps touching it after)]
    picks: dict = {}  # station -> [(grip time, robot, approach start)]
    for name, tr in tracks.items():
        ev = tr.events
        held = None
        for k, (a, b, st) in enumerate(ev):
            station = _station(st)
            if st.kind == "grip":
                held = (st.part, getattr(st, "product", None))
                if station is not None:
                    j = k
                    while j > 0 and _at(station, ev[j - 1][2]):
                        j -= 1
                    picks.setdefault(station, []).append((a, name, ev[j][0]))
            elif st.kind == "release":
                if station is not None and held is not None and held[0]:
                    j = i = k
                    while j + 1 < len(ev) and _at(station, ev[j + 1][2]):
                        j += 1
                    while i > 0 and _at(station, ev[i - 1][2]):
                        i -= 1
                    puts.setdefault(station, []).append((b, name, held[0], ev[j][1], ev[i][0], _frames(st), st.task))
                elif held is not None and held[0] and gone is not None and part_shape(cell, held[0]) is not None:
                    gone.append((name, (), held[0], st.task))
                held = None
    out = []
    for station, ps in puts.items():
        taken = sorted(picks.get(station, []))
        ps = sorted(ps)
        for n, (t, robot, part, left, _, touched, task) in enumerate(ps):
            shape = part_shape(cell, part, None)
            if shape is not None and station not in places and gone is not None:
                gone.append((robot, touched, part, task))
            if shape is None or station not in places:
                continue
            rb = rbs[robot]
            q = tracks[robot].q(t)
            H = rb.frames(np.asarray(q, float)[None])[0][len(rb.kin.chain.types)]  # the last link frame
            pieces = shape_pieces(_resting(shape), rb.tool_local)
            if not pieces:
                continue
            for p in pieces:
                p.place(H)
            body = Body(BodyId.placed(station, f"placed {part} {n + 1}"), "placed", pieces, None, f"{station} (placed)",
                        source="a placed part's `shape`, less 1 mm on every face (resting contact)")
            end, exempt = np.inf, [(robot, t, left)]
            C = exchanged.get(station)
            if C and (n // C + 1) * C < len(ps):  # a full pallet is exchanged once its last part is down: all go
                end = ps[(n // C + 1) * C - 1][3]
            elif n + places[station] < len(ps):  # until the put that reuses its place comes (the poses cycle)
                end = ps[n + places[station]][4]
            if n < len(taken):
                grip, who, came = taken[n]
                end = min(end, grip)
                exempt.append((who, came, grip))
            if end > t:
                out.append(Placed(body, t, end, exempt))
    return out


def unfollowed(cell, robot: str, touched: tuple, part: str) -> tuple[BodyId, str, str | None]:
    """What the check says of a part with a shape that ``robot`` puts where no station holds it (``touched``: the
    frames its release touches; collision.cycle: the PASS is qualified, CP316): the part, why it is no body after
    its release, and the conveyor or rotating table it is put on (None: a bare target)."""
    conveyor = next((c.name for c in cell.conveyors if c.name in touched), None)
    table = next((f.name for f in cell.feeders if f.table is not None and f.name in touched), None)
    if conveyor:
        where, why = f"on conveyor `{conveyor}`", "the conveyor carries it where the check does not follow"
    elif table:
        where, why = f"on rotating table `{table}`", "the table turns it where the check does not follow"
    else:
        where = f"at bare target `{touched[0]}`" if touched else "where no station is"
        why = "no station holds what is put there"
    return BodyId.of_robot(robot, f"part {part}"), f"the part it puts {where} is no collision body after its " \
                                                   f"release ({why})", conveyor or table


def _station(st) -> str | None:
    """The station a grip or release works at: the shortest name among the frames its step touches, up to its
    first dot (a put into FEEDER and a pick from FEEDER.PICK pair), never `world`; None where it touches none."""
    names = sorted((x.split(".")[0] for x in (st.touches or ()) if x != "world"), key=lambda x: (len(x), x))
    return names[0] if names else None


def _frames(st) -> tuple:
    """The frames step ``st`` touches (up to their first dot, `world` left out), the shortest name first."""
    return tuple(sorted({x.split(".")[0] for x in (st.touches or ()) if x != "world"}, key=lambda x: (len(x), x)))


def _at(station: str, st) -> bool:
    """Step ``st`` touches ``station``."""
    return any(x.split(".")[0] == station for x in (st.touches or ()))


def placed_key(items, a: float, b: float, robots) -> tuple:
    """What the placed parts add to the key of an interval [a, b] (collision.cycle: equal keys give equal outcomes):
    which are there and whether ``robots``' grippers may touch them (no two intervals with other parts lying about
    share an outcome)."""
    m = 0.5 * (a + b)
    return tuple((pl.body.name, any(r in robots and x <= m <= y for r, x, y in pl.exempt))
                 for it in items if getattr(it, "placed", None) is not None
                 for n, pl in enumerate(it.placed.members) if pl.start <= m <= pl.end and n not in it.placed.excluded)


def far_intervals(pairs: list, breaks, frames_at, variations, coeffs, rev, active, eps: float, sample=None, ev=None,
                  tol=None, need=None) -> tuple[dict, np.ndarray]:
    """The intervals of a robot's stack pairs that cannot hold their minimum (#37: a stack's pairs are cut at every
    put, so no interval repeats; most are spent far from the stack). ``pairs``: (robot item, stack) per pair;
    ``breaks`` (m,) s; ``frames_at(t)``: the robot's world link frames (n + 1, 4, 4) then, or (k, n + 1, 4, 4) at
    each of times t (k,); ``variations(A, B)``: the robot's moving joints' [C1] variations (k, n) over each
    [A_i, B_i] (arrays (k,)); ``coeffs`` (len(pairs), n): the pairs' [C1] coefficients; ``rev`` (n,): which joints
    are revolute;
    ``active(a, b)``: which pairs exist then; ``sample(t, s)``: pair s's distance at t as the check
    samples it (a lower bound of the true one); ``ev`` gets the number of distances taken here; ``tol(x)``: the
    tolerance (m) of the pairs' minima (collision.advance.figure_tolerance), ``need`` (len(pairs),) m: the clearance
    each is judged against (0: none). Returns (a, b) -> bool (len(pairs),): skip; and (len(pairs),) m the least
    proven lower bound of each pair over the intervals it left out (inf: none), for its outcome.

    One exact distance of the pair, U (taken where the bounds below are smallest, at a time the pair exists, in up to
    three intervals that are kept), bounds its true minimum from above: an interval proven farther than U (and ε)
    holds neither that minimum nor a contact, nor a lower bound below the pair's, so the check need not look there
    (its lowest sample would be no smaller). With ``tol``, one proven farther than U less :data:`SLACK` of its
    tolerance (and than ``need``) is left out too: the pair's sampled minimum x is at most U, so its bound there is
    at least x - tol(x) (x - tol(x) grows with x), and the check's figure stays within its tolerance with that bound
    taken into its lower bound (the second value returned).
    Over [a, b] a pair is at least as far apart as the least over the parts lying there of [C2]'s (g_a + g_b - L) / 2
    and [C9]'s bound along the gap (g: the gap of the robot body's box along the world axes to the part's, a lower
    bound of their distance: :func:`_lows`), on halves of the interval where the whole is not enough (at most
    :data:`SPLITS` times; a half whose end comes within U ends it). A robot's
    base never moves: over an interval it is as far from the parts as at its start (its sample there bounds it), and
    an interval with the parts of an earlier one adds nothing."""
    T = [float(t) for t in breaks]
    if len(T) < 2 or not pairs:
        return {}, np.full(len(pairs), np.inf)
    geo: dict = {}  # pair -> (its boxes, its threshold U)
    todo: list = []  # (pair, interval, a, b, d_a, d_b, parts mask): asked whether [C2] proves them far

    def exact(A, st, t, at) -> float:  # an upper bound of the pair's distance at t: the exact one (0 in contact)
        for p in A.body.pieces:
            p.place(frames_at(t)[A.body.link])
        A.pending = None
        d, pa, pb = nearest_pieces(A.body.pieces, st.view(A, at).body.pieces)[0]
        return 0.0 if d <= 0 else float(np.linalg.norm(pb - pa)) if pa is not None else float(d)

    skip = np.zeros((len(T) - 1, len(pairs)), bool)
    floor = np.full(len(pairs), np.inf)  # the least proven lower bound of each pair's intervals left out, below U
    count = 0
    FT = None
    acts: dict = {}

    def on_at(q: int) -> np.ndarray:  # which pairs exist over interval q (asked once per interval)
        got = acts.get(q)
        if got is None:
            got = acts[q] = np.asarray(active(T[q], T[q + 1]), bool)
        return got
    for s, (A, st) in enumerate(pairs):
        robot = A.robot if A.body.kind == "gripper" else None
        if A.body.link == 0 and sample is not None:
            first: dict = {}  # parts lying there -> (the first interval with them, its sample)
            for q, (a, b) in enumerate(zip(T[:-1], T[1:])):
                at = st.present_at(0.5 * (a + b), robot)
                if at and on_at(q)[s]:
                    if at in first:
                        skip[q, s] = True
                    else:
                        st.now = 0.5 * (a + b)  # what lies there over this interval (the sample's view)
                        first[at] = (q, sample(a, s))
                        count += 1
            if first:
                at, (q, _) = min(first.items(), key=lambda x: x[1][1])
                thr = max(exact(A, st, T[q], at), eps)
                count += 1
                for q, d in first.values():
                    skip[q, s] |= d > thr
            continue
        lo, hi, of = st.boxes()
        local = local_box(A.body)
        if not len(of) or local is None:
            continue
        box = (lo, hi, *local, A.body.link)
        if FT is None:  # the robot's link frames at every break (m, n + 1, 4, 4), once for all its pairs
            FT = frames_at(np.asarray(T))
        D, K = _gaps(box, FT, rev)  # (m, P), (m, P, n): the body's box at every break, to every part's
        least: dict = {}  # parts lying there -> their mask (P,), the least of D over them at every break (m,)
        ends = []  # (interval, its parts, their mask, d_a, d_b)
        for q, (a, b) in enumerate(zip(T[:-1], T[1:])):
            at = st.present_at(0.5 * (a + b), robot)
            if at:
                got = least.get(at)
                if got is None:
                    on = np.zeros(len(st.members), bool)
                    on[list(at)] = True
                    mask = on[of]
                    got = least[at] = (mask, np.where(mask, D, np.inf).min(axis=1).tolist())
                ends.append((q, at, got[0], got[1][q], got[1][q + 1]))
        U, tried, kept = math.inf, 0, set[int]()
        for q, at, _, da, db in sorted(ends, key=lambda x: min(x[3], x[4])):
            if len(kept) == 3 or tried == TRIES:  # the three nearest intervals where the pair exists (a part: held)
                break
            tried += 1
            if not on_at(q)[s]:
                continue
            kept.add(q)  # looked at: the exact distance U is sampled there
            U = min(U, exact(A, st, T[q] if da <= db else T[q + 1], at))
            count += 1
        thr = max(U - SLACK * tol(U), 0.0 if need is None else need[s], eps) \
            if tol is not None and eps < U < math.inf else max(U, eps)
        geo[s] = (box, thr, D, K)
        todo += [(s, q, T[q], T[q + 1], da, db, mask) for q, _, mask, da, db in ends
                 if min(da, db) > thr and on_at(q)[s] and q not in kept]  # where the pair is not, nothing to look at
    for q, s, v in _proven(todo, geo, frames_at, variations, coeffs, rev):
        skip[q, s] = True
        floor[s] = min(floor[s], v)
    if ev is not None:
        ev.append(count)
    return {(a, b): skip[q] for q, (a, b) in enumerate(zip(T[:-1], T[1:]))}, floor


def _gaps(box, F, rev, cols=None):
    """The gaps of a robot body's box along the world axes to the parts' boxes, and their [C9] factors: at link frames
    ``F`` (..., n + 1, 4, 4) (the robot's), ``box`` (the parts' lows and highs (P, 3), the body's box centre and half
    extents in its link frame, its link), ``rev`` (n,) which joints are revolute; ``cols`` (..., K) the parts to look
    at (default all). Returns g (..., P) the gaps' lengths (View.box_lows: lower bounds of the distances) and κ (...,
    P, n) of u = G / |G| (collision.directed.gap_certificate: the boxes, and the pieces in them, are |G| apart along
    u)."""
    lo, hi, c_l, h_l, link = box
    if cols is not None:
        lo, hi = lo[cols], hi[cols]
    c, h = turned_box(c_l, h_l, F[..., link, :, :])  # the body's box at every frame (..., 3)
    G = box_gaps(lo, hi, c[..., None, :], h[..., None, :])  # (..., P, 3): towards each part
    g = np.sqrt(np.einsum("...i,...i->...", G, G))
    dots = np.einsum("...ki,...ji->...kj", G / np.where(g > 0, g, 1.0)[..., None], F[..., 1:len(rev) + 1, :3, 2])
    return g, factors(dots, rev)


def _lows(ga, gb, ka, kb, cv, theta):
    """Lower bounds (..., P) of the distances over a span to each part from its gaps at the span's ends ``ga``, ``gb``
    (..., P) and their factors ``ka``, ``kb`` (..., P, n) (:func:`_gaps`), the span's [C1] terms ``cv`` (..., n)
    (collision.directed.c_terms) and θ (..., n) (collision.directed.turned): the largest of [C2]'s
    (g_a + g_b - L) / 2 and [C9]'s g - L_u from either end (L_u = Σ_j c_j min(1, κ_j + θ_j) V_j:
    collision.directed.side_bound)."""
    theta = theta[..., None, :]
    cvp = cv[..., None, :]
    with np.errstate(invalid="ignore"):
        along_a = np.sum(np.minimum(1.0, ka + theta) * cvp, axis=-1)
        along_b = np.sum(np.minimum(1.0, kb + theta) * cvp, axis=-1)
        low = np.maximum(np.maximum((ga + gb - cv.sum(axis=-1)[..., None]) / 2, ga - along_a), gb - along_b)
    return np.where(np.isnan(low), -np.inf, low)  # 0 x inf (a coefficient without bound, c = inf): nothing proven


def _proven(todo: list, geo: dict, frames_at, variations, C, rev) -> list:
    """The (interval, pair, lower bound m) of ``todo`` (far_intervals) that are proven farther than their pair's
    threshold, on halves where the whole is not enough (at most :data:`SPLITS` times): over a span, per part lying
    there, the larger of [C2]'s and [C9]'s bounds from the boxes' gaps (:func:`_lows`), the least over the parts; a
    span's bound is also the lesser of its halves'. All at once: one variation of every interval's 2^SPLITS pieces
    ([C1]: what a body moves over a span is at most the sum of what it moves over its pieces, so every half's V and the
    whole's are their pieces' sums), one forward kinematics of every point between; past the whole interval only the
    parts it did not prove far."""
    if not todo:
        return []
    n = 2 ** SPLITS
    ivs = sorted({(x[2], x[3]) for x in todo})
    row = {k: r for r, k in enumerate(ivs)}
    G = np.array([a + (b - a) * np.arange(n + 1) / n for a, b in ivs])  # (I, n + 1): every piece's ends
    G[:, 0], G[:, -1] = [a for a, _ in ivs], [b for _, b in ivs]
    V = variations(G[:, :-1].ravel(), G[:, 1:].ravel()).reshape(len(ivs), n, -1)  # (I, n, dof): each piece's moving joints' variations
    whole = V.sum(axis=1)
    out, deep = [], {}  # deep: pair -> (its intervals' rows in G (E,), their items, the parts near each (E, P), the
    # least bound of the others (E,))
    for s in sorted({x[0] for x in todo}):  # first the whole interval, part by part: those it proves far count no more
        mine = [x for x in todo if x[0] == s]
        r = np.array([row[(x[2], x[3])] for x in mine])
        q = np.array([x[1] for x in mine])
        _, thr, D, K = geo[s]
        low = _lows(D[q], D[q + 1], K[q], K[q + 1], c_terms(C[s], whole[r]), turned(whole[r], rev))
        there = np.array([x[6] for x in mine], bool)
        near = there & (low <= thr)
        rest = np.where(there & ~near, low, np.inf).min(axis=1)
        left = near.any(axis=1)
        out += [(x[1], s, float(v)) for x, v, f in zip(mine, rest, left) if not f]
        if SPLITS and left.any():
            deep[s] = (r[left], [x for x, f in zip(mine, left) if f], near[left], rest[left])
    if not deep:
        return out
    points = np.unique(G[np.unique(np.concatenate([r for r, _, _, _ in deep.values()]))])
    F = frames_at(points)  # (K, n + 1, 4, 4)
    for s, (r, mine, near, rest) in deep.items():
        box, thr, _, _ = geo[s]
        cols = np.zeros((len(r), int(near.sum(axis=1).max())), int)  # each interval's near parts, the first repeated
        for e, c in enumerate(near):
            got = np.flatnonzero(c)
            cols[e] = np.concatenate([got, np.full(cols.shape[1] - len(got), got[0])])
        g, kappa = _gaps(box, F[np.searchsorted(points, G[r])], rev, cols[:, None, :])  # (E, n + 1, K), (.., dof)
        Vs = V[r]
        low = None  # the level below's bounds (E, 2^(depth + 1))
        for depth in range(SPLITS, 0, -1):
            w, m = n >> depth, 1 << depth
            Vm = Vs.reshape(len(r), m, w, -1).sum(axis=2)  # (E, m, dof): each span's
            here = _lows(g[:, 0:n:w], g[:, w::w], kappa[:, 0:n:w], kappa[:, w::w], c_terms(C[s], Vm),
                         turned(Vm, rev)).min(axis=2)
            low = here if low is None else np.maximum(here, np.minimum(low[:, 0::2], low[:, 1::2]))
        assert low is not None  # SPLITS >= 1 here
        val = np.minimum(np.minimum(low[:, 0], low[:, 1]), rest)
        out += [(x[1], s, float(v)) for x, v in zip(mine, val) if v > thr]
    return out
