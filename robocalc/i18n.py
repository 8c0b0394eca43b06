"""Labels and messages in English and Macedonian (the book's own terms).

Each module registers its own catalogue, so that no single file collects every string::

    register({"rpy.title": {"en": "RPY angles", "mk": "RPY агли"}})
    t("rpy.title")            # -> "RPY angles" or "RPY агли"

The language is ``--lang`` if given, else ``ROBOCALC_LANG``, else English.
A missing translation falls back to English, and a missing key to the key itself.
"""

from __future__ import annotations

import os

LANGUAGES = ("en", "mk")

_catalog: dict[str, dict[str, str]] = {}
_lang: str | None = None


def register(entries: dict[str, dict[str, str]]) -> None:
    """Add ``{key: {"en": ..., "mk": ...}}`` entries to the catalogue."""
    _catalog.update(entries)


def set_lang(lang: str | None) -> None:
    global _lang
    if lang is not None and lang not in LANGUAGES:
        from robocalc.errors import InputError

        raise InputError(f"unknown language {lang!r}: choose one of {', '.join(LANGUAGES)}")
    _lang = lang


def get_lang() -> str:
    if _lang:
        return _lang
    env = os.environ.get("ROBOCALC_LANG", "").strip().lower()[:2]
    return env if env in LANGUAGES else "en"


def t(key: str, **fields: object) -> str:
    """The text of ``key`` in the current language, formatted with ``fields``."""
    entry = _catalog.get(key)
    if entry is None:
        text = key
    else:
        text = entry.get(get_lang()) or entry.get("en") or key
    return text.format(**fields) if fields else text


register({
    "error": {"en": "error", "mk": "грешка"},
    "warning": {"en": "warning", "mk": "предупредување"},
    "steps": {"en": "Steps", "mk": "Чекори"},
    "result": {"en": "Result", "mk": "Резултат"},
    "solution": {"en": "solution", "mk": "решение"},
    "solutions": {"en": "Solutions", "mk": "Решенија"},
    "n_solutions_1": {"en": "1 solution", "mk": "1 решение"},
    "n_solutions": {"en": "{n} solutions", "mk": "{n} решенија"},
    "branch": {"en": "branch", "mk": "гранка"},
    "note": {"en": "note", "mk": "забелешка"},
    "internal": {"en": "internal error (please report): {msg}",
                 "mk": "внатрешна грешка (ве молиме пријавете): {msg}"},
})


# ---------------------------------------------------------------- error messages
#
# Errors are raised deep in the core and the parser, in English. Rather than thread the
# language through every function, the one-line message is translated on its way out, by
# pattern, for the messages students meet most. An unmatched message stays in English.

_MESSAGE_PATTERNS_MK: list[tuple[str, str]] = [
    (r"^(.*) at line (\d+), column (\d+)(.*)$", "{0} во ред {1}, колона {2}{3}"),
    (r"^(.*) at column (\d+)(.*)$", "{0} во колона {1}{2}"),
    (r"^(.*) \(did you mean '([^']*)'\?\)(.*)$", "{0} (дали мислевте на '{1}'?){2}"),
    (r"^(.*) \(see '([^']*) --help'\)$", "{0} (видете '{1} --help')"),
    (r"^unexpected end of input$", "неочекуван крај на внесот"),
    (r"^unexpected character (.*)$", "неочекуван знак {0}"),
    (r"^unexpected '([^']*)'(.*)$", "неочекувано '{0}'{1}"),
    (r"^unclosed '([^']*)'$", "незатворена заграда '{0}'"),
    (r"^empty input$", "празен внес"),
    (r"^empty list$", "празна листа"),
    (r"^unknown name '([^']*)'$", "непознато име '{0}'"),
    (r"^unknown function '([^']*)'$", "непозната функција '{0}'"),
    (r"^implicit multiplication: write (.*)$", "имплицитно множење: напишете {0}"),
    (r"^attribute access is not allowed$", "пристап до атрибути не е дозволен"),
    (r"^row (\d+) has (\d+) entr(?:y|ies), expected (\d+)$", "редот {0} има {1} елементи, а се очекуваат {2}"),
    (r"^expected a (\S+) matrix, got (\S+)$", "се очекува матрица {0}, а е дадена {1}"),
    (r"^expected (\d+) entries, got (\d+)$", "се очекуваат {0} елементи, а се дадени {1}"),
    (r"^division by zero(.*)$", "делење со нула{0}"),
    (r"^number too large(.*)$", "премногу голем број{0}"),
    (r"^(?:expression |lists |JSON )?nest(?:ed|ing) too deep(?:ly)?(.*)$", "премногу длабоко вгнездување{0}"),
    (r"^math domain error: (.*)$", "математичка грешка (надвор од доменот): {0}"),
    (r"^cannot read '([^']*)': (.*)$", "не може да се прочита '{0}': {1}"),
    (r"^not a rotation matrix: orthonormality error (.*)$",
     "не е ротациона матрица: грешка на ортонормираност {0}"),
    (r"^not a homogeneous transform: (.*)$", "не е хомогена трансформација: {0}"),
    (r"^target is out of reach: (.*)$", "целта е надвор од работниот простор: {0}"),
    (r"^Missing argument '([^']*)'\.?(.*)$", "недостасува аргументот '{0}'{1}"),
    (r"^Missing option '([^']*)'\.?(.*)$", "недостасува опцијата '{0}'{1}"),
    (r"^No such command '([^']*)'\.?(.*)$", "нема команда '{0}'{1}"),
    (r"^No such option: (\S+)(.*)$", "нема опција {0}{1}"),
    (r"^Got unexpected extra arguments? \((.*)\)(.*)$", "вишок аргументи ({0}){1}"),
    (r"^Invalid value for (.*)$", "неважечка вредност за {0}"),
]


# phrases inside a message (hints, tolerances) that the patterns above leave in place
_PHRASES_MK = [
    ("(did you mean '", "(дали мислевте на '"),
    ("--force goes on with the nearest rotation", "--force продолжува со најблиската ротација"),
    ("(rounding tolerance ", "(толеранција на заокружување "),
    ("(tolerance ", "(толеранција "),
]


def translate_message(message: str, lang: str | None = None) -> str:
    """``message`` (a one-line English error) in the current language, where a pattern knows it."""
    import re

    if (lang or get_lang()) != "mk":
        return message
    for pattern, template in _MESSAGE_PATTERNS_MK:
        m = re.match(pattern, message)
        if m:
            # inner pieces (the message before "at column N") may themselves be translatable
            parts = [translate_message(g or "", "mk") if i == 0 else (g or "")
                     for i, g in enumerate(m.groups())]
            message = template.format(*parts)
            break
    for en, mk in _PHRASES_MK:
        message = message.replace(en, mk)
    return message
