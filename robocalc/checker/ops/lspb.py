"""Operations of §5.4–5.5.5: LSPB (example 5.6, exercise 5.9) and synchronised joint motion (the
unnumbered example of §5.4), each a call of :mod:`robocalc.core.lspb` / :mod:`robocalc.core.joint_sync`.

Joint values are unit-free (degrees as the book writes them): the ``scalar`` type reads them as
numbers, never as angles. Segment formulas are keys of the ``symbolic`` kind in global time t,
with exact fractions.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()

_SEGMENTS = ("left", "linear", "right")
_ORDERS = {"q": "q", "dq": "dq", "ddq": "ddq"}


def _exact(x: Any) -> Any:
    """A float datum as the Fraction it was typed as (10.0 → 10, 0.5 → 1/2)."""
    return Fraction(repr(float(x))) if x is not None else None


def _trajectory(qi, qf, tf, omega=None, tb=None, acc=None):
    from robocalc.core.lspb import lspb

    return lspb(_exact(qi), _exact(qf), _exact(tf), omega=_exact(omega), tb=_exact(tb), acc=_exact(acc),
                exact=True)


def _poly(coeffs, var: str = "t") -> str:
    """Ascending exact coefficients as calculator text, highest power first: ``5*t^2 + 10``,
    ``-5*t^2 + 60*t - 120``, ``(49/24)*t^2``."""
    terms = []
    for i in range(len(coeffs) - 1, -1, -1):
        c = Fraction(coeffs[i])
        if c == 0:
            continue
        m = abs(c)
        mag = str(m.numerator) if m.denominator == 1 else f"({m.numerator}/{m.denominator})"
        power = "" if i == 0 else var + (f"^{i}" if i > 1 else "")
        body = mag if not power else (power if m == 1 else f"{mag}*{power}")
        terms.append(("-" if c < 0 else "+", body))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return out + "".join(f" {sign} {body}" for sign, body in terms[1:])


@op("lspb.value", qi="scalar", qf="scalar", tf="scalar", which="str", omega="scalar?", tb="scalar?",
    acc="scalar?")
def _value(qi, qf, tf, which, omega=None, tb=None, acc=None):
    """t_b (5.114), ω, the blend acceleration a = ω/t_b (5.74), q_A = q(t_b) or q_B = q(t_f − t_b)."""
    if which not in ("tb", "omega", "acc", "qA", "qB"):
        raise InputError(f"which is tb, omega, acc, qA or qB, not {which!r}")
    return float(_trajectory(qi, qf, tf, omega, tb, acc).meta[which])


@op("lspb.segment", qi="scalar", qf="scalar", tf="scalar", segment="str", order="str", omega="scalar?",
    tb="scalar?", acc="scalar?")
def _segment(qi, qf, tf, segment, order, omega=None, tb=None, acc=None):
    """q, q̇ or q̈ of the left blend, the linear segment or the right blend in global t (5.75)–(5.77),
    (5.113), (5.105) with the signs of (5.106)–(5.107) corrected: a symbolic key."""
    from robocalc.core.lspb import book_forms

    if segment not in _SEGMENTS or order not in _ORDERS:
        raise InputError(f"segment is one of {_SEGMENTS} and order one of q, dq, ddq")
    forms = {f["segment"]: f for f in book_forms(_trajectory(qi, qf, tf, omega, tb, acc))}
    return _poly(forms[segment][order])


@op("lspb.per_delta", tf="scalar", tb="scalar", which="str")
def _per_delta(tf, tb, which):
    """ω or a of an LSPB with t_b given (exercise 5.9) as a formula in Δ = θ_f − θ_0 (symbol d): both
    are linear in Δ (ω = Δ/(t_f − t_b), a = Δ/(t_b(t_f − t_b))), so the core's value at Δ = 1 is the
    coefficient."""
    if which not in ("omega", "acc"):
        raise InputError(f"which is omega or acc, not {which!r}")
    return _poly([0, _trajectory(0, 1, tf, tb=tb).meta[which]], "d")


@op("lspb.tb_valid", tf="scalar", tb="scalar")
def _tb_valid(tf, tb):
    """Whether a blend time t_b is valid for any Δ ≠ 0: 0 < t_b ≤ t_f/2 (§5.5.5, line 5205)."""
    return bool(0 < tb <= tf / 2)


def _sync(q0, qf, vmax):
    from robocalc.core.joint_sync import synchronise

    return synchronise([_exact(v) for v in q0], [_exact(v) for v in qf], _exact(vmax), exact=True)


@op("sync.durations", q0="vector", qf="vector", vmax="scalar")
def _durations(q0, qf, vmax):
    """Unnormalised motion (§5.4): joint i at the limit arrives after |Δq_i|/v_max."""
    return np.array([float(t) for t in _sync(q0, qf, vmax).durations])


@op("sync.T", q0="vector", qf="vector", vmax="scalar")
def _T(q0, qf, vmax):
    """Normalised motion (§5.4): T = max_i |Δq_i|/v_max."""
    return float(_sync(q0, qf, vmax).T)


@op("sync.speeds", q0="vector", qf="vector", vmax="scalar")
def _speeds(q0, qf, vmax):
    """Normalised motion (§5.4): v_i = |Δq_i|/T."""
    return np.array([abs(float(v)) for v in _sync(q0, qf, vmax).speeds])
