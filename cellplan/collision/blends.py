"""Blends as certified ([C7], docs/collision.md): every corner path a controller may take inside a blend region.

The timeline's check ([C2], collision.advance) certifies the simulated fly-by: the two moves superposed over their
overlap. A controller blends by its own rule (UR's blend sphere, ABB's zone, KUKA's approximation), so the
exported program is certified only when every corner path it may take is. The blend region of a corner is the
box, per joint, of the values the two moves take while the TCP is inside the blend sphere (radius r about the
corner): from where the incoming move enters the sphere to where the outgoing move leaves it. A corner path is
admissible when its configurations stay in that box. Each box is certified as a whole, for every body pair of
its robot, by the [C1] coefficients: at the box's centre q* a pair at (lower-bound) distance d is free over the
whole box when d > Σ_j c_j h_j (h the box's half widths), since a straight joint path from q* to any q in the
box varies joint j by at most h_j; otherwise the box is halved across the joint that weighs most, until every
pair is free, a centre is within ε (a contact of an admissible path), or the budget is spent (undecided: a
contact, never a pass). A corner with a linear leg is a Cartesian corner: its box is the one collision.corners proves to
hold every controller corner path ([C8]), and inside it only configurations a corner path may take count. A safety
device's pairs read the regions too (their smallest distance, to the figure's tolerance; else a CP319 note).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..kinematics.links import joint_variation_to_moving
from ..sim.moves import sphere_samples
from .bodies import nearest_pieces
from . import directed
from .directed import nearest_of, revolute, side_bound
from .ids import BodyId

BUDGET = 20000  # box centres per corner before the rest is counted as undecided contacts
DEVICE_BUDGET = 300  # box centres per corner and device pair before its figure is qualified instead
SAMPLES = 64  # samples of each move's stretch inside the blend sphere (the range between them is bounded)


@dataclass
class Corner:
    """A blend region of one robot: its box of joint values and the controller's window (s) in the timeline."""

    robot: str
    start: float  # s: the incoming move's TCP enters the blend sphere
    end: float  # s: the outgoing move's TCP leaves it
    lo: np.ndarray  # (dof,) the box of joint values
    hi: np.ndarray
    steps: tuple  # the timeline entries (start, end, step) of the moves it joins
    key: tuple  # equal keys: the same box (the same moves, entered and left at the same times)
    label: str = ""  # the corner as a finding names it: its steps and the blend radius
    why: str = ""  # not empty: a Cartesian corner whose box is not proven ([C8]) and why
    sets: tuple = ()  # per corner it joins, its collision.corners.CornerSet (None: no pruning): where its paths are
    seen: dict = field(default_factory=dict, repr=False, compare=False)  # boxes already asked (empty)

    @property
    def content(self) -> tuple:
        """What a pair's outcome over the corner's box depends on, beyond the pair and the parts lying there: the
        robot, the box and where in it the paths are (equal for a corner and its reverse, proven as one)."""
        return self.robot, self.lo.tobytes(), self.hi.tobytes(), tuple(id(s) for s in self.sets)

    def _askable(self, lo, hi) -> bool:
        """Whether the [C8] pruning may be asked of the box: every corner has its set, and the box is less than half
        the region's width (the bounds would not tell)."""
        return bool(self.sets) and all(s is not None for s in self.sets) and not np.any(
            hi - lo > 0.5 * (self.hi - self.lo) + 1e-12)

    def empty(self, lo, hi) -> bool:
        """True when no corner path has a configuration in the box [lo, hi] (⊆ the region's box): then no pair
        there needs a bound."""
        if not self._askable(lo, hi):
            return False
        self.prime([(lo, hi)])
        return self.seen[(lo.tobytes(), hi.tobytes())]

    def prime(self, boxes) -> None:
        """Ask :meth:`empty` of the boxes ``boxes`` [(lo, hi)] at once (one batched [C8] evaluation per corner it
        joins instead of one per box)."""
        todo = [(lo, hi) for lo, hi in boxes if self._askable(lo, hi) and (lo.tobytes(), hi.tobytes()) not in self.seen]
        if not todo:
            return
        got = np.ones(len(todo), bool)
        for s in self.sets:
            got &= s.empty_many(np.array([lo for lo, _ in todo]), np.array([hi for _, hi in todo]))
        for (lo, hi), e in zip(todo, got):
            self.seen[(lo.tobytes(), hi.tobytes())] = bool(e)

    def admits(self, q) -> bool:
        """True when a corner path may take the configuration ``q`` (in the region's box)."""
        return not self.sets or any(s is None or s.admits(q) for s in self.sets)


def _sphere_crossing(kin, move, radius: float, at_end: bool) -> float:
    """The time (s, from the move's start) at which ``move``'s TCP crosses the sphere of ``radius`` about its end
    (``at_end``) or start: sampled, then bisected to 1e-9 s, the bracket's end outside the sphere (the stretch
    inside is never shortened)."""
    T = move.duration
    t, k, ref = sphere_samples(kin, move, radius, at_end, 160)
    if at_end:
        if k == 0:
            return 0.0
        out, inn = t[k - 1], t[k]
    else:
        if k == len(t) - 1:
            return T
        out, inn = t[k + 1], t[k]
    for _ in range(6):  # each round: the bracket sampled at 33 points (batched), the crossing kept inside it
        if abs(out - inn) < 1e-9:
            break
        u = np.linspace(out, inn, 33)
        ins = np.linalg.norm(kin.tcp(move.at(u)[0])[:, :3, 3] - ref, axis=1) <= radius
        m = int(np.argmax(ins)) if ins.any() else len(u) - 1  # the first sample inside, from the outside end
        m = max(m, 1)
        out, inn = u[m - 1], u[m]
    return float(out)


def joint_range(move, ta: float, tb: float, n: int = SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """Bounds (lo, hi) of every joint of ``move`` over [ta, tb] (times from its start): the samples' range widened
    by what a joint may overshoot between two samples, (V − |Δq|)/2 with V its [C1] variation there."""
    t = np.linspace(ta, tb, n + 1)
    q = move.at(t)[0]
    if n == 0 or tb <= ta:
        return q.min(axis=0), q.max(axis=0)
    V = move.sample_variations(t, q)
    a, b = q[:-1], q[1:]
    slack = np.maximum(V - np.abs(b - a), 0.0) / 2
    return (np.minimum(a, b) - slack).min(axis=0), (np.maximum(a, b) + slack).max(axis=0)


def _label(steps, r: float) -> str:
    names = " → ".join(f"`{s.step}`" for _, _, s in steps)
    task = steps[0][2].task
    return f"the corner {names}{'' if task in (None, 'program') else f' of task `{task}`'}, blend {r * 1e3:g} mm"


def _fly_bys(cell, tracks):
    """Each fly-by of the simulated tracks: (robot, (a0, a1, sa), (b0, b1, sb), radius) of a move that blends into
    the next (its step's ``overlap`` > 0), with the larger blend radius of the two steps' tasks; None between two
    moves that do not (the robot waited at the point: a controller stops there)."""
    radius = {t.name: float(t.blend) for t in cell.tasks}
    for name, tr in tracks.items():
        ev = list(tr.events)
        for (a0, a1, sa), (b0, b1, sb) in zip(ev[:-1], ev[1:]):
            if sa.move is None or sb.move is None or sa.duration <= 0 or sb.duration <= 0 or sa.overlap <= 0 \
                    or b0 >= a1 - 1e-9:
                yield None
                continue
            r = max(radius.get(sa.task, 0.0), radius.get(sb.task, 0.0))
            yield (name, (a0, a1, sa), (b0, b1, sb), r) if r > 0 else None


def blend_corners(cell, res, tracks, rbs=None) -> list[Corner]:
    """Every blend region of the simulated cycle ``res``: a move that blends into the next move (its step's
    ``overlap`` > 0: the export writes its radius), with the larger radius of the two steps' tasks; regions whose
    stretches meet on one move (the blends at its two ends overlap) are merged into one box. A corner with a
    linear leg gets the proven box of its Cartesian corner paths ([C8], collision.corners: a corner and its
    reverse are proven once); ``rbs``: the robots' bodies (collision.bodies.robot_bodies), made when not given."""
    from .bodies import robot_bodies
    from .corners import cartesian_boxes

    rbs = dict(rbs or {})
    cross: dict = {}  # (move, radius, at its end) -> the crossing time (moves are shared by units)
    flys: list[tuple | None] = []  # per fly-by: (robot, (a0, a1, sa), (b0, b1, sb), ta, tb, lo, hi, key of its Cartesian corner)
    todo: dict = {}  # robot -> {key of a Cartesian corner: (legs, corner, lo, hi)}, in the order met
    for fly in _fly_bys(cell, tracks):
        if fly is None:
            flys.append(None)
            continue
        name, (a0, a1, sa), (b0, b1, sb), r = fly
        kin = res.builders[name].kin
        for mv, end in ((sa.move, True), (sb.move, False)):
            if (id(mv), r, end) not in cross:
                cross[(id(mv), r, end)] = _sphere_crossing(kin, mv, r, end)
        ta, tb = cross[(id(sa.move), r, True)], cross[(id(sb.move), r, False)]
        lo_a, hi_a = joint_range(sa.move, ta, sa.duration)
        lo_b, hi_b = joint_range(sb.move, 0.0, tb)
        lo, hi = np.minimum(lo_a, lo_b), np.maximum(hi_a, hi_b)
        key = None
        if "linear" in (sa.kind, sb.kind):  # a Cartesian corner: the proven box of its corner paths ([C8])
            key = (id(sa.move), id(sb.move), ta, tb)
            todo.setdefault(name, {}).setdefault(key, ([(sa.move, ta, sa.duration), (sb.move, 0.0, tb)],
                                                       sa.move.q1, lo, hi))
        flys.append((name, (a0, a1, sa), (b0, b1, sb), r, ta, tb, lo, hi, key))
    paths: dict = {}  # (robot, key) -> a Cartesian corner's proven box (lo, hi, why, set)
    for name, got in todo.items():
        if name not in rbs:
            rbs[name] = robot_bodies(cell, cell.robot(name))
        for key, box in zip(got, cartesian_boxes(res.builders[name], rbs[name], list(got.values()))):
            paths[(name, key)] = box
    out: list[Corner] = []
    last = None  # (corner, the outgoing move's exit time) of the corner just made
    for fly in flys:
        if fly is None:
            last = None
            continue
        name, (a0, a1, sa), (b0, b1, sb), r, ta, tb, lo, hi, key = fly
        if last is not None and last[0].robot != name:
            last = None
        why, cset = "", None
        if key is not None:
            lo, hi, why, cset = paths[(name, key)]
        steps = ((a0, a1, sa), (b0, b1, sb))
        c = Corner(name, a0 + ta, b0 + tb, lo, hi, steps, (name, id(sa.move), id(sb.move), round(ta, 9),
                   round(tb, 9)), _label(steps, r), why, (cset,))
        if last is not None and last[0].steps[-1][0] == a0 and last[1] >= ta:  # blends overlap on this move
            p = last[0]
            steps = p.steps + c.steps[1:]
            c = Corner(name, p.start, c.end, np.minimum(p.lo, c.lo), np.maximum(p.hi, c.hi), steps,
                       p.key + c.key[1:], _label(steps, r), "; ".join(w for w in (p.why, c.why) if w),
                       p.sets + c.sets)
            out[-1] = c
        else:
            out.append(c)
        last = (c, tb)
    return out


@dataclass
class BlendResult:
    """What the blend regions added: distance evaluations, each contact's corner (pair index -> its label), and
    the Cartesian corners whose box is not proven ((what, why), for the report's qualification, CP316), and the
    safety devices whose figure does not cover a corner's paths ((what, why): CP316 warnings on the figure)."""

    evaluations: int = 0
    corner_of: dict = field(default_factory=dict)
    unproven: list = field(default_factory=list)
    figures: list = field(default_factory=list)
    corners: list = field(default_factory=list)  # the blend regions (Corner), for a run again of some pairs


def certify_blends(cell, res, items, pairs, rbs, tracks, active, outcomes, eps: float,
                   offsets=None, corners=None) -> BlendResult:
    """[C7] Certify every blend region of the cycle for every pair of its robot (collision.cycle's ``items``,
    ``pairs``, ``rbs``, ``tracks``, ``active`` and ``outcomes``): a pair that an admissible corner path may bring
    within ``eps`` gets that contact in its outcome (at the time the incoming move enters the blend sphere) when
    it had none earlier; a pair with a safety device gets the smallest distance over the region as its lower
    bound when that is smaller (ISO 13855 reads the corner paths too), to 0.05 mm + 1 % of the actual distance
    (``offsets``: per pair the stopping distance the actual distance is less, NaN for none; ``corners``: the regions
    of an earlier call, for pairs run again)."""
    out = BlendResult()
    corners = out.corners = blend_corners(cell, res, tracks, rbs) if corners is None else corners
    if not corners:
        return out
    done: dict = {}  # corner key and active pairs -> [(pair, distance, points, certified)] of its solo pairs
    seen: set = set()
    nearest: dict = {}  # a device's body -> the smallest distance sampled over all its pairs (one figure)
    for k, (_, j) in enumerate(pairs):
        if items[j].body.kind == "device":
            name = items[j].body.name
            nearest[name] = min(nearest.get(name, np.inf), float(outcomes[k].min_distance))
    for c in corners:
        if c.why and (c.robot, c.label) not in seen:
            seen.add((c.robot, c.label))
            out.unproven.append((BodyId.of_robot(c.robot, c.label), c.why))
        on = np.ones(len(pairs), bool)
        for s0, s1, _ in c.steps:  # a pair exempt in either step (a station the tool may touch) is exempt here
            on &= active(s0, s1)
        mine = [k for k, (i, j) in enumerate(pairs) if on[k] and c.robot in (items[i].robot, items[j].robot)]
        ks = [k for k in mine if items[pairs[k][1]].body.kind != "device"]
        devices = [k for k in mine if items[pairs[k][1]].body.kind == "device" and items[pairs[k][0]].robot == c.robot]
        for k in devices:
            dkey = c.content + ("device", k)
            name = items[pairs[k][1]].body.name
            if dkey not in done:
                off = 0.0 if offsets is None or not np.isfinite(offsets[k]) else float(offsets[k])
                done[dkey], nearest[name], ev = _device_minimum(c, k, items, pairs, rbs, nearest[name], off)
                out.evaluations += ev
            o = outcomes[k]
            if done[dkey] is not None:
                o.lower_bound = min(float(o.lower_bound), done[dkey])
            elif (c.robot, c.label, name) not in seen:  # not bounded: the figure is qualified, never silent
                seen.add((c.robot, c.label, name))
                out.figures.append((BodyId.of_robot(c.robot, c.label),
                                    f"its corner paths' distance to `{name}` was not bounded within "
                                    f"{DEVICE_BUDGET:,} evaluations: the ISO 13855 figure reads the simulated path "
                                    "there"))
        solo = [k for k in ks if {items[pairs[k][0]].robot, items[pairs[k][1]].robot} <= {None, c.robot}]
        cross = [k for k in ks if k not in set(solo)]
        hits = []
        for group, parts in _by_stack(c, solo, items, pairs):  # a corner repeats with the same parts lying about
            key = c.content + (tuple(group), parts)
            if key not in done:
                done[key], ev = _certify_box(c, group, items, pairs, rbs, tracks, corners, eps)
                out.evaluations += ev
            hits += done[key]
        for other in sorted({items[i].robot for k in cross for i in pairs[k]} - {c.robot}):
            sub = [k for k in cross if other in (items[pairs[k][0]].robot, items[pairs[k][1]].robot)]
            okey = c.key + (tuple(sub), other, _window_key(other, c, tracks, corners))
            if okey not in done:
                done[okey], ev = _certify_box(c, sub, items, pairs, rbs, tracks, corners, eps, other)
                out.evaluations += ev
            hits += done[okey]
        for k, d, pts, certified in hits:
            o = outcomes[k]
            if o.contact_time is None or c.start < o.contact_time:
                o.contact_time, o.contact_distance, o.contact_points, o.certified = c.start, d, pts, certified
                out.corner_of[k] = c.label
    return out


def _by_stack(c: Corner, ks, items, pairs) -> list:
    """Pairs ``ks`` in two groups, each with what its outcome over corner ``c`` depends on beyond the corner's moves:
    those with a station's placed parts and which parts lie there over the corner (``c`` repeats a corner of an
    earlier unit only where they are the same: the stack grows), and the others (nothing more)."""
    st = [k for k in ks if items[pairs[k][1]].placed is not None]
    parts = tuple(items[pairs[k][1]].placed.present_over(
        c.start, c.end, items[pairs[k][0]].robot if items[pairs[k][0]].body.kind == "gripper" else None) for k in st)
    return [(g, p) for g, p in (([k for k in ks if k not in set(st)], ()), (st, parts)) if g]


def _device_minimum(c: Corner, k, items, pairs, rbs, best: float, off: float) -> tuple[float | None, float, int]:
    """A lower bound of pair ``k``'s distance (a robot body and a safety device) over the corner paths of ``c``,
    to within 0.05 mm + 1 % of the actual distance (less ``off``: the figure's tolerance) of the smallest one known
    (``best``: the simulated path's over the device's pairs, or a corner path's), by the [C7] bound d − M over
    halved boxes (boxes no corner path enters left out); None when DEVICE_BUDGET evaluations did not do it. Also
    the smallest distance known after, and the evaluations."""
    A, B = items[pairs[k][0]], items[pairs[k][1]]
    rb = rbs[c.robot]
    chain = rb.kin.chain
    coef = rb.coefficients(A.body)
    best = float(best) if np.isfinite(best) else np.inf
    lower, evaluations = np.inf, 0
    stack = [(c.lo.astype(float), c.hi.astype(float))]
    while stack:
        lo, hi = stack.pop()
        if c.empty(lo, hi):  # no corner path there ([C8])
            continue
        if evaluations >= DEVICE_BUDGET:
            return None, best, evaluations
        q, h = (lo + hi) / 2, (hi - lo) / 2
        hm = joint_variation_to_moving(chain, h)
        frames = {c.robot: rb.frames(q[None])[0]}
        d = _distance(A, B, frames, np.inf)[0]
        evaluations += 1
        if d < best and c.admits(q):  # a distance a corner path takes
            best = float(d)
        bound = float(d) - float(np.sum(coef * hm))
        enough = best - (5e-5 + 0.01 * max(best - off, 0.0))  # within the figure's tolerance of the smallest known
        if bound < enough:  # [C9]: the box's motion along the nearest direction
            bound = max(bound, _directed(A, B, frames, rb, coef, hm))
        if bound >= enough or not np.any(h > 1e-12):
            lower = min(lower, bound)
            continue
        j = int(np.argmax(_per_joint(chain, coef, h)))
        a_hi, b_lo = hi.copy(), lo.copy()
        a_hi[j] = b_lo[j] = q[j]
        c.prime([(b_lo, hi), (lo, a_hi)])  # both halves' [C8] question at once
        stack += [(b_lo, hi), (lo, a_hi)]
    return max(lower, 0.0) if np.isfinite(lower) else lower, best, evaluations


def _window_key(robot: str, c: Corner, tracks, corners) -> tuple:
    """What decides where ``robot`` may be over ``c``'s window: its moves active then (and where in them), else its
    pose, and its own blend regions that overlap the window (and where). Equal keys: equal sets, shifted in time."""
    tr = tracks[robot]
    act = tuple((id(s.move), round(c.start - s.start, 9), round(c.end - s.start, 9)) for s in tr.segments
                if s.start < c.end and s.end > c.start)
    pose = () if act else tuple(np.round(tr.q((c.start + c.end) / 2), 12))
    own = tuple((o.key, round(o.start - c.start, 9)) for o in corners
                if o.robot == robot and o.start <= c.end and o.end >= c.start)
    return act, pose, own, round(c.end - c.start, 9)


def _other_set(robot: str, t0: float, t1: float, tracks, corners) -> tuple[np.ndarray, np.ndarray, bool]:
    """(lo, hi) bounds of every configuration another robot may have over [t0, t1]: its simulated path (its value
    at the middle ± its [C1] variation over the interval) and its own blend regions that overlap the interval; and
    whether one of those covers the whole interval (then halving the time does not shrink the set)."""
    tr = tracks[robot]
    q, V = tr.q((t0 + t1) / 2), tr.variation(t0, t1)
    lo, hi = q - V, q + V
    covered = False
    for o in corners:
        if o.robot == robot and o.start <= t1 and o.end >= t0:
            lo, hi = np.minimum(lo, o.lo), np.maximum(hi, o.hi)
            covered = covered or (o.start <= t0 and o.end >= t1)
    return lo, hi, covered


def _certify_box(c: Corner, ks, items, pairs, rbs, tracks, corners, eps, other: str | None = None):
    """Subdivide ``c``'s box (and, for pairs with ``other``'s bodies, the window's time and the other robot's set)
    until every pair of ``ks`` is proven free or has a contact: [(pair, distance, points, certified)] of the
    contacts, and the number of distance evaluations."""
    if not ks:
        return [], 0
    rb = rbs[c.robot]
    chain = rb.kin.chain
    mine: dict[int, np.ndarray] = {}
    theirs: dict[int, np.ndarray] = {}  # the pairs with ``other``'s bodies: the rows of its joints
    for k in ks:  # [C1] rows per pair: how far its bodies move for half widths h of the box (its robot's joints)
        A, B = items[pairs[k][0]], items[pairs[k][1]]
        if A.robot == B.robot:
            lo_b, hi_b = (A, B) if A.body.link <= B.body.link else (B, A)
            mine[k] = rb.relative_coefficients(lo_b.body, hi_b.body)
        else:
            me, it = (A, B) if A.robot == c.robot else (B, A)
            mine[k] = rb.coefficients(me.body)[None]
            if other is not None:
                theirs[k] = rbs[other].coefficients(it.body)
    found, evaluations = [], 0
    if other is not None:
        ochain = rbs[other].kin.chain
        olo, ohi, _ = _other_set(other, c.start, c.end, tracks, corners)
    else:  # no other robot: never read
        ochain, olo, ohi = chain, np.empty(0), np.empty(0)
    stack = [(c.lo.astype(float), c.hi.astype(float), c.start, c.end, olo, ohi, list(ks))]
    while stack:
        lo, hi, t0, t1, olo, ohi, left = stack.pop()
        if c.empty(lo, hi):  # no corner path there ([C8])
            continue
        q, h = (lo + hi) / 2, (hi - lo) / 2
        hm = joint_variation_to_moving(chain, h)
        frames = {c.robot: rb.frames(q[None])[0]}
        if other is not None:
            qo, ho = (olo + ohi) / 2, (ohi - olo) / 2
            hom = joint_variation_to_moving(ochain, ho)
            frames[other] = rbs[other].frames(qo[None])[0]
        keep, weight, oweight = [], np.zeros(len(h)), 0.0
        admitted = None  # whether a corner path may take the centre (asked once, when a pair touches there)
        for k in left:
            A, B = items[pairs[k][0]], items[pairs[k][1]]
            if B.placed is not None:  # a station's stack: the parts lying there at any time of the corner
                B = B.placed.view(A, B.placed.present_over(t0, t1, A.robot if A.body.kind == "gripper" else None))
                if not B.members:
                    continue
            Ms = mine[k] @ hm
            r = int(np.argmin(Ms))
            tk = theirs.get(k)
            Mo = float(tk @ hom) if tk is not None else 0.0
            M = float(Ms[r]) + Mo
            d, pa, pb = _distance(A, B, frames, M)
            evaluations += 1
            if d <= eps and admitted is None:
                admitted = h.max() <= 1e-9 or c.admits(q)
            if d <= eps and admitted:  # a configuration a corner path may take
                found.append((k, float(d), (pa, pb), True))
            elif d > M:
                continue
            elif d > eps and B.robot is None and tk is None and _directed(A, B, frames, rb, mine[k][r], hm) > 0:
                continue  # [C9]: the box moves its body less along the direction it is nearest the fixed one in
            elif evaluations >= BUDGET:
                found.append((k, float(d), (pa, pb), False))  # undecided: a contact, never a pass
            else:
                keep.append(k)
                weight += _per_joint(chain, mine[k][r], h)
                if tk is not None:
                    oweight = max(oweight, Mo)
        if not keep:
            continue
        j = int(np.argmax(weight))
        if other is not None and oweight > weight[j]:
            _, _, covered = _other_set(other, t0, t1, tracks, corners)
            if not covered and t1 - t0 > 1e-6:  # the other robot's path over half the time
                tm = (t0 + t1) / 2
                for a, b in ((tm, t1), (t0, tm)):
                    slo, shi, _ = _other_set(other, a, b, tracks, corners)
                    slo, shi = np.maximum(slo, olo), np.minimum(shi, ohi)
                    if np.all(slo <= shi):
                        stack.append((lo, hi, a, b, slo, shi, keep))
                continue
            w = _per_joint(ochain, np.sum([theirs[k] for k in keep], axis=0), ho)
            i = int(np.argmax(w))
            a_hi, b_lo = ohi.copy(), olo.copy()
            a_hi[i] = b_lo[i] = qo[i]
            stack.append((lo, hi, t0, t1, b_lo, ohi, keep))
            stack.append((lo, hi, t0, t1, olo, a_hi, keep))
            continue
        a_hi, b_lo = hi.copy(), lo.copy()
        a_hi[j] = b_lo[j] = q[j]
        c.prime([(b_lo, hi), (lo, a_hi)])  # both halves' [C8] question at once
        stack.append((b_lo, hi, t0, t1, olo, ohi, keep))
        stack.append((lo, a_hi, t0, t1, olo, ohi, keep))
    return found, evaluations


def _directed(A, B, frames, rb, coef, hm) -> float:
    """[C9] (collision.directed) over a box of joint values with moving half widths ``hm`` about the configuration
    ``frames`` were placed at: a lower bound of the distance of robot body ``A`` and fixed body ``B`` (its pieces
    placed there by :func:`_distance`), -inf when no direction is known (in contact; no pieces)."""
    if not directed.ENABLED:
        return -np.inf
    cert = nearest_of(A, B, frames, rb)[1]
    return -np.inf if cert is None else side_bound(cert, coef, hm, revolute(rb.kin.chain.types))


def _per_joint(chain, row, h) -> np.ndarray:
    """The weight of each independent joint in a pair's bound: its half width times its coefficient (through the
    coupling of the moving joints)."""
    if chain.coupling is None:
        return row * h
    return (np.abs(chain.coupling).T @ row) * h


def _place(it, frames) -> None:
    if it.robot is not None:
        H = frames[it.robot][it.body.link]
        for p in it.body.pieces:
            p.place(H)


def _distance(A, B, frames, bound: float):
    """A lower bound of the distance of ``A`` and ``B`` at ``frames`` and a point on each (None when only the
    bodies' bounding spheres were needed: farther apart than ``bound``)."""
    ca = frames[A.robot][A.body.link][:3, 3]
    if B.robot is not None:
        cb = frames[B.robot][B.body.link][:3, 3]
        lb = float(np.linalg.norm(ca - cb)) - A.body.radius - B.body.radius
    else:
        cs = np.array([p.M3[:, 3] for p in B.body.pieces]).reshape(-1, 3)
        rs = np.array([p.gr for p in B.body.pieces])
        lb = float(np.min(np.linalg.norm(cs - ca, axis=1) - rs)) - A.body.radius
    if lb > bound:
        return lb, None, None
    _place(A, frames)
    _place(B, frames)
    return nearest_pieces(A.body.pieces, B.body.pieces)[0]
