"""URDF robots, read with yourdfpy (imported lazily: it brings trimesh)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .errors import AnalysisError, InputError
from . import transforms as tf


def resolve_package(url: str, package_dirs) -> str | None:
    """``package://NAME/rest`` -> ``<dir>/NAME/rest`` for the first dir where it exists."""
    if not url.startswith("package://"):
        return url if os.path.exists(url) else None
    rest = url[len("package://"):]
    for d in package_dirs:
        cand = os.path.join(d, rest)
        if os.path.exists(cand):
            return cand
    return None


@lru_cache(maxsize=16)
def _load(path: str, package_dirs: tuple[str, ...]):
    try:
        import yourdfpy
    except ImportError as exc:  # pragma: no cover - a declared dependency
        raise InputError(f"URDF robots need yourdfpy: {exc}") from None
    dirs = tuple(package_dirs) or (os.path.dirname(os.path.dirname(os.path.abspath(path))),)

    def handler(fname):
        return resolve_package(fname, dirs) or fname

    try:
        return yourdfpy.URDF.load(path, build_scene_graph=False, load_meshes=False,
                                  load_collision_meshes=False, filename_handler=handler)
    except Exception as exc:  # noqa: BLE001 - yourdfpy/lxml raise many kinds
        raise InputError(f"{path}: cannot read URDF: {exc}") from None


def _origin(joint) -> np.ndarray:
    return np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)


def urdf_path(model, base_link: str, tip_link: str):
    """Joints from ``base_link`` to ``tip_link`` as (joint, forward) pairs."""
    links = {l.name for l in model.robot.links}
    for name in (base_link, tip_link):
        if name not in links:
            raise AnalysisError(f"URDF has no link `{name}`; links: {', '.join(sorted(links))}")
    parent_of = {j.child: j for j in model.robot.joints}

    def ancestors(link):
        out = [link]
        while link in parent_of:
            link = parent_of[link].parent
            out.append(link)
        return out

    up_base, up_tip = ancestors(base_link), ancestors(tip_link)
    common = next(l for l in up_base if l in up_tip)
    up = [parent_of[l] for l in up_base[: up_base.index(common)]]  # walked backwards
    down = [parent_of[l] for l in reversed(up_tip[: up_tip.index(common)])]
    return [(j, False) for j in up] + [(j, True) for j in down]


def root_link(path: str, package_dirs=()) -> str:
    """The URDF's root link (the one that is no joint's child)."""
    model = _load(str(path), tuple(package_dirs))
    children = {j.child for j in model.robot.joints}
    roots = [l.name for l in model.robot.links if l.name not in children]
    return roots[0]


def chain_from_urdf(path: str, base_link: str, tip_link: str, package_dirs=()):
    """The canonical chain of the URDF path from ``base_link`` to ``tip_link``."""
    from .kinematics import chain_from_axes

    model = _load(str(path), tuple(package_dirs))
    elements = []
    mimic: dict = {}
    for joint, forward in urdf_path(model, base_link, tip_link):
        if not forward:
            if joint.type != "fixed":
                raise AnalysisError(f"the chain {base_link} -> {tip_link} runs backwards through moving joint "
                                    f"`{joint.name}`; choose a base_link that is an ancestor of tip_link")
            elements.append(("fixed", tf.invert_transform(_origin(joint))))
            continue
        elements.append(("fixed", _origin(joint)))
        if joint.type == "fixed":
            continue
        if joint.type not in ("revolute", "continuous", "prismatic"):
            raise AnalysisError(f"URDF joint `{joint.name}` is of type {joint.type}; serial chains take revolute, "
                                "continuous, prismatic and fixed joints")
        if joint.mimic is not None:
            mimic[joint.name] = (joint.mimic.joint, float(joint.mimic.multiplier if joint.mimic.multiplier is not None
                                                          else 1.0), float(joint.mimic.offset or 0.0))
        limits = None
        vel = None
        if joint.limit is not None and joint.type != "continuous":
            if joint.limit.lower is not None and joint.limit.upper is not None:
                limits = (float(joint.limit.lower), float(joint.limit.upper))
        eff = None
        if joint.limit is not None and joint.limit.velocity:
            vel = float(joint.limit.velocity)
        if joint.limit is not None and joint.limit.effort:
            eff = float(joint.limit.effort)
        axis = np.asarray(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        elements.append(("joint", {"type": "R" if joint.type != "prismatic" else "T", "axis": axis,
                                   "limits": limits, "velocity": vel, "effort": eff, "name": joint.name}))
    try:
        return chain_from_axes(elements, source="urdf", mimic=mimic)
    except ValueError as exc:
        raise AnalysisError(f"{path}: {exc}") from None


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
    model = _load(str(path), tuple(package_dirs))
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
    model = _load(str(path), tuple(package_dirs))
    names = [base_link]
    for joint, forward in urdf_path(model, base_link, tip_link):
        names.append(joint.child if forward else joint.parent)
    return names
