"""Frames (§2.2.3–2.2.4): validity, completion of Example 2.3, chain solving of Example 2.13."""

from functools import reduce

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import transforms as tf
from robocalc.core.frames import check_frame, complete_frame, solve_chain
from robocalc.errors import InvalidValueError, NoSolutionError, SingularError

nan = np.nan
S3 = np.sqrt(3) / 2
EX23 = np.array([[nan, 0, nan, 7], [0.5, nan, nan, 4], [nan, 1, 0, 9], [0, 0, 0, 1]])


def test_check_frame_good_and_bad():
    assert check_frame(tf.trans(6, 8, 4) @ tf.rot("z", np.pi / 6)).valid
    left = np.diag([1.0, 1.0, -1.0, 1.0])
    r = check_frame(left)
    assert r.unit and r.orthogonal and not r.right_handed and not r.valid and r.det == pytest.approx(-1)
    r = check_frame(np.diag([1.0, 2.0, 1.0, 1.0]))
    assert not r.unit and r.norms[1] == pytest.approx(2)
    bad_row = np.eye(4)
    bad_row[3, 0] = 1
    assert not check_frame(bad_row).last_row_ok


def _independent_right_handed_solutions():
    # n = (±√3/2, 1/2, 0), o = (0, 0, 1) forced by the unit columns/rows; a = n × o
    out = []
    for sx in (1, -1):
        n, o = np.array([sx * S3, 0.5, 0]), np.array([0, 0, 1.0])
        out.append(np.column_stack([n, o, np.cross(n, o)]))
    return out


def test_example_2_3_all_right_handed_completions():
    sols = complete_frame(EX23)
    assert len(sols) == 2 and all(s.right_handed for s in sols)
    got = [s.matrix[:3, :3] for s in sols]
    for R in _independent_right_handed_solutions():
        assert any(np.allclose(R, g) for g in got)
    # the book's (2.25) is one of them; its (2.26) is not (det −1)
    book_226 = np.array([[-S3, 0, -0.5], [0.5, 0, -S3], [0, 1, 0]])
    assert np.linalg.det(book_226) == pytest.approx(-1)
    assert not any(np.allclose(book_226, g) for g in got)
    assert all(np.allclose(s.matrix[:3, 3], [7, 4, 9]) for s in sols)


def test_example_2_3_left_handed_on_request():
    sols = complete_frame(EX23, include_left_handed=True)
    assert len(sols) == 4 and sum(s.right_handed for s in sols) == 2
    book_226 = np.array([[-S3, 0, -0.5], [0.5, 0, -S3], [0, 1, 0]])
    assert any(np.allclose(book_226, s.matrix[:3, :3]) for s in sols if not s.right_handed)


@given(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > .1),
       st.floats(-3, 3), st.sets(st.integers(0, 8), min_size=1, max_size=3))
def test_completion_recovers_hidden_entries(k, theta, hidden):
    R = tf.matrix_from_axis_angle(k, theta)
    T = tf.homogeneous(R, [1, 2, 3])
    P = T.copy()
    for h in hidden:
        P[h // 3, h % 3] = nan
    try:
        sols = complete_frame(P)
    except SingularError:
        return                                   # a continuum: nothing to recover
    assert any(np.allclose(s.matrix, T, atol=1e-6) for s in sols)
    for s in sols:
        assert check_frame(s.matrix, tol=1e-6).valid


def test_completion_errors():
    P = np.eye(4)
    P[0, 3] = nan
    with pytest.raises(Exception):
        complete_frame(P)                        # p cannot come from (2.20)
    with pytest.raises(NoSolutionError):
        complete_frame(np.array([[nan, 0.9, 0.9], [0, 1, 0], [0, 0, 1.0]]))
    with pytest.raises(SingularError):
        complete_frame(np.full((3, 3), nan))
    with pytest.raises(InvalidValueError):
        complete_frame(np.array([[nan, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2.0]]))


def test_example_2_13_chain():
    T0K = tf.homogeneous(tf.rot3("z", np.pi), [5, 5, 0])
    T0P = tf.homogeneous(tf.rot3("z", -np.pi / 2), [5, 1, 0])
    TPK = tf.homogeneous(tf.rot3("z", -np.pi / 2), [-4, 0, 0])
    THK = tf.rot("z", -np.pi / 2)
    # 0T_K = 0T_H · HT_K and 0T_K = 0T_P · PT_K  (2.94)
    X = solve_chain([None, THK], [T0P, TPK])
    assert np.allclose(X, T0P @ TPK @ np.linalg.inv(THK))
    assert np.allclose(X, [[0, 1, 0, 5], [-1, 0, 0, 5], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert np.allclose(T0P @ TPK, T0K)
    # unknown in the middle
    A, B = tf.rot("x", 0.3), tf.trans(1, 2, 3)
    Y = tf.rot("y", 0.8) @ tf.trans(0, 1, 0)
    assert np.allclose(solve_chain([A, None, B], [A @ Y @ B]), Y)


rigid = st.tuples(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > .1),
                  st.floats(-3, 3), st.tuples(st.floats(-9, 9), st.floats(-9, 9), st.floats(-9, 9)))


@given(st.lists(rigid, min_size=2, max_size=5), st.integers(0, 4), st.integers(1, 3))
def test_solve_chain_recovers_any_factor(mats, pos, n_rhs):
    Ts = [tf.homogeneous(tf.matrix_from_axis_angle(k, th), p) for k, th, p in mats]
    pos = pos % len(Ts)
    prod = lambda ms: reduce(np.matmul, ms, np.eye(4))
    lhs_prod = prod(Ts)
    # split the right-hand side into n_rhs factors whose product is the lhs product
    rhs = [tf.rot("z", 0.1 * i) for i in range(n_rhs - 1)]
    rest = np.linalg.inv(prod(rhs)) @ lhs_prod
    rhs.append(rest)
    lhs = [None if i == pos else T for i, T in enumerate(Ts)]
    assert np.allclose(solve_chain(lhs, rhs), Ts[pos], atol=1e-7)
