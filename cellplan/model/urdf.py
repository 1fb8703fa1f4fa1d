"""URDF files, read with yourdfpy (imported lazily: it brings trimesh).

The file format only: the joints on a path between two links, link geometry,
package:// resolution. :mod:`cellplan.kinematics.urdf` builds chains from it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import AnalysisError, InputError


def resolve_package(url: str, package_dirs) -> str | None:
    """``package://NAME/rest`` -> ``<dir>/NAME/rest`` for the first dir where it exists."""
    if not url.startswith("package://"):
        return url if os.path.exists(url) else None
    rest = url[len("package://"):]
    package = rest.split("/", 1)[0]
    for d in package_dirs:
        root = os.path.realpath(os.path.join(d, package))
        cand = os.path.realpath(os.path.join(d, rest))
        if not (cand == root or cand.startswith(root + os.sep)):
            return None  # `package://pkg/../../etc/passwd` escapes its package: never resolved
        if os.path.exists(cand):
            return cand
    return None


@lru_cache(maxsize=16)
def load(path: str, package_dirs: tuple[str, ...]):
    try:
        import yourdfpy
    except ImportError as exc:  # pragma: no cover - a declared dependency
        raise InputError(f"URDF robots need yourdfpy: {exc}") from None
    from ..io import check_regular

    st = check_regular(path, "URDF file")
    if st.st_size > 16 * 1024 * 1024:
        raise InputError(f"{path}: {st.st_size / 1e6:.0f} MB is over the 16 MB limit for a URDF file")
    dirs = tuple(package_dirs) or (os.path.dirname(os.path.dirname(os.path.abspath(path))),)

    def handler(fname):
        return resolve_package(fname, dirs) or fname

    try:
        return yourdfpy.URDF.load(path, build_scene_graph=False, load_meshes=False,
                                  load_collision_meshes=False, filename_handler=handler)
    except Exception as exc:  # noqa: BLE001 - yourdfpy/lxml raise many kinds
        raise InputError(f"{path}: cannot read URDF: {exc}") from None


def origin(joint) -> np.ndarray:
    return np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)


def urdf_path(model, base_link: str, tip_link: str):
    """Joints from ``base_link`` to ``tip_link`` as (joint, forward) pairs.

    A URDF whose joints form a cycle, or a link with two parents, is refused
    (:class:`InputError`) instead of walked forever.
    """
    links = {l.name for l in model.robot.links}
    for name in (base_link, tip_link):
        if name not in links:
            raise AnalysisError(f"URDF has no link `{name}`; links: {', '.join(sorted(links))}")
    parent_of: dict = {}
    for j in model.robot.joints:
        if j.child in parent_of:
            raise InputError(f"URDF link `{j.child}` is the child of two joints (`{parent_of[j.child].name}`, "
                             f"`{j.name}`): a URDF must be a tree")
        parent_of[j.child] = j

    def ancestors(link):
        out = [link]
        seen = {link}
        while link in parent_of:
            link = parent_of[link].parent
            if link in seen:
                raise InputError(f"URDF joints form a cycle through link `{link}`: a URDF must be a tree")
            seen.add(link)
            out.append(link)
        return out

    up_base, up_tip = ancestors(base_link), ancestors(tip_link)
    common = next((l for l in up_base if l in up_tip), None)
    if common is None:
        raise InputError(f"URDF links `{base_link}` and `{tip_link}` lie in separate trees (roots "
                         f"`{up_base[-1]}`, `{up_tip[-1]}`): a URDF has one root")
    up = [parent_of[l] for l in up_base[: up_base.index(common)]]  # walked backwards
    down = [parent_of[l] for l in reversed(up_tip[: up_tip.index(common)])]
    return [(j, False) for j in up] + [(j, True) for j in down]


def root_link(path: str, package_dirs=()) -> str:
    """The URDF's root link (the one that is no joint's child); exactly one is allowed."""
    model = load(str(path), tuple(package_dirs))
    children = {j.child for j in model.robot.joints}
    roots = [l.name for l in model.robot.links if l.name not in children]
    if len(roots) != 1:
        raise InputError(f"{path}: a URDF has one root link, this one has {len(roots)}"
                         + (f" ({', '.join(roots[:5])})" if roots else " (its joints form a cycle)"))
    return roots[0]


MAX_LENGTH = 100.0  # m: a joint origin farther than this is a unit slip or a broken file


def chain_problems(path: str, base_link: str, tip_link: str, package_dirs=()) -> list[str]:
    """What keeps the URDF path from being a serial chain: each problem as a sentence (empty when none).

    Checks the file format only: joint types on the path, moving joints walked
    backwards, axes that are zero or not finite, limits that are not finite or
    reversed, origins that are not finite or absurdly far.
    """
    model = load(str(path), tuple(package_dirs))
    out = []
    for joint, forward in urdf_path(model, base_link, tip_link):
        H = origin(joint)
        if not np.all(np.isfinite(H)):
            out.append(f"joint `{joint.name}` has an origin that is not finite")
        elif np.linalg.norm(H[:3, 3]) > MAX_LENGTH:
            out.append(f"joint `{joint.name}` is {np.linalg.norm(H[:3, 3]):.3g} m from its parent link "
                       f"(more than {MAX_LENGTH:.0f} m): URDF lengths are in metres")
        if joint.type == "fixed":
            continue
        if not forward:
            out.append(f"the chain {base_link} -> {tip_link} runs backwards through moving joint `{joint.name}`; "
                       "choose a base_link that is an ancestor of tip_link")
            continue
        if joint.type not in ("revolute", "continuous", "prismatic"):
            out.append(f"joint `{joint.name}` is of type {joint.type}; serial chains take revolute, continuous, "
                       "prismatic and fixed joints")
            continue
        axis = np.asarray(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        if axis.shape != (3,) or not np.all(np.isfinite(axis)) or np.linalg.norm(axis) < 1e-9:
            out.append(f"joint `{joint.name}` has axis {axis.tolist()}: an axis is a non-zero, finite vector")
        lim = joint.limit
        if lim is not None and joint.type != "continuous":
            vals = [v for v in (lim.lower, lim.upper) if v is not None]
            if any(not np.isfinite(v) for v in vals):
                out.append(f"joint `{joint.name}` has limits {lim.lower}..{lim.upper} that are not finite")
            elif lim.lower is not None and lim.upper is not None and lim.lower > lim.upper:
                out.append(f"joint `{joint.name}` has lower limit {lim.lower} above upper limit {lim.upper}")
        for what in ("velocity", "effort"):
            v = getattr(lim, what, None) if lim is not None else None
            if v is not None and not (np.isfinite(v) and v >= 0):
                out.append(f"joint `{joint.name}` has {what} limit {v}: a limit is finite and not negative")
    return out


@dataclass(frozen=True)
class LinkGeometry:
    link: str
    role: str  # "collision" | "visual"
    kind: str  # "mesh" | "box" | "cylinder" | "sphere"
    origin: np.ndarray  # geometry frame in the link frame
    file: str | None = None  # resolved mesh path (None when it cannot be found)
    url: str | None = None  # the mesh reference as written in the URDF
    size: tuple | None = None  # box size, (radius, length) or (radius,)
    scale: tuple | None = None


def link_geometry(path: str, package_dirs=(), links=None) -> list[LinkGeometry]:
    """Collision and visual geometry of the URDF's links (all, or those named in ``links``)."""
    model = load(str(path), tuple(package_dirs))
    dirs = tuple(package_dirs) or (os.path.dirname(os.path.dirname(os.path.abspath(path))),)
    out = []
    for link in model.robot.links:
        if links is not None and link.name not in links:
            continue
        for role, items in (("collision", link.collisions), ("visual", link.visuals)):
            for item in items:
                g = item.geometry
                origin = np.eye(4) if item.origin is None else np.asarray(item.origin, dtype=float)
                if g.mesh is not None:
                    url = g.mesh.filename
                    base = os.path.dirname(os.path.abspath(path))
                    resolved = resolve_package(url, dirs) if url.startswith("package://") else (
                        url if os.path.isabs(url) else os.path.join(base, url))
                    if resolved is not None and not os.path.exists(resolved):
                        resolved = None
                    scale = tuple(np.atleast_1d(g.mesh.scale).tolist()) if g.mesh.scale is not None else None
                    out.append(LinkGeometry(link.name, role, "mesh", origin, resolved, url, None, scale))
                elif g.box is not None:
                    out.append(LinkGeometry(link.name, role, "box", origin, size=tuple(g.box.size)))
                elif g.cylinder is not None:
                    out.append(LinkGeometry(link.name, role, "cylinder", origin,
                                            size=(g.cylinder.radius, g.cylinder.length)))
                elif g.sphere is not None:
                    out.append(LinkGeometry(link.name, role, "sphere", origin, size=(g.sphere.radius,)))
    return out


def chain_links(path: str, base_link: str, tip_link: str, package_dirs=()) -> list[str]:
    """Links on the chain from base_link to tip_link (both included)."""
    model = load(str(path), tuple(package_dirs))
    names = [base_link]
    for joint, forward in urdf_path(model, base_link, tip_link):
        names.append(joint.child if forward else joint.parent)
    return names
