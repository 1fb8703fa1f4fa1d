"""Link frames of a canonical chain: where each link's geometry sits, for collision checking (method.md §2, §11).

Link k's frame is P_k = F_0 · M_1 · F_1 · … · M_k (P_0 = the base frame): the frame of
joint k after its motion, whose origin lies on joint k's axis. Link k runs from there
to the next joint's origin, P_k · F_k (the last link to the flange, P_n · F_n).
"""

from __future__ import annotations

import math

import numpy as np

from .chain import PRISMATIC, Chain


def moving_values(chain: Chain, q) -> np.ndarray:
    """The values of every moving joint (with mimic joints), offsets added: (N, n) from ``q`` (N, dof) or (dof,)."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    if chain.coupling is not None:
        q = q @ chain.coupling.T + chain.coupling_offset
    return q + chain.offsets


def link_frames_moving(chain: Chain, qm) -> np.ndarray:
    """[K2] Link frames P_0..P_n, (N, n + 1, 4, 4) in m, from moving-joint values ``qm`` (N, n) (offsets included)."""
    qm = np.atleast_2d(np.asarray(qm, dtype=float))
    N, n = qm.shape[0], len(chain.types)
    if N == 1:  # one pose (the collision check's case): plain 4x4 products
        out = np.empty((1, n + 1, 4, 4))
        P = np.eye(4)
        out[0, 0] = P
        for i, kind in enumerate(chain.types):
            P = P @ chain.fixed[i]  # then the joint's motion about (along) its z axis, applied to P's columns
            v = float(qm[0, i])
            if kind == PRISMATIC:
                P[:3, 3] += v * P[:3, 2]
            else:
                c, s = math.cos(v), math.sin(v)
                x, y = P[:3, 0].copy(), P[:3, 1].copy()
                P[:3, 0], P[:3, 1] = c * x + s * y, c * y - s * x
            out[0, i + 1] = P
        return out
    out = np.empty((N, n + 1, 4, 4))
    P = np.broadcast_to(np.eye(4), (N, 4, 4)).copy()
    out[:, 0] = P
    for i, kind in enumerate(chain.types):
        P = P @ chain.fixed[i]
        M = np.broadcast_to(np.eye(4), (N, 4, 4)).copy()
        if kind == PRISMATIC:
            M[:, 2, 3] = qm[:, i]
        else:
            c, s = np.cos(qm[:, i]), np.sin(qm[:, i])
            M[:, 0, 0], M[:, 0, 1], M[:, 1, 0], M[:, 1, 1] = c, -s, s, c
        P = P @ M
        out[:, i + 1] = P
    return out


def link_frames(chain: Chain, q) -> np.ndarray:
    """Link frames P_0..P_n in the base frame, (N, n + 1, 4, 4) in m, for joint values ``q`` (N, dof) or (dof,)."""
    return link_frames_moving(chain, moving_values(chain, q))


def joint_variation_to_moving(chain: Chain, V) -> np.ndarray:
    """Bound of the moving joints' variation (..., n) from the independent joints' variation ``V`` (..., dof) (one
    vector or one per row; the same for nonnegative joint speeds)."""
    V = np.asarray(V, dtype=float)
    return V @ np.abs(chain.coupling).T if chain.coupling is not None else V


def _segments(chain: Chain) -> np.ndarray:
    """(n,) bounds of |o_{i+1} - o_i| for i = 0..n-1: |F_i's translation| plus, when joint i + 1 is prismatic, its
    largest |value| (unbounded when the joints are coupled)."""
    n = len(chain.types)
    seg = np.linalg.norm(chain.fixed[:n, :3, 3], axis=1)
    for i, kind in enumerate(chain.types):
        if kind == PRISMATIC:
            seg[i] += (max(abs(chain.lower[i] + chain.offsets[i]), abs(chain.upper[i] + chain.offsets[i]))
                       if chain.coupling is None else np.inf)
    return seg


def axis_radii(chain: Chain, rho) -> np.ndarray:
    """[C1] Configuration-independent bounds of how far link k's geometry lies from joint j's axis.

    Parameters
    ----------
    chain : Chain
    rho : array_like, shape (n + 1,)
        Per link, the radius (m) of a sphere about its frame's origin that encloses its geometry.

    Returns
    -------
    ndarray, shape (n + 1, n)
        Coefficient c_{k,j} of the moving joint j's variation in link k's motion bound
        L_k = Σ_j c_{k,j} V_j: r_{j,k} = Σ_{i=j}^{k-1} |o_{i+1} - o_i| + ρ_k for a revolute joint
        j ≤ k, 1 for a prismatic one, 0 for j > k. |o_{i+1} - o_i| is |F_i's translation| plus,
        when joint i + 1 is prismatic, its largest |value|.
    """
    n = len(chain.types)
    rho = np.asarray(rho, dtype=float)
    seg = _segments(chain)
    c = np.zeros((n + 1, n))
    for k in range(1, n + 1):
        for j in range(1, k + 1):  # moving joint j (1-based) sits at the origin of P_j
            if chain.types[j - 1] == PRISMATIC:
                c[k, j - 1] = 1.0
                continue
            c[k, j - 1] = sum(seg[i] for i in range(j, k)) + rho[k]  # o_j .. o_k
    return c


def reverse_axis_radii(chain: Chain, m: int, radius: float) -> np.ndarray:
    """[C1] How far geometry on link ``m`` (within ``radius`` of its frame's origin) lies from the axes of the
    joints after it: (n,) r'_j = ρ_m + Σ_{i=m}^{j-1} |o_{i+1} - o_i| for revolute j > m, 1 for prismatic ones,
    0 for j ≤ m — the coefficients of link m's motion seen from a later link (a self pair's bound)."""
    n = len(chain.types)
    seg = _segments(chain)
    c = np.zeros(n)
    for j in range(m + 1, n + 1):  # 1-based joint j, at the origin of P_j
        if chain.types[j - 1] == PRISMATIC:
            c[j - 1] = 1.0
        else:
            c[j - 1] = radius + sum(seg[i] for i in range(m, j))  # o_m .. o_j
    return c


def urdf_link_offsets(path, base_link: str, tip_link: str, package_dirs, chain: Chain) -> dict:
    """URDF links on the chain -> (link frame index k, constant transform (4, 4) of the URDF link in P_k), from the
    joint origins at zero (the canonical form folds each joint axis onto z by constant rotations)."""
    from .. import transforms as tf
    from ..model import urdf as U

    model = U.load(str(path), tuple(package_dirs))
    n = len(chain.types)
    P0 = link_frames_moving(chain, np.zeros((1, n)))[0]
    T = np.eye(4)
    k = 0
    out = {base_link: (0, np.eye(4))}
    for joint, forward in U.urdf_path(model, base_link, tip_link):
        if forward:
            T = T @ U.origin(joint)
            if joint.type != "fixed":
                k += 1
            out[joint.child] = (k, tf.invert_transform(P0[k]) @ T)
        else:
            T = T @ tf.invert_transform(U.origin(joint))
            out[joint.parent] = (k, tf.invert_transform(P0[k]) @ T)
    return out


def urdf_inertials(path, base_link: str, tip_link: str, package_dirs, chain: Chain) -> dict:
    """Link index k -> (mass kg, centre of mass (3,) m in P_k, inertia (3, 3) kg m² about it in P_k) from the
    URDF's <inertial> elements of the links on the chain (links sharing a frame are combined)."""
    from ..model import urdf as U

    offsets = urdf_link_offsets(path, base_link, tip_link, package_dirs, chain)
    model = U.load(str(path), tuple(package_dirs))
    acc: dict = {}
    for link in model.robot.links:
        if link.name not in offsets or link.inertial is None or not link.inertial.mass:
            continue
        k, off = offsets[link.name]
        M = off @ np.asarray(link.inertial.origin if link.inertial.origin is not None else np.eye(4), float)
        R = M[:3, :3]
        I = R @ np.asarray(link.inertial.inertia, float) @ R.T
        acc.setdefault(k, []).append((float(link.inertial.mass), M[:3, 3], I))
    out = {}
    for k, parts in acc.items():
        m = sum(p[0] for p in parts)
        c = sum(p[0] * p[1] for p in parts) / m
        I = sum(p[2] + p[0] * (np.dot(p[1] - c, p[1] - c) * np.eye(3) - np.outer(p[1] - c, p[1] - c)) for p in parts)
        out[k] = (m, c, I)
    return out
