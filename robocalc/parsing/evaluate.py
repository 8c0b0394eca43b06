"""Numeric evaluation (numpy, vectorised), exact/symbolic construction (sympy, lazily), symbols."""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from robocalc.core.notes import note
from robocalc.errors import InputError, LimitError, at
from robocalc.parsing.limits import LIMITS
from robocalc.parsing.nodes import Add, Call, Const, Mul, Neg, Node, Num, Pow, Sym, Unit


class DomainError(InputError):
    """A value outside a function's domain (sqrt(-1), log(0), 1/0); names the column."""

    def __init__(self, message, line: int = 1, column: int | None = None):
        self.reason = str(message)
        self.line = line
        self.column = column
        super().__init__(at(message, line, column))


def _too_large(line: int, col: int) -> LimitError:
    err = LimitError(at(note("limit.too_large"), line, col))
    err.column = col
    return err


_NP = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos,
    "atan": np.arctan, "atan2": np.arctan2, "sqrt": np.sqrt, "exp": np.exp, "log": np.log,
    "abs": np.abs, "sign": np.sign, "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh,
    "cot": lambda x: np.cos(x) / np.sin(x), "sec": lambda x: 1.0 / np.cos(x),
    "csc": lambda x: 1.0 / np.sin(x),
    "sind": lambda x: np.sin(np.radians(x)), "cosd": lambda x: np.cos(np.radians(x)),
    "tand": lambda x: np.tan(np.radians(x)), "asind": lambda x: np.degrees(np.arcsin(x)),
    "acosd": lambda x: np.degrees(np.arccos(x)), "atand": lambda x: np.degrees(np.arctan(x)),
    "atan2d": lambda y, x: np.degrees(np.arctan2(y, x)),
}
_OVERFLOWING = {"exp", "sinh", "cosh"}
_DOMAIN_NOTE = {   # function -> what its domain error says
    "sqrt": note("domain.sqrt"), "log": note("domain.log"),
    "asin": note("domain.asin"), "acos": note("domain.acos"),
    "asind": note("domain.asin"), "acosd": note("domain.acos"),
}


def evaluate(node: Node, env: Mapping[str, Any] | None = None, *, strict: bool = True):
    """Value of ``node`` with symbols from ``env`` ({canonical name: float | array}).

    Vectorised over numpy arrays in ``env``. ``strict``: raise on a domain error or overflow
    (DomainError / LimitError naming the column) instead of returning NaN/inf.
    """
    env = {} if env is None else env
    with np.errstate(all="ignore"):
        try:
            v = _ev(node, env, strict)
        except RecursionError:
            raise LimitError(note("limit.expression_depth")) from None
    if isinstance(v, np.ndarray) and v.ndim == 0:
        return float(v)
    if isinstance(v, np.generic):
        return float(v)
    return v


def _bad(x) -> bool:
    return not bool(np.all(np.isfinite(x)))


def _ev(node: Node, env, strict: bool):
    t = type(node)
    if t is Num:
        return np.float64(node.value)
    if t is Const:
        return np.float64(math.pi if node.name == "pi" else math.e)
    if t is Sym:
        try:
            v = env[node.name]
        except KeyError:
            raise InputError(note("eval.no_value", name=node.name)) from None
        return np.asarray(v, dtype=float) if not isinstance(v, (float, int)) else np.float64(v)
    if t is Neg:
        return -_ev(node.operand, env, strict)
    if t is Add:
        acc = None
        for s, term in zip(node.signs, node.terms):
            v = _ev(term, env, strict)
            acc = (v if s > 0 else -v) if acc is None else (acc + v if s > 0 else acc - v)
        if strict and _bad(acc):
            raise _too_large(node.line, node.col)
        return acc
    if t is Mul:
        acc = None
        for op, f, (ln, col) in zip(node.ops, node.factors, node.locs):
            v = _ev(f, env, strict)
            if acc is None:
                acc = v
                continue
            if op == "*":
                acc = acc * v
                if strict and _bad(acc):
                    raise _too_large(ln, col)
            else:
                if strict and bool(np.any(v == 0)):
                    raise DomainError(note("domain.division_by_zero"), ln, col)
                acc = acc / v
                if strict and _bad(acc):
                    raise _too_large(ln, col)
        return acc
    if t is Pow:
        b = _ev(node.base, env, strict)
        e = _ev(node.exp, env, strict)
        r = np.power(b, e)
        if strict and _bad(r):
            if bool(np.any((b == 0) & (e < 0))):
                raise DomainError(note("domain.zero_negative_power"), node.line, node.col)
            if bool(np.any(np.isnan(r))):
                raise DomainError(note("domain.math", what=note("domain.fractional_power")),
                                  node.line, node.col)
            raise _too_large(node.line, node.col)
        return r
    if t is Call:
        args = [_ev(a, env, strict) for a in node.args]
        r = _NP[node.name](*args)
        if strict and _bad(r):
            if node.name in _OVERFLOWING:
                raise _too_large(node.line, node.col)
            what = _DOMAIN_NOTE.get(node.name) or note("domain.undefined", name=node.name)
            raise DomainError(note("domain.math", what=what), node.line, node.col)
        return r
    if t is Unit:
        v = _ev(node.operand, env, strict)
        return v * (math.pi / 180.0) if node.unit == "deg" else v
    raise TypeError(f"not an expression node: {node!r}")  # pragma: no cover


# ---------------------------------------------------------------- symbols and units

def _walk(node: Node):
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        t = type(n)
        if t is Neg or t is Unit:
            stack.append(n.operand)
        elif t is Add:
            stack.extend(n.terms)
        elif t is Mul:
            stack.extend(n.factors)
        elif t is Pow:
            stack.extend((n.base, n.exp))
        elif t is Call:
            stack.extend(n.args)


def free_symbols(node: Node) -> set[str]:
    """Canonical names of the symbols in ``node`` (``c12`` gives theta1, theta2)."""
    return {n.name for n in _walk(node) if type(n) is Sym}


def has_unit(node: Node) -> bool:
    return any(type(n) is Unit for n in _walk(node))


_INVERSE_TRIG = {"asin", "acos", "atan", "atan2"}


def rad_dim(node: Node) -> float:
    """Power of "radian" carried by ``node``: pi/6 -> 1, asin(x) -> 1, asin(x)*180/pi -> 0."""
    t = type(node)
    if t is Const:
        return 1.0 if node.name == "pi" else 0.0
    if t is Call:
        return 1.0 if node.name in _INVERSE_TRIG else 0.0
    if t is Neg:
        return rad_dim(node.operand)
    if t is Add:
        dims = [rad_dim(x) for x in node.terms]
        return max(dims, key=abs)
    if t is Mul:
        return sum(rad_dim(f) if op == "*" else -rad_dim(f) for op, f in zip(node.ops, node.factors))
    if t is Pow:
        d = rad_dim(node.base)
        if d == 0:
            return 0.0
        try:
            return d * float(evaluate(node.exp))
        except InputError:
            return d
    return 0.0


# ---------------------------------------------------------------- sympy

def exact_number(text: str):
    """The exact rational value of a decimal literal ("0.5" -> 1/2), built from its digits."""
    import sympy

    mant, _, exp = text.lower().partition("e")
    whole, _, frac = mant.partition(".")
    digits = (whole + frac).lstrip("0") or "0"
    e = (int(exp) if exp else 0) - len(frac)
    if e >= 0:
        return sympy.Integer(int(digits) * 10 ** e)
    return sympy.Rational(int(digits), 10 ** (-e))


def _bits(x) -> int:
    if getattr(x, "is_Rational", False):
        return int(x.p).bit_length() + int(x.q).bit_length()
    return 0


def to_sympy(node: Node):
    """A sympy expression built from the AST (Symbol(canonical name) for symbols)."""
    import sympy

    funcs = {
        "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "asin": sympy.asin,
        "acos": sympy.acos, "atan": sympy.atan, "atan2": sympy.atan2, "sqrt": sympy.sqrt,
        "exp": sympy.exp, "log": sympy.log, "abs": sympy.Abs, "sign": sympy.sign,
        "sinh": sympy.sinh, "cosh": sympy.cosh, "tanh": sympy.tanh, "cot": sympy.cot,
        "sec": sympy.sec, "csc": sympy.csc,
        "sind": lambda x: sympy.sin(x * sympy.pi / 180), "cosd": lambda x: sympy.cos(x * sympy.pi / 180),
        "tand": lambda x: sympy.tan(x * sympy.pi / 180), "asind": lambda x: sympy.asin(x) * 180 / sympy.pi,
        "acosd": lambda x: sympy.acos(x) * 180 / sympy.pi, "atand": lambda x: sympy.atan(x) * 180 / sympy.pi,
        "atan2d": lambda y, x: sympy.atan2(y, x) * 180 / sympy.pi,
    }

    def big(line, col):
        return _too_large(line, col)

    def go(n: Node):
        t = type(n)
        if t is Num:
            return exact_number(n.text)
        if t is Const:
            return sympy.pi if n.name == "pi" else sympy.E
        if t is Sym:
            return sympy.Symbol(n.name)
        if t is Neg:
            return -go(n.operand)
        if t is Add:
            return sympy.Add(*[go(x) if s > 0 else -go(x) for s, x in zip(n.signs, n.terms)])
        if t is Mul:
            parts = []
            total = 0
            for op, f, (ln, col) in zip(n.ops, n.factors, n.locs):
                v = go(f)
                if op == "/":
                    if v.is_zero:
                        raise DomainError(note("domain.division_by_zero"), ln, col)
                    v = 1 / v
                total += _bits(v)
                if total > LIMITS.max_exact_bits:
                    raise big(ln, col)
                parts.append(v)
            return sympy.Mul(*parts)
        if t is Pow:
            b, e = go(n.base), go(n.exp)
            if e.is_Number:
                if abs(e) > LIMITS.max_exponent:
                    raise LimitError(at(note("limit.exponent", n=LIMITS.max_exponent), n.line, n.col))
                if b.is_Number and _bits(b) * abs(float(e)) > LIMITS.max_exact_bits:
                    raise big(n.line, n.col)
            if b.is_zero and e.is_negative:
                raise DomainError(note("domain.zero_negative_power"), n.line, n.col)
            return sympy.Pow(b, e)
        if t is Call:
            return funcs[n.name](*[go(a) for a in n.args])
        if t is Unit:
            v = go(n.operand)
            return v * sympy.pi / 180 if n.unit == "deg" else v
        raise TypeError(f"not an expression node: {n!r}")  # pragma: no cover

    try:
        return go(node)
    except RecursionError:
        raise LimitError(note("limit.expression_depth")) from None


def check_exact(value, line: int = 1, col: int = 1):
    """``value`` if it is a finite real sympy number (no zoo, nan, oo, I), else DomainError."""
    import sympy

    if value.has(sympy.zoo, sympy.nan, sympy.oo, sympy.I) or value.is_extended_real is False:
        raise DomainError(note("domain.math", what=note("domain.not_finite_real")), line, col)
    return value
