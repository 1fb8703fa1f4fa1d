"""Payload data of the cell format (docs/cell-format.md "Payload"): a load's centre of gravity and inertia (grippers
and parts), and a robot's payload diagram (the maker's limits of mass against the centre of gravity's offset)."""

from __future__ import annotations

from pydantic import Field, model_validator

from .schema_base import Model
from .types import Inertia, Length, Mass

Inertia6 = tuple[Inertia, Inertia, Inertia, Inertia, Inertia, Inertia]


class PayloadPoint(Model):
    """One point of a payload diagram; a load is within the diagram when one point allows it.

    Up to `mass`, a load whose centre of gravity lies within the offsets given is allowed (an offset not given does
    not limit)."""

    mass: Mass = Field(..., gt=0, description="the heaviest load this point allows")
    offset: Length | None = Field(None, ge=0, description="largest distance of the centre of gravity from the flange "
                                  "centre (UR's 'centre of gravity offset')")
    lz: Length | None = Field(None, ge=0, description="largest offset along the flange's z axis (KUKA's, ABB's L_z)")
    lxy: Length | None = Field(None, ge=0, description="largest offset from the flange's z axis (L_xy)")

    @model_validator(mode="after")
    def _some_offset(self):
        if self.offset is None and self.lz is None and self.lxy is None:
            raise ValueError("a payload diagram point limits the centre of gravity: give `offset`, or `lz` and/or "
                             "`lxy`")
        return self


def com_field(frame: str):
    return Field(None, description=f"centre of gravity in the {frame} frame (default: its origin)")


def inertia_field():
    return Field(None, description="[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of gravity, kg m^2 (default: a "
                 "point mass)")


def diagram_field():
    return Field((), description="the maker's payload diagram: points {mass, offset | lz, lxy}; a load outside it "
                 "is CP112 (default: none, the centre of gravity is reported, not judged)")


__all__ = ["PayloadPoint", "Inertia6", "com_field", "inertia_field", "diagram_field", "Length"]
