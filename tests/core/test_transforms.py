"""Core transforms (§2.3–2.6) and axis–angle (§2.4.3): formulas, composition rules, properties."""

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import transforms as tf
from robocalc.core.axis_angle import axis_angle_from_matrix, matrix_from_axis_angle
from robocalc.errors import InputError, NotARotationError

angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)
coords = st.floats(-100, 100, allow_nan=False)
unit_axes = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: np.linalg.norm(v) > 0.1)


def _c(t):
    return np.cos(t), np.sin(t)


def test_elementary_rotations_are_the_books():
    c, s = _c(0.3)
    assert np.allclose(tf.rot3("x", 0.3), [[1, 0, 0], [0, c, -s], [0, s, c]])
    assert np.allclose(tf.rot3("y", 0.3), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    assert np.allclose(tf.rot3("z", 0.3), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for fixed, moving in zip("xyz", "noa"):
        assert np.array_equal(tf.rot(fixed, 0.7), tf.rot(moving, 0.7))
    with pytest.raises(InputError):
        tf.rot("w", 1.0)


def test_trans_and_example_2_4():
    F = np.array([[0, 0, -1, 5], [1, 0, 0, 3], [0, -1, 0, 6], [0, 0, 0, 1]], float)
    assert np.allclose(tf.trans(5, 7, 4) @ F, [[0, 0, -1, 10], [1, 0, 0, 10], [0, -1, 0, 10], [0, 0, 0, 1]])


@given(unit_axes, angles)
def test_closed_form_2_59_equals_five_factor_decomposition_2_50(k, theta):
    R = tf.matrix_from_axis_angle(k, theta)
    a, b = tf.axis_decomposition(k)
    R5 = tf.rot3("z", a) @ tf.rot3("y", b) @ tf.rot3("z", theta) @ tf.rot3("y", -b) @ tf.rot3("z", -a)
    assert np.allclose(R, R5, atol=1e-12)


def test_rotation_about_axis_through_point_2_49():
    T = tf.rot_about_axis([0, 0, 1], np.pi / 2, point=[1, 0, 0])
    # the point on the axis stays, the origin goes round it
    assert np.allclose(tf.apply(T, [1, 0, 5])[:3], [1, 0, 5])
    assert np.allclose(tf.apply(T, [0, 0, 0])[:3], [1, -1, 0])


@given(st.lists(st.tuples(st.sampled_from(["fixed", "moving"]), st.sampled_from("xyz"), angles),
                min_size=1, max_size=5))
def test_fixed_premultiplies_moving_postmultiplies(seq):
    steps = [(rel, tf.rot(ax, th)) for rel, ax, th in seq]
    T, partial = tf.compose(steps)
    expect = np.eye(4)
    for rel, M in steps:
        expect = M @ expect if rel == "fixed" else expect @ M
    assert np.allclose(T, expect) and np.allclose(partial[-1], T) and len(partial) == len(steps)
    order = tf.book_order(steps)
    prod = np.eye(4)
    for i in order:
        prod = prod @ steps[i][1]
    assert np.allclose(prod, T)


def test_fixed_sequence_a_then_b_is_b_times_a():
    A, B = tf.rot("x", 0.4), tf.trans(1, 2, 3)
    assert np.allclose(tf.compose([("fixed", A), ("fixed", B)])[0], B @ A)
    assert np.allclose(tf.compose([("moving", A), ("moving", B)])[0], A @ B)


def test_2_73_is_not_a_matrix_identity_but_a_reversed_motion_list():
    a, b, g = 0.3, 0.5, 0.7
    fixed = tf.compose([("fixed", tf.rot("x", a)), ("fixed", tf.rot("y", b)), ("fixed", tf.rot("z", g))])[0]
    moving = tf.compose([("moving", tf.rot("a", g)), ("moving", tf.rot("o", b)), ("moving", tf.rot("n", a))])[0]
    assert np.allclose(fixed, moving)
    assert not np.allclose(tf.rot("x", a) @ tf.rot("y", b) @ tf.rot("z", g), fixed)


@given(unit_axes, angles, st.tuples(coords, coords, coords))
def test_inverse_times_t_is_identity(k, theta, p):
    T = tf.homogeneous(tf.matrix_from_axis_angle(k, theta), p)
    Ti = tf.inverse_transform(T)
    assert np.allclose(Ti @ T, np.eye(4), atol=1e-9) and np.allclose(T @ Ti, np.eye(4), atol=1e-9)


def test_inverse_rejects_non_rigid():
    with pytest.raises(NotARotationError) as e:
        tf.inverse_transform(np.diag([1.0, 2.0, 1.0, 1.0]))
    assert "orthonormality error" in str(e.value) and "det" in str(e.value)
    assert e.value.det == pytest.approx(2.0)


def test_check_rotation_force_repairs():
    R = np.round(tf.rot3("x", np.pi / 4), 2)
    with pytest.raises(NotARotationError):
        tf.check_rotation(R)
    Rn, warn = tf.check_rotation(R, force=True)
    assert warn and np.allclose(Rn.T @ Rn, np.eye(3)) and np.linalg.det(Rn) == pytest.approx(1)
    assert tf.check_rotation(tf.rot3("y", 1.0)) [1] is None
    with pytest.raises(NotARotationError):
        tf.check_rotation(-np.eye(3))      # det −1: a reflection


def test_apply_scale_factor_and_direction_example_2_1():
    h = tf.apply(np.eye(4), [4, 6, 7], w=3)
    assert np.allclose(h, [12, 18, 21, 3]) and np.allclose(tf.dehomogenise(h), [4, 6, 7])
    d = tf.apply(tf.trans(1, 2, 3), [4, 6, 7], w=0)      # a direction ignores translation
    assert np.allclose(d, [4, 6, 7, 0])


# ---------------------------------------------------------------- axis–angle

def test_example_2_6_both_branches():
    R = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0], [0.48, 0.64, 0.6]])
    s1, s2 = axis_angle_from_matrix(R)
    assert np.allclose(s1.values[:3], [1 / 3, -2 / 3, -2 / 3]) and np.isclose(s1.values[3], np.arccos(0.28))
    assert np.allclose(s2.values, -s1.values)
    for s in (s1, s2):
        assert np.allclose(matrix_from_axis_angle(s.values[:3], s.values[3]), R, atol=1e-12)


@given(unit_axes, st.floats(1e-7, np.pi - 1e-7))
def test_axis_angle_round_trip(k, theta):
    R = matrix_from_axis_angle(k, theta)
    sols = axis_angle_from_matrix(R)
    assert len(sols) == 2
    for s in sols:
        assert np.allclose(matrix_from_axis_angle(s.values[:3], s.values[3]), R, atol=1e-9)
        assert np.isclose(np.linalg.norm(s.values[:3]), 1)


@pytest.mark.parametrize("theta", [np.pi, np.pi - 1e-10, np.pi - 1e-5, 1e-5, 1e-10])
@pytest.mark.parametrize("k", [(1, 0, 0), (0, 0, -1), (1, 1, 1), (0.2, -0.9, 0.4), (-1, 2, -3)])
def test_axis_angle_near_0_and_180(k, theta):
    R = matrix_from_axis_angle(k, theta)
    for s in axis_angle_from_matrix(R):
        assert np.allclose(matrix_from_axis_angle(s.values[:3], s.values[3]), R, atol=1e-9)


def test_axis_angle_180_two_signs_and_identity_family():
    sols = axis_angle_from_matrix(tf.rot3("y", np.pi))
    assert len(sols) == 2 and all(np.isclose(s.values[3], np.pi) for s in sols)
    assert np.allclose(np.abs(sols[0].values[:3]), [0, 1, 0]) and np.allclose(sols[1].values[:3], -sols[0].values[:3])
    (ident,) = axis_angle_from_matrix(np.eye(3))
    assert ident.degenerate and ident.free == (0, 1, 2) and ident.values[3] == 0


def test_matrix_from_axis_angle_is_vectorised():
    th = np.linspace(0, 1, 5)
    Rs = matrix_from_axis_angle([0, 0, 2], th)
    assert Rs.shape == (5, 3, 3) and np.allclose(Rs[3], tf.rot3("z", th[3]))


# ---------------------------------------------------------------- one primitive, one place (issue 7)

def test_rot3_is_vectorised_and_matches_the_scalar_form():
    t = np.array([[0.3, -1.2], [2.0, np.pi]])
    for axis in "xyzno":
        R = tf.rot3(axis, t)
        assert R.shape == (2, 2, 3, 3)
        for idx in np.ndindex(2, 2):
            np.testing.assert_array_equal(R[idx], tf.rot3(axis, float(t[idx])))
    np.testing.assert_allclose(tf.rot3("y", 0.4), [[np.cos(0.4), 0, np.sin(0.4)], [0, 1, 0],
                                                   [-np.sin(0.4), 0, np.cos(0.4)]], atol=1e-16)


@given(st.lists(angles, min_size=3, max_size=3), st.lists(coords, min_size=3, max_size=3))
def test_homogeneous_inverse_is_the_inverse(eul, p):
    T = tf.trans(*p) @ tf.rot("z", eul[0]) @ tf.rot("y", eul[1]) @ tf.rot("x", eul[2])
    Ti = tf.homogeneous_inverse(T)
    np.testing.assert_allclose(Ti @ T, np.eye(4), atol=1e-11)
    np.testing.assert_allclose(Ti, np.linalg.inv(T), atol=1e-11)
    np.testing.assert_array_equal(tf.inverse_transform(T), Ti)
    assert Ti[3].tolist() == [0, 0, 0, 1]


def test_homogeneous_inverse_batched_and_rotations():
    rng = np.random.default_rng(5)
    T = np.array([tf.trans(*rng.normal(size=3)) @ tf.rot("x", a) @ tf.rot("z", 2 * a) for a in rng.normal(size=6)])
    Ti = tf.homogeneous_inverse(T.reshape(2, 3, 4, 4))
    assert Ti.shape == (2, 3, 4, 4)
    np.testing.assert_allclose(Ti.reshape(6, 4, 4) @ T, np.broadcast_to(np.eye(4), (6, 4, 4)), atol=1e-12)
    R = tf.rot3("z", 0.7)
    np.testing.assert_array_equal(tf.homogeneous_inverse(R), R.T)
    with pytest.raises(InputError):
        tf.homogeneous_inverse(np.eye(2))


def test_classify_rotation_is_the_rounded_policy():
    R = tf.rot3("z", np.pi / 6)
    assert tf.classify_rotation(R)[0] == "exact"
    printed = np.round(R, 3)                         # the book's 0.866
    kind, err, det = tf.classify_rotation(printed)
    assert kind == "rounded" and 1e-9 < err <= tf.ROUNDED_ROTATION_TOL and det > 0
    assert tf.classify_rotation(printed, exact_tol=1e-2)[0] == "exact"
    assert tf.classify_rotation(np.round(R, 1))[0] == "invalid"       # 0.9, 0.5: too coarse
    assert tf.classify_rotation(np.diag([1.0, 1.0, -1.0]))[0] == "invalid"   # a reflection


def test_rotation_vector_agrees_with_axis_angle():
    from robocalc.core.axis_angle import rotation_vector

    rng = np.random.default_rng(8)
    k = rng.normal(size=(200, 3))
    k /= np.linalg.norm(k, axis=1, keepdims=True)
    th = np.concatenate([rng.uniform(0, np.pi, 194), [0.0, 1e-12, 1e-7, np.pi / 2, np.pi - 1e-9, np.pi]])
    R = np.array([tf.matrix_from_axis_angle(ki, ti) for ki, ti in zip(k, th)])
    w = rotation_vector(R)
    assert w.shape == (200, 3)
    for Ri, wi, ti in zip(R, w, th):
        assert np.linalg.norm(wi) == pytest.approx(ti, abs=1e-12)
        if ti > 1e-9:
            s = axis_angle_from_matrix(Ri)[0].values
            np.testing.assert_allclose(tf.matrix_from_axis_angle(wi, np.linalg.norm(wi)), Ri, atol=1e-12)
            assert np.allclose(wi, s[:3] * s[3], atol=1e-10) or np.allclose(wi, -s[:3] * s[3], atol=1e-10)
    np.testing.assert_array_equal(rotation_vector(np.eye(3)), [0, 0, 0])
