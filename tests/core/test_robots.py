"""Shipped robots, Robot model, TOML loading, inline tables, symbolic FK in the book's notation."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import sympy

from robocalc.core import symbolic
from robocalc.core.robot import Joint, Robot
from robocalc.robots import DATA_DIR, list_robots, load_robot
from robocalc.errors import InputError
from reference import robot_rows, rotx, rotz, trans

SHIPPED = ["cylindrical", "planar-2r", "planar-3r", "planar-rp", "puma560", "rrr", "scara",
           "simple-6r", "spatial-3r", "spherical", "stanford"]


def explicit_fk(name: str, q) -> np.ndarray:
    """0T_n straight from the TOML file, each A_i as its four elementary motions (2.189)."""
    T = np.eye(4)
    for (kind, th, d, a, al), qi in zip(robot_rows(DATA_DIR / f"{name}.toml"), q):
        th, d = (th + qi, d) if kind == "R" else (th, d + qi)
        T = T @ rotz(th) @ trans(0, 0, d) @ trans(a, 0, 0) @ rotx(al)
    return T


def random_q(robot: Robot, rng, n=None):
    shape = (robot.n,) if n is None else (n, robot.n)
    q = rng.uniform(-math.pi, math.pi, size=shape)
    for i, j in enumerate(robot.joints):
        if not j.revolute:
            q[..., i] = rng.uniform(0.1, 1.5, size=shape[:-1])
    return q


def test_list_robots():
    assert list_robots() == SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_fk_equals_explicit_product(name):
    r = load_robot(name)
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = random_q(r, rng)
        np.testing.assert_allclose(r.fk(q), explicit_fk(name, q), atol=1e-12)
        T = np.eye(4)
        for A in r.link_transforms(q):
            T = T @ A
        np.testing.assert_allclose(r.fk(q), T, atol=1e-12)


@pytest.mark.parametrize("name", SHIPPED)
def test_vectorised_fk_equals_loop(name):
    r = load_robot(name)
    Q = random_q(r, np.random.default_rng(3), n=50)
    batch = r.fk(Q)
    assert batch.shape == (50, 4, 4)
    for k in (0, 17, 49):
        np.testing.assert_allclose(batch[k], r.fk(Q[k]), atol=1e-12)


# Book examples with the digest's numeric checks (ch2c.md / ch2c.json)
BOOK = {
    "rrr": ([30, 45, 60], {"L2": 1}, [[0.7392, -0.2803, -0.6124, 0.6124], [-0.5732, -0.7392, -0.3536, 0.3536],
                                      [-0.3536, 0.6124, -0.7071, -0.7071]]),
    "planar-3r": ([30, 45, -60], {"l1": 1, "l2": 0.8, "l3": 0.5},
                  [[0.9659, -0.2588, 0, 1.556], [0.2588, 0.9659, 0, 1.4022], [0, 0, 1, 0]]),
    "simple-6r": ([30, 40, -50, 20, 60, 10], {"a2": 1, "a3": 0.8, "a4": 0.3},
                  [[-0.0326, -0.147, 0.9886, 1.6016], [0.966, -0.2585, -0.0066, 0.9247], [0.2565, 0.9548, 0.1504, 0.556]]),
    "stanford": ([30, 60, 0.8, 40, 50, 20], {"d2": 0.2},
                 [[-0.7599, -0.4272, 0.49, 0.5], [0.3122, 0.4214, 0.8515, 0.5196], [-0.5702, 0.7999, -0.1868, 0.4]]),
}


@pytest.mark.parametrize("name", sorted(BOOK))
def test_book_examples_numeric(name):
    qdeg, params, expected = BOOK[name]
    r = load_robot(name).with_params(**params)
    q = [v if not j.revolute else math.radians(v) for v, j in zip(qdeg, r.joints)]
    np.testing.assert_allclose(r.fk(q)[:3], expected, atol=6e-5)


def test_book_coordinates_robots():
    # cylindrical (θ, z, r) and spherical (γ, β, r) of section 2.7; RP arm of 2.26
    p = load_robot("cylindrical").fk([math.radians(30), 2.0, 3.0])[:3, 3]
    np.testing.assert_allclose(p, [3 * math.cos(math.radians(30)), 1.5, 2.0], atol=1e-12)
    g, b, rr = math.radians(45), math.radians(60), math.sqrt(6)
    p = load_robot("spherical").fk([g, b, rr])[:3, 3]
    np.testing.assert_allclose(p, [1.5, 1.5, math.sqrt(6) / 2], atol=1e-12)
    p = load_robot("planar-rp").fk([math.atan2(4, -3), 5.0])[:3, 3]
    np.testing.assert_allclose(p, [-3, 4, 0], atol=1e-12)
    p = load_robot("spatial-3r").fk(np.radians([30, 20, 50]))[:3, 3]
    np.testing.assert_allclose(p, [0.8288, 0.4785, 1.8374], atol=6e-5)


def test_aliases_and_names():
    assert load_robot("example-2.25").name == "stanford"
    assert load_robot("Puma_560").name == "puma560"
    assert load_robot("6r").n == 6
    with pytest.raises(InputError, match="unknown robot"):
        load_robot("r2d2")


def test_params_and_missing_lengths():
    r = load_robot("planar-2r")
    assert r.symbols() == {"l1", "l2"}
    r2 = r.with_params(l2=0.5)
    assert r2.params["l2"] == 0.5 and r.params["l2"] == 1.0
    assert r2.fk([0, 0])[0, 3] == pytest.approx(1.5)
    with pytest.raises(InputError, match="no length named"):
        r.with_params(l9=1)
    bare = Robot("x", [Joint("R", a="l1")])
    with pytest.raises(InputError, match="--param l1"):
        bare.fk([0.0])
    with pytest.raises(InputError, match="2 joints"):
        r.fk([0, 0, 0])


def test_user_toml(tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "mine"\nconvention = "modified"\n'
                 'tool = [["rotz", 90], ["trans", 0, 0, 0.1]]\n'
                 'joints = [{type = "R", d = 0, a = 0, alpha = 0, limits = [-90, 90]},\n'
                 '          {type = "P", theta = 0, a = "l1", alpha = 90, offset = 0.2}]\n'
                 '[params]\nl1 = 0.5\n')
    r = load_robot(str(f))
    assert r.name == "mine" and r.convention == "modified" and r.types == "RP"
    assert r.joints[0].limits == pytest.approx((-math.pi / 2, math.pi / 2))
    assert r.out_of_limits([math.radians(100), 0.0]) == [0]
    T = r.fk([0.3, 0.4])
    from robocalc.core.dh import dh_matrix
    expected = dh_matrix(0.3, 0, 0, 0, "modified") @ dh_matrix(0, 0.6, 0.5, math.pi / 2, "modified") \
        @ rotz(math.pi / 2) @ trans(0, 0, 0.1)
    np.testing.assert_allclose(T, expected, atol=1e-12)


@pytest.mark.parametrize("text, msg", [
    ("joints = []", "non-empty"),
    ('joints = [{type = "X"}]', "R or P"),
    ('joints = [{type = "R", colour = 1}]', "unknown key"),
    ('joints = [{type = "R", theta = 30}]', "offset"),
    ("joints = [", "not valid TOML"),
])
def test_bad_toml(tmp_path, text, msg):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    with pytest.raises(InputError, match=msg):
        load_robot(str(f))


# ------------------------------------------------------------ symbolic

def _numeric_check(robot, T, rng, trials=5):
    """T (sympy) against robot.fk at random joints, lengths from robot.params."""
    syms = symbolic.joint_symbols(robot)
    lens = {symbolic.length_symbol(k): v for k, v in robot.params.items()}
    f = sympy.lambdify(syms + list(lens), T, "numpy")
    for _ in range(trials):
        q = random_q(robot, rng)
        np.testing.assert_allclose(np.array(f(*q, *lens.values()), dtype=float), robot.fk(q), atol=1e-10)


@pytest.mark.parametrize("name", SHIPPED)
def test_symbolic_equals_raw_product(name):
    r = load_robot(name)
    T = symbolic.symbolic_fk(r)
    R = symbolic.raw_fk(r)
    rng = np.random.default_rng(11)
    _numeric_check(r, T, rng)
    _numeric_check(r, R, rng)
    if r.n <= 4:
        for i in range(3):
            for k in range(4):
                assert sympy.simplify(sympy.expand_trig(T[i, k] - R[i, k])) == 0


_TOKEN = re.compile(r"\s*(?:(?P<trig>[CS]\d+)|(?P<name>[A-Za-zθ][a-z_]*\d*)|(?P<num>\d+(?:\.\d+)?)|(?P<op>[-+()\[\]·]))")


def book_to_sympy(text: str, robot: Robot):
    """Test-only reader for our own book-notation output (C12 -> cos(θ1+θ2), implicit products)."""
    names = {s.name: s for s in symbolic.joint_symbols(robot)}
    out, pos, prev_operand = [], 0, False
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        assert m, text[pos:]
        pos = m.end()
        kind, tok = m.lastgroup, m.group(m.lastgroup)
        if kind == "op" and tok == "·":
            continue
        operand = kind != "op" or tok in "(["
        if operand and prev_operand:
            out.append("*")
        if kind == "trig":
            arg = "+".join(f"J{int(c)}" for c in tok[1:])
            out.append(("cos" if tok[0] == "C" else "sin") + f"({arg})")
        elif kind == "name":
            out.append(f"J{tok[1:]}" if tok.startswith("θ") else tok)
        else:
            out.append({"[": "(", "]": ")"}.get(tok, tok))
        prev_operand = kind != "op" or tok in ")]"
    loc = {f"J{n[1:]}": s for n, s in names.items() if n.startswith("θ")}
    loc.update({n: s for n, s in names.items() if not n.startswith("θ")})
    loc.update({k: symbolic.length_symbol(k) for k in robot.symbols()})
    return sympy.sympify("".join(out), locals=loc)  # our own output, in a test


@pytest.mark.parametrize("name", ["rrr", "planar-3r", "simple-6r", "stanford", "puma560", "scara", "planar-rp"])
def test_book_notation_reads_back_as_the_product(name):
    r = load_robot(name)
    rows = symbolic.book_matrix(symbolic.symbolic_fk(r), r)
    back = sympy.Matrix([[book_to_sympy(e, r) for e in row] for row in rows])
    _numeric_check(r, back, np.random.default_rng(5))


def test_book_notation_matches_the_book():
    rrr = load_robot("rrr")
    m = symbolic.book_matrix(symbolic.symbolic_fk(rrr), rrr)
    assert m[0] == ["C1C2C3 + S1S3", "-C1C2S3 + S1C3", "-C1S2", "L2C1C2"]       # (2.197)
    assert m[2] == ["-S2C3", "S2S3", "-C2", "-L2S2"]
    p3 = load_robot("planar-3r")
    m = symbolic.book_matrix(symbolic.symbolic_fk(p3), p3)
    assert m[0] == ["C123", "-S123", "0", "l1C1 + l2C12 + l3C123"]             # (2.199)
    six = load_robot("simple-6r")
    m = symbolic.book_matrix(symbolic.symbolic_fk(six), six)
    assert m[0][0] == "C1(C234C5C6 - S234S6) - S1S5C6"                        # (2.202)
    assert m[0][3] == "C1(a2C2 + a3C23 + a4C234)"
    assert m[2][3] == "a2S2 + a3S23 + a4S234"
    st_ = load_robot("stanford")
    m = symbolic.book_matrix(symbolic.symbolic_fk(st_), st_)
    assert m[0][0] == "C1[C2(C4C5C6 - S4S6) - S2S5C6] - S1(C4S6 + S4C5C6)"    # (2.204)
    # o_y as it must be (the book prints C4C5C6 in the bracket, see docs/errata.md)
    assert m[1][1] == "C1(C4C6 - S4C5S6) + S1[-C2(C4C5S6 + S4C6) + S2S5S6]"
    assert m[0][3] == "C1S2d3 - d2S1"


def test_stanford_o_y_misprint_is_wrong():
    r = load_robot("stanford")
    th = dict(zip(["θ1", "θ2", "θ4", "θ5", "θ6"], np.radians([30, 60, 40, 50, 20])))
    C = {k[1]: math.cos(v) for k, v in th.items()}
    S = {k[1]: math.sin(v) for k, v in th.items()}
    printed = S["1"] * (-C["2"] * (C["4"] * C["5"] * C["6"] + S["4"] * C["6"]) + S["2"] * S["5"] * S["6"]) \
        + C["1"] * (-S["4"] * C["5"] * S["6"] + C["4"] * C["6"])
    true = r.with_params(d2=0.2).fk([th["θ1"], th["θ2"], 0.8, th["θ4"], th["θ5"], th["θ6"]])[1, 1]
    assert true == pytest.approx(0.4214, abs=1e-4)
    assert printed == pytest.approx(0.3478, abs=1e-4)


def test_symbolic_links_2_196():
    rrr = load_robot("rrr")
    A = symbolic.symbolic_links(rrr)
    assert symbolic.book_matrix(A[0], rrr)[:3] == [["C1", "0", "-S1", "0"], ["S1", "0", "C1", "0"], ["0", "-1", "0", "0"]]
    assert symbolic.book_matrix(A[1], rrr)[0] == ["C2", "0", "-S2", "L2C2"]


def test_symbolic_params_exact_and_numeric():
    r = load_robot("planar-2r")
    T = symbolic.symbolic_fk(r, params={"l1": 0.5, "l2": 2})
    assert symbolic.book_text(T[0, 3], r) == "0.5·C1 + 2C12"
    t = symbolic.symbolic_fk(Robot("t", [Joint("R", alpha=math.radians(45))]))
    one = Robot("t", [Joint("R", alpha=math.radians(45))])
    assert symbolic.book_text(t[1, 2], one, exact=True) == "-(√2/2)·C1"
    assert symbolic.book_text(t[1, 2], one) == "-0.7071·C1"


def test_modified_symbolic_equals_numeric():
    r = Robot("m", [Joint("R", a=0.0), Joint("R", a="l1"), Joint("P", a=0.2, alpha=math.pi / 2)],
              convention="modified", params={"l1": 0.7})
    _numeric_check(r, symbolic.symbolic_fk(r), np.random.default_rng(2))


def test_stanford_symbolic_is_fast_enough_to_be_interactive():
    # not a timed test (no timings in tests): only that simplification stays structural
    r = load_robot("stanford")
    T = symbolic.symbolic_fk(r)
    assert sympy.count_ops(T) < 400


def test_puma560_table_is_robotics_toolbox_standard_dh():
    # roboticstoolbox models.DH.Puma560 (anchors-libs.md §2.1): d, a in metres, α in degrees
    r = load_robot("puma560")
    tab = r.numeric_table()
    # d1 = base = 26.45 inch in the toolbox (issue 8 item 3: it was rounded to 0.6718 here)
    np.testing.assert_allclose(tab[:, 1], [26.45 * 0.0254, 0, 0.15005, 0.4318, 0, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(tab[:, 2], [0, 0.4318, 0.0203, 0, 0, 0])
    np.testing.assert_allclose(np.degrees(tab[:, 3]), [90, 0, -90, 90, -90, 0])
    np.testing.assert_allclose(tab[:, 0], 0)
    assert r.convention == "standard" and r.base is None and r.tool is None
    # the toolbox's qlim (degrees), joint by joint
    np.testing.assert_allclose([np.degrees(j.limits) for j in r.joints],
        [[-160, 160], [-110, 110], [-135, 135], [-266, 266], [-100, 100], [-266, 266]], atol=1e-9)


@pytest.mark.parametrize("name, q", [("puma560", [30, 45, 60, 90, 15, 30]), ("stanford", [30, 60, "4/5", 45, 90, 0]),
                                     ("simple-6r", [30, -45, 60, 0, 90, 120])])
def test_exact_fk_equals_numeric(name, q):
    r = load_robot(name)
    qe = [sympy.pi * sympy.Rational(v) / 180 if j.revolute else sympy.Rational(v) for v, j in zip(q, r.joints)]
    T = symbolic.exact_fk(r, qe)
    assert all(e.is_number for e in T)
    np.testing.assert_allclose(np.array(T.evalf(), dtype=float), r.fk([float(v) for v in qe]), atol=1e-12)


@pytest.mark.parametrize("text, types, table", [
    ("θ1* 0 0 -90; θ2* d2 0 90; 0 d3* 0 0", "RRP", [(0, "d2", 0, -90), (0, "d2", 0, 90), (0, 0, 0, 0)]),
    ("q 0 l1 0\nq 0 l2 0", "RR", None),
    ("[q+90, 0, 0, 90]; [0, q, 0, 0]", "RP", None),
    ("q-30 0.5 1 pi/2", "R", None),
])
def test_robot_from_table_syntax(text, types, table):
    from robocalc.robots import robot_from_table

    r = robot_from_table(text)
    assert r.types == types
    if table:
        assert r.joints[1].d == "d2" and r.joints[2].type == "P"
        assert math.degrees(r.joints[0].alpha) == pytest.approx(-90)
    if text.startswith("[q+90"):
        assert math.degrees(r.joints[0].offset) == pytest.approx(90)
    if text.startswith("q-30"):
        assert math.degrees(r.joints[0].offset) == pytest.approx(-30)
        assert r.joints[0].alpha == pytest.approx(math.pi / 2) and r.joints[0].d == 0.5


def test_robot_from_table_rad_and_modified():
    from robocalc.robots import robot_from_table

    r = robot_from_table("q 0 1 1.5", rad=True, convention="modified")
    assert r.joints[0].alpha == pytest.approx(1.5) and r.convention == "modified"


@pytest.mark.parametrize("text, msg", [
    ("", "empty"),
    ("q 0 1", "4 entries"),
    ("0 0 1 0", "exactly one joint variable"),
    ("q q 0 0", "exactly one joint variable"),
    ("0 0 q 0", "exactly one joint variable"),
    ("0 q 0 th", "th has no value"),
    ("q 0 0 0; 0 q 0 0; q d2 0 0", "d2 is both a length"),
])
def test_robot_from_table_errors(text, msg):
    from robocalc.robots import robot_from_table

    with pytest.raises(InputError, match=msg):
        r = robot_from_table(text)
        r.fk(np.zeros(r.n))


def test_modified_puma_merges_parallel_joints():
    # Craig's Puma table: joints 2 and 3 parallel (α2 = 0) -> C23 as in Craig (3.14)
    from robocalc.robots import robot_from_table

    r = robot_from_table("q 0 0 0; q 0 0 -90; q d3 a2 0; q d4 a3 -90; q 0 0 90; q 0 0 -90", convention="modified")
    r = r.with_params(d3=0.15, a2=0.43, d4=0.43, a3=0.02)
    T = symbolic.symbolic_fk(r)
    rows = symbolic.book_matrix(T, r)
    assert rows[0][3] == "C1(a2C2 + a3C23 - d4S23) - d3S1"
    _numeric_check(r, T, np.random.default_rng(9))
    _numeric_check(r, symbolic.raw_fk(r), np.random.default_rng(9))


def test_joint_variable_column_holds_no_constant():
    with pytest.raises(InputError, match="offset"):
        Joint("P", d=0.3)
    with pytest.raises(InputError, match="offset"):
        Joint("R", theta=0.5)
    assert Joint("P", d="q").type == "P"


# ---------------------------------------------------------------- the core stays pure (issue 7)

_IMPURE = ("robocalc.parsing", "robocalc.cli", "robocalc.checker", "robocalc.robots",
           "tomllib", "pathlib", "os", "io", "sys", "csv", "json")


def _imports(tree) -> set[str]:
    import ast

    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            out.add(base)
            out |= {f"{base}.{a.name}" for a in node.names}
    return out


@pytest.mark.parametrize("path", sorted(str(p) for p in (DATA_DIR.parent.parent / "core").rglob("*.py")))
def test_core_modules_do_no_io(path):
    import ast
    from pathlib import Path

    tree = ast.parse(Path(path).read_text(encoding="utf-8"))
    bad = sorted(m for m in _imports(tree) if any(m == b or m.startswith(b + ".") for b in _IMPURE))
    assert not bad, f"{path} imports {bad}"
    calls = {n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
    assert not calls & {"open", "print", "input", "eval", "exec"}, path


def test_named_angles_are_radians_inside_the_robot(tmp_path):
    from robocalc.robots import robot_from_dict, robot_from_table

    r = robot_from_dict({"joints": [{"type": "R", "a": 1, "alpha": "al"}, {"type": "P", "theta": "-th"}],
                         "params": {"al": 90, "th": "pi/6"}})
    assert r.angle_symbols() == {"al", "th"}
    assert r.params == {"al": pytest.approx(math.pi / 2, abs=0), "th": pytest.approx(math.pi / 6)}
    tab = r.numeric_table()
    assert tab[0, 3] == math.pi / 2 and tab[1, 0] == pytest.approx(-math.pi / 6)
    # with_params takes the Robot's units: radians for a named angle
    r2 = robot_from_table("q 0 1 al; q 0 1 0").with_params(al=math.pi / 2)
    np.testing.assert_allclose(r2.fk([0.0, 0.0]), robot_from_table("q 0 1 90; q 0 1 0").fk([0.0, 0.0]),
                               atol=1e-15)
    # joint angles, offsets, limits and a base of quarter turns: radians, exact zeros
    r3 = robot_from_dict({"joints": [{"type": "R", "alpha": "pi/2", "offset": 30, "limits": ["-pi", 90]}],
                          "base": [["rotz", 90]]})
    assert r3.joints[0].alpha == math.pi / 2 and r3.joints[0].offset == math.radians(30)
    assert r3.joints[0].limits == (-math.pi, math.pi / 2)
    assert r3.base[0, 0] == 0.0 and r3.base[1, 0] == 1.0


def test_named_angle_shown_in_degrees(cli, tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "arm"\njoints = [{ type = "R", d = 0, a = 1, alpha = "al" }]\n'
                 '[params]\nal = 30\n', encoding="utf-8")
    r = cli(f"robots {f} --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["params"] == {"al": 30.0}
    r = cli(f"fk {f} 10 --json")
    assert r.code == 0 and r.json["meta"]["params"] == {"al": 30.0}
    r = cli(f"fk {f} 10 --param al=pi/4 --json")
    assert r.code == 0 and r.json["meta"]["params"] == {"al": 45.0}
    assert "al = 30" in cli(f"robots {f}").out
