"""The safe input parser: tokens -> AST -> numbers (numpy) or sympy objects built node by node.

Nothing is ever passed to eval/exec/sympify/parse_expr. Importing this package costs numpy only;
sympy is imported inside the exact/symbolic functions.

Grammar: numbers (``2``, ``.5``, ``1e-3``), ``+ - * / ^ **`` (``^`` right-associative, ``-2^2``
= -4), ``− × · ÷`` as their ASCII forms, ``√x``, parentheses, whitelisted functions
(:data:`FUNCTIONS`, aliases ``tg ctg ln arcsin arctg ...``), ``pi π e``, units ``deg ° rad``
(a unit that ends an entry applies to all of it: ``1/2 rad``; in angles ``180^0`` = 180°).
Lists: ``1,2,3`` ``[1 2 3]`` ``(5, 7, 4)`` ``[1 0; 0 1]`` ``[[1,0],[0,1]]``, rows on lines;
inside a list ``[1 -2]`` is two entries and ``[1 - 2]`` one (MATLAB's rule). ``2x`` is an error.
Bounds: :data:`LIMITS`.
"""

from __future__ import annotations

from robocalc.parsing.evaluate import DomainError, evaluate, free_symbols, to_sympy
from robocalc.parsing.expr import CONSTANTS, FUNCTION_ALIASES, FUNCTIONS, UNITS
from robocalc.parsing.limits import LIMITS, Limits
from robocalc.parsing.nodes import (Add, Call, Const, ListVal, Mul, Neg, Node, Num, Pow, Sym,
                                    Unit)
from robocalc.parsing.values import (parse_angle, parse_angles, parse_axis_angle, parse_matrix,
                                     parse_matrix_exact, parse_scalar, parse_vector, read_input,
                                     split_top_level)


def parse_expression(text: str, *, symbols=None, shorthand: bool = False) -> Node:
    """AST of a symbolic expression.

    ``symbols``: None (any name), a collection of canonical names (others are refused with a
    suggestion), or a callable ``raw name -> canonical name | None``. ``shorthand``: the book's
    notation (c12 = cos(θ1+θ2), q1/th1/θ1 = theta1, qd1 = thetad1, L1 = l1, α2 = alpha2).
    """
    from robocalc.parsing.expr import parse_node, symbol_resolver
    from robocalc.parsing.values import _text

    s = _text(text, LIMITS.max_expr)
    return parse_node(s, symbol_resolver(symbols, shorthand))


__all__ = [
    "parse_scalar", "parse_angle", "parse_angles", "parse_vector", "parse_matrix",
    "parse_matrix_exact", "parse_axis_angle", "read_input", "split_top_level", "parse_expression", "evaluate",
    "to_sympy", "free_symbols", "DomainError", "LIMITS", "Limits",
    "Node", "Num", "Const", "Sym", "Neg", "Add", "Mul", "Pow", "Call", "Unit", "ListVal",
    "FUNCTIONS", "FUNCTION_ALIASES", "CONSTANTS", "UNITS",
]
