"""A robot template's link geometry belongs to the template's kinematics (docs/collision.md).

The templates' link meshes (UR's collision meshes, placed in the link frames) enclose the links of the robot
the template describes. A cell that takes a template but states its own `kinematics:` with other link lengths,
offsets or twists moves those frames: the meshes would then ride on the wrong places and no longer enclose the
links (an upper arm made 800 mm long keeps a 425 mm mesh, and whatever stands by its far half is never seen).
The kinematic parameters that place the frames are compared here; where any differs, the template's link
shapes are not used (its masses are kept) and the links fall back to skeleton capsules, which the certified
check does not cover (CP316)."""

from __future__ import annotations

import math

from . import schema as S

TOL_LENGTH = 1e-9  # m: parameters equal within this are the same (the same value written in other units)
TOL_ANGLE = 1e-9  # rad

_DH = (("d", "length"), ("a", "length"), ("alpha", "angle"), ("theta", "angle"), ("offset", None))
_VECTOR = (("e", "direction"), ("b", "vector"))


def _text(v, what: str) -> str:
    if what == "length":
        return f"{v * 1e3:g} mm"
    if what == "angle":
        return f"{math.degrees(v):g} deg"
    if what == "vector":
        return "[" + ", ".join(f"{x * 1e3:g}" for x in v) + "] mm"
    return "[" + ", ".join(f"{x:g}" for x in v) + "]"


def _differs(a, b, what: str) -> bool:
    tol = TOL_ANGLE if what in ("angle", "direction") else TOL_LENGTH
    if isinstance(a, (tuple, list)):
        return len(a) != len(b) or any(abs(float(x) - float(y)) > tol for x, y in zip(a, b))
    return abs(float(a) - float(b)) > tol


def _pose_differences(given: S.Pose, template: S.Pose, label: str) -> list[str]:
    out = []
    if _differs(given.xyz, template.xyz, "vector"):
        out.append(f"{label} xyz {_text(template.xyz, 'vector')} -> {_text(given.xyz, 'vector')}")
    if _differs(given.rpy, template.rpy, "angle"):
        out.append(f"{label} rpy [{', '.join(f'{math.degrees(x):g}' for x in template.rpy)}] -> "
                   f"[{', '.join(f'{math.degrees(x):g}' for x in given.rpy)}] deg")
    if given.relative_to != template.relative_to:
        out.append(f"{label} relative_to")
    return out


def kinematic_differences(given: S.Kinematics, template: S.Kinematics) -> list[str]:
    """What places the link frames differently in ``given`` than in ``template`` (empty: the same frames).
    Joint limits, speeds, accelerations, names and efforts do not place frames and are not compared."""
    if given.kind != template.kind:
        return [f"given as `{given.kind}` instead of the template's `{template.kind}`"]
    if given.kind == "urdf":
        g, t = given.urdf, template.urdf
        return [k for k in ("file", "base_link", "tip_link") if str(getattr(g, k)) != str(getattr(t, k))]
    g, t = getattr(given, given.kind), getattr(template, template.kind)
    out = []
    if len(g.joints) != len(t.joints):
        return [f"{len(g.joints)} joints instead of the template's {len(t.joints)}"]
    if given.kind == "dh" and g.convention != t.convention:
        out.append(f"convention {t.convention} -> {g.convention}")
    for i, (jg, jt) in enumerate(zip(g.joints, t.joints), 1):
        label = f"joint {i}" + (f" (`{jt.name}`)" if jt.name else "")
        if jg.type != jt.type:
            out.append(f"{label} type {jt.type} -> {jg.type}")
            continue
        for key, what in (_DH if given.kind == "dh" else _VECTOR):
            what = what or ("length" if jt.type == "T" else "angle")
            a, b = getattr(jg, key), getattr(jt, key)
            if _differs(a, b, what):
                out.append(f"{label} {key} {_text(b, what)} -> {_text(a, what)}")
    if given.kind == "vector" and _differs(g.end, t.end, "vector"):
        out.append(f"end {_text(t.end, 'vector')} -> {_text(g.end, 'vector')}")
    out += _pose_differences(g.flange, t.flange, "flange")
    return out


def fitted_links(template: S.RobotTemplate, given_fields: dict) -> tuple[tuple | None, list[str]]:
    """The links a robot merged from ``template`` and the cell's ``given_fields`` keeps, and why not the
    template's: (None, []) when the template's links fit (the cell keeps the template's kinematics, or states
    its own `links:`), else (the template's links without their shapes, the kinematic differences); none of
    them (their masses neither) when the joints are not the template's."""
    kin = given_fields.get("kinematics")
    if kin is None or template.kinematics is None or "links" in given_fields:
        return None, []
    if not any(lg.shapes for lg in template.links):
        return None, []
    diff = kinematic_differences(kin, template.kinematics)
    if not diff:
        return None, []
    if _joint_count(kin) != _joint_count(template.kinematics):  # the template's links are other links
        return (), diff
    kept = tuple(lg.model_copy(update={"shapes": ()}) for lg in template.links)
    return kept, diff


def _joint_count(kin: S.Kinematics) -> int | None:
    return None if kin.kind == "urdf" else len(getattr(kin, kin.kind).joints)
