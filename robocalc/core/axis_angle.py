"""Rotation about an arbitrary axis k by θ and its inverse problem (§2.4.3, Example 2.6).

A :class:`Solution` here has ``values = [kx, ky, kz, θ]`` (θ in radians).
"""

from __future__ import annotations

import numpy as np

from robocalc.core.solutions import Solution
from robocalc.core.transforms import check_rotation, rot_axis3

#: below this sin θ (and 1 − cos θ) the axis comes from R + Rᵀ, not from the skew part (2.62)
_EPS = 1e-9


def matrix_from_axis_angle(k, theta) -> np.ndarray:
    """R(k, θ) (2.59) (Rodrigues); k need not be unit. Vectorised over θ."""
    return rot_axis3(k, theta)


def skew_vector(R) -> np.ndarray:
    """[r32 − r23, r13 − r31, r21 − r12] = 2 sin θ · k (2.62)."""
    R = np.asarray(R, dtype=float)
    return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


def angle_from_trace(R) -> float:
    """θ ∈ [0, π] from cos θ = (Trag R − 1)/2 and sin θ = |skew|/2 (2.60)–(2.61), atan2 for accuracy."""
    R = np.asarray(R, dtype=float)
    c = (np.trace(R) - 1.0) / 2.0
    s = np.linalg.norm(skew_vector(R)) / 2.0
    return float(np.arctan2(s, np.clip(c, -1.0, 1.0)))


def _axis_from_symmetric(R, theta: float, hint=None) -> np.ndarray:
    """k from k·kᵀ = ((R + Rᵀ)/2 − cos θ·I)/(1 − cos θ), good near θ = 180° where (2.62) fails."""
    c = np.cos(theta)
    B = ((R + R.T) / 2.0 - c * np.eye(3)) / (1.0 - c)
    i = int(np.argmax(np.diag(B)))
    k = B[:, i] / np.sqrt(max(B[i, i], 1e-300))
    k = k / np.linalg.norm(k)
    if hint is not None and np.dot(k, hint) < 0:
        k = -k
    return k


def axis_angle_from_matrix(R, tol: float = 1e-6, force: bool = False) -> list[Solution]:
    """All (k, θ) with R(k, θ) = R (2.60)–(2.63), Example 2.6: (k, θ) and (−k, −θ).

    θ = 0: any axis (a family, free = axis). θ = 180°: k from R + I, with k and −k.
    """
    R, warning = check_rotation(R, tol, force)
    meta = {"warning": warning} if warning else {}
    theta = angle_from_trace(R)
    v = skew_vector(R)
    s = np.linalg.norm(v) / 2.0
    if theta < _EPS * 10:
        return [Solution(np.array([0.0, 0.0, 1.0, 0.0]), label="θ = 0",
                         family="θ = 0: the identity, every axis k gives it", free=(0, 1, 2), meta=meta)]
    if np.cos(theta) < 0:
        # (2.62) divides by 2 sin θ, which vanishes at 180°: take k from the symmetric part
        k = _axis_from_symmetric(R, theta, hint=v if s > _EPS else None)
    else:
        k = v / (2.0 * s)
    if s <= _EPS:
        theta = np.pi
        return [Solution(np.array([*k, np.pi]), label="k, θ = 180°", meta=meta),
                Solution(np.array([*(-k), np.pi]), label="−k, θ = 180°", meta=meta)]
    return [Solution(np.array([*k, theta]), label="k, θ", meta=meta),
            Solution(np.array([*(-k), -theta]), label="−k, −θ", meta=meta)]
