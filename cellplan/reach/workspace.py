"""Workspace models (method.md §4): reachable and dexterous workspace as voxel grids.

The reachable workspace is built by sampling joint space within the limits and
marking the voxels the TCP visits. When joint 1 turns about the base z axis
(articulated arms, SCARA, cylindrical and polar robots) the workspace is a
solid of revolution: joints 2..n are sampled in the plane of joint 1 and the
(ρ, z) section is swept through the range of joint 1, which needs far fewer
samples for the same resolution. Other chains (gantries) are sampled on a grid
of joint values. Small gaps between samples are closed by one step of binary
closing.

The dexterous workspace holds the voxels where a set of tool orientations is
attainable; its value is the fraction of the set reached (the dexterity). The
default set is every tool-z direction within a cone around the base -z axis
(tool pointing down). Dexterity is computed by inverse kinematics at the voxel
centres (on a coarser grid when the workspace is large, then carried to the fine
grid) and is rotation-symmetric for robots whose joint 1 turns about z.

Everything is in the robot's base frame, SI units. :func:`cache_key` names a
model by a hash of the TCP chain and the settings; :mod:`cellplan.cache`
stores it. The builders are in :mod:`cellplan.reach.workspace_build`.
"""

from __future__ import annotations

import hashlib
import io
import math
import zipfile
from dataclasses import asdict, dataclass, field

import numpy as np

from ..kinematics import chain as K
from ..kinematics import ik
from ..kinematics.ik_analytic import any_perpendicular

CACHE_VERSION = 4
MAX_DECOMPRESSED = 2 * 1024 ** 3  # bytes: a cache entry that would expand beyond this is refused


@dataclass(frozen=True)
class Settings:
    """How a workspace model is built: voxel size (m), joint samples, the orientation set of the dexterity, seed."""
    resolution: float = 0.02  # m
    samples: int = 1_500_000  # joint-space samples (symmetric case: of joints 2..n)
    cone_half_angle: float | None = None  # dexterity set: tool z within this cone (None: see effective_cone) ...
    cone_axis: tuple[float, float, float] = (0.0, 0.0, -1.0)  # ... around this base-frame direction
    cone_rings: int = 2  # rings of directions inside the cone (plus its axis)
    dexterity_points: int = 60_000  # at most this many positions get IK per direction
    seed: int = 0

    def effective_cone(self, chain: K.Chain) -> float | None:
        """The cone half-angle used: the stated one; by default 30° for robots with five or more joints,
        and None (the tool keeps the one direction its structure allows) for fewer."""
        if self.cone_half_angle is not None:
            return self.cone_half_angle
        return math.radians(30.0) if chain.dof >= 5 else None

    def directions(self, half_angle: float) -> np.ndarray:
        """Unit tool-z directions of the orientation set (base frame)."""
        axis = np.asarray(self.cone_axis, dtype=float)
        axis /= np.linalg.norm(axis)
        dirs = [axis]
        if half_angle > 0 and self.cone_rings > 0:
            u = any_perpendicular(axis)
            v = np.cross(axis, u)
            for k in range(1, self.cone_rings + 1):
                a = half_angle * k / self.cone_rings
                m = 6 * k
                for j in range(m):
                    phi = 2 * math.pi * j / m
                    dirs.append(math.cos(a) * axis + math.sin(a) * (math.cos(phi) * u + math.sin(phi) * v))
        return np.array(dirs)


@dataclass
class Workspace:
    """A voxel model in the robot base frame.

    ``reachable`` is a bool grid; ``dexterity`` a float32 grid (fraction of the
    orientation set reached, 0 outside). Voxel (i, j, k) has its centre at
    ``origin + (i, j, k) * resolution``.
    """

    origin: np.ndarray
    resolution: float
    reachable: np.ndarray
    dexterity: np.ndarray
    settings: Settings
    symmetric: bool = False
    planar: bool = False
    plane_axis: np.ndarray | None = None  # planar chains: the common joint axis
    area_grid: np.ndarray | None = None  # planar chains: 2D bool grid in the plane
    area_origin: np.ndarray | None = None
    max_reach: float = 0.0  # m, largest horizontal TCP distance from the base z axis seen
    max_distance: float = 0.0  # m, largest TCP distance from the base origin seen
    natural_orientation: bool = False  # dexterity not computed: the structure fixes the tool direction
    _edt: np.ndarray | None = field(default=None, repr=False)
    cut: np.ndarray | None = field(default=None, repr=False)  # bool grid: voxels the cell took out (:func:`in_cell`)
    # rotation-symmetric chains as built (not kept in to_bytes): the (ρ, z) section and its first z, for dexterity
    _section: np.ndarray | None = field(default=None, repr=False)
    _section_z0: float = field(default=0.0, repr=False)

    # -- numbers --------------------------------------------------------------- #

    @property
    def voxel_volume(self) -> float:
        """Volume of one voxel (m³)."""
        return self.resolution ** 3

    @property
    def volume(self) -> float:
        """Reachable volume (m³), unbiased: voxels counted, boundary voxels as half (:func:`unbiased_measure`);
        never negative."""
        return unbiased_measure(self.reachable, self.cut) * self.voxel_volume

    def dexterous_volume(self, threshold: float = 1.0) -> float:
        """Volume (m³) of the voxels reaching at least ``threshold`` of the orientation set (1.0: all of it)."""
        return unbiased_measure(self.dexterity >= threshold - 1e-9, self.cut) * self.voxel_volume

    @property
    def working_area(self) -> float | None:
        """Planar chains: the working area (m²), unbiased like :attr:`volume`; else None."""
        if self.area_grid is None:
            return None
        return unbiased_measure(self.area_grid) * self.resolution ** 2

    def centres(self, mask) -> np.ndarray:
        """Centres (M, 3) in m of the voxels selected by the bool grid ``mask``."""
        idx = np.argwhere(mask)
        return self.origin + idx * self.resolution

    def centroid(self, dexterous: bool = True) -> np.ndarray:
        """[W2] A central point (3,) in m, base frame, that lies in the dexterous (or reachable) workspace.

        The centroid of its voxels (of the working area's cells for planar chains) when that lies
        inside; otherwise (a ring around the base axis, say) the voxel deepest inside, farthest
        from the boundary. The origin when the model is empty.
        """
        grid, o, axis = self.area_grid, self.area_origin, self.plane_axis  # set together (planar chains)
        if self.planar and grid is not None and o is not None and axis is not None and grid.any():
            from scipy import ndimage

            idx = np.argwhere(grid)
            uv = o[:2] + idx.mean(axis=0) * self.resolution
            k = np.rint((uv - o[:2]) / self.resolution).astype(int)
            if not grid[tuple(k)]:
                depth = ndimage.distance_transform_edt(grid)
                uv = o[:2] + np.array(np.unravel_index(np.argmax(depth), depth.shape)) * self.resolution
            e1 = any_perpendicular(axis)
            e2 = np.cross(axis, e1)
            return uv[0] * e1 + uv[1] * e2 + o[2] * np.asarray(axis)
        mask = self.dexterity >= 1.0 - 1e-9 if dexterous else self.reachable
        if not mask.any():
            mask = self.reachable
        if not mask.any():
            return np.zeros(3)
        c = self.centres(mask).mean(axis=0)
        k = np.rint((c - self.origin) / self.resolution).astype(int)
        if np.all((k >= 0) & (k < np.array(mask.shape))) and mask[tuple(k)]:
            return c
        from scipy import ndimage

        depth = ndimage.distance_transform_edt(mask)
        return self.origin + np.array(np.unravel_index(np.argmax(depth), depth.shape)) * self.resolution

    # -- queries ---------------------------------------------------------------- #

    def _index(self, points):
        p = np.atleast_2d(np.asarray(points, dtype=float))
        idx = np.rint((p - self.origin) / self.resolution).astype(int)
        inside = np.all((idx >= 0) & (idx < np.array(self.reachable.shape)), axis=1)
        return idx, inside

    def is_reachable(self, points) -> np.ndarray:
        """(N,) bool for points (N, 3) in m, base frame (voxel accuracy)."""
        idx, inside = self._index(points)
        out = np.zeros(len(idx), bool)
        i = idx[inside]
        out[inside] = self.reachable[i[:, 0], i[:, 1], i[:, 2]]
        return out

    def dexterity_at(self, points) -> np.ndarray:
        """(N,) fraction of the orientation set reached at points (N, 3) in m, base frame."""
        idx, inside = self._index(points)
        out = np.zeros(len(idx))
        i = idx[inside]
        out[inside] = self.dexterity[i[:, 0], i[:, 1], i[:, 2]]
        return out

    def boundary_distance(self, points) -> np.ndarray:
        """Signed distance (m) to the reachable boundary: positive inside, negative outside (voxel accuracy)."""
        if self._edt is None:
            self._edt = self._distance_field()
        idx, inside = self._index(points)
        out = np.full(len(idx), -np.inf)
        i = idx[inside]
        out[inside] = self._edt[i[:, 0], i[:, 1], i[:, 2]] * self.resolution
        # points beyond the grid: distance to the grid box, a lower bound of the true distance
        if (~inside).any():
            p = np.atleast_2d(points)[~inside]
            lo, hi = self.origin, self.origin + (np.array(self.reachable.shape) - 1) * self.resolution
            out[~inside] = -np.linalg.norm(np.maximum(lo - p, 0) + np.maximum(p - hi, 0), axis=1)
        return out

    def _distance_field(self) -> np.ndarray:
        """Signed distance to the boundary in voxels (float32), positive inside."""
        from scipy import ndimage

        inside = ndimage.distance_transform_edt(self.reachable)
        outside = ndimage.distance_transform_edt(~self.reachable)
        field = (inside - 0.5) * (inside > 0) - (outside - 0.5) * (outside > 0)
        # in tenths of a voxel, as the cache stores it: a fresh model and a cached one give the same numbers
        return _quantised(field).astype(np.float32) / 10.0

    def boundary_mesh(self, dexterous: bool = False):
        """The boundary as a trimesh.Trimesh (marching cubes over the voxel grid)."""
        import trimesh
        from skimage import measure

        grid = (self.dexterity >= 1.0 - 1e-9) if dexterous else self.reachable
        if not grid.any():
            return trimesh.Trimesh()
        padded = np.pad(grid, 1).astype(np.float32)
        verts, faces, _, _ = measure.marching_cubes(padded, 0.5)
        verts = (verts - 1) * self.resolution + self.origin
        mesh = trimesh.Trimesh(verts, faces, process=True)
        if mesh.volume < 0:  # marching cubes' winding depends on the level's sign: outward normals
            mesh.invert()
        return mesh

    # -- storage ---------------------------------------------------------------- #

    def to_bytes(self) -> bytes:
        """The model as compressed npz bytes (for :mod:`cellplan.cache`)."""
        buf = io.BytesIO()
        extra: dict[str, np.ndarray] = {}
        if self.area_grid is not None and self.area_origin is not None and self.plane_axis is not None:
            extra = {"area_grid": self.area_grid, "area_origin": self.area_origin, "plane_axis": self.plane_axis}
        if self._edt is None and not self.planar:
            self._edt = self._distance_field()
        if self._edt is not None:
            # tenths of a voxel, clipped: compact and exact enough for margins
            extra["edt"] = _quantised(self._edt)
        # allow_pickle: numpy's default, written out so that the type checker does not take `**extra` (arrays)
        # for it; nothing stored is an object array
        np.savez_compressed(buf, origin=self.origin, resolution=self.resolution, reachable=self.reachable,
                            dexterity=self.dexterity, symmetric=self.symmetric, planar=self.planar,
                            max_reach=self.max_reach, max_distance=self.max_distance,
                            natural=self.natural_orientation,
                            settings=np.array(repr(asdict(self.settings))), allow_pickle=True, **extra)
        return buf.getvalue()

    @classmethod
    def from_bytes(cls, data: bytes, settings: Settings, reach_bound: float | None = None) -> "Workspace":
        """A model stored by :meth:`to_bytes`; ValueError when the content does not fit ``settings``.

        Checks the decompressed size before reading, then the shapes, dtypes and
        ranges (resolution, dexterity in [0, 1], reaches within ``reach_bound`` m).
        """
        try:
            with zipfile.ZipFile(io.BytesIO(data)) as zf:
                if sum(i.file_size for i in zf.infolist()) > MAX_DECOMPRESSED:
                    raise ValueError("entry expands beyond the size limit")
        except zipfile.BadZipFile as exc:
            raise ValueError(f"not a workspace entry: {exc}") from None
        z = np.load(io.BytesIO(data), allow_pickle=False)
        origin, reach, dex = z["origin"], z["reachable"], z["dexterity"]
        if origin.shape != (3,) or reach.ndim != 3 or reach.dtype != bool or dex.shape != reach.shape:
            raise ValueError("workspace arrays of the wrong shape")
        if abs(float(z["resolution"]) - settings.resolution) > 1e-12 or str(z["settings"]) != repr(asdict(settings)):
            raise ValueError("workspace entry of other settings")
        if not (np.all(np.isfinite(origin)) and np.all(np.isfinite(dex)) and dex.min(initial=0) >= 0
                and dex.max(initial=0) <= 1):
            raise ValueError("workspace values out of range")
        max_reach, max_distance = float(z["max_reach"]), float(z["max_distance"])
        if reach_bound is not None:
            far = np.maximum(np.abs(origin), np.abs(origin + (np.array(reach.shape) - 1) * settings.resolution))
            limit = reach_bound + 2 * settings.resolution
            if not (0 <= max_reach <= limit and 0 <= max_distance <= limit) or np.any(far > limit + 3 * settings.resolution):
                raise ValueError("workspace larger than the chain can reach")
        edt = (z["edt"].astype(np.float32) / 10.0) if "edt" in z else None
        if edt is not None and edt.shape != reach.shape:
            raise ValueError("distance field of the wrong shape")
        return cls(origin, float(z["resolution"]), reach, dex, settings,
                   bool(z["symmetric"]), bool(z["planar"]),
                   z["plane_axis"] if "plane_axis" in z else None,
                   z["area_grid"] if "area_grid" in z else None,
                   z["area_origin"] if "area_origin" in z else None, max_reach,
                   max_distance, bool(z["natural"]), edt)


# --------------------------------------------------------------------------- #
# structure


def structure(chain: K.Chain) -> str:
    """ISO 9946 arm structure from the first three joints (method.md §2)."""
    if chain.dof < 3:
        return "planar" if chain.dof == 2 else "other"
    S = ik.screws(chain)
    t = "".join(chain.kinds[:3])
    w = S.omega[:3]
    par = lambda a, b: abs(abs(w[a] @ w[b]) - 1) < 1e-6  # noqa: E731
    perp = lambda a, b: abs(w[a] @ w[b]) < 1e-6  # noqa: E731
    if t == "TTT" and perp(0, 1) and perp(1, 2) and perp(0, 2):
        return "cartesian"
    if t == "RTT" and par(0, 1) and perp(1, 2):
        return "cylindrical"
    if t == "RRT" and par(0, 1) and par(1, 2):
        return "scara"
    if t == "RRT" and perp(0, 1) and perp(1, 2):
        return "polar"
    if t == "RRR" and perp(0, 1) and par(1, 2):
        return "anthropomorphic"
    if t == "RRR" and par(0, 1) and par(1, 2):
        return "planar"
    return f"other ({t})"


def first_axis_is_base_z(chain: K.Chain) -> bool:
    """Whether joint 1 is revolute about the base z axis (the workspace is then a solid of revolution)."""
    S = ik.screws(chain)
    return bool(S.revolute[0] and abs(abs(S.omega[0][2]) - 1) < 1e-9 and np.hypot(*S.point[0][:2]) < 1e-9)


def planar_axis(chain: K.Chain):
    """The common axis if the TCP moves in a plane (parallel revolute axes, prismatic joints across them)."""
    S = ik.screws(chain)
    w = S.omega[0]
    for k in range(chain.dof):
        if S.revolute[k] and abs(abs(S.omega[k] @ w) - 1) > 1e-9:
            return None
        if not S.revolute[k] and abs(S.omega[k] @ w) > 1e-9:
            return None
    return w if S.revolute.any() else None



def unbiased_measure(mask, exact=None) -> float:
    """Cells of a bool grid (2-D or 3-D) counted so that the voxel size does not bias the measure: the
    count minus half the boundary faces; never below 0.

    A cell is marked when a sample of the region falls in it, so the marked cells cover the
    region dilated by one cell: the count exceeds the true measure by the boundary length
    (area) times the cell's mean half-width, (2/π)·res in 2-D ((3/4)·res in 3-D). The staircase
    boundary of the marked cells has (4/π) (3/2 in 3-D) times the true boundary's length
    (area), on average over orientations; both together make the bias exactly half the number
    of boundary faces, which is subtracted. ``exact`` (a bool grid of the same shape): cells taken
    out by a test of their centres (the floor, a pedestal: :func:`in_cell`); a face against one is
    no sampled boundary (a centre test is unbiased) and is not subtracted. A set one cell thin has
    more faces than cells: the estimate would be negative, and the measure is 0 instead.
    """
    m = np.asarray(mask, dtype=bool)
    if not m.any():
        return 0.0
    padded = np.pad(m, 1)
    cut = np.pad(np.asarray(exact, dtype=bool), 1) if exact is not None else None
    faces = 0
    for k in range(m.ndim):
        a, b = _shifted(padded, k)
        face = a != b
        if cut is not None:
            ca, cb = _shifted(cut, k)
            face &= ~((a & cb) | (b & ca))  # the other side was taken out by its centre
        faces += int(np.count_nonzero(face))
    return max(0.0, float(m.sum()) - faces / 2.0)


def _shifted(grid, axis: int):
    """(grid[..., :-1, ...], grid[..., 1:, ...]) along ``axis``: the two cells of every face across it."""
    lo, hi = [slice(None)] * grid.ndim, [slice(None)] * grid.ndim
    lo[axis], hi[axis] = slice(None, -1), slice(1, None)
    return grid[tuple(lo)], grid[tuple(hi)]  # views: no copy of a large grid


def workspace_centre(ws: Workspace, task_points_base=None) -> tuple[np.ndarray, str]:
    """[W2] The workspace centre c_w (3,) in m, base frame, and where it comes from (method.md §4, ISO 9946).

    The mean of the cell's task points when there are any; else the centroid of
    the dexterous workspace (of the reachable one when nothing is dexterous).
    The one place c_w is computed.
    """
    if task_points_base is not None and len(task_points_base):
        return np.asarray(task_points_base, dtype=float).mean(axis=0), "mean of the cell's task points"
    return ws.centroid(dexterous=True), "centroid of the dexterous workspace"


def in_cell(ws: Workspace, cell, base, chain: K.Chain | None = None) -> tuple[Workspace, list[str]]:
    """The workspace of a robot standing in ``cell`` at ``base`` ((4, 4), world): the model less the voxels below
    the floor (world z = 0) and inside what the robot stands on (a box obstacle whose footprint holds the base and
    whose top is at most 5 mm below it: a pedestal); with what was taken out, for people. Planar models as they
    are. A voxel is kept by its centre; the voxels taken out are the model's ``cut`` (their faces are no sampled
    boundary: :func:`unbiased_measure`). With ``chain`` (the model's TCP chain), when what is left lies within
    one voxel of the floor, the TCP's highest point decides: at or below the floor (:data:`ON_FLOOR`), nothing
    is left (a voxel straddling the floor is marked by TCP positions under it). :func:`outside_cell` tells
    a model with nothing left."""
    import dataclasses

    if ws.planar or not ws.reachable.any():
        return ws, []
    from .. import transforms as tf
    from ..model import frames as F

    idx = np.argwhere(ws.reachable)
    world = tf.apply(np.asarray(base, float), ws.origin + idx * ws.resolution)
    keep = world[:, 2] >= 0.0
    below = int((~keep).sum())
    if keep.any() and below and chain is not None and world[keep, 2].max() < ws.resolution:
        top = highest(chain, np.asarray(base, float)[2, :3]) + float(np.asarray(base, float)[2, 3])
        if top <= ON_FLOOR:
            keep[:] = False
            below = len(keep)
    notes = [f"below the floor (world z = 0): {below} voxels"] if below else []
    bx, by, bz = np.asarray(base, float)[:3, 3]
    table = F.frame_table(cell)
    for o in cell.obstacles:
        if o.kind != "box":
            continue
        H = F.world_pose(cell, o.pose, table)
        half = np.asarray(o.size, float) / 2
        local = tf.apply(np.linalg.inv(H), np.array([[bx, by, bz - 0.005]]))[0]
        if not (np.all(np.abs(local[:2]) <= half[:2] + 1e-9) and abs(local[2] - half[2]) <= 0.005 + 1e-9):
            continue  # not under the base
        inside = np.all(np.abs(tf.apply(np.linalg.inv(H), world)) <= half + 1e-9, axis=1)
        if (inside & keep).any():
            notes.append(f"inside `{o.name}`, which the robot stands on: {int((inside & keep).sum())} voxels")
        keep &= ~inside
    if keep.all():
        return ws, notes
    reach = ws.reachable.copy()
    gone = idx[~keep]
    reach[gone[:, 0], gone[:, 1], gone[:, 2]] = False
    cut = np.zeros_like(ws.reachable) if ws.cut is None else ws.cut.copy()
    cut[gone[:, 0], gone[:, 1], gone[:, 2]] = True
    dex = np.where(reach, ws.dexterity, 0.0).astype(ws.dexterity.dtype)
    return dataclasses.replace(ws, reachable=reach, dexterity=dex, _edt=None, cut=cut), notes


ON_FLOOR = 1e-6  # m: a TCP that rises at most this far above the floor reaches nothing above it


def outside_cell(ws: Workspace, notes: list[str]) -> str | None:
    """Why nothing of a model is left in the cell (:func:`in_cell`'s result and notes), for a warning; None when
    something is (or the model is planar, or was empty before)."""
    if ws.planar or ws.reachable.any() or ws.cut is None:
        return None
    where = " and ".join(n.split(":")[0] for n in notes)
    return f"its workspace lies wholly {where}: nothing in the cell is reachable (0 m³)"


def highest(chain: K.Chain, direction, samples: int = 4096, starts: int = 8, seed: int = 0) -> float:
    """The largest ``direction`` · p (m) of the TCP position p (base frame) within the joint limits: the best
    of ``samples`` seeded joint vectors, the ``starts`` best of them climbed to a local maximum (L-BFGS-B
    within the limits, the gradient from the Jacobian). A found maximum: at most the true one, and equal
    to it where a limit or a stationary point decides (a prismatic stroke, an arm pointing up)."""
    from scipy.optimize import minimize

    d = np.asarray(direction, dtype=float)
    lo, hi = chain.sampling_limits()
    q = np.random.default_rng(seed).uniform(lo, hi, (samples, chain.dof))
    q = np.vstack([q, lo, hi, (lo + hi) / 2])
    h = K.fk(chain, q)[:, :3, 3] @ d
    best = float(h.max())

    def f(x):
        return -float(K.fk(chain, x)[:3, 3] @ d), -(d @ K.jacobian(chain, x)[:3])

    for k in np.argsort(h)[-starts:]:
        res = minimize(f, q[k], jac=True, method="L-BFGS-B", bounds=list(zip(lo, hi)))
        x = np.clip(res.x, lo, hi)
        best = max(best, float(K.fk(chain, x)[:3, 3] @ d))
    return best


@dataclass(frozen=True)
class WorkspaceSummary:
    """What `cellplan workspace` reports about a model (SI units, base frame)."""

    robot: str
    structure: str
    resolution: float  # m
    max_reach: float  # m from the base axis
    max_distance: float  # m from the base origin
    centre: np.ndarray  # c_w, (3,) m
    centre_source: str
    chain: K.Chain
    cone_half_angle: float | None  # rad; None: the structure fixes the tool direction
    cone_axis: tuple
    directions: int
    cached: bool
    planar: bool
    working_area: float | None = None  # m², planar chains
    volume: float | None = None  # m³
    dexterous_volume: float | None = None  # m³
    task_points: int | None = None
    task_points_reachable: int | None = None


def summarize(robot: str, chain: K.Chain, ws: Workspace, task_points_base=None, cached: bool = False
              ) -> WorkspaceSummary:
    """The numbers of a workspace model; ``task_points_base`` (N, 3) m are counted inside or out."""
    c_w, source = workspace_centre(ws, task_points_base)
    cone = ws.settings.effective_cone(chain)
    pts = None if task_points_base is None or not len(task_points_base) else np.asarray(task_points_base)
    inside = None
    if pts is not None and not ws.planar:
        inside = int((ws.boundary_distance(pts) >= 0).sum())
    return WorkspaceSummary(
        robot, structure(chain), ws.settings.resolution, ws.max_reach, ws.max_distance, c_w, source, chain,
        cone, tuple(ws.settings.cone_axis), int(len(ws.settings.directions(cone))) if cone is not None else 0,
        cached, ws.planar, ws.working_area if ws.planar else None, None if ws.planar else ws.volume,
        None if ws.planar else ws.dexterous_volume(), None if pts is None or ws.planar else len(pts), inside)


def cache_key(chain: K.Chain, settings: Settings) -> str:
    """The name of a model in :mod:`cellplan.cache`: a hash of the TCP chain, the settings and the format."""
    h = hashlib.sha256()
    h.update(str(CACHE_VERSION).encode())
    h.update(chain.geometry_key)  # the same bytes as before it was one property: cached names unchanged
    h.update(repr(asdict(settings)).encode())
    return h.hexdigest()[:24]


def _quantised(field) -> np.ndarray:
    """A distance field (voxels) in tenths of a voxel, int16, clipped: how it is stored and used."""
    return np.clip(np.rint(np.asarray(field, dtype=np.float64) * 10), -32000, 32000).astype(np.int16)
