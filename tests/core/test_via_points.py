"""Chains of cubics through via points (core.via_points): example 5.3, exercise 5.4, the velocity
rules (rest, given, Craig's heuristic, the continuous-acceleration spline)."""

from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import via_points as V
from robocalc.errors import InputError, InvalidValueError


def test_example_5_3_second_leg_is_exactly_minus_20_over_9():
    tr = V.via_cubics([0, 5, 8], [30, 75, 105], exact=True)
    assert tr.segments[0].exact == (30, 0, F(27, 5), F(-18, 25))          # example 5.2
    assert tr.segments[1].exact == (75, 0, 10, F(-20, 9))                  # not −2.2
    assert tr.segments[1].t0 == 5 and tr.segments[1].t1 == 8               # local time τ = t − 5


def test_example_5_3_acceleration_jumps_at_the_via_point():
    tr = V.via_cubics([0, 5, 8], [30, 75, 105])
    (t, left, right), = tr.jumps(2)
    assert t == 5 and left == pytest.approx(-10.8) and right == pytest.approx(20)
    assert tr.jumps(1) == [] and tr.jumps(0) == []


def test_exercise_5_4_return_leg_and_continuous_acceleration():
    tr = V.via_cubics([0, 1, 2], [45, -45, 45], exact=True)
    assert tr.segments[1].exact == (-45, 0, 270, -180)
    assert tr.jumps(2) == []                                   # 540 on both sides
    assert len(tr.jumps(3)) == 1                               # only the jerk jumps


def test_given_velocities_are_met_at_every_point():
    tr = V.via_cubics([0, 1, 3], [0, 2, 1], rule="given", velocities=[1, -1, 0.5])
    for k, (t, v) in enumerate(zip([0, 1, 3], [1, -1, 0.5])):
        seg = tr.segments[min(k, 1)]
        assert float(seg.value(t, 1)) == pytest.approx(v)


def test_heuristic_is_craigs_average_slope_and_zero_at_a_sign_change():
    v = V.heuristic_velocities([0, 1, 2, 3], [0, 2, 6, 4])
    assert v == [0, 3, 0, 0]           # slopes 2, 4, −2: average 3, then a sign change


@given(st.lists(st.integers(-50, 50), min_size=3, max_size=6),
       st.lists(st.integers(1, 5), min_size=5, max_size=5))
def test_spline_has_continuous_acceleration_and_meets_the_points(qs, hs):
    ts = [0]
    for h in hs[:len(qs) - 1]:
        ts.append(ts[-1] + h)
    tr = V.via_cubics(ts, qs, rule="spline", v0=1, vf=-1, exact=True)
    for seg, a, b in zip(tr.segments, qs, qs[1:]):
        assert float(seg.value(seg.t0)) == pytest.approx(a) and float(seg.value(seg.t1)) == pytest.approx(b)
    for s1, s2 in zip(tr.segments, tr.segments[1:]):       # exactly continuous q̈
        c1, c2 = s1.exact, s2.exact
        T = F(s1.t1) - F(s1.t0)
        assert 2 * c1[2] + 6 * c1[3] * T == 2 * c2[2]
    assert float(tr.segments[0].value(0, 1)) == pytest.approx(1)


@pytest.mark.parametrize("kw,exc", [
    (dict(times=[0, 1], values=[0, 1, 2]), InputError),
    (dict(times=[0, 0, 1], values=[0, 1, 2]), InvalidValueError),
    (dict(times=[0, 1], values=[0, 1], rule="craig"), InputError),
    (dict(times=[0, 1], values=[0, 1], rule="given", velocities=[0]), InputError),
    (dict(times=[0], values=[0]), InputError),
])
def test_bad_data_raise(kw, exc):
    with pytest.raises(exc):
        V.via_cubics(**kw)


def test_float_and_exact_paths_agree():
    a = V.via_cubics([0, 1.5, 4], [0, 10, 5], rule="spline")
    b = V.via_cubics([0, 1.5, 4], [0, 10, 5], rule="spline", exact=True)
    for s, t in zip(a.segments, b.segments):
        assert np.allclose(s.coeffs, [float(x) for x in t.exact])
