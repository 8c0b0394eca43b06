"""The named families of §5.5 (cubic (5.16) with end velocities, quintic (5.26) general, the
duration of exercise 5.6), each a textbook formula checked against an independent sympy solve."""

from fractions import Fraction as F

import numpy as np
import pytest

from robocalc.core import joint_polynomials as J
from robocalc.core.trajectory import shift_coeffs
from robocalc.errors import InvalidValueError


def _sympy_solve(degree, conds):
    """Independent reference: sympy's own linear solve of q⁽ᵏ⁾(t) = v (not robocalc's elimination)."""
    sympy = pytest.importorskip("sympy")
    t = sympy.Symbol("t")
    a = sympy.symbols(f"c0:{degree + 1}")   # not a0: a datum is called a0
    q = sum(c * t ** i for i, c in enumerate(a))
    eqs = [sympy.Eq(sympy.diff(q, t, k).subs(t, tt), v) for k, tt, v in conds]
    sol = sympy.solve(eqs, a, dict=True)[0]
    return [sympy.simplify(sol[c]) for c in a]


def test_example_5_2_cubic_rest_to_rest():
    seg = J.cubic(30, 75, 5, exact=True).segments[0]
    assert seg.exact == (30, 0, F(27, 5), F(-18, 25))
    assert np.allclose(J.cubic(30, 75, 5).evaluate([1, 2, 3, 4]), [34.68, 45.84, 59.16, 70.32])


def test_exercise_5_3_and_example_5_4():
    assert J.cubic(45, -45, 1, exact=True).segments[0].exact == (45, 0, -270, 180)
    tr = J.quintic(5, -5, 1)
    assert np.allclose(tr.segments[0].coeffs, [5, 0, 0, -100, 150, -60])
    (t, v), = tr.extremes(1)
    assert t == pytest.approx(0.5) and v == pytest.approx(-18.75)
    acc = tr.extremes(2)
    assert [round(t, 4) for t, _ in acc] == [0.2113, 0.7887] and abs(acc[0][1]) == pytest.approx(57.735, abs=1e-3)


def test_exercise_5_5_quintic_with_end_accelerations():
    seg = J.quintic(0, 75, 3, a0=10, af=-10, exact=True).segments[0]
    assert seg.exact == (0, 0, 5, F(190, 9), F(-100, 9), F(40, 27))


def test_exercise_5_8_local_and_global_forms():
    seg = J.cubic(10, 30, 3, t0=2, v0=-20, vf=-50, exact=True).segments[0]
    assert seg.exact == (10, -20, 150, -110)                      # q = 10 − 20τ + 150τ² − 110τ³
    assert shift_coeffs(list(seg.exact), 2) == [1530, -1940, 810, -110]
    assert np.allclose(seg.global_coeffs(), [1530, -1940, 810, -110])


def test_general_formulas_equal_sympy_solutions():
    sympy = pytest.importorskip("sympy")
    q0, qf, T, v0, vf, a0, af = sympy.symbols("q0 qf T v0 vf a0 af")
    ref = _sympy_solve(3, [(0, 0, q0), (0, T, qf), (1, 0, v0), (1, T, vf)])
    assert all(sympy.simplify(x - y) == 0 for x, y in zip(J.cubic_coeffs(q0, qf, T, v0, vf), ref))
    ref = _sympy_solve(5, [(0, 0, q0), (0, T, qf), (1, 0, v0), (1, T, vf), (2, 0, a0), (2, T, af)])
    mine = J.quintic_coeffs(q0, qf, T, v0, vf, a0, af)
    assert all(sympy.simplify(x - y) == 0 for x, y in zip(mine, ref))


def test_exercise_5_6_duration_bound_is_strict():
    tf = J.cubic_min_duration(0, 90, 100)
    assert tf == pytest.approx(np.sqrt(5.4))                      # 2.3238 s
    at_bound = J.cubic(0, 90, tf).extremes(2)
    assert [round(t, 6) for t, _ in at_bound] == [0, round(tf, 6)]
    assert abs(at_bound[0][1]) == pytest.approx(100)               # reached, not below: hence ">"
    longer = J.cubic(0, 90, tf * 1.001).extremes(2)
    assert abs(longer[0][1]) < 100
    assert J.cubic_min_duration(90, 0, 100) == pytest.approx(tf)   # |Δ|


def test_exercise_5_6_symbolic_bound():
    sympy = pytest.importorskip("sympy")
    th0, thf, A = sympy.symbols("th0 thf A", positive=True)
    b = J.cubic_min_duration(th0, thf, A)
    assert sympy.simplify(b ** 2 - 6 * sympy.Abs(thf - th0) / A) == 0


@pytest.mark.parametrize("call", [
    lambda: J.cubic(0, 1, 2, t0=2),
    lambda: J.quintic(0, 1, 0),
    lambda: J.cubic_min_duration(0, 1, 0),
    lambda: J.cubic_min_duration(0, 1, -3),
    lambda: J.cubic_min_duration(5, 5, 1),
])
def test_degenerate_data_are_refused_with_a_note(call):
    with pytest.raises(InvalidValueError) as e:
        call()
    assert e.value.note is not None


def test_segment_values_match_numpy_polyval_for_arrays_and_scalars():
    # Horner in place (core.trajectory.polyval_ascending): the same numbers as numpy, any shape
    from robocalc.core.trajectory import Segment, polyval_ascending

    rng = np.random.default_rng(12)
    c = rng.normal(size=6)
    t = rng.uniform(-2, 3, size=(4, 5))
    assert np.allclose(polyval_ascending(c, t), np.polyval(c[::-1], t), rtol=1e-13, atol=1e-13)
    assert float(polyval_ascending(c, 0.7)) == pytest.approx(np.polyval(c[::-1], 0.7), rel=1e-13)
    assert polyval_ascending([], np.ones(3)).tolist() == [0, 0, 0]
    seg = Segment(2.0, 3.0, c)
    assert np.allclose(seg.value(t), np.polyval(c[::-1], t - 2.0)) and np.ndim(seg.value(2.5)) == 0
