"""Grading one value: parse it as its kind, compare it with the key (the registry,
:mod:`robocalc.checker.kinds`), and name the mistake of a wrong answer (:mod:`.feedback`).

Every comparison returns a :class:`~robocalc.checker.verdict.Verdict` whose message names the
metric, the error and the threshold (tolerances: :mod:`robocalc.checker.kinds.base`).

A wrong answer is explained, most specific first: the book's printed wrong answer (a part's
``printed``, docs/errata.md), a named mistake (the bank's ``alternatives``, the kind's rules), a
near miss (within 10× the tolerance: rounded too early), the part's first hint. A solution set
names the mistake of its first unmatched element the same way.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker import feedback, kinds
from robocalc.checker.kinds import Ctx
from robocalc.checker.kinds.base import Finding
from robocalc.checker.verdict import Verdict, invalid, num
from robocalc.errors import InputError


def _hints(ctx: Ctx) -> str:
    """The part's first hint (in the current language): the last resort for a wrong answer."""
    h = getattr(ctx.part, "hints", None)
    if isinstance(h, dict):
        lst = h.get(i18n.get_lang()) or h.get("en") or []
        if isinstance(lst, str):
            return lst
        return lst[0] if lst else ""
    if isinstance(h, (list, tuple)) and h:
        return str(h[0])
    return ""


def _lang(v: Any) -> str:
    if isinstance(v, dict):
        return str(v.get(i18n.get_lang()) or v.get("en") or "")
    return str(v or "")


# ---------------------------------------------------------------- the book's printed answer (errata)

#: a part's fields naming what the book prints, and the message of each: ``printed`` is the
#: book's printed answer where it is wrong; ``misprint`` what the book's misprinted data give
#: (its printed answer being right), e.g. example 2.7 from the misprinted column of (2.70)
BOOK_FIELDS = {"printed": "fb.printed", "misprint": "fb.misprint"}

_PRINTED: dict[tuple, tuple[Any, Any]] = {}      # (id(part), field) -> (part, parsed answer or None)


def printed_value(kind: str, part: Any, field: str = "printed") -> Any:
    """The part's ``printed`` (or ``misprint``) answer read as ``kind``, or None. Written as an
    answer (as in answers/book.toml), so it is read by the kind's own reader."""
    spec = (getattr(part, "options", None) or {}).get(field)
    if not isinstance(spec, dict) or "answer" not in spec:
        return None
    hit = _PRINTED.get((id(part), field))
    if hit is None or hit[0] is not part:
        try:
            val = kinds.parse(kind, spec["answer"], Ctx(part, spec["answer"]))
        except (InputError, ValueError, TypeError):     # a malformed field never breaks grading
            val = None
        hit = _PRINTED[(id(part), field)] = (part, val)
    return hit[1]


def printed_finding(part: Any, field: str = "printed") -> Finding:
    """"This is the book's printed answer, which is wrong: see docs/errata.md#… — why"."""
    spec = part.options[field]
    return Finding(f"book.{field}", i18n.t(BOOK_FIELDS[field], anchor=str(spec.get("errata", "")),
                                           why=_lang(spec.get("why"))))


def same(kind: str, s: Any, p: Any, ctx: Ctx) -> bool:
    """``s`` is the value ``p`` as ``kind`` compares them; a value the kind refuses whatever the
    key (the book's left-handed frame (2.26) is no rotation) is ``p`` when its entries are."""
    if kinds.matches(kind, s, p, ctx):
        return True
    if kind in ("rotation", "transform"):
        return kinds.matches("matrix", s, p, ctx)
    if kind == "solution_set" and isinstance(s, list) and isinstance(p, list) and len(s) == len(p):
        from robocalc.checker.kinds.sets import max_matching

        el, probe = str(ctx.opt("element", "vector")), Ctx(ctx.part, None)
        return all(i >= 0 for i in max_matching([[same(el, a, b, probe) for b in p] for a in s]))
    return False


def _book_finding(kind: str, s: Any, ctx: Ctx) -> Finding | None:
    for field in BOOK_FIELDS:
        p = printed_value(kind, ctx.part, field)
        if p is not None and same(kind, s, p, Ctx(ctx.part, ctx.raw)):
            return printed_finding(ctx.part, field)
    return None


# ---------------------------------------------------------------- near miss

def near_miss_hint(v: Verdict) -> str | None:
    """How near a near miss is (error / tolerance) and its usual cause, or None."""
    d = v.details
    if not d.get("near_miss"):
        return None
    try:
        ratio = float(d["error"]) / float(d["threshold"])
    except (KeyError, TypeError, ValueError, ZeroDivisionError):
        return None
    if not np.isfinite(ratio) or ratio <= 1:
        return None
    return i18n.t("fb.near_miss", metric=str(d.get("metric", "")), ratio=num(ratio))


# ---------------------------------------------------------------- one element of a solution set

_WRONG: dict[tuple[int, int], tuple[Any, Any, list]] = {}   # the same for every student: cached


def _wrong_elements(el: str, values: Any, keys: Any, part: Any) -> list:
    """The elements of ``values`` (a list) that are no branch of the key ``keys``."""
    if not isinstance(values, (list, tuple)):
        return []
    hit = _WRONG.get((id(values), id(keys)))
    if hit is None or hit[0] is not values or hit[1] is not keys:
        probe = Ctx(part, None)
        wrong = [a for a in values if not any(kinds.matches(el, a, tj, probe) for tj in keys)]
        hit = _WRONG[(id(values), id(keys))] = (values, keys, wrong)
    return hit[2]


def element_finding(el: str, si: Any, open_keys: list, keys: Any, ctx: Ctx) -> Finding | None:
    """The mistake of one unmatched element ``si`` of a solution set: one of the book's printed
    wrong elements, an element of a set-valued typical mistake (``alternatives``, with its
    ``message``), a rule of the element kind against the keys no answer matched, a near miss."""
    part, probe = ctx.part, Ctx(ctx.part, None)
    for field in BOOK_FIELDS:
        if any(same(el, si, a, probe)
               for a in _wrong_elements(el, printed_value("solution_set", part, field), keys, part)):
            return printed_finding(part, field)
    specs = (getattr(part, "options", None) or {}).get("alternatives") or {}
    for name, val in ctx.get_alternatives().items():
        try:
            if any(same(el, si, a, probe) for a in _wrong_elements(el, val, keys, part)):
                msg = _lang((specs.get(name) or {}).get("message")) if isinstance(specs.get(name), dict) else ""
                return Finding(f"alt.{feedback._slug(name)}", msg or i18n.t("fb.alternative", name=name))
        except Exception:  # a malformed alternative from the bank never breaks grading
            continue
    for tj in open_keys:
        f = feedback.diagnose(el, si, tj, probe)
        if f is not None:
            return f
    el_kind = kinds.REGISTRY.get(el)
    for tj in open_keys:
        try:
            hint = near_miss_hint(el_kind.compare(si, tj, probe)) if el_kind else None
        except (ValueError, TypeError, np.linalg.LinAlgError):
            hint = None
        if hint:
            return Finding("near_miss", hint)
    return None


# ---------------------------------------------------------------- compare

def compare(kind: str, s: Any, t: Any, ctx: Ctx) -> Verdict:
    """Compare the student's parsed value ``s`` with the key ``t`` (same kind), with feedback."""
    k = kinds.REGISTRY.get(kind)
    if k is None:
        return invalid(i18n.t("chk.unknown_kind", kind=kind))
    v = k.compare(s, t, ctx)
    soft = v.details.pop("_soft_hint", False)     # a generic hint a named mistake may replace
    unmatched = v.details.pop("_unmatched", None)  # elements of a set that match no key
    if v.status not in ("incorrect", "partial"):
        return v
    f = _book_finding(kind, s, ctx)
    if f is not None:
        # the book's own wrong answer: say so and where the errata explain it, before anything else
        v.hint = f.message + (f"; {v.hint}" if kind == "solution_set" and v.hint else "")
        v.code = v.details["mistake"] = f.code
        return v
    if not v.hint or soft:
        f = feedback.diagnose(kind, s, t, ctx)
        near = near_miss_hint(v) if f is None else None
        if f is not None:
            v.hint, v.code = f.message, f.code
            v.details["mistake"] = f.code
        elif near:
            # a generic hint ("only the translation is wrong") stays: it says which part is near
            v.hint, v.code = (f"{v.hint}; {near}" if v.hint else near), "near_miss"
            v.details["mistake"] = "near_miss"
        elif not v.hint:
            v.hint = _hints(ctx)
    if unmatched:
        # name the mistake of the first unmatched element a rule recognises
        el, items = unmatched
        for label, si, open_keys in items:
            f = element_finding(el, si, open_keys, t, ctx)
            if f is not None:
                v.hint += f"; {label}: {f.message}"
                if f.code.startswith("book."):
                    v.code = v.details["mistake"] = f.code
                break
    return v


def grade_value(kind: str, raw: Any, key: Any, ctx: Ctx) -> Verdict:
    """Parse ``raw`` as ``kind`` and compare it with ``key``; unreadable input → ``invalid``."""
    from robocalc.errors import LimitError

    try:
        s = kinds.parse(kind, raw, ctx)
    except LimitError as e:
        return invalid(i18n.t("chk.limit", msg=str(e)), code="limit")
    except InputError as e:
        return invalid(str(e), hint=i18n.t("chk.fix_format"), code="invalid")
    except RecursionError:
        return invalid(i18n.t("chk.too_deep"), code="limit")
    except (ValueError, TypeError, OverflowError) as e:
        return invalid(f"{type(e).__name__}: {e}", hint=i18n.t("chk.fix_format"), code="invalid")
    return compare(kind, s, key, ctx)


i18n.register({
    "fb.printed": {"en": "this is the book's printed answer, which is wrong: see docs/errata.md#{anchor} — {why}",
                   "mk": "ова е одговорот отпечатен во книгата, кој е погрешен: видете docs/errata.md#{anchor} — {why}"},
    "fb.misprint": {"en": "this is what the book's misprinted data give: see docs/errata.md#{anchor} — {why}",
                    "mk": "ова го даваат погрешно отпечатените податоци во книгата: видете docs/errata.md#{anchor} — {why}"},
    "fb.near_miss": {"en": "a near miss ({metric} is {ratio}× the tolerance): probably rounded too early — "
                           "keep 4 or more significant digits in intermediate steps",
                     "mk": "за малку ({metric} е {ratio}× од толеранцијата): веројатно е заокружено прерано — "
                           "чувајте 4 или повеќе значајни цифри во меѓучекорите"},
})
