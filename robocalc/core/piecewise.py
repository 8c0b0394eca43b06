"""Piecewise polynomial joint trajectories as ONE linear system M·c = b (§5.5.4, (5.30)–(5.51)).

A scheme is a list of segment degrees and durations (local times τ_j ∈ [0, τ_jf], the book's
convention), and a list of :class:`Condition` rows: boundary values, known via positions and
continuity of q, q̇, q̈ … at the joins. Every row is built with
:func:`robocalc.core.trajectory.derivative_row` (5.30); the unknowns are the segments' ascending
coefficients one after another (the book's C of (5.50)).

:func:`solve` reports the system as it is — square or not, its rank and the rank of [M | b],
consistent, unique — and the coefficients when the solution is unique. Data may be ints,
Fractions or floats (exact elimination over Fractions: a float is its exact binary value) or sympy
expressions (t1, q2 as symbols, example 5.5): sympy is imported only then.

Named schemes: :func:`scheme_4_2` (example 5.5, table 5.1), :func:`scheme_3_2_3` exactly as
(5.34)–(5.51) with row 7 corrected (τ₂f² for τ₁f²) and the via positions as outputs,
:func:`scheme_via` (4-3-4 and 3-5-3 with known via positions: not in the book) and
:func:`min_degree_splits` (the two-segment minimum-degree search of example 5.5 and exercise 5.10).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.core.trajectory import Segment, Trajectory, derivative_row
from robocalc.errors import InputError, InvalidValueError

ORDER_NAMES = ("q", "q̇", "q̈", "q⃛", "q⁽⁴⁾")
MAX_SEGMENTS = 12
MAX_DEGREE = 15


@dataclass(frozen=True)
class Term:
    """q_seg⁽ᵒʳᵈᵉʳ⁾ at the start (τ = 0) or the end (τ = τ_f) of a segment, times ``coef``."""

    seg: int
    order: int
    end: bool
    coef: int = 1


@dataclass(frozen=True)
class Condition:
    """One row: Σ coef·q_seg⁽ᵒʳᵈᵉʳ⁾(τ) = value. ``kind`` is boundary | via | continuity | extra."""

    terms: tuple[Term, ...]
    value: Any
    kind: str = "boundary"

    @property
    def name(self) -> str:
        """The condition in the book's notation (segments numbered from 1): ``q̇1(τ1f) = q̇2(0)``."""
        def one(t: Term) -> str:
            return f"{ORDER_NAMES[t.order]}{t.seg + 1}({'τ' + str(t.seg + 1) + 'f' if t.end else '0'})"
        if self.kind == "continuity" and len(self.terms) == 2:
            return f"{one(self.terms[0])} = {one(self.terms[1])}"
        return f"{one(self.terms[0])} = {self.value}"


def boundary(seg: int, order: int, end: bool, value: Any, kind: str = "boundary") -> Condition:
    return Condition((Term(seg, order, end),), value, kind)


def continuity(join: int, order: int) -> Condition:
    """q_j⁽ᵏ⁾(τ_jf) = q_{j+1}⁽ᵏ⁾(0): (5.38)–(5.44)."""
    return Condition((Term(join, order, True, 1), Term(join + 1, order, False, -1)), 0, "continuity")


@dataclass
class Scheme:
    degrees: list[int]
    durations: list[Any]
    conditions: list[Condition]
    name: str = ""
    t0: Any = 0
    notes: list = field(default_factory=list)


@dataclass
class System:
    """The assembled M·c = b and what it is: rank, consistent, unique; c when unique."""

    scheme: Scheme
    M: list[list[Any]]
    b: list[Any]
    rank: int
    rank_aug: int
    coeffs: list[list[Any]] | None        # per segment, ascending (exact: Fraction / sympy)
    free: int                              # dimension of the solution set (0 = unique)

    @property
    def n_equations(self) -> int:
        return len(self.M)

    @property
    def n_unknowns(self) -> int:
        return sum(d + 1 for d in self.scheme.degrees)

    @property
    def square(self) -> bool:
        return self.n_equations == self.n_unknowns

    @property
    def singular(self) -> bool:
        return self.square and self.rank < self.n_unknowns

    @property
    def consistent(self) -> bool:
        return self.rank == self.rank_aug

    @property
    def unique(self) -> bool:
        return self.consistent and self.rank == self.n_unknowns

    @property
    def status(self) -> str:
        """unique | not_unique | inconsistent."""
        if not self.consistent:
            return "inconsistent"
        return "unique" if self.unique else "not_unique"

    def status_note(self):
        f = dict(rows=self.n_equations, unknowns=self.n_unknowns, rank=self.rank, rank_aug=self.rank_aug,
                 free=self.free)
        if self.status == "inconsistent":
            return note("pw.inconsistent", **f)
        return note("pw.unique", **f) if self.unique else note("pw.not_unique", **f)

    def trajectory(self, exact: bool = False) -> Trajectory:
        """The solution as a chain of segments (numeric data only); raises if not unique."""
        if self.coeffs is None:
            raise InvalidValueError(self.status_note())
        segs = []
        t = self.scheme.t0
        for d, T, c in zip(self.scheme.degrees, self.scheme.durations, self.coeffs):
            if is_symbolic(T) or any(is_symbolic(x) for x in c):
                raise InputError(note("pw.symbolic_samples"))
            segs.append(Segment(float(t), float(t + T), np.asarray([float(x) for x in c], float),
                                tuple(c) if exact else None, meta={"degree": d}))
            t = t + T
        return Trajectory(segs, meta={"family": "piecewise", "scheme": self.scheme.name})


# ---------------------------------------------------------------- exact linear algebra

def is_symbolic(x: Any) -> bool:
    return not isinstance(x, (int, float, Fraction, np.integer, np.floating))


def _frac(x: Any) -> Fraction:
    return x if isinstance(x, Fraction) else Fraction(x) if isinstance(x, int) else Fraction(float(x))


def rref_rank(rows: list[list[Fraction]], ncols: int) -> tuple[list[list[Fraction]], list[int]]:
    """Reduced row echelon form over Fractions and its pivot columns."""
    A = [list(r) for r in rows]
    pivots: list[int] = []
    r = 0
    for c in range(ncols):
        p = next((i for i in range(r, len(A)) if A[i][c] != 0), None)
        if p is None:
            continue
        A[r], A[p] = A[p], A[r]
        piv = A[r][c]
        A[r] = [x / piv for x in A[r]]
        for i in range(len(A)):
            if i != r and A[i][c] != 0:
                f = A[i][c]
                A[i] = [x - f * y for x, y in zip(A[i], A[r])]
        pivots.append(c)
        r += 1
        if r == len(A):
            break
    return A, pivots


def _solve_exact(M: list[list[Fraction]], b: list[Fraction], n: int):
    """(rank, rank_aug, solution with free unknowns 0 or None)."""
    if not M:
        return 0, 0, [Fraction(0)] * n
    _, piv = rref_rank(M, n)
    aug, piv_aug = rref_rank([r + [v] for r, v in zip(M, b)], n + 1)
    rank, rank_aug = len(piv), len(piv_aug)
    if rank != rank_aug:
        return rank, rank_aug, None
    x = [Fraction(0)] * n
    for i, c in enumerate(piv_aug):
        x[c] = aug[i][n]
    return rank, rank_aug, x


# ---------------------------------------------------------------- assembling and solving

def assemble(scheme: Scheme) -> tuple[list[list[Any]], list[Any]]:
    """M and b: one row per condition, columns [a0 … a_d1, b0 … b_d2, …] (5.49)–(5.50)."""
    degs = scheme.degrees
    offs = np.cumsum([0] + [d + 1 for d in degs]).tolist()
    n = offs[-1]
    M, b = [], []
    for cond in scheme.conditions:
        row: list[Any] = [0] * n
        for t in cond.terms:
            if not 0 <= t.seg < len(degs):
                raise InputError(note("pw.bad_segment", seg=t.seg + 1, n=len(degs)))
            tau = scheme.durations[t.seg] if t.end else 0
            r = derivative_row(degs[t.seg], t.order, tau)
            for i, v in enumerate(r):
                row[offs[t.seg] + i] = row[offs[t.seg] + i] + t.coef * v
        M.append(row)
        b.append(cond.value)
    return M, b


def _check(scheme: Scheme) -> None:
    if not 1 <= len(scheme.degrees) <= MAX_SEGMENTS or len(scheme.durations) != len(scheme.degrees):
        raise InputError(note("pw.bad_shape", n=len(scheme.degrees), m=len(scheme.durations)))
    for d in scheme.degrees:
        if not 0 <= d <= MAX_DEGREE:
            raise InputError(note("pw.bad_degree", degree=d, max=MAX_DEGREE))
    for T in scheme.durations:
        if not is_symbolic(T) and not float(T) > 0:
            raise InvalidValueError(note("traj.zero_duration"))


def _symbols_of(items: Sequence[Any]) -> list:
    out: set = set()
    for x in items:
        if is_symbolic(x):
            out |= set(getattr(x, "free_symbols", set()))
    return sorted(out, key=str)


def generic_values(symbols: Sequence[Any], seed: int = 5) -> dict:
    """Seeded 'generic' positive rationals for symbols (durations must stay positive): a rank
    found at them is the rank for almost every value of the symbols."""
    rng = random.Random(seed)
    return {s: Fraction(rng.randint(7, 97), rng.randint(5, 23)) for s in symbols}


def solve(scheme: Scheme) -> System:
    """Assemble and solve; the rank and consistency are exact (generic values for symbols)."""
    _check(scheme)
    M, b = assemble(scheme)
    n = sum(d + 1 for d in scheme.degrees)
    syms = _symbols_of([x for r in M for x in r] + list(b))
    if not syms:
        Mf = [[_frac(x) for x in r] for r in M]
        bf = [_frac(x) for x in b]
        rank, rank_aug, x = _solve_exact(Mf, bf, n)
        unique = x is not None and rank == n
        coeffs = _split(x, scheme.degrees) if unique else None
        return System(scheme, M, b, rank, rank_aug, coeffs, n - rank if x is not None else 0)
    env = generic_values(syms)
    Mg = [[_subs(x, env) for x in r] for r in M]
    bg = [_subs(x, env) for x in b]
    rank, rank_aug, x = _solve_exact(Mg, bg, n)
    coeffs = None
    if x is not None and rank == n:
        import sympy

        A = sympy.Matrix(M)
        sol = A.LUsolve(sympy.Matrix(b)) if A.shape[0] == A.shape[1] else \
            (A.T * A).LUsolve(A.T * sympy.Matrix(b))
        coeffs = _split([sympy.factor(sympy.simplify(v)) for v in sol], scheme.degrees)
    return System(scheme, M, b, rank, rank_aug, coeffs, n - rank if x is not None else 0)


def _subs(x: Any, env: dict) -> Fraction:
    if not is_symbolic(x):
        return _frac(x)
    import sympy

    v = sympy.nsimplify(x).subs({k: sympy.Rational(f.numerator, f.denominator) for k, f in env.items()})
    v = sympy.Rational(v)
    return Fraction(int(v.p), int(v.q))


def _split(x: list[Any], degrees: Sequence[int]) -> list[list[Any]]:
    out, k = [], 0
    for d in degrees:
        out.append(list(x[k:k + d + 1]))
        k += d + 1
    return out


def residuals(scheme: Scheme, coeffs: Sequence[Sequence[Any]]) -> list[float]:
    """M·c − b for given per-segment coefficients (floats): how far each condition is missed."""
    out = []
    for cond in scheme.conditions:
        s = 0.0
        for t in cond.terms:
            tau = float(scheme.durations[t.seg]) if t.end else 0.0
            row = derivative_row(scheme.degrees[t.seg], t.order, tau)
            c = list(coeffs[t.seg]) + [0.0] * (len(row) - len(coeffs[t.seg]))
            s += t.coef * sum(float(r) * float(v) for r, v in zip(row, c))
        out.append(s - float(cond.value))
    return out


# ---------------------------------------------------------------- the named schemes

def scheme_from(degrees: Sequence[int], durations: Sequence[Any], start: Sequence[Any] = (),
                end: Sequence[Any] = (), vias: Sequence[Any] = (), continuity_orders: Sequence[int] = (0, 1, 2),
                extra: Sequence[Condition] = (), name: str = "", t0: Any = 0) -> Scheme:
    """A chain: ``start`` = q, q̇, q̈ … at τ1 = 0; ``end`` the same at the last τ_f; ``vias`` known
    positions at the joins (imposed at the end of one segment and the start of the next, so that
    position continuity is then implied); ``continuity_orders`` continuous at every join."""
    degrees = [int(d) for d in degrees]
    n = len(degrees)
    conds: list[Condition] = [boundary(0, k, False, v) for k, v in enumerate(start)]
    if vias and len(vias) != n - 1:
        raise InputError(note("pw.bad_vias", n=n - 1, got=len(vias)))
    for j in range(n - 1):
        if vias:
            conds.append(boundary(j, 0, True, vias[j], "via"))
            conds.append(boundary(j + 1, 0, False, vias[j], "via"))
        for k in continuity_orders:
            if k == 0 and vias:
                continue
            conds.append(continuity(j, k))
    conds += [boundary(n - 1, k, True, v) for k, v in enumerate(end)]
    conds += list(extra)
    return Scheme(degrees, list(durations), conds, name or "-".join(map(str, degrees)), t0)


def scheme_3_2_3(durations: Sequence[Any], q0: Any, dq0: Any, ddq0: Any, qf: Any, dqf: Any,
                 vias: Sequence[Any] = ()) -> Scheme:
    """(5.34)–(5.46) in the book's row order, (5.49) with row 7's τ₁f² corrected to τ₂f². As
    printed the via positions are NOT imposed (b has zeros, (5.48)): they are outputs. With
    ``vias`` the two known positions are added: 13 rows for 11 unknowns (ch5-review item 9)."""
    conds = [boundary(0, 0, False, q0), boundary(0, 1, False, dq0), boundary(0, 2, False, ddq0)]
    for j in (0, 1):
        conds += [continuity(j, 0), continuity(j, 1), continuity(j, 2)]
    conds += [boundary(2, 0, True, qf), boundary(2, 1, True, dqf)]
    if vias:
        if len(vias) != 2:
            raise InputError(note("pw.bad_vias", n=2, got=len(vias)))
        conds += [boundary(0, 0, True, vias[0], "via"), boundary(1, 0, True, vias[1], "via")]
    notes = [note("pw.row7")] + ([note("pw.known_vias_323")] if vias else [note("pw.vias_outputs")])
    return Scheme([3, 2, 3], list(durations), conds, "3-2-3", notes=notes)


def scheme_4_2(t1: Any, t2: Any, q2: Any, q0: Any = 0) -> Scheme:
    """Example 5.5, table 5.1's 8 conditions: q1(0) = q0 (0 in the book), q̇1(0) = q̈1(0) = 0,
    q2(t2) = q2, q̇2(t2) = 0, q, q̇, q̈ continuous at t1; q1 in t, q2 in t − t1."""
    return scheme_from([4, 2], [t1, t2 - t1], start=[q0, 0, 0], end=[q2, 0], name="4-2")


def scheme_via(kind: str, durations: Sequence[Any], start: Sequence[Any], vias: Sequence[Any],
               end: Sequence[Any]) -> Scheme:
    """4-3-4 or 3-5-3 with known via positions (not in the book, which only names 3-5-3):
    q, q̇, q̈ at both ends, the two via positions on both sides and q̇, q̈ continuous: 14 rows,
    14 unknowns."""
    degrees = {"4-3-4": [4, 3, 4], "3-5-3": [3, 5, 3]}[kind]
    s = scheme_from(degrees, durations, start=start, end=end, vias=vias, continuity_orders=(1, 2), name=kind)
    s.notes.append(note("pw.not_in_book", scheme=kind))
    return s


SCHEMES = ("4-2", "3-2-3", "4-3-4", "3-5-3")


# ---------------------------------------------------------------- minimum degree (two segments)

@dataclass
class Split:
    degrees: tuple[int, ...]
    coefficients: int
    effective: tuple[int, ...]        # the degrees the solution really has (trailing zeros dropped)
    system: System


def min_degree_splits(conditions_of, durations: Sequence[Any], n_segments: int = 2,
                      max_degree: int | None = None) -> dict[str, Any]:
    """Try every split of degrees (each 0 … ``max_degree``, default the number of conditions) of a
    chain whose conditions are ``conditions_of(degrees) -> [Condition]``; keep the splits whose
    system has a unique solution (at generic values of the symbols), and report the least maximum
    degree (the book's "minimum degree") and the least number of coefficients, with every split
    reaching them: example 5.5 has cubic+cubic (max degree 3) besides the book's 4+2."""
    import itertools

    probe = conditions_of([1] * n_segments)
    top = max_degree if max_degree is not None else len(probe)
    found: list[Split] = []
    syms = _symbols_of(list(durations) + [c.value for c in probe])
    for seed in range(11, 111):      # generic values that keep every duration positive (t2 − t1)
        env = generic_values(syms, seed=seed)
        gdur = [_subs(T, env) if is_symbolic(T) else T for T in durations]
        if all(float(T) > 0 for T in gdur):
            break
    for degs in itertools.product(range(top + 1), repeat=n_segments):
        conds = conditions_of(list(degs))
        gconds = [Condition(c.terms, _subs(c.value, env) if is_symbolic(c.value) else c.value, c.kind)
                  for c in conds]
        sysg = solve(Scheme(list(degs), gdur, gconds, "-".join(map(str, degs))))
        if sysg.unique:
            eff = tuple(max([i for i, v in enumerate(c) if v != 0], default=0) for c in sysg.coeffs)
            found.append(Split(tuple(degs), sum(d + 1 for d in degs), eff, sysg))
    if not found:
        return {"splits": [], "min_max_degree": None, "min_coefficients": None}
    mmax = min(max(s.degrees) for s in found)
    mcoef = min(s.coefficients for s in found)
    by_max = [s for s in found if max(s.degrees) == mmax]
    by_coef = [s for s in found if s.coefficients == mcoef]
    return {"splits": found, "min_max_degree": mmax, "min_coefficients": mcoef,
            "least_max_degree": by_max, "fewest_coefficients": by_coef}


def example_5_5_conditions(q0: Any, q2: Any):
    """Table 5.1 for any degrees."""
    def f(degs):
        return scheme_from(degs, [1] * len(degs), start=[q0, 0, 0], end=[q2, 0]).conditions
    return f


def exercise_5_10_conditions(q0: Any, q2: Any):
    """Exercise 5.10 read as q̈₂(t₁) = 0 (7 conditions): q1(0) = q0, q̇1(0) = 0, q2(t2) = q2,
    q̇2(t2) = 0, q and q̇ continuous at t1, q̈2(t1) = 0."""
    def f(degs):
        return scheme_from(degs, [1] * len(degs), start=[q0, 0], end=[q2, 0], continuity_orders=(0, 1),
                           extra=[boundary(1, 2, False, 0, "extra")]).conditions
    return f


def exercise_5_10(q0: Any, q2: Any, t1: Any, T: Any, degrees: Sequence[int] = (2, 3)) -> System:
    """Exercise 5.10 (q̈₂(t₁) = 0) with the digest's split (quadratic + cubic) or another."""
    return solve(Scheme(list(degrees), [t1, T], exercise_5_10_conditions(q0, q2)(list(degrees)),
                        "-".join(map(str, degrees))))


def exercise_5_10_bound(t1: Any, T: Any, ddq_max: Any) -> Any:
    """|q₂ − q₀| < q̈max·(4T + 3t₁)·min(t₁/6, T/12) for the quadratic+cubic split: the constant
    acceleration 6Δ/(t₁(4T+3t₁)) of segment 1 and 12|Δ|/(T(4T+3t₁)) at t₂ both below q̈max."""
    if is_symbolic(t1) or is_symbolic(T) or is_symbolic(ddq_max):
        import sympy

        return ddq_max * (4 * T + 3 * t1) * sympy.Min(t1 / 6, T / 12)
    t1, T = (x if isinstance(x, (float, Fraction)) else Fraction(x) for x in (t1, T))
    return ddq_max * (4 * T + 3 * t1) * min(t1 / 6, T / 12)
