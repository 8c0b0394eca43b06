"""The minimum-degree polynomial from any boundary conditions (§5.5, (5.30)): exercises 5.1, 5.2,
the rank test, non-uniqueness, exact / float / symbolic arithmetic."""

from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import joint_polynomials as J
from robocalc.core.boundary_conditions import Condition as C, minimum_degree
from robocalc.errors import InputError, NoSolutionError

EX_5_1 = [C(0, 0, 0), C(0, 1, 1), C(1, 0, 0), C(1, 1, 0), C(2, 0, 0)]
EX_5_2 = [C(0, 0, 1), C(1, 0, 1), C(1, 1, -1), C(2, 1, 2)]


def _meets(coeffs, conds, t0=0):
    for c in conds:
        d = coeffs
        for _ in range(c.order):
            d = [i * a for i, a in enumerate(d)][1:] or [0]
        v = sum(a * (c.t - t0) ** i for i, a in enumerate(d))
        assert v == c.value, (c, v)


def test_exercise_5_1_is_a_quartic_found_by_the_rank_test():
    r = minimum_degree(EX_5_1)
    assert r.mode == "exact" and r.degree == 4 and r.possible
    assert r.coeffs == [0, 0, 0, 4, -3]                    # q = 4t³ − 3t⁴
    assert [(t.degree, t.rank, t.rank_aug) for t in r.tries] == [(0, 1, 2), (1, 2, 3), (2, 3, 4), (3, 4, 5), (4, 5, 5)]
    assert r.free == [] and r.trajectory.segments[0].exact == (0, 0, 0, 4, -3)
    (t, v), = r.trajectory.extremes(1)
    assert t == pytest.approx(2 / 3) and v == pytest.approx(16 / 9)


def test_exercise_5_2_a_quadratic_is_impossible_and_says_why():
    r = minimum_degree(EX_5_2, degree=2)
    assert not r.possible and r.coeffs is None and r.trajectory is None
    assert (r.rank, r.rank_aug) == (3, 4)
    assert [c.text() for c in r.conflict] == ["q̇(0) = 1", "q̇(1) = −1", "q̈(1) = 2"]
    assert r.forced == -2
    codes = [n.code for n in r.notes]
    assert codes == ["bc.impossible", "bc.constant_derivative", "bc.forced", "bc.minimum_is"]
    assert "constant q̈ = 2·a2" in str(r.notes[1])
    assert r.minimum == 3 and r.minimum_coeffs == [1, 1, -3, F(4, 3)]


def test_exercise_5_2_in_floats_gives_the_same_verdict():
    r = minimum_degree([C(c.order, float(c.t), float(c.value)) for c in EX_5_2], degree=2)
    assert r.mode == "float" and not r.possible and (r.rank, r.rank_aug) == (3, 4)
    assert r.forced == pytest.approx(-2)
    r = minimum_degree([C(c.order, float(c.t), float(c.value)) for c in EX_5_2])
    assert r.degree == 3 and np.allclose(r.coeffs, [1, 1, -3, 4 / 3])


def test_a_derivative_above_the_degree_is_identically_zero():
    r = minimum_degree([C(0, 0, 0), C(0, 1, 1), C(3, 0, 6)], degree=2)
    assert not r.possible and "bc.zero_derivative" in [n.code for n in r.notes]


def test_not_unique_reports_the_free_directions():
    r = minimum_degree([C(1, 0, 1)])
    assert r.degree == 1 and r.rank == 1 and r.free == [[1, 0]]       # a0 is free
    assert [n.code for n in r.notes] == ["bc.not_unique"]
    r = minimum_degree(EX_5_1[:4], degree=4)                              # a cubic's data, a quartic asked
    assert r.possible and len(r.free) == 1
    _meets([a + 7 * f for a, f in zip(r.coeffs, r.free[0])], EX_5_1[:4])


def test_contradictory_data_have_no_polynomial_at_all():
    with pytest.raises(NoSolutionError):
        minimum_degree([C(0, 0, 0), C(0, 0, 1)])
    with pytest.raises(InputError):
        minimum_degree([])


def test_floats_far_from_zero_are_solved_in_normalised_time():
    # a cubic on [1000, 1002]: the raw Vandermonde rows hold 10⁹; normalised time keeps it exact
    conds = [C(0, 1000.0, 10.0), C(0, 1002.0, 30.0), C(1, 1000.0, -20.0), C(1, 1002.0, -50.0)]
    r = minimum_degree(conds)
    ref = J.cubic_coeffs(10, 30, 2, -20, -50)
    assert r.degree == 3 and r.t0 == 1000.0 and np.allclose(r.coeffs, ref, rtol=1e-9, atol=1e-9)


def test_general_cubic_of_exercise_5_8_is_symbolic():
    sympy = pytest.importorskip("sympy")
    qi, qf, ti, tf, vi, vf = sympy.symbols("qi qf ti tf vi vf")
    r = minimum_degree([C(0, ti, qi), C(0, tf, qf), C(1, ti, vi), C(1, tf, vf)])
    assert r.mode == "symbolic" and r.degree == 3 and r.trajectory is None and r.t0 == ti
    ref = J.cubic_coeffs(qi, qf, tf - ti, vi, vf)
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(r.coeffs, ref))
    assert "bc.symbolic_generic" in [n.code for n in r.notes]


small = st.fractions(min_value=-50, max_value=50, max_denominator=7)


@given(q0=small, qf=small, v0=small, vf=small, a0=small, af=small,
       T=st.fractions(min_value=F(1, 4), max_value=10, max_denominator=4))
def test_the_solver_and_the_book_formulas_agree_exactly(q0, qf, v0, vf, a0, af, T):
    cub = minimum_degree([C(0, 0, q0), C(0, T, qf), C(1, 0, v0), C(1, T, vf)])
    # the minimum degree is ≤ 3, and its polynomial is the cubic's (a lower one has a3 = 0 there)
    assert cub.degree <= 3
    assert cub.coeffs + [0] * (3 - cub.degree) == J.cubic_coeffs(q0, qf, T, v0, vf)
    assert J.cubic_coeffs(q0, qf, T, v0, vf) == minimum_degree(
        [C(0, 0, q0), C(0, T, qf), C(1, 0, v0), C(1, T, vf)], degree=3).coeffs
    quint = minimum_degree([C(0, 0, q0), C(0, T, qf), C(1, 0, v0), C(1, T, vf), C(2, 0, a0), C(2, T, af)], degree=5)
    assert quint.coeffs == J.quintic_coeffs(q0, qf, T, v0, vf, a0, af)
