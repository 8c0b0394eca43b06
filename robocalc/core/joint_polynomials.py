"""The named polynomial families of §5.5, one joint at a time: linear (5.6), ...

Each returns a :class:`robocalc.core.trajectory.Trajectory` in the data's own units (see
core/trajectory.py); ``exact=True`` keeps the coefficients as Fractions when the data are.
"""

from __future__ import annotations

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
    from fractions import Fraction

    T = tf - t0
    if float(T) == 0:
        from robocalc.core.notes import note
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("traj.zero_duration"))
    slope = (Fraction(qf) - Fraction(q0)) / Fraction(T) if exact else (qf - q0) / T
    return Trajectory([_segment(t0, tf, [q0 if not exact else Fraction(q0), slope], exact)],
                      meta={"family": "linear"})


def _prep(values: list[Any], exact: bool) -> list[Any]:
    """Exact data as Fractions (sympy objects stay), else floats (sympy objects stay: symbolic)."""
    from fractions import Fraction  # here: a numeric command does not load fractions (start-up)

    out = []
    for v in values:
        if hasattr(v, "free_symbols"):
            out.append(v)
        elif exact:
            out.append(v if isinstance(v, Fraction) else Fraction(str(v)) if isinstance(v, float) else Fraction(v))
        else:
            out.append(float(v))
    return out


def _duration(t0: Any, tf: Any) -> Any:
    T = tf - t0
    if not hasattr(T, "free_symbols") and float(T) == 0:
        from robocalc.core.notes import note
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("traj.zero_duration"))
    return T


def cubic_coeffs(q0: Any, qf: Any, T: Any, v0: Any = 0, vf: Any = 0) -> list[Any]:
    """[a0, a1, a2, a3] in τ = t − t_i (the remark after (5.13); (5.16) for v0 = vf = 0):
    a2 = (3Δ − (2q̇i + q̇f)T)/T², a3 = (−2Δ + (q̇i + q̇f)T)/T³, Δ = qf − q0. Any arithmetic type."""
    D = qf - q0
    return [q0, v0, (3 * D - (2 * v0 + vf) * T) / T ** 2, (-2 * D + (v0 + vf) * T) / T ** 3]


def quintic_coeffs(q0: Any, qf: Any, T: Any, v0: Any = 0, vf: Any = 0, a0: Any = 0, af: Any = 0) -> list[Any]:
    """[a0 … a5] in τ = t − t_i with any end velocities and accelerations ((5.26), extended by the
    velocity terms): a3 = (20Δ − (8q̇f + 12q̇i)T − (3q̈i − q̈f)T²)/(2T³), … (Δ = qf − q0)."""
    D = qf - q0
    return [q0, v0, a0 / 2,
            (20 * D - (8 * vf + 12 * v0) * T - (3 * a0 - af) * T ** 2) / (2 * T ** 3),
            (-30 * D + (14 * vf + 16 * v0) * T + (3 * a0 - 2 * af) * T ** 2) / (2 * T ** 4),
            (12 * D - 6 * (vf + v0) * T - (a0 - af) * T ** 2) / (2 * T ** 5)]


def cubic(q0: Any, qf: Any, tf: Any, t0: Any = 0, v0: Any = 0, vf: Any = 0, exact: bool = False) -> Trajectory:
    """The cubic from q0, q̇0 at t0 to qf, q̇f at tf (5.16; the remark after (5.13); exercise 5.8).

    >>> cubic(30, 75, 5).segments[0].coeffs.tolist()           # example 5.2
    [30.0, 0.0, 5.4, -0.72]
    """
    q0, qf, tf, t0, v0, vf = _prep([q0, qf, tf, t0, v0, vf], exact)
    T = _duration(t0, tf)
    return Trajectory([_segment(t0, tf, cubic_coeffs(q0, qf, T, v0, vf), exact)], meta={"family": "cubic"})


def quintic(q0: Any, qf: Any, tf: Any, t0: Any = 0, v0: Any = 0, vf: Any = 0, a0: Any = 0, af: Any = 0,
            exact: bool = False) -> Trajectory:
    """The quintic with any end positions, velocities and accelerations ((5.26) general).

    >>> quintic(5, -5, 1).segments[0].coeffs.tolist()          # example 5.4
    [5.0, 0.0, 0.0, -100.0, 150.0, -60.0]
    """
    q0, qf, tf, t0, v0, vf, a0, af = _prep([q0, qf, tf, t0, v0, vf, a0, af], exact)
    T = _duration(t0, tf)
    return Trajectory([_segment(t0, tf, quintic_coeffs(q0, qf, T, v0, vf, a0, af), exact)],
                      meta={"family": "quintic"})


def cubic_min_duration(q0: Any, qf: Any, acc_max: Any) -> Any:
    """The bound of exercise 5.6: the rest-to-rest cubic has max |q̈| = 6|Δ|/t_f² (at both ends), so
    |q̈| < q̈max for every t_f > √(6|Δ|/q̈max) (strict; at equality |q̈| reaches q̈max).
    Symbolic data give the formula (sympy); numbers a float.

    >>> round(cubic_min_duration(0, 90, 100), 4)
    2.3238
    """
    from robocalc.core.notes import note
    from robocalc.errors import InvalidValueError

    if any(hasattr(v, "free_symbols") for v in (q0, qf, acc_max)):
        import sympy

        # unevaluated, so that it reads as the book's bound and not as a product of three roots
        return sympy.sqrt(sympy.Mul(6, sympy.Abs(qf - q0), sympy.Pow(acc_max, -1), evaluate=False),
                          evaluate=False)
    if not float(acc_max) > 0:
        raise InvalidValueError(note("traj.bad_bound", what="q̈max"))
    D = abs(float(qf) - float(q0))
    if D == 0:
        raise InvalidValueError(note("traj.no_motion"))
    return (6 * D / float(acc_max)) ** 0.5
