"""LSPB (§5.5.5, example 5.6, exercise 5.9), LSPB through via points (Craig §7.3) and
synchronised joint motion (§5.4), against roboticstoolbox's trapezoidal formulas reimplemented
here (the values of /work/shared/research/ch5.json) and exact fractions."""

from __future__ import annotations

from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core.joint_sync import synchronise
from robocalc.core.lspb import book_forms, global_coeffs_exact, lspb, lspb_via
from robocalc.errors import InputError, InvalidValueError, NoSolutionError


def rtb_trapezoidal(q0, qf, t, V=None):
    """roboticstoolbox 1.5.0 ``trapezoidal_func`` written out (its formulas, not its code path):
    tb = (q0 − qf + V·T)/V, a = V/tb; V defaults to 1.5 × the average velocity; |V| outside
    [|Δ|/T, 2|Δ|/T] is a ValueError. Returns q, q̇, q̈ at the times t (T = t[-1])."""
    tf = t[-1]
    if V is None:
        V = (qf - q0) / tf * 1.5
    elif abs(V) < abs(qf - q0) / tf or abs(V) > 2 * abs(qf - q0) / tf:
        raise ValueError("V out of range")
    tb = (q0 - qf + V * tf) / V
    a = V / tb
    out = []
    for x in t:
        if x <= tb:
            out.append((q0 + a / 2 * x ** 2, a * x, a))
        elif x <= tf - tb:
            out.append(((qf + q0 - V * tf) / 2 + V * x, V, 0.0))
        else:
            out.append((qf - a / 2 * tf ** 2 + a * tf * x - a / 2 * x ** 2, a * tf - a * x, -a))
    return tb, np.array(out).T


T6 = np.linspace(0, 6, 61)


def same_motion(tr, t, ref):
    """q and q̇ everywhere, q̈ away from the joins (there rtb takes the left limit, robocalc the right)."""
    got = np.vstack([tr.evaluate(t, k) for k in range(3)])
    inner = ~np.isin(np.round(t, 9), np.round(tr.knots, 9))
    return np.allclose(got[:2], ref[:2], atol=1e-9) and np.allclose(got[2, inner], ref[2, inner], atol=1e-9)


def test_example_5_6_blend_time_blend_points_and_segments():
    tr = lspb(10, 60, 6, omega=10)
    m = tr.meta
    assert (m["tb"], m["acc"], m["qA"], m["qB"]) == (1, 10, 15, 55)
    assert [(s.t0, s.t1) for s in tr.segments] == [(0, 1), (1, 5), (5, 6)]
    assert np.allclose(m["omega_range"], (50 / 6, 100 / 6))        # 8.333 < ω ≤ 16.667


def test_example_5_6_matches_rtb_trapezoidal_exactly():
    tb, ref = rtb_trapezoidal(10, 60, T6, V=10)
    assert tb == 1.0                                                # ch5.json: tblend = 1.0
    assert same_motion(lspb(10, 60, 6, omega=10), T6, ref)


def test_rtb_default_velocity_gives_tb_2():
    tb, ref = rtb_trapezoidal(10, 60, T6)                           # V = 12.5 (ch5.json)
    tr = lspb(10, 60, 6, omega=12.5)
    assert tb == 2.0 and tr.meta["tb"] == 2.0
    assert same_motion(tr, T6, ref)


def test_book_global_forms_with_the_corrected_right_blend_velocity():
    forms = book_forms(lspb(10, 60, 6, omega=10, exact=True))
    left, linear, right = forms
    assert left["q"] == [10, 0, 5] and left["dq"] == [0, 10] and left["ddq"] == [10]        # 5t² + 10
    assert linear["q"] == [5, 10] and linear["ddq"] == [0]                                  # 10t + 5
    assert right["q"] == [60 - 5 * 36, 60, -5]                                              # 60 − 5(6 − t)²
    assert right["dq"] == [60, -10] and right["ddq"] == [-10]      # 10(6 − t), not the printed 10(5 − t)
    assert all(isinstance(c, F) for f in forms for c in f["q"])


def test_global_forms_agree_with_the_segments():
    tr = lspb(10, 60, 6, omega=10, exact=True)
    for seg, form in zip(tr.segments, book_forms(tr)):
        assert global_coeffs_exact(seg)[:len(form["q"])] == form["q"]


def test_exercise_5_9_blend_time_given():
    # t_f = 2, t_b = 0.5: ω = Δ/1.5, a = (4/3)Δ for any Δ (figure 5.25's values are unknown)
    for d in (30, -45, 1):
        tr = lspb(0, d, 2, tb=F(1, 2), exact=True)
        assert tr.meta["omega"] == F(d) / F(3, 2) and tr.meta["acc"] == F(4, 3) * d
        tb, ref = rtb_trapezoidal(0, d, np.linspace(0, 2, 21), V=abs(d) / 1.5 * np.sign(d))
        assert tb == pytest.approx(0.5)
        assert same_motion(tr, np.linspace(0, 2, 21), ref)


def test_acceleration_given_inverts_the_blend_time():
    tr = lspb(0, 50, 2, acc=100)
    assert tr.meta["acc"] == pytest.approx(100)
    assert tr.meta["tb"] == pytest.approx(1 - np.sqrt(1 - 0.5))
    # exact when the root is rational: a = 16, Δ = 12, t_f = 2 → √(64·... ) rational
    ex = lspb(0, 12, 2, acc=16, exact=True)
    assert ex.meta["exact"] and ex.meta["tb"] == F(1, 2) and ex.meta["omega"] == 8


def test_inexact_root_falls_back_to_floats_with_a_note():
    tr = lspb(0, 50, 2, acc=100, exact=True)
    assert not tr.meta["exact"] and tr.segments[0].exact is None
    assert [n.code for n in tr.meta["notes"]] == ["lspb.inexact_root"]


def test_triangular_profile_has_no_linear_segment_and_says_so():
    tr = lspb(0, 60, 6, omega=20)                 # ω = 2|Δ|/t_f: t_b = t_f/2
    assert tr.meta["tb"] == 3 and len(tr.segments) == 2
    assert [n.code for n in tr.meta["notes"]] == ["lspb.no_linear"]
    assert not tr.jumps(0) and not tr.jumps(1)


@pytest.mark.parametrize("kw,code", [
    ({"omega": 8}, "lspb.bad_omega"),               # |ω| ≤ |Δ|/t_f: t_b ≤ 0
    ({"omega": 50 / 6}, "lspb.bad_omega"),          # t_b = 0 exactly (rtb divides by zero)
    ({"omega": 17}, "lspb.bad_omega"),              # t_b > t_f/2
    ({"omega": -10}, "lspb.bad_omega"),             # wrong sign
    ({"tb": 0}, "lspb.bad_tb"), ({"tb": 3.5}, "lspb.bad_tb"),
    ({"acc": 5}, "lspb.bad_acc"),                   # a < 4|Δ|/t_f² = 50/9
])
def test_invalid_parameters_are_reported_not_clipped(kw, code):
    with pytest.raises(InvalidValueError) as e:
        lspb(10, 60, 6, **kw)
    assert e.value.note.code == code


def test_the_book_validity_test_misses_the_sign_of_omega():
    # ch5-review item 1: q_i = 60, q_f = 10, t_f = 6, ω = +10 passes |Δ|/t_f < |ω| ≤ 2|Δ|/t_f ...
    assert 50 / 6 < abs(10) <= 100 / 6
    # ... but (5.114) gives t_b = 11 > t_f
    assert (60 - 10 + 10 * 6) / 10 == 11
    with pytest.raises(InvalidValueError):
        lspb(60, 10, 6, omega=10)
    assert lspb(60, 10, 6, omega=-10).meta["tb"] == 1


def test_acceleration_limit_is_checked():
    assert lspb(10, 60, 6, omega=10, max_acc=10).meta["acc"] == 10
    with pytest.raises(NoSolutionError) as e:
        lspb(10, 60, 6, omega=10, max_acc=9)
    assert e.value.note.code == "lspb.acc_limit"
    assert float(e.value.note.fields["tf_min"]) == pytest.approx(2 * np.sqrt(50 / 9), rel=1e-5)


def test_exactly_one_parameter():
    for kw in ({}, {"omega": 10, "tb": 1}):
        with pytest.raises(InputError):
            lspb(10, 60, 6, **kw)
    with pytest.raises(InvalidValueError):
        lspb(10, 10, 6, omega=1)
    with pytest.raises(InvalidValueError):
        lspb(10, 60, 0, omega=10)


@given(qi=st.integers(-180, 180), d=st.integers(-180, 180).filter(bool), tf=st.integers(1, 20),
       frac=st.fractions(F(1, 100), F(1, 2)))
def test_lspb_property_rest_to_rest_continuous(qi, d, tf, frac):
    tr = lspb(qi, qi + d, tf, tb=frac * tf, exact=True)
    m = tr.meta
    assert m["tb"] == frac * tf and 0 < m["tb"] <= F(tf, 2)
    assert tr.segments[0].exact[0] == qi
    end = tr.segments[-1]
    tau = F(tf) - m["tf"] + (m["tf"] - m["tb"]) - end.meta["t0_exact"] + m["tb"]   # = t_b
    q_end = sum(c * tau ** i for i, c in enumerate(end.exact))
    assert q_end == qi + d                                              # exact arrival
    assert float(tr.evaluate(0, 1)) == 0 and abs(float(tr.evaluate(tf, 1))) < 1e-9 * max(1, abs(d))
    assert not tr.jumps(0) and not tr.jumps(1)
    # the same motion from ω (5.114)
    again = lspb(qi, qi + d, tf, omega=m["omega"], exact=True)
    assert again.meta["tb"] == m["tb"]


# ---------------------------------------------------------------- via points (Craig §7.3)

def test_via_lines_pass_through_the_via_points_and_the_motion_is_smooth():
    pts, td = [10, 35, 25, 60], [2, 2, 2]
    tr = lspb_via(pts, td, 80)
    m = tr.meta
    assert not tr.jumps(0) and not tr.jumps(1)
    assert float(tr.evaluate(0)) == 10 and float(tr.evaluate(6)) == pytest.approx(60)
    assert float(tr.evaluate(0, 1)) == 0 and float(tr.evaluate(6, 1)) == pytest.approx(0, abs=1e-12)
    # each linear segment, extended, passes through the via points at T_k (Craig fig. 7.14)
    lines = [s for s in tr.segments if s.meta["role"] == "linear"]
    for j, seg in enumerate(lines):
        for k in (j, j + 1):
            if k in (1, 2):
                assert float(seg.value(m["via_times"][k])) == pytest.approx(pts[k])
    # the motion passes near an inner via point, by |q̈|t_k²/8
    for k, miss in zip((1, 2), m["via_miss"]):
        assert abs(float(tr.evaluate(m["via_times"][k])) - pts[k]) == pytest.approx(miss)
    assert np.all(np.abs(tr.evaluate(np.linspace(0, 6, 601), 2)) <= 80 + 1e-9)


def test_via_craig_formulas_by_hand():
    # one via point: θ = 0, 10, 0, t_d = 2, 2, |θ̈| = 20 at every point
    tr = lspb_via([0, 10, 0], [2, 2], 20)
    m = tr.meta
    t1 = 2 - np.sqrt(4 - 2 * 10 / 20)                        # first segment
    v12 = 10 / (2 - t1 / 2)
    t3 = 2 - np.sqrt(4 + 2 * (0 - 10) / 20)                   # last segment (θ̈_3 = +20)
    v23 = -10 / (2 - t3 / 2)
    t2 = (v23 - v12) / -20
    assert np.allclose(m["blend_times"], [t1, t2, t3]) and np.allclose(m["velocities"], [v12, v23])
    assert np.allclose(m["linear_times"], [2 - t1 - t2 / 2, 2 - t3 - t2 / 2])


def test_via_exact_when_the_roots_are_rational():
    tr = lspb_via([0, 3, 0], [2, 2], [2, 4, 2], exact=True)     # t_b = 1, 1, 1; θ̇ = ±2
    assert tr.meta["exact"] and tr.meta["blend_times"] == [1, 1, 1] and tr.meta["velocities"] == [2, -2]
    assert all(isinstance(t, F) for t in tr.meta["blend_times"]) and not tr.jumps(1)


@pytest.mark.parametrize("args,err,code", [
    (([0, 10], [2], 20), InputError, "lspb.via_count"),
    (([0, 10, 0], [2], 20), InputError, "lspb.via_durations"),
    (([0, 10, 0], [2, 2], [20, 20]), InputError, "lspb.via_accs"),
    (([0, 10, 0], [2, 0], 20), InvalidValueError, "lspb.via_bad_duration"),
    (([0, 10, 0], [2, 2], 1), InvalidValueError, "lspb.via_acc_small"),
    (([0, 10, 0], [2, 2], 6), InvalidValueError, "lspb.via_overlap"),
])
def test_via_bad_data(args, err, code):
    with pytest.raises(err) as e:
        lspb_via(*args)
    assert e.value.note.code == code


def test_via_acceleration_limit():
    with pytest.raises(NoSolutionError) as e:
        lspb_via([0, 10, 0], [2, 2], 20, max_acc=15)
    assert e.value.note.code == "lspb.via_acc_limit"


# ---------------------------------------------------------------- §5.4 synchronised joints

def test_section_5_4_narrative_example():
    s = synchronise([40, -30], [60, 20], 10, exact=True)
    assert s.durations == [2, 5] and s.T == 5 and s.speeds == [4, 10]
    assert float(s.unnormalised[0].evaluate(2)) == 60 and float(s.unnormalised[0].evaluate(4)) == 60
    assert float(s.unnormalised[0].evaluate(1, 1)) == 10 and float(s.normalised[0].evaluate(1, 1)) == 4
    assert all(float(tr.evaluate(5)) == q for tr, q in zip(s.normalised, (60, 20)))


def test_sync_bad_input():
    with pytest.raises(InvalidValueError):
        synchronise([0], [1], 0)
    with pytest.raises(InvalidValueError):
        synchronise([1, 2], [1, 2], 5)
    with pytest.raises(InputError):
        synchronise([1, 2], [1], 5)


def test_sync_with_lspb_profiles():
    s = synchronise([40, -30, 5], [60, 20, 5], 10, exact=True, tb=1)
    assert s.durations == [3, 6, 0] and s.T == 6 and s.speeds == [4, 10, 0]
    for tr, q in zip(s.normalised, (60, 20, 5)):
        assert float(tr.evaluate(6)) == q and abs(float(tr.evaluate(6, 1))) < 1e-12 and not tr.jumps(1)
        assert np.all(np.abs(tr.evaluate(np.linspace(0, 6, 61), 1)) <= 10 + 1e-12)
    un = s.unnormalised[0]                       # α at v_max: arrives at 3 and waits
    assert float(un.evaluate(1.5, 1)) == 10 and float(un.evaluate(4)) == 60 and not un.jumps(1)
    with pytest.raises(InvalidValueError) as e:
        synchronise([40, -30], [60, 20], 10, tb=3)      # α cannot reach 10°/s with t_b = 3
    assert e.value.note.code == "sync.bad_tb"


def test_a_rounded_triangular_omega_is_the_triangle_not_overlapping_blends():
    # ω = 2Δ/t_f = 6.666666666666666 for Δ = 3, t_f = 0.9: (5.114) gives t_b = 0.45000000000000007 > t_f/2
    assert (0 - 3 + 2 * 3 / 0.9 * 0.9) / (2 * 3 / 0.9) > 0.45
    tr = lspb(0, 3, 0.9, omega=2 * 3 / 0.9)
    assert tr.meta["tb"] == 0.45 and len(tr.segments) == 2
    assert [n.code for n in tr.meta["notes"]] == ["lspb.no_linear"]
    assert tr.segments[0].t1 == tr.segments[1].t0 and not tr.jumps(0)
