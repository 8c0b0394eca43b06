"""Unit quaternions (§2.7.2.3): scalar first q = [w, x, y, z] = w + xi + yj + zk, Hamilton product.

Conventions spelled out:

* Storage is scalar-first (the book's a + bi + cj + dk); scipy's default is scalar-last.
* Hamilton product, i² = j² = k² = ijk = −1, ij = k (2.152)–(2.155); q1·q2 ↔ R(q1)·R(q2).
* Rotation is active: v' = q v q* (2.159), with v as the pure quaternion 0 + v (2.157); the matrix
  (2.160) maps local (moving-frame) coordinates to reference ones, v_ref = R(q)·v_local (the book's
  (2.183) states the opposite; see docs/errata/ch2b.md).
* q and −q are the same rotation. Matrix → quaternion returns the one with **w ≥ 0** (and, when
  w = 0, the first non-zero of x, y, z positive), so the answer is unique. A component within
  rounding of 0 (|c| ≤ 1e-15, e.g. w of a 180° rotation) is returned as exactly +0, so the rule holds.

Every function takes (4,) or (..., 4) arrays.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.notes import note
from robocalc.core.solutions import Solution

_ZERO_TOL = 1e-12
#: a component of a unit quaternion computed from a float matrix below this is rounding, read as +0
_ROUNDING = 1e-15


def _q(q) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (4,):
        from robocalc.errors import InputError

        raise InputError(note("quaternion.shape", shape=q.shape))
    return q


def multiply(q1, q2) -> np.ndarray:
    """Hamilton product q1·q2 (2.151)–(2.156), Table 2.1."""
    a1, b1, c1, d1 = np.moveaxis(_q(q1), -1, 0)
    a2, b2, c2, d2 = np.moveaxis(_q(q2), -1, 0)
    return np.stack((
        a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
        a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
        a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
        a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
    ), axis=-1)


def conjugate(q) -> np.ndarray:
    """q* = w − xi − yj − zk (2.148)."""
    return _q(q) * np.array([1.0, -1.0, -1.0, -1.0])


def _norm(q) -> np.ndarray:
    """‖q‖ along the last axis, scaled by the largest entry so that 1e200 does not overflow."""
    m = np.max(np.abs(q), axis=-1)
    s = np.where((m > 0) & np.isfinite(m), m, 1.0)
    return s * np.linalg.norm(q / s[..., None], axis=-1)


def norm(q):
    """‖q‖ = √(w² + x² + y² + z²) (2.147)."""
    n = _norm(_q(q))
    return float(n) if np.ndim(n) == 0 else n


def _nonzero(q) -> np.ndarray:
    q = _q(q)
    n = _norm(q)
    if np.any(n < _ZERO_TOL):
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("quaternion.zero"))
    return n


def inverse(q) -> np.ndarray:
    """q⁻¹ = q*/‖q‖² (2.149); equals q* for a unit quaternion."""
    n = _nonzero(q)
    return conjugate(q) / (n * n)[..., None]


def normalise(q) -> np.ndarray:
    """The versor q/‖q‖ (2.150)."""
    n = _nonzero(q)
    m = np.max(np.abs(_q(q)), axis=-1)[..., None]
    return (_q(q) / m) / (n[..., None] / m)


normalize = normalise


def canonical(q) -> np.ndarray:
    """The same rotation with w ≥ 0 (and the first non-zero of x, y, z positive when w = 0).

    Components with |c| ≤ 1e-15 count as zero for the rule; −0.0 comes back as +0.0.
    """
    q = np.array(_q(q), dtype=float)
    flat = q.reshape(-1, 4)
    for row in flat:
        nz = np.flatnonzero(np.abs(row) > _ROUNDING)
        if nz.size and row[nz[0]] < 0:
            row *= -1.0
    flat += 0.0   # −0.0 + 0.0 is +0.0
    return flat.reshape(q.shape)


def rotate(q, v) -> np.ndarray:
    """v' = q·v·q⁻¹ (2.159), v as the pure quaternion 0 + v (2.157); = q v q* for unit q (Example 2.21)."""
    v = np.asarray(v, dtype=float)
    if v.shape[-1:] != (3,):
        from robocalc.errors import InputError

        raise InputError(note("quaternion.vector_shape", shape=v.shape))
    pv = np.concatenate((np.zeros(v.shape[:-1] + (1,)), v), axis=-1)
    return multiply(multiply(q, pv), inverse(q))[..., 1:]


def quaternion_about_axis(axis: str, angle) -> np.ndarray:
    """Elementary quaternions q_x, q_y, q_z (2.171)–(2.173): cos(t/2) + (i|j|k) sin(t/2)."""
    t = np.asarray(angle, dtype=float)
    q = np.zeros(t.shape + (4,))
    q[..., 0] = np.cos(t / 2)
    q[..., 1 + "xyz".index(axis)] = np.sin(t / 2)
    return q


def quaternion_from_axis_angle(k, theta) -> np.ndarray:
    """q = cos(θ/2) + u·sin(θ/2) with u = k/‖k‖ (2.182)."""
    k = np.asarray(k, dtype=float)
    n = np.linalg.norm(k, axis=-1)
    if np.any(n < _ZERO_TOL):
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("quaternion.zero_axis"))
    t = np.asarray(theta, dtype=float)
    u = k / n[..., None]
    return np.concatenate((np.cos(t / 2)[..., None], u * np.sin(t / 2)[..., None]), axis=-1)


def axis_angle_from_quaternion(q, tol: float = 1e-9) -> list[Solution]:
    """(k, θ) of a quaternion (inverse of (2.182), not in the book): values [kx, ky, kz, θ].

    θ = 2·atan2(‖v‖, w) ∈ [0, 2π) for q as given, then (−k, −θ), the same quaternion — the pair that
    :func:`robocalc.core.axis_angle.axis_angle_from_matrix` returns too. (−q, the same rotation, is
    2π − θ about −k: the book's remark.) θ = 0: the axis is arbitrary (one Solution with ``family``).
    """
    q = normalise(q)
    w, v = float(q[0]), q[1:]
    s = float(np.linalg.norm(v))
    theta = 2.0 * math.atan2(s, w)
    if s < tol:
        return [Solution(np.array([0.0, 0.0, 1.0, 0.0]), label=note("axis_angle.identity"),
                         family=note("quaternion.identity_family"), free=(0, 1, 2))]
    k = v / s
    return [Solution(np.concatenate((k, [theta])), label=note("axis_angle.branch")),
            Solution(np.concatenate((-k, [-theta])), label=note("axis_angle.branch_negative"))]


def matrix_from_quaternion(q) -> np.ndarray:
    """R(q) (2.160) = (2.185) of the versor q/‖q‖; columns are n, o, a of the rotated frame."""
    a, b, c, d = np.moveaxis(normalise(q), -1, 0)
    R = np.empty(a.shape + (3, 3))
    R[..., 0, 0] = a * a + b * b - c * c - d * d
    R[..., 0, 1] = 2 * (b * c - a * d)
    R[..., 0, 2] = 2 * (a * c + b * d)
    R[..., 1, 0] = 2 * (a * d + b * c)
    R[..., 1, 1] = a * a - b * b + c * c - d * d
    R[..., 1, 2] = 2 * (c * d - a * b)
    R[..., 2, 0] = 2 * (b * d - a * c)
    R[..., 2, 1] = 2 * (a * b + c * d)
    R[..., 2, 2] = a * a - b * b - c * c + d * d
    return R


def quaternion_from_matrix(R) -> np.ndarray:
    """Unit quaternion of rotation R, returned with w ≥ 0 ((2.163)–(2.167) plus a sign rule).

    The book gives only |w|, |x|, |y|, |z|; the signs follow from the off-diagonal differences, and the
    largest component is computed first (Shepperd) so that rotations near 180° stay accurate.
    Accepts (3, 3), (4, 4) (rotation part) or (..., 3, 3).
    """
    R = np.asarray(R, dtype=float)
    if R.shape[-2:] == (4, 4):
        R = R[..., :3, :3]
    r = R.reshape(-1, 3, 3)
    tr = r[:, 0, 0] + r[:, 1, 1] + r[:, 2, 2]
    # 4w², 4x², 4y², 4z² from the trace and the diagonal (2.164)–(2.167)
    cand = np.stack((1 + tr, 1 + 2 * r[:, 0, 0] - tr, 1 + 2 * r[:, 1, 1] - tr, 1 + 2 * r[:, 2, 2] - tr), -1)
    big = np.argmax(cand, axis=-1)
    q = np.empty((r.shape[0], 4))
    s = np.sqrt(np.maximum(cand[np.arange(len(big)), big], 0.0))   # 2·|largest component|
    d32, d13, d21 = r[:, 2, 1] - r[:, 1, 2], r[:, 0, 2] - r[:, 2, 0], r[:, 1, 0] - r[:, 0, 1]
    s01, s02, s12 = r[:, 0, 1] + r[:, 1, 0], r[:, 0, 2] + r[:, 2, 0], r[:, 1, 2] + r[:, 2, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        rows = {
            0: np.stack((s * s, d32, d13, d21), -1),
            1: np.stack((d32, s * s, s01, s02), -1),
            2: np.stack((d13, s01, s * s, s12), -1),
            3: np.stack((d21, s02, s12, s * s), -1),
        }
    for b, val in rows.items():
        m = big == b
        if np.any(m):
            q[m] = val[m] / (2 * s[m])[:, None]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    # at 180° w = (r32 − r23)/(2s) is rounding (−8.5e-17): make it +0 so that the w = 0 sign rule
    # (first non-zero of x, y, z positive) applies exactly, not to a w of the wrong sign
    q[np.abs(q) <= _ROUNDING] = 0.0
    q = canonical(q)
    return q.reshape(R.shape[:-2] + (4,))


def quaternion_from_angles(angles, seq: str = "zyz", axes: str = "moving") -> np.ndarray:
    """Quaternion of Euler/RPY/Tait-Bryan angles (radians), via the matrix; w ≥ 0 ((2.174)–(2.175))."""
    from robocalc.core.euler import matrix_from_angles

    return quaternion_from_matrix(matrix_from_angles(angles, seq, axes))


def angles_from_quaternion(q, seq: str = "zyz", axes: str = "moving", **kw) -> list[Solution]:
    """All angle branches of a quaternion (via R(q)); (2.176) is the fixed-axes ``xyz`` case."""
    from robocalc.core.euler import angles_from_matrix

    return angles_from_matrix(matrix_from_quaternion(q), seq, axes, **kw)
