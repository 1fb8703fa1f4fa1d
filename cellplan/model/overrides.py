"""Per-joint overrides of a template robot's kinematics (docs/cell-format.md "Templates").

A robot with `model:` may write only what changes, joint by joint::

    kinematics: {dh: {joints: [{acceleration: 200}, {}, {velocity: 90}, {}, {}, {}]}}

One entry per template joint, in order; each entry holds only the fields that change (an empty mapping keeps the
joint as the template has it). Such a table has no joint `type` (the template's joints have theirs): that is what
marks it as an override, merged here into the template's own table before the cell is validated. A table whose
entries state `type` replaces the template's as before.

The merge works on the raw file data: the template's bare numbers are given their unit (the template's own
`units:`), so the merged table reads the same in a cell written in m or rad; the cell's values keep the cell's
units. The merged kinematics equal the template's where nothing was overridden, so the template's link meshes
stay (model/template_geometry.py compares the frames, not limits or speeds).
"""

from __future__ import annotations

import copy
import difflib

from .. import units as U
from .. import yamlio
from ..errors import Finding, Severity

# raw key -> dimension (None: the joint type decides: angle for R, length for T; "motion:..." likewise)
_JOINT_DIMS = {"d": "length", "a": "length", "alpha": "angle", "theta": "angle", "offset": None, "limits": None,
               "velocity": "speed", "acceleration": "acceleration", "jerk": "acceleration", "b": "length"}
_FIELDS = ("name", "limits", "velocity", "acceleration", "jerk", "effort", "d", "a", "alpha", "theta", "offset", "e",
           "b")


def _dim(key: str, jtype: str) -> str | None:
    dim = _JOINT_DIMS.get(key, "")
    if dim is None:
        return "length" if jtype == "T" else "angle"
    if dim in ("speed", "acceleration") and jtype != "T":
        return "angular_" + dim
    return dim or None


def _with_unit(value, dim: str, defaults: dict):
    """A bare number of the template with the template's unit (a string), anything else as it is."""
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)):
        return f"{value!r} {defaults[dim]}"
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return value
        return f"{value.strip()} {defaults[dim]}"
    if isinstance(value, list):
        return [_with_unit(v, dim, defaults) for v in value]
    return value


def _unitful_joint(joint: dict, defaults: dict) -> dict:
    jtype = joint.get("type", "R")
    out = {}
    for k, v in joint.items():
        dim = _dim(k, jtype) if k in _JOINT_DIMS else None
        out[k] = _with_unit(v, dim, defaults) if dim else v
    return out


def _unitful_pose(pose, defaults: dict):
    if not isinstance(pose, dict):
        return pose
    out = dict(pose)
    if "xyz" in out:
        out["xyz"] = _with_unit(out["xyz"], "length", defaults)
    if "rpy" in out:
        out["rpy"] = _with_unit(out["rpy"], "angle", defaults)
    return out


def is_override(kin) -> bool:
    """True when ``kin`` (raw) is a per-joint override: one table whose joint entries are mappings without `type`."""
    if not isinstance(kin, dict) or len(kin) != 1:
        return False
    kind, table = next(iter(kin.items()))
    if kind not in ("dh", "vector") or not isinstance(table, dict):
        return False
    joints = table.get("joints")
    return (isinstance(joints, list) and bool(joints) and all(isinstance(j, dict) for j in joints)
            and not any("type" in j for j in joints))


def merge_overrides(doc: yamlio.Document, base_dir: str, findings: list[Finding]) -> object:
    """``doc.data`` with each template robot's per-joint override merged into the template's table (a copy when
    anything was merged); a finding for an override that cannot be merged (then the robot is left as written)."""
    from .loader import find_template

    data = doc.data
    if not isinstance(data, dict):
        return data
    robots = data.get("robots")
    if not isinstance(robots, list):
        return data
    out: dict | None = None
    for i, robot in enumerate(robots):
        if not (isinstance(robot, dict) and isinstance(robot.get("model"), str) and is_override(robot.get("kinematics"))):
            continue
        path = find_template(robot["model"], base_dir)
        if path is None:
            continue  # CP101 after validation
        merged = _merged(robot, path, doc, i, findings)
        if merged is None:
            continue
        if out is None:
            out = copy.copy(data)
            out["robots"] = list(robots)
        out["robots"][i] = merged
    return data if out is None else out


def _template_table(path):
    try:
        tdoc = yamlio.load(path)
    except Exception:  # noqa: BLE001 - a template that cannot be read is reported by the template loader
        return None, None
    tdata = tdoc.data
    if tdoc.findings or not isinstance(tdata, dict) or not isinstance(tdata.get("robot"), dict):
        return None, None
    units = tdata.get("units")
    if not isinstance(units, dict):
        units = {}
    defaults = U.defaults_for(units.get("length", "mm"), units.get("angle", "deg"))
    return tdata["robot"].get("kinematics"), defaults


def _merged(robot: dict, path, doc, i: int, findings: list[Finding]) -> dict | None:
    kind, table = next(iter(robot["kinematics"].items()))
    tkin, defaults = _template_table(path)
    if not isinstance(tkin, dict):
        return None  # the template's own errors are reported when it is loaded
    where = ("robots", i, "kinematics", kind)
    if kind not in tkin or not isinstance(tkin[kind], dict):
        line, col = doc.locate_key(where)
        given = next(iter(tkin), "?")
        findings.append(Finding(
            Severity.ERROR, "CP010",
            f"robot template `{robot['model']}` gives its kinematics as `{given}`, not `{kind}`: a per-joint "
            "override names the template's table", doc.path, line, col, yamlio.dotted(where),
            f"write `kinematics: {{{given}: {{joints: [...]}}}}`, one entry per joint with only what changes"))
        return None
    tjoints = tkin[kind].get("joints")
    joints = table["joints"]
    if not isinstance(tjoints, list) or len(joints) != len(tjoints):
        n = len(tjoints) if isinstance(tjoints, list) else 0
        line, col = doc.locate(where + ("joints",))
        findings.append(Finding(
            Severity.ERROR, "CP010",
            f"robot `{robot.get('name', i + 1)}`: {len(joints)} joint entries override the template "
            f"`{robot['model']}`'s {n} joints", doc.path, line, col, yamlio.dotted(where + ("joints",)),
            f"give one entry per joint, in order ({n} in all), each with only the fields that change; `{{}}` keeps a "
            "joint as the template has it"))
        return None
    bad = False
    for j, entry in enumerate(joints):
        for key in entry:
            if key not in _FIELDS:
                line, col = doc.locate_key(where + ("joints", j, key))
                close = difflib.get_close_matches(str(key), _FIELDS, n=1, cutoff=0.6)
                findings.append(Finding(
                    Severity.ERROR, "CP011", f"unknown key `{key}` in a joint override", doc.path, line, col,
                    yamlio.dotted(where + ("joints", j, key)),
                    f"did you mean `{close[0]}`?" if close else "a joint override may change: " + ", ".join(_FIELDS)))
                bad = True
    if bad:
        return None
    ttable = {k: v for k, v in tkin[kind].items() if k != "joints"}
    for k in ("flange",):
        if k in ttable:
            ttable[k] = _unitful_pose(ttable[k], defaults)
    if "end" in ttable:
        ttable["end"] = _with_unit(ttable["end"], "length", defaults)
    merged_joints = []
    for tj, entry in zip(tjoints, joints):
        base = _unitful_joint(tj, defaults) if isinstance(tj, dict) else {}
        base.update(entry)
        merged_joints.append(base)
    ttable.update({k: v for k, v in table.items() if k != "joints"})
    ttable["joints"] = merged_joints
    out = dict(robot)
    out["kinematics"] = {kind: ttable}
    return out
