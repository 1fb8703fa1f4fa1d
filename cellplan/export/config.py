"""The arm configuration of a joint solution as controllers state it (docs/export.md): where the wrist centre is
(in front of or behind axis 1, in front of or behind the lower arm) and the sign of axis 5, from which ABB's
confdata (cf1, cf4, cf6, cfx) and KUKA's Status and Turn follow. Joint values in the controller's convention
(the template's, docs/export.md), rad."""

from __future__ import annotations

import math

import numpy as np

from ..kinematics import chain as K


def _closest_point(p1, d1, p2, d2) -> np.ndarray:
    """The point on line (p1, d1) nearest line (p2, d2) (their intersection when they meet)."""
    w = p1 - p2
    a, b, c = d1 @ d1, d1 @ d2, d2 @ d2
    d, e = d1 @ w, d2 @ w
    den = a * c - b * b
    s = 0.0 if abs(den) < 1e-15 else (b * e - c * d) / den
    return p1 + s * d1


def arm_flags(chain: K.Chain, q) -> tuple[bool, bool, bool] | None:
    """(wrist centre behind axis 1, wrist centre behind the lower arm, axis 5 negative) of a six-revolute arm with
    its first axis vertical and the calibration pose facing base x; None for other arms.

    Behind axis 1: the wrist centre (where axes 5 and 6 meet) is on the negative side of the forward direction
    (base x turned by axis 1). Behind the lower arm: in the arm plane (forward, up), the wrist centre lies behind
    the line from axis 2 to axis 3 (the upper arm vertical: behind it, towards the back)."""
    q = np.asarray(q, dtype=float)
    if chain.dof != 6 or not all(k == "R" for k in chain.kinds):
        return None
    _, fr = K.fk(chain, q, frames=True)
    ax = fr[:, 0, :]
    pt = fr[:, 1, :]
    if abs(abs(ax[0] @ np.array([0.0, 0.0, 1.0])) - 1.0) > 1e-6:
        return None
    z = np.array([0.0, 0.0, 1.0])
    s = math.copysign(1.0, ax[0][2])  # axis 1 about +z or -z (KUKA's A1 turns clockwise)
    ang = s * q[0]
    fwd = np.array([math.cos(ang), math.sin(ang), 0.0])
    w = _closest_point(pt[4], ax[4], pt[5], ax[5])
    behind_1 = float(w @ fwd) < 0.0

    def plane(v):
        return np.array([v @ fwd, v @ z])

    u = plane(pt[2] - pt[1])
    d = plane(w - pt[1])
    cross = u[0] * d[1] - u[1] * d[0]
    behind_arm = bool(cross > 0.0)  # lower arm up (0, 1), wrist forward (1, 0): cross = -1, in front
    return behind_1, behind_arm, bool(q[4] < 0.0)


def quadrant(angle: float) -> int:
    """ABB's quadrant number of an axis angle (rad): 0 for [0°, 90°), -1 for [-90°, 0°), ..."""
    return int(math.floor(math.degrees(angle) / 90.0 + 1e-12))


def abb_confdata(chain: K.Chain, q) -> tuple[int, int, int, int]:
    """RAPID confdata [cf1, cf4, cf6, cfx]: the quadrants of axes 1, 4, 6 and the configuration number cfx = 4·(wrist
    behind axis 1) + 2·(behind the lower arm) + (axis 5 negative) (ABB's table of the eight configurations); cfx 0
    for an arm :func:`arm_flags` cannot name."""
    f = arm_flags(chain, q)
    cfx = 0 if f is None else 4 * f[0] + 2 * f[1] + f[2]
    return quadrant(q[0]), quadrant(q[3]) if len(q) > 3 else 0, quadrant(q[5]) if len(q) > 5 else 0, int(cfx)


def kuka_status_turn(chain: K.Chain, q) -> tuple[int, int]:
    """KRL (Status, Turn): Status bit 0 the wrist centre behind A1 (overhead area), bit 1 A3 at or past the stretched
    arm (the wrist centre in front of the lower arm: KUKA's usual configuration), bit 2 A5 ≤ 0; Turn bit i set when
    axis i + 1 is negative."""
    f = arm_flags(chain, q)
    status = 0 if f is None else (1 if f[0] else 0) + (0 if f[1] else 2) + (4 if q[4] <= 0.0 else 0)
    turn = sum(1 << i for i, v in enumerate(q[:6]) if v < 0.0)
    return int(status), int(turn)
