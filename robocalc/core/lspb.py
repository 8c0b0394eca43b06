"""Linear segments with parabolic blends (LSPB, §5.5.5, (5.70)–(5.114), example 5.6).

One joint moves from q_i (at t = 0, at rest) to q_f (at t_f, at rest): a parabolic blend of
constant acceleration a = ω/t_b on [0, t_b], a linear segment of velocity ω on [t_b, t_f − t_b]
and a blend of −a on [t_f − t_b, t_f]. The book gives ω and computes t_b = (q_i − q_f + ωt_f)/ω
(5.114); exercise 5.9 gives t_b (ω = Δ/(t_f − t_b)); the blend acceleration a may be given instead
(t_b = t_f/2 − √(a²t_f² − 4a|Δ|)/(2a), **not in the book**). Valid is 0 < t_b ≤ t_f/2, that is ω of
the sign of Δ = q_f − q_i and |Δ|/t_f < |ω| ≤ 2|Δ|/t_f (the book states only the |ω| bounds, which
are not enough: ch5-review item 1); t_b = t_f/2 leaves no linear part (a note). Invalid data raise
:class:`InvalidValueError` with the valid range; an acceleration limit that the blend exceeds
raises :class:`NoSolutionError` with the shortest t_f that meets it — never clipped.

:func:`lspb_via` is LSPB through via points: the book has words only (lines 5239–5241: a new t_b
for every linear segment, the acceleration checked), so the method is Craig's (Introduction to
Robotics, §7.3, "linear function with parabolic blends for a path with via points"): durations
t_djk between the points and blend accelerations |q̈_k| give the blend times, the linear velocities
and the linear times; the first and last segments are special (their blends lie wholly inside
them), the inner blends are centred on the via points, which the motion passes near, not through.

Every result is a :class:`robocalc.core.trajectory.Trajectory` (a segment per blend and per
linear part, local time each), so rendering, extremes and jumps are the shared ones. Values are
unit-free (linear in the data); ``exact=True`` keeps Fractions where the data are plain numbers
(and a square root is rational).
"""

from __future__ import annotations

from fractions import Fraction
from math import isqrt
from typing import Any, Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.core.trajectory import Segment, Trajectory, shift_coeffs
from robocalc.errors import InputError, InvalidValueError, NoSolutionError


def _txt(x: Any) -> str:
    """A number as a field of a note: a Fraction as it is (25/3), a float to 6 digits."""
    if isinstance(x, Fraction):
        return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"
    v = float(x)
    s = f"{v:.6g}"
    return "0" if s == "-0" else s


def _num(x: Any, exact: bool) -> Any:
    """x as a Fraction (exact) or a float; a value that is no plain number makes the run inexact."""
    if exact:
        try:
            return Fraction(x)
        except (TypeError, ValueError):
            try:
                return Fraction(str(x))
            except (TypeError, ValueError, ZeroDivisionError):
                pass
    return float(x)


def _exact_all(values: Sequence[Any], exact: bool) -> tuple[list[Any], bool]:
    """All values as Fractions if exact and each is a plain number, else all floats."""
    if exact:
        out = [_num(v, True) for v in values]
        if all(isinstance(v, Fraction) for v in out):
            return out, True
    return [float(v) for v in values], False


def _sqrt(x: Any) -> Any:
    """√x, a Fraction when x is a Fraction with a rational root, else a float."""
    if isinstance(x, Fraction) and x >= 0:
        n, d = isqrt(x.numerator), isqrt(x.denominator)
        if n * n == x.numerator and d * d == x.denominator:
            return Fraction(n, d)
    return float(x) ** 0.5


def _sign(x: Any) -> int:
    return (x > 0) - (x < 0)


def _segment(t0: Any, t1: Any, coeffs: list[Any], exact: bool, role: str) -> Segment:
    meta = {"role": role} | ({"t0_exact": t0} if exact else {})
    return Segment(float(t0), float(t1), np.asarray([float(c) for c in coeffs], dtype=float),
                   tuple(coeffs) if exact else None, meta=meta)


# ---------------------------------------------------------------- one segment (§5.5.5)

def blend_time_from_omega(qi: Any, qf: Any, tf: Any, omega: Any) -> Any:
    """t_b = (q_i − q_f + ωt_f)/ω (5.114), corrected notation (the book switches to θ_i, θ_f)."""
    return (qi - qf + omega * tf) / omega


def omega_range(qi: Any, qf: Any, tf: Any) -> tuple[Any, Any]:
    """The valid cruise velocities: |Δ|/t_f < |ω| ≤ 2|Δ|/t_f, ω of the sign of Δ (signed bounds)."""
    d = qf - qi
    return d / tf, 2 * d / tf


def lspb(qi: Any, qf: Any, tf: Any, *, omega: Any = None, tb: Any = None, acc: Any = None,
         max_acc: Any = None, exact: bool = False) -> Trajectory:
    """LSPB from rest at q_i (t = 0) to rest at q_f (t_f), given exactly one of the cruise
    velocity ``omega`` (5.114), the blend time ``tb`` (exercise 5.9) or the blend acceleration
    magnitude ``acc`` (not in the book). ``max_acc`` checks |q̈| ≤ max_acc (lines 5239–5241).

    meta: family "lspb", given, tb, omega, acc (signed), qA = q(t_b), qB = q(t_f − t_b), delta,
    omega_range, notes.

    >>> tr = lspb(10, 60, 6, omega=10)              # example 5.6
    >>> tr.meta["tb"], tr.meta["acc"], tr.meta["qA"], tr.meta["qB"]
    (1.0, 10.0, 15.0, 55.0)
    """
    given = [k for k, v in (("omega", omega), ("tb", tb), ("acc", acc)) if v is not None]
    if len(given) != 1:
        raise InputError(note("lspb.one_of"))
    which = given[0]
    vals, exact = _exact_all([qi, qf, tf, {"omega": omega, "tb": tb, "acc": acc}[which]]
                             + ([max_acc] if max_acc is not None else []), exact)
    qi, qf, tf, x = vals[:4]
    limit = vals[4] if max_acc is not None else None
    if not tf > 0:
        raise InvalidValueError(note("lspb.bad_tf", tf=_txt(tf)))
    if limit is not None and not limit > 0:
        raise InvalidValueError(note("lspb.bad_max_acc", limit=_txt(limit)))
    d = qf - qi
    if d == 0:
        raise InvalidValueError(note("lspb.no_motion", q=_txt(qi)))
    lo, hi = omega_range(qi, qf, tf)
    notes = []
    if which == "omega":
        w = x
        # the book's |ω| test is not enough: ω of the wrong sign gives t_b > t_f (ch5-review item 1)
        if _sign(w) != _sign(d) or not abs(d) / tf < abs(w) <= 2 * abs(d) / tf:
            raise InvalidValueError(note("lspb.bad_omega", omega=_txt(w), d=_txt(d), lo=_txt(abs(lo)),
                                         hi=_txt(abs(hi))))
        b = blend_time_from_omega(qi, qf, tf, w)
    elif which == "tb":
        b = x
        if not 0 < b <= tf / 2:
            raise InvalidValueError(note("lspb.bad_tb", tb=_txt(b), hi=_txt(tf / 2)))
        w = d / (tf - b)
    else:
        a = x
        need = 4 * abs(d) / tf ** 2
        if not a >= need:
            raise InvalidValueError(note("lspb.bad_acc", acc=_txt(a), lo=_txt(need)))
        root = _sqrt(a * a * tf * tf - 4 * a * abs(d))
        if exact and not isinstance(root, Fraction):
            exact = False
            qi, qf, tf, a, d = map(float, (qi, qf, tf, a, d))
            lo, hi = d / tf, 2 * d / tf
            notes.append(note("lspb.inexact_root"))
        b = tf / 2 - root / (2 * a)
        w = d / (tf - b)
    if not exact and b != tf / 2 and abs(b - tf / 2) <= 1e-12 * tf:
        b = tf / 2                             # ω = 2Δ/t_f typed as a rounded decimal: the triangle
        w = d / (tf - b)
    a = w / b                                  # signed: the left blend's q̈ (5.74)
    if limit is not None and abs(a) > limit:
        # with |q̈| ≤ A the fastest rest-to-rest motion is the triangle t_b = t_f/2: t_f ≥ 2√(|Δ|/A)
        raise NoSolutionError(note("lspb.acc_limit", acc=_txt(abs(a)), limit=_txt(limit),
                                   tf_min=_txt(2 * (abs(d) / float(limit)) ** 0.5)))
    if b == tf / 2:
        notes.append(note("lspb.no_linear", tb=_txt(b)))
    half = a / 2
    qA = qi + half * b * b
    qB = qf - half * b * b
    segs = [_segment(0 * tf, b, [qi, 0 * a, half], exact, "blend")]
    if b < tf - b:
        segs.append(_segment(b, tf - b, [qA, w], exact, "linear"))
    segs.append(_segment(tf - b, tf, [qB, w, -half], exact, "blend"))
    meta = {"family": "lspb", "given": which, "tb": b, "omega": w, "acc": a, "qA": qA, "qB": qB,
            "qi": qi, "qf": qf, "tf": tf, "delta": d, "omega_range": (lo, hi), "exact": exact,
            "notes": notes}
    return Trajectory(segs, meta=meta)


def book_forms(tr: Trajectory) -> list[dict[str, list[Any]]]:
    """The three segments in the book's global form (5.103)–(5.109), ascending coefficients in t of
    q, q̇, q̈ (exact when the trajectory is): left q_i + (ω/(2t_b))t², linear ωt + (q_i + q_f − ωt_f)/2,
    right q_f − (ω/(2t_b))(t_f − t)² with q̇ = (ω/t_b)(t_f − t) and q̈ = −ω/t_b (the signs of (5.106)
    and (5.107) corrected)."""
    m = tr.meta
    qi, qf, tf, w, b = m["qi"], m["qf"], m["tf"], m["omega"], m["tb"]
    k = w / (2 * b)
    left = [qi, 0 * k, k]
    linear = [(qi + qf - w * tf) / 2, w]
    right = [qf - k * tf * tf, 2 * k * tf, -k]
    out = []
    for role, q in (("left", left), ("linear", linear), ("right", right)):
        dq = [i * c for i, c in enumerate(q)][1:] or [0 * w]
        ddq = [i * c for i, c in enumerate(dq)][1:] or [0 * w]
        out.append({"segment": role, "q": q, "dq": dq, "ddq": ddq})
    return out


# ---------------------------------------------------------------- via points (Craig §7.3)

def lspb_via(points: Sequence[Any], durations: Sequence[Any], accs: Sequence[Any] | Any, *,
             max_acc: Any = None, exact: bool = False) -> Trajectory:
    """LSPB through the points θ_1 … θ_n (n ≥ 3: start, via points, goal) with durations t_djk
    (n − 1 of them) and blend accelerations |θ̈_k| (one for all points, or n), by Craig's §7.3:

    inner points: θ̇_jk = (θ_k − θ_j)/t_djk, θ̈_k = SGN(θ̇_kl − θ̇_jk)|θ̈_k|, t_k = (θ̇_kl − θ̇_jk)/θ̈_k,
    t_jk = t_djk − t_j/2 − t_k/2; first segment: θ̈_1 = SGN(θ_2 − θ_1)|θ̈_1|,
    t_1 = t_d12 − √(t_d12² − 2(θ_2 − θ_1)/θ̈_1), θ̇_12 = (θ_2 − θ_1)/(t_d12 − t_1/2), t_12 = t_d12 − t_1 − t_2/2;
    last segment: θ̈_n = SGN(θ_{n−1} − θ_n)|θ̈_n|, t_n = t_d − √(t_d² + 2(θ_n − θ_{n−1})/θ̈_n),
    θ̇_(n−1)n = (θ_n − θ_{n−1})/(t_d − t_n/2), t_(n−1)n = t_d − t_n − t_{n−1}/2.

    An acceleration too small for a segment (a negative root or linear time) raises
    InvalidValueError with the smallest that works; ``max_acc`` below a blend's |θ̈| raises
    NoSolutionError. meta: blend_times, velocities, linear_times, accelerations, via_times (the
    cumulative T_k), via_miss (|q(T_k) − θ_k| = |θ̈_k|t_k²/8 at each via point).
    """
    n = len(points)
    if n < 3:
        raise InputError(note("lspb.via_count", n=n))
    if len(durations) != n - 1:
        raise InputError(note("lspb.via_durations", n=n - 1, got=len(durations)))
    accs = list(accs) if isinstance(accs, (list, tuple)) else [accs]
    if len(accs) == 1:
        accs = accs * n
    if len(accs) != n:
        raise InputError(note("lspb.via_accs", n=n, got=len(accs)))
    extra = [max_acc] if max_acc is not None else []
    vals, exact = _exact_all(list(points) + list(durations) + accs + extra, exact)
    th, td, A = vals[:n], vals[n:2 * n - 1], vals[2 * n - 1:3 * n - 1]
    limit = vals[3 * n - 1] if max_acc is not None else None
    if limit is not None and not limit > 0:
        raise InvalidValueError(note("lspb.bad_max_acc", limit=_txt(limit)))
    notes: list[Any] = []
    for i, dt in enumerate(td):
        if not dt > 0:
            raise InvalidValueError(note("lspb.via_bad_duration", k=i + 1, td=_txt(dt)))
    for i, a in enumerate(A):
        if not a > 0:
            raise InvalidValueError(note("lspb.via_bad_acc", k=i + 1, acc=_txt(a)))

    def root(x):
        r = _sqrt(x)
        if exact and not isinstance(r, Fraction):
            raise _Inexact
        return r

    try:
        return _via(th, td, A, limit, exact, root, notes)
    except _Inexact:
        th, td, A = [float(v) for v in th], [float(v) for v in td], [float(v) for v in A]
        limit = float(limit) if limit is not None else None
        return _via(th, td, A, limit, False, _sqrt, [note("lspb.inexact_root")])


class _Inexact(Exception):
    """An irrational square root in an exact run: start again in floats."""


def _via(th, td, A, limit, exact, root, notes) -> Trajectory:
    n = len(th)
    acc = [0 * A[0]] * n
    tb = [0 * A[0]] * n
    vel = [0 * A[0]] * (n - 1)
    # first segment: its blend starts at t = 0 and lies wholly inside it
    d1 = th[1] - th[0]
    acc[0] = _sign(d1) * A[0]
    if d1 == 0:
        tb[0], vel[0] = 0 * A[0], 0 * A[0]
    else:
        disc = td[0] ** 2 - 2 * d1 / acc[0]
        if disc < 0:
            raise InvalidValueError(note("lspb.via_acc_small", k=1, acc=_txt(A[0]),
                                         lo=_txt(2 * abs(d1) / td[0] ** 2)))
        tb[0] = td[0] - root(disc)
        vel[0] = d1 / (td[0] - tb[0] / 2)
    # last segment: its blend ends at the goal
    dn = th[-1] - th[-2]
    acc[-1] = _sign(th[-2] - th[-1]) * A[-1]
    if dn == 0:
        tb[-1], vel[-1] = 0 * A[0], 0 * A[0]
    else:
        disc = td[-1] ** 2 + 2 * dn / acc[-1]
        if disc < 0:
            raise InvalidValueError(note("lspb.via_acc_small", k=n, acc=_txt(A[-1]),
                                         lo=_txt(2 * abs(dn) / td[-1] ** 2)))
        tb[-1] = td[-1] - root(disc)
        vel[-1] = dn / (td[-1] - tb[-1] / 2)
    for j in range(1, n - 2):
        vel[j] = (th[j + 1] - th[j]) / td[j]
    for k in range(1, n - 1):
        dv = vel[k] - vel[k - 1]
        acc[k] = _sign(dv) * A[k]
        tb[k] = dv / acc[k] if dv != 0 else 0 * dv
    lin = []
    for j in range(n - 1):
        first, last = j == 0, j == n - 2
        t = td[j] - (tb[j] if first else tb[j] / 2) - (tb[j + 1] if last else tb[j + 1] / 2)
        if t < 0:
            raise InvalidValueError(note("lspb.via_overlap", k=j + 1, t=_txt(t)))
        lin.append(t)
    if limit is not None:
        for k in range(n):
            if abs(acc[k]) > limit and tb[k] != 0:
                raise NoSolutionError(note("lspb.via_acc_limit", k=k + 1, acc=_txt(abs(acc[k])),
                                           limit=_txt(limit)))
    T = [0 * td[0]]
    for dt in td:
        T.append(T[-1] + dt)
    segs: list[Segment] = []
    # blend 1 from rest at θ_1
    if tb[0] != 0:
        segs.append(_segment(T[0], tb[0], [th[0], 0 * acc[0], acc[0] / 2], exact, "blend"))
    start = tb[0]
    pos = th[0] + acc[0] * tb[0] ** 2 / 2
    for j in range(n - 1):
        last = j == n - 2
        end = T[-1] - tb[-1] if last else T[j + 1] - tb[j + 1] / 2
        if end > start:
            segs.append(_segment(start, end, [pos, vel[j]], exact, "linear"))
        pos = pos + vel[j] * (end - start)
        if last:
            if tb[-1] != 0:
                segs.append(_segment(end, T[-1], [pos, vel[j], acc[-1] / 2], exact, "blend"))
        else:
            k = j + 1
            if tb[k] != 0:
                segs.append(_segment(end, end + tb[k], [pos, vel[j], acc[k] / 2], exact, "blend"))
                pos = pos + vel[j] * tb[k] + acc[k] * tb[k] ** 2 / 2
            start = end + tb[k]
    miss = [abs(acc[k]) * tb[k] ** 2 / 8 for k in range(1, n - 1)]
    meta = {"family": "lspb_via", "points": th, "durations": td, "accelerations": acc, "blend_times": tb,
            "velocities": vel, "linear_times": lin, "via_times": T, "via_miss": miss, "exact": exact,
            "notes": notes}
    return Trajectory(segs, meta=meta)


def global_coeffs_exact(seg: Segment) -> list[Any]:
    """A segment's ascending coefficients in global t, exactly when it has exact ones."""
    if seg.exact is not None:
        return shift_coeffs(list(seg.exact), seg.meta.get("t0_exact", Fraction(seg.t0)))
    return list(seg.global_coeffs())
