"""The named polynomial families of §5.5, one joint at a time: linear (5.6), ...

Each returns a :class:`robocalc.core.trajectory.Trajectory` in the data's own units (see
core/trajectory.py); ``exact=True`` keeps the coefficients as Fractions when the data are.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from robocalc.core.trajectory import Segment, Trajectory


def _segment(t0: Any, t1: Any, coeffs: list[Any], exact: bool) -> Segment:
    return Segment(float(t0), float(t1), np.asarray([float(c) for c in coeffs], dtype=float),
                   tuple(coeffs) if exact else None)


def linear(q0: Any, qf: Any, tf: Any, t0: Any = 0, exact: bool = False) -> Trajectory:
    """q(τ) = q0 + (qf − q0)·τ/(tf − t0), τ = t − t0 (5.6): constant q̇, infinite q̈ at the ends.

    >>> linear(15, 45, 10).segments[0].coeffs.tolist()      # example 5.1
    [15.0, 3.0]
    """
    T = tf - t0
    if float(T) == 0:
        from robocalc.core.notes import note
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("traj.zero_duration"))
    slope = (Fraction(qf) - Fraction(q0)) / Fraction(T) if exact else (qf - q0) / T
    return Trajectory([_segment(t0, tf, [q0 if not exact else Fraction(q0), slope], exact)],
                      meta={"family": "linear"})
