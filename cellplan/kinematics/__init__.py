"""Kinematics: chains (vector, DH, URDF) in one canonical form, FK, Jacobian, IK (method.md §1-§3).

Pure, batched array functions in SI units; builds a robot's chain from the cell model.
"""

from __future__ import annotations

from .chain import (  # noqa: F401 - the package's public API
    PRISMATIC, REVOLUTE, Chain, RobotKinematics, chain_from_axes, chain_from_dh, chain_from_vectors, fk,
    jacobian, jacobian_from_frames, joint_torques, manipulability,
)
from .robot import robot_chain, robot_kinematics, tool_matrix  # noqa: F401
