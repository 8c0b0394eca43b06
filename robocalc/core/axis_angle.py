"""Rotation about an arbitrary axis k by θ and its inverse problem (§2.4.3, Example 2.6).

A :class:`Solution` here has ``values = [kx, ky, kz, θ]`` (θ in radians). The pieces of the
inverse (skew part, angle, axis from the symmetric part) are batched over leading axes, and
:func:`rotation_vector` (k·θ, the log map numeric IK descends on) is built from them.
"""

from __future__ import annotations

import numpy as np

from robocalc.core.notes import note
from robocalc.core.solutions import Solution
# R(k, θ) (2.59) lives with the other rotation builders; it is the forward map of this module
from robocalc.core.transforms import check_rotation, matrix_from_axis_angle  # noqa: F401

#: below this sin θ (and 1 − cos θ) the axis comes from R + Rᵀ, not from the skew part (2.62)
_EPS = 1e-9
#: θ (or π − θ) below this is the identity (a family) or exactly a half turn: those rebuild R to about
#: this much, as well as (k, θ) could. Above it (k, θ) is returned, which rebuilds R to ~1e-16
#: (a 5e-9 rad rotation is not the identity: issue 8)
_SNAP = 1e-13


def skew_vector(R) -> np.ndarray:
    """[r32 − r23, r13 − r31, r21 − r12] = 2 sin θ · k (2.62); (..., 3, 3) -> (..., 3)."""
    R = np.asarray(R, dtype=float)
    return np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
                    axis=-1)


def _cos_sin(R) -> tuple[np.ndarray, np.ndarray]:
    c = (np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0
    s = np.linalg.norm(skew_vector(R), axis=-1) / 2.0
    return c, s


def angle_from_trace(R):
    """θ ∈ [0, π] from cos θ = (Trag R − 1)/2 and sin θ = |skew|/2 (2.60)–(2.61), atan2 for accuracy.

    A float for one matrix, an array for (..., 3, 3).
    """
    c, s = _cos_sin(np.asarray(R, dtype=float))
    th = np.arctan2(s, np.clip(c, -1.0, 1.0))
    return float(th) if np.ndim(th) == 0 else th


def _axis_from_symmetric(R, theta, hint=None) -> np.ndarray:
    """k from k·kᵀ = ((R + Rᵀ)/2 − cos θ·I)/(1 − cos θ), good near θ = 180° where (2.62) fails.

    Batched; ``hint`` (..., 3) picks the sign (k·hint ≥ 0) where it is given.
    """
    R = np.asarray(R, dtype=float)
    c = np.asarray(np.cos(theta), dtype=float)[..., None, None]
    B = ((R + np.swapaxes(R, -1, -2)) / 2.0 - c * np.eye(3)) / (1.0 - c)
    diag = np.diagonal(B, axis1=-2, axis2=-1)
    i = np.argmax(diag, axis=-1)[..., None]
    col = np.take_along_axis(B, i[..., None], axis=-1)[..., 0]
    k = col / np.sqrt(np.maximum(np.take_along_axis(diag, i, axis=-1), 1e-300))
    k = k / np.linalg.norm(k, axis=-1, keepdims=True)
    if hint is not None:
        k = np.where((np.sum(k * hint, axis=-1) < 0)[..., None], -k, k)
    return k


def rotation_vector(R) -> np.ndarray:
    """k·θ with R = R(k, θ), θ ∈ [0, π] (2.60)–(2.63): the log map, batched (..., 3, 3) -> (..., 3).

    Near θ = 0 it is skew/2 (θ/sin θ → 1); past 90° the axis comes from the symmetric part,
    as in :func:`axis_angle_from_matrix`, so θ = 180° is exact.
    """
    R = np.asarray(R, dtype=float)
    c, s = _cos_sin(R)
    th = np.arctan2(s, np.clip(c, -1.0, 1.0))
    v = skew_vector(R)
    small = th < 1e-6
    near_pi = c < 0
    # θ/(2 sin θ), by its series where sin θ ≈ θ is tiny
    fac = np.where(small, 0.5 + th * th / 12, th / (2 * np.where(small | near_pi, 1.0, s)))
    out = v * fac[..., None]
    if np.any(near_pi):
        vv = v[near_pi]
        hint = np.where((s[near_pi] > _EPS)[:, None], vv, 0.0)
        out[near_pi] = _axis_from_symmetric(R[near_pi], th[near_pi], hint) * th[near_pi][:, None]
    return out


def axis_angle_from_matrix(R, tol: float = 1e-6, force: bool = False) -> list[Solution]:
    """All (k, θ) with R(k, θ) = R (2.60)–(2.63), Example 2.6: (k, θ) and (−k, −θ).

    θ = 0: any axis (a family, free = axis). θ = 180°: k from R + I, with k and −k.
    """
    R, warning = check_rotation(R, tol, force)
    meta = {"warning": warning} if warning else {}
    theta = angle_from_trace(R)
    v = skew_vector(R)
    s = np.linalg.norm(v) / 2.0
    if theta < _SNAP:
        return [Solution(np.array([0.0, 0.0, 1.0, 0.0]), label=note("axis_angle.identity"),
                         family=note("axis_angle.identity_family"), free=(0, 1, 2), meta=meta)]
    if np.cos(theta) < 0:
        # (2.62) divides by 2 sin θ, which vanishes at 180°: take k from the symmetric part
        k = _axis_from_symmetric(R, theta, hint=v if s > _SNAP else None)
    else:
        k = v / (2.0 * s)
    if s <= _SNAP:
        theta = np.pi
        return [Solution(np.array([*k, np.pi]), label=note("axis_angle.half_turn"), meta=meta),
                Solution(np.array([*(-k), np.pi]), label=note("axis_angle.half_turn_negative"), meta=meta)]
    return [Solution(np.array([*k, theta]), label=note("axis_angle.branch"), meta=meta),
            Solution(np.array([*(-k), -theta]), label=note("axis_angle.branch_negative"), meta=meta)]
