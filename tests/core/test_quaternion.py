"""Quaternion core (§2.7.2.3): Hamilton algebra, rotation, conversions; cross-checked with sympy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import quaternion as Q
from robocalc.core.euler import AXES, SEQUENCES, matrix_from_angles

comp = st.floats(-1, 1, allow_nan=False)
quats = st.tuples(comp, comp, comp, comp).filter(lambda q: sum(c * c for c in q) > 1e-3)
vecs = st.tuples(comp, comp, comp)


def test_hamilton_table():
    one, i, j, k = np.eye(4)
    assert np.allclose(Q.multiply(i, j), k) and np.allclose(Q.multiply(j, k), i)
    assert np.allclose(Q.multiply(k, i), j) and np.allclose(Q.multiply(j, i), -k)
    for u in (i, j, k):
        assert np.allclose(Q.multiply(u, u), -one)
    assert np.allclose(Q.multiply(Q.multiply(i, j), k), -one)


@given(quats, quats)
def test_product_matches_sympy(q1, q2):
    from sympy.algebras.quaternion import Quaternion as SQ

    p = SQ(*q1) * SQ(*q2)
    np.testing.assert_allclose(Q.multiply(q1, q2), [float(p.a), float(p.b), float(p.c), float(p.d)], atol=1e-12)


@given(quats, quats)
def test_product_is_matrix_product(q1, q2):
    np.testing.assert_allclose(Q.matrix_from_quaternion(Q.multiply(q1, q2)), Q.matrix_from_quaternion(q1) @ Q.matrix_from_quaternion(q2), atol=1e-12)


@given(quats)
def test_conj_inv_norm(q):
    q = np.array(q)
    assert math.isclose(Q.norm(q), math.sqrt(q @ q))
    np.testing.assert_allclose(Q.multiply(q, Q.inverse(q)), [1, 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(Q.conjugate(q), q * [1, -1, -1, -1])
    assert math.isclose(Q.norm(Q.normalise(q)), 1.0)


def test_zero_quaternion_rejected():
    from robocalc.errors import InvalidValueError

    with pytest.raises(InvalidValueError):
        Q.inverse([0, 0, 0, 0])


@given(quats, vecs)
def test_rotate_is_matrix_times_vector(q, v):
    np.testing.assert_allclose(Q.rotate(q, v), Q.matrix_from_quaternion(q) @ np.array(v), atol=1e-12)


def test_example_2_21():
    q = Q.quaternion_about_axis("z", math.pi / 2)
    np.testing.assert_allclose(q, [math.sqrt(2) / 2, 0, 0, math.sqrt(2) / 2])
    np.testing.assert_allclose(Q.rotate(q, [1, 0, 0]), [0, 1, 0], atol=1e-15)
    # q·i·q* = j
    np.testing.assert_allclose(Q.multiply(Q.multiply(q, [0, 1, 0, 0]), Q.conjugate(q)), [0, 0, 1, 0], atol=1e-15)


def test_matrix_formula_matches_sympy():
    from sympy.algebras.quaternion import Quaternion as SQ

    q = Q.normalise([0.3, -0.5, 0.7, 0.2])
    M = np.array(SQ(*q).to_rotation_matrix().evalf(), dtype=float)
    np.testing.assert_allclose(Q.matrix_from_quaternion(q), M, atol=1e-12)


@given(quats)
def test_matrix_round_trip_sign_rule(q):
    q = Q.normalise(q)
    R = Q.matrix_from_quaternion(q)
    np.testing.assert_allclose(Q.matrix_from_quaternion(-q), R, atol=1e-12)          # q and −q: same rotation
    back = Q.quaternion_from_matrix(R)
    assert back[0] >= -1e-15
    np.testing.assert_allclose(abs(float(back @ q)), 1.0, atol=1e-9)
    np.testing.assert_allclose(Q.matrix_from_quaternion(back), R, atol=1e-12)


@pytest.mark.parametrize("axis", "xyz")
@pytest.mark.parametrize("t", [0.0, math.pi, math.pi - 1e-9, -math.pi + 1e-7, 1e-9, 2.0])
def test_from_matrix_edge_angles(axis, t):
    R = matrix_from_angles([t, 0, 0], axis + ("y" if axis != "y" else "x") + axis)
    q = Q.quaternion_from_matrix(R)
    np.testing.assert_allclose(Q.matrix_from_quaternion(q), R, atol=1e-12)
    assert q[0] >= 0


@given(vecs.filter(lambda v: sum(c * c for c in v) > 1e-3), st.floats(-2 * math.pi, 2 * math.pi))
def test_axis_angle_round_trip(k, theta):
    q = Q.quaternion_from_axis_angle(k, theta)
    sols = Q.axis_angle_from_quaternion(q)
    for s in sols:
        q2 = Q.quaternion_from_axis_angle(s.values[:3], s.values[3])
        np.testing.assert_allclose(Q.matrix_from_quaternion(q2), Q.matrix_from_quaternion(q), atol=1e-9)
    # against an independent Rodrigues formula
    u = np.array(k) / np.linalg.norm(k)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    Rr = np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K
    np.testing.assert_allclose(Q.matrix_from_quaternion(q), Rr, atol=1e-12)


def test_axis_angle_identity_family():
    (s,) = Q.axis_angle_from_quaternion([1, 0, 0, 0])
    assert s.family and s.values[3] == 0


@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("axes", AXES)
def test_euler_via_matrix(seq, axes):
    a = [0.3, -0.8, 1.9]
    q = Q.quaternion_from_angles(a, seq, axes)
    np.testing.assert_allclose(Q.matrix_from_quaternion(q), matrix_from_angles(a, seq, axes), atol=1e-12)
    sols = Q.angles_from_quaternion(q, seq, axes)
    assert any(np.allclose(s.values, a) for s in sols)


def test_book_2_175_fixed_xyz_and_2_176():
    """(2.175): qz(ψ)·qy(θ)·qx(φ) is fixed-axes x, y, z; (2.176) recovers φ, θ, ψ."""
    f, t, p = 0.4, 0.3, -1.2
    q = Q.multiply(Q.multiply(Q.quaternion_about_axis("z", p), Q.quaternion_about_axis("y", t)), Q.quaternion_about_axis("x", f))
    np.testing.assert_allclose(Q.matrix_from_quaternion(q), matrix_from_angles([f, t, p], "xyz", "fixed"), atol=1e-12)
    a, b, c, d = q
    # the corrected scalar part of (2.175)
    ca, sa = math.cos, math.sin
    w = ca(f / 2) * ca(t / 2) * ca(p / 2) + sa(f / 2) * sa(t / 2) * sa(p / 2)
    assert math.isclose(a, w)
    phi = math.atan2(2 * (a * b + c * d), 1 - 2 * (b * b + c * c))
    theta = math.asin(2 * (a * c - d * b))
    psi = math.atan2(2 * (a * d + b * c), 1 - 2 * (c * c + d * d))
    sols = Q.angles_from_quaternion(q, "xyz", "fixed")
    np.testing.assert_allclose(sols[0].values, [phi, theta, psi], atol=1e-12)


def test_vectorised_shapes():
    rng = np.random.default_rng(3)
    q = Q.normalise(rng.normal(size=(5, 7, 4)))
    assert Q.matrix_from_quaternion(q).shape == (5, 7, 3, 3)
    assert Q.quaternion_from_matrix(Q.matrix_from_quaternion(q)).shape == (5, 7, 4)
    assert Q.multiply(q, q).shape == (5, 7, 4)


def test_frame_relation_2_183_corrected():
    """v_ref = R(q)·v_local (the book's (2.183) has it the other way round)."""
    q = Q.quaternion_about_axis("z", math.pi / 2)          # a frame turned +90° about z
    v_ref = np.array([1.0, 0, 0])
    v_local = Q.matrix_from_quaternion(q).T @ v_ref
    np.testing.assert_allclose(v_local, [0, -1, 0], atol=1e-15)
    np.testing.assert_allclose(Q.rotate(Q.conjugate(q), v_ref), v_local, atol=1e-15)
    np.testing.assert_allclose(Q.matrix_from_quaternion(q) @ v_local, v_ref, atol=1e-15)
