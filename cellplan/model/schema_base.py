"""The base of the cell format's models: the frozen SI model class, units, the world, poses and shapes."""

from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, model_validator

from .types import (
    Angle,
    FilePath,
    Length,
)

def _name(value: str) -> str:
    """A name is text a person reads in reports and CI logs: no control, bidi-override or zero-width characters."""
    import unicodedata

    bad = sorted({f"U+{ord(c):04X}" for c in value if not c.isprintable() and (c != " ")
                  and unicodedata.category(c)[0] in "CZ"})
    if bad:
        raise ValueError(f"a name may not hold control, bidi or invisible characters ({', '.join(bad)}); use "
                         "letters, digits, spaces and punctuation")
    return value


Name = Annotated[str, AfterValidator(_name)]
Vec3 = tuple[Length, Length, Length]
Vec2 = tuple[Length, Length]


class Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, defer_build=True)


# --------------------------------------------------------------------------- #
# cell header


class Units(Model):
    length: Literal["mm", "m", "cm", "in"] = Field("mm", description="unit of bare length numbers")
    angle: Literal["deg", "rad"] = Field("deg", description="unit of bare angle numbers")


class World(Model):
    gravity: tuple[float, float, float] = Field(
        (0.0, 0.0, -9.81),
        description="gravity in the world frame, m/s^2; ISO 9787 puts world z against gravity",
    )


class ReachChecks(Model):
    joint_margin: Angle = Field(0.08726646259971647, description="warn when a joint is closer than this to a limit (default 5 deg; for a translational joint the same number in length units)")
    joint_margin_length: Length = Field(0.005, description="margin for translational joints (default 5 mm)")
    min_manipulability: float = Field(1e-3, ge=0, description="warn as `singular` below this Yoshikawa manipulability (m^3, default 1e-3)")
    max_condition: float = Field(100.0, gt=1, description="warn as `singular` above this Jacobian condition number (default 100)")
    position_tolerance: Length = Field(1e-5, gt=0, description="position error accepted as reached (default 0.01 mm)")
    orientation_tolerance: Angle = Field(1.7453292519943295e-4, gt=0, description="orientation error accepted (default 0.01 deg)")


class Checks(Model):
    reach: ReachChecks = Field(default_factory=ReachChecks.model_construct, description="thresholds of `cellplan reach`")


class CellInfo(Model):
    name: Name = Field("cell", description="name of the cell, used in reports")
    description: str = Field("", description="free text, shown in reports")
    units: Units = Field(default_factory=Units.model_construct, description="default units of bare numbers in this file")
    world: World = Field(default_factory=World.model_construct, description="the world frame (ISO 9787: z against gravity)")
    checks: Checks = Field(default_factory=Checks.model_construct, description="thresholds of the analysis commands")
    follow_links: bool = Field(False, description="read files this cell names (meshes, URDFs, specs) through "
                               "symbolic links that lead out of the cell file's folder (default: refused, CP010)")


# --------------------------------------------------------------------------- #
# poses and shapes


class Pose(Model):
    """A frame: position ``xyz`` and orientation ``rpy`` (R = Rz(yaw) Ry(pitch) Rx(roll))."""

    xyz: Vec3 = Field((0.0, 0.0, 0.0), description="position [x, y, z] (mm by default)")
    rpy: tuple[Angle, Angle, Angle] = Field(
        (0.0, 0.0, 0.0), description="[roll, pitch, yaw] about the fixed x, y, z axes (deg by default)"
    )
    relative_to: Name | None = Field(
        None, description="the named frame this pose is given in (default: the world frame)"
    )


ShapeKind = Literal["box", "cylinder", "sphere", "capsule", "mesh"]


class Shape(Model):
    """A collision/visual primitive or a mesh, placed by ``pose`` in its owner's frame."""

    name: Name | None = Field(None, description="shape name (optional)")
    kind: ShapeKind = Field(..., description="box, cylinder, sphere, capsule or mesh")
    size: Vec3 | None = Field(None, description="box: edge lengths [x, y, z]")
    radius: Length | None = Field(None, gt=0, description="cylinder, sphere, capsule")
    length: Length | None = Field(None, gt=0, description="cylinder, capsule: length along the shape's z")
    file: FilePath | None = Field(None, description="mesh: STL, OBJ, PLY or DAE file, relative to this file")
    scale: float = Field(1.0, gt=0, le=1e6, allow_inf_nan=False,
                         description="mesh: factor applied to the mesh's coordinates (at most 10^6)")
    mesh_units: Literal["m", "mm"] = Field("m", description="mesh: unit of the file's coordinates")
    pose: Pose = Field(default_factory=Pose.model_construct, description="placement in the owner's frame")

    @model_validator(mode="after")
    def _fields_of_kind(self):
        need = {"box": ["size"], "cylinder": ["radius", "length"], "capsule": ["radius", "length"],
                "sphere": ["radius"], "mesh": ["file"]}[self.kind]
        missing = [f for f in need if getattr(self, f) is None]
        if missing:
            raise ValueError(f"a {self.kind} needs `{'`, `'.join(missing)}`")
        if self.size is not None and min(self.size) <= 0:
            raise ValueError("box `size` must be positive in every direction")
        return self
