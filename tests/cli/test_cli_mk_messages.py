"""Macedonian error messages, rendered from codes (issue 7 item 2): no regex translation.

Each row is a command line, its exit code, the English message (byte-identical to main before
the change) and the Macedonian one main printed through ``i18n.translate_message``'s patterns;
a fourth column, where given, is today's fuller Macedonian (text the patterns left in English is
now translated). Every Macedonian word main printed must still be printed.
"""

from __future__ import annotations

import re

import pytest

DEEP = "trans 1 2 '" + "(" * 120 + "1" + ")" * 120 + "'"

# (command line, exit code, English, Macedonian on main, Macedonian now when fuller)
SAMPLES = [
    ("rpy '[1 0 0; 0 1 0; 0 0 1'", 2,
     "unclosed '[' at column 1",
     "незатворена заграда '[' во колона 1", None),
    ('trans 1 2 3x', 2,
     'implicit multiplication: write 3*x at column 2',
     'имплицитно множење: напишете 3*x во колона 2', None),
    ("trans 1 2 '1+'", 2,
     'unexpected end of input at column 3',
     'неочекуван крај на внесот во колона 3', None),
    ("trans 1 2 '1$'", 2,
     "unexpected character '$' at column 2",
     "неочекуван знак '$' во колона 2", None),
    ("trans 1 2 'ж'", 2,
     "unexpected character 'ж' at column 1 (a Cyrillic letter: type names in Latin letters)",
     "неочекуван знак 'ж' во колона 1 (a Cyrillic letter: type names in Latin letters)",
     "неочекуван знак 'ж' во колона 1 (кирилска буква: имињата пишувајте ги со латиница)"),
    ("trans 1 2 '1)'", 2,
     "unexpected ')' at column 2",
     "неочекувано ')' во колона 2", None),
    ("trans 1 2 '(1'", 2,
     "unclosed '(' at column 1",
     "незатворена заграда '(' во колона 1", None),
    ("trans 1 2 ''", 2,
     'empty input at column 1',
     'празен внес во колона 1', None),
    ('trans 1 2 foo', 2,
     "unknown name 'foo' at column 1",
     "непознато име 'foo' во колона 1", None),
    ('trans 1 2 pii', 2,
     "unknown name 'pii' at column 1 (did you mean 'pi'?)",
     "непознато име 'pii' во колона 1 (дали мислевте на 'pi'?)", None),
    ("trans 1 2 'sinn(1)'", 2,
     "unknown function 'sinn' at column 1 (did you mean 'sin'?)",
     "непозната функција 'sinn' во колона 1 (дали мислевте на 'sin'?)", None),
    ("trans 1 2 'x.y'", 2,
     'attribute access is not allowed at column 2',
     'пристап до атрибути не е дозволен во колона 2', None),
    ("trans 1 2 'sin'", 2,
     "'sin' is a function: write sin(...) at column 1",
     "'sin' is a function: write sin(...) во колона 1",
     "'sin' е функција: напишете sin(...) во колона 1"),
    ("trans 1 2 'deg'", 2,
     "unit 'deg' without a number at column 1",
     "unit 'deg' without a number во колона 1",
     "единица 'deg' без број во колона 1"),
    ("trans 1 2 'atan2(1)'", 2,
     'atan2 takes 2 arguments, got 1 at column 1',
     'atan2 takes 2 arguments, got 1 во колона 1',
     'atan2 прима 2 аргументи, а се дадени 1 во колона 1'),
    ("trans 1 2 '1..2'", 2,
     "malformed number '1..' at column 1",
     "malformed number '1..' во колона 1",
     "неправилно напишан број '1..' во колона 1"),
    ("rpy '[]'", 2,
     'empty list',
     'празна листа', None),
    ("rpy '[1 0; 0 1 0]'", 2,
     'row 2 has 3 entries, expected 2',
     'редот 2 има 3 елементи, а се очекуваат 2', None),
    ("rpy '[1 0; 0 1]'", 2,
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x2',
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x2',
     'потребна е ротациона матрица 3x3 (или трансформација 4x4), а е дадена 2x2'),
    ("rpy '[[[1]]]'", 2,
     'lists nested too deeply at column 3',
     'премногу длабоко вгнездување во колона 3', None),
    ("rpy '[[1,0],2]'", 2,
     'cannot mix numbers and lists at column 2',
     'cannot mix numbers and lists во колона 2',
     'не може да се мешаат броеви и листи во колона 2'),
    ("rpy '[[1,0;2 3]]'", 2,
     'a nested list must be one row at column 2',
     'a nested list must be one row во колона 2',
     'вгнездена листа мора да биде еден ред во колона 2'),
    ('point 1,2', 2,
     'a point needs 3 values, got 2: 1,2',
     'a point needs 3 values, got 2: 1,2',
     'за точка се потребни 3 вредности, а се дадени 2: 1,2'),
    ("point '1,2;3,4'", 2,
     "unexpected ';' at column 2",
     "неочекувано ';' во колона 2", None),
    ('trans 1 2 1/0', 2,
     'division by zero at column 2',
     'делење со нула во колона 2', None),
    ('trans 1 2 0^-1', 2,
     'division by zero (0 to a negative power) at column 2',
     'делење со нула (0 to a negative power) во колона 2',
     'делење со нула (0 на негативен степен) во колона 2'),
    ('trans 1 2 1e999', 6,
     'number too large at column 1',
     'премногу голем број во колона 1', None),
    ("trans 1 2 'exp(1000)'", 6,
     'number too large at column 1',
     'премногу голем број во колона 1', None),
    ("trans 1 2 '10^400'", 6,
     'number too large at column 3',
     'премногу голем број во колона 3', None),
    ("trans 1 2 'sqrt(-1)'", 2,
     'math domain error: sqrt of a negative number at column 1',
     'математичка грешка (надвор од доменот): sqrt of a negative number во колона 1',
     'математичка грешка (надвор од доменот): sqrt од негативен број во колона 1'),
    ("trans 1 2 '(-1)^0.5'", 2,
     'math domain error: negative number to a fractional power at column 5',
     'математичка грешка (надвор од доменот): negative number to a fractional power во колона 5',
     'математичка грешка (надвор од доменот): негативен број на нецел степен во колона 5'),
    ("trans 1 2 'log(0)'", 2,
     'math domain error: log of a number ≤ 0 at column 1',
     'математичка грешка (надвор од доменот): log of a number ≤ 0 во колона 1',
     'математичка грешка (надвор од доменот): log од број ≤ 0 во колона 1'),
    ("trans 1 2 'asin(2)'", 2,
     'math domain error: asin of a number outside [-1, 1] at column 1',
     'математичка грешка (надвор од доменот): asin of a number outside [-1, 1] во колона 1',
     'математичка грешка (надвор од доменот): asin од број надвор од [-1, 1] во колона 1'),
    ('trans 1 2 @/nonexistent/x', 2,
     "unexpected character '@' at column 1",
     "неочекуван знак '@' во колона 1", None),
    ("trans 1 2 '[1,2]'", 2,
     "unexpected '[' (a list is not allowed here) at column 1",
     "неочекувано '[' (a list is not allowed here) во колона 1",
     "неочекувано '[' (листа не е дозволена овде) во колона 1"),
    ('trans 1 2 \'{"a": 1}\'', 2,
     'a JSON object needs a "value" (as printed by robocalc --json)',
     'a JSON object needs a "value" (as printed by robocalc --json)',
     'на JSON-објектот му треба "value" (како што печати robocalc --json)'),
    ('trans 1 2 \'{"value": 1, "unit": "grad"}\'', 2,
     "unknown unit 'grad' in JSON (deg or rad)",
     "unknown unit 'grad' in JSON (deg or rad)",
     "непозната единица 'grad' во JSON (deg или rad)"),
    ('trans 1 2 \'{"value": null}\'', 2,
     'the JSON value holds null (a number that was not finite)',
     'the JSON value holds null (a number that was not finite)',
     'JSON-вредноста содржи null (број што не бил конечен)'),
    ("trans 1 2 '{bad'", 2,
     'invalid JSON: Expecting property name enclosed in double quotes at column 2',
     'invalid JSON: Expecting property name enclosed in double quotes во колона 2',
     'неважечки JSON: Expecting property name enclosed in double quotes во колона 2'),
    ("rpy '[1 1 0; 0 1 0; 0 0 1]'", 3,
     'not a rotation matrix: orthonormality error ‖RᵀR−I‖ = 1.73, det = 1 (rounding tolerance 0.005; --force goes on with the nearest rotation); o_x = 1 — a rotation needs 0 there; a misprint?',
     'не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = 1.73, det = 1 (толеранција на заокружување 0.005; --force продолжува со најблиската ротација)',
     'не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = 1.73, det = 1 (толеранција на заокружување 0.005; --force продолжува со најблиската ротација); o_x = 1 — за ротација таму треба 0; печатна грешка?'),
    ("rpy '[1 0 0; 0 1 0; 0 0 0]' --force", 3,
     'not a rotation matrix: orthonormality error ‖RᵀR−I‖ = 1, det = 0 (rounding tolerance 0.005; singular, cannot be repaired); a_z = 0 — a rotation needs 1 there; a misprint?',
     'не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = 1, det = 0 (толеранција на заокружување 0.005; singular, cannot be repaired)',
     'не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = 1, det = 0 (толеранција на заокружување 0.005; сингуларна, не може да се поправи); a_z = 0 — за ротација таму треба 1; печатна грешка?'),
    ("inverse '[1 0 0 0; 0 1 0 0; 0 0 1 0; 1 0 0 1]'", 3,
     'not a homogeneous transform: last row [1.0, 0.0, 0.0, 1.0] is not [0 0 0 1]',
     'не е хомогена трансформација: last row [1.0, 0.0, 0.0, 1.0] is not [0 0 0 1]',
     'не е хомогена трансформација: последниот ред [1.0, 0.0, 0.0, 1.0] не е [0 0 0 1]'),
    ('rpy', 2,
     "Missing argument 'matrix'. (see 'robocalc rpy --help')",
     "недостасува аргументот 'matrix' (видете 'robocalc rpy --help')", None),
    ('rpy --foo M', 2,
     "Got unexpected extra argument(s) (M) (see 'robocalc rpy --help')",
     "Got unexpected extra argument(s) (M) (видете 'robocalc rpy --help')",
     "вишок аргументи (M) (видете 'robocalc rpy --help')"),
    ('rpy --jsn M', 2,
     "Got unexpected extra argument(s) (M) (see 'robocalc rpy --help')",
     "Got unexpected extra argument(s) (M) (видете 'robocalc rpy --help')",
     "вишок аргументи (M) (видете 'robocalc rpy --help')"),
    ('nosuch', 2,
     "No such command 'nosuch'. (see 'robocalc --help')",
     "нема команда 'nosuch' (видете 'robocalc --help')", None),
    ('trans 1 2 3 4', 2,
     'trans needs 3 values, got 4: 1 2 3 4',
     'trans needs 3 values, got 4: 1 2 3 4',
     'за trans се потребни 3 вредности, а се дадени 4: 1 2 3 4'),
    ('trans 1 2 3 4 5', 2,
     'trans needs 3 values, got 5: 1 2 3 4 5',
     'trans needs 3 values, got 5: 1 2 3 4 5',
     'за trans се потребни 3 вредности, а се дадени 5: 1 2 3 4 5'),
    ('--precision 99 trans 1 2 3', 2,
     "Invalid value for '--precision': 99 is not in the range 0<=x<=17. (see 'robocalc --help')",
     "неважечка вредност за '--precision': 99 is not in the range 0<=x<=17. (видете 'robocalc --help')", None),
    ('convert foo bar M', 2,
     "unknown kind 'foo': choose one of matrix, euler, zxz, rpy, angles, quat, axis-angle",
     "unknown kind 'foo': choose one of matrix, euler, zxz, rpy, angles, quat, axis-angle",
     "непознат вид 'foo': изберете еден од matrix, euler, zxz, rpy, angles, quat, axis-angle"),
    ('ik', 2,
     "give a robot (see 'robocalc robots'), a .toml file, or --dh 'θ d a α; ...'",
     "give a robot (see 'robocalc robots'), a .toml file, or --dh 'θ d a α; ...'",
     "дајте робот (видете 'robocalc robots'), датотека .toml или --dh 'θ d a α; ...'"),
    ('exercise list --type foo', 2,
     "--type is exercise or example, not 'foo'",
     "--type is exercise or example, not 'foo'",
     "--type е exercise (задача) или example (пример), а не 'foo'"),
    (DEEP, 6,
     'nesting deeper than 100 levels at column 101',
     'nesting deeper than 100 levels во колона 101',
     'вгнездување подлабоко од 100 нивоа во колона 101'),
    ('axis-angle --to-matrix 1,1,0', 2,
     'k and θ go with --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30',
     'k and θ go with --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30',
     'k и θ одат со --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30'),
    ("apply I '[q,1,2]'", 2,
     "unknown name 'q' at column 2",
     "непознато име 'q' во колона 2", None),
    ('dh 1 2 3', 2,
     "Missing argument 'alpha'. (see 'robocalc dh --help')",
     "недостасува аргументот 'alpha' (видете 'robocalc dh --help')", None),
    ('fk planar2 1,2,3', 2,
     "unknown robot 'planar2': choose one of cylindrical, planar-2r, planar-3r, planar-rp, puma560, rrr, scara, simple-6r, spatial-3r, spherical, stanford or give a .toml file",
     "unknown robot 'planar2': choose one of cylindrical, planar-2r, planar-3r, planar-rp, puma560, rrr, scara, simple-6r, spatial-3r, spherical, stanford or give a .toml file",
     "непознат робот 'planar2': изберете еден од cylindrical, planar-2r, planar-3r, planar-rp, puma560, rrr, scara, simple-6r, spatial-3r, spherical, stanford или дадете .toml датотека"),
    (['rpy', '[1 0 0\n0 1 x\n0 0 1]'], 2,
     "unknown name 'x' at line 2, column 5",
     "непознато име 'x' во ред 2, колона 5", None),
    (['rpy', '[1 0 0\n0 1 0 0\n0 0 1]'], 2,
     'row 2 has 4 entries, expected 3',
     'редот 2 има 4 елементи, а се очекуваат 3', None),
    ('rpy @/nonexistent/x', 2,
     "cannot read '/nonexistent/x': No such file or directory",
     "не може да се прочита '/nonexistent/x': No such file or directory", None),
    ("rpy '[1 0 0; 0 1 0]'", 2,
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x3',
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x3',
     'потребна е ротациона матрица 3x3 (или трансформација 4x4), а е дадена 2x3'),
    ("rpy '[1 0; 0 1 0]'", 2,
     'row 2 has 3 entries, expected 2',
     'редот 2 има 3 елементи, а се очекуваат 2', None),
    ('point 1,2,3,4,5', 2,
     'a point needs 3 values, got 5: 1,2,3,4,5',
     'a point needs 3 values, got 5: 1,2,3,4,5',
     'за точка се потребни 3 вредности, а се дадени 5: 1,2,3,4,5'),
    ('--foo rpy M', 2,
     "No such option: --foo (Possible options: --force) (see 'robocalc --help')",
     "нема опција --foo (Possible options: --force) (видете 'robocalc --help')",
     "нема опција --foo (можни опции: --force) (видете 'robocalc --help')"),
    ('rpyy M', 2,
     "No such command 'rpyy'. Did you mean 'rpy'? (see 'robocalc --help')",
     "нема команда 'rpyy' Did you mean 'rpy'? (видете 'robocalc --help')",
     "нема команда 'rpyy' (дали мислевте на 'rpy'?) (видете 'robocalc --help')"),
    ('exercise nosuch', 2,
     "No such command 'nosuch'. (see 'robocalc exercise --help')",
     "нема команда 'nosuch' (видете 'robocalc exercise --help')", None),
    ('angles M --seq', 2,
     "Option '--seq' requires an argument.",
     "Option '--seq' requires an argument.",
     "опцијата '--seq' бара вредност"),
    ('exercise list --chapter x', 2,
     "Invalid value for '--chapter' / '-c': 'x' is not a valid int. (see 'robocalc exercise list --help')",
     "неважечка вредност за '--chapter' / '-c': 'x' is not a valid int. (видете 'robocalc exercise list --help')", None),
    ('rpy M N', 2,
     "Got unexpected extra argument(s) (N) (see 'robocalc rpy --help')",
     "Got unexpected extra argument(s) (N) (видете 'robocalc rpy --help')",
     "вишок аргументи (N) (видете 'robocalc rpy --help')"),
    ("quat from-matrix '[1 0; 0 1]'", 2,
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x2',
     'a 3x3 rotation matrix (or a 4x4 transform) is needed, got 2x2',
     'потребна е ротациона матрица 3x3 (или трансформација 4x4), а е дадена 2x2'),
    ("convert quat matrix '1,0,0'", 2,
     'expected 4 entries, got 3',
     'се очекуваат 4 елементи, а се дадени 3', None),
    ("trans 1 2 'tann(1)'", 2,
     "unknown function 'tann' at column 1 (did you mean 'tan'?)",
     "непозната функција 'tann' во колона 1 (дали мислевте на 'tan'?)", None),
    ("trans 1 2 '1,5'", 2,
     "unexpected ',' at column 2 (use a decimal point: 1.5)",
     "неочекувано ',' во колона 2 (use a decimal point: 1.5)",
     "неочекувано ',' во колона 2 (користете децимална точка: 1.5)"),
    ('fk puma560 --batch /nonexistent/x', 2,
     "cannot read '/nonexistent/x': No such file or directory",
     "не може да се прочита '/nonexistent/x': No such file or directory", None),
]


def _words(text: str) -> list[str]:
    return re.findall(r"[\u0400-\u04ff]+", text)


@pytest.mark.parametrize("line,code,en,mk_main,mk_now", SAMPLES,
                         ids=[str(s[0])[:40] for s in SAMPLES])
def test_messages_in_both_languages(cli, line, code, en, mk_main, mk_now):
    def run(lang):
        return cli(line + ["--lang", lang] if isinstance(line, list) else f"{line} --lang {lang}")

    r = run("en")
    assert (r.code, r.err) == (code, f"robocalc: error: {en}\n")
    r = run("mk")
    assert (r.code, r.err) == (code, f"robocalc: грешка: {mk_now or mk_main}\n")
    missing = [w for w in _words(mk_main) if w not in _words(r.err)]
    assert not missing, missing          # nothing main said in Macedonian went back to English


def test_the_samples_cover_every_removed_pattern():
    """One sample at least for each pattern of the removed i18n._MESSAGE_PATTERNS_MK that a
    command can reach (the core's "target is out of reach" goes through cli/ik.py's own table)."""
    mk = " ".join(s[3] for s in SAMPLES)
    for piece in ["во ред", "во колона", "дали мислевте на", "видете '", "неочекуван крај на внесот",
                  "неочекуван знак", "неочекувано '", "незатворена заграда", "празен внес", "празна листа",
                  "непознато име", "непозната функција", "имплицитно множење", "пристап до атрибути",
                  "редот 2 има", "се очекуваат 4 елементи", "делење со нула", "премногу голем број",
                  "премногу длабоко вгнездување", "математичка грешка", "не може да се прочита",
                  "не е ротациона матрица", "толеранција на заокружување", "--force продолжува",
                  "не е хомогена трансформација", "недостасува аргументот", "нема команда", "нема опција",
                  "неважечка вредност за"]:
        assert piece in mk, piece


def test_rounded_rotation_note_in_macedonian(cli):
    M = "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"
    r = cli(f"rpy '{M}' --lang mk")
    assert r.code == 0 and ("забелешка: ортонормирана само до 0.0022 (‖RᵀR−I‖, det = 0.999549): "
                            "заокружени елементи, користени како што се") in r.out
    assert "note: orthonormal only to 0.0022" in cli(f"rpy '{M}'").out


def test_missing_option_in_macedonian():
    """click's MissingParameter for an option (no robocalc command has a required option)."""
    from robocalc.cli import _click_module, usage_note
    from robocalc.messages import render

    exceptions, _ = _click_module()
    e = exceptions.MissingParameter(param_hint="'--out'", param_type="option")
    n = usage_note(e)
    assert render(n, "en") == e.format_message() == "Missing option '--out'."
    assert render(n, "mk") == "недостасува опцијата '--out'"


def test_a_usage_error_click_words_otherwise_stays_in_clicks_english():
    from robocalc.cli import _click_module, usage_note
    from robocalc.messages import render

    exceptions, _ = _click_module()
    e = exceptions.NoSuchOption("--x", message="something click says")
    assert render(usage_note(e), "mk") == render(usage_note(e), "en") == "something click says"
