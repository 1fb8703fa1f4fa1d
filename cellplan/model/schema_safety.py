"""The cell file's safety equipment (fences, light curtains, floor mats, zones): part of cellplan.model.schema,
which re-exports every name (docs/cell-format.md documents them with the rest)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from .schema_base import Model, Name, Vec2, Vec3, Pose, Shape  # noqa: F401 - the models below use some of them
from .types import Length, Speed, Time  # noqa: F401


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


class LightCurtain(Model):
    name: Name = Field(..., description="curtain name")
    posts: tuple[Vec2, Vec2] = Field(..., description="the two posts [x, y] on the floor")
    bottom: Length = Field(0.3, ge=0, description="height of the lowest beam (default 300 mm)")
    height: Length = Field(..., gt=0, description="height of the protective field")
    resolution: Length = Field(..., gt=0, description="detection capability d")
    response_time: Time = Field(..., ge=0, description="detection (response) time of the curtain")
    protects: Name | None = Field(None, description="the hazard: a robot or a zone")
    approach_speed: Speed | None = Field(None, gt=0, description="K of ISO 13855 (default from its rules)")
    kind: Literal["curtain", "multi_beam", "single_beam", "parallel"] = Field(
        "curtain", description="ISO 13855 case: a curtain approached normally (resolution d), a multi-beam or "
        "single-beam device, or a horizontal field (parallel approach, at height `bottom`)")


class FloorMat(Model):
    name: Name = Field(..., description="mat name")
    polygon: tuple[Vec2, ...] = Field(..., min_length=3, description="floor outline [x, y]")
    response_time: Time = Field(0.0, ge=0, description="detection time")
    protects: Name | None = Field(None, description="the robot or zone it guards")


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
    zones: tuple[Zone, ...] = Field((), description="forbidden, reduced-speed and monitored zones")
    iso13855_edition: Literal["2010", "2024"] = Field("2010", description="ISO 13855 edition of the distances")
    supplementary_distance: Length = Field(0.0, ge=0, description="ISO 13855:2024 Z added to every device distance")
    sensor_uncertainty: Length = Field(0.0, ge=0, description="ISO/TS 15066 Z_d of the person-detecting sensor")
    robot_uncertainty: Length = Field(0.0, ge=0, description="ISO/TS 15066 Z_r of the robot's position")

    @field_validator("zones", mode="before")
    @classmethod
    def _few_zones(cls, v):
        if isinstance(v, (list, tuple)) and len(v) > MAX_ZONES:  # #36 H2: counted before any is read
            raise ValueError(f"a cell has at most {MAX_ZONES} zones, got {len(v)}: merge the zones that share a rule "
                             "and robots (docs/limits.md)")
        return v


# --------------------------------------------------------------------------- #
# products and tasks
