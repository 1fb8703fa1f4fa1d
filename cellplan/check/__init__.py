"""Cell checks that need analyses, on top of the model's static checks.

:func:`load_checked`: a file's static findings plus the checks that need an
analysis (per-joint lists against the robot's joints, check/joints.py; the ISO
13855 light-curtain distances against each robot's reach). `cellplan validate`
and every command that loads a cell go through it; `cellplan check` runs the
stages on top (check/cell.py). :func:`locator` and :func:`locate_finding` put a
finding at its file line: the step that made a move, the element it met.
"""

from __future__ import annotations

import os

from ..model import LoadResult, load_cell
from ..model.loader import ensure_ok
from ..model import schema as S
from ..model.checks import Report


def load_checked(path: str | os.PathLike) -> LoadResult:
    """:func:`cellplan.model.load_cell` plus the checks that need analyses (when the file has no errors)."""
    return checked(load_cell(path))


def checked(result: LoadResult) -> LoadResult:
    """The checks that need analyses added to a loaded (or parsed) cell's findings, when it has no errors."""
    if result.cell is None or result.errors or result.document is None:
        return result
    rep = Report(result.document)
    from .joints import check_joint_lists

    check_joint_lists(result.cell, rep)
    if any(lc.protects for lc in result.cell.safety.light_curtains):
        from ..safety.checks import check_light_curtains  # numpy and the kinematics: only when needed

        check_light_curtains(result.cell, rep)
    if rep.findings:
        doc_path = result.document.path
        result.findings.extend(rep.findings)
        result.findings.sort(key=lambda f: (f.path != doc_path, f.line or 0, f.column or 0, f.code))
    return result


def require_checked(path: str | os.PathLike) -> S.Cell:
    """A cell for analysis; :class:`CellError` (exit 2) when it has errors, static or not."""
    return ensure_ok(load_checked(path), path)


def locator(cell: S.Cell, doc, path: str):
    """``locate(section, name) -> (path, line, column)`` of an element's ``name`` key; ``section`` is a top-level
    list (``obstacles``) or a dotted one (``safety.zones``)."""

    def locate(section: str, name: str | None):
        if section == "key":  # name: the key's path, e.g. ("cycle", "takt")
            line, col = doc.locate_key(tuple(name)) if doc else (None, None)
            return str(path), line, col
        if section == "program":  # name: (robot, instruction index)
            robot, k = name
            i = next((i for i, r in enumerate(cell.robots) if r.name == robot), None)
            if i is None or not doc or not 0 <= k < len(cell.robots[i].program):
                return str(path), None, None
            line, col = doc.locate(("robots", i, "program", k))
            return str(path), line, col
        parts = tuple(section.split("."))
        items = cell
        for p in parts:
            items = getattr(items, p, ())
        for i, item in enumerate(items):
            if getattr(item, "name", None) == name:
                line, col = doc.locate_key(parts + (i, "name")) if doc else (None, None)
                return str(path), line, col
        return str(path), None, None

    return locate


SECTIONS = {"zone": ("safety.zones",), "device": ("safety.light_curtains", "safety.floor_mats"), "gripper": ("grippers",),
            "obstacle": ("obstacles", "safety.fences", "conveyors", "feeders", "robots")}


def _step_location(f, locate):
    """Where the step of a finding in motion is written: the program instruction, or the task."""
    import re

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
    if getattr(f, "step", None) is None or f.element is None or _step_location(f, locate) is None:
        return ()
    loc = _element_location(f, locate)
    if loc is None:
        return ()
    kind, name = f.element
    return ((loc[0], loc[1], loc[2], f"{kind} `{name}`"),)


def locate_finding(f, locate):
    """(path, line, column) of what a simulation finding (sim.program.Finding) is about: for one in motion the
    step that made the move (its program instruction or its task; the element it met is a related location),
    else its element (obstacle, zone, device: ``ROBOT/BODY`` names the robot), else its task, else its robot;
    ``locate`` from :func:`locator`."""
    if getattr(f, "step", None) is not None:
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


def require_located(path: str | os.PathLike):
    """(cell, locate): a cell for analysis and ``locate(section, name) -> (path, line, column)`` of an element."""
    result = load_checked(path)
    cell, doc = ensure_ok(result, path), result.document
    return cell, locator(cell, doc, str(path))
