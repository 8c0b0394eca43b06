"""``robocalc traj linear|poly|cubic|quintic``: one polynomial per joint (§5.5.1–5.5.4).

``traj poly COND…`` is the principle of §5.5: the minimum-degree polynomial from any boundary
conditions (``q(0)=0 q(1)=1 dq(0)=0 …``), with the rank test per degree (--steps) and the reason
when a requested degree cannot meet them (exercise 5.2); ``traj cubic`` (5.16, end velocities as
in the remark after (5.13)), ``traj quintic`` ((5.26) with any end velocities and accelerations),
``traj cubic … --max-acc A`` the shortest duration of exercise 5.6.

Values are joint values as typed (degrees for a revolute joint, as the book plans them): a
polynomial is linear in its data, so the core keeps them in the user's unit and ``--exact`` keeps
plain numbers as fractions. Several joints at once: ``traj linear 15,0 45,90 --tf 10``.
"""

from __future__ import annotations

from typing import Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import fmt
from robocalc.cli.read import CTX   # negative values (-45, -5) are values, not options
from robocalc.cli.trajectory import (AT, PLOT, SAMPLES, TIME, emit_trajectories, exact_number, joint_lists,
                                     number)
from robocalc.errors import InputError, ParseError

i18n.register({
    "tp.linear": {"en": "linear trajectory q(t) = q0 + (qf − q0)(t − t0)/(tf − t0) (5.6)",
                  "mk": "линеарна траекторија q(t) = q0 + (qf − q0)(t − t0)/(tf − t0) (5.6)"},
    "tp.linear_note": {"en": "q̇ is constant, so q̈ is infinite at the ends (a velocity jump from and to rest)",
                       "mk": "q̇ е константна, па q̈ е бесконечно на краевите (скок во брзината од и до мирување)"},
    "tp.poly": {"en": "minimum-degree polynomial from the boundary conditions (degree {degree})",
                "mk": "полином со најмал степен од граничните услови (степен {degree})"},
    "tp.poly_requested": {"en": "polynomial of degree {degree} from the boundary conditions",
                          "mk": "полином од степен {degree} од граничните услови"},
    "tp.impossible_title": {"en": "no polynomial of degree {degree} meets the boundary conditions",
                            "mk": "ниеден полином од степен {degree} не ги исполнува граничните услови"},
    "tp.try": {"en": "degree {degree}: rank A = {rank}, rank [A|b] = {rank_aug}",
               "mk": "степен {degree}: rank A = {rank}, rank [A|b] = {rank_aug}"},
    "tp.no": {"en": "no", "mk": "не"},
    "tp.consistent": {"en": "consistent", "mk": "конзистентен"},
    "tp.inconsistent": {"en": "inconsistent", "mk": "неконзистентен"},
    "tp.system": {"en": "M · a = b at degree {degree}, rows {rows} (5.30){local}",
                  "mk": "M · a = b со степен {degree}, редици {rows} (5.30){local}"},
    "tp.rhs": {"en": "b", "mk": "b"},
    "tp.solution": {"en": "a = [a0 … a{degree}] (ascending powers of τ)",
                    "mk": "a = [a0 … a{degree}] (растечки степени на τ)"},
    "tp.free": {"en": "free direction {k} (add any multiple)", "mk": "слободна насока {k} (се додава кој било множител)"},
    "tp.minimum": {"en": "the minimum-degree polynomial (degree {degree})", "mk": "полиномот со најмал степен (степен {degree})"},
    "tp.bad_condition": {"en": "a condition is written like q(0)=0, dq(1)=0, ddq(0)=0 (also q'(0), q̇(0)), not {got!r}",
                         "mk": "условот се пишува како q(0)=0, dq(1)=0, ddq(0)=0 (и q'(0), q̇(0)), а не {got!r}"},
    "tp.too_many": {"en": "at most {n} conditions", "mk": "најмногу {n} услови"},
    "tp.bad_degree": {"en": "--degree is a whole number from 0 to {n}, not {got}",
                      "mk": "--degree е цел број од 0 до {n}, а не {got}"},
    "tp.cubic": {"en": "cubic trajectory (5.16; with end velocities, the remark after (5.13))",
                 "mk": "полином од трет степен (5.16; со крајни брзини, забелешката по (5.13))"},
    "tp.quintic": {"en": "quintic trajectory (5.26) with the end velocities and accelerations",
                   "mk": "полином од петти степен (5.26) со крајните брзини и забрзувања"},
    "tp.max_acc": {"en": "t_f = √(6|Δ|/q̈max) = {tf} (exercise 5.6): every t_f > {tf} keeps |q̈| < {acc} strictly; "
                         "at t_f = {tf} |q̈| = {acc} at both ends",
                   "mk": "t_f = √(6|Δ|/q̈max) = {tf} (задача 5.6): секое t_f > {tf} дава |q̈| < {acc} строго; "
                         "при t_f = {tf} |q̈| = {acc} на двата краја"},
    "tp.max_acc_sym": {"en": "t_f > {tf} keeps |q̈| < q̈max (exercise 5.6; max |q̈| = 6|Δ|/t_f² at both ends)",
                       "mk": "t_f > {tf} дава |q̈| < q̈max (задача 5.6; max |q̈| = 6|Δ|/t_f² на двата краја)"},
    "tp.tf_or_acc": {"en": "give the duration --tf or the bound --max-acc (not both)",
                     "mk": "дадете го времетраењето --tf или границата --max-acc (не двете)"},
    "tp.symbolic_no_numbers": {"en": "a polynomial with symbols has no numbers to sample or plot: drop {opt} (or give numbers)",
                               "mk": "полином со симболи нема броеви за примероци или графикон: тргнете го {opt} (или дадете броеви)"},
    "tp.symbolic_title": {"en": "{what} (symbolic)", "mk": "{what} (симболички)"},
})


def register(traj_app: typer.Typer) -> None:
    @traj_app.command("linear", context_settings=CTX)
    def linear_cmd(
        q0: str = typer.Argument(..., help="Start value(s), e.g. 15 or 15,0."),
        qf: str = typer.Argument(..., help="End value(s)."),
        tf: str = typer.Option(..., "--tf", help="End time t_f."),
        t0: str = typer.Option("0", "--t0", help="Start time t_0."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Linear interpolation q(t) (5.6), example 5.1."""
        from robocalc.core import joint_polynomials as J

        exact = options.current.exact
        v = joint_lists({"q0": q0, "qf": qf}, exact)
        T0, TF = (exact_number(t0), exact_number(tf)) if exact else (number(t0), number(tf))
        trajs = [J.linear(a, b, TF, T0, exact=exact) for a, b in zip(v["q0"], v["qf"])]
        emit_trajectories(trajs, i18n.t("tp.linear"), samples=samples, at=at, time=time, plot=plot,
                          notes=[i18n.t("tp.linear_note")])

    _register_polynomials(traj_app)


# ---------------------------------------------------------------- reading data and conditions

#: the most conditions of one ``traj poly`` (a bound on the work; the book's have ≤ 8)
MAX_CONDITIONS = 24
#: the highest degree one may request
MAX_DEGREE = 30

_ORDER_MARKS = {"\u0307": 1, "\u0308": 2, "\u20db": 3}


def datum(text: str, exact: bool = True):
    """A time or value of the data by the safe parser: a Fraction for a plain number or ratio, a
    float for other numbers (``pi/2``; with ``--exact`` their exact form), a sympy expression for
    text with names (``qi``, ``T``): the symbolic case. Never eval/sympify."""
    from fractions import Fraction

    from robocalc.cli.read import scalar

    s = str(text).strip().replace("−", "-")
    if not s:
        raise InputError(i18n.t("tp.bad_condition", got=text))
    try:
        return Fraction(s) if exact else float(Fraction(s))
    except (ValueError, ZeroDivisionError):
        pass
    try:
        return scalar(s, exact=True) if options.current.exact else float(scalar(s))
    except ParseError:
        from robocalc.parsing import parse_expression, to_sympy

        return to_sympy(parse_expression(s))


def parse_condition(text: str):
    """``q(0)=0``, ``dq(1)=0``, ``ddq(0)=0``, ``dddq``, ``q'(0)``, ``q''(1)``, ``q̇(0)``, ``q̈(1)``."""
    from robocalc.core.boundary_conditions import Condition

    lhs, sep, rhs = str(text).partition("=")
    lhs = lhs.strip()
    if not sep or "(" not in lhs or not lhs.endswith(")"):
        raise InputError(i18n.t("tp.bad_condition", got=text))
    name, _, t = lhs[:-1].partition("(")
    name = name.strip()
    order = None
    if name.endswith("q") and set(name[:-1]) <= {"d"}:
        order = len(name) - 1
    elif name.startswith("q") and name[1:] and set(name[1:]) == {"'"}:
        order = len(name) - 1
    elif len(name) == 2 and name[0] == "q" and name[1] in _ORDER_MARKS:
        order = _ORDER_MARKS[name[1]]
    if order is None or not t.strip() or not rhs.strip():
        raise InputError(i18n.t("tp.bad_condition", got=text))
    return Condition(order, datum(t), datum(rhs))


def _is_zero(x) -> bool:
    try:
        return float(x) == 0
    except (TypeError, ValueError):
        return False


def _is_symbolic(*values) -> bool:
    return any(hasattr(v, "free_symbols") and v.free_symbols for v in values)


def _has_symbols(texts) -> bool:
    """Whether any joint value of these arguments (``15,0`` is two) names a symbol."""
    from robocalc.cli.read import split_top

    return any(_is_symbolic(datum(p)) for text in texts
               for p in split_top(str(text).strip().strip("[]"), ", ") if p.strip())


# ---------------------------------------------------------------- symbolic output

def _sym_text(e) -> str:
    from robocalc.cli.output import _exact_entry

    return _exact_entry(e)


def _sym_poly(coeffs, var: str) -> str:
    """Highest power first, each coefficient factored, in calculator syntax: ``-2*(qf - qi)/T**3*t**3 + …``."""
    import sympy

    terms = []
    for i in range(len(coeffs) - 1, -1, -1):
        c = sympy.factor(coeffs[i])
        if c == 0:
            continue
        text = str(c)
        power = "" if i == 0 else (var if i == 1 else f"{var}**{i}")
        if power:
            if text == "1":
                text = power
            elif text == "-1":
                text = "-" + power
            else:
                wrap = isinstance(c, sympy.Add)
                text = f"({text})*{power}" if wrap else f"{text}*{power}"
        terms.append(text)
    if not terms:
        return "0"
    out = terms[0]
    for t in terms[1:]:
        out += f" - {t[1:]}" if t.startswith("-") else f" + {t}"
    return out


def _render_symbolic(r) -> list:
    from robocalc.cli.output import text_of

    out: list = [(text_of(r.title), "bold")] if r.title else []
    v = r.value
    for i, c in enumerate(v["coeffs"]):
        out.append((f"  a{i} = {_sym_text(c)}", ""))
    for key, lab in (("q", "q"), ("dq", "q̇"), ("ddq", "q̈")):
        out.append((f"  {lab}({v['var']}) = {_sym_text(v[key])}", ""))
    return out


def emit_symbolic(coeffs, t0, title, *, time: str = "local", notes=None, steps=None, meta=None) -> None:
    """A polynomial with symbols (exercise 5.6/5.8's general case): its coefficients and q, q̇, q̈."""
    import sympy

    from robocalc.cli.output import RENDERERS, Result, emit
    from robocalc.cli.trajectory import check_time
    from robocalc.core.trajectory import derivative_coeffs, shift_coeffs

    check_time(time)
    RENDERERS.setdefault("traj_symbolic", _render_symbolic)
    # t0 is a number (Fraction, float) or a sympy expression from the safe parser: never text
    t0 = sympy.Integer(0) + t0 if not hasattr(t0, "free_symbols") else t0
    co = [sympy.factor(c) for c in coeffs]
    local = time == "local" and t0 != 0
    var = "τ" if local else "t"
    if not local and t0 != 0:
        co = [sympy.factor(c) for c in shift_coeffs(co, t0)]
    value = {"var": var, "t0": str(t0), "coeffs": [str(c) for c in co],
             **{k: _sym_poly(derivative_coeffs(co, o), var) for k, o in (("q", 0), ("dq", 1), ("ddq", 2))}}
    emit(Result("traj_symbolic", value, title=i18n.t("tp.symbolic_title", what=title), notes=list(notes or []),
                meta=dict(meta or {}, time=time), steps=steps or []))


# ---------------------------------------------------------------- traj poly

def _matrix_result(title, rows, exact_mode: bool):
    import numpy as np

    from robocalc.cli.output import Result

    obj = np.array(rows, dtype=object)
    flo = np.array([[float(x) for x in r] for r in rows], float) if exact_mode else obj
    return Result("matrix", flo, title=title, exact=obj if exact_mode else None)


def _poly_steps(res) -> list:
    """The rank test per degree, then the system M·a = b (5.30) and its solution, as the book shows."""
    import numpy as np

    from robocalc.cli.output import Result
    from robocalc.core.boundary_conditions import value_text

    exact_mode = res.mode == "exact"
    symbolic = res.mode == "symbolic"
    steps = []
    for tr in res.tries:
        steps.append(Result("text", i18n.t("tp.consistent" if tr.consistent else "tp.inconsistent"),
                            title=i18n.t("tp.try", degree=tr.degree, rank=tr.rank, rank_aug=tr.rank_aug)))
    rows = ", ".join(c.lhs() for c in res.conditions)
    local = "" if _is_zero(res.t0) else ", τ = t − " + (value_text(res.t0) if not symbolic else _sym_text(res.t0))
    head = i18n.t("tp.system", degree=res.degree, rows=rows, local=local)
    if symbolic:
        steps.append(Result("text", "; ".join("[" + " ".join(_sym_text(x) for x in r) + "]" for r in res.A),
                            title=head))
        steps.append(Result("text", "[" + ", ".join(_sym_text(x) for x in res.b) + "]", title=i18n.t("tp.rhs")))
        if res.coeffs is not None:
            steps.append(Result("text", "[" + ", ".join(_sym_text(x) for x in res.coeffs) + "]",
                                title=i18n.t("tp.solution", degree=res.degree)))
        return steps
    steps.append(_matrix_result(head, res.A, exact_mode))
    b = [[x] for x in res.b]
    steps.append(_matrix_result(i18n.t("tp.rhs"), b, exact_mode))
    if res.coeffs is not None:
        exact = np.array(res.coeffs, dtype=object) if exact_mode else None
        steps.append(Result("vector", np.array([float(c) for c in res.coeffs]),
                            title=i18n.t("tp.solution", degree=res.degree), exact=exact))
        for k, v in enumerate(res.free, 1):
            steps.append(Result("vector", np.array([float(c) for c in v]), title=i18n.t("tp.free", k=k),
                                exact=np.array(v, dtype=object) if exact_mode else None))
    return steps


def _poly_meta(res) -> dict:
    from robocalc.core.boundary_conditions import value_text

    def txt(x):
        return value_text(x) if res.mode != "symbolic" else _sym_text(x)

    def num(x):
        return float(x) if res.mode != "symbolic" else txt(x)

    return {"degree": res.degree, "requested": res.requested, "minimum": res.minimum, "possible": res.possible,
            "mode": res.mode, "rank": res.rank, "rank_aug": res.rank_aug, "t0": txt(res.t0),
            "conditions": [{"order": c.order, "t": txt(c.t), "value": txt(c.value), "text": c.text()}
                           for c in res.conditions],
            "tries": [{"degree": t.degree, "rank": t.rank, "rank_aug": t.rank_aug, "consistent": t.consistent}
                      for t in res.tries],
            "system": {"A": [[num(x) for x in r] for r in res.A], "b": [num(x) for x in res.b]},
            "free": [[num(x) for x in v] for v in res.free],
            "coeffs_exact": [txt(x) for x in res.coeffs] if res.coeffs is not None else None}


def _register_polynomials(traj_app: typer.Typer) -> None:
    @traj_app.command("poly", context_settings=CTX)
    def poly_cmd(
        conditions: list[str] = typer.Argument(..., metavar="COND...",
                                               help="Boundary conditions: q(0)=0 q(1)=1 dq(0)=0 dq(1)=0 ddq(0)=0 "
                                                    "(also q'(0), q̇(0), dddq(0); symbols allowed: q(0)=qi)."),
        degree: Optional[int] = typer.Option(None, "--degree", metavar="N",
                                             help="Ask for this degree (impossible: the rank test says why)."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Minimum-degree polynomial from any boundary conditions (§5.5, (5.30)); exercises 5.1, 5.2."""
        from robocalc.cli.output import Result, emit
        from robocalc.core import boundary_conditions as B

        if len(conditions) > MAX_CONDITIONS:
            raise InputError(i18n.t("tp.too_many", n=MAX_CONDITIONS))
        if degree is not None and not 0 <= degree <= MAX_DEGREE:
            raise InputError(i18n.t("tp.bad_degree", n=MAX_DEGREE, got=degree))
        conds = [parse_condition(c) for c in conditions]
        res = B.minimum_degree(conds, degree=degree)
        steps = _poly_steps(res)
        meta = _poly_meta(res)
        if not res.possible:
            value = {"possible": False, "degree": res.degree, "rank": res.rank, "rank_aug": res.rank_aug,
                     "conflict": [c.text() for c in res.conflict],
                     "minimum": res.minimum,
                     "minimum_coeffs": [float(c) for c in res.minimum_coeffs]
                     if res.minimum_coeffs is not None and res.mode != "symbolic" else None}
            notes = list(res.notes)
            if res.minimum_coeffs is not None and res.mode != "symbolic":
                from robocalc.cli.trajectory import polynomial_text

                ex = list(res.minimum_coeffs) if res.mode == "exact" else None
                var = "t" if _is_zero(res.t0) else "τ"
                notes.append(i18n.t("tp.minimum", degree=res.minimum) + f": q({var}) = "
                             + polynomial_text([float(c) for c in res.minimum_coeffs], var, ex))
            emit(Result("text", i18n.t("tp.no"),
                        title=i18n.t("tp.impossible_title", degree=res.degree),
                        notes=notes, meta={**meta, **value}, steps=steps))
            return
        key = "tp.poly" if degree is None else "tp.poly_requested"
        title = i18n.t(key, degree=res.degree)
        if res.trajectory is None:
            _refuse_numbers(at, plot)
            emit_symbolic(res.coeffs, res.t0, title, time=time, notes=res.notes, steps=steps, meta=meta)
            return
        emit_trajectories([res.trajectory], title, samples=samples, at=at, time=time, plot=plot,
                          notes=list(res.notes), steps=steps, meta=meta)

    @traj_app.command("cubic", context_settings=CTX)
    def cubic_cmd(
        q0: str = typer.Argument(..., help="Start value(s), e.g. 30 or 30,0."),
        qf: str = typer.Argument(..., help="End value(s)."),
        tf: Optional[str] = typer.Option(None, "--tf", help="End time t_f."),
        t0: str = typer.Option("0", "--t0", help="Start time t_0."),
        v0: str = typer.Option("0", "--v0", help="Start velocity q̇0 (default: from rest)."),
        vf: str = typer.Option("0", "--vf", help="End velocity q̇f (default: to rest)."),
        max_acc: Optional[str] = typer.Option(None, "--max-acc", metavar="A",
                                              help="Instead of --tf: the shortest rest-to-rest duration with "
                                                   "|q̈| ≤ A (exercise 5.6: t_f = √(6|Δ|/A); any longer one is < A)."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Cubic q(t) with end velocities (5.16; remark after (5.13)): examples 5.2, 5.3, exercises 5.3, 5.6, 5.8."""
        from robocalc.core import joint_polynomials as J

        if (tf is None) == (max_acc is None):
            raise InputError(i18n.t("tp.tf_or_acc"))
        exact = options.current.exact
        raw = {"q0": q0, "qf": qf, "v0": v0, "vf": vf}
        if _has_symbols([*raw.values(), t0, tf or "0", max_acc or "1"]):
            _refuse_numbers(at, plot)
            _cubic_symbolic(q0, qf, tf, t0, v0, vf, max_acc, time)
            return
        v = joint_lists(raw, exact)
        T0 = exact_number(t0) if exact else number(t0)
        notes: list = []
        if max_acc is not None:
            A = number(max_acc)
            tfs = [J.cubic_min_duration(a, b, A) for a, b in zip(v["q0"], v["qf"])]
            TF = max(tfs)
            notes.append(i18n.t("tp.max_acc", tf=fmt(TF), acc=fmt(A)))
            trajs = [J.cubic(float(a), float(b), float(T0) + TF, float(T0)) for a, b in zip(v["q0"], v["qf"])]
            meta = {"tf": float(T0) + TF, "duration": TF, "max_acc": A, "durations": tfs}
        else:
            TF = exact_number(tf) if exact else number(tf)
            trajs = [J.cubic(a, b, TF, T0, c, d, exact=exact)
                     for a, b, c, d in zip(v["q0"], v["qf"], v["v0"], v["vf"])]
            meta = {}
        emit_trajectories(trajs, i18n.t("tp.cubic"), samples=samples, at=at, time=time, plot=plot,
                          notes=notes, meta=meta, limits={"ddq": number(max_acc)} if max_acc else None)

    @traj_app.command("quintic", context_settings=CTX)
    def quintic_cmd(
        q0: str = typer.Argument(..., help="Start value(s)."),
        qf: str = typer.Argument(..., help="End value(s)."),
        tf: str = typer.Option(..., "--tf", help="End time t_f."),
        t0: str = typer.Option("0", "--t0", help="Start time t_0."),
        v0: str = typer.Option("0", "--v0", help="Start velocity q̇0."),
        vf: str = typer.Option("0", "--vf", help="End velocity q̇f."),
        a0: str = typer.Option("0", "--a0", help="Start acceleration q̈0."),
        af: str = typer.Option("0", "--af", help="End acceleration q̈f."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Quintic q(t) with any end velocities and accelerations ((5.26)): example 5.4, exercise 5.5."""
        from robocalc.core import joint_polynomials as J

        exact = options.current.exact
        raw = {"q0": q0, "qf": qf, "v0": v0, "vf": vf, "a0": a0, "af": af}
        if _has_symbols([*raw.values(), t0, tf]):
            _refuse_numbers(at, plot)
            d = {k: datum(x) for k, x in raw.items()}
            T0, TF = datum(t0), datum(tf)
            co = J.quintic_coeffs(d["q0"], d["qf"], TF - T0, d["v0"], d["vf"], d["a0"], d["af"])
            emit_symbolic(co, T0, i18n.t("tp.quintic"), time=time)
            return
        v = joint_lists(raw, exact)
        T0, TF = (exact_number(t0), exact_number(tf)) if exact else (number(t0), number(tf))
        trajs = [J.quintic(a, b, TF, T0, c, d, e, f, exact=exact)
                 for a, b, c, d, e, f in zip(v["q0"], v["qf"], v["v0"], v["vf"], v["a0"], v["af"])]
        emit_trajectories(trajs, i18n.t("tp.quintic"), samples=samples, at=at, time=time, plot=plot)


def _refuse_numbers(at, plot) -> None:
    """--at and --plot need numbers: with symbols they are refused, not ignored."""
    if at or plot:
        raise InputError(i18n.t("tp.symbolic_no_numbers", opt="--at" if at else "--plot"))


def _cubic_symbolic(q0, qf, tf, t0, v0, vf, max_acc, time) -> None:
    from robocalc.core import joint_polynomials as J

    d = {k: datum(x) for k, x in {"q0": q0, "qf": qf, "v0": v0, "vf": vf, "t0": t0}.items()}
    if max_acc is not None:
        from robocalc.cli.output import Result, emit

        bound = J.cubic_min_duration(d["q0"], d["qf"], datum(max_acc))
        emit(Result("text", "t_f > " + _sym_text(bound), notes=[i18n.t("tp.max_acc_sym", tf=_sym_text(bound))],
                    meta={"tf_min": str(bound).replace("Abs(", "abs(")}))
        return
    TF = datum(tf)
    co = J.cubic_coeffs(d["q0"], d["qf"], TF - d["t0"], d["v0"], d["vf"])
    emit_symbolic(co, d["t0"], i18n.t("tp.cubic"), time=time)
