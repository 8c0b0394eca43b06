"""The core's messages are codes with fields, rendered through one catalogue in en and mk."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import pytest

from robocalc import errors, messages
from robocalc.core.notes import Note, joined, note

PKG = Path(__file__).resolve().parents[1] / "robocalc"
CORE = PKG / "core"
#: the modules whose messages are notes: the core, the parser, and the CLI modules converted so far
NOTE_SOURCES = [*sorted(CORE.rglob("*.py")), *sorted((PKG / "parsing").rglob("*.py")), PKG / "errors.py",
                PKG / "cli" / "__init__.py", PKG / "cli" / "read.py", PKG / "cli" / "output.py",
                PKG / "robots.py",
                *(PKG / "cli" / f"{m}.py" for m in ("rotation", "quaternion", "coords", "frame", "transform",
                                                    "exercise", "ik", "robot"))]


def _emitted_codes() -> tuple[set[str], list[str]]:
    """Every code the core, the parser and the converted CLI modules can emit: the literal first
    argument of each note()/Note() call. A call whose code is not a literal is reported, so that
    the walk misses nothing."""
    codes, dynamic = set(), []
    for path in NOTE_SOURCES:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for n in ast.walk(tree):
            if isinstance(n, ast.Call) and getattr(n.func, "id", getattr(n.func, "attr", None)) in ("note", "Note"):
                if path.name == "notes.py":
                    continue
                first = n.args[0] if n.args else None
                if isinstance(first, ast.Constant) and isinstance(first.value, str):
                    codes.add(first.value)
                else:
                    dynamic.append(f"{path.relative_to(PKG)}:{n.lineno}")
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


def test_the_walk_sees_the_parser_and_the_command_line():
    codes, _ = _emitted_codes()
    assert {"parse.unexpected", "parse.at_column", "shape.matrix", "domain.math", "limit.too_large",
            "read.cannot_read", "cli.missing_argument", "cli.no_such_command", "cli.see_help",
            "rotation.not_rotation"} <= codes


def test_no_regex_translation_anywhere():
    """No (English pattern, Macedonian template) tables remain anywhere in robocalc (issue 7 item 2);
    the core has no Macedonian at all (tests/test_cli_mk_ik.py checks the IK core's sources too)."""
    import re

    from robocalc import i18n

    assert not hasattr(i18n, "translate_message") and not hasattr(i18n, "_MESSAGE_PATTERNS_MK")
    cyrillic = re.compile(r"[\u0400-\u04ff]")
    found = []
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG).as_posix()
        if rel.startswith("core/"):
            assert not cyrillic.search(path.read_text(encoding="utf-8")), f"{rel}: the core speaks in codes"
            continue
        for n in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(n, ast.Tuple) and len(n.elts) == 2 and all(
                    isinstance(e, ast.Constant) and isinstance(e.value, str) for e in n.elts):
                en, mk = (e.value for e in n.elts)
                if cyrillic.search(mk) and not cyrillic.search(en):
                    found.append(f"{rel}:{n.lineno}")
    assert not found, found


@pytest.mark.parametrize("n,en,mk", [
    (errors.ParseError(note("parse.unknown_function", name="sinn"), column=1, line=1,
                       hint=note("parse.did_you_mean", word="sin")).note,
     "unknown function 'sinn' at column 1 (did you mean 'sin'?)",
     "непозната функција 'sinn' во колона 1 (дали мислевте на 'sin'?)"),
    (errors.ParseError(note("parse.unknown_name", name="x"), column=5, line=2).note,
     "unknown name 'x' at line 2, column 5", "непознато име 'x' во ред 2, колона 5"),
    (note("shape.matrix", want=note("parse.either", a="3×3", b=note("parse.either", a="4×4", b="N×3")),
          rows=2, cols=2),
     "expected a 3×3 or 4×4 or N×3 matrix, got 2×2", "се очекува матрица 3×3 или 4×4 или N×3, а е дадена 2×2"),
])
def test_parser_notes_render_in_both_languages(n, en, mk):
    assert messages.render(n, "en") == en and messages.render(n, "mk") == mk


def test_a_parse_error_keeps_its_reason_and_position():
    e = errors.ParseError(note("parse.unexpected", token=")"), column=7)
    assert (e.reason, e.column, e.line, str(e)) == ("unexpected ')'", 7, 1, "unexpected ')' at column 7")
    assert errors.ParseError("plain", column=3).note is None and str(errors.ParseError("plain", 3)) == "plain at column 3"
