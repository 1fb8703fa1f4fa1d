"""A template's collision geometry read at run time from the maker's robot description (#41, docs/cell-format.md
"Robots and kinematic models"): the maker's URDF by its package:// URL and which of its links ride on which of the
template's link frames. The meshes themselves are never shipped: the user's `robot_descriptions` folders hold them."""

from __future__ import annotations

from pydantic import Field

from .schema_base import Model, Name, Pose


class MakerLink(Model):
    link: int = Field(..., ge=0, description="the template's link frame (0 = base, k = after joint k)")
    urdf_link: Name = Field(..., description="the maker's URDF link whose collision geometry rides on it")
    pose: Pose = Field(default_factory=Pose.model_construct, description="the URDF link's frame in the template's link frame")


class MakerGeometry(Model):
    """A template's collision geometry read at run time from the maker's robot description (#41)."""

    urdf: str = Field(..., pattern=r"^package://[A-Za-z0-9_.-]+/", description="package://PACKAGE/... URL of the "
                      "maker's URDF, found in the cell's `robot_descriptions` or CELLPLAN_ROBOT_DESCRIPTIONS")
    source: str = Field(..., description="whose meshes these are, for people")
    download: str | None = Field(None, description="where a user gets the description package")
    links: tuple[MakerLink, ...] = Field(..., min_length=1, description="the URDF links on the template's frames")
