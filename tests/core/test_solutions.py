"""The shared branch de-duplication (core/solutions.py)."""

import math

import pytest

from robocalc.core.solutions import distinct


def test_angles_equal_mod_360_lengths_not():
    qs = [[0.1, 0.5], [0.1 + 2 * math.pi, 0.5], [0.1, 0.5 + 2 * math.pi], [-0.1, 0.5]]
    # first entry an angle (revolute), second a length (prismatic)
    assert distinct(qs, [True, False]) == [0, 2, 3]
    assert distinct(qs, True) == [0, 3]
    assert distinct(qs, False) == [0, 1, 2, 3]


def test_tolerance():
    assert distinct([[1.0], [1.0 + 1e-7]], True, tol=1e-6) == [0]
    assert distinct([[1.0], [1.0 + 1e-7]], True, tol=1e-9) == [0, 1]


def test_wrap_angle_ranges_and_exactness():
    import numpy as np

    from robocalc.core.solutions import wrap_angle

    # an angle already in range comes back bit for bit (fmod is exact)
    for x in (0.1, -3.0, 1e-17, math.pi, 2.5):
        assert wrap_angle(x) == x
    assert wrap_angle(-math.pi) == math.pi and wrap_angle(3 * math.pi) == math.pi
    assert wrap_angle(0.1 + 2 * math.pi) == 0.1 + 2 * math.pi - 2 * math.pi
    assert wrap_angle(-0.5 - 4 * math.pi) == (-0.5 - 4 * math.pi) + 4 * math.pi
    xs = np.linspace(-20, 20, 4001)
    y = wrap_angle(xs)
    assert np.all((y > -math.pi) & (y <= math.pi))
    np.testing.assert_allclose(np.cos(y), np.cos(xs), atol=1e-12)
    np.testing.assert_allclose(np.sin(y), np.sin(xs), atol=1e-12)
    # as math.remainder, with −π shown as π
    for x in xs[::37]:
        r = math.remainder(x, 2 * math.pi)
        assert wrap_angle(x) == pytest.approx(math.pi if r <= -math.pi + 1e-15 else r, abs=1e-15)
    # [0, 2π): the book's second branch 243.4°, not −116.6°
    yp = wrap_angle(xs, positive=True)
    assert np.all((yp >= 0) & (yp < 2 * math.pi))
    np.testing.assert_allclose(np.cos(yp), np.cos(xs), atol=1e-12)
    assert wrap_angle(math.radians(-116.6), positive=True) == pytest.approx(math.radians(243.4))
    assert wrap_angle(-1e-14, positive=True) == 0.0
    assert isinstance(wrap_angle(1.0), float)


def test_distinct_is_the_first_of_each_group():
    # issue 9 item 2: distinct compares every pair at once; the groups are those of the loop
    import numpy as np

    from robocalc.core.solutions import distinct, wrap_angle

    rng = np.random.default_rng(3)
    base = rng.uniform(-np.pi, np.pi, (6, 4))
    vals = [base[rng.integers(6)] + rng.choice([0, 2 * np.pi, -2 * np.pi]) * np.array([1, 0, 1, 0])
            + rng.normal(0, 1e-10, 4) for _ in range(40)]
    periodic = [True, False, True, False]

    def loop():
        kept = []
        for i, v in enumerate(vals):
            if not any(np.all(np.abs(np.where(periodic, wrap_angle(v - vals[k]), v - vals[k])) <= 1e-9)
                       for k in kept):
                kept.append(i)
        return kept

    assert distinct(vals, periodic) == loop()
    assert 1 <= len(loop()) <= 6 and distinct([], True) == []
