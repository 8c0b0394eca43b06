"""Operations of §3.2 and §3.7: the Jacobian of a mapping (3.1)–(3.7), the base-frame Jacobian of a
robot (3.77), (3.97), E_R of an angle sequence (3.35)–(3.39), and D = J·D_q (3.25) / v = J·q̇ (3.27)
(Examples 3.1–3.4, 3.11–3.14, exercise 3.6). Every value comes from the core; the operations only
read the arguments, pick rows and multiply."""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.checker.values import Computed, angle, scalar
from robocalc.errors import InputError

OPERATIONS, op = table()


def _functions(f: Any) -> list[str]:
    """The functions: a list of strings, or one string separated by ';' (as `jacobian --of`)."""
    if isinstance(f, Computed):
        f = f.value
    if isinstance(f, str):
        f = f.split(";")
    if not isinstance(f, (list, tuple)):
        raise InputError(f"the functions are a list of expressions, got {f!r}")
    out = [str(x).strip() for x in f if str(x).strip()]
    if not out:
        raise InputError("no functions to differentiate")
    return out


def _mapping(f, wrt):
    """(J, angle variable names): J = ∂f/∂q (3.4) with the parser's names (theta1, beta)."""
    return _mapping_cached(tuple(_functions(f)), tuple(str(w).strip() for w in wrt))


@lru_cache(maxsize=64)
def _mapping_cached(functions: tuple[str, ...], wrt: tuple[str, ...]):
    # the same mapping serves a part's key and its typical mistakes: differentiate it once
    import sympy

    from robocalc import parsing
    from robocalc.core import mapping
    from robocalc.parsing.shorthand import canonical

    exprs = [parsing.to_sympy(parsing.parse_expression(t, shorthand=True)) for t in functions]
    by_name = {s.name: s for e in exprs for s in e.free_symbols}
    qs = []
    for name in wrt:
        c = canonical(name)
        if not isinstance(c, str):
            raise InputError(f"not a variable name: {name!r}")
        qs.append(by_name.get(c, sympy.Symbol(c)))
    J = mapping.jacobian_of_mapping(exprs, qs)
    return J, frozenset(s.name for s in mapping.angle_variables(exprs))


def _at(J, at: dict, angles: set[str]) -> np.ndarray:
    """J at values: a variable inside sin/cos is an angle (a bare number is degrees), others as given."""
    from robocalc.core import mapping
    from robocalc.parsing.shorthand import canonical

    syms = {s.name: s for s in J.free_symbols}
    values = {}
    for name, v in at.items():
        c = canonical(str(name).strip())
        if c in syms:
            values[syms[c]] = angle(v) if c in angles else scalar(v)
    return mapping.evaluate_matrix(J, values)


def _text(M, transpose: bool = False) -> list[list[str]]:
    from robocalc.core.symbolic import sympy_matrix_text

    return sympy_matrix_text(M.T if transpose else M)


@op("jacobian.of_mapping", f="any", wrt="strings", at="any?", transpose="bool?", inverse="bool?")
def _of_mapping(f, wrt, at=None, transpose=False, inverse=False):
    """J = [∂f_i/∂q_j] (3.4)–(3.6) of functions in calculator syntax, as text rows (theta1, l1);
    with ``at`` ({name = value}) in numbers. ``inverse``: J⁻¹ (square J, exercise 3.6 (b));
    ``transpose``: Jᵀ (a typical mistake's value)."""
    import sympy

    J, angles = _mapping(f, wrt)
    if inverse and J.shape[0] != J.shape[1]:
        raise InputError("only a square Jacobian has an inverse")
    if at is not None:
        if isinstance(at, Computed):
            at = at.value
        N = _at(J, dict(at), angles)
        if inverse:
            N = np.linalg.inv(N)
        return N.T if transpose else N
    if inverse:
        # adj(J)/det J with det J simplified (l1·l2·sin θ2 for the 2R arm): a full simplify of
        # the inverse takes seconds, past the checker's time bound
        det = sympy.factor(sympy.trigsimp(sympy.expand(J.det())))
        J = J.adjugate().applyfunc(lambda e: e / det)
    return _text(J, transpose)


def _rows(names) -> list[int]:
    from robocalc.core.jacobian import row_indices

    return row_indices(names) if names else list(range(6))


@op("jacobian.robot", robot="robot", q="raw", frame="str?", rows="strings?")
def _robot(robot, q, frame="base", rows=None):
    """J of a robot at q (bare angles degrees): "base" (§3.7, (3.77), (3.97)), "tool" (Paul's ᵀⁿJ,
    §3.8) or "spatial"; ``rows`` by name (dx dy dz δx δy δz), as (3.134) deletes rows."""
    from robocalc.checker.ops.robots import joint_values
    from robocalc.core.jacobian import jacobian_in

    _, J = jacobian_in(robot, joint_values(robot, q), frame)
    return J[_rows(rows)]


@op("jacobian.robot_symbolic", robot="robot", params="any?", rows="strings?", transpose="bool?")
def _robot_symbolic(robot, params=None, rows=None, transpose=False):
    """The symbolic J0 (§3.7): J_v = ∂p/∂q (3.77), J_ω = ρ_i z_{i-1} (3.97), rows by name; text rows
    with the parser's names (theta1, l1). ``params`` fixes some lengths."""
    from robocalc.checker.ops.robots import _canonical_symbols
    from robocalc.core.symbolic_jacobian import symbolic_jacobian

    J = symbolic_jacobian(robot, params={k: scalar(v) for k, v in (params or {}).items()})
    J = J.extract(_rows(rows), list(range(robot.n)))
    return _canonical_symbols(J.T if transpose else J)


@op("jacobian.rates", seq="str", axes="str?", what="str?", transpose="bool?")
def _rates(seq, axes="moving", what="E_R", transpose=False):
    """E_R (3.39 for ZXZ) with the angle rates = E_R·ω, or B with ω = B·rates (its inverse), in the
    angles phi, theta, psi."""
    from robocalc.core.analytic_jacobian import rate_matrix_symbolic

    if what not in ("E_R", "B"):
        raise InputError(f"'what' is E_R or B, not {what!r}")
    B, E = rate_matrix_symbolic(seq, axes, ("phi", "theta", "psi"))
    return _text(E if what == "E_R" else B, transpose)


@op("jacobian.rates_singular", seq="str", axes="str?")
def _rates_singular(seq, axes="moving"):
    """The middle angles in [0°, 360°) where E_R does not exist (sin θ = 0 for proper Euler
    sequences, cos θ = 0 for Tait-Bryan; §3.2): the candidates where the core's measure vanishes."""
    from robocalc.core.analytic_jacobian import RATE_SINGULAR_TOL, singularity_measure

    out = []
    for k in range(4):
        a2 = k * math.pi / 2
        if abs(singularity_measure([0.0, a2, 0.0], seq, axes)) < RATE_SINGULAR_TOL:
            out.append(a2)
    return out


@op("jacobian.times", J="matrix", q="vector")
def _times(J, q):
    """D = J·D_q (3.25) or [v; ω] = J·q̇ (3.27): the product (rates in rad/s and m/s)."""
    J, q = np.asarray(J, float), np.asarray(q, float)
    if J.shape[1] != q.size:
        raise InputError(f"J has {J.shape[1]} columns, the joint vector {q.size} entries")
    return J @ q


@op("jacobian.swap_blocks", v="any")
def _swap_blocks(v):
    """[δ; d] for [d; δ]: the two 3-row blocks of a 6-vector (or 6-row J) swapped, as modern_robotics
    orders them (a typical mistake's value)."""
    a = np.asarray(v.value if isinstance(v, Computed) else v, dtype=float)
    if a.shape[0] != 6:
        raise InputError("swapping the blocks needs 6 rows")
    return np.concatenate([a[3:], a[:3]])
