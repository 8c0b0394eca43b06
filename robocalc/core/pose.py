"""Pose = position matrix · orientation matrix (§2.7.3; (2.124), (2.130), (2.134)), Examples 2.14–2.20.

The position matrix comes from a coordinate system (T_pr, T_cyl, T_sph, 3R arm), the
orientation is a 3x3 rotation (Euler/RPY angles are robocalc.core.euler's business).
"""

from __future__ import annotations

import numpy as np

from robocalc.core import coordinates
from robocalc.core.solutions import Solution
from robocalc.core.transforms import check_rotation, check_transform, homogeneous


def pose(position_matrix, orientation) -> np.ndarray:
    """T = T_pos · [R_orient 0; 0 1] (2.124)/(2.130)/(2.134)."""
    Tp = np.asarray(position_matrix, dtype=float)
    R = np.asarray(orientation, dtype=float)
    return Tp @ homogeneous(R)


def pose_from(system: str, params, orientation, **kw) -> np.ndarray:
    """The pose of an arm in ``system`` coordinates with ``params`` and orientation R (3x3)."""
    return pose(coordinates.forward(system, params, **kw), orientation)


def decompose_pose(T, system: str, tol: float = 1e-6, force: bool = False, **kw) -> list[Solution]:
    """Every (position parameters, orientation) with T = T_pos(params)·R_orient.

    Step 1 solves the p column (all branches), step 2 gives R_orient = R_posᵀ·R (Ex. 2.17–2.20).
    Each Solution has the parameters as ``values`` and ``meta["orientation"]`` (3x3).
    """
    T, warning = check_transform(T, tol, force)
    out: list[Solution] = []
    for s in coordinates.inverse(system, T[:3, 3], **kw):
        Rp = coordinates.orientation_part(system, s.values, **kw)
        Ro = Rp.T @ T[:3, :3]
        meta = dict(s.meta)
        meta["orientation"] = Ro
        meta["position_matrix"] = coordinates.forward(system, s.values, **kw)
        if warning:
            meta["warning"] = warning
        out.append(Solution(s.values, label=s.label, family=s.family, free=s.free, meta=meta))
    return out


__all__ = ["pose", "pose_from", "decompose_pose", "check_rotation"]
