"""Euler / RPY / Tait-Bryan core (§2.7.2): forward against explicit products and sympy, inverse round trips."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import euler
from robocalc.core.euler import (AXES, PROPER, SEQUENCES, TAIT_BRYAN, matrix_from_angles, angles_from_matrices,
                                 angles_from_matrix)
from robocalc.core.solutions import wrap_angle
from reference import Rx, Ry, Rz

COMBOS = [(s, a) for s in SEQUENCES for a in AXES]


# Rx, Ry, Rz come from tests/reference.py: written out, not taken from the module


ROT = {"x": Rx, "y": Ry, "z": Rz}


def explicit(angles, seq, axes):
    """Moving axes post-multiply; fixed axes pre-multiply (first rotation applied first)."""
    M = [ROT[seq[n]](angles[n]) for n in range(3)]
    return M[0] @ M[1] @ M[2] if axes == "moving" else M[2] @ M[1] @ M[0]


angle = st.floats(-math.pi, math.pi, allow_nan=False)
triples = st.tuples(angle, angle, angle)


def test_twelve_sequences():
    assert len(set(SEQUENCES)) == 12 and len(PROPER) == 6 and len(TAIT_BRYAN) == 6


@pytest.mark.parametrize("seq,axes", COMBOS)
@given(a=triples)
def test_forward_equals_explicit_products(seq, axes, a):
    np.testing.assert_allclose(matrix_from_angles(a, seq, axes), explicit(a, seq, axes), atol=1e-14)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_fixed_is_moving_reversed(seq):
    a = np.array([0.3, -1.1, 2.0])
    np.testing.assert_allclose(matrix_from_angles(a, seq, "fixed"), matrix_from_angles(a[::-1], seq[::-1], "moving"))


def test_book_matrices_symbolic():
    """(2.110), (2.115) with the corrected (2,1) element, (2.123), (2.135) — sympy against our numbers."""
    import sympy as sp

    f, t, p = sp.symbols("f t p")
    C, S = sp.cos, sp.sin
    zyz = sp.Matrix([[C(f) * C(t) * C(p) - S(f) * S(p), -C(f) * C(t) * S(p) - S(f) * C(p), C(f) * S(t)],
                     [S(f) * C(t) * C(p) + C(f) * S(p), -S(f) * C(t) * S(p) + C(f) * C(p), S(f) * S(t)],
                     [-S(t) * C(p), S(t) * S(p), C(t)]])
    zxz = sp.Matrix([[C(f) * C(p) - S(f) * C(t) * S(p), -C(f) * S(p) - S(f) * C(t) * C(p), S(f) * S(t)],
                     [S(f) * C(p) + C(f) * C(t) * S(p), -S(f) * S(p) + C(f) * C(t) * C(p), -C(f) * S(t)],
                     [S(t) * S(p), S(t) * C(p), C(t)]])
    rpy = sp.Matrix([[C(f) * C(t), C(f) * S(t) * S(p) - S(f) * C(p), C(f) * S(t) * C(p) + S(f) * S(p)],
                     [S(f) * C(t), S(f) * S(t) * S(p) + C(f) * C(p), S(f) * S(t) * C(p) - C(f) * S(p)],
                     [-S(t), C(t) * S(p), C(t) * C(p)]])
    zxy = sp.Matrix([[C(f) * C(p) - S(f) * S(t) * S(p), -S(f) * C(t), C(f) * S(p) + S(f) * S(t) * C(p)],
                     [S(f) * C(p) + C(f) * S(t) * S(p), C(f) * C(t), S(f) * S(p) - C(f) * S(t) * C(p)],
                     [-C(t) * S(p), S(t), C(t) * C(p)]])
    vals = {f: 0.4, t: -1.3, p: 2.2}
    for M, seq in ((zyz, "zyz"), (zxz, "zxz"), (rpy, "zyx"), (zxy, "zxy")):
        num = np.array(M.subs(vals).evalf(), dtype=float)
        np.testing.assert_allclose(matrix_from_angles([0.4, -1.3, 2.2], seq), num, atol=1e-14)
    # the book's printed (2,1) of (2.115) differs: SφSψ + CφCθSψ
    printed = (S(f) * S(p) + C(f) * C(t) * S(p)).subs(vals)
    assert abs(float(printed) - matrix_from_angles([0.4, -1.3, 2.2], "zxz")[1, 0]) > 0.1


def test_named_wrappers():
    a = np.radians([30, 45, 60])
    np.testing.assert_allclose(euler.euler_zyz(*a), Rz(a[0]) @ Ry(a[1]) @ Rz(a[2]))
    np.testing.assert_allclose(euler.euler_zxz(*a), Rz(a[0]) @ Rx(a[1]) @ Rz(a[2]))
    np.testing.assert_allclose(euler.rpy(*a), Rz(a[0]) @ Ry(a[1]) @ Rx(a[2]))
    np.testing.assert_allclose(euler.tait_bryan(a, "zxy"), Rz(a[0]) @ Rx(a[1]) @ Ry(a[2]))
    with pytest.raises(Exception):
        euler.tait_bryan(a, "zyz")


def _check_all_branches(R, seq, axes, sols):
    for s in sols:
        # a gimbal-lock answer is exact at the lock and within GIMBAL_TOL-sized error next to it
        atol = 1e-9 if not s.family else 1e-9 + 2 * euler.GIMBAL_TOL
        np.testing.assert_allclose(matrix_from_angles(s.values, seq, axes), R, atol=atol)
        assert np.all(np.abs(s.values) <= math.pi + 1e-12)


@pytest.mark.parametrize("seq,axes", COMBOS)
@given(a=triples)
def test_round_trip_every_branch(seq, axes, a):
    R = explicit(a, seq, axes)
    sols = angles_from_matrix(R, seq, axes)
    _check_all_branches(R, seq, axes, sols)
    if len(sols) == 2:
        # the two branches differ, and the middle angles mirror each other
        b1, b2 = sols[0].values[1], sols[1].values[1]
        if seq[0] == seq[2]:
            assert b1 >= 0 and math.isclose(b2, -b1, abs_tol=1e-9)
        else:
            assert abs(b1) <= math.pi / 2 + 1e-12 and math.isclose(abs(wrap_angle(b1 + b2)), math.pi, abs_tol=1e-9)


@pytest.mark.parametrize("seq,axes", COMBOS)
@given(a=triples, near=st.floats(0, 1e-3), sign=st.sampled_from([-1, 1]), high=st.booleans())
def test_near_and_at_gimbal_lock(seq, axes, a, near, sign, high):
    a = list(a)
    lock = (math.pi if high else 0.0) if seq[0] == seq[2] else sign * math.pi / 2
    a[1] = lock - sign * near if seq[0] != seq[2] else (lock - near if high else near)
    R = explicit(a, seq, axes)
    sols = angles_from_matrix(R, seq, axes)
    _check_all_branches(R, seq, axes, sols)
    if near == 0.0:
        assert len(sols) == 1
        s = sols[0]
        assert s.family and "determined" in str(s.family) and s.free == (0,) and s.values[0] == 0.0
        # every member of the family reproduces R: change the free angle, keep the combination
        c = s.meta["combination"]
        coef = np.array(c["coefficients"])
        assert math.isclose(abs(wrap_angle(coef @ np.array(a) - c["value"])), 0, abs_tol=1e-9)
        other = np.where(coef != 0)[0]
        other = [n for n in other if n != 0][0]
        for shift in (0.7, -2.0):
            v = s.values.copy()
            v[0] += shift
            v[other] -= shift * coef[0] / coef[other]
            np.testing.assert_allclose(matrix_from_angles(v, seq, axes), R, atol=1e-9)


def test_gimbal_family_wording():
    R = matrix_from_angles(np.radians([10, 0, 30]), "zyz")
    (s,) = euler.euler_zyz_from_matrix(R)
    assert str(s.family).startswith("φ + ψ = 40°: only the sum is determined")
    R = matrix_from_angles(np.radians([10, 180, 30]), "zyz")
    (s,) = euler.euler_zyz_from_matrix(R)
    assert str(s.family).startswith("φ − ψ = −20°: only the difference")
    R = euler.rpy(*np.radians([20, 90, 30]))
    (s,) = euler.rpy_from_matrix(R)
    assert "φ − η" in str(s.family)
    R = euler.rpy(*np.radians([20, -90, 30]))
    (s,) = euler.rpy_from_matrix(R)
    assert "φ + η = 50°" in str(s.family)
    # (2.139): ZXY at θ2 = 90° keeps only θ1 + θ3
    (s,) = euler.tait_bryan_from_matrix(euler.tait_bryan(np.radians([20, 90, 30]), "zxy"))
    assert str(s.family).startswith("θ1 + θ3 = 50°")


@pytest.mark.parametrize("seq,axes", COMBOS)
def test_batch_equals_scalar(seq, axes):
    rng = np.random.default_rng(7)
    A = rng.uniform(-math.pi, math.pi, (300, 3))
    A[::10, 1] = math.pi / 2 if seq[0] != seq[2] else 0.0      # some rows at gimbal lock
    A[5::10, 1] = -math.pi / 2 if seq[0] != seq[2] else math.pi
    R = matrix_from_angles(A, seq, axes)
    batch = angles_from_matrices(R, seq, axes)
    for n in range(len(A)):
        sols = angles_from_matrix(R[n], seq, axes)
        np.testing.assert_allclose(batch.first[n], sols[0].values, atol=1e-12)
        np.testing.assert_allclose(batch.second[n], sols[-1].values, atol=1e-12)
        assert bool(batch.gimbal[n]) == (len(sols) == 1)
    assert batch.gimbal[::10].all()
    for arr in (batch.first, batch.second):
        np.testing.assert_allclose(matrix_from_angles(arr, seq, axes), R, atol=1e-9)


def test_rpy_batch_book_order():
    R = euler.rpy(*np.radians([20, 30, 40]))[None]
    np.testing.assert_allclose(np.degrees(euler.rpy_from_matrices(R).first[0]), [20, 30, 40])


def test_accepts_homogeneous_and_rejects_bad_shape():
    T = np.eye(4)
    T[:3, :3] = Rz(0.5) @ Ry(0.3) @ Rz(0.2)
    T[:3, 3] = [4, 8, 5]
    sols = angles_from_matrix(T, "zyz")
    np.testing.assert_allclose(sols[0].values, [0.5, 0.3, 0.2])
    with pytest.raises(Exception):
        angles_from_matrix(np.eye(2), "zyz")
    with pytest.raises(Exception):
        angles_from_matrix(np.eye(3), "zzy")


def test_example_2_17_branches_core():
    R = Rz(math.radians(30)) @ Ry(math.radians(45)) @ Rz(math.radians(60))
    s1, s2 = euler.euler_zyz_from_matrix(R)
    np.testing.assert_allclose(np.degrees(s1.values), [30, 45, 60], atol=1e-9)
    np.testing.assert_allclose(np.degrees(s2.values), [-150, -45, -120], atol=1e-9)   # 210°, −45°, 240°
    # the book's second triple (210°, 225°, 240°) is not this rotation
    assert np.abs(euler.euler_zyz(*np.radians([210, 225, 240])) - R).max() > 1


@pytest.mark.parametrize("seq,axes", COMBOS)
def test_all_sequences_against_sympy_products(seq, axes):
    """Independent symbolic products (sympy's own rot_ccw_axis matrices) for all 24 combinations."""
    import sympy as sp

    rot = {"x": sp.rot_ccw_axis1, "y": sp.rot_ccw_axis2, "z": sp.rot_ccw_axis3}
    a, b, c = sp.symbols("a b c")
    M = [rot[seq[0]](a), rot[seq[1]](b), rot[seq[2]](c)]
    P = M[0] * M[1] * M[2] if axes == "moving" else M[2] * M[1] * M[0]
    vals = (0.7, -0.4, 2.5)
    num = np.array(P.subs(dict(zip((a, b, c), vals))).evalf(), dtype=float)
    np.testing.assert_allclose(matrix_from_angles(vals, seq, axes), num, atol=1e-14)
