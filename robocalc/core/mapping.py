"""The Jacobian of a mapping x = f(q) (§3.2, (3.1)–(3.7)): J = [∂f_i/∂q_j], dx = J·dq, ẋ = J·q̇.

The functions arrive as sympy expressions built node by node from robocalc's own parser (never
sympify); here they are differentiated, evaluated at given values, and printed in the book's
notation (C1 = cos θ1, S12 = sin(θ1 + θ2), Cα). sympy is imported inside the functions.
"""

from __future__ import annotations

import re

import numpy as np

from robocalc.core.notes import note

#: canonical parser names shown as the book writes them
_DISPLAY = {"alpha": "α", "beta": "β", "gamma": "γ", "phi": "φ", "psi": "ψ", "theta": "θ"}
_THETA = re.compile(r"^theta(\d+)$")


def display_name(name: str) -> str:
    """theta1 -> θ1, alpha -> α, alpha2 -> α2 (the parser's canonical names in the book's letters)."""
    m = _THETA.match(name)
    if m:
        return "θ" + m.group(1)
    m = re.match(r"^(alpha|beta|gamma|phi|psi|theta)(\d*)$", name)
    if m:
        return _DISPLAY[m.group(1)] + m.group(2)
    return name


def book_symbols(exprs) -> dict:
    """{parser symbol: display symbol} for every free symbol of ``exprs`` (θ1, α, l1; real)."""
    import sympy

    out = {}
    for e in exprs:
        for s in e.free_symbols:
            out[s] = sympy.Symbol(display_name(s.name), real=True)
    return out


def jacobian_of_mapping(exprs, variables):
    """J = [∂f_i/∂q_j] (3.4)–(3.6) as a sympy Matrix (m functions × n variables), simplified."""
    import sympy

    F = sympy.Matrix(list(exprs))
    J = F.jacobian(list(variables))
    return J.applyfunc(lambda e: sympy.simplify(e) if e.has(sympy.sin, sympy.cos) else sympy.expand(e))


def angle_variables(exprs) -> set:
    """The symbols that stand inside a trigonometric function (read in degrees at the user's side)."""
    from sympy.functions.elementary.trigonometric import TrigonometricFunction

    out = set()
    for e in exprs:
        for f in e.atoms(TrigonometricFunction):
            out |= f.free_symbols
    return out


def evaluate_matrix(M, values: dict) -> np.ndarray:
    """A sympy matrix at ``values`` ({symbol: number}, angles in radians) as floats; a symbol
    without a value is an InputError naming it."""
    import sympy

    from robocalc.errors import InputError

    missing = sorted({s.name for s in M.free_symbols} - {s.name for s in values})
    if missing:
        raise InputError(note("jacobian.missing_values", names=", ".join(display_name(n) for n in missing)))
    sub = {s: sympy.Float(float(v), 30) for s, v in values.items()}
    N = M.xreplace(sub).evalf(20)
    out = np.empty(N.shape, dtype=float)
    for i in range(N.shape[0]):
        for k in range(N.shape[1]):
            x = N[i, k]
            if not x.is_real or not x.is_finite:
                from robocalc.errors import InvalidValueError

                raise InvalidValueError(note("jacobian.not_finite", row=i + 1, col=k + 1))
            out[i, k] = float(x)
    return out


def book_printer(symbols, precision: int = 4, exact: bool = False):
    """The book's printer for a mapping: joint angles θN (the index N) give C1, S12."""
    from robocalc.core.symbolic import _printer_class

    index = {}
    for s in symbols:
        m = re.match(r"^θ(\d)$", s.name)
        if m:
            index[s] = int(m.group(1))
    return _printer_class()(index, set(index), precision, exact)


def book_text(expr, printer, exact: bool = False) -> str:
    import sympy

    e = expr
    if not exact:
        e = e.evalf(15)
        e = e.xreplace({f: sympy.Integer(int(f)) for f in e.atoms(sympy.Float) if float(f).is_integer()})
    if e.is_Mul or e.is_Pow:
        # a quotient as the book writes it, −SφCθ/Sθ (3.39), not a product with 1/Sθ
        num, den = sympy.fraction(e)
        if den != 1:
            a, b = printer.doprint(num), printer.doprint(den)
            if num.is_Add:
                a = f"({a})"
            if den.is_Add or (den.is_Mul and len(den.args) > 1 and not den.is_number):
                b = f"({b})"
            return f"{a}/{b}"
    return printer.doprint(e)


__all__ = ["jacobian_of_mapping", "angle_variables", "evaluate_matrix", "book_symbols", "display_name",
           "book_printer", "book_text"]
