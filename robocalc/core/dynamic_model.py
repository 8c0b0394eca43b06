"""Properties of M(q) and C(q, q̇) (§4.5.1–4.5.2) for a route-A model (robocalc.core.lagrange).

M = Mᵀ and M > 0 (eigenvalues and Cholesky at sampled q), the bounds μ₁I ≤ M ≤ μ₂I (4.135) as
the extremes of λ_min and λ_max over the joint range (example 4.8's element-wise extremes are not
bounds), Ṁ − 2C skew-symmetric (4.151) for the Christoffel C, q̇ᵀ(½Ṁ − C)q̇ = 0 (4.152),
C(q, 0) = 0 (4.150), V = C q̇, and k_c1 = n²·max|C_kij| (4.156) with the tight sup of
‖C q̇‖/‖q̇‖² beside it (example 4.10). sympy is imported inside the functions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocalc.core.lagrange import Model, matrix_numpy, residual_zero, simplify, time_derivative, to_numpy
from robocalc.core.notes import Note, note

#: parameter values drawn where the user gives none (a mass, a length: positive)
PARAM_RANGE = (0.2, 2.0)


def parameters(model: Model) -> list:
    """The symbols of the model that are neither coordinates nor their rates (m1, l1, g ...)."""
    own = set(model.q) | set(model.dq) | set(model.ddq)
    syms = set()
    for e in [model.K, model.P, *model.M, *model.G, *model.V]:
        syms |= e.free_symbols
    return sorted(syms - own, key=lambda s: s.name)


def _draw(model: Model, values: dict, size: int, seed: int, ranges: dict) -> dict:
    """{name: array}: the given values, seeded positive parameters, coordinates in their ranges."""
    rng = np.random.default_rng(seed)
    env = {}
    for s in parameters(model):
        env[s.name] = np.full(size, float(values[s.name])) if s.name in values else rng.uniform(*PARAM_RANGE, size)
    for s in model.q:
        lo, hi = ranges.get(s.name, (-math.pi, math.pi))
        env[s.name] = rng.uniform(lo, hi, size)
    for s in model.dq + model.ddq:
        env[s.name] = rng.uniform(-2, 2, size)
    return env


@dataclass
class Checks:
    """Each property: True/False (symbolic), plus the numeric PD evidence."""

    symmetric: bool
    positive_definite: bool
    min_eigenvalue: float
    cholesky: bool
    skew: bool
    energy: bool
    c_zero: bool
    v_equals_cqd: bool
    samples: int
    drawn: list[str]
    notes: list[Note] = field(default_factory=list)


def check(model: Model, *, values: dict | None = None, ranges: dict | None = None,
          samples: int = 200, seed: int = 0) -> Checks:
    """The properties of §4.5 (4.135), (4.150)–(4.152); M > 0 by eigenvalues and Cholesky at
    ``samples`` seeded points (parameters not in ``values`` drawn in :data:`PARAM_RANGE`)."""
    import sympy

    values = dict(values or {})
    ranges = {k: (float(a), float(b)) for k, (a, b) in (ranges or {}).items()}
    M, C, V = model.M, model.C, model.V
    n = len(model.q)
    qd = sympy.Matrix(model.dq)
    sym = all(residual_zero(M[i, j] - M[j, i]) for i in range(n) for j in range(i + 1, n))
    Mdot = M.applyfunc(lambda e: time_derivative(e, model.q, model.dq, model.ddq))
    N = Mdot - 2 * C
    skew = all(residual_zero(N[i, j] + N[j, i]) for i in range(n) for j in range(i, n))
    energy = residual_zero((qd.T * (Mdot / 2 - C) * qd)[0, 0])
    zero = {d: 0 for d in model.dq}
    c_zero = all(residual_zero(e.xreplace(zero)) for e in C)
    v_eq = all(residual_zero(V[i] - (C * qd)[i]) for i in range(n))
    env = _draw(model, values, samples, seed, ranges)
    A = matrix_numpy(M, env, samples)
    lam = np.linalg.eigvalsh(A)
    chol = True
    try:
        np.linalg.cholesky(A)
    except np.linalg.LinAlgError:
        chol = False
    drawn = [s.name for s in parameters(model) if s.name not in values]
    notes = []
    if drawn:
        notes.append(note("lagrange.pd_drawn", names=", ".join(drawn), lo=PARAM_RANGE[0], hi=PARAM_RANGE[1],
                          n=samples))
    return Checks(sym, bool(lam[:, 0].min() > 0) and chol, float(lam[:, 0].min()), chol, skew, energy,
                  c_zero, v_eq, samples, drawn, notes)


# ---------------------------------------------------------------- bounds μ₁ I ≤ M ≤ μ₂ I (4.135)

def _grid_extreme(f, qnames: list[str], ranges: dict, maximise: bool) -> tuple[float, dict]:
    """The extreme of f({q: array}) over the box of ``ranges``, by grids refined around the best."""
    k = len(qnames)
    per = {1: 721, 2: 181, 3: 41}.get(k, 15)
    box = {s: ranges[s] for s in qnames}
    best_v, best_q = None, None
    for _ in range(4):
        axes = [np.linspace(lo, hi, per) for lo, hi in (box[s] for s in qnames)]
        mesh = np.meshgrid(*axes, indexing="ij") if k else []
        env = {s: m.ravel() for s, m in zip(qnames, mesh)}
        v = f(env) if k else f({})
        v = np.atleast_1d(v)
        i = int(np.argmax(v) if maximise else np.argmin(v))
        if best_v is None or (v[i] > best_v if maximise else v[i] < best_v):
            best_v, best_q = float(v[i]), {s: float(env[s][i]) for s in qnames}
        if not k:
            break
        for s in qnames:
            lo, hi = ranges[s]
            step = (box[s][1] - box[s][0]) / (per - 1)
            box[s] = (max(lo, best_q[s] - step), min(hi, best_q[s] + step))
    return best_v, best_q


def _nice(x: float):
    """A joint value as an exact multiple of π/12 where it is one (q₂ = 0 of example 4.8)."""
    import sympy

    k = round(x / (math.pi / 12))
    if abs(x - k * math.pi / 12) < 1e-5:
        return sympy.pi * k / 12
    r = sympy.Rational(x).limit_denominator(1000)          # a length's range end: 0.5, 1.5
    return r if abs(float(r) - x) < 1e-6 else sympy.Float(x)


@dataclass
class Bounds:
    mu1: float | None            # with the given values (None: parameters left symbolic)
    mu2: float | None
    mu1_expr: Any                # closed form (2×2 M), or None
    mu2_expr: Any
    at_min: dict                 # {q name: value, radians} where λ_min is least
    at_max: dict
    trace: Any = None            # tr M and det M there (2×2)
    det: Any = None
    notes: list[Note] = field(default_factory=list)


def bounds(model: Model, *, values: dict | None = None, ranges: dict | None = None, seed: int = 0) -> Bounds:
    """μ₁ = min_q λ_min(M(q)), μ₂ = max_q λ_max(M(q)) over the joint ranges (4.135)–(4.137).

    The extremes are found on refined grids; with parameters left symbolic, at three seeded
    parameter sets, and where all three agree on the place, μ is λ of M there in closed form
    (2×2 M: (tr ∓ √(tr² − 4 det))/2; example 4.8: q₂ = 0, the stretched arm)."""
    import sympy

    values = dict(values or {})
    ranges = {k: (float(a), float(b)) for k, (a, b) in (ranges or {}).items()}
    M = model.M
    inM = [s.name for s in model.q if any(e.has(s) for e in M)]
    for s in inM:
        ranges.setdefault(s, (-math.pi, math.pi))
    params = [s.name for s in parameters(model) if any(e.has(s) for e in M)]
    missing = [p for p in params if p not in values]
    rng = np.random.default_rng(seed)
    sets = [dict(values)] if not missing else \
        [{**values, **{p: float(rng.uniform(*PARAM_RANGE)) for p in missing}} for _ in range(3)]
    found = []
    for pv in sets:
        def lam(env, pv=pv, which=0):
            size = len(next(iter(env.values()))) if env else 1
            full = {k: np.full(size, v) for k, v in pv.items()}
            full.update(env)
            A = matrix_numpy(M, full, size)
            return np.linalg.eigvalsh(A)[:, which]
        lo, qlo = _grid_extreme(lambda e: lam(e, which=0), inM, ranges, False)
        hi, qhi = _grid_extreme(lambda e: lam(e, which=-1), inM, ranges, True)
        found.append((lo, qlo, hi, qhi))
    notes = []
    mu1 = mu2 = None
    if not missing:
        mu1, mu2 = found[0][0], found[0][2]
    same = all(all(abs(f[1][s] - found[0][1][s]) < 1e-4 and abs(f[3][s] - found[0][3][s]) < 1e-4 for s in inM)
               for f in found)
    e1 = e2 = tr = det = None
    if same and M.is_diagonal():
        # a diagonal M (example 4.9): μ is the diagonal entry that is extreme at every parameter set
        def pick(at, col):
            Mq = M.xreplace({sympy.Symbol(s): _nice(v) for s, v in at.items()})
            for e in Mq.diagonal():
                if all(abs(float(e.xreplace({sympy.Symbol(k): v for k, v in pv.items()})) - f[col]) < 1e-9 * (1 + abs(f[col]))
                       for pv, f in zip(sets, found)):
                    return simplify(e)
            return None
        e1, e2 = pick(found[0][1], 0), pick(found[0][3], 2)
    elif same and M.shape[0] <= 2:
        def closed(at, sign):
            Mq = M.xreplace({sympy.Symbol(s): _nice(v) for s, v in at.items()}).applyfunc(simplify)
            if Mq.shape[0] == 1:
                return simplify(Mq[0, 0]), None, None
            tr = sympy.factor_terms(simplify(Mq.trace()))
            det = sympy.factor(simplify(Mq.det()))
            return tr / 2 + sign * sympy.sqrt(tr ** 2 - 4 * det) / 2, tr, det
        e1, tr, det = closed(found[0][1], -1)
        e2 = closed(found[0][3], 1)[0]
    elif not same:
        notes.append(note("lagrange.bounds_depend"))
    snap = {k2: {s: float(_nice(v)) for s, v in found[0][k2].items()} for k2 in (1, 3)}
    return Bounds(mu1, mu2, e1, e2, snap[1], snap[3], tr, det, notes)


def elementwise(model: Model, *, ranges: dict | None = None):
    """Example 4.8's method, which gives no bounds: M with each entry at its extreme over the
    range (cos q₂ at its ends), read off single entries. Returned only to name the mistake."""
    import sympy

    M = model.M
    ranges = {k: (float(a), float(b)) for k, (a, b) in (ranges or {}).items()}
    inM = [s for s in model.q if any(e.has(s) for e in M)]
    lo = M.xreplace({s: _nice(ranges.get(s.name, (-math.pi / 2, math.pi / 2))[1]) for s in inM})
    hi = M.xreplace({s: 0 for s in inM})
    return lo.applyfunc(simplify), hi.applyfunc(simplify), simplify(lo[-1, -1]), simplify(hi[0, 0])


# ---------------------------------------------------------------- k_c1 (4.153)–(4.156)

@dataclass
class Kc1:
    kc1: Any                 # n²·max|C_kij| (sympy) or a float with values
    tight: Any               # sup ‖C q̇‖/‖q̇‖² (a float, times ``factor`` when symbolic)
    factor: Any              # the parameter factor common to every C_kij (1 with values)
    max_entry: Any
    notes: list[Note] = field(default_factory=list)


def ck_from_c(C, dq) -> list:
    """C_k of (4.154) from any C(q, q̇): V = C q̇ and (C_k)_ij = ½∂²V_k/∂q̇_i∂q̇_j, the symmetric form the
    book builds in example 4.10 (for the Christoffel C, exactly c_ijk)."""
    import sympy

    V = C * sympy.Matrix(dq)
    return [sympy.Matrix(len(dq), len(dq), lambda i, j: simplify(sympy.diff(V[k], dq[i], dq[j]) / 2))
            for k in range(len(dq))], V


def kc1(model: Model, *, values: dict | None = None, ranges: dict | None = None, seed: int = 0) -> Kc1:
    """k_c1 = n²·max_{i,j,k,q}|C_kij(q)| (4.156), and the tight sup of ‖C(q,q̇)q̇‖/‖q̇‖² (example 4.10:
    4h against ≈ 1.6445h, h = m₂l₁l_c2). With parameters left symbolic, the C_kij must share one
    parameter factor (else give values)."""
    return kc1_of(model.Ck, model.V, model.q, model.dq, values=values, ranges=ranges, seed=seed,
                  params=[s.name for s in parameters(model)])


def kc1_of(Ck, Vin, qs, dq, *, values: dict | None = None, ranges: dict | None = None, seed: int = 0,
           params: list[str] | None = None) -> Kc1:
    """:func:`kc1` for given C_k and V = C q̇ (example 4.10 gives C, not K)."""
    import sympy

    values = dict(values or {})
    ranges = {k: (float(a), float(b)) for k, (a, b) in (ranges or {}).items()}
    n = len(qs)
    sub = {sympy.Symbol(k): sympy.Float(v) for k, v in values.items()}
    entries = [simplify(C_[i, j].xreplace(sub)) for C_ in Ck for i in range(n) for j in range(n)]
    entries = [e for e in entries if e != 0]
    notes = []
    if not entries:
        return Kc1(sympy.Integer(0), 0.0, sympy.Integer(1), sympy.Integer(0), notes)
    splits = [e.as_independent(*qs, as_Add=False) for e in entries]
    # one common parameter factor h: each entry = number · h · f(q)
    h = None
    parts = []
    for coeff, fq in splits:
        num, rest = coeff.as_coeff_Mul()
        if h is None:
            h = rest
        if sympy.simplify(rest - h) != 0:
            h = False
            break
        parts.append(num * fq)
    if h is False:
        from robocalc.errors import InputError

        raise InputError(note("lagrange.kc1_values",
                              names=", ".join(p for p in (params or []) if p not in values)))
    inC = sorted({s.name for e in parts for s in e.free_symbols} & {s.name for s in qs})
    for s in inC:
        ranges.setdefault(s, (-math.pi, math.pi))
    best = 0.0
    for f in parts:
        fn = (lambda env, f=f: np.abs(np.broadcast_to(np.asarray(to_numpy(f, env), dtype=float),
                                                      (len(next(iter(env.values()))) if env else 1,))))
        v, _ = _grid_extreme(fn, [s for s in inC if f.has(sympy.Symbol(s))], ranges, True)
        best = max(best, v)
    max_entry = _round(best) * h
    k = n ** 2 * max_entry
    # the tight constant: sup over q and unit q̇ of ‖V(q, q̇)‖ / h
    V = [simplify(Vin[i].xreplace(sub) / h) for i in range(n)]
    rng = np.random.default_rng(seed)
    if n == 1:
        dirs = np.ones((1, 1))
    elif n == 2:
        a = np.linspace(0, 2 * math.pi, 1441)
        dirs = np.stack([np.cos(a), np.sin(a)], axis=1)
    else:
        dirs = rng.normal(size=(20000, n))
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    per = {0: 1, 1: 181, 2: 41}.get(len(inC), 11)
    axes = [np.linspace(*ranges[s], per) for s in inC]
    mesh = [m.ravel() for m in np.meshgrid(*axes, indexing="ij")] if inC else []
    tight = 0.0
    for idx in range(len(mesh[0]) if mesh else 1):
        env = {s: mesh[k2][idx] for k2, s in enumerate(inC)}
        env.update({dq[i].name: dirs[:, i] for i in range(n)})
        vals = np.stack([np.broadcast_to(np.asarray(to_numpy(v, env), dtype=float), (len(dirs),)) for v in V])
        tight = max(tight, float(np.sqrt((vals ** 2).sum(axis=0)).max()))
    return Kc1(k, tight, h, max_entry, notes)


def _round(x: float):
    import sympy

    r = sympy.Rational(x).limit_denominator(1000)
    return r if abs(float(r) - x) < 1e-9 else sympy.Float(x, 8)


__all__ = ["parameters", "Checks", "check", "Bounds", "bounds", "elementwise", "Kc1", "kc1", "kc1_of", "ck_from_c", "PARAM_RANGE"]
