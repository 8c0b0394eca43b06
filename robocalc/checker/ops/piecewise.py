"""Operations of chapter 5's multi-segment trajectories: the conditions of a piecewise answer
(the key of the ``piecewise`` kind: boundary values, via positions, continuity at the joins, the
degrees asked, a reference solution and the least maximum degree), and one leg of a chain of cubics
through via points (example 5.3, exercise 5.4) as a polynomial."""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()

_ORDERS = {"q": 0, "dq": 1, "ddq": 2, "dddq": 3}


def _value(text: Any) -> Any:
    """A number exactly (Fraction), else a sympy expression built from the safe parser's tree."""
    s = str(text).strip().replace("−", "-")
    try:
        return Fraction(s)
    except (ValueError, ZeroDivisionError):
        from robocalc import parsing

        return parsing.to_sympy(parsing.parse_expression(s))


def _text(x: Any) -> str:
    """A value in the calculator's syntax (read back by the safe parser)."""
    if isinstance(x, Fraction):
        return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"
    return str(x)


def _extra(cond: list[str] | None):
    import re

    from robocalc.core.piecewise import boundary

    out = []
    for c in cond or []:
        m = re.fullmatch(r"\s*(q|dq|ddq|dddq)(\d+)\((0|end)\)\s*=\s*(.+)", c)
        if not m:
            raise InputError(f"a condition is written like ddq2(0)=0, not {c!r}")
        out.append(boundary(int(m.group(2)) - 1, _ORDERS[m.group(1)], m.group(3) == "end", m.group(4).strip(),
                            "extra"))
    return out


@op("piecewise.conditions", durations="strings", start="strings?", end="strings?", vias="strings?",
    continuity="strings?", cond="strings?", reference="any?", degrees="any?", max_total="int?", t0="str?")
def _conditions(durations, start=None, end=None, vias=None, continuity=None, cond=None, reference=None,
                degrees=None, max_total=None, t0="0"):
    """The key of a ``piecewise`` part: the chain's conditions (core.piecewise.scheme_from: ``start``
    and ``end`` are q, q̇, q̈ … at the ends, ``vias`` known positions, ``continuity`` the orders
    continuous at the joins, ``cond`` extra rows like ddq2(0)=0), the degrees asked (``degrees``
    per segment at most, ``max_total`` coefficients at most), the ``reference`` split solved (its
    coefficients: what ``robocalc key`` writes) and the least maximum degree (two segments)."""
    from robocalc.core import piecewise as P

    orders = tuple(_ORDERS[o] for o in (continuity or ["q", "dq", "ddq"]))
    n = len(durations)

    def build(degs, conv):
        extra = [P.Condition(c.terms, conv(c.value), c.kind) for c in _extra(cond)]
        return P.scheme_from(degs, [conv(d) for d in durations], start=[conv(v) for v in start or []],
                             end=[conv(v) for v in end or []], vias=[conv(v) for v in vias or []],
                             continuity_orders=orders, extra=extra)

    ref = [int(d) for d in (reference or degrees or [3] * n)]
    scheme = build(ref, str)
    conds = [{"terms": [[t.seg, t.order, t.end, t.coef] for t in c.terms], "value": str(c.value), "name": c.name}
             for c in scheme.conditions]
    system = P.solve(build(ref, _value))
    if not system.unique:
        raise InputError(f"the reference split {ref} has no unique solution ({system.status})")
    key = {"segments": n, "durations": list(durations), "t0": str(t0), "conditions": conds,
           "reference": [[_text(x) for x in seg] for seg in system.coeffs],
           "degrees": [int(d) for d in degrees] if degrees else None, "max_total": max_total}
    if n == 2:
        res = P.min_degree_splits(lambda degs: build(degs, _value).conditions, [_value(d) for d in durations],
                                  max_degree=min(len(conds), 8))
        key["min_max_degree"] = res["min_max_degree"]
        key["least_max_degree"] = [list(s.degrees) for s in res["least_max_degree"]]
    return key


@op("via.leg", times="strings", values="strings", leg="int", order="int?", rule="str?")
def _leg(times, values, leg, order=0, rule="rest"):
    """Leg ``leg`` (from 1) of the chain of cubics through the points (core.via_points), its
    ``order``-th derivative as a polynomial in local time τ, highest power first (example 5.3)."""
    from robocalc.core.trajectory import derivative_coeffs
    from robocalc.core.via_points import via_cubics

    tr = via_cubics([Fraction(t) for t in times], [Fraction(v) for v in values], rule=rule, exact=True)
    if not 1 <= leg <= len(tr.segments):
        raise InputError(f"leg {leg} does not exist ({len(tr.segments)} legs)")
    c = derivative_coeffs(list(tr.segments[leg - 1].exact), order)
    return np.asarray([float(x) for x in reversed(c)], dtype=float)


@op("via.join", times="strings", values="strings", order="int", join="int?", rule="str?")
def _join(times, values, order, join=1, rule="rest"):
    """[left, right] of q⁽ᵒʳᵈᵉʳ⁾ at via point ``join`` (from 1): the end of one leg and the start of
    the next (example 5.3's acceleration jump −10.8 → 20)."""
    from robocalc.core.via_points import via_cubics

    tr = via_cubics([Fraction(t) for t in times], [Fraction(v) for v in values], rule=rule)
    if not 1 <= join < len(tr.segments):
        raise InputError(f"via point {join} does not exist ({len(tr.segments) - 1} via points)")
    a, b = tr.segments[join - 1], tr.segments[join]
    return np.asarray([float(a.value(a.t1, order)), float(b.value(b.t0, order))], dtype=float)
