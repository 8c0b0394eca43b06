"""Operations of §4.4 (dynamics from D-H, Uicker–Paul): U_ij, U_ijk (examples 4.5, 4.6) and the
D-terms, M, G and τ of a robot with inertial data (example 4.7), each a call of
robocalc.core.dynamics; keys are calculator text with the parser's canonical names (θ1 → theta1,
q̇1 → thetad1, q̈1 → thetadd1)."""

from __future__ import annotations

import re
from typing import Any

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()


def _canonical(expr, robot, rename: dict | None = None) -> str:
    """Calculator text: joint symbols and their rates by canonical names (θ1 → theta1, dθ1 →
    thetad1, ddθ1 → thetadd1), ``rename`` applied (``{l1 = "l", l2 = "l"}``: example 4.7 has one
    length)."""
    import sympy

    from robocalc.parsing.shorthand import canonical

    names = {}
    for jn in robot.joint_names:
        c = canonical(jn)
        c = c if isinstance(c, str) else jn
        m = re.match(r"^(.*?)(\d+)$", c)
        head, idx = (m.group(1), m.group(2)) if m else (c, "")
        names[jn], names["d" + jn], names["dd" + jn] = c, f"{head}d{idx}", f"{head}dd{idx}"
    subs = {}
    for s in expr.free_symbols:
        if rename and s.name in rename:
            subs[s] = sympy.Symbol(str(rename[s.name]), real=True)
        elif s.name in names and names[s.name] != s.name:
            subs[s] = sympy.Symbol(names[s.name], real=True)
    return str(sympy.expand(expr.xreplace(subs)))


def _matrix(M, robot, rename=None) -> list[list[str]]:
    return [[_canonical(M[i, k], robot, rename) for k in range(M.shape[1])] for i in range(M.shape[0])]


def _index(robot, k: Any, what: str) -> int:
    i = int(k)
    if not 1 <= i <= robot.n:
        raise InputError(f"{what} must be 1..{robot.n}, got {k!r}")
    return i


@op("dynamics.u", robot="robot", i="int", j="int", k="int?", q_j="str?")
def _u(robot, i, j, k=None, q_j=None):
    """U_ij = ∂⁰T_i/∂q_j (4.102) or U_ijk (4.103) as a 4×4 symbolic matrix (the zero matrix where
    the zero rules hold: j or k > i, or the earlier of j, k prismatic, example 4.6).
    ``q_j``: "rot" or "trans" forces joint j's Q (the mistake Q_rot for a prismatic joint)."""
    import sympy

    from robocalc.core.dynamics import Q_ROT, Q_TRANS
    from robocalc.core.symbolic import _A, _rows

    i, j = _index(robot, i, "i"), _index(robot, j, "j")
    ks = [] if k is None else [_index(robot, k, "k")]
    A = [_A(*row, "standard") for row in _rows(robot, None)]
    Q = {"R": sympy.Matrix(Q_ROT.astype(int)), "P": sympy.Matrix(Q_TRANS.astype(int))}
    if j > i or any(x > i for x in ks):
        return _matrix(sympy.zeros(4, 4), robot)
    types = list(robot.types)
    if q_j is not None:
        if q_j not in ("rot", "trans"):
            raise InputError(f"q_j must be rot or trans, got {q_j!r}")
        types[j - 1] = "R" if q_j == "rot" else "P"
    marks = sorted([j, *ks])
    T = sympy.eye(4)
    for m in range(1, i + 1):
        for x in marks:
            if x == m:
                T = T * Q[types[m - 1]]
        T = T * A[m - 1]
    from robocalc.core.dynamics import simplify

    return _matrix(T.applyfunc(simplify), robot)


def _model(robot, params):
    from robocalc.core.dynamics import symbolic_dynamics

    return symbolic_dynamics(robot, params=dict(params or {}))


@op("dynamics.d_terms", robot="robot", what="str", i="int?", rename="any?", params="any?", misprint="bool?")
def _d_terms(robot, what, i=None, rename=None, params=None, misprint=False):
    """Route B's terms (4.115)–(4.118): ``what`` = "D" ([D_ij], n×n), "D3" ([D_ijk] of row ``i``,
    n×n in j, k), "G" ([D_i], n×1), "M" (with the actuators). ``misprint``: "D3" by the printed
    (4.117), Tr(U_pj J_p U_piᵀ), the book's typo."""
    import sympy

    s = _model(robot, params)
    n = robot.n
    if what == "D":
        return _matrix(s.D, robot, rename)
    if what == "M":
        return _matrix(s.M, robot, rename)
    if what == "G":
        return _matrix(sympy.Matrix(s.Dg), robot, rename)
    if what == "D3":
        a = _index(robot, i, "i") - 1
        if misprint:
            # Σ_{p ≥ max(i, j, k)} Tr(U_pj J_p U_piᵀ): what (4.117) prints
            from robocalc.core.dynamics import simplify

            M = sympy.zeros(n, n)
            for j in range(n):
                for k in range(n):
                    tot = sympy.Integer(0)
                    for p in range(max(a, j, k), n):
                        tot += (s.U[(p + 1, j + 1)] * s.J[p] * s.U[(p + 1, a + 1)].T).trace()
                    M[j, k] = simplify(tot)
            return _matrix(M, robot, rename)
        return _matrix(sympy.Matrix(s.D3[a]), robot, rename)
    raise InputError(f"what must be D, D3, G or M, got {what!r}")


@op("dynamics.tau", robot="robot", i="int", rename="any?", params="any?", drop="str?")
def _tau(robot, i, rename=None, params=None, drop=None):
    """τ_i by (4.115) in q, q̇, q̈ (canonical names theta1, thetad1, thetadd1). ``drop``: leave out
    "V" (the Coriolis and centrifugal terms) or "G" (gravity) — the typical mistakes."""
    import sympy

    s = _model(robot, params)
    a = _index(robot, i, "i") - 1
    e = s.tau[a]
    if drop == "V":
        e = e - s.V[a]
    elif drop == "G":
        e = e - s.G[a]
    elif drop is not None:
        raise InputError(f"drop must be V or G, got {drop!r}")
    return _canonical(sympy.expand(e), robot, rename)
