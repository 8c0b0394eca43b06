"""Chains of cubics through via points (§5.5.2: example 5.3, exercise 5.4).

Each leg is the cubic of the remark after (5.13) in its local time τ = t − t_i (T = t_{i+1} − t_i):
a0 = q_i, a1 = q̇_i, a2 = (3Δ − (2q̇_i + q̇_{i+1})T)/T², a3 = (−2Δ + (q̇_i + q̇_{i+1})T)/T³; the end
values of one leg are the start values of the next (the text after (5.16)). The velocities at
the via points come from one of four rules:

* ``rest``: zero at every point (the book's examples 5.2–5.3, and exercise 5.4 as we read it);
* ``given``: the user's list, one per point;
* ``heuristic``: Craig's rule (Introduction to Robotics, §7.3): at a via point the average of the
  two neighbouring slopes, or 0 where the slope changes sign (or one is 0); ends as given;
* ``spline``: continuous acceleration (a clamped cubic spline with the given end velocities):
  q̇_{i−1}/T_{i−1} + 2q̇_i(1/T_{i−1} + 1/T_i) + q̇_{i+1}/T_i = 3(Δ_{i−1}/T_{i−1}² + Δ_i/T_i²).

Under the other rules the acceleration generally jumps at a via point (example 5.3: −10.8 → 20);
:meth:`Trajectory.jumps` reports it.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.core.trajectory import Segment, Trajectory
from robocalc.errors import InputError, InvalidValueError

RULES = ("rest", "given", "heuristic", "spline")
MAX_POINTS = 1000


def cubic_leg(q_a: Any, q_b: Any, v_a: Any, v_b: Any, T: Any) -> list[Any]:
    """Ascending local-time coefficients of the cubic from (q_a, v_a) to (q_b, v_b) in T."""
    d = q_b - q_a
    return [q_a, v_a, (3 * d - (2 * v_a + v_b) * T) / T ** 2, (-2 * d + (v_a + v_b) * T) / T ** 3]


def _exactly(x: Any, exact: bool) -> Any:
    if not exact:
        return float(x)
    return x if isinstance(x, Fraction) else Fraction(x) if isinstance(x, int) else Fraction(repr(float(x)))


def heuristic_velocities(times: Sequence[Any], values: Sequence[Any], v0: Any = 0, vf: Any = 0) -> list[Any]:
    """Craig's average-slope rule at the via points, ``v0``/``vf`` at the ends."""
    slopes = [(values[i + 1] - values[i]) / (times[i + 1] - times[i]) for i in range(len(times) - 1)]
    v = [v0]
    for a, b in zip(slopes, slopes[1:]):
        v.append((a + b) / 2 if a * b > 0 else 0 * a)
    return v + [vf]


def spline_velocities(times: Sequence[Any], values: Sequence[Any], v0: Any = 0, vf: Any = 0) -> list[Any]:
    """The via velocities that make q̈ continuous (the clamped cubic spline), solved exactly for
    exact data (a tridiagonal system, Thomas' algorithm)."""
    n = len(times)
    if n == 2:
        return [v0, vf]
    h = [times[i + 1] - times[i] for i in range(n - 1)]
    dl = [values[i + 1] - values[i] for i in range(n - 1)]
    m = n - 2
    sub, diag, sup, rhs = [], [], [], []
    for i in range(1, n - 1):
        a, b = 1 / h[i - 1], 1 / h[i]
        r = 3 * (dl[i - 1] / h[i - 1] ** 2 + dl[i] / h[i] ** 2)
        if i == 1:
            r = r - a * v0
        if i == n - 2:
            r = r - b * vf
        sub.append(a)
        diag.append(2 * (a + b))
        sup.append(b)
        rhs.append(r)
    for i in range(1, m):           # forward elimination (diagonally dominant: no pivoting)
        w = sub[i] / diag[i - 1]
        diag[i] = diag[i] - w * sup[i - 1]
        rhs[i] = rhs[i] - w * rhs[i - 1]
    x = [0 * rhs[0]] * m
    x[-1] = rhs[-1] / diag[-1]
    for i in range(m - 2, -1, -1):
        x[i] = (rhs[i] - sup[i] * x[i + 1]) / diag[i]
    return [v0] + x + [vf]


def via_cubics(times: Sequence[Any], values: Sequence[Any], rule: str = "rest",
               velocities: Sequence[Any] | None = None, v0: Any = 0, vf: Any = 0,
               exact: bool = False) -> Trajectory:
    """The chain of cubics through (t_i, q_i); one :class:`Segment` per leg in local time.

    >>> via_cubics([0, 5, 8], [30, 75, 105], exact=True).segments[1].exact   # example 5.3
    (Fraction(75, 1), Fraction(0, 1), Fraction(10, 1), Fraction(-20, 9))
    """
    if rule not in RULES:
        raise InputError(note("via.bad_rule", rule=rule, rules=", ".join(RULES)))
    n = len(times)
    if n != len(values):
        raise InputError(note("via.lengths", n=n, m=len(values)))
    if not 2 <= n <= MAX_POINTS:
        raise InputError(note("via.points", n=n, max=MAX_POINTS))
    t = [_exactly(x, exact) for x in times]
    q = [_exactly(x, exact) for x in values]
    for a, b in zip(t, t[1:]):
        if not b > a:
            raise InvalidValueError(note("via.times", a=float(a), b=float(b)))
    v0, vf = _exactly(v0, exact), _exactly(vf, exact)
    if rule == "rest":
        v = [0 * q[0]] * n
    elif rule == "given":
        if velocities is None or len(velocities) != n:
            raise InputError(note("via.velocities", n=n, got=0 if velocities is None else len(velocities)))
        v = [_exactly(x, exact) for x in velocities]
    elif rule == "heuristic":
        v = heuristic_velocities(t, q, v0, vf)
    else:
        v = spline_velocities(t, q, v0, vf)
    segs = []
    for i in range(n - 1):
        c = cubic_leg(q[i], q[i + 1], v[i], v[i + 1], t[i + 1] - t[i])
        segs.append(Segment(float(t[i]), float(t[i + 1]), np.asarray([float(x) for x in c], float),
                            tuple(c) if exact else None))
    return Trajectory(segs, meta={"family": "via", "rule": rule, "velocities": [float(x) for x in v],
                                  **({"velocities_exact": [str(x) for x in v]} if exact else {})})
