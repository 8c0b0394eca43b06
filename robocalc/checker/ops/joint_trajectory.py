"""Operations of chapter 5, one polynomial per joint (§5.5): the minimum-degree polynomial from
boundary conditions (5.30), the cubic (5.16) with end velocities, the quintic (5.26), linear (5.6),
their values, and the duration of exercise 5.6. Joint values are unit-free (degrees as typed).

A polynomial's coefficients are returned highest power first (the ``polynomial`` kind's default
order), in local time τ = t − t0 unless ``time = "global"``."""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()


def _fr(x) -> Fraction:
    """A datum exactly (the checker's values are floats read by the safe parser)."""
    return Fraction(str(float(x))).limit_denominator(10 ** 9)


def _out(tr, time, order, at, derivative):
    seg = tr.segments[0]
    if at is not None:
        return np.asarray(tr.evaluate(np.asarray(at, float), int(derivative or 0)), float)
    co = seg.global_coeffs() if (time or "local") == "global" else np.asarray(seg.coeffs, float)
    if derivative:
        from robocalc.core.trajectory import derivative_coeffs

        co = np.asarray(derivative_coeffs(list(co), int(derivative)), float)
    co = np.asarray(co, float)
    return co if str(order or "descending").startswith("asc") else co[::-1].copy()


@op("traj.linear", q0="scalar", qf="scalar", tf="scalar", t0="scalar?", time="str?", order="str?",
    at="vector?", derivative="int?")
def _linear(q0, qf, tf, t0=0.0, time=None, order=None, at=None, derivative=None):
    """q(t) = q0 + Δ(t − t0)/(tf − t0) (5.6), example 5.1: coefficients, or values ``at`` times."""
    from robocalc.core import joint_polynomials as J

    return _out(J.linear(_fr(q0), _fr(qf), _fr(tf), _fr(t0), exact=True), time, order, at, derivative)


@op("traj.cubic", q0="scalar", qf="scalar", tf="scalar", t0="scalar?", v0="scalar?", vf="scalar?",
    time="str?", order="str?", at="vector?", derivative="int?")
def _cubic(q0, qf, tf, t0=0.0, v0=0.0, vf=0.0, time=None, order=None, at=None, derivative=None):
    """The cubic (5.16) with end velocities (the remark after (5.13)), in τ = t − t0."""
    from robocalc.core import joint_polynomials as J

    tr = J.cubic(_fr(q0), _fr(qf), _fr(tf), _fr(t0), _fr(v0), _fr(vf), exact=True)
    return _out(tr, time, order, at, derivative)


@op("traj.quintic", q0="scalar", qf="scalar", tf="scalar", t0="scalar?", v0="scalar?", vf="scalar?",
    a0="scalar?", af="scalar?", time="str?", order="str?", at="vector?", derivative="int?")
def _quintic(q0, qf, tf, t0=0.0, v0=0.0, vf=0.0, a0=0.0, af=0.0, time=None, order=None, at=None,
             derivative=None):
    """The quintic (5.26) with any end velocities and accelerations, in τ = t − t0."""
    from robocalc.core import joint_polynomials as J

    tr = J.quintic(_fr(q0), _fr(qf), _fr(tf), _fr(t0), _fr(v0), _fr(vf), _fr(a0), _fr(af), exact=True)
    return _out(tr, time, order, at, derivative)


@op("traj.poly", conditions="any", degree="int?", time="str?", order="str?", at="vector?",
    derivative="int?")
def _poly(conditions, degree=None, time=None, order=None, at=None, derivative=None):
    """The minimum-degree polynomial (or the one of ``degree``) meeting the conditions
    ``[[order, t, value], …]`` (§5.5, (5.30)); exercise 5.1."""
    from robocalc.core.boundary_conditions import minimum_degree

    res = minimum_degree(_conditions(conditions), degree=degree)
    if not res.possible or res.trajectory is None:
        raise InputError(f"no polynomial of degree {res.degree} meets the conditions")
    return _out(res.trajectory, time, order, at, derivative)


@op("traj.poly_possible", conditions="any", degree="int")
def _poly_possible(conditions, degree):
    """Whether a polynomial of ``degree`` meets the conditions (the rank test; exercise 5.2)."""
    from robocalc.core.boundary_conditions import minimum_degree

    return bool(minimum_degree(_conditions(conditions), degree=degree).possible)


@op("traj.poly_degree", conditions="any")
def _poly_degree(conditions):
    """The minimum degree of the conditions (§5.5: positions only 1, + velocities 3, + accelerations 5)."""
    from robocalc.core.boundary_conditions import minimum_degree

    return int(minimum_degree(_conditions(conditions)).degree)


@op("traj.peak", family="str", q0="scalar", qf="scalar", tf="scalar", derivative="int", t0="scalar?",
    v0="scalar?", vf="scalar?", a0="scalar?", af="scalar?")
def _peak(family, q0, qf, tf, derivative, t0=0.0, v0=0.0, vf=0.0, a0=0.0, af=0.0):
    """max |q⁽ᵏ⁾| of a cubic or quintic (Trajectory.extremes)."""
    from robocalc.core import joint_polynomials as J

    if family == "cubic":
        tr = J.cubic(q0, qf, tf, t0, v0, vf)
    elif family == "quintic":
        tr = J.quintic(q0, qf, tf, t0, v0, vf, a0, af)
    else:
        raise InputError(f"family is cubic or quintic, not {family!r}")
    return float(abs(tr.extremes(int(derivative))[0][1]))


@op("traj.cubic_min_duration", q0="scalar", qf="scalar", acc_max="scalar")
def _cubic_min_duration(q0, qf, acc_max):
    """t_f > √(6|Δ|/q̈max): the rest-to-rest cubic's bound (exercise 5.6)."""
    from robocalc.core import joint_polynomials as J

    return float(J.cubic_min_duration(q0, qf, acc_max))


def _conditions(raw) -> list:
    """Conditions as ``[[order, t, value], …]`` (``[1, 0, 0]`` is q̇(0) = 0), each entry a TOML
    number or calculator text read by the safe parser."""
    from robocalc.checker.values import scalar
    from robocalc.core.boundary_conditions import Condition

    if not isinstance(raw, (list, tuple)) or not raw:
        raise InputError("conditions are a list of [order, t, value]")
    out = []
    for c in raw:
        if not isinstance(c, (list, tuple)) or len(c) != 3:
            raise InputError("a condition is [order, t, value]")
        out.append(Condition(int(scalar(c[0])), _fr(scalar(c[1])), _fr(scalar(c[2]))))
    return out
