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
