"""Operations of §4.2–4.5 (route A): τ_i, M(q), G(q) from K and P or from a description of the
links, μ₁/μ₂ (4.135), M from given equations (example 4.9), C_k and k_c1 from a given C (example
4.10); each a call of robocalc.core.lagrange / dynamic_model / energy. Expressions are read by
robocalc's own parser; results are calculator text in the parser's names (theta1, thetad1)."""

from __future__ import annotations

from functools import lru_cache

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()

#: named mistakes an operation can build from the right model (the bank's alternatives)
MISTAKES = ("no_coriolis", "gravity_sign")


def _expr(text):
    from robocalc.parsing import parse_expression, to_sympy

    return to_sympy(parse_expression(str(text), shorthand=True))


def _names(q: str | None) -> list[str] | None:
    from robocalc.parsing.shorthand import canonical

    if q is None:
        return None
    out = []
    for n in str(q).replace(";", ",").split(","):
        if n.strip():
            c = canonical(n.strip())
            if not isinstance(c, str):
                raise InputError(f"{n!r} is not a coordinate name")
            out.append(c)
    return out


@lru_cache(maxsize=64)
def _model(K, P, q, links, gravity, rotor):
    import sympy

    from robocalc.core import lagrange as lg

    Kx = _expr(K) if K else sympy.Integer(0)
    Px = _expr(P) if P else sympy.Integer(0)
    names = _names(q)
    if links:
        from robocalc.core.energy import energies, read_links
        from robocalc.parsing import parse_angle
        from robocalc.parsing.shorthand import canonical

        ls = read_links(links, names, expr=_expr, angle=lambda v: parse_angle(v, exact=True), name=canonical)
        Kl, Pl = energies(ls, gravity=gravity or "-y", rotor=rotor or "book")
        Kx, Px = Kx + Kl, Px + Pl
        names = [ln.q for ln in ls]
    if not names:
        raise InputError("give q (the coordinates) or links")
    return lg.lagrange(Kx, Px, names)


def _pick(model, index):
    n = len(model.q)
    if index is None:
        return None
    if not 1 <= int(index) <= n:
        raise InputError(f"index {index} is not in 1..{n}")
    return int(index) - 1


def _tau(model, mistake):
    import sympy

    if mistake is None:
        return list(model.tau)
    if mistake not in MISTAKES:
        raise InputError(f"unknown mistake {mistake!r}: one of {', '.join(MISTAKES)}")
    qdd = sympy.Matrix(model.ddq)
    Mq = model.M * qdd
    if mistake == "no_coriolis":
        return [Mq[i] + model.G[i] for i in range(len(model.q))]
    return [Mq[i] + model.V[i] - model.G[i] for i in range(len(model.q))]


_MODEL_ARGS = dict(K="str?", P="str?", q="str?", links="str?", gravity="str?", rotor="str?")


@op("lagrange.tau", index="int", mistake="str?", **_MODEL_ARGS)
def _tau_op(index, mistake=None, K=None, P=None, q=None, links=None, gravity=None, rotor=None):
    """τ_index = d/dt ∂L/∂q̇ − ∂L/∂q (4.3); ``mistake``: no_coriolis (Mq̈ + G) or gravity_sign (Mq̈ + V − G)."""
    from robocalc.core.lagrange import simplify

    m = _model(K, P, q, links, gravity, rotor)
    return str(simplify(_tau(m, mistake)[_pick(m, index)]))


@op("lagrange.M", **_MODEL_ARGS)
def _M(K=None, P=None, q=None, links=None, gravity=None, rotor=None):
    """M(q), the Hessian of K in q̇ (4.89)."""
    m = _model(K, P, q, links, gravity, rotor)
    return [[str(m.M[i, j]) for j in range(m.M.shape[1])] for i in range(m.M.shape[0])]


@op("lagrange.G", **_MODEL_ARGS)
def _G(K=None, P=None, q=None, links=None, gravity=None, rotor=None):
    """G(q) = ∂P/∂q (4.133), a column."""
    m = _model(K, P, q, links, gravity, rotor)
    return [[str(e)] for e in m.G]


def _ranges(rng):
    """``"q2=-90:90"`` -> {theta2: (lo, hi)} in radians (degrees in the text, as the CLI)."""
    import math

    out = {}
    for part in (rng or "").split(","):
        if "=" in part:
            name, val = part.split("=", 1)
            lo, hi = val.split(":", 1)
            out[_names(name)[0]] = (math.radians(float(lo)), math.radians(float(hi)))
    return out


@lru_cache(maxsize=32)
def _from_tau(tau, q):
    """A model with the M of given equations τ (M = ∂τ/∂q̈, example 4.9), K = ½q̇ᵀMq̇, P from G."""
    import sympy

    from robocalc.core import lagrange as lg

    names = _names(q)
    qs, dq, ddq = lg.coordinate_symbols(names)
    taus = [_expr(x) for x in tau]
    M = sympy.Matrix([[sympy.diff(e, a) for a in ddq] for e in taus])
    qd = sympy.Matrix(dq)
    K = (qd.T * M * qd)[0, 0] / 2
    G = [e.xreplace({**{a: 0 for a in ddq}, **{v: 0 for v in dq}}) for e in taus]
    P = sympy.Add(*[sympy.integrate(G[i], qs[i]) for i in range(len(qs))])
    return lg.lagrange(K, P, names)


@op("lagrange.M_of_tau", tau="strings", q="str")
def _M_of_tau(tau, q):
    """M = ∂τ/∂q̈ of given equations of motion (example 4.9)."""
    m = _from_tau(tuple(tau), q)
    return [[str(m.M[i, j]) for j in range(m.M.shape[1])] for i in range(m.M.shape[0])]


@op("lagrange.mu", which="int", range="str?", tau="strings?", **_MODEL_ARGS)
def _mu(which, range=None, tau=None, K=None, P=None, q=None, links=None, gravity=None, rotor=None):
    """μ₁ (which = 1) or μ₂ (which = 2) of μ₁I ≤ M ≤ μ₂I (4.135): λ extremes over the range, closed form."""
    from robocalc.core import dynamic_model as dm

    m = _from_tau(tuple(tau), q) if tau else _model(K, P, q, links, gravity, rotor)
    b = dm.bounds(m, ranges=_ranges(range))
    e = b.mu1_expr if int(which) == 1 else b.mu2_expr
    if e is None:
        raise InputError("no closed form for these bounds")
    return str(e)


@op("lagrange.mu_elementwise", which="int", range="str?", **_MODEL_ARGS)
def _mu_elementwise(which, range=None, K=None, P=None, q=None, links=None, gravity=None, rotor=None):
    """Example 4.8's printed method (no bound): M22 at the range's end, M11 at cos = 1 (a named mistake)."""
    from robocalc.core import dynamic_model as dm

    m = _model(K, P, q, links, gravity, rotor)
    lo, hi, mu1, mu2 = dm.elementwise(m, ranges=_ranges(range))
    return str(mu1 if int(which) == 1 else mu2)


def _given_C(C, q):
    import sympy

    from robocalc.core import lagrange as lg

    names = _names(q)
    rows = C if isinstance(C, (list, tuple)) else None
    if rows is None:
        raise InputError("C must be a matrix of expressions (rows of strings)")
    Cm = sympy.Matrix([[_expr(x) for x in r] for r in rows])
    qs, dq, _ = lg.coordinate_symbols(names)
    return Cm, qs, dq


@op("lagrange.Ck", C="any", q="str", k="int")
def _Ck(C, q, k):
    """C_k of (4.154) from a given C: (C_k)_ij = ½∂²(Cq̇)_k/∂q̇_i∂q̇_j (example 4.10)."""
    from robocalc.core.dynamic_model import ck_from_c

    Cm, qs, dq = _given_C(C, q)
    Ck, _ = ck_from_c(Cm, dq)
    M = Ck[int(k) - 1]
    return [[str(M[i, j]) for j in range(M.shape[1])] for i in range(M.shape[0])]


@op("lagrange.kc1", C="any", q="str", tight="bool?")
def _kc1(C, q, tight=False):
    """k_c1 = n²·max|C_kij| (4.156) of a given C; ``tight``: the numeric sup of ‖Cq̇‖/‖q̇‖² over the
    common parameter factor (example 4.10: ≈ 1.6445)."""
    from robocalc.core.dynamic_model import ck_from_c, kc1_of

    Cm, qs, dq = _given_C(C, q)
    Ck, V = ck_from_c(Cm, dq)
    k = kc1_of(Ck, V, qs, dq)
    return float(k.tight) if tight else str(k.kc1)
