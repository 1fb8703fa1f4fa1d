"""Layout studies: the variants of a cell a study asks for, and the paths into the cell's YAML they change.

A path names a value of the cell file: sections and keys by name, list items by index
(``xyz[0]``) or, for lists of named items, by name (``robots.left.base.xyz[0]``).
Values vary as ranges (``{from, to, step}``) or lists; ``linked`` paths follow a varied
one by the same change (a target moved with its fixture). Searches: the full grid, seeded
random sampling, a Latin hypercube (scipy), each deterministic for its seed.
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass

from ..model.study import axis_values, get_path, parse_path, path_step  # noqa: F401 - the file format's rules

import numpy as np


def set_path(data, path: str, value):
    """A copy of ``data`` with the value at ``path`` replaced (the path must exist)."""
    out = copy.deepcopy(data)
    node = out
    keys = parse_path(path)
    for key in keys[:-1]:
        parent, k = path_step(node, key, path)
        node = parent[k]
    parent, k = path_step(node, keys[-1], path)
    parent[k] = value
    return out


@dataclass(frozen=True)
class Axis:
    """One varied path and its values."""

    path: str
    values: tuple

    @property
    def numeric(self) -> bool:
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.values)


def variants(axes: list[Axis], method: str = "grid", samples: int = 0, seed: int = 0) -> list[dict]:
    """The variants (path -> value) of a search, in a fixed order: grid, random or lhs."""
    if method == "grid":
        return [dict(zip([a.path for a in axes], combo)) for combo in itertools.product(*(a.values for a in axes))]
    if samples < 1:
        raise ValueError(f"search `{method}` needs `samples`")
    if method == "random":
        rng = np.random.default_rng(seed)
        picks = [rng.integers(0, len(a.values), samples) for a in axes]
    elif method == "lhs":
        from scipy.stats import qmc

        u = qmc.LatinHypercube(d=len(axes), seed=seed).random(samples)
        picks = [np.minimum((u[:, k] * len(a.values)).astype(int), len(a.values) - 1) for k, a in enumerate(axes)]
    else:
        raise ValueError(f"unknown search `{method}` (grid, random, lhs)")
    return [{a.path: a.values[int(p[i])] for a, p in zip(axes, picks)} for i in range(samples)]


def apply(data, variant: dict, linked: dict | None = None) -> dict:
    """The cell data of a variant: every varied path set; each linked path moved by its leader's change."""
    out = data
    for path, value in variant.items():
        old = get_path(data, path)
        out = set_path(out, path, value)
        for follower, leader in (linked or {}).items():
            if leader == path and isinstance(old, (int, float)) and isinstance(value, (int, float)):
                out = set_path(out, follower, get_path(data, follower) + (value - old))
    return out
