"""Several valid solutions: ``solution_set`` (every branch of an inverse problem), its elements of
any kind that may be an element (``element = "angles"``, ``"joints"``, ``"vector"`` ...)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker.kinds.arrays import cmp_joints, convention
from robocalc.checker.kinds.base import (MAX_ELEMENTS, MAX_TEXT, AnswerError, Ctx, Kind, _parsing, wrap_angle)
from robocalc.checker.verdict import Verdict, invalid
from robocalc.errors import InputError


def _registry():
    from robocalc.checker import kinds

    return kinds


def _element(ctx: Ctx) -> str:
    return str(ctx.opt("element", "vector"))


def split_solutions(text: str) -> list[str]:
    """``"[35, 50, 0], [215, 130, 180]"`` or ``"[[35, 50, 0], [215, 130, 180]]"`` or
    ``"[35 50 0; 215 130 180]"`` -> one text per solution (units and expressions kept as written);
    ``[text]`` when the text is not several bracketed groups or rows."""
    body = text.strip()
    if body.startswith("[") and body.endswith("]") and _depth_zero_split(body[1:-1], ",;") and \
            all(x.strip().startswith("[") for x in _depth_zero_split(body[1:-1], ",;")):
        body = body[1:-1]                                  # [[...], [...]]
    groups = _depth_zero_split(body, ",;")
    if len(groups) > 1 and all(g.strip().startswith("[") for g in groups):
        return [g.strip() for g in groups]
    if body.startswith("[") and body.endswith("]") and ";" in body:
        rows = _depth_zero_split(body[1:-1], ";")          # MATLAB rows
        if len(rows) > 1:
            return [f"[{r.strip()}]" for r in rows]
    return [text]


def _depth_zero_split(text: str, seps: str) -> list[str]:
    # not strict: an unbalanced answer is reported by the parser that reads its pieces
    return _parsing().split_top_level(text, seps, strict=False)


def _parse_set(raw: Any, ctx: Ctx) -> list:
    reg = _registry()
    el = _element(ctx)
    if isinstance(raw, str):
        try:
            return [reg.parse(el, raw, Ctx(ctx.part, raw))]
        except InputError as e:
            vector_like = el in reg.REGISTRY and reg.REGISTRY[el].vector_like
            pieces = split_solutions(raw) if vector_like and len(raw) <= MAX_TEXT else [raw]
            if len(pieces) < 2:
                raise AnswerError(i18n.t("chk.element", i=1, msg=str(e))) from None
            raw = pieces                                   # all branches in one string
    if not isinstance(raw, (list, tuple)):
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    if len(raw) > MAX_ELEMENTS:
        raise AnswerError(i18n.t("chk.too_many", n=len(raw), max=MAX_ELEMENTS))
    out = []
    for i, r in enumerate(raw, 1):
        try:
            out.append(reg.parse(el, r, Ctx(ctx.part, r)))
        except InputError as e:
            raise AnswerError(i18n.t("chk.element", i=i, msg=str(e))) from None
    return out


def max_matching(adj: list[list[bool]]) -> list[int]:
    """Maximum bipartite matching (augmenting paths): ``match[j]`` = student index of key j, or -1."""
    n_s = len(adj)
    n_k = len(adj[0]) if adj else 0
    match = [-1] * n_k

    def augment(i: int, seen: list[bool]) -> bool:
        for j in range(n_k):
            if adj[i][j] and not seen[j]:
                seen[j] = True
                if match[j] < 0 or augment(match[j], seen):
                    match[j] = i
                    return True
        return False

    for i in range(n_s):
        augment(i, [False] * n_k)
    return match


def cmp_solution_set(s: list, t: list, ctx: Ctx) -> Verdict:
    reg = _registry()
    el = _element(ctx)
    el_kind = reg.REGISTRY.get(el)
    names_in = getattr(ctx.part, "branch_names", None)
    labels = list(names_in(i18n.get_lang()) if callable(names_in) else
                  (getattr(ctx.part, "labels", None) or ctx.opt("labels", []) or []))
    raws = ctx.raw if isinstance(ctx.raw, (list, tuple)) else \
        split_solutions(ctx.raw) if isinstance(ctx.raw, str) and len(s) > 1 else [ctx.raw]
    sub = [Ctx(ctx.part, raws[i] if len(raws) == len(s) else None) for i in range(len(s))]
    if t:
        # an element of the wrong shape is a format error, not an unmatched solution
        for i, si in enumerate(s):
            probe = el_kind.compare(si, t[0], sub[i]) if el_kind else None
            if probe is not None and probe.status == "invalid":
                return invalid(i18n.t("chk.element", i=i + 1, msg=probe.message), code=probe.code)
    dup = [False] * len(s)
    adj = [[reg.matches(el, si, tj, sub[i]) for tj in t] for i, si in enumerate(s)]
    if el == "angles" and convention(Ctx(ctx.part, None)) is not None:
        # every branch describes the same rotation, so a triple compared through its rotation
        # matches them all: the same triple given twice (mod 360°) is one answer, not two
        # branches, and a triple that is one branch angle by angle is matched to that branch
        # (the other one is the missing one); the rotation alone decides only for a triple that
        # is no branch angle by angle (another member of a gimbal-lock family)
        for i in range(len(s)):
            # the two triples of one rotation are ~180° apart: within 1° of each other is a repeat
            # (1e-9 of slack: 29.5° − 30.5° in radians is a hair over 1°, and must not depend on the last bit)
            dup[i] = any(not dup[k] and np.shape(s[k]) == np.shape(s[i]) and
                         float(np.max(np.abs(wrap_angle(np.asarray(s[i]) - np.asarray(s[k]))))) <= math.radians(1.0) + 1e-9
                         for k in range(i))
            same = [adj[i][j] and cmp_joints(s[i], tj, sub[i]).ok for j, tj in enumerate(t)]
            adj[i] = [False] * len(t) if dup[i] else (same if any(same) else adj[i])
    match = max_matching(adj)
    matched = {i for i in match if i >= 0}
    n_ok = len(matched)
    verified = 0
    if ctx.verify is not None:
        free = sum(1 for j in match if j < 0)
        for i in range(len(s)):
            # a tuple equal (mod 360°) to a listed or an already verified branch is a repeat
            if i not in matched and verified < free and not any(adj[i]) and not any(
                    k in matched and np.shape(s[k]) == np.shape(s[i]) and cmp_joints(s[i], s[k], sub[i]).ok
                    for k in range(i)):
                try:
                    if ctx.verify(s[i]):
                        verified += 1
                        matched.add(i)
                except Exception:  # a student value the verifier cannot use is just not verified
                    pass
    n_ok += verified
    # a tuple the key leaves out on purpose (d3 < 0 where the exercise asks d3 ≥ 0) is a solution,
    # just not one asked for: say so and why, rather than "matches no branch"
    excluded = []
    if ctx.excluded is not None:
        for i in range(len(s)):
            if i not in matched and not dup[i] and not any(adj[i]) and not any(
                    k in excluded and np.shape(s[k]) == np.shape(s[i]) and cmp_joints(s[i], s[k], sub[i]).ok
                    for k in range(i)):
                try:
                    if ctx.excluded(s[i]):
                        excluded.append(i)
                except Exception:  # a student value the verifier cannot use is just not one
                    pass
    denom = max(len(t), len(s), 1)
    score = n_ok / denom
    if str(ctx.opt("scoring", "")).lower() == "stack":
        m, w = len(t) - n_ok, len(s) - n_ok
        score = max(1 - (m + w) / (2 * max(len(t), 1)), 0.0)
    missing_j = [j for j, i in enumerate(match) if i < 0][: max(0, len(t) - n_ok)]
    if verified:
        missing_j = missing_j[verified:]
    extra = len(s) - n_ok
    names = [labels[j] if j < len(labels) and labels[j] else f"{i18n.t('branch')} {j + 1}"
             for j in missing_j]
    status = "correct" if n_ok == len(t) and extra == 0 else ("partial" if score > 0 else "incorrect")
    msg = i18n.t("chk.set_line", ok=n_ok, n=len(t), got=len(s))
    hints = []
    if names:
        hints.append(i18n.t("chk.set_missing", names=", ".join(names)))
    repeated = [i + 1 for i in range(len(s)) if i not in matched and (dup[i] or any(adj[i]))]
    if extra > len(repeated) + len(excluded):
        n_extra = extra - len(repeated) - len(excluded)
        hints.append(i18n.t("chk.set_extra" if n_extra > 1 else "chk.set_extra_1", n=n_extra))
    if excluded:
        hints.append(i18n.t("chk.set_excluded" if len(excluded) == 1 else "chk.set_excluded_n",
                            items=", ".join(str(i + 1) for i in excluded), reason=_reason(ctx)))
    if repeated:    # equal (mod 360°) to a branch already matched: the same solution twice
        hints.append(i18n.t("chk.set_repeated" if len(repeated) == 1 else "chk.set_repeated_n",
                            items=", ".join(map(str, repeated))))
    details = {"metric": "matched / max(n_key, n_given)", "error": 1 - score, "threshold": 0.0,
               "near_miss": False, "matched": n_ok, "expected": len(t), "given": len(s),
               "missing": names, "extra": extra}
    if excluded:
        details["excluded"] = [i + 1 for i in excluded]
    code = "set.missing_branch" if names else \
        ("set.excluded" if extra and len(excluded) == extra else "set.extra" if extra else "")
    v = Verdict(status, 1.0 if status == "correct" else score, msg, hint="; ".join(hints),
                details=details, code=code)
    if extra and el_kind is not None:
        # the feedback (above the kinds, robocalc.checker.compare) names the mistake of the first
        # unmatched answer a rule recognises, against the keys no answer matched
        open_keys = [t[j] for j, i in enumerate(match) if i < 0] or list(t)
        v.details["_unmatched"] = (el, [(i18n.t("chk.set_item", i=i + 1), s[i], open_keys) for i in range(len(s))
                                        if i not in matched and not dup[i] and not any(adj[i])
                                        and i not in excluded])
    return v


def _reason(ctx: Ctx) -> str:
    """Why the part excludes some valid solutions (its ``excluded`` text, in the current language)."""
    r = ctx.opt("excluded", "")
    if isinstance(r, dict):
        return str(r.get(i18n.get_lang()) or r.get("en") or "")
    return str(r or "")


def _literal(value: Any, options: dict) -> list:
    el = options.get("element", "vector")
    return [_registry().literal(el, v, options) for v in value]


def _to_raw(value: Any, ctx: Ctx) -> list:
    return [_registry().key_to_raw(_element(ctx), v, ctx.part) for v in value]


def _how(part) -> str:
    o = part.options or {}
    el = o.get("element", "vector")
    el_part = type(part)(id=part.id, kind=el, prompt=part.prompt, key_spec=part.key_spec,
                         options={k: v for k, v in o.items() if k != "element"})
    return i18n.t("kind.fmt.solution_set_1" if len(part.labels) == 1 else "kind.fmt.solution_set",
                  n=len(part.labels) or "?", el=_registry().how_to_write(el_part))


def _validate(part) -> list[str]:
    problems = []
    elements = _registry().element_kinds()
    if part.options.get("element") not in elements:
        problems.append(f"solution_set needs element = one of {sorted(elements)}")
    if not part.labels:
        problems.append("solution_set needs labels (one per branch)")
    for lang in ("en", "mk"):
        other = part.options.get(f"labels_{lang}")
        if other is not None and (not isinstance(other, list) or len(other) != len(part.labels)):
            problems.append(f"labels_{lang} needs one label per branch, as labels")
    return problems


KINDS = (
    Kind("solution_set", _parse_set, cmp_solution_set, _literal, _to_raw, _how,
         {"en": "set of solutions", "mk": "множество решенија"},
         ("list of element keys",
          "`element` (the element kind) + its options, `labels` (one per branch), `labels_mk`",
          "a list of element answers (vectors may also share one string: `\"[35, 50, 0], [215, 130, 180]\"`)"),
         element=False, validate=_validate),
)


i18n.register({
    "chk.element": {"en": "solution {i}: {msg}", "mk": "решение {i}: {msg}"},
    "chk.set_line": {"en": "{ok} of {n} solutions matched ({got} given)",
                     "mk": "{ok} од {n} решенија се совпаѓаат (дадени {got})"},
    "chk.set_missing": {"en": "missing: {names}", "mk": "недостасува: {names}"},
    "chk.set_extra": {"en": "{n} given solutions match no branch", "mk": "{n} дадени решенија не одговараат на ниедна гранка"},
    "chk.set_extra_1": {"en": "{n} given solution matches no branch", "mk": "{n} дадено решение не одговара на ниедна гранка"},
    "chk.set_repeated": {"en": "solution {items} repeats a branch already given", "mk": "решението {items} повторува веќе дадена гранка"},
    "chk.set_repeated_n": {"en": "solutions {items} repeat branches already given",
                           "mk": "решенијата {items} повторуваат веќе дадени гранки"},
    "chk.set_item": {"en": "solution {i}", "mk": "решение {i}"},
    "chk.set_excluded": {"en": "solution {items} is a valid solution, but the exercise excludes it: {reason}",
                         "mk": "решението {items} е валидно решение, но задачата го исклучува: {reason}"},
    "chk.set_excluded_n": {"en": "solutions {items} are valid solutions, but the exercise excludes them: {reason}",
                           "mk": "решенијата {items} се валидни решенија, но задачата ги исклучува: {reason}"},
    "kind.fmt.solution_set": {"en": "a list of {n} solutions, each {el}", "mk": "листа од {n} решенија, секое {el}"},
    "kind.fmt.solution_set_1": {"en": "a list of one solution, {el}", "mk": "листа од едно решение, {el}"},
})
