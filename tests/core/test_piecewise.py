"""Piecewise polynomial systems M·c = b (core.piecewise): 4-2 of example 5.5, 3-2-3 of
(5.31)–(5.51) with row 7 corrected, 4-3-4 / 3-5-3 with known vias, the minimum-degree search of
example 5.5 and exercise 5.10, and its bound."""

from fractions import Fraction as F

import pytest

from robocalc.core import piecewise as P
from robocalc.core.trajectory import derivative_row


def _meets(system):
    return all(abs(r) < 1e-9 for r in P.residuals(system.scheme, system.coeffs))


def test_example_5_5_illustration_t1_1_t2_2_q2_1():
    s = P.solve(P.scheme_4_2(1, 2, 1))
    assert s.square and s.unique and s.rank == 8
    assert s.coeffs == [[0, 0, 0, F(16, 13), F(-9, 13)], [F(7, 13), F(12, 13), F(-6, 13)]]


def test_example_5_5_symbolic_matches_the_digest():
    sympy = pytest.importorskip("sympy")
    t1, t2, q2 = sympy.symbols("t1 t2 q2")
    s = P.solve(P.scheme_4_2(t1, t2, q2))
    T = t2 - t1
    D = t1 ** 2 + 6 * t1 * T + 6 * T ** 2
    want = [4 * q2 * (t1 + 3 * T) / (t1 ** 2 * D), -3 * q2 * (t1 + 2 * T) / (t1 ** 3 * D),
            q2 * t1 * (t1 + 6 * T) / D, 12 * q2 * T / D, -6 * q2 / D]
    got = s.coeffs[0][3:] + s.coeffs[1]
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(got, want))


def test_3_2_3_row_7_is_tau_2f_squared_and_the_vias_are_outputs():
    s = P.solve(P.scheme_3_2_3([2, 3, 5], 0, 0, 0, 10, 0))
    row7 = s.M[6]
    assert row7[4:8] == [1, 3, 9, -1]           # b0 + b1·τ2f + b2·τ2f² − c0 (τ1f² printed)
    assert s.b[3:9] == [0] * 6 and s.unique and _meets(s)


def test_3_2_3_with_known_vias_is_13_by_11_and_inconsistent():
    s = P.solve(P.scheme_3_2_3([1, 2, 1], 0, 0, 0, 10, 0, vias=[3, 7]))
    assert (s.n_equations, s.n_unknowns) == (13, 11)
    assert s.rank == 11 and s.rank_aug == 12 and s.status == "inconsistent" and s.coeffs is None


def test_3_2_3_known_vias_that_happen_to_be_the_outputs_are_consistent():
    free = P.solve(P.scheme_3_2_3([1, 2, 1], 0, 0, 0, 10, 0))
    v1, v2 = free.coeffs[1][0], free.coeffs[2][0]
    s = P.solve(P.scheme_3_2_3([1, 2, 1], 0, 0, 0, 10, 0, vias=[v1, v2]))
    assert s.unique and not s.square


@pytest.mark.parametrize("kind", ["4-3-4", "3-5-3"])
def test_via_schemes_are_square_unique_and_pass_the_vias(kind):
    s = P.solve(P.scheme_via(kind, [1, 2, 1], [0, 0, 0], [3, 7], [10, 0, 0]))
    assert s.square and s.unique and s.n_unknowns == 14 and _meets(s)
    tr = s.trajectory()
    assert [float(tr.evaluate(t)) for t in (1, 3)] == pytest.approx([3, 7])
    assert tr.jumps(1) == [] and tr.jumps(2) == []


def test_singular_square_system_is_reported_not_unique():
    # q̈ of a linear segment is identically 0: a row of zeros
    s = P.solve(P.Scheme([1], [1], [P.boundary(0, 2, False, 0), P.boundary(0, 0, False, 1)]))
    assert s.singular and s.status == "not_unique" and s.free == 1
    s = P.solve(P.Scheme([1], [1], [P.boundary(0, 2, False, 5), P.boundary(0, 0, False, 1)]))
    assert s.singular and s.status == "inconsistent"


def test_rows_are_derivative_rows():
    s = P.solve(P.scheme_4_2(F(3, 2), 4, 1))
    assert s.M[4][:5] == derivative_row(4, 1, F(3, 2))


def test_example_5_5_minimum_degree_is_not_unique_in_the_book_sense():
    r = P.min_degree_splits(P.example_5_5_conditions(0, 1), [1, 1])
    assert r["min_max_degree"] == 3 and [s.degrees for s in r["least_max_degree"]] == [(3, 3)]
    eight = {s.degrees for s in r["splits"] if s.coefficients == 8}
    assert {(4, 2), (3, 3)} <= eight            # the book's 4+2 and cubic+cubic, both 8 coefficients


def test_exercise_5_10_has_both_splits():
    r = P.min_degree_splits(P.exercise_5_10_conditions(0, 1), [1, 1])
    best = {s.degrees for s in r["least_max_degree"]}
    assert (2, 3) in best and (3, 0) in best and r["min_max_degree"] == 3
    s = P.exercise_5_10(0, 1, 1, 1)
    assert s.coeffs == [[0, 0, F(3, 7)], [F(3, 7), F(6, 7), 0, F(-2, 7)]]


def test_exercise_5_10_bound_is_where_the_acceleration_reaches_the_limit():
    for t1, T in ((1, 1), (F(1, 2), 3), (4, 1)):
        bound = P.exercise_5_10_bound(F(t1), F(T), 1)
        s = P.exercise_5_10(0, bound, t1, T)
        tr = s.trajectory()
        assert max(abs(v) for _, v in tr.extremes(2)) == pytest.approx(1)


def test_symbolic_exercise_5_10_matches_the_digest():
    sympy = pytest.importorskip("sympy")
    q0, q2, t1, T = sympy.symbols("q0 q2 t1 T")
    s = P.exercise_5_10(q0, q2, t1, T)
    want = [q0 + 3 * t1 * (q2 - q0) / (4 * T + 3 * t1), 6 * (q2 - q0) / (4 * T + 3 * t1), 0,
            -2 * (q2 - q0) / (T ** 2 * (4 * T + 3 * t1))]
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(s.coeffs[1], want))


def test_numeric_path_does_not_import_sympy():
    import subprocess
    import sys

    code = ("import sys; from robocalc.core import piecewise as P; P.solve(P.scheme_4_2(1, 2, 1)); "
            "P.min_degree_splits(P.example_5_5_conditions(0, 1), [1, 1]); print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
