"""URDF robots, read with yourdfpy (imported lazily: it brings trimesh)."""

from __future__ import annotations

import os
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
            raise AnalysisError(f"URDF joint `{joint.name}` mimics `{joint.mimic.joint}`; mimic joints inside the "
                                "chain are not supported yet")
        limits = None
        vel = None
        if joint.limit is not None and joint.type != "continuous":
            if joint.limit.lower is not None and joint.limit.upper is not None:
                limits = (float(joint.limit.lower), float(joint.limit.upper))
        if joint.limit is not None and joint.limit.velocity:
            vel = float(joint.limit.velocity)
        axis = np.asarray(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        elements.append(("joint", {"type": "R" if joint.type != "prismatic" else "T", "axis": axis,
                                   "limits": limits, "velocity": vel, "name": joint.name}))
    return chain_from_axes(elements, source="urdf")
