"""Grading one value: parse it as its kind, compare it with the key (the registry,
:mod:`robocalc.checker.kinds`), and name the mistake of a wrong answer (:mod:`.feedback`).

Every comparison returns a :class:`~robocalc.checker.verdict.Verdict` whose message names the
metric, the error and the threshold (tolerances: :mod:`robocalc.checker.kinds.base`).
"""

from __future__ import annotations

from typing import Any

from robocalc import i18n
from robocalc.checker import feedback, kinds
from robocalc.checker.kinds import Ctx
from robocalc.checker.verdict import Verdict, invalid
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


def compare(kind: str, s: Any, t: Any, ctx: Ctx) -> Verdict:
    """Compare the student's parsed value ``s`` with the key ``t`` (same kind), with feedback."""
    k = kinds.REGISTRY.get(kind)
    if k is None:
        return invalid(i18n.t("chk.unknown_kind", kind=kind))
    v = k.compare(s, t, ctx)
    soft = v.details.pop("_soft_hint", False)     # a generic hint a named mistake may replace
    unmatched = v.details.pop("_unmatched", None)  # elements of a set that match no key
    if v.status in ("incorrect", "partial") and (not v.hint or soft):
        f = feedback.diagnose(kind, s, t, ctx)
        if f is not None:
            v.hint, v.code = f.message, f.code
            v.details["mistake"] = f.code
        elif not v.hint:
            v.hint = _hints(ctx)
    if unmatched:
        # name the mistake of the first unmatched element a rule recognises
        el, items = unmatched
        for label, si, open_keys in items:
            f = next((f for f in (feedback.diagnose(el, si, tj, Ctx(ctx.part, None)) for tj in open_keys)
                      if f is not None), None)
            if f is not None:
                v.hint += f"; {label}: {f.message}"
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
