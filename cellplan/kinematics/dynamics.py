"""Rigid-body dynamics of a robot (method.md §5) by pinocchio, built from the canonical chain.

[D1] τ = B(q) q̈ + C(q, q̇) q̇ + F_v q̇ + g(q): pinocchio's RNEA gives τ, its ABA q̈, CRBA B(q)
and its Coriolis matrix C(q, q̇). The model is the canonical chain of kinematics.chain (joint
i placed by F_{i-1}, moving about or along its z), link i's inertia in its frame P_i (the
cell's `links:` mass, com and inertia; a link given a mass without an inertia is taken as a
solid sphere of radius :data:`DEFAULT_RADIUS` about its centre of mass), the payload on the
last link and motor inertias as armature (k_r² J_m). pinocchio is imported only here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import AnalysisError, InputError
from .chain import PRISMATIC, Chain

DEFAULT_RADIUS = 0.05  # m


@dataclass(frozen=True)
class LinkInertia:
    """Mass (kg), centre of mass (3,) m and inertia (3, 3) kg m² about it, in link frame P_k."""

    mass: float
    com: np.ndarray
    inertia: np.ndarray | None = None

    def tensor(self) -> np.ndarray:
        """(3, 3) kg m² about the centre of mass: the given one, else a solid sphere of DEFAULT_RADIUS."""
        if self.inertia is not None:
            return np.asarray(self.inertia, dtype=float)
        return np.eye(3) * 0.4 * self.mass * DEFAULT_RADIUS ** 2


@dataclass
class Dynamics:
    """A pinocchio model and data of a chain, with gravity in the robot's base frame."""

    model: object
    data: object
    n: int
    offsets: np.ndarray | None = None  # added to the joint values (the chain's offsets)

    def _q(self, q):
        q = np.asarray(q, float)
        return q if self.offsets is None else q + self.offsets

    def rnea(self, q, qd, qdd) -> np.ndarray:
        """[D1] Joint torques (n,) for q, q̇, q̈ (n,) each (friction not included)."""
        import pinocchio as pin

        return np.array(pin.rnea(self.model, self.data, self._q(q), np.asarray(qd, float),
                                 np.asarray(qdd, float)))

    def aba(self, q, qd, tau) -> np.ndarray:
        """Forward dynamics: q̈ (n,) under joint torques ``tau`` (n,)."""
        import pinocchio as pin

        return pin.aba(self.model, self.data, self._q(q), np.asarray(qd, float), np.asarray(tau, float)).copy()

    def mass_matrix(self, q) -> np.ndarray:
        """B(q), (n, n)."""
        import pinocchio as pin

        B = np.array(pin.crba(self.model, self.data, self._q(q)))
        lower = np.tril_indices(self.n, -1)
        B[lower] = B.T[lower]  # crba fills the upper triangle
        return B

    def coriolis(self, q, qd) -> np.ndarray:
        """C(q, q̇), (n, n): C q̇ is the Coriolis and centrifugal torque."""
        import pinocchio as pin

        return np.array(pin.computeCoriolisMatrix(self.model, self.data, self._q(q), np.asarray(qd, float)))

    def gravity(self, q) -> np.ndarray:
        """g(q), (n,)."""
        import pinocchio as pin

        return np.array(pin.computeGeneralizedGravity(self.model, self.data, self._q(q)))

    def energy(self, q, qd) -> float:
        """Kinetic plus potential energy (J)."""
        import pinocchio as pin

        q, qd = self._q(q), np.asarray(qd, float)
        return float(pin.computeKineticEnergy(self.model, self.data, q, qd)
                     + pin.computePotentialEnergy(self.model, self.data, q))


def chain_dynamics(chain: Chain, links: dict, payload: LinkInertia | None = None, gravity_base=(0.0, 0.0, -9.81),
                   armature=None) -> Dynamics:
    """Build the dynamic model of ``chain``.

    Parameters
    ----------
    chain : Chain
        Without mimic joints.
    links : dict
        Link index k (1..n) -> :class:`LinkInertia` in frame P_k (link 0, the base, does not move).
    payload : LinkInertia, optional
        On the last link, in its frame P_n (gripper and part).
    gravity_base : array_like, shape (3,)
        Gravity (m/s²) in the robot's base frame.
    armature : array_like, shape (n,), optional
        Reflected motor inertias k_r² J_m (kg m²).
    """
    try:
        import pinocchio as pin
    except ImportError:
        raise InputError("the dynamic model needs pinocchio: pip install 'cellplan[dynamics]'") from None
    if chain.coupling is not None:
        raise AnalysisError("the dynamic model takes chains without mimic joints")
    n = len(chain.types)
    if not any(li.mass > 0 for li in links.values()):
        raise InputError("no link masses: give the links' `mass` and `com` (robot `links:`, in the link frames "
                         "of docs/collision.md) for the dynamic model")
    model = pin.Model()
    parent = 0
    for i, kind in enumerate(chain.types):
        F = chain.fixed[i]
        jm = pin.JointModelPZ() if kind == PRISMATIC else pin.JointModelRZ()
        jid = model.addJoint(parent, jm, pin.SE3(F[:3, :3].copy(), F[:3, 3].copy()), chain.names[i])
        li = links.get(i + 1)
        if li is not None and li.mass > 0:
            model.appendBodyToJoint(jid, pin.Inertia(li.mass, np.asarray(li.com, float), li.tensor()), pin.SE3.Identity())
        parent = jid
    if payload is not None and payload.mass > 0:
        model.appendBodyToJoint(parent, pin.Inertia(payload.mass, np.asarray(payload.com, float), payload.tensor()),
                                pin.SE3.Identity())
    model.gravity.linear = np.asarray(gravity_base, float)
    if armature is not None:
        model.armature = np.asarray(armature, float)
    return Dynamics(model, model.createData(), n, np.array(chain.offsets, float) if np.any(chain.offsets) else None)
