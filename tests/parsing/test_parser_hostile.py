"""Hostile input: code, attribute access, huge numbers, deep nesting, huge arguments.

Every case is refused with ParseError or LimitError (both InputError) and nothing runs.
"""

from __future__ import annotations

import pytest

from robocalc.errors import InputError, LimitError, ParseError
from robocalc.parsing import (LIMITS, parse_angle, parse_angles, parse_expression, parse_matrix,
                              parse_matrix_exact, parse_scalar, parse_vector, read_input,
                              to_sympy)

CODE = [
    "__import__('os').system('x')",
    "__import__(\"os\").system(\"touch /tmp/robocalc-pwned\")",
    "().__class__",
    "().__class__.__bases__[0].__subclasses__()",
    "a.b",
    "sin.__globals__",
    "x.real",
    "[1, 2].pop()",
    "lambda: 1",
    "lambda x: x",
    "f'{1+1}'",
    'f"{__import__(\'os\')}"',
    "1; import os",
    "1\nimport os",
    "import os",
    "exec('1')",
    "eval('1')",
    "open('/etc/passwd')",
    "getattr(1, 'real')",
    "globals()",
    "os.system('ls')",
    "x = 1",
    "1 if 1 else 2",
    "[x for x in range(9)]",
    "{}",
    "{'a': 1}",
    "`ls`",
    "$(ls)",
    "1 # comment",
    "b'1'",
    "\\x41",
    "1 & 2",
    "~1",
    "1 @ 2",
    "1 < 2",
    "2!",
    "%d",
]


@pytest.mark.parametrize("text", CODE)
def test_code_is_refused(text, tmp_path):
    for fn in (parse_scalar, parse_angle, parse_vector, parse_matrix, parse_angles):
        with pytest.raises((ParseError, LimitError, InputError)):
            fn(text)
    with pytest.raises(InputError):
        parse_expression(text)


@pytest.mark.parametrize("text", ["a.b", "x.real", "sin.__globals__", "().__class__"])
def test_attribute_access_names_the_column(text):
    with pytest.raises(ParseError) as e:
        parse_expression(text)
    assert "attribute access is not allowed" in str(e.value)
    assert e.value.column == text.index(".") + 1


def test_no_side_effect(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for text in ("__import__('os').system('touch pwned')", "open('pwned', 'w')"):
        for fn in (parse_scalar, parse_expression):
            with pytest.raises(InputError):
                fn(text)
    assert not (tmp_path / "pwned").exists()


@pytest.mark.parametrize("text", ["9**9**9**9", "9^9^9^9", "10^400", "1e400", "2e308",
                                  "exp(1000)", "cosh(1e6)", "(10^300)*(10^300)",
                                  "1e99999999999", "10^10^10"])
def test_huge_numbers_are_limit_errors(text):
    with pytest.raises(LimitError):
        parse_scalar(text)
    with pytest.raises(LimitError):
        parse_scalar(text, exact=True)


@pytest.mark.parametrize("text", ["x^(10^10)", "9**9**9**9", "(2^1000)^1000", "x^1001",
                                  "1e5000", "2^1000*2^1000*" * 30 + "1"])
def test_huge_symbolic_powers_are_limit_errors(text):
    with pytest.raises(LimitError):
        to_sympy(parse_expression(text))


def test_long_number_literal():
    with pytest.raises(LimitError, match="number literal longer"):
        parse_scalar("1" * 500)


@pytest.mark.parametrize("fn", [parse_scalar, parse_angle, parse_vector, parse_matrix, parse_expression])
def test_deep_nesting(fn):
    with pytest.raises(LimitError, match="nesting deeper than 100"):
        fn("(" * 10_000 + "1" + ")" * 10_000)
    with pytest.raises(LimitError):
        fn("-" * 5000 + "1")
    with pytest.raises(LimitError):
        fn("sin(" * 500 + "1" + ")" * 500)


def test_deep_brackets_and_json():
    with pytest.raises(LimitError):
        parse_matrix("[" * 10_000 + "1" + "]" * 10_000)
    with pytest.raises(LimitError):
        parse_matrix('{"value": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(LimitError):
        parse_scalar("2^" * 1000 + "2")


def test_moderate_nesting_is_fine():
    assert parse_scalar("(" * 50 + "1" + ")" * 50) == 1.0


def test_long_flat_expressions_do_not_recurse():
    # n-ary sums and products keep the tree shallow: no RecursionError anywhere
    text = "+".join(["1"] * 40_000)
    assert parse_scalar(text) == 40_000.0
    assert to_sympy(parse_expression(text)) == 40_000
    assert parse_scalar("*".join(["1"] * 40_000)) == 1.0


def test_huge_arguments_refused_before_tokenizing():
    huge = "1" * 50_000_000
    for fn in (parse_scalar, parse_angle, parse_vector, parse_matrix, parse_angles,
               parse_matrix_exact, parse_expression, read_input):
        with pytest.raises(LimitError):
            fn(huge)
    with pytest.raises(LimitError):
        parse_scalar("1+" * 60_000 + "1")   # beyond max_expr for one expression


def test_matrix_size_bounds():
    row = " ".join(["1"] * 101)
    with pytest.raises(LimitError, match="matrix larger than 100×100"):
        parse_matrix(f"[{row}]")
    with pytest.raises(LimitError):
        parse_matrix("\n".join(["1 2"] * 101))
    with pytest.raises(LimitError, match="more than 10000 entries"):
        parse_vector(",".join(["1"] * (LIMITS.max_entries + 1)))


def test_limits_are_configurable(monkeypatch):
    monkeypatch.setattr(LIMITS, "max_depth", 5)
    with pytest.raises(LimitError, match="nesting deeper than 5"):
        parse_scalar("((((((1))))))")
    monkeypatch.setattr(LIMITS, "max_expr", 10)
    with pytest.raises(LimitError):
        parse_scalar("1+1+1+1+1+1")


@pytest.mark.parametrize("text", ["\x00", "1\x00", "\u202e1", "1\u200b+1", "ℵ", "١٢", "１"])
def test_odd_characters(text):
    with pytest.raises(ParseError):
        parse_scalar(text)


def test_recursion_never_escapes_even_with_a_raised_depth_limit(monkeypatch):
    monkeypatch.setattr(LIMITS, "max_depth", 10 ** 9)
    for text in ("(" * 20_000 + "1" + ")" * 20_000, "-" * 20_000 + "1", "2^" * 20_000 + "2"):
        with pytest.raises(LimitError):
            parse_scalar(text)
        with pytest.raises(LimitError):
            parse_expression(text)


@pytest.mark.parametrize("text", ["tan(10^300*pi/2 + pi/2)", "cot(10^20*pi)"])
def test_exact_poles_are_domain_errors(text):
    with pytest.raises(InputError, match="math domain error"):
        parse_scalar(text, exact=True)
