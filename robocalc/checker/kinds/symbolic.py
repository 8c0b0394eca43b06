"""Expressions: ``symbolic`` and ``symbolic_matrix``, equivalent to the key by evaluation at
seeded random points of the part's ``variables`` (sympy only for the optional ``prove``)."""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker.kinds.base import AnswerError, Ctx, Kind, _matrix_names, _parsing, _text
from robocalc.checker.verdict import Verdict, invalid, num
from robocalc.errors import InputError


SYM_POINTS = 12
_SPECIAL = (0.0, math.pi / 2, -math.pi / 2, math.pi)


def _canon(name: str, shorthand: bool) -> str | None:
    if not shorthand:
        return name
    from robocalc.parsing.shorthand import canonical
    c = canonical(name)
    return c if isinstance(c, str) else None


_DOMAINS: dict[int, tuple[Any, dict[str, Any]]] = {}


def _sym_domains(ctx: Ctx) -> dict[str, Any]:
    """{canonical name: [lo, hi] | "angle" | "length" ...} declared by the part (cached per part)."""
    hit = _DOMAINS.get(id(ctx.part))
    if hit is not None and hit[0] is ctx.part:
        return hit[1]
    out = _names_table(ctx.opt("variables", None), bool(ctx.opt("shorthand", True)))
    _DOMAINS[id(ctx.part)] = (ctx.part, out)
    return out


def _names_table(v: Any, shorthand: bool) -> dict[str, Any]:
    """{canonical name: value} of a ``variables``/``parametrise``/``parameters`` table."""
    out: dict[str, Any] = {}
    if isinstance(v, dict):
        items = v.items()
    elif isinstance(v, (list, tuple)):
        items = ((n, None) for n in v)
    else:
        return out
    for name, dom in items:
        c = _canon(str(name), shorthand)
        if c:
            out[c] = dom
    return out


# ---------------------------------------------------------------- constrained domains (issue 8 item 4)
# The symbols a student writes are not always independent: n = (C12, S12) of ex. 2.6 is a unit
# vector, and an answer right only on the unit circle (2·atan(ny/(1 + nx))) is right. A part may
# give such symbols as expressions of hidden parameters, ``parametrise = { nx = "cos(u)", ny =
# "sin(u)" }`` with ``parameters = { u = "angle" }``; the sampler draws the parameters and
# evaluates the expressions (robocalc's own parser, never sympify).

_KNOWN_DOMAINS = ("angle", "length", "mass", "positive")
_PARAM_OPTION = "parametrise"
_MISSPELT = ("parametrize", "parameterise", "parameterize", "parametrisation", "parametrization",
             "parameter", "params")


def _plan_problems(part) -> tuple[dict[str, Any], dict[str, Any], list[str]]:
    """({parametrised name: node}, {parameter: domain}, [problem]) of a part's options."""
    from robocalc.checker.kinds.base import opt

    shorthand = bool(opt(part, "shorthand", True))
    doms = _names_table(opt(part, "variables", None), shorthand)
    raw_par = opt(part, _PARAM_OPTION, None)
    raw_prm = opt(part, "parameters", None)
    problems: list[str] = []
    derived: dict[str, Any] = {}
    if raw_par is None and raw_prm is None:
        return derived, {}, problems
    if raw_par is not None and not isinstance(raw_par, dict):
        problems.append(f"{_PARAM_OPTION} must be a table {{name = \"expression\"}}")
        raw_par = {}
    if raw_prm is not None and not isinstance(raw_prm, dict):
        problems.append("parameters must be a table {name = domain}")
        raw_prm = {}
    params = _names_table(raw_prm or {}, shorthand)
    for name in params:
        if name in doms:
            problems.append(f"parameter {name!r} is also a variable: a parameter is hidden from the "
                            f"student, so give it another name")
    free = sorted((set(doms) - set(_names_table(raw_par or {}, shorthand))) | set(params))
    p = _parsing()
    for raw_name, text in (raw_par or {}).items():
        name = _canon(str(raw_name), shorthand)
        if name not in doms:
            problems.append(f"{_PARAM_OPTION} names {raw_name!r}, which is not in variables "
                            f"({', '.join(sorted(doms)) or 'none'})")
            continue
        if not isinstance(text, str):
            problems.append(f"{_PARAM_OPTION}.{raw_name} must be an expression (a string), "
                            f"not {type(text).__name__}")
            continue
        try:
            derived[name] = p.parse_expression(text, symbols=free, shorthand=shorthand)
        except InputError as e:
            problems.append(f"{_PARAM_OPTION}.{raw_name} = {text!r}: {e} (it may use the parameters "
                            f"and the variables that are not parametrised: {', '.join(free) or 'none'})")
    if raw_par and not params:
        problems.append(f"{_PARAM_OPTION} needs parameters = {{name = domain}} (e.g. u = \"angle\")")
    used = set().union(*[p.free_symbols(n) for n in derived.values()]) if derived else set()
    for name in params:
        if name not in used:
            problems.append(f"parameter {name!r} is used by no {_PARAM_OPTION} expression")
    return derived, params, problems


_PLANS: dict[int, tuple[Any, dict[str, Any], dict[str, Any]]] = {}


def _plan(ctx: Ctx) -> tuple[dict[str, Any], dict[str, Any]]:
    """({parametrised name: node}, {parameter: domain}) of the part (cached per part)."""
    hit = _PLANS.get(id(ctx.part))
    if hit is not None and hit[0] is ctx.part:
        return hit[1], hit[2]
    derived, params, problems = _plan_problems(ctx.part)
    if problems:       # the bank's validation says so first; an unchecked file is not graded
        raise ValueError(f"{_PARAM_OPTION}: {problems[0]}")
    _PLANS[id(ctx.part)] = (ctx.part, derived, params)
    return derived, params


def _domain_problem(name: str, dom: Any) -> str | None:
    if dom is None or (isinstance(dom, str) and dom.lower() in _KNOWN_DOMAINS):
        return None
    if isinstance(dom, (list, tuple)) and len(dom) == 2:
        try:
            lo, hi = float(dom[0]), float(dom[1])
        except (TypeError, ValueError):
            lo = hi = math.nan
        if lo < hi:
            return None
    return (f"domain of {name!r} is {dom!r}: write [lo, hi] with lo < hi or one of "
            f"{', '.join(repr(k) for k in _KNOWN_DOMAINS)}")


def _sym_resolver(ctx: Ctx):
    doms = _sym_domains(ctx)
    return sorted(doms) if doms else None


_KEY_NODES: dict[tuple, Any] = {}


def _sym_node(text: str, ctx: Ctx, cache: bool = False):
    p = _parsing()
    names = _sym_resolver(ctx)
    shorthand = bool(ctx.opt("shorthand", True))
    if not cache:
        return p.parse_expression(text, symbols=names, shorthand=shorthand)
    k = (text, tuple(names) if names else None, shorthand)
    node = _KEY_NODES.get(k)
    if node is None:
        if len(_KEY_NODES) > 20_000:
            _KEY_NODES.clear()
        node = _KEY_NODES[k] = p.parse_expression(text, symbols=names, shorthand=shorthand)
    return node


def parse_symbolic(raw: Any, ctx: Ctx):
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        raw = _text(raw)
    if not isinstance(raw, str):
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    return _sym_node(_text(raw), ctx)


def parse_symbolic_matrix(raw: Any, ctx: Ctx) -> list[list[Any]]:
    if isinstance(raw, str):
        from robocalc.parsing.expr import parse_rows, symbol_resolver
        from robocalc.parsing.nodes import ListVal

        resolve = symbol_resolver(_sym_resolver(ctx), bool(ctx.opt("shorthand", True)))
        rows = parse_rows(_text(raw), resolve)
        if len(rows) == 1 and all(isinstance(x, ListVal) for x in rows[0]):
            rows = [x.rows[0] if len(x.rows) == 1 else sum(x.rows, []) for x in rows[0]]
        if any(isinstance(x, ListVal) for r in rows for x in r):
            raise AnswerError(i18n.t("chk.sym_matrix_form"))
        grid = rows
    elif isinstance(raw, (list, tuple)):
        rows = [r if isinstance(r, (list, tuple)) else [r] for r in raw]
        grid = [[parse_symbolic(x, ctx) for x in r] for r in rows]
    else:
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    if not grid or len({len(r) for r in grid}) != 1:
        raise AnswerError(i18n.t("chk.ragged"))
    return [list(r) for r in grid]


def _domain(name: str, dom: Any) -> tuple[float, float, bool]:
    """(lo, hi, is_angle) of a variable."""
    if isinstance(dom, (list, tuple)) and len(dom) == 2:
        lo, hi = float(dom[0]), float(dom[1])
        return lo, hi, False
    kind = str(dom).lower() if isinstance(dom, str) else ""
    if kind == "angle" or (not kind and re.fullmatch(r"(theta|alpha|phi|psi|beta|gamma)\d*", name)):
        return -math.pi, math.pi, True
    if kind in ("length", "mass", "positive") or (not kind and re.fullmatch(r"[lLdamr]\d*|m\d*", name)):
        return 0.2, 2.0, False
    return -2.0, 2.0, False


def _points(names: list[str], doms: dict[str, Any], n: int, seed: int, round_: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng([seed, round_])
    env = {}
    for j, name in enumerate(names):
        lo, hi, is_angle = _domain(name, doms.get(name))
        if is_angle:
            # one point per quadrant per angle (stratified), then a few special angles
            q = (np.arange(n) + j) % 4
            x = -math.pi + (q + rng.random(n)) * (math.pi / 2)
            if round_ == 0 and n > 8:
                x[-len(_SPECIAL):] = np.roll(_SPECIAL, j)
        else:
            x = lo + (hi - lo) * rng.random(n)
        env[name] = x
    return env


def _sample(names: list[str], doms: dict[str, Any], derived: dict[str, Any], params: dict[str, Any],
            n: int, seed: int, round_: int) -> dict[str, np.ndarray]:
    """Values of ``names`` at ``n`` seeded points; a parametrised name is its expression at drawn
    parameters, so the points lie on the declared domain (the unit circle of ex. 2.6)."""
    used = [nm for nm in names if nm in derived]
    if not used:
        return _points(names, doms, n, seed, round_)
    p = _parsing()
    inputs = set(params).union(*[p.free_symbols(derived[nm]) for nm in derived])
    drawn = sorted((set(names) - set(derived)) | inputs)
    env = _points(drawn, {**doms, **params}, n, seed, round_)
    for nm in used:
        env[nm] = _eval(derived[nm], env, n)
    return env


def _seed(ctx: Ctx) -> int:
    import zlib
    pid = f"{getattr(ctx.part, 'id', '')}:{getattr(ctx.part, 'kind', '')}"
    return zlib.crc32(pid.encode())


def _eval(node, env, n):
    p = _parsing()
    v = p.evaluate(node, env, strict=False)
    return np.broadcast_to(np.asarray(v, dtype=float), (n,))


def _sym_compare_values(pairs: list[tuple[Any, Any]], ctx: Ctx):
    """Evaluate (student, key) node pairs at shared points: per pair (ok, bad_info) or None (undecided)."""
    p = _parsing()
    names = sorted(set().union(*[p.free_symbols(a) | p.free_symbols(b) for a, b in pairs]) if pairs else set())
    doms = _sym_domains(ctx)
    derived, params = _plan(ctx)
    rtol = ctx.tol("sym", 1e-8)
    need = int(ctx.opt("samples", SYM_POINTS))
    periodic = bool(ctx.opt("angle", False))    # an angle: θ + 2π is the same answer
    results = []
    for a, b in pairs:
        results.append({"ok": 0, "bad": None, "mismatch": None})
    done = [False] * len(pairs)
    for rnd in range(10):
        env = _sample(names, doms, derived, params, need, _seed(ctx), rnd)
        for k, (a, b) in enumerate(pairs):
            if done[k]:
                continue
            sv, tv = _eval(a, env, need), _eval(b, env, need)
            valid = np.isfinite(tv)
            bad_dom = valid & ~np.isfinite(sv)
            if bad_dom.any():
                i = int(np.flatnonzero(bad_dom)[0])
                results[k]["mismatch"] = ({nm: float(env[nm][i]) for nm in names}, float(tv[i]))
                done[k] = True
                continue
            diff = np.abs(sv - tv)
            if periodic:
                diff = np.abs(np.remainder(sv - tv + math.pi, 2 * math.pi) - math.pi)
            off = valid & (diff > rtol * (1 + np.abs(tv)))
            if off.any():
                i = int(np.flatnonzero(off)[0])
                pi_off = bool(np.all(np.abs(diff[off] - math.pi) < 1e-6))
                results[k]["bad"] = ({nm: float(env[nm][i]) for nm in names}, float(sv[i]), float(tv[i]),
                                     pi_off)
                done[k] = True
                continue
            results[k]["ok"] += int(valid.sum())
            if results[k]["ok"] >= need:
                done[k] = True
        if all(done):
            break
    return results, need


def _at(point: dict[str, float]) -> str:
    return ", ".join(f"{k} = {num(v)}" for k, v in point.items()) or "—"


def _sym_verdict(r: dict, need: int, ctx: Ctx) -> Verdict:
    if r["mismatch"] is not None:
        pt, tv = r["mismatch"]
        return Verdict("incorrect", 0.0, i18n.t("chk.sym_domain", at=_at(pt), want=num(tv)),
                       code="sym.domain", details={"metric": "points", "error": 1, "threshold": 0,
                                                   "near_miss": False, "counterexample": pt})
    if r["bad"] is not None:
        pt, sv, tv, pi_off = r["bad"]
        reveal = not bool(ctx.opt("hide_key", False))
        msg = i18n.t("chk.sym_counter", at=_at(pt), got=num(sv), want=num(tv) if reveal else "…")
        v = Verdict("incorrect", 0.0, msg, details={"metric": "|Δ| at a sample point", "error": abs(sv - tv),
                                                     "threshold": ctx.tol("sym", 1e-8) * (1 + abs(tv)),
                                                     "near_miss": False, "counterexample": pt})
        if pi_off:
            v.hint, v.code = i18n.t("chk.sym_atan"), "angle.atan"
        elif abs(tv) > 1e-9 and abs(sv - math.degrees(tv)) <= 1e-6 * (1 + abs(sv)):
            v.hint, v.code = i18n.t("chk.sym_degrees"), "unit.degrees"     # 90 for pi/2 (a D-H α)
        return v
    if r["ok"] < need:
        return Verdict("undecided", 0.0, i18n.t("chk.sym_points", n=r["ok"], need=need), code="sym.points")
    return Verdict("correct", 1.0, i18n.t("chk.sym_equiv", n=need),
                   details={"metric": "points", "error": 0, "threshold": 0, "near_miss": False})


def _key_node(t: Any, ctx: Ctx):
    if isinstance(t, str):
        return _sym_node(t, Ctx(ctx.part, None), cache=True)   # keys repeat across students
    return t


def _prove(a, b, seconds: float, subs: dict[str, Any] | None = None) -> bool | None:
    """Optional sympy proof of a − b = 0 within ``seconds`` (None = could not decide)."""
    from robocalc.checker.answers import deadline
    from robocalc.errors import LimitError
    try:
        with deadline(seconds):
            import sympy
            p = _parsing()
            d = p.to_sympy(a) - p.to_sympy(b)
            if subs:       # on the declared domain: nx -> cos(u), ...
                d = d.subs({sympy.Symbol(k): p.to_sympy(v) for k, v in subs.items()}, simultaneous=True)
            d = sympy.simplify(sympy.trigsimp(sympy.expand_trig(d)))
            return bool(d == 0) or None
    except (LimitError, RecursionError, TypeError, ValueError, InputError):
        return None


def _symbolic(s, t, ctx):
    tn = _key_node(t, ctx)
    res, need = _sym_compare_values([(s, tn)], ctx)
    v = _sym_verdict(res[0], need, ctx)
    if v.ok and ctx.opt("prove", False):
        if _prove(s, tn, float(ctx.opt("prove_seconds", 2.0)), _plan(ctx)[0]):
            v.message = i18n.t("chk.sym_proved")
    return v


def _symbolic_matrix(s, t, ctx):
    tn = [[_key_node(x, ctx) for x in row] for row in t]
    shape_t = (len(tn), len(tn[0]) if tn else 0)
    shape_s = (len(s), len(s[0]) if s else 0)
    if shape_s != shape_t:
        return invalid(i18n.t("chk.shape", want=f"{shape_t[0]}×{shape_t[1]}", got=f"{shape_s[0]}×{shape_s[1]}"),
                       code="shape")
    pairs = [(s[i][j], tn[i][j]) for i in range(shape_t[0]) for j in range(shape_t[1])]
    res, need = _sym_compare_values(pairs, ctx)
    verdicts = [_sym_verdict(r, need, ctx) for r in res]
    names = _matrix_names(shape_t)
    wrong = [names[k] for k, v in enumerate(verdicts) if v.status == "incorrect"]
    undecided = [names[k] for k, v in enumerate(verdicts) if v.status == "undecided"]
    details = {"metric": "entries", "error": len(wrong), "threshold": 0, "near_miss": False,
               "entries": wrong}
    if wrong:
        first = next(v for v in verdicts if v.status == "incorrect")
        msg = i18n.t("chk.wrong_entries", entries=", ".join(wrong[:8]), n=len(wrong), total=len(pairs))
        msg += f" — {names[[v.status for v in verdicts].index('incorrect')]}: {first.message}"
        details["counterexample"] = first.details.get("counterexample")
        return Verdict("incorrect", 0.0, msg, hint=first.hint, code=first.code or "sym.entries", details=details)
    if undecided:
        return Verdict("undecided", 0.0, i18n.t("chk.sym_points", n=0, need=need) + f" ({', '.join(undecided)})",
                       code="sym.points", details=details)
    return Verdict("correct", 1.0, i18n.t("chk.sym_matrix_equiv", k=len(pairs), n=need), details=details)


def _how(part) -> str:
    o = part.options or {}
    names = ", ".join(sorted((o.get("variables") or {}).keys()))
    s = i18n.t(f"kind.fmt.{part.kind}", vars=names)
    return s + (i18n.t("kind.fmt.shorthand") if o.get("shorthand") else "")


def _validate(part) -> list[str]:
    """The bank's check of ``variables``, ``parametrise`` and ``parameters``."""
    o = part.options or {}
    if not isinstance(o.get("variables"), dict):
        return [f"{part.kind} needs variables = {{name = domain}}"]
    problems = [f"unknown option {k!r}: did you mean {_PARAM_OPTION!r}?" for k in o if k in _MISSPELT]
    for table in ("variables", "parameters"):
        if isinstance(o.get(table), dict):
            problems += [msg for name, dom in o[table].items() if (msg := _domain_problem(str(name), dom))]
    derived, params, plan_problems = _plan_problems(part)
    problems += plan_problems
    if derived and not plan_problems:
        problems += _range_problems(part, derived, params)
    return problems


def _range_problems(part, derived: dict[str, Any], params: dict[str, Any]) -> list[str]:
    """A parametrisation must be defined at the drawn points and stay inside the ``[lo, hi]`` the
    part declares for the name (ex. 2.6: cos u, sin u in [−1, 1])."""
    doms = _names_table(part.options.get("variables"), bool(part.options.get("shorthand", True)))
    names = sorted(doms)
    out = []
    for rnd in range(2):
        env = _sample(names, doms, derived, params, SYM_POINTS, _seed(Ctx(part, None)), rnd)
        for nm in sorted(derived):
            v = env[nm]
            dom = doms.get(nm)
            if not np.all(np.isfinite(v)):
                out.append(f"{_PARAM_OPTION}.{nm} is undefined at some drawn points")
            elif isinstance(dom, (list, tuple)) and len(dom) == 2:
                lo, hi = float(dom[0]), float(dom[1])
                slack = 1e-9 * (1 + abs(lo) + abs(hi))
                if v.min() < lo - slack or v.max() > hi + slack:
                    out.append(f"{_PARAM_OPTION}.{nm} leaves its declared domain {list(dom)} "
                               f"(drawn values from {num(v.min())} to {num(v.max())})")
        if out:
            break
    return sorted(set(out))


KINDS = (
    Kind("symbolic", parse_symbolic, _symbolic, lambda v, o: str(v), lambda v, ctx: str(v), _how,
         {"en": "expression", "mk": "израз"},
         ("str in calculator syntax",
          "`variables = { x = [lo, hi] }` (sampling domains; `\"angle\"` = [−π, π], `\"length\"` = [0.2, 2]); "
          "`shorthand = true` (C1, S23, C234 allowed); `parametrise = { nx = \"cos(u)\", ny = \"sin(u)\" }` "
          "with `parameters = { u = \"angle\" }` (symbols that are not independent, e.g. a unit "
          "vector: the points lie on that domain); `angle = true` (the value is an angle: "
          "equal modulo 2π)", "`\"atan2(y, x)\"`"),
         element=False, validate=_validate),
    Kind("symbolic_matrix", parse_symbolic_matrix, _symbolic_matrix, lambda v, o: [[str(x) for x in row] for row in v],
         lambda v, ctx: [[str(x) for x in row] for row in v], _how,
         {"en": "matrix of expressions", "mk": "матрица од изрази"},
         ("list of lists of str", "as symbolic", "matrix of expressions"), element=False, validate=_validate),
)


i18n.register({
    "chk.sym_matrix_form": {"en": "a matrix of expressions: [c1 -s1; s1 c1] or an array of rows of strings",
                            "mk": "матрица од изрази: [c1 -s1; s1 c1] или низа редици од текстови"},
    "chk.ragged": {"en": "rows of different lengths", "mk": "редици со различна должина"},
    "chk.sym_domain": {"en": "undefined at {at}, where the expected value is {want}",
                       "mk": "недефинирано во {at}, каде очекуваната вредност е {want}"},
    "chk.sym_counter": {"en": "not equivalent: at {at}: yours = {got}, expected {want}",
                        "mk": "не е еквивалентно: во {at}: вашиот = {got}, очекувано {want}"},
    "chk.sym_atan": {"en": "off by π where the angle is in another quadrant: use atan2",
                     "mk": "разлика π во друг квадрант: користете atan2"},
    "chk.sym_degrees": {"en": "this looks like degrees: a bare number is radians here (write pi/2 or 90deg)",
                        "mk": "ова личи на степени: број без единица овде е во радијани (напишете pi/2 или 90deg)"},
    "chk.sym_points": {"en": "undecided: only {n} of {need} sample points are valid",
                       "mk": "неодлучено: само {n} од {need} точки се валидни"},
    "chk.sym_equiv": {"en": "equivalent (numerically, {n} points)", "mk": "еквивалентно (нумерички, {n} точки)"},
    "chk.sym_matrix_equiv": {"en": "all {k} entries equivalent (numerically, {n} points)",
                             "mk": "сите {k} елементи се еквивалентни (нумерички, {n} точки)"},
    "chk.sym_proved": {"en": "equivalent (proved)", "mk": "еквивалентно (докажано)"},
    "kind.fmt.symbolic": {"en": "an expression in {vars}", "mk": "израз во {vars}"},
    "kind.fmt.symbolic_matrix": {"en": "rows of expressions in {vars}, e.g. [[\"C1\", \"-S1\"], [\"S1\", \"C1\"]]",
                                 "mk": "редови изрази во {vars}, на пр. [[\"C1\", \"-S1\"], [\"S1\", \"C1\"]]"},
    "kind.fmt.shorthand": {"en": " (C1 = cos θ1, S23 = sin(θ2+θ3) allowed)", "mk": " (дозволено C1 = cos θ1, S23 = sin(θ2+θ3))"},
})
