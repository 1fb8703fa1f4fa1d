"""The bodies of a cell as convex collision geometry (python-fcl), for the certified collision check.

Every body is a set of convex pieces whose distances (fcl's direction, the pieces' exact
separation along it: collision.bounds, [C6]) are lower bounds of the true distance: primitives
as they are, meshes by convex pieces that cover them ([C3],
collision.convex; made once per file, cached in the process and, when the caller gives a
store, between runs). Robots: per link the URDF collision meshes, else the
cell's `links` shapes, else a capsule along the link (`collision.link_radius`); the
gripper's `shapes` on the flange; the part it holds (its product `shape`, the part
frame at the TCP). Environment: obstacles, fences (walls of their height and
`collision.fence_thickness`), conveyors (belt volume: `width`, 50 mm deep under the
path), feeders (their `shapes`, a rotating table's disc), forbidden zones.
See docs/collision.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Literal, Sequence

import numpy as np

from .. import transforms as tf
from . import bounds as _B
from .ids import BodyId
from ..kinematics import links as KL
from ..kinematics.chain import RobotKinematics
from ..kinematics.robot import robot_kinematics
from ..model import frames as F
from ..model import schema as S

if TYPE_CHECKING:
    from .convex import Pieces

BELT_DEPTH = 0.05  # m under the conveyor path
BELT_WIDTH = 0.3  # m when a conveyor has no `width`
TABLE_THICKNESS = 0.03  # m: a rotating table's disc, under its frame
_HULLS: dict[tuple[str, float, float], list[tuple[np.ndarray, np.ndarray, str]]] = {}
Store = Callable[[str, Callable[[], "Pieces"], Callable[["Pieces"], "Pieces"]], "Pieces"]
_STORE: Store | None = None  # (key, build, verify) -> pieces: the caller's store of decompositions (cache.py)


def use_store(store: Store | None) -> None:
    """Keep mesh decompositions between runs: ``store(key, build, verify)`` returns the pieces stored under ``key``
    (the mesh file's SHA-256 and the method) when ``verify`` accepts them, or builds and stores them; None: this
    process only."""
    global _STORE
    _STORE = store


CORE = 1e-12  # m: the radius of a capsule's core segment in fcl
# a robot's body (its link, gripper, held part), the environment's, a safety device's or a part placed at a station
BodyKind = Literal["link", "gripper", "part", "obstacle", "fence", "conveyor", "feeder", "zone", "device", "placed"]


@dataclass
class Piece:
    """One convex piece: an fcl geometry placed by ``local`` (4, 4) in its body's frame."""

    geom: object
    local: np.ndarray
    gr: float  # m: the piece lies within this distance of its own origin
    obj: Any = None  # its fcl.CollisionObject (fcl is imported lazily)
    hull: np.ndarray | None = None  # (N, 3) m: a convex piece's vertices in its own frame

    inflate: float = 0.0  # m: the piece is its fcl object grown by this (a capsule: its core segment)
    prim: tuple | None = None  # ("segment", half-length, radius) or ("box", half-extents): collision.primitives
    # [C6] its exact support (collision.bounds): points (k, 4) homogeneous in its frame, a ball and a disc radius
    skind: str = ""  # hull | box | segment | cylinder
    pts: np.ndarray | None = None
    ball: float = 0.0
    disc: float = 0.0
    half: tuple = (0.0, 0.0, 0.0)  # a box's half sides; a segment's or cylinder's half-length as the last
    M3: np.ndarray | None = None  # (3, 4): where it is placed (world), its frame's rows
    Ml: list | None = None  # M3 as lists (collision.bounds.extent), made when first needed after a placement
    label: str = ""  # a mesh's piece: what a contact calls it ("convex piece 3 of 12", a slab hull: meshpieces)

    def __post_init__(self):
        import fcl

        geom = self.geom
        sup: tuple[str, Sequence[float] | np.ndarray]  # collision.bounds.support_data's kind and dims
        if isinstance(geom, fcl.Sphere):
            self.prim = ("segment", 0.0, float(geom.radius))
            sup = ("sphere", (geom.radius,))
        elif isinstance(geom, fcl.Capsule):
            self.prim = ("segment", float(geom.lz) / 2, float(geom.radius))
            sup = ("capsule", (geom.radius, geom.lz))
        elif isinstance(geom, fcl.Box):
            self.prim = ("box", np.asarray(geom.side, dtype=float) / 2)
            sup = ("box", geom.side)
        elif isinstance(geom, fcl.Cylinder):
            sup = ("cylinder", (geom.radius, geom.lz))
        elif self.hull is not None:
            sup = ("hull", self.hull)
        else:
            raise ValueError(f"a {type(geom).__name__} piece needs its vertices (hull) for its distance bounds")
        self.skind, self.pts, self.ball, self.disc, self.half = _B.support_data(*sup)
        self.M3 = np.asarray(self.local, float)[:3]
        if isinstance(geom, fcl.Capsule) and geom.radius > CORE:
            # [C1] a capsule is its axis segment grown by its radius, and so is its distance to anything: fcl's
            # GJK on the round capsule stops up to 0.09 mm long (tests/test_collision.py), on the segment it is
            # exact, and the samples of the certified check must never exceed the true distance
            self.inflate = float(geom.radius) - CORE
            geom = fcl.Capsule(CORE, geom.lz)
        self.obj = fcl.CollisionObject(geom, fcl.Transform(self.local[:3, :3], self.local[:3, 3]))

    @property
    def radius(self) -> float:
        """m: the piece lies within this distance of its body frame's origin."""
        return float(np.linalg.norm(self.local[:3, 3])) + self.gr

    def place(self, H) -> None:
        """Put the piece where its body frame is: ``H`` (4, 4) in the world, m."""
        self.place_world(H @ self.local)

    def place_world(self, M) -> None:
        """Put the piece at ``M`` (4, 4), world, m: its own frame, not its body's."""
        import fcl

        self.M3, self.Ml = M[:3], None
        self.obj.setTransform(fcl.Transform(M[:3, :3], M[:3, 3]))


def piece_distance(pa: Piece, pb: Piece, req) -> tuple:
    """[C6] A proven lower bound (m) of the distance of two placed pieces and a point on each (world) whose
    distance is an upper bound, the two within collision.bounds.gap (``req``: an fcl.DistanceRequest with nearest
    points). fcl's closest points, a capsule's core grown by its radius (:attr:`Piece.inflate`), give the
    direction; the bound is the pieces' exact separation along it (fcl's own number runs long on hulls), refined
    by GJK on the exact supports when it is not within the gap. When they overlap or cannot be told apart from
    touching: 0 and a contact point (unsigned distances: fcl's signed distance can loop forever on coincident
    spheres)."""
    import fcl

    r = fcl.DistanceResult()
    d = fcl.distance(pa.obj, pb.obj, req, r)
    if d <= 0:
        c = fcl.CollisionResult()
        fcl.collide(pa.obj, pb.obj, fcl.CollisionRequest(num_max_contacts=1, enable_contact=True), c)
        p = np.array(c.contacts[0].pos) if c.contacts else None
        return 0.0, p, p
    p1, p2 = r.nearest_points  # fresh arrays of this result (never changed in place below)
    zx, zy, zz = (p2 - p1).tolist()
    g = math.sqrt(zx * zx + zy * zy + zz * zz)
    if g > 0:
        ux, uy, uz = zx / g, zy / g, zz / g
        if pa.inflate:  # a capsule's core segment: its surface lies `inflate` out
            p1 = p1 + pa.inflate * np.array((ux, uy, uz))
        if pb.inflate:
            p2 = p2 - pb.inflate * np.array((ux, uy, uz))
        up = g - pa.inflate - pb.inflate
        low = -_B.extent(pb, -ux, -uy, -uz) - _B.extent(pa, ux, uy, uz) if up > 0 else 0.0
    else:
        up = low = 0.0
    gap = _B.GAP_ABS + _B.GAP_REL * up
    if up > 0 and up - low > gap:  # the bound is not within the gap: tightened
        if pa.skind == pb.skind == "box":  # two boxes: their faces' normals first (cartons side by side)
            low = max(low, _B.face_separation(pa, pb))
        if {pa.skind, pb.skind} == {"segment", "box"}:  # [C5] exact in closed form (GJK's refinement costs more)
            low, p1, p2 = _B.closed_distance(pa, pb)
            up = math.dist(p1, p2) if low > 0 else 0.0
        elif up - low > gap:
            low, up, p1, p2 = _B.refine(pa, pb, p1, p2, low)
    if up <= 0 or low <= 0:
        p = (p1 + p2) / 2
        return 0.0, p, p
    return min(low, up), p1, p2


_REQ = None  # the fcl.DistanceRequest of every nearest-pieces query (made once)


def distance_request():
    """The fcl.DistanceRequest (nearest points) of every nearest-pieces query, made once."""
    global _REQ
    if _REQ is None:
        import fcl

        _REQ = fcl.DistanceRequest(enable_nearest_points=True)
    return _REQ


def nearest_pieces(pieces_a, pieces_b, low_b=None) -> tuple:
    """[C6] The nearest pair of two bodies' placed pieces: (piece_distance's (lower bound, point on A, point on B),
    piece of A, piece of B), the first pair found in contact as soon as one is; a pair whose pieces' spheres lie
    farther apart than the best so far is skipped (it cannot be nearer; the pairs are taken nearest spheres first).
    ``low_b`` (len(pieces_b),): optional lower bounds (m) of the distance of all of A to each piece of B, a
    tighter skip. ((inf, None, None), None, None) without pieces."""
    req = distance_request()
    best, which = (math.inf, None, None), (None, None)
    nb = len(pieces_b)
    order, lows = _B.sphere_order(pieces_a, pieces_b, low_b)  # once a pair's spheres lie beyond the best, the rest do
    for k, low in zip(order, lows):
        if low >= best[0]:
            break
        pa, pb = pieces_a[k // nb], pieces_b[k % nb]
        got = piece_distance(pa, pb, req)
        if got[0] <= 0:
            return got, pa, pb
        if got[0] < best[0]:
            best, which = got, (pa, pb)
    return (best, *which)


@dataclass(init=False)
class Body:
    """A named rigid body: convex pieces, and for a robot body the link frame it rides on."""

    name: BodyId  # who it is (collision.ids); str(name): the name every report prints
    kind: BodyKind
    pieces: list
    link: int | None  # robot bodies: the link frame index
    owner: str | None  # robot bodies: the robot; environment: the element name; placed: "STATION (placed)"
    skeleton: bool  # capsules along the kinematic skeleton (no URDF mesh, no `links` shapes)
    source: str  # which geometry this is, for people (docs/collision.md: never skipped silently)
    radius: float  # ρ: a sphere about the body frame's origin holds every piece

    def __init__(self, name: BodyId | str, kind: BodyKind, pieces: list | None = None, link: int | None = None,
                 owner: str | None = None, skeleton: bool = False, source: str = ""):
        self.name = name if isinstance(name, BodyId) else BodyId.element(name)  # a bare name: an element's
        self.kind, self.pieces, self.link, self.owner, self.skeleton, self.source = (
            kind, [] if pieces is None else pieces, link, owner, skeleton, source)
        self.radius = max((p.radius for p in self.pieces), default=0.0)


def _covering(path: str, scale: float, tolerance: float | None = None) -> list:
    """The covering convex pieces ([C3]) of the mesh file at ``path``, scaled: [(vertices (N, 3), triangles)] with
    what each is called (collision.meshpieces: slabs, or a concave mesh cut at ``tolerance``)."""
    from . import meshpieces as MP

    tolerance = MP.TOLERANCE if tolerance is None else tolerance
    key = (path, scale, tolerance)
    if key not in _HULLS:
        from ..model import meshes

        digest = meshes.sha256(path)

        def build():
            return MP.build(meshes.load(path), tolerance)

        def verify(pieces):  # a stored entry is trusted only when it still contains the mesh (else: rebuilt)
            return MP.verify(pieces, meshes.triangles(path))  # a binary STL without the mesh library

        unit = _STORE(MP.cache_key(digest, tolerance), build, verify) if _STORE is not None else build()
        _HULLS[key] = [(v * scale, f, name) for (v, f), name in zip(unit, MP.labels(unit))]
    return _HULLS[key]


def convex_piece(verts, faces, local, label: str = "") -> Piece:
    """A convex piece from hull vertices (N, 3) m and triangles (M, 3), placed by ``local`` (4, 4)."""
    import fcl

    flat = np.hstack([np.full((len(faces), 1), 3), faces]).ravel()
    return Piece(fcl.Convex(verts, len(faces), flat), local, float(np.linalg.norm(verts, axis=1).max()),
                 hull=np.asarray(verts, float), label=label)


def shape_pieces(shape: S.Shape, H, skipped: list | None = None, label: BodyId | None = None,
                 tolerance: float | None = None) -> list[Piece]:
    """The convex pieces of a cell shape placed by ``H`` (4, 4) in its owner's frame (a mesh's cut at ``tolerance``:
    `collision.decomposition_tolerance`); none when a mesh cannot load (then ``(label, why)`` goes to ``skipped``)."""
    import fcl

    local = H @ F.pose_matrix(shape.pose)
    r, length = shape.radius, shape.length  # each kind has its own fields: the schema requires them (Shape)
    if shape.kind == "box":
        assert shape.size is not None
        sx, sy, sz = shape.size
        return [Piece(fcl.Box(sx, sy, sz), local, math.sqrt(sx * sx + sy * sy + sz * sz) / 2)]
    if shape.kind == "sphere":
        assert r is not None
        return [Piece(fcl.Sphere(r), local, r)]
    if shape.kind == "cylinder":
        assert r is not None and length is not None
        return [Piece(fcl.Cylinder(r, length), local, math.hypot(r, length / 2))]
    if shape.kind == "capsule":
        assert r is not None and length is not None
        return [Piece(fcl.Capsule(r, length), local, r + length / 2)]
    assert shape.file is not None  # a mesh
    try:
        return [convex_piece(v, f, local, name) for v, f, name in
                _covering(shape.file, shape.scale * (1e-3 if shape.mesh_units == "mm" else 1.0), tolerance)]
    except (ValueError, OSError) as exc:
        if skipped is not None and label is not None:
            skipped.append((label, f"mesh {shape.file}: {exc}; that shape is not checked"))
        return []


def _pieces(n: int) -> str:
    return f"{n} convex piece{'s' if n != 1 else ''}"


def _describe(shapes, pieces) -> str:
    return f"{', '.join(sorted({s.kind for s in shapes}))} ({_pieces(len(pieces))})"


def capsule_between(a, b, radius: float, H=None) -> Piece | None:
    """A capsule from point ``a`` to ``b`` (3,) in a body frame (further placed by ``H``); None when they coincide."""
    import fcl

    a, b = np.asarray(a, float), np.asarray(b, float)
    L = float(np.linalg.norm(b - a))
    if L < 1e-6:
        return None
    local = tf.make_transform(tf.rotation_z_to((b - a) / L), (a + b) / 2)
    if H is not None:
        local = H @ local
    return Piece(fcl.Capsule(radius, L), local, L / 2 + radius)


# --------------------------------------------------------------------------- #
# robots


@dataclass
class RobotBodies:
    """A robot's bodies and the coefficients of their motion bounds ([C1])."""

    name: str
    kin: RobotKinematics
    bodies: list  # Body per link frame that has geometry, then the gripper (on the last link)
    coeff: np.ndarray  # (n + 1, n): L_k = coeff[k] @ V (moving joints)
    rho: np.ndarray  # (n + 1,)
    tool_local: np.ndarray  # TCP in the last link frame (4, 4)
    adjacent: set = field(default_factory=set)  # pairs of body indices never checked against each other
    skipped: list = field(default_factory=list)  # (body, why): geometry that could not be used
    unmodelled: list = field(default_factory=list)  # (body, what): parts of the robot without geometry
    flange_local: np.ndarray | None = None  # the flange in the last link frame (4, 4)

    def frames(self, q) -> np.ndarray:
        """World link frames (N, n + 1, 4, 4) for joint values ``q`` (N, dof)."""
        return self.kin.base @ KL.link_frames(self.kin.chain, q)

    def part_body(self, shape: S.Shape | None, label: str) -> Body | None:
        """The held part as a body on the last link (its frame at the TCP), or None without a shape."""
        if shape is None:
            return None
        bid = BodyId.of_robot(self.name, f"part {label}")
        ps = shape_pieces(shape, self.tool_local, self.skipped, bid)
        if not ps:
            return None
        return Body(bid, "part", ps, len(self.kin.chain.types), self.name,
                    source="the part's `shape`: " + _describe([shape], ps))

    def tcp_coefficients(self) -> np.ndarray:
        """[C1] (n,) coefficients of the TCP point's motion bound L = c @ V: the link lengths from each revolute
        joint's axis out to the TCP (1 for a prismatic joint)."""
        return self._last_link_coefficients(float(np.linalg.norm(self.tool_local[:3, 3])))

    def line_coefficients(self) -> np.ndarray:
        """[C1] (n,) coefficients of any point of the tool's line from the flange to the TCP (each within the farther
        end's distance of the last link frame's origin)."""
        f = self.flange_local if self.flange_local is not None else np.eye(4)
        return self._last_link_coefficients(max(float(np.linalg.norm(self.tool_local[:3, 3])),
                                                float(np.linalg.norm(f[:3, 3]))))

    def _last_link_coefficients(self, radius: float) -> np.ndarray:
        """[C1] (n,) coefficients of any point within ``radius`` of the last link frame's origin."""
        n = len(self.kin.chain.types)
        rho = np.zeros(n + 1)
        rho[n] = radius
        return KL.axis_radii(self.kin.chain, rho)[n]

    def coefficients(self, body: Body, after: int = 0) -> np.ndarray:
        """[C1] (n,) coefficients of ``body``'s motion bound L = c @ V over the moving joints' variations V;
        with ``after`` = m, its motion relative to link m (the joints after m only: a self pair)."""
        k = body.link
        n = len(self.kin.chain.types)
        if k is None or k == 0:
            return np.zeros(n)
        extra = max(body.radius - self.rho[k], 0.0)
        rev = np.array([t == "R" for t in self.kin.chain.types])
        j = np.arange(n)
        c = self.coeff[k] + np.where(rev & (j < k), extra, 0.0)
        return np.where(j >= after, c, 0.0)

    def relative_coefficients(self, lo: Body, hi: Body) -> np.ndarray:
        """[C1] (f, n): per link frame f between ``lo``'s link m and ``hi``'s link k, the coefficients of the two
        bodies' motions relative to link f (lo by joints m+1..f seen backwards, hi by joints f+1..k). The
        distance of a self pair does not depend on the frame it is watched from, so each row bounds the pair's
        relative motion and the smallest of them may be used (f = m: lo stands still)."""
        m, k = lo.link, hi.link
        assert m is not None and k is not None  # a robot's bodies ride on its links
        rows = []
        for f in range(m, k):
            back = KL.reverse_axis_radii(self.kin.chain, m, max(lo.radius, float(self.rho[m])))
            back[f:] = 0.0  # joints after f move hi, not lo
            rows.append(back + self.coefficients(hi, after=f))
        return np.array(rows)


def robot_bodies(cell: S.Cell, robot: S.Robot) -> RobotBodies:
    """The collision bodies of ``robot`` in ``cell`` and their motion-bound coefficients."""
    kin = robot_kinematics(robot, cell)
    ch = kin.chain
    n = len(ch.types)
    tol = cell.collision.decomposition_tolerance
    per_link: list[list[Piece]] = [[] for _ in range(n + 1)]
    names = [f"link{k}" for k in range(n + 1)]
    given, told = {}, {}
    for lg in robot.links:
        k = lg.link if isinstance(lg.link, int) else (list(ch.names).index(lg.link) + 1 if lg.link in ch.names else None)
        if k is not None and 0 <= k <= n and lg.shapes:
            given[k], told[k] = lg.shapes, getattr(lg, "source", "")  # a maker's meshes name their source (#41)
    urdf_done = False
    source: dict = {}
    skipped: list = []
    urdf_skipped: list = []
    if robot.kinematics is not None and robot.kinematics.urdf is not None and not given:
        import os

        from ..model import urdf as U

        u = robot.kinematics.urdf
        offsets = KL.urdf_link_offsets(u.file, u.base_link, u.tip_link, u.package_dirs, ch)
        for g in U.link_geometry(str(u.file), tuple(u.package_dirs), set(offsets)):
            if g.role != "collision":
                continue
            k, off = offsets[g.link]
            local = off @ g.origin
            names[k] = g.link
            pieces, why = _urdf_pieces(g, local, tol)
            if why:
                urdf_skipped.append((BodyId.of_robot(robot.name, g.link), why))
            per_link[k] += pieces
            if pieces:
                what = f"mesh {os.path.basename(g.file)}" if g.kind == "mesh" and g.file is not None else g.kind
                source.setdefault(k, []).append(f"{what} ({_pieces(len(pieces))})")
            urdf_done = urdf_done or bool(pieces)
    then = "that geometry is not checked" if urdf_done else "the links are checked as skeleton capsules instead"
    skipped += [(what, f"{why}; {then}") for what, why in urdf_skipped]
    for k in range(n + 1):
        if k in given:
            per_link[k] = [p for s in given[k]
                           for p in shape_pieces(s, np.eye(4), skipped, BodyId.of_robot(robot.name, f"link{k}"), tol)]
            source[k] = [f"{told[k]}, {_pieces(len(per_link[k]))}" if told[k] else
                         "`links` shapes: " + _describe(given[k], per_link[k])]
        elif not urdf_done:  # along the joint axis (a DH `d`), then across to the next joint (`a`)
            nxt = ch.fixed[k][:3, 3]
            mid = np.array([0.0, 0.0, nxt[2]])
            for a, b in ((np.zeros(3), mid), (mid, nxt)):
                p = capsule_between(a, b, cell.collision.link_radius)
                if p is not None:
                    per_link[k].append(p)
            source[k] = [f"capsules on the kinematic skeleton, {cell.collision.link_radius * 1e3:.0f} mm (an "
                         "approximation, not an enclosure: give `links:` shapes or a URDF)"]
    flange = ch.fixed[n]
    gripper = cell.gripper(robot.tool.gripper) if robot.tool.gripper in {g.name for g in cell.grippers} else None
    bodies = [Body(BodyId.of_robot(robot.name, names[k]), "link", ps, k, robot.name,
                   skeleton=k not in given and not urdf_done,
                   source=("URDF collision " if urdf_done and k not in given else "") + "; ".join(source.get(k, [])))
              for k, ps in enumerate(per_link) if ps]
    unmodelled = [(BodyId.of_robot(robot.name, names[k]), "no collision geometry in the URDF: not checked")
                  for k, ps in enumerate(per_link) if not ps and urdf_done and k not in given]
    if gripper is not None:
        gid = BodyId.of_robot(robot.name, gripper.name)
        ps = [p for s in gripper.shapes for p in shape_pieces(s, flange, skipped, gid, tol)]
        if ps:
            bodies.append(Body(gid, "gripper", ps, n, robot.name,
                               source="the gripper's `shapes`: " + _describe(gripper.shapes, ps)))
        elif not gripper.shapes:
            unmodelled.append((gid, "the gripper has no `shapes`: not checked"))
    rho = np.zeros(n + 1)
    for b in bodies:
        k = b.link
        assert k is not None  # a robot's bodies ride on its links
        rho[k] = max(float(rho[k]), b.radius)
    coeff = KL.axis_radii(ch, rho)
    rb = RobotBodies(robot.name, kin, bodies, coeff, rho, flange @ kin.tool, skipped=skipped, unmodelled=unmodelled,
                     flange_local=np.asarray(flange, float))
    # adjacent links (consecutive bodies along the chain) and the gripper with the last link are never checked
    links = [(i, b.link) for i, b in enumerate(bodies) if b.kind == "link" and b.link is not None]  # (index, link)
    for (i0, _), (i1, _) in zip(links, links[1:]):
        rb.adjacent.add((i0, i1))
    for i, b in enumerate(bodies):
        if b.kind == "gripper":
            for j, k in links:
                if k >= n - 1:
                    rb.adjacent.add((j, i))
    return rb


def _urdf_pieces(g, local, tolerance: float | None = None) -> tuple[list[Piece], str | None]:
    """(pieces, why none) of one URDF <collision> element."""
    import fcl

    if g.kind == "mesh":
        if g.file is None:
            return [], "a <mesh> without a file it can read"
        s = g.scale or (1.0,)
        scale = float(s[0]) if len(s) == 1 or (len(set(s)) == 1) else None
        if scale is None:
            return [], f"mesh {g.file}: a non-uniform scale {tuple(s)} (not supported)"
        try:
            return [convex_piece(v, f, local, name) for v, f, name in _covering(g.file, scale, tolerance)], None
        except (ValueError, OSError) as exc:
            return [], f"mesh {g.file}: {exc}"
    if g.kind == "box":
        return [Piece(fcl.Box(*g.size), local, float(np.linalg.norm(g.size)) / 2)], None
    if g.kind == "cylinder":
        r, L = g.size
        return [Piece(fcl.Cylinder(r, L), local, math.hypot(r, L / 2))], None
    return [Piece(fcl.Sphere(g.size[0]), local, g.size[0])], None


# --------------------------------------------------------------------------- #
# the environment


def environment(cell: S.Cell, skipped: list | None = None) -> list[Body]:
    """The fixed bodies of ``cell`` in the world frame (their pieces placed once); ``skipped`` gets
    (element, why) of the shapes that could not be used."""
    import fcl

    table = F.frame_table(cell)
    out = []
    for o in cell.obstacles:
        H = F.world_pose(cell, o.pose, table)
        base = S.Shape.model_construct(**{**o.__dict__, "pose": S.Pose()})
        ps = shape_pieces(base, H, skipped, BodyId.element(o.name), cell.collision.decomposition_tolerance)
        if ps:
            out.append(Body(BodyId.element(o.name), "obstacle", ps, owner=o.name))
    t = cell.collision.fence_thickness
    for fe in cell.safety.fences:
        ps = []
        for (x0, y0), (x1, y1) in zip(fe.path, fe.path[1:]):
            L = math.hypot(x1 - x0, y1 - y0)
            if L <= 0:
                continue
            H = tf.make_transform(tf.rot_z(math.atan2(y1 - y0, x1 - x0))[:3, :3], ((x0 + x1) / 2, (y0 + y1) / 2,
                                                                                     fe.height / 2))
            ps.append(Piece(fcl.Box(L, t, fe.height), H, math.sqrt(L * L + t * t + fe.height ** 2) / 2))
        if ps:
            out.append(Body(BodyId.element(fe.name), "fence", ps, owner=fe.name))
    for c in cell.conveyors:
        H0 = F.world_pose(cell, c.pose, table)
        ps = []
        for pa, pb in zip(c.path, c.path[1:]):
            a, b = np.asarray(pa, float), np.asarray(pb, float)
            L = float(np.linalg.norm(b - a))
            if L <= 0:
                continue
            d = (b - a) / L
            R = np.column_stack([d, np.cross([0, 0, 1.0], d) if abs(d[2]) < 0.99 else [0, 1.0, 0], [0, 0, 0]])
            R[:, 1] /= np.linalg.norm(R[:, 1])
            R[:, 2] = np.cross(R[:, 0], R[:, 1])
            mid = (a + b) / 2 - R[:, 2] * BELT_DEPTH / 2
            w = c.width or BELT_WIDTH
            ps.append(Piece(fcl.Box(L, w, BELT_DEPTH), H0 @ tf.make_transform(R, mid),
                            math.sqrt(L * L + w * w + BELT_DEPTH ** 2) / 2))
        if ps:
            out.append(Body(BodyId.element(c.name), "conveyor", ps, owner=c.name))
    for f in cell.feeders:
        H = F.world_pose(cell, f.pose, table)
        ps = [p for s in f.shapes
              for p in shape_pieces(s, H, skipped, BodyId.element(f.name), cell.collision.decomposition_tolerance)]
        if f.table is not None:
            r = f.table.radius * 1.25
            ps.append(Piece(fcl.Cylinder(r, TABLE_THICKNESS), H @ tf.trans((0, 0, -TABLE_THICKNESS / 2)),
                            math.hypot(r, TABLE_THICKNESS / 2)))
        if ps:
            out.append(Body(BodyId.element(f.name), "feeder", ps, owner=f.name))
    return out


def zone_bodies(cell: S.Cell, rule: str) -> list[Body]:
    """The zones of ``rule`` as bodies (boxes, and prisms by their polygon's convex hull), world frame."""
    import fcl

    table = F.frame_table(cell)
    out = []
    for z in cell.safety.zones:
        if z.rule != rule:
            continue
        H = F.resolve(cell, z.relative_to, table) if z.relative_to not in (None, "world") else np.eye(4)
        if z.box is not None:
            lo, hi = np.asarray(z.box[0]), np.asarray(z.box[1])
            p = Piece(fcl.Box(*(hi - lo)), H @ tf.trans((lo + hi) / 2), float(np.linalg.norm(hi - lo)) / 2)
        else:
            z0, z1 = z.z if z.z else (0.0, 2.5)
            poly = np.asarray(z.polygon, float)
            verts = np.vstack([np.column_stack([poly, np.full(len(poly), z0)]),
                               np.column_stack([poly, np.full(len(poly), z1)])])
            import trimesh

            h = trimesh.convex.convex_hull(verts)
            c = verts.mean(axis=0)
            p = convex_piece(np.asarray(h.vertices) - c, np.asarray(h.faces), H @ tf.trans(c))
        out.append(Body(BodyId.element(z.name), "zone", [p], owner=z.name))
    return out


DEVICE_HEIGHT = 3.0  # m: devices are walls from the floor up, so the distance to them is horizontal
DEVICE_THICKNESS = 0.0  # m: a device is its plane (a rectangle): the distance to it is the plane's, not a face's
