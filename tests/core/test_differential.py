"""Differential motion (§3.3–3.5): Trans, linearised Rot, R(k, dθ), Δ, dT, ᵀΔ and the inverse
problems, against explicit numpy/reference products and the first-order theory."""

import numpy as np
import pytest
from hypothesis import given, strategies as st
from reference import Rx, Ry, Rz, rotx, trans

from robocalc.core import differential as df
from robocalc.errors import InputError, SingularError

small = st.floats(-0.05, 0.05, allow_nan=False)
vec_small = st.tuples(small, small, small)
coords = st.floats(-10, 10, allow_nan=False)
angles = st.floats(-np.pi, np.pi, allow_nan=False)


def frame(a, b, c, p):
    T = np.eye(4)
    T[:3, :3] = Rz(a) @ Ry(b) @ Rx(c)
    T[:3, 3] = p
    return T


def test_linearised_elementary_rotations_are_3_42_to_3_44():
    d = 0.03
    assert np.allclose(df.diff_rot("x", d), [[1, 0, 0, 0], [0, 1, -d, 0], [0, d, 1, 0], [0, 0, 0, 1]])
    assert np.allclose(df.diff_rot("y", d), [[1, 0, d, 0], [0, 1, 0, 0], [-d, 0, 1, 0], [0, 0, 0, 1]])
    assert np.allclose(df.diff_rot("z", d), [[1, -d, 0, 0], [d, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert np.allclose(df.diff_trans([1, 2, 3]), trans(1, 2, 3))
    with pytest.raises(InputError):
        df.diff_rot("w", d)


def test_example_3_5_rk_and_its_distance_from_the_exact_rotations():
    c = df.compare_rotation([0.04, 0.06, 0.08])
    assert np.allclose(c.linear, [[1, -0.08, 0.06], [0.08, 1, -0.04], [-0.06, 0.04, 1]])
    assert np.allclose(c.product, Rx(0.04) @ Ry(0.06) @ Rz(0.08))
    assert c.product_error == pytest.approx(0.004992, abs=1e-6)       # ch3.md Example 3.5
    assert c.angle == pytest.approx(np.sqrt(0.04 ** 2 + 0.06 ** 2 + 0.08 ** 2))
    assert c.error == pytest.approx(np.max(np.abs(c.linear - c.exact)))
    assert df.small_rotation_note([0.04, 0.06, 0.08]) is None
    assert df.small_rotation_note([0.2, 0.1, 0.3]).code == "differential.not_small"   # exercise 3.3


def test_example_3_6_delta_operator_and_back():
    D = df.delta_operator([0.02, 0.06, 0.04], [0.01, 0.05, 0.03])
    assert np.allclose(D, [[0, -0.03, 0.05, 0.02], [0.03, 0, -0.01, 0.06], [-0.05, 0.01, 0, 0.04], [0, 0, 0, 0]])
    # (3.55): Trans(d)·R(k,dθ) − I is exactly (3.56) once R is linearised
    assert np.allclose(df.diff_trans([0.02, 0.06, 0.04]) @ df.diff_rot_k([0.01, 0.05, 0.03]) - np.eye(4), D)
    p = df.delta_operator_inverse(D)
    assert np.allclose(p.d, [0.02, 0.06, 0.04]) and np.allclose(p.delta, [0.01, 0.05, 0.03])
    assert p.skew_residual == 0 and not p.notes


def test_examples_3_7_3_8_dT_and_T_new():
    T = trans(6, 4, 8)
    a = df.apply_operator(df.delta_operator([0, 0.08, 0.04], [0.02, 0, 0]), T)
    assert np.allclose(a.dT, [[0, 0, 0, 0], [0, 0, -0.02, -0.08], [0, 0.02, 0, 0.12], [0, 0, 0, 0]])
    assert np.allclose(a.T_new, [[1, 0, 0, 6], [0, 1, -0.02, 3.92], [0, 0.02, 1, 8.12], [0, 0, 0, 1]])
    assert np.allclose(a.column_norms, [1, np.hypot(1, 0.02), np.hypot(1, 0.02)])   # 1.0002
    assert np.allclose(a.dots, 0)
    exact = trans(0, 0.08, 0.04) @ rotx(0.02) @ T
    assert np.allclose(a.exact, exact) and np.allclose(exact[:3, 3], [6, 3.919211, 8.118395], atol=1e-6)


def test_examples_3_9_3_10_relative_operator_both_ways():
    rel = df.relative_operator(trans(6, 4, 8), [0, 0.08, 0.04], [0.02, 0, 0])
    assert np.allclose(rel.cross, [0, -0.16, 0.08]) and np.allclose(rel.dp, [0, -0.08, 0.12])
    assert np.allclose(rel.T_d, [0, -0.08, 0.12]) and np.allclose(rel.T_delta, [0.02, 0, 0])
    assert np.allclose(rel.T_inv, trans(-6, -4, -8))
    assert np.allclose(rel.T_Delta, rel.similarity) and rel.difference < 1e-12 and not rel.notes


def test_exercise_3_2_names_the_misprinted_dn_z():
    T = np.array([[0, -1, 0, 0], [0.515, 0, 0.857, 5], [-0.857, 0, 0.515, 3], [0, 0, 0, 1]])
    dT = np.array([[-0.0583, 0, 0.00004, 0.02], [0.00857, -0.03, -0.00515, 0.03],
                   [-0.00515, 0.05, 0.00857, 0.09], [0, 0, 0, 0]])
    r = df.delta_from_change(T, dT)
    assert r.skew_residual == pytest.approx(0.00883, abs=1e-5)
    assert r.misprint is not None and r.misprint.entry == "dn_z" and (r.misprint.row, r.misprint.col) == (2, 0)
    assert r.misprint.value == pytest.approx(0.00515, abs=1e-6)
    assert np.allclose(r.d, [0.02, 0.06, 0.04], atol=1e-4) and np.allclose(r.delta, [0.01, 0.05, 0.03], atol=1e-4)
    assert np.allclose(r.relative.T_d, [-0.06168, -0.02, 0.07206], atol=2e-4)
    assert np.allclose(r.relative.T_delta, [0.00004, -0.01, 0.0583], atol=1e-5)
    assert [n.code for n in r.notes] == ["differential.not_skew", "differential.misprint"]
    fixed = dT.copy()
    fixed[2, 0] = 0.00515
    ok = df.delta_from_change(T, fixed)
    assert ok.misprint is None and ok.skew_residual < ok.tol and not ok.notes


def test_exercise_3_4_from_two_frames():
    T1 = np.array([[0.5, -0.866, 0, 2], [0.866, 0.5, 0, 1], [0, 0, 1, 4], [0, 0, 0, 1]])
    T2 = np.array([[0.5, -0.866, 0.05, 2.4], [0.866, 0.5, -0.1, 0.7], [0.0616, 0.0933, 1, 4.3], [0, 0, 0, 1]])
    r = df.delta_from_frames(T1, T2)
    assert np.allclose(r.Delta, [[0, 0, 0.05, 0.2], [0, 0, -0.1, 0.1], [-0.05, 0.1, 0, 0.3], [0, 0, 0, 0]],
                       atol=1e-4)
    assert np.allclose(r.d, [0.2, 0.1, 0.3], atol=1e-4) and np.allclose(r.delta, [0.1, 0.05, 0], atol=1e-4)
    assert r.misprint is None and r.skew_residual < r.tol


def test_a_misprint_in_the_second_frame_is_named_as_its_entry():
    T1 = frame(0.3, -0.2, 0.5, [1, 2, 3])
    T2 = T1 + df.delta_operator([0.01, -0.02, 0.03], [0.02, -0.01, 0.04]) @ T1
    T2[1, 2] += 0.05                                  # a_y misprinted
    r = df.delta_from_frames(T1, T2)
    assert r.misprint is not None and r.misprint.entry == "a_y"
    assert r.misprint.given == pytest.approx(T2[1, 2]) and r.misprint.value == pytest.approx(T2[1, 2] - 0.05)
    assert np.allclose(r.delta, [0.02, -0.01, 0.04]) and np.allclose(r.d, [0.01, -0.02, 0.03])


def test_a_finite_motion_is_not_skew_and_names_no_entry():
    T1 = frame(0.3, -0.2, 0.5, [1, 2, 3])
    T2 = frame(1.3, 0.4, -0.5, [0, 2, 1])
    r = df.delta_from_frames(T1, T2)
    assert r.skew_residual > r.tol and r.misprint is None
    assert "differential.not_skew" in [n.code for n in r.notes]


def test_bad_inputs():
    with pytest.raises(InputError):
        df.delta_operator([1, 2], [0, 0, 0])
    with pytest.raises(SingularError):
        df.delta_from_change(np.zeros((4, 4)), np.zeros((4, 4)))
    with pytest.raises(InputError):
        df.delta_from_change(np.eye(3), np.zeros((3, 3)))
    assert df.delta_operator_inverse(np.eye(4) * 0 + np.diag([0, 0, 0, 1])).notes[0].code == "differential.last_row"


@given(vec_small, vec_small, angles, angles, angles, st.tuples(coords, coords, coords))
def test_delta_from_T_and_T_plus_dT_round_trip(d, delta, a, b, c, p):
    T = frame(a, b, c, p)
    D = df.delta_operator(d, delta)
    r = df.delta_from_frames(T, T + D @ T)
    assert np.allclose(r.d, d, atol=1e-9) and np.allclose(r.delta, delta, atol=1e-9)
    assert r.misprint is None and r.skew_residual <= r.tol
    assert np.allclose(df.delta_from_change(T, D @ T).Delta, D, atol=1e-9)


@given(vec_small, vec_small, angles, angles, angles, st.tuples(coords, coords, coords))
def test_similarity_equals_the_dot_product_form_3_69(d, delta, a, b, c, p):
    T = frame(a, b, c, p)
    rel = df.relative_operator(T, d, delta)
    D = df.delta_operator(d, delta)
    assert np.allclose(np.linalg.inv(T) @ D @ T, rel.T_Delta, atol=1e-9)
    assert np.allclose(D @ T, T @ rel.T_Delta, atol=1e-9)                 # (3.63)
    assert np.allclose(df.operator_from_relative(T, rel.T_Delta), D, atol=1e-9)


@given(vec_small)
def test_first_order_agreement_with_exact_small_rotations(delta):
    c = df.compare_rotation(delta)
    n2 = float(np.dot(delta, delta))
    # the error of (3.50) is second order: |R − (I + [δ]×)| ≤ |δ|²/2 (+ rounding)
    assert c.error <= n2 / 2 + 1e-12
    assert c.product_error <= n2 + 1e-12
    # halving δ quarters the error (when there is one to measure)
    if n2 > 1e-6:
        half = df.compare_rotation(np.asarray(delta) / 2)
        assert half.error == pytest.approx(c.error / 4, rel=0.1)
