"""The one catalogue of the core's messages: note codes → English and Macedonian templates.

The core emits :class:`robocalc.core.notes.Note` (a code and fields, angles in radians); this
module turns one into a line of text in the current language. No translation by pattern: each
code has a template per language, written with the book's terms.

Templates are ``str.format`` strings with three extra conversions of a field:

- ``{x:deg}``  radians shown in degrees, ``30°``, ``−45.5°`` (6 decimals at most, Unicode minus);
- ``{w:term}`` a term code (``"target"``) shown through the catalogue entry ``term.target``;
- a field that is itself a Note (or a list of notes) is rendered in the same language.

Any other format spec is Python's (``{r:.3g}``). Every code the core emits is in
:data:`CATALOGUE`, in this one file, so that a translator reads the whole core in one place.
"""

from __future__ import annotations

import math
import string
from typing import Any, Iterable

from robocalc.core.notes import Note

LANGUAGES = ("en", "mk")

CATALOGUE: dict[str, dict[str, str]] = {
    # ---- terms used inside other messages ({what:term})
    "term.target": {"en": "target", "mk": "целта"},
    "term.wrist_centre": {"en": "the wrist centre", "mk": "центарот на дланката"},
    "term.wrist_point": {"en": "the wrist point", "mk": "точката на дланката"},
}


def deg_text(x: float) -> str:
    """An angle in radians as the core's labels show it: 30°, −45.5°, 0°."""
    d = math.degrees(float(x))
    s = f"{d:.6f}".rstrip("0").rstrip(".")
    return ("0" if s in ("-0", "") else s.replace("-", "−")) + "°"


class _Formatter(string.Formatter):
    def __init__(self, lang: str):
        self.lang = lang

    def format_field(self, value: Any, format_spec: str) -> str:
        if isinstance(value, Note):
            return render(value, self.lang)
        if isinstance(value, (list, tuple)) and value and all(isinstance(v, Note) for v in value):
            return "; ".join(render(v, self.lang) for v in value)
        if format_spec == "deg":
            return deg_text(value)
        if format_spec == "term":
            return render(Note(f"term.{value}"), self.lang)
        return super().format_field(value, format_spec)


def _lang(lang: str | None) -> str:
    if lang:
        return lang
    from robocalc import i18n

    return i18n.get_lang()


def render(item: Note | str | None, lang: str | None = None) -> str:
    """The text of a note (or a plain string, unchanged) in ``lang`` (default: the current one)."""
    if item is None:
        return ""
    if not isinstance(item, Note):
        return str(item)
    lang = _lang(lang)
    if item.code == "joined":
        return "; ".join(render(p, lang) for p in item.fields["parts"])
    entry = CATALOGUE.get(item.code)
    if entry is None:
        # a bug (tests/test_messages.py requires every code), but never a crash in front of a user
        return item.code + ("(" + ", ".join(f"{k}={v}" for k, v in item.fields.items()) + ")"
                            if item.fields else "")
    template = entry.get(lang) or entry["en"]
    return _Formatter(lang).format(template, **item.fields)


def template_fields(template: str) -> set[str]:
    """The field names a template uses."""
    return {f.split(".")[0].split("[")[0] for _, f, _, _ in string.Formatter().parse(template) if f}


def problems(codes: Iterable[str] | None = None) -> list[str]:
    """Codes missing a language, or whose languages use different fields (for the tests)."""
    out = []
    for code in (codes if codes is not None else CATALOGUE):
        entry = CATALOGUE.get(code)
        if entry is None:
            out.append(f"{code}: not in the catalogue")
            continue
        missing = [lg for lg in LANGUAGES if not entry.get(lg)]
        if missing:
            out.append(f"{code}: no {', '.join(missing)}")
        elif len({frozenset(template_fields(entry[lg])) for lg in LANGUAGES}) > 1:
            out.append(f"{code}: the languages use different fields")
    return out
