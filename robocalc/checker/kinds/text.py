"""Words: ``choice`` (one of the part's ``choices``, by id or by its text in either language) and
``yesno`` (yes / no, да / не)."""

from __future__ import annotations

from typing import Any

from robocalc import i18n
from robocalc.checker.kinds.base import AnswerError, Ctx, Kind, _eq_details, fixed_text
from robocalc.checker.verdict import Verdict, invalid
from robocalc.errors import InputError


# ---------------------------------------------------------------- choice

def _norm_choice(text: Any) -> str:
    """A choice as written, compared loosely: case, brackets, runs of spaces and a closing full
    stop do not matter ("Infinitely  many." is "infinitely many")."""
    return " ".join(str(text).strip().strip("()").strip().rstrip(".!;,").split()).casefold()


def parse_choice(raw: Any, ctx: Ctx) -> str:
    if not isinstance(raw, (str, int)) or isinstance(raw, bool):
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    return _norm_choice(raw)


def cmp_choice(s: str, t: str, ctx: Ctx) -> Verdict:
    opts = ctx.opt("choices", []) or []
    choices = [str(c).strip().casefold() for c in opts]   # list or {id: text}
    if isinstance(opts, dict) and s not in choices:
        # a choice may be written as its text in either language ("6", "бесконечно многу")
        for cid, text in opts.items():
            texts = text.values() if isinstance(text, dict) else [text]
            if any(_norm_choice(x) == s for x in texts):
                s = str(cid).strip().casefold()
                break
    if choices and s not in choices:
        return invalid(i18n.t("chk.not_a_choice", got=s, choices=", ".join(choices)), code="choice")
    ok = s == str(t).strip().casefold()
    return Verdict("correct" if ok else "incorrect", float(ok),
                   i18n.t("chk.choice_ok" if ok else "chk.choice_no", got=s), details=_eq_details(ok))


def _how_choice(part) -> str:
    lang = i18n.get_lang()
    ch = (part.options or {}).get("choices") or {}

    def txt(v):
        return ((v.get(lang) or v.get("en") or "").strip()) if isinstance(v, dict) else v

    return i18n.t("kind.fmt.choice", choices=", ".join(f"{k} = {txt(v)}" for k, v in ch.items()))


def _validate_choice(part) -> list[str]:
    ch = part.options.get("choices")
    if not isinstance(ch, dict) or not ch:
        return ["choice needs choices = {id = {en, mk}}"]
    if "value" in part.key_spec and part.key_spec["value"] not in ch:
        return [f"key {part.key_spec['value']!r} is not among the choices"]
    return []


# ---------------------------------------------------------------- yes / no

_YES = {"yes", "y", "true", "да", "d", "da", "1", "точно", "tocno", "točno"}


_NO = {"no", "n", "false", "не", "ne", "0", "неточно", "netocno", "netočno"}


def parse_yesno(raw: Any, ctx: Ctx | None = None) -> bool:
    if isinstance(raw, bool):
        return raw
    if isinstance(raw, str):
        s = raw.strip().rstrip(".!").strip().casefold()
        if s in _YES:
            return True
        if s in _NO:
            return False
    raise AnswerError(i18n.t("chk.yesno"))


def cmp_yesno(s: bool, t: bool, ctx: Ctx) -> Verdict:
    ok = bool(s) == bool(t)
    word = i18n.t("chk.yes" if s else "chk.no")
    return Verdict("correct" if ok else "incorrect", float(ok),
                   i18n.t("chk.choice_ok" if ok else "chk.choice_no", got=word), details=_eq_details(ok))


def literal_yesno(value: Any, options: dict) -> bool:
    if isinstance(value, bool):
        return value
    t = str(value).strip().lower()
    if t in ("yes", "y", "true", "да"):
        return True
    if t in ("no", "n", "false", "не"):
        return False
    raise InputError(f"yes or no, not {value!r}")


KINDS = (
    Kind("choice", parse_choice, cmp_choice, lambda v, o: str(v), lambda v, ctx: str(v), _how_choice,
         {"en": "choice", "mk": "избор"}, ("str (a choice id)", "`choices = { id = { en, mk } }`", "`\"b\"`"),
         element=False, validate=_validate_choice),
    Kind("yesno", parse_yesno, cmp_yesno, literal_yesno, lambda v, ctx: "yes" if v else "no",
         fixed_text("kind.fmt.yesno"), {"en": "yes / no", "mk": "да / не"},
         ("bool", "", "`\"yes\"`, `\"no\"`, `\"да\"`, `\"не\"` (`\"da\"`, `\"ne\"`)"), element=False),
)


i18n.register({
    "chk.yesno": {"en": "answer yes or no (да / не)", "mk": "одговорете да или не (yes / no)"},
    "chk.not_a_choice": {"en": "{got!r} is not one of: {choices}", "mk": "{got!r} не е една од: {choices}"},
    "chk.choice_ok": {"en": "{got}: right", "mk": "{got}: точно"},
    "chk.choice_no": {"en": "{got}: not right", "mk": "{got}: не е точно"},
    "chk.yes": {"en": "yes", "mk": "да"},
    "chk.no": {"en": "no", "mk": "не"},
    "kind.fmt.choice": {"en": "one of: {choices}", "mk": "едно од: {choices}"},
    "kind.fmt.yesno": {"en": "yes or no (да / не)", "mk": "да или не (yes / no)"},
})
