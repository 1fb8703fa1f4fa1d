"""Field types of the cell format: quantities with units, directions, file paths.

Each type converts what the file says to SI at validation time. The default
unit of a bare number comes from the validation context (``cell.units``).
"""

from __future__ import annotations

import math
import os
from typing import Annotated, Any

from pydantic import BeforeValidator, ValidationInfo, WithJsonSchema

from .. import units as U

_QUANTITY_PATTERN = r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*\S*\s*$"


def _defaults(info: ValidationInfo) -> dict[str, str]:
    ctx = info.context or {}
    return ctx.get("units") or U.BASE_DEFAULTS


class Dim:
    """Marks an annotated float as a quantity of ``dimension`` (read by the docs generator)."""

    def __init__(self, dimension: str):
        self.dimension = dimension

    def __repr__(self) -> str:
        return f"Dim({self.dimension!r})"


MAX_LENGTH = 1000.0  # m: a length beyond this in a cell file is a unit slip or a broken value


def quantity(dimension: str, description: str = ""):
    """An ``Annotated[float]`` that reads a number or ``"<number> <unit>"`` as SI."""

    def convert(value: Any, info: ValidationInfo) -> float:
        try:
            v = U.parse_quantity(value, dimension, _defaults(info))
        except U.UnitError as exc:
            raise ValueError(str(exc)) from None
        if not math.isfinite(v):
            raise ValueError(f"{value!r} is not a finite {dimension.replace('_', ' ')}")
        if dimension == "length" and abs(v) > MAX_LENGTH:
            raise ValueError(f"{value!r} is {abs(v):.3g} m: no cell is larger than {MAX_LENGTH:g} m; check the unit")
        return v

    unit = U.BASE_DEFAULTS[dimension]
    schema = {
        "anyOf": [
            {"type": "number"},
            {"type": "string", "pattern": _QUANTITY_PATTERN},
        ],
        "description": description
        or f"a {dimension.replace('_', ' ')}: a number in the file's default unit ({unit} unless "
        f"`cell.units` says otherwise) or a string with its unit, e.g. \"12 {unit}\"",
    }
    return Annotated[float, BeforeValidator(convert), WithJsonSchema(schema), Dim(dimension)]


Length = quantity("length")
Angle = quantity("angle")
Time = quantity("time")
Mass = quantity("mass")
Speed = quantity("speed")
AngularSpeed = quantity("angular_speed")
Acceleration = quantity("acceleration")
AngularAcceleration = quantity("angular_acceleration")
Force = quantity("force")
Torque = quantity("torque")
Inertia = quantity("inertia")
Power = quantity("power")
Temperature = quantity("temperature")
Ratio = quantity("ratio", "a fraction: a number in percent (70) or a string such as \"70 %\"")
Rate = quantity("rate", "a rate: parts per minute (a number) or a string such as \"12 1/min\"")

# A value whose dimension depends on a sibling field (e.g. a joint limit is an
# angle for a rotational joint and a length for a translational one). It is
# kept raw and converted by the model that knows the dimension.
RawQuantity = Annotated[
    float | str,
    WithJsonSchema(
        {
            "anyOf": [{"type": "number"}, {"type": "string", "pattern": _QUANTITY_PATTERN}],
            "description": "an angle (deg by default) for a rotational joint, a length (mm by default) "
            "for a translational one; may carry its unit",
        }
    ),
]


def convert_raw(value, dimension: str, info: ValidationInfo) -> float:
    try:
        return U.parse_quantity(value, dimension, _defaults(info))
    except U.UnitError as exc:
        raise ValueError(str(exc)) from None


_AXES = {
    "x": (1.0, 0.0, 0.0),
    "y": (0.0, 1.0, 0.0),
    "z": (0.0, 0.0, 1.0),
}


def parse_direction(value: Any) -> tuple[float, float, float]:
    """``"x"``, ``"-z"``, ``"+y"`` or a vector ``[x, y, z]`` -> unit vector."""
    if isinstance(value, str):
        s = value.strip().lower()
        sign = -1.0 if s.startswith("-") else 1.0
        s = s.lstrip("+-")
        if s not in _AXES:
            raise ValueError(f"unknown direction {value!r}; use x, y, z, -x, -y, -z (or +x ...) or a vector [x, y, z]")
        return tuple(sign * c for c in _AXES[s])
    if isinstance(value, (list, tuple)) and len(value) == 3:
        try:
            v = [float(c) for c in value]
        except (TypeError, ValueError):
            raise ValueError(f"direction {value!r} must hold three numbers") from None
        if any(isinstance(c, bool) for c in value):
            raise ValueError(f"direction {value!r} must hold three numbers")
        norm = math.sqrt(sum(c * c for c in v))
        if not math.isfinite(norm) or norm < 1e-12:
            raise ValueError(f"direction {list(value)} is a zero vector; give a non-zero axis such as [0, 0, 1]")
        return tuple(c / norm for c in v)
    raise ValueError(f"direction must be x, y, z, -x, -y, -z or a vector [x, y, z], got {value!r}")


Direction = Annotated[
    tuple[float, float, float],
    BeforeValidator(parse_direction),
    WithJsonSchema(
        {
            "anyOf": [
                {"type": "string", "enum": ["x", "y", "z", "-x", "-y", "-z", "+x", "+y", "+z"]},
                {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
            ],
            "description": "an axis name (x, -z, +y ...) or a vector [x, y, z]; normalised to unit length",
        }
    ),
]


def _resolve_path(value: Any, info: ValidationInfo) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ValueError("expected a file path (a non-empty string)")
    ctx = info.context or {}
    base = ctx.get("base_dir") or "."
    if value.startswith("package://"):
        return value  # resolved with package_dirs by the loader that reads it
    path = os.path.expanduser(value)
    if not os.path.isabs(path):
        path = os.path.normpath(os.path.join(base, path))
    return path


FilePath = Annotated[
    str,
    BeforeValidator(_resolve_path),
    WithJsonSchema({"type": "string", "description": "a file path, relative to the file that names it"}),
]
