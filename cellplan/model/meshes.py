"""Mesh files named by a cell (shapes, URDF geometry): checked for size and triangles before loading.

Limits (docs/limits.md): a mesh file of at most 100 MB and 2,000,000 triangles, of
a suffix trimesh reads as a single mesh (STL, OBJ, PLY, OFF, GLB, GLTF, DAE; no
archives), from a regular file. A binary STL's triangle count is read from its
header before anything else.
"""

from __future__ import annotations

import os
import stat
import struct
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np
    import trimesh

MAX_MESH_BYTES = 100 * 1024 * 1024
MAX_TRIANGLES = 2_000_000
MAX_COORDINATE = 1e6  # in the file's units: 1 km in mm, beyond any cell in m
SUFFIXES = ("stl", "obj", "ply", "off", "glb", "gltf", "dae")


def precheck(path: str) -> str | None:
    """What keeps ``path`` from being loaded as a mesh (without loading it), or None."""
    ext = path.rsplit(".", 1)[-1].lower() if "." in os.path.basename(path) else ""
    if ext not in SUFFIXES:
        return f"`.{ext}` is not a mesh format cellplan reads (use {', '.join(SUFFIXES)})"
    try:
        st = os.stat(path)
    except OSError as exc:
        return f"cannot read: {exc.strerror or exc}"
    if not stat.S_ISREG(st.st_mode):
        return "not a regular file"
    if st.st_size > MAX_MESH_BYTES:
        return f"{st.st_size / 1e6:.0f} MB is over the {MAX_MESH_BYTES / 1e6:.0f} MB limit for a mesh file"
    if ext == "stl" and st.st_size >= 84:
        with open(path, "rb") as fh:
            head = fh.read(84)
        n = struct.unpack("<I", head[80:84])[0]
        if not head[:5].lower().startswith(b"solid") or 84 + 50 * n == st.st_size:
            if n > MAX_TRIANGLES:  # the count is bytes of the file: never quoted (the file may be anything)
                return f"its binary STL header declares more triangles than the {MAX_TRIANGLES:,} limit"
    return None


def load(path: str) -> trimesh.Trimesh:
    """The mesh at ``path`` as a trimesh.Trimesh; ValueError saying what is wrong (limits checked first)."""
    problem = precheck(path)
    if problem:
        raise ValueError(problem)
    import trimesh  # heavy: only when a cell has meshes

    import warnings

    try:
        with warnings.catch_warnings():  # a broken file's numbers warn in numpy: the message below says it
            warnings.simplefilter("ignore")
            mesh = trimesh.load(path, force="mesh")
    except Exception as exc:  # noqa: BLE001 - trimesh raises many kinds
        # the reader's message may quote the file's content: only its kind is said
        raise ValueError(f"it does not read as a mesh ({type(exc).__name__} from the mesh reader)") from None
    # force="mesh" makes a scene one Trimesh; anything else (none, a point cloud, a path) has no faces
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ValueError("no triangles in the file")
    faces = len(mesh.faces)
    if faces > MAX_TRIANGLES:
        raise ValueError(f"it has more triangles than the {MAX_TRIANGLES:,} limit")
    import numpy as np

    v = np.asarray(mesh.vertices, dtype=float)
    if not np.isfinite(v).all():
        raise ValueError("it has coordinates that are not finite numbers")
    if np.abs(v).max() > MAX_COORDINATE:
        raise ValueError(f"it has coordinates beyond {MAX_COORDINATE:g} of its units: not a part of a cell "
                         "(check `mesh_units` and `scale`)")
    size = float(np.ptp(v, axis=0).max()) if len(v) else 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        area = float(np.asarray(mesh.area_faces).max(initial=0.0))
    if not area > 1e-7 * size * size or size == 0.0:
        raise ValueError("every triangle has (next to) zero area (collinear or repeated vertices): there is no "
                         "surface")
    return mesh


def sha256(path: str) -> str:
    """The SHA-256 of the mesh file at ``path`` (the key of what is derived from it); ValueError as :func:`load`."""
    from ..io import file_sha256

    problem = precheck(path)
    if problem:
        raise ValueError(problem)
    return file_sha256(path)


def _binary_stl(path: str) -> np.ndarray | None:
    """The triangles (M, 3, 3) of a binary STL read directly (numpy, no mesh library), or None when ``path`` is not
    one (limits checked first)."""
    import numpy as np

    problem = precheck(path)
    if problem:
        raise ValueError(problem)
    if path.lower().endswith(".stl"):
        with open(path, "rb") as fh:
            raw = fh.read()
        if len(raw) >= 84:
            n = int(np.frombuffer(raw[80:84], "<u4")[0])
            if 0 < n <= MAX_TRIANGLES and len(raw) == 84 + 50 * n:  # binary: 12 float32 and 2 bytes per triangle
                rec = np.frombuffer(raw[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
                v = rec["v"].astype(float)
                if np.isfinite(v).all():
                    return v
    return None


def vertices(path: str) -> np.ndarray:
    """The vertices (N, 3) of the mesh at ``path``, float: a binary STL read directly (numpy, no mesh library), any
    other file through :func:`load`."""
    import numpy as np

    t = _binary_stl(path)
    return t.reshape(-1, 3) if t is not None else np.asarray(load(path).vertices, dtype=float)


def triangles(path: str) -> np.ndarray:
    """The triangles (M, 3, 3) of the mesh at ``path``, float: what checking a stored decomposition against its
    mesh needs, a binary STL read directly (numpy, no mesh library), any other file through :func:`load`."""
    import numpy as np

    t = _binary_stl(path)
    return t if t is not None else np.asarray(load(path).triangles, dtype=float)
