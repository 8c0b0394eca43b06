"""Singular configurations of an arm (§3.11): det J = 0 (3.138), solved in symbols, and the
measures of J at one configuration.

Symbolic: the rows of J0 that are identically zero are dropped first (they are motions the arm
cannot make at all, as Example 3.17 drops ż; (3.134)), or the rows are named. A square J gives
det J; a non-square one is singular where all its maximal minors vanish, i.e. where
det(JJᵀ) (or det(JᵀJ)) = Σ minors² = 0 (Cauchy–Binet), so the families are the zeros of the
minors' common factor. Each factor is solved for the joint values that make it zero (sin θ5 = 0
→ θ5 = 0, π); a factor in several joints is a surface of configurations, given by its equation.
The rank on each family is measured numerically on points of it (:func:`jacobian_measures`).

Numeric: :func:`singularity_at` reuses :func:`robocalc.core.jacobian.jacobian_measures` and adds the
null directions: the joint motions D_q with J·D_q = 0.

sympy is imported inside the functions only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocalc.core.jacobian import jacobian, jacobian_measures, row_indices

#: configurations sampled on a family to measure its rank
FAMILY_SAMPLES = 3
#: |entry| below which a row of the numeric J counts as structurally zero
ZERO_ROW_TOL = 1e-12


@dataclass
class Family:
    """One factor of det J (or of the minors' common factor) and where it is zero.

    kind: "joint" (one joint variable: ``values`` are its roots, radians or lengths), "surface"
    (several joints: the equation ``factor = 0``), "parameter" (no joint: zero only for a
    degenerate length), "never" (no real root).
    """

    factor: Any
    kind: str
    joint: int | None = None
    values: list = field(default_factory=list)
    joints: list = field(default_factory=list)
    rank: int | None = None
    power: int = 1


@dataclass
class SymbolicSingularities:
    """The symbolic analysis: J (sympy, rows kept), the criterion, its factorisation, the families."""

    J: Any
    rows: list[int]
    form: str                     # "det J", "det(JJᵀ)" or "det(JᵀJ)"
    det: Any                      # det J, or the minors' common factor
    constant: Any                 # the constant of the factorisation
    families: list[Family]
    full_rank: int
    block: bool = False           # det J = det J11 · det J22 was used
    minors: list = field(default_factory=list)
    notes: list = field(default_factory=list)


def zero_rows_symbolic(J) -> list[int]:
    """Indices of the rows of a sympy J that are identically zero."""
    return [r for r in range(J.shape[0]) if all(e == 0 for e in J.row(r))]


def task_rows(robot, *, seed: int = 0) -> list[int]:
    """The rows of J0 that are not zero for every configuration (sampled numerically)."""
    rng = np.random.default_rng(seed)
    Q = _random_q(robot, rng, 4)
    J = jacobian(robot, Q)
    keep = [r for r in range(6) if np.max(np.abs(J[:, r, :])) > ZERO_ROW_TOL]
    return keep or list(range(6))


def _random_q(robot, rng, k):
    Q = np.empty((k, robot.n))
    for i, j in enumerate(robot.joints):
        Q[:, i] = rng.uniform(-np.pi, np.pi, k) if j.revolute else rng.uniform(0.3, 1.2, k)
    return Q


def _joints_in(e):
    """The angle symbols inside sin/cos of ``e`` and the other symbols (lengths, prismatic joints)."""
    import sympy

    return {a for f in e.atoms(sympy.sin, sympy.cos) for a in f.free_symbols}


def _poly_det(M):
    """det M with sin θ, cos θ as polynomial variables s, c, reduced modulo s² + c² = 1 and factorised:
    much faster than trigsimp on the expanded det (the Stanford wrist's det J22 = S5 in 0.1 s)."""
    import sympy

    d = sympy.expand_trig(sympy.expand(M.det(method="berkowitz")))
    angles = sorted(_joints_in(d), key=lambda q: q.name)
    if not angles:
        return sympy.factor(d)
    s = {q: sympy.Dummy(f"s{q.name}") for q in angles}
    c = {q: sympy.Dummy(f"c{q.name}") for q in angles}
    sub = {sympy.sin(q): s[q] for q in angles}
    sub.update({sympy.cos(q): c[q] for q in angles})
    p = sympy.expand(d.xreplace(sub))
    if p.has(*angles):            # an angle outside sin/cos of itself: leave it to trigsimp
        return sympy.factor(sympy.trigsimp(d))
    gens = [s[q] for q in angles] + [c[q] for q in angles]
    _, p = sympy.reduced(p, [s[q] ** 2 + c[q] ** 2 - 1 for q in angles], *gens, order="lex")
    back = {s[q]: sympy.sin(q) for q in angles}
    back.update({c[q]: sympy.cos(q) for q in angles})
    return sympy.factor(sympy.factor(p).xreplace(back))


def _det_square(J):
    """det J, using the block-triangular form of a 6×6 wrist-partitioned J (det J11·det J22), or a
    Laplace expansion along the translation rows when some columns have no translation part."""
    import itertools

    import sympy

    from robocalc.core.symbolic_jacobian import MAX_FULL_DET, symbolic_det

    n = J.shape[0]
    block = _block_triangular(J)
    if block or n <= MAX_FULL_DET:
        parts = [J[:3, :3], J[3:, 3:]] if block else [J]
        d = sympy.Mul(*[_poly_det(M) for M in parts])
        # kept when it splits into factors of one joint each (S2·S5·d3²); a factor in several joints
        # is not factorised by the reduction, so the trigsimp path below does it (the Puma's shoulder)
        if all(len(_joints_in(a)) <= 1 for a in sympy.Mul.make_args(d)):
            return sympy.factor(d), block
    d = symbolic_det(J)
    if d is not None:
        return d, block

    def one(M):
        return sympy.factor(sympy.trigsimp(sympy.expand(M.det(method="berkowitz"))))

    # Laplace along the first k rows: only the columns where they are not all zero take part
    k = n // 2
    cols = [c for c in range(n) if any(J[r, c] != 0 for r in range(k))]
    if len(cols) >= n or len(cols) < k:
        return None, False
    total = sympy.Integer(0)
    rows = list(range(k))
    for S in itertools.combinations(cols, k):
        rest = [c for c in range(n) if c not in S]
        if len(rest) > MAX_FULL_DET + 2:
            return None, False
        a = one(J.extract(rows, list(S)))
        if a == 0:
            continue
        sign = (-1) ** (sum(S) + sum(rows))
        total += sign * a * one(J.extract(list(range(k, n)), rest))
    return sympy.factor(sympy.trigsimp(sympy.expand(total))), False


def _block_triangular(J) -> bool:
    return J.shape == (6, 6) and (J[:3, 3:].is_zero_matrix or J[3:, :3].is_zero_matrix)


def frame_jacobian(robot, k: int, *, params: dict | None = None):
    """The 6×n Jacobian of a standard D-H arm in frame {k} about its origin o_k, [v; ω]:
    blockdiag(ᵏR₀, ᵏR₀)·[[I, [p − o_k]×], [0, I]]·J0 (a change of frame (3.111) and of reference
    point, both of det 1), so det = det J0 (§3.11). Column i uses only ^{i-1}T_k or ᵏT_{i-1}, the
    joints between axis i and frame k: for the 6R arm of Example 2.24 its det factorises in ~1 s
    where J0's takes ~10 s. Base and tool do not change it."""
    from dataclasses import replace

    import sympy

    from robocalc.core.symbolic import symbolic_fk
    from robocalc.core.symbolic_jacobian import _simplify

    def chain(joints):
        if not joints:
            return sympy.eye(4)
        return symbolic_fk(replace(robot, joints=list(joints), base=None, tool=None), params=params)

    z = sympy.Matrix([0, 0, 1])
    J = sympy.zeros(6, robot.n)
    for i, j in enumerate(robot.joints):          # joint i+1 turns about z_i
        if i <= k:
            M = chain(robot.joints[i:k])          # ^{i}T_k: axis z_i and o_k − o_i in frame k
            R, p = M[:3, :3], M[:3, 3]
            w, v = R.T * z, R.T * sympy.Matrix([-p[1], p[0], 0])
        else:
            M = chain(robot.joints[k:i])          # ᵏT_i
            R, p = M[:3, :3], M[:3, 3]
            w = R[:, 2]
            v = p.cross(w)
        if not j.revolute:
            v, w = w, sympy.zeros(3, 1)
        for r in range(3):
            J[r, i] = _simplify(v[r])
            J[3 + r, i] = _simplify(w[r])
    return J


def _minors_gcd(J):
    """The maximal minors of a non-square J and their greatest common factor."""
    import itertools

    import sympy

    m, n = J.shape
    k = min(m, n)
    minors = []
    if m > n:
        subsets = [(list(R), list(range(n))) for R in itertools.combinations(range(m), k)]
    else:
        subsets = [(list(range(m)), list(C)) for C in itertools.combinations(range(n), k)]
    for R, C in subsets:
        d = _det_square(J.extract(R, C))[0] if k > 1 else J[R[0], C[0]]
        if d is None:
            return None, []
        minors.append(sympy.factor(sympy.trigsimp(sympy.expand(d))))
    g = sympy.Integer(0)
    for d in minors:
        g = sympy.gcd(g, d) if g != 0 else d
        if g.is_number and g != 0:
            break
    return sympy.factor(g), minors


def _solve_one(f, q, revolute: bool) -> list:
    import sympy

    try:
        sols = sympy.solve(f, q)
    except (NotImplementedError, ValueError, TypeError):
        return []
    out = []
    for s in sols:
        if s.has(sympy.I) or (s.is_real is False):
            continue
        if revolute and s.is_number:
            v = float(s)
            w = (v + np.pi) % (2 * np.pi) - np.pi
            if abs(w + np.pi) < 1e-12:
                w = np.pi                       # (−π, π]: 180°, not −180°
            s = sympy.nsimplify(s + sympy.pi * round((w - v) / np.pi)) if abs(w - v) > 1e-12 else s
        if not any(sympy.simplify(s - o) == 0 for o in out):
            out.append(s)
    if all(s.is_number for s in out):
        out.sort(key=lambda s: float(s))
    return out


def _values(robot, params):
    vals = dict(robot.params)
    vals.update(params or {})
    return vals


def _family_rank(robot, fam: Family, qs, idx, params, rng) -> int | None:
    """The generic rank of J[idx] on the family: measured at sampled points of it."""
    import sympy

    vals = _values(robot, params)
    psub = {sympy.Symbol(k, real=True): v for k, v in vals.items()}
    best = None
    for _ in range(FAMILY_SAMPLES):
        q = _random_q(robot, rng, 1)[0]
        if fam.kind == "joint":
            v = fam.values[0].xreplace(psub)
            if not v.is_number:
                return None
            q[fam.joint] = float(v)
        elif fam.kind == "surface":
            pt = None
            for _try in range(8):                  # another draw of the other joints, each joint solved for
                for j in fam.joints:
                    pt = _point_on(fam, j, robot, qs, q, psub)
                    if pt is not None:
                        break
                if pt is not None:
                    break
                q = _random_q(robot, rng, 1)[0]
            if pt is None:
                continue
            q = pt
        else:
            return None
        r = jacobian_measures(jacobian(robot, q)[idx]).rank
        best = r if best is None else max(best, r)
    return best


def _point_on(fam, j, robot, qs, q, psub):
    """A configuration on the surface factor = 0: the other joints as in ``q``, joint ``j`` found
    by a sign change and bisection (None if it has no root there)."""
    import sympy

    f = fam.factor.xreplace(psub).xreplace({qs[i]: float(q[i]) for i in range(len(qs)) if i != j})
    if f.free_symbols - {qs[j]}:
        return None
    g = sympy.lambdify(qs[j], f, "math")
    lo, hi = (-np.pi, np.pi) if robot.joints[j].revolute else (-2.0, 2.0)
    xs = np.linspace(lo, hi, 721)
    ys = np.array([g(x) for x in xs], dtype=float)
    hits = np.nonzero(np.sign(ys[:-1]) * np.sign(ys[1:]) <= 0)[0]
    if not hits.size:
        return None
    a, b = xs[hits[0]], xs[hits[0] + 1]
    for _ in range(60):
        m = 0.5 * (a + b)
        if np.sign(g(a)) * np.sign(g(m)) <= 0:
            b = m
        else:
            a = m
    out = q.copy()
    out[j] = 0.5 * (a + b)
    return out


def symbolic_singularities(robot, *, rows=None, params: dict | None = None, seed: int = 0) -> SymbolicSingularities:
    """det J = 0 (3.138) solved: the families of singular configurations and the rank on each.

    ``rows``: row names (dx … δz) to keep, as Example 3.17 keeps dx, dy; by default the rows that
    are not identically zero. ``params``: lengths to put in as numbers (the others stay symbols).
    """
    import sympy

    from robocalc.core.notes import note
    from robocalc.core.symbolic import joint_symbols
    from robocalc.core.symbolic_jacobian import symbolic_jacobian

    J6 = symbolic_jacobian(robot, params=params)
    if rows:
        idx = row_indices(rows)
    else:
        zero = zero_rows_symbolic(J6)
        idx = [r for r in range(6) if r not in zero] or list(range(6))
    J = J6.extract(idx, list(range(robot.n)))
    m, n = J.shape
    notes = []
    block = False
    minors = []
    if m == n:
        form = "det J"
        Jd = J
        if sorted(idx) == list(range(6)) and n == 6 and robot.convention == "standard" and not _block_triangular(J):
            # no wrist partition: det J from J in a middle frame (same det, entries in fewer joints)
            Jd = frame_jacobian(robot, robot.n // 2, params=params)
            notes.append(note("singular.mid_frame", k=robot.n // 2))
        d, block = _det_square(Jd)
        if Jd is not J and d is not None:
            from sympy.combinatorics import Permutation

            d = d * Permutation(idx).signature()     # the rows in the order asked: a swap flips the sign
        if d is None:
            raise _too_large(n)
    else:
        form = "det(JJᵀ)" if m < n else "det(JᵀJ)"
        d, minors = _minors_gcd(J)
        if d is None:
            raise _too_large(min(m, n))
    qs = joint_symbols(robot)
    qset = set(qs)
    const, factors = sympy.factor_list(d) if d != 0 else (sympy.Integer(0), [])
    families = []
    rng = np.random.default_rng(seed)
    for f, power in factors:
        used = [i for i, s in enumerate(qs) if s in f.free_symbols]
        if not used:
            fam = Family(f, "parameter", power=power)
        elif len(used) == 1:
            i = used[0]
            vals = _solve_one(f, qs[i], robot.joints[i].revolute)
            fam = Family(f, "joint" if vals else "never", joint=i, values=vals, joints=used, power=power)
        else:
            fam = Family(f, "surface", joints=used, power=power)
        if fam.kind in ("joint", "surface"):
            fam.rank = _family_rank(robot, fam, qs, idx, params, rng)
        families.append(fam)
    del qset
    full = min(m, n)
    if d == 0:
        notes.append(note("singular.always", rank=_generic_rank(robot, idx, rng), full=full))
    elif not any(f.kind in ("joint", "surface") for f in families):
        notes.append(note("singular.never", form=form))
    return SymbolicSingularities(J, idx, form, d, const, families, full, block, minors, notes)


def _generic_rank(robot, idx, rng) -> int:
    Q = _random_q(robot, rng, 3)
    return max(jacobian_measures(jacobian(robot, q)[idx]).rank for q in Q)


def _too_large(n):
    from robocalc.core.notes import note
    from robocalc.errors import LimitError

    return LimitError(note("singular.too_large", n=n))


@dataclass
class SingularityAt:
    """J at one configuration (rows kept), its measures and the null directions of the joints."""

    J: np.ndarray
    rows: list[int]
    measures: Any                 # JacobianMeasures
    null: np.ndarray              # (k, n): unit joint motions with J·D_q = 0 (k = n − rank)
    weakest: np.ndarray | None    # near a singularity: the joint motion of the smallest σ
    notes: list = field(default_factory=list)


def _unit_sign(v):
    v = np.asarray(v, float)
    k = int(np.argmax(np.abs(v)))
    v = v if v[k] >= 0 else -v
    v[np.abs(v) < 1e-13] = 0.0
    return v


def singularity_at(robot, q, *, rows=None) -> SingularityAt:
    """det, rank, σ, κ, w of J0 at ``q`` (radians/lengths) by :func:`jacobian_measures`, and the
    joint motions that move the hand not at all (the right singular vectors of σ = 0)."""
    from robocalc.core.notes import note

    idx = row_indices(rows) if rows else task_rows(robot)
    J = jacobian(robot, np.asarray(q, float))[idx]
    meas = jacobian_measures(J)
    _, sv, Vt = np.linalg.svd(J)
    n = J.shape[1]
    null = np.array([_unit_sign(v) for v in Vt[meas.rank:]]) if meas.rank < n else np.zeros((0, n))
    weakest = None
    notes = list(meas.notes)
    if meas.rank == n and any(x.code == "jacobian.near_singular" for x in meas.notes):
        weakest = _unit_sign(Vt[n - 1])
    if J.shape[0] < n and meas.rank == J.shape[0]:
        notes.append(note("singular.redundant", k=n - J.shape[0]))
    return SingularityAt(J, idx, meas, null, weakest, notes)


__all__ = ["Family", "SymbolicSingularities", "symbolic_singularities", "frame_jacobian", "SingularityAt", "singularity_at",
           "task_rows", "zero_rows_symbolic"]
