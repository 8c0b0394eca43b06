"""The registry of answer kinds: how a student's answer is read (through :mod:`robocalc.parsing`
only), compared with the key, written from a key, and explained to the student.

One module per family declares its kinds as :class:`Kind` records (``KINDS``):
:mod:`.numbers` (scalar, integer, angle), :mod:`.arrays` (vector, matrix, polynomial, angles,
joints, quaternion), :mod:`.orientation` (rotation, transform, axis_angle), :mod:`.sets`
(solution_set), :mod:`.text` (choice, yesno), :mod:`.symbolic` (symbolic, symbolic_matrix),
:mod:`.piecewise` (piecewise: graded by the exercise's conditions, chapter 5).
Adding a kind is adding a record to one of them. The bank accepts exactly the registered kinds;
``exercise show``/``template`` and the table in docs/exercise-format.md take their facts from here.
Grading with feedback (named mistakes) is :mod:`robocalc.checker.compare`, above the kinds.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker.kinds.base import AnswerError, Ctx, Kind

REGISTRY: dict[str, Kind] = {}


def register(kind: Kind) -> Kind:
    """Add ``kind`` to the registry (a name is registered once)."""
    if kind.name in REGISTRY:
        raise ValueError(f"answer kind {kind.name!r} registered twice")
    REGISTRY[kind.name] = kind
    i18n.register({f"kind.name.{kind.name}": dict(kind.title)})
    return kind


def get(name: str) -> Kind:
    """The registered kind ``name``; an unknown name is an :class:`AnswerError`."""
    k = REGISTRY.get(name)
    if k is None:
        raise AnswerError(i18n.t("chk.unknown_kind", kind=name))
    return k


def element_kinds() -> frozenset[str]:
    """Kinds a solution set's ``element`` may be."""
    return frozenset(n for n, k in REGISTRY.items() if k.element)


def parse(kind: str, raw: Any, ctx: Ctx) -> Any:
    """The key-shaped value of a raw answer (see docs/exercise-format.md)."""
    return get(kind).parse(raw, ctx)


def matches(kind: str, s: Any, t: Any, ctx: Ctx) -> bool:
    """True if ``s`` is an accepted answer for key ``t`` (no feedback computed)."""
    k = REGISTRY.get(kind)
    try:
        return k is not None and k.compare(s, t, ctx).status == "correct"
    except (ValueError, TypeError, np.linalg.LinAlgError):
        return False


def literal(kind: str, value: Any, options: dict | None = None) -> Any:
    """A key written in the exercise file (``key = { value = ... }``) as a value of ``kind``."""
    k = REGISTRY.get(kind)
    if k is None:
        from robocalc.errors import InputError
        raise InputError(f"unknown answer kind {kind!r}")
    return k.literal(value, options or {})


def key_to_raw(kind: str, value: Any, part: Any) -> Any:
    """A key value written as an answer (calculator syntax, ``KEY_DIGITS`` significant digits) — ``robocalc key``."""
    return get(kind).to_raw(value, Ctx(part, None))


def how_to_write(part: Any) -> str:
    """One line telling a student how to write an answer to ``part`` (its kind and options)."""
    k = REGISTRY.get(part.kind)
    return k.how_to_write(part) if k is not None else ""


def title(kind: str) -> str:
    """The kind's name for people, in the current language (the id itself if unknown)."""
    return i18n.t(f"kind.name.{kind}") if kind in REGISTRY else kind


def docs_table() -> str:
    """The table of kinds in docs/exercise-format.md (tests/checker/test_checker_kinds.py keeps it current)."""
    rows = ["| kind | key value (Python) | options | student writes |", "|---|---|---|---|"]
    rows += [f"| {k.name} | {k.doc[0]} | {k.doc[1]} | {k.doc[2]} |" for k in REGISTRY.values()]
    return "\n".join(rows)


def _load() -> None:
    from robocalc.checker.kinds import arrays, numbers, orientation, piecewise, sets, symbolic, text

    for family in (numbers, arrays, orientation, sets, text, symbolic, piecewise):
        for k in family.KINDS:
            register(k)


_load()

#: the registered kinds' names, in the order of the docs table
KINDS = tuple(REGISTRY)

__all__ = ["REGISTRY", "KINDS", "Kind", "Ctx", "AnswerError", "register", "get", "element_kinds", "parse",
           "matches", "literal", "key_to_raw", "how_to_write", "title", "docs_table"]
