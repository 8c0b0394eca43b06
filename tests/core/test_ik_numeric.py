"""Numeric IK (damped least squares): converged, distinct, limits honoured, clear failure."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robocalc.core.ik import solve_ik, solve_ik_report
from robocalc.core.axis_angle import rotation_vector
from robocalc.core.ik.numeric import solve_numeric
from robocalc.robots import load_robot
from robocalc.errors import NoSolutionError

D = np.radians


def _rand_q(robot, rng):
    out = []
    for j in robot.joints:
        if j.limits is not None:
            lo, hi = j.limits
            out.append(rng.uniform(lo, hi) if j.revolute else rng.uniform(max(lo, 0.05), min(hi, 1.0)))
        else:
            out.append(rng.uniform(-math.pi, math.pi) if j.revolute else rng.uniform(0.1, 1.0))
    return np.array(out)


@pytest.mark.parametrize("name", ["puma560", "simple-6r", "rrr", "stanford"])
@settings(max_examples=8)
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_numeric_reaches_random_poses(name, seed):
    r = load_robot(name)
    T = r.fk(_rand_q(r, np.random.default_rng(seed)))
    sols = solve_ik(r, T, method="numeric", seeds=12)
    assert sols
    for s in sols:
        assert np.max(np.abs(r.fk(s.values) - T)) < 1e-9
        assert r.out_of_limits(s.values) == []
        assert s.meta["method"] == "numeric"


def test_numeric_finds_the_paul_branches():
    r = load_robot("simple-6r")
    T = r.fk(D([30, 40, -50, 20, 60, 10]))
    analytic = solve_ik(r, T)
    numeric = solve_ik(r, T, method="numeric", seeds=32)
    assert len(numeric) == len(analytic) == 4
    for s in numeric:
        assert any(np.allclose((s.values - a.values + np.pi) % (2 * np.pi) - np.pi, 0, atol=1e-7)
                   for a in analytic)


def test_numeric_is_deterministic():
    r = load_robot("puma560")
    T = r.fk(D([10, 20, 30, 40, 50, 60]))
    a = solve_ik(r, T, method="numeric", seeds=8)
    b = solve_ik(r, T, method="numeric", seeds=8)
    assert len(a) == len(b) and all(np.array_equal(x.values, y.values) for x, y in zip(a, b))


def test_numeric_distinct_mod_2pi():
    r = load_robot("rrr")
    T = r.fk(D([30, 45, 60]))
    found = solve_numeric(r, T, n_seeds=24)
    qs = [q for q, _ in found]
    for i in range(len(qs)):
        for k in range(i):
            d = (qs[i] - qs[k] + np.pi) % (2 * np.pi) - np.pi
            assert np.max(np.abs(d)) > 1e-6
    assert all(-math.pi < v <= math.pi for q in qs for v in q)


def test_numeric_unreachable_raises():
    r = load_robot("puma560")
    T = np.eye(4)
    T[:3, 3] = [3.0, 0, 0.5]
    with pytest.raises(NoSolutionError, match="no inverse-kinematics solution found"):
        solve_ik(r, T, method="numeric", seeds=4)


def test_numeric_position_only_point():
    r = load_robot("spatial-3r")
    p = r.fk(D([30, 20, 50]))[:3, 3]
    rep = solve_ik_report(r, p, method="numeric", seeds=24)
    assert 1 <= len(rep.solutions) <= 4
    for s in rep.solutions:
        assert np.max(np.abs(r.fk(s.values)[:3, 3] - p)) < 1e-9


def test_auto_falls_back_to_numeric_for_rrr():
    r = load_robot("rrr")
    rep = solve_ik_report(r, r.fk(D([30, 45, 60])))
    assert rep.method == "numeric"


def test_log_rot_near_pi():
    from robocalc.core.transforms import rot3

    w = rotation_vector(rot3("z", np.array([math.pi - 1e-9, 0.3, 1e-9])))
    assert w[0, 2] == pytest.approx(math.pi - 1e-9, abs=1e-6) or w[0, 2] == pytest.approx(-(math.pi - 1e-9), abs=1e-6)
    assert w[1, 2] == pytest.approx(0.3) and w[2, 2] == pytest.approx(1e-9)
