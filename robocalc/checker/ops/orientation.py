"""Operations of §2.6–2.7.2: axis-angle, Euler/RPY/Tait-Bryan angles (numeric and symbolic),
the orientation angles of a pose, quaternions, and angle sums (typical mistakes)."""

from __future__ import annotations

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()


def _rotation_part(R, force: bool) -> np.ndarray:
    """The 3x3 of R as printed: the book's matrices are rounded to 3-4 decimals, used within the
    one limit every command applies (core.transforms.ROUNDED_ROTATION_TOL); ``force`` beyond it
    takes the nearest rotation."""
    from robocalc.core import transforms

    R = np.asarray(R, dtype=float)
    R = R[:3, :3] if R.shape == (4, 4) else R
    return transforms.check_rotation(R, tol=transforms.ROUNDED_ROTATION_TOL, force=force)[0]


# ---------------------------------------------------------------- axis-angle (§2.6)

@op("axis_angle.from_matrix", R="matrix", force="bool?")
def _axis_angle(R, force=False):
    """(k, θ) of a rotation (2.60)–(2.63), Example 2.6 (the branch with θ ≥ 0)."""
    from robocalc.core import axis_angle, transforms

    R = np.asarray(R)[:3, :3]
    s = axis_angle.axis_angle_from_matrix(R, tol=transforms.ROUNDED_ROTATION_TOL, force=force)[0]
    v = np.asarray(s.values, dtype=float)
    return v[:3], float(v[3])


@op("axis_angle.to_matrix", k="vector", angle="angle")
def _axis_angle_matrix(k, angle):
    """R(k, θ) (2.59)."""
    from robocalc.core import axis_angle

    return axis_angle.matrix_from_axis_angle(k, angle)


# ---------------------------------------------------------------- Euler, RPY (§2.7.2)

@op("euler.from_matrix", solutions=True, R="matrix", seq="str", axes="str?", force="bool?", names="strings?")
def _euler_from_matrix(R, seq, axes="moving", force=False, names=None):
    """All angle triples of R for a sequence (2.112 ZYZ, 2.120–2.122 ZXZ, 2.128 RPY, 2.138 ZXY),
    applied to the printed entries (rounded matrices within ROUNDED_ROTATION_TOL); ``names`` word
    the branch labels (e.g. φ, ϑ, η for RPY)."""
    from robocalc.core import euler

    return euler.angles_from_matrix(_rotation_part(R, force), seq, axes, names=names)


@op("euler.to_matrix", angles="angles", seq="str", axes="str?")
def _euler_to_matrix(angles, seq, axes="moving"):
    """R of an angle triple (2.110, 2.115, 2.127, 2.135)."""
    from robocalc.core import euler

    return euler.matrix_from_angles(angles, seq, axes)


@op("pose.orientation_angles", solutions=True, T="matrix", system="str", seq="str", axes="str?",
    force="bool?")
def _pose_orientation_angles(T, system, seq, axes="moving", force=False):
    """Angles of R_orient = R_posᵀ·R, T = T_pos·R_orient (§2.7.3), e.g. Ex. 2.20 (θ1 = θ1' − α).

    For every position branch, every orientation branch (position branch 1 first)."""
    from robocalc.core import coordinates, euler

    T = np.asarray(T, dtype=float)
    R = _rotation_part(T, force)
    out = []
    for s in coordinates.inverse(system, T[:3, 3]):
        Rp = coordinates.orientation_part(system, s.values)
        out.extend(euler.angles_from_matrix(Rp.T @ R, seq, axes))
    return out


@op("symbolic.euler_matrix", seq="str", names="strings")
def _symbolic_euler(seq, names):
    """R = R1(φ)·R2(θ)·R3(ψ) about moving axes, symbolic (2.110, 2.115, 2.123, 2.135), as rows of
    text in calculator syntax. The elementary matrices are core.symbolic.rot3_symbolic, (2.44)–(2.46);
    sympy is imported here only."""
    import sympy

    from robocalc.core.euler import check_sequence
    from robocalc.core.symbolic import rot3_symbolic

    seq = check_sequence(seq, "moving")
    if len(names) != 3:
        raise InputError("three angle names are needed")
    syms = [sympy.Symbol(n, real=True) for n in names]
    M = rot3_symbolic(seq[0], syms[0]) * rot3_symbolic(seq[1], syms[1]) * rot3_symbolic(seq[2], syms[2])
    return [[str(sympy.expand(M[i, k])) for k in range(3)] for i in range(3)]


# ---------------------------------------------------------------- quaternions (§2.7.2.3)

@op("quaternion.from_axis_angle", k="vector", angle="angle")
def _quat_axis_angle(k, angle):
    """q = cos(θ/2) + u·sin(θ/2) (2.182), scalar first."""
    from robocalc.core import quaternion

    return quaternion.quaternion_from_axis_angle(k, angle)


@op("quaternion.rotate", q="vector", p="vector")
def _quat_rotate(q, p):
    """v' = q·v·q̄ (2.157)–(2.159), Example 2.21, as the book writes it: with the conjugate (not
    q⁻¹), so that a part carried forward from a student's non-unit q gets what that q gives."""
    from robocalc.core import quaternion

    p = np.asarray(p, dtype=float)
    if p.shape != (3,):
        return quaternion.rotate(q, p)      # the core's error for a point of the wrong size
    pv = np.concatenate(([0.0], p))
    return np.asarray(quaternion.multiply(quaternion.multiply(q, pv), quaternion.conjugate(q)), dtype=float)[1:]


@op("quaternion.conjugate", q="vector")
def _quat_conj(q):
    """q̄ (a typical mistake: the inverse rotation)."""
    from robocalc.core import quaternion

    return quaternion.conjugate(q)


# ---------------------------------------------------------------- angle sums, for typical mistakes

@op("angle.add", angle="angle", delta="angle")
def _angle_add(angle, delta):
    """θ + Δ wrapped to (−180°, 180°] (e.g. the atan-instead-of-atan2 mistake, θ ± 180°)."""
    from robocalc.core.solutions import wrap_angle

    return float(wrap_angle(angle + delta))


@op("angles.add", angles="angles", delta="angles")
def _angles_add(angles, delta):
    """Each angle plus its Δ, wrapped to (−180°, 180°]."""
    from robocalc.core.solutions import wrap_angle

    return np.asarray(wrap_angle(np.asarray(angles) + np.asarray(delta)), dtype=float)
