"""The payload in use per robot (docs/cell-format.md "Payload"): what each robot carries (its gripper, and with
each part a grip takes the gripper and that part), its centre of gravity and inertia at the flange, against the
rated payload and the maker's payload diagram (CP112 outside it, and above `max_inertia`).

The held part's frame is at the TCP (as the collision check holds it, docs/collision.md); a gripper's `com` is in
the flange frame. A load without `com` has its centre of gravity at its frame's origin, without `inertia` it is
a point mass. Offsets (SI, m) are those of the combined centre of gravity in the flange frame: ``lz`` along the
flange's z axis, ``lxy`` from it, ``offset`` from the flange centre."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import Severity
from .. import transforms as tf
from . import schema as S
from .steps import grips


@dataclass(frozen=True)
class Load:
    """One load a robot carries: the gripper, with a part or without."""

    robot: str
    gripper: str | None
    part: str | None
    mass: float  # kg, gripper and part
    cog: tuple[float, float, float]  # m, in the flange frame
    inertia_z: float  # kg m^2 about the flange's z axis
    allowed: float | None  # kg the payload diagram allows at this centre of gravity (None: no diagram)
    at: tuple = ()  # data path of the grip (or of tool.gripper) it comes from

    @property
    def lz(self) -> float:
        return abs(self.cog[2])

    @property
    def lxy(self) -> float:
        return math.hypot(self.cog[0], self.cog[1])

    @property
    def offset(self) -> float:
        return math.sqrt(sum(c * c for c in self.cog))


@dataclass(frozen=True)
class PayloadUse:
    """A robot's payload in use: its heaviest load (the one judged first), against what it is rated for."""

    robot: str
    rated: float | None  # kg
    load: Load | None  # None: no gripper and no part held
    loads: tuple[Load, ...] = ()
    max_inertia: float | None = None

    @property
    def fraction(self) -> float | None:
        return None if self.rated is None or self.load is None else self.load.mass / self.rated

    @property
    def diagram(self) -> str:
        """'within', 'outside' (some load outside the diagram), 'no diagram' or 'nothing carried'."""
        if self.load is None:
            return "nothing carried"
        if all(x.allowed is None for x in self.loads):
            return "no diagram"
        return "outside" if any(x.allowed is not None and x.mass > x.allowed for x in self.loads) else "within"


def allowed_mass(diagram, cog) -> float | None:
    """The heaviest load ``diagram`` (PayloadPoints) allows with its centre of gravity at ``cog`` (flange frame, m):
    the largest `mass` of the points whose offsets all hold (0 when none does); None without a diagram."""
    if not diagram:
        return None
    lz, lxy = abs(cog[2]), math.hypot(cog[0], cog[1])
    off = math.sqrt(lz * lz + lxy * lxy)
    ok = [p.mass for p in diagram if (p.offset is None or off <= p.offset + 1e-12)
          and (p.lz is None or lz <= p.lz + 1e-12) and (p.lxy is None or lxy <= p.lxy + 1e-12)]
    return max(ok, default=0.0)


def _tensor(i6) -> np.ndarray:
    if i6 is None:
        return np.zeros((3, 3))
    xx, yy, zz, xy, xz, yz = i6
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], float)


def _inertia_z(masses) -> float:
    """About the flange's z axis: each (mass, cog in the flange frame, rotation into the flange frame, inertia
    tensor about its cog) by the parallel-axis theorem."""
    out = 0.0
    for m, c, R, I in masses:
        out += float((R @ I @ R.T)[2, 2]) + m * (c[0] ** 2 + c[1] ** 2)
    return out


def _tcp(robot: S.Robot, g: S.Gripper | None) -> np.ndarray:
    pose = robot.tool.tcp if robot.tool.tcp is not None else (g.tcp if g is not None else S.Pose())
    return tf.pose_to_matrix(np.asarray(pose.xyz, float), np.asarray(pose.rpy, float))


def _load(robot: S.Robot, g: S.Gripper | None, part: S.Part | None, at: tuple) -> Load:
    masses = []
    if g is not None:
        masses.append((g.mass, np.asarray(g.com or (0.0, 0.0, 0.0), float), np.eye(3), _tensor(g.inertia)))
    if part is not None and part.mass is not None:
        T = _tcp(robot, g)
        c = T[:3, :3] @ np.asarray(part.com or (0.0, 0.0, 0.0), float) + T[:3, 3]
        masses.append((part.mass, c, T[:3, :3], _tensor(part.inertia)))
    mass = sum(m for m, *_ in masses)
    centre = np.asarray(sum(m * c for m, c, *_ in masses) / mass) if mass > 0 else np.zeros(3)
    cog = (float(centre[0]), float(centre[1]), float(centre[2]))
    return Load(robot.name, g.name if g is not None else None, part.name if part is not None else None, mass, cog,
                _inertia_z(masses), allowed_mass(robot.payload_diagram, cog), at)


def _part(cell: S.Cell, name: str) -> S.Part | None:
    for p in cell.products:
        for part in p.parts:
            if isinstance(part, S.Part) and part.name == name:
                return part
    return None


def payload_use(cell: S.Cell) -> list[PayloadUse]:
    """Per robot of ``cell`` (in order): every load it carries (its gripper alone, and gripper and part for each
    part its grips take, once per part) and the heaviest of them."""
    grippers = {g.name: g for g in cell.grippers}
    held: dict[str, list] = {}
    for x in grips(cell):
        part = _part(cell, x.part) if x.part else None
        if part is None or part.mass is None:
            continue
        seen = held.setdefault(x.robot, [])
        if all(p.name != part.name or gn != x.gripper for p, gn, _ in seen):
            seen.append((part, x.gripper, x.at + (("part",) if x.task is not None else ("grip",))))
    out = []
    for i, r in enumerate(cell.robots):
        g = grippers.get(r.tool.gripper) if r.tool.gripper else None
        loads = [_load(r, g, None, ("robots", i, "tool", "gripper"))] if g is not None else []
        loads += [_load(r, grippers.get(gn) or g, part, at) for part, gn, at in held.get(r.name, [])]
        load = max(loads, key=lambda x: (x.mass, x.offset), default=None)
        out.append(PayloadUse(r.name, r.payload, load, tuple(loads), r.max_inertia))
    return out


def _describe(x: Load) -> str:
    what = (f"part `{x.part}` with gripper `{x.gripper}`" if x.part and x.gripper else
            f"part `{x.part}`" if x.part else f"gripper `{x.gripper}`")
    return (f"{what} ({x.mass:.3g} kg, centre of gravity {x.offset * 1e3:.0f} mm from the flange: "
            f"lz {x.lz * 1e3:.0f} mm, lxy {x.lxy * 1e3:.0f} mm)")


def describe_use(use: PayloadUse, short: bool = False) -> str:
    """One line of a robot's payload in use (the cell report; ``short``: the ISO 9946 sheet, without the load's
    names and inertia)."""
    x = use.load
    if x is None:
        return "nothing carried (no gripper, no part with a mass)"
    fraction = use.fraction if use.rated else None  # a load and a rated payload: a fraction (0 kg rated: none)
    rated = (f" of the rated {use.rated:.3g} kg ({fraction * 100:.0f} %)" if fraction is not None else
             " (no rated payload stated)")
    what = (f"gripper `{x.gripper}` and part `{x.part}`" if x.gripper and x.part else
            f"part `{x.part}`" if x.part else f"gripper `{x.gripper}`")
    judged = {"no diagram": "not judged: no payload diagram", "within": "within the payload diagram",
              "outside": "OUTSIDE the payload diagram (CP112)"}[use.diagram]
    if short:
        return (f"{x.mass:.3g} kg ({fraction * 100:.0f} %)" if fraction is not None else f"{x.mass:.3g} kg") + (
            f", centre of gravity {x.offset * 1e3:.0f} mm from the flange, "
            + {"no diagram": "no payload diagram"}.get(use.diagram, judged.replace(" (CP112)", "")))
    return (f"{x.mass:.3g} kg{rated}: {what}; centre of gravity {x.offset * 1e3:.0f} mm from the flange (lz "
            f"{x.lz * 1e3:.0f} mm, lxy {x.lxy * 1e3:.0f} mm), {judged}; " + (
                f"moment of inertia about the flange axis {x.inertia_z:.3g} kg m²" if x.inertia_z > 0 else
                "no moment of inertia given (point masses)"))


def check_payload_diagram(cell: S.Cell, rep) -> None:
    """CP112 for a load outside its robot's payload diagram and for one whose moment of inertia about the flange
    axis exceeds the robot's `max_inertia`: at the grip (or the robot's `tool.gripper`), once per load."""
    for use in payload_use(cell):
        for x in use.loads:
            if x.allowed is not None and x.mass > x.allowed + 1e-12:
                rep.add(Severity.ERROR, "CP112", f"robot `{use.robot}`: {_describe(x)} is outside its payload "
                        f"diagram: at that centre of gravity it allows {x.allowed:.3g} kg", x.at,
                        "move the load's centre of gravity closer to the flange, lighten it, or take a robot rated "
                        "for it (the maker's payload diagram)")
            if use.max_inertia is not None and x.inertia_z > use.max_inertia * (1 + 1e-9):
                rep.add(Severity.ERROR, "CP112", f"robot `{use.robot}`: {_describe(x)} has a moment of inertia "
                        f"of {x.inertia_z:.3g} kg m² about the flange axis, more than its rated "
                        f"{use.max_inertia:.3g} kg m² (`max_inertia`)", x.at,
                        "bring the load's mass closer to the flange axis, or take a robot rated for it")
