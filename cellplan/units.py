"""Quantities with units, as cell files write them.

A value is either a bare number, read in the file's default unit, or a string
``"<number> <unit>"`` such as ``"0.85 m"`` or ``"1.2 rad"``. Everything comes out
in SI: metres, radians, seconds, kilograms, and derived units.
"""

from __future__ import annotations

import math
import re

from .errors import UnitError  # noqa: F401 - raised here, one home in cellplan.errors

# unit symbol -> (dimension, factor to SI)
UNITS: dict[str, tuple[str, float]] = {
    "m": ("length", 1.0),
    "cm": ("length", 1e-2),
    "mm": ("length", 1e-3),
    "um": ("length", 1e-6),
    "µm": ("length", 1e-6),
    "in": ("length", 0.0254),
    "rad": ("angle", 1.0),
    "deg": ("angle", math.pi / 180.0),
    "°": ("angle", math.pi / 180.0),
    "s": ("time", 1.0),
    "ms": ("time", 1e-3),
    "min": ("time", 60.0),
    "h": ("time", 3600.0),
    "kg": ("mass", 1.0),
    "g": ("mass", 1e-3),
    "m/s": ("speed", 1.0),
    "mm/s": ("speed", 1e-3),
    "m/min": ("speed", 1.0 / 60.0),
    "rad/s": ("angular_speed", 1.0),
    "deg/s": ("angular_speed", math.pi / 180.0),
    "m/s^2": ("acceleration", 1.0),
    "m/s2": ("acceleration", 1.0),
    "mm/s^2": ("acceleration", 1e-3),
    "mm/s2": ("acceleration", 1e-3),
    "rad/s^2": ("angular_acceleration", 1.0),
    "rad/s2": ("angular_acceleration", 1.0),
    "deg/s^2": ("angular_acceleration", math.pi / 180.0),
    "deg/s2": ("angular_acceleration", math.pi / 180.0),
    "N": ("force", 1.0),
    "Nm": ("torque", 1.0),
    "N*m": ("torque", 1.0),
    "kg*m^2": ("inertia", 1.0),
    "kg m^2": ("inertia", 1.0),
    "kgm2": ("inertia", 1.0),
    "W": ("power", 1.0),
    "kW": ("power", 1e3),
    "degC": ("temperature", 1.0),
    "°C": ("temperature", 1.0),
    "%": ("ratio", 0.01),
    "1/min": ("rate", 1.0 / 60.0),
    "/min": ("rate", 1.0 / 60.0),
    "1/s": ("rate", 1.0),
    "/s": ("rate", 1.0),
    "1/h": ("rate", 1.0 / 3600.0),
    "/h": ("rate", 1.0 / 3600.0),
}

LENGTH_UNITS = sorted(u for u, (d, _) in UNITS.items() if d == "length")
ANGLE_UNITS = sorted(u for u, (d, _) in UNITS.items() if d == "angle")

_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([^\s\d].*?)?\s*$")

# The default unit per dimension when a bare number is given; cell.units may
# change length and angle.
BASE_DEFAULTS = {
    "length": "mm",
    "angle": "deg",
    "time": "s",
    "mass": "kg",
    "speed": "mm/s",
    "angular_speed": "deg/s",
    "acceleration": "mm/s^2",
    "angular_acceleration": "deg/s^2",
    "force": "N",
    "torque": "Nm",
    "inertia": "kg*m^2",
    "power": "W",
    "temperature": "degC",
    "ratio": "%",
    "rate": "1/min",
}


def defaults_for(length: str = "mm", angle: str = "deg") -> dict[str, str]:
    """Default unit per dimension for a file whose base units are ``length``/``angle``."""
    d = dict(BASE_DEFAULTS)
    d["length"] = length
    d["angle"] = angle
    d["speed"] = f"{length}/s" if f"{length}/s" in UNITS else "mm/s"
    d["angular_speed"] = f"{angle}/s"
    d["acceleration"] = f"{length}/s^2" if f"{length}/s^2" in UNITS else "mm/s^2"
    d["angular_acceleration"] = f"{angle}/s^2"
    return d




def parse_quantity(value, dimension: str, defaults: dict[str, str] | None = None) -> float:
    """Return ``value`` in SI units of ``dimension``.

    >>> parse_quantity("0.85 m", "length")
    0.85
    >>> parse_quantity(850, "length")
    0.85
    """
    defaults = defaults or BASE_DEFAULTS
    if isinstance(value, bool):
        raise UnitError(f"expected a {dimension}, got a boolean")
    if isinstance(value, (int, float)):
        unit = defaults[dimension]
        number = float(value)
    elif isinstance(value, str):
        m = _QUANTITY.match(value)
        if not m:
            raise UnitError(
                f"cannot read {value!r} as a {dimension}; write a number, or a number and a unit "
                f"such as '{_example(dimension)}'"
            )
        number = float(m.group(1))
        unit = (m.group(2) or defaults[dimension]).strip()
        if unit not in UNITS:
            raise UnitError(
                f"unknown unit {unit!r} in {value!r}; {dimension} units: "
                + ", ".join(u for u, (dd, _) in UNITS.items() if dd == dimension)
            )
        if UNITS[unit][0] != dimension:
            raise UnitError(
                f"{value!r} is a {UNITS[unit][0]}, but a {dimension} is expected here "
                f"(e.g. '{_example(dimension)}')"
            )
    else:
        raise UnitError(f"expected a {dimension} (number or '<number> <unit>'), got {type(value).__name__}")
    if not math.isfinite(number):
        raise UnitError(f"{value!r} is not a finite number")
    return number * UNITS[unit][1]


def _example(dimension: str) -> str:
    unit = BASE_DEFAULTS.get(dimension, "")
    return f"12.5 {unit}".strip()


def joint_values(values, kinds, length: str = "mm", angle: str = "deg") -> list[float]:
    """Joint values as a cell file writes them (``kinds``: "R" angle, "T" length, per joint; bare numbers in the
    file's ``length`` and ``angle`` units) in rad and m."""
    d = defaults_for(length, angle)
    return [parse_quantity(v, "angle" if k == "R" else "length", d) for v, k in zip(values, kinds)]
