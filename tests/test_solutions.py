"""The shared branch de-duplication (core/solutions.py)."""

import math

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
