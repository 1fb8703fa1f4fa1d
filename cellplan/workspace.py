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

Everything is in the robot's base frame, SI units. Models are cached on disk,
keyed on a hash of the TCP chain and the settings.
"""

from __future__ import annotations

import hashlib
import io
import math
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import ik
from . import kinematics as K

CACHE_VERSION = 3


@dataclass(frozen=True)
class Settings:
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
            u = ik._any_perp(axis)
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

    # -- numbers --------------------------------------------------------------- #

    @property
    def voxel_volume(self) -> float:
        return self.resolution ** 3

    @property
    def volume(self) -> float:
        return float(self.reachable.sum()) * self.voxel_volume

    def dexterous_volume(self, threshold: float = 1.0) -> float:
        """Volume of the voxels reaching at least ``threshold`` of the orientation set (1.0: all of it)."""
        return float((self.dexterity >= threshold - 1e-9).sum()) * self.voxel_volume

    @property
    def working_area(self) -> float | None:
        if self.area_grid is None:
            return None
        return float(self.area_grid.sum()) * self.resolution ** 2

    def centres(self, mask) -> np.ndarray:
        idx = np.argwhere(mask)
        return self.origin + idx * self.resolution

    def centroid(self, dexterous: bool = True) -> np.ndarray:
        mask = self.dexterity >= 1.0 - 1e-9 if dexterous else self.reachable
        if not mask.any():
            mask = self.reachable
        if not mask.any():
            return np.zeros(3)
        return self.centres(mask).mean(axis=0)

    # -- queries ---------------------------------------------------------------- #

    def _index(self, points):
        p = np.atleast_2d(np.asarray(points, dtype=float))
        idx = np.rint((p - self.origin) / self.resolution).astype(int)
        inside = np.all((idx >= 0) & (idx < np.array(self.reachable.shape)), axis=1)
        return idx, inside

    def is_reachable(self, points) -> np.ndarray:
        idx, inside = self._index(points)
        out = np.zeros(len(idx), bool)
        i = idx[inside]
        out[inside] = self.reachable[i[:, 0], i[:, 1], i[:, 2]]
        return out

    def dexterity_at(self, points) -> np.ndarray:
        idx, inside = self._index(points)
        out = np.zeros(len(idx))
        i = idx[inside]
        out[inside] = self.dexterity[i[:, 0], i[:, 1], i[:, 2]]
        return out

    def boundary_distance(self, points) -> np.ndarray:
        """Signed distance (m) to the reachable boundary: positive inside, negative outside (voxel accuracy)."""
        from scipy import ndimage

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
        return ((inside - 0.5) * (inside > 0) - (outside - 0.5) * (outside > 0)).astype(np.float32)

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
        buf = io.BytesIO()
        extra = {}
        if self.area_grid is not None:
            extra = {"area_grid": self.area_grid, "area_origin": self.area_origin, "plane_axis": self.plane_axis}
        if self._edt is None and not self.planar:
            self._edt = self._distance_field()
        if self._edt is not None:
            # tenths of a voxel, clipped: compact and exact enough for margins
            extra["edt"] = np.clip(np.rint(self._edt * 10), -32000, 32000).astype(np.int16)
        np.savez_compressed(buf, origin=self.origin, resolution=self.resolution, reachable=self.reachable,
                            dexterity=self.dexterity, symmetric=self.symmetric, planar=self.planar,
                            max_reach=self.max_reach, max_distance=self.max_distance,
                            natural=self.natural_orientation,
                            settings=np.array(repr(asdict(self.settings))), **extra)
        return buf.getvalue()

    @classmethod
    def from_bytes(cls, data: bytes, settings: Settings) -> "Workspace":
        z = np.load(io.BytesIO(data), allow_pickle=False)
        return cls(z["origin"], float(z["resolution"]), z["reachable"], z["dexterity"], settings,
                   bool(z["symmetric"]), bool(z["planar"]),
                   z["plane_axis"] if "plane_axis" in z else None,
                   z["area_grid"] if "area_grid" in z else None,
                   z["area_origin"] if "area_origin" in z else None, float(z["max_reach"]),
                   float(z["max_distance"]), bool(z["natural"]),
                   (z["edt"].astype(np.float32) / 10.0) if "edt" in z else None)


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


def _first_axis_is_base_z(chain: K.Chain) -> bool:
    S = ik.screws(chain)
    return bool(S.revolute[0] and abs(abs(S.omega[0][2]) - 1) < 1e-9 and np.hypot(*S.point[0][:2]) < 1e-9)


def _planar_axis(chain: K.Chain):
    """The common axis if the TCP moves in a plane (parallel revolute axes, prismatic joints across them)."""
    S = ik.screws(chain)
    w = S.omega[0]
    for k in range(chain.dof):
        if S.revolute[k] and abs(abs(S.omega[k] @ w) - 1) > 1e-9:
            return None
        if not S.revolute[k] and abs(S.omega[k] @ w) > 1e-9:
            return None
    return w if S.revolute.any() else None


# --------------------------------------------------------------------------- #
# building


def _limits(chain):
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    return lo, hi


def _halton(n, dims, seed):
    from scipy.stats import qmc

    return qmc.Halton(d=dims, scramble=True, seed=seed).random(n)


def _close(mask):
    from scipy import ndimage

    if not mask.any():
        return mask
    closed = ndimage.binary_closing(mask, structure=np.ones((3,) * mask.ndim, bool), iterations=1)
    return closed | mask


def build(chain: K.Chain, settings: Settings = Settings(), progress=None) -> Workspace:
    """Build the workspace model of a TCP chain (base frame). ``progress(fraction, text)`` is optional."""
    progress = progress or (lambda f, t: None)
    res = settings.resolution
    plane = _planar_axis(chain)
    if plane is not None:
        return _build_planar(chain, settings, plane, progress)
    if _first_axis_is_base_z(chain):
        ws = _build_symmetric(chain, settings, progress)
    else:
        ws = _build_generic(chain, settings, progress)
    progress(0.6, "dexterity")
    cone = settings.effective_cone(chain)
    if cone is None:
        # fewer than five joints: the orientation is the structure's own; dexterous = reachable
        ws.dexterity = ws.reachable.astype(np.float32)
        ws.natural_orientation = True
    else:
        ws.dexterity = _dexterity(chain, ws, settings, cone, lambda f: progress(0.6 + 0.4 * f, "dexterity"))
    progress(1.0, "done")
    return ws


def _tcp_points(chain, q):
    H = K.fk(chain, q)
    return H[:, :3, 3]


def _sample_points(chain, q, progress, chunk: int = 250_000) -> np.ndarray:
    """TCP positions of joint samples, chunk by chunk (bounded memory), reporting progress up to 50 %."""
    pts = []
    for a in range(0, len(q), chunk):
        pts.append(_tcp_points(chain, q[a:a + chunk]))
        progress(0.5 * min(1.0, (a + chunk) / len(q)), "sampling joint space")
    return np.concatenate(pts)


def _build_symmetric(chain, settings, progress) -> Workspace:
    res = settings.resolution
    lo, hi = _limits(chain)
    n = chain.dof
    u = _halton(settings.samples, max(n - 1, 1), settings.seed)
    q = np.zeros((settings.samples, n))
    q[:, 1:] = lo[1:] + (hi[1:] - lo[1:]) * u[:, : n - 1]
    p = _sample_points(chain, q, progress)
    rho = np.hypot(p[:, 0], p[:, 1])
    phi = np.arctan2(p[:, 1], p[:, 0])
    z = p[:, 2]
    rmax = rho.max()
    zmin, zmax = z.min(), z.max()
    nr = int(np.ceil(rmax / res)) + 2
    nz = int(np.ceil((zmax - zmin) / res)) + 3
    z0 = np.floor(zmin / res) * res - res
    ir = np.rint(rho / res).astype(int)
    iz = np.rint((z - z0) / res).astype(int)
    full_turn = hi[0] - lo[0] >= 2 * np.pi - 1e-9
    nb = 360
    if full_turn:
        sec = np.zeros((nr, nz), bool)
        sec[ir, iz] = True
        sec = _close(sec)
        hist = None
    else:
        ib = np.floor((phi + np.pi) / (2 * np.pi) * nb).astype(int) % nb
        hist = np.zeros((nr, nz, nb), bool)
        hist[ir, iz, ib] = True
        sec = _close(hist.any(axis=2))
        # close gaps in the angle histogram of each cell (sampling holes), keep the rest
        hist |= np.roll(hist, 1, axis=2) | np.roll(hist, -1, axis=2)
        # reachable world angle bins: histogram dilated by joint 1's range (circular)
        width = int(np.ceil((hi[0] - lo[0]) / (2 * np.pi) * nb))
        start = int(np.floor(lo[0] / (2 * np.pi) * nb))
        reach_bins = np.zeros_like(hist)
        for s in range(width + 1):
            reach_bins |= np.roll(hist, start + s, axis=2)
        # closed-in cells without samples borrow their neighbours' angles
        empty = sec & ~reach_bins.any(axis=2)
        if empty.any():
            from scipy import ndimage

            grown = ndimage.binary_dilation(reach_bins, structure=np.ones((3, 3, 1), bool))
            reach_bins[empty] = grown[empty]
    progress(0.55, "sweeping joint 1")
    # voxel grid in x, y, z
    nxy = 2 * nr - 1
    origin = np.array([-(nr - 1) * res, -(nr - 1) * res, z0])
    ax = origin[0] + np.arange(nxy) * res
    X, Y = np.meshgrid(ax, ax, indexing="ij")
    R = np.rint(np.hypot(X, Y) / res).astype(int)
    in_r = R < nr
    Rc = np.minimum(R, nr - 1)
    reach = np.zeros((nxy, nxy, nz), bool)
    if full_turn:
        reach[:] = (sec[Rc] & in_r[..., None])
    else:
        B = np.floor((np.arctan2(Y, X) + np.pi) / (2 * np.pi) * nb).astype(int) % nb
        for k in range(nz):
            reach[:, :, k] = reach_bins[Rc, k, B] & in_r & sec[Rc, k]
    ws = Workspace(origin, res, reach, np.zeros(reach.shape, np.float32), settings, symmetric=True)
    ws.max_reach = float(rmax)
    ws.max_distance = float(np.linalg.norm(p, axis=1).max())
    ws._section = sec  # (ρ, z) section, for dexterity
    ws._section_z0 = z0
    return ws


def _grid_counts(chain, settings, lo, hi):
    """Joint grid sizes so that neighbouring samples are about half a voxel apart."""
    S = ik.screws(chain)
    home = S.home[:3, 3]
    counts = []
    for j in range(chain.dof):
        span = hi[j] - lo[j]
        if S.revolute[j]:
            lever = max(np.linalg.norm(np.cross(S.omega[j], home - S.point[j])), 1e-3)
            # the lever can grow with the joints after j: bound it by the whole chain's reach
            lever = max(lever, np.linalg.norm(home - S.point[j]))
            counts.append(int(np.ceil(span * lever / (0.5 * settings.resolution))) + 1)
        else:
            counts.append(int(np.ceil(span / (0.5 * settings.resolution))) + 1)
    return counts


def _build_generic(chain, settings, progress) -> Workspace:
    res = settings.resolution
    lo, hi = _limits(chain)
    counts = _grid_counts(chain, settings, lo, hi)
    # a joint that cannot move the TCP needs one value; cap the total number of samples
    S = ik.screws(chain)
    for j in range(chain.dof):
        if S.revolute[j] and np.linalg.norm(np.cross(S.omega[j], S.home[:3, 3] - S.point[j])) < 1e-9 \
                and j == chain.dof - 1:
            counts[j] = 1
    budget = max(settings.samples, 1)
    total = float(np.prod(counts))
    if total > budget * 20:
        scale = (budget * 20 / total) ** (1.0 / chain.dof)
        counts = [max(1, int(c * scale)) for c in counts]
    axes = [np.linspace(lo[j], hi[j], c) if c > 1 else np.array([0.5 * (lo[j] + hi[j])]) for j, c in enumerate(counts)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, chain.dof)
    p = _sample_points(chain, grid, progress)
    origin = np.floor(p.min(axis=0) / res) * res - res
    idx = np.rint((p - origin) / res).astype(int)
    shape = idx.max(axis=0) + 2
    reach = np.zeros(shape, bool)
    reach[idx[:, 0], idx[:, 1], idx[:, 2]] = True
    reach = _close(reach)
    ws = Workspace(origin, res, reach, np.zeros(reach.shape, np.float32), settings)
    ws.max_reach = float(np.hypot(p[:, 0], p[:, 1]).max())
    ws.max_distance = float(np.linalg.norm(p, axis=1).max())
    return ws


def _build_planar(chain, settings, axis, progress) -> Workspace:
    """Chains whose TCP moves in a plane: the working area (2D grid in the plane)."""
    res = settings.resolution
    lo, hi = _limits(chain)
    n = chain.dof
    u = _halton(settings.samples, n, settings.seed)
    q = lo + (hi - lo) * u
    # add the boundary of joint space: the area's edges come from it
    edges = []
    for j in range(n):
        for v in (lo[j], hi[j]):
            e = lo + (hi - lo) * _halton(20000, n, settings.seed + 1 + j)
            e[:, j] = v
            edges.append(e)
    q = np.concatenate([q] + edges)
    p = _tcp_points(chain, q)
    e1 = ik._any_perp(axis)
    e2 = np.cross(axis, e1)
    uv = np.stack([p @ e1, p @ e2], axis=1)
    origin2 = np.floor(uv.min(axis=0) / res) * res - res
    idx = np.rint((uv - origin2) / res).astype(int)
    shape = idx.max(axis=0) + 2
    grid = np.zeros(shape, bool)
    grid[idx[:, 0], idx[:, 1]] = True
    grid = _close(grid)
    progress(1.0, "done")
    # a one-voxel-thick 3D grid for queries, in the plane's height
    h = float(p[0] @ axis)
    origin = np.array([0.0, 0.0, 0.0])
    ws = Workspace(origin, res, np.zeros((1, 1, 1), bool), np.zeros((1, 1, 1), np.float32), settings, planar=True,
                   plane_axis=axis, area_grid=grid, area_origin=np.array([origin2[0], origin2[1], h]))
    ws.max_reach = float(np.linalg.norm(uv - np.array([0.0, 0.0]), axis=1).max())
    ws.max_distance = float(np.linalg.norm(p, axis=1).max())
    return ws


def _dexterity(chain, ws: Workspace, settings: Settings, cone: float, progress) -> np.ndarray:
    """Fraction of the orientation set reachable at each reachable voxel."""
    dirs = settings.directions(cone)
    rolls = [0.0] if _roll_free(chain) else [0.0, np.pi / 2, np.pi, 3 * np.pi / 2]
    if ws.symmetric and np.allclose(np.abs(np.asarray(settings.cone_axis) / np.linalg.norm(settings.cone_axis)),
                                    [0, 0, 1]):
        # rotation symmetry about z: compute on the (ρ, z) section at y = 0, then sweep
        sec = ws._section
        cells = np.argwhere(sec)
        stride = max(1, int(np.ceil(np.sqrt(len(cells) / settings.dexterity_points))))
        coarse = cells[(cells[:, 0] % stride == 0) & (cells[:, 1] % stride == 0)]
        pts = np.zeros((len(coarse), 3))
        pts[:, 0] = coarse[:, 0] * ws.resolution
        pts[:, 2] = ws._section_z0 + coarse[:, 1] * ws.resolution
        frac = _fraction(chain, pts, dirs, rolls, progress)
        dsec = np.zeros(sec.shape, np.float32)
        dsec[coarse[:, 0], coarse[:, 1]] = frac
        if stride > 1:
            from scipy import ndimage

            # nearest coarse cell for the others
            mask = np.zeros(sec.shape, bool)
            mask[coarse[:, 0], coarse[:, 1]] = True
            _, (ii, jj) = ndimage.distance_transform_edt(~mask, return_indices=True)
            dsec = dsec[ii, jj] * sec
        nr = sec.shape[0]
        ax = ws.origin[0] + np.arange(ws.reachable.shape[0]) * ws.resolution
        X, Y = np.meshgrid(ax, ax, indexing="ij")
        Rc = np.minimum(np.rint(np.hypot(X, Y) / ws.resolution).astype(int), nr - 1)
        return (dsec[Rc] * ws.reachable).astype(np.float32)
    cells = np.argwhere(ws.reachable)
    stride = max(1, int(np.ceil((len(cells) / settings.dexterity_points) ** (1 / 3))))
    coarse = cells[np.all(cells % stride == 0, axis=1)]
    pts = ws.origin + coarse * ws.resolution
    frac = _fraction(chain, pts, dirs, rolls, progress)
    dex = np.zeros(ws.reachable.shape, np.float32)
    dex[coarse[:, 0], coarse[:, 1], coarse[:, 2]] = frac
    if stride > 1:
        from scipy import ndimage

        mask = np.zeros(ws.reachable.shape, bool)
        mask[coarse[:, 0], coarse[:, 1], coarse[:, 2]] = True
        _, ind = ndimage.distance_transform_edt(~mask, return_indices=True)
        dex = dex[tuple(ind)] * ws.reachable
    return dex.astype(np.float32)


def _roll_free(chain) -> bool:
    """True if turning the tool about its z axis is joint n alone (TCP on axis n, tool z along it, ≥ 1 turn)."""
    S = ik.screws(chain)
    n = chain.dof - 1
    if not S.revolute[n] or chain.upper[n] - chain.lower[n] < 2 * np.pi - 1e-9:
        return False
    z = S.home[:3, 2]
    on_axis = np.linalg.norm(np.cross(S.omega[n], S.home[:3, 3] - S.point[n])) < 1e-9
    return bool(on_axis and abs(abs(z @ S.omega[n]) - 1) < 1e-9)


def _fraction(chain, pts, dirs, rolls, progress) -> np.ndarray:
    """Fraction of directions (any roll) with an in-limit IK solution at each point."""
    hit = np.zeros((len(pts), len(dirs)), bool)
    for d, zdir in enumerate(dirs):
        for roll in rolls:
            R = _frame_with_z(zdir, roll)
            T = np.broadcast_to(np.eye(4), (len(pts), 4, 4)).copy()
            T[:, :3, :3] = R
            T[:, :3, 3] = pts
            todo = ~hit[:, d]
            if not todo.any():
                break
            idx = np.nonzero(todo)[0]
            for a in range(0, len(idx), 20000):
                part = idx[a:a + 20000]
                b = ik.solve_arrays(chain, T[part], position_tol=1e-6, orientation_tol=1e-5, seeds=4,
                                    retry=False, iterations=60)
                hit[part, d] |= b.success
        progress((d + 1) / len(dirs))
    return hit.mean(axis=1)


def _frame_with_z(z, roll) -> np.ndarray:
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    x = ik._any_perp(z)
    y = np.cross(z, x)
    c, s = math.cos(roll), math.sin(roll)
    x, y = c * x + s * y, -s * x + c * y
    return np.stack([x, y, z], axis=1)


# --------------------------------------------------------------------------- #
# cache


def cache_dir() -> Path:
    env = os.environ.get("CELLPLAN_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cellplan"


def cache_key(chain: K.Chain, settings: Settings) -> str:
    h = hashlib.sha256()
    h.update(str(CACHE_VERSION).encode())
    for arr in (chain.fixed, chain.offsets, chain.lower, chain.upper):
        h.update(np.ascontiguousarray(arr, dtype=float).tobytes())
    h.update("".join(chain.types).encode())
    if chain.coupling is not None:
        h.update(chain.coupling.tobytes())
        h.update(chain.coupling_offset.tobytes())
    h.update(repr(asdict(settings)).encode())
    return h.hexdigest()[:24]


def load_or_build(chain: K.Chain, settings: Settings = Settings(), progress=None, use_cache: bool = True):
    """(workspace, cached?) — from the disk cache when the same chain and settings were built before."""
    from .io import write_atomic

    path = cache_dir() / f"workspace-{cache_key(chain, settings)}.npz"
    if use_cache and path.is_file():
        try:
            return Workspace.from_bytes(path.read_bytes(), settings), True
        except Exception:  # noqa: BLE001 - a damaged cache entry is rebuilt
            pass
    ws = build(chain, settings, progress)
    if use_cache:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(path, ws.to_bytes())
        except OSError:
            pass  # a read-only cache folder only costs time
    return ws, False
