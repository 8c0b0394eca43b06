"""Feedback: recognise a typical mistake by comparing the answer with known wrong variants.

Each kind declares its rules (:mod:`robocalc.checker.kinds`, ``Kind.rules``): a rule builds a
wrong-but-typical variant of the key (transposed, inverse, one sign flipped, degrees for radians,
another Euler convention, θ + 180° from atan instead of atan2, ...) and tests the student's value
against it with the kind's own comparison; the first match names the mistake. The bank may add
its own variants as ``alternatives`` (name -> value computed by an operation, e.g.
``{"reversed order": M2·M1}``); those are tried first.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker import kinds
from robocalc.checker.kinds.base import Finding, plain

__all__ = ["Finding", "diagnose", "RULE_CODES"]


def diagnose(kind: str, s: Any, t: Any, ctx) -> Finding | None:
    """The named mistake that explains ``s`` (student) against key ``t``, or None."""
    probe = plain(ctx)

    def same(cand: Any, as_kind: str | None = None) -> bool:
        return kinds.matches(as_kind or kind, s, cand, probe)

    alts = ctx.get_alternatives() if hasattr(ctx, "get_alternatives") else {}
    for name, val in alts.items():
        try:
            if same(val):
                return Finding(f"alt.{_slug(name)}", i18n.t("fb.alternative", name=name))
        except Exception:  # a malformed alternative from the bank never breaks grading
            continue
    k = kinds.REGISTRY.get(kind)
    for rule in (k.rules if k is not None else ()):
        try:
            f = rule(s, t, same, ctx)
        except (ValueError, TypeError, np.linalg.LinAlgError, IndexError):
            f = None
        if f is not None:
            return f
    return None


def _slug(name: str) -> str:
    return re.sub(r"_+", "_", "".join(c if c.isalnum() else "_" for c in str(name).lower())).strip("_") or "alt"


#: every code a built-in rule can name (each rule declares its own, ``@rule(...)``)
RULE_CODES = sorted({c for k in kinds.REGISTRY.values() for r in k.rules for c in r.codes})


i18n.register({
    "fb.alternative": {"en": "this is the value for: {name}", "mk": "ова е вредноста за: {name}"},
    # readable names (summary.csv's mistake_names, robocalc.checker.gradebook) of the codes named
    # here and in robocalc.checker.compare
    "gb.m.angles.inverse": {"en": "the angles of Rᵀ (the inverse rotation)", "mk": "аглите на Rᵀ (инверзната ротација)"},
    "gb.m.book.printed": {"en": "the book's printed (wrong) answer", "mk": "отпечатениот (погрешен) одговор од книгата"},
    "gb.m.book.misprint": {"en": "computed from the book's misprinted data", "mk": "пресметано од погрешно отпечатените податоци"},
    "gb.m.near_miss": {"en": "a near miss (rounded too early)", "mk": "за малку (прерано заокружено)"},
    "gb.m.set.excluded": {"en": "a solution the exercise excludes", "mk": "решение што задачата го исклучува"},
})
