"""Messages of the core as data: a code and its fields, never a sentence.

The core says *what* happened — ``note("euler.gimbal_lock", angle="θ", value=0.0)`` — with
angles in radians and lengths as given; :mod:`robocalc.messages` renders it in English or
Macedonian (``str(n)`` is the English text, so an exception's message always reads). A branch
label, a family, a note on a result and an error all use the same :class:`Note`.

Fields are numbers, arrays, names (``"θ2"``), other notes, or lists of these. A code names its
message in the catalogue (``robocalc/messages.py``); every code the core emits must be there in
both languages (tests/test_messages.py walks the core's source for them).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping


@dataclass(frozen=True)
class Note:
    code: str
    fields: Mapping[str, Any] = field(default_factory=dict)

    def __str__(self) -> str:
        from robocalc.messages import render

        return render(self, "en")

    def __add__(self, other: "Note") -> "Note":
        """Two notes as one sentence list ("a; b"), as a family that joins several."""
        parts = [*(self.fields["parts"] if self.code == "joined" else [self]),
                 *(other.fields["parts"] if other.code == "joined" else [other])]
        return Note("joined", {"parts": parts})


def note(code: str, **fields: Any) -> Note:
    """``Note(code, fields)``: the one way the core writes a message."""
    return Note(code, fields)


def joined(*notes: Note) -> Note:
    """Several notes rendered as one line, separated by "; "."""
    return Note("joined", {"parts": list(notes)})
