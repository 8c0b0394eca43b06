"""The safe parser: spellings, robocalc JSON as input, exact mode, shorthand, error messages."""

from __future__ import annotations

import json
import math
import random
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.errors import InputError, LimitError, ParseError, RobocalcError
from robocalc.parsing import (DomainError, evaluate, free_symbols, parse_angle, parse_angles,
                              parse_axis_angle, parse_expression, parse_matrix, parse_matrix_exact,
                              parse_scalar, parse_vector, read_input, to_sympy)

D = math.pi / 180
S3 = math.sqrt(3)
R60 = [[0.5, -S3 / 2], [S3 / 2, 0.5]]

SPELLINGS = [
    # scalars
    ("scalar", "0.866", 0.866),
    ("scalar", "1/2", 0.5),
    ("scalar", "sqrt(3)/2", S3 / 2),
    ("scalar", "pi/6", math.pi / 6),
    ("scalar", "π/6", math.pi / 6),
    ("scalar", "\u22120.5", -0.5),                 # Unicode minus
    ("scalar", "1e-3", 1e-3),
    ("scalar", "1.5E+2", 150.0),
    ("scalar", ".5", 0.5),
    ("scalar", "1.", 1.0),
    ("scalar", "  42 ", 42.0),
    ("scalar", "2^10", 1024.0),
    ("scalar", "2**10", 1024.0),
    ("scalar", "-2^2", -4.0),
    ("scalar", "2^-1", 0.5),
    ("scalar", "2^3^2", 512.0),
    ("scalar", "6/2/3", 1.0),
    ("scalar", "2 * -3", -6.0),
    ("scalar", "2×3", 6.0),
    ("scalar", "2·3", 6.0),
    ("scalar", "((1+2))*3", 9.0),
    ("scalar", "tg(pi/4)", 1.0),
    ("scalar", "ctg(pi/4)", 1.0),
    ("scalar", "atan2(1, 1)", math.pi / 4),
    ("scalar", "sqrt(abs(-4))", 2.0),
    ("scalar", "cos(acos(0.3))", 0.3),
    ("scalar", "ln(e^2)", 2.0),
    ("scalar", "log(exp(1))", 1.0),
    ("scalar", "sign(-3)", -1.0),
    ("scalar", "sec(0) + csc(pi/2)", 2.0),
    ("scalar", "sin(30°)", 0.5),
    ("scalar", "Sin(pi/2)", 1.0),
    ("scalar", "sqrt(2)/2*sqrt(2)", 1.0),
    ("scalar", '{"kind": "scalar", "title": "", "value": 0.25, "notes": [], "meta": {}}', 0.25),
    # angles (radians out)
    ("angle", "30deg", 30 * D),
    ("angle", "30 deg", 30 * D),
    ("angle", "30°", 30 * D),
    ("angle", "30º", 30 * D),
    ("angle", "30 degrees", 30 * D),
    ("angle", "180^0", math.pi),
    ("angle", "0.5236rad", 0.5236),
    ("angle", "pi/6", math.pi / 6),
    ("angle", "2*π", 2 * math.pi),
    ("angle", "-45°", -45 * D),
    ("angle", "\u221290°", -90 * D),
    ("angle", "1/2 rad", 0.5),
    ("angle", "(1/2) deg", 0.5 * D),
    ("angle", "45", 45 * D),
    ("angle", "90° + 30°", 120 * D),
    ("angle", "asin(1/2)", math.pi / 6),
    ("angle", "atan2(1, 1)*180/pi", 45 * D),
    ("angle", '{"kind": "angle", "value": 30.0, "unit": "deg"}', 30 * D),
    ("angle", '{"kind": "angle", "value": 0.25, "unit": "rad"}', 0.25),
    # vectors
    ("vector", "1,2,3", [1, 2, 3]),
    ("vector", "1 2 3", [1, 2, 3]),
    ("vector", "[1, 2, 3]", [1, 2, 3]),
    ("vector", "[1 2 3]", [1, 2, 3]),
    ("vector", "[1 -2]", [1, -2]),
    ("vector", "[1 - 2]", [-1]),
    ("vector", "[1 +2]", [1, 2]),
    ("vector", "[1 + 2]", [3]),
    ("vector", "[2*3 -4]", [6, -4]),
    ("vector", "[\u22121 \u22122]", [-1, -2]),
    ("vector", "[1e-3 -1e-3]", [1e-3, -1e-3]),
    ("vector", "[(1) (2)]", [1, 2]),
    ("vector", "[sqrt(2)/2, 0, pi/4]", [math.sqrt(2) / 2, 0, math.pi / 4]),
    ("vector", "[1;2;3]", [1, 2, 3]),
    ("vector", "[[1,2,3]]", [1, 2, 3]),
    ("vector", "[[1],[2],[3]]", [1, 2, 3]),
    ("vector", '{"kind": "point", "title": "p", "value": [5, 7, 4], "notes": [], "meta": {}}',
     [5, 7, 4]),
    ("vector", "(5, 7, 4)", [5, 7, 4]),
    ("vector", "[(1+2) 3]", [3, 3]),
    ("scalar", "√3/2", S3 / 2),
    ("scalar", "2*√(4)", 4.0),
    # matrices
    ("matrix", "[[1,0],[0,1]]", [[1, 0], [0, 1]]),
    ("matrix", "[(1, 0), (0, 1)]", [[1, 0], [0, 1]]),
    ("matrix", "[1 0; 0 1]", [[1, 0], [0, 1]]),
    ("matrix", "[1, 0; 0, 1]", [[1, 0], [0, 1]]),
    ("matrix", "[1 0;0 1;]", [[1, 0], [0, 1]]),
    ("matrix", "1 0\n0 1", [[1, 0], [0, 1]]),
    ("matrix", "1 0\r\n0 1\r\n", [[1, 0], [0, 1]]),
    ("matrix", "[1 0\n 0 1]", [[1, 0], [0, 1]]),
    ("matrix", "[\n  [1, 0],\n  [0, 1]\n]", [[1, 0], [0, 1]]),
    ("matrix", "[[1,0];[0,1]]", [[1, 0], [0, 1]]),
    ("matrix", "[cos(pi/3) -sin(pi/3); sin(pi/3) cos(pi/3)]", R60),
    ("matrix", "[0.5 −0.866; 0.866 0.5]", [[0.5, -0.866], [0.866, 0.5]]),
    ("matrix", "[1 2 3]", [[1, 2, 3]]),
    ("matrix", '{"kind": "rotation", "value": [[1, 0], [0, -1]], "notes": [], "meta": {}}',
     [[1, 0], [0, -1]]),
]


@pytest.mark.parametrize("kind,text,expected", SPELLINGS, ids=[s[1][:40] for s in SPELLINGS])
def test_spellings(kind, text, expected):
    fn = {"scalar": parse_scalar, "angle": parse_angle, "vector": parse_vector,
          "matrix": parse_matrix}[kind]
    got = fn(text)
    if kind in ("scalar", "angle"):
        assert isinstance(got, float)
        assert got == pytest.approx(expected, abs=1e-12)
    else:
        assert isinstance(got, np.ndarray)
        np.testing.assert_allclose(got, np.array(expected, dtype=float), atol=1e-12)


def test_spellings_table_is_large():
    assert len(SPELLINGS) >= 40


def test_angle_rad_option_and_angles():
    assert parse_angle("1", rad=True) == 1.0
    assert parse_angle("90", rad=True) == 90.0
    assert parse_angle("90deg", rad=True) == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(parse_angles("10,20,30"), np.radians([10, 20, 30]))
    np.testing.assert_allclose(parse_angles("[10 20 30]"), np.radians([10, 20, 30]))
    np.testing.assert_allclose(parse_angles("[180^0, 90^0, -45^0]"), np.radians([180, 90, -45]))
    np.testing.assert_allclose(parse_angles("[pi/2, 30°, 0.1rad, 45]"),
                               [math.pi / 2, math.radians(30), 0.1, math.radians(45)])
    np.testing.assert_allclose(parse_angles("[30 deg 45 deg]"), np.radians([30, 45]))
    np.testing.assert_allclose(parse_angles("1, 2", rad=True), [1, 2])
    with pytest.raises(InputError, match="expected 3 entries, got 2"):
        parse_angles("10, 20", n=3)


def test_python_values_accepted():
    assert parse_scalar(0.5) == 0.5
    assert parse_angle(30) == pytest.approx(math.pi / 6)
    np.testing.assert_allclose(parse_vector([5, 7, "sqrt(4)"]), [5, 7, 2])
    np.testing.assert_allclose(parse_matrix([[1, 0], [0, 1]]), np.eye(2))


def test_vector_length_and_shapes():
    with pytest.raises(InputError) as e:
        parse_vector("[1, 2]", n=3)
    assert str(e.value) == "expected 3 entries, got 2"
    assert parse_vector("[1,2,3,4]", n=(3, 4)).shape == (4,)
    with pytest.raises(InputError) as e:
        parse_vector("[1 2; 3 4]")
    assert str(e.value) == "expected a vector, got a 2×2 matrix"
    assert parse_matrix("[1 0; 0 1]", shape=(2, 2)).shape == (2, 2)
    assert parse_matrix("[1 0 0; 0 1 0]", shape=(None, 3)).shape == (2, 3)
    m4 = "[1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0 1]"
    assert parse_matrix(m4, shape=[(3, 3), (4, 4)]).shape == (4, 4)
    assert parse_matrix(m4, shape=((3, 3), (4, 4))).shape == (4, 4)
    with pytest.raises(InputError) as e:
        parse_matrix("[1 0; 0 1]", shape=[(3, 3), (4, 4)])
    assert str(e.value) == "expected a 3×3 or 4×4 matrix, got 2×2"
    with pytest.raises(InputError) as e:
        parse_matrix("[1 0; 0 1]", shape=(3, 3))
    assert str(e.value) == "expected a 3×3 matrix, got 2×2"


def test_ragged_rows():
    with pytest.raises(InputError) as e:
        parse_matrix("[1 2 3 4; 5 6 7]")
    assert str(e.value) == "row 2 has 3 entries, expected 4"
    with pytest.raises(InputError) as e:
        parse_matrix("[[1,2,3,4],[5,6,7,8],[1,2,3]]")
    assert str(e.value) == "row 3 has 3 entries, expected 4"
    with pytest.raises(InputError) as e:
        parse_matrix("1 2 3 4\n5 6 7")
    assert str(e.value) == "row 2 has 3 entries, expected 4"


# ---------------------------------------------------------------- robocalc JSON as input

def _json_of(kind, value, rad=False, exact=None):
    from robocalc.cli import options
    from robocalc.cli.output import Result, to_json_obj

    old = options.current.rad, options.current.exact
    options.current.rad, options.current.exact = rad, exact is not None
    try:
        return json.dumps(to_json_obj(Result(kind, value, title="t", exact=exact)),
                          ensure_ascii=False)
    finally:
        options.current.rad, options.current.exact = old


def test_round_trip_of_output_json():
    t = np.array([[0.527, -0.574, 0.628, 5], [0.369, 0.819, 0.439, 3],
                  [-0.766, 0, 0.643, 2], [0, 0, 0, 1]])
    np.testing.assert_array_equal(parse_matrix(_json_of("transform", t), shape=(4, 4)), t)
    v = np.array([1 / 3, -2.5, 1e-17])
    np.testing.assert_array_equal(parse_vector(_json_of("vector", v), n=3), v)
    assert parse_scalar(_json_of("scalar", math.pi / 7)) == math.pi / 7
    a = 0.123456789
    assert parse_angle(_json_of("angle", a)) == pytest.approx(a, abs=1e-15)
    assert parse_angle(_json_of("angle", a, rad=True)) == a
    # a radians JSON stays radians even when the reader defaults to degrees, and vice versa
    assert parse_angle(_json_of("angle", a, rad=True), rad=False) == a
    assert parse_angle(_json_of("angle", a), rad=True) == pytest.approx(a, abs=1e-15)
    angs = np.array([0.1, -0.2, 3.0])
    np.testing.assert_allclose(parse_angles(_json_of("angles", angs)), angs, atol=1e-15)
    k, th = parse_axis_angle(_json_of("axis_angle", (np.array([0, 0, 1.0]), 1.25)))
    np.testing.assert_array_equal(k, [0, 0, 1])
    assert th == pytest.approx(1.25, abs=1e-15)


def test_json_exact_and_errors():
    import sympy

    text = _json_of("matrix", np.array([[0.5, S3 / 2]]),
                    exact=sympy.Matrix([[sympy.Rational(1, 2), sympy.sqrt(3) / 2]]))
    assert parse_matrix_exact(text) == sympy.Matrix([[sympy.Rational(1, 2), sympy.sqrt(3) / 2]])
    sols = json.dumps({"kind": "solutions", "value": [{"kind": "angles", "value": [1, 2, 3]},
                                                      {"kind": "angles", "value": [4, 5, 6]}]})
    with pytest.raises(InputError) as e:
        parse_vector(sols)
    assert str(e.value) == 'this JSON holds 2 solutions: pick one with -#N (stdin) or @file#N, e.g. -#1'
    with pytest.raises(InputError, match="solutions"):
        parse_matrix(sols)
    with pytest.raises(InputError, match='needs a "value"'):
        parse_vector('{"kind": "vector"}')
    with pytest.raises(ParseError, match="invalid JSON"):
        parse_vector('{"value": [1, 2,]}')
    with pytest.raises(InputError, match="null"):
        parse_vector('{"value": [1, null]}')


def test_axis_angle_text():
    k, th = parse_axis_angle("[0,0,1], 90deg")
    np.testing.assert_array_equal(k, [0, 0, 1])
    assert th == pytest.approx(math.pi / 2)
    assert parse_axis_angle("[1 0 0] pi/3")[1] == pytest.approx(math.pi / 3)


# ---------------------------------------------------------------- stdin and files

def test_read_input(tmp_path, monkeypatch):
    import io

    f = tmp_path / "m.txt"
    f.write_text("[1 0; 0 1]\n", encoding="utf-8")
    assert read_input(f"@{f}") == "[1 0; 0 1]\n"
    np.testing.assert_array_equal(parse_matrix(read_input(f"@{f}")), np.eye(2))
    monkeypatch.setattr(sys, "stdin", io.StringIO("1,2,3"))
    assert read_input("-") == "1,2,3"
    assert read_input("[1 2]") == "[1 2]"
    with pytest.raises(InputError) as e:
        read_input(f"@{tmp_path / 'nope.txt'}")
    assert str(e.value).startswith(f"cannot read '{tmp_path / 'nope.txt'}': No such file")
    big = tmp_path / "big.txt"
    big.write_bytes(b"1" * 1_000_001)
    with pytest.raises(LimitError):
        read_input(f"@{big}")
    monkeypatch.setattr(sys, "stdin", io.StringIO("2" * 1_000_001))
    with pytest.raises(LimitError):
        read_input("-")


# ---------------------------------------------------------------- exact mode

def test_exact_mode():
    import sympy

    assert parse_scalar("sqrt(3)/2", exact=True) == sympy.sqrt(3) / 2
    assert parse_scalar("0.5", exact=True) == sympy.Rational(1, 2)
    assert parse_scalar("1e-3", exact=True) == sympy.Rational(1, 1000)
    assert parse_scalar("2.50E2", exact=True) == sympy.Integer(250)
    assert parse_scalar("pi/6", exact=True) == sympy.pi / 6
    assert parse_angle("30", exact=True) == sympy.pi / 6
    assert parse_angle("30°", exact=True) == sympy.pi / 6
    assert parse_angle("pi/4", exact=True) == sympy.pi / 4
    m = parse_matrix_exact("[0.5 -sqrt(3)/2; sqrt(3)/2 0.5]", shape=(2, 2))
    assert m == sympy.Matrix([[sympy.Rational(1, 2), -sympy.sqrt(3) / 2],
                              [sympy.sqrt(3) / 2, sympy.Rational(1, 2)]])
    with pytest.raises(DomainError):
        parse_scalar("sqrt(-1)", exact=True)
    with pytest.raises(LimitError):
        parse_scalar("10^400", exact=True)


def test_import_does_not_load_sympy():
    code = "import robocalc.parsing, sys; assert 'sympy' not in sys.modules, 'sympy imported'"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    code = ("import robocalc.parsing as p, sys; p.parse_matrix('[1 0; 0 1]'); p.parse_angle('30');"
            "p.evaluate(p.parse_expression('c1', shorthand=True), {'theta1': 0.0});"
            "assert 'sympy' not in sys.modules")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


# ---------------------------------------------------------------- symbolic and shorthand

def test_shorthand_evaluate_and_sympy():
    import sympy

    node = parse_expression("c1*c2 - s1*s2", shorthand=True)
    assert free_symbols(node) == {"theta1", "theta2"}
    ref = parse_expression("cos(theta1 + theta2)")
    rng = np.random.default_rng(7)
    env = {"theta1": rng.uniform(-np.pi, np.pi, 50), "theta2": rng.uniform(-np.pi, np.pi, 50)}
    np.testing.assert_allclose(evaluate(node, env), evaluate(ref, env), atol=1e-12)
    np.testing.assert_allclose(evaluate(node, env), np.cos(env["theta1"] + env["theta2"]),
                               atol=1e-12)
    t1, t2 = sympy.symbols("theta1 theta2")
    assert sympy.simplify(to_sympy(node) - sympy.cos(t1 + t2)) == 0
    assert to_sympy(parse_expression("C12", shorthand=True)) == sympy.cos(t1 + t2)
    assert to_sympy(parse_expression("s234", shorthand=True)) == sympy.sin(sum(sympy.symbols("theta2:5")))


@pytest.mark.parametrize("spelling", ["th1", "theta1", "θ1", "θ₁", "q1", "Theta1", "theta_1"])
def test_theta_aliases(spelling):
    assert free_symbols(parse_expression(spelling, shorthand=True)) == {"theta1"}


@pytest.mark.parametrize("spelling,name", [
    ("qd1", "thetad1"), ("dq1", "thetad1"), ("θ\u03071", "thetad1"), ("thetad1", "thetad1"),
    ("qdd2", "thetadd2"), ("ddq2", "thetadd2"), ("θ\u03082", "thetadd2"),
    ("l1", "l1"), ("L1", "l1"), ("d3", "d3"), ("a2", "a2"), ("alpha2", "alpha2"), ("α2", "alpha2"),
])
def test_other_aliases(spelling, name):
    assert free_symbols(parse_expression(spelling, shorthand=True)) == {name}


def test_symbols_whitelist_and_callable():
    node = parse_expression("l1*c1 + l2*c12", symbols={"theta1", "theta2", "l1", "l2"}, shorthand=True)
    env = {"theta1": 0.3, "theta2": 0.4, "l1": 2.0, "l2": 1.5}
    assert evaluate(node, env) == pytest.approx(2 * math.cos(0.3) + 1.5 * math.cos(0.7))
    with pytest.raises(ParseError) as e:
        parse_expression("th4 + 1", symbols={"theta1", "theta2", "theta3"}, shorthand=True)
    assert str(e.value) == ("'th4' is not a variable of this exercise at column 1 "
                            "(did you mean 'theta3'?)")
    with pytest.raises(ParseError, match="uses theta3"):
        parse_expression("c13", symbols={"theta1", "theta2"}, shorthand=True)
    node = parse_expression("x + y", symbols=lambda raw: {"x": "theta1", "y": "theta2"}.get(raw))
    assert free_symbols(node) == {"theta1", "theta2"}
    with pytest.raises(ParseError):
        parse_expression("z", symbols=lambda raw: None)
    # without shorthand, c1 is just a symbol
    assert free_symbols(parse_expression("c1 + x")) == {"c1", "x"}


def test_evaluate_domain_and_strict():
    node = parse_expression("sqrt(x)")
    with pytest.raises(DomainError) as e:
        evaluate(node, {"x": np.array([1.0, -1.0])})
    assert str(e.value) == "math domain error: sqrt of a negative number at column 1"
    out = evaluate(node, {"x": np.array([4.0, -1.0])}, strict=False)
    assert out[0] == 2.0 and math.isnan(out[1])
    with pytest.raises(InputError, match="no value for 'x'"):
        evaluate(node, {})


def test_to_sympy_exponent_bounds():
    with pytest.raises(LimitError):
        to_sympy(parse_expression("x^(10^10)"))
    with pytest.raises(LimitError):
        to_sympy(parse_expression("9**9**9**9"))
    import sympy

    assert to_sympy(parse_expression("x^2/2")) == sympy.Symbol("x") ** 2 / 2


# ---------------------------------------------------------------- error messages

ERRORS = [
    (parse_scalar, "(1+2))", "unexpected ')' at column 6"),
    (parse_scalar, "2x", "implicit multiplication: write 2*x at column 2"),
    (parse_scalar, "2 pi", "implicit multiplication: write 2*pi at column 3"),
    (parse_scalar, "1 + foo", "unknown name 'foo' at column 5"),
    (parse_scalar, "sine(1)", "unknown function 'sine' at column 1 (did you mean 'sin'?)"),
    (parse_scalar, "sqr(2)", "unknown function 'sqr' at column 1 (did you mean 'sqrt'?)"),
    (parse_scalar, "cos(1", "unclosed '(' at column 4"),
    (parse_scalar, "1 +", "unexpected end of input at column 4"),
    (parse_scalar, "1,5", "unexpected ',' at column 2 (use a decimal point: 1.5)"),
    (parse_scalar, "sin 30", "'sin' is a function: write sin(...) at column 1"),
    (parse_scalar, "atan2(1)", "atan2 takes 2 arguments, got 1 at column 1"),
    (parse_scalar, "1/0", "division by zero at column 2"),
    (parse_scalar, "log(0)", "math domain error: log of a number ≤ 0 at column 1"),
    (parse_scalar, "2 = 2", "unexpected character '=' at column 3"),
    (parse_scalar, "1.2.3", "malformed number '1.2.' at column 1"),
    (parse_vector, "[1, 2", "unclosed '[' at column 1"),
    (parse_vector, "[1,,2]", "unexpected ',' at column 4"),
    (parse_vector, "[1, 2,]", "unexpected ']' at column 7"),
    (parse_vector, "[1 2)]", "unexpected ')' at column 5"),
    (parse_matrix, "[1 2; 3 4]\n[5 6; 7 x]", "unknown name 'x' at line 2, column 9"),
    (parse_angle, "deg", "unit 'deg' without a number at column 1"),
    (parse_angle, "30deg 45", "unexpected '45' at column 7"),
    (parse_scalar, "(1,2)", "unexpected ',' at column 3"),
    (parse_vector, "(1, 2]", "unexpected ']' at column 6"),
    (parse_scalar, "сos(0)",
     "unexpected character 'с' at column 1 (a Cyrillic letter: type names in Latin letters)"),
]


@pytest.mark.parametrize("fn,text,message", ERRORS, ids=[e[1] for e in ERRORS])
def test_error_messages(fn, text, message):
    with pytest.raises(InputError) as e:
        fn(text)
    assert str(e.value) == message


def test_parse_error_carries_column():
    with pytest.raises(ParseError) as e:
        parse_scalar("sin(1) + )")
    assert e.value.column == 10
    assert e.value.reason == "unexpected ')'"


# ---------------------------------------------------------------- properties

finite = st.floats(allow_nan=False, allow_infinity=False)


@given(finite)
def test_repr_floats_round_trip(x):
    assert parse_scalar(repr(x)) == x
    assert float(parse_scalar(repr(x), exact=True)) == x


@given(st.lists(finite, min_size=1, max_size=6))
def test_repr_vectors_round_trip(xs):
    np.testing.assert_array_equal(parse_vector("[" + ", ".join(map(repr, xs)) + "]"), xs)
    np.testing.assert_array_equal(parse_vector(" ".join(map(repr, xs))), xs)


_atoms = st.one_of(
    st.integers(0, 10 ** 6).map(str),
    finite.map(lambda x: repr(abs(x))),
    st.sampled_from(["pi", "π", "e", "0", ".5", "1e-3", "2e308", "1e-400"]),
)


def _combine(children):
    return st.one_of(
        st.tuples(children, st.sampled_from(["+", "-", "*", "/", "^", "**", " × ", "·"]),
                  children).map(lambda t: f"{t[0]}{t[1]}{t[2]}"),
        st.tuples(st.sampled_from(["-", "+", "\u2212"]), children).map(lambda t: t[0] + t[1]),
        children.map(lambda c: f"({c})"),
        st.tuples(st.sampled_from(["sin", "cos", "tg", "sqrt", "log", "exp", "asin", "acos",
                                   "abs", "sign", "cot", "sinh", "cosh"]),
                  children).map(lambda t: f"{t[0]}({t[1]})"),
        st.tuples(children, children).map(lambda t: f"atan2({t[0]}, {t[1]})"),
    )


expressions = st.recursive(_atoms, _combine, max_leaves=12)


@given(expressions)
def test_well_formed_expressions_raise_only_robocalc_errors(text):
    for fn in (parse_scalar, parse_angle):
        try:
            v = fn(text)
        except RobocalcError:
            continue
        assert isinstance(v, float) and math.isfinite(v)
    try:
        parse_scalar(text, exact=True)
    except RobocalcError:
        pass


@given(expressions)
def test_symbolic_expressions_evaluate_like_numbers(text):
    try:
        v = parse_scalar(text)
    except RobocalcError:
        return
    node = parse_expression(text)
    assert free_symbols(node) == set()
    assert evaluate(node) == v


def test_random_points_shorthand_consistency():
    rnd = random.Random(3)
    node = parse_expression("s1*c2 + c1*s2 - S12", shorthand=True)
    for _ in range(20):
        env = {"theta1": rnd.uniform(-3, 3), "theta2": rnd.uniform(-3, 3)}
        assert abs(evaluate(node, env)) < 1e-12


def test_variable_list_in_book_spelling_is_canonicalised():
    node = parse_expression("q1 + L1*c1", symbols=["θ1", "L1"], shorthand=True)
    assert free_symbols(node) == {"theta1", "l1"}


# ---- MATLAB's degree functions (issue 8 item 7: `cosd(30)` was refused with "did you mean 'cos'?")

@pytest.mark.parametrize("text,value", [
    ("sind(30)", 0.5), ("cosd(60)", 0.5), ("tand(45)", 1.0), ("asind(0.5)", 30.0),
    ("acosd(0.5)", 60.0), ("atand(1)", 45.0), ("atan2d(1, -1)", 135.0), ("cosd(30) - sqrt(3)/2", 0.0),
])
def test_matlab_degree_functions(text, value):
    assert math.isclose(parse_scalar(text), value, rel_tol=1e-12, abs_tol=1e-12)


def test_matlab_degree_functions_are_exact_with_exact():
    import sympy

    assert parse_scalar("sind(30)", exact=True) == sympy.Rational(1, 2)
    assert parse_scalar("atan2d(1, 1)", exact=True) == 45
    assert parse_scalar("cosd(30)", exact=True) == sympy.sqrt(3) / 2


def test_an_angle_from_a_degree_function_is_degrees():
    assert math.isclose(parse_angle("atand(1)"), math.pi / 4, rel_tol=1e-12)
    assert math.isclose(parse_angle("asind(1)"), math.pi / 2, rel_tol=1e-12)


def test_a_degree_function_outside_its_domain_is_a_domain_error():
    with pytest.raises(InputError, match="asin"):
        parse_scalar("asind(2)")
