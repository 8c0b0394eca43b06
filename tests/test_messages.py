"""The core's messages are codes with fields, rendered through one catalogue in en and mk."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import pytest

from robocalc import errors, messages
from robocalc.core.notes import Note, joined, note

CORE = Path(__file__).resolve().parents[1] / "robocalc" / "core"


def _emitted_codes() -> tuple[set[str], list[str]]:
    """Every code the core can emit: the literal first argument of each note()/Note() call.
    A call whose code is not a literal is reported, so that the walk misses nothing."""
    codes, dynamic = set(), []
    for path in sorted(CORE.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for n in ast.walk(tree):
            if isinstance(n, ast.Call) and getattr(n.func, "id", getattr(n.func, "attr", None)) in ("note", "Note"):
                if path.name == "notes.py":
                    continue
                first = n.args[0] if n.args else None
                if isinstance(first, ast.Constant) and isinstance(first.value, str):
                    codes.add(first.value)
                else:
                    dynamic.append(f"{path.relative_to(CORE)}:{n.lineno}")
    return codes, dynamic


def test_every_code_the_core_emits_is_in_both_languages():
    codes, dynamic = _emitted_codes()
    assert not dynamic, f"note codes must be string literals (so that this walk sees them): {dynamic}"
    assert not messages.problems(codes)


def test_every_catalogue_entry_has_both_languages_with_the_same_fields():
    assert not messages.problems()


def test_fields_render_in_each_language():
    messages.CATALOGUE["test.reach"] = {"en": "{what:term} is {d:.3g} away, at {a:deg}",
                                        "mk": "{what:term} е на {d:.3g}, при {a:deg}"}
    try:
        n = note("test.reach", what="target", d=2.34567, a=-math.pi / 4)
        assert messages.render(n, "en") == "target is 2.35 away, at −45°"
        assert messages.render(n, "mk") == "целта е на 2.35, при −45°"
        assert str(n) == "target is 2.35 away, at −45°"
        both = n + n
        assert messages.render(both, "mk").count("; ") == 1
        assert messages.render(joined(n, n, n), "en").count("; ") == 2
    finally:
        del messages.CATALOGUE["test.reach"]


@pytest.mark.parametrize("rad,text", [(0.0, "0°"), (-1e-12, "0°"), (math.pi, "180°"),
                                      (math.radians(30.5), "30.5°"), (math.radians(-90), "−90°")])
def test_degrees_as_the_labels_show_them(rad, text):
    assert messages.deg_text(rad) == text


def test_an_error_raised_with_a_note_reads_in_english_and_keeps_its_note():
    messages.CATALOGUE["test.err"] = {"en": "no way: {n}", "mk": "нема начин: {n}"}
    try:
        e = errors.NoSolutionError(note("test.err", n=3))
        assert str(e) == "no way: 3" and e.note.code == "test.err" and e.exit_code == 4
        assert messages.render(e.note, "mk") == "нема начин: 3"
        assert errors.InputError("plain").note is None and str(errors.InputError("plain")) == "plain"
    finally:
        del messages.CATALOGUE["test.err"]


def test_an_unknown_code_is_shown_as_code_not_a_crash():
    assert messages.render(Note("no.such", {"x": 1}), "en") == "no.such(x=1)"
