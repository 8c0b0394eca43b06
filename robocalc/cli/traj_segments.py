"""``robocalc traj via|piecewise``: multi-segment joint trajectories (§5.5.2, §5.5.4).

``traj via TIMES VALUES``: a chain of cubics through via points (example 5.3, exercise 5.4), the
velocities at the via points by a rule (rest, given, Craig's average-slope heuristic, or the
continuous-acceleration spline). ``traj piecewise SCHEME``: one linear system M·c = b for a
piecewise polynomial (4-2 of example 5.5, 3-2-3 of (5.31)–(5.51), 4-3-4 and 3-5-3 with known via
positions, any list of degrees, or ``min``: the two-segment minimum-degree search), its rank
reported. Values may be symbols (``t1``, ``q2``): sympy is then used for the coefficients.
"""

from __future__ import annotations

import re
from typing import Any, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.trajectory import AT, PLOT, SAMPLES, TIME, emit_trajectories, exact_number, number
from robocalc.errors import InputError, NoSolutionError

i18n.register({
    "ts.via": {"en": "cubics through the via points, velocities: {rule}",
               "mk": "полиноми од трет степен низ меѓуточките, брзини: {rule}"},
    "ts.rule.rest": {"en": "at rest at every point (examples 5.2–5.3)",
                     "mk": "мирување во секоја точка (примери 5.2–5.3)"},
    "ts.rule.given": {"en": "as given", "mk": "како што се зададени"},
    "ts.rule.heuristic": {"en": "Craig's average-slope rule (0 where the slope changes sign)",
                          "mk": "правилото на Craig за средниот наклон (0 каде наклонот го менува знакот)"},
    "ts.rule.spline": {"en": "continuous acceleration (clamped cubic spline)",
                       "mk": "непрекинато забрзување (кубен сплајн со зададени крајни брзини)"},
    "ts.via_velocities": {"en": "velocities at the points", "mk": "брзини во точките"},
    "ts.leg_system": {"en": "leg {k}: [a0 a1 a2 a3] from (5.14), T = {T}",
                      "mk": "сегмент {k}: [a0 a1 a2 a3] од (5.14), T = {T}"},
    "ts.piecewise": {"en": "piecewise trajectory {scheme}: M·c = b (5.47)",
                     "mk": "траекторија по делови {scheme}: M·c = b (5.47)"},
    "ts.matrix": {"en": "M (rows: {conds})", "mk": "M (редови: {conds})"},
    "ts.rhs": {"en": "b", "mk": "b"},
    "ts.coefficients": {"en": "coefficients (segment {k}: {letter}0 … {letter}{d})",
                        "mk": "коефициенти (сегмент {k}: {letter}0 … {letter}{d})"},
    "ts.min": {"en": "minimum-degree splits of {n} segments ({m} conditions)",
               "mk": "поделби со минимален степен на {n} сегменти ({m} услови)"},
    "ts.min_max": {"en": "least maximum degree {d}: {splits}", "mk": "најмал максимален степен {d}: {splits}"},
    "ts.min_coef": {"en": "fewest coefficients {n}: {splits}", "mk": "најмалку коефициенти {n}: {splits}"},
    "ts.not_unique_min": {"en": "the minimum-degree answer is not unique: {n} splits reach the least maximum degree",
                          "mk": "одговорот со минимален степен не е единствен: {n} поделби го достигнуваат најмалиот максимален степен"},
    "ts.degenerate": {"en": "{split} is really {eff} (its top coefficients are 0)",
                      "mk": "{split} всушност е {eff} (највисоките коефициенти се 0)"},
    "ts.bad_scheme": {"en": "the scheme is 4-2, 3-2-3, 4-3-4, 3-5-3, min or a list of degrees (3,2,3), not {got!r}",
                      "mk": "шемата е 4-2, 3-2-3, 4-3-4, 3-5-3, min или листа степени (3,2,3), а не {got!r}"},
    "ts.bad_count": {"en": "{scheme} needs {what} with {n} values, got {got}",
                     "mk": "{scheme} бара {what} со {n} вредности, дадени се {got}"},
    "ts.bad_cond": {"en": "a condition is written like ddq2(0)=0 or q1(end)=5, not {got!r}",
                    "mk": "условот се пишува како ddq2(0)=0 или q1(end)=5, а не {got!r}"},
    "ts.bad_order": {"en": "--continuity lists q, dq, ddq, dddq (or 0, 1, 2, 3), not {got!r}",
                     "mk": "--continuity ги наведува q, dq, ddq, dddq (или 0, 1, 2, 3), а не {got!r}"},
    "ts.bad_value": {"en": "cannot read {got!r}: a number or an expression in symbols",
                     "mk": "не може да се прочита {got!r}: број или израз со симболи"},
    "ts.split": {"en": "split", "mk": "поделба"},
    "ts.coefs": {"en": "coefficients", "mk": "коефициенти"},
    "ts.effective": {"en": "really", "mk": "всушност"},
    "ts.minimal": {"en": "minimal", "mk": "минимална"},
})

_ORDERS = {"q": 0, "dq": 1, "ddq": 2, "dddq": 3, "0": 0, "1": 1, "2": 2, "3": 3}
_COND = re.compile(r"^\s*(q|dq|ddq|dddq)(\d+)\(\s*(0|start|end|f)\s*\)\s*=\s*(.+)$")


def _value(text: str, exact: bool) -> Any:
    """A number (Fraction with --exact or when a symbol is about), or a sympy expression of the
    safe parser's tree (``t2 - t1``)."""
    text = text.strip()
    try:
        return exact_number(text) if exact else number(text)
    except InputError:
        pass
    from robocalc import parsing

    try:
        node = parsing.parse_expression(text)
    except InputError:
        raise InputError(i18n.t("ts.bad_value", got=text)) from None
    return parsing.to_sympy(node)


def _values(text: Optional[str], exact: bool) -> list[Any]:
    if text is None or not text.strip():
        return []
    from robocalc.cli.read import split_top

    return [_value(p, exact) for p in split_top(text.strip().strip("[]"), ", ") if p.strip()]


def _any_symbolic(vals) -> bool:
    from robocalc.core.piecewise import is_symbolic

    return any(is_symbolic(v) for v in vals)


def _frac_array(rows):
    import numpy as np

    return np.asarray(rows, dtype=object)


# ---------------------------------------------------------------- traj via

def _via(times, values, rule, velocities, v0, vf, samples, at, time, plot):
    from fractions import Fraction

    import numpy as np

    from robocalc.cli.output import Result
    from robocalc.core import via_points as V

    exact = options.current.exact
    t = _values(times, True)
    q = _values(values, True)
    if _any_symbolic(t + q):
        raise InputError(i18n.t("ts.bad_value", got=times if _any_symbolic(t) else values))
    vel = _values(velocities, True) if velocities else None
    if vel is not None and rule == "rest":
        rule = "given"
    # exact elimination on the typed numbers; floats for people unless --exact
    tr = V.via_cubics(t, q, rule=rule, velocities=vel, v0=exact_number(v0), vf=exact_number(vf), exact=True)
    steps = []
    if options.current.steps:
        vs = tr.meta["velocities"]
        steps.append(Result("vector", vs, title=i18n.t("ts.via_velocities"),
                            exact=[Fraction(x) for x in tr.meta["velocities_exact"]]))
        for k, seg in enumerate(tr.segments, 1):
            T = Fraction(t[k]) - Fraction(t[k - 1])
            from robocalc.core.trajectory import derivative_row

            M = [derivative_row(3, 0, Fraction(0)), derivative_row(3, 1, Fraction(0)),
                 derivative_row(3, 0, T), derivative_row(3, 1, T)]
            steps.append(Result("matrix", [[float(x) for x in r] for r in M], title=i18n.t("ts.leg_system", k=k, T=str(T)),
                                exact=_frac_array(M)))
            steps.append(Result("vector", [float(x) for x in seg.exact], title="[a0 a1 a2 a3]", exact=list(seg.exact)))
    if not exact:
        for seg in tr.segments:
            seg.exact = None
    emit_trajectories([tr], i18n.t("ts.via", rule=i18n.t(f"ts.rule.{rule}")), samples=samples, at=at, time=time,
                      plot=plot, steps=steps, meta={"rule": rule, "velocities": tr.meta["velocities"]})


# ---------------------------------------------------------------- traj piecewise

def _conditions(conds: list[str], exact: bool):
    from robocalc.core.piecewise import boundary

    out = []
    for c in conds or []:
        m = _COND.match(c)
        if not m:
            raise InputError(i18n.t("ts.bad_cond", got=c))
        out.append(boundary(int(m.group(2)) - 1, _ORDERS[m.group(1)], m.group(3) in ("end", "f"),
                            _value(m.group(4), exact), "extra"))
    return out


def _orders(text: str) -> tuple[int, ...]:
    out = []
    for p in [x for x in re.split(r"[,\s]+", text.strip()) if x]:
        if p not in _ORDERS:
            raise InputError(i18n.t("ts.bad_order", got=p))
        out.append(_ORDERS[p])
    return tuple(out)


def _need(scheme, what, vals, n):
    if len(vals) != n:
        raise InputError(i18n.t("ts.bad_count", scheme=scheme, what=what, n=n, got=len(vals)))


def _build(scheme, dur, start, end, via, cont, extra):
    from robocalc.core import piecewise as P

    if scheme == "3-2-3":
        _need(scheme, "--durations", dur, 3)
        _need(scheme, "--start (q0, q̇0, q̈0)", start, 3)
        _need(scheme, "--end (qf, q̇f)", end, 2)
        if via:
            _need(scheme, "--via", via, 2)
        return P.scheme_3_2_3(dur, *start, *end, vias=via)
    if scheme in ("4-3-4", "3-5-3"):
        _need(scheme, "--durations", dur, 3)
        _need(scheme, "--start (q0, q̇0, q̈0)", start, 3)
        _need(scheme, "--end (qf, q̇f, q̈f)", end, 3)
        _need(scheme, "--via", via, 2)
        return P.scheme_via(scheme, dur, start, via, end)
    if scheme == "4-2":
        _need(scheme, "--durations", dur, 2)
        degrees = [4, 2]
    else:
        try:
            degrees = [int(x) for x in re.split(r"[,\-\s]+", scheme.strip("[] ")) if x]
        except ValueError:
            raise InputError(i18n.t("ts.bad_scheme", got=scheme)) from None
        if not degrees:
            raise InputError(i18n.t("ts.bad_scheme", got=scheme))
        _need(scheme, "--durations", dur, len(degrees))
    return P.scheme_from(degrees, dur, start=start, end=end, vias=via, continuity_orders=cont, extra=extra,
                         name=scheme)


def _letters(k: int) -> str:
    return "abcdefghijkl"[k]


def _steps(system):
    from robocalc.cli.output import Result
    from robocalc.core.piecewise import is_symbolic

    conds = ", ".join(f"({i + 1}) {c.name}" for i, c in enumerate(system.scheme.conditions))
    M, b = system.M, system.b
    sym = any(is_symbolic(x) for r in M for x in r) or any(is_symbolic(x) for x in b)
    if sym:
        from robocalc.cli.output import _exact_entry

        val = [[_exact_entry(x) for x in r] for r in M]
        return [Result("matrix", val, title=i18n.t("ts.matrix", conds=conds)),
                Result("matrix", [[_exact_entry(x)] for x in b], title=i18n.t("ts.rhs"))]
    from fractions import Fraction

    Mf = [[Fraction(x) if isinstance(x, int) else x for x in r] for r in M]
    return [Result("matrix", [[float(x) for x in r] for r in M], title=i18n.t("ts.matrix", conds=conds),
                   exact=_frac_array(Mf)),
            Result("vector", [float(x) for x in b], title=i18n.t("ts.rhs"), exact=list(b))]


def _piecewise(scheme, durations, start, end, via, continuity, cond, samples, at, time, plot):
    from robocalc.cli.output import Result, emit
    from robocalc.core import piecewise as P
    from robocalc.messages import render

    exact = options.current.exact
    scheme = scheme.strip()
    dur = _values(durations, True)
    st, en, vi = _values(start, True), _values(end, True), _values(via, True)
    extra = _conditions(cond, True)
    cont = _orders(continuity)
    if scheme == "min":
        return _min(dur, st, en, vi, cont, extra)
    if scheme not in P.SCHEMES and not re.fullmatch(r"[\[\s]*\d+([,\-\s]+\d+)*[\]\s]*", scheme):
        raise InputError(i18n.t("ts.bad_scheme", got=scheme))
    system = P.solve(_build(scheme, dur, st, en, vi, cont, extra))
    notes = [render(n) for n in system.scheme.notes] + [render(system.status_note())]
    steps = _steps(system) if options.current.steps else []
    if not system.unique:
        if options.current.steps:
            emit(Result("record", {"status": render(system.status_note())}, title=i18n.t("ts.piecewise", scheme=scheme),
                        notes=notes[:-1], steps=steps,
                        meta={"rank": system.rank, "rank_aug": system.rank_aug, "status": system.status}))
        raise NoSolutionError(system.status_note())
    meta = {"scheme": scheme, "rank": system.rank, "rank_aug": system.rank_aug, "equations": system.n_equations,
            "unknowns": system.n_unknowns, "status": system.status, "square": system.square}
    title = i18n.t("ts.piecewise", scheme=scheme)
    if _any_symbolic([x for c in system.coeffs for x in c] + list(dur)):
        from robocalc.cli.output import _exact_entry

        value = {}
        for k, c in enumerate(system.coeffs):
            for i, x in enumerate(c):
                value[f"{_letters(k)}{i}"] = _exact_entry(x)
        meta["segments"] = [{"degree": d, "coeffs": [str(x) for x in c]}
                            for d, c in zip(system.scheme.degrees, system.coeffs)]
        emit(Result("record", value, title=title, notes=notes, steps=steps, meta=meta))
        return
    tr = system.trajectory(exact=exact)
    emit_trajectories([tr], title, samples=samples, at=at, time=time, plot=plot, notes=notes, steps=steps,
                      meta=meta)


def _min(dur, st, en, vi, cont, extra):
    from robocalc.cli.output import Result, emit
    from robocalc.core import piecewise as P

    n = len(dur)
    if not 1 <= n <= 3:
        raise InputError(i18n.t("ts.bad_count", scheme="min", what="--durations", n="1–3", got=n))

    def conds(degs):
        return P.scheme_from(degs, dur, start=st, end=en, vias=vi, continuity_orders=cont, extra=extra).conditions

    m = len(conds([1] * n))
    res = P.min_degree_splits(conds, dur, n_segments=n, max_degree=min(m, 8 if n == 2 else 5))
    if not res["splits"]:
        raise NoSolutionError(i18n.t("ts.min", n=n, m=m))

    def name(degs):
        return "+".join(map(str, degs))

    best = {s.degrees for s in res["least_max_degree"]}
    rows = [{"split": name(s.degrees), "coefficients": s.coefficients, "effective": name(s.effective),
             "minimal": "✓" if s.degrees in best else ""}
            for s in sorted(res["splits"], key=lambda s: (max(s.degrees), s.coefficients, s.degrees))[:40]]
    notes = [i18n.t("ts.min_max", d=res["min_max_degree"], splits=", ".join(name(s.degrees) for s in res["least_max_degree"])),
             i18n.t("ts.min_coef", n=res["min_coefficients"],
                    splits=", ".join(name(s.degrees) for s in res["fewest_coefficients"]))]
    if len(res["least_max_degree"]) > 1:
        notes.append(i18n.t("ts.not_unique_min", n=len(res["least_max_degree"])))
    for s in res["least_max_degree"]:
        if s.effective != s.degrees:
            notes.append(i18n.t("ts.degenerate", split=name(s.degrees), eff=name(s.effective)))
    emit(Result("table", rows, title=i18n.t("ts.min", n=n, m=m), notes=notes,
                meta={"columns": ["split", "coefficients", "effective", "minimal"],
                      "headers": {"split": i18n.t("ts.split"), "coefficients": i18n.t("ts.coefs"),
                                  "effective": i18n.t("ts.effective"), "minimal": i18n.t("ts.minimal")},
                      "min_max_degree": res["min_max_degree"], "min_coefficients": res["min_coefficients"],
                      "least_max_degree": [list(s.degrees) for s in res["least_max_degree"]],
                      "fewest_coefficients": [list(s.degrees) for s in res["fewest_coefficients"]]}))


def register(traj_app: typer.Typer) -> None:
    @traj_app.command("via")
    def via_cmd(
        times: str = typer.Argument(..., help="Times of the points, e.g. 0,5,8."),
        values: str = typer.Argument(..., help="Joint values at those times, e.g. 30,75,105."),
        rule: str = typer.Option("rest", "--rule", metavar="rest|given|heuristic|spline",
                                 help="Velocities at the via points: rest (the book's), given (--velocities), "
                                      "heuristic (Craig's average slope), spline (continuous acceleration)."),
        velocities: Optional[str] = typer.Option(None, "--velocities", metavar="V0,V1,…",
                                                 help="One velocity per point (implies --rule given)."),
        v0: str = typer.Option("0", "--v0", help="Start velocity (heuristic, spline)."),
        vf: str = typer.Option("0", "--vf", help="End velocity (heuristic, spline)."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Cubics through via points (example 5.3, exercise 5.4); acceleration jumps reported."""
        _via(times, values, rule, velocities, v0, vf, samples, at, time, plot)

    @traj_app.command("piecewise")
    def piecewise_cmd(
        scheme: str = typer.Argument(..., help="4-2, 3-2-3, 4-3-4, 3-5-3, a list of degrees (4,2) or min."),
        durations: str = typer.Option(..., "--durations", metavar="T1,T2,…",
                                      help="Segment durations τ_jf (local time; symbols allowed: t1,t2-t1)."),
        start: Optional[str] = typer.Option(None, "--start", metavar="Q,DQ,DDQ",
                                            help="q, q̇, q̈ … at the start (as many as imposed)."),
        end: Optional[str] = typer.Option(None, "--end", metavar="Q,DQ,DDQ", help="q, q̇, q̈ … at the end."),
        via: Optional[str] = typer.Option(None, "--via", metavar="Q1,Q2,…", help="Known via positions at the joins."),
        continuity: str = typer.Option("q,dq,ddq", "--continuity", metavar="q,dq,ddq",
                                       help="Orders continuous at every join."),
        cond: Optional[list[str]] = typer.Option(None, "--cond", metavar="ddq2(0)=0",
                                                 help="An extra condition (repeatable): ORDER SEGMENT (0|end) = value."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Piecewise polynomials as one system M·c = b with its rank (5.47)–(5.51), example 5.5."""
        _piecewise(scheme, durations, start, end, via, continuity, cond, samples, at, time, plot)
