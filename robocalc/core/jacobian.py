"""The geometric Jacobian of a D-H arm (chapter 3, §3.7): D = J·D_q (3.25)–(3.26).

Rows [dx dy dz δx δy δz]: the velocity of the hand origin, then the angular velocity, both in
base axes (roboticstoolbox's ``jacob0``). Column i is, for a revolute joint,
[z_{i-1} × (p_n − p_{i-1}); z_{i-1}] (J_v,i = ∂p_n/∂q_i (3.77), J_ω,i = z_{i-1} (3.97)), for a
prismatic one [z_{i-1}; 0]. Standard D-H turns joint i about z_{i-1} through O_{i-1}; modified
(Craig) D-H about z_i through O_i. The robot's base and tool are included: the hand origin is
that of base·A_1⋯A_n·tool.
"""

from __future__ import annotations

import numpy as np


def fk_jacobian(robot, q) -> tuple[np.ndarray, np.ndarray]:
    """(T, J) from one pass over the A_i: T = base·A_1⋯A_n·tool and the geometric Jacobian.

    ``q`` (radians for R joints, lengths for P) of shape (n,) gives T (4, 4), J (6, n);
    (N, n) gives (N, 4, 4), (N, 6, n).
    """
    q = robot._q(q)
    single = q.ndim == 1
    if single:
        q = q[None]
    mats = robot.link_transforms(q)
    S = q.shape[0]
    F = np.broadcast_to(robot.base if robot.base is not None else np.eye(4), (S, 4, 4))
    axes, origins = [], []
    std = robot.convention == "standard"
    for A in mats:
        if std:                              # joint i turns about z_(i-1) (2.189)
            axes.append(F[:, :3, 2])
            origins.append(F[:, :3, 3])
        F = F @ A
        if not std:                          # modified D-H: about z_i
            axes.append(F[:, :3, 2])
            origins.append(F[:, :3, 3])
    Te = F @ robot.tool if robot.tool is not None else F
    pe = Te[:, :3, 3]
    J = np.zeros((S, 6, robot.n))
    for i, j in enumerate(robot.joints):
        z = axes[i]
        if j.revolute:
            # z × r written out: np.cross costs more than the whole column on small batches
            r = pe - origins[i]
            J[:, 0, i] = z[:, 1] * r[:, 2] - z[:, 2] * r[:, 1]
            J[:, 1, i] = z[:, 2] * r[:, 0] - z[:, 0] * r[:, 2]
            J[:, 2, i] = z[:, 0] * r[:, 1] - z[:, 1] * r[:, 0]
            J[:, 3:, i] = z
        else:
            J[:, :3, i] = z
    if single:
        return Te[0], J[0]
    return Te, J


def fk_jacobian_batch(robot, q) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`fk_jacobian` for many configurations, batch axis last (the numeric IK's layout).

    ``q`` (n, S) gives the hand's rotation R (3, 3, S) with ``R[c]`` its c-th column (n, o, a),
    its origin p (3, S) and J (6, n, S), from :func:`robocalc.core.dh.chain_frames`.
    """
    from robocalc.core.dh import chain_frames

    q = np.asarray(q, dtype=float)
    n, S = q.shape
    F, O = chain_frames(robot.numeric_table(), q, robot.types, robot.convention, robot.base)
    R, pe = F[n], O[n]
    if robot.tool is not None:
        t = robot.tool
        pe = pe + R[0] * t[0, 3] + R[1] * t[1, 3] + R[2] * t[2, 3]
        R = np.stack([R[0] * t[0, c] + R[1] * t[1, c] + R[2] * t[2, c] for c in range(3)])
    # joint i turns about z_(i-1) through O_(i-1) (2.189); modified D-H: about z_i through O_i
    Z, P = (F[:n, 2], O[:n]) if robot.convention == "standard" else (F[1:, 2], O[1:])
    r = pe - P
    J = np.empty((6, n, S))
    # z × r for every joint at once, written out by components as in fk_jacobian
    zx, zy, zz = Z[:, 0], Z[:, 1], Z[:, 2]
    rx, ry, rz = r[:, 0], r[:, 1], r[:, 2]
    np.subtract(zy * rz, zz * ry, out=J[0])
    np.subtract(zz * rx, zx * rz, out=J[1])
    np.subtract(zx * ry, zy * rx, out=J[2])
    J[3:] = Z.transpose(1, 0, 2)
    for i, t in enumerate(robot.types):
        if t != "R":
            J[:3, i] = Z[i]
            J[3:, i] = 0.0
    return R, pe, J



def jacobian(robot, q) -> np.ndarray:
    """The 6×n geometric Jacobian in the base frame, rows [dx dy dz δx δy δz] (§3.7, (3.77), (3.97)).

    ``q``: joint values (radians for R, lengths for P), (n,) -> (6, n) or (N, n) -> (N, 6, n).
    """
    return fk_jacobian(robot, q)[1]


__all__ = ["jacobian", "fk_jacobian", "fk_jacobian_batch"]
