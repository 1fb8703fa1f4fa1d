"""Where a finding of an analysis is written in the cell file.

Analyses name what a finding is about (:class:`cellplan.errors.Finding`'s ``element``, ``robot``, ``task``,
``step``); the file format knows where that is. :func:`locator` finds an element's line; :func:`located` gives
the finding its ``path``/``line``/``column`` (for one in motion the step that made the move: its program
instruction or task) and ``related`` (the element the move met: SARIF ``relatedLocations``, JSON ``related``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import replace

from ..errors import Finding
from . import schema as S


def locator(cell: S.Cell, doc, path: str):
    """``locate(section, name) -> (path, line, column)`` of an element's ``name`` key; ``section`` is a top-level
    list (``obstacles``) or a dotted one (``safety.zones``)."""

    def locate(section: str, name: str | tuple | None):
        if section in ("key", "path", "program"):  # name: a tuple
            if not isinstance(name, tuple):
                raise TypeError(f"locate({section!r}, name): the name is a tuple, got {name!r}")
            if section == "key":  # the key's path, e.g. ("cycle", "takt")
                line, col = doc.locate_key(name) if doc else (None, None)
                return str(path), line, col
            if section == "path":  # a key path, e.g. ("robots", 0, "program", 3) (model.steps.Instruction.at)
                line, col = doc.locate(name) if doc and name else (None, None)
                return str(path), line, col
            robot, k = name  # "program": (robot, instruction index)
            i = next((i for i, r in enumerate(cell.robots) if r.name == robot), None)
            if i is None or not doc or not 0 <= k < len(cell.robots[i].program):
                return str(path), None, None
            line, col = doc.locate(("robots", i, "program", k))
            return str(path), line, col
        parts = tuple(section.split("."))
        items: object = cell
        for p in parts:
            items = getattr(items, p, ())
        for i, item in enumerate(items if isinstance(items, Iterable) else ()):
            if getattr(item, "name", None) == name:
                line, col = doc.locate_key(parts + (i, "name")) if doc else (None, None)
                return str(path), line, col
        return str(path), None, None

    return locate


SECTIONS = {"zone": ("safety.zones",), "device": tuple(f"safety.{k.section}" for k in S.DEVICES), "gripper": ("grippers",),
            "obstacle": ("obstacles", "safety.fences", "conveyors", "feeders", "robots")}


def _step_location(f, locate):
    """Where the step of a finding in motion is written: the program instruction, or the task."""
    m = re.match(r"step (\d+)\b", f.step or "")
    if m and f.task is None and f.robot:
        loc = locate("program", (f.robot, int(m.group(1)) - 1))
        if loc[1] is not None:
            return loc
    if f.task:
        loc = locate("tasks", f.task)
        if loc[1] is not None:
            return loc
    return None


def _element_location(f, locate):
    kind, name = f.element
    if kind == "key":
        loc = locate("key", name)
        return loc if loc[1] is not None else None
    for section in SECTIONS.get(kind, ()):
        loc = locate(section, name.split("/")[0])
        if loc[1] is not None:
            return loc
    return None


def related_locations(f, locate) -> tuple:
    """((path, line, column, message), ...): for a finding in motion located at its step, the element it met
    (the obstacle, the zone), as SARIF ``relatedLocations`` and JSON ``related``."""
    if f.step is None or f.element is None or _step_location(f, locate) is None:
        return ()
    loc = _element_location(f, locate)
    if loc is None:
        return ()
    kind, name = f.element
    return ((loc[0], loc[1], loc[2], f"{kind} `{name}`"),)


def locate_finding(f, locate):
    """(path, line, column) of what a finding of the cell run is about: for one in motion the
    step that made the move (its program instruction or its task; the element it met is a related location),
    else its element (obstacle, zone, device: ``ROBOT/BODY`` names the robot), else its task, else its robot;
    ``locate`` from :func:`locator`."""
    if f.step is not None:
        loc = _step_location(f, locate)
        if loc is not None:
            return loc
    if f.element is not None:
        loc = _element_location(f, locate)
        if loc is not None:
            return loc
    for section, name in (("tasks", f.task), ("robots", f.robot)):
        if name:
            loc = locate(section, name)
            if loc[1] is not None:
                return loc
    return locate("", None)


def located(f: Finding, locate) -> Finding:
    """``f`` with its file location and related locations (``locate`` from :func:`locator`); a finding that has
    a line already is returned as it is."""
    if f.line is not None:
        return f
    path, line, col = locate_finding(f, locate)
    return replace(f, path=path or f.path, line=line, column=col, related=f.related or related_locations(f, locate))
