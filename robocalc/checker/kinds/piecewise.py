"""``piecewise``: a piecewise-polynomial answer (chapter 5: examples 5.3, 5.5, exercises 5.4, 5.10).

The student writes one coefficient list per segment, ascending (a0, a1, …, the book's C of
(5.50)), in local time τ = t − t_j (the book's) or global t (``{ time = "global", segments = [...] }``);
a coefficient may be an expression in the exercise's symbols (read by the safe parser, never
evaluated as code). The key is not a set of coefficients but the exercise's **conditions**
(boundary values, via positions, continuity at the joins: core.piecewise) and the degrees asked:
an answer is correct when it meets every condition — checked numerically at seeded random values of
the symbols — within the degrees, so that another split (cubic+cubic for example 5.5, where the book
has 4+2) is recognised; the verdict says whether its maximum degree is the least possible. A
condition not met is named.
"""

from __future__ import annotations

import math
import zlib
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker.kinds.base import AnswerError, Ctx, Kind, _parsing, _text
from robocalc.checker.verdict import Verdict, invalid, num

MAX_SEGMENTS = 12
MAX_COEFFS = 16
POINTS = 12


def _names(ctx: Ctx) -> list[str]:
    v = ctx.opt("variables", None)
    return sorted(str(k) for k in v) if isinstance(v, dict) else []


def _node(x: Any, names: list[str]):
    p = _parsing()
    if isinstance(x, bool) or not isinstance(x, (int, float, str)):
        raise AnswerError(i18n.t("chk.bad_type", got=type(x).__name__))
    return p.parse_expression(_text(x), symbols=names)


def _bracketed(text: str) -> str | None:
    text = text.strip()
    return text[1:-1] if text.startswith("[") and text.endswith("]") else None


def _rows_of_text(text: str) -> list:
    """``"[[0, 0, 3/7], [3/7, 6/7, 0, -2/7]]"`` → lists of coefficient texts (split only; the
    parser reads each coefficient)."""
    split = _parsing().split_top_level
    inner = _bracketed(text)
    if inner is None:
        raise AnswerError(i18n.t("chk.pw_form"))
    rows = split(inner)
    if rows and all(_bracketed(r) is not None for r in rows):
        return [split(_bracketed(r)) for r in rows]
    return [rows]


def parse_piecewise(raw: Any, ctx: Ctx) -> dict:
    """{"time": "local" | "global", "segments": [[node, …], …]}."""
    time = str(ctx.opt("time", "local"))
    if isinstance(raw, str):
        raw = _rows_of_text(_text(raw))
    segs = raw
    if isinstance(raw, dict):
        unknown = set(raw) - {"time", "segments"}
        if unknown or "segments" not in raw:
            raise AnswerError(i18n.t("chk.pw_form"))
        time = str(raw.get("time", time)).strip().lower()
        segs = raw["segments"]
    if time not in ("local", "global"):
        raise AnswerError(i18n.t("chk.pw_time", got=time))
    if not isinstance(segs, (list, tuple)) or not segs:
        raise AnswerError(i18n.t("chk.pw_form"))
    if not any(isinstance(s, (list, tuple)) for s in segs):
        segs = [segs]                          # one segment written as one list
    if len(segs) > MAX_SEGMENTS or any(not isinstance(s, (list, tuple)) or not s or len(s) > MAX_COEFFS
                                       for s in segs):
        raise AnswerError(i18n.t("chk.pw_form"))
    names = _names(ctx)
    return {"time": time, "segments": [[_node(x, names) for x in s] for s in segs]}


# ---------------------------------------------------------------- evaluation at sample points

def _env(ctx: Ctx, n: int, round_: int) -> dict[str, np.ndarray]:
    v = ctx.opt("variables", None) or {}
    seed = zlib.crc32(f"{getattr(ctx.part, 'id', '')}:piecewise".encode())
    rng = np.random.default_rng([seed, round_])
    env = {}
    for name in sorted(v):
        dom = v[name]
        lo, hi = (float(dom[0]), float(dom[1])) if isinstance(dom, (list, tuple)) and len(dom) == 2 else (0.5, 2.0)
        env[name] = lo + (hi - lo) * rng.random(n)
    return env


def _ev(node, env, n) -> np.ndarray:
    v = _parsing().evaluate(node, env, strict=False)
    return np.broadcast_to(np.asarray(v, dtype=float), (n,)).astype(float)


def _local(segments: list[list[np.ndarray]], time: str, starts: list[np.ndarray]) -> list[list[np.ndarray]]:
    if time == "local":
        return segments
    from robocalc.core.trajectory import shift_coeffs

    return [shift_coeffs(c, -t0) for c, t0 in zip(segments, starts)]


_KEY_NODES: dict[tuple, tuple[dict, dict]] = {}


def _key_nodes(t: dict, ctx: Ctx) -> dict:
    """The key's durations and condition values parsed once (keys repeat across students)."""
    names = _names(ctx)
    k = (id(t), tuple(names))
    hit = _KEY_NODES.get(k)
    if hit is None or hit[0] is not t:
        if len(_KEY_NODES) > 1000:
            _KEY_NODES.clear()
        p = _parsing()
        hit = _KEY_NODES[k] = (t, {"durations": [p.parse_expression(str(d), symbols=names) for d in t["durations"]],
                    "t0": p.parse_expression(str(t.get("t0", "0")), symbols=names),
                    "values": [p.parse_expression(str(c["value"]), symbols=names) for c in t["conditions"]]})
    return hit[1]


def _degree(coeffs: list[np.ndarray]) -> int:
    scale = 1.0 + max(float(np.max(np.abs(c))) for c in coeffs)
    d = 0
    for i, c in enumerate(coeffs):
        if np.any(np.abs(c) > 1e-9 * scale):
            d = i
    return d


def _split_text(degs) -> str:
    return "+".join(str(d) for d in degs)


def _row_value(coeffs: list[np.ndarray], order: int, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """q⁽ᵒʳᵈᵉʳ⁾(τ) and Σ|terms| (the scale of the residual)."""
    from robocalc.core.trajectory import falling

    val = np.zeros_like(tau)
    mag = np.zeros_like(tau)
    for i, c in enumerate(coeffs):
        if i < order:
            continue
        term = falling(i, order) * c * tau ** (i - order)
        val = val + term
        mag = mag + np.abs(term)
    return val, mag


def _cmp_answers(s: dict, t: dict, ctx: Ctx) -> Verdict:
    """Two answers (the book's printed one, a typical mistake): the same polynomials."""
    ok = s["time"] == t.get("time", "local") and len(s["segments"]) == len(t["segments"])
    if ok:
        names = _names(ctx)
        t = {"segments": [[x if not isinstance(x, (str, int, float)) else _node(x, names) for x in seg]
                          for seg in t["segments"]]}
        env = _env(ctx, POINTS, 0)
        atol, rtol = ctx.tol("atol", 1e-3), ctx.tol("rtol", 1e-3)
        for a, b in zip(s["segments"], t["segments"]):
            n = max(len(a), len(b))
            for i in range(n):
                x = _ev(a[i], env, POINTS) if i < len(a) else np.zeros(POINTS)
                y = _ev(b[i], env, POINTS) if i < len(b) else np.zeros(POINTS)
                if not np.all(np.abs(x - y) <= atol + rtol * np.abs(y)):
                    ok = False
    return Verdict("correct" if ok else "incorrect", 1.0 if ok else 0.0, "")


def cmp_piecewise(s: dict, t: dict, ctx: Ctx) -> Verdict:
    if "conditions" not in t:
        return _cmp_answers(s, t, ctx)
    nseg = int(t["segments"])
    if len(s["segments"]) != nseg:
        return invalid(i18n.t("chk.pw_segments", want=nseg, got=len(s["segments"])), code="pw.segments")
    kn = _key_nodes(t, ctx)
    atol, rtol = ctx.tol("atol", 1e-3), ctx.tol("rtol", 1e-3)
    env = _env(ctx, POINTS, 0)
    dur = [_ev(d, env, POINTS) for d in kn["durations"]]
    t0 = _ev(kn["t0"], env, POINTS)
    starts = [t0 + sum(dur[:j], np.zeros(POINTS)) for j in range(nseg)]
    coeffs = [[_ev(x, env, POINTS) for x in seg] for seg in s["segments"]]
    if any(not np.all(np.isfinite(c)) for seg in coeffs for c in seg):
        return invalid(i18n.t("chk.pw_undefined"), code="pw.undefined")
    loc = _local(coeffs, s["time"], starts)
    failed, worst = [], None
    for cond, vnode in zip(t["conditions"], kn["values"]):
        val = _ev(vnode, env, POINTS)
        res = -val
        mag = np.abs(val)
        for seg, order, end, coef in cond["terms"]:
            tau = dur[seg] if end else np.zeros(POINTS)
            v, m = _row_value(loc[seg], order, tau)
            res = res + coef * v
            mag = mag + m
        bad = np.abs(res) > atol + rtol * mag
        if np.any(bad):
            i = int(np.flatnonzero(bad)[0])
            failed.append(cond["name"])
            if worst is None:
                worst = (cond["name"], float(res[i]), {k: float(v[i]) for k, v in env.items()})
    degs = [_degree(c) for c in loc]
    details = {"metric": "conditions", "error": len(failed), "threshold": 0, "near_miss": False,
               "degrees": degs, "conditions": failed}
    if failed:
        at = ", ".join(f"{k} = {num(v)}" for k, v in worst[2].items())
        msg = i18n.t("chk.pw_failed", n=len(failed), total=len(t["conditions"]), which="; ".join(failed[:6]),
                     res=num(abs(worst[1])), at=(" (" + at + ")") if at else "")
        return Verdict("incorrect", 0.0, msg, code="pw.condition", details=details)
    limits = t.get("degrees")
    if limits:
        over = [k + 1 for k, (d, lim) in enumerate(zip(degs, limits)) if d > int(lim)]
        if over:
            return Verdict("incorrect", 0.0, i18n.t("chk.pw_degree", segs=", ".join(map(str, over)),
                                                    want=_split_text(limits), got=_split_text(degs)),
                           code="pw.degree", details=details)
    total = sum(d + 1 for d in degs)
    if t.get("max_total") is not None and total > int(t["max_total"]):
        return Verdict("incorrect", 0.0, i18n.t("chk.pw_total", got=total, want=int(t["max_total"]),
                                                split=_split_text(degs)), code="pw.total", details=details)
    msg = i18n.t("chk.pw_ok", n=len(t["conditions"]), points=POINTS, split=_split_text(degs))
    least = t.get("min_max_degree")
    if least is not None:
        best = " / ".join(_split_text(x) for x in t.get("least_max_degree") or [])
        if max(degs) <= int(least):
            msg += "; " + i18n.t("chk.pw_minimal", d=least)
        else:
            msg += "; " + i18n.t("chk.pw_not_minimal", d=max(degs), least=least, best=best)
    details["minimal"] = least is None or max(degs) <= int(least)
    return Verdict("correct", 1.0, msg, details=details)


def _literal(value: Any, options: dict) -> Any:
    if not isinstance(value, dict) or "conditions" not in value:
        from robocalc.errors import InputError
        raise InputError("a piecewise key is a table with segments, durations and conditions (or an op)")
    return value


def _to_raw(value: Any, ctx: Ctx) -> Any:
    if isinstance(value, dict) and "reference" in value:
        return {"time": "local", "segments": [[str(x) for x in seg] for seg in value["reference"]]}
    if isinstance(value, dict) and "segments" in value and not isinstance(value["segments"], int):
        return {"time": value["time"], "segments": [[str(x) for x in seg] for seg in value["segments"]]}
    raise ValueError("no reference coefficients to write")


def _how(part) -> str:
    o = part.options or {}
    names = ", ".join(sorted((o.get("variables") or {}).keys())) or "—"
    return i18n.t("kind.fmt.piecewise", vars=names)


def _validate(part) -> list[str]:
    o = part.options or {}
    v = o.get("variables")
    problems = []
    if v is not None and not isinstance(v, dict):
        problems.append("piecewise: variables = { name = [lo, hi] }")
    elif isinstance(v, dict):
        for name, dom in v.items():
            if not (isinstance(dom, (list, tuple)) and len(dom) == 2 and float(dom[0]) < float(dom[1])):
                problems.append(f"piecewise: the domain of {name!r} must be [lo, hi] with lo < hi")
    if str(o.get("time", "local")) not in ("local", "global"):
        problems.append("piecewise: time is local or global")
    return problems


KINDS = (
    Kind("piecewise", parse_piecewise, cmp_piecewise, _literal, _to_raw, _how,
         {"en": "piecewise polynomial", "mk": "полином по делови"},
         ("the conditions (op `piecewise.conditions`): segments, durations, conditions, degrees asked",
          "`variables = { t1 = [lo, hi] }` (sampling domains of the symbols); `time = \"local\"` (default) or "
          "`\"global\"`; tolerance `atol`, `rtol` on each condition's residual",
          "`[[\"0\", \"0\", \"3/7\"], [\"3/7\", \"6/7\", 0, \"-2/7\"]]` (ascending, per segment) or "
          "`{ time = \"global\", segments = [...] }`"),
         element=False, validate=_validate),
)

i18n.register({
    "chk.pw_form": {"en": "a piecewise answer is one list of coefficients per segment (a0 first), "
                          "e.g. [[0, 0, 1], [1, 2, -1]], or { time = \"global\", segments = [...] }",
                    "mk": "одговорот по делови е по една листа коефициенти за секој сегмент (прво a0), "
                          "на пр. [[0, 0, 1], [1, 2, -1]], или { time = \"global\", segments = [...] }"},
    "chk.pw_time": {"en": "time is local or global, not {got!r}", "mk": "времето е local или global, а не {got!r}"},
    "chk.pw_segments": {"en": "{want} segments expected, you gave {got}",
                        "mk": "се очекуваат {want} сегменти, дадовте {got}"},
    "chk.pw_undefined": {"en": "a coefficient is undefined at the sample points",
                         "mk": "некој коефициент е недефиниран во точките за проверка"},
    "chk.pw_failed": {"en": "{n} of {total} conditions not met: {which} (off by {res}{at})",
                      "mk": "{n} од {total} услови не се исполнети: {which} (отстапување {res}{at})"},
    "chk.pw_degree": {"en": "segment {segs} has a higher degree than asked: {got}, at most {want}",
                      "mk": "сегментот {segs} има повисок степен од бараниот: {got}, најмногу {want}"},
    "chk.pw_total": {"en": "the conditions are met, but {split} has {got} coefficients: at most {want} "
                           "(one per condition) are asked",
                     "mk": "условите се исполнети, но {split} има {got} коефициенти: се бараат најмногу {want} "
                           "(по еден за секој услов)"},
    "chk.pw_ok": {"en": "meets all {n} conditions ({points} sample points), degrees {split}",
                  "mk": "ги исполнува сите {n} услови ({points} точки), степени {split}"},
    "chk.pw_minimal": {"en": "maximum degree {d}: the least possible", "mk": "максимален степен {d}: најмалиот можен"},
    "chk.pw_not_minimal": {"en": "maximum degree {d}; the least possible is {least} ({best})",
                           "mk": "максимален степен {d}; најмалиот можен е {least} ({best})"},
    "kind.fmt.piecewise": {"en": "one list of coefficients per segment, a0 first, in local time τ = t − t_j "
                                 "(or {{ time = \"global\", segments = [...] }}); expressions in {vars}",
                           "mk": "по една листа коефициенти за секој сегмент, прво a0, во локално време τ = t − t_j "
                                 "(или {{ time = \"global\", segments = [...] }}); изрази во {vars}"},
})
