"""Geometry of cell objects as trimesh meshes, and free directions derived from part shapes.

trimesh (and python-fcl behind its collision manager) are imported here only,
when a command needs geometry.
"""

from __future__ import annotations

import numpy as np

from .. import transforms as tf

AXIS_DIRECTIONS = ((1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0),
                   (0.0, 0.0, -1.0))


def shape_mesh(shape):
    """A validated :class:`cellplan.model.schema.Shape` as a trimesh.Trimesh in its owner's frame (m)."""
    import trimesh

    from ..model.frames import pose_matrix

    if shape.kind == "box":
        m = trimesh.creation.box(extents=shape.size)
    elif shape.kind == "cylinder":
        m = trimesh.creation.cylinder(radius=shape.radius, height=shape.length, sections=48)
    elif shape.kind == "capsule":
        m = trimesh.creation.capsule(radius=shape.radius, height=shape.length, count=[24, 24])
    elif shape.kind == "sphere":
        m = trimesh.creation.icosphere(subdivisions=3, radius=shape.radius)
    else:
        from ..model import meshes

        try:
            m = meshes.load(shape.file)
        except ValueError as exc:
            from ..errors import InputError

            raise InputError(f"{shape.file}: {exc}") from None
        m.apply_scale(shape.scale * (1e-3 if shape.mesh_units == "mm" else 1.0))
    m.apply_transform(pose_matrix(shape.pose))
    return m


def free_directions(mesh_a, mesh_b, directions=AXIS_DIRECTIONS, steps: int = 40, clearance: float = 1e-4):
    """Directions (unit vectors) in which ``mesh_a`` can translate away from ``mesh_b`` without collision,
    or None when the two overlap where they stand (a pin modelled without its hole, say).

    Both meshes are in one frame. Part a is swept in ``steps`` increments up to the sum of both bounding
    box diagonals and tested against b with FCL at every increment; ``clearance`` (m) shrinks a about its
    centroid first, so that faces in contact do not count as collisions.
    """
    import trimesh

    a = mesh_a.copy()
    c = a.centroid
    ext = float(np.max(a.extents)) or 1.0
    s = max(1.0 - 2 * clearance / ext, 0.5)
    a.apply_transform(tf.trans(c) @ np.diag([s, s, s, 1.0]) @ tf.trans(-c))
    manager = trimesh.collision.CollisionManager()
    manager.add_object("b", mesh_b)
    if manager.in_collision_single(a):
        return None  # the parts overlap where they stand: nothing can be derived
    reach = float(np.linalg.norm(mesh_a.extents) + np.linalg.norm(mesh_b.extents))
    free = []
    for d in directions:
        d = np.asarray(d, dtype=float)
        d = d / np.linalg.norm(d)
        blocked = False
        for k in range(1, steps + 1):
            if manager.in_collision_single(a, transform=tf.trans(d * reach * k / steps)):
                blocked = True
                break
        if not blocked:
            free.append(tuple(float(x) for x in d))
    return tuple(free)


def derive_product_free_directions(product) -> dict[int, tuple]:
    """For every connection of ``product`` without ``free`` whose two parts have shapes (and do not
    overlap): the free directions derived by sweeping (connection index -> tuple of unit vectors)."""
    from ..model import schema as S
    from ..model.frames import pose_matrix

    parts = {p.name: p for p in product.parts if isinstance(p, S.Part) and p.shape is not None}
    meshes = {}
    for name, p in parts.items():
        m = shape_mesh(p.shape)
        m.apply_transform(pose_matrix(p.pose))
        meshes[name] = m
    out = {}
    for k, c in enumerate(product.connections):
        a, b = c.parts
        if c.free is None and a in meshes and b in meshes:
            d = free_directions(meshes[a], meshes[b])
            if d is not None:
                out[k] = d
    return out
