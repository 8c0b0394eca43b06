"""Lagrangian dynamics from energies (§4.2–4.3, §4.5: route A).

From K(q, q̇) and P(q) (sympy expressions in the coordinates q, their rates q̇ and parameters):
the equations of motion τ_i = d/dt ∂L/∂q̇_i − ∂L/∂q_i (4.3), L = K − P (4.4), d/dt by the chain
rule over q and q̇; the standard form τ = M(q)q̈ + V(q, q̇) + G(q) (4.67/4.134) with M the Hessian
of K in q̇ (4.89/4.129), G = ∂P/∂q (4.133), V = Ṁq̇ − ½∂(q̇ᵀMq̇)/∂q (4.132); C by Christoffel
symbols (4.155) with the matrices C_k of (4.154); the book's D-terms (4.62)–(4.66). sympy is
imported inside the functions; the expressions arrive built from robocalc's own parser.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from robocalc.core.notes import Note, note

#: Coriolis split conventions of the D-terms (4.62): the coefficient of q̇_j q̇_k (j ≠ k)
SPLITS = ("paul", "book")


def rate_names(name: str) -> tuple[str, str]:
    """The parser's names of q̇ and q̈ for a coordinate: theta1 -> thetad1, thetadd1; x -> dx, ddx."""
    m = re.fullmatch(r"theta(\d+)", name)
    if m:
        return f"thetad{m.group(1)}", f"thetadd{m.group(1)}"
    return f"d{name}", f"dd{name}"


def coordinate_symbols(names: list[str]):
    """(q, q̇, q̈) sympy symbols for the coordinate names (the parser's plain symbols)."""
    import sympy

    q = [sympy.Symbol(n) for n in names]
    dq = [sympy.Symbol(rate_names(n)[0]) for n in names]
    ddq = [sympy.Symbol(rate_names(n)[1]) for n in names]
    return q, dq, ddq


def simplify(e):
    """An entry as the book writes it: expanded, sin² → 1 − cos², angle sums collapsed (C12).

    The two trigonometric passes run only where they can act (a sin², a product of two
    trigonometric factors): derivatives of K keep cos(θ1 + θ2) whole, so most entries need none."""
    import sympy
    from sympy.simplify.fu import TR5, TR10i

    e = sympy.expand(e)
    if not e.has(sympy.sin, sympy.cos):
        return e
    if any(p.base.func is sympy.sin and p.exp.is_Integer and p.exp >= 2 for p in e.atoms(sympy.Pow)):
        e = sympy.expand(TR5(e))
    if not any(sum(1 for f in sympy.Mul.make_args(t) if f.func in (sympy.sin, sympy.cos)
                   or (f.is_Pow and f.base.func in (sympy.sin, sympy.cos))) >= 2
               for t in sympy.Add.make_args(e)):
        return e
    out = TR10i(e)
    return out if sympy.count_ops(out) <= sympy.count_ops(e) else e


def _collect(e, ddq, dq):
    """τ_i collected on q̈_j and on the products q̇_j q̇_k, as (4.46)/(4.50)."""
    import sympy

    terms = list(ddq) + [a * b for i, a in enumerate(dq) for b in dq[i:]]
    return sympy.collect(sympy.expand(e), terms, evaluate=True, exact=False)


def time_derivative(f, q, dq, ddq):
    """d/dt f(q, q̇) = Σ ∂f/∂q_j q̇_j + ∂f/∂q̇_j q̈_j (the chain rule of (4.3))."""
    import sympy

    return sympy.Add(*[sympy.diff(f, a) * b for a, b in zip(q, dq)],
                     *[sympy.diff(f, a) * b for a, b in zip(dq, ddq)])


@dataclass
class Model:
    """Everything route A derives, sympy objects; ``notes`` are Notes."""

    q: list
    dq: list
    ddq: list
    K: Any
    P: Any
    L: Any
    dL_ddq: list
    ddt: list
    dL_dq: list
    tau: list
    M: Any
    V: Any
    G: Any
    C: Any
    Ck: list
    quadratic: bool
    notes: list[Note] = field(default_factory=list)


def christoffel(M, q) -> list:
    """c_ijk = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k) (4.155), as c[i][j][k]."""
    import sympy

    n = len(q)
    dM = [M.diff(x) for x in q]
    return [[[simplify(sympy.Rational(1, 2) * (dM[i][k, j] + dM[j][k, i] - dM[k][i, j]))
              for k in range(n)] for j in range(n)] for i in range(n)]


def coriolis(M, q, dq):
    """(C, [C_k]): C_kj = Σ_i c_ijk q̇_i, (C_k)_ij = c_ijk, so (C q̇)_k = q̇ᵀ C_k q̇ (4.154)."""
    import sympy

    n = len(q)
    c = christoffel(M, q)
    Ck = [sympy.Matrix(n, n, lambda i, j: c[i][j][k]) for k in range(n)]
    # −hS2(θ̇1 + θ̇2) as example 4.10 prints it, not −hS2θ̇1 − hS2θ̇2
    C = sympy.Matrix(n, n, lambda k, j: sympy.factor_terms(
        simplify(sympy.Add(*[c[i][j][k] * dq[i] for i in range(n)]))))
    return C, Ck


def lagrange(K, P, names: list[str]) -> Model:
    """Route A for coordinates ``names`` (the parser's canonical names): (4.3)–(4.6), (4.67),
    (4.89), (4.132)–(4.133), (4.154)–(4.155)."""
    import sympy

    q, dq, ddq = coordinate_symbols(names)
    L = K - P
    dL_ddq = [simplify(sympy.diff(L, v)) for v in dq]
    ddt = [simplify(time_derivative(f, q, dq, ddq)) for f in dL_ddq]
    dL_dq = [simplify(sympy.diff(L, x)) for x in q]
    tau = [_collect(simplify(a - b), ddq, dq) for a, b in zip(ddt, dL_dq)]
    n = len(q)
    M = sympy.Matrix(n, n, lambda i, j: simplify(sympy.diff(K, dq[i], dq[j])))
    G = sympy.Matrix([simplify(sympy.diff(P, x)) for x in q])
    notes = []
    qd = sympy.Matrix(dq)
    quadratic = simplify(K - (qd.T * M * qd)[0, 0] / 2) == 0
    if not quadratic:
        notes.append(note("lagrange.not_quadratic"))
    if any(e.has(*dq, *ddq) for e in M) or any(e.has(*dq, *ddq) for e in G):
        notes.append(note("lagrange.rates_in_M"))
    # V = Ṁq̇ − ½∂(q̇ᵀMq̇)/∂q (4.132); for a K that is no quadratic form, what is left of τ
    Mdot = M.applyfunc(lambda e: time_derivative(e, q, dq, ddq))
    if quadratic:
        half = [sympy.diff((qd.T * M * qd)[0, 0], x) / 2 for x in q]
        V = sympy.Matrix([simplify((Mdot * qd)[i] - half[i]) for i in range(n)])
    else:
        qdd = sympy.Matrix(ddq)
        V = sympy.Matrix([simplify(tau[i] - (M * qdd)[i] - G[i]) for i in range(n)])
    C, Ck = coriolis(M, q, dq)
    return Model(q, dq, ddq, simplify(K), simplify(P), simplify(L), dL_ddq, ddt, dL_dq, tau, M, V, G,
                 C, Ck, quadratic, notes)


def residual_zero(e) -> bool:
    """e ≡ 0 (expanded with sin² → 1 − cos², then trigsimp where that is not enough)."""
    import sympy

    s = simplify(e)
    if s == 0:
        return True
    return sympy.trigsimp(s) == 0


def d_terms(model: Model, split: str = "paul") -> dict:
    """The book's D-terms (4.62)–(4.66): D_ij = M_ij, D_ijk from V_i = Σ D_ijk q̇_j q̇_k, D_i = G_i.

    ``split``: the coefficient of q̇_j q̇_k (j ≠ k) as D_ijk = D_ikj = ½·coefficient (``paul``,
    the book's (4.51) and (4.126)) or wholly in D_ijk with j < k, D_ikj = 0 (``book``, as (4.61))."""
    import sympy

    if split not in SPLITS:
        from robocalc.errors import InputError

        raise InputError(note("lagrange.split", given=split, known=", ".join(SPLITS)))
    n = len(model.q)
    dq = model.dq
    D3 = {}
    for i in range(n):
        poly = sympy.expand(model.V[i])
        for j in range(n):
            for k in range(j, n):
                mono = dq[j] ** 2 if j == k else dq[j] * dq[k]
                coef = simplify(poly.coeff(mono) if j != k else poly.coeff(dq[j], 2))
                if j == k:
                    D3[(i, j, j)] = coef
                elif split == "paul":
                    D3[(i, j, k)] = D3[(i, k, j)] = simplify(coef / 2)
                else:
                    D3[(i, j, k)], D3[(i, k, j)] = coef, sympy.Integer(0)
    return {"D2": model.M, "D3": D3, "D1": model.G}


# ---------------------------------------------------------------- numbers

def to_numpy(e, env: dict):
    """A sympy expression evaluated with numpy at ``env`` ({name: array}); only the functions the
    models use (no lambdify: the tree is walked)."""
    import numpy as np
    import sympy

    def ev(x):
        if x.is_Symbol:
            return env[x.name]
        if x.is_Number or x is sympy.pi or x is sympy.E:
            return float(x)
        if x.is_Add:
            out = 0.0
            for a in x.args:
                out = out + ev(a)
            return out
        if x.is_Mul:
            out = 1.0
            for a in x.args:
                out = out * ev(a)
            return out
        if x.is_Pow:
            return np.power(ev(x.args[0]), ev(x.args[1]))
        fn = {sympy.sin: np.sin, sympy.cos: np.cos, sympy.tan: np.tan, sympy.exp: np.exp,
              sympy.Abs: np.abs, sympy.sqrt: np.sqrt}.get(x.func)
        if fn is None and x.func is sympy.log:
            fn = np.log
        if fn is None:
            raise ValueError(f"cannot evaluate {x.func}")
        return fn(ev(x.args[0]))

    return ev(e)


def matrix_numpy(M, env: dict, size: int):
    """(size, m, n) array of a sympy matrix at ``size`` points."""
    import numpy as np

    m, n = M.shape
    out = np.empty((size, m, n))
    for i in range(m):
        for j in range(n):
            out[:, i, j] = np.broadcast_to(np.asarray(to_numpy(M[i, j], env), dtype=float), (size,))
    return out


# ---------------------------------------------------------------- the book's notation

_DOT, _DDOT = "\u0307", "\u0308"


def display_names(names: list[str]) -> dict[str, str]:
    """{parser name: book name} of the coordinates and their rates: theta1 -> θ1, thetad1 -> θ̇1,
    thetadd1 -> θ̈1, x -> x, dx -> ẋ, ddx -> ẍ (a combining dot on the letter)."""
    from robocalc.core.mapping import display_name

    out = {}
    for n in names:
        d = display_name(n)
        first, rest = d[0], d[1:]
        v, a = rate_names(n)
        out[n], out[v], out[a] = d, first + _DOT + rest, first + _DDOT + rest
    return out


class Notation:
    """Text of model expressions in the book's notation (C1, S12, θ̇1; robocalc.core.symbolic's
    printer), and in the parser's syntax (theta1, thetad1) for machines and the checker."""

    def __init__(self, names: list[str], precision: int = 4, exact: bool = False):
        import sympy

        from robocalc.core.symbolic import _printer_class

        self.names = list(names)
        self.shown = display_names(self.names)
        self.exact = exact
        index = {}
        variables = set()
        for n, d in self.shown.items():
            sym = sympy.Symbol(d, real=True)
            variables.add(sym)
            m = re.fullmatch(r"θ(\d)", d)
            if m:
                index[sym] = int(m.group(1))
        self.printer = _printer_class()(index, variables, precision, exact)

    def _sub(self, e) -> dict:
        import sympy

        from robocalc.core.mapping import display_name

        out = {}
        for s in e.free_symbols:
            d = self.shown.get(s.name, display_name(s.name))
            out[s] = sympy.Symbol(d, real=True)
        return out

    def text(self, e) -> str:
        """One expression as the book writes it."""
        import sympy

        from robocalc.core.mapping import book_text

        e = sympy.Integer(e) if isinstance(e, int) else e
        return book_text(e.xreplace(self._sub(e)), self.printer, self.exact)

    def equation(self, tau, ddq) -> str:
        """τ_i as the book prints (4.46): [coefficient]·q̈_j terms first, then the rest."""
        import sympy

        d = sympy.collect(sympy.expand(tau), list(ddq), evaluate=False)
        parts = []
        for a in ddq:
            c = d.get(a)
            if c is None or c == 0:
                continue
            c = simplify(c)
            ct = self.text(c)
            at = self.text(a)
            if c == 1:
                parts.append(at)
            elif c == -1:
                parts.append("-" + at)
            elif c.is_Add or "/" in ct:
                parts.append(f"({ct}){at}")
            else:
                parts.append(f"{ct}{at}")
        rest = simplify(sympy.Add(*[v * k for k, v in d.items() if k not in ddq]))
        if rest != 0:
            parts.append(self.text(rest))
        out = ""
        for i, p in enumerate(parts or ["0"]):
            if i == 0:
                out = p
            elif p.startswith("-"):
                out += " - " + p[1:]
            else:
                out += " + " + p
        return out

    @staticmethod
    def plain(e) -> str:
        """One expression in the calculator's syntax (the parser's names: theta1, thetad1)."""
        return str(e)


__all__ = ["rate_names", "coordinate_symbols", "simplify", "time_derivative", "Model", "christoffel",
           "coriolis", "lagrange", "residual_zero", "d_terms", "to_numpy", "matrix_numpy", "SPLITS", "display_names",
           "Notation"]
