"""What every topic module of :mod:`robocalc.checker.ops` shares: the :class:`Operation` record,
:func:`table` (a module's ``OPERATIONS`` and its ``@op`` decorator) and the argument types that
are plain values (read by :mod:`robocalc.checker.values`, i.e. by :mod:`robocalc.parsing`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from robocalc.checker.values import _unwrap
from robocalc.checker.values import angle, angles, matrix, scalar, unknown_matrix, vector


@dataclass(frozen=True)
class Operation:
    name: str
    func: Callable[..., Any]
    params: dict[str, str]          # name -> type ("?" suffix = optional)
    solutions: bool = False         # returns branches: takes branch/component
    doc: str = ""


def table() -> tuple[dict[str, Operation], Callable[..., Callable]]:
    """A topic module's table of operations and the decorator that fills it:
    ``OPERATIONS, op = table()``, then ``@op("transform.trans", d="vector")`` on each function.
    Argument types are checked when :mod:`robocalc.checker.ops` joins the tables."""
    ops: dict[str, Operation] = {}

    def op(name: str, *, solutions: bool = False, **params: str):
        """Register ``func`` as operation ``name`` with typed parameters."""
        def deco(func):
            if name in ops:
                raise ValueError(f"operation {name!r} registered twice")
            ops[name] = Operation(name, func, dict(params), solutions, (func.__doc__ or "").strip())
            return func
        return deco
    return ops, op


#: argument type -> parser for the plain values; topic modules add their own (``ARG_TYPES``)
ARG_TYPES: dict[str, Callable[[Any], Any]] = {
    "scalar": scalar, "angle": angle, "angles": angles, "vector": vector, "matrix": matrix,
    "matrices": _unwrap(lambda v: [matrix(m) for m in v]), "unknown_matrix": unknown_matrix,
    "str": _unwrap(str), "bool": _unwrap(bool), "any": _unwrap(lambda v: v), "raw": lambda v: v,
    "int": _unwrap(lambda v: int(scalar(v))), "strings": _unwrap(lambda v: [str(x) for x in v]),
}


def canonical_names(expr):
    """A sympy expression or matrix with the parser's canonical symbol names (θ5 -> theta5,
    L2 -> l2), so that a key reads back through the checker's parser."""
    import sympy

    from robocalc.parsing.shorthand import canonical

    subs = {s: sympy.Symbol(c, real=True) for s in expr.free_symbols
            if isinstance(c := canonical(s.name), str) and c != s.name}
    return expr.xreplace(subs)
