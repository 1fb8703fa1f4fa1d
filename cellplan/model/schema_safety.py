"""The cell file's safety equipment (fences, the devices of every kind in DEVICES, zones): part of cellplan.model.schema,
which re-exports every name (docs/cell-format.md documents them with the rest)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Literal

from pydantic import Field, field_validator, model_validator

from .schema_base import Model, Name, Vec2, Vec3, Pose, Shape  # noqa: F401 - the models below use some of them
from .types import Angle, Length, Speed, Time  # noqa: F401


class Gate(Model):
    name: Name = Field(..., description="gate name")
    at: Length = Field(..., ge=0, description="distance along the fence polyline")
    width: Length = Field(..., gt=0, description="gate width")
    interlocked: bool = Field(True, description="opening the gate stops the robots")


class Fence(Model):
    name: Name = Field(..., description="fence name")
    path: tuple[Vec2, ...] = Field(..., min_length=2, description="polyline [x, y] on the floor")
    height: Length = Field(..., gt=0, description="fence height")
    gates: tuple[Gate, ...] = Field((), description="gates in the fence")


@dataclass(frozen=True)
class Approach:
    """What ISO 13855 needs of a device to give its minimum distance S: the row of the approach table
    (safety.iso13855.APPROACHES) and that row's inputs, SI. The table, not the device, holds the formula."""

    row: str  # a key of safety.iso13855.APPROACHES
    d: float | None = None  # m: detection capability (resolution)
    height: float | None = None  # m: H of a horizontal detection plane above the floor (parallel approach)
    K: float | None = None  # m/s: an approach speed replacing the standard's
    C: float | None = None  # m: an intrusion distance the device states (an interlocked guard's reach-through)


class Device(Model):
    """The base of every safety device kind (docs/safety-devices.md): a name, the hazard it `protects`, its
    response time, its section of `safety:`, its ISO 13855 approach and its floor geometry. Every consumer
    (the model's checks, the locator, the collision bodies, the run's distances, scenarios, the cell report and
    its figures) reads these, never the kind: a new kind is a subclass here and a row of :data:`DEVICES`."""

    name: Name = Field(..., description="device name")
    response_time: Time = Field(0.0, ge=0, description="detection (response) time of the device")
    protects: Name | None = Field(None, description="the hazard: a robot or a zone")

    section: ClassVar[str]  # its key under `safety:`
    label: ClassVar[str]  # what a message calls it
    measured_from: ClassVar[str]  # "plane": S to the plane between two floor points (the nearest approach);
    # "outline": S to the outline's outer edge (the approach to the farthest edge: ISO 13855 for a mat or field)
    colour: ClassVar[str]  # its colour in the layout figure and the 3-D view
    tag: ClassVar[str] = ""  # what the layout figure writes before its name
    hatch: ClassVar[str | None] = None  # an outline's hatch in the layout figure
    geometry: ClassVar[str]  # the key of its floor geometry (a finding about it is located there)

    def approach(self) -> Approach:
        """The ISO 13855 row and its inputs."""
        raise NotImplementedError

    def outlines(self) -> tuple[tuple[str, tuple[Vec2, ...]], ...]:
        """(figure name, floor points) of each figure ISO 13855 judges: a plane's two points, or an outline's
        polygon (an area scanner has one per field set). The first is the device's own name."""
        raise NotImplementedError

    def extent(self) -> tuple[float, float]:
        """(bottom, top) m of what is drawn in the 3-D view (a floor figure: a flat slab at its height)."""
        return 0.0, 0.01

    def signals(self) -> tuple[tuple[tuple, str], ...]:
        """(key path within the device, signal name) of each signal it reads (a scanner's field set switched by a
        program's `set:`): each must be one some program sets."""
        return ()

    def warnings(self) -> tuple[tuple[Vec2, ...], ...]:
        """Warning field outlines (drawn, never judged: a warning field slows or warns, it does not stop)."""
        return ()

    @property
    def locking(self) -> bool:
        """Whether it stays locked until the hazard has stopped (then closer than ISO 13855's S is allowed)."""
        return False


class LightCurtain(Device):
    name: Name = Field(..., description="curtain name")
    posts: tuple[Vec2, Vec2] = Field(..., description="the two posts [x, y] on the floor")
    bottom: Length = Field(0.3, ge=0, description="height of the lowest beam (default 300 mm)")
    height: Length = Field(..., gt=0, description="height of the protective field")
    resolution: Length = Field(..., gt=0, description="detection capability d")
    response_time: Time = Field(..., ge=0, description="detection (response) time of the curtain")
    approach_speed: Speed | None = Field(None, gt=0, description="K of ISO 13855 (default from its rules)")
    kind: Literal["curtain", "multi_beam", "single_beam", "parallel"] = Field(
        "curtain", description="ISO 13855 case: a curtain approached normally (resolution d), a multi-beam or "
        "single-beam device, or a horizontal field (parallel approach, at height `bottom`)")

    section: ClassVar[str] = "light_curtains"
    label: ClassVar[str] = "light curtain"
    measured_from: ClassVar[str] = "plane"
    colour: ClassVar[str] = "#9467bd"
    geometry: ClassVar[str] = "posts"

    def approach(self) -> Approach:
        return Approach(self.kind, self.resolution, self.bottom, self.approach_speed)

    def outlines(self):
        return ((self.name, self.posts),)

    def extent(self):
        return self.bottom, self.bottom + self.height


class FloorMat(Device):
    name: Name = Field(..., description="mat name")
    polygon: tuple[Vec2, ...] = Field(..., min_length=3, description="floor outline [x, y]")
    response_time: Time = Field(0.0, ge=0, description="detection time")
    protects: Name | None = Field(None, description="the robot or zone it guards")

    section: ClassVar[str] = "floor_mats"
    label: ClassVar[str] = "floor mat"
    measured_from: ClassVar[str] = "outline"
    colour: ClassVar[str] = "#8c564b"
    tag: ClassVar[str] = "mat "
    hatch: ClassVar[str | None] = ".."
    geometry: ClassVar[str] = "polygon"

    def approach(self) -> Approach:
        return Approach("mat")

    def outlines(self):
        return ((self.name, self.polygon),)


class FieldSet(Model):
    name: Name = Field(..., description="field set name")
    field: tuple[Vec2, ...] = Field(..., min_length=3, description="its protective field outline [x, y]")
    warning_field: tuple[Vec2, ...] | None = Field(None, min_length=3, description="its warning field outline")
    signal: Name | None = Field(None, description="the signal (a program's `set:`) that switches it on; none: "
                                "switched by the cycle")


class AreaScanner(Device):
    """A safety laser scanner (AOPDDR) whose protective field is a polygon on the floor or at a height."""

    name: Name = Field(..., description="scanner name")
    field: tuple[Vec2, ...] = Field(..., min_length=3, description="protective field outline [x, y]")
    height: Length = Field(0.0, ge=0, description="H: height of the field plane above the floor (default 0)")
    resolution: Length = Field(0.07, gt=0, description="detection capability d (default 70 mm)")
    response_time: Time = Field(..., ge=0, description="response time of the scanner")
    approach_angle: Angle = Field(0.0, ge=0, le=1.5707963267948966, description="angle between the direction "
                                  "of approach and the field plane: up to 30 deg parallel, beyond normal (ISO 13855)")
    approach_speed: Speed | None = Field(None, gt=0, description="K of ISO 13855 (default from its rules)")
    warning_field: tuple[Vec2, ...] | None = Field(None, min_length=3, description="warning field outline (drawn, "
                                                   "not judged: it warns, it does not stop)")
    field_sets: tuple[FieldSet, ...] = Field((), description="further field sets the cycle or a signal switches "
                                             "to; each protective field is judged over the whole cycle")

    section: ClassVar[str] = "area_scanners"
    label: ClassVar[str] = "area scanner"
    measured_from: ClassVar[str] = "outline"
    colour: ClassVar[str] = "#d62728"
    tag: ClassVar[str] = "scanner "
    hatch: ClassVar[str | None] = "//"
    geometry: ClassVar[str] = "field"

    def approach(self) -> Approach:
        parallel = self.approach_angle <= math.radians(30) + 1e-12
        return Approach("parallel" if parallel else "curtain", self.resolution, self.height, self.approach_speed)

    def outlines(self):
        return ((self.name, self.field),) + tuple((f"{self.name}@{f.name}", f.field) for f in self.field_sets)

    def extent(self):
        return self.height, self.height + 0.01

    def warnings(self):
        return tuple(w for w in (self.warning_field, *(f.warning_field for f in self.field_sets)) if w is not None)

    def signals(self):
        return tuple((("field_sets", k, "signal"), f.signal) for k, f in enumerate(self.field_sets) if f.signal)


class InterlockedGuard(Device):
    """An interlocked door or gate: opening it stops the robots it protects (ISO 14119, ISO 13855)."""

    name: Name = Field(..., description="guard name")
    posts: tuple[Vec2, Vec2] = Field(..., description="the two ends [x, y] of its opening on the floor")
    height: Length = Field(2.0, gt=0, description="height of the door (default 2000 mm; drawn)")
    response_time: Time = Field(..., ge=0, description="from the guard starting to open to its interlock's stop "
                                "signal")
    guard_locking: bool = Field(False, description="the guard stays locked until the hazard has stopped (then "
                                "its distance may be shorter than S)")
    reach_through: Length = Field(0.0, ge=0, description="C: ISO 13857 reach-through distance of the gap the "
                                  "guard opens before its interlock trips (default 0)")
    approach_speed: Speed | None = Field(None, gt=0, description="K of ISO 13855 (default 1600 mm/s)")

    section: ClassVar[str] = "interlocked_guards"
    label: ClassVar[str] = "interlocked guard"
    measured_from: ClassVar[str] = "plane"
    colour: ClassVar[str] = "#e6550d"
    tag: ClassVar[str] = "guard "
    geometry: ClassVar[str] = "posts"

    def approach(self) -> Approach:
        return Approach("interlocked_guard", K=self.approach_speed, C=self.reach_through)

    @property
    def locking(self) -> bool:
        return self.guard_locking

    def outlines(self):
        return ((self.name, self.posts),)

    def extent(self):
        return 0.0, self.height


DEVICES: tuple[type[Device], ...] = (LightCurtain, FloorMat, AreaScanner, InterlockedGuard)  # every device kind


MAX_ZONE_VERTICES = 256  # a prism zone's floor polygon (docs/limits.md): every zone check passes over its edges
MAX_ZONES = 100  # zones of a cell (docs/limits.md): each is checked over every move, its samples kept for the run


class Zone(Model):
    name: Name = Field(..., description="zone name")
    rule: Literal["forbidden", "reduced_speed", "monitored", "interference"] = Field(
        ..., description="forbidden: robots never enter; reduced_speed: TCP at most `speed` inside; monitored: report "
        "entries; interference: one of its `robots` inside at a time (the others wait before the motion that may "
        "enter)")
    box: tuple[Vec3, Vec3] | None = Field(None, description="[[xmin, ymin, zmin], [xmax, ymax, zmax]]")
    polygon: tuple[Vec2, ...] | None = Field(None, min_length=3, description="floor polygon of a prism")
    z: Vec2 | None = Field(None, description="prism: [zmin, zmax] (default [0, 2500 mm])")
    speed: Speed = Field(0.25, gt=0, description="reduced_speed: TCP speed limit (default 250 mm/s)")
    applies_to: Literal["tcp", "robot"] | None = Field(
        None, description="reduced_speed and interference: the TCP inside, or any point of the robot, gripper or part "
        "inside (default: tcp; interference zones: robot)")
    collaborative: bool = Field(False, description="speed and separation monitoring (ISO/TS 15066): report the "
                                "protective separation distance along the cycle")
    robots: tuple[Name, ...] = Field((), description="robots the rule applies to (default all)")
    relative_to: Name | None = Field(None, description="frame the zone coordinates are given in")

    @field_validator("polygon", mode="after")
    @classmethod
    def _few_vertices(cls, v):
        if v is not None and len(v) > MAX_ZONE_VERTICES:  # #36 H2: each distance to it is a pass over its edges
            raise ValueError(f"a zone's polygon has at most {MAX_ZONE_VERTICES} vertices, got {len(v)}: simplify "
                             "the outline (docs/limits.md)")
        return v

    @model_validator(mode="after")
    def _one_shape(self):
        if (self.box is None) == (self.polygon is None):
            raise ValueError("a zone needs exactly one of `box` or `polygon`")
        return self

    @property
    def watches(self) -> str:
        """What enters the zone: "tcp" or "robot" (its default by rule)."""
        return self.applies_to or ("robot" if self.rule == "interference" else "tcp")


class Safety(Model):
    fences: tuple[Fence, ...] = Field((), description="guard fences")
    light_curtains: tuple[LightCurtain, ...] = Field((), description="light curtains (ISO 13855 distance checked)")
    floor_mats: tuple[FloorMat, ...] = Field((), description="pressure-sensitive mats")
    area_scanners: tuple[AreaScanner, ...] = Field((), description="safety laser scanners (ISO 13855 distance of "
                                                   "each protective field)")
    interlocked_guards: tuple[InterlockedGuard, ...] = Field((), description="interlocked doors and gates (ISO "
                                                             "13855 distance, or guard locking)")
    zones: tuple[Zone, ...] = Field((), description="forbidden, reduced-speed and monitored zones")
    iso13855_edition: Literal["2010", "2024"] = Field("2010", description="ISO 13855 edition of the distances")
    supplementary_distance: Length = Field(0.0, ge=0, description="ISO 13855:2024 Z added to every device distance")
    sensor_uncertainty: Length = Field(0.0, ge=0, description="ISO/TS 15066 Z_d of the person-detecting sensor")
    robot_uncertainty: Length = Field(0.0, ge=0, description="ISO/TS 15066 Z_r of the robot's position")

    @property
    def devices(self) -> tuple[Device, ...]:
        """Every safety device of every kind, in the order of :data:`DEVICES`."""
        return tuple(d for kind in DEVICES for d in getattr(self, kind.section))

    def located_devices(self) -> tuple[tuple[tuple, Device], ...]:
        """(key path in the cell file, device) of every device: ("safety", SECTION, index)."""
        return tuple((("safety", kind.section, i), d) for kind in DEVICES
                     for i, d in enumerate(getattr(self, kind.section)))

    def device(self, name: str) -> Device | None:
        """The device named ``name`` (a figure name ``SCANNER@SET`` or a body ``NAME#k`` gives its device)."""
        name = name.split("#")[0].split("@")[0]
        return next((d for d in self.devices if d.name == name), None)

    @field_validator("zones", mode="before")
    @classmethod
    def _few_zones(cls, v):
        if isinstance(v, (list, tuple)) and len(v) > MAX_ZONES:  # #36 H2: counted before any is read
            raise ValueError(f"a cell has at most {MAX_ZONES} zones, got {len(v)}: merge the zones that share a rule "
                             "and robots (docs/limits.md)")
        return v


# --------------------------------------------------------------------------- #
# products and tasks


class SafetyCore(Safety):
    """:class:`Safety` of a file without area scanners and interlocked guards (schema.CellCore): those kinds'
    validators are built only for a file that has them (start-up, #38: about a third of the safety schema's build)."""

    area_scanners: tuple[()] = Field((), description="none in this file")
    interlocked_guards: tuple[()] = Field((), description="none in this file")


CORE_ABSENT = ("area_scanners", "interlocked_guards")  # the sections SafetyCore leaves out
