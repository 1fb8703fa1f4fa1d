"""Reference checks on the raw YAML of a cell file whose schema has errors.

When pydantic rejects a file there is no cell model to check, but the names a file
defines and refers to can still be read from the raw mappings: the references of
tasks, targets and tools are checked too (CP102), so that one run reports both kinds
of problem.
"""

from __future__ import annotations

import difflib

from .. import yamlio
from ..errors import Finding, Severity


def _list(data, key) -> list:
    """``data[key]`` when it is a list (a scalar where a list belongs is reported by the schema), else []."""
    items = data.get(key) if isinstance(data, dict) else None
    return items if isinstance(items, list) else []


def _names(data, section) -> list[str]:
    items = _list(data, section)
    return [str(x["name"]) for x in items if isinstance(x, dict) and isinstance(x.get("name"), (str, int))]


def raw_reference_findings(doc: yamlio.Document) -> list[Finding]:
    """CP102 for every reference of a task, target or tool to a name the file does not define."""
    data = doc.data if isinstance(doc.data, dict) else {}
    robots = _names(data, "robots")
    grippers = _names(data, "grippers")
    feeders = _names(data, "feeders")
    stops = [f"{c.get('name')}.{s.get('name')}" for c in _list(data, "conveyors") if isinstance(c, dict)
             for s in _list(c, "stops") if isinstance(s, dict)]
    targets = _names(data, "targets")
    frames = robots + feeders + _names(data, "conveyors") + stops + targets + _names(data, "obstacles") + ["world"]
    out: list[Finding] = []

    def check(value, known, what, loc):
        if not isinstance(value, str) or value in known:
            return
        close = difflib.get_close_matches(value, known, n=1, cutoff=0.5)
        line, col = doc.locate(loc)
        out.append(Finding(Severity.ERROR, "CP102", f"unknown {what} `{value}`", doc.path, line, col,
                           yamlio.dotted(loc), f"did you mean `{close[0]}`?" if close else
                           f"known {what}s: " + ", ".join(sorted(set(known))[:12])))

    for i, t in enumerate(_list(data, "tasks")):
        if not isinstance(t, dict):
            continue
        check(t.get("robot"), robots, "robot", ("tasks", i, "robot"))
        check(t.get("from"), feeders + stops, "feeder or conveyor stop", ("tasks", i, "from"))
        check(t.get("to"), frames, "frame", ("tasks", i, "to"))
        check(t.get("gripper"), grippers, "gripper", ("tasks", i, "gripper"))
    for i, t in enumerate(_list(data, "targets")):
        if isinstance(t, dict):
            check(t.get("robot"), robots, "robot", ("targets", i, "robot"))
            check(t.get("relative_to"), frames, "frame", ("targets", i, "relative_to"))
    for i, r in enumerate(_list(data, "robots")):
        if isinstance(r, dict) and isinstance(r.get("tool"), dict):
            check(r["tool"].get("gripper"), grippers, "gripper", ("robots", i, "tool", "gripper"))
    return out
