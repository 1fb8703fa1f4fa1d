"""The cell model: the only package that knows the cell file format.

Owns the schema (pydantic, SI units), the located loader, the static checks,
frames and the generated key reference. Imports no analysis package.

>>> from cellplan.model import load_cell
>>> result = load_cell("cells/scara_flashlight.yaml")   # doctest: +SKIP
>>> result.ok, result.cell.robots[0].name               # doctest: +SKIP
"""

from __future__ import annotations

from . import schema
from .frames import pose_matrix, resolve, world_pose
from .loader import LoadResult, load_cell, parse_cell, require_cell, template_names
from .schema import Cell

__all__ = [
    "Cell", "LoadResult", "load_cell", "parse_cell", "require_cell", "template_names",
    "resolve", "world_pose", "pose_matrix", "schema",
]
