"""The minimum-degree polynomial from any boundary conditions (§5.5, the principle of (5.30)).

A condition is q⁽ᵏ⁾(t) = v. For d = 0, 1, 2, … the rows :func:`derivative_row` (5.30) build the
system A·a = b; the first d with rank A = rank [A|b] is the minimum degree (the book: positions
only → 1, + velocities → 3, + accelerations → 5). rank A < d + 1 there means the polynomial is not
unique (the free directions are reported). A *requested* degree that cannot meet the data is a
result, not an exception: the rank test and the reason (exercise 5.2: a quadratic has a constant
q̈ = 2a2, and its velocities force q̈ = −2 where the data ask for +2).

Arithmetic: plain data (Fractions) are solved exactly by the small Gaussian elimination below;
data with symbols (exercise 5.8's general case) by the same elimination on sympy expressions,
imported lazily; floats in normalised time s = (t − t0)/T (the Vandermonde rows of a long
duration are badly conditioned). The polynomial is always returned in local time τ = t − t0,
t0 the earliest time (for symbolic times: the first condition's).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable, Sequence

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.core.trajectory import Segment, Trajectory, derivative_row

_LABELS = {0: "q", 1: "q̇", 2: "q̈", 3: "q⃛"}
_SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")

#: the highest degree tried without a request (a bound on the work, far above any exercise)
MAX_DEGREE = 30


def derivative_label(order: int) -> str:
    """q, q̇, q̈, q⃛, then q⁽⁴⁾ …"""
    return _LABELS.get(order) or f"q⁽{str(order).translate(_SUP)}⁾"


def value_text(v: Any) -> str:
    """A datum as a formula shows it: 1/3, −2, 0.5, q_i (Unicode minus)."""
    if isinstance(v, Fraction):
        s = str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"
    elif isinstance(v, float):
        s = f"{v:.6g}"
    else:
        s = str(v)
    return s.replace("-", "−")


@dataclass(frozen=True)
class Condition:
    """q⁽ᵒʳᵈᵉʳ⁾(t) = value."""

    order: int
    t: Any
    value: Any

    def lhs(self) -> str:
        return f"{derivative_label(self.order)}({value_text(self.t)})"

    def text(self) -> str:
        return f"{self.lhs()} = {value_text(self.value)}"


@dataclass
class DegreeTry:
    """The rank test at one degree (shown by --steps)."""

    degree: int
    rank: int
    rank_aug: int

    @property
    def consistent(self) -> bool:
        return self.rank == self.rank_aug


@dataclass
class BoundaryResult:
    """The outcome: the degree (accepted or requested), its system in local time, the solution."""

    conditions: list[Condition]
    mode: str                           # "exact" | "float" | "symbolic"
    t0: Any                             # the origin of local time τ = t − t0
    degree: int                         # the accepted (or requested) degree
    requested: int | None
    possible: bool
    A: list[list[Any]]                  # the system A·a = b at `degree`, local time (the book's M)
    b: list[Any]
    rank: int
    rank_aug: int
    tries: list[DegreeTry]
    coeffs: list[Any] | None = None     # ascending a0 … a_degree in τ (free directions set to 0)
    free: list[list[Any]] = field(default_factory=list)     # null-space directions (ascending)
    minimum: int | None = None          # the minimum degree (also known when a request fails)
    minimum_coeffs: list[Any] | None = None
    conflict: list[Condition] = field(default_factory=list)  # a minimal contradictory subset
    forced: Any = None                  # the value the others force on conflict[-1]
    trajectory: Trajectory | None = None
    notes: list[Note] = field(default_factory=list)


# ---------------------------------------------------------------- exact elimination

def _rref(M: list[list[Any]], is_zero: Callable[[Any], bool], simplify: Callable[[Any], Any]):
    """Reduced row echelon form (a copy) and its pivot columns, over Fractions or sympy."""
    R = [list(r) for r in M]
    pivots: list[int] = []
    rows = len(R)
    cols = len(R[0]) if rows else 0
    r = 0
    for c in range(cols):
        p = next((i for i in range(r, rows) if not is_zero(R[i][c])), None)
        if p is None:
            continue
        R[r], R[p] = R[p], R[r]
        piv = R[r][c]
        R[r] = [simplify(x / piv) for x in R[r]]
        for i in range(rows):
            if i != r and not is_zero(R[i][c]):
                f = R[i][c]
                R[i] = [simplify(x - f * y) for x, y in zip(R[i], R[r])]
        pivots.append(c)
        r += 1
        if r == rows:
            break
    return R, pivots


class _Field:
    """Exact arithmetic of one mode: zero test, simplification, the constants."""

    def __init__(self, symbolic: bool):
        self.symbolic = symbolic
        if symbolic:
            import sympy

            self.zero, self.one = sympy.Integer(0), sympy.Integer(1)
            self.is_zero = lambda x: sympy.simplify(x) == 0
            self.simplify = lambda x: sympy.cancel(sympy.together(x))
            self.convert = _to_sympy
        else:
            self.zero, self.one = Fraction(0), Fraction(1)
            self.is_zero = lambda x: x == 0
            self.simplify = lambda x: x
            self.convert = Fraction


def _to_sympy(x: Any):
    """A datum as a sympy object: sympy objects stay, Fractions become Rationals (no text parsed)."""
    import sympy

    if isinstance(x, sympy.Basic):
        return x
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    if isinstance(x, int):
        return sympy.Integer(x)
    return sympy.Float(float(x))


def _solve_exact(A: list[list[Any]], b: list[Any], F: _Field):
    """(rank, rank_aug, particular solution or None, null-space basis, pivot expressions)."""
    n = len(A[0])
    aug = [row + [bi] for row, bi in zip(A, b)]
    R, piv = _rref(aug, F.is_zero, F.simplify)
    rank_aug = len(piv)
    rank = len([p for p in piv if p < n])
    if rank != rank_aug:
        return rank, rank_aug, None, []
    x = [F.zero] * n
    for i, p in enumerate(piv):
        x[p] = R[i][n]
    basis = []
    for f in (c for c in range(n) if c not in piv):
        v = [F.zero] * n
        v[f] = F.one
        for i, p in enumerate(piv):
            v[p] = F.simplify(-R[i][f])
        basis.append(v)
    return rank, rank_aug, x, basis


# ---------------------------------------------------------------- float elimination

def _solve_float(conds: Sequence[Condition], degree: int, t0: float, scale: float):
    """The same in normalised time s = (t − t0)/scale: row·c = v·scaleᵏ, then a_i = c_i/scaleⁱ."""
    M = np.array([derivative_row(degree, c.order, (float(c.t) - t0) / scale) for c in conds], float)
    y = np.array([float(c.value) * scale ** c.order for c in conds], float)
    U, S, Vt = np.linalg.svd(M)
    tol = 1e-10 * max(1.0, S.max() if S.size else 1.0)
    rank = int(np.sum(S > tol))
    x, *_ = np.linalg.lstsq(M, y, rcond=None)
    x = x + np.linalg.lstsq(M, y - M @ x, rcond=None)[0]     # one refinement step: 0.1 stays 0.1
    resid = float(np.linalg.norm(M @ x - y))
    ok = resid <= 1e-9 * max(1.0, float(np.linalg.norm(y)))
    rank_aug = rank if ok else rank + 1
    powers = scale ** np.arange(degree + 1)
    basis = [list(Vt[i] / powers / np.max(np.abs(Vt[i] / powers))) for i in range(rank, degree + 1)]
    return rank, rank_aug, (list(x / powers) if ok else None), basis


# ---------------------------------------------------------------- the solver

def _mode(conds: Sequence[Condition]) -> str:
    vals = [x for c in conds for x in (c.t, c.value)]
    if all(isinstance(v, (Fraction, int)) for v in vals):
        return "exact"
    if all(isinstance(v, (Fraction, int, float)) for v in vals):
        return "float"
    return "symbolic"


def _is_number(x: Any) -> bool:
    if isinstance(x, (int, float, Fraction)):
        return True
    return bool(getattr(x, "is_number", False))


class _System:
    """One set of conditions in one arithmetic: the rank test at any degree."""

    def __init__(self, conds: Sequence[Condition], mode: str):
        self.conds = list(conds)
        self.mode = mode
        times = [c.t for c in conds]
        if all(_is_number(t) for t in times):
            self.t0 = min(times, key=float)
            self.t1 = max(times, key=float)
        else:
            self.t0, self.t1 = times[0], None
        if mode == "float":
            self.t0 = float(self.t0)
            span = float(self.t1) - self.t0
            self.scale = span if span > 0 else 1.0
            self.F = None
        else:
            self.F = _Field(mode == "symbolic")
            if mode == "symbolic":
                self.t0 = _to_sympy(self.t0)
                self.conds = [Condition(c.order, _to_sympy(c.t), _to_sympy(c.value)) for c in self.conds]

    def matrix(self, degree: int, conds: Sequence[Condition] | None = None):
        """A, b in local time τ = t − t0 (the book's M·a = b)."""
        conds = self.conds if conds is None else conds
        if self.mode == "float":
            A = [derivative_row(degree, c.order, float(c.t) - self.t0) for c in conds]
            return [[float(x) for x in r] for r in A], [float(c.value) for c in conds]
        A = [[self.F.simplify(x) for x in derivative_row(degree, c.order, self.F.convert(c.t) - self.t0)]
             for c in conds]
        return A, [self.F.convert(c.value) for c in conds]

    def solve(self, degree: int, conds: Sequence[Condition] | None = None):
        conds = self.conds if conds is None else conds
        if self.mode == "float":
            return _solve_float(conds, degree, self.t0, self.scale)
        A, b = self.matrix(degree, conds)
        return _solve_exact(A, b, self.F)

    def row_value(self, cond: Condition, x: Sequence[Any], degree: int) -> Any:
        """q⁽ᵏ⁾(t) of the polynomial x (ascending, local time)."""
        if self.mode == "float":
            r = derivative_row(degree, cond.order, float(cond.t) - self.t0)
            return float(np.dot(r, x))
        r = derivative_row(degree, cond.order, self.F.convert(cond.t) - self.t0)
        return self.F.simplify(sum((a * b for a, b in zip(r, x)), self.F.zero))


def _conflict(system: _System, degree: int) -> tuple[list[Condition], Any]:
    """A minimal contradictory subset at ``degree`` (deletion filter) and the value the rest of
    it forces on its last member (that row lies in the span of the others: the rank rose by one)."""
    keep = list(system.conds)
    i = 0
    while i < len(keep):
        trial = keep[:i] + keep[i + 1:]
        if trial and system.solve(degree, trial)[2] is None:
            keep = trial
        else:
            i += 1
    # the member to explain: the highest derivative order (the book's reasoning, exercise 5.2)
    last = max(keep, key=lambda c: c.order)
    rest = [c for c in keep if c is not last]
    x = system.solve(degree, rest)[2] if rest else [0] * (degree + 1)
    forced = system.row_value(last, x, degree) if x is not None else None
    return rest + [last], forced


def _trajectory(system: _System, coeffs: list[Any], degree: int) -> Trajectory | None:
    if system.mode == "symbolic" or system.t1 is None:
        return None
    t0, t1 = float(system.t0), float(system.t1)
    exact = tuple(coeffs) if system.mode == "exact" else None
    seg = Segment(t0, t1 if t1 > t0 else t0, np.asarray([float(c) for c in coeffs], float), exact,
                  meta={"degree": degree})
    return Trajectory([seg], meta={"family": "boundary_conditions"})


def minimum_degree(conditions: Sequence[Condition], degree: int | None = None,
                   max_degree: int = MAX_DEGREE) -> BoundaryResult:
    """The polynomial of the lowest degree that meets every condition (the principle of §5.5,
    (5.30)); with ``degree``, the polynomial of that degree or why there is none (exercise 5.2).

    >>> r = minimum_degree([Condition(0, 0, 0), Condition(0, 1, 1), Condition(1, 0, 0),
    ...                     Condition(1, 1, 0), Condition(2, 0, 0)])     # exercise 5.1
    >>> r.degree, [str(c) for c in r.coeffs]
    (4, ['0', '0', '0', '4', '-3'])
    """
    from robocalc.errors import InputError, NoSolutionError

    conds = [Condition(int(c.order), c.t, c.value) for c in conditions]
    if not conds:
        raise InputError(note("bc.no_conditions"))
    if any(c.order < 0 for c in conds):
        raise InputError(note("bc.bad_order"))
    conds = [Condition(c.order, Fraction(c.t) if isinstance(c.t, int) else c.t,
                       Fraction(c.value) if isinstance(c.value, int) else c.value) for c in conds]
    mode = _mode(conds)
    system = _System(conds, mode)
    tries: list[DegreeTry] = []
    notes: list[Note] = []
    if mode == "symbolic":
        notes.append(note("bc.symbolic_generic"))

    minimum = min_x = None
    top = max_degree if degree is None else max(degree, min(max_degree, len(conds) + max(c.order for c in conds)))
    for d in range(0, top + 1):
        rank, rank_aug, x, _ = system.solve(d)
        tries.append(DegreeTry(d, rank, rank_aug))
        if x is not None:
            minimum, min_x = d, x
            break
    if minimum is None and degree is None:
        raise NoSolutionError(note("bc.none", degree=top))

    use = minimum if degree is None else int(degree)
    if degree is not None:
        if degree < 0:
            raise InputError(note("bc.bad_order"))
        if degree != minimum:
            rank, rank_aug, x, basis = system.solve(use)
            # the requested degree's own test closes the --steps trace
            tries = [t for t in tries if t.degree < use] + [DegreeTry(use, rank, rank_aug)]
    rank, rank_aug, x, basis = system.solve(use)
    if mode == "symbolic" and x is not None:
        import sympy

        x = [sympy.factor(c) for c in x]
        basis = [[sympy.factor(c) for c in v] for v in basis]
    A, b = system.matrix(use)
    res = BoundaryResult(system.conds, mode, system.t0, use, degree, x is not None, A, b, rank, rank_aug,
                         tries, coeffs=x, free=basis, minimum=minimum, minimum_coeffs=min_x, notes=notes)
    if x is None:
        res.conflict, res.forced = _conflict(system, use)
        last = res.conflict[-1]
        why = [note("bc.impossible", degree=use, rank=rank, rank_aug=rank_aug)]
        if last.order == use:
            why.append(note("bc.constant_derivative", degree=use, what=derivative_label(use),
                            term=f"{_factorial(use)}·a{use}" if use > 1 else f"a{use}"))
        elif last.order > use:
            why.append(note("bc.zero_derivative", degree=use, what=derivative_label(last.order)))
        if res.forced is not None:
            why.append(note("bc.forced", given=", ".join(c.text() for c in res.conflict[:-1]),
                            what=last.lhs(), forced=value_text(_tidy(res.forced)), value=value_text(last.value)))
        if minimum is not None:
            why.append(note("bc.minimum_is", degree=minimum))
        res.notes = why + res.notes
        return res
    if rank < use + 1:
        res.notes.append(note("bc.not_unique", degree=use, rank=rank, n=use + 1, free=use + 1 - rank))
    res.trajectory = _trajectory(system, x, use)
    return res


def _factorial(n: int) -> int:
    from math import factorial

    return factorial(n)


def _tidy(v: Any) -> Any:
    """A float forced value without round-off noise in the sentence (−2.0000000001 → −2)."""
    if isinstance(v, float):
        return float(f"{v:.10g}")
    return v


def coefficients_text(coeffs: Sequence[Any]) -> list[str]:
    """The coefficients as formulas (for JSON and --exact)."""
    return [value_text(c) for c in coeffs]
