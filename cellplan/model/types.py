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


# Below these, a positive value is no motion a robot or a conveyor makes (a unit slip or a broken value): the
# simulation would need years of samples. SI, with the unit the message shows.
MIN_MOTION = {"speed": (1e-4, 1e3, "mm/s"), "acceleration": (1e-3, 1e3, "mm/s^2"),
              "angular_speed": (math.radians(0.01), math.degrees(1), "deg/s"),
              "angular_acceleration": (math.radians(0.01), math.degrees(1), "deg/s^2")}
MIN_SPEED_RATIO = 1e-3  # 0.1 %


def quantity(dimension: str, description: str = "", minimum: tuple | None = None):
    """An ``Annotated[float]`` that reads a number or ``"<number> <unit>"`` as SI.

    ``minimum``: (smallest positive SI value, factor to the shown unit, shown unit) below which a positive
    value is refused (default :data:`MIN_MOTION` of the dimension).
    """
    minimum = minimum or MIN_MOTION.get(dimension)

    def convert(value: Any, info: ValidationInfo) -> float:
        try:
            v = U.parse_quantity(value, dimension, _defaults(info))
        except U.UnitError as exc:
            raise ValueError(str(exc)) from None
        if not math.isfinite(v):
            raise ValueError(f"{value!r} is not a finite {dimension.replace('_', ' ')}")
        if dimension == "length" and abs(v) > MAX_LENGTH:
            raise ValueError(f"{value!r} is {abs(v):.3g} m: no cell is larger than {MAX_LENGTH:g} m; check the unit")
        if minimum is not None and 0 < v < minimum[0]:
            lo, k, unit = minimum
            raise ValueError(f"{value!r} is {v * k:.3g} {unit}: below the physical minimum of {lo * k:g} {unit} "
                             "(nothing moves that slowly); check the unit")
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
SpeedRatio = quantity("ratio", "a fraction of the speed limits: a number in percent (70) or a string such as "
                      "\"70 %\" (at least 0.1 %)", (MIN_SPEED_RATIO, 100.0, "%"))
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
        x, y, z = _AXES[s]
        return (sign * x, sign * y, sign * z)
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
        return (v[0] / norm, v[1] / norm, v[2] / norm)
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
    if not ctx.get("follow_links") and _inside(path, base) and not _inside(os.path.realpath(path),
                                                                         os.path.realpath(base)):
        raise ValueError(f"{value!r} is a symbolic link that leads out of the cell file's folder; cellplan does not "
                         "follow it (a link committed beside a cell could make it read any file); name the file "
                         "itself, or set `cell.follow_links: true`")
    return path


def _inside(path: str, folder: str) -> bool:
    folder = os.path.abspath(folder)
    try:
        return os.path.commonpath([os.path.abspath(path), folder]) == folder
    except ValueError:  # different drives
        return False


FilePath = Annotated[
    str,
    BeforeValidator(_resolve_path),
    WithJsonSchema({"type": "string", "description": "a file path, relative to the file that names it"}),
]
