"""D-H link matrices (2.189), standard vs modified, vectorised chains (robocalc.core.dh)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from robocalc.core.dh import chain, dh_matrix, dh_reference, fk_dh, partial_products
from robocalc.errors import InputError
from reference import rotx, rotz, trans

angles = st.floats(-2 * math.pi, 2 * math.pi, allow_nan=False)
lengths = st.floats(-3, 3, allow_nan=False)


@given(angles, lengths, lengths, angles)
def test_standard_is_product_of_four_motions(theta, d, a, alpha):
    # (2.189): Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α)
    expected = rotz(theta) @ trans(0, 0, d) @ trans(a, 0, 0) @ rotx(alpha)
    np.testing.assert_allclose(dh_matrix(theta, d, a, alpha), expected, atol=1e-12)


@given(angles, lengths, lengths, angles)
def test_modified_is_craigs_product(theta, d, a, alpha):
    expected = rotx(alpha) @ trans(a, 0, 0) @ rotz(theta) @ trans(0, 0, d)
    np.testing.assert_allclose(dh_matrix(theta, d, a, alpha, convention="modified"), expected, atol=1e-12)


def test_printed_A_matrix_2_189():
    t, al, a, d = math.radians(30), math.radians(-90), 0.5, 0.2
    c, s, ca, sa = math.cos(t), math.sin(t), math.cos(al), math.sin(al)
    printed = np.array([[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]])
    np.testing.assert_allclose(dh_matrix(t, d, a, al), printed, atol=1e-15)


def test_right_angles_are_exact_zeros():
    A = dh_matrix(math.pi / 2, 0, 1, -math.pi / 2)
    assert A[0, 0] == 0.0 and A[2, 2] == 0.0 and A[0, 3] == 0.0
    assert not np.signbit(A[A == 0]).any()


def test_reference_configuration_2_194():
    A = dh_reference(0.3, 0.5, math.radians(90))
    np.testing.assert_allclose(A, [[1, 0, 0, 0.5], [0, 0, -1, 0], [0, 1, 0, 0.3], [0, 0, 0, 1]], atol=1e-15)


def test_broadcasting_shapes_and_values():
    th = np.linspace(-3, 3, 7)
    d = np.linspace(0, 1, 7)
    A = dh_matrix(th, d, 0.4, 0.3)
    assert A.shape == (7, 4, 4)
    for k in range(7):
        np.testing.assert_allclose(A[k], dh_matrix(th[k], d[k], 0.4, 0.3), atol=1e-15)
    assert dh_matrix(th.reshape(7, 1), 0, np.ones(3), 0).shape == (7, 3, 4, 4)


def test_unknown_convention():
    with pytest.raises(InputError):
        dh_matrix(0, 0, 0, 0, convention="sideways")


def test_conventions_agree_on_planar_2r():
    # standard rows (θi, 0, li, 0); Craig rows carry a_{i-1}: (θ1, 0, 0, 0), (θ2, 0, l1, 0),
    # and the last link length becomes a tool Trans(l2, 0, 0)
    l1, l2 = 0.7, 0.4
    q = np.radians([35.0, -70.0])
    std = fk_dh([(0, 0, l1, 0), (0, 0, l2, 0)], q)
    mod = fk_dh([(0, 0, 0, 0), (0, 0, l1, 0)], q, convention="modified") @ trans(l2, 0, 0)
    np.testing.assert_allclose(std, mod, atol=1e-12)
    assert std[0, 3] == pytest.approx(l1 * math.cos(q[0]) + l2 * math.cos(q.sum()))


def test_conventions_differ_when_twisted():
    q = np.radians([20.0, 50.0])
    table = [(0, 0.2, 0.5, math.pi / 2), (0, 0, 0.3, 0)]
    assert not np.allclose(fk_dh(table, q), fk_dh(table, q, convention="modified"))


@given(st.lists(st.tuples(angles, lengths, lengths, angles), min_size=1, max_size=6),
       st.integers(1, 5))
def test_vectorised_chain_equals_loop(rows, n_conf):
    rng = np.random.default_rng(len(rows) * 10 + n_conf)
    Q = rng.uniform(-3, 3, size=(n_conf, len(rows)))
    types = "".join("RP"[k % 2] for k in range(len(rows)))
    batch = fk_dh(rows, Q, types)
    assert batch.shape == (n_conf, 4, 4)
    for k in range(n_conf):
        np.testing.assert_allclose(batch[k], fk_dh(rows, Q[k], types), atol=1e-9)


def test_partial_products_end_in_chain():
    mats = [dh_matrix(0.1 * k, 0.2, 0.3, 0.4 * k) for k in range(4)]
    parts = partial_products(mats)
    assert len(parts) == 4
    np.testing.assert_allclose(parts[0], mats[0])
    np.testing.assert_allclose(parts[-1], chain(mats), atol=1e-15)
    np.testing.assert_allclose(chain([]), np.eye(4))


def test_wrong_q_length():
    with pytest.raises(InputError):
        fk_dh([(0, 0, 1, 0)], [0.1, 0.2])
