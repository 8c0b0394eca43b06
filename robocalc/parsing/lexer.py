"""Tokens of the safe parser. Only a fixed alphabet is accepted; anything else is an error."""

from __future__ import annotations

import re
from robocalc.core.notes import Note, note
from robocalc.errors import LimitError, ParseError, at
from robocalc.parsing.limits import LIMITS

# One character to one character, so columns stay those of the original text.
_NORMALIZE = str.maketrans({
    "\u2212": "-", "\u2013": "-", "\ufe63": "-", "\uff0d": "-",
    "\u00d7": "*", "\u00b7": "*", "\u22c5": "*", "\u2217": "*", "\u2219": "*",
    "\u00f7": "/", "\u2215": "/",
    "\u00ba": "°", "\u02da": "°",
    "\u00a0": " ", "\t": " ", "\r": " ", "\u2009": " ", "\u202f": " ",
    "\ufeff": " ",
    **{chr(0x2080 + i): str(i) for i in range(10)},   # θ₁ -> θ1
})

_TOKEN = re.compile(
    r"(?P<ws>[ \n]+)"
    r"|(?P<num>(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z\u0370-\u03ff][A-Za-z0-9_\u0370-\u03ff\u0307\u0308]*)"
    r"|(?P<op>\*\*|[-+*/^()\[\],;°√])"
)


class Token:
    """One token (a plain class, not a dataclass: start-up, issue 9 item 3)."""

    __slots__ = ("kind", "text", "line", "col", "sp", "nl", "value")

    def __init__(self, kind: str, text: str, line: int, col: int, sp: bool = False,
                 nl: bool = False, value: float = 0.0):
        self.kind = kind      # "num" | "name" | "op" | "end"
        self.text = text
        self.line = line
        self.col = col
        self.sp = sp          # whitespace right before
        self.nl = nl          # a newline in that whitespace
        self.value = value    # for numbers

    def __repr__(self) -> str:
        return f"Token({self.kind!r}, {self.text!r}, {self.line}, {self.col})"


def perr(message: Note, line: int, col: int, hint: Note | None = None) -> ParseError:
    """A ParseError whose text is "<message> at [line L, ]column C[ (hint)]"."""
    return ParseError(message, column=col, line=line, hint=hint)


def _number(text: str, line: int, col: int) -> float:
    if len(text) > LIMITS.max_number_len:
        raise LimitError(at(note("limit.number_length", n=LIMITS.max_number_len), line, col))
    mant, _, exp = text.lower().partition("e")
    if exp and abs(int(exp)) > LIMITS.max_exponent:
        raise LimitError(at(note("limit.too_large"), line, col))
    value = float(text)
    if value == float("inf"):
        raise LimitError(at(note("limit.too_large"), line, col))
    return value


def tokenize(text: str) -> list[Token]:
    """Split normalised text into tokens; the list ends with an ``end`` token."""
    text = text.translate(_NORMALIZE)
    toks: list[Token] = []
    pos, n = 0, len(text)
    line, line_start = 1, 0
    sp = nl = False
    match = _TOKEN.match
    while pos < n:
        m = match(text, pos)
        col = pos - line_start + 1
        if m is None:
            ch = text[pos]
            prev = toks[-1] if toks else None
            if ch == "." and prev is not None and not sp and (
                    prev.kind == "name" or prev.text in (")", "]")):
                raise perr(note("parse.attribute"), line, col)
            hint = note("parse.hint_cyrillic") if "\u0400" <= ch <= "\u04ff" else None
            raise perr(note("parse.character", char=ch), line, col, hint)
        kind = m.lastgroup
        s = m.group()
        end = m.end()
        if kind == "ws":
            sp = True
            k = s.rfind("\n")
            if k >= 0:
                nl = True
                line += s.count("\n")
                line_start = pos + k + 1
            pos = end
            continue
        tok = Token(kind, s, line, col, sp, nl)
        if kind == "num":
            if end < n and text[end] == ".":
                raise perr(note("parse.malformed_number", text=s), line, col)
            tok.value = _number(s, line, col)
        elif kind == "op" and s == "**":
            tok.text = "^"
        toks.append(tok)
        sp = nl = False
        pos = end
    col = pos - line_start + 1
    toks.append(Token("end", "", line, col, sp, nl))
    return toks
