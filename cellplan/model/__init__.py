"""The cell model: the only package that knows the cell file format.

>>> from cellplan.model import load_cell
>>> result = load_cell("cells/scara_flashlight.yaml")   # doctest: +SKIP
>>> result.ok, result.cell.robots[0].name               # doctest: +SKIP
"""

from __future__ import annotations

from ..errors import AnalysisError
from . import schema
from .frames import pose_matrix, resolve, world_pose
from .loader import LoadResult, load_cell, parse_cell, require_cell, template_names
from .schema import Cell

__all__ = [
    "Cell", "LoadResult", "load_cell", "parse_cell", "require_cell", "template_names", "robot_chain",
    "robot_kinematics", "tool_matrix", "resolve", "world_pose", "pose_matrix", "schema",
]


def robot_chain(robot: schema.Robot):
    """The kinematic chain (SI) of a validated robot."""
    from .. import kinematics as K

    kin = robot.kinematics
    if kin is None:
        raise AnalysisError(f"robot `{robot.name}` has no kinematic model")
    if kin.vector is not None:
        return K.chain_from_vectors(kin.vector.joints, kin.vector.end, pose_matrix(kin.vector.flange))
    if kin.dh is not None:
        return K.chain_from_dh(kin.dh.joints, kin.dh.convention, pose_matrix(kin.dh.flange))
    from ..urdf import chain_from_urdf

    return chain_from_urdf(kin.urdf.file, kin.urdf.base_link, kin.urdf.tip_link, kin.urdf.package_dirs)


def tool_matrix(robot: schema.Robot, cell: Cell | None = None):
    """TCP in the flange frame: the robot's `tool.tcp`, else its gripper's TCP, else identity."""
    if robot.tool.tcp is not None:
        return pose_matrix(robot.tool.tcp)
    if robot.tool.gripper is not None and cell is not None:
        try:
            return pose_matrix(cell.gripper(robot.tool.gripper).tcp)
        except KeyError:
            pass
    import numpy as np

    return np.eye(4)


def robot_kinematics(robot: schema.Robot, cell: Cell | None = None):
    """A :class:`cellplan.kinematics.RobotKinematics`: chain, base pose in the world, tool."""
    from ..kinematics import RobotKinematics

    base = resolve(cell, robot.base.relative_to) @ pose_matrix(robot.base) if cell is not None else pose_matrix(robot.base)
    return RobotKinematics(robot.name, robot_chain(robot), base, tool_matrix(robot, cell))
