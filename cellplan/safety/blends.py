"""Blends as certified ([C7], docs/collision.md): every corner path a controller may take inside a blend region.

The timeline's check ([C2], safety.advance) certifies the simulated fly-by: the two moves superposed over their
overlap. A controller blends by its own rule (UR's blend sphere, ABB's zone, KUKA's approximation), so the
exported program is certified only when every corner path it may take is. The blend region of a corner is the
box, per joint, of the values the two moves take while the TCP is inside the blend sphere (radius r about the
corner): from where the incoming move enters the sphere to where the outgoing move leaves it. A corner path is
admissible when its configurations stay in that box. Each box is certified as a whole, for every body pair of
its robot, by the [C1] coefficients: at the box's centre q* a pair at (lower-bound) distance d is free over the
whole box when d > Σ_j c_j h_j (h the box's half widths), since a straight joint path from q* to any q in the
box varies joint j by at most h_j; otherwise the box is halved across the joint that weighs most, until every
pair is free, a centre is within ε (a contact of an admissible path), or the budget is spent (undecided: a
contact, never a pass).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kinematics.links import joint_variation_to_moving
from .bodies import nearest_pieces

BUDGET = 20000  # box centres per corner before the rest is counted as undecided contacts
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


def _sphere_crossing(kin, move, radius: float, at_end: bool) -> float:
    """The time (s, from the move's start) at which ``move``'s TCP crosses the sphere of ``radius`` about its end
    (``at_end``) or start: sampled, then bisected to 1e-9 s, the bracket's end outside the sphere (the stretch
    inside is never shortened)."""
    T = move.duration
    t = np.linspace(0.0, T, 161)
    p = kin.tcp(move.at(t)[0])[:, :3, 3]
    ref = p[-1] if at_end else p[0]
    inside = np.linalg.norm(p - ref, axis=1) <= radius
    if at_end:
        k = len(t) - 1
        while k > 0 and inside[k - 1]:
            k -= 1
        if k == 0:
            return 0.0
        out, inn = t[k - 1], t[k]
    else:
        k = 0
        while k < len(t) - 1 and inside[k + 1]:
            k += 1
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


def cartesian_paths(builder, q_in, q_c, q_out, n: int = 41) -> np.ndarray | None:
    """Joints (2m, dof) that bound sampled Cartesian corner paths from the TCP pose at ``q_in`` to the one at
    ``q_out``: cubic Bézier curves whose inner control points lie 1/3, 2/3 and all the way from each end towards the
    corner's TCP point, the orientation slerped from end to end or through the corner's, ``n`` poses each, solved on
    the arm configuration of ``q_in`` with each joint's turn nearest the pose before; the samples less and plus
    each joint's largest second difference. None when a pose has no solution (the legs' box stays as it is)."""
    from scipy.spatial.transform import Rotation, Slerp

    from ..kinematics import ik
    from ..sim.moves import branch_of

    kin = builder.kin
    H = kin.tcp(np.array([q_in, q_c, q_out], float))
    p0, pc, p3 = H[0, :3, 3], H[1, :3, 3], H[2, :3, 3]
    u = np.linspace(0.0, 1.0, n)[:, None]
    turns = [Slerp([0.0, 1.0], Rotation.from_matrix(H[[0, 2], :3, :3])),
             Slerp([0.0, 0.5, 1.0], Rotation.from_matrix(H[:, :3, :3]))]
    poses = []
    for alpha in (1 / 3, 2 / 3, 1.0):
        p1, p2 = p0 + alpha * (pc - p0), p3 + alpha * (pc - p3)
        P = (1 - u) ** 3 * p0 + 3 * u * (1 - u) ** 2 * p1 + 3 * u * u * (1 - u) * p2 + u ** 3 * p3
        for turn in turns:
            T = np.repeat(np.eye(4)[None], n, axis=0)
            T[:, :3, :3], T[:, :3, 3] = turn(u[:, 0]).as_matrix(), P
            poses.append(np.linalg.inv(kin.base) @ T)
    poses = np.concatenate(poses)
    chain = builder.chain
    results = ik.solve(chain, poses, reference=np.asarray(q_in, float))
    here = branch_of(chain, np.asarray(q_in, float))  # the arm configuration the corner keeps
    rev = np.asarray(chain.revolute, bool)
    lo, hi = np.asarray(chain.lower, float), np.asarray(chain.upper, float)
    out, q = [], np.asarray(q_in, float)
    for k, r in enumerate(results):
        if k % n == 0:
            q = np.asarray(q_in, float)
        sols = [x.joints for x in r.solutions if here and x.branch == here] or [x.joints for x in r.solutions]
        if not sols:
            return None
        S = np.array(sols, float)  # each solution's turn nearest to the pose before (the path is continuous)
        S = np.where(rev, S + 2 * np.pi * np.round((q - S) / (2 * np.pi)), S)
        ok = np.all((S >= lo - 1e-9) & (S <= hi + 1e-9), axis=1)
        if not ok.any():
            return None
        S = S[ok]
        q = S[int(np.argmin(np.max(np.abs(S - q), axis=1)))]
        out.append(q)
    out = np.array(out)
    # between two samples a smooth path bulges past them by about an eighth of its second difference: widened by
    # all of it, per joint
    bulge = np.abs(np.diff(out.reshape(-1, n, out.shape[1]), 2, axis=1)).max(axis=(0, 1))
    return np.concatenate([out - bulge, out + bulge])


def blend_corners(cell, res, tracks) -> list[Corner]:
    """Every blend region of the simulated cycle ``res``: a move that blends into the next move (its step's
    ``overlap`` > 0: the export writes its radius), with the larger radius of the two steps' tasks; regions whose
    stretches meet on one move (the blends at its two ends overlap) are merged into one box."""
    radius = {t.name: float(t.blend) for t in cell.tasks}
    out: list[Corner] = []
    cross: dict = {}  # (move, radius, at its end) -> the crossing time (moves are shared by units)
    paths: dict = {}  # (the two moves, the crossings) -> the joints of a Cartesian corner's sampled paths
    for name, tr in tracks.items():
        kin = res.builders[name].kin
        ev = list(tr.events)
        last = None  # (corner, the outgoing move's exit time) of the corner just made
        for (a0, a1, sa), (b0, b1, sb) in zip(ev[:-1], ev[1:]):
            if sa.move is None or sb.move is None or sa.duration <= 0 or sb.duration <= 0 or sa.overlap <= 0:
                last = None
                continue
            r = max(radius.get(sa.task, 0.0), radius.get(sb.task, 0.0))
            if r <= 0:
                last = None
                continue
            for mv, end in ((sa.move, True), (sb.move, False)):
                if (id(mv), r, end) not in cross:
                    cross[(id(mv), r, end)] = _sphere_crossing(kin, mv, r, end)
            ta, tb = cross[(id(sa.move), r, True)], cross[(id(sb.move), r, False)]
            lo_a, hi_a = joint_range(sa.move, ta, sa.duration)
            lo_b, hi_b = joint_range(sb.move, 0.0, tb)
            lo, hi = np.minimum(lo_a, lo_b), np.maximum(hi_a, hi_b)
            if "linear" in (sa.kind, sb.kind):  # a Cartesian corner: the joints of its sampled corner paths too
                key = (id(sa.move), id(sb.move), ta, tb)
                if key not in paths:
                    paths[key] = cartesian_paths(res.builders[name], sa.move.position(ta), sa.move.q1,
                                                 sb.move.position(tb))
                if paths[key] is not None:
                    lo, hi = np.minimum(lo, paths[key].min(axis=0)), np.maximum(hi, paths[key].max(axis=0))
            c = Corner(name, a0 + ta, b0 + tb, lo, hi, ((a0, a1, sa),
                       (b0, b1, sb)), (name, id(sa.move), id(sb.move), round(ta, 9), round(tb, 9)))
            if last is not None and last[0].steps[-1][0] == a0 and last[1] >= ta:  # blends overlap on this move
                p = last[0]
                c = Corner(name, p.start, c.end, np.minimum(p.lo, c.lo), np.maximum(p.hi, c.hi),
                           p.steps + c.steps[1:], p.key + c.key[1:])
                out[-1] = c
            else:
                out.append(c)
            last = (c, tb)
    return out


def certify_blends(cell, res, items, pairs, rbs, tracks, active, outcomes, eps: float) -> int:
    """[C7] Certify every blend region of the cycle for every pair of its robot (safety.cycle's ``items``,
    ``pairs``, ``rbs``, ``tracks``, ``active`` and ``outcomes``): a pair that an admissible corner path may bring
    within ``eps`` gets that contact in its outcome (at the time the incoming move enters the blend sphere) when
    it had none earlier. Returns the number of distance evaluations."""
    corners = blend_corners(cell, res, tracks)
    if not corners:
        return 0
    done: dict = {}  # corner key and active pairs -> [(pair, distance, points, certified)] of its solo pairs
    evaluations = 0
    for c in corners:
        on = np.ones(len(pairs), bool)
        for s0, s1, _ in c.steps:  # a pair exempt in either step (a station the tool may touch) is exempt here
            on &= active(s0, s1)
        ks = [k for k, (i, j) in enumerate(pairs) if on[k] and c.robot in (items[i].robot, items[j].robot)
              and items[j].body.kind != "device"]
        solo = [k for k in ks if {items[pairs[k][0]].robot, items[pairs[k][1]].robot} <= {None, c.robot}]
        cross = [k for k in ks if k not in set(solo)]
        key = c.key + (tuple(solo),)
        if key not in done:
            found, ev = _certify_box(c, solo, items, pairs, rbs, tracks, corners, eps)
            done[key] = found
            evaluations += ev
        hits = list(done[key])
        for other in sorted({items[i].robot for k in cross for i in pairs[k]} - {c.robot}):
            sub = [k for k in cross if other in (items[pairs[k][0]].robot, items[pairs[k][1]].robot)]
            okey = c.key + (tuple(sub), other, _window_key(other, c, tracks, corners))
            if okey not in done:
                done[okey], ev = _certify_box(c, sub, items, pairs, rbs, tracks, corners, eps, other)
                evaluations += ev
            hits += done[okey]
        for k, d, pts, certified in hits:
            o = outcomes[k]
            if o.contact_time is None or c.start < o.contact_time:
                o.contact_time, o.contact_distance, o.contact_points, o.certified = c.start, d, pts, certified
    return evaluations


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
    mine, theirs = {}, {}
    for k in ks:  # [C1] rows per pair: how far its bodies move for half widths h of the box (its robot's joints)
        A, B = items[pairs[k][0]], items[pairs[k][1]]
        if A.robot == B.robot:
            lo_b, hi_b = (A, B) if A.body.link <= B.body.link else (B, A)
            mine[k] = rb.relative_coefficients(lo_b.body, hi_b.body)
            theirs[k] = None
        else:
            me, it = (A, B) if A.robot == c.robot else (B, A)
            mine[k] = rb.coefficients(me.body)[None]
            theirs[k] = rbs[other].coefficients(it.body) if other is not None else None
    ochain = rbs[other].kin.chain if other is not None else None
    found, evaluations = [], 0
    olo, ohi = (None, None)
    if other is not None:
        olo, ohi, _ = _other_set(other, c.start, c.end, tracks, corners)
    stack = [(c.lo.astype(float), c.hi.astype(float), c.start, c.end, olo, ohi, list(ks))]
    while stack:
        lo, hi, t0, t1, olo, ohi, left = stack.pop()
        q, h = (lo + hi) / 2, (hi - lo) / 2
        hm = joint_variation_to_moving(chain, h)
        frames = {c.robot: rb.frames(q[None])[0]}
        if other is not None:
            qo, ho = (olo + ohi) / 2, (ohi - olo) / 2
            hom = joint_variation_to_moving(ochain, ho)
            frames[other] = rbs[other].frames(qo[None])[0]
        keep, weight, oweight = [], np.zeros(len(h)), 0.0
        for k in left:
            A, B = items[pairs[k][0]], items[pairs[k][1]]
            Ms = mine[k] @ hm
            r = int(np.argmin(Ms))
            Mo = float(theirs[k] @ hom) if theirs[k] is not None else 0.0
            M = float(Ms[r]) + Mo
            d, pa, pb = _distance(A, B, frames, M)
            evaluations += 1
            if d <= eps:
                found.append((k, float(d), (pa, pb), True))
            elif d > M:
                continue
            elif evaluations >= BUDGET:
                found.append((k, float(d), (pa, pb), False))  # undecided: a contact, never a pass
            else:
                keep.append(k)
                weight += _per_joint(chain, mine[k][r], h)
                if theirs[k] is not None:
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
        stack.append((b_lo, hi, t0, t1, olo, ohi, keep))
        stack.append((lo, a_hi, t0, t1, olo, ohi, keep))
    return found, evaluations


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
