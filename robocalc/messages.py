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

    # ---- parser: positions and hints (robocalc/parsing, errors.ParseError)
    "parse.at_column": {"en": "{what} at column {col}", "mk": "{what} во колона {col}"},
    "parse.at_line_column": {"en": "{what} at line {line}, column {col}",
                             "mk": "{what} во ред {line}, колона {col}"},
    "parse.hinted": {"en": "{what} ({hint})", "mk": "{what} ({hint})"},
    "parse.did_you_mean": {"en": "did you mean '{word}'?", "mk": "дали мислевте на '{word}'?"},
    "parse.hint_cyrillic": {"en": "a Cyrillic letter: type names in Latin letters",
                            "mk": "кирилска буква: имињата пишувајте ги со латиница"},
    "parse.hint_decimal_point": {"en": "use a decimal point: {whole}.{fraction}",
                                 "mk": "користете децимална точка: {whole}.{fraction}"},
    "parse.either": {"en": "{a} or {b}", "mk": "{a} или {b}"},

    # ---- parser: syntax
    "parse.end": {"en": "unexpected end of input", "mk": "неочекуван крај на внесот"},
    "parse.character": {"en": "unexpected character {char!r}", "mk": "неочекуван знак {char!r}"},
    "parse.unexpected": {"en": "unexpected '{token}'", "mk": "неочекувано '{token}'"},
    "parse.list_not_allowed": {"en": "unexpected '[' (a list is not allowed here)",
                               "mk": "неочекувано '[' (листа не е дозволена овде)"},
    "parse.unclosed": {"en": "unclosed '{bracket}'", "mk": "незатворена заграда '{bracket}'"},
    "parse.empty": {"en": "empty input", "mk": "празен внес"},
    "parse.empty_list": {"en": "empty list", "mk": "празна листа"},
    "parse.unknown_name": {"en": "unknown name '{name}'", "mk": "непознато име '{name}'"},
    "parse.unknown_function": {"en": "unknown function '{name}'", "mk": "непозната функција '{name}'"},
    "parse.implicit_product": {"en": "implicit multiplication: write {left}*{right}",
                               "mk": "имплицитно множење: напишете {left}*{right}"},
    "parse.attribute": {"en": "attribute access is not allowed", "mk": "пристап до атрибути не е дозволен"},
    "parse.not_a_variable": {"en": "'{name}' is not a variable of this exercise",
                             "mk": "'{name}' не е променлива во оваа задача"},
    "parse.uses_not_a_variable": {"en": "'{name}' uses {symbol}, which is not a variable of this exercise",
                                  "mk": "'{name}' користи {symbol}, што не е променлива во оваа задача"},
    "parse.function_without_call": {"en": "'{name}' is a function: write {name}(...)",
                                    "mk": "'{name}' е функција: напишете {name}(...)"},
    "parse.unit_without_number": {"en": "unit '{unit}' without a number", "mk": "единица '{unit}' без број"},
    "parse.arguments_1": {"en": "{name} takes 1 argument, got {got}",
                          "mk": "{name} прима 1 аргумент, а се дадени {got}"},
    "parse.arguments": {"en": "{name} takes {n} arguments, got {got}",
                        "mk": "{name} прима {n} аргументи, а се дадени {got}"},
    "parse.malformed_number": {"en": "malformed number '{text}.'", "mk": "неправилно напишан број '{text}.'"},
    "parse.nested_list_row": {"en": "a nested list must be one row", "mk": "вгнездена листа мора да биде еден ред"},
    "parse.lists_too_deep": {"en": "lists nested too deeply", "mk": "премногу длабоко вгнездување"},
    "parse.mixed_list": {"en": "cannot mix numbers and lists", "mk": "не може да се мешаат броеви и листи"},
    "eval.no_value": {"en": "no value for '{name}'", "mk": "нема вредност за '{name}'"},

    # ---- parser: values out of a function's domain (parsing.DomainError)
    "domain.division_by_zero": {"en": "division by zero", "mk": "делење со нула"},
    "domain.zero_negative_power": {"en": "division by zero (0 to a negative power)",
                                   "mk": "делење со нула (0 на негативен степен)"},
    "domain.math": {"en": "math domain error: {what}", "mk": "математичка грешка (надвор од доменот): {what}"},
    "domain.sqrt": {"en": "sqrt of a negative number", "mk": "sqrt од негативен број"},
    "domain.log": {"en": "log of a number ≤ 0", "mk": "log од број ≤ 0"},
    "domain.asin": {"en": "asin of a number outside [-1, 1]", "mk": "asin од број надвор од [-1, 1]"},
    "domain.acos": {"en": "acos of a number outside [-1, 1]", "mk": "acos од број надвор од [-1, 1]"},
    "domain.undefined": {"en": "{name} is undefined here", "mk": "{name} не е дефинирана овде"},
    "domain.fractional_power": {"en": "negative number to a fractional power",
                                "mk": "негативен број на нецел степен"},
    "domain.not_finite_real": {"en": "the exact value is not a finite real number",
                               "mk": "точната вредност не е конечен реален број"},

    # ---- parser: safety bounds (errors.LimitError, parsing.LIMITS)
    "limit.too_large": {"en": "number too large", "mk": "премногу голем број"},
    "limit.number_length": {"en": "number literal longer than {n} characters", "mk": "број подолг од {n} знаци"},
    "limit.exponent": {"en": "exponent too large (limit {n})", "mk": "премногу голем степенов показател (граница {n})"},
    "limit.depth": {"en": "nesting deeper than {n} levels", "mk": "вгнездување подлабоко од {n} нивоа"},
    "limit.expression_depth": {"en": "expression nested too deeply", "mk": "премногу длабоко вгнездување"},
    "limit.nesting": {"en": "nesting too deep", "mk": "премногу длабоко вгнездување"},
    "limit.json_depth": {"en": "JSON nested too deeply", "mk": "премногу длабоко вгнездување"},
    "limit.input_depth": {"en": "input nested too deeply", "mk": "влезот е премногу вгнезден"},
    "limit.entries": {"en": "more than {n} entries", "mk": "повеќе од {n} елементи"},
    "limit.matrix": {"en": "matrix larger than {n}×{n}", "mk": "матрица поголема од {n}×{n}"},
    "limit.input": {"en": "input longer than {n} characters", "mk": "внес подолг од {n} знаци"},
    "limit.stdin": {"en": "input from stdin larger than {n} characters",
                    "mk": "внесот од стандардниот влез е поголем од {n} знаци"},
    "limit.file": {"en": "file '{path}' larger than {n} bytes", "mk": "датотеката '{path}' е поголема од {n} бајти"},

    # ---- parser: reading input (parsing.read_input) and robocalc's own JSON
    "read.no_stdin": {"en": "cannot read standard input: there is none",
                      "mk": "не може да се прочита стандардниот влез: го нема"},
    "read.stdin_not_utf8": {"en": "cannot read standard input: not UTF-8 text",
                            "mk": "не може да се прочита стандардниот влез: не е UTF-8 текст"},
    "read.cannot_read": {"en": "cannot read '{path}': {reason}", "mk": "не може да се прочита '{path}': {reason}"},
    "read.not_utf8": {"en": "cannot read '{path}': not UTF-8 text",
                      "mk": "не може да се прочита '{path}': не е UTF-8 текст"},
    "pick.not_solutions": {"en": "'{spelled}' picks a branch of robocalc's solutions JSON, but the input is not one",
                           "mk": "'{spelled}' избира гранка од JSON со решенија на robocalc, но внесот не е таков"},
    "pick.range_1": {"en": "'{spelled}': there is {n} solution(s), numbered from 1",
                     "mk": "'{spelled}': има {n} решение, со број 1"},
    "pick.range": {"en": "'{spelled}': there are {n} solution(s), numbered from 1",
                   "mk": "'{spelled}': има {n} решенија, нумерирани од 1"},
    "value.not_text": {"en": "expected text, got {type}", "mk": "се очекува текст, а е дадено {type}"},
    "value.not_text_or_list": {"en": "expected text or a list of numbers, got {type}",
                               "mk": "се очекува текст или листа од броеви, а е дадено {type}"},
    "value.not_number_or_text": {"en": "expected a number or text, got {type}",
                                 "mk": "се очекува број или текст, а е дадено {type}"},
    "value.not_axis_angle": {"en": "expected an axis and an angle, e.g. '[0,0,1], 90deg'",
                             "mk": "се очекуваат оска и агол, на пр. '[0,0,1], 90deg'"},
    "json.invalid": {"en": "invalid JSON: {reason}", "mk": "неважечки JSON: {reason}"},
    "json.no_value": {"en": 'a JSON object needs a "value" (as printed by robocalc --json)',
                      "mk": 'на JSON-објектот му треба "value" (како што печати robocalc --json)'},
    "json.solutions": {"en": "this JSON holds {n} solutions: pick one with -#N (stdin) or @file#N, e.g. -#1",
                       "mk": "овој JSON содржи {n} решенија: изберете едно со -#N (stdin) или @file#N, на пр. -#1"},
    "json.several_solutions": {"en": "this JSON holds several solutions: pick one with -#N (stdin) or @file#N, "
                                     "e.g. -#1",
                               "mk": "овој JSON содржи неколку решенија: изберете едно со -#N (stdin) или "
                                     "@file#N, на пр. -#1"},
    "json.not_single": {"en": "JSON of kind '{kind}' is not a single value",
                        "mk": "JSON од видот '{kind}' не е една вредност"},
    "json.unit": {"en": "unknown unit '{unit}' in JSON (deg or rad)",
                  "mk": "непозната единица '{unit}' во JSON (deg или rad)"},
    "json.null": {"en": "the JSON value holds null (a number that was not finite)",
                  "mk": "JSON-вредноста содржи null (број што не бил конечен)"},
    "json.not_a_number": {"en": "expected a number in the JSON value, got {got!r}",
                          "mk": "се очекува број во JSON-вредноста, а е дадено {got!r}"},
    "json.not_a_list": {"en": "expected a list of numbers in the JSON value",
                        "mk": "се очекува листа од броеви во JSON-вредноста"},
    "json.not_a_matrix": {"en": "expected a matrix (list of rows of numbers) in the JSON value",
                          "mk": "се очекува матрица (листа од редови со броеви) во JSON-вредноста"},
    "json.axis_angle_not_vector": {"en": 'an axis-angle value is not a vector (use its "axis")',
                                   "mk": 'вредноста оска-агол не е вектор (земете ја нејзината "axis")'},
    "json.not_axis_angle": {"en": 'expected {{"axis": [...], "angle": ...}} in the JSON value',
                            "mk": 'се очекува {{"axis": [...], "angle": ...}} во JSON-вредноста'},

    # ---- parser: shapes of vectors and matrices
    "shape.row_1": {"en": "row {row} has 1 entry, expected {want}",
                    "mk": "редот {row} има 1 елемент, а се очекуваат {want}"},
    "shape.row": {"en": "row {row} has {n} entries, expected {want}",
                  "mk": "редот {row} има {n} елементи, а се очекуваат {want}"},
    "shape.not_a_vector": {"en": "expected a vector, got a {rows}×{cols} matrix",
                           "mk": "се очекува вектор, а е дадена матрица {rows}×{cols}"},
    "shape.entries": {"en": "expected {want} entries, got {got}",
                      "mk": "се очекуваат {want} елементи, а се дадени {got}"},
    "shape.matrix": {"en": "expected a {want} matrix, got {rows}×{cols}",
                     "mk": "се очекува матрица {want}, а е дадена {rows}×{cols}"},

    # ---- command line: reading matrices (robocalc/cli/read.py)
    "rotation.not_rotation": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(rounding tolerance {tol:g}; --force goes on with the nearest rotation)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција на заокружување {tol:g}; --force продолжува со најблиската ротација)"},
    "rotation.not_rotation_singular": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(rounding tolerance {tol:g}; singular, cannot be repaired)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција на заокружување {tol:g}; сингуларна, не може да се поправи)"},
    "rotation.shape": {"en": "a 3x3 rotation matrix (or a 4x4 transform) is needed, got {shape}",
                       "mk": "потребна е ротациона матрица 3x3 (или трансформација 4x4), а е дадена {shape}"},
    "transform.last_row": {"en": "not a homogeneous transform: last row {row} is not [0 0 0 1]",
                           "mk": "не е хомогена трансформација: последниот ред {row} не е [0 0 0 1]"},

    # ---- command line: click's usage errors (robocalc/cli/__init__.py usage_note), English as click
    "cli.usage": {"en": "{text}", "mk": "{text}"},
    "cli.see_help": {"en": "{what} (see '{path} --help')", "mk": "{what} (видете '{path} --help')"},
    "cli.missing_argument": {"en": "Missing argument {name}.{extra}", "mk": "недостасува аргументот {name}{extra}"},
    "cli.missing_option": {"en": "Missing option {name}.{extra}", "mk": "недостасува опцијата {name}{extra}"},
    "cli.no_such_command": {"en": "No such command {name!r}.", "mk": "нема команда {name!r}"},
    "cli.no_such_command_suggest": {"en": "No such command {name!r}. Did you mean {suggestions}?",
                                    "mk": "нема команда {name!r} (дали мислевте на {suggestions}?)"},
    "cli.no_such_option": {"en": "No such option: {name}", "mk": "нема опција {name}"},
    "cli.no_such_option_possible": {"en": "No such option: {name} (Possible options: {options})",
                                    "mk": "нема опција {name} (можни опции: {options})"},
    "cli.extra_arguments": {"en": "Got unexpected extra argument(s) ({args})", "mk": "вишок аргументи ({args})"},
    "cli.invalid_value": {"en": "Invalid value: {reason}", "mk": "неважечка вредност: {reason}"},
    "cli.invalid_value_for": {"en": "Invalid value for {name}: {reason}", "mk": "неважечка вредност за {name}: {reason}"},
    "cli.option_needs_value": {"en": "Option {name!r} requires an argument.", "mk": "опцијата {name!r} бара вредност"},
    "cli.option_takes_no_value": {"en": "Option {name!r} does not take a value.",
                                  "mk": "опцијата {name!r} не прима вредност"},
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
